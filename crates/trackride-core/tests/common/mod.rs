//! Shared set-up for the integration tests: the paper's vehicle, terrains from TOML snippets,
//! runs that record every sample.
#![allow(dead_code)]

use trackride_core::integrate::{AdaptiveMethod, AdaptiveParameters};
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{IntegratorChoice, Prepared, Recorder, RunParameters, Summary};
use trackride_terrain::{Profile, TerrainSpec};

pub const SPEED_M_S: f64 = 35.0 / 3.6;

pub fn prepared(spec: VehicleSpec) -> Prepared {
    Prepared::new(spec.validate().expect("valid vehicle")).expect("static equilibrium")
}

/// A terrain from the body of a `[terrain]` table.
pub fn terrain(toml_body: &str, length_m: f64) -> Profile {
    let spec: TerrainSpec = toml::from_str(toml_body).expect("terrain TOML");
    spec.validate()
        .expect("valid terrain")
        .build(length_m, None)
        .expect("terrain")
        .enveloped
}

/// A class-E-level road (G_d(n0) = 4096e-6 m³, cut-on 0.01 cycles/m): a rough but drivable
/// course on which the paper's tank stays on the ground.
pub const MODERATE_ROAD: &str = "gd_n0_m3 = 4096e-6\nn00_cycles_per_m = 0.01\n";

pub fn params(duration_s: f64, integrator: IntegratorChoice) -> RunParameters {
    RunParameters {
        speed_m_s: SPEED_M_S,
        duration_s,
        output_rate_hz: 500.0,
        integrator,
    }
}

/// The default integrator of a run (the scenario files').
pub fn default_integrator() -> IntegratorChoice {
    IntegratorChoice::run_default()
}

/// The same adaptive method with both tolerances tenfold tighter than `i`'s; RK4 at half
/// the step.
pub fn tighter(i: IntegratorChoice) -> IntegratorChoice {
    match i {
        IntegratorChoice::Adaptive { method, parameters } => IntegratorChoice::Adaptive {
            method,
            parameters: parameters.tightened(10.0),
        },
        IntegratorChoice::Rk4 { step_s } => IntegratorChoice::Rk4 {
            step_s: step_s / 2.0,
        },
    }
}

/// `method` at rtol = atol = `rtol`, steps of at most 2 ms.
pub fn adaptive(method: AdaptiveMethod, rtol: f64) -> IntegratorChoice {
    IntegratorChoice::Adaptive {
        method,
        parameters: AdaptiveParameters {
            rtol,
            atol: rtol,
            max_step_s: 0.002,
            min_step_s: 1e-12,
            event_step_s: f64::INFINITY,
        },
    }
}

pub fn dopri(rtol: f64) -> IntegratorChoice {
    adaptive(AdaptiveMethod::Dopri5, rtol)
}

/// The default method (`default_integrator`'s) at rtol = atol = `rtol`, steps ≤ 2 ms.
pub fn default_method(rtol: f64) -> IntegratorChoice {
    match default_integrator() {
        IntegratorChoice::Adaptive { method, .. } => adaptive(method, rtol),
        IntegratorChoice::Rk4 { .. } => panic!("the default integrator is adaptive"),
    }
}

pub fn run(p: &Prepared, profile: &Profile, params: &RunParameters) -> (Summary, Recorder) {
    let mut rec = Recorder::default();
    let from = p.statistics_start_s(20.0, params.speed_m_s);
    let (summary, _, _) = p
        .run_summary(profile, params, from, &mut rec)
        .expect("simulation");
    (summary, rec)
}

/// The four Table-2 RMS values and the bounce RMS.
pub fn rms_values(s: &Summary) -> [(&'static str, f64); 4] {
    [
        ("driver_acc_rms_g", s.driver_acc_rms_g),
        ("pitch_acc_rms", s.pitch_acc_rms),
        ("roll_acc_rms", s.roll_acc_rms),
        ("bounce_rms_m", s.bounce_rms_m),
    ]
}

/// A torsion-bar vehicle with `n` stations per side spaced evenly fore and aft of the CG
/// (front to rear), rotary dampers, the CG on the centre line: left/right symmetric. The bars'
/// free angle puts the static arm angles near 65°.
pub fn torsion_bar_vehicle(n: usize) -> VehicleSpec {
    use trackride_core::vehicle::{DamperKind, PerStation};
    let mut s = VehicleSpec::default();
    let length = 0.8 * (n - 1) as f64;
    let pivots: Vec<f64> = (0..n).map(|i| 0.5 + length - 0.8 * i as f64).collect();
    s.hull.mass_kg = 3000.0 * n as f64;
    s.hull.pitch_inertia_kg_m2 = 1.5e3 * (n * n) as f64;
    s.hull.roll_inertia_kg_m2 = 2.0e3 * n as f64;
    s.hull.cg_from_rear_m = 0.5 + length / 2.0 - 0.3 * 0.9;
    s.hull.track_width_m = 2.2;
    s.hull.cg_from_left_m = 1.1;
    s.stations.count = Some(n);
    s.stations.pivot_from_rear_m = PerStation::both_sides(pivots);
    s.stations.pivot_below_cg_m = PerStation::uniform(0.45);
    s.stations.arm_length_m = PerStation::uniform(0.3);
    s.stations.unsprung_mass_kg = PerStation::uniform(120.0);
    s.stations.pad_stiffness_n_per_m = PerStation::uniform(2.0e6);
    s.stations.rebound_angle_deg = PerStation::uniform(45.0);
    s.stations.bump_angle_deg = PerStation::uniform(95.0);
    s.suspension.kinematics = None;
    s.suspension.lever_arm_m = None;
    s.suspension.stop_stiffness_n_m_per_rad = PerStation::uniform(2.0e5);
    s.suspension
        .set_torsion_bars(PerStation::uniform(6.0e4), PerStation::uniform(50.0));
    s.damper.kind = PerStation::uniform(DamperKind::Rotary);
    s.damper.coefficient_n_s_per_m = None;
    s.damper.coefficient_n_m_s_per_rad = Some(PerStation::uniform(1500.0));
    s.driver.x_m = 1.0;
    s
}
