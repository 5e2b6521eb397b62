//! `trackride sweep STUDY.toml --out DIR`: run a parametric study (resumable), write
//! results.csv / results.jsonl / cases.csv / study.json, the metric-against-parameter charts
//! and, with `--report`, report.html; with `--shard i/N`, one slice of its runs into a
//! directory of its own (`trackride merge` joins the slices).

use anyhow::{Result, anyhow};
use std::io::IsTerminal;
use std::path::PathBuf;
use trackride_frontend::loading::read_with_built_ins;
use trackride_study::{ProgressMode, Shard, Study, SweepOptions, sweep};

#[derive(clap::Args)]
pub struct Args {
    /// Study file (TOML), e.g. examples/study-pressure-speed.toml.
    study: PathBuf,
    /// Output directory [default: out/<study name>]; rerunning into it resumes.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads [default: all cores]; results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Skip the charts.
    #[arg(long)]
    no_charts: bool,
    /// Most runs (cases × seeds) the study may have; it is refused, before anything is built,
    /// above that.
    #[arg(long, value_name = "N", default_value_t = trackride_study::plan::DEFAULT_MAX_RUNS)]
    max_runs: u64,
    /// Also write report.html: the study table and its charts in one self-contained page.
    #[arg(long)]
    report: bool,
    /// Run only the i-th of N deterministic slices of the (case, seed) runs (1 ≤ i ≤ N), into
    /// its own directory [default: out/<study name>-shard-<i>-of-<N>]; `trackride merge`
    /// joins the finished slices.
    #[arg(long, value_name = "i/N")]
    shard: Option<String>,
}

pub fn run(a: Args) -> Result<()> {
    let shard = a
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(|e| anyhow!("--shard {e}"))?;
    let study = Study::load_with_limit(&a.study, &read_with_built_ins, a.max_runs)?;
    let out = a.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(match shard {
            Some(s) => format!("{}-shard-{}-of-{}", study.name, s.index, s.count),
            None => study.name.clone(),
        })
    });
    let slice = match shard {
        Some(s) => format!(", shard {s}: {} runs", s.size(study.run_count())),
        None => String::new(),
    };
    eprintln!(
        "{}: {} cases × {} seeds = {} runs{slice} -> {}",
        study.name,
        study.cases.len(),
        study.seeds.len(),
        study.run_count(),
        out.display()
    );
    let progress = if std::io::stderr().is_terminal() {
        ProgressMode::Bar
    } else {
        ProgressMode::Log
    };
    let options = SweepOptions {
        threads: a.threads,
        stop_after_runs: None,
        progress,
        charts: !a.no_charts,
        shard,
    };
    let r = sweep(&study, &out, &options)?;
    let wrote = match shard {
        Some(_) if r.complete => "results.jsonl, study.json and shard.json".to_string(),
        Some(_) => "results.jsonl".to_string(),
        None if a.no_charts => "results.jsonl, cases.csv".to_string(),
        None => "results.jsonl, cases.csv and chart-*.png".to_string(),
    };
    println!(
        "{}{}: {} runs ({} done before, {} now, {} failed); wrote {}/results.csv, {wrote}",
        study.name,
        shard.map(|s| format!(" shard {s}")).unwrap_or_default(),
        r.total_runs,
        r.skipped,
        r.ran,
        r.failed,
        out.display(),
    );
    for w in trackride_report::sweep_warnings(&r.rows) {
        eprintln!("warning: {w}");
    }
    if a.report {
        if shard.is_some() {
            println!("  no report for a shard: `trackride merge --report` writes the study's");
        } else if r.complete {
            let page = super::report::write_sweep_report(&out, None)?;
            println!("  wrote {}", page.display());
        } else {
            println!("  no report: the study is not complete");
        }
    }
    for row in r.rows.iter().filter(|r| r.status != "ok") {
        println!(
            "  failed: {} seed {}: {}",
            row.key,
            row.seed,
            row.error.as_deref().unwrap_or("")
        );
    }
    Ok(())
}
