//! The choice of equations (`model = "paper" | "multibody"` in a scenario), made in one place:
//! every front end (simulate, sweeps, ride limits, validation, bindings) runs the formulation
//! this factory builds.

use crate::ModelKind;
use trackride_core::{Formulation, Observer, Prepared, RunParameters, RunStats, SimulationError};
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

/// A vehicle in static equilibrium with the equations chosen to run it: what every run
/// (a scenario, a sweep case, a ride-limit search) drives.
#[derive(Clone, Debug)]
pub struct VehicleModel {
    pub prepared: Prepared,
    pub equations: Equations,
}

impl VehicleModel {
    pub fn new(prepared: Prepared, kind: ModelKind) -> Result<VehicleModel, MultibodyError> {
        let equations = Equations::build(kind, &prepared)?;
        Ok(VehicleModel {
            prepared,
            equations,
        })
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
        trackride_core::simulate::run_formulation(
            self.formulation(),
            &self.prepared.path,
            profile,
            params,
            observer,
        )
    }
}
