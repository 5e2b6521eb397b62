//! When the basic (RMS) evaluation method is not sufficient, ISO 2631-1 §6.3.

/// Crest factor above which the basic method may underestimate effects, ISO 2631-1 §6.2.
pub const CREST_FACTOR_LIMIT: f64 = 9.0;
/// MTVV / a_w above which the additional method is needed, ISO 2631-1 §6.3.3 eq. (6).
pub const MTVV_RATIO_LIMIT: f64 = 1.5;
/// VDV / (a_w T^¼) above which the additional method is needed, ISO 2631-1 §6.3.3 eq. (7).
pub const VDV_RATIO_LIMIT: f64 = 1.75;

/// The three §6.3 ratios and whether each is within its limit.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct BasicMethodCheck {
    /// The crest factor tested (the report's `crest_factor`; not serialised twice).
    #[serde(skip)]
    pub crest_factor: f64,
    /// MTVV / a_w.
    pub mtvv_ratio: f64,
    /// VDV / (a_w T^¼).
    pub vdv_ratio: f64,
    pub crest_factor_exceeded: bool,
    pub mtvv_ratio_exceeded: bool,
    pub vdv_ratio_exceeded: bool,
    /// True when no ratio exceeds its limit (the RMS a_w alone describes the exposure).
    pub sufficient: bool,
}

/// ISO 2631-1 §6.3: the basic method is not sufficient when the crest factor exceeds 9, or
/// MTVV/a_w > 1.5, or VDV/(a_w T^¼) > 1.75, T being the record duration in seconds.
/// A ratio that is undefined (a_w = 0) counts as not exceeded.
pub fn basic_method_sufficient(
    crest_factor: f64,
    aw_m_s2: f64,
    mtvv_m_s2: f64,
    vdv_m_s175: f64,
    duration_s: f64,
) -> BasicMethodCheck {
    let mtvv_ratio = mtvv_m_s2 / aw_m_s2;
    let vdv_ratio = vdv_m_s175 / (aw_m_s2 * duration_s.powf(0.25));
    let crest_factor_exceeded = crest_factor > CREST_FACTOR_LIMIT;
    let mtvv_ratio_exceeded = mtvv_ratio > MTVV_RATIO_LIMIT;
    let vdv_ratio_exceeded = vdv_ratio > VDV_RATIO_LIMIT;
    BasicMethodCheck {
        crest_factor,
        mtvv_ratio,
        vdv_ratio,
        crest_factor_exceeded,
        mtvv_ratio_exceeded,
        vdv_ratio_exceeded,
        sufficient: !(crest_factor_exceeded || mtvv_ratio_exceeded || vdv_ratio_exceeded),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_ratio_trips_alone() {
        // A stationary sine: CF √2, MTVV/aw 1, VDV/(aw T^¼) = (3/8)^¼ √2 ≈ 1.107.
        let t: f64 = 100.0;
        let aw = 1.0;
        let vdv_sine = (3.0 * t / 8.0).powf(0.25) * 2f64.sqrt() * aw;
        let ok = basic_method_sufficient(2f64.sqrt(), aw, aw, vdv_sine, t);
        assert!(ok.sufficient);
        assert!((ok.vdv_ratio - (0.375f64).powf(0.25) * 2f64.sqrt()).abs() < 1e-12);

        let cf = basic_method_sufficient(9.5, aw, aw, vdv_sine, t);
        assert!(!cf.sufficient && cf.crest_factor_exceeded && !cf.mtvv_ratio_exceeded);
        let m = basic_method_sufficient(2.0, aw, 1.6, vdv_sine, t);
        assert!(!m.sufficient && m.mtvv_ratio_exceeded && !m.vdv_ratio_exceeded);
        let v = basic_method_sufficient(2.0, aw, aw, 1.8 * t.powf(0.25), t);
        assert!(!v.sufficient && v.vdv_ratio_exceeded && !v.crest_factor_exceeded);
    }
}
