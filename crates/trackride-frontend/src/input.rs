//! A text input with errors that name the file, the line, the key and the reason: TOML parse
//! errors located at the parser's span with a "did you mean" for unknown keys and variants,
//! validation errors at the key's line.

use anyhow::{Context, Result, anyhow};
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};
use trackride_core::SpecError;
use trackride_study::input_file;
use trackride_study::key_suggestion::line_col;

/// A text input: where it came from (for messages) and its contents.
pub struct Input {
    pub path: PathBuf,
    pub text: String,
}

impl Input {
    /// Reads a TOML input: a regular file of at most `input_file::MAX_TOML_BYTES`.
    pub fn read(path: &Path) -> Result<Input> {
        let text = input_file::read_text(path, input_file::MAX_TOML_BYTES)
            .with_context(|| format!("cannot read {}", path.display()))?;
        Ok(Input {
            path: path.to_path_buf(),
            text,
        })
    }

    /// Parse TOML into `T`; a syntax error, an unknown key (with a "did you mean") or a type
    /// mismatch names the file, line and column.
    pub fn parse_toml<T: DeserializeOwned>(&self) -> Result<T> {
        toml::from_str(&self.text).map_err(|e| {
            let place = e.span().map(|sp| {
                let (line, col) = line_col(&self.text, sp.start);
                format!(":{line}:{col}")
            });
            let message = e.message().to_string();
            anyhow!(
                "{}{}: {}{}",
                self.path.display(),
                place.unwrap_or_default(),
                message,
                suggestion(&message)
            )
        })
    }

    /// A validation error, located at the key's line where it can be found.
    pub fn spec_error(&self, e: &SpecError) -> anyhow::Error {
        let leaf = e.key.rsplit('.').next().unwrap_or(&e.key);
        let line = self.text.lines().position(|l| {
            let l = l.trim_start();
            l.strip_prefix(leaf)
                .is_some_and(|rest| rest.trim_start().starts_with('='))
        });
        match line {
            Some(n) => anyhow!("{}:{}: {e}", self.path.display(), n + 1),
            None => anyhow!("{}: {e}", self.path.display()),
        }
    }
}

/// "did you mean `x`?" for serde's "unknown field `a`, expected one of `b`, `c`" messages.
pub use trackride_study::key_suggestion::did_you_mean as suggestion;
