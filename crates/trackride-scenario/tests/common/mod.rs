//! What the tests of this crate share: the shipped example files.
#![allow(dead_code)] // each test binary uses a part of it

use std::path::{Path, PathBuf};

/// The shipped examples.
pub fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// The example file `name` (relative to the examples), parsed from its TOML.
pub fn example<T: serde::de::DeserializeOwned>(name: impl AsRef<Path>) -> T {
    toml::from_str(&std::fs::read_to_string(examples().join(name)).unwrap()).unwrap()
}
