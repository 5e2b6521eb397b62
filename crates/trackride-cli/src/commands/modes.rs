//! `trackride modes VEHICLE`: linear modes about static equilibrium (damped and undamped),
//! labelled by dominant motion, and the transmissibility from terrain to the driver.

use crate::files::{OutputDir, write_atomic};
use crate::loading;
use anyhow::{Result, anyhow};
use serde_json::json;
use std::path::PathBuf;
use trackride_core::units::M_S_PER_KMH;
use trackride_linear::response::{
    FrequencyResponse, TerrainInput, driver_response, log_frequencies,
};
use trackride_linear::{LinearisationParameters, ModalInertia, Mode, linearise, modal_analysis};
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
    if !(a.speed_kmh.is_finite() && a.speed_kmh > 0.0) {
        return Err(anyhow!(
            "--speed-kmh: must be a positive number, got {}",
            a.speed_kmh
        ));
    }
    let (_, vehicle) = loading::vehicle(&a.vehicle)?;
    let prepared = loading::prepare(&a.vehicle, vehicle.clone())?;
    let lp = LinearisationParameters::default();
    let equations = trackride_scenario::Equations::build(a.model.kind(), &prepared)
        .map_err(|e| anyhow!("{}: {e}", a.vehicle.display()))?;
    let lin = linearise(equations.formulation(&prepared), &lp)
        .map_err(|e| anyhow!("{}: {e}", a.vehicle.display()))?;
    let w = ModalInertia::of_vehicle(&vehicle, &prepared.model.static_arm_angles());
    let modes = modal_analysis(&lin, &w).map_err(|e| anyhow!("{}: {e}", a.vehicle.display()))?;
    let speed = a.speed_kmh * M_S_PER_KMH;
    let freqs = log_frequencies(0.1, 50.0, 160);
    let all = driver_response(
        &lin,
        &TerrainInput::all_wheels(&prepared.path, speed),
        &freqs,
    )?;
    let single = driver_response(&lin, &TerrainInput::Station(0), &freqs)?;
    let report = json!({
        "vehicle": a.vehicle.display().to_string(),
        "model": a.model.kind(),
        "jacobian_step": lin.step,
        "jacobian_step_convergence": lin.step_convergence,
        "modes": modes.damped,
        "undamped_modes": modes.undamped,
        "overdamped_decay_rates_1_s": modes.overdamped_decay_rates_1_s,
        "transmissibility": {
            "output": "driver vertical acceleration / (ω² × terrain height)",
            "all_wheels": { "speed_kmh": a.speed_kmh, "tracks": "identical left and right, each wheel delayed by its distance behind the leading wheel", "response": all },
            "station_L1": { "input": "terrain under station L1 only", "response": single },
        },
    });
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
        equations.formulation(&prepared).name()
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
    let (fa, ta) = peak(&all);
    let (fs, ts) = peak(&single);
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
