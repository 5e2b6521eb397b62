//! The ride-limited speed on a random course: the speed at which the driver's absorbed power
//! (`trackride_comfort::absorbed_power`, MODEL.md §7), averaged over several realisations of
//! the course, reaches 6 W (NRMM).

use crate::course::Course;
use crate::error::{MobilityError, invalid, positive};
use crate::search::{Limit, LimitSearch};
use trackride_core::IntegratorChoice;
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::units::M_S_PER_KMH;
use trackride_core::{Observer, RunParameters, Sample, SimulationError};
use trackride_scenario::VehicleModel;

/// The NRMM absorbed-power ride limit, W.
pub const SIX_WATTS: f64 = 6.0;

/// Settings of the absorbed-power runs.
#[derive(Debug, Clone, PartialEq)]
pub struct AbsorbedPowerParameters {
    /// Realisations of an RMS course averaged at each speed (a measured course is run once).
    pub seeds: Vec<u64>,
    /// Length of the statistics window after every wheel is past the fade-in, s.
    pub statistics_s: f64,
    pub output_rate_hz: f64,
    pub integrator: IntegratorChoice,
    pub threshold_w: f64,
}

impl Default for AbsorbedPowerParameters {
    /// Four seeds of 20 s each (80 s of ride per speed), Dopri5 at 1e-6 with steps ≤ 2 ms.
    fn default() -> AbsorbedPowerParameters {
        AbsorbedPowerParameters {
            seeds: vec![1, 2, 3, 4],
            statistics_s: 20.0,
            output_rate_hz: 500.0,
            integrator: IntegratorChoice::dopri5(AdaptiveParameters {
                rtol: 1e-6,
                atol: 1e-6,
                max_step_s: 0.002,
                ..AdaptiveParameters::default()
            }),
            threshold_w: SIX_WATTS,
        }
    }
}

/// Absorbed power at one speed: the mean, and each realisation's (infinite for a run the
/// vehicle could not survive: gas exhausted, non-finite state, step underflow).
#[derive(Debug, Clone, PartialEq)]
pub struct AbsorbedPower {
    pub mean_w: f64,
    pub per_seed_w: Vec<f64>,
}

/// Keeps the driver's acceleration after `from_s`.
struct DriverAcc {
    from_s: f64,
    acc_m_s2: Vec<f64>,
}

impl Observer for DriverAcc {
    fn observe(&mut self, s: &Sample<'_>) {
        if s.t_s >= self.from_s - 1e-9 {
            self.acc_m_s2.push(s.driver_acc_m_s2);
        }
    }
}

impl AbsorbedPowerParameters {
    pub fn check(&self) -> Result<(), MobilityError> {
        if self.seeds.is_empty() {
            return Err(invalid("seeds", "must list at least one seed".into()));
        }
        positive("statistics_s", self.statistics_s)?;
        positive("output_rate_hz", self.output_rate_hz)?;
        positive("threshold_w", self.threshold_w)?;
        Ok(())
    }

    /// Driver's absorbed power on `course` at `speed_kmh`.
    pub fn absorbed_power(
        &self,
        vehicle: &VehicleModel,
        course: &Course,
        speed_kmh: f64,
    ) -> Result<AbsorbedPower, MobilityError> {
        self.check()?;
        let v = positive("speed_kmh", speed_kmh)? * M_S_PER_KMH;
        let runs: Vec<_> = match course {
            Course::Rms(c) => self
                .seeds
                .iter()
                .map(|&seed| (c.terrain(seed), None))
                .collect(),
            Course::Measured(m) => vec![(m.terrain(), Some(&m.profile))],
        };
        let mut per_seed_w = Vec::with_capacity(runs.len());
        for (terrain, measured) in runs {
            let from_s = vehicle.prepared.statistics_start_s(terrain.ramp_m, v);
            let duration_s = from_s + self.statistics_s;
            let length_m = match measured {
                // A measured course limits the run to its length.
                Some(p) => p.length_m(),
                None => vehicle.prepared.terrain_length_m(v, duration_s),
            };
            // Half a metre short of the end, so the run never asks past the last sample.
            let duration_s = duration_s.min((length_m - 0.5) / v);
            if duration_s - from_s < 2.0 {
                return Err(invalid(
                    "course",
                    format!(
                        "{length_m:.0} m of course leaves under 2 s of statistics at {speed_kmh} km/h after the fade-in"
                    ),
                ));
            }
            let profiles = terrain.build(length_m, measured)?;
            let params = RunParameters {
                speed_m_s: v,
                duration_s,
                output_rate_hz: self.output_rate_hz,
                integrator: self.integrator,
            };
            let mut acc = DriverAcc {
                from_s,
                acc_m_s2: Vec::new(),
            };
            let w = match vehicle.run(&profiles.enveloped, &params, &mut acc) {
                Ok(_) => trackride_comfort::absorbed_power::absorbed_power_w(
                    &acc.acc_m_s2,
                    self.output_rate_hz,
                )
                .map_err(|e| MobilityError::Signal(e.to_string()))?,
                Err(e) => survivable(e, speed_kmh)?,
            };
            per_seed_w.push(w);
        }
        let mean_w = per_seed_w.iter().sum::<f64>() / per_seed_w.len() as f64;
        Ok(AbsorbedPower { mean_w, per_seed_w })
    }

    /// The lowest speed where the mean absorbed power reaches `threshold_w`.
    pub fn limit(
        &self,
        vehicle: &VehicleModel,
        course: &Course,
        search: &LimitSearch,
    ) -> Result<Limit, MobilityError> {
        self.check()?;
        Ok(search.find(self.threshold_w, |v| {
            self.absorbed_power(vehicle, course, v).map(|p| p.mean_w)
        })?)
    }
}

/// A run that ended because the vehicle met its physical limits counts as past any ride
/// limit (+∞); a terrain too short is a real error.
pub(crate) fn survivable(e: SimulationError, speed_kmh: f64) -> Result<f64, MobilityError> {
    match e {
        SimulationError::GasExhausted { .. }
        | SimulationError::NonFinite { .. }
        | SimulationError::StepUnderflow { .. } => Ok(f64::INFINITY),
        SimulationError::TerrainTooShort { .. } => Err(MobilityError::Simulation {
            speed_kmh,
            source: e,
        }),
    }
}
