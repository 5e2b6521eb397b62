//! `trackride`: the command line over the trackride libraries. Parses arguments, reads and
//! writes files, prints reports; all physics lives in the library crates.

// Every command prints through `stdout`, so that a reader closing the pipe early ends the
// printing and not the command (these shadow the standard macros in the whole crate).
macro_rules! print {
    ($($arg:tt)*) => { $crate::stdout::print(format_args!($($arg)*)) };
}
macro_rules! println {
    () => { $crate::stdout::print(format_args!("\n")) };
    ($($arg:tt)*) => { $crate::stdout::println(format_args!($($arg)*)) };
}
macro_rules! eprintln {
    ($($arg:tt)*) => { $crate::stdout::eprint(format_args!($($arg)*), true) };
}

mod charts;
mod column_units;
mod commands;
mod decimal;
mod files;
mod interrupt;
mod json_output;
mod peer_case;
mod progress;
mod run_dir;
mod run_files;
mod run_summary;
mod stdout;
mod timeseries;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "trackride",
    version,
    about = "Ride dynamics of tracked vehicles: the 17-DOF trailing-arm hydro-gas model, terrain, ride comfort"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario and write time histories and a summary (default: the paper's case A, calibrated road).
    Simulate(commands::simulate::Args),
    /// Static equilibrium of a vehicle on flat ground: per-station table and hull attitude.
    Static {
        /// Vehicle file (TOML).
        vehicle: PathBuf,
        /// Print JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
    /// Generate a scenario's terrain, write the raw and enveloped profiles, report their statistics.
    Terrain(commands::terrain::Args),
    /// Ride comfort of a measured or simulated acceleration in a CSV file: vertical, or pitch, roll, yaw.
    Comfort(commands::comfort::Args),
    /// Draw the charts of a simulation from its timeseries.csv.
    Plot(commands::plot::Args),
    /// Run a parametric study (parameters by their path in the scenario or vehicle file), resumable; or one shard of it.
    Sweep(commands::sweep::Args),
    /// Join the finished shards of a study (sweep --shard i/N) into the files of an unsharded sweep.
    Merge(commands::merge::Args),
    /// Passive against control laws over speeds, road classes and seeds; optional tuning of a law's gains.
    ControlStudy(commands::control_study::Args),
    /// The paper's Table 2 and Figs. 3-8 for both pressure cases, default and calibrated files.
    Paper(commands::paper::Args),
    /// Fit parameters within bounds to target metrics (least squares on log ratios, Nelder-Mead).
    Calibrate(commands::calibrate::Args),
    /// NRMM ride-limited speeds: 6 W absorbed power by course RMS, 2.5 g by half-round height.
    RideLimit(commands::ride_limit::Args),
    /// Linear modes about static equilibrium (damped and undamped, labelled) and the driver's transmissibility.
    Modes(commands::modes::Args),
    /// Compare the paper formulation with the independent multibody (Lagrange) formulation on a scenario.
    Validate(commands::validate::Args),
    /// Time the model (the calibrated case A by default) against the naive baseline; accuracy-cost curve, sweep scaling.
    Bench(commands::bench::Args),
    /// Write the self-contained report.html of a run's or a study's output directory.
    Report(commands::report::Args),
    /// Write a scenario as an FMI 3.0 co-simulation FMU (inputs: speed, optionally the ground under each wheel).
    Fmu(commands::fmu::Args),
}

fn main() -> ExitCode {
    // Every error, argument errors included, exits with status 1 (README); help and version
    // are not errors.
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::FAILURE
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    interrupt::install();
    let result = match cli.command {
        Command::Simulate(a) => commands::simulate::run(a),
        Command::Static { vehicle, json } => commands::statics::run(&vehicle, json),
        Command::Terrain(a) => commands::terrain::run(a),
        Command::Comfort(a) => commands::comfort::run(a),
        Command::Plot(a) => commands::plot::run(a),
        Command::Sweep(a) => commands::sweep::run(a),
        Command::Merge(a) => commands::merge::run(a),
        Command::ControlStudy(a) => commands::control_study::run(a),
        Command::Paper(a) => commands::paper::run(a),
        Command::Calibrate(a) => commands::calibrate::run(a),
        Command::RideLimit(a) => commands::ride_limit::run(a),
        Command::Modes(a) => commands::modes::run(a),
        Command::Validate(a) => commands::validate::run(a),
        Command::Bench(a) => commands::bench::run(a),
        Command::Report(a) => commands::report::run(a),
        Command::Fmu(a) => commands::fmu::run(a),
    };
    let printed = stdout::finish();
    match (result, printed) {
        (Ok(()), None) => ExitCode::SUCCESS,
        (Ok(()), Some(e)) => {
            eprintln!("error: cannot write to standard output: {e}");
            ExitCode::FAILURE
        }
        (Err(e), _) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}
