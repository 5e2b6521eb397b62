//! The case file of the SciPy peer (`bench/peer`, schema `trackride-peer-case/1`, SI) for a
//! prepared vehicle: the mapping of `bench/peer/make_case.py`, made from the Rust statics, so
//! the peer integrates the same equations (MODEL.md §2-4) about the same static state.

use anyhow::{Result, anyhow};
use serde_json::{Value, json};
use trackride_core::Prepared;
use trackride_core::suspension::{Damper, Kinematics, Spring};

/// The peer's case for `p` driven at `speed_m_s` for `duration_s`, sampled at `rate_hz`. The
/// peer models hydro-gas units with a symmetric piston damper on the unit's own piston;
/// another vehicle is refused with the station and the reason.
pub fn peer_case(p: &Prepared, speed_m_s: f64, duration_s: f64, rate_hz: f64) -> Result<Value> {
    let v = &p.vehicle;
    let mut stations = Vec::with_capacity(v.stations.len());
    for (k, s) in v.stations.iter().enumerate() {
        let refuse = |why: &str| anyhow!("--peer: station {}: {why}", s.id);
        let Spring::HydroGas(unit) = &s.spring else {
            return Err(refuse("the SciPy peer models hydro-gas units only"));
        };
        let Damper::Piston(damper) = &s.damper else {
            return Err(refuse("the SciPy peer models piston dampers only"));
        };
        if damper.piston != unit.piston {
            return Err(refuse(
                "the SciPy peer's damper acts on the gas unit's piston; this one has its own",
            ));
        }
        let c = damper.coefficient_n_s_per_m;
        if c.bump != c.rebound {
            return Err(refuse(
                "the SciPy peer's damper is symmetric (one coefficient for bump and rebound)",
            ));
        }
        let st = &p.statics.stations[k];
        let (Some(gas), Some(gauge)) = (st.gas, st.gas_gauge_pressure_pa) else {
            return Err(refuse("no static gas state"));
        };
        stations.push(json!({
            "side": s.id.side,
            "index": s.id.number,
            "track": p.path.track[k].to_string(),
            "delay_m": p.path.delay_m[k],
            "lateral_offset_m": s.lateral_offset_m,
            "pivot_from_rear_m": s.pivot_from_rear_m,
            "pivot_below_cg_m": s.pivot_below_cg_m,
            "arm_length_m": s.arm_length_m,
            "unsprung_mass_kg": s.unsprung_mass_kg,
            "pad_stiffness_n_per_m": s.pad_stiffness_n_per_m,
            "rebound_angle_rad": s.stops.rebound_angle_rad,
            "bump_angle_rad": s.stops.bump_angle_rad,
            "stop_stiffness_n_m_per_rad": s.stops.stiffness_n_m_per_rad,
            "static_arm_angle_rad": st.arm_angle_rad,
            "static_load_n": st.wheel_load_n,
            "kinematics": match unit.piston.kinematics {
                Kinematics::Lever => "lever",
                Kinematics::ConstantArm => "constant-arm",
            },
            "lever_arm_m": unit.piston.lever_arm_m,
            "piston_area_m2": unit.piston_area_m2,
            "gas_volume_full_rebound_m3": unit.gas_volume_m3,
            "static_gas_volume_m3": gas.volume_m3,
            "static_gas_pressure_pa": gauge,
            "atmospheric_pressure_pa": unit.atmospheric_pressure_pa,
            "n_ride": unit.n_ride,
            "damper_n_s_per_m": c.bump,
        }));
    }
    Ok(json!({
        "schema": "trackride-peer-case/1",
        "name": v.name,
        "gravity_m_s2": v.gravity_m_s2,
        "lift_off": v.lift_off,
        "speed_m_s": speed_m_s,
        "duration_s": duration_s,
        "output_rate_hz": rate_hz,
        "hull": {
            "mass_kg": v.hull.mass_kg,
            "pitch_inertia_kg_m2": v.hull.pitch_inertia_kg_m2,
            "roll_inertia_kg_m2": v.hull.roll_inertia_kg_m2,
            "cg_from_rear_m": v.hull.cg_from_rear_m,
        },
        "driver": { "x_m": v.driver_x_m, "y_m": v.driver_y_m },
        "stations": stations,
    }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use trackride_core::vehicle::VehicleSpec;

    fn examples() -> std::path::PathBuf {
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
    }

    /// The case made from the Rust statics is the shipped one `make_case.py` made for the
    /// paper tank (bench/peer/cases/paper-case-a.json), every number to 1e-12.
    #[test]
    fn the_paper_tank_gives_the_shipped_peer_case() {
        let text = std::fs::read_to_string(examples().join("paper-vehicle-a.toml")).unwrap();
        let spec: VehicleSpec = toml::from_str(&text).unwrap();
        let p = Prepared::new(spec.validate().unwrap()).unwrap();
        let case = peer_case(&p, 35.0 / 3.6, 12.0, 500.0).unwrap();
        let shipped: Value = serde_json::from_str(
            &std::fs::read_to_string(examples().join("../bench/peer/cases/paper-case-a.json"))
                .unwrap(),
        )
        .unwrap();
        fn same(path: &str, a: &Value, b: &Value) {
            match (a, b) {
                (Value::Object(x), Value::Object(y)) => {
                    let mut kx: Vec<_> = x.keys().collect();
                    let mut ky: Vec<_> = y.keys().collect();
                    kx.sort();
                    ky.sort();
                    assert_eq!(kx, ky, "{path}");
                    for (k, v) in x {
                        same(&format!("{path}.{k}"), v, &y[k]);
                    }
                }
                (Value::Array(x), Value::Array(y)) => {
                    assert_eq!(x.len(), y.len(), "{path}");
                    for (i, (u, w)) in x.iter().zip(y).enumerate() {
                        same(&format!("{path}[{i}]"), u, w);
                    }
                }
                (Value::Number(x), Value::Number(y)) => {
                    let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
                    assert!(
                        (x - y).abs() <= 1e-12 * y.abs().max(1.0),
                        "{path}: {x} vs {y}"
                    );
                }
                _ => assert_eq!(a, b, "{path}"),
            }
        }
        same("case", &case, &shipped);
    }

    #[test]
    fn a_torsion_bar_vehicle_is_refused_by_station() {
        let text = std::fs::read_to_string(examples().join("m113-vehicle.toml")).unwrap();
        let spec: VehicleSpec = toml::from_str(&text).unwrap();
        let p = Prepared::new(spec.validate().unwrap()).unwrap();
        let e = peer_case(&p, 10.0, 5.0, 500.0).unwrap_err().to_string();
        assert!(
            e.contains("--peer: station L1") && e.contains("hydro-gas"),
            "{e}"
        );
    }
}
