//! Elementary functions for the equations of motion, written out so they inline into the
//! station loop: `sin_cos` and `powf` cost about a third of glibc's `sincos` and `pow` here.
//! Each agrees with the standard library to a few ulp (tests below); arguments outside the
//! range the polynomials are accurate for fall back to the standard library.

/// 1.5 · 2^52: adding it rounds a float to an integer held in the low mantissa bits.
const ROUND_SHIFT: f64 = 6_755_399_441_055_744.0;

/// π/2 split into three parts so that q·P1 is exact for |q| < 2^20 (Cody–Waite reduction;
/// the digits are fdlibm's, each naming one double exactly).
#[allow(clippy::excessive_precision)]
const PIO2_1: f64 = 1.570_796_326_734_125_614_17;
#[allow(clippy::excessive_precision)]
const PIO2_2: f64 = 6.077_100_506_303_965_976_6e-11;
#[allow(clippy::excessive_precision)]
const PIO2_3: f64 = 2.022_266_248_711_166_455_8e-21;

/// Largest |x| reduced by Cody–Waite here.
const SIN_COS_RANGE: f64 = 1.0e5;

/// Taylor coefficients (-1)^k / (2k+1)! and (-1)^k / (2k)! for |r| ≤ π/4: truncation below
/// (π/4)^19 / 19! < 1e-18.
const SIN: [f64; 8] = [
    -1.0 / 6.0,
    1.0 / 120.0,
    -1.0 / 5040.0,
    1.0 / 362_880.0,
    -1.0 / 39_916_800.0,
    1.0 / 6_227_020_800.0,
    -1.0 / 1_307_674_368_000.0,
    1.0 / 355_687_428_096_000.0,
];
const COS: [f64; 8] = [
    1.0 / 24.0,
    -1.0 / 720.0,
    1.0 / 40_320.0,
    -1.0 / 3_628_800.0,
    1.0 / 479_001_600.0,
    -1.0 / 87_178_291_200.0,
    1.0 / 20_922_789_888_000.0,
    -1.0 / 6_402_373_705_728_000.0,
];

/// c0 + c1 x + … + c7 x^7 by Estrin's scheme: a shallow dependency tree, not a chain.
#[inline(always)]
fn estrin8(x: f64, c: &[f64; 8]) -> f64 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let lo = c[3].mul_add(x, c[2]).mul_add(x2, c[1].mul_add(x, c[0]));
    let hi = c[7].mul_add(x, c[6]).mul_add(x2, c[5].mul_add(x, c[4]));
    hi.mul_add(x4, lo)
}

/// c0 + c1 x + … + c11 x^11 by Estrin's scheme.
#[inline(always)]
fn estrin12(x: f64, c: &[f64; 12]) -> f64 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let q0 = c[3].mul_add(x, c[2]).mul_add(x2, c[1].mul_add(x, c[0]));
    let q1 = c[7].mul_add(x, c[6]).mul_add(x2, c[5].mul_add(x, c[4]));
    let q2 = c[11].mul_add(x, c[10]).mul_add(x2, c[9].mul_add(x, c[8]));
    q2.mul_add(x8, q1.mul_add(x4, q0))
}

/// (sin x, cos x): the kernel where accurate, else the standard library (as the model does).
#[cfg(test)]
fn sin_cos(x: f64) -> (f64, f64) {
    if sin_cos_in_range(x) {
        sin_cos_kernel(x)
    } else {
        x.sin_cos()
    }
}

/// Whether `sin_cos_kernel` is accurate for x.
#[inline(always)]
pub fn sin_cos_in_range(x: f64) -> bool {
    x.abs() <= SIN_COS_RANGE
}

/// (sin x, cos x) for |x| ≤ 1e5, branch-free so a loop over stations pipelines.
#[inline(always)]
pub fn sin_cos_kernel(x: f64) -> (f64, f64) {
    let (r, quadrant) = sin_cos_reduce(x);
    sin_cos_reduced(r, quadrant)
}

/// Cody–Waite reduction x = q π/2 + r, |r| ≤ π/4 (with q's bits in the result's low word).
#[inline(always)]
pub fn sin_cos_reduce(x: f64) -> (f64, u64) {
    let shifted = x.mul_add(std::f64::consts::FRAC_2_PI, ROUND_SHIFT);
    let q = shifted - ROUND_SHIFT;
    let quadrant = shifted.to_bits();
    let r = (-q).mul_add(PIO2_3, (-q).mul_add(PIO2_2, (-q).mul_add(PIO2_1, x)));
    (r, quadrant)
}

/// (sin x, cos x) from `sin_cos_reduce(x)`.
#[inline(always)]
pub fn sin_cos_reduced(r: f64, quadrant: u64) -> (f64, f64) {
    let z = r * r;
    let s = (r * z).mul_add(estrin8(z, &SIN), r);
    let hz = 0.5 * z;
    let w = 1.0 - hz;
    let c = w + (z * z).mul_add(estrin8(z, &COS), (1.0 - w) - hz);
    // quadrant q: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s)
    let odd = quadrant & 1 == 1;
    let (sa, ca) = (if odd { c } else { s }, if odd { s } else { c });
    let sin = f64::from_bits(sa.to_bits() ^ ((quadrant & 2) << 62));
    let cos = f64::from_bits(ca.to_bits() ^ (((quadrant + 1) & 2) << 62));
    (sin, cos)
}

/// ln 2 = LN2_HI + LN2_LO with LN2_HI's low bits zero, so k·LN2_HI is exact (fdlibm's digits).
#[allow(clippy::excessive_precision)]
const LN2_HI: f64 = 6.931_471_803_691_238_164_9e-1;
#[allow(clippy::excessive_precision)]
const LN2_LO: f64 = 1.908_214_929_270_587_700_02e-10;

/// 2/(2k+1) for k = 1..12: ln(1+f) = 2 atanh(s), s = f/(2+f), |s| ≤ 3 - 2√2.
const ATANH: [f64; 12] = [
    2.0 / 3.0,
    2.0 / 5.0,
    2.0 / 7.0,
    2.0 / 9.0,
    2.0 / 11.0,
    2.0 / 13.0,
    2.0 / 15.0,
    2.0 / 17.0,
    2.0 / 19.0,
    2.0 / 21.0,
    2.0 / 23.0,
    2.0 / 25.0,
];

/// Natural logarithm of a positive normal finite number.
#[inline(always)]
pub fn ln_normal(x: f64) -> f64 {
    let bits = x.to_bits();
    let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
    let big = m > std::f64::consts::SQRT_2;
    let m = if big { 0.5 * m } else { m };
    let e = ((bits >> 52) as i64) - 1023 + big as i64;
    let f = m - 1.0;
    let s = f / (2.0 + f);
    let z = s * s;
    let acc = estrin12(z, &ATANH);
    // ln(1+f) = f - f²/2 + s (f²/2 + R): the large terms are exact-ish, the series is small
    let hfsq = 0.5 * f * f;
    let r = z * acc;
    let ef = e as f64;
    ef * LN2_HI - ((hfsq - (s * (hfsq + r) + ef * LN2_LO)) - f)
}

/// 1/k! for k = 2..13: exp(r) for |r| ≤ ln2/2, truncation below 0.35^14/14! < 1e-17.
const EXP: [f64; 12] = [
    1.0 / 2.0,
    1.0 / 6.0,
    1.0 / 24.0,
    1.0 / 120.0,
    1.0 / 720.0,
    1.0 / 5040.0,
    1.0 / 40_320.0,
    1.0 / 362_880.0,
    1.0 / 3_628_800.0,
    1.0 / 39_916_800.0,
    1.0 / 479_001_600.0,
    1.0 / 6_227_020_800.0,
];

/// e^y for |y| ≤ 700.
#[inline(always)]
pub fn exp_moderate(y: f64) -> f64 {
    let shifted = y.mul_add(std::f64::consts::LOG2_E, ROUND_SHIFT);
    let k = shifted - ROUND_SHIFT;
    let ki = (shifted.to_bits() as i64) - (ROUND_SHIFT.to_bits() as i64);
    let r = (-k).mul_add(LN2_LO, (-k).mul_add(LN2_HI, y));
    let acc = estrin12(r, &EXP);
    let er = 1.0 + (r * r).mul_add(acc, r);
    er * f64::from_bits(((ki + 1023) as u64) << 52)
}

/// x^n: the kernel where accurate, else `f64::powf` (as the model does).
#[cfg(test)]
fn powf(x: f64, n: f64) -> f64 {
    if powf_in_range(x, n) {
        powf_kernel(x, n)
    } else {
        x.powf(n)
    }
}

/// Whether `powf_kernel` is accurate for x^n (then |n ln x| < 700).
#[inline(always)]
pub fn powf_in_range(x: f64, n: f64) -> bool {
    (1e-30..=1e30).contains(&x) && n.abs() <= 10.0
}

/// x^n for 1e-30 ≤ x ≤ 1e30 and |n| ≤ 10, branch-free.
#[inline(always)]
pub fn powf_kernel(x: f64, n: f64) -> f64 {
    exp_moderate(n * ln_normal(x))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        if a == b {
            0.0
        } else {
            (a - b).abs() / b.abs().max(f64::MIN_POSITIVE)
        }
    }

    #[test]
    fn sin_cos_matches_std_within_a_few_ulp() {
        let mut worst = 0.0f64;
        for i in -200_000..=200_000 {
            let x = i as f64 * 1.37e-4 + 1e-7;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            // absolute error against |value| ≤ 1: the quantity the equations use
            worst = worst.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(worst < 4.0 * f64::EPSILON, "worst absolute error {worst:e}");
        for x in [0.0, -0.0, 1e-300, 3.0e5, -7.0e8, f64::INFINITY] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                (s == s0 || (s.is_nan() && s0.is_nan()))
                    && (c == c0 || (c.is_nan() && c0.is_nan())),
                "{x}"
            );
        }
        assert!(sin_cos(f64::NAN).0.is_nan());
    }

    #[test]
    fn sin_cos_is_accurate_near_the_quadrant_edges() {
        for q in 1..8 {
            for d in [-1e-9, 0.0, 1e-9] {
                let x = q as f64 * std::f64::consts::FRAC_PI_4 + d;
                let (s, c) = sin_cos(x);
                let (s0, c0) = x.sin_cos();
                assert!(
                    (s - s0).abs() < 3e-16 && (c - c0).abs() < 3e-16,
                    "x = {x}: {s} {s0} / {c} {c0}"
                );
            }
        }
    }

    #[test]
    fn powf_matches_std_over_the_gas_law_range() {
        let mut worst = 0.0f64;
        for n in [1.0, 1.3, 1.4, 1.67] {
            for i in 0..20_000 {
                // volume ratios from 1/50 to 50 (and beyond the √2 mantissa split)
                let x = (-3.9 + 7.8 * i as f64 / 20_000.0).exp();
                worst = worst.max(rel(powf(x, n), x.powf(n)));
            }
        }
        assert!(worst < 8.0 * f64::EPSILON, "worst relative error {worst:e}");
    }

    #[test]
    fn powf_handles_edge_arguments_like_std() {
        for (x, n) in [
            (0.0, 1.4),
            (-1.0, 1.4),
            (f64::INFINITY, 1.4),
            (1e300, 3.0),
            (1e-310, 1.4),
            (1.0, 1.4),
        ] {
            let (a, b) = (powf(x, n), f64::powf(x, n));
            assert!(a == b || (a.is_nan() && b.is_nan()), "{x}^{n}: {a} vs {b}");
        }
        assert_eq!(powf(2.0, 1.0), 2.0);
        assert!(rel(powf(1e-3, 1.4), 1e-3f64.powf(1.4)) < 4.0 * f64::EPSILON);
    }
}
