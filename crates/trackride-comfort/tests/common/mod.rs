//! Shared by the integration tests: closed-form signals and seeded noise.

#![allow(dead_code)]

use std::f64::consts::PI;

/// `a sin(2π f t + phase)` sampled at `fs_hz` for `n` samples.
pub fn sine(a: f64, f_hz: f64, fs_hz: f64, n: usize, phase: f64) -> Vec<f64> {
    (0..n)
        .map(|i| a * (2.0 * PI * f_hz * i as f64 / fs_hz + phase).sin())
        .collect()
}

/// Zero-mean unit-variance Gaussian white noise from a SplitMix64 stream and Box-Muller:
/// bit-identical for a given seed on every platform.
pub fn white_noise(n: usize, seed: u64) -> Vec<f64> {
    let mut state = seed;
    let mut next_unit = move || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let (u1, u2) = (next_unit(), next_unit());
            (-2.0 * u1.ln()).sqrt() * (2.0 * PI * u2).cos()
        })
        .collect()
}

pub fn variance(x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64
}
