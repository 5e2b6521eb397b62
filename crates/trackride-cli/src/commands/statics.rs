//! `trackride static VEHICLE`: the static equilibrium table, with the quantities of each
//! station's unit kind (gas pressure and volume for hydro-gas units, torque for torsion bars).

use anyhow::Result;
use std::path::Path;
use trackride_frontend::loading;
use trackride_frontend::statics_document::to_json;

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
