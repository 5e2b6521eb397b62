//! The run report follows the stations and quantities the files hold, not a fixed layout: a
//! vehicle with 3 stations per side, torsion bars at the front two and a hydro-gas unit at the
//! rear, and rotary dampers, gets bar-torque, gas-pressure and damper-power charts over exactly
//! those stations, its contact table has a row per station, and nothing is drawn for what the
//! files do not hold.

use trackride_report::{RunReportInputs, read_run_record, run_report};

const IDS: [&str; 6] = ["L1", "L2", "L3", "R1", "R2", "R3"];

fn timeseries(rows: usize) -> String {
    let mut header: Vec<String> = [
        "t",
        "distance",
        "bounce",
        "pitch",
        "roll",
        "bounce_acc",
        "pitch_acc",
        "roll_acc",
        "driver_acc",
        "driver_disp",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    for id in IDS {
        header.push(format!("arm_angle_{id}_rad"));
        header.push(format!("pad_force_{id}_n"));
        if id.ends_with('3') {
            header.push(format!("gas_pressure_{id}_bar"));
        } else {
            header.push(format!("bar_torque_{id}_n_m"));
        }
        header.push(format!("damper_power_{id}_w"));
        header.push(format!("road_{id}_m"));
    }
    let mut s = header.join(",") + "\n";
    let fs = 200.0;
    for i in 0..rows {
        let t = i as f64 / fs;
        let mut row = vec![t, 9.7 * t];
        for c in 2..header.len() {
            let w = 2.0 * std::f64::consts::PI * (0.7 + 0.3 * c as f64);
            row.push(1.0 + 0.5 * (w * t).sin() + 0.1 * c as f64);
        }
        s += &row
            .iter()
            .map(|v| v.to_string())
            .collect::<Vec<_>>()
            .join(",");
        s.push('\n');
    }
    s
}

fn summary() -> serde_json::Value {
    let stations: Vec<serde_json::Value> = IDS
        .iter()
        .map(|id| {
            serde_json::json!({
                "id": id, "station": id,
                "rebound_stop_count": 0, "rebound_stop_share": 0.0,
                "bump_stop_count": 1, "bump_stop_share": 0.01,
                "lift_off_count": 2, "lift_off_share": 0.05,
                "peak_contact_force_n": 9.0e4
            })
        })
        .collect();
    serde_json::json!({
        "driver_acc_peak_g": 0.5, "driver_acc_rms_g": 0.1,
        "pitch_acc_peak": 1.0, "pitch_acc_rms": 0.2,
        "roll_acc_peak": 2.0, "roll_acc_rms": 0.4,
        "bounce_rms_m": 0.05, "bounce_peak_m": 0.2,
        "statistics_from_s": 2.0, "duration_s": 30.0,
        "stations": stations,
        "scenario": "six-wheeler.toml", "model": "paper", "seed": 4, "speed_kmh": 35.0,
        "inputs": { "scenario_name": "six-wheeler", "overrides": {} }
    })
}

#[test]
fn stations_and_spring_kinds_come_from_the_files() {
    let csv = timeseries(6000);
    let record = read_run_record(csv.as_bytes(), "timeseries.csv", 2.0).unwrap();
    let summary = summary();
    let html = run_report(&RunReportInputs {
        summary: &summary,
        summary_source: "summary.json",
        record: &record,
        terrain: None,
        version: "test",
    })
    .unwrap();
    for id in [
        "chart-bar-torque-stations",
        "chart-bar-torque-l",
        "chart-bar-torque-r",
        "chart-gas-pressure-stations",
        "chart-damper-power-stations",
        "chart-wheel-load-stations",
        "chart-travel-stations",
        "chart-terrain",
    ] {
        assert!(html.contains(&format!("<figure id=\"{id}\"")), "no {id}");
    }
    // the bar-torque table lists the four torsion-bar stations, the gas one the two others
    let table = |id: &str| {
        let start = html.find(&format!("<table id=\"{id}\">")).unwrap();
        html[start..start + html[start..].find("</table>").unwrap()].to_string()
    };
    let torque = table("table-bar-torque");
    let gas = table("table-gas-pressure");
    for id in IDS {
        let cell = format!("<td>{id}</td>");
        assert_eq!(
            torque.contains(&cell),
            !id.ends_with('3'),
            "{id} in bar torque"
        );
        assert_eq!(
            gas.contains(&cell),
            id.ends_with('3'),
            "{id} in gas pressure"
        );
    }
    assert_eq!(table("contacts").matches("<tr>").count(), 1 + IDS.len());
    // not a paper case: no paper column
    assert!(!table("table2").contains("paper"));
    // the stations' id key is used where present
    assert!(table("contacts").contains("<td>R3</td>"));
}
