//! What the command-line tests share: the repository and its examples, the built binary run
//! in a directory, and the checks of how a run ended.
#![allow(dead_code)] // each test binary uses a part of it

use std::ffi::OsStr;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root.
pub fn repo() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// The shipped examples, as an absolute path.
pub fn examples() -> PathBuf {
    repo().join("examples").canonicalize().unwrap()
}

/// The `trackride` binary with `args`, run in `cwd` to its end.
pub fn trackride<S: AsRef<OsStr>>(args: &[S], cwd: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

pub fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A successful run's standard output; a failed one fails the test with its messages.
pub fn ok(o: &Output) -> String {
    let (out, err) = (String::from_utf8_lossy(&o.stdout), stderr(o));
    assert!(o.status.success(), "failed: {err}\n{out}");
    out.into_owned()
}

/// A failing run: non-zero exit, no panic, and every expected fragment in the message.
pub fn fails_with(o: &Output, fragments: &[&str]) {
    let e = stderr(o);
    assert!(
        !o.status.success(),
        "expected failure, got success; stderr: {e}"
    );
    assert!(!e.contains("panicked"), "panic: {e}");
    for f in fragments {
        assert!(e.contains(f), "message lacks `{f}`: {e}");
    }
}

/// `s.toml` in `dir`: a scenario driving `vehicle`, with extra TOML.
pub fn scenario(dir: &Path, vehicle: &Path, extra: &str) -> PathBuf {
    let p = dir.join("s.toml");
    std::fs::write(
        &p,
        format!("vehicle = {:?}\n{extra}", vehicle.to_str().unwrap()),
    )
    .unwrap();
    p
}
