//! `trackride simulate [SCENARIO]`: run, write `timeseries.csv` (or `timeseries.parquet`) and
//! `summary.json`, print the Table-2 style summary.

use crate::charts::{self, ChartChannels, SpeedPitch};
use crate::json_output;
use crate::progress::RunProgress;
use crate::run_dir::RunDir;
use crate::timeseries::{SeriesFormat, Timeseries};
use anyhow::{Result, anyhow};
use std::path::PathBuf;
use trackride_core::units::M_S_PER_KMH;
use trackride_frontend::loading::{self, DEFAULT_SCENARIO};
use trackride_frontend::{Ready, RunOverrides, SummaryDocument};
use trackride_scenario::{ModelKind, SeriesLayout};
use trackride_terrain::spec::EnvelopeKind;

#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML); default: the paper's case A as its Table 2 reports it
    /// (examples/paper-calibrated-case-a.toml, built in).
    scenario: Option<PathBuf>,
    /// Output directory, replaced whole by the run [default: out/<scenario name>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the summary as JSON.
    #[arg(long)]
    json: bool,
    /// Drive over a measured profile (CSV: distance_m,left_m,right_m) instead of the scenario's terrain.
    #[arg(long, value_name = "CSV")]
    terrain_file: Option<PathBuf>,
    /// Wheel enveloping, overriding the scenario's (default parameters of that kind).
    #[arg(long, value_enum, value_name = "KIND")]
    envelope: Option<EnvelopeArg>,
    /// Simulated time, s, overriding the scenario's.
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Speed, km/h, overriding the scenario's.
    #[arg(long, value_name = "V")]
    speed_kmh: Option<f64>,
    /// Terrain seed, overriding the scenario's.
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// Also draw the charts (PNG and SVG): time histories, PSDs, the FDP chart.
    #[arg(long)]
    plots: bool,
    /// Equations of motion, overriding the scenario's `model`.
    #[arg(long, value_enum)]
    model: Option<ModelArg>,
    /// Also write report.html (with terrain.csv): a self-contained page of the run.
    #[arg(long)]
    report: bool,
    /// Put a row of units under the header of timeseries.csv.
    #[arg(long)]
    units_row: bool,
    /// File format of the time series: timeseries.csv, or timeseries.parquet (the same
    /// columns as full f64 values, units in the file's metadata; docs/OUTPUTS.md).
    #[arg(long, value_enum, default_value = "csv", value_name = "FORMAT")]
    format: FormatArg,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum FormatArg {
    Csv,
    Parquet,
}

impl Args {
    /// The overriding flags.
    fn overrides(&self) -> RunOverrides {
        RunOverrides {
            terrain_file: self.terrain_file.clone(),
            envelope: self.envelope.map(|e| match e {
                EnvelopeArg::None => EnvelopeKind::None,
                EnvelopeArg::MovingAverage => EnvelopeKind::MovingAverage,
                EnvelopeArg::Disc => EnvelopeKind::Disc,
            }),
            duration_s: self.duration,
            speed_kmh: self.speed_kmh,
            seed: self.seed,
            model: self.model.map(ModelArg::kind),
        }
    }
}

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum ModelArg {
    /// The paper's equations (MODEL.md §4).
    Paper,
    /// The independent Lagrangian multibody reference (docs/MULTIBODY.md).
    Multibody,
}

impl ModelArg {
    pub fn kind(self) -> ModelKind {
        match self {
            ModelArg::Paper => ModelKind::Paper,
            ModelArg::Multibody => ModelKind::Multibody,
        }
    }
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum EnvelopeArg {
    None,
    MovingAverage,
    Disc,
}

pub fn run(a: Args) -> Result<()> {
    let format = match a.format {
        FormatArg::Csv => SeriesFormat::Csv {
            units_row: a.units_row,
        },
        FormatArg::Parquet if a.units_row => {
            return Err(anyhow!(
                "--units-row: a row of the CSV file; timeseries.parquet carries its units in its metadata"
            ));
        }
        FormatArg::Parquet if a.report => {
            return Err(anyhow!(
                "--report: the report reads timeseries.csv; give it with --format csv"
            ));
        }
        FormatArg::Parquet => SeriesFormat::Parquet,
    };
    let scenario_path = a
        .scenario
        .clone()
        .unwrap_or_else(|| PathBuf::from(DEFAULT_SCENARIO));
    let loaded = loading::scenario(&scenario_path)?;
    let ready = Ready::load(
        &scenario_path,
        loaded,
        &a.overrides(),
        "the command line's settings",
    )?;
    let name = ready.name.clone();
    let out_path = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&name));
    // the comfort analysis' FFT plans, made on the idle second core while the terrain is
    // generated (planning costs about as much as the analysis)
    let n = ready.comfort_samples();
    let fs_hz = ready.loaded.scenario.output_rate_hz;
    let planning = std::thread::Builder::new()
        .name("fft plans".into())
        .spawn(move || trackride_comfort::report::prepare(n, fs_hz));
    let sim = ready.build()?;
    let (run, l) = (&sim.run, &sim.loaded);
    let sc = &run.scenario;
    let stats_from = run.statistics_from_s;
    let out = RunDir::create(&out_path)?;
    let varies = !run.speed.is_constant();
    let series =
        SeriesLayout::with_control(&run.prepared().vehicle, run.vehicle.controller.as_ref())
            .with_speed(varies);
    let mut csv = Timeseries::create(out.create_file(format.file_name())?, series, format)?;
    let mut channels = ChartChannels::default();
    let mut speed_pitch = SpeedPitch::default();
    let mut progress = RunProgress::new(sc.duration_s);
    let result = {
        let charts = (
            a.plots.then_some(&mut channels),
            (a.plots && varies).then_some(&mut speed_pitch),
        );
        let mut observers = (&mut progress, (&mut csv, charts));
        sim.integrate(&mut observers)
    };
    progress.finish();
    let finished = result?;
    if let Ok(planning) = planning {
        let _ = planning.join(); // on failure the analysis plans for itself
    }
    // while the writer thread finishes timeseries.csv; a record too short for the comfort
    // analysis still gives the Table-2 summary
    let assessed = finished.assess();
    csv.commit()?;
    let SummaryDocument {
        value: report,
        warnings,
        control,
    } = sim.document(&assessed)?;
    let (summary, comfort, stats) = (
        &assessed.output.summary,
        &assessed.output.comfort,
        &assessed.output.stats,
    );
    let (run_s, realtime_factor, terrain_s) = (
        assessed.run_s,
        sc.duration_s / assessed.run_s,
        sim.terrain_s,
    );
    let method = sc.integrator.name();
    let text = json_output::pretty(&report, &out.shown("summary.json"))?;
    let charts = if a.plots {
        let mut files = charts::write(out.path(), &name, &channels, sc.output_rate_hz, stats_from)?;
        if varies {
            files.extend(charts::write_speed_pitch(out.path(), &name, &speed_pitch)?);
        }
        files
    } else {
        Vec::new()
    };
    out.write("summary.json", text.as_bytes())?;
    if a.report {
        let terrain = out.create_file("terrain.csv")?;
        crate::run_files::write_terrain_csv(terrain, &run.profiles)?;
        super::report::write_run_report_with_summary(out.path(), &out_path, &report, None)?;
    }
    out.commit()?;
    for w in &warnings {
        eprintln!("warning: {w}");
    }

    if a.json {
        println!("{text}");
        return Ok(());
    }
    let s = summary;
    let speed = if varies {
        let p = &run.speed;
        format!(
            "speed profile {:.1} → {:.1} km/h (|a_x| up to {:.2} m/s²)",
            p.initial_speed_m_s() / M_S_PER_KMH,
            p.speed_at(sc.duration_s) / M_S_PER_KMH,
            p.max_abs_acc_m_s2()
        )
    } else {
        format!("{:.1} km/h", sc.speed_m_s / M_S_PER_KMH)
    };
    println!(
        "{name}: {}, {speed}, {:.1} s simulated (statistics from {:.2} s, after the {} m fade-in)",
        if l.vehicle.name.is_empty() {
            l.vehicle_path.display().to_string()
        } else {
            l.vehicle.name.clone()
        },
        sc.duration_s,
        stats_from,
        sc.terrain.ramp_m
    );
    if let Some(how) = report["terrain"]["measured"].as_str() {
        println!("terrain: measured profile, {how}");
    }
    println!();
    println!("                                      peak          RMS");
    println!(
        "  driver vertical acceleration  {:>8.3} g  {:>9.3} g",
        s.driver_acc_peak_g, s.driver_acc_rms_g
    );
    println!(
        "  pitch acceleration            {:>8.3}    {:>9.3}    rad/s²",
        s.pitch_acc_peak, s.pitch_acc_rms
    );
    println!(
        "  roll acceleration             {:>8.3}    {:>9.3}    rad/s²",
        s.roll_acc_peak, s.roll_acc_rms
    );
    println!(
        "  bounce displacement at CG     {:>8.1}    {:>9.1}    mm",
        s.bounce_peak_m * 1e3,
        s.bounce_rms_m * 1e3
    );
    println!();
    if let Some(c) = &control {
        println!(
            "  control: {} at {} station{}",
            c.law,
            c.stations.len(),
            if c.stations.len() == 1 { "" } else { "s" }
        );
        if !c.ignored_keys.is_empty() {
            println!(
                "    not used by {}: control.{}",
                c.law,
                c.ignored_keys.join(", control.")
            );
        }
        println!(
            "    dampers dissipate {:.0} W mean, {:.0} W RMS, {:.0} W peak",
            s.damper_power_mean_w, s.damper_power_rms_w, s.damper_power_peak_w
        );
        if c.force_max_n > 0.0 {
            println!(
                "    actuators deliver {:.0} W mean, {:.0} W RMS, {:.0} W peak",
                s.actuator_power_mean_w, s.actuator_power_rms_w, s.actuator_power_peak_w
            );
        }
        let bump: u64 = s.stations.iter().map(|c| c.bump_stop_count).sum();
        println!(
            "    bump-stop contacts {bump}; dynamic pad load RMS up to {:.0} % of the static load",
            100.0 * s.dynamic_load_rms_ratio_max
        );
        if let Some(lqr) = &c.lqr {
            println!("    LQR closed-loop hull modes (linear model; open loop in brackets):");
            for m in lqr
                .closed_loop_modes
                .iter()
                .filter(|m| m.label.starts_with("hull"))
            {
                let open = lqr.open_loop_modes.iter().find(|o| o.label == m.label);
                match open {
                    Some(o) => println!(
                        "      {:<14} {:.3} Hz ζ {:.3}  ({:.3} Hz ζ {:.3})",
                        m.label, m.frequency_hz, m.damping_ratio, o.frequency_hz, o.damping_ratio
                    ),
                    None => println!(
                        "      {:<14} {:.3} Hz ζ {:.3}",
                        m.label, m.frequency_hz, m.damping_ratio
                    ),
                }
            }
        }
        println!();
    }
    let any = s
        .stations
        .iter()
        .any(|c| c.rebound_stop_count + c.bump_stop_count + c.lift_off_count > 0);
    if any {
        println!("  contacts (count, share of time)  rebound stop     bump stop      lift-off");
        for c in &s.stations {
            if c.rebound_stop_count + c.bump_stop_count + c.lift_off_count == 0 {
                continue;
            }
            println!(
                "    {:<4} {:>26} {:>13} {:>13}",
                c.station,
                format!(
                    "{} {:.1} %",
                    c.rebound_stop_count,
                    c.rebound_stop_share * 100.0
                ),
                format!("{} {:.1} %", c.bump_stop_count, c.bump_stop_share * 100.0),
                format!("{} {:.1} %", c.lift_off_count, c.lift_off_share * 100.0),
            );
        }
    } else {
        println!("  contacts: no stop contact and no lift-off at any station");
    }
    println!();
    match &comfort {
        Ok(c) => {
            println!("  ride comfort of the driver's vertical acceleration:");
            for line in c.to_text().lines() {
                println!("    {line}");
            }
        }
        Err(e) => println!("  ride comfort: not computed ({e})"),
    }
    println!();
    println!(
        "  speed: {:.1} s in {:.1} ms = {:.0}x real time ({method}, {} steps, {} evaluations; terrain {:.1} ms)",
        sc.duration_s,
        run_s * 1e3,
        realtime_factor,
        stats.integrator.steps,
        stats.integrator.rhs_evaluations,
        terrain_s * 1e3
    );
    println!(
        "  wrote {}/{}, summary.json{}",
        out_path.display(),
        format.file_name(),
        if a.report {
            ", terrain.csv and report.html"
        } else {
            ""
        }
    );
    if !charts.is_empty() {
        println!(
            "  charts: {}",
            charts
                .iter()
                .map(|p| p.file_name().unwrap_or_default().to_string_lossy())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    Ok(())
}
