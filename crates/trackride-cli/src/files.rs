//! Reading input files with errors that name the file, the key and the reason, and writing
//! outputs atomically (temporary file, then rename).

use anyhow::{Context, Result, anyhow};
use serde::de::DeserializeOwned;
use std::fs;
use std::io::Write;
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
                trackride_study::key_suggestion::did_you_mean(&message)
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

/// Write `bytes` to `path` atomically.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    f.file()
        .write_all(bytes)
        .with_context(|| format!("cannot write {}", path.display()))?;
    f.commit()
}

/// A file written under a temporary name and renamed into place on `commit`; dropped
/// without commit, it is removed.
pub struct AtomicFile {
    tmp: PathBuf,
    dest: PathBuf,
    file: Option<std::io::BufWriter<fs::File>>,
}

impl AtomicFile {
    pub fn create(dest: &Path) -> Result<AtomicFile> {
        let name = dest
            .file_name()
            .ok_or_else(|| anyhow!("{} is not a file name", dest.display()))?;
        let tmp = dest.with_file_name(format!(
            ".{}.tmp-{}",
            name.to_string_lossy(),
            std::process::id()
        ));
        let file =
            fs::File::create(&tmp).with_context(|| format!("cannot create {}", tmp.display()))?;
        Ok(AtomicFile {
            tmp,
            dest: dest.to_path_buf(),
            file: Some(std::io::BufWriter::with_capacity(1 << 20, file)),
        })
    }
    pub fn file(&mut self) -> &mut std::io::BufWriter<fs::File> {
        self.file.as_mut().expect("file is open until commit")
    }
    /// Flush and rename. No fsync: the rename protects readers from a run that fails or is
    /// killed, which is the point; forcing a 50 MB time series to disk would triple the wall
    /// time of a run for protection against power loss only. A previous file of the name is
    /// removed first: renaming over it makes ext4 (`auto_da_alloc`) start writing the new
    /// file back before the rename returns, 20-30 ms for a 30 MB time series. A reader never
    /// sees a partial file, but may briefly find none, and a rename that then fails leaves
    /// none rather than the old one (the error names the file).
    pub fn commit(mut self) -> Result<()> {
        let f = self.file.take().expect("file is open until commit");
        f.into_inner()
            .map_err(|e| anyhow!("cannot write {}: {}", self.dest.display(), e.error()))?;
        // a failure here (other than "not found") shows up again, named, in the rename
        let _ = fs::remove_file(&self.dest);
        fs::rename(&self.tmp, &self.dest)
            .with_context(|| format!("cannot write {}", self.dest.display()))
    }
}

impl Drop for AtomicFile {
    fn drop(&mut self) {
        if self.file.take().is_some() {
            let _ = fs::remove_file(&self.tmp);
        }
    }
}

/// Create the output directory; remember whether we made it, to remove it again on failure.
pub struct OutputDir {
    pub path: PathBuf,
    created: bool,
    keep: bool,
}

impl OutputDir {
    pub fn create(path: &Path) -> Result<OutputDir> {
        let created = !path.exists();
        fs::create_dir_all(path)
            .with_context(|| format!("cannot create the output directory {}", path.display()))?;
        Ok(OutputDir {
            path: path.to_path_buf(),
            created,
            keep: false,
        })
    }
    pub fn join(&self, name: &str) -> PathBuf {
        self.path.join(name)
    }
    pub fn keep(mut self) {
        self.keep = true;
    }
}

impl Drop for OutputDir {
    fn drop(&mut self) {
        if self.created && !self.keep {
            let _ = fs::remove_dir(&self.path);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_are_one_based() {
        assert_eq!(line_col("a\nbc\n", 3), (2, 2));
    }
}
