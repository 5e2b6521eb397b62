//! The linear modes of a vehicle about static equilibrium and the driver's transmissibility,
//! as `trackride modes --json` prints them and `trackride.modes` returns them.

use anyhow::{Result, anyhow};
use serde_json::{Value, json};
use std::path::Path;
use trackride_core::Prepared;
use trackride_core::units::M_S_PER_KMH;
use trackride_linear::response::{
    FrequencyResponse, TerrainInput, driver_response, log_frequencies,
};
use trackride_linear::{
    Linearisation, LinearisationParameters, ModalAnalysis, ModalInertia, linearise, modal_analysis,
};
use trackride_scenario::{Equations, ModelKind};

/// The modes of one vehicle and its transmissibility at one speed.
pub struct ModesAnalysis {
    pub lin: Linearisation,
    pub modes: ModalAnalysis,
    /// Every wheel over identical tracks, each delayed by its distance behind the first.
    pub all: FrequencyResponse,
    /// The terrain under station L1 only.
    pub single: FrequencyResponse,
    /// The name of the equations linearised.
    pub formulation: String,
    pub speed_kmh: f64,
    pub model: ModelKind,
}

/// Linearise `model`'s equations of `prepared` (the vehicle of `path`, for messages) and
/// analyse them; the all-wheel input at `speed_kmh`.
pub fn analyse(
    path: &Path,
    prepared: &Prepared,
    model: ModelKind,
    speed_kmh: f64,
) -> Result<ModesAnalysis> {
    if !(speed_kmh.is_finite() && speed_kmh > 0.0) {
        return Err(anyhow!(
            "--speed-kmh: must be a positive number, got {speed_kmh}"
        ));
    }
    let lp = LinearisationParameters::default();
    let equations =
        Equations::build(model, prepared).map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let formulation = equations.formulation(prepared);
    let lin = linearise(formulation, &lp).map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let w = ModalInertia::of_vehicle(&prepared.vehicle, &prepared.model.static_arm_angles());
    let modes = modal_analysis(&lin, &w).map_err(|e| anyhow!("{}: {e}", path.display()))?;
    let freqs = log_frequencies(0.1, 50.0, 160);
    let all = driver_response(
        &lin,
        &TerrainInput::all_wheels(&prepared.path, speed_kmh * M_S_PER_KMH),
        &freqs,
    )?;
    let single = driver_response(&lin, &TerrainInput::Station(0), &freqs)?;
    Ok(ModesAnalysis {
        formulation: formulation.name().to_string(),
        lin,
        modes,
        all,
        single,
        speed_kmh,
        model,
    })
}

impl ModesAnalysis {
    /// The `modes --json` document; `vehicle` names the vehicle file.
    pub fn document(&self, vehicle: &Path) -> Value {
        json!({
            "vehicle": vehicle.display().to_string(),
            "model": self.model,
            "jacobian_step": self.lin.step,
            "jacobian_step_convergence": self.lin.step_convergence,
            "modes": self.modes.damped,
            "undamped_modes": self.modes.undamped,
            "overdamped_decay_rates_1_s": self.modes.overdamped_decay_rates_1_s,
            "transmissibility": {
                "output": "driver vertical acceleration / (ω² × terrain height)",
                "all_wheels": { "speed_kmh": self.speed_kmh, "tracks": "identical left and right, each wheel delayed by its distance behind the leading wheel", "response": self.all },
                "station_L1": { "input": "terrain under station L1 only", "response": self.single },
            },
        })
    }
}
