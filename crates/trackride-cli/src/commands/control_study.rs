//! `trackride control-study STUDY.toml [--out DIR]`: the passive vehicle against each control
//! law over speeds, road classes and seeds, with optional tuning of a law's gains; writes
//! control-study.csv / control-study.json / table.txt, `tuned-<label>.toml` per tuned law
//! and the SVG charts into a run directory replaced whole (docs/CONTROL.md), and prints the
//! table.

use crate::run_dir::RunDir;
use anyhow::Result;
use std::path::PathBuf;
use trackride_frontend::loading::read_with_built_ins;
use trackride_study::control_study::{ControlStudy, DEFAULT_MAX_RUNS, Progress};
use trackride_study::in_pool;

#[derive(clap::Args)]
pub struct Args {
    /// Control-study file (TOML), e.g. examples/control-study-paper.toml.
    study: PathBuf,
    /// Output directory [default: out/<study name>]; replaced whole when the study ends.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads [default: all cores]; results do not depend on it.
    #[arg(long)]
    threads: Option<usize>,
    /// Most runs the study may make (every tuning counted at its evaluation budget); it is
    /// refused, before anything runs, above that.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_RUNS)]
    max_runs: u64,
}

pub fn run(a: Args) -> Result<()> {
    let mut study = ControlStudy::load(&a.study, &read_with_built_ins, a.max_runs)?;
    let out_path = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&study.name));
    // claim the output directory before the runs, so that a busy or foreign one is refused
    // at once
    let out = RunDir::create(&out_path)?;
    eprintln!(
        "{}: {} on {} laws × {} roads × {} speeds × {} seeds, up to {} runs with the tunings -> {}",
        study.name,
        study.vehicle_name,
        study.laws.len(),
        study.roads.len(),
        study.speeds_kmh.len(),
        study.seeds.len(),
        study.max_runs(),
        out_path.display()
    );
    let bar = crate::progress::counter(study.max_runs() as u64, "runs");
    let results = in_pool(a.threads, || {
        study.run(&|p| match (&bar, p) {
            (Some(b), Progress::Run(line)) => {
                b.inc(1);
                b.set_message(line.to_string());
            }
            (Some(b), Progress::Evaluation(line)) => b.println(line),
            (None, Progress::Run(line) | Progress::Evaluation(line)) => eprintln!("{line}"),
        })
    })??;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let written = results.write(out.path())?;
    out.commit()?;
    print!("{}", results.text());
    println!("wrote {}/{}", out_path.display(), written.join(", "));
    Ok(())
}
