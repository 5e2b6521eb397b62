//! `report::vertical_comfort` gathers every result for a driver's vertical acceleration; for a
//! sine each value has a closed form, the JSON carries the keys the CLI promises (docs/OUTPUTS.md), and
//! records that cannot support the full 0.5-80 Hz analysis say so or fail with a reason.

use std::f64::consts::{PI, SQRT_2};

use trackride_comfort::SignalError;
use trackride_comfort::absorbed_power::{M_PER_FT, absorbed_power_response};
use trackride_comfort::iso2631::{ComfortReaction, Weighting};
use trackride_comfort::report::vertical_comfort;

fn sine(a: f64, f: f64, fs: f64, t_s: f64) -> Vec<f64> {
    (0..(t_s * fs) as usize)
        .map(|i| a * (2.0 * PI * f * i as f64 / fs).sin())
        .collect()
}

#[test]
fn sine_report_has_closed_form_values() {
    let (a, f, fs) = (1.0, 5.0, 400.0);
    let r = vertical_comfort(&sine(a, f, fs, 120.0), fs).unwrap();
    let aw = Weighting::Wk.magnitude(f) * a / SQRT_2;
    assert!((r.aw_wk / aw - 1.0).abs() < 2e-3, "{} vs {aw}", r.aw_wk);
    assert!(
        (r.vdv / ((3.0 * 120.0 / 8.0f64).powf(0.25) * a * Weighting::Wk.magnitude(f)) - 1.0).abs()
            < 5e-3
    );
    assert!((r.mtvv / aw - 1.0).abs() < 0.05);
    assert!((r.crest_factor / SQRT_2 - 1.0).abs() < 0.1);
    assert_eq!(r.comfort, ComfortReaction::FairlyUncomfortable); // a_w ≈ 0.73 m/s²
    assert!(r.basic_method.sufficient);
    assert!((r.duration_s - 120.0).abs() < 1e-12);
    assert!((r.rms - a / SQRT_2).abs() < 1e-9);
    // 0.707 m/s² in the 5 Hz band lies between the 4 h (0.53) and 2.5 h (0.71) curves.
    assert!(r.fdp_exposure_hours > 2.5 && r.fdp_exposure_hours < 4.0);
    assert!((r.fdp_limiting_band_hz - 5.01).abs() < 0.01);
    assert_eq!(r.third_octave.len(), 23); // 0.5 … 80 Hz
    assert!(r.notes.is_empty());
    assert!(r.to_text().contains("fairly uncomfortable"));
}

/// Ten minutes at 500 Hz (300 000 samples) takes the block-wise filters and the spectrum in
/// pieces; the values keep their closed forms: the sine sits on a bin, so its band holds exactly
/// its RMS and the others nothing, and the weighted values carry only the start-up transient.
#[test]
fn long_record_report_has_closed_form_values() {
    let (a, f, fs, t) = (1.0, 5.0, 500.0, 600.0);
    let x = sine(a, f, fs, t);
    assert!(x.len() > 1 << 16);
    let r = vertical_comfort(&x, fs).unwrap();
    let wk = Weighting::Wk.magnitude(f);
    let aw = wk * a / SQRT_2;
    assert!((r.aw_wk / aw - 1.0).abs() < 5e-4, "{} vs {aw}", r.aw_wk);
    let vdv = (3.0 * t / 8.0).powf(0.25) * a * wk;
    assert!((r.vdv / vdv - 1.0).abs() < 2e-4, "{} vs {vdv}", r.vdv);
    // The largest 1 s window and the peak fall in the start-up transient.
    assert!((r.mtvv / aw - 1.0).abs() < 1e-2);
    assert!((r.crest_factor / SQRT_2 - 1.0).abs() < 0.05);
    let band = r
        .third_octave
        .iter()
        .find(|b| (b.fc_hz - 5.01).abs() < 0.01)
        .unwrap();
    assert!((band.rms - a / SQRT_2).abs() < 1e-12, "{}", band.rms);
    let others: f64 = r.third_octave.iter().map(|b| b.rms * b.rms).sum::<f64>() - band.rms.powi(2);
    assert!(others.abs() < 1e-20, "{others:e}");
    let power = absorbed_power_response(f).norm_sqr() * (a / M_PER_FT).powi(2) / 2.0;
    assert!(
        (r.absorbed_power_w / power - 1.0).abs() < 5e-4,
        "{} vs {power}",
        r.absorbed_power_w
    );
}

#[test]
fn json_has_the_promised_keys() {
    let r = vertical_comfort(&sine(0.3, 8.0, 500.0, 30.0), 500.0).unwrap();
    let v = serde_json::to_value(&r).unwrap();
    for key in [
        "aw_wk",
        "vdv",
        "mtvv",
        "crest_factor",
        "comfort",
        "fdp_exposure_hours",
        "fdp_limiting_band_hz",
        "absorbed_power_w",
        "third_octave",
        "exposure_limit_hours",
        "reduced_comfort_hours",
        "duration_s",
    ] {
        assert!(v.get(key).is_some(), "missing {key}");
    }
    assert!(v["comfort"].is_string());
    assert_eq!(v["basic_method"]["sufficient"], true);
    // each value once: no `basic_method_sufficient` beside `basic_method.sufficient`, no
    // second crest factor inside `basic_method`
    assert!(v.get("basic_method_sufficient").is_none());
    assert!(v["basic_method"].get("crest_factor").is_none());
    let band = &v["third_octave"][0];
    assert!(band["fc_hz"].is_number() && band["rms"].is_number());
}

#[test]
fn low_sample_rate_and_short_record_are_reported() {
    // 100 Hz: bands stop at 39.8 Hz (upper edge 44.7 < 50 Hz). 6 s: bin spacing 1/6 Hz, so the
    // lowest band at least that wide (width 0.231 fc) is the 0.794 Hz one.
    let r = vertical_comfort(&sine(0.5, 6.3, 100.0, 6.0), 100.0).unwrap();
    assert!((r.third_octave.last().unwrap().fc_hz - 39.8).abs() < 0.1);
    assert!((r.third_octave[0].fc_hz - 0.794).abs() < 1e-3);
    assert_eq!(r.notes.len(), 2, "{:?}", r.notes);
    // 3 s cannot resolve the 1 Hz band the FDP chart needs.
    let e = vertical_comfort(&sine(0.5, 6.3, 100.0, 3.0), 100.0).unwrap_err();
    assert!(matches!(e, SignalError::BandNotResolved { .. }), "{e}");
    assert!(e.to_string().contains("at least 4.33 s"), "{e}");
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    let mut x = sine(0.5, 6.3, 100.0, 10.0);
    x[123] = f64::NAN;
    assert!(matches!(
        vertical_comfort(&x, 100.0),
        Err(SignalError::NonFiniteSample { index: 123, .. })
    ));
    assert!(vertical_comfort(&[0.0; 1000], 0.0).is_err());
    assert!(vertical_comfort(&[], 100.0).is_err());
}
