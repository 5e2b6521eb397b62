//! `cargo bench -p trackride-core`: the cost of one right-hand-side evaluation (the arrow
//! solve and the naive dense baseline) and of simulating case A. `trackride bench` reports
//! the same with the terrain / integration / post-processing split.

use divan::{Bencher, black_box};
use trackride_core::eom::{Excitation, StationRecords, naive};
use trackride_core::vehicle::{Layout, VehicleSpec};
use trackride_core::{
    IntegratorChoice, Observer, Prepared, Recorder, RunParameters, Sample, SummaryBuilder,
};

/// The paper tank: 14 stations, 17 degrees of freedom, 34 states.
const STATIONS: usize = 14;
const DOF: usize = 17;
const STATE: usize = 34;
use trackride_terrain::TerrainSpec;

fn main() {
    divan::main();
}

fn prepared() -> Prepared {
    Prepared::new(VehicleSpec::default().validate().expect("default vehicle")).expect("statics")
}

/// A state away from equilibrium, inside the suspension travel.
fn state() -> ([f64; STATE], [f64; STATIONS]) {
    let y = std::array::from_fn(|i| 0.02 * ((i as f64) * 1.7).sin());
    let road = std::array::from_fn(|k| 0.03 * (k as f64).cos());
    (y, road)
}

#[divan::bench]
fn rhs_arrow(b: Bencher) {
    let p = prepared();
    let (y, road) = state();
    let (mut qdd, mut out) = ([0.0; DOF], StationRecords::new(STATIONS));
    b.bench_local(|| {
        p.model
            .accelerations(
                black_box(&y),
                &Excitation::road(black_box(&road)),
                &mut qdd,
                &mut out,
            )
            .expect("in travel");
        black_box(&qdd);
    });
}

#[divan::bench]
fn rhs_naive_dense_lu(b: Bencher) {
    let p = prepared();
    let (y, road) = state();
    let (mut qdd, mut out) = ([0.0; DOF], StationRecords::new(STATIONS));
    b.bench_local(|| {
        naive::accelerations(
            &p.model,
            black_box(&y),
            &Excitation::road(black_box(&road)),
            &mut qdd,
            &mut out,
        )
        .expect("in travel");
        black_box(&qdd);
    });
}

/// One recorded state [q, q̇] and the road under each wheel.
type StateAndRoad = (Vec<f64>, Vec<f64>);

/// States and road heights of the first 4 s of case A on its default road (flying, landing):
/// a realistic mix of lift-off and suspension travel for the evaluation benchmarks.
fn recorded() -> (Prepared, Vec<StateAndRoad>) {
    let p = prepared();
    let spec = TerrainSpec::default();
    let speed = 35.0 / 3.6;
    let profiles = spec
        .validate()
        .expect("terrain")
        .build(p.terrain_length_m(speed, 4.0), None)
        .expect("build");
    let params = RunParameters {
        speed_m_s: speed,
        duration_s: 4.0,
        output_rate_hz: 500.0,
        integrator: IntegratorChoice::dopri5(trackride_core::integrate::AdaptiveParameters {
            rtol: 1e-6,
            atol: 1e-6,
            max_step_s: 0.002,
            ..trackride_core::integrate::AdaptiveParameters::default()
        }),
    };
    let mut rec = Recorder::default();
    p.run(&profiles.enveloped, &params, &mut rec).expect("run");
    let states = rec.state.into_iter().zip(rec.road_m).collect();
    (p, states)
}

#[divan::bench]
fn rhs_arrow_recorded_states(b: Bencher) {
    let (p, states) = recorded();
    let (mut qdd, mut out) = ([0.0; DOF], StationRecords::new(STATIONS));
    let mut i = 0;
    b.bench_local(|| {
        let (y, road) = &states[i % states.len()];
        i += 1;
        p.model
            .accelerations(
                black_box(y),
                &Excitation::road(black_box(road)),
                &mut qdd,
                &mut out,
            )
            .expect("in travel");
        black_box(&qdd);
    });
}

/// As `rhs_arrow_recorded_states`, but each evaluation waits for the previous one's result
/// (its state gets `0 · q̈`), as the stages of an integrator do: the latency, not the
/// throughput, of an evaluation.
#[divan::bench]
fn rhs_arrow_chained(b: Bencher) {
    let (p, states) = recorded();
    let (mut qdd, mut out) = ([0.0; DOF], StationRecords::new(STATIONS));
    let mut i = 0;
    b.bench_local(|| {
        let (y, road) = &states[i % states.len()];
        let mut y = y.clone();
        i += 1;
        y[0] += black_box(0.0) * qdd[DOF - 1];
        p.model
            .accelerations(
                black_box(&y),
                &Excitation::road(black_box(road)),
                &mut qdd,
                &mut out,
            )
            .expect("in travel");
        black_box(&out);
    });
}

#[divan::bench]
fn rhs_naive_recorded_states(b: Bencher) {
    let (p, states) = recorded();
    let (mut qdd, mut out) = ([0.0; DOF], StationRecords::new(STATIONS));
    let mut i = 0;
    b.bench_local(|| {
        let (y, road) = &states[i % states.len()];
        i += 1;
        naive::accelerations(
            &p.model,
            black_box(y),
            &Excitation::road(black_box(road)),
            &mut qdd,
            &mut out,
        )
        .expect("in travel");
        black_box(&qdd);
    });
}

struct Discard;
impl Observer for Discard {
    fn observe(&mut self, s: &Sample<'_>) {
        black_box(s.driver_acc_m_s2);
    }
}

/// Case A's vehicle at 35 km/h for 5 s over a class-E-level road (the default class-H road
/// makes the tank fly; see docs/PERFORMANCE.md), default integrator and output rate.
#[divan::bench(sample_count = 10)]
fn simulate_5s_moderate_road(b: Bencher) {
    let p = prepared();
    let spec: TerrainSpec = toml::from_str("gd_n0_m3 = 4096e-6\nn00_cycles_per_m = 0.01\nseed = 1")
        .expect("terrain spec");
    let speed = 35.0 / 3.6;
    let profiles = spec
        .validate()
        .expect("terrain")
        .build(p.terrain_length_m(speed, 5.0), None)
        .expect("build");
    let params = RunParameters {
        speed_m_s: speed,
        duration_s: 5.0,
        output_rate_hz: 500.0,
        integrator: IntegratorChoice::dopri5(trackride_core::integrate::AdaptiveParameters {
            rtol: 1e-6,
            atol: 1e-6,
            max_step_s: 0.002,
            ..trackride_core::integrate::AdaptiveParameters::default()
        }),
    };
    b.bench_local(|| {
        let mut s = SummaryBuilder::new(3.0, 9.81, Layout::PAPER);
        p.run(&profiles.enveloped, &params, &mut (&mut s, Discard))
            .expect("run");
        black_box(s.finish().driver_acc_rms_g)
    });
}
