//! Linear frequency response from the terrain to the driver's vertical acceleration:
//! H(ω) = c (jω I - A)⁻¹ B u(ω) + d u(ω), with u the terrain input of each wheel per unit
//! terrain amplitude.

use crate::error::{LinearError, positive};
use crate::linearise::Linearisation;
use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;
use std::f64::consts::PI;
use trackride_core::WheelPath;

type C64 = Complex<f64>;

/// How the terrain enters.
#[derive(Clone, Debug, PartialEq)]
pub enum TerrainInput {
    /// One profile under both tracks (left and right identical), each wheel seeing it
    /// delayed by its distance behind the leading wheel at `speed_m_s`: the rolling-vehicle input.
    AllWheels { speed_m_s: f64, delay_m: Vec<f64> },
    /// Unit input at one station only (index 0..2n), the others on flat ground.
    Station(usize),
}

impl TerrainInput {
    pub fn all_wheels(path: &WheelPath, speed_m_s: f64) -> TerrainInput {
        TerrainInput::AllWheels {
            speed_m_s,
            delay_m: path.delay_m.clone(),
        }
    }

    fn vector(&self, omega: f64, stations: usize) -> DVector<C64> {
        match self {
            TerrainInput::AllWheels { speed_m_s, delay_m } => DVector::from_fn(stations, |k, _| {
                C64::from_polar(1.0, -omega * delay_m[k] / speed_m_s)
            }),
            TerrainInput::Station(j) => DVector::from_fn(stations, |k, _| {
                C64::new(if k == *j { 1.0 } else { 0.0 }, 0.0)
            }),
        }
    }
}

/// The driver's response per unit terrain displacement at each frequency.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct FrequencyResponse {
    pub frequency_hz: Vec<f64>,
    /// |a_driver / z_road|, (m/s²)/m.
    pub acceleration_gain_m_s2_per_m: Vec<f64>,
    /// |a_driver / (ω² z_road)|: the displacement transmissibility, 1 at low frequency.
    pub transmissibility: Vec<f64>,
    /// arg(a_driver / z_road), rad.
    pub phase_rad: Vec<f64>,
}

/// Frequencies from `lo_hz` to `hi_hz`, `n` points evenly spaced in log.
pub fn log_frequencies(lo_hz: f64, hi_hz: f64, n: usize) -> Vec<f64> {
    let r = (hi_hz / lo_hz).ln();
    (0..n)
        .map(|i| lo_hz * (r * i as f64 / (n.max(2) - 1) as f64).exp())
        .collect()
}

/// Evaluate the response at `frequency_hz` (each positive).
pub fn driver_response(
    lin: &Linearisation,
    input: &TerrainInput,
    frequency_hz: &[f64],
) -> Result<FrequencyResponse, LinearError> {
    let stations = lin.input_matrix.ncols();
    let states = lin.state_matrix.nrows();
    match input {
        TerrainInput::AllWheels { speed_m_s, .. } => {
            positive("speed_m_s", *speed_m_s)?;
        }
        TerrainInput::Station(j) if *j >= stations => {
            return Err(LinearError::Parameter {
                field: "station",
                reason: format!("must be below {stations}, got {j}"),
            });
        }
        TerrainInput::Station(_) => {}
    }
    let a = lin.state_matrix.map(|x| C64::new(x, 0.0));
    let b = lin.input_matrix.map(|x| C64::new(x, 0.0));
    let c = lin.driver_state.map(|x| C64::new(x, 0.0));
    let d = lin.driver_input.map(|x| C64::new(x, 0.0));
    let mut out = FrequencyResponse {
        frequency_hz: frequency_hz.to_vec(),
        acceleration_gain_m_s2_per_m: Vec::with_capacity(frequency_hz.len()),
        transmissibility: Vec::with_capacity(frequency_hz.len()),
        phase_rad: Vec::with_capacity(frequency_hz.len()),
    };
    for &f in frequency_hz {
        positive("frequency_hz", f)?;
        let omega = 2.0 * PI * f;
        let u = input.vector(omega, stations);
        let rhs = &b * &u;
        let m = DMatrix::<C64>::identity(states, states) * C64::new(0.0, omega) - &a;
        let x = m
            .lu()
            .solve(&rhs)
            .ok_or_else(|| LinearError::LinearAlgebra(format!("jωI - A is singular at {f} Hz")))?;
        let h = c.dot(&x) + d.dot(&u);
        out.acceleration_gain_m_s2_per_m.push(h.norm());
        out.transmissibility.push(h.norm() / (omega * omega));
        out.phase_rad.push(h.arg());
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::linearise::{LinearisationParameters, linearise};
    use trackride_core::Prepared;
    use trackride_core::vehicle::VehicleSpec;

    #[test]
    fn bad_inputs_name_their_field() {
        let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
        let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
        let e = driver_response(&lin, &TerrainInput::Station(14), &[1.0]).unwrap_err();
        assert!(matches!(
            e,
            LinearError::Parameter {
                field: "station",
                ..
            }
        ));
        let e = driver_response(&lin, &TerrainInput::all_wheels(&p.path, 0.0), &[1.0]).unwrap_err();
        assert!(matches!(
            e,
            LinearError::Parameter {
                field: "speed_m_s",
                ..
            }
        ));
        let e = driver_response(&lin, &TerrainInput::Station(0), &[-1.0]).unwrap_err();
        assert!(matches!(
            e,
            LinearError::Parameter {
                field: "frequency_hz",
                ..
            }
        ));
    }

    /// Superposition: the 14 single-station responses, each with its wheel's delay phase,
    /// add up to the all-wheel response.
    #[test]
    fn all_wheel_response_is_the_sum_of_the_delayed_single_wheel_responses() {
        let p = Prepared::new(VehicleSpec::default().validate().unwrap()).unwrap();
        let lin = linearise(&p.model, &LinearisationParameters::default()).unwrap();
        let (f, v) = (1.7, 9.0);
        let all = driver_response(&lin, &TerrainInput::all_wheels(&p.path, v), &[f]).unwrap();
        let omega = 2.0 * PI * f;
        let mut sum = C64::new(0.0, 0.0);
        for k in 0..p.path.delay_m.len() {
            let r = driver_response(&lin, &TerrainInput::Station(k), &[f]).unwrap();
            let h = C64::from_polar(r.acceleration_gain_m_s2_per_m[0], r.phase_rad[0]);
            sum += h * C64::from_polar(1.0, -omega * p.path.delay_m[k] / v);
        }
        assert!((sum.norm() / all.acceleration_gain_m_s2_per_m[0] - 1.0).abs() < 1e-9);
    }
}
