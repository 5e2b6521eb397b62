//! The FMU archive: `modelDescription.xml`, the shared library for this platform in
//! `binaries/<platform>/`, and the scenario's files in `resources/`, written under a
//! temporary name and renamed into place, so a failure never leaves a partial FMU.

use crate::interface::MODEL_IDENTIFIER;
use crate::resources::Resources;
use std::io::Write;
use std::path::Path;

/// What goes into an FMU.
#[derive(Clone, Debug)]
pub struct FmuContents {
    pub model_description: String,
    /// The `trackride-fmu` shared library built for this platform.
    pub library: Vec<u8>,
    pub resources: Resources,
}

/// The FMI 3.0 platform tuple of this build ("x86_64-linux"), None where FMI names none.
pub fn platform() -> Option<String> {
    let os = match std::env::consts::OS {
        "linux" => "linux",
        "macos" => "darwin",
        "windows" => "windows",
        _ => return None,
    };
    let arch = match std::env::consts::ARCH {
        "x86_64" => "x86_64",
        "aarch64" => "aarch64",
        "x86" => "x86",
        _ => return None,
    };
    Some(format!("{arch}-{os}"))
}

/// The library's file name as cargo builds it here ("libtrackride_fmu.so").
pub fn built_library_name() -> String {
    format!(
        "{}{}{}",
        std::env::consts::DLL_PREFIX,
        MODEL_IDENTIFIER,
        std::env::consts::DLL_SUFFIX
    )
}

/// Write the FMU to `out`.
pub fn write_fmu(out: &Path, contents: &FmuContents) -> std::io::Result<()> {
    let platform = platform().ok_or_else(|| {
        std::io::Error::other(format!(
            "FMI 3.0 names no platform for {}-{}",
            std::env::consts::ARCH,
            std::env::consts::OS
        ))
    })?;
    let name = out
        .file_name()
        .ok_or_else(|| std::io::Error::other("the FMU path names no file"))?;
    let tmp = out.with_file_name(format!(
        ".{}.tmp-{}",
        name.to_string_lossy(),
        std::process::id()
    ));
    let result = (|| {
        let file = std::fs::File::create(&tmp)?;
        let mut zip = zip::ZipWriter::new(std::io::BufWriter::new(file));
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let mut put = |name: &str, bytes: &[u8]| -> std::io::Result<()> {
            zip.start_file(name, options)
                .map_err(std::io::Error::other)?;
            zip.write_all(bytes)
        };
        put(
            "modelDescription.xml",
            contents.model_description.as_bytes(),
        )?;
        let library = format!(
            "binaries/{platform}/{MODEL_IDENTIFIER}{}",
            std::env::consts::DLL_SUFFIX
        );
        put(&library, &contents.library)?;
        for (file, bytes) in &contents.resources.files {
            put(&format!("resources/{file}"), bytes)?;
        }
        zip.finish()
            .map_err(std::io::Error::other)?
            .into_inner()
            .map_err(|e| e.into_error())?
            .sync_all()?;
        std::fs::rename(&tmp, out)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}
