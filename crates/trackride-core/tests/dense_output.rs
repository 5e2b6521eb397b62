//! The adaptive integrator steps freely and its outputs come from its continuous extension:
//! the output rate must not perturb the trajectory.

mod common;
use common::*;
use trackride_core::RunParameters;
use trackride_core::vehicle::VehicleSpec;

#[test]
fn output_rate_does_not_change_the_trajectory() {
    let p = prepared(VehicleSpec::default());
    let road = terrain(MODERATE_ROAD, 120.0);
    let at = |rate_hz: f64| RunParameters {
        output_rate_hz: rate_hz,
        ..params(10.0, default_integrator())
    };
    let (_, fast) = run(&p, &road, &at(500.0));
    let (_, slow) = run(&p, &road, &at(250.0));
    assert_eq!(fast.t_s.len(), 5001);
    assert_eq!(slow.t_s.len(), 2501);
    for (i, t) in slow.t_s.iter().enumerate() {
        let j = 2 * i;
        assert_eq!(t.to_bits(), fast.t_s[j].to_bits(), "sample time {t}");
        let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits());
        assert!(same(&slow.state[i], &fast.state[j]), "state at {t} s");
        assert!(
            same(&slow.accelerations[i], &fast.accelerations[j]),
            "accelerations at {t} s"
        );
    }
}
