//! `trackride bench [SCENARIO]`: how fast the model runs. For a scenario (default: the
//! paper's case A on the calibrated road, at its settings) it times terrain generation, integration,
//! timeseries writing and post-processing, the median of several runs on one thread, and the
//! same for the naive baseline (dense LU with allocation per evaluation). `--accuracy`
//! compares the Table-2 RMS values with a tenfold tighter tolerance; `--curve` prints the
//! accuracy-versus-cost table; `--sweep N` runs N cases on one and on all cores; `--peer`
//! compares with the SciPy peer in `bench/peer` at equal accuracy (`peer`).

mod peer;

use crate::run_dir::OutputFile;
use crate::timeseries::{SeriesFormat, Timeseries};
use anyhow::{Result, anyhow};
use serde_json::json;
use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;
use trackride_core::IntegratorChoice;
use trackride_core::integrate::{AdaptiveMethod, AdaptiveParameters};
use trackride_core::{Prepared, RunParameters, RunStats, Summary, SummaryBuilder, simulate};
use trackride_frontend::loading::{self, DEFAULT_SCENARIO, Loaded};
use trackride_scenario::{IntegratorSpec, SeriesLayout};
use trackride_terrain::{Profile, TerrainProfiles};

#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML); default: the paper's case A on the calibrated road (built in).
    scenario: Option<PathBuf>,
    /// Simulated time per run, s, overriding the scenario's.
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Timed runs of each variant; the report shows medians.
    #[arg(long, default_value_t = 5, value_name = "N")]
    repeats: usize,
    /// The scenario's adaptive method (or `--method`; from an RK4 scenario, the default
    /// tsit5) with rtol = TOL, atol = TOL/10.
    #[arg(long, value_name = "TOL", conflicts_with = "rk4_step")]
    tolerance: Option<f64>,
    /// This adaptive pair instead of the scenario's, with the scenario's settings (from an RK4
    /// scenario: the default tolerances).
    #[arg(long, value_name = "METHOD", conflicts_with = "rk4_step")]
    method: Option<Method>,
    /// Fixed-step RK4 with this step, s, instead of the scenario's integrator.
    #[arg(long, value_name = "S")]
    rk4_step: Option<f64>,
    /// Terrain seed, overriding the scenario's.
    #[arg(long, value_name = "N")]
    seed: Option<u64>,
    /// Skip the naive baseline.
    #[arg(long)]
    no_baseline: bool,
    /// Also compare the Table-2 RMS values with the same method at a tenfold tighter tolerance
    /// (an RK4 run with Dopri5 at 1e-7).
    #[arg(long)]
    accuracy: bool,
    /// Print the accuracy-versus-cost table (RK4 steps, Dopri5 and Tsit5 tolerances, against
    /// Dopri5 at 1e-9) instead.
    #[arg(long, conflicts_with = "sweep")]
    curve: bool,
    /// Run N cases (seeds 1..=N, no files written) on one thread and on `--threads`.
    #[arg(long, value_name = "N")]
    sweep: Option<usize>,
    /// Threads for the sweep [default: the available cores].
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
    /// Report the peak memory of each phase instead (terrain, integration with the CSV
    /// writer, the comfort analysis of the kept driver channel).
    #[arg(long, conflicts_with_all = ["sweep", "curve"])]
    memory: bool,
    /// Compare with the SciPy peer (bench/peer) instead: each side at the loosest tolerance
    /// that keeps the driver's acceleration within 0.5 % and 0.1 % (largest pointwise
    /// difference over the RMS) of a converged reference, and the ratio of their times.
    #[arg(long, conflicts_with_all = ["sweep", "curve", "memory"])]
    peer: bool,
    /// Python interpreter with numpy and SciPy for `--peer`.
    #[arg(long, value_name = "PATH", default_value = "python3")]
    python: PathBuf,
    /// Directory of the peer's peer.py [default: bench/peer].
    #[arg(long, value_name = "DIR")]
    peer_dir: Option<PathBuf>,
    /// The peer's solve_ivp method.
    #[arg(long, value_enum, default_value = "rk45", value_name = "METHOD")]
    peer_method: PeerMethod,
    /// Print JSON.
    #[arg(long)]
    json: bool,
}

/// The peer's `solve_ivp` methods.
#[derive(Clone, Copy, clap::ValueEnum)]
enum PeerMethod {
    Rk45,
    Dop853,
}

/// The time series as `simulate` writes it by default.
const CSV: SeriesFormat = SeriesFormat::Csv { units_row: false };

fn positive(flag: &str, x: f64) -> Result<f64> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(anyhow!("{flag}: must be a positive number, got {x}"))
    }
}

/// An adaptive pair, as named on the command line.
#[derive(Clone, Copy, clap::ValueEnum)]
enum Method {
    Dopri5,
    Tsit5,
}

impl From<Method> for AdaptiveMethod {
    fn from(m: Method) -> Self {
        match m {
            Method::Dopri5 => AdaptiveMethod::Dopri5,
            Method::Tsit5 => AdaptiveMethod::Tsit5,
        }
    }
}

/// `method` at rtol = `tol` and atol = `tol`/10 (the ratio of the scenario defaults), keeping
/// `base`'s limit on steps across contacts when it is adaptive.
fn adaptive(
    method: AdaptiveMethod,
    base: &IntegratorChoice,
    tol: f64,
    max_step_s: f64,
) -> IntegratorChoice {
    let event_step_s = match base {
        IntegratorChoice::Adaptive { parameters, .. } => parameters.event_step_s,
        IntegratorChoice::Rk4 { .. } => f64::INFINITY,
    };
    IntegratorChoice::Adaptive {
        method,
        parameters: AdaptiveParameters {
            rtol: tol,
            atol: tol / 10.0,
            max_step_s,
            event_step_s,
            ..AdaptiveParameters::default()
        },
    }
}

/// The scenario files' default adaptive method and settings.
fn default_adaptive() -> (AdaptiveMethod, AdaptiveParameters) {
    match IntegratorSpec::default().validate() {
        Ok(IntegratorChoice::Adaptive { method, parameters }) => (method, parameters),
        _ => unreachable!("the default integrator is adaptive with valid settings"),
    }
}

/// A tolerance in the fewest digits that name it (1e-5, not 1.0000000000000002e-5).
fn short(x: f64) -> String {
    (0..6)
        .map(|d| format!("{x:.d$e}"))
        .find(|t| t.parse::<f64>().is_ok_and(|y| (y / x - 1.0).abs() < 1e-9))
        .unwrap_or_else(|| format!("{x:e}"))
}

fn describe(i: &IntegratorChoice) -> String {
    match i {
        IntegratorChoice::Rk4 { step_s } => format!("rk4 step {} ms", step_s * 1e3),
        IntegratorChoice::Adaptive { parameters: p, .. } => {
            let events = if p.event_step_s.is_finite() {
                format!(", {} ms across contacts", p.event_step_s * 1e3)
            } else {
                String::new()
            };
            format!(
                "{} rtol {} atol {} max step {} ms{events}",
                i.name(),
                short(p.rtol),
                short(p.atol),
                p.max_step_s * 1e3
            )
        }
    }
}

/// A scenario ready to time.
struct Case {
    name: String,
    loaded: Loaded,
    prepared: Prepared,
    params: RunParameters,
    stats_from_s: f64,
}

impl Case {
    fn terrain(&self, seed: u64) -> Result<TerrainProfiles> {
        let mut t = self.loaded.scenario.terrain.clone();
        t.seed = seed;
        let length = self
            .prepared
            .terrain_length_m(self.params.speed_m_s, self.params.duration_s);
        t.build(length, self.loaded.measured.as_ref())
            .map_err(|e| anyhow!("terrain: {e}"))
    }
    fn seed(&self) -> u64 {
        self.loaded.scenario.terrain.seed
    }
    /// One run with the online statistics; `naive` selects the baseline equations.
    fn run(
        &self,
        road: &Profile,
        params: &RunParameters,
        naive: bool,
    ) -> Result<(SummaryBuilder, RunStats)> {
        let g = self.prepared.vehicle.gravity_m_s2;
        let mut b = SummaryBuilder::new(self.stats_from_s, g, self.prepared.vehicle.layout);
        let p = &self.prepared;
        let stats = if naive {
            simulate::run_naive(&p.model, &p.path, road, params, &mut b)
        } else {
            p.run(road, params, &mut b)
        }
        .map_err(|e| anyhow!("simulation failed {e}"))?;
        Ok((b, stats))
    }
}

/// Medians of one variant's timed runs, s.
#[derive(Default)]
struct Timing {
    terrain_s: f64,
    integration_s: f64,
    csv_s: Option<f64>,
    parquet_s: Option<f64>,
    post_s: f64,
    stats: Option<RunStats>,
    summary: Option<Summary>,
}

pub(crate) fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

fn time_variant(case: &Case, repeats: usize, naive: bool, with_csv: bool) -> Result<Timing> {
    let (mut terrain, mut integ, mut post) = (vec![], vec![], vec![]);
    let (mut csv, mut parquet) = (vec![], vec![]);
    let mut out = Timing::default();
    let tmp = std::env::temp_dir().join(format!("trackride-bench-{}", std::process::id()));
    for _ in 0..repeats {
        let t0 = Instant::now();
        let profiles = case.terrain(case.seed())?;
        terrain.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let (builder, stats) = case.run(&profiles.enveloped, &case.params, naive)?;
        integ.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let summary = builder.finish();
        let acc = builder.into_driver_acc();
        // a record too short for the comfort analysis still times the summary
        let _ = trackride_comfort::report::vertical_comfort(&acc, case.params.output_rate_hz);
        post.push(t0.elapsed().as_secs_f64());
        if with_csv {
            for (format, times) in [(CSV, &mut csv), (SeriesFormat::Parquet, &mut parquet)] {
                let layout = SeriesLayout::new(&case.prepared.vehicle);
                let mut w = Timeseries::create(OutputFile::create(&tmp)?, layout, format)?;
                let t0 = Instant::now();
                case.prepared
                    .run(&profiles.enveloped, &case.params, &mut w)
                    .map_err(|e| anyhow!("simulation failed {e}"))?;
                w.commit()?;
                times.push(t0.elapsed().as_secs_f64());
            }
        }
        out.stats = Some(stats);
        out.summary = Some(summary);
    }
    let _ = std::fs::remove_file(&tmp);
    out.terrain_s = median(terrain);
    out.integration_s = median(integ);
    out.post_s = median(post);
    if with_csv {
        // the CSV pass integrates too: its writing cost is the difference
        out.csv_s = Some((median(csv) - out.integration_s).max(0.0));
        out.parquet_s = Some((median(parquet) - out.integration_s).max(0.0));
    }
    Ok(out)
}

/// Relative differences of the Table-2 RMS values (driver, pitch, roll) from a reference.
fn rms_errors(s: &Summary, r: &Summary) -> [f64; 3] {
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs().max(f64::MIN_POSITIVE);
    [
        rel(s.driver_acc_rms_g, r.driver_acc_rms_g),
        rel(s.pitch_acc_rms, r.pitch_acc_rms),
        rel(s.roll_acc_rms, r.roll_acc_rms),
    ]
}

fn peak_rss_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// Run `f` and return the peak resident memory while it ran, KiB (Linux: the peak is reset
/// through /proc/self/clear_refs first; None where that is unavailable).
fn phase_peak<T>(f: impl FnOnce() -> Result<T>) -> Result<(T, Option<u64>)> {
    let reset = std::fs::write("/proc/self/clear_refs", "5").is_ok();
    let out = f()?;
    Ok((out, if reset { peak_rss_kib() } else { None }))
}

/// Peak memory per phase: terrain, integration streaming timeseries.csv with statistics
/// only, and the comfort analysis (which needs the driver's channel in memory).
fn memory(case: &Case, a: &Args) -> Result<()> {
    let tmp = std::env::temp_dir().join(format!("trackride-bench-mem-{}.csv", std::process::id()));
    let g = case.prepared.vehicle.gravity_m_s2;
    let before = peak_rss_kib();
    let (road, terrain_kib) = phase_peak(|| case.terrain(case.seed()))?;
    let (_, run_kib) = phase_peak(|| {
        let series = SeriesLayout::new(&case.prepared.vehicle);
        let mut csv = Timeseries::create(OutputFile::create(&tmp)?, series, CSV)?;
        let layout = case.prepared.vehicle.layout;
        let mut b = SummaryBuilder::statistics_only(case.stats_from_s, g, layout);
        case.prepared
            .run(&road.enveloped, &case.params, &mut (&mut b, &mut csv))
            .map_err(|e| anyhow!("simulation failed {e}"))?;
        csv.commit()?;
        Ok(b.finish())
    })?;
    let _ = std::fs::remove_file(&tmp);
    let (_, comfort_kib) = phase_peak(|| {
        let (b, _) = case.run(&road.enveloped, &case.params, false)?;
        let acc = b.into_driver_acc();
        Ok(
            trackride_comfort::report::vertical_comfort(&acc, case.params.output_rate_hz)
                .ok()
                .map(|c| c.duration_s),
        )
    })?;
    let mib = |k: Option<u64>| {
        k.map(|k| format!("{:.1} MiB", k as f64 / 1024.0))
            .unwrap_or_else(|| "n/a".into())
    };
    let report = json!({ "scenario": case.name, "duration_s": case.params.duration_s, "start_kib": before,
        "terrain_peak_kib": terrain_kib, "integration_with_csv_peak_kib": run_kib, "comfort_peak_kib": comfort_kib,
        "profile_samples": road.enveloped.len() });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "memory: {}, {} s simulated ({} terrain samples per track)",
            case.name,
            case.params.duration_s,
            road.enveloped.len()
        );
        println!("  at start                               {}", mib(before));
        println!(
            "  peak during terrain generation         {}",
            mib(terrain_kib)
        );
        println!("  peak during integration + CSV writing  {}", mib(run_kib));
        println!(
            "  peak during the comfort analysis       {}",
            mib(comfort_kib)
        );
    }
    Ok(())
}

fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    format!(
        "{cpu}, {cores} cores, {} {}",
        std::env::consts::OS,
        std::env::consts::ARCH
    )
}

fn load(a: &Args) -> Result<Case> {
    let path = a
        .scenario
        .clone()
        .unwrap_or_else(|| PathBuf::from(DEFAULT_SCENARIO));
    let mut loaded = loading::scenario(&path)?;
    let sc = &mut loaded.scenario;
    if let Some(d) = a.duration {
        sc.duration_s = positive("--duration", d)?;
    }
    if let Some(seed) = a.seed {
        sc.terrain.seed = seed;
    }
    if a.method.is_some() || a.tolerance.is_some() {
        // from RK4: the default method and tolerances, with its step as the largest
        let (method, parameters) = match sc.integrator {
            IntegratorChoice::Adaptive { method, parameters } => (method, parameters),
            IntegratorChoice::Rk4 { step_s } => {
                let (method, parameters) = default_adaptive();
                let parameters = AdaptiveParameters {
                    max_step_s: step_s,
                    ..parameters
                };
                (method, parameters)
            }
        };
        let method = a.method.map_or(method, AdaptiveMethod::from);
        let parameters = match a.tolerance {
            Some(tol) => {
                let tol = trackride_scenario::relative_tolerance("--tolerance", tol)
                    .map_err(|e| anyhow!("{}: {}", e.key, e.reason))?;
                AdaptiveParameters {
                    rtol: tol,
                    atol: tol / 10.0,
                    ..parameters
                }
            }
            None => parameters,
        };
        sc.integrator = IntegratorChoice::Adaptive { method, parameters };
    }
    if let Some(h) = a.rk4_step {
        sc.integrator = IntegratorChoice::Rk4 {
            step_s: positive("--rk4-step", h)?,
        };
    }
    let prepared = loading::prepare(&loaded.vehicle_path, loaded.vehicle.clone())?;
    let sc = &loaded.scenario;
    let stats_from_s = prepared.statistics_start_s(sc.terrain.ramp_m, sc.speed_m_s);
    if stats_from_s >= sc.duration_s {
        return Err(anyhow!(
            "--duration: the run ends before every wheel is past the fade-in ramp ({stats_from_s:.2} s)"
        ));
    }
    let params = RunParameters {
        speed_m_s: sc.speed_m_s,
        duration_s: sc.duration_s,
        output_rate_hz: sc.output_rate_hz,
        integrator: sc.integrator,
    };
    let name = if sc.name.is_empty() {
        path.display().to_string()
    } else {
        sc.name.clone()
    };
    Ok(Case {
        name,
        loaded,
        prepared,
        params,
        stats_from_s,
    })
}

pub fn run(a: Args) -> Result<()> {
    if a.repeats == 0 {
        return Err(anyhow!("--repeats: must be at least 1"));
    }
    let case = load(&a)?;
    if a.curve {
        return curve(&case, &a);
    }
    if let Some(n) = a.sweep {
        return sweep(&case, &a, n);
    }
    if a.memory {
        return memory(&case, &a);
    }
    if a.peer {
        let setup = peer::PeerSetup {
            python: a.python.clone(),
            dir: a.peer_dir.clone(),
            method: match a.peer_method {
                PeerMethod::Rk45 => "RK45",
                PeerMethod::Dop853 => "DOP853",
            }
            .to_string(),
        };
        return peer::compare(&case, &setup, a.repeats, a.json);
    }
    let p = &case.params;
    let product = time_variant(&case, a.repeats, false, true)?;
    let baseline = if a.no_baseline {
        None
    } else {
        Some(time_variant(&case, a.repeats, true, false)?)
    };
    let accuracy = if a.accuracy {
        // the same method at both tolerances tenfold tighter; RK4 against Dopri5 at 1e-7
        let integrator = match p.integrator {
            IntegratorChoice::Adaptive { method, parameters } => IntegratorChoice::Adaptive {
                method,
                parameters: parameters.tightened(10.0),
            },
            IntegratorChoice::Rk4 { .. } => {
                adaptive(AdaptiveMethod::Dopri5, &p.integrator, 1e-7, 0.01)
            }
        };
        let reference = RunParameters { integrator, ..*p };
        let road = case.terrain(case.seed())?;
        let (b, _) = case.run(&road.enveloped, &reference, false)?;
        let s = product.summary.as_ref().expect("at least one run");
        Some((describe(&reference.integrator), rms_errors(s, &b.finish())))
    } else {
        None
    };
    let rss = peak_rss_kib();
    let per = |t: &Timing| {
        let st = t.stats.expect("at least one run").integrator;
        let attempted = st.steps + st.rejected;
        // evaluations made by the steps themselves, without those at interpolated outputs
        let stepping = st.rhs_evaluations - st.output_evaluations;
        json!({
            "terrain_ms": t.terrain_s * 1e3,
            "integration_ms": t.integration_s * 1e3,
            "timeseries_csv_ms": t.csv_s.map(|s| s * 1e3),
            "timeseries_parquet_ms": t.parquet_s.map(|s| s * 1e3),
            "post_processing_ms": t.post_s * 1e3,
            "wall_ms_per_simulated_s": t.integration_s * 1e3 / p.duration_s,
            "realtime_factor": p.duration_s / t.integration_s,
            "steps": st.steps,
            "rejected_steps": st.rejected,
            "rhs_evaluations": st.rhs_evaluations,
            "output_evaluations": st.output_evaluations,
            "evaluations_per_step": stepping as f64 / attempted.max(1) as f64,
            "evaluations_per_accepted_step": stepping as f64 / st.steps.max(1) as f64,
            "ns_per_evaluation": t.integration_s * 1e9 / st.rhs_evaluations.max(1) as f64,
        })
    };
    let report = json!({
        "scenario": case.name,
        "duration_s": p.duration_s,
        "integrator": describe(&p.integrator),
        "method": p.integrator.name(),
        "output_rate_hz": p.output_rate_hz,
        "machine": machine(),
        "repeats": a.repeats,
        "product": per(&product),
        "naive_baseline": baseline.as_ref().map(per),
        "baseline_slowdown": baseline.as_ref().map(|b| b.integration_s / product.integration_s),
        "accuracy": accuracy.as_ref().map(|(r, e)| json!({ "reference": r, "driver_acc_rms_rel": e[0], "pitch_acc_rms_rel": e[1], "roll_acc_rms_rel": e[2] })),
        "peak_rss_kib": rss,
    });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "trackride bench: {}, {} s simulated, {}, output {} Hz",
        case.name,
        p.duration_s,
        describe(&p.integrator),
        p.output_rate_hz
    );
    println!(
        "machine: {}; median of {} runs, one thread",
        machine(),
        a.repeats
    );
    println!();
    println!("                                       product   naive baseline");
    let row = |label: &str, f: &dyn Fn(&serde_json::Value) -> String| {
        let b = if report["naive_baseline"].is_object() {
            f(&report["naive_baseline"])
        } else {
            String::new()
        };
        println!("  {label:<32} {:>10} {:>14}", f(&report["product"]), b);
    };
    let num = |k: &'static str, prec: usize| {
        move |v: &serde_json::Value| {
            v[k].as_f64()
                .map(|x| format!("{x:.prec$}"))
                .unwrap_or("-".into())
        }
    };
    row("terrain generation, ms", &num("terrain_ms", 2));
    row("integration, ms", &num("integration_ms", 1));
    row("timeseries.csv writing, ms", &num("timeseries_csv_ms", 1));
    row(
        "timeseries.parquet writing, ms",
        &num("timeseries_parquet_ms", 1),
    );
    row("post-processing, ms", &num("post_processing_ms", 2));
    row(
        "wall per simulated s, ms",
        &num("wall_ms_per_simulated_s", 2),
    );
    row("real-time factor", &num("realtime_factor", 0));
    row("accepted steps", &num("steps", 0));
    row("rejected steps", &num("rejected_steps", 0));
    row("evaluations", &num("rhs_evaluations", 0));
    row("  of which at output times", &num("output_evaluations", 0));
    row(
        "step evaluations per step",
        &num("evaluations_per_accepted_step", 2),
    );
    row("ns per evaluation", &num("ns_per_evaluation", 0));
    if let Some(x) = report["baseline_slowdown"].as_f64() {
        println!("  naive baseline / product      {x:.1}x the integration time");
    }
    if let Some((r, e)) = &accuracy {
        println!(
            "  Table-2 RMS vs {r}: driver {:.3} %, pitch {:.3} %, roll {:.3} %",
            e[0] * 100.0,
            e[1] * 100.0,
            e[2] * 100.0
        );
    }
    if let Some(kib) = rss {
        println!("  peak RSS {:.1} MiB", kib as f64 / 1024.0);
    }
    Ok(())
}

/// The rows of the accuracy-versus-cost table: RK4 at several steps, Dopri5 and Tsit5 at
/// several tolerances (atol = rtol/10, steps of at most 10 ms, `base`'s limit across
/// contacts).
fn curve_settings(base: &IntegratorChoice) -> Vec<IntegratorChoice> {
    let mut settings: Vec<IntegratorChoice> = [0.0005, 0.001, 0.002]
        .iter()
        .map(|&h| IntegratorChoice::Rk4 { step_s: h })
        .collect();
    let pairs: [(AdaptiveMethod, &[f64]); 2] = [
        (
            AdaptiveMethod::Dopri5,
            &[1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8],
        ),
        (
            AdaptiveMethod::Tsit5,
            &[1e-2, 5e-3, 2e-3, 1e-3, 1e-4, 1e-5, 1e-6],
        ),
    ];
    for (method, tolerances) in pairs {
        settings.extend(tolerances.iter().map(|&t| adaptive(method, base, t, 0.01)));
    }
    settings
}

/// Error of the Table-2 RMS values against Dopri5 at 1e-9, and the integration time, for
/// each of `curve_settings`; the row of the scenario's own settings is marked.
fn curve(case: &Case, a: &Args) -> Result<()> {
    let p = &case.params;
    let road = case.terrain(case.seed())?;
    let reference = RunParameters {
        integrator: adaptive(AdaptiveMethod::Dopri5, &p.integrator, 1e-9, 0.01),
        ..*p
    };
    let (r, _) = case.run(&road.enveloped, &reference, false)?;
    let r = r.finish();
    let settings = curve_settings(&p.integrator);
    let mut rows = Vec::new();
    if !a.json {
        println!(
            "{}: {} s; error of the Table-2 RMS values against {}",
            case.name,
            p.duration_s,
            describe(&reference.integrator)
        );
        println!(
            "  {:<50} {:>9} {:>10} {:>9} {:>9} {:>9}",
            "integrator (* the scenario's)", "wall ms", "evals", "driver %", "pitch %", "roll %"
        );
    }
    for integrator in settings {
        let own = integrator == p.integrator;
        let mark = if own { '*' } else { ' ' };
        let params = RunParameters { integrator, ..*p };
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..a.repeats {
            let t0 = Instant::now();
            let out = case.run(&road.enveloped, &params, false);
            times.push(t0.elapsed().as_secs_f64());
            last = Some(out);
        }
        let label = describe(&integrator);
        match last.expect("at least one repeat") {
            Ok((b, st)) => {
                let e = rms_errors(&b.finish(), &r);
                let ms = median(times) * 1e3;
                if !a.json {
                    println!(
                        "{mark} {label:<50} {ms:>9.1} {:>10} {:>9.4} {:>9.4} {:>9.4}",
                        st.integrator.rhs_evaluations,
                        e[0] * 100.0,
                        e[1] * 100.0,
                        e[2] * 100.0
                    );
                }
                rows.push(json!({ "integrator": label, "scenario_settings": own, "wall_ms": ms, "rhs_evaluations": st.integrator.rhs_evaluations,
                    "driver_acc_rms_rel": e[0], "pitch_acc_rms_rel": e[1], "roll_acc_rms_rel": e[2] }));
            }
            Err(e) => {
                if !a.json {
                    println!("{mark} {label:<50} failed: {e}");
                }
                rows.push(json!({ "integrator": label, "scenario_settings": own, "error": e.to_string() }));
            }
        }
    }
    if a.json {
        println!(
            "{}",
            serde_json::to_string_pretty(
                &json!({ "scenario": case.name, "reference": describe(&reference.integrator), "rows": rows })
            )?
        );
    }
    Ok(())
}

/// N cases (seeds 1..=N) with terrain generation and statistics, on one thread and on
/// `threads`; the scaling is the ratio of the two wall times.
fn sweep(case: &Case, a: &Args, n: usize) -> Result<()> {
    if n == 0 {
        return Err(anyhow!("--sweep: must be at least 1 case"));
    }
    let threads = match a.threads {
        Some(0) => return Err(anyhow!("--threads: must be at least 1")),
        Some(t) => t,
        None => std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1),
    };
    let one = |seed: u64| -> Result<f64> {
        let road = case.terrain(seed)?;
        let mut b = SummaryBuilder::statistics_only(
            case.stats_from_s,
            case.prepared.vehicle.gravity_m_s2,
            case.prepared.vehicle.layout,
        );
        case.prepared
            .run(&road.enveloped, &case.params, &mut b)
            .map_err(|e| anyhow!("seed {seed}: simulation failed {e}"))?;
        Ok(b.finish().driver_acc_rms_g)
    };
    let parallel = |threads: usize| -> Result<(f64, Vec<f64>)> {
        let next = AtomicUsize::new(0);
        let t0 = Instant::now();
        let results: Vec<Result<Vec<(usize, f64)>>> = std::thread::scope(|s| {
            let workers: Vec<_> = (0..threads)
                .map(|_| {
                    s.spawn(|| {
                        let mut mine = Vec::new();
                        loop {
                            let i = next.fetch_add(1, Ordering::Relaxed);
                            if i >= n {
                                return Ok(mine);
                            }
                            mine.push((i, one(i as u64 + 1)?));
                        }
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|w| {
                    w.join()
                        .unwrap_or_else(|_| Err(anyhow!("a sweep worker panicked")))
                })
                .collect()
        });
        let wall = t0.elapsed().as_secs_f64();
        let mut rms = vec![0.0; n];
        for r in results {
            for (i, v) in r? {
                rms[i] = v;
            }
        }
        Ok((wall, rms))
    };
    let (t1, rms1) = parallel(1)?;
    let (tn, rmsn) = parallel(threads)?;
    if rms1 != rmsn {
        return Err(anyhow!(
            "the sweep's results depend on the thread count: a determinism bug"
        ));
    }
    let mean = rms1.iter().sum::<f64>() / n as f64;
    let report = json!({
        "scenario": case.name, "cases": n, "duration_s": case.params.duration_s, "integrator": describe(&case.params.integrator),
        "machine": machine(), "one_thread_s": t1, "threads": threads, "threads_s": tn, "scaling": t1 / tn,
        "cases_per_s": n as f64 / tn, "mean_driver_acc_rms_g": mean,
    });
    if a.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        println!(
            "sweep: {n} cases of {} ({} s each, {}), seeds 1..={n}",
            case.name,
            case.params.duration_s,
            describe(&case.params.integrator)
        );
        println!("machine: {}", machine());
        println!("  1 thread:   {t1:.2} s ({:.1} cases/s)", n as f64 / t1);
        println!(
            "  {threads} threads:  {tn:.2} s ({:.1} cases/s); scaling {:.2}x",
            n as f64 / tn,
            t1 / tn
        );
        println!("  identical results on both; mean driver RMS {mean:.4} g");
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        args: Args,
    }

    fn examples_dir() -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
    }

    fn case(flags: &[&str]) -> Case {
        let argv = std::iter::once("bench").chain(flags.iter().copied());
        load(&Cli::try_parse_from(argv).unwrap().args).unwrap()
    }

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(vec![3.0, 1.0, 2.0]), 2.0);
        assert_eq!(median(vec![4.0, 1.0, 3.0, 2.0]), 2.5);
    }

    /// The baseline is the same model: its statistics match the product's to rounding.
    #[test]
    fn naive_baseline_reproduces_the_product() {
        // fixed steps: on the default road adaptive runs that differ by rounding take different
        // steps and then part
        let c = case(&["--duration", "3", "--rk4-step", "0.0005"]);
        let product = time_variant(&c, 1, false, false).unwrap();
        let naive = time_variant(&c, 1, true, false).unwrap();
        let (p, n) = (product.summary.unwrap(), naive.summary.unwrap());
        for e in rms_errors(&p, &n) {
            assert!(e < 1e-6, "{e}");
        }
        let (sp, sn) = (
            product.stats.unwrap().integrator,
            naive.stats.unwrap().integrator,
        );
        assert_eq!(sp.rhs_evaluations, sn.rhs_evaluations);
        assert!(product.terrain_s > 0.0 && product.integration_s > 0.0);
    }

    fn adaptive_settings(c: &Case) -> (AdaptiveMethod, AdaptiveParameters) {
        match c.params.integrator {
            IntegratorChoice::Adaptive { method, parameters } => (method, parameters),
            IntegratorChoice::Rk4 { .. } => panic!("expected an adaptive method"),
        }
    }

    #[test]
    fn overrides_select_the_integrator_and_bad_values_are_refused() {
        // the built-in calibrated case A: tsit5 at 5e-3, no limit across contacts
        let (method, scenario) = adaptive_settings(&case(&[]));
        assert_eq!(method, AdaptiveMethod::Tsit5);
        assert_eq!((scenario.rtol, scenario.atol), (5e-3, 5e-4));
        let c = case(&["--tolerance", "1e-4", "--duration", "5"]);
        assert_eq!(c.params.duration_s, 5.0);
        let (method, p) = adaptive_settings(&c);
        assert_eq!(method, AdaptiveMethod::Tsit5);
        assert_eq!((p.rtol, p.atol), (1e-4, 1e-5));
        assert_eq!((p.max_step_s, p.event_step_s), (0.01, f64::INFINITY));
        // --method keeps the scenario's settings, or takes --tolerance's
        let (method, p) = adaptive_settings(&case(&["--method", "dopri5"]));
        assert_eq!((method, p), (AdaptiveMethod::Dopri5, scenario));
        let (method, p) = adaptive_settings(&case(&["--method", "dopri5", "--tolerance", "1e-3"]));
        assert_eq!(method, AdaptiveMethod::Dopri5);
        assert_eq!(
            (p.rtol, p.atol, p.event_step_s),
            (1e-3, 1e-4, f64::INFINITY)
        );
        // the flying road keeps its 1 ms step limit across contacts
        let flying = examples_dir().join("paper-case-a.toml");
        let (method, p) = adaptive_settings(&case(&[flying.to_str().unwrap()]));
        assert_eq!(method, AdaptiveMethod::Dopri5);
        assert_eq!((p.rtol, p.atol, p.event_step_s), (1e-3, 1e-4, 1e-3));
        let c = case(&["--rk4-step", "0.001"]);
        assert_eq!(c.params.integrator, IntegratorChoice::Rk4 { step_s: 0.001 });
        for bad in [
            &["--tolerance", "0.5"][..],
            &["--duration=-1"],
            &["--duration", "1"],
        ] {
            let argv = std::iter::once("bench").chain(bad.iter().copied());
            let err = load(&Cli::try_parse_from(argv).unwrap().args)
                .err()
                .expect("refused");
            assert!(err.to_string().contains("--"), "{err}");
        }
    }

    /// The curve covers all three methods against the same reference, and the default
    /// settings are one of its rows (the one marked on the built-in case).
    #[test]
    fn the_curve_holds_every_method_and_the_default_row() {
        let base = case(&[]).params.integrator;
        let rows = curve_settings(&base);
        let count = |name: &str| rows.iter().filter(|r| r.name() == name).count();
        assert_eq!((count("rk4"), count("dopri5"), count("tsit5")), (3, 9, 7));
        assert_eq!(rows.iter().filter(|r| **r == base).count(), 1);
        assert!(rows.contains(&adaptive(AdaptiveMethod::Dopri5, &base, 1e-3, 0.01)));
    }
}
