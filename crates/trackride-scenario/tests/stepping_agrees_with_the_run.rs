//! The step API (MODEL.md §11) against the run: the same scenario stepped from outside in
//! 1 ms and in 10 ms communication steps, fed the scenario's own speed at each step's end,
//! gives the run's time histories. The run's adaptive steps are free while the stepped ones
//! land on every communication point, so the two differ by the integration error (rtol 1e-3
//! and 5e-3 in the files). Measured: docs/COSIM.md; asserted here with a margin: the driver's
//! acceleration RMS over the statistics window within 0.5 %, every sample of it within 10 %
//! of its peak and of the pitch within 1 % of its peak (samples within a communication step
//! of an instant where a_x steps are left out: there the accelerations jump, the run reports
//! the side after the jump, a step the side before, and a step across the jump feeds its
//! mean a_x). Stepping is deterministic: the same steps give the same
//! bits.

mod common;

use common::{example, examples};
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Observer, Sample, StepInputs};
use trackride_scenario::{ScenarioRun, ScenarioSpec};

fn scenario_run(file: &str) -> ScenarioRun {
    scenario_run_with(file, "")
}

/// The scenario of `file` with `extra` TOML appended.
fn scenario_run_with(file: &str, extra: &str) -> ScenarioRun {
    let text = std::fs::read_to_string(examples().join(file)).unwrap() + extra;
    let scenario = toml::from_str::<ScenarioSpec>(&text)
        .unwrap()
        .validate()
        .unwrap();
    let vehicle: VehicleSpec = example(&scenario.vehicle);
    ScenarioRun::new(scenario, vehicle.validate().unwrap(), None).unwrap()
}

/// (t, driver acceleration, pitch) of every sample.
#[derive(Default)]
struct Record(Vec<(f64, f64, f64)>);

impl Observer for Record {
    fn observe(&mut self, s: &Sample<'_>) {
        self.0.push((s.t_s, s.driver_acc_m_s2, s.state[1]));
    }
}

/// The stepped run with communication step `h`: (t, driver acceleration, pitch) after each.
fn stepped(run: &ScenarioRun, h: f64) -> Vec<(f64, f64, f64)> {
    let mut sim = run.simulator().unwrap();
    let steps = (run.scenario.duration_s / h).round() as usize;
    let mut out = vec![(0.0, sim.outputs().driver_acc_m_s2, sim.outputs().pitch_rad)];
    for i in 0..steps {
        let t_end = (i + 1) as f64 * h;
        let inputs = StepInputs {
            speed_m_s: run.speed.speed_at(t_end),
            ground_m: None,
        };
        let o = sim.step(h, &inputs).unwrap();
        out.push((o.t_s, o.driver_acc_m_s2, o.pitch_rad));
    }
    out
}

fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt()
}

struct Agreement {
    rms_rel: f64,
    driver_max_over_rms: f64,
    pitch_max_over_peak: f64,
}

fn compare(run: &ScenarioRun, reference: &Record, h: f64) -> Agreement {
    let stepped = stepped(run, h);
    let rate = run.scenario.output_rate_hz;
    let from = run.statistics_from_s;
    let (mut a, mut b, mut worst_acc, mut worst_pitch) = (vec![], vec![], 0.0f64, 0.0f64);
    for (i, s) in stepped.iter().enumerate() {
        // the communication points that are output times of the run
        let j = i as f64 * h * rate;
        if (j - j.round()).abs() > 1e-6 {
            continue;
        }
        let r = reference.0[j.round() as usize];
        assert!((s.0 - r.0).abs() < 1e-9, "times {} and {}", s.0, r.0);
        // where a_x steps the accelerations jump: the run samples the new stretch there, a
        // step reports the one it has just taken (the two sides of the jump), and a step
        // across a jump between communication points averages a_x over the step
        let at_jump = run
            .speed
            .stretches()
            .iter()
            .any(|st| (st.start_s - r.0).abs() < h + 1e-9);
        if r.0 >= from && !at_jump {
            a.push(r.1);
            b.push(s.1);
            worst_acc = worst_acc.max((s.1 - r.1).abs());
            worst_pitch = worst_pitch.max((s.2 - r.2).abs());
        }
    }
    let peak_pitch = reference.0.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
    let peak_acc = a.iter().map(|v| v.abs()).fold(0.0, f64::max);
    Agreement {
        rms_rel: (rms(&b) - rms(&a)).abs() / rms(&a),
        driver_max_over_rms: worst_acc / peak_acc,
        pitch_max_over_peak: worst_pitch / peak_pitch,
    }
}

#[test]
fn stepping_in_1_ms_and_10_ms_gives_the_runs_time_histories() {
    for file in ["paper-calibrated-case-a.toml", "paper-braking.toml"] {
        let run = scenario_run(file);
        let mut reference = Record::default();
        run.integrate(&mut reference).unwrap();
        for h in [1e-3, 1e-2] {
            let g = compare(&run, &reference, h);
            eprintln!(
                "{file}, h = {h} s: driver RMS {:.3e} relative, worst driver sample {:.3e} of \
                 its peak, worst pitch {:.3e} of its peak",
                g.rms_rel, g.driver_max_over_rms, g.pitch_max_over_peak
            );
            assert!(g.rms_rel < 5e-3, "{file} {h}: {}", g.rms_rel);
            assert!(
                g.driver_max_over_rms < 0.1,
                "{file} {h}: {}",
                g.driver_max_over_rms
            );
            assert!(
                g.pitch_max_over_peak < 0.01,
                "{file} {h}: {}",
                g.pitch_max_over_peak
            );
        }
    }
}

/// A sampling controller (skyhook, 1 kHz) keeps its updates on the run's grid when stepped:
/// the stepped histories agree with the run as closely as the passive ones do (measured: RMS
/// 2.1e-3 at 1 ms, 2e-12 at 10 ms). c_min stays near the passive coefficient: with lightly
/// damped wheels (5e3 N s/m) case A is chaotic and a 1e-9 change moves the histories apart.
#[test]
fn a_controlled_vehicle_stepped_gives_the_runs_time_histories() {
    let control = "\n[control]\nlaw = \"skyhook\"\nc_sky_n_s_per_m = 60000.0\n\
                   c_min_n_s_per_m = 20000.0\nc_max_n_s_per_m = 60000.0\n";
    let run = scenario_run_with("paper-calibrated-case-a.toml", control);
    let mut reference = Record::default();
    run.integrate(&mut reference).unwrap();
    let passive = scenario_run("paper-calibrated-case-a.toml");
    let mut passive_reference = Record::default();
    passive.integrate(&mut passive_reference).unwrap();
    // the controller acts: the driver's history is not the passive one
    let moved = reference
        .0
        .iter()
        .zip(&passive_reference.0)
        .any(|(c, p)| (c.1 - p.1).abs() > 1e-3);
    assert!(moved, "the skyhook run is the passive run");
    for h in [1e-3, 1e-2] {
        let g = compare(&run, &reference, h);
        eprintln!(
            "skyhook, h = {h} s: driver RMS {:.3e} relative, worst driver sample {:.3e} of its \
             peak, worst pitch {:.3e} of its peak",
            g.rms_rel, g.driver_max_over_rms, g.pitch_max_over_peak
        );
        assert!(g.rms_rel < 5e-3, "{h}: {}", g.rms_rel);
        assert!(
            g.driver_max_over_rms < 0.1,
            "{h}: {}",
            g.driver_max_over_rms
        );
        assert!(
            g.pitch_max_over_peak < 0.01,
            "{h}: {}",
            g.pitch_max_over_peak
        );
    }
}

#[test]
fn stepping_is_deterministic_and_rejects_bad_steps() {
    let run = scenario_run("paper-braking.toml");
    let bits = |v: Vec<(f64, f64, f64)>| -> Vec<u64> {
        v.iter()
            .flat_map(|s| [s.0.to_bits(), s.1.to_bits(), s.2.to_bits()])
            .collect()
    };
    assert_eq!(bits(stepped(&run, 1e-2)), bits(stepped(&run, 1e-2)));
    let mut sim = run.simulator().unwrap();
    let speed = run.speed.initial_speed_m_s();
    let ok = StepInputs {
        speed_m_s: speed,
        ground_m: None,
    };
    for h in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            sim.step(h, &ok),
            Err(trackride_core::StepError::Step { .. })
        ));
    }
    for v in [f64::NAN, -1.0, f64::INFINITY] {
        let bad = StepInputs {
            speed_m_s: v,
            ground_m: None,
        };
        assert!(matches!(
            sim.step(1e-3, &bad),
            Err(trackride_core::StepError::Speed { .. })
        ));
    }
    let n = sim.layout().count();
    let mut ground = vec![0.0; n];
    ground[3] = f64::NAN;
    let e = sim
        .step(
            1e-3,
            &StepInputs {
                speed_m_s: speed,
                ground_m: Some(&ground),
            },
        )
        .unwrap_err();
    assert!(e.to_string().contains("L4"), "{e}");
    let short = vec![0.0; n - 1];
    assert!(matches!(
        sim.step(
            1e-3,
            &StepInputs {
                speed_m_s: speed,
                ground_m: Some(&short),
            }
        ),
        Err(trackride_core::StepError::GroundCount { .. })
    ));
    // after refused inputs the simulator goes on, still at rest at t = 0
    assert_eq!(sim.outputs().t_s, 0.0);
    assert_eq!(sim.step(1e-3, &ok).unwrap().t_s, 1e-3);
}

/// With the ground as an input held over each step, flat ground (0 under every wheel) keeps
/// the vehicle at rest, and a step under one wheel moves it.
#[test]
fn the_ground_from_outside_is_held_over_each_step() {
    let run = scenario_run("paper-braking.toml");
    let mut sim = run.simulator().unwrap();
    let n = sim.layout().count();
    let speed = run.speed.initial_speed_m_s();
    let flat = vec![0.0; n];
    for _ in 0..100 {
        let o = sim
            .step(
                1e-3,
                &StepInputs {
                    speed_m_s: speed,
                    ground_m: Some(&flat),
                },
            )
            .unwrap();
        assert!(
            o.bounce_m.abs() < 1e-12 && o.pitch_rad.abs() < 1e-12,
            "{o:?}"
        );
    }
    let mut bump = flat.clone();
    bump[0] = 0.05;
    for _ in 0..100 {
        sim.step(
            1e-3,
            &StepInputs {
                speed_m_s: speed,
                ground_m: Some(&bump),
            },
        )
        .unwrap();
    }
    let o = sim.outputs();
    assert!(o.ground_m[0] == 0.05 && o.bounce_m > 1e-4, "{o:?}");
}
