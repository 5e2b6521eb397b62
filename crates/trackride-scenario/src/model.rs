//! The choice of equations (`model = "paper" | "multibody"` in a scenario), made in one place:
//! every front end (simulate, sweeps, ride limits, validation, bindings) runs the formulation
//! this factory builds.

use crate::ModelKind;
use crate::control::{Control, ControlError};
use trackride_control::{LqrDesign, StationController};
use trackride_core::control::Controller;
use trackride_core::{
    Formulation, Observer, Prepared, RunParameters, RunStats, SimulationError, SpeedProfile,
};
use trackride_multibody::{MultibodyError, MultibodyModel, MultibodyOptions};
use trackride_terrain::Profile;

/// The equations of one run.
#[derive(Clone, Debug)]
pub enum Equations {
    /// The paper's eqs. 1-17 about static equilibrium (MODEL.md §4): the prepared vehicle's
    /// own model.
    Paper,
    /// The Lagrangian multibody reference (docs/MULTIBODY.md), with its own statics.
    Multibody(Box<MultibodyModel>),
}

impl Equations {
    /// Build the equations `kind` names for a prepared vehicle.
    pub fn build(kind: ModelKind, prepared: &Prepared) -> Result<Equations, MultibodyError> {
        Ok(match kind {
            ModelKind::Paper => Equations::Paper,
            ModelKind::Multibody => Equations::Multibody(Box::new(MultibodyModel::new(
                &prepared.vehicle,
                MultibodyOptions::for_vehicle(&prepared.vehicle),
            )?)),
        })
    }

    /// The formulation to run: the prepared vehicle's paper model, or the multibody model.
    pub fn formulation<'a>(&'a self, prepared: &'a Prepared) -> &'a dyn Formulation {
        match self {
            Equations::Paper => &prepared.model,
            Equations::Multibody(m) => m.as_ref(),
        }
    }
}

/// A vehicle in static equilibrium with the equations chosen to run it and its controller,
/// if it has one: what every run (a scenario, a sweep case, a ride-limit search) drives.
#[derive(Clone, Debug)]
pub struct VehicleModel {
    pub prepared: Prepared,
    pub equations: Equations,
    pub controller: Option<StationController>,
    /// The LQR design behind the controller, when its law is `lqr`, and its weights.
    pub design: Option<LqrDesign>,
    pub design_weights: Option<trackride_control::LqrWeights>,
}

impl VehicleModel {
    /// The passive vehicle with the equations `kind` names.
    pub fn new(prepared: Prepared, kind: ModelKind) -> Result<VehicleModel, MultibodyError> {
        let equations = Equations::build(kind, &prepared)?;
        Ok(VehicleModel {
            prepared,
            equations,
            controller: None,
            design: None,
            design_weights: None,
        })
    }

    /// The same vehicle under `control` (None: passive).
    pub fn with_control(mut self, control: Option<&Control>) -> Result<VehicleModel, ControlError> {
        let built = match control {
            Some(c) => c.build(&self.prepared, self.equations.formulation(&self.prepared))?,
            None => None,
        };
        (self.controller, self.design) = match built {
            Some((c, d)) => (Some(c), d),
            None => (None, None),
        };
        self.design_weights = self.design.as_ref().and(control.map(|c| c.weights));
        Ok(self)
    }

    /// The formulation to run.
    pub fn formulation(&self) -> &dyn Formulation {
        self.equations.formulation(&self.prepared)
    }

    /// Run from rest over an enveloped profile, each wheel on its track and delay.
    pub fn run(
        &self,
        profile: &Profile,
        params: &RunParameters,
        observer: &mut dyn Observer,
    ) -> Result<RunStats, SimulationError> {
        self.run_along(
            profile,
            &SpeedProfile::constant(params.speed_m_s),
            params,
            observer,
        )
    }

    /// `run` along a speed profile (MODEL.md §11) in place of `params.speed_m_s`.
    pub fn run_along(
        &self,
        profile: &Profile,
        speed: &SpeedProfile,
        params: &RunParameters,
        observer: &mut dyn Observer,
    ) -> Result<RunStats, SimulationError> {
        trackride_core::simulate::run_along(
            self.formulation(),
            self.controller.as_ref().map(|c| c as &dyn Controller),
            &self.prepared.path,
            profile,
            speed,
            params,
            observer,
        )
    }
}
