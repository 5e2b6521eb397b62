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
