//! `trackride ride-limit [VEHICLE]...`: the NRMM ride-limited speeds (6 W absorbed power on
//! random courses by RMS roughness, 2.5 g over half-rounds by height) of one or more vehicles,
//! as CSV, JSON and the two classic charts with every vehicle on the same axes.

use crate::files::{OutputDir, write_atomic};
use anyhow::{Context, Result, anyhow};
use serde_json::{Value, json};
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use trackride_frontend::loading;
use trackride_mobility::detrend::DEFAULT_BASE_LENGTH_M;
use trackride_mobility::{
    AbsorbedPowerParameters, Course, FilterPhase, Limit, LimitSearch, LimitStatus, M_PER_IN,
    MeasuredCourse, MobilityError, ObstacleCrossing, RmsCourse, ShockMetrics,
};
use trackride_plot::{Series, xy_chart};
use trackride_scenario::VehicleModel;
use trackride_terrain::ObstacleShape;

/// The vehicles run when none is given: the paper's two charging-pressure cases.
const DEFAULT_VEHICLES: [&str; 2] = [
    "examples/paper-vehicle-a.toml",
    "examples/paper-vehicle-b.toml",
];
/// Army course roughness, in.
const DEFAULT_COURSES_IN: [f64; 6] = [0.5, 1.0, 1.5, 2.0, 3.0, 4.0];
/// Half-round heights, in.
const DEFAULT_OBSTACLES_IN: [f64; 5] = [4.0, 6.0, 8.0, 10.0, 12.0];

#[derive(clap::Args)]
pub struct Args {
    /// Vehicle files (TOML) [default: the paper's cases A and B, built in].
    vehicles: Vec<PathBuf>,
    /// Courses: RMS roughness with unit (`1.5in`, `38mm`; a bare number is inches) or a
    /// measured profile CSV (distance_m,left_m,right_m) [default: 0.5,1,1.5,2,3,4 in].
    #[arg(long, value_delimiter = ',', value_parser = parse_course, value_name = "LIST")]
    courses: Vec<CourseArg>,
    /// Half-round heights (`8in`, `200mm`; a bare number is inches) [default: 4,6,8,10,12 in].
    #[arg(long, value_delimiter = ',', value_parser = parse_length_m, value_name = "LIST")]
    obstacles: Vec<f64>,
    /// Output directory.
    #[arg(long, default_value = "out/ride-limit")]
    out: PathBuf,
    /// Print the limits as JSON.
    #[arg(long)]
    json: bool,
    /// Realisations of each random course averaged at each speed (seeds 1..=N).
    #[arg(long, default_value_t = 4, value_name = "N")]
    seeds: u64,
    /// Statistics window of each absorbed-power run, after the fade-in, s.
    #[arg(long, default_value_t = 20.0, value_name = "S")]
    statistics_s: f64,
    /// Lowest speed searched, km/h.
    #[arg(long, default_value_t = 5.0, value_name = "V")]
    v_min_kmh: f64,
    /// Highest speed searched, km/h ("not reached" beyond it).
    #[arg(long, default_value_t = 80.0, value_name = "V")]
    v_max_kmh: f64,
    /// Coarse scan step of the search, km/h.
    #[arg(long, default_value_t = 5.0, value_name = "V")]
    scan_step_kmh: f64,
    /// Final bracket width of the search, km/h.
    #[arg(long, default_value_t = 0.25, value_name = "V")]
    tolerance_kmh: f64,
    /// Base length of the moving-average trend removed before the course RMS, m (10 ft).
    #[arg(long, default_value_t = DEFAULT_BASE_LENGTH_M, value_name = "M")]
    base_length_m: f64,
    /// Zero-phase (forward-backward) 30 Hz low-pass instead of the causal one.
    #[arg(long)]
    zero_phase: bool,
    /// Equations: the paper's or the multibody reference.
    #[arg(long, value_enum, default_value = "paper")]
    model: crate::commands::simulate::ModelArg,
    /// Worker threads [default: the available cores].
    #[arg(long, value_name = "N", alias = "jobs")]
    threads: Option<usize>,
}

#[derive(Clone, Debug)]
enum CourseArg {
    RmsM(f64),
    Csv(PathBuf),
}

/// `1.5in`, `38mm`, `0.04m` or a bare number of inches, in metres; positive and finite.
fn parse_length_m(text: &str) -> Result<f64, String> {
    let t = text.trim();
    let (number, scale) = if let Some(n) = t.strip_suffix("mm") {
        (n, 1e-3)
    } else if let Some(n) = t.strip_suffix("in") {
        (n, M_PER_IN)
    } else if let Some(n) = t.strip_suffix('m') {
        (n, 1.0)
    } else {
        (t, M_PER_IN)
    };
    let v: f64 = number
        .trim()
        .parse()
        .map_err(|_| format!("{text:?} is not a length (write e.g. 1.5in or 38mm)"))?;
    if v.is_finite() && v >= 0.0 {
        Ok(v * scale)
    } else {
        Err(format!("{text:?} must be non-negative and finite"))
    }
}

fn parse_course(text: &str) -> Result<CourseArg, String> {
    if text.trim().to_ascii_lowercase().ends_with(".csv") {
        return Ok(CourseArg::Csv(PathBuf::from(text.trim())));
    }
    match parse_length_m(text)? {
        0.0 => Err(format!("{text:?}: a course RMS must be positive")),
        v => Ok(CourseArg::RmsM(v)),
    }
}

/// One vehicle, ready to run.
struct Entry {
    label: String,
    path: PathBuf,
    vehicle: VehicleModel,
}

/// One course as run and labelled.
struct CourseRun {
    label: String,
    rms_m: f64,
    course: Course,
}

/// Limits of one vehicle on one course or obstacle.
struct Outcome {
    limit: Limit,
    /// Shock metrics at the reported speed (the limit, or the search end when not reached).
    shock: Option<(f64, Option<ShockMetrics>)>,
}

fn positive(flag: &str, x: f64) -> Result<f64> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(anyhow!("{flag}: must be a positive number, got {x}"))
    }
}

fn courses(a: &Args) -> Result<Vec<CourseRun>> {
    let base = positive("--base-length-m", a.base_length_m)?;
    let list = if a.courses.is_empty() {
        DEFAULT_COURSES_IN
            .iter()
            .map(|i| CourseArg::RmsM(i * M_PER_IN))
            .collect()
    } else {
        a.courses.clone()
    };
    list.into_iter()
        .map(|c| match c {
            CourseArg::RmsM(rms_m) => {
                let course = RmsCourse {
                    base_length_m: base,
                    ..RmsCourse::new(rms_m).map_err(|e| anyhow!("--courses: {e}"))?
                };
                course
                    .check()
                    .map_err(|e| anyhow!("--base-length-m: {e}"))?;
                Ok(CourseRun {
                    label: format!("{:.3} in RMS", rms_m / M_PER_IN),
                    rms_m,
                    course: Course::Rms(course),
                })
            }
            CourseArg::Csv(path) => {
                let profile = loading::measured_profile(&path)?;
                let m = MeasuredCourse::new(path.display().to_string(), profile);
                let rms_m = m.rms_m(base).ok_or_else(|| {
                    anyhow!(
                        "{}: too short for its detrended RMS over {base} m",
                        path.display()
                    )
                })?;
                Ok(CourseRun {
                    label: format!("{} ({:.2} in RMS)", path.display(), rms_m / M_PER_IN),
                    rms_m,
                    course: Course::Measured(m),
                })
            }
        })
        .collect()
}

/// Runs `jobs` on `threads` workers; results in job order, so the output does not depend on
/// the scheduling.
fn run_parallel<T: Send>(
    jobs: Vec<Box<dyn Fn() -> Result<T> + Send + Sync + '_>>,
    threads: usize,
) -> Result<Vec<T>> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<T>>>> =
        Mutex::new((0..jobs.len()).map(|_| None).collect());
    std::thread::scope(|s| {
        for _ in 0..threads.max(1).min(jobs.len()) {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(job) = jobs.get(i) else { break };
                    let r = job();
                    results.lock().expect("no worker panics holding the lock")[i] = Some(r);
                }
            });
        }
    });
    results
        .into_inner()
        .expect("workers finished")
        .into_iter()
        .map(|r| r.expect("every job ran"))
        .collect()
}

fn speed_value(l: &Limit) -> Value {
    l.speed_kmh.map_or(Value::Null, |v| json!(v))
}

fn status_name(s: LimitStatus) -> &'static str {
    match s {
        LimitStatus::Reached => "reached",
        LimitStatus::NotReached => "not reached up to v_max",
        LimitStatus::ExceededAtMinimum => "exceeded at v_min",
    }
}

fn csv_speed(l: &Limit) -> String {
    l.speed_kmh.map_or(String::new(), |v| format!("{v:.3}"))
}

pub fn run(a: Args) -> Result<()> {
    let search = LimitSearch {
        v_min_kmh: a.v_min_kmh,
        v_max_kmh: a.v_max_kmh,
        scan_step_kmh: a.scan_step_kmh,
        tolerance_kmh: a.tolerance_kmh,
    };
    search.check().map_err(|e| match e {
        MobilityError::InvalidParameter { field, reason } => {
            anyhow!("--{}: {reason}", field.replace('_', "-"))
        }
        e => anyhow!("{e}"),
    })?;
    if a.seeds == 0 {
        return Err(anyhow!("--seeds: must be at least 1"));
    }
    let ap = AbsorbedPowerParameters {
        seeds: (1..=a.seeds).collect(),
        statistics_s: positive("--statistics-s", a.statistics_s)?,
        ..AbsorbedPowerParameters::default()
    };
    let phase = if a.zero_phase {
        FilterPhase::ZeroPhase
    } else {
        FilterPhase::Causal
    };
    let courses = courses(&a)?;
    let heights_m: Vec<f64> = if a.obstacles.is_empty() {
        DEFAULT_OBSTACLES_IN.iter().map(|h| h * M_PER_IN).collect()
    } else {
        a.obstacles.clone()
    };
    let paths: Vec<PathBuf> = if a.vehicles.is_empty() {
        DEFAULT_VEHICLES.iter().map(PathBuf::from).collect()
    } else {
        a.vehicles.clone()
    };
    let vehicles: Vec<Entry> = paths
        .iter()
        .map(|p| {
            let (_, v) = loading::vehicle(p)?;
            let label = if v.name.is_empty() {
                stem(p)
            } else {
                v.name.clone()
            };
            Ok(Entry {
                label,
                path: p.clone(),
                vehicle: VehicleModel::new(loading::prepare(p, v)?, a.model.kind())
                    .map_err(|e| anyhow!("{}: {e}", p.display()))?,
            })
        })
        .collect::<Result<_>>()?;
    let threads = match a.threads {
        Some(0) => return Err(anyhow!("--threads: must be at least 1")),
        Some(n) => n,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let bar = crate::progress::counter(
        (vehicles.len() * (courses.len() + heights_m.len())) as u64,
        "searches",
    );
    let finished = |line: String| match &bar {
        Some(b) => {
            b.println(line);
            b.inc(1);
        }
        None => eprintln!("{line}"),
    };

    let mut jobs: Vec<Box<dyn Fn() -> Result<Outcome> + Send + Sync + '_>> = Vec::new();
    for v in &vehicles {
        for c in &courses {
            let (ap, search, finished) = (&ap, &search, &finished);
            jobs.push(Box::new(move || {
                let limit = ap
                    .limit(&v.vehicle, &c.course, search)
                    .with_context(|| format!("{}: 6 W search on {}", v.path.display(), c.label))?;
                finished(format!(
                    "  {}: {}: 6 W {}",
                    v.label,
                    c.label,
                    describe(&limit)
                ));
                Ok(Outcome { limit, shock: None })
            }));
        }
        for &h in &heights_m {
            let (search, finished) = (&search, &finished);
            jobs.push(Box::new(move || {
                let crossing = ObstacleCrossing {
                    phase,
                    ..ObstacleCrossing::new(ObstacleShape::HalfRound { height_m: h })
                };
                let what = || {
                    format!(
                        "{}: 2.5 g search over a {:.2} in half-round",
                        v.path.display(),
                        h / M_PER_IN
                    )
                };
                let limit = crossing.limit(&v.vehicle, search).with_context(what)?;
                let at = match limit.status {
                    LimitStatus::Reached => limit.speed_kmh.unwrap_or(search.v_max_kmh),
                    LimitStatus::NotReached => search.v_max_kmh,
                    LimitStatus::ExceededAtMinimum => search.v_min_kmh,
                };
                let shock = crossing.cross(&v.vehicle, at).with_context(what)?;
                finished(format!(
                    "  {}: {:.2} in half-round: 2.5 g {}",
                    v.label,
                    h / M_PER_IN,
                    describe(&limit)
                ));
                Ok(Outcome {
                    limit,
                    shock: Some((at, shock)),
                })
            }));
        }
    }
    eprintln!(
        "ride-limit: {} vehicle(s) x ({} courses + {} half-rounds) on {threads} thread(s)",
        vehicles.len(),
        courses.len(),
        heights_m.len()
    );
    let outcomes = run_parallel(jobs, threads);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    let outcomes = outcomes?;
    let per_vehicle = courses.len() + heights_m.len();

    let mut ap_json = Vec::new();
    let mut ob_json = Vec::new();
    let mut ap_csv = String::from("vehicle,course,rms_in,speed_kmh,status,runs\n");
    let mut ob_csv = String::from(
        "vehicle,height_in,speed_kmh,status,metrics_at_kmh,peak_driver_acc_g,peak_filtered_driver_acc_g,\
         peak_pitch_acc_rad_s2,peak_roll_acc_rad_s2,peak_pad_load_n,bump_stop_contact,lift_off\n",
    );
    for (vi, v) in vehicles.iter().enumerate() {
        let mine = &outcomes[vi * per_vehicle..(vi + 1) * per_vehicle];
        for (c, o) in courses.iter().zip(mine) {
            let rms_in = c.rms_m / M_PER_IN;
            ap_json.push(
                json!({ "vehicle": v.label, "course": c.label, "rms_in": rms_in,
                "speed_kmh": speed_value(&o.limit), "status": status_name(o.limit.status),
                "evaluations": o.limit.evaluations }),
            );
            ap_csv += &format!(
                "{},{},{rms_in:.4},{},{},{}\n",
                csv_field(&v.label),
                csv_field(&c.label),
                csv_speed(&o.limit),
                status_name(o.limit.status),
                o.limit.evaluations.len()
            );
        }
        for (&h, o) in heights_m.iter().zip(&mine[courses.len()..]) {
            let height_in = h / M_PER_IN;
            let (at, shock) = o
                .shock
                .as_ref()
                .expect("obstacle jobs carry their shock metrics");
            ob_json.push(json!({ "vehicle": v.label, "height_in": height_in, "speed_kmh": speed_value(&o.limit),
                "status": status_name(o.limit.status), "shock_at_kmh": at, "shock": shock,
                "evaluations": o.limit.evaluations }));
            let metrics = shock.as_ref().map_or(",,,,,,".to_string(), |m| {
                format!(
                    "{:.4},{:.4},{:.4},{:.4},{:.0},{},{}",
                    m.peak_driver_acc_g,
                    m.peak_filtered_driver_acc_g,
                    m.peak_pitch_acc_rad_s2,
                    m.peak_roll_acc_rad_s2,
                    m.peak_pad_load_n,
                    m.bump_stop_contact,
                    m.lift_off
                )
            });
            ob_csv += &format!(
                "{},{height_in:.4},{},{},{at:.3},{metrics}\n",
                csv_field(&v.label),
                csv_speed(&o.limit),
                status_name(o.limit.status)
            );
        }
    }

    let out = OutputDir::create(&a.out)?;
    write_atomic(&out.join("absorbed-power-limit.csv"), ap_csv.as_bytes())?;
    write_atomic(&out.join("obstacle-limit.csv"), ob_csv.as_bytes())?;
    let report = json!({
        "absorbed_power_limit": ap_json,
        "obstacle_limit": ob_json,
        "settings": {
            "threshold_w": ap.threshold_w, "threshold_g": trackride_mobility::TWO_AND_A_HALF_G,
            "seeds": ap.seeds, "statistics_s": ap.statistics_s, "base_length_m": a.base_length_m,
            "v_min_kmh": search.v_min_kmh, "v_max_kmh": search.v_max_kmh,
            "scan_step_kmh": search.scan_step_kmh, "tolerance_kmh": search.tolerance_kmh,
            "low_pass": { "corner_hz": trackride_mobility::lowpass::SHOCK_CORNER_HZ, "poles": 4,
                          "phase": if a.zero_phase { "zero-phase" } else { "causal" } },
            "vehicles": vehicles.iter().map(|v| json!({ "label": v.label, "file": v.path.display().to_string() })).collect::<Vec<_>>(),
        },
    });
    let text = serde_json::to_string_pretty(&report)?;
    write_atomic(&out.join("ride-limit.json"), text.as_bytes())?;

    let charts = [
        (
            "absorbed-power-limit.png",
            "Ride-limited speed: 6 W absorbed power at the driver",
            "Course roughness, RMS (in)",
            courses
                .iter()
                .map(|c| c.rms_m / M_PER_IN)
                .collect::<Vec<_>>(),
            0,
        ),
        (
            "obstacle-limit.png",
            "Obstacle-limited speed: 2.5 g peak at the driver (30 Hz low-pass)",
            "Half-round height (in)",
            heights_m.iter().map(|h| h / M_PER_IN).collect(),
            courses.len(),
        ),
    ];
    let mut notes = Vec::new();
    for (file, title, x_label, x, offset) in &charts {
        let ys: Vec<Vec<f64>> = (0..vehicles.len())
            .map(|vi| {
                (0..x.len())
                    .map(|i| {
                        outcomes[vi * per_vehicle + offset + i]
                            .limit
                            .speed_kmh
                            .unwrap_or(f64::NAN)
                    })
                    .collect()
            })
            .collect();
        let series: Vec<Series> = vehicles
            .iter()
            .zip(&ys)
            .filter(|(_, y)| y.iter().any(|v| v.is_finite()))
            .map(|(v, y)| Series {
                label: &v.label,
                x,
                y,
            })
            .collect();
        if series.is_empty() {
            notes.push(format!("{file}: no limit reached, chart not drawn"));
            continue;
        }
        xy_chart(
            &out.join(file),
            title,
            x_label,
            "Speed (km/h)",
            &series,
            false,
            false,
        )?;
    }
    out.keep();

    if a.json {
        println!("{text}");
        return Ok(());
    }
    for (vi, v) in vehicles.iter().enumerate() {
        let mine = &outcomes[vi * per_vehicle..(vi + 1) * per_vehicle];
        println!("{} ({})", v.label, v.path.display());
        println!(
            "  6 W absorbed power ({} seed(s), {} s each):",
            ap.seeds.len(),
            ap.statistics_s
        );
        for (c, o) in courses.iter().zip(mine) {
            println!("    {:<28} {}", c.label, describe(&o.limit));
        }
        println!(
            "  2.5 g peak over a half-round (4-pole 30 Hz low-pass, {}):",
            if a.zero_phase { "zero-phase" } else { "causal" }
        );
        for (&h, o) in heights_m.iter().zip(&mine[courses.len()..]) {
            let extra = match &o.shock {
                Some((at, Some(m))) => format!(
                    "  [at {at:.1} km/h: raw peak {:.2} g, pad load {:.0} kN{}{}]",
                    m.peak_driver_acc_g,
                    m.peak_pad_load_n / 1e3,
                    if m.bump_stop_contact {
                        ", bump stop"
                    } else {
                        ""
                    },
                    if m.lift_off { ", lift-off" } else { "" }
                ),
                Some((at, None)) => {
                    format!("  [at {at:.1} km/h the vehicle does not survive the crossing]")
                }
                None => String::new(),
            };
            println!(
                "    {:<28} {}{extra}",
                format!("{:.2} in", h / M_PER_IN),
                describe(&o.limit)
            );
        }
    }
    for n in notes {
        println!("note: {n}");
    }
    println!(
        "wrote {}/{{absorbed-power-limit,obstacle-limit}}.{{csv,png}} and ride-limit.json",
        a.out.display()
    );
    Ok(())
}

fn describe(l: &Limit) -> String {
    match (l.status, l.speed_kmh) {
        (LimitStatus::Reached, Some(v)) => format!("{v:.1} km/h"),
        (s, _) => status_name(s).to_string(),
    }
}

fn stem(p: &Path) -> String {
    p.file_stem().map_or_else(
        || p.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

/// Quotes a CSV field that holds a comma or a quote.
fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_take_inches_by_default_and_millimetres_on_request() {
        assert_eq!(parse_length_m("2").unwrap(), 2.0 * M_PER_IN);
        assert_eq!(parse_length_m("1.5in").unwrap(), 1.5 * M_PER_IN);
        assert!((parse_length_m("38mm").unwrap() - 0.038).abs() < 1e-15);
        assert_eq!(parse_length_m("0.2m").unwrap(), 0.2);
        assert!(parse_length_m("abc").is_err());
        assert!(parse_length_m("-1in").is_err());
        assert!(parse_course("0").is_err());
        assert!(matches!(parse_course("belgian.CSV"), Ok(CourseArg::Csv(_))));
    }
}
