//! The scenario's speed (MODEL.md §11): `speed_kmh` for a constant speed, or `[speed]` with a
//! piecewise-linear profile, given inline (`profile = [[t_s, v_kmh], …]`) or as a CSV file
//! (`file = "speed.csv"`, columns `t_s,speed_kmh`), each point within its plausible range
//! ([`ranges`], docs/RANGES.md).

use serde::{Deserialize, Serialize};
use std::path::PathBuf;
use trackride_core::units::M_S_PER_KMH;
use trackride_core::{SpecError, SpeedProfile, speed::SpeedProfileError};
use trackride_terrain::Range;

/// Plausible ranges of a speed profile.
pub mod ranges {
    use trackride_terrain::Range;
    /// A point's speed (0: standing still).
    pub const PROFILE_SPEED_KMH: Range = Range::new(0.0, 150.0, "km/h");
    /// The forward acceleration between two points: about 1 g either way.
    pub const ACC_M_S2: Range = Range::new(-10.0, 10.0, "m/s²");
    /// The time between two points.
    pub const INTERVAL_S: Range = Range::new(1e-3, 86_400.0, "s");
    /// Points in a profile.
    pub const MAX_POINTS: usize = 1_000_000;
}

/// `[speed]` as written: one of `profile` and `file`.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SpeedSpec {
    /// `[t_s, v_kmh]` points, linear between them, the first at t = 0, times increasing.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub profile: Option<Vec<[f64; 2]>>,
    /// A CSV file of the points, relative to the scenario file: header `t_s,speed_kmh`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<PathBuf>,
}

/// A validated speed setting.
#[derive(Clone, Debug, PartialEq)]
pub enum Speed {
    /// `speed_kmh`, in m/s.
    Constant(f64),
    /// An inline profile.
    Profile(SpeedProfile),
    /// A profile in a file, read by the front end (`read_csv`) and set with
    /// `Scenario::set_speed_profile`; `profile` is None until then.
    File {
        path: PathBuf,
        profile: Option<SpeedProfile>,
    },
}

impl SpeedSpec {
    pub fn validate(&self) -> Result<Speed, SpecError> {
        match (&self.profile, &self.file) {
            (Some(points), None) => {
                let points: Vec<(f64, f64)> = points.iter().map(|p| (p[0], p[1])).collect();
                profile_from_kmh(&points, |i| format!("speed.profile[{i}]"))
                    .map(Speed::Profile)
                    .map_err(|(key, reason)| SpecError::new(key, reason))
            }
            (None, Some(path)) => Ok(Speed::File {
                path: path.clone(),
                profile: None,
            }),
            (Some(_), Some(_)) => Err(SpecError::new(
                "speed",
                "give either `profile` or `file`, not both",
            )),
            (None, None) => Err(SpecError::new(
                "speed",
                "give `profile = [[t_s, v_kmh], …]` or `file = \"speed.csv\"`",
            )),
        }
    }
}

/// The profile through `(t_s, v_kmh)` points, each within its range; an error names the point
/// (by `place(index)`) and the reason.
pub fn profile_from_kmh(
    points: &[(f64, f64)],
    place: impl Fn(usize) -> String,
) -> Result<SpeedProfile, (String, String)> {
    if points.len() > ranges::MAX_POINTS {
        return Err((
            place(ranges::MAX_POINTS),
            format!(
                "{} points: a profile has at most {}",
                points.len(),
                ranges::MAX_POINTS
            ),
        ));
    }
    let si: Vec<(f64, f64)> = points.iter().map(|&(t, v)| (t, v * M_S_PER_KMH)).collect();
    let profile = SpeedProfile::piecewise_linear(&si).map_err(|e| {
        let index = match e {
            SpeedProfileError::Empty | SpeedProfileError::LateStart { .. } => 0,
            SpeedProfileError::NonFiniteTime { index, .. }
            | SpeedProfileError::NonFiniteSpeed { index, .. }
            | SpeedProfileError::NegativeSpeed { index, .. }
            | SpeedProfileError::NotIncreasing { index, .. } => index,
        };
        let reason = match e {
            SpeedProfileError::NegativeSpeed { .. } => format!(
                "the speed {} km/h is negative (the vehicle only drives forward)",
                points[index].1
            ),
            SpeedProfileError::NonFiniteSpeed { .. } => {
                format!("the speed {} km/h is not a finite number", points[index].1)
            }
            other => {
                let text = other.to_string();
                let prefix = format!("point {index}: ");
                text.strip_prefix(&prefix).unwrap_or(&text).to_string()
            }
        };
        (place(index), reason)
    })?;
    let check = |index: usize, range: Range, value: f64, what: &str| {
        range
            .check(value)
            .map_err(|r| (place(index), format!("{what}: {r}")))
    };
    for (i, &(_, v)) in points.iter().enumerate() {
        check(i, ranges::PROFILE_SPEED_KMH, v, "speed")?;
    }
    for (i, pair) in points.windows(2).enumerate() {
        let ((ta, va), (tb, vb)) = (pair[0], pair[1]);
        check(
            i + 1,
            ranges::INTERVAL_S,
            tb - ta,
            "time since the previous point",
        )?;
        let acc = (vb - va) * M_S_PER_KMH / (tb - ta);
        check(
            i + 1,
            ranges::ACC_M_S2,
            acc,
            "forward acceleration from the previous point",
        )?;
    }
    Ok(profile)
}

/// A line of a speed file that cannot be read.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("line {line}: {reason}")]
pub struct SpeedFileError {
    /// 1-based line number in the file.
    pub line: usize,
    pub reason: String,
}

/// The profile in a speed CSV file: a header `t_s,speed_kmh`, then one point a line; blank
/// lines are skipped, an empty or unreadable field is an error naming its line.
pub fn read_csv(text: &str) -> Result<SpeedProfile, SpeedFileError> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let header: Vec<String> = match lines.next() {
        Some((_, l)) => l.split(',').map(|c| c.trim().to_string()).collect(),
        None => {
            return Err(SpeedFileError {
                line: 1,
                reason: "the file is empty: it needs the header `t_s,speed_kmh` and points".into(),
            });
        }
    };
    if header != ["t_s", "speed_kmh"] {
        return Err(SpeedFileError {
            line: 1,
            reason: format!(
                "the header must be `t_s,speed_kmh`, got `{}`",
                header.join(",")
            ),
        });
    }
    let mut points = Vec::new();
    let mut line_of = Vec::new();
    for (i, l) in lines {
        let line = i + 1;
        if points.len() >= ranges::MAX_POINTS {
            return Err(SpeedFileError {
                line,
                reason: format!("a profile has at most {} points", ranges::MAX_POINTS),
            });
        }
        let fields: Vec<&str> = l.split(',').map(str::trim).collect();
        if fields.len() != 2 {
            return Err(SpeedFileError {
                line,
                reason: format!("{} fields, expected 2 (t_s,speed_kmh)", fields.len()),
            });
        }
        let number = |f: &str, name: &str| -> Result<f64, SpeedFileError> {
            if f.is_empty() {
                return Err(SpeedFileError {
                    line,
                    reason: format!("`{name}` is empty: a profile has no gaps"),
                });
            }
            f.parse::<f64>().map_err(|_| SpeedFileError {
                line,
                reason: format!("`{name}` is not a number: `{f}`"),
            })
        };
        points.push((number(fields[0], "t_s")?, number(fields[1], "speed_kmh")?));
        line_of.push(line);
    }
    if points.is_empty() {
        return Err(SpeedFileError {
            line: 2,
            reason: "no points after the header".into(),
        });
    }
    profile_from_kmh(&points, |i| i.to_string()).map_err(|(index, reason)| {
        let index: usize = index.parse().unwrap_or(0);
        SpeedFileError {
            line: line_of.get(index).copied().unwrap_or(1),
            reason,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(toml_text: &str) -> Result<Speed, SpecError> {
        toml::from_str::<SpeedSpec>(toml_text).unwrap().validate()
    }

    #[test]
    fn an_inline_profile_is_read_in_km_h() {
        let Speed::Profile(p) = spec("profile = [[0.0, 36.0], [10.0, 0.0]]").unwrap() else {
            panic!("a profile");
        };
        assert!((p.initial_speed_m_s() - 10.0).abs() < 1e-12);
        assert!((p.acceleration_at(5.0) + 1.0).abs() < 1e-12);
    }

    /// Negative speed, non-increasing times, a gap, NaN, a late start, too hard an
    /// acceleration: each refused with the point and the reason.
    #[test]
    fn bad_profiles_name_the_point_and_the_reason() {
        for (text, key, why) in [
            (
                "profile = [[0.0, 10.0], [1.0, -5.0]]",
                "speed.profile[1]",
                "negative",
            ),
            (
                "profile = [[0.0, 10.0], [2.0, 10.0], [2.0, 5.0]]",
                "speed.profile[2]",
                "times must increase",
            ),
            (
                "profile = [[0.0, nan]]",
                "speed.profile[0]",
                "not a finite number",
            ),
            (
                "profile = [[1.0, 10.0]]",
                "speed.profile[0]",
                "starts at t = 0",
            ),
            (
                "profile = [[0.0, 100.0], [1.0, 0.0]]",
                "speed.profile[1]",
                "-10 to 10 m/s²",
            ),
            (
                "profile = [[0.0, 200.0]]",
                "speed.profile[0]",
                "0 to 150 km/h",
            ),
            ("profile = []", "speed.profile[0]", "at least one point"),
            ("", "speed", "give `profile"),
            (
                "profile = [[0.0, 1.0]]\nfile = \"s.csv\"",
                "speed",
                "not both",
            ),
        ] {
            let e = spec(text).unwrap_err();
            assert_eq!(e.key, key, "{text}: {e}");
            assert!(e.reason.contains(why), "{text}: {e}");
        }
    }

    #[test]
    fn a_csv_profile_is_read_and_its_errors_name_the_line() {
        let p = read_csv("t_s,speed_kmh\n0,36\n\n10,0\n").unwrap();
        assert!((p.acceleration_at(1.0) + 1.0).abs() < 1e-12);
        for (text, line, why) in [
            ("t_s,speed_kmh\n0,36\n1,\n", 3, "empty"),
            ("t_s,speed_kmh\n0,36\n1,x\n", 3, "not a number"),
            (
                "t_s,speed_kmh\n0,36\n2,30\n1,20\n",
                4,
                "times must increase",
            ),
            ("t_s,speed_kmh\n0,36\n1,-3\n", 3, "negative"),
            ("t_s,speed_kmh\n0,36\n1,NaN\n", 3, "not a finite number"),
            ("time,speed\n0,36\n", 1, "header"),
            ("t_s,speed_kmh\n", 2, "no points"),
            ("", 1, "empty"),
            ("t_s,speed_kmh\n0,36,1\n", 2, "3 fields"),
        ] {
            let e = read_csv(text).unwrap_err();
            assert_eq!(e.line, line, "{text:?}: {e}");
            assert!(e.reason.contains(why), "{text:?}: {e}");
        }
    }
}
