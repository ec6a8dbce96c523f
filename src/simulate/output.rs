//! `--out DIR` of `robodyn simulate`: CSV time series streamed while the
//! simulation runs, a thinned copy kept for the plots, and the plots
//! (through `analyze`'s plot module).
//!
//! A tracking run writes one CSV per load (`{load}.csv`, the load's name
//! made file-safe as `analyze` does), one row per step time: `t_s`, then
//! per joint `i` (1-based) `q{i}` (simulated), `q_ref{i}` (the path),
//! `error{i}` (`q_ref - q`), `tau{i}` (the controller's torque) and
//! `tau_ref{i}` (the inverse dynamics of the path, what `analyze` gives),
//! each with its unit in the name (`q1_rad`, `tau1_Nm`; a prismatic joint
//! `m` and `N`). Plots per load: `tracking_error_{load}` and
//! `torques_{load}`.
//!
//! A free motion writes `free.csv`: `t_s`, `q{i}`, `qd{i}`, then
//! `kinetic_J`, `potential_J`, `total_J` and `drift_J` (`total - total at
//! t = 0`); plots `energy` and `energy_drift`.

use crate::analyze::output::csv_number;
use crate::analyze::plot::{self, Line};
use robodyn::simulation::{FreePoint, TrackingPoint};
use robodyn::{JointType, Robot};
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// At most about this many points per plotted series.
const PLOT_POINTS: usize = 2000;

/// `{name}{i}_{unit}` per joint, the unit by joint type.
fn columns(h: &mut String, name: &str, types: &[JointType], revolute: &str, prismatic: &str) {
    for (i, t) in types.iter().enumerate() {
        let unit = match t {
            JointType::Revolute => revolute,
            JointType::Prismatic => prismatic,
        };
        h.push_str(&format!(",{name}{}_{unit}", i + 1));
    }
}

/// The tracking CSV header for these joint types.
pub fn tracking_header(types: &[JointType]) -> String {
    let mut h = String::from("t_s");
    columns(&mut h, "q", types, "rad", "m");
    columns(&mut h, "q_ref", types, "rad", "m");
    columns(&mut h, "error", types, "rad", "m");
    columns(&mut h, "tau", types, "Nm", "N");
    columns(&mut h, "tau_ref", types, "Nm", "N");
    h
}

/// The free-motion CSV header for these joint types.
pub fn free_header(types: &[JointType]) -> String {
    let mut h = String::from("t_s");
    columns(&mut h, "q", types, "rad", "m");
    columns(&mut h, "qd", types, "rad_s", "m_s");
    h.push_str(",kinetic_J,potential_J,total_J,drift_J");
    h
}

/// One CSV file being written.
struct Csv {
    path: PathBuf,
    writer: BufWriter<File>,
    line: String,
}

fn io_error(path: &Path, e: &std::io::Error) -> String {
    format!("{}: cannot write: {e}", path.display())
}

impl Csv {
    fn create(dir: &Path, name: &str, header: &str) -> Result<Self, String> {
        let path = dir.join(name);
        let file = File::create(&path).map_err(|e| io_error(&path, &e))?;
        let mut writer = BufWriter::with_capacity(1 << 16, file);
        writeln!(writer, "{header}").map_err(|e| io_error(&path, &e))?;
        Ok(Csv { path, writer, line: String::new() })
    }

    /// One row; an error (nothing written) if a value is not finite.
    fn row(&mut self, t: f64, values: impl Iterator<Item = f64>) -> Result<(), String> {
        self.line.clear();
        self.line.push_str(&csv_number(t));
        for v in values {
            if !v.is_finite() {
                return Err(format!("non-finite value in the time series at t = {t} s"));
            }
            self.line.push(',');
            self.line.push_str(&csv_number(v));
        }
        self.line.push('\n');
        self.writer.write_all(self.line.as_bytes()).map_err(|e| io_error(&self.path, &e))
    }

    fn finish(&mut self) -> Result<(), String> {
        self.writer.flush().map_err(|e| io_error(&self.path, &e))
    }
}

fn create_dir(dir: &Path) -> Result<(), String> {
    std::fs::create_dir_all(dir)
        .map_err(|e| format!("{}: cannot create the directory: {e}", dir.display()))
}

/// Whether step time `k` of `points` is kept for the plots.
fn kept(k: usize, points: usize) -> bool {
    let stride = points.div_ceil(PLOT_POINTS).max(1);
    k.is_multiple_of(stride) || k + 1 == points
}

/// The thinned series of one load, per kept time, per joint.
#[derive(Clone, Debug, Default)]
pub struct TrackedSeries {
    pub error: Vec<Vec<f64>>,
    pub tau: Vec<Vec<f64>>,
}

/// Writes a tracking run's CSVs and keeps the plot data.
pub struct TrackingRecorder {
    files: Vec<Csv>,
    /// step times in the run, the start included
    points: usize,
    pub t: Vec<f64>,
    pub loads: Vec<TrackedSeries>,
}

impl TrackingRecorder {
    /// Creates `dir` if needed and `{slug}.csv` per load, header written,
    /// for a run of `steps` steps.
    pub fn new(
        dir: &Path,
        slugs: &[String],
        types: &[JointType],
        steps: usize,
    ) -> Result<Self, String> {
        create_dir(dir)?;
        let header = tracking_header(types);
        let files = slugs
            .iter()
            .map(|s| Csv::create(dir, &format!("{s}.csv"), &header))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(TrackingRecorder {
            files,
            points: steps + 1,
            t: Vec::new(),
            loads: vec![TrackedSeries::default(); slugs.len()],
        })
    }

    /// The CSV files, in load order.
    pub fn paths(&self) -> Vec<PathBuf> {
        self.files.iter().map(|f| f.path.clone()).collect()
    }

    /// One step time of the run.
    pub fn point<const N: usize>(&mut self, p: &TrackingPoint<'_, N>) -> Result<(), String> {
        let keep = kept(p.index, self.points);
        if keep {
            self.t.push(p.t);
        }
        let r = p.reference;
        for ((case, csv), series) in p.cases.iter().zip(&mut self.files).zip(&mut self.loads) {
            let q = &case.state.q;
            let error = r.q - q;
            let values = q
                .iter()
                .chain(r.q.iter())
                .chain(error.iter())
                .chain(case.torque.iter())
                .chain(case.reference_torque.iter())
                .copied();
            csv.row(p.t, values)?;
            if keep {
                series.error.push(error.as_slice().to_vec());
                series.tau.push(case.torque.as_slice().to_vec());
            }
        }
        Ok(())
    }

    /// Flushes the CSVs.
    pub fn finish(&mut self) -> Result<(), String> {
        self.files.iter_mut().try_for_each(Csv::finish)
    }
}

/// Writes a free motion's CSV and keeps the plot data.
pub struct FreeRecorder {
    file: Csv,
    points: usize,
    initial_total: Option<f64>,
    pub t: Vec<f64>,
    /// kinetic, potential, total, drift per kept time
    pub energy: Vec<[f64; 4]>,
}

impl FreeRecorder {
    /// Creates `dir` if needed and `free.csv`, header written.
    pub fn new(dir: &Path, types: &[JointType], steps: usize) -> Result<Self, String> {
        create_dir(dir)?;
        Ok(FreeRecorder {
            file: Csv::create(dir, "free.csv", &free_header(types))?,
            points: steps + 1,
            initial_total: None,
            t: Vec::new(),
            energy: Vec::new(),
        })
    }

    /// The CSV file.
    pub fn path(&self) -> PathBuf {
        self.file.path.clone()
    }

    /// One step time of the motion.
    pub fn point<const N: usize>(&mut self, p: &FreePoint<'_, N>) -> Result<(), String> {
        let total = p.energy.total();
        let drift = total - *self.initial_total.get_or_insert(total);
        let energy = [p.energy.kinetic, p.energy.potential, total, drift];
        let values = p.state.q.iter().chain(p.state.qd.iter()).copied().chain(energy);
        self.file.row(p.t, values)?;
        if kept(p.index, self.points) {
            self.t.push(p.t);
            self.energy.push(energy);
        }
        Ok(())
    }

    /// Flushes the CSV.
    pub fn finish(&mut self) -> Result<(), String> {
        self.file.finish()
    }
}

/// One line per joint of `rows` (per kept time, per joint) against `t`.
fn per_joint(robot: &Robot, t: &[f64], rows: &[Vec<f64>]) -> Vec<Line> {
    robot
        .joint_names
        .iter()
        .enumerate()
        .map(|(j, name)| {
            let points = t
                .iter()
                .zip(rows)
                .map(|(t, row)| (*t, row.get(j).copied().unwrap_or(0.0)))
                .collect();
            (format!("{} {name}", j + 1), points)
        })
        .collect()
}

/// The tracking plots; returns the files.
pub fn tracking_plots(
    dir: &Path,
    robot: &Robot,
    names: &[String],
    slugs: &[String],
    recorder: &TrackingRecorder,
) -> Result<Vec<PathBuf>, String> {
    let unit = |revolute, prismatic| crate::analyze::report::joint_unit(robot, revolute, prismatic);
    let mut files = Vec::new();
    for ((name, slug), series) in names.iter().zip(slugs).zip(&recorder.loads) {
        files.extend(plot::write_lines(
            dir,
            &format!("tracking_error_{slug}"),
            &format!("{}: tracking error q_ref − q, {name}", robot.name),
            &format!("error ({})", unit("rad", "m")),
            per_joint(robot, &recorder.t, &series.error),
        )?);
        files.extend(plot::write_lines(
            dir,
            &format!("torques_{slug}"),
            &format!("{}: simulated joint torques (computed torque), {name}", robot.name),
            &format!("τ ({})", unit("N·m", "N")),
            per_joint(robot, &recorder.t, &series.tau),
        )?);
    }
    Ok(files)
}

/// The free-motion plots; returns the files.
pub fn free_plots(
    dir: &Path,
    robot: &Robot,
    recorder: &FreeRecorder,
) -> Result<Vec<PathBuf>, String> {
    let series = |k: usize| -> Vec<(f64, f64)> {
        recorder.t.iter().zip(&recorder.energy).map(|(t, e)| (*t, e[k])).collect()
    };
    let mut files = plot::write_lines(
        dir,
        "energy",
        &format!("{}: free motion, energy", robot.name),
        "energy (J)",
        vec![
            ("kinetic".to_owned(), series(0)),
            ("potential".to_owned(), series(1)),
            ("total".to_owned(), series(2)),
        ],
    )?;
    files.extend(plot::write_lines(
        dir,
        "energy_drift",
        &format!("{}: free motion, drift of kinetic + potential energy", robot.name),
        "E(t) − E(0) (J)",
        vec![("drift".to_owned(), series(3))],
    )?);
    Ok(files)
}
