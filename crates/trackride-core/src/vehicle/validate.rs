//! From a vehicle file to a `Vehicle`: the station count from `stations.count` or the lists,
//! every value resolved per station and checked against its plausible range (`limits`), the
//! keys of each unit and damper kind asked for where a station has that kind and refused
//! where none has, and the geometric checks (stations front to rear, bump beyond rebound, gas
//! not exhausted before the bump stop). Errors name the key, the station and the reason.

use super::limits::{self, number};
use super::per_station::{Layout, PerStation, Side};
use super::spec::{DamperKind, KinematicsSpec, SpringKind, VehicleSpec};
use super::{Hull, Station, Vehicle};
use crate::error::SpecError;
use crate::suspension::{
    Coefficients, Damper, HydroGas, Kinematics, Piston, PistonDamper, RotaryDamper, Spring, Stops,
    TorsionBar,
};
use crate::units::{M3_PER_L, PA_PER_BAR, deg};

/// One value per station, each in the plausible range of `key`.
fn values(layout: Layout, key: &str, v: &PerStation<f64>) -> Result<Vec<f64>, SpecError> {
    let out = v.resolve(layout, key)?;
    for (k, &x) in out.iter().enumerate() {
        limits::check(key, x).map_err(|e| e.at_station(layout.id(k)))?;
    }
    Ok(out)
}

/// A kind-specific value: present exactly where some station needs it.
fn kind_values(
    layout: Layout,
    key: &str,
    v: &Option<PerStation<f64>>,
    needed_by: Option<&str>,
) -> Result<Option<Vec<f64>>, SpecError> {
    match (v, needed_by) {
        (Some(v), Some(_)) => values(layout, key, v).map(Some),
        (None, Some(why)) => Err(SpecError::new(key, format!("missing: {why} needs it"))),
        (Some(_), None) => Err(SpecError::new(
            key,
            "does not apply: no station has the unit or damper kind it belongs to",
        )),
        (None, None) => Ok(None),
    }
}

/// A kind-specific scalar with a default.
fn kind_scalar(key: &str, v: Option<f64>, default: f64, needed: bool) -> Result<f64, SpecError> {
    match (v, needed) {
        (Some(x), true) => limits::check(key, x),
        (None, true) => Ok(default),
        (Some(_), false) => Err(SpecError::new(
            key,
            "does not apply: no station has a hydro-gas unit",
        )),
        (None, false) => Ok(default),
    }
}

/// "station L2 has a hydro-gas unit", for the first station matching `pred`.
fn first_needing<T>(
    layout: Layout,
    kinds: &[T],
    pred: impl Fn(&T) -> bool,
    what: &str,
) -> Option<String> {
    kinds
        .iter()
        .position(pred)
        .map(|k| format!("station {} has {what}", layout.id(k)))
}

impl VehicleSpec {
    /// The station layout: `stations.count`, or the length every per-station list shares.
    pub fn layout(&self) -> Result<Layout, SpecError> {
        let s = &self.stations;
        let u = &self.suspension;
        let d = &self.damper;
        let mut lists: Vec<(&str, Result<Option<usize>, String>)> = vec![
            ("stations.pivot_from_rear_m", s.pivot_from_rear_m.per_side()),
            ("stations.pivot_below_cg_m", s.pivot_below_cg_m.per_side()),
            ("stations.arm_length_m", s.arm_length_m.per_side()),
            ("stations.unsprung_mass_kg", s.unsprung_mass_kg.per_side()),
            (
                "stations.pad_stiffness_n_per_m",
                s.pad_stiffness_n_per_m.per_side(),
            ),
            ("stations.rebound_angle_deg", s.rebound_angle_deg.per_side()),
            ("stations.bump_angle_deg", s.bump_angle_deg.per_side()),
            ("suspension.kind", u.kind.per_side()),
            (
                "suspension.stop_stiffness_n_m_per_rad",
                u.stop_stiffness_n_m_per_rad.per_side(),
            ),
            ("damper.kind", d.kind.per_side()),
        ];
        let optional = [
            ("suspension.lever_arm_m", &u.lever_arm_m),
            ("suspension.piston_area_m2", &u.piston_area_m2),
            ("suspension.gas_volume_l", &u.gas_volume_l),
            ("suspension.charging_pressure_bar", &u.charging_pressure_bar),
            ("suspension.bar_rate_n_m_per_rad", &u.bar_rate_n_m_per_rad),
            ("suspension.bar_free_angle_deg", &u.bar_free_angle_deg),
            ("damper.coefficient_n_s_per_m", &d.coefficient_n_s_per_m),
            (
                "damper.bump_coefficient_n_s_per_m",
                &d.bump_coefficient_n_s_per_m,
            ),
            (
                "damper.rebound_coefficient_n_s_per_m",
                &d.rebound_coefficient_n_s_per_m,
            ),
            (
                "damper.coefficient_n_m_s_per_rad",
                &d.coefficient_n_m_s_per_rad,
            ),
            (
                "damper.bump_coefficient_n_m_s_per_rad",
                &d.bump_coefficient_n_m_s_per_rad,
            ),
            (
                "damper.rebound_coefficient_n_m_s_per_rad",
                &d.rebound_coefficient_n_m_s_per_rad,
            ),
        ];
        lists.extend(
            optional
                .iter()
                .filter_map(|(k, v)| v.as_ref().map(|v| (*k, v.per_side()))),
        );
        let mut first: Option<(&str, usize)> = s.count.map(|n| ("stations.count", n));
        if let Some(n) = s.count {
            Layout::new(n)?;
        }
        for (key, per_side) in lists {
            let Some(n) = per_side.map_err(|e| SpecError::new(key, e))? else {
                continue;
            };
            match first {
                None => first = Some((key, n)),
                Some((_, m)) if m == n => {}
                Some((other, m)) => {
                    let why = if other == "stations.count" {
                        format!("the list has {n} values, but `stations.count` is {m}")
                    } else {
                        format!(
                            "the list has {n} values, but `{other}` has {m}: every per-station list gives one value per station of a side"
                        )
                    };
                    return Err(SpecError::new(key, why));
                }
            }
        }
        match first {
            Some((key, n)) => Layout::new(n).map_err(|e| SpecError::new(key, e.reason)),
            None => Err(SpecError::new(
                "stations.count",
                "missing: no per-station value is a list, so the station count must be given",
            )),
        }
    }

    /// Check every value and build the model. Errors name the key (`hull.mass_kg`), the station
    /// where it applies, and the reason.
    pub fn validate(&self) -> Result<Vehicle, SpecError> {
        let layout = self.layout()?;
        let h = &self.hull;
        let hull = Hull {
            mass_kg: limits::check("hull.mass_kg", h.mass_kg)?,
            pitch_inertia_kg_m2: limits::check("hull.pitch_inertia_kg_m2", h.pitch_inertia_kg_m2)?,
            roll_inertia_kg_m2: limits::check("hull.roll_inertia_kg_m2", h.roll_inertia_kg_m2)?,
            cg_from_rear_m: limits::check("hull.cg_from_rear_m", h.cg_from_rear_m)?,
            track_width_m: limits::check("hull.track_width_m", h.track_width_m)?,
            cg_from_left_m: limits::check("hull.cg_from_left_m", h.cg_from_left_m)?,
            h_cg_m: limits::check("hull.h_cg_m", h.h_cg_m)?,
        };
        if hull.cg_from_left_m >= hull.track_width_m {
            return Err(SpecError::new(
                "hull.cg_from_left_m",
                format!(
                    "the CG must lie between the tracks: {} m is not less than hull.track_width_m = {} m",
                    number(hull.cg_from_left_m),
                    number(hull.track_width_m)
                ),
            ));
        }
        let s = &self.stations;
        let l = values(layout, "stations.pivot_from_rear_m", &s.pivot_from_rear_m)?;
        let n = layout.per_side();
        for side in [0, n] {
            for i in side + 1..side + n {
                if l[i] >= l[i - 1] {
                    return Err(SpecError::new(
                        "stations.pivot_from_rear_m",
                        format!(
                            "stations are numbered front to rear, so l must decrease: {} has {} m, {} has {} m",
                            layout.id(i - 1),
                            number(l[i - 1]),
                            layout.id(i),
                            number(l[i])
                        ),
                    ));
                }
            }
        }
        let d = values(layout, "stations.pivot_below_cg_m", &s.pivot_below_cg_m)?;
        let arm = values(layout, "stations.arm_length_m", &s.arm_length_m)?;
        let m = values(layout, "stations.unsprung_mass_kg", &s.unsprung_mass_kg)?;
        let kt = values(
            layout,
            "stations.pad_stiffness_n_per_m",
            &s.pad_stiffness_n_per_m,
        )?;
        let alpha = values(layout, "stations.rebound_angle_deg", &s.rebound_angle_deg)?;
        let bump = values(layout, "stations.bump_angle_deg", &s.bump_angle_deg)?;

        let u = &self.suspension;
        let springs = u.kind.resolve(layout, "suspension.kind")?;
        let dk = &self.damper;
        let dampers = dk.kind.resolve(layout, "damper.kind")?;
        let gas_station = first_needing(
            layout,
            &springs,
            |k| *k == SpringKind::HydroGas,
            "a hydro-gas unit",
        );
        let bar_station = first_needing(
            layout,
            &springs,
            |k| *k == SpringKind::TorsionBar,
            "a torsion bar",
        );
        let piston_station = first_needing(
            layout,
            &dampers,
            |k| *k == DamperKind::Piston,
            "a piston damper",
        );
        let rotary_station = first_needing(
            layout,
            &dampers,
            |k| *k == DamperKind::Rotary,
            "a rotary damper",
        );
        let line_station = gas_station.clone().or(piston_station.clone());

        let kstop = values(
            layout,
            "suspension.stop_stiffness_n_m_per_rad",
            &u.stop_stiffness_n_m_per_rad,
        )?;
        let lever = kind_values(
            layout,
            "suspension.lever_arm_m",
            &u.lever_arm_m,
            line_station.as_deref(),
        )?;
        if u.kinematics.is_some() && line_station.is_none() {
            return Err(SpecError::new(
                "suspension.kinematics",
                "does not apply: no station has a hydro-gas unit or a piston damper",
            ));
        }
        let kinematics = match u.kinematics.unwrap_or_default() {
            KinematicsSpec::Lever => Kinematics::Lever,
            KinematicsSpec::ConstantArm => Kinematics::ConstantArm,
        };
        let gas = gas_station.as_deref();
        let area = kind_values(layout, "suspension.piston_area_m2", &u.piston_area_m2, gas)?;
        let vol = kind_values(layout, "suspension.gas_volume_l", &u.gas_volume_l, gas)?;
        let pc = kind_values(
            layout,
            "suspension.charging_pressure_bar",
            &u.charging_pressure_bar,
            gas,
        )?;
        let any_gas = gas.is_some();
        let n_static = kind_scalar("suspension.n_static", u.n_static, 1.0, any_gas)?;
        let n_ride = kind_scalar("suspension.n_ride", u.n_ride, 1.4, any_gas)?;
        let p_atm = kind_scalar(
            "suspension.atmospheric_pressure_bar",
            u.atmospheric_pressure_bar,
            1.013,
            any_gas,
        )?;
        let bar = bar_station.as_deref();
        let k_tb = kind_values(
            layout,
            "suspension.bar_rate_n_m_per_rad",
            &u.bar_rate_n_m_per_rad,
            bar,
        )?;
        let free = kind_values(
            layout,
            "suspension.bar_free_angle_deg",
            &u.bar_free_angle_deg,
            bar,
        )?;
        let piston_c = damper_coefficients(
            layout,
            "n_s_per_m",
            [
                &dk.coefficient_n_s_per_m,
                &dk.bump_coefficient_n_s_per_m,
                &dk.rebound_coefficient_n_s_per_m,
            ],
            piston_station.as_deref(),
        )?;
        let rotary_c = damper_coefficients(
            layout,
            "n_m_s_per_rad",
            [
                &dk.coefficient_n_m_s_per_rad,
                &dk.bump_coefficient_n_m_s_per_rad,
                &dk.rebound_coefficient_n_m_s_per_rad,
            ],
            rotary_station.as_deref(),
        )?;
        let gravity = limits::check("gravity_m_s2", self.gravity_m_s2)?;
        let driver_x_m = limits::check("driver.x_m", self.driver.x_m)?;
        let driver_y_m = limits::check("driver.y_m", self.driver.y_m)?;

        let mut stations = Vec::with_capacity(layout.count());
        for k in 0..layout.count() {
            let id = layout.id(k);
            if bump[k] <= alpha[k] {
                return Err(SpecError::new(
                    "stations.bump_angle_deg",
                    format!(
                        "the bump stop angle ({}°) must exceed the rebound angle α ({}°)",
                        number(bump[k]),
                        number(alpha[k])
                    ),
                )
                .at_station(id));
            }
            let piston = lever.as_ref().map(|lever| Piston {
                kinematics,
                lever_arm_m: lever[k],
                rebound_angle_rad: deg(alpha[k]),
            });
            let spring = match springs[k] {
                SpringKind::HydroGas => {
                    let (area, vol, pc) = (area.as_ref(), vol.as_ref(), pc.as_ref());
                    let unit = HydroGas {
                        piston: piston.expect("a hydro-gas station has a piston line"),
                        piston_area_m2: area.expect("checked above")[k],
                        gas_volume_m3: vol.expect("checked above")[k] * M3_PER_L,
                        charging_pressure_pa: pc.expect("checked above")[k] * PA_PER_BAR,
                        atmospheric_pressure_pa: p_atm * PA_PER_BAR,
                        n_static,
                        n_ride,
                    };
                    if unit.gas_volume_at(deg(bump[k])) <= 0.0 {
                        return Err(SpecError::new(
                            "suspension.gas_volume_l",
                            format!(
                                "the piston would exhaust the gas volume before the bump stop: {} L at full rebound, but the stroke to γ_bump = {}° sweeps {:.3} L",
                                number(unit.gas_volume_m3 / M3_PER_L),
                                number(bump[k]),
                                unit.piston_area_m2 * unit.piston.stroke_m(deg(bump[k])) / M3_PER_L
                            ),
                        )
                        .at_station(id));
                    }
                    Spring::HydroGas(unit)
                }
                SpringKind::TorsionBar => Spring::TorsionBar(TorsionBar {
                    rate_n_m_per_rad: k_tb.as_ref().expect("checked above")[k],
                    free_angle_rad: deg(free.as_ref().expect("checked above")[k]),
                }),
            };
            let damper = match dampers[k] {
                DamperKind::Piston => Damper::Piston(PistonDamper {
                    piston: piston.expect("a piston-damper station has a piston line"),
                    coefficient_n_s_per_m: piston_c.as_ref().expect("checked above")[k],
                }),
                DamperKind::Rotary => Damper::Rotary(RotaryDamper {
                    coefficient_n_m_s_per_rad: rotary_c.as_ref().expect("checked above")[k],
                }),
            };
            let lateral_offset_m = match id.side {
                Side::Left => hull.cg_from_left_m,
                Side::Right => -(hull.track_width_m - hull.cg_from_left_m),
            };
            stations.push(Station {
                id,
                pivot_from_rear_m: l[k],
                pivot_below_cg_m: d[k],
                lateral_offset_m,
                arm_length_m: arm[k],
                unsprung_mass_kg: m[k],
                pad_stiffness_n_per_m: kt[k],
                spring,
                damper,
                stops: Stops {
                    rebound_angle_rad: deg(alpha[k]),
                    bump_angle_rad: deg(bump[k]),
                    stiffness_n_m_per_rad: kstop[k],
                },
            });
        }
        Ok(Vehicle {
            name: self.name.clone(),
            layout,
            hull,
            stations,
            driver_x_m,
            driver_y_m,
            gravity_m_s2: gravity,
            lift_off: self.lift_off,
        })
    }
}

/// A damper kind's coefficients per station: `coefficient_<unit>` for both directions, or
/// `bump_coefficient_<unit>` and `rebound_coefficient_<unit>` together.
fn damper_coefficients(
    layout: Layout,
    unit: &str,
    [both, bump, rebound]: [&Option<PerStation<f64>>; 3],
    needed_by: Option<&str>,
) -> Result<Option<Vec<Coefficients>>, SpecError> {
    let key = |prefix: &str| format!("damper.{prefix}coefficient_{unit}");
    let (k_both, k_bump, k_rebound) = (key(""), key("bump_"), key("rebound_"));
    if needed_by.is_none() {
        for (k, v) in [(&k_both, both), (&k_bump, bump), (&k_rebound, rebound)] {
            kind_values(layout, k, v, None)?;
        }
        return Ok(None);
    }
    let why = needed_by;
    match (both, bump, rebound) {
        (Some(_), None, None) => {
            let c = kind_values(layout, &k_both, both, why)?.expect("present");
            Ok(Some(c.into_iter().map(Coefficients::symmetric).collect()))
        }
        (None, Some(_), Some(_)) => {
            let b = kind_values(layout, &k_bump, bump, why)?.expect("present");
            let r = kind_values(layout, &k_rebound, rebound, why)?.expect("present");
            Ok(Some(
                b.into_iter()
                    .zip(r)
                    .map(|(bump, rebound)| Coefficients { bump, rebound })
                    .collect(),
            ))
        }
        (Some(_), _, _) => Err(SpecError::new(
            k_both,
            format!("give either this or `{k_bump}` and `{k_rebound}`, not both"),
        )),
        (None, Some(_), None) => Err(SpecError::new(
            k_rebound,
            format!("missing: `{k_bump}` is given, so the rebound coefficient is needed too"),
        )),
        (None, None, Some(_)) => Err(SpecError::new(
            k_bump,
            format!("missing: `{k_rebound}` is given, so the bump coefficient is needed too"),
        )),
        (None, None, None) => Err(SpecError::new(
            k_both,
            format!(
                "missing: {} needs it (or `{k_bump}` and `{k_rebound}`; 0 is no damper)",
                why.unwrap_or_default()
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::suspension::{DamperLaw, SpringLaw};

    #[test]
    fn paper_vehicle_validates_with_table_1_geometry() {
        let v = VehicleSpec::default().validate().unwrap();
        assert_eq!(v.layout, Layout::PAPER);
        assert_eq!(v.stations[0].id.to_string(), "L1");
        assert_eq!(v.stations[13].id.to_string(), "R7");
        assert!((v.stations[0].lateral_offset_m - 1.137).abs() < 1e-12);
        assert!((v.stations[7].lateral_offset_m + (2.25 - 1.137)).abs() < 1e-12);
        assert!((v.total_mass_kg() - 55800.0).abs() < 1e-9);
        assert_eq!(v.stations[3].spring.kind(), "hydro-gas");
        assert_eq!(v.stations[3].damper.kind(), "piston");
    }

    #[test]
    fn impossible_values_name_their_key_and_station() {
        let mut s = VehicleSpec::default();
        s.stations.unsprung_mass_kg = PerStation::Sides {
            left: vec![400.0; 7],
            right: vec![400.0, 400.0, -400.0, 400.0, 400.0, 400.0, 400.0],
        };
        let e = s.validate().unwrap_err();
        assert_eq!(e.key, "stations.unsprung_mass_kg");
        assert!(e.to_string().contains("R3"), "{e}");

        let mut s = VehicleSpec::default();
        s.stations.bump_angle_deg = PerStation::uniform(30.0);
        assert_eq!(s.validate().unwrap_err().key, "stations.bump_angle_deg");

        let mut s = VehicleSpec::default();
        s.suspension.gas_volume_l = Some(PerStation::uniform(0.9));
        let e = s.validate().unwrap_err();
        assert_eq!(e.key, "suspension.gas_volume_l");
        assert!(e.reason.contains("exhaust"));

        let mut s = VehicleSpec::default();
        s.hull.mass_kg = 1e-300;
        let e = s.validate().unwrap_err();
        assert_eq!(e.key, "hull.mass_kg");
        assert!(e.reason.contains("plausible range"), "{e}");

        let mut s = VehicleSpec::default();
        s.driver.x_m = 1e6;
        assert_eq!(s.validate().unwrap_err().key, "driver.x_m");

        let mut s = VehicleSpec::default();
        s.damper.coefficient_n_s_per_m = Some(PerStation::uniform(-1.0));
        assert_eq!(
            s.validate().unwrap_err().key,
            "damper.coefficient_n_s_per_m"
        );
    }

    /// A 5-station torsion-bar vehicle with rotary dampers, as a vehicle file writes it.
    fn five_station_bars() -> VehicleSpec {
        let mut s = VehicleSpec::default();
        s.stations.pivot_from_rear_m = PerStation::both_sides([4.0, 3.2, 2.4, 1.6, 0.8]);
        s.stations.pivot_below_cg_m = PerStation::uniform(0.4);
        s.stations.rebound_angle_deg = PerStation::uniform(40.0);
        s.stations.bump_angle_deg = PerStation::uniform(100.0);
        s.suspension.kinematics = None;
        s.suspension.lever_arm_m = None;
        s.suspension
            .set_torsion_bars(PerStation::uniform(2.0e5), PerStation::uniform(20.0));
        s.damper.kind = PerStation::uniform(DamperKind::Rotary);
        s.damper.coefficient_n_s_per_m = None;
        s.damper.bump_coefficient_n_m_s_per_rad = Some(PerStation::uniform(3000.0));
        s.damper.rebound_coefficient_n_m_s_per_rad =
            Some(PerStation::both_sides([6000.0, 0.0, 0.0, 0.0, 6000.0]));
        s
    }

    #[test]
    fn the_lists_give_the_station_count_and_the_kinds_their_laws() {
        let v = five_station_bars().validate().unwrap();
        assert_eq!(v.layout.per_side(), 5);
        assert_eq!(v.stations.len(), 10);
        assert_eq!(v.stations[9].id.to_string(), "R5");
        let s = &v.stations[0];
        assert_eq!(s.spring.kind(), "torsion-bar");
        let t = s.spring.static_torque_n_m(deg(30.0)).unwrap();
        assert!((t - 2.0e5 * deg(10.0)).abs() < 1e-9);
        // rebound at the end stations only
        assert!((s.damper.torque_n_m(1.0, -1.0) + 6000.0).abs() < 1e-12);
        assert!(v.stations[2].damper.torque_n_m(1.0, -1.0).abs() < 1e-12);
        assert!((v.stations[2].damper.torque_n_m(1.0, 1.0) - 3000.0).abs() < 1e-12);
    }

    #[test]
    fn disagreeing_lists_and_counts_name_the_keys() {
        let mut s = five_station_bars();
        s.stations.arm_length_m = PerStation::both_sides(vec![0.5; 7]);
        let e = s.validate().unwrap_err();
        assert_eq!(e.key, "stations.arm_length_m");
        assert!(
            e.reason.contains("7 values") && e.reason.contains("has 5"),
            "{e}"
        );

        let mut s = five_station_bars();
        s.stations.count = Some(6);
        let e = s.validate().unwrap_err();
        assert!(e.reason.contains("`stations.count` is 6"), "{e}");

        let mut s = five_station_bars();
        s.stations.count = Some(13);
        assert_eq!(s.validate().unwrap_err().key, "stations.count");

        let mut s = VehicleSpec::default();
        s.stations.pivot_from_rear_m = PerStation::both_sides([3.0]);
        s.stations.pivot_below_cg_m = PerStation::both_sides([0.3]);
        s.stations.rebound_angle_deg = PerStation::uniform(32.0);
        s.suspension.charging_pressure_bar = Some(PerStation::uniform(80.0));
        let e = s.validate().unwrap_err();
        assert!(e.reason.contains("2 to 12"), "{e}");
    }

    #[test]
    fn each_kind_asks_for_its_keys_and_refuses_the_others() {
        let mut s = five_station_bars();
        s.suspension.bar_rate_n_m_per_rad = None;
        let e = s.validate().unwrap_err();
        assert_eq!(e.key, "suspension.bar_rate_n_m_per_rad");
        assert!(e.reason.contains("L1 has a torsion bar"), "{e}");

        let mut s = five_station_bars();
        s.suspension.piston_area_m2 = Some(PerStation::uniform(0.01));
        assert_eq!(s.validate().unwrap_err().key, "suspension.piston_area_m2");

        let mut s = five_station_bars();
        s.suspension.n_ride = Some(1.4);
        assert_eq!(s.validate().unwrap_err().key, "suspension.n_ride");

        let mut s = five_station_bars();
        s.suspension.bar_rate_n_m_per_rad = Some(PerStation::uniform(0.0));
        assert_eq!(
            s.validate().unwrap_err().key,
            "suspension.bar_rate_n_m_per_rad"
        );

        for bad in [0.0, 180.0, -5.0] {
            let mut s = five_station_bars();
            s.suspension.bar_free_angle_deg = Some(PerStation::uniform(bad));
            let e = s.validate().unwrap_err();
            assert_eq!(e.key, "suspension.bar_free_angle_deg");
            assert!(e.reason.contains("(0, 180)"), "{e}");
        }

        let mut s = five_station_bars();
        s.damper.coefficient_n_m_s_per_rad = Some(PerStation::uniform(500.0));
        let e = s.validate().unwrap_err();
        assert_eq!(e.key, "damper.coefficient_n_m_s_per_rad");
        assert!(e.reason.contains("not both"), "{e}");

        let mut s = five_station_bars();
        s.damper.rebound_coefficient_n_m_s_per_rad = None;
        assert_eq!(
            s.validate().unwrap_err().key,
            "damper.rebound_coefficient_n_m_s_per_rad"
        );

        // a piston damper on a torsion-bar station needs the piston line
        let mut s = five_station_bars();
        s.damper.kind = PerStation::uniform(DamperKind::Piston);
        s.damper.bump_coefficient_n_m_s_per_rad = None;
        s.damper.rebound_coefficient_n_m_s_per_rad = None;
        s.damper.coefficient_n_s_per_m = Some(PerStation::uniform(1e4));
        assert_eq!(s.validate().unwrap_err().key, "suspension.lever_arm_m");
        s.suspension.lever_arm_m = Some(PerStation::uniform(0.1));
        assert!(s.validate().is_ok());
    }
}
