//! The control laws of MODEL.md §10 in the loop: semi-active laws held to the passive
//! coefficient give back the passive run; semi-active dampers only dissipate; a damper lag
//! that goes to zero converges to the instantaneous law; skyhook lowers the body-resonance
//! peak of the transmissibility, measured by driving a symmetric vehicle over sinusoidal
//! roads; and the default integrator settings are converged for the switching laws.

mod common;

use common::example;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Observer, Sample};
use trackride_scenario::{ModelKind, RunOutput, ScenarioRun, ScenarioSpec, SeriesLayout};

/// A scenario file's table with `edit` applied.
fn scenario_table(file: &str, edit: impl FnOnce(&mut toml::Table)) -> toml::Table {
    let mut t: toml::Table = example(file);
    edit(&mut t);
    t
}

/// A run of `scenario` (its vehicle read from the examples) on `model`.
fn prepare(scenario: toml::Table, vehicle: Option<VehicleSpec>, model: ModelKind) -> ScenarioRun {
    let spec: ScenarioSpec = scenario.try_into().unwrap();
    let mut sc = spec.validate().unwrap();
    sc.model = model;
    let vehicle = vehicle.unwrap_or_else(|| example(&sc.vehicle));
    ScenarioRun::new(sc, vehicle.validate().unwrap(), None).unwrap()
}

fn control(text: &str) -> toml::Value {
    toml::Value::Table(toml::from_str(text).unwrap())
}

/// Every column of every sample, by name.
struct Columns {
    layout: SeriesLayout,
    rows: Vec<f64>,
}

impl Columns {
    fn of(run: &ScenarioRun) -> Columns {
        Columns {
            layout: SeriesLayout::with_control(
                &run.prepared().vehicle,
                run.vehicle.controller.as_ref(),
            ),
            rows: Vec::new(),
        }
    }

    fn column(&self, name: &str) -> Vec<f64> {
        let j = self
            .layout
            .names()
            .iter()
            .position(|n| n == name)
            .unwrap_or_else(|| panic!("no column {name}"));
        self.rows.chunks(self.layout.len()).map(|r| r[j]).collect()
    }

    fn columns_starting(&self, prefix: &str) -> Vec<Vec<f64>> {
        self.layout
            .names()
            .iter()
            .filter(|n| n.starts_with(prefix))
            .map(|n| self.column(n))
            .collect()
    }
}

impl Observer for Columns {
    fn observe(&mut self, s: &Sample<'_>) {
        self.layout.push_row(s, &mut self.rows);
    }
}

/// The Table-2 RMS values and the bounce RMS of a run.
fn rms_values(out: &RunOutput) -> [(&'static str, f64); 4] {
    let s = &out.summary;
    [
        ("driver_acc_rms_g", s.driver_acc_rms_g),
        ("pitch_acc_rms", s.pitch_acc_rms),
        ("roll_acc_rms", s.roll_acc_rms),
        ("bounce_rms_m", s.bounce_rms_m),
    ]
}

fn largest_relative_difference(a: &RunOutput, b: &RunOutput) -> f64 {
    rms_values(a)
        .iter()
        .zip(rms_values(b))
        .map(|((_, x), (_, y))| ((x - y) / y).abs())
        .fold(0.0, f64::max)
}

/// The calibrated case A, shortened, with `control` (None: passive).
fn paper_case(control_table: Option<toml::Value>, duration_s: f64) -> toml::Table {
    scenario_table("paper-calibrated-case-a.toml", |t| {
        t.insert("duration_s".into(), toml::Value::Float(duration_s));
        if let Some(c) = control_table {
            t.insert("control".into(), c);
        }
    })
}

/// `t` integrated by RK4 at a fixed `step_s`: the same steps whatever the controller does, so
/// two runs of the same equations agree to rounding.
fn fixed_step(mut t: toml::Table, step_s: f64) -> toml::Table {
    t.insert(
        "integrator".into(),
        control(&format!("method = \"rk4\"\nstep_s = {step_s}")),
    );
    t
}

/// With c_min = c_max = the unit's vertical-equivalent coefficient c (L0/L)² (lever
/// kinematics: constant), every semi-active law commands exactly the passive damper, read at
/// every evaluation or sampled (on the same fixed steps: an adaptive integrator's steps, and
/// with them its errors, follow the controller's updates).
#[test]
fn semi_active_laws_held_to_the_passive_coefficient_give_the_passive_run() {
    for model in [ModelKind::Paper, ModelKind::Multibody] {
        let passive = prepare(fixed_step(paper_case(None, 12.0), 5e-4), None, model);
        let p = passive.prepared();
        let station = &p.vehicle.stations[0];
        let gamma = p.statics.stations[0].arm_angle_rad;
        let c = station
            .damper
            .vertical_coefficient_n_s_per_m(gamma, 1.0, station.arm_length_m);
        // the same at another angle and in rebound: a constant coefficient
        let c_other =
            station
                .damper
                .vertical_coefficient_n_s_per_m(gamma + 0.2, -1.0, station.arm_length_m);
        assert!(((c - c_other) / c).abs() < 1e-12, "{c} against {c_other}");
        let reference = passive.run(&mut trackride_core::Ignore).unwrap();
        for law in [
            "law = \"skyhook\"\nc_sky_n_s_per_m = 6e4",
            "law = \"groundhook\"\nc_ground_n_s_per_m = 3e4",
            "law = \"hybrid\"\nhybrid_sigma = 0.4\nc_sky_n_s_per_m = 6e4\nc_ground_n_s_per_m = 3e4",
            "law = \"on-off-skyhook\"",
            "law = \"on-off-skyhook\"\nupdate_rate_hz = 0.0",
        ] {
            let table = control(&format!(
                "{law}\nc_min_n_s_per_m = {c:e}\nc_max_n_s_per_m = {c:e}"
            ));
            let run = prepare(fixed_step(paper_case(Some(table), 12.0), 5e-4), None, model);
            assert!(run.vehicle.controller.is_some());
            let mut columns = Columns::of(&run);
            let out = run.run(&mut columns).unwrap();
            for d in columns.columns_starting("damping_") {
                assert!(d.iter().all(|x| *x == c), "{law}: the applied coefficient");
            }
            let diff = largest_relative_difference(&out, &reference);
            println!("{model:?} {law:?}: largest RMS difference {diff:.2e}");
            assert!(
                diff < 1e-6,
                "{model:?} {law}: {diff:e} from the passive run"
            );
        }
    }
}

/// Semi-active dampers never add energy: the power every damper takes out is ≥ 0 at every
/// sample, with and without a lag, on the paper tank and on the M113's rotary dampers.
#[test]
fn semi_active_dampers_never_add_energy() {
    let sky =
        "law = \"skyhook\"\nc_sky_n_s_per_m = 8e4\nc_min_n_s_per_m = 2e3\nc_max_n_s_per_m = 9e4";
    let onoff = "law = \"on-off-skyhook\"\nc_min_n_s_per_m = 2e3\nc_max_n_s_per_m = 9e4";
    let hybrid = "law = \"hybrid\"\nhybrid_sigma = 0.5\nc_sky_n_s_per_m = 8e4\nc_ground_n_s_per_m = 4e4\nc_min_n_s_per_m = 0.0\nc_max_n_s_per_m = 9e4";
    for (file, law, lag) in [
        ("paper-calibrated-case-a.toml", sky, 0.0),
        ("paper-calibrated-case-a.toml", onoff, 0.005),
        ("paper-calibrated-case-a.toml", hybrid, 0.0),
        ("m113-case.toml", sky, 0.0),
        ("m113-case.toml", onoff, 0.005),
    ] {
        let table = control(&format!("{law}\nlag_s = {lag}"));
        let scenario = scenario_table(file, |t| {
            t.insert("duration_s".into(), toml::Value::Float(12.0));
            t.insert("control".into(), table);
        });
        let run = prepare(scenario, None, ModelKind::Paper);
        let mut columns = Columns::of(&run);
        run.run(&mut columns).unwrap();
        let powers = columns.columns_starting("damper_power_");
        assert!(!powers.is_empty());
        let mut dissipated = 0.0;
        for p in &powers {
            let least = p.iter().copied().fold(f64::INFINITY, f64::min);
            assert!(
                least >= 0.0,
                "{file} {law} lag {lag}: damper power {least} W"
            );
            dissipated += p.iter().sum::<f64>();
        }
        assert!(dissipated > 0.0, "{file} {law}: the dampers work");
        for d in columns.columns_starting("damping_") {
            assert!(
                d.iter()
                    .all(|x| (2e3..=9e4).contains(x) || (law == hybrid && *x >= 0.0)),
                "{file} {law}: the coefficient leaves its bounds"
            );
        }
    }
}

/// As the damper's lag τ goes to zero the run converges to the instantaneous law: the
/// difference in the Table-2 RMS values shrinks with τ and is small at τ = 0.1 ms.
#[test]
fn a_vanishing_lag_converges_to_the_instantaneous_law() {
    const SPEED_KMH: f64 = 15.0;
    let law =
        "law = \"skyhook\"\nc_sky_n_s_per_m = 6e4\nc_min_n_s_per_m = 1e4\nc_max_n_s_per_m = 8e4";
    let run = |lag: f64| {
        let table = control(&format!("{law}\nlag_s = {lag}"));
        let mut t = paper_case(Some(table), 12.0);
        t.insert("speed_kmh".into(), toml::Value::Float(SPEED_KMH));
        prepare(t, None, ModelKind::Paper)
            .run(&mut trackride_core::Ignore)
            .unwrap()
    };
    let instant = run(0.0);
    let lifted: f64 = instant
        .summary
        .stations
        .iter()
        .map(|s| s.lift_off_share)
        .fold(0.0, f64::max);
    println!("largest lift-off share {lifted:.3}");
    let diffs: Vec<f64> = [1e-2, 1e-3, 1e-4]
        .iter()
        .map(|&lag| largest_relative_difference(&run(lag), &instant))
        .collect();
    println!("lag 10 ms, 1 ms, 0.1 ms: largest RMS difference {diffs:?}");
    // first order in τ: each tenfold shorter lag takes the run at least three times closer
    assert!(
        diffs[1] < diffs[0] / 3.0 && diffs[2] < diffs[1] / 3.0,
        "no convergence: {diffs:?}"
    );
    assert!(diffs[2] < 5e-3, "{diffs:?}");
}

/// A vehicle symmetric about its CG with two stations a side, its wheels `spacing_m` apart:
/// on a road of that wavelength both axles move in phase, so the hull only bounces (a
/// quarter-vehicle in effect). Torsion bars and rotary dampers after the M113's.
fn symmetric_vehicle(spacing_m: f64) -> VehicleSpec {
    let mut v: toml::Table = example("m113-vehicle.toml");
    let cg = 1.944;
    // the wheel centre trails its pivot by L sin γ at the static angle (about 65°)
    let arm_m = v["stations"]["arm_length_m"].as_float().unwrap();
    let trail = arm_m * 65f64.to_radians().sin();
    let front = cg + spacing_m / 2.0 + trail;
    let rear = cg - spacing_m / 2.0 + trail;
    let stations = v["stations"].as_table_mut().unwrap();
    stations.insert("count".into(), toml::Value::Integer(2));
    stations.insert(
        "pivot_from_rear_m".into(),
        toml::Value::Array(vec![front.into(), rear.into()]),
    );
    let hull = v["hull"].as_table_mut().unwrap();
    hull.insert("mass_kg".into(), toml::Value::Float(3000.0));
    hull.insert("pitch_inertia_kg_m2".into(), toml::Value::Float(4000.0));
    hull.insert("roll_inertia_kg_m2".into(), toml::Value::Float(3000.0));
    let driver = v["driver"].as_table_mut().unwrap();
    driver.insert("x_m".into(), toml::Value::Float(0.0));
    driver.insert("y_m".into(), toml::Value::Float(0.0));
    let spec: VehicleSpec = v.try_into().unwrap();
    spec
}

/// Bounce amplitude over road amplitude at `frequency_hz`, in steady state over a washboard
/// of wavelength `spacing_m` under both tracks.
fn transmissibility(control_table: Option<&str>, spacing_m: f64, frequency_hz: f64) -> f64 {
    let speed_m_s = frequency_hz * spacing_m;
    let cycles = 40u32;
    let at_m = 5.0;
    let scenario = scenario_table("m113-case.toml", |t| {
        t.insert("speed_kmh".into(), toml::Value::Float(speed_m_s * 3.6));
        let length = at_m + f64::from(cycles) * spacing_m;
        t.insert("duration_s".into(), toml::Value::Float(length / speed_m_s));
        t.insert(
            "terrain".into(),
            toml::Value::Table(
                toml::from_str(&format!(
                    "kind = \"flat\"\nramp_m = 0.0\nspacing_m = 0.02\n[envelope]\nkind = \"none\"\n\
                     [[obstacles]]\nkind = \"washboard\"\nat_m = {at_m}\namplitude_m = 0.005\n\
                     wavelength_m = {spacing_m}\ncycles = {cycles}\ntracks = \"both\""
                ))
                .unwrap(),
            ),
        );
        t.insert(
            "output".into(),
            toml::Value::Table(toml::from_str("rate_hz = 400.0").unwrap()),
        );
        if let Some(c) = control_table {
            t.insert("control".into(), control(c));
        }
    });
    let run = prepare(
        scenario,
        Some(symmetric_vehicle(spacing_m)),
        ModelKind::Paper,
    );
    let mut columns = Columns::of(&run);
    run.run(&mut columns).unwrap();
    let t = columns.column("t");
    let bounce = columns.column("bounce");
    let road = columns.column("road_L2_m");
    // the last half of the time both axles are on the washboard: steady state
    let end = t.len();
    let from = t.iter().position(|x| *x > t[end - 1] * 0.55).unwrap();
    let span = |x: &[f64]| {
        let (lo, hi) = x
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), v| (a.min(*v), b.max(*v)));
        hi - lo
    };
    span(&bounce[from..]) / span(&road[from..])
}

/// Skyhook lowers the body-resonance peak against the passive damper (the published
/// pattern: Karnopp's sky damper adds damping to the body mode without stiffening the path
/// from the road). The frequency grid is placed about the bounce mode of the linear model.
#[test]
fn skyhook_lowers_the_body_resonance_peak_of_the_transmissibility() {
    let spacing_m = 2.0;
    // the modes of the multibody formulation (its linearisation is symmetric)
    let run = prepare(
        scenario_table("m113-case.toml", |_| {}),
        Some(symmetric_vehicle(spacing_m)),
        ModelKind::Multibody,
    );
    let lin = trackride_linear::linearise(
        run.formulation(),
        &trackride_linear::LinearisationParameters::default(),
    )
    .unwrap();
    let inertia = trackride_linear::ModalInertia::of_vehicle(
        &run.prepared().vehicle,
        &run.prepared().model.static_arm_angles(),
    );
    let modes = trackride_linear::modal_analysis(&lin, &inertia).unwrap();
    let bounce = modes
        .damped
        .iter()
        .find(|m| m.label.contains("bounce"))
        .expect("a bounce mode");
    let f_body = bounce.frequency_hz;
    // the passive damper, as a vertical-equivalent coefficient, bounds the semi-active one
    let p = run.prepared();
    let s = &p.vehicle.stations[0];
    let c_passive = s.damper.vertical_coefficient_n_s_per_m(
        p.statics.stations[0].arm_angle_rad,
        1.0,
        s.arm_length_m,
    );
    let sky = format!(
        "law = \"skyhook\"\nc_sky_n_s_per_m = {:e}\nc_min_n_s_per_m = {:e}\nc_max_n_s_per_m = {:e}",
        3.0 * c_passive,
        0.2 * c_passive,
        6.0 * c_passive
    );
    let grid: Vec<f64> = (0..9)
        .map(|i| f_body * (0.6 + 0.1 * f64::from(i)))
        .collect();
    let peak = |law: Option<&str>| {
        grid.iter()
            .map(|&f| transmissibility(law, spacing_m, f))
            .fold(0.0, f64::max)
    };
    let passive = peak(None);
    let skyhook = peak(Some(&sky));
    println!(
        "bounce mode {f_body:.2} Hz (ζ {:.3}): peak transmissibility passive {passive:.3}, skyhook {skyhook:.3}",
        bounce.damping_ratio
    );
    assert!(passive > 1.5, "the passive vehicle resonates: {passive}");
    assert!(
        skyhook < 0.8 * passive,
        "skyhook {skyhook} against passive {passive}"
    );
}

/// The default settings (no `[integrator]` table: Dormand–Prince at its default tolerance)
/// are converged for the switching laws on the calibrated case A: the controller's 1 kHz
/// sample-and-hold makes the equations smooth between its updates, and every Table-2 RMS value
/// is within 0.5 % of a reference run by RK4 at a twentieth of the update interval. (The gains
/// keep the wheels damped: a wheel damped much less than the paper's unit hops chaotically on
/// this road, passive or not, and no single run converges; docs/CONTROL.md.)
#[test]
fn the_default_settings_are_converged_for_switching_laws() {
    let laws = [
        "law = \"on-off-skyhook\"\nc_min_n_s_per_m = 1e4\nc_max_n_s_per_m = 6e4",
        "law = \"skyhook\"\nc_sky_n_s_per_m = 6e4\nc_min_n_s_per_m = 1e4\nc_max_n_s_per_m = 8e4",
        "law = \"groundhook\"\nc_ground_n_s_per_m = 4e4\nc_min_n_s_per_m = 5e3\nc_max_n_s_per_m = 8e4",
    ];
    for law in laws {
        let mut default = paper_case(Some(control(law)), 40.0);
        default.remove("integrator");
        let reference = fixed_step(paper_case(Some(control(law)), 40.0), 5e-5);
        let [default, reference] = [default, reference].map(|t| {
            prepare(t, None, ModelKind::Paper)
                .run(&mut trackride_core::Ignore)
                .unwrap()
        });
        for ((name, a), (_, b)) in rms_values(&default).iter().zip(rms_values(&reference)) {
            let d = ((a - b) / b).abs();
            println!("{law:?} {name}: {a:.5} against {b:.5} ({d:.2e})");
            assert!(d < 5e-3, "{law}: {name} is {d:e} from the reference");
        }
    }
}
