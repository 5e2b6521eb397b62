//! `trackride static VEHICLE`: the static equilibrium table, with the quantities of each
//! station's unit kind (gas pressure and volume for hydro-gas units, torque for torsion bars).

use crate::loading;
use anyhow::Result;
use serde::Serialize;
use std::path::Path;
use trackride_core::statics::StaticSolution;
use trackride_core::units::{M3_PER_L, PA_PER_BAR};
use trackride_core::vehicle::{Side, Vehicle};

#[derive(Serialize)]
struct StationJson {
    /// The station's name ("L1"; docs/OUTPUTS.md).
    id: String,
    side: Side,
    station: usize,
    /// "hydro-gas" or "torsion-bar".
    unit: &'static str,
    /// "piston" or "rotary".
    damper: &'static str,
    arm_angle_deg: f64,
    wheel_rise_mm: f64,
    bump_travel_mm: f64,
    wheel_load_n: f64,
    /// The unit's torque about the pivot, resisting bump.
    spring_torque_n_m: f64,
    /// Hydro-gas units only.
    #[serde(skip_serializing_if = "Option::is_none")]
    gas_pressure_bar: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    gas_volume_l: Option<f64>,
    /// Torsion bars only: the bar's torque (the same as spring_torque_n_m).
    #[serde(skip_serializing_if = "Option::is_none")]
    bar_torque_n_m: Option<f64>,
    topped_out: bool,
    /// The wheel carries no load at rest.
    hanging: bool,
}

#[derive(Serialize)]
struct HullJson {
    pitch_deg: f64,
    roll_deg: f64,
    heave_mm: f64,
}

#[derive(Serialize)]
struct StaticJson {
    vehicle: String,
    weight_n: f64,
    max_residual_n: f64,
    stations: Vec<StationJson>,
    hull: HullJson,
}

fn to_json(v: &Vehicle, st: &StaticSolution) -> StaticJson {
    StaticJson {
        vehicle: v.name.clone(),
        weight_n: v.weight_n(),
        max_residual_n: st.residuals.iter().fold(0.0, |m, r| m.max(r.abs())),
        stations: st
            .stations
            .iter()
            .zip(&v.stations)
            .map(|(s, station)| {
                let bar = matches!(
                    station.spring,
                    trackride_core::suspension::Spring::TorsionBar(_)
                );
                StationJson {
                    id: s.id.to_string(),
                    side: s.id.side,
                    station: s.id.number,
                    unit: station.spring.kind(),
                    damper: station.damper.kind(),
                    arm_angle_deg: s.arm_angle_rad.to_degrees(),
                    wheel_rise_mm: s.wheel_rise_m * 1e3,
                    bump_travel_mm: s.bump_travel_m * 1e3,
                    wheel_load_n: s.wheel_load_n,
                    spring_torque_n_m: s.spring_torque_n_m,
                    gas_pressure_bar: s.gas_gauge_pressure_pa.map(|p| p / PA_PER_BAR),
                    gas_volume_l: s.gas.map(|g| g.volume_m3 / M3_PER_L),
                    bar_torque_n_m: bar.then_some(s.spring_torque_n_m),
                    topped_out: s.topped_out,
                    hanging: s.hanging,
                }
            })
            .collect(),
        hull: HullJson {
            pitch_deg: st.pitch_rad.to_degrees(),
            roll_deg: st.roll_rad.to_degrees(),
            heave_mm: st.heave_m * 1e3,
        },
    }
}

pub fn run(path: &Path, json: bool) -> Result<()> {
    let (_, vehicle) = loading::vehicle(path)?;
    let p = loading::prepare(path, vehicle)?;
    let j = to_json(&p.vehicle, &p.statics);
    let text = crate::json_output::pretty(&j, path)?;
    if json {
        println!("{text}");
        return Ok(());
    }
    println!(
        "static equilibrium: {} ({})",
        path.display(),
        if j.vehicle.is_empty() {
            "unnamed"
        } else {
            &j.vehicle
        }
    );
    let gas = j.stations.iter().any(|s| s.gas_pressure_bar.is_some());
    let bar = j.stations.iter().any(|s| s.bar_torque_n_m.is_some());
    let mut head = String::from("station  arm angle  wheel rise  bump travel  wheel load");
    let mut units = String::from("             (deg)        (mm)         (mm)         (kN)");
    if gas {
        head += "  gas pressure  gas volume";
        units += "   (bar gauge)         (L)";
    }
    if bar {
        head += "  bar torque";
        units += "      (kN m)";
    }
    println!("{head}  state");
    println!("{units}");
    let or_dash = |x: Option<f64>, width: usize, digits: usize| match x {
        Some(x) => format!("{x:>width$.digits$}"),
        None => format!("{:>width$}", "-"),
    };
    for s in &j.stations {
        let mut line = format!(
            "{:>7}  {:>9.2}  {:>10.1}  {:>11.1}  {:>10.2}",
            s.id,
            s.arm_angle_deg,
            s.wheel_rise_mm,
            s.bump_travel_mm,
            s.wheel_load_n / 1e3,
        );
        if gas {
            line += &format!(
                "  {}  {}",
                or_dash(s.gas_pressure_bar, 12, 1),
                or_dash(s.gas_volume_l, 10, 3)
            );
        }
        if bar {
            line += &format!("  {}", or_dash(s.bar_torque_n_m.map(|t| t / 1e3), 10, 2));
        }
        let state = match (s.topped_out, s.hanging) {
            (true, true) => "topped out, hanging",
            (true, false) => "topped out",
            (false, true) => "hanging",
            (false, false) => "in travel",
        };
        println!("{line}  {state}");
    }
    println!(
        "hull: pitch {:+.3}° (nose-down +), roll {:+.3}° (left up +); weight {:.1} kN, largest residual {:.1e} N",
        j.hull.pitch_deg,
        j.hull.roll_deg,
        j.weight_n / 1e3,
        j.max_residual_n
    );
    Ok(())
}
