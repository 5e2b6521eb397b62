//! Statistics of long generated roads against the ISO 8608 law (MODEL.md §6).
//!
//! A shaping-filter road is an Ornstein–Uhlenbeck process with correlation length 1/a ≈ 2.5 m;
//! 50 km hold about 20 000 correlation lengths, so its sample variance has a relative standard
//! error near 1 % and its Welch PSD is smooth. Above the cut-on a/(2π) ≈ 0.064 cycles/m the PSD
//! follows `G_d(n0) (n/n0)^-2`.

use trackride_comfort::spectrum::welch;
use trackride_terrain::iso8608::{self, Iso8608Class, N0_CYCLES_PER_M};
use trackride_terrain::{Envelope, Roughness, Terrain, TerrainSpec, Track, Tracks};

fn variance(x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64
}

fn correlation(x: &[f64], y: &[f64]) -> f64 {
    let (mx, my) = (
        x.iter().sum::<f64>() / x.len() as f64,
        y.iter().sum::<f64>() / y.len() as f64,
    );
    let sxy: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    let sxx: f64 = x.iter().map(|a| (a - mx).powi(2)).sum();
    let syy: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    sxy / (sxx * syy).sqrt()
}

/// The part of a track past the fade-in.
fn past_ramp(t: &Terrain, z: &[f64]) -> Vec<f64> {
    let skip = (t.ramp_m / t.spacing_m).ceil() as usize;
    z[skip..].to_vec()
}

#[test]
fn paper_road_has_target_variance_and_iso_slope_and_level() {
    let terrain = TerrainSpec::default().validate().unwrap();
    let target = terrain.target_variance_m2().unwrap();
    assert!((target - 0.064).abs() < 1e-12);
    let profiles = terrain.build(50_000.0, None).unwrap();
    let fs = 1.0 / terrain.spacing_m;
    let gd = Iso8608Class::H.gd_n0_m3();

    for track in [Track::Left, Track::Right] {
        let z = past_ramp(&terrain, profiles.raw.track(track));
        let var = variance(&z);
        assert!(
            (var / target - 1.0).abs() < 0.05,
            "{track}: variance {var} vs target {target}"
        );

        let psd = welch(&z, fs, 4096).unwrap();
        let fit = iso8608::fit_psd(&psd.freq_hz, &psd.density, 0.3, 3.0).unwrap();
        eprintln!(
            "{track}: variance {var:.5} m², slope {:.4}, level {:.4e} m³, G(1) ratio {:.4}",
            fit.slope,
            fit.gd_n0_m3,
            {
                let k = psd.freq_hz.iter().position(|&f| f >= 1.0).unwrap();
                psd.density[k - 20..k + 20].iter().sum::<f64>()
                    / 40.0
                    / iso8608::psd_m3(gd, 2.0, psd.freq_hz[k])
            }
        );
        assert!(
            (fit.slope + 2.0).abs() < 0.1,
            "{track}: slope {}",
            fit.slope
        );
        assert!(
            (fit.gd_n0_m3 / gd - 1.0).abs() < 0.15,
            "{track}: level {} vs {gd}",
            fit.gd_n0_m3
        );
        // The PSD at 1 cycle/m itself sits on the ISO line (Welch bins average ~490 segments).
        let k = psd.freq_hz.iter().position(|&f| f >= 1.0).unwrap();
        let band: f64 = psd.density[k - 20..k + 20].iter().sum::<f64>() / 40.0;
        let iso = iso8608::psd_m3(gd, 2.0, psd.freq_hz[k]);
        assert!(
            (band / iso - 1.0).abs() < 0.1,
            "{track}: G(1) {band} vs {iso}"
        );
    }
}

/// Same check driven by the cut-on instead of the variance: σ² = π² G_d n0² / (2π n00).
#[test]
fn cut_on_frequency_sets_the_variance() {
    let spec: TerrainSpec =
        toml::from_str("class = \"D\"\nn00_cycles_per_m = 0.05\nramp_m = 0.0").unwrap();
    let terrain = spec.validate().unwrap();
    let expected =
        std::f64::consts::PI * Iso8608Class::D.gd_n0_m3() * N0_CYCLES_PER_M.powi(2) / (2.0 * 0.05);
    assert!((terrain.target_variance_m2().unwrap() / expected - 1.0).abs() < 1e-12);
    let p = terrain.build(50_000.0, None).unwrap();
    let var = variance(p.raw.track(Track::Left));
    eprintln!("cut-on road variance {var:.6} vs {expected:.6}");
    assert!((var / expected - 1.0).abs() < 0.05, "{var} vs {expected}");
}

/// Harmonic road: the variance of one realisation is Σ G(n_j) Δn, which is the band variance
/// `G_d n0² (1/n1 - 1/n2)` up to the midpoint rule.
#[test]
fn harmonic_road_variance_equals_the_band_variance() {
    let spec: TerrainSpec = toml::from_str(
        "kind = \"harmonic\"\nclass = \"G\"\ncomponents = 500\nn_min_cycles_per_m = 0.05\n\
         n_max_cycles_per_m = 2.83\nramp_m = 0.0",
    )
    .unwrap();
    let terrain = spec.validate().unwrap();
    let analytic = terrain.target_variance_m2().unwrap();
    let band = iso8608::band_variance_m2(Iso8608Class::G.gd_n0_m3(), 0.05, 2.83);
    assert!((analytic / band - 1.0).abs() < 2e-3, "{analytic} vs {band}");
    let p = terrain.build(20_000.0, None).unwrap();
    for track in [Track::Left, Track::Right] {
        let var = variance(p.raw.track(track));
        eprintln!("harmonic {track}: {var:.5} vs analytic {analytic:.5}, band {band:.5}");
        assert!(
            (var / analytic - 1.0).abs() < 0.03,
            "{track}: {var} vs {analytic}"
        );
    }
}

#[test]
fn coherent_tracks_have_the_target_correlation_and_the_same_variance() {
    for coherence in [0.0, 0.5, 0.9] {
        let terrain = Terrain {
            tracks: Tracks::Coherent { coherence },
            envelope: Envelope::None,
            ..TerrainSpec::default().validate().unwrap()
        };
        let p = terrain.build(20_000.0, None).unwrap();
        let (l, r) = (
            past_ramp(&terrain, p.raw.track(Track::Left)),
            past_ramp(&terrain, p.raw.track(Track::Right)),
        );
        let c = correlation(&l, &r);
        eprintln!(
            "coherence {coherence}: correlation {c:.4}, right variance ratio {:.4}",
            variance(&r) / terrain.target_variance_m2().unwrap()
        );
        assert!((c - coherence).abs() < 0.05, "target {coherence}, got {c}");
        let target = terrain.target_variance_m2().unwrap();
        assert!((variance(&r) / target - 1.0).abs() < 0.08);
    }
}

#[test]
fn independent_tracks_are_uncorrelated() {
    let terrain = TerrainSpec::default().validate().unwrap();
    let p = terrain.build(20_000.0, None).unwrap();
    let c = correlation(
        &past_ramp(&terrain, p.raw.track(Track::Left)),
        &past_ramp(&terrain, p.raw.track(Track::Right)),
    );
    eprintln!("independent correlation {c:.4}");
    assert!(c.abs() < 0.05, "{c}");
}

/// The disc and the pitch average remove short waves, so the enveloped road varies less.
#[test]
fn enveloping_lowers_the_variance_and_the_short_wave_psd() {
    let terrain = TerrainSpec::default().validate().unwrap();
    let p = terrain.build(10_000.0, None).unwrap();
    let raw = past_ramp(&terrain, p.raw.track(Track::Left));
    let env = past_ramp(&terrain, p.enveloped.track(Track::Left));
    eprintln!(
        "raw variance {:.5}, enveloped {:.5}",
        variance(&raw),
        variance(&env)
    );
    assert!(variance(&env) < variance(&raw));
    let fs = 1.0 / terrain.spacing_m;
    let (pr, pe) = (
        welch(&raw, fs, 1024).unwrap(),
        welch(&env, fs, 1024).unwrap(),
    );
    let at = |psd: &trackride_comfort::spectrum::Psd, f: f64| {
        psd.density[psd.freq_hz.iter().position(|&x| x >= f).unwrap()]
    };
    assert!(at(&pe, 3.0) < 0.5 * at(&pr, 3.0));
    // Long waves pass: at 0.1 cycle/m (10 m) the wheel follows the road.
    assert!((at(&pe, 0.1) / at(&pr, 0.1) - 1.0).abs() < 0.05);
    assert!(matches!(terrain.roughness, Roughness::ShapingFilter { .. }));
}
