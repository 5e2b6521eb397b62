//! SIGINT and SIGTERM: remove the temporary outputs of the run in progress, then exit with
//! 128 + the signal's number, as a shell reports a process the signal ended. (SIGKILL cannot
//! be caught: the next run into the same place removes what such a run left, `run_dir`.)

use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// Temporary paths to remove if the process is interrupted.
static PENDING: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn pending() -> MutexGuard<'static, Vec<PathBuf>> {
    PENDING
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner())
}

/// Start the thread that waits for SIGINT and SIGTERM. Without it (it could not be started)
/// the signals end the process as usual and the next run removes what is left.
pub fn install() {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM]) else {
        return;
    };
    let _ = std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                // held until the exit: a run cannot swap its outputs in meanwhile
                let paths = pending();
                for p in paths.iter() {
                    let _ = std::fs::remove_dir_all(p).or_else(|_| std::fs::remove_file(p));
                }
                std::process::exit(128 + signal);
            }
        });
}

/// Remove `path` if the process is interrupted before `unregister(path)`.
pub fn register(path: &Path) {
    pending().push(path.to_path_buf());
}

pub fn unregister(path: &Path) {
    pending().retain(|p| p != path);
}

/// Run `f` with the list of pending paths; an interruption waits until `f` is done, so a
/// step such as swapping a run's outputs in is never cut in two.
pub fn while_holding<R>(f: impl FnOnce(&mut Vec<PathBuf>) -> R) -> R {
    f(&mut pending())
}
