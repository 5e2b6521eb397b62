//! The control laws of MODEL.md §10, one module each: the semi-active laws command a damper
//! coefficient c_vert (vertical-equivalent at the wheel, N s/m) in place of the passive
//! damper, the active laws a force F_a (N, up on the hull, down on the wheel) beside the
//! passive unit. A law sees one station's velocities (and, for state feedback, the whole
//! state). A new law is a module here plus its variant of `Law`.

mod active_skyhook;
mod groundhook;
mod hybrid;
mod lqr_feedback;
mod on_off_skyhook;
mod skyhook;

pub use active_skyhook::ActiveSkyhook;
pub use groundhook::Groundhook;
pub use hybrid::Hybrid;
pub use lqr_feedback::LqrFeedback;
pub use on_off_skyhook::OnOffSkyhook;
pub use skyhook::Skyhook;

use trackride_core::control::StationVelocities;

/// What a law commands at a station.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Demand {
    /// A semi-active damper coefficient, N s/m, before clipping to [c_min, c_max].
    Damping(f64),
    /// An active force, N, before clipping to ±F_max.
    Force(f64),
}

/// A law at one station.
pub trait StationLaw {
    /// The demand for the station's velocities `v` (station `k` of the state `y`).
    fn demand(&self, k: usize, y: &[f64], v: &StationVelocities) -> Demand;
    /// The law's switching state, 0..=3 (e.g. skyhook's v_s (v_s - v_w) > 0 as 1): the
    /// integrator shortens steps across its changes as across a contact.
    fn switch_state(&self, v: &StationVelocities) -> u64;
    /// Whether `demand` reads the station's velocities (state feedback reads only y): the
    /// controller skips computing them otherwise.
    fn reads_velocities(&self) -> bool {
        true
    }
}

/// The laws (registration: one variant per module).
#[derive(Clone, Debug, PartialEq)]
pub enum Law {
    Skyhook(Skyhook),
    Groundhook(Groundhook),
    Hybrid(Hybrid),
    OnOffSkyhook(OnOffSkyhook),
    ActiveSkyhook(ActiveSkyhook),
    Lqr(LqrFeedback),
}

impl Law {
    fn inner(&self) -> &dyn StationLaw {
        match self {
            Law::Skyhook(l) => l,
            Law::Groundhook(l) => l,
            Law::Hybrid(l) => l,
            Law::OnOffSkyhook(l) => l,
            Law::ActiveSkyhook(l) => l,
            Law::Lqr(l) => l,
        }
    }

    /// Whether the law commands a force (active) rather than a damper coefficient.
    pub fn is_active(&self) -> bool {
        matches!(self, Law::ActiveSkyhook(_) | Law::Lqr(_))
    }

    /// The law's name in scenario files.
    pub fn name(&self) -> &'static str {
        match self {
            Law::Skyhook(_) => "skyhook",
            Law::Groundhook(_) => "groundhook",
            Law::Hybrid(_) => "hybrid",
            Law::OnOffSkyhook(_) => "on-off-skyhook",
            Law::ActiveSkyhook(_) => "active-skyhook",
            Law::Lqr(_) => "lqr",
        }
    }
}

impl StationLaw for Law {
    fn demand(&self, k: usize, y: &[f64], v: &StationVelocities) -> Demand {
        self.inner().demand(k, y, v)
    }
    fn switch_state(&self, v: &StationVelocities) -> u64 {
        self.inner().switch_state(v)
    }
    fn reads_velocities(&self) -> bool {
        self.inner().reads_velocities()
    }
}

/// Skyhook's condition v_s (v_s - v_w) > 0: the hull moves away from the wheel in the
/// direction it moves in absolute terms, so a damper force can oppose its absolute motion.
pub(crate) fn skyhook_on(v: &StationVelocities) -> bool {
    v.hull_m_s * (v.hull_m_s - v.wheel_m_s) > 0.0
}

/// Groundhook's condition v_w (v_w - v_s) > 0.
pub(crate) fn groundhook_on(v: &StationVelocities) -> bool {
    v.wheel_m_s * (v.wheel_m_s - v.hull_m_s) > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(hull: f64, wheel: f64) -> StationVelocities {
        StationVelocities {
            hull_m_s: hull,
            wheel_m_s: wheel,
        }
    }

    fn damping(l: &Law, s: &StationVelocities) -> f64 {
        match l.demand(0, &[], s) {
            Demand::Damping(c) => c,
            Demand::Force(_) => panic!("a semi-active law"),
        }
    }

    /// Karnopp's laws (MODEL.md §10): the skyhook damper force c_vert (v_s - v_w) equals the
    /// sky damper's c_sky v_s where it can be produced, and 0 elsewhere.
    #[test]
    fn semi_active_laws_follow_karnopp() {
        let sky = Law::Skyhook(Skyhook {
            c_sky_n_s_per_m: 6e4,
        });
        let s = v(0.3, 0.1);
        assert!((damping(&sky, &s) * (0.3 - 0.1) - 6e4 * 0.3).abs() < 1e-9);
        assert_eq!(damping(&sky, &v(0.3, 0.5)), 0.0);
        assert!(sky.switch_state(&s) == 1 && sky.switch_state(&v(0.3, 0.5)) == 0);
        let gnd = Law::Groundhook(Groundhook {
            c_ground_n_s_per_m: 3e4,
        });
        let s = v(0.1, 0.4);
        assert!((damping(&gnd, &s) * (0.4 - 0.1) - 3e4 * 0.4).abs() < 1e-9);
        assert_eq!(damping(&gnd, &v(0.4, 0.1)), 0.0);
        let hybrid = |sigma: f64| {
            Law::Hybrid(Hybrid {
                sigma,
                c_sky_n_s_per_m: 6e4,
                c_ground_n_s_per_m: 3e4,
            })
        };
        let s = v(0.3, 0.1);
        assert_eq!(damping(&hybrid(1.0), &s), damping(&sky, &s));
        let s = v(0.1, 0.4);
        assert_eq!(damping(&hybrid(0.0), &s), damping(&gnd, &s));
        let onoff = Law::OnOffSkyhook(OnOffSkyhook {
            c_min_n_s_per_m: 1e3,
            c_max_n_s_per_m: 5e4,
        });
        assert_eq!(damping(&onoff, &v(0.3, 0.1)), 5e4);
        assert_eq!(damping(&onoff, &v(0.3, 0.5)), 1e3);
    }

    #[test]
    fn active_skyhook_opposes_the_hull_velocity() {
        let l = Law::ActiveSkyhook(ActiveSkyhook {
            c_sky_n_s_per_m: 2e4,
        });
        assert_eq!(l.demand(0, &[], &v(0.5, -1.0)), Demand::Force(-1e4));
        assert!(l.is_active());
    }
}
