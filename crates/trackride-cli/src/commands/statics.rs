//! `trackride static VEHICLE`: the static equilibrium table.

use crate::loading;
use anyhow::Result;
use serde::Serialize;
use std::path::Path;
use trackride_core::statics::StaticSolution;
use trackride_core::units::{M3_PER_L, PA_PER_BAR};
use trackride_core::vehicle::{Side, Vehicle};

#[derive(Serialize)]
struct StationJson {
    /// "L1" … (docs/OUTPUTS.md).
    id: String,
    side: Side,
    station: usize,
    arm_angle_deg: f64,
    wheel_rise_mm: f64,
    bump_travel_mm: f64,
    wheel_load_n: f64,
    gas_pressure_bar: f64,
    gas_volume_l: f64,
    topped_out: bool,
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
            .map(|s| StationJson {
                id: s.id.to_string(),
                side: s.id.side,
                station: s.id.number,
                arm_angle_deg: s.arm_angle_rad.to_degrees(),
                wheel_rise_mm: s.wheel_rise_m * 1e3,
                bump_travel_mm: s.bump_travel_m * 1e3,
                wheel_load_n: s.wheel_load_n,
                gas_pressure_bar: s.gas_gauge_pressure_pa / PA_PER_BAR,
                gas_volume_l: s.gas.volume_m3 / M3_PER_L,
                topped_out: s.topped_out,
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
    if json {
        println!("{}", serde_json::to_string_pretty(&j)?);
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
    println!(
        "station  arm angle  wheel rise  bump travel  wheel load  gas pressure  gas volume  topped out"
    );
    println!("             (deg)        (mm)         (mm)         (kN)   (bar gauge)         (L)");
    for (s, id) in j
        .stations
        .iter()
        .zip(p.statics.stations.iter().map(|s| s.id))
    {
        println!(
            "{:>7}  {:>9.2}  {:>10.1}  {:>11.1}  {:>10.2}  {:>12.1}  {:>10.3}  {}",
            id.to_string(),
            s.arm_angle_deg,
            s.wheel_rise_mm,
            s.bump_travel_mm,
            s.wheel_load_n / 1e3,
            s.gas_pressure_bar,
            s.gas_volume_l,
            if s.topped_out { "yes" } else { "no" }
        );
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
