//! The numbers a study reports per run: the Table-2 summary, contact totals and the ISO 2631
//! comfort report of the driver's vertical acceleration, under fixed names (CSV columns).

use trackride_comfort::report::ComfortReport;
use trackride_core::Summary;

/// Metric names, in column order. Accelerations: driver in g, pitch and roll in rad/s²;
/// comfort values in m/s² (ISO 2631-1 §6), exposure times in hours.
pub const METRICS: &[&str] = &[
    "driver_acc_peak_g",
    "driver_acc_rms_g",
    "pitch_acc_peak",
    "pitch_acc_rms",
    "roll_acc_peak",
    "roll_acc_rms",
    "bounce_acc_rms_m_s2",
    "bounce_rms_m",
    "bounce_peak_m",
    "driver_displacement_rms_m",
    "pitch_rms_rad",
    "roll_rms_rad",
    "lift_off_share_max",
    "bump_stop_count",
    "rebound_stop_count",
    "peak_contact_force_n",
    "aw_wk_m_s2",
    "vdv_m_s1_75",
    "mtvv_m_s2",
    "crest_factor",
    "fdp_exposure_hours",
    "exposure_limit_hours",
    "reduced_comfort_hours",
    "absorbed_power_w",
];

/// What each metric is and its unit, in `METRICS` order: chart axis titles and report tables.
pub const METRIC_INFO: &[(&str, &str, &str)] = &[
    (
        "driver_acc_peak_g",
        "driver vertical acceleration, peak",
        "g",
    ),
    ("driver_acc_rms_g", "driver vertical acceleration, RMS", "g"),
    ("pitch_acc_peak", "pitch acceleration, peak", "rad/s²"),
    ("pitch_acc_rms", "pitch acceleration, RMS", "rad/s²"),
    ("roll_acc_peak", "roll acceleration, peak", "rad/s²"),
    ("roll_acc_rms", "roll acceleration, RMS", "rad/s²"),
    (
        "bounce_acc_rms_m_s2",
        "bounce acceleration at the CG, RMS",
        "m/s²",
    ),
    ("bounce_rms_m", "bounce at the CG, RMS", "m"),
    ("bounce_peak_m", "bounce at the CG, peak", "m"),
    (
        "driver_displacement_rms_m",
        "driver vertical displacement, RMS",
        "m",
    ),
    ("pitch_rms_rad", "pitch angle, RMS", "rad"),
    ("roll_rms_rad", "roll angle, RMS", "rad"),
    (
        "lift_off_share_max",
        "largest share of time a wheel is off the ground",
        "share, 0-1",
    ),
    (
        "bump_stop_count",
        "bump-stop contacts, all stations",
        "count",
    ),
    (
        "rebound_stop_count",
        "rebound-stop contacts, all stations",
        "count",
    ),
    ("peak_contact_force_n", "largest wheel contact force", "N"),
    ("aw_wk_m_s2", "ISO 2631-1 weighted RMS a_w (Wk)", "m/s²"),
    ("vdv_m_s1_75", "vibration dose value (Wk)", "m/s¹·⁷⁵"),
    (
        "mtvv_m_s2",
        "maximum transient vibration value (Wk)",
        "m/s²",
    ),
    ("crest_factor", "crest factor (Wk)", "ratio"),
    (
        "fdp_exposure_hours",
        "fatigue-decreased proficiency time",
        "h",
    ),
    ("exposure_limit_hours", "exposure limit", "h"),
    ("reduced_comfort_hours", "reduced comfort boundary", "h"),
    ("absorbed_power_w", "absorbed power", "W"),
];

/// The description and unit of a metric (its name and "" for an unknown one).
pub fn metric_info(name: &str) -> (&str, &'static str) {
    METRIC_INFO
        .iter()
        .find(|(n, _, _)| *n == name)
        .map_or((name, ""), |(_, label, unit)| (*label, *unit))
}

/// Axis title of a metric: "driver vertical acceleration, RMS (g)".
pub fn metric_axis_title(name: &str) -> String {
    let (label, unit) = metric_info(name);
    if unit.is_empty() {
        label.to_string()
    } else {
        format!("{label} ({unit})")
    }
}

/// Index of a metric name, or a message listing the names.
pub fn metric_index(name: &str) -> Result<usize, String> {
    METRICS.iter().position(|m| *m == name).ok_or_else(|| {
        format!(
            "unknown metric `{name}`; the metrics are {}",
            METRICS.join(", ")
        )
    })
}

/// Values in `METRICS` order; comfort values are NaN when the record was too short for them.
pub fn collect(s: &Summary, comfort: Option<&ComfortReport>) -> Vec<f64> {
    let st = &s.stations;
    let lift = st.iter().map(|c| c.lift_off_share).fold(0.0, f64::max);
    let bump: u64 = st.iter().map(|c| c.bump_stop_count).sum();
    let rebound: u64 = st.iter().map(|c| c.rebound_stop_count).sum();
    let force = st
        .iter()
        .map(|c| c.peak_contact_force_n)
        .fold(0.0, f64::max);
    let c = |f: fn(&ComfortReport) -> f64| comfort.map_or(f64::NAN, f);
    vec![
        s.driver_acc_peak_g,
        s.driver_acc_rms_g,
        s.pitch_acc_peak,
        s.pitch_acc_rms,
        s.roll_acc_peak,
        s.roll_acc_rms,
        s.bounce_acc_rms_m_s2,
        s.bounce_rms_m,
        s.bounce_peak_m,
        s.driver_displacement_rms_m,
        s.pitch_rms_rad,
        s.roll_rms_rad,
        lift,
        bump as f64,
        rebound as f64,
        force,
        c(|r| r.aw_wk),
        c(|r| r.vdv),
        c(|r| r.mtvv),
        c(|r| r.crest_factor),
        c(|r| r.fdp_exposure_hours),
        c(|r| r.exposure_limit_hours),
        c(|r| r.reduced_comfort_hours),
        c(|r| r.absorbed_power_w),
    ]
}

/// Mean and sample standard deviation of the finite values (NaN when there are none; the
/// deviation is 0 for a single value).
pub fn mean_std(values: &[f64]) -> (f64, f64) {
    let finite: Vec<f64> = values.iter().copied().filter(|v| v.is_finite()).collect();
    let n = finite.len();
    if n == 0 {
        return (f64::NAN, f64::NAN);
    }
    let mean = finite.iter().sum::<f64>() / n as f64;
    if n == 1 {
        return (mean, 0.0);
    }
    let var = finite.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
    (mean, var.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_std_matches_hand_values() {
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 4.0, f64::NAN]);
        assert!((m - 2.5).abs() < 1e-15);
        assert!((s - (5.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!(mean_std(&[7.0]), (7.0, 0.0));
        assert!(mean_std(&[]).0.is_nan());
    }

    #[test]
    fn every_metric_has_a_description_and_a_unit() {
        assert_eq!(METRIC_INFO.len(), METRICS.len());
        for (m, (name, label, unit)) in METRICS.iter().zip(METRIC_INFO) {
            assert_eq!(m, name, "METRIC_INFO follows METRICS");
            assert!(!label.is_empty() && !unit.is_empty(), "{m}");
        }
        assert_eq!(
            metric_axis_title("driver_acc_rms_g"),
            "driver vertical acceleration, RMS (g)"
        );
    }

    #[test]
    fn metric_names_are_unique_and_found() {
        for (i, m) in METRICS.iter().enumerate() {
            assert_eq!(metric_index(m), Ok(i));
        }
        assert!(
            metric_index("driver_rms")
                .unwrap_err()
                .contains("driver_acc_rms_g")
        );
    }
}
