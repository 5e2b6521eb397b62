//! The report of one run (`trackride report DIR`, `simulate --report`): its identity, any
//! warning, the Table-2 block (beside the paper's values for the paper's cases), ride comfort
//! with the verdicts, the contact table, and the charts, from `summary.json`,
//! `timeseries.csv` and, when present, `terrain.csv`.

use crate::error::ReportError;
use crate::html::{Cell, Page, escape};
use crate::numbers::{fixed, hours, percent, short, sig};
use crate::ride_checks::{RideFacts, ride_warnings};
use crate::run_record::{
    RunRecord, StationColumns, StationQuantity, TERRAIN_ZOOM_M, TerrainRecord, ZOOM_S,
};
use serde_json::Value;
use trackride_plot::{
    CategorySeries, ChartTarget, FdpSpectrum, Series, ShadedSpan, TimeHistoryOptions,
    category_chart, fdp_chart, psd, time_history_with,
};
use trackride_study::paper::TABLE2;

/// What a run report is made from.
pub struct RunReportInputs<'a> {
    /// `summary.json`, parsed.
    pub summary: &'a Value,
    /// How to name `summary.json` in errors and in the report.
    pub summary_source: &'a str,
    pub record: &'a RunRecord,
    pub terrain: Option<&'a TerrainRecord>,
    /// The version of trackride making the report.
    pub version: &'a str,
}

/// Standard gravity, for a summary that does not record the vehicle's.
const DEFAULT_G_M_S2: f64 = 9.81;

fn at<'v>(v: &'v Value, path: &str) -> Option<&'v Value> {
    path.split('.').try_fold(v, |v, k| v.get(k))
}

fn num(v: &Value, path: &str) -> f64 {
    at(v, path).and_then(Value::as_f64).unwrap_or(f64::NAN)
}

fn text(v: &Value, path: &str) -> Option<String> {
    at(v, path).and_then(|x| match x {
        Value::String(s) => Some(s.clone()),
        Value::Null => None,
        other => Some(other.to_string()),
    })
}

/// A JSON object's keys and values as "k = v, …" (nested objects in parentheses).
fn describe(v: &Value) -> String {
    match v {
        Value::Object(m) => m
            .iter()
            .map(|(k, v)| match v {
                Value::Object(_) => format!("{k} ({})", describe(v)),
                Value::Array(a) if a.iter().all(Value::is_object) => format!(
                    "{k}: {}",
                    if a.is_empty() {
                        "none".to_string()
                    } else {
                        a.iter()
                            .map(|o| format!("({})", describe(o)))
                            .collect::<Vec<_>>()
                            .join(", ")
                    }
                ),
                _ => format!("{k} = {}", describe(v)),
            })
            .collect::<Vec<_>>()
            .join(", "),
        Value::String(s) => s.clone(),
        Value::Number(n) => match n.as_f64() {
            Some(x) if n.is_f64() => short(x),
            _ => n.to_string(),
        },
        other => other.to_string(),
    }
}

/// Which of the paper's cases (0: A, 1: B) a scenario is, from its name: `paper-…case-a`.
pub fn paper_case(scenario_name: &str) -> Option<usize> {
    let n = scenario_name.to_ascii_lowercase();
    if !n.starts_with("paper-") {
        return None;
    }
    if n.ends_with("case-a") {
        Some(0)
    } else if n.ends_with("case-b") {
        Some(1)
    } else {
        None
    }
}

/// The report as one HTML document.
pub fn run_report(inputs: &RunReportInputs) -> Result<String, ReportError> {
    let s = inputs.summary;
    let r = inputs.record;
    let need = |key: &str| {
        at(s, key).ok_or_else(|| ReportError::Summary {
            file: inputs.summary_source.to_string(),
            key: key.to_string(),
            reason: "missing: is this a trackride summary.json?".to_string(),
        })
    };
    need("driver_acc_rms_g")?;
    need("statistics_from_s")?;
    let stations_json = need("stations")?.as_array().cloned().unwrap_or_default();
    let scenario_name = text(s, "inputs.scenario_name")
        .or_else(|| {
            text(s, "scenario").map(|p| {
                std::path::Path::new(&p)
                    .file_stem()
                    .map(|x| x.to_string_lossy().into_owned())
                    .unwrap_or(p)
            })
        })
        .unwrap_or_else(|| "run".to_string());
    let g = at(s, "inputs.gravity_m_s2")
        .and_then(Value::as_f64)
        .unwrap_or(DEFAULT_G_M_S2);
    let from_s = num(s, "statistics_from_s");

    let mut page = Page::new();
    identity(&mut page, inputs, &scenario_name);

    let facts = RideFacts {
        lift_off_shares: stations_json
            .iter()
            .map(|st| {
                (
                    text(st, "id")
                        .or_else(|| text(st, "station"))
                        .unwrap_or_default(),
                    num(st, "lift_off_share"),
                )
            })
            .collect(),
        pitch_peak_rad: r.stats_of("pitch").map_or(f64::NAN, |c| c.peak()),
        roll_peak_rad: r.stats_of("roll").map_or(f64::NAN, |c| c.peak()),
    };
    let warnings = ride_warnings(&facts);
    for w in &warnings {
        page.warning(w);
    }

    table2(&mut page, s, &scenario_name);
    comfort(&mut page, s);
    contacts(&mut page, &stations_json);

    let shade_label = "until every wheel is past the fade-in ramp (not in the statistics)";
    let shaded = (from_s > r.t_first_s).then_some(ShadedSpan {
        from: r.t_first_s,
        to: from_s,
        label: shade_label,
    });
    let options = TimeHistoryOptions {
        x_label: "time (s)",
        shaded,
    };
    page.section("time-histories", "Time histories");
    page.note(&format!(
        "The shaded start ({} s) is left out of every statistic: the road fades in over its first metres and the statistics begin when the last wheel is past the fade-in. Motions are deviations from static equilibrium. Each line shows the smallest and largest sample of each short stretch, so every peak is drawn.",
        fixed(from_s, 2)
    ));
    let trace = |name: &str, scale: f64| -> Option<(Vec<f64>, Vec<f64>)> {
        let c = r.column(name)?;
        let (x, y) = r.traces[c].points();
        Some((x, y.into_iter().map(|v| v * scale).collect()))
    };
    if let Some((t, y)) = trace("driver_acc", 1.0 / g) {
        let svg = chart(|out| {
            time_history_with(
                target("driver acceleration chart", out),
                "Driver vertical acceleration",
                "acceleration (g)",
                &[Series {
                    label: "driver",
                    x: &t,
                    y: &y,
                }],
                &options,
            )
        })?;
        page.figure(
            "chart-driver-acc",
            &svg,
            "Driver's vertical acceleration, g (Table 2's driver row).",
        );
    }
    for (name, id, title, caption) in [
        (
            "pitch_acc",
            "chart-pitch-acc",
            "Pitch acceleration",
            "Pitch acceleration of the hull, rad/s² (nose down positive; Table 2's pitch row).",
        ),
        (
            "roll_acc",
            "chart-roll-acc",
            "Roll acceleration",
            "Roll acceleration of the hull, rad/s² (left side up positive; Table 2's roll row).",
        ),
    ] {
        if let Some((t, y)) = trace(name, 1.0) {
            let svg = chart(|out| {
                time_history_with(
                    target(title, out),
                    title,
                    "acceleration (rad/s²)",
                    &[Series {
                        label: "hull",
                        x: &t,
                        y: &y,
                    }],
                    &options,
                )
            })?;
            page.figure(id, &svg, caption);
        }
    }
    if let (Some((t, cg)), Some((td, drv))) = (trace("bounce", 1e3), trace("driver_disp", 1e3)) {
        let svg = chart(|out| {
            time_history_with(
                target("bounce chart", out),
                "Bounce displacement",
                "displacement from static (mm)",
                &[
                    Series {
                        label: "hull CG",
                        x: &t,
                        y: &cg,
                    },
                    Series {
                        label: "driver",
                        x: &td,
                        y: &drv,
                    },
                ],
                &options,
            )
        })?;
        page.figure(
            "chart-bounce",
            &svg,
            "Vertical displacement from static equilibrium at the hull's centre of gravity and at the driver, mm (up positive).",
        );
    }

    station_sections(&mut page, r)?;
    terrain_section(&mut page, s, r, inputs.terrain)?;
    spectra(&mut page, s, r)?;
    about(&mut page, inputs);

    let subtitle = format!(
        "Made by trackride {} from {}, timeseries.csv{}.",
        inputs.version,
        inputs.summary_source,
        if inputs.terrain.is_some() {
            " and terrain.csv"
        } else {
            ""
        }
    );
    Ok(page.finish(&format!("trackride run report: {scenario_name}"), &subtitle))
}

/// An SVG chart drawn into a string.
fn chart(
    draw: impl FnOnce(&mut String) -> Result<(), trackride_plot::PlotError>,
) -> Result<String, ReportError> {
    let mut svg = String::new();
    draw(&mut svg)?;
    Ok(svg)
}

fn target<'a>(name: &'a str, out: &'a mut String) -> ChartTarget<'a> {
    ChartTarget::Svg { name, out }
}

fn identity(page: &mut Page, inputs: &RunReportInputs, scenario_name: &str) {
    let s = inputs.summary;
    page.section("run", "Run");
    let mut rows: Vec<Vec<Cell>> = Vec::new();
    let mut row = |k: &str, v: String| rows.push(vec![Cell::text(k), Cell::text(v)]);
    row(
        "scenario",
        format!(
            "{scenario_name} ({})",
            text(s, "scenario").unwrap_or_else(|| "file not recorded".into())
        ),
    );
    row(
        "vehicle",
        match (text(s, "inputs.vehicle_name"), text(s, "vehicle")) {
            (Some(n), Some(f)) if !n.is_empty() => format!("{n} ({f})"),
            (_, Some(f)) => f,
            _ => "not recorded".into(),
        },
    );
    let overrides = match at(s, "inputs.overrides") {
        Some(Value::Object(m)) if !m.is_empty() => m
            .iter()
            .map(|(k, v)| match v {
                Value::String(x) => format!("{k} {x}"),
                Value::Bool(true) => k.clone(),
                other => format!("{k} {other}"),
            })
            .collect::<Vec<_>>()
            .join(", "),
        Some(_) => "none: the scenario file as written".into(),
        None => "not recorded".into(),
    };
    row("command-line overrides", overrides);
    row(
        "model",
        match text(s, "model").as_deref() {
            Some("paper") => "paper: the 17-DOF equations of the paper (docs/MODEL.md)".into(),
            Some("multibody") => {
                "multibody: the independent Lagrangian reference (docs/MULTIBODY.md)".into()
            }
            Some(other) => other.to_string(),
            None => "not recorded".into(),
        },
    );
    row(
        "integrator",
        format!(
            "{}{}; {} steps ({} rejected), {} evaluations",
            text(s, "integrator.method").unwrap_or_else(|| "?".into()),
            at(s, "integrator.settings")
                .map(|v| format!(" ({})", describe(v)))
                .unwrap_or_default(),
            text(s, "integrator.steps").unwrap_or_else(|| "?".into()),
            text(s, "integrator.rejected_steps").unwrap_or_else(|| "?".into()),
            text(s, "integrator.rhs_evaluations").unwrap_or_else(|| "?".into()),
        ),
    );
    row(
        "terrain",
        at(s, "inputs.terrain")
            .map(describe)
            .unwrap_or_else(|| "not recorded".into()),
    );
    row(
        "seed",
        text(s, "seed").unwrap_or_else(|| "not recorded".into()),
    );
    row(
        "speed, duration, output",
        format!(
            "{} km/h, {} s simulated, {} Hz output; statistics from {} s",
            sig(num(s, "speed_kmh"), 4),
            sig(num(s, "duration_s"), 4),
            sig(num(s, "inputs.output_rate_hz"), 4),
            fixed(num(s, "statistics_from_s"), 2)
        ),
    );
    row(
        "trackride version",
        text(s, "inputs.trackride_version").unwrap_or_else(|| "not recorded".into()),
    );
    row(
        "speed of the run",
        format!(
            "{}× real time on the machine that ran it",
            sig(num(s, "realtime_factor"), 3)
        ),
    );
    page.table("identity", &["", ""], &rows);
}

fn table2(page: &mut Page, s: &Value, scenario_name: &str) {
    page.section("table2", "Table 2 quantities");
    let case = paper_case(scenario_name);
    let rows_spec: [(&str, &str, &str, f64); 8] = [
        (
            "driver vertical acceleration (g)",
            "driver_acc_peak_g",
            "peak",
            1.0,
        ),
        (
            "driver vertical acceleration (g)",
            "driver_acc_rms_g",
            "RMS",
            1.0,
        ),
        ("pitch acceleration (rad/s²)", "pitch_acc_peak", "peak", 1.0),
        ("pitch acceleration (rad/s²)", "pitch_acc_rms", "RMS", 1.0),
        ("roll acceleration (rad/s²)", "roll_acc_peak", "peak", 1.0),
        ("roll acceleration (rad/s²)", "roll_acc_rms", "RMS", 1.0),
        ("bounce at the CG (mm)", "bounce_peak_m", "peak", 1e3),
        ("bounce at the CG (mm)", "bounce_rms_m", "RMS", 1e3),
    ];
    let mut rows = Vec::new();
    for (label, key, kind, scale) in rows_spec {
        let ours = num(s, key) * scale;
        let mut row = vec![Cell::text(label), Cell::text(kind), Cell::num(sig(ours, 3))];
        if let Some(c) = case {
            match TABLE2.iter().find(|t| t.1 == key) {
                Some(t) => {
                    let paper = if c == 0 { t.2 } else { t.3 };
                    row.push(Cell::num(sig(paper, 3)));
                    row.push(Cell::num(fixed(ours / paper, 2)));
                }
                None => {
                    row.push(Cell::text("–"));
                    row.push(Cell::text("–"));
                }
            }
        }
        rows.push(row);
    }
    if let Some(c) = case {
        let ours = num(s, "comfort.fdp_exposure_hours");
        let t = TABLE2[6];
        let paper = if c == 0 { t.2 } else { t.3 };
        rows.push(vec![
            Cell::text("FDP exposure (h)"),
            Cell::text("ISO 2631"),
            Cell::num(sig(ours, 3)),
            Cell::num(sig(paper, 3)),
            Cell::num(fixed(ours / paper, 2)),
        ]);
        page.table(
            "table2",
            &["quantity", "", "this run", "paper", "ratio"],
            &rows,
        );
        page.note(&format!(
            "The scenario is the paper's case {} ({scenario_name}): its Table 2 values (Banerjee, Balamurugan & Krishnakumar, ICOVP 2015) stand beside this run's; the FDP time is read off its Figs. 7-8. Peaks are single samples of one record and scatter 5-20 % between terrain seeds; docs/CALIBRATION.md gives the spread over seeds.",
            if c == 0 { "A" } else { "B" }
        ));
    } else {
        page.table("table2", &["quantity", "", "this run"], &rows);
    }
    page.note(
        "Peak is the largest magnitude, RMS the root mean square, both over the statistics window.",
    );
}

fn comfort(page: &mut Page, s: &Value) {
    page.section("comfort", "Ride comfort of the driver");
    if at(s, "comfort").is_none() {
        page.paragraph(&format!(
            "Not computed: {}",
            text(s, "comfort_error").unwrap_or_else(|| "no comfort report in the summary".into())
        ));
        return;
    }
    let c = |k: &str| num(s, &format!("comfort.{k}"));
    let verdict = |ok: bool, yes: &str, no: &str| {
        if ok {
            Cell::Html(format!("<span class=\"pass\">{}</span>", escape(yes)))
        } else {
            Cell::Html(format!("<span class=\"fail\">{}</span>", escape(no)))
        }
    };
    let basic_ok = at(s, "comfort.basic_method.sufficient")
        .and_then(Value::as_bool)
        .unwrap_or(true);
    let mut failed = Vec::new();
    for (flag, what, key, limit) in [
        ("crest_factor_exceeded", "crest factor", "crest_factor", "9"),
        (
            "mtvv_ratio_exceeded",
            "MTVV/a_w",
            "basic_method.mtvv_ratio",
            "1.5",
        ),
        (
            "vdv_ratio_exceeded",
            "VDV/(a_w T¼)",
            "basic_method.vdv_ratio",
            "1.75",
        ),
    ] {
        if at(s, &format!("comfort.basic_method.{flag}")).and_then(Value::as_bool) == Some(true) {
            failed.push(format!("{what} {} > {limit}", sig(c(key), 3)));
        }
    }
    let bound = |k: &str| text(s, &format!("comfort.{k}")).unwrap_or_default();
    let hours_cell = |h: &str, b: &str| {
        let v = hours(c(h));
        match bound(b).as_str() {
            "at least 24 h" => format!("≥ {v}"),
            "under 1 min" => format!("< {v}"),
            _ => v,
        }
    };
    let absorbed = c("absorbed_power_w");
    let rows = vec![
        vec![
            Cell::text("weighted RMS a_w (Wk)"),
            Cell::num(format!("{} m/s²", sig(c("aw_wk"), 3))),
            Cell::text(format!(
                "ISO 2631-1 Annex C: {}",
                text(s, "comfort.comfort").unwrap_or_default()
            )),
        ],
        vec![
            Cell::text("vibration dose value VDV (Wk)"),
            Cell::num(format!("{} m/s¹·⁷⁵", sig(c("vdv"), 3))),
            Cell::text("fourth-power dose over the record: weights shocks more than a_w"),
        ],
        vec![
            Cell::text("maximum transient vibration value MTVV (Wk)"),
            Cell::num(format!("{} m/s²", sig(c("mtvv"), 3))),
            Cell::text("largest 1 s running RMS"),
        ],
        vec![
            Cell::text("crest factor (Wk)"),
            Cell::num(sig(c("crest_factor"), 3)),
            Cell::text("peak / a_w"),
        ],
        vec![
            Cell::text("basic method (ISO 2631-1 §6.3)"),
            Cell::text(""),
            if basic_ok {
                verdict(true, "sufficient: a_w describes the exposure", "")
            } else {
                verdict(
                    false,
                    "",
                    &format!(
                        "not sufficient ({}): judge by VDV and MTVV",
                        failed.join(", ")
                    ),
                )
            },
        ],
        vec![
            Cell::text("fatigue-decreased proficiency (ISO 2631:1985)"),
            Cell::num(hours_cell("fdp_exposure_hours", "fdp_exposure_bound")),
            Cell::text(format!(
                "limiting one-third-octave band {} Hz",
                sig(c("fdp_limiting_band_hz"), 3)
            )),
        ],
        vec![
            Cell::text("exposure limit (2 × FDP)"),
            Cell::num(hours_cell("exposure_limit_hours", "exposure_limit_bound")),
            Cell::text("health"),
        ],
        vec![
            Cell::text("reduced comfort boundary (FDP / 3.15)"),
            Cell::num(hours_cell("reduced_comfort_hours", "reduced_comfort_bound")),
            Cell::text("comfort"),
        ],
        vec![
            Cell::text("absorbed power"),
            Cell::num(format!("{} W", sig(absorbed, 3))),
            verdict(
                absorbed <= 6.0,
                "within the NRMM 6 W ride limit",
                "above the NRMM 6 W ride limit",
            ),
        ],
    ];
    page.table("comfort", &["measure", "value", "verdict"], &rows);
    page.note(&format!(
        "Of the driver's vertical acceleration over the statistics window ({} s at {} Hz). Wk is ISO 2631-1's vertical weighting; the FDP times are the old ISO 2631 (1978/85) boundaries the paper uses (its Figs. 7-8; chart below); absorbed power is Pradko and Lee's measure behind the NRMM 6 W limit (docs/RIDE-LIMIT.md).",
        sig(c("duration_s"), 3),
        sig(c("fs_hz"), 4)
    ));
}

fn contacts(page: &mut Page, stations: &[Value]) {
    page.section("contacts", "Contacts at the stations");
    page.paragraph(
        "Per road-wheel station over the statistics window: how often the arm hit its rebound stop (wheel fully down, e.g. over a dip or in lift-off) and its bump stop (wheel fully up, a hard compression), and how often the wheel left the ground (no contact force). Count is the number of separate contacts, share the fraction of the time in contact. A share of lift-off above 50 % means the vehicle is flying rather than riding.",
    );
    let rows: Vec<Vec<Cell>> = stations
        .iter()
        .map(|st| {
            let pair = |count: &str, share: &str| {
                Cell::num(format!(
                    "{} · {}",
                    text(st, count).unwrap_or_else(|| "–".into()),
                    percent(num(st, share))
                ))
            };
            vec![
                Cell::text(
                    text(st, "id")
                        .or_else(|| text(st, "station"))
                        .unwrap_or_default(),
                ),
                pair("rebound_stop_count", "rebound_stop_share"),
                pair("bump_stop_count", "bump_stop_share"),
                pair("lift_off_count", "lift_off_share"),
                Cell::num(sig(num(st, "peak_contact_force_n") / 1e3, 3)),
            ]
        })
        .collect();
    page.table(
        "contacts",
        &[
            "station",
            "rebound stop (count · share)",
            "bump stop (count · share)",
            "lift-off (count · share)",
            "peak contact force (kN)",
        ],
        &rows,
    );
}

/// Per-station charts of one quantity: mean with min-max range (and the static value) by
/// station, and its time histories by side.
struct StationPlot<'a> {
    quantity: StationQuantity,
    id: &'a str,
    title: &'a str,
    /// Axis title without the unit.
    axis: &'a str,
    unit: &'a str,
    /// Converts a column value to the charted one; `first` is the value at t = 0.
    convert: fn(f64, f64) -> f64,
    show_static: bool,
    caption: &'a str,
}

fn station_sections(page: &mut Page, r: &RunRecord) -> Result<(), ReportError> {
    let plots = [
        (
            "wheel-loads",
            "Wheel loads",
            StationPlot {
                quantity: StationQuantity::PadForce,
                id: "wheel-load",
                title: "Wheel load",
                axis: "wheel load",
                unit: "kN",
                convert: |v, _| v / 1e3,
                show_static: true,
                caption: "Ground contact force under each road wheel (track pad and tyre), kN. Zero is a wheel off the ground.",
            },
        ),
        (
            "travel",
            "Suspension travel",
            StationPlot {
                quantity: StationQuantity::ArmAngle,
                id: "travel",
                title: "Suspension travel",
                axis: "arm rotation from static",
                unit: "°",
                convert: |v, first| (v - first).to_degrees(),
                show_static: false,
                caption: "Rotation of each trailing arm from its static angle, degrees: positive towards the bump stop (wheel up), negative towards the rebound stop.",
            },
        ),
        (
            "springs",
            "Gas pressure",
            StationPlot {
                quantity: StationQuantity::GasPressure,
                id: "gas-pressure",
                title: "Gas pressure",
                axis: "gas pressure (gauge)",
                unit: "bar",
                convert: |v, _| v,
                show_static: true,
                caption: "Gauge pressure of each hydro-gas unit's gas, bar.",
            },
        ),
        (
            "bar-torque",
            "Torsion-bar torque",
            StationPlot {
                quantity: StationQuantity::BarTorque,
                id: "bar-torque",
                title: "Torsion-bar torque",
                axis: "bar torque",
                unit: "kN·m",
                convert: |v, _| v / 1e3,
                show_static: true,
                caption: "Torque of each torsion bar, kN·m.",
            },
        ),
        (
            "dampers",
            "Damper power",
            StationPlot {
                quantity: StationQuantity::DamperPower,
                id: "damper-power",
                title: "Damper power",
                axis: "damper power",
                unit: "W",
                convert: |v, _| v,
                show_static: false,
                caption: "Power each rotary damper dissipates, W.",
            },
        ),
    ];
    for (section_id, section_title, plot) in plots {
        let with: Vec<&StationColumns> = r
            .stations
            .iter()
            .filter(|s| s.column(plot.quantity).is_some())
            .collect();
        if with.is_empty() {
            continue;
        }
        page.section(section_id, section_title);
        station_charts(page, r, &with, &plot)?;
    }
    Ok(())
}

fn station_charts(
    page: &mut Page,
    r: &RunRecord,
    stations: &[&StationColumns],
    plot: &StationPlot,
) -> Result<(), ReportError> {
    let ids: Vec<&str> = stations.iter().map(|s| s.id.as_str()).collect();
    let stat = |s: &StationColumns| &r.stats[s.column(plot.quantity).expect("filtered")];
    let conv = |s: &StationColumns, v: f64| (plot.convert)(v, stat(s).first);
    let mean: Vec<f64> = stations.iter().map(|s| conv(s, stat(s).mean())).collect();
    let lo: Vec<f64> = stations.iter().map(|s| conv(s, stat(s).min)).collect();
    let hi: Vec<f64> = stations.iter().map(|s| conv(s, stat(s).max)).collect();
    let first: Vec<f64> = stations.iter().map(|s| conv(s, stat(s).first)).collect();
    let mut series = vec![CategorySeries {
        label: "mean, bar from smallest to largest",
        y: &mean,
        range: Some((&lo, &hi)),
    }];
    if plot.show_static {
        series.push(CategorySeries {
            label: "static (t = 0)",
            y: &first,
            range: None,
        });
    }
    let y_label = format!("{} ({})", plot.axis, plot.unit);
    let svg = chart(|out| {
        category_chart(
            target(plot.title, out),
            &format!("{} by station, over the statistics window", plot.title),
            ("station", &y_label),
            &ids,
            &series,
            false,
        )
    })?;
    page.figure(
        &format!("chart-{}-stations", plot.id),
        &svg,
        &format!("{} Markers: mean; bars: smallest to largest.", plot.caption),
    );
    let rows: Vec<Vec<Cell>> = stations
        .iter()
        .zip(mean.iter().zip(lo.iter().zip(hi.iter().zip(&first))))
        .map(|(s, (m, (l, (h, f))))| {
            let mut row = vec![
                Cell::text(&s.id),
                Cell::num(sig(*l, 3)),
                Cell::num(sig(*m, 3)),
                Cell::num(sig(*h, 3)),
            ];
            if plot.show_static {
                row.push(Cell::num(sig(*f, 3)));
            }
            row
        })
        .collect();
    let unit = format!("({})", plot.unit);
    let mut header = vec!["station", "smallest", "mean", "largest"];
    if plot.show_static {
        header.push("static");
    }
    let header: Vec<String> = header
        .iter()
        .enumerate()
        .map(|(i, h)| {
            if i == 0 {
                h.to_string()
            } else {
                format!("{h} {unit}")
            }
        })
        .collect();
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    page.table(&format!("table-{}", plot.id), &header, &rows);

    // time histories over the zoom stretch, one chart per side
    let zoom_t = r.zoom_of("t").unwrap_or(&[]);
    if zoom_t.len() < 2 {
        return Ok(());
    }
    let zoom_span = format!(
        "{}-{} s",
        fixed(zoom_t[0], 1),
        fixed(zoom_t[zoom_t.len() - 1], 1)
    );
    let mut sides: Vec<&str> = Vec::new();
    for s in stations {
        if !sides.contains(&s.side()) {
            sides.push(s.side());
        }
    }
    for side in sides {
        let on_side: Vec<&&StationColumns> = stations.iter().filter(|s| s.side() == side).collect();
        let data: Vec<(String, Vec<f64>, Vec<f64>)> = on_side
            .iter()
            .map(|s| {
                let c = s.column(plot.quantity).expect("filtered");
                let first = r.stats[c].first;
                (
                    s.id.clone(),
                    zoom_t.to_vec(),
                    r.zoom[c]
                        .iter()
                        .map(|&v| (plot.convert)(v, first))
                        .collect(),
                )
            })
            .collect();
        let series: Vec<Series> = data
            .iter()
            .map(|(l, x, y)| Series { label: l, x, y })
            .collect();
        let side_name = match side {
            "L" => "left side".to_string(),
            "R" => "right side".to_string(),
            other => format!("side {other}"),
        };
        let svg = chart(|out| {
            time_history_with(
                target(plot.title, out),
                &format!("{}, {side_name}, {zoom_span}", plot.title),
                &y_label,
                &series,
                &TimeHistoryOptions::default(),
            )
        })?;
        page.figure(
            &format!("chart-{}-{}", plot.id, side.to_lowercase()),
            &svg,
            &format!(
                "{} The {side_name}'s stations (1 at the front) over the first {} s of the statistics window, every sample.",
                plot.caption,
                fixed(ZOOM_S, 0)
            ),
        );
    }
    Ok(())
}

fn terrain_section(
    page: &mut Page,
    s: &Value,
    r: &RunRecord,
    terrain: Option<&TerrainRecord>,
) -> Result<(), ReportError> {
    page.section("terrain", "Terrain");
    let ramp_m = num(s, "inputs.terrain.ramp_m");
    let options = TimeHistoryOptions {
        x_label: "distance (m)",
        shaded: (ramp_m.is_finite() && ramp_m > 0.0).then_some(ShadedSpan {
            from: 0.0,
            to: ramp_m,
            label: "fade-in ramp",
        }),
    };
    match terrain {
        Some(t) => {
            let labels = [
                "left, raw",
                "right, raw",
                "left, enveloped",
                "right, enveloped",
            ];
            let data: Vec<(Vec<f64>, Vec<f64>)> = t
                .traces
                .iter()
                .map(|tr| {
                    let (x, y) = tr.points();
                    (x, y.into_iter().map(|v| v * 1e3).collect())
                })
                .collect();
            let series: Vec<Series> = [0, 2, 1, 3]
                .iter()
                .map(|&k| Series {
                    label: labels[k],
                    x: &data[k].0,
                    y: &data[k].1,
                })
                .collect();
            let svg = chart(|out| {
                time_history_with(
                    target("terrain chart", out),
                    "Terrain profile, raw and enveloped",
                    "height (mm)",
                    &series,
                    &options,
                )
            })?;
            page.figure(
                "chart-terrain",
                &svg,
                "Height of both track lines along the road, mm: as generated (raw) and as the road wheels feel it through the track (enveloped), from terrain.csv.",
            );
            if t.zoom_distance_m.len() >= 2 {
                let x = &t.zoom_distance_m;
                let mm: Vec<Vec<f64>> = t
                    .zoom
                    .iter()
                    .map(|z| z.iter().map(|v| v * 1e3).collect())
                    .collect();
                let series: Vec<Series> = [0, 2, 1, 3]
                    .iter()
                    .map(|&k| Series {
                        label: labels[k],
                        x,
                        y: &mm[k],
                    })
                    .collect();
                let svg = chart(|out| {
                    time_history_with(
                        target("terrain detail chart", out),
                        &format!(
                            "Terrain, {}-{} m: what the enveloping does",
                            fixed(x[0], 0),
                            fixed(x[x.len() - 1], 0)
                        ),
                        "height (mm)",
                        &series,
                        &TimeHistoryOptions {
                            x_label: "distance (m)",
                            shaded: None,
                        },
                    )
                })?;
                page.figure(
                    "chart-terrain-detail",
                    &svg,
                    &format!(
                        "The first {} m after the fade-in ramp at full resolution: the enveloped profile bridges the short bumps and dips a road wheel and its track cannot follow.",
                        fixed(TERRAIN_ZOOM_M, 0)
                    ),
                );
            }
        }
        None => {
            let fronts: Vec<&StationColumns> = {
                let mut seen: Vec<&str> = Vec::new();
                r.stations
                    .iter()
                    .filter(|st| st.column(StationQuantity::Road).is_some())
                    .filter(|st| {
                        let fresh = !seen.contains(&st.side());
                        seen.push(st.side());
                        fresh
                    })
                    .collect()
            };
            if fronts.is_empty() {
                page.note("No terrain in the time series.");
                return Ok(());
            }
            let data: Vec<(String, Vec<f64>, Vec<f64>)> = fronts
                .iter()
                .map(|st| {
                    let (t, y) =
                        r.traces[st.column(StationQuantity::Road).expect("filtered")].points();
                    (
                        format!("under {} (enveloped)", st.id),
                        t.iter().map(|&t| r.distance_at(t)).collect(),
                        y.into_iter().map(|v| v * 1e3).collect(),
                    )
                })
                .collect();
            let series: Vec<Series> = data
                .iter()
                .map(|(l, x, y)| Series { label: l, x, y })
                .collect();
            let svg = chart(|out| {
                time_history_with(
                    target("terrain chart", out),
                    "Terrain under the leading wheels (enveloped)",
                    "height (mm)",
                    &series,
                    &options,
                )
            })?;
            page.figure(
                "chart-terrain",
                &svg,
                "Enveloped road height under the front wheel of each side, mm, from the time series.",
            );
            page.note("The raw profile is not in this directory: `trackride simulate --report` writes terrain.csv, as does `trackride terrain SCENARIO --out DIR`.");
        }
    }
    Ok(())
}

/// Welch segment for `n` samples: at most 4096 and a quarter of the record, at least 64.
fn segment(n: usize) -> usize {
    4096.min(n / 4).max(64)
}

fn spectra(page: &mut Page, s: &Value, r: &RunRecord) -> Result<(), ReportError> {
    page.section("spectra", "Spectra and the ISO 2631 FDP chart");
    let fs = r.fs_hz;
    let n = r.window_of("driver_acc").map_or(0, <[f64]>::len);
    if n >= 256 {
        let seg = segment(n);
        let welch = |name: &str| {
            trackride_comfort::spectrum::welch(r.window_of(name).unwrap_or(&[]), fs, seg).map_err(
                |e| ReportError::Spectrum {
                    what: format!("PSD of {name}"),
                    reason: e.to_string(),
                },
            )
        };
        let f_range = (0.1f64.max(fs / seg as f64), (fs / 2.0).min(100.0));
        for (id, title, y_label, names, caption) in [
            (
                "chart-psd-vertical",
                "Vertical acceleration PSD",
                "PSD ((m/s²)²/Hz)",
                [("driver_acc", "driver"), ("bounce_acc", "hull CG (bounce)")],
                "Power spectral densities of the vertical accelerations at the driver and at the CG over the statistics window (Welch, Hann window).",
            ),
            (
                "chart-psd-rotational",
                "Pitch and roll acceleration PSD",
                "PSD ((rad/s²)²/Hz)",
                [("pitch_acc", "pitch"), ("roll_acc", "roll")],
                "Power spectral densities of the hull's pitch and roll accelerations over the statistics window (Welch, Hann window).",
            ),
        ] {
            let a = welch(names[0].0)?;
            let b = welch(names[1].0)?;
            let svg = chart(|out| {
                psd(
                    target(title, out),
                    &format!("{title} (Welch, {seg} samples)"),
                    y_label,
                    f_range,
                    &[
                        Series {
                            label: names[0].1,
                            x: &a.freq_hz,
                            y: &a.density,
                        },
                        Series {
                            label: names[1].1,
                            x: &b.freq_hz,
                            y: &b.density,
                        },
                    ],
                )
            })?;
            page.figure(id, &svg, caption);
        }
    } else {
        page.note("The statistics window is too short for spectra.");
    }
    let bands: Vec<(f64, f64)> = at(s, "comfort.third_octave")
        .and_then(Value::as_array)
        .map(|a| a.iter().map(|b| (num(b, "fc_hz"), num(b, "rms"))).collect())
        .unwrap_or_default();
    if !bands.is_empty() {
        let fc: Vec<f64> = bands.iter().map(|b| b.0).collect();
        let rms: Vec<f64> = bands.iter().map(|b| b.1).collect();
        let svg = chart(|out| {
            fdp_chart(
                target("FDP chart", out),
                "Driver's one-third-octave spectrum over the ISO 2631 FDP boundaries",
                &[FdpSpectrum {
                    label: "driver",
                    fc_hz: &fc,
                    rms_m_s2: &rms,
                    exposure_hours: num(s, "comfort.fdp_exposure_hours"),
                    limiting_band_hz: num(s, "comfort.fdp_limiting_band_hz"),
                }],
            )
        })?;
        page.figure(
            "chart-fdp",
            &svg,
            "The paper's Figs. 7-8 for this run: the driver's one-third-octave band RMS over the fatigue-decreased-proficiency boundaries of ISO 2631 (1978/85); the band nearest its boundary (ringed) sets the exposure time.",
        );
    }
    Ok(())
}

fn about(page: &mut Page, inputs: &RunReportInputs) {
    page.section("about", "About this report");
    page.paragraph(&format!(
        "Made from {} and the time series ({} rows at {} Hz{}). Units and every column and key: docs/OUTPUTS.md. The page is self-contained: its charts are inline SVG and it loads nothing from anywhere else, so it can be mailed, archived and printed as it is. Regenerate it with `trackride report DIR`.",
        inputs.summary_source,
        inputs.record.rows,
        sig(inputs.record.fs_hz, 4),
        if inputs.record.units_row {
            ", with a units row"
        } else {
            ""
        }
    ));
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_cases_are_known_by_name() {
        assert_eq!(paper_case("paper-case-a"), Some(0));
        assert_eq!(paper_case("paper-calibrated-case-b"), Some(1));
        assert_eq!(paper_case("my-case-a"), None);
        assert_eq!(paper_case("paper-study"), None);
    }

    #[test]
    fn a_json_object_reads_as_keys_and_values() {
        let v: Value = serde_json::json!({"kind": "disc", "radius_m": 0.35, "inner": {"a": 1}});
        assert_eq!(describe(&v), "inner (a = 1), kind = disc, radius_m = 0.35");
    }
}
