//! `trackride merge DIR... --out DIR`: join the finished shards of a study
//! (`trackride sweep STUDY --shard i/N`) into the files an unsharded sweep writes.

use anyhow::Result;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    /// The shards' output directories, one per slice, in any order.
    #[arg(required = true, value_name = "DIR")]
    shards: Vec<PathBuf>,
    /// Where to write the merged results.
    #[arg(long)]
    out: PathBuf,
    /// Skip the charts.
    #[arg(long)]
    no_charts: bool,
    /// Also write report.html of the merged study.
    #[arg(long)]
    report: bool,
}

pub fn run(a: Args) -> Result<()> {
    let r = trackride_study::merge(&a.shards, &a.out, !a.no_charts)?;
    let failed = r.rows.iter().filter(|r| r.status != "ok").count();
    println!(
        "{}: {} shards, {} runs ({failed} failed); wrote {}/results.jsonl, results.csv, cases.csv, study.json{}",
        r.study,
        r.shards,
        r.rows.len(),
        a.out.display(),
        if a.no_charts { "" } else { " and chart-*.png" }
    );
    for w in trackride_report::sweep_warnings(&r.rows) {
        eprintln!("warning: {w}");
    }
    if a.report {
        let page = super::report::write_sweep_report(&a.out, None)?;
        println!("  wrote {}", page.display());
    }
    Ok(())
}
