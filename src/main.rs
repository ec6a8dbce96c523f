//! The `robodyn` command line.
//!
//! - `robodyn check ROBOT.yaml`: validate a robot file and summarise it;
//! - `robodyn eval ROBOT.yaml --states STATES.json`: the generic solver on given states;
//! - `robodyn generate ROBOT.yaml [-o FILE] [--stats [--json]]`: specialised code;
//! - `robodyn analyze [SCENARIO.yaml] [--json] [--out DIR]`: a robot along a
//!   path under loads (the seed paper's Table 2), see [`analyze`];
//!
//! Every failure is one line on stderr and exit status 1 (2 for bad arguments).

mod analyze;
mod commands;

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
        /// `{"states": [{"q": [...], "qd": [...], "qdd": [...]}, ...]}`, each state
        /// optionally with `"applied_tau": [...]` (then its forward dynamics)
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
