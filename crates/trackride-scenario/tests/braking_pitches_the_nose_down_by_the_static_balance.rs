//! Braking from steady speed on flat ground (MODEL.md §11): the braking force acts at the
//! ground and the inertia at the centre of mass, so the pitch balance gains M_tot h_cg a_x.
//! Under a constant deceleration the hull settles, once the pitch oscillation has decayed, at
//! the static balance of that moment against the suspension's pitch stiffness, which the
//! linearisation gives: K q = -M_tot h_cg a_x e_θ with the arms and bounce free to settle.
//! Where the suspension is linear (a gentle 0.3 m/s², 0.2-0.4° of pitch) the non-linear run
//! must reach it within 2 %, on the MODEL.md-default and the calibrated tank; nose down
//! (θ > 0) while braking, at any deceleration; twice as far with twice the CG height. At the
//! 3 m/s² of `examples/paper-braking.toml` the pitch is ten times larger and the gas springs
//! and stops are far from linear (docs/COSIM.md gives the measured departure).

mod common;

use common::example;
use nalgebra::DVector;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Excitation, Formulation, Observer, Sample, StationRecords};
use trackride_linear::{LinearisationParameters, linearise};
use trackride_scenario::{ScenarioRun, ScenarioSpec};

const BRAKE_FROM_S: f64 = 2.0;
const DURATION_S: f64 = 9.0;
const V0_KMH: f64 = 40.0;

/// (t, pitch) of every sample.
#[derive(Default)]
struct Pitch(Vec<(f64, f64)>);

impl Observer for Pitch {
    fn observe(&mut self, s: &Sample<'_>) {
        self.0.push((s.t_s, s.state[1]));
    }
}

/// When braking at `decel` from 40 km/h ends: at the stop, or at the end of the run.
fn brake_until_s(decel: f64) -> f64 {
    (BRAKE_FROM_S + V0_KMH / 3.6 / decel).min(DURATION_S - 0.5)
}

/// 40 km/h, then braking at `decel` m/s² from 2 s, on flat ground, the vehicle in `file`
/// with its CG at `h_cg_m`.
fn braking_run(file: &str, h_cg_m: f64, decel: f64) -> (ScenarioRun, Pitch) {
    let until = brake_until_s(decel);
    let v_end = (V0_KMH - (until - BRAKE_FROM_S) * decel * 3.6).max(0.0);
    let text = format!(
        "vehicle = \"{file}\"\nduration_s = {DURATION_S}\n\
         [speed]\nprofile = [[0.0, {V0_KMH}], [{BRAKE_FROM_S}, {V0_KMH}], [{until}, {v_end}], \
         [{DURATION_S}, {v_end}]]\n\
         [terrain]\nkind = \"flat\"\nramp_m = 0.0\n\
         [integrator]\nmethod = \"dopri5\"\nrtol = 1e-7\natol = 1e-9\n"
    );
    let scenario = toml::from_str::<ScenarioSpec>(&text)
        .unwrap()
        .validate()
        .unwrap();
    let mut vehicle: VehicleSpec = example(file);
    vehicle.hull.h_cg_m = h_cg_m;
    let run = ScenarioRun::new(scenario, vehicle.validate().unwrap(), None).unwrap();
    let mut pitch = Pitch::default();
    run.run(&mut pitch).unwrap();
    (run, pitch)
}

/// The static pitch of the linear model under a_x: K' q + g a_x = 0, with K' = ∂q̈/∂q from the
/// linearisation and g = ∂q̈/∂a_x, the response at rest to the pitch load M_tot h_cg a_x
/// (exact in a_x: the load enters the pitch balance linearly).
fn linear_static_pitch(f: &dyn Formulation, a_x: f64) -> f64 {
    let lin = linearise(f, &LinearisationParameters::default()).unwrap();
    let layout = f.layout();
    let (n, dof) = (layout.count(), layout.dof());
    let at = |a: f64| {
        let (y, road) = (vec![0.0; 2 * dof], vec![0.0; n]);
        let mut input = Excitation::road(&road);
        input.longitudinal_acc_m_s2 = a;
        let mut qdd = vec![0.0; dof];
        f.accelerations(&y, &input, &mut qdd, &mut StationRecords::new(n))
            .unwrap();
        DVector::from_vec(qdd)
    };
    let g = (at(1.0) - at(-1.0)) / 2.0;
    let q = -lin
        .stiffness_block()
        .lu()
        .solve(&(g * a_x))
        .expect("a stiff suspension");
    q[1]
}

/// The mean pitch over the last 0.5 s of braking, rad.
fn settled_pitch(p: &Pitch, decel: f64) -> f64 {
    let until = brake_until_s(decel);
    let window: Vec<f64> =
        p.0.iter()
            .filter(|(t, _)| *t >= until - 0.6 && *t <= until - 0.1)
            .map(|(_, th)| *th)
            .collect();
    window.iter().sum::<f64>() / window.len() as f64
}

#[test]
fn gentle_braking_settles_at_the_linear_static_pitch_nose_down() {
    let decel = 0.3;
    for file in ["paper-vehicle-a.toml", "paper-calibrated-a.toml"] {
        let (run, pitch) = braking_run(file, 1.2, decel);
        let v = &run.prepared().vehicle;
        let load_n_m = v.total_mass_kg() * v.hull.h_cg_m * decel;
        let expected = linear_static_pitch(run.formulation(), -decel);
        let stiffness = load_n_m / expected;
        let got = settled_pitch(&pitch, decel);
        assert!(
            expected > 0.0,
            "{file}: braking pitches the nose down: {expected}"
        );
        assert!(
            (got - expected).abs() <= 0.02 * expected,
            "{file}: steady pitch {got:.6} rad against M_tot h_cg |a_x| / k_θ = \
             {load_n_m:.0} N m / {stiffness:.4e} N m/rad = {expected:.6} rad"
        );
        // at speed, before braking, the hull rests level
        let before = pitch
            .0
            .iter()
            .find(|(t, _)| *t >= BRAKE_FROM_S - 0.01)
            .unwrap()
            .1;
        assert!(before.abs() < 1e-6 * expected, "{file}: {before}");
    }
}

#[test]
fn hard_braking_pitches_the_nose_down_and_the_hull_rocks_back_at_the_stop() {
    let decel = 3.0;
    let (_, pitch) = braking_run("paper-calibrated-a.toml", 1.2, decel);
    let until = brake_until_s(decel);
    let settled = settled_pitch(&pitch, decel);
    assert!(settled > 0.01, "nose down: {settled}");
    let while_braking = pitch
        .0
        .iter()
        .filter(|(t, _)| *t > BRAKE_FROM_S && *t < until);
    assert!(while_braking.clone().all(|p| p.1 >= 0.0));
    let peak = while_braking.map(|p| p.1).fold(f64::MIN, f64::max);
    assert!(
        peak > settled,
        "the overshoot of a step in a_x: {peak} vs {settled}"
    );
    let after = pitch.0.iter().filter(|(t, _)| *t > until);
    let least = after.map(|p| p.1).fold(f64::MAX, f64::min);
    assert!(least < 0.5 * settled, "{least} vs {settled}");
}

#[test]
fn the_pitch_load_grows_with_the_cg_height() {
    let decel = 0.3;
    let (_, low) = braking_run("paper-vehicle-a.toml", 0.6, decel);
    let (_, high) = braking_run("paper-vehicle-a.toml", 1.2, decel);
    let ratio = settled_pitch(&high, decel) / settled_pitch(&low, decel);
    assert!((ratio - 2.0).abs() < 0.02, "{ratio}");
}
