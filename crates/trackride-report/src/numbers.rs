//! Numbers as a report prints them: significant digits that suit the value, no exponent for
//! everyday magnitudes, a dash for what is not known.

/// `x` to `digits` significant digits (at least 0 decimals); "–" when not finite.
pub fn sig(x: f64, digits: u32) -> String {
    if !x.is_finite() {
        return "–".to_string();
    }
    if x == 0.0 {
        return "0".to_string();
    }
    let magnitude = x.abs().log10().floor() as i32;
    if !(-4..9).contains(&magnitude) {
        return format!("{:.*e}", digits.saturating_sub(1) as usize, x);
    }
    let decimals = (digits as i32 - 1 - magnitude).max(0) as usize;
    format!("{x:.decimals$}")
}

/// `x` to at most 6 significant digits, trailing zeros dropped: an input value as written.
pub fn short(x: f64) -> String {
    let t = sig(x, 6);
    if t.contains('.') && !t.contains('e') {
        t.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        t
    }
}

/// `x` with a fixed number of decimals; "–" when not finite.
pub fn fixed(x: f64, decimals: usize) -> String {
    if x.is_finite() {
        format!("{x:.decimals$}")
    } else {
        "–".to_string()
    }
}

/// A share 0..1 as a percentage with one decimal.
pub fn percent(share: f64) -> String {
    if share.is_finite() {
        format!("{:.1} %", share * 100.0)
    } else {
        "–".to_string()
    }
}

/// A duration in hours as the FDP charts read it: minutes below one hour.
pub fn hours(h: f64) -> String {
    if !h.is_finite() {
        "–".to_string()
    } else if h < 1.0 {
        format!("{:.0} min", h * 60.0)
    } else {
        format!("{h:.1} h")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn significant_digits_follow_the_magnitude() {
        assert_eq!(sig(0.20134, 3), "0.201");
        assert_eq!(sig(1453.04, 3), "1453");
        assert_eq!(sig(-2.475, 3), "-2.48");
        assert_eq!(sig(3.2e-6, 2), "3.2e-6");
        assert_eq!(sig(f64::NAN, 3), "–");
        assert_eq!(sig(0.0, 3), "0");
        assert_eq!(percent(0.805), "80.5 %");
        assert_eq!(hours(0.74), "44 min");
        assert_eq!(hours(2.0), "2.0 h");
        assert_eq!(fixed(1.23456, 2), "1.23");
        assert_eq!(short(0.35), "0.35");
        assert_eq!(short(0.007354000000000001), "0.007354");
        assert_eq!(short(40.0), "40");
    }
}
