//! Wheel/track enveloping: what a road wheel on its track "sees" of the profile
//! (MODEL.md §6, ASSUMED model; the paper used an enveloped input from the Adams ATV toolkit).

/// How the profile is smoothed before it reaches the suspension.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Envelope {
    /// Point follower: the profile as it is.
    None,
    /// Centred moving average of the linearly interpolated profile over `window_m`.
    MovingAverage { window_m: f64 },
    /// Rigid disc of `radius_m` rolling on the profile, then a moving average over one track
    /// pitch `pitch_m` (the track shoes bridge the gaps).
    Disc { radius_m: f64, pitch_m: f64 },
}

impl Envelope {
    /// Enveloped copy of `z` sampled at `spacing_m`, same length; heights past the ends are
    /// taken as the end samples. A non-positive or non-finite radius, window, pitch or
    /// spacing makes its stage the identity (the validated [`crate::Terrain`] never has one).
    pub fn apply(&self, z: &[f64], spacing_m: f64) -> Vec<f64> {
        match *self {
            Envelope::None => z.to_vec(),
            Envelope::MovingAverage { window_m } => moving_average(z, spacing_m, window_m),
            Envelope::Disc { radius_m, pitch_m } => {
                moving_average(&disc(z, spacing_m, radius_m), spacing_m, pitch_m)
            }
        }
    }

    /// The TOML name of the kind ("none", "moving-average", "disc").
    pub fn kind_name(&self) -> &'static str {
        match self {
            Envelope::None => "none",
            Envelope::MovingAverage { .. } => "moving-average",
            Envelope::Disc { .. } => "disc",
        }
    }
}

/// Rigid-disc wheel model: the height of the lowest point of a disc of radius R whose rim
/// touches the profile from above, `z_e(s) = max_{|u|≤R} [z(s+u) + √(R² - u²)] - R`, with u on
/// the sample grid (MODEL.md §6). Cost O(N · R/Δs).
pub fn disc(z: &[f64], spacing_m: f64, radius_m: f64) -> Vec<f64> {
    if !(spacing_m > 0.0 && radius_m > 0.0 && radius_m.is_finite()) || z.is_empty() {
        return z.to_vec();
    }
    // A hair of slack so that R an exact multiple of Δs includes the rim point u = R.
    let reach = ((radius_m / spacing_m) * (1.0 + 1e-12)).floor();
    let reach = (reach as usize).min(z.len() - 1);
    let rise: Vec<f64> = (0..=reach)
        .map(|k| {
            let u = k as f64 * spacing_m;
            (radius_m * radius_m - u * u).max(0.0).sqrt() - radius_m
        })
        .collect();
    let n = z.len();
    let at = |j: isize| z[j.clamp(0, n as isize - 1) as usize];
    (0..n)
        .map(|i| {
            let mut best = z[i];
            if i >= reach && i + reach < n {
                for (k, &r) in rise.iter().enumerate().skip(1) {
                    best = best.max(z[i - k] + r).max(z[i + k] + r);
                }
            } else {
                let ii = i as isize;
                for (k, &r) in rise.iter().enumerate().skip(1) {
                    let k = k as isize;
                    best = best.max(at(ii - k) + r).max(at(ii + k) + r);
                }
            }
            best
        })
        .collect()
}

/// Windows of at most this many cells are integrated sample by sample, as written
/// (O(W/Δs) each); wider ones by a running sum, O(1) per sample whatever the width.
const DIRECT_CELLS: i64 = 64;
/// Widest half-window, in cells: a wider one (a window far longer than any road) is taken as
/// this wide, which moves the average by less than `N / 2^51` of the profile's range.
const MAX_HALF_CELLS: f64 = (1u64 << 51) as f64;

/// Centred moving average `(1/W) ∫_{s-W/2}^{s+W/2} z̃(u) du` of the piecewise-linear profile z̃
/// (constant past the ends), integrated exactly cell by cell so any window works at any
/// spacing. It preserves Σ z for a profile that is zero near both ends. Cost O(N) whatever
/// the window: the part of a window past the ends of the profile is summed in closed form.
pub fn moving_average(z: &[f64], spacing_m: f64, window_m: f64) -> Vec<f64> {
    if !(spacing_m > 0.0 && window_m > 0.0 && window_m.is_finite()) || z.len() < 2 {
        return z.to_vec();
    }
    // Window ends relative to the centre sample as whole cells plus a fraction, so the
    // rounding does not grow with the distance along the road.
    let half = (0.5 * window_m / spacing_m).min(MAX_HALF_CELLS);
    let (lo_cells, hi_cells) = (half.ceil(), half.floor());
    let (lo_frac, hi_frac) = (lo_cells - half, half - hi_cells);
    let window = Window {
        lo_cells: lo_cells as i64,
        lo_frac,
        hi_cells: hi_cells as i64,
        hi_frac,
        width: 2.0 * half,
    };
    if window.lo_cells + window.hi_cells <= DIRECT_CELLS {
        (0..z.len() as i64)
            .map(|i| {
                cell_integral(
                    z,
                    i - window.lo_cells,
                    window.lo_frac,
                    i + window.hi_cells,
                    window.hi_frac,
                ) / window.width
            })
            .collect()
    } else {
        running_average(z, &window)
    }
}

/// The window around sample i, in index units: from `i - lo_cells + lo_frac` to
/// `i + hi_cells + hi_frac`, `width` = their distance.
struct Window {
    lo_cells: i64,
    lo_frac: f64,
    hi_cells: i64,
    hi_frac: f64,
    width: f64,
}

/// The moving average from a running sum of the whole cells inside the window (cells
/// `i - lo_cells + 1 ..= i + hi_cells - 1`), compensated so that N updates do not drift, plus
/// the two partial cells at its ends.
fn running_average(z: &[f64], w: &Window) -> Vec<f64> {
    let mut inside = CompensatedSum::default();
    cell_sum(z, 1 - w.lo_cells, w.hi_cells - 1, &mut inside);
    (0..z.len() as i64)
        .map(|i| {
            let (ja, jb) = (i - w.lo_cells, i + w.hi_cells);
            let total = cell_part(z, ja, w.lo_frac, 1.0)
                + inside.value()
                + cell_part(z, jb, 0.0, w.hi_frac);
            // slide: cell jb becomes whole, cell ja + 1 leaves
            inside.add(cell_part(z, jb, 0.0, 1.0));
            inside.add(-cell_part(z, ja + 1, 0.0, 1.0));
            total / w.width
        })
        .collect()
}

/// Adds `∫ z̃` over the whole cells `a..=b` to `sum`: the cells before the first sample and
/// past the last in closed form, the ones between one by one.
fn cell_sum(z: &[f64], a: i64, b: i64, sum: &mut CompensatedSum) {
    if b < a {
        return;
    }
    let last = z.len() as i64 - 1;
    let before = (b.min(-1) - a + 1).max(0);
    let after = (b - a.max(last) + 1).max(0);
    sum.add(before as f64 * z[0]);
    for j in a.max(0)..=b.min(last - 1) {
        sum.add(cell_part(z, j, 0.0, 1.0));
    }
    sum.add(after as f64 * z[last as usize]);
}

/// `∫ z̃ dx` over cell j (index units) from `f0` to `f1` (both in [0, 1]).
fn cell_part(z: &[f64], j: i64, f0: f64, f1: f64) -> f64 {
    let last = z.len() as i64 - 1;
    if f1 <= f0 {
        0.0
    } else if j < 0 {
        (f1 - f0) * z[0]
    } else if j >= last {
        (f1 - f0) * z[last as usize]
    } else {
        let j = j as usize;
        (f1 - f0) * z[j] + 0.5 * (f1 * f1 - f0 * f0) * (z[j + 1] - z[j])
    }
}

/// `∫ z̃ dx` in index units from `ja + fa` to `jb + fb` (fractions in [0, 1)), z̃ linear
/// between samples and constant outside them.
fn cell_integral(z: &[f64], ja: i64, fa: f64, jb: i64, fb: f64) -> f64 {
    let mut total = 0.0;
    for j in ja..=jb {
        let f0 = if j == ja { fa } else { 0.0 };
        let f1 = if j == jb { fb } else { 1.0 };
        total += cell_part(z, j, f0, f1);
    }
    total
}

/// Neumaier's compensated sum: the rounding of each addition is carried, so a long running
/// sum stays within a few ulps of the exact one.
#[derive(Default)]
struct CompensatedSum {
    sum: f64,
    carry: f64,
}

impl CompensatedSum {
    fn add(&mut self, x: f64) {
        let t = self.sum + x;
        self.carry += if self.sum.abs() >= x.abs() {
            (self.sum - t) + x
        } else {
            (x - t) + self.sum
        };
        self.sum = t;
    }

    fn value(&self) -> f64 {
        self.sum + self.carry
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn disc_on_flat_road_is_flat() {
        let z = vec![0.3; 200];
        assert!(disc(&z, 0.05, 0.35).iter().all(|&v| v == 0.3));
        let e = Envelope::Disc {
            radius_m: 0.35,
            pitch_m: 0.184,
        }
        .apply(&z, 0.05);
        let worst = e.iter().map(|v| (v - 0.3).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-15, "{worst}");
        let long = Envelope::Disc {
            radius_m: 0.35,
            pitch_m: 0.184,
        }
        .apply(&vec![0.3; 1_000_000], 0.05);
        let worst = long.iter().map(|v| (v - 0.3).abs()).fold(0.0, f64::max);
        assert!(worst < 1e-15, "{worst}");
    }

    /// A 0.1 m spike under a 0.35 m disc: within reach the disc rides on the spike and its
    /// bottom traces the arc `0.1 + √(R² - d²) - R`, clipped at 0 where the rim clears it.
    #[test]
    fn disc_over_a_spike_traces_the_circular_arc() {
        let (ds, r, i0) = (0.05, 0.35, 100);
        let mut z = vec![0.0; 201];
        z[i0] = 0.1;
        let e = disc(&z, ds, r);
        for (i, &v) in e.iter().enumerate() {
            let d = (i as f64 - i0 as f64).abs() * ds;
            let arc = if d <= r {
                0.1 + (r * r - d * d).sqrt() - r
            } else {
                f64::NEG_INFINITY
            };
            assert_relative_eq!(v, arc.max(0.0), epsilon = 1e-15);
        }
        // d = 0.2 m: 0.1 + √(0.35² - 0.2²) - 0.35 = 0.037228...
        assert_relative_eq!(e[i0 + 4], 0.037_228_132_326_901_43, epsilon = 1e-12);
        // The rim clears the spike beyond d = √(R² - (R - 0.1)²) = 0.2449 m.
        assert!(e[i0 + 4] > 0.0);
        assert_eq!(e[i0 + 5], 0.0);
    }

    #[test]
    fn disc_reaches_the_rim_when_radius_is_a_multiple_of_spacing() {
        let mut z = vec![0.0; 41];
        z[20] = 1.0;
        // At u = R the rim point sits R above the bottom: z_e = 1 + 0 - R.
        let e = disc(&z, 0.05, 0.35);
        assert_relative_eq!(e[27], 1.0 - 0.35, epsilon = 1e-15);
        assert_eq!(e[28], 0.0);
    }

    #[test]
    fn disc_never_lowers_the_profile() {
        let z: Vec<f64> = (0..500).map(|i| (i as f64 * 0.37).sin() * 0.05).collect();
        let e = disc(&z, 0.02, 0.3);
        assert!(z.iter().zip(&e).all(|(a, b)| b >= a));
    }

    #[test]
    fn moving_average_preserves_the_sum_of_a_bump() {
        let mut z = vec![0.0; 300];
        for (i, v) in z.iter_mut().enumerate().skip(100).take(100) {
            *v = ((i * 7919) % 101) as f64 / 100.0 - 0.3;
        }
        for window in [0.184, 0.05, 0.5, 1.37] {
            let y = moving_average(&z, 0.05, window);
            assert_relative_eq!(
                y.iter().sum::<f64>(),
                z.iter().sum::<f64>(),
                max_relative = 1e-12
            );
        }
    }

    #[test]
    fn moving_average_of_a_line_is_the_line_and_of_a_sine_is_attenuated() {
        let ds = 0.05;
        let line: Vec<f64> = (0..100).map(|i| 0.2 + 0.01 * i as f64).collect();
        let y = moving_average(&line, ds, 0.184);
        for i in 5..95 {
            assert_relative_eq!(y[i], line[i], epsilon = 1e-13);
        }
        // A box of width W multiplies a sine of wavenumber k by sin(kW/2)/(kW/2); the
        // linear interpolant lowers it by about (kΔs)²/12 ≈ 2e-3.
        let (k, w) = (std::f64::consts::TAU / 2.0, 0.7);
        let wave: Vec<f64> = (0..400).map(|i| (k * i as f64 * ds).sin()).collect();
        let y = moving_average(&wave, ds, w);
        let gain = (k * w / 2.0).sin() / (k * w / 2.0);
        for i in 50..350 {
            assert_relative_eq!(y[i], gain * wave[i], epsilon = 3e-3);
        }
    }

    /// A rough random-looking profile with a non-zero start and end.
    fn rough(n: usize) -> Vec<f64> {
        let mut r = 0x9e37_79b9_7f4a_7c15u64;
        (0..n)
            .map(|i| {
                r ^= r << 13;
                r ^= r >> 7;
                r ^= r << 17;
                0.3 + 0.2 * (i as f64 * 0.01).sin() + ((r >> 11) as f64 / (1u64 << 53) as f64 - 0.5)
            })
            .collect()
    }

    /// The running sum takes over from the sample-by-sample integral above 64 cells: on both
    /// sides of the switch, and for windows reaching past both ends, the two agree to
    /// rounding (that of the direct sum over up to 8000 cells).
    #[test]
    fn running_sum_matches_the_direct_integral() {
        let z = rough(3000);
        for window_m in [3.1, 3.25, 3.3, 3.31, 5.0, 17.77, 160.0, 400.0] {
            let half: f64 = 0.5 * window_m / 0.05;
            let (lo, hi) = (half.ceil() as i64, half.floor() as i64);
            let fast = moving_average(&z, 0.05, window_m);
            let direct: Vec<f64> = (0..z.len() as i64)
                .map(|i| {
                    cell_integral(&z, i - lo, lo as f64 - half, i + hi, half - hi as f64)
                        / (2.0 * half)
                })
                .collect();
            let worst = fast
                .iter()
                .zip(&direct)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(worst < 1e-12, "window {window_m} m: {worst}");
        }
    }

    /// A window of 10⁹ m (2·10¹⁰ cells) or 10³⁰⁰ m over a 200 m road: O(N) work, and the
    /// average is the ends' mean weighted by how much of the window lies past each end.
    #[test]
    fn a_window_longer_than_the_road_costs_no_more_than_a_short_one() {
        let z = rough(4001);
        let (z0, zl) = (z[0], z[4000]);
        for window_m in [1e9, 1e300] {
            let y = moving_average(&z, 0.05, window_m);
            assert_eq!(y.len(), z.len());
            for v in [y[0], y[2000], y[4000]] {
                assert!(
                    (v - 0.5 * (z0 + zl)).abs() < 1e-6,
                    "{v} vs {}",
                    0.5 * (z0 + zl)
                );
            }
        }
        let e = Envelope::Disc {
            radius_m: 0.35,
            pitch_m: 1e300,
        }
        .apply(&z, 0.05);
        assert!(e.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn degenerate_parameters_leave_the_profile_unchanged() {
        let z = vec![0.0, 1.0, 0.5];
        assert_eq!(disc(&z, 0.05, 0.0), z);
        assert_eq!(moving_average(&z, 0.05, -1.0), z);
        assert_eq!(moving_average(&z, 0.0, 0.2), z);
        assert_eq!(Envelope::None.apply(&z, 0.05), z);
    }
}
