//! One chart axis (linear or base-10 log) with engineering tick marks: 1-2-5 steps on linear
//! axes; 1-2-5 or decade labels with 1…9 minor lines on log axes. Implements plotters' `Ranged`
//! so the mesh, the tick labels and every drawn element share one mapping.

use std::ops::Range;
use std::sync::Arc;

use plotters::coord::ranged1d::{KeyPointHint, NoDefaultFormatting, Ranged, ValueFormatter};

/// How data values are spaced along the axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Scale {
    Linear,
    Log10,
}

/// A finite axis range `lo < hi` (both positive on a log axis), in data units.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Axis {
    scale: Scale,
    lo: f64,
    hi: f64,
    /// Upper bound on labelled ticks, so the labels and the mesh agree on the tick step.
    max_labels: usize,
    /// Names of the categories at 0, 1, 2, … on a categorical axis (None: a numeric axis).
    categories: Option<Arc<[String]>>,
}

/// Labelled ticks on an axis unless [`Axis::with_max_labels`] says otherwise.
const DEFAULT_MAX_LABELS: usize = 10;

/// Relative tolerance for "is this tick inside the range" and mantissa tests.
const TICK_EPS: f64 = 1e-9;

impl Axis {
    /// The exact range `lo..hi`; callers pass `lo < hi`, finite, positive for `Log10`.
    pub(crate) fn exact(scale: Scale, lo: f64, hi: f64) -> Self {
        Self {
            scale,
            lo,
            hi,
            max_labels: DEFAULT_MAX_LABELS,
            categories: None,
        }
    }

    /// A categorical axis: category `k` sits at `k`, with half a slot of room at either end,
    /// and its tick is labelled with its name.
    pub(crate) fn categories(names: &[&str]) -> Self {
        let n = names.len().max(1) as f64;
        Self {
            categories: Some(names.iter().map(|s| s.to_string()).collect()),
            ..Self::exact(Scale::Linear, -0.5, n - 0.5)
        }
    }

    /// Caps the number of labelled ticks (the axis length in pixels decides what fits).
    pub(crate) fn with_max_labels(mut self, max_labels: usize) -> Self {
        self.max_labels = max_labels.max(2);
        self
    }

    /// A range for data spanning `lo..=hi`: it grows by `pad_fraction` of the span on each side
    /// (of the span in decades on a log axis, which is then widened to the next 1-2-5 values);
    /// a single value is given a span around it.
    pub(crate) fn fit(scale: Scale, lo: f64, hi: f64, pad_fraction: f64) -> Self {
        match scale {
            Scale::Linear => {
                let (lo, hi) = if hi > lo {
                    let pad = (hi - lo) * pad_fraction;
                    (lo - pad, hi + pad)
                } else {
                    let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
                    (lo - half, hi + half)
                };
                Self::exact(scale, lo, hi)
            }
            Scale::Log10 => {
                let (lo, hi) = if hi > lo {
                    let pad = 10f64.powf((hi / lo).log10() * pad_fraction);
                    (lo / pad, hi * pad)
                } else {
                    (lo / 2.0, hi * 2.0)
                };
                Self::exact(scale, snap_down_125(lo), snap_up_125(hi))
            }
        }
    }

    /// The number of categories of a categorical axis.
    pub(crate) fn category_count(&self) -> Option<usize> {
        self.categories.as_ref().map(|c| c.len())
    }

    pub(crate) fn lo(&self) -> f64 {
        self.lo
    }

    pub(crate) fn hi(&self) -> f64 {
        self.hi
    }

    /// Whether `v` can be placed on this axis at all (finite; positive on a log axis).
    pub(crate) fn accepts(&self, v: f64) -> bool {
        v.is_finite() && (self.scale == Scale::Linear || v > 0.0)
    }

    fn transform(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => v,
            Scale::Log10 => v.log10(),
        }
    }

    /// Position along the axis: 0 at `lo`, 1 at `hi`, linear in the drawn (pixel) space.
    /// Non-finite for values the axis does not accept.
    pub(crate) fn to_unit(&self, v: f64) -> f64 {
        let t0 = self.transform(self.lo);
        let t1 = self.transform(self.hi);
        (self.transform(v) - t0) / (t1 - t0)
    }

    /// Inverse of [`Axis::to_unit`].
    pub(crate) fn value_at(&self, u: f64) -> f64 {
        match self.scale {
            Scale::Linear => self.lo + u * (self.hi - self.lo),
            Scale::Log10 => 10f64.powf(self.lo.log10() + u * (self.hi / self.lo).log10()),
        }
    }

    fn contains_tick(&self, v: f64) -> bool {
        let tol = TICK_EPS * (self.hi - self.lo).abs().max(self.hi.abs());
        v >= self.lo - tol && v <= self.hi + tol
    }

    /// Labelled tick positions.
    pub(crate) fn major_ticks(&self) -> Vec<f64> {
        let max_count = self.max_labels;
        if let Some(names) = &self.categories {
            // every category when they fit, else every second, third, … from the first
            let every = names.len().div_ceil(max_count).max(1);
            return (0..names.len()).step_by(every).map(|k| k as f64).collect();
        }
        match self.scale {
            Scale::Linear => self.linear_multiples(self.linear_step()),
            Scale::Log10 => {
                let decades = (self.hi / self.lo).log10();
                let fine = self.log_multiples(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
                let one_two_five = self.log_multiples(&[1.0, 2.0, 5.0]);
                if decades < 1.0 && fine.len() <= max_count && one_two_five.len() < 3 {
                    fine
                } else if one_two_five.len() <= max_count && one_two_five.len() >= 2 {
                    one_two_five
                } else {
                    let all = self.log_multiples(&[1.0]);
                    let every = all.len().div_ceil(max_count).max(1);
                    all.into_iter().step_by(every).collect()
                }
            }
        }
    }

    /// Unlabelled grid positions (a superset of the major ones), at most `max_count`.
    pub(crate) fn minor_ticks(&self, max_count: usize) -> Vec<f64> {
        if let Some(names) = &self.categories {
            return (0..names.len()).map(|k| k as f64).collect();
        }
        match self.scale {
            Scale::Linear => {
                let major = self.linear_step();
                let divisions = if mantissa(major) < 1.5 || mantissa(major) > 4.0 {
                    5.0
                } else {
                    4.0
                };
                let minor = self.linear_multiples(major / divisions);
                if minor.len() <= max_count {
                    minor
                } else {
                    self.linear_multiples(major)
                }
            }
            Scale::Log10 => {
                let fine = self.log_multiples(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
                if fine.len() <= max_count {
                    fine
                } else {
                    self.major_ticks()
                }
            }
        }
    }

    fn linear_step(&self) -> f64 {
        nice_step((self.hi - self.lo) / self.max_labels as f64)
    }

    fn linear_multiples(&self, step: f64) -> Vec<f64> {
        let first = (self.lo / step - TICK_EPS).ceil() as i64;
        let last = (self.hi / step + TICK_EPS).floor() as i64;
        (first..=last)
            .map(|k| {
                let v = k as f64 * step;
                if v.abs() < step * TICK_EPS { 0.0 } else { v }
            })
            .collect()
    }

    fn log_multiples(&self, mantissas: &[f64]) -> Vec<f64> {
        let first = self.lo.log10().floor() as i32;
        let last = self.hi.log10().ceil() as i32;
        (first..=last)
            .flat_map(|k| mantissas.iter().map(move |m| m * 10f64.powi(k)))
            .filter(|v| self.contains_tick(*v))
            .collect()
    }

    /// The tick label for `v`: decimals follow the tick step on a linear axis; a log axis
    /// within 0.001…10⁵ has plain numbers, a wider one powers of ten throughout.
    pub(crate) fn label(&self, v: f64) -> String {
        if let Some(names) = &self.categories {
            let k = v.round();
            return if (v - k).abs() < 1e-6 && k >= 0.0 && (k as usize) < names.len() {
                names[k as usize].clone()
            } else {
                String::new()
            };
        }
        match self.scale {
            Scale::Linear => {
                let step = self.linear_step();
                let biggest = self.lo.abs().max(self.hi.abs());
                if !(1e-3..1e5).contains(&biggest) {
                    if v == 0.0 {
                        "0".to_string()
                    } else {
                        power_of_ten(v)
                    }
                } else {
                    let decimals = (-(step.log10() + TICK_EPS).floor()).clamp(0.0, 12.0) as usize;
                    with_minus_sign(format!("{v:.decimals$}"))
                }
            }
            Scale::Log10 if self.lo < 1e-3 * (1.0 - TICK_EPS) || self.hi >= 1e5 => power_of_ten(v),
            Scale::Log10 => general(v),
        }
    }
}

/// Smallest of 1, 2, 5 × 10ᵏ not below `raw` (a positive step).
pub(crate) fn nice_step(raw: f64) -> f64 {
    let raw = if raw > 0.0 && raw.is_finite() {
        raw
    } else {
        1.0
    };
    let decade = 10f64.powf(raw.log10().floor());
    let m = raw / decade;
    let nice = if m <= 1.0 + TICK_EPS {
        1.0
    } else if m <= 2.0 + TICK_EPS {
        2.0
    } else if m <= 5.0 + TICK_EPS {
        5.0
    } else {
        10.0
    };
    nice * decade
}

fn mantissa(v: f64) -> f64 {
    v / 10f64.powf(v.log10().floor())
}

/// Largest 1, 2, 5 × 10ᵏ not above `v > 0`.
pub(crate) fn snap_down_125(v: f64) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    let m = v / decade * (1.0 + TICK_EPS);
    let snapped = if m >= 5.0 {
        5.0
    } else if m >= 2.0 {
        2.0
    } else {
        1.0
    };
    snapped * decade
}

/// Smallest 1, 2, 5 × 10ᵏ not below `v > 0`.
pub(crate) fn snap_up_125(v: f64) -> f64 {
    let decade = 10f64.powf(v.log10().floor());
    let m = v / decade * (1.0 - TICK_EPS);
    let snapped = if m <= 1.0 {
        1.0
    } else if m <= 2.0 {
        2.0
    } else if m <= 5.0 {
        5.0
    } else {
        10.0
    };
    snapped * decade
}

/// Up to four significant digits, trailing zeros dropped; powers of ten outside 0.001…10⁵.
pub(crate) fn general(v: f64) -> String {
    if v == 0.0 {
        return "0".to_string();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let magnitude = v.abs();
    if !(1e-3..1e5).contains(&magnitude) {
        return power_of_ten(v);
    }
    let decimals = (3.0 - magnitude.log10().floor()).clamp(0.0, 12.0) as usize;
    let text = format!("{v:.decimals$}");
    let text = if text.contains('.') {
        text.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        text
    };
    with_minus_sign(text)
}

/// `m×10ᵏ` with three significant digits in `m`, or `10ᵏ` when `m` is 1.
fn power_of_ten(v: f64) -> String {
    let magnitude = v.abs();
    let mut exponent = magnitude.log10().floor() as i32;
    let mut m = (magnitude / 10f64.powi(exponent) * 100.0).round() / 100.0;
    if m >= 10.0 {
        m /= 10.0;
        exponent += 1;
    }
    let sign = if v < 0.0 { "\u{2212}" } else { "" };
    let power = format!("10{}", superscript(exponent));
    if (m - 1.0).abs() < 1e-12 {
        format!("{sign}{power}")
    } else {
        let m = format!("{m:.2}");
        let m = m.trim_end_matches('0').trim_end_matches('.');
        format!("{sign}{m}\u{d7}{power}")
    }
}

fn superscript(exponent: i32) -> String {
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    let mut out = String::new();
    if exponent < 0 {
        out.push('⁻');
    }
    for c in exponent.unsigned_abs().to_string().chars() {
        out.push(DIGITS[c.to_digit(10).unwrap_or(0) as usize]);
    }
    out
}

/// Typographic minus (U+2212) instead of the hyphen.
fn with_minus_sign(text: String) -> String {
    match text.strip_prefix('-') {
        Some(rest) if rest.chars().any(|c| c != '0' && c != '.') => format!("\u{2212}{rest}"),
        Some(rest) => rest.to_string(),
        None => text,
    }
}

impl Ranged for Axis {
    type FormatOption = NoDefaultFormatting;
    type ValueType = f64;

    fn map(&self, value: &f64, limit: (i32, i32)) -> i32 {
        // Callers clip to the range first; the clamp only keeps stray values from overflowing.
        let u = self.to_unit(*value);
        let u = if u.is_finite() {
            u.clamp(-4.0, 5.0)
        } else {
            -4.0
        };
        limit.0 + (f64::from(limit.1 - limit.0) * u).round() as i32
    }

    fn key_points<Hint: KeyPointHint>(&self, hint: Hint) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.minor_ticks(hint.max_num_points())
        } else {
            self.major_ticks()
        }
    }

    fn range(&self) -> Range<f64> {
        self.lo..self.hi
    }
}

impl ValueFormatter<f64> for Axis {
    fn format(value: &f64) -> String {
        general(*value)
    }

    fn format_ext(&self, value: &f64) -> String {
        self.label(*value)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_ticks_are_one_two_five_multiples_inside_the_range() {
        let axis = Axis::exact(Scale::Linear, -0.37, 2.9).with_max_labels(8);
        let ticks = axis.major_ticks();
        assert_eq!(ticks, vec![0.0, 0.5, 1.0, 1.5, 2.0, 2.5]);
        assert!(ticks.len() <= 8);
        let labels: Vec<_> = ticks.iter().map(|t| axis.label(*t)).collect();
        assert_eq!(labels, ["0.0", "0.5", "1.0", "1.5", "2.0", "2.5"]);
        let negative = Axis::exact(Scale::Linear, -1.0, 1.0).with_max_labels(4);
        let labels: Vec<_> = negative
            .major_ticks()
            .iter()
            .map(|t| negative.label(*t))
            .collect();
        assert_eq!(labels, ["\u{2212}1.0", "\u{2212}0.5", "0.0", "0.5", "1.0"]);
    }

    #[test]
    fn log_ticks_choose_one_two_five_then_decades() {
        let fdp_x = Axis::exact(Scale::Log10, 1.0, 80.0);
        assert_eq!(fdp_x.major_ticks(), vec![1.0, 2.0, 5.0, 10.0, 20.0, 50.0]);
        let wide = Axis::exact(Scale::Log10, 1e-9, 1e-1).with_max_labels(6);
        let ticks = wide.major_ticks();
        assert!(ticks.len() <= 6, "{ticks:?}");
        assert!(
            ticks
                .iter()
                .all(|t| (t.log10() - t.log10().round()).abs() < 1e-9)
        );
        let minor = fdp_x.minor_ticks(100);
        assert_eq!(minor.len(), 9 + 8);
        assert!(minor.iter().all(|t| (1.0..=80.0).contains(t)));
    }

    #[test]
    fn labels_are_short_and_use_powers_of_ten_far_from_one() {
        assert_eq!(general(0.002), "0.002");
        assert_eq!(general(31.5), "31.5");
        assert_eq!(general(20000.0), "20000");
        assert_eq!(general(1e-6), "10⁻⁶");
        assert_eq!(general(2.5e-7), "2.5×10⁻⁷");
        assert_eq!(general(-0.5), "\u{2212}0.5");
        assert_eq!(general(3e6), "3×10⁶");
    }

    #[test]
    fn a_log_axis_beyond_plain_numbers_labels_every_tick_as_a_power() {
        let psd = Axis::exact(Scale::Log10, 1e-6, 10.0);
        let labels: Vec<_> = [1e-6, 1e-3, 1.0, 10.0]
            .iter()
            .map(|v| psd.label(*v))
            .collect();
        assert_eq!(labels, ["10⁻⁶", "10⁻³", "10⁰", "10¹"]);
        let fdp = Axis::exact(Scale::Log10, 0.001, 50.0);
        assert_eq!(fdp.label(0.001), "0.001");
        assert_eq!(fdp.label(20.0), "20");
    }

    #[test]
    fn unit_mapping_round_trips_on_both_scales() {
        for axis in [
            Axis::exact(Scale::Linear, -3.0, 7.0),
            Axis::exact(Scale::Log10, 0.01, 100.0),
        ] {
            assert!(axis.to_unit(axis.lo()).abs() < 1e-12);
            assert!((axis.to_unit(axis.hi()) - 1.0).abs() < 1e-12);
            for u in [0.0, 0.25, 0.5, 0.9, 1.0] {
                assert!((axis.to_unit(axis.value_at(u)) - u).abs() < 1e-12);
            }
        }
        let log = Axis::exact(Scale::Log10, 0.01, 100.0);
        assert!((log.to_unit(1.0) - 0.5).abs() < 1e-12);
        assert!(!log.to_unit(0.0).is_finite());
        assert!(!log.accepts(-1.0));
    }

    #[test]
    fn fitted_log_range_snaps_outward_to_one_two_five() {
        let axis = Axis::fit(Scale::Log10, 0.13, 28.0, 0.0);
        assert_eq!((axis.lo(), axis.hi()), (0.1, 50.0));
        let exact = Axis::fit(Scale::Log10, 0.2, 5.0, 0.0);
        assert_eq!((exact.lo(), exact.hi()), (0.2, 5.0));
        let constant = Axis::fit(Scale::Linear, 4.0, 4.0, 0.05);
        assert!(constant.lo() < 4.0 && constant.hi() > 4.0);
    }

    #[test]
    fn a_categorical_axis_labels_each_slot_with_its_name() {
        let axis = Axis::categories(&["A", "B", "C"]);
        assert_eq!((axis.lo(), axis.hi()), (-0.5, 2.5));
        assert_eq!(axis.major_ticks(), vec![0.0, 1.0, 2.0]);
        let labels: Vec<_> = axis.major_ticks().iter().map(|t| axis.label(*t)).collect();
        assert_eq!(labels, ["A", "B", "C"]);
        assert_eq!(axis.label(0.5), "");
        let names: Vec<String> = (1..=14).map(|k| format!("S{k}")).collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        let crowded = Axis::categories(&names).with_max_labels(5);
        assert_eq!(crowded.major_ticks(), vec![0.0, 3.0, 6.0, 9.0, 12.0]);
        assert_eq!(crowded.minor_ticks(100).len(), 14);
    }

    #[test]
    fn nice_step_is_the_smallest_one_two_five_not_below() {
        assert_eq!(nice_step(0.3), 0.5);
        assert_eq!(nice_step(1.0), 1.0);
        assert_eq!(nice_step(1.01), 2.0);
        assert_eq!(nice_step(60.0), 100.0);
    }
}
