//! trackride-frontend: what the command line (`trackride`) and the Python package
//! (`trackride`) share, so both give the same documents and the same messages for the same
//! inputs (and the FMU reads its scenario as they do): input files read with errors that name the file, the line, the key and the reason
//! (`input`), the built-in example files and the loading of a scenario, its vehicle and its
//! measured terrain, from files or tables, with dotted-key assignments (`loading`), the
//! overridable run settings (`overrides`), a run and its `summary.json` (`simulation`,
//! `inputs_record`, `attitude_peaks`), and the `static` and `modes` documents.

pub mod attitude_peaks;
pub mod input;
pub mod inputs_record;
pub mod loading;
pub mod modes_document;
pub mod overrides;
pub mod simulation;
pub mod statics_document;

pub use loading::{DEFAULT_SCENARIO, Loaded, Source};
pub use overrides::RunOverrides;
pub use simulation::{Ready, Simulation, SimulationFailed, SummaryDocument};
