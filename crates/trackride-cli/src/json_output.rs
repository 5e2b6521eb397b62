//! JSON for outputs and `--json` printing, checked first: a NaN or infinity would be written
//! as `null` (a number that means nothing, silently), so it is an error naming the field.

use anyhow::{Result, anyhow};
use serde::Serialize;
use std::path::Path;

/// `value` as pretty JSON, or an error naming `what` (a file or an output) and the field.
pub fn pretty<T: Serialize + ?Sized>(value: &T, what: &Path) -> Result<String> {
    finite(value, what)?;
    Ok(serde_json::to_string_pretty(value)?)
}

/// Ok when every number in `value` is finite, else an error naming `what` and the field.
pub fn finite<T: Serialize + ?Sized>(value: &T, what: &Path) -> Result<()> {
    let root = what
        .file_stem()
        .map_or_else(|| "output".into(), |s| s.to_string_lossy().into_owned());
    trackride_scenario::finite::check(value, &root)
        .map_err(|e| anyhow!("{}: not written: {e}", what.display()))
}
