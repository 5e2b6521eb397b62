//! `trackride calibrate CALIBRATION.toml`: fit parameters to target metrics; write the fitted
//! vehicle and scenario files of every case (`<case>-scenario.toml` named
//! `<calibration>-<case>`, `<case>-vehicle.toml`) and the fit report (fit.txt, fit.json).

use crate::files::write_atomic;
use anyhow::{Context, Result};
use std::path::PathBuf;
use trackride_frontend::loading::read_with_built_ins;
use trackride_study::calibrate::{Calibration, fitted_files};
use trackride_study::in_pool;

#[derive(clap::Args)]
pub struct Args {
    /// Calibration file (TOML), e.g. examples/calibration-paper.toml.
    file: PathBuf,
    /// Output directory [default: out/<calibration name>].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Worker threads [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
}

pub fn run(a: Args) -> Result<()> {
    let mut cal = Calibration::load(&a.file, &read_with_built_ins)?;
    let out = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(&cal.name));
    let bar = crate::progress::counter(cal.max_evaluations() as u64, "evaluations");
    let (report, fitted) = in_pool(a.threads, || {
        cal.run(&mut |line| match &bar {
            Some(b) => {
                b.inc(1);
                b.set_message(line.split(" at ").next().unwrap_or(line).to_string());
            }
            None => eprintln!("{line}"),
        })
    })??;
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    std::fs::create_dir_all(&out).with_context(|| format!("cannot create {}", out.display()))?;
    let header = format!(
        "# Written by `trackride calibrate {}`: {}\n",
        a.file.display(),
        report
            .parameters
            .iter()
            .map(|p| format!("{} = {:.6e}", p.path, p.value))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for case in &fitted {
        let stem = case
            .name
            .to_lowercase()
            .replace(|c: char| !c.is_ascii_alphanumeric(), "-");
        let vehicle_file = format!("{stem}-vehicle.toml");
        let scenario_name = format!("{}-{stem}", cal.name);
        let (vehicle, scenario) =
            fitted_files(case, &scenario_name, &cal.name, &vehicle_file, &header)?;
        write_atomic(&out.join(&vehicle_file), vehicle.as_bytes())?;
        write_atomic(
            &out.join(format!("{stem}-scenario.toml")),
            scenario.as_bytes(),
        )?;
    }
    let text = report.text();
    write_atomic(&out.join("fit.txt"), text.as_bytes())?;
    write_atomic(
        &out.join("fit.json"),
        serde_json::to_string_pretty(&report)?.as_bytes(),
    )?;
    println!("{text}");
    println!(
        "wrote {}/fit.txt, fit.json and the fitted files of {} cases",
        out.display(),
        fitted.len()
    );
    Ok(())
}
