//! Input files read with bounds. A path that is not a regular file (a device such as
//! `/dev/zero`, a pipe, a directory) or that is larger than its limit is refused before it is
//! read, and a file that grows while it is read stops at the limit, so no input makes a
//! command read forever or allocate without bound.

use std::fs::File;
use std::io::{self, Read};
use std::path::Path;

/// Largest TOML input (vehicle, scenario, study, calibration): far above any real one (a few kB).
pub const MAX_TOML_BYTES: u64 = 16 << 20;
/// Largest JSON document read back (a run's `summary.json`, a study's `study.json`, a shard's
/// record): the TOML inputs' limit, as these too are a few kB.
pub const MAX_JSON_BYTES: u64 = MAX_TOML_BYTES;
/// Largest CSV or JSON Lines input (a measured profile, a time series to analyse, a study's
/// `results.jsonl`).
pub const MAX_CSV_BYTES: u64 = 4 << 30;

/// `limit` as a person reads it: "16 MiB", "4 GiB".
fn size_text(bytes: u64) -> String {
    if bytes >= 1 << 30 && bytes.is_multiple_of(1 << 30) {
        format!("{} GiB", bytes >> 30)
    } else if bytes >= 1 << 20 {
        format!("{:.0} MiB", bytes as f64 / (1u64 << 20) as f64)
    } else {
        format!("{bytes} bytes")
    }
}

fn too_large(size: u64, limit: u64) -> io::Error {
    io::Error::new(
        io::ErrorKind::InvalidData,
        format!(
            "it is {}, over the {} limit for this kind of input",
            size_text(size),
            size_text(limit)
        ),
    )
}

/// Opens `path` for reading at most `limit` bytes: it must be a regular file (after symbolic
/// links) no larger than `limit`.
pub fn open(path: &Path, limit: u64) -> io::Result<impl Read + use<>> {
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a directory"
        } else {
            "not a regular file (a device, a pipe or a socket)"
        };
        return Err(io::Error::new(
            io::ErrorKind::InvalidInput,
            format!("it is {what}"),
        ));
    }
    if meta.len() > limit {
        return Err(too_large(meta.len(), limit));
    }
    Ok(Bounded {
        inner: File::open(path)?.take(limit + 1),
        read: 0,
        limit,
    })
}

/// The whole of a text file, within `limit` bytes.
pub fn read_text(path: &Path, limit: u64) -> io::Result<String> {
    let mut text = String::new();
    open(path, limit)?.read_to_string(&mut text)?;
    Ok(text)
}

/// The whole of a file, within `limit` bytes.
pub fn read_bytes(path: &Path, limit: u64) -> io::Result<Vec<u8>> {
    let mut bytes = Vec::new();
    open(path, limit)?.read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// A reader that fails once more than `limit` bytes came (the file grew after it was opened).
struct Bounded<R> {
    inner: R,
    read: u64,
    limit: u64,
}

impl<R: Read> Read for Bounded<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.read += n as u64;
        if self.read > self.limit {
            return Err(too_large(self.read, self.limit));
        }
        Ok(n)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn devices_directories_and_large_files_are_refused() {
        let e = read_text(Path::new("/dev/zero"), MAX_TOML_BYTES).unwrap_err();
        assert!(e.to_string().contains("not a regular file"), "{e}");
        let dir = tempfile::tempdir().unwrap();
        let e = read_text(dir.path(), MAX_TOML_BYTES).unwrap_err();
        assert!(e.to_string().contains("directory"), "{e}");
        let big = dir.path().join("big.toml");
        std::fs::write(&big, vec![b'#'; 2000]).unwrap();
        let e = read_text(&big, 1000).unwrap_err();
        assert!(e.to_string().contains("over the 1000 bytes limit"), "{e}");
        assert_eq!(read_text(&big, 2000).unwrap().len(), 2000);
        let e = read_bytes(&big, 1999).unwrap_err();
        assert!(e.to_string().contains("over the 1999 bytes limit"), "{e}");
        assert_eq!(read_bytes(&big, 2000).unwrap(), vec![b'#'; 2000]);
        assert_eq!(size_text(MAX_TOML_BYTES), "16 MiB");
        assert_eq!(size_text(MAX_JSON_BYTES), "16 MiB");
        assert_eq!(size_text(MAX_CSV_BYTES), "4 GiB");
    }

    #[test]
    fn a_file_that_grows_after_it_is_opened_stops_at_the_limit() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("growing.csv");
        std::fs::write(&path, vec![b'1'; 100]).unwrap();
        let mut reader = open(&path, 150).unwrap();
        // within the limit when opened, over it when read
        std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .unwrap()
            .write_all(&[b'2'; 100])
            .unwrap();
        let mut got = Vec::new();
        let e = reader.read_to_end(&mut got).unwrap_err();
        assert!(e.to_string().contains("over the 150 bytes limit"), "{e}");
        assert!(
            got.len() <= 151,
            "read {} bytes past a 150-byte limit",
            got.len()
        );
    }
}
