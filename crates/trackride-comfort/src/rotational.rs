//! Ride comfort of a rotational acceleration at the seat (roll, pitch or yaw, rad/s²):
//! ISO 2631-1:1997 weights it with We (Table 3) and multiplies it by the axis' factor k to
//! count it towards the point vibration total value for comfort (§8.2.3). The old ISO 2631 FDP
//! boundaries and absorbed power are defined for vertical (translational) vibration only and
//! are not given for a rotation.

use serde::Serialize;

use crate::error::{SignalError, check_signal};
use crate::iso2631::{self, BasicMethodCheck, Weighting};

/// The axis of a rotation, for its ISO 2631-1 multiplying factor.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum RotationAxis {
    /// rx, about the fore-and-aft axis.
    Roll,
    /// ry, about the lateral axis.
    Pitch,
    /// rz, about the vertical axis.
    Yaw,
}

impl RotationAxis {
    /// "roll", "pitch" or "yaw".
    pub fn name(self) -> &'static str {
        match self {
            RotationAxis::Roll => "roll",
            RotationAxis::Pitch => "pitch",
            RotationAxis::Yaw => "yaw",
        }
    }

    /// Multiplying factor for comfort at the seat, m/rad (ISO 2631-1 §8.2.3: rx 0.63, ry 0.40,
    /// rz 0.20).
    pub fn k_comfort_m_per_rad(self) -> f64 {
        match self {
            RotationAxis::Roll => 0.63,
            RotationAxis::Pitch => 0.40,
            RotationAxis::Yaw => 0.20,
        }
    }
}

/// Comfort measures of one rotational acceleration record.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RotationalComfortReport {
    pub axis: RotationAxis,
    /// Record length N / fs, s.
    pub duration_s: f64,
    pub fs_hz: f64,
    /// Unweighted RMS and peak |α|, rad/s².
    pub rms_rad_s2: f64,
    pub peak_rad_s2: f64,
    /// We-weighted RMS, rad/s² (ISO 2631-1 §6.1).
    pub aw_we_rad_s2: f64,
    /// We-weighted vibration dose value, rad/s^1.75 (§6.3.2).
    pub vdv_rad_s1_75: f64,
    /// We-weighted maximum 1 s running RMS, rad/s² (§6.3.1).
    pub mtvv_rad_s2: f64,
    pub crest_factor: f64,
    /// §6.3: whether a_w alone describes the exposure.
    pub basic_method: BasicMethodCheck,
    /// The axis' multiplying factor, m/rad, and k·a_w, m/s²: this rotation's share of the
    /// point vibration total value for comfort (§8.2.3).
    pub k_m_per_rad: f64,
    pub k_aw_m_s2: f64,
}

/// The comfort measures of a rotational acceleration `acc_rad_s2` (rad/s²) about `axis`.
pub fn rotational_comfort(
    acc_rad_s2: &[f64],
    fs_hz: f64,
    axis: RotationAxis,
) -> Result<RotationalComfortReport, SignalError> {
    check_signal(acc_rad_s2, fs_hz, 2, "rotational_comfort")?;
    let duration_s = acc_rad_s2.len() as f64 / fs_hz;
    let weighted = iso2631::weighted_stats(acc_rad_s2, fs_hz, Weighting::We)?;
    let (aw, vdv, mtvv, crest) = (
        weighted.rms(),
        weighted.vdv(),
        weighted.mtvv(),
        weighted.crest_factor(),
    );
    let k = axis.k_comfort_m_per_rad();
    Ok(RotationalComfortReport {
        axis,
        duration_s,
        fs_hz,
        rms_rad_s2: iso2631::weighted_rms(acc_rad_s2),
        peak_rad_s2: acc_rad_s2.iter().fold(0.0, |m: f64, a| m.max(a.abs())),
        aw_we_rad_s2: aw,
        vdv_rad_s1_75: vdv,
        mtvv_rad_s2: mtvv,
        crest_factor: crest,
        basic_method: iso2631::basic_method_sufficient(crest, aw, mtvv, vdv, duration_s),
        k_m_per_rad: k,
        k_aw_m_s2: k * aw,
    })
}

impl RotationalComfortReport {
    /// Plain-text summary for the command line.
    pub fn to_text(&self) -> String {
        format!(
            "record: {:.1} s at {} Hz; unweighted RMS {:.3} rad/s², peak {:.3} rad/s²\n\
             ISO 2631-1 (We, rotational): a_w {:.4} rad/s², VDV {:.4} rad/s^1.75, MTVV {:.4} rad/s², crest factor {:.2}; basic method (§6.3): {}\n\
             comfort share (§8.2.3): k = {:.2} m/rad for {}, k·a_w = {:.4} m/s² towards the point vibration total value\n\
             not given for a rotation: the FDP exposure time (old ISO 2631) and absorbed power are defined for vertical vibration\n",
            self.duration_s,
            self.fs_hz,
            self.rms_rad_s2,
            self.peak_rad_s2,
            self.aw_we_rad_s2,
            self.vdv_rad_s1_75,
            self.mtvv_rad_s2,
            self.crest_factor,
            if self.basic_method.sufficient {
                "sufficient"
            } else {
                "NOT sufficient: use VDV/MTVV"
            },
            self.k_m_per_rad,
            self.axis.name(),
            self.k_aw_m_s2
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{PI, SQRT_2};

    #[test]
    fn a_pitch_tone_is_weighted_by_we_and_counted_with_k() {
        // 1 rad/s² amplitude at 4 Hz for 60 s: a_w = |We(4 Hz)| / √2, k·a_w with k = 0.40.
        let fs = 400.0;
        let x: Vec<f64> = (0..(60.0 * fs) as usize)
            .map(|i| (2.0 * PI * 4.0 * i as f64 / fs).sin())
            .collect();
        let r = rotational_comfort(&x, fs, RotationAxis::Pitch).unwrap();
        let expected = Weighting::We.magnitude(4.0) / SQRT_2;
        assert!(
            (r.aw_we_rad_s2 / expected - 1.0).abs() < 3e-3,
            "{}",
            r.aw_we_rad_s2
        );
        assert!((r.k_aw_m_s2 - 0.4 * r.aw_we_rad_s2).abs() < 1e-15);
        assert!(r.basic_method.sufficient);
        assert!(r.to_text().contains("We"));
        // the same record weighted as if it were vertical (Wk) is about 4 times larger here
        let wk = crate::iso2631::weighted_stats(&x, fs, Weighting::Wk)
            .unwrap()
            .rms();
        assert!(wk > 3.0 * r.aw_we_rad_s2);
    }
}
