//! trackride-scenario: a run as users describe it. The scenario file and its validation
//! (`spec`), the choice of equations (`model`: the paper's or the multibody reference), and
//! the one path from a scenario to a finished run with its summary and ride comfort (`run`),
//! which the command line, the studies, the ride-limit searches, the validation and the
//! bindings all take. The columns of a run's time series, each with its unit and meaning
//! (`columns`), and how a sample fills them (`series`).

pub mod columns;
pub mod control;
mod error;
pub mod finite;
pub mod model;
pub mod run;
pub mod series;
pub mod spec;
pub mod speed;

pub use error::RunError;
pub use model::{Equations, VehicleModel};
pub use run::{Integrated, RunOutput, ScenarioRun};
pub use series::SeriesLayout;
pub use spec::{
    IntegratorSpec, MethodSpec, ModelKind, OutputSpec, Scenario, ScenarioSpec, relative_tolerance,
};
pub use speed::{Speed, SpeedSpec};
