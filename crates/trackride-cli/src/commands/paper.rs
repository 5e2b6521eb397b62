//! `trackride paper [--out DIR]`: the paper's Sections 3.1-3.2 for the MODEL.md-default files
//! and the calibrated ones: Table 2 beside the paper with ratios, the Table 2 checks, and the
//! Figs. 3-8 analogues for each case.

use anyhow::{Context, Result, anyhow};
use serde_json::json;
use std::path::PathBuf;
use trackride_frontend::loading::read_with_built_ins;
use trackride_study::paper::{self, CaseResult};
use trackride_study::{BaseInputs, ParamPath, in_pool};

#[derive(clap::Args)]
pub struct Args {
    /// Output directory [default: out/paper].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Terrain seeds 1..=N, the same for both cases.
    #[arg(long, default_value_t = 4, value_name = "N")]
    seeds: u64,
    /// Simulated time, s, overriding the scenarios' (40 s).
    #[arg(long, value_name = "S")]
    duration: Option<f64>,
    /// Directory of the example files.
    #[arg(long, default_value = "examples", value_name = "DIR")]
    examples: PathBuf,
    /// Worker threads [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
    /// Only the calibrated files (skip the MODEL.md-default road, which is slow and chaotic).
    #[arg(long)]
    calibrated_only: bool,
}

/// The two file sets `paper` shows: tag, title, case A scenario, case B scenario.
const SETS: &[(&str, &str, &str, &str)] = &[
    (
        "default",
        "MODEL.md defaults (class H level, σ² = 0.064 m²)",
        "paper-case-a.toml",
        "paper-case-b.toml",
    ),
    (
        "calibrated",
        "calibrated (docs/CALIBRATION.md)",
        "paper-calibrated-case-a.toml",
        "paper-calibrated-case-b.toml",
    ),
];

fn run_set(
    a: &Args,
    scenario: &str,
    name: &str,
    finished: &(dyn Fn() + Sync),
) -> Result<CaseResult> {
    let path = a.examples.join(scenario);
    let mut base = BaseInputs::load(&path, &read_with_built_ins)?;
    let mut set = Vec::new();
    if let Some(d) = a.duration {
        set.push((
            ParamPath::parse("duration_s").map_err(|e| anyhow!(e))?,
            toml::Value::Float(d),
        ));
    }
    let inputs = base.materialise(name, &set)?;
    let seeds: Vec<u64> = (1..=a.seeds).collect();
    Ok(paper::run_case_observed(name, &inputs, &seeds, finished)?)
}

pub fn run(a: Args) -> Result<()> {
    if a.seeds == 0 {
        return Err(anyhow!("--seeds: must be at least 1"));
    }
    if let Some(d) = a.duration
        && !(d.is_finite() && d > 0.0)
    {
        return Err(anyhow!("--duration: must be a positive number, got {d}"));
    }
    let out = a.out.clone().unwrap_or_else(|| PathBuf::from("out/paper"));
    let mut report = serde_json::Map::new();
    let sets: Vec<_> = SETS
        .iter()
        .filter(|s| !a.calibrated_only || s.0 == "calibrated")
        .collect();
    let bar = crate::progress::counter(sets.len() as u64 * 2 * a.seeds, "runs");
    let finished = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    for (tag, title, sa, sb) in sets {
        match &bar {
            Some(b) => b.set_message(title.to_string()),
            None => eprintln!("running {title}: cases A and B over {} seeds ...", a.seeds),
        }
        let (ra, rb) = in_pool(a.threads, || {
            (
                run_set(&a, sa, "case A", &finished),
                run_set(&a, sb, "case B", &finished),
            )
        })?;
        let (ra, rb) = (
            ra.with_context(|| format!("{title}, {sa}"))?,
            rb.with_context(|| format!("{title}, {sb}"))?,
        );
        let dir = out.join(tag);
        std::fs::create_dir_all(&dir)
            .with_context(|| format!("cannot create {}", dir.display()))?;
        let table = paper::table(title, &ra, &rb);
        let checks = paper::checks(&ra, &rb);
        let mut text = format!("{table}\n");
        let passed = checks.iter().filter(|c| c.pass).count();
        text += &format!("  Table 2 checks: {passed} of {} pass\n", checks.len());
        for c in checks.iter().filter(|c| !c.pass) {
            text += &format!("    FAIL {}\n", c.what);
        }
        let driver_rms =
            trackride_study::metrics::metric_index("driver_acc_rms_g").map_err(|e| anyhow!(e))?;
        for (c, hours) in [(&ra, paper::FDP_A_MIN_HOURS), (&rb, paper::FDP_B_MAX_HOURS)] {
            if let Some(r) = &c.comfort {
                let scale = paper::rms_for_fdp_hours(r, hours) / r.rms;
                text += &format!(
                    "  {}, seed {}: FDP {:.1} h; its spectrum scaled to FDP = {hours} h has driver RMS {:.3} g (×{scale:.2})\n",
                    c.name,
                    c.seeds[0],
                    r.fdp_exposure_hours,
                    c.runs[0][driver_rms] * scale
                );
            }
        }
        match &bar {
            Some(b) => b.suspend(|| println!("{text}")),
            None => println!("{text}"),
        }
        let mut figures = paper::write_figures(&dir, "a", &ra)?;
        figures.extend(paper::write_figures(&dir, "b", &rb)?);
        std::fs::write(dir.join("table2.txt"), &table)
            .with_context(|| format!("cannot write {}", dir.display()))?;
        let metrics = |c: &CaseResult| {
            let m: serde_json::Map<_, _> = trackride_study::metrics::METRICS
                .iter()
                .zip(&c.stats)
                .map(|(n, (mean, sd))| (n.to_string(), json!({ "mean": mean, "std": sd })))
                .collect();
            serde_json::Value::Object(m)
        };
        report.insert(tag.to_string(), json!({ "title": title, "seeds": ra.seeds, "case_a": metrics(&ra), "case_b": metrics(&rb), "checks": checks }));
        let wrote = format!(
            "  wrote {} and {} figures",
            dir.join("table2.txt").display(),
            figures.len()
        );
        match &bar {
            Some(b) => b.suspend(|| eprintln!("{wrote}")),
            None => eprintln!("{wrote}"),
        }
    }
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let text = serde_json::to_string_pretty(&serde_json::Value::Object(report))?;
    std::fs::write(out.join("paper.json"), text)
        .with_context(|| format!("cannot write {}", out.display()))?;
    println!("wrote {}/paper.json", out.display());
    Ok(())
}
