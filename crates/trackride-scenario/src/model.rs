//! The choice of equations (`model = "paper" | "multibody"` in a scenario), made in one place:
//! every front end (simulate, sweeps, ride limits, validation, bindings) runs the formulation
//! this factory builds.

use crate::ModelKind;
use trackride_core::{Formulation, Prepared};
use trackride_multibody::{MultibodyError, MultibodyModel, MultibodyOptions};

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
