//! `trackride fmu SCENARIO --out FILE.fmu`: the scenario as a self-contained FMI 3.0
//! co-simulation FMU (docs/COSIM.md): its model description, the `trackride-fmu` shared
//! library for this platform, and the scenario, vehicle, measured terrain and speed profile
//! as its resources. The scenario is checked as `simulate` checks it (statics, terrain) first.

use anyhow::{Context, Result, anyhow};
use clap::Args as ClapArgs;
use std::path::PathBuf;
use trackride_cosim::package::built_library_name;
use trackride_cosim::{Description, FmuContents, Resources, model_description, write_fmu};
use trackride_frontend::loading;

/// The communication step the model description advises, s (docs/COSIM.md).
const ADVISED_STEP_S: f64 = 1e-3;

#[derive(ClapArgs)]
pub struct Args {
    /// Scenario file (TOML).
    pub scenario: PathBuf,
    /// The FMU to write.
    #[arg(long)]
    pub out: PathBuf,
    /// The FMU's shared library (default: the one cargo builds beside this program,
    /// `cargo build --release --workspace`).
    #[arg(long)]
    pub library: Option<PathBuf>,
}

/// The shared library beside the running program.
fn default_library() -> Result<PathBuf> {
    let exe = std::env::current_exe().context("cannot find this program's own path")?;
    let dir = exe
        .parent()
        .ok_or_else(|| anyhow!("{} has no directory", exe.display()))?;
    Ok(dir.join(built_library_name()))
}

pub fn run(a: Args) -> Result<()> {
    if a.out.extension().is_none_or(|e| e != "fmu") {
        return Err(anyhow!(
            "--out {}: an FMU's file name ends in .fmu",
            a.out.display()
        ));
    }
    let l = loading::scenario(&a.scenario)?;
    let run = l.run(&a.scenario)?;
    run.simulator()
        .map_err(|e| anyhow!("{}: {e}", a.scenario.display()))?;
    let files = loading::scenario_files(&a.scenario, &l)?;
    let resources = Resources::new(&files.scenario, files.vehicle, files.terrain, files.speed)
        .map_err(|e| anyhow!("{}: {e}", a.scenario.display()))?;
    let library_path = match a.library {
        Some(p) => p,
        None => default_library()?,
    };
    let library = std::fs::read(&library_path).map_err(|e| {
        anyhow!(
            "cannot read the FMU's shared library {}: {e}; build it with `cargo build --release \
             --workspace` (or `cargo build --profile ci -p trackride-fmu` beside a ci build), \
             or name it with --library",
            library_path.display()
        )
    })?;
    let name = if l.scenario.name.is_empty() {
        a.scenario
            .file_stem()
            .map(|s| s.to_string_lossy().into_owned())
            .unwrap_or_else(|| "scenario".into())
    } else {
        l.scenario.name.clone()
    };
    let layout = run.prepared().vehicle.layout;
    let md = model_description(&Description {
        name: &name,
        layout,
        initial_speed_m_s: run.speed.initial_speed_m_s(),
        duration_s: l.scenario.duration_s,
        step_s: ADVISED_STEP_S,
        tool: concat!("trackride ", env!("CARGO_PKG_VERSION")),
    });
    write_fmu(
        &a.out,
        &FmuContents {
            model_description: md,
            library,
            resources,
        },
    )
    .with_context(|| format!("cannot write {}", a.out.display()))?;
    println!(
        "wrote {}: FMI 3.0 co-simulation of {name} ({} stations, {:.1} s of terrain at the \
         scenario's speeds; input speed_m_s starts at {:.3} m/s)",
        a.out.display(),
        layout.count(),
        l.scenario.duration_s,
        run.speed.initial_speed_m_s()
    );
    Ok(())
}
