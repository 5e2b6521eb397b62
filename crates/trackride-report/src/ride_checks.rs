//! Whether a run stayed where the model means something: a hull riding on its wheels with
//! small pitch and roll angles (MODEL.md §2, §4). A run whose wheels are off the ground more
//! than half the time (on average over the stations), or whose hull pitches or rolls past 15°,
//! gets a warning that says so and what to try.

/// Wheels off the ground for more than this share of the statistics window, on average over
/// the stations, make the vehicle airborne rather than riding.
pub const LIFT_OFF_SHARE_LIMIT: f64 = 0.5;
/// Pitch or roll beyond this, degrees, is far outside the small angles the model is written
/// for (and a hull that turns over).
pub const ATTITUDE_LIMIT_DEG: f64 = 15.0;

/// What the checks look at, over the statistics window.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RideFacts {
    /// (station id, share of time off the ground).
    pub lift_off_shares: Vec<(String, f64)>,
    /// Largest |pitch| and |roll|, rad.
    pub pitch_peak_rad: f64,
    pub roll_peak_rad: f64,
}

/// One line per problem, each saying what happened and what to try; empty for a sound run.
pub fn ride_warnings(facts: &RideFacts) -> Vec<String> {
    let mut out = Vec::new();
    let shares = &facts.lift_off_shares;
    let mean = shares.iter().map(|(_, s)| s).sum::<f64>() / shares.len().max(1) as f64;
    let above = shares
        .iter()
        .filter(|(_, s)| *s > LIFT_OFF_SHARE_LIMIT)
        .count();
    if mean > LIFT_OFF_SHARE_LIMIT
        && let Some((worst, share)) = shares.iter().max_by(|a, b| a.1.total_cmp(&b.1))
    {
        out.push(format!(
            "the wheels are off the ground more than half the time ({:.0} % on average; {above} of {} stations above 50 %, {worst} {:.0} %): the vehicle is flying, not riding, and its peaks are landings. Try a smoother road (a lower terrain level, e.g. examples/paper-calibrated-case-a.toml), a lower speed, or a stiffer or higher-pressure suspension.",
            mean * 100.0,
            shares.len(),
            share * 100.0
        ));
    }
    for (what, peak) in [
        ("pitches", facts.pitch_peak_rad),
        ("rolls", facts.roll_peak_rad),
    ] {
        let deg = peak.to_degrees();
        if deg > ATTITUDE_LIMIT_DEG {
            out.push(format!(
                "the hull {what} to {deg:.0}° (past {ATTITUDE_LIMIT_DEG:.0}°): far beyond the small angles the model is written for. Try a smoother road, a lower speed, or compare with the multibody model (--model multibody, docs/MULTIBODY.md)."
            ));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_riding_vehicle_gets_no_warning() {
        // one wheel hopping most of the time is a rough ride, not a flight
        let facts = RideFacts {
            lift_off_shares: vec![("L1".into(), 0.02), ("R1".into(), 0.9)],
            pitch_peak_rad: 14.9f64.to_radians(),
            roll_peak_rad: 0.01,
        };
        assert!(ride_warnings(&facts).is_empty());
    }

    #[test]
    fn flying_and_large_angles_are_named_with_what_to_try() {
        let facts = RideFacts {
            lift_off_shares: vec![
                ("L1".into(), 0.805),
                ("L2".into(), 0.4),
                ("R3".into(), 0.886),
            ],
            pitch_peak_rad: 0.1,
            roll_peak_rad: 31f64.to_radians(),
        };
        let w = ride_warnings(&facts);
        assert_eq!(w.len(), 2, "{w:?}");
        assert!(
            w[0].contains("70 % on average")
                && w[0].contains("2 of 3 stations")
                && w[0].contains("R3 89 %"),
            "{}",
            w[0]
        );
        assert!(w[0].contains("Try"), "{}", w[0]);
        assert!(
            w[1].contains("rolls to 31°") && w[1].contains("Try"),
            "{}",
            w[1]
        );
    }
}
