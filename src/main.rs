//! The `robodyn` command line.
//!
//! - `robodyn check ROBOT.yaml`: validate a robot file and summarise it;
//! - `robodyn eval ROBOT.yaml --states STATES.json`: the generic solver on given states;
//! - `robodyn generate ROBOT.yaml [-o FILE] [--stats [--json]]`: specialised code;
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

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(name = "robodyn", version, about = "Robot dynamics from a Denavit–Hartenberg table")]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Validate a robot file; print its joints, convention and total mass.
    Check {
        /// the robot file (docs/robot-description.md)
        robot: PathBuf,
    },
    /// Evaluate the generic solver on states read from a JSON file.
    Eval {
        /// the robot file
        robot: PathBuf,
        /// `{"states": [{"q": [...], "qd": [...], "qdd": [...]}, ...]}`
        #[arg(long)]
        states: PathBuf,
    },
    /// Generate specialised Rust dynamics code for a robot.
    Generate {
        /// the robot file
        robot: PathBuf,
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
        /// let this robot fall from rest with zero torque and friction off
        #[arg(long, value_name = "ROBOT.yaml", requires = "duration")]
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
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Check { robot } => commands::check(&robot),
        Command::Eval { robot, states } => commands::eval(&robot, &states),
        Command::Generate { robot, output, stats, json } => {
            commands::generate(&robot, output.as_deref(), stats, json)
        }
        Command::Analyze { scenario, json, out } => {
            analyze::analyze(scenario.as_deref(), json, out.as_deref())
        }
        Command::Simulate { scenario, json, out, free, duration, step, start } => match free {
            Some(robot) => simulate::free(simulate::FreeArgs {
                robot: &robot,
                // clap requires --duration with --free
                duration: duration.unwrap_or(f64::NAN),
                step,
                start: start.as_deref(),
                json,
                out: out.as_deref(),
            }),
            None => simulate::simulate(scenario.as_deref(), json, out.as_deref()),
        },
    };
    match result {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(message) => {
            eprintln!("error: {message}");
            ExitCode::FAILURE
        }
    }
}
