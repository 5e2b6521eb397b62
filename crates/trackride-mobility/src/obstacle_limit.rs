//! The obstacle-limited speed: the speed at which the driver's peak vertical acceleration,
//! low-passed at 30 Hz, reaches 2.5 g crossing a half-round (or any other obstacle) on an
//! otherwise flat road (NRMM). The vehicle starts at rest in static equilibrium, so before
//! the obstacle nothing moves.

use crate::absorbed_power_limit::survivable;
use crate::error::{MobilityError, positive};
use crate::lowpass::{FilterPhase, SHOCK_CORNER_HZ};
use crate::search::{Limit, LimitSearch};
use crate::shock::{ShockMetrics, ShockRecorder};
use trackride_core::IntegratorChoice;
use trackride_core::RunParameters;
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::units::M_S_PER_KMH;
use trackride_scenario::VehicleModel;
use trackride_terrain::spec::{DEFAULT_PITCH_M, DEFAULT_RADIUS_M};
use trackride_terrain::{
    Envelope, Obstacle, ObstacleShape, ObstacleTracks, Roughness, Terrain, Tracks,
};

/// The NRMM obstacle-shock limit, g.
pub const TWO_AND_A_HALF_G: f64 = 2.5;

/// One obstacle crossing and its numerical settings.
#[derive(Debug, Clone, PartialEq)]
pub struct ObstacleCrossing {
    pub shape: ObstacleShape,
    pub tracks: ObstacleTracks,
    /// Flat road before the obstacle's leading edge, m from the leading wheel's start.
    pub approach_m: f64,
    /// Time simulated after the trailing wheel has left the obstacle, s.
    pub settle_s: f64,
    /// Grid of the obstacle road: fine enough to resolve a 4 in half-round.
    pub spacing_m: f64,
    pub envelope: Envelope,
    pub output_rate_hz: f64,
    pub integrator: IntegratorChoice,
    pub corner_hz: f64,
    pub phase: FilterPhase,
    pub threshold_g: f64,
}

impl ObstacleCrossing {
    /// A crossing of `shape` on both tracks with the default settings (2 m approach, 1.5 s
    /// settling, 0.01 m grid, disc envelope, 1 kHz output, causal 30 Hz filter, 2.5 g).
    pub fn new(shape: ObstacleShape) -> ObstacleCrossing {
        ObstacleCrossing {
            shape,
            tracks: ObstacleTracks::Both,
            approach_m: 2.0,
            settle_s: 1.5,
            spacing_m: 0.01,
            envelope: Envelope::Disc {
                radius_m: DEFAULT_RADIUS_M,
                pitch_m: DEFAULT_PITCH_M,
            },
            output_rate_hz: 1000.0,
            integrator: IntegratorChoice::dopri5(AdaptiveParameters {
                rtol: 1e-6,
                atol: 1e-6,
                max_step_s: 0.002,
                ..AdaptiveParameters::default()
            }),
            corner_hz: SHOCK_CORNER_HZ,
            phase: FilterPhase::Causal,
            threshold_g: TWO_AND_A_HALF_G,
        }
    }

    pub fn check(&self) -> Result<(), MobilityError> {
        self.obstacle()
            .check()
            .map_err(|e| MobilityError::InvalidParameter {
                // The obstacle's leading edge is where the approach ends.
                field: if e.field == "at_m" {
                    "approach_m"
                } else {
                    e.field
                },
                reason: e.reason,
            })?;
        positive("settle_s", self.settle_s)?;
        positive("spacing_m", self.spacing_m)?;
        positive("output_rate_hz", self.output_rate_hz)?;
        positive("threshold_g", self.threshold_g)?;
        if !(self.corner_hz > 0.0 && self.corner_hz < 0.5 * self.output_rate_hz) {
            return Err(MobilityError::InvalidParameter {
                field: "corner_hz",
                reason: format!(
                    "must be positive and below half of output_rate_hz = {} (got {})",
                    self.output_rate_hz, self.corner_hz
                ),
            });
        }
        Ok(())
    }

    fn obstacle(&self) -> Obstacle {
        Obstacle {
            shape: self.shape,
            at_m: self.approach_m,
            tracks: self.tracks,
        }
    }

    /// The flat road carrying the obstacle.
    pub fn terrain(&self) -> Terrain {
        Terrain {
            roughness: Roughness::Flat,
            tracks: Tracks::Independent,
            spacing_m: self.spacing_m,
            ramp_m: 0.0,
            seed: 0,
            envelope: self.envelope,
            obstacles: vec![self.obstacle()],
        }
    }

    /// Runs the crossing at `speed_kmh`. None when the vehicle does not survive it (gas
    /// exhausted in a bump-stop impact, or the integration broke down).
    pub fn cross(
        &self,
        vehicle: &VehicleModel,
        speed_kmh: f64,
    ) -> Result<Option<ShockMetrics>, MobilityError> {
        self.check()?;
        let v = positive("speed_kmh", speed_kmh)? * M_S_PER_KMH;
        // Past the obstacle plus the disc's reach, for the trailing wheel.
        let clear_m =
            self.approach_m + self.shape.length_m() + vehicle.prepared.path.wheelbase_m() + 1.0;
        let duration_s = clear_m / v + self.settle_s;
        let profiles = self
            .terrain()
            .build(vehicle.prepared.terrain_length_m(v, duration_s), None)?;
        let params = RunParameters {
            speed_m_s: v,
            duration_s,
            output_rate_hz: self.output_rate_hz,
            integrator: self.integrator,
        };
        let mut rec = ShockRecorder::new(vehicle.prepared.vehicle.layout);
        match vehicle.run(&profiles.enveloped, &params, &mut rec) {
            Ok(_) => {
                let m = rec
                    .finish(
                        self.corner_hz,
                        self.phase,
                        self.output_rate_hz,
                        vehicle.prepared.vehicle.gravity_m_s2,
                    )
                    .map_err(|e| MobilityError::InvalidParameter {
                        field: "corner_hz",
                        reason: e.to_string(),
                    })?;
                Ok(Some(m))
            }
            Err(e) => survivable(e, speed_kmh).map(|_| None),
        }
    }

    /// The lowest speed where the low-passed peak reaches `threshold_g`.
    pub fn limit(
        &self,
        vehicle: &VehicleModel,
        search: &LimitSearch,
    ) -> Result<Limit, MobilityError> {
        self.check()?;
        Ok(search.find(self.threshold_g, |v| {
            self.cross(vehicle, v)
                .map(|m| m.map_or(f64::INFINITY, |m| m.peak_filtered_driver_acc_g))
        })?)
    }
}
