//! The linear frequency response must predict what the non-linear model does on a small
//! harmonic road: a 2 mm sine of 5 m wavelength under both tracks at 10 m/s (2 Hz at every
//! wheel, each delayed by its distance behind the leading wheel) drives the paper formulation;
//! the driver's steady acceleration amplitude, taken from the last 10 s, must equal the
//! linear gain × 2 mm within 2 %. And at very low frequency the vehicle follows the road:
//! the displacement transmissibility tends to 1.

use std::f64::consts::PI;
use trackride_core::IntegratorChoice;
use trackride_core::integrate::AdaptiveParameters;
use trackride_core::vehicle::VehicleSpec;
use trackride_core::{Observer, Prepared, RunParameters, Sample};
use trackride_linear::response::{TerrainInput, driver_response};
use trackride_linear::{LinearisationParameters, linearise};
use trackride_terrain::Profile;

struct Driver(Vec<(f64, f64)>);
impl Observer for Driver {
    fn observe(&mut self, s: &Sample<'_>) {
        self.0.push((s.t_s, s.driver_acc_m_s2));
    }
}

#[test]
fn linear_gain_predicts_the_harmonic_response() {
    let v = VehicleSpec::default().validate().unwrap();
    let p = Prepared::new(v).unwrap();
    let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
    let (speed, wavelength, amplitude, f) = (10.0, 5.0, 0.002, 2.0);
    let input = TerrainInput::all_wheels(&p.path, speed);
    let h = driver_response(&lin, &input, &[f, 0.01]).unwrap();
    assert!(
        (h.transmissibility[1] - 1.0).abs() < 0.01,
        "low-frequency transmissibility {}",
        h.transmissibility[1]
    );

    let spacing = 0.01;
    let n = (230.0 / spacing) as usize;
    let z: Vec<f64> = (0..n)
        .map(|i| amplitude * (2.0 * PI * i as f64 * spacing / wavelength).sin())
        .collect();
    let profile = Profile::new(spacing, z.clone(), z).unwrap();
    let params = RunParameters {
        speed_m_s: speed,
        duration_s: 20.0,
        output_rate_hz: 200.0,
        integrator: IntegratorChoice::dopri5(AdaptiveParameters {
            rtol: 1e-9,
            atol: 1e-10,
            max_step_s: 1e-3,
            min_step_s: 1e-14,
            ..AdaptiveParameters::default()
        }),
    };
    let mut rec = Driver(Vec::new());
    p.run(&profile, &params, &mut rec).unwrap();
    // amplitude of the 2 Hz component over the last 10 s (20 whole periods)
    let tail: Vec<(f64, f64)> = rec.0.into_iter().filter(|(t, _)| *t > 10.0).collect();
    let (mut c, mut s) = (0.0, 0.0);
    for (t, a) in &tail {
        c += a * (2.0 * PI * f * t).cos();
        s += a * (2.0 * PI * f * t).sin();
    }
    let measured = 2.0 * c.hypot(s) / tail.len() as f64;
    let predicted = h.acceleration_gain_m_s2_per_m[0] * amplitude;
    println!("2 Hz: measured {measured:.5} m/s², linear {predicted:.5} m/s²");
    assert!(
        (measured / predicted - 1.0).abs() < 0.02,
        "measured {measured}, predicted {predicted}"
    );
}
