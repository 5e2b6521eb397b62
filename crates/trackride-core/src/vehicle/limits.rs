//! The plausible range of every number in a vehicle file: wide enough for any tracked vehicle
//! from a 1 t robot to a 200 t tank, narrow enough that a typo or a unit slip (mm for m, kN for
//! N) is an error rather than a run that means nothing. docs/VEHICLE.md lists the same table (a
//! test keeps them equal).

use crate::error::SpecError;

/// An interval of accepted values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bounds {
    /// [min, max].
    Closed(f64, f64),
    /// (min, max).
    Open(f64, f64),
}

impl Bounds {
    pub fn contains(self, x: f64) -> bool {
        match self {
            Bounds::Closed(a, b) => x >= a && x <= b,
            Bounds::Open(a, b) => x > a && x < b,
        }
    }

    /// The interval as written in messages and docs: `[0.05, 2]`, `(0, 180)`.
    pub fn text(self) -> String {
        match self {
            Bounds::Closed(a, b) => format!("[{}, {}]", number(a), number(b)),
            Bounds::Open(a, b) => format!("({}, {})", number(a), number(b)),
        }
    }
}

/// A number as people write it: 200000, 0.05, 1e-5, 1e9.
pub fn number(x: f64) -> String {
    let a = x.abs();
    if x == 0.0 || (1e-3..1e6).contains(&a) {
        let s = format!("{x:.6}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{x:e}")
    }
}

/// One key's accepted values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Limit {
    /// The dotted key in the vehicle file.
    pub key: &'static str,
    pub bounds: Bounds,
    /// The unit as written in messages (the key's suffix says it too).
    pub unit: &'static str,
}

use Bounds::{Closed, Open};

/// Every numeric key of a vehicle file and its plausible range.
#[rustfmt::skip]
pub const LIMITS: &[Limit] = &[
    Limit { key: "gravity_m_s2", bounds: Closed(1.0, 30.0), unit: "m/s²" },
    Limit { key: "hull.mass_kg", bounds: Closed(100.0, 2.0e5), unit: "kg" },
    Limit { key: "hull.pitch_inertia_kg_m2", bounds: Closed(10.0, 1.0e7), unit: "kg m²" },
    Limit { key: "hull.roll_inertia_kg_m2", bounds: Closed(10.0, 1.0e7), unit: "kg m²" },
    Limit { key: "hull.cg_from_rear_m", bounds: Open(0.0, 20.0), unit: "m" },
    Limit { key: "hull.track_width_m", bounds: Closed(0.3, 6.0), unit: "m" },
    Limit { key: "hull.cg_from_left_m", bounds: Open(0.0, 6.0), unit: "m" },
    Limit { key: "hull.h_cg_m", bounds: Closed(0.1, 5.0), unit: "m" },
    Limit { key: "stations.pivot_from_rear_m", bounds: Closed(0.0, 20.0), unit: "m" },
    Limit { key: "stations.pivot_below_cg_m", bounds: Closed(-3.0, 3.0), unit: "m" },
    Limit { key: "stations.arm_length_m", bounds: Closed(0.05, 2.0), unit: "m" },
    Limit { key: "stations.unsprung_mass_kg", bounds: Closed(1.0, 5000.0), unit: "kg" },
    Limit { key: "stations.pad_stiffness_n_per_m", bounds: Closed(1.0e4, 1.0e9), unit: "N/m" },
    Limit { key: "stations.rebound_angle_deg", bounds: Open(0.0, 90.0), unit: "°" },
    Limit { key: "stations.bump_angle_deg", bounds: Open(0.0, 180.0), unit: "°" },
    Limit { key: "suspension.stop_stiffness_n_m_per_rad", bounds: Closed(100.0, 1.0e9), unit: "N m/rad" },
    Limit { key: "suspension.lever_arm_m", bounds: Closed(0.005, 1.0), unit: "m" },
    Limit { key: "suspension.piston_area_m2", bounds: Closed(1.0e-5, 0.1), unit: "m²" },
    Limit { key: "suspension.gas_volume_l", bounds: Closed(0.01, 100.0), unit: "L" },
    Limit { key: "suspension.charging_pressure_bar", bounds: Closed(1.0, 500.0), unit: "bar" },
    Limit { key: "suspension.n_static", bounds: Closed(1.0, 2.0), unit: "" },
    Limit { key: "suspension.n_ride", bounds: Closed(1.0, 2.0), unit: "" },
    Limit { key: "suspension.atmospheric_pressure_bar", bounds: Closed(0.5, 1.1), unit: "bar" },
    Limit { key: "suspension.bar_rate_n_m_per_rad", bounds: Closed(100.0, 1.0e8), unit: "N m/rad" },
    Limit { key: "suspension.bar_free_angle_deg", bounds: Open(0.0, 180.0), unit: "°" },
    Limit { key: "damper.coefficient_n_s_per_m", bounds: Closed(0.0, 1.0e7), unit: "N s/m" },
    Limit { key: "damper.bump_coefficient_n_s_per_m", bounds: Closed(0.0, 1.0e7), unit: "N s/m" },
    Limit { key: "damper.rebound_coefficient_n_s_per_m", bounds: Closed(0.0, 1.0e7), unit: "N s/m" },
    Limit { key: "damper.coefficient_n_m_s_per_rad", bounds: Closed(0.0, 1.0e7), unit: "N m s/rad" },
    Limit { key: "damper.bump_coefficient_n_m_s_per_rad", bounds: Closed(0.0, 1.0e7), unit: "N m s/rad" },
    Limit { key: "damper.rebound_coefficient_n_m_s_per_rad", bounds: Closed(0.0, 1.0e7), unit: "N m s/rad" },
    Limit { key: "driver.x_m", bounds: Closed(-10.0, 10.0), unit: "m" },
    Limit { key: "driver.y_m", bounds: Closed(-4.0, 4.0), unit: "m" },
];

/// The limit of `key` (every numeric key has one).
pub fn limit(key: &str) -> &'static Limit {
    LIMITS
        .iter()
        .find(|l| l.key == key)
        .unwrap_or_else(|| panic!("no plausible range is listed for `{key}`"))
}

/// `x` if it lies in the plausible range of `key`, else an error naming the key and the range.
pub fn check(key: &str, x: f64) -> Result<f64, SpecError> {
    let l = limit(key);
    if x.is_finite() && l.bounds.contains(x) {
        return Ok(x);
    }
    let unit = if l.unit.is_empty() {
        String::new()
    } else {
        format!(" {}", l.unit)
    };
    let reason = if x.is_finite() {
        format!(
            "must lie in {}{unit} (the plausible range), got {}",
            l.bounds.text(),
            number(x)
        )
    } else {
        format!(
            "must be a finite number in {}{unit}, got {x}",
            l.bounds.text()
        )
    };
    Err(SpecError::new(key, reason))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn out_of_range_values_name_the_key_and_the_range() {
        let e = check("hull.mass_kg", 1e-300).unwrap_err();
        assert_eq!(e.key, "hull.mass_kg");
        assert!(
            e.reason.contains("[100, 200000] kg") && e.reason.contains("got 1e-300"),
            "{e}"
        );
        assert!(check("suspension.bar_free_angle_deg", 180.0).is_err());
        assert!(check("suspension.bar_free_angle_deg", 0.0).is_err());
        assert_eq!(check("suspension.bar_free_angle_deg", 60.0), Ok(60.0));
        assert!(
            check("driver.x_m", f64::NAN)
                .unwrap_err()
                .reason
                .contains("finite")
        );
        assert!(check("damper.coefficient_n_s_per_m", -1.0).is_err());
        assert_eq!(check("damper.coefficient_n_s_per_m", 0.0), Ok(0.0));
    }

    #[test]
    fn numbers_are_written_as_people_write_them() {
        assert_eq!(number(200000.0), "200000");
        assert_eq!(number(0.05), "0.05");
        assert_eq!(number(1e-5), "1e-5");
        assert_eq!(number(1e9), "1e9");
        assert_eq!(number(-3.0), "-3");
        assert_eq!(number(2.25), "2.25");
    }

    #[test]
    fn every_key_is_listed_once() {
        for (i, a) in LIMITS.iter().enumerate() {
            assert!(LIMITS[..i].iter().all(|b| b.key != a.key), "{}", a.key);
            assert!(matches!(a.bounds, Bounds::Closed(x, y) | Bounds::Open(x, y) if x < y));
        }
    }
}
