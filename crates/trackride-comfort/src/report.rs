//! All comfort results for one vertical acceleration, for the CLI's text and JSON output.

use serde::Serialize;

use crate::absorbed_power::absorbed_power_w;
use crate::error::{SignalError, check_signal};
use crate::fdp::{self, DurationBound};
use crate::iso2631::{self, BasicMethodCheck, ComfortReaction, Weighting};
use crate::spectrum::{Band, band_index, third_octave_bands};

/// Nominal band range of the report's one-third-octave spectrum: 0.5-80 Hz.
pub const BANDS_F_MIN_HZ: f64 = 0.5;
pub const BANDS_F_MAX_HZ: f64 = 80.0;

/// One one-third-octave band in the report: exact centre (Hz) and RMS (m/s²).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BandRms {
    pub fc_hz: f64,
    pub rms: f64,
}

/// Ride comfort of a vertical acceleration at the seat or driver (MODEL.md §7).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComfortReport {
    /// Record length N / fs, s.
    pub duration_s: f64,
    pub fs_hz: f64,
    /// Unweighted RMS and peak |a|, m/s².
    pub rms: f64,
    pub peak: f64,
    /// Wk-weighted RMS a_w, m/s² (ISO 2631-1 §6.1).
    pub aw_wk: f64,
    /// Wk-weighted vibration dose value, m/s^1.75 (ISO 2631-1 §6.3.2).
    pub vdv: f64,
    /// Wk-weighted maximum 1 s running RMS, m/s² (ISO 2631-1 §6.3.1).
    pub mtvv: f64,
    /// Peak / RMS of the Wk-weighted signal.
    pub crest_factor: f64,
    /// ISO 2631-1 Annex C reaction to a_w.
    pub comfort: ComfortReaction,
    /// ISO 2631-1 §6.3: whether a_w alone is enough (`sufficient`) and which ratio failed.
    pub basic_method: BasicMethodCheck,
    /// Old ISO 2631 fatigue-decreased proficiency time, h (see `fdp_exposure_bound`).
    pub fdp_exposure_hours: f64,
    pub fdp_exposure_bound: DurationBound,
    /// Band that limits the FDP time, Hz.
    pub fdp_limiting_band_hz: f64,
    /// Exposure limit (2 × FDP) and reduced-comfort (FDP / 3.15) times, h.
    pub exposure_limit_hours: f64,
    pub exposure_limit_bound: DurationBound,
    pub reduced_comfort_hours: f64,
    pub reduced_comfort_bound: DurationBound,
    /// Absorbed power, W (NRMM 6 W criterion).
    pub absorbed_power_w: f64,
    /// Unweighted one-third-octave band RMS, m/s².
    pub third_octave: Vec<BandRms>,
    /// What the record could not support (bands beyond the record's resolution or Nyquist).
    pub notes: Vec<String>,
}

/// Everything for a vertical acceleration `acc_m_s2` (m/s²) at the seat/driver.
///
/// Beyond the record itself it needs work space that does not grow with the record's length
/// (a few MiB; the filters and the spectrum run one after the other).
///
/// Bands run from 0.5 Hz (or the lowest band the record resolves) to 80 Hz (or the highest
/// band below Nyquist); the FDP verdict covers the bands present in 1-80 Hz, and `notes` says
/// when that is less than 1-80 Hz. Needs the 1 Hz band: at least 4.4 s of record, fs ≥ 2.3 Hz.
pub fn vertical_comfort(acc_m_s2: &[f64], fs_hz: f64) -> Result<ComfortReport, SignalError> {
    check_signal(acc_m_s2, fs_hz, 2, "vertical_comfort")?;
    let n = acc_m_s2.len();
    let duration_s = n as f64 / fs_hz;
    let mut notes = Vec::new();

    let (band_lo, band_hi, band_notes) = band_range(n, fs_hz)?;
    notes.extend(band_notes);
    let bands = third_octave_bands(acc_m_s2, fs_hz, band_lo.fc_hz, band_hi.fc_hz)?;

    // Streamed: the weighted signal is never stored.
    let weighted = iso2631::weighted_stats(acc_m_s2, fs_hz, Weighting::Wk)?;
    let aw_wk = weighted.rms();
    let vdv = weighted.vdv();
    let mtvv = weighted.mtvv();
    let crest_factor = weighted.crest_factor();
    let basic_method = iso2631::basic_method_sufficient(crest_factor, aw_wk, mtvv, vdv, duration_s);
    let verdict = fdp::exposure(&bands);

    Ok(ComfortReport {
        duration_s,
        fs_hz,
        rms: iso2631::weighted_rms(acc_m_s2),
        peak: acc_m_s2.iter().fold(0.0, |m: f64, a| m.max(a.abs())),
        aw_wk,
        vdv,
        mtvv,
        crest_factor,
        comfort: iso2631::comfort_reaction(aw_wk),
        basic_method,
        fdp_exposure_hours: verdict.exposure_hours,
        fdp_exposure_bound: verdict.exposure_bound,
        fdp_limiting_band_hz: verdict.limiting_band_hz,
        exposure_limit_hours: verdict.exposure_limit_hours,
        exposure_limit_bound: verdict.exposure_limit_bound,
        reduced_comfort_hours: verdict.reduced_comfort_hours,
        reduced_comfort_bound: verdict.reduced_comfort_bound,
        absorbed_power_w: absorbed_power_w(acc_m_s2, fs_hz)?,
        third_octave: bands
            .iter()
            .map(|b| BandRms {
                fc_hz: b.fc_hz,
                rms: b.rms,
            })
            .collect(),
        notes,
    })
}

/// Makes the FFT plans `vertical_comfort` needs for a record of `n` samples at `fs_hz`, so that
/// a caller can make them ahead, on another thread, while the record is being produced (a
/// simulation): planning costs about as much as the analysis itself. Optional:
/// `vertical_comfort` plans whatever is missing; invalid arguments do nothing here.
pub fn prepare(n: usize, fs_hz: f64) {
    if n < 2 || !(fs_hz.is_finite() && fs_hz > 0.0) {
        return;
    }
    crate::spectrum::prepare_third_octave_bands(n);
    crate::frequency_filter::prepare(n, fs_hz, &Weighting::Wk.analogue());
    crate::frequency_filter::prepare(n, fs_hz, &crate::absorbed_power::filter());
}

/// Lowest and highest bands of 0.5-80 Hz that a record of `n` samples at `fs_hz` supports.
fn band_range(n: usize, fs_hz: f64) -> Result<(Band, Band, Vec<String>), SignalError> {
    let df_hz = fs_hz / n as f64;
    let resolved = |b: &Band| b.f_hi_hz - b.f_lo_hz >= df_hz;
    let below_nyquist = |b: &Band| b.f_hi_hz <= fs_hz / 2.0;
    let (first, last) = (band_index(BANDS_F_MIN_HZ), band_index(BANDS_F_MAX_HZ));
    let mut notes = Vec::new();

    let lo = (first..=last).map(Band::nominal).find(resolved);
    let lo = match lo {
        Some(b) if b.fc_hz <= fdp::F_MIN_HZ * (1.0 + 1e-9) => b,
        _ => {
            let one_hz = Band::nominal(0);
            let bandwidth_hz = one_hz.f_hi_hz - one_hz.f_lo_hz;
            return Err(SignalError::BandNotResolved {
                fc_hz: one_hz.fc_hz,
                bandwidth_hz,
                df_hz,
                min_duration_s: 1.0 / bandwidth_hz,
            });
        }
    };
    if lo.fc_hz > Band::nominal(first).fc_hz {
        notes.push(format!(
            "record of {:.1} s: bands below {:.2} Hz not evaluated",
            n as f64 / fs_hz,
            lo.fc_hz
        ));
    }
    let hi = (first..=last).rev().map(Band::nominal).find(below_nyquist);
    let hi = match hi {
        Some(b) if b.fc_hz >= lo.fc_hz => b,
        _ => {
            return Err(SignalError::InvalidSampleRateFor {
                fs_hz,
                min_fs_hz: 2.0 * lo.f_hi_hz,
                what: "the one-third-octave band at 1 Hz",
            });
        }
    };
    if hi.fc_hz < Band::nominal(last).fc_hz {
        notes.push(format!(
            "sample rate {fs_hz} Hz: bands above {:.1} Hz not evaluated; the FDP time covers \
             1-{:.1} Hz only",
            hi.fc_hz, hi.fc_hz
        ));
    }
    Ok((lo, hi, notes))
}

fn hours_text(hours: f64, bound: DurationBound) -> String {
    match bound {
        DurationBound::AtLeast24h => "≥ 24 h".to_string(),
        DurationBound::Under1Min => "< 1 min".to_string(),
        DurationBound::Interpolated if hours.is_nan() => "n/a".to_string(),
        DurationBound::Interpolated if hours < 1.0 => format!("{:.0} min", hours * 60.0),
        DurationBound::Interpolated => format!("{hours:.1} h"),
    }
}

impl ComfortReport {
    /// A compact human-readable block, one topic a line.
    pub fn to_text(&self) -> String {
        let bm = &self.basic_method;
        let mut failed = Vec::new();
        if bm.crest_factor_exceeded {
            failed.push(format!("crest factor {:.1} > 9", bm.crest_factor));
        }
        if bm.mtvv_ratio_exceeded {
            failed.push(format!("MTVV/a_w {:.2} > 1.5", bm.mtvv_ratio));
        }
        if bm.vdv_ratio_exceeded {
            failed.push(format!("VDV/(a_w T^1/4) {:.2} > 1.75", bm.vdv_ratio));
        }
        let basic = if failed.is_empty() {
            "sufficient".to_string()
        } else {
            format!("NOT sufficient ({}): use VDV/MTVV", failed.join(", "))
        };
        let mut s = format!(
            "record: {:.1} s at {} Hz; unweighted RMS {:.3} m/s², peak {:.3} m/s²\n\
             ISO 2631-1 (Wk): a_w {:.3} m/s², VDV {:.3} m/s^1.75, MTVV {:.3} m/s², crest factor {:.2}\n\
             comfort (Annex C): {}; basic method (§6.3): {}\n\
             ISO 2631 (1985) fatigue-decreased proficiency: {} (limiting band {:.1} Hz); \
             exposure limit {}; reduced comfort {}\n\
             absorbed power: {:.2} W (6 W criterion)\n",
            self.duration_s,
            self.fs_hz,
            self.rms,
            self.peak,
            self.aw_wk,
            self.vdv,
            self.mtvv,
            self.crest_factor,
            self.comfort,
            basic,
            hours_text(self.fdp_exposure_hours, self.fdp_exposure_bound),
            self.fdp_limiting_band_hz,
            hours_text(self.exposure_limit_hours, self.exposure_limit_bound),
            hours_text(self.reduced_comfort_hours, self.reduced_comfort_bound),
            self.absorbed_power_w,
        );
        for note in &self.notes {
            s.push_str("note: ");
            s.push_str(note);
            s.push('\n');
        }
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fft_plans::requests;

    /// `prepare` plans every transform the analysis then asks for: the one-transform and
    /// the blocked filters, the direct and the four-step band powers.
    #[test]
    fn prepare_covers_every_plan_the_analysis_uses() {
        let mut seed = 12345u64;
        for (n, fs) in [(50_001, 500.0), (200_000, 500.0), (3_000, 100.0)] {
            let x: Vec<f64> = (0..n)
                .map(|_| {
                    seed = seed
                        .wrapping_mul(6364136223846793005)
                        .wrapping_add(1442695040888963407);
                    (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
                })
                .collect();
            requests::take();
            prepare(n, fs);
            let prepared = requests::take();
            vertical_comfort(&x, fs).unwrap();
            let used = requests::take();
            assert!(!used.is_empty());
            assert!(
                used.is_subset(&prepared),
                "n = {n}: used {used:?}, prepared {prepared:?}"
            );
        }
    }
}
