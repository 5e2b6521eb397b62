//! Shared by the integration tests: file checks and deterministic test signals.
#![allow(dead_code)]

use std::path::Path;

/// Width and height from a PNG's IHDR chunk, after checking the signature and chunk type.
pub fn png_dimensions(bytes: &[u8]) -> (u32, u32) {
    assert!(
        bytes.len() > 33,
        "too short for a PNG: {} bytes",
        bytes.len()
    );
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[12..16], b"IHDR", "first chunk must be IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    assert_eq!(be(&bytes[8..12]), 13, "IHDR length");
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

/// Reads a written PNG and checks it is a real, non-blank image of the given size.
pub fn assert_valid_png(path: &Path, size_px: (u32, u32)) {
    let bytes = std::fs::read(path).expect("PNG written");
    assert_eq!(png_dimensions(&bytes), size_px);
    // A white canvas compresses to ~3 kB; axes, text and lines make it far larger.
    assert!(
        bytes.len() > 15_000,
        "suspiciously small PNG: {} bytes",
        bytes.len()
    );
}

/// Reads a written SVG, checks the root element and that every `needle` is in it.
pub fn assert_svg_contains(path: &Path, needles: &[&str]) -> String {
    let svg = std::fs::read_to_string(path).expect("SVG written");
    assert!(svg.contains("<svg"), "no <svg element");
    assert!(svg.trim_end().ends_with("</svg>"), "SVG not closed");
    for n in needles {
        assert!(svg.contains(n), "SVG lacks {n:?}");
    }
    svg
}

/// `t`, and an acceleration-like signal at `fs_hz` for `duration_s`: a 1.6 Hz pitch-like
/// oscillation, a 7 Hz component and a deterministic rough part.
pub fn signal(fs_hz: f64, duration_s: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (fs_hz * duration_s) as usize;
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let t: Vec<f64> = (0..n).map(|i| i as f64 / fs_hz).collect();
    let y = t
        .iter()
        .map(|&t| {
            state = state
                .wrapping_mul(6_364_136_223_846_793_005)
                .wrapping_add(1_442_695_040_888_963_407);
            let noise = (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
            1.2 * (2.0 * std::f64::consts::PI * 1.6 * t).sin()
                + 0.5 * (2.0 * std::f64::consts::PI * 7.0 * t).sin()
                + 0.3 * noise
        })
        .collect();
    (t, y)
}

/// Entries of a directory (to check that no temporary file is left behind).
pub fn dir_entries(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}
