//! trackride-study: parametric studies over the trackride model: sweeps, the paper's Table 2,
//! calibration, the control study.
//!
//! - [`Study`]: a study file (`examples/study-*.toml`) expanded into cases, every case's
//!   scenario and vehicle materialised and validated before anything runs; parameters are
//!   set by their dotted path in the parsed TOML ([`ParamPath`]).
//! - [`sweep()`]: runs the missing (case, seed) runs in parallel, storing each as it finishes
//!   (`results.jsonl`, `results.csv`), resumable, independent of the thread count.
//! - [`shard`]: one of N deterministic slices of a study's runs, and the merge of the
//!   finished slices into the files of an unsharded sweep.
//! - [`paper`]: the paper's Table 2 and the data of its Figs. 3-8.
//! - [`calibrate`]: weighted least squares on log ratios by Nelder–Mead within bounds.
//! - [`control_study`]: the passive vehicle against control laws (MODEL.md §10) over roads,
//!   speeds and seeds, with tuning of a law's gains (docs/CONTROL.md).
//! - [`key_suggestion`]: "did you mean" for mistyped keys and values.

pub mod calibrate;
pub mod charts;
pub mod control_study;
pub mod error;
pub mod input_file;
pub mod inputs;
pub mod key_suggestion;
pub mod layout;
pub mod metrics;
pub mod nelder_mead;
pub mod paper;
pub mod param_path;
pub mod plan;
pub mod progress;
pub mod shard;
pub mod simulate;
pub mod store;
pub mod study_spec;
pub mod sweep;

pub use error::StudyError;
pub use inputs::{BaseInputs, Materialised, Reader, read_file};
pub use layout::StudyLayout;
pub use param_path::{FileKind, ParamPath};
pub use plan::{Case, Parameter, Study};
pub use progress::ProgressMode;
pub use shard::{Shard, merge};
pub use study_spec::StudySpec;
pub use sweep::{SweepOptions, SweepReport, in_pool, sweep};
