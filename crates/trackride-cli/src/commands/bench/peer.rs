//! `trackride bench --peer`: trackride against the SciPy peer (`bench/peer`, the same
//! equations in numpy, integrated by `scipy.integrate.solve_ivp`) on the same vehicle, road,
//! speed, duration and output grid. Each side runs a ladder of tolerances (atol = rtol/10);
//! the error of a run is the pointwise difference of the driver's acceleration from a
//! converged reference (trackride's Dormand–Prince at rtol 1e-9, atol 1e-10) over the
//! statistics window, as its RMS and as its largest value, each relative to the reference's
//! RMS there. For each accuracy target and measure the loosest tolerance that meets it is
//! taken on each side and the times of the same work compared: the states and the
//! accelerations at every output time (trackride: the median of the integration, whose output
//! samples are model evaluations; the peer: its `solve_ivp` call and the model evaluated at
//! each output time after it, as `peer.py` times them).

use super::{Case, describe, median};
use crate::peer_case::peer_case;
use anyhow::{Context, Result, anyhow};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;
use trackride_core::integrate::{AdaptiveMethod, AdaptiveParameters};
use trackride_core::{IntegratorChoice, RunParameters};
use trackride_terrain::{Profile, Track};

/// Pointwise accuracy targets, relative to the RMS of the reference.
pub const TARGETS: [f64; 2] = [5e-3, 1e-3];

/// A measure of a run's pointwise difference from the reference.
type Measure = fn(&Rung) -> f64;

/// The two measures of the pointwise difference: its RMS and its largest value.
const MEASURES: [(&str, Measure); 2] = [
    ("RMS of the pointwise difference", |r| r.rms_rel),
    ("largest pointwise difference", |r| r.max_rel),
];

/// Tolerances tried, loosest first (atol = rtol / 10).
const TRACKRIDE_RTOL: [f64; 13] = [
    1e-2, 5e-3, 2e-3, 1e-3, 5e-4, 2e-4, 1e-4, 5e-5, 2e-5, 1e-5, 5e-6, 2e-6, 1e-6,
];
const PEER_RTOL: [f64; 11] = [
    1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 3e-6, 1e-6, 3e-7, 1e-7,
];

/// How to run the peer.
pub struct PeerSetup {
    /// Python interpreter with numpy and SciPy.
    pub python: PathBuf,
    /// Directory of `peer.py`.
    pub dir: Option<PathBuf>,
    /// `solve_ivp` method.
    pub method: String,
}

/// One run of one side at one tolerance.
struct Rung {
    rtol: f64,
    /// The states and accelerations at the output times, s.
    wall_s: f64,
    /// Of which the accelerations after the integration (the peer's output pass), s.
    output_pass_s: f64,
    evaluations: u64,
    /// Largest and RMS pointwise difference over the reference's RMS.
    max_rel: f64,
    rms_rel: f64,
}

impl Rung {
    fn json(&self) -> Value {
        json!({ "rtol": self.rtol, "atol": self.rtol / 10.0, "wall_ms": self.wall_s * 1e3,
            "output_pass_ms": self.output_pass_s * 1e3, "rhs_evaluations": self.evaluations, "max_error_rel": self.max_rel, "rms_error_rel": self.rms_rel })
    }
}

/// Largest and RMS difference of `a` from `reference`, over the RMS of `reference`.
pub fn pointwise_errors(a: &[f64], reference: &[f64]) -> (f64, f64) {
    let n = reference.len().max(1) as f64;
    let ref_rms = (reference.iter().map(|x| x * x).sum::<f64>() / n).sqrt();
    let (mut max, mut sq) = (0.0f64, 0.0);
    for (x, r) in a.iter().zip(reference) {
        let d = (x - r).abs();
        max = max.max(d);
        sq += d * d;
    }
    (max / ref_rms, (sq / n).sqrt() / ref_rms)
}

/// The peer's directory: `--peer-dir`, else `bench/peer` here, else the source tree's.
fn peer_dir(given: Option<&Path>) -> Result<PathBuf> {
    let candidates: Vec<PathBuf> = match given {
        Some(d) => vec![d.to_path_buf()],
        None => vec![
            PathBuf::from("bench/peer"),
            Path::new(env!("CARGO_MANIFEST_DIR")).join("../../bench/peer"),
        ],
    };
    candidates
        .into_iter()
        .find(|d| d.join("peer.py").is_file())
        .ok_or_else(|| {
            anyhow!(
                "--peer-dir: no peer.py found (give the directory of bench/peer with --peer-dir)"
            )
        })
}

/// The interpreter's Python, numpy and SciPy versions, or why it cannot run the peer.
fn python_versions(python: &Path) -> std::result::Result<String, String> {
    let probe = "import sys, numpy, scipy; print(sys.version.split()[0], numpy.__version__, scipy.__version__)";
    match Command::new(python).args(["-c", probe]).output() {
        Err(e) => Err(format!("cannot run {}: {e}", python.display())),
        Ok(o) if !o.status.success() => {
            let err = String::from_utf8_lossy(&o.stderr);
            let last = err.lines().last().unwrap_or("").trim().to_string();
            Err(format!("{} has no numpy/SciPy ({last})", python.display()))
        }
        Ok(o) => {
            let v = String::from_utf8_lossy(&o.stdout).trim().to_string();
            let mut parts = v.split_whitespace();
            let (p, n, s) = (parts.next(), parts.next(), parts.next());
            Ok(format!(
                "Python {}, numpy {}, SciPy {}",
                p.unwrap_or("?"),
                n.unwrap_or("?"),
                s.unwrap_or("?")
            ))
        }
    }
}

/// The road under the wheels (the enveloped profile) as the peer reads it: distance_m,
/// left_m, right_m, shortest round-trip text.
fn write_profile(path: &Path, road: &Profile) -> Result<()> {
    let mut text = String::from("distance_m,left_m,right_m\n");
    let mut b = ryu::Buffer::new();
    for i in 0..road.len() {
        for (j, x) in [
            i as f64 * road.spacing_m(),
            road.track(Track::Left)[i],
            road.track(Track::Right)[i],
        ]
        .iter()
        .enumerate()
        {
            if j > 0 {
                text.push(',');
            }
            text.push_str(b.format(*x));
        }
        text.push('\n');
    }
    std::fs::write(path, text).with_context(|| format!("cannot write {}", path.display()))
}

fn with_tolerance(base: &IntegratorChoice, method: AdaptiveMethod, rtol: f64) -> IntegratorChoice {
    let parameters = match base {
        IntegratorChoice::Adaptive { parameters, .. } => *parameters,
        IntegratorChoice::Rk4 { .. } => AdaptiveParameters::default(),
    };
    IntegratorChoice::Adaptive {
        method,
        parameters: AdaptiveParameters {
            rtol,
            atol: rtol / 10.0,
            ..parameters
        },
    }
}

/// The driver's acceleration over the statistics window of a trackride run, and its stats.
fn trackride_run(
    case: &Case,
    road: &Profile,
    integrator: IntegratorChoice,
) -> Result<(Vec<f64>, u64)> {
    let params = RunParameters {
        integrator,
        ..case.params
    };
    let (b, stats) = case.run(road, &params, false)?;
    Ok((b.into_driver_acc(), stats.integrator.rhs_evaluations))
}

/// Runs the comparison and prints it (or its JSON).
pub fn compare(case: &Case, setup: &PeerSetup, repeats: usize, as_json: bool) -> Result<()> {
    let p = &case.params;
    let (base_method, base) = match p.integrator {
        IntegratorChoice::Adaptive { method, .. } => (method, p.integrator),
        IntegratorChoice::Rk4 { .. } => (AdaptiveMethod::Tsit5, p.integrator),
    };
    let road = case.terrain(case.seed())?.enveloped;
    let reference_integrator = with_tolerance(&base, AdaptiveMethod::Dopri5, 1e-9);
    let (reference, _) = trackride_run(case, &road, reference_integrator)?;
    // how converged the reference is: against one tenfold tighter
    let (tighter, _) = trackride_run(
        case,
        &road,
        with_tolerance(&base, AdaptiveMethod::Dopri5, 1e-10),
    )?;
    let reference_error = pointwise_errors(&reference, &tighter).0;

    let mut ours = Vec::new();
    for &rtol in &TRACKRIDE_RTOL {
        let integrator = with_tolerance(&base, base_method, rtol);
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..repeats {
            let t0 = Instant::now();
            let out = trackride_run(case, &road, integrator)?;
            times.push(t0.elapsed().as_secs_f64());
            last = Some(out);
        }
        let (acc, evaluations) = last.expect("at least one repeat");
        let (max_rel, rms_rel) = pointwise_errors(&acc, &reference);
        ours.push(Rung {
            rtol,
            wall_s: median(times),
            output_pass_s: 0.0,
            evaluations,
            max_rel,
            rms_rel,
        });
        if max_rel <= TARGETS[1] {
            break;
        }
    }

    let peer = match python_versions(&setup.python) {
        Err(why) => Err(why),
        Ok(versions) => {
            let dir = peer_dir(setup.dir.as_deref())?;
            Ok((versions, run_peer(case, &road, &dir, setup, &reference)?))
        }
    };

    let pick = |rungs: &[Rung], m: Measure, target: f64| rungs.iter().position(|r| m(r) <= target);
    let mut summary = Vec::new();
    for (measure, m) in MEASURES {
        for target in TARGETS {
            let t = pick(&ours, m, target);
            let s = peer.as_ref().ok().and_then(|(_, r)| pick(r, m, target));
            let ratio = match (t, s, &peer) {
                (Some(t), Some(s), Ok((_, r))) => Some(r[s].wall_s / ours[t].wall_s),
                _ => None,
            };
            summary.push((measure, target, t, s, ratio));
        }
    }

    if as_json {
        let report = json!({
            "scenario": case.name, "duration_s": p.duration_s, "output_rate_hz": p.output_rate_hz,
            "error": "pointwise difference of the driver acceleration from the reference over the statistics window (RMS and largest), over the RMS of the reference",
            "reference": describe(&reference_integrator), "reference_error_vs_tenfold_tighter": reference_error,
            "trackride": { "method": base_method.name(), "rungs": ours.iter().map(Rung::json).collect::<Vec<_>>() },
            "peer": match &peer {
                Ok((versions, r)) => json!({ "method": setup.method, "versions": versions, "rungs": r.iter().map(Rung::json).collect::<Vec<_>>() }),
                Err(why) => json!({ "not_run": why }),
            },
            "targets": summary.iter().map(|(measure, target, t, s, ratio)| json!({
                "measure": measure,
                "error_rel": target,
                "trackride_rtol": t.map(|i| ours[i].rtol),
                "trackride_ms": t.map(|i| ours[i].wall_s * 1e3),
                "peer_rtol": s.and_then(|i| peer.as_ref().ok().map(|(_, r)| r[i].rtol)),
                "peer_ms": s.and_then(|i| peer.as_ref().ok().map(|(_, r)| r[i].wall_s * 1e3)),
                "peer_over_trackride": ratio,
            })).collect::<Vec<_>>(),
        });
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    println!(
        "trackride bench --peer: {}, {} s at {:.1} km/h, output {} Hz",
        case.name,
        p.duration_s,
        p.speed_m_s * 3.6,
        p.output_rate_hz
    );
    println!(
        "error: driver acceleration - reference from {:.2} s on (RMS and largest), over the reference's RMS; reference {} (largest difference {:.1e} from one tenfold tighter)",
        case.stats_from_s,
        describe(&reference_integrator),
        reference_error
    );
    let table = |name: &str, rungs: &[Rung]| {
        println!("  {name}");
        println!(
            "    {:>8} {:>10} {:>14} {:>11} {:>11} {:>9}",
            "rtol", "wall ms", "output pass ms", "evals", "RMS %", "largest %"
        );
        for r in rungs {
            println!(
                "    {:>8} {:>10.1} {:>14.1} {:>11} {:>11.4} {:>9.4}",
                super::short(r.rtol),
                r.wall_s * 1e3,
                r.output_pass_s * 1e3,
                r.evaluations,
                r.rms_rel * 100.0,
                r.max_rel * 100.0
            );
        }
    };
    table(
        &format!("trackride {} (median of {repeats})", base_method.name()),
        &ours,
    );
    match &peer {
        Ok((versions, rungs)) => table(&format!("SciPy peer {} ({versions})", setup.method), rungs),
        Err(why) => println!(
            "  SciPy peer: NOT RUN: {why}. Install it with `python3 -m venv .venv && .venv/bin/pip install -r bench/peer/requirements.txt` and give `--python .venv/bin/python`."
        ),
    }
    println!();
    for (measure, target, t, s, ratio) in &summary {
        let side = |i: &Option<usize>, rungs: &[Rung]| match i {
            Some(i) => format!(
                "rtol {} in {:.1} ms",
                super::short(rungs[*i].rtol),
                rungs[*i].wall_s * 1e3
            ),
            None => "not reached on its ladder".to_string(),
        };
        let peer_text = match &peer {
            Ok((_, r)) => side(s, r),
            Err(_) => "not run".to_string(),
        };
        let ratio = ratio.map_or("-".to_string(), |x| format!("{x:.0}x"));
        println!(
            "  {measure} within {:.1} %: trackride {}, peer {}; peer / trackride {ratio}",
            target * 100.0,
            side(t, &ours),
            peer_text
        );
    }
    Ok(())
}

/// The peer's ladder: loosest first, until the tighter target is met.
fn run_peer(
    case: &Case,
    road: &Profile,
    dir: &Path,
    setup: &PeerSetup,
    reference: &[f64],
) -> Result<Vec<Rung>> {
    let p = &case.params;
    let work = std::env::temp_dir().join(format!("trackride-peer-{}", std::process::id()));
    std::fs::create_dir_all(&work).with_context(|| format!("cannot create {}", work.display()))?;
    let result = (|| -> Result<Vec<Rung>> {
        let case_json = peer_case(&case.prepared, p.speed_m_s, p.duration_s, p.output_rate_hz)?;
        let case_path = work.join("case.json");
        std::fs::write(&case_path, serde_json::to_string_pretty(&case_json)?)
            .with_context(|| format!("cannot write {}", case_path.display()))?;
        let road_path = work.join("road.csv");
        write_profile(&road_path, road)?;
        let out = work.join("result.csv");
        let mut rungs = Vec::new();
        for &rtol in &PEER_RTOL {
            let o = Command::new(&setup.python)
                .arg(dir.join("peer.py"))
                .arg("--input")
                .arg(&case_path)
                .arg("--profile")
                .arg(&road_path)
                .args([
                    "--rtol",
                    &rtol.to_string(),
                    "--atol",
                    &(rtol / 10.0).to_string(),
                ])
                .args(["--method", &setup.method])
                .arg("--out")
                .arg(&out)
                .output()
                .with_context(|| format!("cannot run {}", setup.python.display()))?;
            if !o.status.success() {
                return Err(anyhow!(
                    "the SciPy peer failed at rtol {rtol}: {}",
                    String::from_utf8_lossy(&o.stderr).trim()
                ));
            }
            let summary: Value = serde_json::from_slice(&o.stdout)
                .context("the SciPy peer printed no JSON summary")?;
            let acc = read_peer_acc(&out)?;
            if acc.len() < reference.len() {
                return Err(anyhow!(
                    "the SciPy peer wrote {} samples, fewer than the {} of the statistics window",
                    acc.len(),
                    reference.len()
                ));
            }
            let (max_rel, rms_rel) =
                pointwise_errors(&acc[acc.len() - reference.len()..], reference);
            let solve_s = summary["wall_time_s"].as_f64().unwrap_or(f64::NAN);
            let output_pass_s = summary["output_pass_time_s"].as_f64().unwrap_or(f64::NAN);
            rungs.push(Rung {
                rtol,
                wall_s: solve_s + output_pass_s,
                output_pass_s,
                evaluations: summary["rhs_evaluations"].as_u64().unwrap_or(0),
                max_rel,
                rms_rel,
            });
            if max_rel <= TARGETS[1] {
                break;
            }
        }
        Ok(rungs)
    })();
    let _ = std::fs::remove_dir_all(&work);
    result
}

/// The driver acceleration column of the peer's result.csv (`t_s,driver_acc_m_s2`).
fn read_peer_acc(path: &Path) -> Result<Vec<f64>> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    text.lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .nth(1)
                .and_then(|c| c.trim().parse::<f64>().ok())
                .ok_or_else(|| anyhow!("{}: bad row `{l}`", path.display()))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pointwise_errors_are_relative_to_the_reference_rms() {
        let reference = [1.0, -1.0, 1.0, -1.0];
        let a = [1.0, -1.0, 1.02, -1.0];
        let (max, rms) = pointwise_errors(&a, &reference);
        assert!((max - 0.02).abs() < 1e-15);
        assert!((rms - 0.01).abs() < 1e-15);
    }

    #[test]
    fn a_missing_interpreter_is_named() {
        let why = python_versions(Path::new("/nonexistent/python3")).unwrap_err();
        assert!(why.contains("/nonexistent/python3"), "{why}");
    }
}
