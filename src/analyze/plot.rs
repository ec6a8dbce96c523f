//! `--out` plots, each as SVG and PNG (the seed paper's Figures 2 and 4-9):
//!
//! - `path`: the tool point's x, y, z against time (Figure 2);
//! - `joint_positions`, `joint_velocities`, `joint_accelerations`;
//! - per load, `torques_{load}`, `power_{load}`, `energy_{load}`
//!   (cumulative `∫ |τ q̇| dt`).
//!
//! Drawn with `plotters` without system fonts: text uses DejaVu Sans,
//! embedded from `fonts/DejaVuSans.ttf` (Bitstream Vera licence, DejaVu
//! changes public domain: `fonts/LICENSE-DejaVu.txt`) through `ab_glyph`.

use super::output::Series;
use super::report::joint_unit;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use robodyn::Robot;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// DejaVu Sans (fonts-dejavu-core 2.37).
const FONT: &[u8] = include_bytes!("fonts/DejaVuSans.ttf");
const FAMILY: &str = "sans-serif";
const SIZE: (u32, u32) = (1000, 600);

const COLOURS: [RGBColor; 12] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
    RGBColor(0, 0, 128),
    RGBColor(128, 0, 0),
];

fn register_font() -> Result<(), String> {
    static REGISTERED: OnceLock<bool> = OnceLock::new();
    let ok = *REGISTERED
        .get_or_init(|| plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok());
    if ok {
        Ok(())
    } else {
        Err("internal error: the embedded font could not be loaded".to_owned())
    }
}

/// What the plots show.
pub struct Plots<'a> {
    pub robot: &'a Robot,
    pub names: &'a [String],
    pub slugs: &'a [String],
    pub series: &'a Series,
    pub title: &'a str,
}

/// One chart: lines against time, and for the path a view in space.
struct Chart {
    file: String,
    title: String,
    y_label: String,
    lines: Vec<Line>,
    path3d: Option<Path3d>,
}

/// The tool path in space and where the arm's base is, world frame, m.
struct Path3d {
    points: Vec<[f64; 3]>,
    base: [f64; 3],
}

fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    if lo > hi {
        return (-1.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 1e-12 * lo.abs().max(hi.abs()).max(1e-300) {
        0.05 * span
    } else {
        0.05 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

fn draw<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, chart: &Chart) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{}: {e}", chart.file);
    area.fill(&WHITE).map_err(e)?;
    match &chart.path3d {
        Some(path) => {
            let (left, right) = area.split_horizontally(SIZE.0 * 11 / 20);
            draw_lines(&left, chart)?;
            draw_path3d(&right, chart, path)?;
        }
        None => draw_lines(area, chart)?,
    }
    area.present().map_err(e)?;
    Ok(())
}

/// Lines against time.
fn draw_lines<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{}: {e}", chart.file);
    let (t0, t1) = range(chart.lines.iter().flat_map(|(_, p)| p.iter().map(|x| x.0)));
    let (y0, y1) = range(chart.lines.iter().flat_map(|(_, p)| p.iter().map(|x| x.1)));
    let t0 = t0.max(0.0).min(t1);
    let mut c = ChartBuilder::on(area)
        .caption(&chart.title, (FAMILY, 24))
        .margin(14)
        .x_label_area_size(48)
        .y_label_area_size(80)
        .build_cartesian_2d(t0..t1, y0..y1)
        .map_err(e)?;
    c.configure_mesh()
        .x_desc("t (s)")
        .y_desc(chart.y_label.as_str())
        .label_style((FAMILY, 15))
        .axis_desc_style((FAMILY, 17))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()
        .map_err(e)?;
    for (i, (name, points)) in chart.lines.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        // earlier lines wider, so that coinciding lines stay visible
        let width = if chart.path3d.is_some() { 6 - 2 * i.min(2) as u32 } else { 2 };
        c.draw_series(LineSeries::new(points.iter().copied(), colour.stroke_width(width)))
            .map_err(e)?
            .label(name.as_str())
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 15))
        .position(SeriesLabelPosition::UpperRight)
        .draw()
        .map_err(e)?;
    Ok(())
}

/// The tool path in space (mm), with the arm's base.
fn draw_path3d<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    chart: &Chart,
    path: &Path3d,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{}: {e}", chart.file);
    let points: Vec<[f64; 3]> = path.points.iter().map(|p| p.map(|x| x * 1e3)).collect();
    let base = path.base.map(|x| x * 1e3);
    // one cube around the path and the base, so the view is not distorted
    let mut lo = base;
    let mut hi = base;
    for p in &points {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let side = (0..3).map(|k| hi[k] - lo[k]).fold(100.0f64, f64::max) * 1.15;
    let mid: Vec<f64> = (0..3).map(|k| 0.5 * (lo[k] + hi[k])).collect();
    let r = |k: usize| (mid[k] - 0.5 * side)..(mid[k] + 0.5 * side);
    // plotters' y is up: plot (x, z, y) of the world
    let mut c = ChartBuilder::on(area)
        .caption("tool path in the world (mm, z up)", (FAMILY, 20))
        .margin(10)
        .build_cartesian_3d(r(0), r(2), r(1))
        .map_err(e)?;
    c.with_projection(|mut pb| {
        pb.yaw = 0.6;
        pb.pitch = 0.35;
        pb.scale = 0.8;
        pb.into_matrix()
    });
    c.configure_axes()
        .label_style((FAMILY, 12))
        .light_grid_style(BLACK.mix(0.1))
        .max_light_lines(4)
        .draw()
        .map_err(e)?;
    let colour = COLOURS[0];
    c.draw_series(LineSeries::new(
        points.iter().map(|p| (p[0], p[2], p[1])),
        colour.stroke_width(3),
    ))
    .map_err(e)?
    .label("tool point (x, y, z)")
    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
    let marks = [
        (points.first().copied(), "start", COLOURS[2]),
        (points.last().copied(), "end", COLOURS[3]),
        (Some(base), "base", BLACK),
    ];
    for (p, label, colour) in marks {
        if let Some(p) = p {
            c.draw_series(std::iter::once(Circle::new((p[0], p[2], p[1]), 5, colour.filled())))
                .map_err(e)?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 5, colour.filled()));
        }
    }
    c.configure_series_labels()
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .label_font((FAMILY, 14))
        .position(SeriesLabelPosition::UpperLeft)
        .draw()
        .map_err(e)?;
    Ok(())
}

fn write_chart(dir: &Path, chart: &Chart) -> Result<Vec<PathBuf>, String> {
    let svg = dir.join(format!("{}.svg", chart.file));
    let png = dir.join(format!("{}.png", chart.file));
    {
        let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
        draw(&root, chart)?;
    }
    {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        draw(&root, chart)?;
    }
    for f in [&svg, &png] {
        if std::fs::metadata(f).map_or(true, |m| m.len() == 0) {
            return Err(format!("{}: the plot was not written", f.display()));
        }
    }
    Ok(vec![svg, png])
}

/// One named series of points `(t, y)`.
pub type Line = (String, Vec<(f64, f64)>);

/// Writes one chart of `lines` against time as `dir/{file}.svg` and
/// `.png` (for other commands' plots); returns the files.
pub fn write_lines(
    dir: &Path,
    file: &str,
    title: &str,
    y_label: &str,
    lines: Vec<Line>,
) -> Result<Vec<PathBuf>, String> {
    register_font()?;
    let chart = Chart {
        file: file.to_owned(),
        title: title.to_owned(),
        y_label: y_label.to_owned(),
        lines,
        path3d: None,
    };
    write_chart(dir, &chart)
}

/// Writes every plot into `dir`; returns the files.
pub fn write_all(dir: &Path, p: &Plots<'_>) -> Result<Vec<PathBuf>, String> {
    register_font()?;
    let s = p.series;
    let unit = |revolute, prismatic| joint_unit(p.robot, revolute, prismatic);
    let labels: Vec<String> =
        p.robot.joint_names.iter().enumerate().map(|(i, n)| format!("{} {n}", i + 1)).collect();
    let per_joint = |rows: &[Vec<f64>]| -> Vec<(String, Vec<(f64, f64)>)> {
        labels
            .iter()
            .enumerate()
            .map(|(j, l)| {
                let pts =
                    s.t.iter()
                        .zip(rows)
                        .map(|(t, r)| (*t, r.get(j).copied().unwrap_or(0.0)))
                        .collect();
                (l.clone(), pts)
            })
            .collect()
    };
    let mut charts = vec![
        Chart {
            file: "path".to_owned(),
            title: format!("{}: tool position", p.title),
            y_label: "position (mm)".to_owned(),
            lines: ["x", "y", "z"]
                .iter()
                .enumerate()
                .map(|(k, n)| {
                    let pts = s.t.iter().zip(&s.position).map(|(t, x)| (*t, x[k] * 1e3)).collect();
                    ((*n).to_owned(), pts)
                })
                .collect(),
            path3d: Some(Path3d { points: s.position.clone(), base: p.robot.base.xyz }),
        },
        Chart {
            file: "joint_positions".to_owned(),
            title: format!("{}: joint positions", p.title),
            y_label: format!("q ({})", unit("rad", "m")),
            lines: per_joint(&s.q),
            path3d: None,
        },
        Chart {
            file: "joint_velocities".to_owned(),
            title: format!("{}: joint velocities", p.title),
            y_label: format!("q̇ ({})", unit("rad/s", "m/s")),
            lines: per_joint(&s.qd),
            path3d: None,
        },
        Chart {
            file: "joint_accelerations".to_owned(),
            title: format!("{}: joint accelerations", p.title),
            y_label: format!("q̈ ({})", unit("rad/s²", "m/s²")),
            lines: per_joint(&s.qdd),
            path3d: None,
        },
    ];
    for ((name, slug), load) in p.names.iter().zip(p.slugs).zip(&s.loads) {
        charts.push(Chart {
            file: format!("torques_{slug}"),
            title: format!("{}: joint torques, {name}", p.title),
            y_label: format!("τ ({})", unit("N·m", "N")),
            lines: per_joint(&load.tau),
            path3d: None,
        });
        charts.push(Chart {
            file: format!("power_{slug}"),
            title: format!("{}: joint power τ q̇, {name}", p.title),
            y_label: "power (W)".to_owned(),
            lines: per_joint(&load.power),
            path3d: None,
        });
        charts.push(Chart {
            file: format!("energy_{slug}"),
            title: format!("{}: cumulative energy ∫|τ q̇| dt, {name}", p.title),
            y_label: "energy (J)".to_owned(),
            lines: per_joint(&load.energy),
            path3d: None,
        });
    }
    let mut files = Vec::new();
    for chart in &charts {
        files.extend(write_chart(dir, chart)?);
    }
    Ok(files)
}
