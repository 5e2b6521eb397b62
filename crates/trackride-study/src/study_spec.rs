//! The study file as written in TOML (`examples/study-*.toml`).

use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// `[[parameter]]` entries combined as a cartesian product or zipped, each case run over
/// every seed.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StudySpec {
    #[serde(default)]
    pub name: String,
    /// Base scenario, relative to the study file.
    pub scenario: PathBuf,
    #[serde(default)]
    pub combine: Combine,
    /// Terrain seeds every case runs over; exclusive with `seed_count`.
    #[serde(default)]
    pub seeds: Option<Vec<u64>>,
    /// Seeds 1..=seed_count.
    #[serde(default)]
    pub seed_count: Option<u64>,
    #[serde(default, rename = "parameter")]
    pub parameters: Vec<ParameterSpec>,
    /// Metrics drawn against each parameter (default: Table 2's six and the FDP time).
    #[serde(default)]
    pub charts: Option<Vec<String>>,
}

#[derive(Clone, Copy, Debug, Default, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum Combine {
    /// Every combination of the parameters' levels.
    #[default]
    Cartesian,
    /// The i-th level of every parameter together; all must have as many levels.
    Zip,
}

/// One varied parameter: its path and exactly one of `values`, `range`, `sets`.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ParameterSpec {
    /// Dotted path in the scenario or vehicle file (see `ParamPath`).
    pub path: String,
    /// Column and legend name (default: the path).
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default)]
    pub values: Option<Vec<toml::Value>>,
    #[serde(default)]
    pub range: Option<RangeSpec>,
    #[serde(default)]
    pub sets: Option<Vec<SetSpec>>,
}

/// `steps` values from `from` to `to` inclusive, evenly spaced (geometrically with `log`).
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RangeSpec {
    pub from: f64,
    pub to: f64,
    pub steps: usize,
    #[serde(default)]
    pub log: bool,
}

/// A named value, e.g. the paper's pressure set A as a list of 7 pressures.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SetSpec {
    pub label: String,
    pub value: toml::Value,
}

impl RangeSpec {
    /// The values, or why there are none.
    pub fn values(&self) -> Result<Vec<f64>, String> {
        let RangeSpec {
            from,
            to,
            steps,
            log,
        } = *self;
        if !(from.is_finite() && to.is_finite()) {
            return Err(format!("from and to must be finite, got {from} and {to}"));
        }
        if steps == 0 {
            return Err("empty range: steps = 0".into());
        }
        if log && !(from > 0.0 && to > 0.0) {
            return Err(format!(
                "a log range needs positive ends, got {from} and {to}"
            ));
        }
        if steps == 1 {
            return if from == to {
                Ok(vec![from])
            } else {
                Err(format!("steps = 1 but from ({from}) ≠ to ({to})"))
            };
        }
        let last = (steps - 1) as f64;
        Ok((0..steps)
            .map(|i| {
                let u = i as f64 / last;
                if i + 1 == steps {
                    to
                } else if log {
                    // To 12 significant digits, so 4e5 is not written 400000.0000000002.
                    let x = (from.ln() + u * (to.ln() - from.ln())).exp();
                    format!("{x:.11e}").parse().unwrap_or(x)
                } else {
                    from + u * (to - from)
                }
            })
            .collect())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_hit_both_ends_and_space_evenly() {
        let lin = RangeSpec {
            from: 2e5,
            to: 6e5,
            steps: 5,
            log: false,
        }
        .values()
        .unwrap();
        assert_eq!(lin, vec![2e5, 3e5, 4e5, 5e5, 6e5]);
        let log = RangeSpec {
            from: 1.0,
            to: 100.0,
            steps: 3,
            log: true,
        }
        .values()
        .unwrap();
        assert!(log[1] == 10.0 && log[2] == 100.0, "{log:?}");
        assert!(
            RangeSpec {
                from: 1.0,
                to: 2.0,
                steps: 0,
                log: false
            }
            .values()
            .unwrap_err()
            .contains("empty")
        );
        assert!(
            RangeSpec {
                from: 0.0,
                to: 2.0,
                steps: 3,
                log: true
            }
            .values()
            .is_err()
        );
    }
}
