//! `trackride modes VEHICLE`: linear modes about static equilibrium (damped and undamped),
//! labelled by dominant motion, and the transmissibility from terrain to the driver.

use crate::files::{OutputDir, write_atomic};
use anyhow::{Result, anyhow};
use std::path::PathBuf;
use trackride_frontend::loading;
use trackride_frontend::modes_document::{self, AllWheelsSpeed, ModesAnalysis};
use trackride_linear::Mode;
use trackride_linear::response::FrequencyResponse;
use trackride_plot::{Series, xy_chart};

#[derive(clap::Args)]
pub struct Args {
    /// Vehicle file (TOML).
    vehicle: PathBuf,
    /// Print JSON instead of tables.
    #[arg(long)]
    json: bool,
    /// Write modes.json and the transmissibility chart (transmissibility.png) here.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Speed for the all-wheel terrain input (wheel delays), km/h.
    #[arg(long, value_name = "V", default_value_t = 35.0)]
    speed_kmh: f64,
    /// Equations to linearise: the paper's or the multibody reference.
    #[arg(long, value_enum, default_value = "paper")]
    model: crate::commands::simulate::ModelArg,
}

fn print_modes(title: &str, modes: &[Mode]) {
    println!("{title}");
    println!(
        "  {:>3}  {:<48} {:>10} {:>8}  {:>6} {:>6} {:>6} {:>6}",
        "#", "label", "freq (Hz)", "zeta", "bounce", "pitch", "roll", "wheels"
    );
    for (i, m) in modes.iter().enumerate() {
        let e = &m.energy_share;
        println!(
            "  {:>3}  {:<48} {:>10.3} {:>8.3}  {:>6.2} {:>6.2} {:>6.2} {:>6.2}",
            i + 1,
            m.label,
            m.frequency_hz,
            m.damping_ratio,
            e.bounce,
            e.pitch,
            e.roll,
            e.wheels
        );
    }
}

fn peak(r: &FrequencyResponse) -> (f64, f64) {
    r.frequency_hz
        .iter()
        .zip(&r.transmissibility)
        .fold((0.0, 0.0), |a, (f, t)| if *t > a.1 { (*f, *t) } else { a })
}

pub fn run(a: Args) -> Result<()> {
    let (_, vehicle) = loading::vehicle(&a.vehicle)?;
    let prepared = loading::prepare(&a.vehicle, vehicle)?;
    let speed = AllWheelsSpeed::from_kmh(a.speed_kmh).map_err(|e| anyhow!("--speed-kmh: {e}"))?;
    let analysis = modes_document::analyse(&a.vehicle, &prepared, a.model.kind(), speed)?;
    let report = analysis.document(&a.vehicle);
    let ModesAnalysis {
        lin,
        modes,
        all,
        single,
        formulation,
        ..
    } = &analysis;
    let text = serde_json::to_string_pretty(&report)?;
    if let Some(dir) = &a.out {
        let out = OutputDir::create(dir)?;
        write_atomic(&out.join("modes.json"), text.as_bytes())?;
        xy_chart(
            &out.join("transmissibility.png"),
            "Driver vertical transmissibility",
            "frequency (Hz)",
            "|a_driver| / (ω² |z_road|)",
            &[
                Series {
                    label: &format!("all wheels, {} km/h", a.speed_kmh),
                    x: &all.frequency_hz,
                    y: &all.transmissibility,
                },
                Series {
                    label: "station L1 only",
                    x: &single.frequency_hz,
                    y: &single.transmissibility,
                },
            ],
            true,
            true,
        )?;
        out.keep();
    }
    if a.json {
        println!("{text}");
        return Ok(());
    }
    println!(
        "Linear modes of {} about static equilibrium ({} equations)",
        a.vehicle.display(),
        formulation
    );
    println!(
        "(Jacobian by central differences, step {:.0e}; change against step {:.0e}: {:.1e} relative)",
        lin.step,
        10.0 * lin.step,
        lin.step_convergence
    );
    print_modes(
        &format!(
            "Damped modes (eigenvalues of the {}-state matrix; frequency |λ|/2π):",
            lin.state_matrix.nrows()
        ),
        &modes.damped,
    );
    print_modes("Undamped modes (M⁻¹K):", &modes.undamped);
    if !modes.overdamped_decay_rates_1_s.is_empty() {
        println!(
            "Overdamped motions, decay rates (1/s): {:?}",
            modes.overdamped_decay_rates_1_s
        );
    }
    let (fa, ta) = peak(all);
    let (fs, ts) = peak(single);
    println!(
        "Transmissibility peak: all wheels at {} km/h {ta:.2} at {fa:.2} Hz; station L1 only {ts:.3} at {fs:.2} Hz",
        a.speed_kmh
    );
    if let Some(dir) = &a.out {
        println!(
            "wrote {}/modes.json and transmissibility.png",
            dir.display()
        );
    }
    Ok(())
}
