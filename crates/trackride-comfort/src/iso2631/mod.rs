//! ISO 2631-1:1997 whole-body vibration evaluation: weightings, a_w, VDV, MTVV, crest factor,
//! comfort reaction, the §6.3 rule and the multi-axis total value.

mod basic_method;
mod comfort;
mod metrics;
mod total_value;
mod weighting;

pub use basic_method::{
    BasicMethodCheck, CREST_FACTOR_LIMIT, MTVV_RATIO_LIMIT, VDV_RATIO_LIMIT,
    basic_method_sufficient,
};
pub use comfort::{COMFORT_LOWER_BOUNDS_M_S2, ComfortReaction, comfort_reaction};
pub use metrics::{MTVV_INTEGRATION_TIME_S, WeightedStats, crest_factor, mtvv, vdv, weighted_rms};
pub use total_value::{K_COMFORT_SEAT, K_HEALTH_SEATED, total_value};
pub use weighting::{Weighting, WeightingParameters, weight, weighted_stats};
