//! `trackride sweep STUDY.toml --out DIR`: run a parametric study (resumable), write
//! results.csv / results.jsonl / cases.csv / study.json, the metric-against-parameter charts
//! and, with `--report`, report.html.

use crate::loading::read_with_built_ins;
use anyhow::Result;
use std::io::IsTerminal;
use std::path::PathBuf;
use trackride_study::{ProgressMode, Study, SweepOptions, sweep};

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
}

pub fn run(a: Args) -> Result<()> {
    let study = Study::load_with_limit(&a.study, &read_with_built_ins, a.max_runs)?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&study.name));
    eprintln!(
        "{}: {} cases × {} seeds = {} runs -> {}",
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
    };
    let r = sweep(&study, &out, &options)?;
    println!(
        "{}: {} runs ({} done before, {} now, {} failed); wrote {}/results.csv, results.jsonl, cases.csv{}",
        study.name,
        r.total_runs,
        r.skipped,
        r.ran,
        r.failed,
        out.display(),
        if a.no_charts { "" } else { " and chart-*.png" }
    );
    for w in trackride_report::sweep_warnings(&r.rows) {
        eprintln!("warning: {w}");
    }
    if a.report {
        if r.complete {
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
