//! trackride-cosim: a scenario as an FMI 3.0 co-simulation FMU. The interface (`interface`:
//! the fixed names of the inputs and outputs, their value references and units), the model
//! description (`model_description`), the scenario's files as the FMU's resources
//! (`resources`), and the archive (`package`). The binary that runs inside the FMU is the
//! `trackride-fmu` crate; this crate needs no FMI library, so the command line can pack an
//! FMU without building one.

pub mod interface;
pub mod model_description;
pub mod package;
pub mod resources;

pub use model_description::{Description, model_description};
pub use package::{FmuContents, write_fmu};
pub use resources::Resources;
