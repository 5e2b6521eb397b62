//! `Simulator`: the step API (MODEL.md §11) from Python. A scenario loaded as `simulate`
//! loads it, advanced by communication steps with the speed and optionally the ground under
//! each wheel as inputs; each step returns the outputs as floats and float64 arrays.

use crate::failure::{input, to_py};
use crate::sources;
use numpy::PyArray1;
use numpy::PyReadonlyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::Mutex;
use trackride_core::{Simulator, StepError, StepInputs, StepOutputs};
use trackride_frontend::{Ready, RunOverrides, loading};

/// The simulator behind the Python object (a mutex: Python may share the object between
/// threads, and a step runs with the GIL released).
#[pyclass(module = "trackride._core", name = "Simulator")]
pub struct PySimulator {
    inner: Mutex<Simulator>,
    stations: Vec<String>,
    /// The scenario's speed at t = 0, m/s.
    initial_speed_m_s: f64,
}

/// A step's error as Python sees it: a failure of the motion is a `SimulationError`, a bad
/// step or input an `InputError`.
fn step_error(e: StepError) -> PyErr {
    match e {
        StepError::Simulation(_) | StepError::Stopped(_) => {
            crate::SimulationError::new_err(e.to_string())
        }
        _ => input(e.to_string()),
    }
}

/// The outputs as a dict: the scalars as floats, the per-station values as arrays.
fn outputs<'py>(py: Python<'py>, o: &StepOutputs) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let scalars = [
        ("t_s", o.t_s),
        ("distance_m", o.distance_m),
        ("speed_m_s", o.speed_m_s),
        ("longitudinal_acc_m_s2", o.longitudinal_acc_m_s2),
        ("bounce_m", o.bounce_m),
        ("pitch_rad", o.pitch_rad),
        ("roll_rad", o.roll_rad),
        ("bounce_rate_m_s", o.bounce_rate_m_s),
        ("pitch_rate_rad_s", o.pitch_rate_rad_s),
        ("roll_rate_rad_s", o.roll_rate_rad_s),
        ("bounce_acc_m_s2", o.bounce_acc_m_s2),
        ("pitch_acc_rad_s2", o.pitch_acc_rad_s2),
        ("roll_acc_rad_s2", o.roll_acc_rad_s2),
        ("driver_acc_m_s2", o.driver_acc_m_s2),
        ("driver_disp_m", o.driver_disp_m),
    ];
    for (k, v) in scalars {
        d.set_item(k, v)?;
    }
    let arrays = [
        ("arm_angle_rad", &o.arm_angle_rad),
        ("pad_force_n", &o.pad_force_n),
        ("gas_gauge_pressure_pa", &o.gas_gauge_pressure_pa),
        ("spring_torque_n_m", &o.spring_torque_n_m),
        ("ground_m", &o.ground_m),
    ];
    for (k, v) in arrays {
        d.set_item(k, PyArray1::from_slice(py, v))?;
    }
    Ok(d)
}

#[pymethods]
impl PySimulator {
    /// A simulator of a scenario (path or JSON text of a dict), at rest at static equilibrium
    /// at t = 0, with dotted-key assignments set first.
    #[new]
    #[pyo3(signature = (scenario_path, scenario_json, vehicle_path, vehicle_json, assignments))]
    fn new(
        py: Python<'_>,
        scenario_path: Option<String>,
        scenario_json: Option<String>,
        vehicle_path: Option<String>,
        vehicle_json: Option<String>,
        assignments: Vec<(String, String)>,
    ) -> PyResult<PySimulator> {
        let (scenario, vehicle) =
            sources::scenario_and_vehicle(scenario_path, scenario_json, vehicle_path, vehicle_json)
                .map_err(to_py)?;
        py.detach(move || -> anyhow::Result<PySimulator> {
            let assignments = sources::assignments(assignments)?;
            let loaded = loading::scenario_from(&scenario, vehicle.as_ref(), &assignments)?;
            let ready = Ready::load(
                &scenario.name(),
                loaded,
                &RunOverrides::default(),
                "the overrides",
            )?;
            let run = ready.build()?.run;
            let simulator = run.simulator()?;
            let layout = simulator.layout();
            Ok(PySimulator {
                stations: (0..layout.count())
                    .map(|k| layout.id(k).to_string())
                    .collect(),
                initial_speed_m_s: run.speed.initial_speed_m_s(),
                inner: Mutex::new(simulator),
            })
        })
        .map_err(to_py)
    }

    /// Advance by `h_s` seconds to reach `speed_m_s` at the step's end (linearly), with the
    /// ground under each wheel held at `ground_m` (left 1..n, then right 1..n) or, when None,
    /// taken from the scenario's terrain. Returns the outputs at the step's end.
    #[pyo3(signature = (h_s, speed_m_s, ground_m=None))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        h_s: f64,
        speed_m_s: f64,
        ground_m: Option<PyReadonlyArray1<'py, f64>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let ground: Option<Vec<f64>> = ground_m.as_ref().map(|a| a.as_array().to_vec());
        let inner = &self.inner;
        let out = py.detach(move || -> Result<StepOutputs, StepError> {
            let mut sim = inner.lock().unwrap_or_else(|p| p.into_inner());
            let inputs = StepInputs {
                speed_m_s,
                ground_m: ground.as_deref(),
            };
            sim.step(h_s, &inputs).cloned()
        });
        outputs(py, &out.map_err(step_error)?)
    }

    /// The outputs at the current time.
    fn outputs<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let sim = self.inner.lock().unwrap_or_else(|p| p.into_inner());
        outputs(py, sim.outputs())
    }

    /// The station names, in the order of the per-station arrays.
    #[getter]
    fn stations(&self) -> Vec<String> {
        self.stations.clone()
    }

    /// The scenario's speed at t = 0, m/s.
    #[getter]
    fn initial_speed_m_s(&self) -> f64 {
        self.initial_speed_m_s
    }
}
