//! ISO 2631-1:1997 Table 3 prints the weighting factors (× 1000) at the nominal one-third-octave
//! frequencies. `Weighting::magnitude` evaluates the ISO 8041-1 transfer functions; the printed
//! three-figure values must agree within 1 % (3 % would do for ride comfort; the largest
//! deviation observed is 0.5 %, from the table's rounding).

use trackride_comfort::iso2631::Weighting;

const WK: [(f64, f64); 30] = [
    (0.1, 31.2),
    (0.125, 48.6),
    (0.16, 79.0),
    (0.2, 121.0),
    (0.25, 182.0),
    (0.315, 263.0),
    (0.4, 352.0),
    (0.5, 418.0),
    (0.63, 459.0),
    (0.8, 477.0),
    (1.0, 482.0),
    (1.25, 484.0),
    (1.6, 494.0),
    (2.0, 531.0),
    (2.5, 631.0),
    (3.15, 804.0),
    (4.0, 967.0),
    (5.0, 1039.0),
    (6.3, 1054.0),
    (8.0, 1036.0),
    (10.0, 988.0),
    (12.5, 902.0),
    (16.0, 768.0),
    (20.0, 636.0),
    (25.0, 513.0),
    (31.5, 405.0),
    (40.0, 314.0),
    (50.0, 246.0),
    (63.0, 186.0),
    (80.0, 132.0),
];

const WD: [(f64, f64); 20] = [
    (0.5, 853.0),
    (0.63, 944.0),
    (0.8, 992.0),
    (1.0, 1011.0),
    (1.25, 1008.0),
    (1.6, 968.0),
    (2.0, 890.0),
    (2.5, 776.0),
    (3.15, 642.0),
    (4.0, 512.0),
    (5.0, 409.0),
    (6.3, 323.0),
    (8.0, 253.0),
    (16.0, 125.0),
    (20.0, 100.0),
    (25.0, 80.0),
    (31.5, 63.2),
    (40.0, 49.4),
    (63.0, 29.5),
    (80.0, 21.1),
];

const WF: [(f64, f64); 9] = [
    (0.1, 695.0),
    (0.125, 895.0),
    (0.16, 1006.0),
    (0.2, 992.0),
    (0.25, 854.0),
    (0.315, 619.0),
    (0.4, 384.0),
    (0.5, 224.0),
    (0.63, 116.0),
];

fn check(w: Weighting, table: &[(f64, f64)]) {
    for &(f, factor_x1000) in table {
        let got = w.magnitude(f) * 1000.0;
        assert!(
            (got / factor_x1000 - 1.0).abs() < 0.01,
            "{w} at {f} Hz: {got:.1} vs Table 3 {factor_x1000}"
        );
    }
}

#[test]
fn wk_matches_table_3() {
    check(Weighting::Wk, &WK);
    // Wk at 1 Hz and at 6.3 Hz to four figures.
    assert!((Weighting::Wk.magnitude(1.0) - 0.4825).abs() < 5e-4);
    assert!((Weighting::Wk.magnitude(6.3) - 1.054).abs() < 1e-3);
}

#[test]
fn wd_matches_table_3() {
    check(Weighting::Wd, &WD);
    assert!((Weighting::Wd.magnitude(1.0) - 1.011).abs() < 1e-3);
}

#[test]
fn wf_matches_table_3() {
    check(Weighting::Wf, &WF);
}
