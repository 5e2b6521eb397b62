//! Run statistics (the paper's Table 2 and contact counts), accumulated online from output
//! samples after the fade-in, so memory stays flat however long the run.

use crate::simulate::{Observer, Sample};
use crate::vehicle::Layout;
use serde::Serialize;

/// Peak (max |x|) and RMS of a channel.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct PeakRms {
    peak: f64,
    sum_sq: f64,
}

impl PeakRms {
    fn add(&mut self, x: f64) {
        self.peak = self.peak.max(x.abs());
        self.sum_sq += x * x;
    }
    fn rms(&self, n: u64) -> f64 {
        if n == 0 {
            0.0
        } else {
            (self.sum_sq / n as f64).sqrt()
        }
    }
}

/// Engagements (entries into contact) and samples in contact.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
struct Contact {
    count: u64,
    samples: u64,
    was: bool,
}

impl Contact {
    fn add(&mut self, now: bool) {
        if now {
            self.samples += 1;
            if !self.was {
                self.count += 1;
            }
        }
        self.was = now;
    }
}

/// Contacts and damper work at one station over the statistics window.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct StationContacts {
    /// The station's name ("L1").
    pub id: String,
    /// The same name (kept for scripts that read it).
    pub station: String,
    pub rebound_stop_count: u64,
    pub rebound_stop_share: f64,
    pub bump_stop_count: u64,
    pub bump_stop_share: f64,
    pub lift_off_count: u64,
    pub lift_off_share: f64,
    pub peak_contact_force_n: f64,
    /// Mean power the station's damper dissipates, W.
    pub damper_power_mean_w: f64,
    /// RMS of the contact force's deviation from its static value over the static value (the
    /// dynamic load a controller trades against); 0 when the static loads are not given.
    pub dynamic_load_rms_ratio: f64,
}

/// Statistics of one run. Accelerations of the driver in g (the vehicle's g), pitch and roll
/// accelerations in rad/s² (as the paper's Table 2), displacements in m.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Summary {
    pub driver_acc_peak_g: f64,
    pub driver_acc_rms_g: f64,
    pub pitch_acc_peak: f64,
    pub pitch_acc_rms: f64,
    pub roll_acc_peak: f64,
    pub roll_acc_rms: f64,
    pub bounce_acc_rms_m_s2: f64,
    pub bounce_rms_m: f64,
    pub bounce_peak_m: f64,
    pub driver_displacement_rms_m: f64,
    pub pitch_rms_rad: f64,
    pub roll_rms_rad: f64,
    /// Mean power all dampers dissipate together, W.
    pub damper_power_mean_w: f64,
    /// Peak of the dampers' total power, W.
    pub damper_power_peak_w: f64,
    /// RMS of the dampers' total power, W.
    pub damper_power_rms_w: f64,
    /// The power active actuators deliver together, F_a (v_s - v_w) summed, W: mean, RMS,
    /// and peak of its magnitude (0 without actuators).
    pub actuator_power_mean_w: f64,
    pub actuator_power_rms_w: f64,
    pub actuator_power_peak_w: f64,
    /// The largest station's `dynamic_load_rms_ratio`.
    pub dynamic_load_rms_ratio_max: f64,
    /// Statistics cover [statistics_from_s, duration_s].
    pub statistics_from_s: f64,
    pub duration_s: f64,
    pub samples: u64,
    pub stations: Vec<StationContacts>,
}

/// Accumulates a `Summary` from samples at t ≥ `from_s`; also keeps the driver's vertical
/// acceleration history there (one channel) for the ride-comfort analysis.
#[derive(Clone, Debug)]
pub struct SummaryBuilder {
    from_s: f64,
    g: f64,
    n: u64,
    last_t: f64,
    driver: PeakRms,
    pitch_acc: PeakRms,
    roll_acc: PeakRms,
    bounce_acc: PeakRms,
    bounce: PeakRms,
    pitch: PeakRms,
    roll: PeakRms,
    driver_disp: PeakRms,
    layout: Layout,
    rebound: Vec<Contact>,
    bump: Vec<Contact>,
    lift: Vec<Contact>,
    peak_force: Vec<f64>,
    damper_energy: Vec<f64>,
    damper_total: PeakRms,
    damper_sum: f64,
    actuator_total: PeakRms,
    actuator_sum: f64,
    /// Static contact forces, N (for the dynamic load), and the sums of squared deviations.
    static_load_n: Option<Vec<f64>>,
    dynamic_load_sq: Vec<f64>,
    keep_history: bool,
    driver_acc_m_s2: Vec<f64>,
}

impl SummaryBuilder {
    /// `from_s`: start of the statistics window (the end of the fade-in); `g` for reporting in
    /// g; the vehicle's stations.
    pub fn new(from_s: f64, g: f64, layout: Layout) -> Self {
        let n = layout.count();
        SummaryBuilder {
            from_s,
            g,
            n: 0,
            last_t: 0.0,
            driver: PeakRms::default(),
            pitch_acc: PeakRms::default(),
            roll_acc: PeakRms::default(),
            bounce_acc: PeakRms::default(),
            bounce: PeakRms::default(),
            pitch: PeakRms::default(),
            roll: PeakRms::default(),
            driver_disp: PeakRms::default(),
            layout,
            rebound: vec![Contact::default(); n],
            bump: vec![Contact::default(); n],
            lift: vec![Contact::default(); n],
            peak_force: vec![0.0; n],
            damper_energy: vec![0.0; n],
            damper_total: PeakRms::default(),
            damper_sum: 0.0,
            actuator_total: PeakRms::default(),
            actuator_sum: 0.0,
            static_load_n: None,
            dynamic_load_sq: vec![0.0; n],
            keep_history: true,
            driver_acc_m_s2: Vec::new(),
        }
    }

    /// With the static contact forces (N, one a station), for the dynamic-load statistics.
    pub fn with_static_loads(mut self, loads: Vec<f64>) -> Self {
        assert_eq!(
            loads.len(),
            self.layout.count(),
            "one static load a station"
        );
        self.static_load_n = Some(loads);
        self
    }

    /// Whether the sample at `t_s` is in the statistics window (and the driver record).
    pub fn keeps(&self, t_s: f64) -> bool {
        t_s >= self.from_s - 1e-9
    }

    /// Length of the driver record a run of `duration_s` at `rate_hz` leaves (the samples at
    /// t = i / rate that `keeps`): what the comfort analysis will be given.
    pub fn kept_samples(&self, duration_s: f64, rate_hz: f64) -> usize {
        (0..crate::simulate::output_samples(duration_s, rate_hz))
            .filter(|&i| self.keeps(crate::simulate::output_time_s(i, rate_hz)))
            .count()
    }

    /// As `new`, without keeping the driver's acceleration history: constant memory however
    /// long the run (for sweeps that need only the statistics).
    pub fn statistics_only(from_s: f64, g: f64, layout: Layout) -> Self {
        SummaryBuilder {
            keep_history: false,
            ..SummaryBuilder::new(from_s, g, layout)
        }
    }

    /// The driver's vertical acceleration over the statistics window, m/s².
    pub fn driver_acc_m_s2(&self) -> &[f64] {
        &self.driver_acc_m_s2
    }

    /// Take the driver's acceleration history.
    pub fn into_driver_acc(self) -> Vec<f64> {
        self.driver_acc_m_s2
    }

    /// Take the driver's acceleration history, leaving it empty.
    pub fn take_driver_acc(&mut self) -> Vec<f64> {
        std::mem::take(&mut self.driver_acc_m_s2)
    }

    fn dynamic_load_ratio(&self, k: usize, n: u64) -> f64 {
        match &self.static_load_n {
            Some(loads) if n > 0 && loads[k] > 0.0 => {
                (self.dynamic_load_sq[k] / n as f64).sqrt() / loads[k]
            }
            _ => 0.0,
        }
    }

    pub fn finish(&self) -> Summary {
        let n = self.n;
        let mean = |sum: f64| if n == 0 { 0.0 } else { sum / n as f64 };
        let share = |c: &Contact| {
            if n == 0 {
                0.0
            } else {
                c.samples as f64 / n as f64
            }
        };
        Summary {
            driver_acc_peak_g: self.driver.peak / self.g,
            driver_acc_rms_g: self.driver.rms(n) / self.g,
            pitch_acc_peak: self.pitch_acc.peak,
            pitch_acc_rms: self.pitch_acc.rms(n),
            roll_acc_peak: self.roll_acc.peak,
            roll_acc_rms: self.roll_acc.rms(n),
            bounce_acc_rms_m_s2: self.bounce_acc.rms(n),
            bounce_rms_m: self.bounce.rms(n),
            bounce_peak_m: self.bounce.peak,
            driver_displacement_rms_m: self.driver_disp.rms(n),
            pitch_rms_rad: self.pitch.rms(n),
            roll_rms_rad: self.roll.rms(n),
            damper_power_mean_w: mean(self.damper_sum),
            damper_power_peak_w: self.damper_total.peak,
            damper_power_rms_w: self.damper_total.rms(n),
            actuator_power_mean_w: mean(self.actuator_sum),
            actuator_power_rms_w: self.actuator_total.rms(n),
            actuator_power_peak_w: self.actuator_total.peak,
            dynamic_load_rms_ratio_max: (0..self.layout.count())
                .map(|k| self.dynamic_load_ratio(k, n))
                .fold(0.0, f64::max),
            statistics_from_s: self.from_s,
            duration_s: self.last_t,
            samples: n,
            stations: (0..self.layout.count())
                .map(|k| StationContacts {
                    id: self.layout.id(k).to_string(),
                    station: self.layout.id(k).to_string(),
                    rebound_stop_count: self.rebound[k].count,
                    rebound_stop_share: share(&self.rebound[k]),
                    bump_stop_count: self.bump[k].count,
                    bump_stop_share: share(&self.bump[k]),
                    lift_off_count: self.lift[k].count,
                    lift_off_share: share(&self.lift[k]),
                    peak_contact_force_n: self.peak_force[k],
                    damper_power_mean_w: mean(self.damper_energy[k]),
                    dynamic_load_rms_ratio: self.dynamic_load_ratio(k, n),
                })
                .collect(),
        }
    }
}

impl Observer for SummaryBuilder {
    fn observe(&mut self, s: &Sample<'_>) {
        self.last_t = s.t_s;
        if !self.keeps(s.t_s) {
            return;
        }
        self.n += 1;
        let q = s.state;
        self.driver.add(s.driver_acc_m_s2);
        if self.keep_history {
            self.driver_acc_m_s2.push(s.driver_acc_m_s2);
        }
        self.bounce_acc.add(s.accelerations[0]);
        self.pitch_acc.add(s.accelerations[1]);
        self.roll_acc.add(s.accelerations[2]);
        self.bounce.add(q[0]);
        self.pitch.add(q[1]);
        self.roll.add(q[2]);
        self.driver_disp.add(s.driver_disp_m);
        let st = s.stations;
        for (k, c) in st.contacts().enumerate() {
            self.rebound[k].add(c.rebound);
            self.bump[k].add(c.bump);
            self.lift[k].add(c.lifted);
        }
        for (peak, f) in self.peak_force.iter_mut().zip(st.contact_force_n()) {
            *peak = peak.max(*f);
        }
        let mut power = 0.0;
        for (e, p) in self.damper_energy.iter_mut().zip(st.damper_power_w()) {
            *e += p;
            power += p;
        }
        self.damper_total.add(power);
        self.damper_sum += power;
        let actuators: f64 = st.actuator_power_w().iter().sum();
        self.actuator_total.add(actuators);
        self.actuator_sum += actuators;
        if let Some(loads) = &self.static_load_n {
            for ((sq, f), n) in self
                .dynamic_load_sq
                .iter_mut()
                .zip(st.contact_force_n())
                .zip(loads)
            {
                let d = f - n;
                *sq += d * d;
            }
        }
    }
}

/// Keeps every sample of the main channels in memory (for plots and library users); per
/// station values in station order, one `Vec` per sample.
#[derive(Clone, Debug, Default)]
pub struct Recorder {
    pub t_s: Vec<f64>,
    /// [q, q̇] per sample.
    pub state: Vec<Vec<f64>>,
    pub accelerations: Vec<Vec<f64>>,
    pub driver_acc_m_s2: Vec<f64>,
    pub arm_angle_rad: Vec<Vec<f64>>,
    pub contact_force_n: Vec<Vec<f64>>,
    pub gas_gauge_pressure_pa: Vec<Vec<f64>>,
    pub spring_torque_n_m: Vec<Vec<f64>>,
    pub damper_power_w: Vec<Vec<f64>>,
    pub road_m: Vec<Vec<f64>>,
}

impl Observer for Recorder {
    fn observe(&mut self, s: &Sample<'_>) {
        let each =
            |f: fn(&crate::eom::StationState) -> f64| s.stations.iter().map(|st| f(&st)).collect();
        self.t_s.push(s.t_s);
        self.state.push(s.state.to_vec());
        self.accelerations.push(s.accelerations.to_vec());
        self.driver_acc_m_s2.push(s.driver_acc_m_s2);
        self.arm_angle_rad.push(each(|st| st.arm_angle_rad));
        self.contact_force_n.push(each(|st| st.contact_force_n));
        self.gas_gauge_pressure_pa
            .push(each(|st| st.gas_gauge_pressure_pa));
        self.spring_torque_n_m.push(each(|st| st.spring_torque_n_m));
        self.damper_power_w.push(each(|st| st.damper_power_w));
        self.road_m.push(s.road_m.to_vec());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::eom::StationRecords;

    fn feed(b: &mut SummaryBuilder) {
        let stations = StationRecords::new(14);
        let road = [0.0; 14];
        for i in 0..1000 {
            let t = i as f64 / 100.0;
            let state: [f64; 34] = std::array::from_fn(|j| (t + j as f64).sin());
            let acc: [f64; 17] = std::array::from_fn(|j| (2.0 * t + j as f64).cos());
            let a_d = 9.81 * (3.0 * t).sin();
            b.observe(&Sample {
                t_s: t,
                distance_m: t,
                speed_m_s: 1.0,
                longitudinal_acc_m_s2: 0.0,
                state: &state,
                accelerations: &acc,
                driver_acc_m_s2: a_d,
                driver_disp_m: 0.0,
                stations: &stations,
                road_m: &road,
            });
        }
    }

    #[test]
    fn kept_samples_is_the_length_of_the_driver_record() {
        let mut b = SummaryBuilder::new(2.0, 9.81, Layout::PAPER);
        feed(&mut b);
        assert_eq!(crate::simulate::output_samples(9.99, 100.0), 1000);
        assert_eq!(b.kept_samples(9.99, 100.0), b.driver_acc_m_s2().len());
        assert_eq!(b.driver_acc_m_s2().len(), 800);
    }

    #[test]
    fn statistics_only_gives_the_same_summary_without_the_history() {
        let (mut full, mut lean) = (
            SummaryBuilder::new(2.0, 9.81, Layout::PAPER),
            SummaryBuilder::statistics_only(2.0, 9.81, Layout::PAPER),
        );
        feed(&mut full);
        feed(&mut lean);
        assert_eq!(full.finish(), lean.finish());
        assert_eq!(full.driver_acc_m_s2().len(), 800);
        assert!(lean.driver_acc_m_s2().is_empty());
        // a sine of amplitude 1 g over whole periods has an RMS of 1/√2 g
        assert!((full.finish().driver_acc_rms_g - 0.5f64.sqrt()).abs() < 0.01);
    }
}
