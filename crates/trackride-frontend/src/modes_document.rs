//! The linear modes of a vehicle about static equilibrium and the driver's transmissibility,
//! as `trackride modes --json` prints them and `trackride.modes` returns them; the settings
//! are checked here, each front end naming them as it spells them.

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

/// The speed of the all-wheel terrain input, km/h: finite and positive (each wheel's input
/// is the leading wheel's, delayed by its distance behind it over this speed).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AllWheelsSpeed(f64);

/// A speed that cannot be the all-wheel input's, km/h; each front end names its own setting
/// (a flag, a keyword argument) before the reason.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotAPositiveSpeed(pub f64);

impl std::fmt::Display for NotAPositiveSpeed {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "must be a positive number, got {}", self.0)
    }
}

impl std::error::Error for NotAPositiveSpeed {}

impl AllWheelsSpeed {
    pub fn from_kmh(speed_kmh: f64) -> Result<AllWheelsSpeed, NotAPositiveSpeed> {
        if speed_kmh.is_finite() && speed_kmh > 0.0 {
            Ok(AllWheelsSpeed(speed_kmh))
        } else {
            Err(NotAPositiveSpeed(speed_kmh))
        }
    }

    pub fn kmh(self) -> f64 {
        self.0
    }
}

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
/// analyse them; the all-wheel input at `speed`.
pub fn analyse(
    path: &Path,
    prepared: &Prepared,
    model: ModelKind,
    speed: AllWheelsSpeed,
) -> Result<ModesAnalysis> {
    let speed_kmh = speed.kmh();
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
    /// The modes document (`trackride modes --json`, `trackride.modes`); `vehicle` names the
    /// vehicle file.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_all_wheel_speed_is_finite_and_positive_and_its_error_names_no_setting() {
        assert_eq!(AllWheelsSpeed::from_kmh(20.0).unwrap().kmh(), 20.0);
        for bad in [0.0, -5.0, f64::NAN, f64::INFINITY] {
            let e = AllWheelsSpeed::from_kmh(bad).unwrap_err().to_string();
            assert_eq!(e, format!("must be a positive number, got {bad}"));
        }
    }
}
