//! What an evaluation finds at each station, for outputs, contact statistics and the
//! integrator's event control: one array per quantity (`StationRecords`), so the evaluation
//! stores whole vectors, and one value per station (`StationState`) for readers.

use crate::vehicle::MAX_STATIONS;

/// One station's results of an evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct StationState {
    /// γ = ρ + ψ, rad.
    pub arm_angle_rad: f64,
    /// Ground contact force N - F, N (≥ 0 with lift-off).
    pub contact_force_n: f64,
    /// Gas pressure above atmospheric, Pa (0 for a unit without gas).
    pub gas_gauge_pressure_pa: f64,
    /// The spring unit's torque about the pivot, resisting bump, N m (gas or bar).
    pub spring_torque_n_m: f64,
    /// Power the damper dissipates, W (≥ 0).
    pub damper_power_w: f64,
    /// A semi-active damper's applied vertical-equivalent coefficient, N s/m (0: passive).
    pub applied_damping_n_s_per_m: f64,
    /// An active actuator's force, N, up on the hull (0: none).
    pub actuator_force_n: f64,
    /// The power the actuator delivers to the vehicle, F_a (v_s - v_w), W: positive when it
    /// draws from its supply, negative when it absorbs.
    pub actuator_power_w: f64,
    pub on_rebound_stop: bool,
    pub on_bump_stop: bool,
    pub lifted_off: bool,
}

/// A station's contacts at one evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Contacts {
    /// On the rebound stop.
    pub rebound: bool,
    /// On the bump stop.
    pub bump: bool,
    /// The wheel is off the ground.
    pub lifted: bool,
}

/// Bits of a station's contact word: on the rebound stop, on the bump stop, lifted off (one
/// byte each, so that a vector of comparisons packs into words without shifts across lanes).
pub(crate) const REBOUND: u64 = 1;
pub(crate) const BUMP: u64 = 1 << 8;
pub(crate) const LIFTED: u64 = 1 << 16;

/// The results of one evaluation at the `len` stations of a vehicle, one array per quantity.
#[derive(Clone, Debug, PartialEq)]
pub struct StationRecords {
    len: usize,
    pub(crate) arm_angle_rad: [f64; MAX_STATIONS],
    pub(crate) contact_force_n: [f64; MAX_STATIONS],
    pub(crate) gas_gauge_pressure_pa: [f64; MAX_STATIONS],
    pub(crate) spring_torque_n_m: [f64; MAX_STATIONS],
    pub(crate) damper_power_w: [f64; MAX_STATIONS],
    pub(crate) applied_damping_n_s_per_m: [f64; MAX_STATIONS],
    pub(crate) actuator_force_n: [f64; MAX_STATIONS],
    pub(crate) actuator_power_w: [f64; MAX_STATIONS],
    /// `REBOUND | BUMP | LIFTED` bits.
    pub(crate) contacts: [u64; MAX_STATIONS],
}

impl StationRecords {
    /// Records of `len` stations (2..=24), all zero.
    pub fn new(len: usize) -> Self {
        assert!(
            len <= MAX_STATIONS,
            "{len} stations: at most {MAX_STATIONS}"
        );
        StationRecords {
            len,
            arm_angle_rad: [0.0; MAX_STATIONS],
            contact_force_n: [0.0; MAX_STATIONS],
            gas_gauge_pressure_pa: [0.0; MAX_STATIONS],
            spring_torque_n_m: [0.0; MAX_STATIONS],
            damper_power_w: [0.0; MAX_STATIONS],
            applied_damping_n_s_per_m: [0.0; MAX_STATIONS],
            actuator_force_n: [0.0; MAX_STATIONS],
            actuator_power_w: [0.0; MAX_STATIONS],
            contacts: [0; MAX_STATIONS],
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Station `k`'s results.
    pub fn get(&self, k: usize) -> StationState {
        assert!(k < self.len, "station {k} of {}", self.len);
        let c = self.contacts[k];
        StationState {
            arm_angle_rad: self.arm_angle_rad[k],
            contact_force_n: self.contact_force_n[k],
            gas_gauge_pressure_pa: self.gas_gauge_pressure_pa[k],
            spring_torque_n_m: self.spring_torque_n_m[k],
            damper_power_w: self.damper_power_w[k],
            applied_damping_n_s_per_m: self.applied_damping_n_s_per_m[k],
            actuator_force_n: self.actuator_force_n[k],
            actuator_power_w: self.actuator_power_w[k],
            on_rebound_stop: c & REBOUND != 0,
            on_bump_stop: c & BUMP != 0,
            lifted_off: c & LIFTED != 0,
        }
    }

    /// Set station `k`'s results.
    pub fn set(&mut self, k: usize, s: StationState) {
        assert!(k < self.len, "station {k} of {}", self.len);
        self.arm_angle_rad[k] = s.arm_angle_rad;
        self.contact_force_n[k] = s.contact_force_n;
        self.gas_gauge_pressure_pa[k] = s.gas_gauge_pressure_pa;
        self.spring_torque_n_m[k] = s.spring_torque_n_m;
        self.damper_power_w[k] = s.damper_power_w;
        self.applied_damping_n_s_per_m[k] = s.applied_damping_n_s_per_m;
        self.actuator_force_n[k] = s.actuator_force_n;
        self.actuator_power_w[k] = s.actuator_power_w;
        self.contacts[k] = contact_word(s.on_rebound_stop, s.on_bump_stop, s.lifted_off);
    }

    /// Every station's results, in station order.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = StationState> + '_ {
        (0..self.len).map(|k| self.get(k))
    }

    pub fn arm_angle_rad(&self) -> &[f64] {
        &self.arm_angle_rad[..self.len]
    }
    pub fn contact_force_n(&self) -> &[f64] {
        &self.contact_force_n[..self.len]
    }
    pub fn gas_gauge_pressure_pa(&self) -> &[f64] {
        &self.gas_gauge_pressure_pa[..self.len]
    }
    pub fn spring_torque_n_m(&self) -> &[f64] {
        &self.spring_torque_n_m[..self.len]
    }
    pub fn damper_power_w(&self) -> &[f64] {
        &self.damper_power_w[..self.len]
    }
    pub fn applied_damping_n_s_per_m(&self) -> &[f64] {
        &self.applied_damping_n_s_per_m[..self.len]
    }
    pub fn actuator_force_n(&self) -> &[f64] {
        &self.actuator_force_n[..self.len]
    }
    pub fn actuator_power_w(&self) -> &[f64] {
        &self.actuator_power_w[..self.len]
    }

    /// Each station's contacts, in station order.
    pub fn contacts(&self) -> impl ExactSizeIterator<Item = Contacts> + '_ {
        self.contacts[..self.len].iter().map(|&c| Contacts {
            rebound: c & REBOUND != 0,
            bump: c & BUMP != 0,
            lifted: c & LIFTED != 0,
        })
    }

    /// The contacts as bits, three per station (lifted off, rebound stop, bump stop): the
    /// regime the integrator's event control watches.
    pub fn regime(&self) -> u128 {
        self.contacts[..self.len]
            .iter()
            .enumerate()
            .fold(0, |bits, (k, &c)| {
                let b = (c & LIFTED != 0) as u128
                    | ((c & REBOUND != 0) as u128) << 1
                    | ((c & BUMP != 0) as u128) << 2;
                bits | b << (3 * k)
            })
    }
}

/// A station's contact word from its three flags.
#[inline(always)]
pub(crate) fn contact_word(rebound: bool, bump: bool, lifted: bool) -> u64 {
    ((rebound as u64) * REBOUND) | ((bump as u64) * BUMP) | ((lifted as u64) * LIFTED)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_hold_what_was_set_and_report_the_regime() {
        let mut r = StationRecords::new(3);
        let s = StationState {
            arm_angle_rad: 1.0,
            contact_force_n: 2.0,
            gas_gauge_pressure_pa: 3.0,
            spring_torque_n_m: 4.0,
            damper_power_w: 5.0,
            applied_damping_n_s_per_m: 6.0,
            actuator_force_n: 7.0,
            actuator_power_w: 8.0,
            on_rebound_stop: false,
            on_bump_stop: true,
            lifted_off: true,
        };
        r.set(2, s);
        assert_eq!(r.get(2), s);
        assert_eq!(r.get(0), StationState::default());
        assert_eq!(r.iter().count(), 3);
        assert_eq!(r.regime(), 0b101 << 6);
        assert_eq!(r.damper_power_w(), &[0.0, 0.0, 5.0]);
    }
}
