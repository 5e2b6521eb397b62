//! A run's output directory, replaced whole or not at all.
//!
//! A run writes into a fresh temporary directory beside its `--out` directory
//! (`.NAME.tmp-PID`), and on success one rename swaps it in (Linux: `renameat2` with
//! `RENAME_EXCHANGE`; elsewhere two renames in a row), so a reader finds the previous run's
//! outputs or this run's, never a mix, and a run that fails or is killed leaves the previous
//! ones untouched. A lock file beside it (`.NAME.lock`, held with `flock` while the run lasts,
//! released by the system if the process dies) keeps a second run out while one is writing.
//! Temporary directories of runs that died (kill -9) are removed by the next run into the same
//! place; those of a run stopped by SIGINT or SIGTERM by the run itself ([`crate::interrupt`]).
//!
//! A directory that holds anything else than the outputs of a trackride run, and was not made
//! by one, is refused rather than replaced. Files a user adds to a run directory later (notes,
//! an analysis) are carried over into each new run's outputs; the run's own files (the CSV and
//! JSON outputs, charts, `report.html`) are replaced, and those the new run does not write go.

use crate::interrupt;
use anyhow::{Context, Result, anyhow};
use std::fs::{self, File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

/// File in every run directory that marks it as one trackride may replace.
pub const MARKER: &str = ".trackride-run";

/// Names a run directory written before the marker existed may hold.
fn is_run_output(name: &str) -> bool {
    matches!(
        name,
        "timeseries.csv" | "timeseries.parquet" | "summary.json" | "terrain.csv" | "report.html"
    ) || name.ends_with(".png")
        || name.ends_with(".svg")
        || (name.starts_with('.') && name.contains(".tmp-"))
}

/// The output directory of one run, being written.
pub struct RunDir {
    /// Where the outputs end up.
    target: PathBuf,
    /// Where they are written until `commit`.
    tmp: PathBuf,
    /// Held until the run ends: the lock against a concurrent run.
    _lock: File,
    committed: bool,
}

impl RunDir {
    /// Lock `target` for this run, check that it may be replaced, remove the temporary
    /// directories of runs that died, and open a fresh temporary directory to write in.
    pub fn create(target: &Path) -> Result<RunDir> {
        let name = target
            .file_name()
            .and_then(|n| n.to_str())
            .filter(|n| !n.is_empty())
            .ok_or_else(|| {
                anyhow!(
                    "{}: the output directory must end in a directory name",
                    target.display()
                )
            })?
            .to_string();
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        fs::create_dir_all(&parent)
            .with_context(|| format!("cannot create the directory {}", parent.display()))?;
        let lock_path = parent.join(format!(".{name}.lock"));
        let lock = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&lock_path)
            .with_context(|| format!("cannot create the lock file {}", lock_path.display()))?;
        match lock.try_lock() {
            Ok(()) => {}
            Err(fs::TryLockError::WouldBlock) => {
                return Err(anyhow!(
                    "{}: another trackride run is writing there (it holds {}): wait for it to \
                     finish, or give another --out",
                    target.display(),
                    lock_path.display()
                ));
            }
            Err(fs::TryLockError::Error(e)) => {
                return Err(anyhow!("cannot lock {}: {e}", lock_path.display()));
            }
        }
        check_replaceable(target)?;
        // we hold the lock: every temporary directory of this name belongs to a dead run
        remove_stale(&parent, &name);
        let tmp = parent.join(format!(".{name}.tmp-{}", std::process::id()));
        interrupt::register(&tmp);
        let made = fs::create_dir(&tmp)
            .and_then(|()| fs::write(tmp.join(MARKER), b"trackride run outputs\n"));
        if let Err(e) = made {
            let _ = fs::remove_dir_all(&tmp);
            interrupt::unregister(&tmp);
            return Err(anyhow!("cannot create {}: {e}", tmp.display()));
        }
        Ok(RunDir {
            target: target.to_path_buf(),
            tmp,
            _lock: lock,
            committed: false,
        })
    }

    /// The directory to write the outputs in (until `commit`).
    pub fn path(&self) -> &Path {
        &self.tmp
    }

    /// Where `name` is written until `commit`.
    pub fn join(&self, name: &str) -> PathBuf {
        self.tmp.join(name)
    }

    /// Where `name` ends up: the path messages name.
    pub fn shown(&self, name: &str) -> PathBuf {
        self.target.join(name)
    }

    /// A new buffered file `name` in the run; its errors name its final path.
    pub fn create_file(&self, name: &str) -> Result<OutputFile> {
        OutputFile::open(&self.join(name), self.shown(name))
    }

    /// Write the whole of `name`.
    pub fn write(&self, name: &str, bytes: &[u8]) -> Result<()> {
        let mut f = self.create_file(name)?;
        f.writer().write_all(bytes).map_err(|e| f.error(e))?;
        f.finish()
    }

    /// Swap the new outputs in, in one step, and remove the previous ones.
    pub fn commit(mut self) -> Result<()> {
        // the marker names the run's own files, so that the next run replaces them and
        // carries over only the files added after it
        let own = own_files(&self.tmp)
            .with_context(|| format!("cannot list the outputs in {}", self.tmp.display()))?;
        fs::write(self.tmp.join(MARKER), marker_text(&own))
            .with_context(|| format!("cannot write {}", self.tmp.join(MARKER).display()))?;
        let swapped = interrupt::while_holding(|pending| -> Result<Option<PathBuf>> {
            if !self.target.exists() {
                fs::rename(&self.tmp, &self.target).with_context(|| {
                    format!("cannot move the outputs to {}", self.target.display())
                })?;
                return Ok(None);
            }
            check_replaceable(&self.target)?;
            carry_over(&self.target, &self.tmp).with_context(|| {
                format!(
                    "cannot keep the files in {} that are not a run's outputs",
                    self.target.display()
                )
            })?;
            match exchange(&self.tmp, &self.target) {
                Ok(()) => Ok(Some(self.tmp.clone())),
                Err(_) => {
                    // no atomic exchange here: the old directory steps aside first
                    let old = self
                        .tmp
                        .with_extension(format!("old-{}", std::process::id()));
                    pending.push(old.clone());
                    fs::rename(&self.target, &old)
                        .and_then(|()| fs::rename(&self.tmp, &self.target))
                        .with_context(|| {
                            format!("cannot move the outputs to {}", self.target.display())
                        })?;
                    Ok(Some(old))
                }
            }
        })?;
        self.committed = true;
        // the previous outputs, now under the temporary name
        if let Some(old) = swapped {
            let _ = fs::remove_dir_all(&old);
            interrupt::unregister(&old);
        }
        interrupt::unregister(&self.tmp);
        Ok(())
    }
}

impl Drop for RunDir {
    /// A run that did not commit leaves nothing: its temporary directory goes.
    fn drop(&mut self) {
        if !self.committed {
            let _ = fs::remove_dir_all(&self.tmp);
            interrupt::unregister(&self.tmp);
        }
    }
}

/// A file of a run being written; errors name where it ends up.
pub struct OutputFile {
    writer: BufWriter<File>,
    shown: PathBuf,
}

impl OutputFile {
    /// A file on `device` (tests: `/dev/full` for a full disk) shown as `shown`.
    #[cfg(test)]
    pub fn to_device(device: &Path, shown: PathBuf) -> OutputFile {
        let file = File::options()
            .write(true)
            .open(device)
            .expect("the device opens");
        OutputFile {
            writer: BufWriter::with_capacity(1 << 20, file),
            shown,
        }
    }

    /// A plain file at `path`, outside any run directory (benchmarks' scratch files).
    pub fn create(path: &Path) -> Result<OutputFile> {
        OutputFile::open(path, path.to_path_buf())
    }

    fn open(path: &Path, shown: PathBuf) -> Result<OutputFile> {
        let file =
            File::create(path).with_context(|| format!("cannot create {}", shown.display()))?;
        Ok(OutputFile {
            writer: BufWriter::with_capacity(1 << 20, file),
            shown,
        })
    }

    pub fn writer(&mut self) -> &mut BufWriter<File> {
        &mut self.writer
    }

    /// The error of a failed write, naming the file.
    pub fn error(&self, e: std::io::Error) -> anyhow::Error {
        anyhow!("cannot write {}: {e}", self.shown.display())
    }

    /// Flush the buffer; a full disk is reported here at the latest. No fsync: the swap
    /// protects readers from a run that fails or is killed, which is the point; forcing a
    /// 50 MB time series to disk would triple a run's wall time against power loss only.
    pub fn finish(self) -> Result<()> {
        let shown = self.shown;
        self.writer
            .into_inner()
            .map(drop)
            .map_err(|e| anyhow!("cannot write {}: {}", shown.display(), e.error()))
    }
}

/// `target` may be replaced: absent, an empty directory, or one that holds the outputs of a
/// trackride run.
fn check_replaceable(target: &Path) -> Result<()> {
    let meta = match fs::symlink_metadata(target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(anyhow!("cannot read {}: {e}", target.display())),
        Ok(m) => m,
    };
    if !meta.is_dir() {
        return Err(anyhow!(
            "{} exists and is not a directory: give another --out",
            target.display()
        ));
    }
    let entries = fs::read_dir(target)
        .with_context(|| format!("cannot read the directory {}", target.display()))?;
    let mut foreign = None;
    for entry in entries {
        let entry = entry.with_context(|| format!("cannot read {}", target.display()))?;
        let name = entry.file_name().to_string_lossy().into_owned();
        if name == MARKER {
            return Ok(());
        }
        let is_file = entry.file_type().map(|t| t.is_file()).unwrap_or(false);
        if foreign.is_none() && !(is_file && is_run_output(&name)) {
            foreign = Some(name);
        }
    }
    match foreign {
        None => Ok(()),
        Some(name) => Err(anyhow!(
            "{} holds `{name}`, which is not the output of a trackride run: a run replaces its \
             whole output directory, so give another --out (or empty this one)",
            target.display()
        )),
    }
}

/// Link (or copy) into the new outputs `to` everything in the previous ones `from` that is not
/// a run's output and that this run did not write, so a user's notes or analyses in a run
/// directory survive the swap. The previous directory is left as it was: if the run dies
/// before the swap, nothing is lost.
fn carry_over(from: &Path, to: &Path) -> std::io::Result<()> {
    // the files the run that made `from` wrote (none listed in a marker without a list, or in
    // one that is not a small text file)
    let marker = trackride_study::input_file::read_text(
        &from.join(MARKER),
        trackride_study::input_file::MAX_TOML_BYTES,
    )
    .unwrap_or_default();
    let written: Vec<&str> = marker.lines().skip(1).collect();
    for entry in fs::read_dir(from)? {
        let entry = entry?;
        let name = entry.file_name();
        let text = name.to_string_lossy();
        let kind = entry.file_type()?;
        let dest = to.join(&name);
        if text == MARKER
            || is_run_output(&text)
            || written.contains(&text.as_ref())
            || fs::symlink_metadata(&dest).is_ok()
        {
            continue;
        }
        copy_entry(&entry.path(), &dest, kind)?;
    }
    Ok(())
}

/// The names in a run's temporary directory, the marker left out, sorted.
fn own_files(dir: &Path) -> std::io::Result<Vec<String>> {
    let mut names = Vec::new();
    for entry in fs::read_dir(dir)? {
        let name = entry?.file_name().to_string_lossy().into_owned();
        if name != MARKER {
            names.push(name);
        }
    }
    names.sort();
    Ok(names)
}

/// The marker's text: its first line, then the run's own files one a line.
fn marker_text(own: &[String]) -> String {
    let mut text = String::from("trackride run outputs\n");
    for name in own {
        text.push_str(name);
        text.push('\n');
    }
    text
}

/// A hard link of a file (a copy across file systems), a new symlink of a symlink, and a new
/// directory of links of a directory's contents.
fn copy_entry(from: &Path, to: &Path, kind: fs::FileType) -> std::io::Result<()> {
    if kind.is_symlink() {
        #[cfg(unix)]
        return std::os::unix::fs::symlink(fs::read_link(from)?, to);
        #[cfg(not(unix))]
        return fs::copy(from, to).map(|_| ());
    }
    if kind.is_dir() {
        fs::create_dir(to)?;
        for entry in fs::read_dir(from)? {
            let entry = entry?;
            copy_entry(
                &entry.path(),
                &to.join(entry.file_name()),
                entry.file_type()?,
            )?;
        }
        return Ok(());
    }
    fs::hard_link(from, to).or_else(|_| fs::copy(from, to).map(|_| ()))
}

/// Remove the temporary directories `.NAME.tmp-*` (and `.NAME.tmp-*.old-*`) in `parent`.
fn remove_stale(parent: &Path, name: &str) {
    let prefix = format!(".{name}.tmp-");
    let Ok(entries) = fs::read_dir(parent) else {
        return;
    };
    for entry in entries.flatten() {
        if entry.file_name().to_string_lossy().starts_with(&prefix) {
            let p = entry.path();
            let _ = fs::remove_dir_all(&p).or_else(|_| fs::remove_file(&p));
        }
    }
}

/// Exchange two directories in one atomic step.
#[cfg(target_os = "linux")]
fn exchange(a: &Path, b: &Path) -> std::io::Result<()> {
    use std::ffi::CString;
    use std::os::unix::ffi::OsStrExt;
    let a = CString::new(a.as_os_str().as_bytes())?;
    let b = CString::new(b.as_os_str().as_bytes())?;
    // SAFETY: `a` and `b` are NUL-terminated strings that outlive the call, which only reads
    // them; renameat2 takes no other pointer.
    let r = unsafe {
        libc::syscall(
            libc::SYS_renameat2,
            libc::AT_FDCWD,
            a.as_ptr(),
            libc::AT_FDCWD,
            b.as_ptr(),
            libc::RENAME_EXCHANGE,
        )
    };
    if r == 0 {
        Ok(())
    } else {
        Err(std::io::Error::last_os_error())
    }
}

#[cfg(not(target_os = "linux"))]
fn exchange(_: &Path, _: &Path) -> std::io::Result<()> {
    Err(std::io::Error::from(std::io::ErrorKind::Unsupported))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn a_committed_run_replaces_the_previous_one_whole() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("run");
        let first = RunDir::create(&out).unwrap();
        first.write("timeseries.csv", b"1").unwrap();
        first.write("summary.json", b"{}").unwrap();
        assert!(!out.exists(), "nothing appears before the commit");
        first.commit().unwrap();
        assert_eq!(listing(&out), [MARKER, "summary.json", "timeseries.csv"]);
        // a file of the user's in the run directory
        fs::write(out.join("notes.txt"), b"mine").unwrap();

        // a run's own file that the next run does not write goes with the swap
        let second = RunDir::create(&out).unwrap();
        second.write("summary.json", b"{\"new\":1}").unwrap();
        assert_eq!(
            fs::read(out.join("timeseries.csv")).unwrap(),
            b"1",
            "old outputs until the commit"
        );
        second.commit().unwrap();
        assert_eq!(listing(&out), [MARKER, "notes.txt", "summary.json"]);
        assert_eq!(fs::read(out.join("notes.txt")).unwrap(), b"mine");
        assert_eq!(fs::read(out.join("summary.json")).unwrap(), b"{\"new\":1}");
        assert_eq!(
            listing(tmp.path()),
            [".run.lock", "run"],
            "no temporary directory is left"
        );
    }

    #[test]
    fn a_run_that_fails_leaves_the_previous_outputs_and_no_temporary_files() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("run");
        let first = RunDir::create(&out).unwrap();
        first.write("summary.json", b"old").unwrap();
        first.commit().unwrap();
        let failed = RunDir::create(&out).unwrap();
        failed.write("summary.json", b"new").unwrap();
        drop(failed);
        assert_eq!(fs::read(out.join("summary.json")).unwrap(), b"old");
        assert_eq!(listing(tmp.path()), [".run.lock", "run"]);
    }

    #[test]
    fn a_second_run_into_the_same_directory_is_refused_while_the_first_writes() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("run");
        let first = RunDir::create(&out).unwrap();
        let e = RunDir::create(&out).err().unwrap().to_string();
        assert!(e.contains("another trackride run is writing there"), "{e}");
        first.commit().unwrap();
        RunDir::create(&out).unwrap().commit().unwrap();
    }

    #[test]
    fn the_temporary_directory_of_a_dead_run_is_removed_by_the_next() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("run");
        let dead = tmp.path().join(".run.tmp-999999999");
        fs::create_dir(&dead).unwrap();
        fs::write(dead.join("timeseries.csv"), vec![b'1'; 4096]).unwrap();
        RunDir::create(&out).unwrap().commit().unwrap();
        assert!(!dead.exists());
    }

    #[test]
    fn a_directory_of_other_files_is_not_replaced() {
        let tmp = tempfile::tempdir().unwrap();
        let out = tmp.path().join("mine");
        fs::create_dir(&out).unwrap();
        fs::write(out.join("thesis.tex"), b"keep me").unwrap();
        let e = RunDir::create(&out).err().unwrap().to_string();
        assert!(e.contains("thesis.tex"), "{e}");
        assert_eq!(fs::read(out.join("thesis.tex")).unwrap(), b"keep me");
        // a directory of an earlier version's outputs (no marker) is replaced
        let old = tmp.path().join("old");
        fs::create_dir(&old).unwrap();
        fs::write(old.join("timeseries.csv"), b"t\n").unwrap();
        fs::write(old.join(".timeseries.csv.tmp-4242"), b"t\n").unwrap();
        RunDir::create(&old).unwrap().commit().unwrap();
        assert_eq!(listing(&old), [MARKER]);
    }

    #[test]
    fn a_write_error_names_the_final_path() {
        let mut f =
            OutputFile::to_device(Path::new("/dev/full"), PathBuf::from("out/run/terrain.csv"));
        f.writer().write_all(&[b'x'; 100]).unwrap();
        let e = f.finish().unwrap_err().to_string();
        assert!(e.starts_with("cannot write out/run/terrain.csv: "), "{e}");
        assert!(e.contains("No space left"), "{e}");
    }
}
