//! A speed profile of one speed is today's constant-speed run, bit for bit (MODEL.md §11:
//! constant speed reproduces sections 1-6 exactly): every output of every sample and the
//! summary, on the calibrated case A, however many points the profile has. A profile that
//! changes speed gives a different run, so the comparison can fail.

mod common;

use common::{example, examples};
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Observer, Sample};
use trackride_scenario::{ScenarioRun, ScenarioSpec};

/// Every output of a run, as bits.
#[derive(Default)]
struct Bits(Vec<u64>);

impl Observer for Bits {
    fn observe(&mut self, s: &Sample<'_>) {
        let scalars = [
            s.t_s,
            s.distance_m,
            s.speed_m_s,
            s.driver_acc_m_s2,
            s.driver_disp_m,
        ];
        let values = scalars
            .iter()
            .chain(s.state)
            .chain(s.accelerations)
            .chain(s.road_m)
            .chain(s.stations.contact_force_n())
            .chain(s.stations.gas_gauge_pressure_pa());
        self.0.extend(values.map(|v| v.to_bits()));
    }
}

/// The calibrated case A, with `[speed]` in place of its `speed_kmh` when given.
fn run(speed: Option<&str>) -> (Vec<u64>, String) {
    let mut text =
        std::fs::read_to_string(examples().join("paper-calibrated-case-a.toml")).unwrap();
    if let Some(table) = speed {
        text = text.replace("speed_kmh = 35.0\n", "") + "\n[speed]\n" + table;
    }
    let scenario = toml::from_str::<ScenarioSpec>(&text)
        .unwrap()
        .validate()
        .unwrap();
    let vehicle: VehicleSpec = example(&scenario.vehicle);
    let run = ScenarioRun::new(scenario, vehicle.validate().unwrap(), None).unwrap();
    let mut bits = Bits::default();
    let out = run.run(&mut bits).unwrap();
    (bits.0, format!("{:?}", out.summary))
}

#[test]
fn a_profile_of_one_speed_gives_the_constant_speed_run_bit_for_bit() {
    let (constant, constant_summary) = run(None);
    assert!(
        constant.len() > 20_000 * 50,
        "a whole run: {}",
        constant.len()
    );
    for profile in [
        "profile = [[0.0, 35.0], [40.0, 35.0]]\n",
        "profile = [[0.0, 35.0], [12.5, 35.0], [30.0, 35.0], [40.0, 35.0]]\n",
    ] {
        let (bits, summary) = run(Some(profile));
        assert!(bits == constant, "{profile}: the samples differ");
        assert_eq!(summary, constant_summary, "{profile}");
    }
    // a profile that changes speed is another run: the comparison can fail
    let (slower, _) = run(Some(
        "profile = [[0.0, 35.0], [20.0, 35.0], [40.0, 34.0]]\n",
    ));
    assert_eq!(slower.len(), constant.len());
    assert!(slower != constant);
}
