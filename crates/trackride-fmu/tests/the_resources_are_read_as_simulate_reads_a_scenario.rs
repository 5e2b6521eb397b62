//! The FMU reads the scenario in its resources as `trackride simulate` reads a scenario
//! file: a scenario packed with its vehicle, measured terrain and speed file (the files it
//! names in other directories) gives the same stepped motion as the scenario read from
//! where it was written, and a broken, missing or unreadable resource is refused with the
//! file, the key and the reason, each file within the front end's size limits.

use std::path::{Path, PathBuf};
use trackride_core::StepInputs;
use trackride_cosim::Resources;
use trackride_frontend::loading;

fn examples() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../examples")
}

/// A scenario in `dir/case/` naming a measured road and a speed file in `dir/data/` and the
/// paper's vehicle A by its absolute path.
fn scenario(dir: &Path) -> PathBuf {
    let (case, data) = (dir.join("case"), dir.join("data"));
    std::fs::create_dir_all(&case).unwrap();
    std::fs::create_dir_all(&data).unwrap();
    std::fs::copy(examples().join("road-survey.csv"), data.join("road.csv")).unwrap();
    std::fs::write(
        data.join("speed.csv"),
        "t_s,speed_kmh\n0,30\n6,30\n10,20\n14,20\n",
    )
    .unwrap();
    let vehicle = examples()
        .join("paper-vehicle-a.toml")
        .canonicalize()
        .unwrap();
    let path = case.join("s.toml");
    std::fs::write(
        &path,
        format!(
            "vehicle = {:?}\nduration_s = 14.0\n[speed]\nfile = \"../data/speed.csv\"\n\
             [terrain]\nkind = \"measured\"\nfile = \"../data/road.csv\"\nramp_m = 10.0\n",
            vehicle.to_str().unwrap()
        ),
    )
    .unwrap();
    path
}

/// The scenario's files as `trackride fmu` packs them, written into `dir/resources`.
fn packed(scenario: &Path, dir: &Path) -> PathBuf {
    let l = loading::scenario(scenario).unwrap();
    let files = loading::scenario_files(scenario, &l).unwrap();
    assert!(files.terrain.is_some() && files.speed.is_some());
    let resources =
        Resources::new(&files.scenario, files.vehicle, files.terrain, files.speed).unwrap();
    let out = dir.join("resources");
    std::fs::create_dir_all(&out).unwrap();
    for (name, bytes) in &resources.files {
        std::fs::write(out.join(name), bytes).unwrap();
    }
    out
}

#[test]
fn a_packed_scenario_steps_as_the_scenario_read_from_its_files() {
    let tmp = tempfile::tempdir().unwrap();
    let path = scenario(tmp.path());
    let resources = packed(&path, tmp.path());
    let (fmu_run, mut fmu) = trackride_fmu::load(&resources).unwrap();
    let run = loading::scenario(&path).unwrap().run(&path).unwrap();
    let mut reference = run.simulator().unwrap();
    assert_eq!(fmu_run.speed, run.speed, "the speed file");
    assert!(!run.speed.is_constant());
    let h = 1e-3;
    // through the fade-in and the braking from 30 to 20 km/h (6 s to 10 s)
    for k in 1..=8000 {
        let inputs = StepInputs {
            speed_m_s: run.speed.speed_at(k as f64 * h),
            ground_m: None,
        };
        let a = fmu.step(h, &inputs).unwrap().clone();
        let b = reference.step(h, &inputs).unwrap();
        assert_eq!(&a, b, "step {k}");
    }
    assert!(fmu.outputs().pitch_rad != 0.0 && fmu.outputs().distance_m > 50.0);
}

/// The FMU's message when the resources are changed by `spoil`.
fn refused(spoil: impl FnOnce(&Path)) -> String {
    let tmp = tempfile::tempdir().unwrap();
    let resources = packed(&scenario(tmp.path()), tmp.path());
    spoil(&resources);
    match trackride_fmu::load(&resources) {
        Ok(_) => panic!("the spoilt resources were read"),
        Err(why) => why,
    }
}

fn edit(file: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(file).unwrap();
    assert!(
        text.contains(from),
        "fixture: `{from}` not in {}",
        file.display()
    );
    std::fs::write(file, text.replacen(from, to, 1)).unwrap();
}

fn says(message: &str, fragments: &[&str]) {
    for f in fragments {
        assert!(message.contains(f), "the message lacks `{f}`: {message}");
    }
}

#[test]
fn a_bad_resource_is_refused_with_its_file_key_and_reason() {
    says(
        &refused(|r| {
            edit(
                &r.join("scenario.toml"),
                "duration_s = 14.0",
                "duration_s = -1.0",
            )
        }),
        &["scenario.toml:", "duration_s", "-1"],
    );
    says(
        &refused(|r| edit(&r.join("vehicle.toml"), "mass_kg", "mas_kg")),
        &[
            "vehicle.toml:",
            "unknown field `mas_kg`",
            "did you mean `mass_kg`?",
        ],
    );
    says(
        &refused(|r| std::fs::remove_file(r.join("vehicle.toml")).unwrap()),
        &["in the vehicle named by", "cannot read", "vehicle.toml"],
    );
    says(
        &refused(|r| {
            std::fs::remove_file(r.join("terrain.csv")).unwrap();
            std::fs::create_dir(r.join("terrain.csv")).unwrap();
        }),
        &[
            "cannot read the terrain file",
            "terrain.csv",
            "it is a directory",
        ],
    );
    says(
        &refused(|r| edit(&r.join("speed.csv"), "10,20", "10,fast")),
        &["speed.csv:4:", "speed_kmh"],
    );
}
