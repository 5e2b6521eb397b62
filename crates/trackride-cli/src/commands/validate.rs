//! `trackride validate SCENARIO`: the paper formulation against the independent multibody
//! formulation on the scenario's terrain: bounce-acceleration PSDs at the CG (the paper's
//! Fig. 2 analogue), Table-2 metrics and linear modes side by side, differences explained.

use crate::files::{OutputDir, write_atomic};
use anyhow::{Result, anyhow};
use std::path::PathBuf;
use trackride_core::RunParameters;
use trackride_frontend::loading::{self, DEFAULT_SCENARIO};
use trackride_plot::{Series, psd};
use trackride_validate::compare::{ComparisonParameters, compare};

#[derive(clap::Args)]
pub struct Args {
    /// Scenario file (TOML); default: the paper's case A on the calibrated road (built in).
    scenario: Option<PathBuf>,
    /// Output directory for validate.json and bounce_psd.png [default: out/<scenario name>-validate].
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print the report as JSON.
    #[arg(long)]
    json: bool,
}

pub fn run(a: Args) -> Result<()> {
    let path = a
        .scenario
        .clone()
        .unwrap_or_else(|| PathBuf::from(DEFAULT_SCENARIO));
    let l = loading::scenario(&path)?;
    let sc = &l.scenario;
    let prepared = loading::prepare(&l.vehicle_path, l.vehicle.clone())?;
    let profiles = sc
        .terrain
        .build(
            prepared.terrain_length_m(sc.speed_m_s, sc.duration_s),
            l.measured.as_ref(),
        )
        .map_err(|e| anyhow!("{}: terrain: {e}", path.display()))?;
    let params = RunParameters {
        speed_m_s: sc.speed_m_s,
        duration_s: sc.duration_s,
        output_rate_hz: sc.output_rate_hz,
        integrator: sc.integrator,
    };
    let stats_from = prepared.statistics_start_s(sc.terrain.ramp_m, sc.speed_m_s);
    let report = compare(
        &l.vehicle,
        &profiles.enveloped,
        &params,
        stats_from,
        &ComparisonParameters::default(),
    )
    .map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let name = if sc.name.is_empty() {
        path.file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "run".into())
    } else {
        sc.name.clone()
    };
    let dir = a
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out").join(format!("{name}-validate")));
    let out = OutputDir::create(&dir)?;
    let text = serde_json::to_string_pretty(&report)?;
    write_atomic(&out.join("validate.json"), text.as_bytes())?;
    let (pp, mp) = (
        &report.paper.bounce_acc_psd,
        &report.multibody.bounce_acc_psd,
    );
    psd(
        &out.join("bounce_psd.png"),
        "CG bounce acceleration: paper vs multibody formulation",
        "PSD ((m/s²)²/Hz)",
        (0.1, (sc.output_rate_hz / 2.0).min(50.0)),
        &[
            Series {
                label: "paper equations",
                x: &pp.freq_hz,
                y: &pp.density,
            },
            Series {
                label: "multibody (Lagrange)",
                x: &mp.freq_hz,
                y: &mp.density,
            },
        ],
    )?;
    out.keep();
    if a.json {
        println!("{text}");
        return Ok(());
    }
    println!(
        "Validation of {} ({} s at {:.1} km/h)",
        path.display(),
        sc.duration_s,
        sc.speed_m_s * 3.6
    );
    println!("\nTable-2 metrics (statistics from {stats_from:.2} s):");
    println!(
        "  {:<24} {:>12} {:>12} {:>9}",
        "metric", "paper", "multibody", "diff %"
    );
    for m in &report.metrics {
        println!(
            "  {:<24} {:>12.4} {:>12.4} {:>+9.2}",
            m.name, m.paper, m.multibody, m.difference_percent
        );
    }
    println!("\nUndamped linear modes, paired by shape (MAC):");
    println!(
        "  {:<44} {:>10} {:>10} {:>8} {:>6}",
        "paper mode", "paper Hz", "mb Hz", "diff %", "MAC"
    );
    for p in &report.linear.undamped {
        println!(
            "  {:<44} {:>10.3} {:>10.3} {:>+8.2} {:>6.3}",
            p.paper_label, p.paper_hz, p.multibody_hz, p.difference_percent, p.mac
        );
    }
    println!("\nDamped hull modes (frequency, damping ratio):");
    for p in report
        .linear
        .damped
        .iter()
        .filter(|p| p.paper_label.starts_with("hull"))
    {
        println!(
            "  {:<20} paper {:.3} Hz ζ {:.3}   multibody {:.3} Hz ζ {:.3}",
            p.paper_label,
            p.paper_hz,
            p.paper_damping_ratio,
            p.multibody_hz,
            p.multibody_damping_ratio
        );
    }
    println!("\nWhy they differ:");
    for e in &report.linear.explanations {
        println!("  - {}: {}", e.topic, e.text);
    }
    println!("\nwrote {}/validate.json and bounce_psd.png", dir.display());
    Ok(())
}
