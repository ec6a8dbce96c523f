//! The `robodyn` command line.
//!
//! - `robodyn check ROBOT`: validate a robot file (`.yaml` or `.urdf`) and summarise it;
//! - `robodyn eval ROBOT --states STATES.json`: the generic solver on given states;
//! - `robodyn generate ROBOT [-o FILE] [--stats [--json]]`: specialised code;
//! - `robodyn convert ROBOT.yaml --to urdf [-o FILE]`: the robot as URDF;
//!
//! A URDF takes `--tip`, `--tool` and `--accept-nonphysical-inertia` (check,
//! eval, generate);
//! - `robodyn analyze [SCENARIO.yaml] [--json] [--out DIR]`: a robot along a
//!   path under loads (the seed paper's Table 2), see [`analyze`];
//! - `robodyn simulate [SCENARIO.yaml] [--json] [--out DIR]`: the scenario's
//!   path run as a simulation under computed torque, and `robodyn simulate
//!   --free ROBOT.yaml --duration T`: a free fall's energy drift, see
//!   [`simulate`];
//!
//! Every failure is one line on stderr and exit status 1 (2 for bad arguments).

mod analyze;
mod commands;
mod simulate;

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::io::{ErrorKind, Write};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "robodyn", version, about = "Robot dynamics from a Denavit–Hartenberg table")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// How a URDF becomes a chain (refused with a YAML file).
#[derive(Args, Clone, Debug, Default)]
struct UrdfArgs {
    /// URDF: the link that ends the chain (needed when the movable joints branch)
    #[arg(long, value_name = "LINK")]
    tip: Option<String>,
    /// URDF: the tool link, rigidly attached to the tip (default: the tip)
    #[arg(long, value_name = "LINK")]
    tool: Option<String>,
    /// URDF: accept inertias that are not physically possible, with a warning
    #[arg(long)]
    accept_nonphysical_inertia: bool,
}

impl UrdfArgs {
    fn options(&self) -> robodyn::loader::urdf::UrdfOptions {
        robodyn::loader::urdf::UrdfOptions {
            tip: self.tip.clone(),
            tool: self.tool.clone(),
            gravity: None,
            accept_nonphysical_inertia: self.accept_nonphysical_inertia,
        }
    }
}

/// Formats `convert` writes.
#[derive(ValueEnum, Clone, Copy, Debug)]
enum Format {
    Urdf,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a robot file (.yaml or .urdf); print its joints, total mass
    /// and, for a URDF, the chain, the locked joints and warnings.
    Check {
        /// the robot file (docs/robot-description.md: YAML or URDF)
        robot: PathBuf,
        #[command(flatten)]
        urdf: UrdfArgs,
    },
    /// Evaluate the generic solver on states read from a JSON file.
    Eval {
        /// the robot file (.yaml or .urdf)
        robot: PathBuf,
        /// `{"states": [{"q": [...], "qd": [...], "qdd": [...]}, ...]}`, each state
        /// optionally with `"applied_tau": [...]` (then its forward dynamics)
        #[arg(long)]
        states: PathBuf,
        #[command(flatten)]
        urdf: UrdfArgs,
    },
    /// Write a robot file in another format (a YAML robot as URDF).
    Convert {
        /// the robot file
        robot: PathBuf,
        /// the format to write
        #[arg(long, value_enum)]
        to: Format,
        /// write here instead of stdout
        #[arg(short, long)]
        output: Option<PathBuf>,
    },
    /// Generate specialised Rust dynamics code for a robot.
    Generate {
        /// the robot file (.yaml or .urdf)
        robot: PathBuf,
        #[command(flatten)]
        urdf: UrdfArgs,
        /// write the code here instead of stdout
        #[arg(short, long)]
        output: Option<PathBuf>,
        /// print operation counts per function instead of code
        #[arg(long)]
        stats: bool,
        /// with --stats: as JSON
        #[arg(long, requires = "stats")]
        json: bool,
    },
    /// Run a scenario (robot, path, profile, loads): per-joint peak velocity,
    /// acceleration, torque, RMS torque, power and energy, as the seed paper's
    /// Table 2. Without SCENARIO, the paper's own (bundled).
    #[command(after_help = "Scenario format: docs/scenario.md")]
    Analyze {
        /// the scenario file (default: the bundled scenarios/seed_paper.yaml)
        scenario: Option<PathBuf>,
        /// print the results as JSON
        #[arg(long)]
        json: bool,
        /// write the time series (CSV, one file per load) and plots (SVG, PNG) here
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
    },
    /// Run a scenario's path as a simulation: the robot, driven by a
    /// computed-torque controller, integrated with RK4 under each load;
    /// per-joint tracking error and the torques beside analyze's. With
    /// --free, let a robot fall with zero torque and report the energy drift.
    #[command(after_help = "Scenario format, `simulation` section: docs/scenario.md")]
    Simulate {
        /// the scenario file (default: the bundled scenarios/seed_paper.yaml)
        #[arg(conflicts_with = "free")]
        scenario: Option<PathBuf>,
        /// print the results as JSON
        #[arg(long)]
        json: bool,
        /// write the time series (CSV) and plots (SVG, PNG) here
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// let this robot (.yaml or .urdf) fall from rest with zero torque and
        /// friction off
        #[arg(long, value_name = "ROBOT", requires = "duration")]
        free: Option<PathBuf>,
        /// with --free: how long, s
        #[arg(long, value_name = "T", requires = "free", allow_hyphen_values = true)]
        duration: Option<f64>,
        /// with --free: the fixed RK4 step, s (default 0.001)
        #[arg(long, value_name = "H", requires = "free", allow_hyphen_values = true)]
        step: Option<f64>,
        /// with --free: the start configuration, one value per joint, rad or m
        /// (default all 0)
        #[arg(
            long,
            value_name = "Q1,Q2,...",
            requires = "free",
            value_delimiter = ',',
            allow_hyphen_values = true
        )]
        start: Option<Vec<f64>>,
        /// with --free: how a URDF becomes a chain
        #[command(flatten)]
        urdf: UrdfArgs,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check { robot, urdf } => commands::check(&robot, &urdf.options()),
        Command::Eval { robot, states, urdf } => commands::eval(&robot, &states, &urdf.options()),
        Command::Convert { robot, to: Format::Urdf, output } => {
            commands::convert_to_urdf(&robot, output.as_deref())
        }
        Command::Generate { robot, output, stats, json, urdf } => {
            commands::generate(&robot, output.as_deref(), stats, json, &urdf.options())
        }
        Command::Analyze { scenario, json, out } => {
            analyze::analyze(scenario.as_deref(), json, out.as_deref())
        }
        Command::Simulate { scenario, json, out, free, duration, step, start, urdf } => {
            match free {
                Some(robot) => simulate::free(simulate::FreeArgs {
                    robot: &robot,
                    // clap requires --duration with --free
                    duration: duration.unwrap_or(f64::NAN),
                    step,
                    start: start.as_deref(),
                    json,
                    out: out.as_deref(),
                    urdf: &urdf.options(),
                }),
                // (clap's `requires = "free"` is not enforced beside a scenario.)
                None if duration.is_some()
                    || step.is_some()
                    || start.is_some()
                    || urdf.tip.is_some()
                    || urdf.tool.is_some()
                    || urdf.accept_nonphysical_inertia =>
                {
                    Err("--duration, --step, --start and the URDF options apply to `simulate \
                     --free ROBOT` only; a scenario's simulation takes them from the scenario"
                        .to_string())
                }
                None => simulate::simulate(scenario.as_deref(), json, out.as_deref()),
            }
        }
    };
    match result {
        Ok(text) => match std::io::stdout().lock().write_all(text.as_bytes()) {
            // The reader stopped early (`robodyn generate ... | head`): what
            // it read is what it asked for.
            Err(e) if e.kind() != ErrorKind::BrokenPipe => {
                report(&format!("cannot write the output: {e}"));
                ExitCode::FAILURE
            }
            _ => ExitCode::SUCCESS,
        },
        Err(message) => {
            report(&message);
            ExitCode::FAILURE
        }
    }
}

/// `error: MESSAGE` on stderr; if stderr itself cannot be written there is
/// nowhere left to say so, and the exit code still tells.
fn report(message: &str) {
    let _ = writeln!(std::io::stderr().lock(), "error: {message}");
}
