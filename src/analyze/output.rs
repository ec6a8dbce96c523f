//! `--out DIR`: the time series as CSV, streamed while the path runs (one
//! file per load), and a thinned copy kept in memory for the plots.
//!
//! Each CSV has a header row, then one row per sample:
//! `t_s, x_m, y_m, z_m` (the tool point, world frame), then per joint `i`
//! (1-based) `q{i}`, `qd{i}`, `qdd{i}`, `tau{i}`, `power{i}`, `energy{i}`
//! with units in the name (`q1_rad`, `qd1_rad_s`, `qdd1_rad_s2`, `tau1_Nm`,
//! `power1_W`, `energy1_J`; a prismatic joint has `m`, `m_s`, `m_s2`, `N`).
//! `power = tau qd`; `energy` is the cumulative `∫ |power| dt` (trapezoidal,
//! as the statistics), so it never decreases.

use robodyn::JointType;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// At most about this many points per plotted series.
const PLOT_POINTS: usize = 2000;

/// The thinned time series of one load.
#[derive(Clone, Debug, Default)]
pub struct LoadSeries {
    /// per kept sample, per joint
    pub tau: Vec<Vec<f64>>,
    pub power: Vec<Vec<f64>>,
    pub energy: Vec<Vec<f64>>,
}

/// The thinned time series of a run, for the plots.
#[derive(Clone, Debug, Default)]
pub struct Series {
    pub t: Vec<f64>,
    /// tool point, world frame, m
    pub position: Vec<[f64; 3]>,
    pub q: Vec<Vec<f64>>,
    pub qd: Vec<Vec<f64>>,
    pub qdd: Vec<Vec<f64>>,
    pub loads: Vec<LoadSeries>,
}

/// Writes the CSVs and keeps the plot data.
pub struct Recorder {
    files: Vec<(PathBuf, BufWriter<File>)>,
    stride: usize,
    samples: usize,
    /// the current sample
    index: usize,
    keep: bool,
    row_head: String,
    q: Vec<f64>,
    qd: Vec<f64>,
    line: String,
    pub series: Series,
}

/// A file-name-safe form of a load name: `5 kg` -> `5_kg`.
pub fn slug(name: &str) -> String {
    let mut s = String::new();
    for c in name.chars() {
        if c.is_ascii_alphanumeric() || c == '-' {
            s.push(c.to_ascii_lowercase());
        } else if !s.ends_with('_') {
            s.push('_');
        }
    }
    let s = s.trim_matches('_').to_owned();
    if s.is_empty() {
        "load".to_owned()
    } else {
        s
    }
}

/// Distinct slugs for the load names, in order.
pub fn slugs(names: &[String]) -> Vec<String> {
    let mut out: Vec<String> = Vec::with_capacity(names.len());
    for name in names {
        let base = slug(name);
        let mut candidate = base.clone();
        let mut k = 2;
        while out.contains(&candidate) {
            candidate = format!("{base}_{k}");
            k += 1;
        }
        out.push(candidate);
    }
    out
}

/// A number for the CSV: shortest round-trip form, exponent for the very
/// small and very large.
pub fn csv_number(v: f64) -> String {
    if v == 0.0 {
        "0".to_owned()
    } else if (1e-5..1e16).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// The CSV header for these joint types.
pub fn header(types: &[JointType]) -> String {
    let mut h = String::from("t_s,x_m,y_m,z_m");
    let groups: [(&str, &str, &str); 6] = [
        ("q", "rad", "m"),
        ("qd", "rad_s", "m_s"),
        ("qdd", "rad_s2", "m_s2"),
        ("tau", "Nm", "N"),
        ("power", "W", "W"),
        ("energy", "J", "J"),
    ];
    for (name, revolute, prismatic) in groups {
        for (i, t) in types.iter().enumerate() {
            let unit = match t {
                JointType::Revolute => revolute,
                JointType::Prismatic => prismatic,
            };
            h.push_str(&format!(",{name}{}_{unit}", i + 1));
        }
    }
    h
}

fn io_error(path: &Path, e: &std::io::Error) -> String {
    format!("{}: cannot write: {e}", path.display())
}

impl Recorder {
    /// Creates `dir` if needed and one CSV per load (`{slug}.csv`), header
    /// written.
    pub fn new(
        dir: &Path,
        slugs: &[String],
        types: &[JointType],
        samples: usize,
    ) -> Result<Self, String> {
        std::fs::create_dir_all(dir)
            .map_err(|e| format!("{}: cannot create the directory: {e}", dir.display()))?;
        let head = header(types);
        let mut files = Vec::with_capacity(slugs.len());
        for s in slugs {
            let path = dir.join(format!("{s}.csv"));
            let file = File::create(&path).map_err(|e| io_error(&path, &e))?;
            let mut w = BufWriter::with_capacity(1 << 16, file);
            writeln!(w, "{head}").map_err(|e| io_error(&path, &e))?;
            files.push((path, w));
        }
        let loads = slugs.len();
        Ok(Recorder {
            files,
            stride: samples.div_ceil(PLOT_POINTS).max(1),
            samples,
            index: 0,
            keep: false,
            row_head: String::new(),
            q: Vec::new(),
            qd: Vec::new(),
            line: String::new(),
            series: Series { loads: vec![LoadSeries::default(); loads], ..Series::default() },
        })
    }

    /// The CSV files, in load order.
    pub fn paths(&self) -> Vec<PathBuf> {
        self.files.iter().map(|(p, _)| p.clone()).collect()
    }

    /// The joint state of sample `k` (then [`Recorder::load_row`] per load).
    pub fn kinematics(
        &mut self,
        k: usize,
        t: f64,
        position: &robodyn::nalgebra::Vector3<f64>,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<(), String> {
        self.index = k;
        self.keep = k.is_multiple_of(self.stride) || k + 1 == self.samples;
        let all = [t, position.x, position.y, position.z];
        let values = all.iter().chain(q).chain(qd).chain(qdd);
        self.row_head.clear();
        for (j, v) in values.enumerate() {
            if !v.is_finite() {
                return Err(format!("non-finite value in the time series at t = {t} s"));
            }
            if j > 0 {
                self.row_head.push(',');
            }
            self.row_head.push_str(&csv_number(*v));
        }
        self.q.clear();
        self.q.extend_from_slice(q);
        self.qd.clear();
        self.qd.extend_from_slice(qd);
        if self.keep {
            self.series.t.push(t);
            self.series.position.push([position.x, position.y, position.z]);
            self.series.q.push(q.to_vec());
            self.series.qd.push(qd.to_vec());
            self.series.qdd.push(qdd.to_vec());
        }
        Ok(())
    }

    /// The torques and cumulative energies of load `load` at the current sample.
    pub fn load_row(&mut self, load: usize, tau: &[f64], energy: &[f64]) -> Result<(), String> {
        let power: Vec<f64> = tau.iter().zip(&self.qd).map(|(t, qd)| t * qd).collect();
        self.line.clear();
        self.line.push_str(&self.row_head);
        for v in tau.iter().chain(&power).chain(energy) {
            if !v.is_finite() {
                return Err(format!("non-finite value in the time series (sample {})", self.index));
            }
            self.line.push(',');
            self.line.push_str(&csv_number(*v));
        }
        self.line.push('\n');
        let Some((path, w)) = self.files.get_mut(load) else {
            return Err(format!("internal error: no CSV for load {load}"));
        };
        w.write_all(self.line.as_bytes()).map_err(|e| io_error(path, &e))?;
        if self.keep {
            if let Some(s) = self.series.loads.get_mut(load) {
                s.tau.push(tau.to_vec());
                s.power.push(power);
                s.energy.push(energy.to_vec());
            }
        }
        Ok(())
    }

    /// Flushes the CSVs.
    pub fn finish(&mut self) -> Result<(), String> {
        for (path, w) in &mut self.files {
            w.flush().map_err(|e| io_error(path, &e))?;
        }
        Ok(())
    }
}
