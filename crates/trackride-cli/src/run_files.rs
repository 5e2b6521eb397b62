//! The files a `simulate` run owns in its output directory, and the terrain file it shares with
//! `trackride terrain`. A run replaces what it writes and removes what an earlier run into the
//! same directory left and this one did not write (charts without `--plots`, a report without
//! `--report`), so the directory never mixes two runs; files it does not own stay.

use crate::files::AtomicFile;
use anyhow::Result;
use std::io::Write;
use std::path::{Path, PathBuf};
use trackride_terrain::{TerrainProfiles, Track};

/// Every file name a run may write.
pub const RUN_FILES: &[&str] = &[
    "timeseries.csv",
    "summary.json",
    "terrain.csv",
    "report.html",
    "displacement.png",
    "displacement.svg",
    "driver_acc.png",
    "driver_acc.svg",
    "psd.png",
    "psd.svg",
    "fdp.png",
    "fdp.svg",
];

/// Removes the run files in `dir` that are not in `written` (by file name). Returns what it
/// removed; a file that cannot be removed is an error naming it.
pub fn remove_stale(dir: &Path, written: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let kept: Vec<&std::ffi::OsStr> = written.iter().filter_map(|p| p.file_name()).collect();
    let mut removed = Vec::new();
    for name in RUN_FILES {
        if kept.iter().any(|k| *k == std::ffi::OsStr::new(name)) {
            continue;
        }
        let path = dir.join(name);
        match std::fs::remove_file(&path) {
            Ok(()) => removed.push(path),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => {
                return Err(anyhow::anyhow!(
                    "cannot remove {} left by an earlier run: {e}",
                    path.display()
                ));
            }
        }
    }
    Ok(removed)
}

/// `terrain.csv`: distance and both tracks, raw and enveloped, m (shortest round-trip text).
pub fn write_terrain_csv(path: &Path, profiles: &TerrainProfiles) -> Result<()> {
    let mut f = AtomicFile::create(path)?;
    writeln!(
        f.file(),
        "distance_m,left_m,right_m,left_enveloped_m,right_enveloped_m"
    )?;
    let (raw, env) = (&profiles.raw, &profiles.enveloped);
    let mut b = ryu::Buffer::new();
    let mut line = String::with_capacity(128);
    for i in 0..raw.len() {
        let row = [
            i as f64 * raw.spacing_m(),
            raw.track(Track::Left)[i],
            raw.track(Track::Right)[i],
            env.track(Track::Left)[i],
            env.track(Track::Right)[i],
        ];
        line.clear();
        for (j, x) in row.iter().enumerate() {
            if j > 0 {
                line.push(',');
            }
            line.push_str(b.format(*x));
        }
        writeln!(f.file(), "{line}")?;
    }
    f.commit()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_run_files_that_were_not_rewritten_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        for name in [
            "timeseries.csv",
            "summary.json",
            "psd.png",
            "fdp.svg",
            "notes.txt",
        ] {
            std::fs::write(dir.path().join(name), "x").unwrap();
        }
        let written = vec![
            dir.path().join("timeseries.csv"),
            dir.path().join("summary.json"),
        ];
        let removed = remove_stale(dir.path(), &written).unwrap();
        assert_eq!(removed.len(), 2, "{removed:?}");
        for (name, there) in [
            ("timeseries.csv", true),
            ("summary.json", true),
            ("psd.png", false),
            ("fdp.svg", false),
            ("notes.txt", true),
        ] {
            assert_eq!(dir.path().join(name).exists(), there, "{name}");
        }
    }
}
