//! A text input with errors that name the file, the line, the key and the reason: TOML parse
//! errors located at the parser's span with a "did you mean" for unknown keys and variants,
//! validation errors at the key's line.

use anyhow::{Context, Result, anyhow};
use serde::de::DeserializeOwned;
use std::path::{Path, PathBuf};
use trackride_core::SpecError;
use trackride_study::input_file;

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

fn line_col(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let col = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

/// "did you mean `x`?" for serde's "unknown field `a`, expected one of `b`, `c`" messages.
pub use trackride_study::key_suggestion::did_you_mean as suggestion;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggests_the_nearest_key() {
        let m = "unknown field `mas_kg`, expected one of `mass_kg`, `pitch_inertia_kg_m2`";
        assert_eq!(suggestion(m), " (did you mean `mass_kg`?)");
        assert_eq!(suggestion("unknown field `zzzz`, expected `mass_kg`"), "");
    }

    #[test]
    fn line_and_column_are_one_based() {
        assert_eq!(line_col("a\nbc\n", 3), (2, 2));
    }
}
