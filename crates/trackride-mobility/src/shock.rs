//! Shock metrics of one obstacle crossing (NRMM): the peak driver vertical acceleration, raw
//! and through the 4-pole 30 Hz low-pass, peak road-wheel (pad) loads, bump-stop contact and
//! wheel lift-off, and the peak hull pitch and roll accelerations.

use crate::lowpass::{Butterworth4, FilterError, FilterPhase};
use serde::Serialize;
use trackride_core::vehicle::Layout;
use trackride_core::{Observer, Sample};

/// Per-station extremes of a crossing.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StationShock {
    pub station: String,
    /// Largest ground contact force on the road wheel (its track pads), N.
    pub peak_pad_load_n: f64,
    pub bump_stop_contact: bool,
    pub lifted_off: bool,
}

/// The crossing's metrics. Accelerations of the driver in g, as `|a|` (up or down).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShockMetrics {
    pub peak_driver_acc_g: f64,
    /// Peak of the driver's acceleration after the 30 Hz low-pass: the 2.5 g criterion.
    pub peak_filtered_driver_acc_g: f64,
    pub peak_pitch_acc_rad_s2: f64,
    pub peak_roll_acc_rad_s2: f64,
    pub peak_pad_load_n: f64,
    pub bump_stop_contact: bool,
    pub lift_off: bool,
    pub stations: Vec<StationShock>,
}

/// Observer that keeps what [`ShockMetrics`] needs (the driver channel for the filter).
#[derive(Debug, Clone)]
pub struct ShockRecorder {
    layout: Layout,
    driver_acc_m_s2: Vec<f64>,
    peak_pitch: f64,
    peak_roll: f64,
    peak_load: Vec<f64>,
    bump: Vec<bool>,
    lift: Vec<bool>,
}

impl ShockRecorder {
    pub fn new(layout: Layout) -> Self {
        let n = layout.count();
        ShockRecorder {
            layout,
            driver_acc_m_s2: Vec::new(),
            peak_pitch: 0.0,
            peak_roll: 0.0,
            peak_load: vec![0.0; n],
            bump: vec![false; n],
            lift: vec![false; n],
        }
    }
}

impl Observer for ShockRecorder {
    fn observe(&mut self, s: &Sample<'_>) {
        self.driver_acc_m_s2.push(s.driver_acc_m_s2);
        self.peak_pitch = self.peak_pitch.max(s.accelerations[1].abs());
        self.peak_roll = self.peak_roll.max(s.accelerations[2].abs());
        for (k, st) in s.stations.iter().enumerate() {
            self.peak_load[k] = self.peak_load[k].max(st.contact_force_n);
            self.bump[k] |= st.on_bump_stop;
            self.lift[k] |= st.lifted_off;
        }
    }
}

impl ShockRecorder {
    /// Filters the driver channel (sampled at `fs_hz`) and reports in units of `g_m_s2`.
    pub fn finish(
        &self,
        corner_hz: f64,
        phase: FilterPhase,
        fs_hz: f64,
        g_m_s2: f64,
    ) -> Result<ShockMetrics, FilterError> {
        let filter = Butterworth4::new(corner_hz, fs_hz)?;
        let mut filtered = self.driver_acc_m_s2.clone();
        filter.apply(&mut filtered, phase);
        let peak = |x: &[f64]| x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        Ok(ShockMetrics {
            peak_driver_acc_g: peak(&self.driver_acc_m_s2) / g_m_s2,
            peak_filtered_driver_acc_g: peak(&filtered) / g_m_s2,
            peak_pitch_acc_rad_s2: self.peak_pitch,
            peak_roll_acc_rad_s2: self.peak_roll,
            peak_pad_load_n: self.peak_load.iter().copied().fold(0.0, f64::max),
            bump_stop_contact: self.bump.iter().any(|&b| b),
            lift_off: self.lift.iter().any(|&b| b),
            stations: (0..self.layout.count())
                .map(|k| StationShock {
                    station: self.layout.id(k).to_string(),
                    peak_pad_load_n: self.peak_load[k],
                    bump_stop_contact: self.bump[k],
                    lifted_off: self.lift[k],
                })
                .collect(),
        })
    }
}
