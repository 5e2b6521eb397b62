//! LQR design time for the seeded test plants of 20, 40 and 60 states (lightly damped
//! mechanical systems with modes from 0.5 to 25 Hz, one unstable): Schur solve, Newton
//! refinement, gain and closed-loop eigenvalues. `cargo bench -p trackride-control`.

#[path = "../tests/common/mod.rs"]
mod common;

fn main() {
    divan::main();
}

#[divan::bench(args = [20, 40, 60])]
fn lqr_design(bencher: divan::Bencher, states: usize) {
    let p = common::mechanical(3, states / 2, 4);
    bencher.bench(|| {
        trackride_control::lqr(divan::black_box(&p.plant), divan::black_box(&p.cost)).unwrap()
    });
}

#[divan::bench(args = [20, 40, 60])]
fn lyapunov(bencher: divan::Bencher, states: usize) {
    let p = common::mechanical(3, states / 2, 4);
    let design = trackride_control::lqr(&p.plant, &p.cost).unwrap();
    let closed = p.plant.a() - p.plant.b() * &design.gain;
    let q = p.cost.q().clone();
    bencher.bench(|| {
        trackride_control::solve_continuous_lyapunov(
            divan::black_box(&closed),
            divan::black_box(&q),
        )
        .unwrap()
    });
}
