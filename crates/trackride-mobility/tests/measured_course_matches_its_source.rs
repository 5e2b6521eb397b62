//! A measured course is driven like a generated one: a random course's own profile, read back
//! as a measured course, must give the same absorbed power (up to the rounding of resampling
//! it on its own grid), and its detrended RMS must be the one it was generated for.

use trackride_core::IntegratorChoice;
use trackride_core::{Prepared, vehicle::VehicleSpec};
use trackride_mobility::{
    AbsorbedPowerParameters, Course, M_PER_IN, MeasuredCourse, MobilityError, RmsCourse,
};
use trackride_scenario::{ModelKind, VehicleModel};

#[test]
fn a_recorded_random_course_gives_the_same_absorbed_power() {
    let tank = VehicleModel::new(
        Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap(),
        ModelKind::Paper,
    )
    .unwrap();
    // No fade-in on either, so both runs start their statistics at the same time.
    let rms = RmsCourse {
        ramp_m: 0.0,
        ..RmsCourse::new(1.5 * M_PER_IN).unwrap()
    };
    let params = AbsorbedPowerParameters {
        seeds: vec![7],
        statistics_s: 6.0,
        ..AbsorbedPowerParameters::default()
    };
    let profile = rms.terrain(7).build(400.0, None).unwrap().raw;
    let measured = MeasuredCourse {
        ramp_m: 0.0,
        ..MeasuredCourse::new("recorded".into(), profile)
    };
    let rms_in = measured.rms_m(rms.base_length_m).unwrap() / M_PER_IN;
    assert!(
        (rms_in / 1.5 - 1.0).abs() < 0.1,
        "recorded course RMS {rms_in} in"
    );

    let generated = params
        .absorbed_power(&tank, &Course::Rms(rms.clone()), 25.0)
        .unwrap()
        .mean_w;
    let recorded = params
        .absorbed_power(&tank, &Course::Measured(measured.clone()), 25.0)
        .unwrap()
        .mean_w;
    eprintln!("1.5 in course at 25 km/h: generated {generated:.9} W, recorded {recorded:.9} W");
    assert!(generated > 0.5, "{generated} W");
    // Resampling rounds the heights at the 1e-17 m level; the adaptive integrator turns that
    // into differences of the order of its tolerance (4e-5 relative measured here).
    assert!(
        (recorded / generated - 1.0).abs() < 1e-3,
        "generated {generated} W, recorded {recorded} W"
    );

    // With a fixed-step integrator the only difference left is that rounding.
    let rk4 = AbsorbedPowerParameters {
        integrator: IntegratorChoice::Rk4 { step_s: 0.002 },
        ..params.clone()
    };
    let generated_rk4 = rk4
        .absorbed_power(&tank, &Course::Rms(rms), 25.0)
        .unwrap()
        .mean_w;
    let recorded_rk4 = rk4
        .absorbed_power(&tank, &Course::Measured(measured.clone()), 25.0)
        .unwrap()
        .mean_w;
    assert!(
        (recorded_rk4 / generated_rk4 - 1.0).abs() < 1e-9,
        "RK4: {generated_rk4} W vs {recorded_rk4} W"
    );

    let again = params
        .absorbed_power(&tank, &Course::Measured(measured.clone()), 25.0)
        .unwrap()
        .mean_w;
    assert_eq!(recorded.to_bits(), again.to_bits(), "bit-identical reruns");

    // 400 m at 80 km/h (22 m/s) leaves the whole 6 s window; 40 m does not.
    let short = MeasuredCourse {
        ramp_m: 0.0,
        ..MeasuredCourse::new("short".into(), rms_profile_prefix(&measured, 40.0))
    };
    assert!(matches!(
        params.absorbed_power(&tank, &Course::Measured(short), 80.0),
        Err(MobilityError::InvalidParameter {
            field: "course",
            ..
        })
    ));
}

fn rms_profile_prefix(m: &MeasuredCourse, length_m: f64) -> trackride_terrain::Profile {
    let n = (length_m / m.profile.spacing_m()) as usize + 1;
    let t = |track| m.profile.track(track)[..n].to_vec();
    trackride_terrain::Profile::new(
        m.profile.spacing_m(),
        t(trackride_terrain::Track::Left),
        t(trackride_terrain::Track::Right),
    )
    .unwrap()
}
