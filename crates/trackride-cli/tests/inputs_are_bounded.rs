//! Every input is validated and every piece of work bounded: values that parse but mean
//! nothing (1e300, 1e-300) fail with their plausible range, inputs that would run for hours
//! or write gigabytes fail with the limit and how to raise it, devices and oversized files
//! are refused before they are read, the run's name never leaves `out/`, no non-finite number
//! reaches an output, and a measured profile is used at its own resolution. Each failure
//! exits 1, names the file, and leaves no output behind.

mod common;

use common::{examples, scenario, stderr, trackride};
use std::path::{Path, PathBuf};
use std::process::Output;

/// Exit 1, no panic, every fragment in the message.
fn fails_with(o: &Output, fragments: &[&str]) {
    assert_eq!(o.status.code(), Some(1), "expected exit 1: {}", stderr(o));
    common::fails_with(o, fragments);
}

/// `s.toml` in `dir`: the paper's vehicle A and `body`.
fn paper_scenario(dir: &Path, body: &str) -> PathBuf {
    scenario(dir, &examples().join("paper-vehicle-a.toml"), body)
}

fn simulate(dir: &Path, body: &str) -> Output {
    let s = paper_scenario(dir, body);
    trackride(&["simulate", s.to_str().unwrap(), "--out", "run"], dir)
}

/// Nothing was written: no output directory, no temporary one.
fn nothing_written(dir: &Path) {
    let left: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| n == "run" || n.contains(".tmp-"))
        .collect();
    assert!(left.is_empty(), "left behind: {left:?}");
}

#[test]
fn implausible_values_fail_with_their_range() {
    let tmp = tempfile::tempdir().unwrap();
    for (body, key, range) in [
        (
            "[output]\nrate_hz = 1e-300\n",
            "output.rate_hz",
            "50 to 10000 Hz",
        ),
        (
            "[output]\nrate_hz = 1e9\n",
            "output.rate_hz",
            "50 to 10000 Hz",
        ),
        (
            "[terrain]\nspacing_m = 1e300\n",
            "terrain.spacing_m",
            "0.001 to 1 m",
        ),
        (
            "[terrain]\nvariance_m2 = 1e300\n",
            "terrain.variance_m2",
            "1e-8 to 1 m²",
        ),
        (
            "[terrain]\nn00_cycles_per_m = 1e300\n",
            "terrain.n00_cycles_per_m",
            "cycles/m",
        ),
        (
            "[terrain.envelope]\npitch_m = 1e300\n",
            "terrain.envelope.pitch_m",
            "0.01 to 2 m",
        ),
        (
            "[terrain.envelope]\nkind = \"moving-average\"\nwindow_m = 1e9\n",
            "terrain.envelope.window_m",
            "0.001 to 100 m",
        ),
        (
            "[[terrain.obstacles]]\nkind = \"half-round\"\nat_m = 60.0\nheight_m = 1e50\n",
            "terrain.obstacles[0].height_m",
            "0 to 2 m",
        ),
        ("speed_kmh = 1e300\n", "speed_kmh", "0.5 to 150 km/h"),
    ] {
        fails_with(&simulate(tmp.path(), body), &["s.toml", key, range]);
        nothing_written(tmp.path());
    }
}

#[test]
fn work_beyond_the_limits_fails_with_the_limit_and_how_to_raise_it() {
    let tmp = tempfile::tempdir().unwrap();
    // 10 kHz for an hour: 36 million rows (about 25 GB of CSV)
    fails_with(
        &simulate(
            tmp.path(),
            "duration_s = 3600.0\n[output]\nrate_hz = 10000.0\n",
        ),
        &[
            "s.toml",
            "36000001 output samples",
            "limit of 2000000",
            "output.max_samples",
        ],
    );
    nothing_written(tmp.path());
    // the command line's overrides are held to the same limits
    let s = paper_scenario(tmp.path(), "[output]\nrate_hz = 10000.0\n");
    fails_with(
        &trackride(
            &[
                "simulate",
                s.to_str().unwrap(),
                "--duration",
                "3600",
                "--out",
                "run",
            ],
            tmp.path(),
        ),
        &["s.toml", "output.max_samples"],
    );
    fails_with(
        &trackride(
            &[
                "simulate",
                s.to_str().unwrap(),
                "--speed-kmh",
                "1e300",
                "--out",
                "run",
            ],
            tmp.path(),
        ),
        &["--speed-kmh", "0.5 to 150 km/h"],
    );
    // an obstacle the run never reaches
    fails_with(
        &simulate(
            tmp.path(),
            "duration_s = 10.0\n[[terrain.obstacles]]\nkind = \"step\"\nat_m = 600.0\nheight_m = 0.1\n",
        ),
        &[
            "s.toml",
            "terrain.obstacles[0].at_m",
            "past the end of the course",
        ],
    );
    nothing_written(tmp.path());
}

#[test]
fn devices_and_oversized_files_are_refused_before_they_are_read() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    std::fs::write(dir.join("z.toml"), "vehicle = \"/dev/zero\"\n").unwrap();
    fails_with(
        &trackride(&["simulate", "z.toml", "--out", "run"], dir),
        &["/dev/zero", "not a regular file"],
    );
    fails_with(
        &simulate(
            dir,
            "[terrain]\nkind = \"measured\"\nfile = \"/dev/zero\"\n",
        ),
        &["/dev/zero", "not a regular file"],
    );
    fails_with(
        &trackride(
            &["simulate", "--terrain-file", "/dev/zero", "--out", "run"],
            dir,
        ),
        &["/dev/zero", "not a regular file"],
    );
    fails_with(
        &trackride(&["comfort", "/dev/zero", "--column", "a"], dir),
        &["/dev/zero", "not a regular file"],
    );
    // a sparse 20 MiB vehicle file: refused by its size, not read
    let big = std::fs::File::create(dir.join("big.toml")).unwrap();
    big.set_len(20 << 20).unwrap();
    fails_with(
        &trackride(&["static", "big.toml"], dir),
        &["big.toml", "20 MiB, over the 16 MiB limit"],
    );
    nothing_written(dir);
}

#[test]
fn the_name_names_a_directory_in_out_and_nothing_else() {
    let tmp = tempfile::tempdir().unwrap();
    let work = tmp.path().join("a/b");
    std::fs::create_dir_all(&work).unwrap();
    for name in ["../../x", "/tmp/trackride-name-test", ".."] {
        let s = paper_scenario(&work, &format!("name = {name:?}\nduration_s = 6.0\n"));
        fails_with(
            &trackride(&["simulate", s.to_str().unwrap()], &work),
            &["s.toml", "`name`", "plain file name"],
        );
    }
    assert!(!tmp.path().join("x").exists() && !work.join("out").exists());
    assert!(!Path::new("/tmp/trackride-name-test").exists());
}

#[test]
fn terrain_leaves_no_file_when_it_fails_after_building_the_road() {
    let tmp = tempfile::tempdir().unwrap();
    let s = paper_scenario(tmp.path(), "");
    // a 22 m road leaves too little past the 20 m fade-in for the statistics
    fails_with(
        &trackride(
            &[
                "terrain",
                s.to_str().unwrap(),
                "--out",
                "run",
                "--length-m",
                "22",
            ],
            tmp.path(),
        ),
        &["past the fade-in ramp"],
    );
    nothing_written(tmp.path());
    let o = trackride(
        &["terrain", s.to_str().unwrap(), "--out", "run"],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(tmp.path().join("run/terrain.csv").exists());
}

/// A run whose numbers overflow fails, naming what became non-finite, and writes nothing
/// (summary.json would otherwise hold `null` where the driver's RMS should be).
#[test]
fn a_run_that_produces_a_non_finite_number_fails_and_writes_nothing() {
    let tmp = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string(examples().join("paper-vehicle-a.toml")).unwrap();
    let line = text
        .lines()
        .find(|l| l.starts_with("x_m ="))
        .expect("the vehicle file sets driver.x_m");
    std::fs::write(
        tmp.path().join("v.toml"),
        text.replacen(line, "x_m = 1e300", 1),
    )
    .unwrap();
    std::fs::write(
        tmp.path().join("s.toml"),
        "vehicle = \"v.toml\"\nduration_s = 6.0\n",
    )
    .unwrap();
    let o = trackride(&["simulate", "s.toml", "--out", "run"], tmp.path());
    // either the vehicle's own range refuses the value, or the run's guard its result
    fails_with(&o, &["driver"]);
    let e = stderr(&o);
    assert!(
        e.contains("not a finite number") || e.contains("x_m"),
        "{e}"
    );
    nothing_written(tmp.path());
}

/// A 0.02 m survey is driven over at 0.02 m, and the outputs say so; asked for a grid, it is
/// resampled, and the outputs say that.
#[test]
fn a_measured_profile_is_used_at_its_own_resolution_and_the_outputs_say_how() {
    let tmp = tempfile::tempdir().unwrap();
    let survey = examples().join("measured-road.toml");
    let o = trackride(
        &[
            "simulate",
            survey.to_str().unwrap(),
            "--duration",
            "6",
            "--out",
            "own",
            "--json",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["terrain"]["spacing_m"], 0.02);
    let how = j["terrain"]["measured"].as_str().unwrap();
    assert!(how.contains("used at its own 0.02 m spacing"), "{how}");

    let text = std::fs::read_to_string(&survey)
        .unwrap()
        .replace("ramp_m = 20.0", "ramp_m = 20.0\nspacing_m = 0.05");
    let gridded = examples().join("road-survey.csv");
    let text = text.replace(
        "\"road-survey.csv\"",
        &format!("{:?}", gridded.to_str().unwrap()),
    );
    let text = text.replace(
        "\"paper-vehicle-a.toml\"",
        &format!(
            "{:?}",
            examples().join("paper-vehicle-a.toml").to_str().unwrap()
        ),
    );
    std::fs::write(tmp.path().join("grid.toml"), text).unwrap();
    let o = trackride(
        &[
            "simulate",
            "grid.toml",
            "--duration",
            "6",
            "--out",
            "grid",
            "--json",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["terrain"]["spacing_m"], 0.05);
    let how = j["terrain"]["measured"].as_str().unwrap();
    assert!(
        how.contains("resampled onto the scenario's 0.05 m grid"),
        "{how}"
    );

    // --terrain-file over a scenario with its own (random-road) grid: the file's resolution
    let o = trackride(
        &[
            "simulate",
            "--terrain-file",
            gridded.to_str().unwrap(),
            "--duration",
            "6",
            "--out",
            "file",
            "--json",
        ],
        tmp.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["terrain"]["spacing_m"], 0.02);
}

/// `report` and `plot` read a run's files back within the inputs' limits: a truncated or
/// oversized `summary.json`, a device or an oversized `timeseries.csv` fails, naming the file,
/// and no page is written.
#[test]
fn a_run_directory_with_a_bad_summary_or_time_series_is_refused_naming_the_file() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path();
    let run = dir.join("run");
    std::fs::create_dir(&run).unwrap();
    let header = "t,bounce,driver_disp,bounce_acc,driver_acc\n";
    std::fs::write(run.join("timeseries.csv"), header).unwrap();
    let no_page = || assert!(!run.join("report.html").exists(), "a page was written");

    // cut short while it was written
    std::fs::write(
        run.join("summary.json"),
        "{\"statistics_from_s\": 2.0, \"inpu",
    )
    .unwrap();
    fails_with(
        &trackride(&["report", "run"], dir),
        &["run/summary.json", "EOF while parsing"],
    );
    no_page();
    fails_with(
        &trackride(&["plot", "run/timeseries.csv"], dir),
        &["run/summary.json", "EOF while parsing", "--skip-s"],
    );

    // a sparse 20 MiB summary: refused by its size, not read
    let big = std::fs::File::create(run.join("summary.json")).unwrap();
    big.set_len(20 << 20).unwrap();
    fails_with(
        &trackride(&["report", "run"], dir),
        &["run/summary.json", "20 MiB, over the 16 MiB limit"],
    );
    no_page();
    fails_with(
        &trackride(&["plot", "run/timeseries.csv"], dir),
        &["run/summary.json", "20 MiB, over the 16 MiB limit"],
    );

    // a good summary beside a device, then beside a sparse 5 GiB time series
    std::fs::write(run.join("summary.json"), "{\"statistics_from_s\": 2.0}").unwrap();
    std::fs::remove_file(run.join("timeseries.csv")).unwrap();
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink("/dev/zero", run.join("timeseries.csv")).unwrap();
        fails_with(
            &trackride(&["report", "run"], dir),
            &["run/timeseries.csv", "not a regular file"],
        );
        no_page();
        std::fs::remove_file(run.join("timeseries.csv")).unwrap();
    }
    let big = std::fs::File::create(run.join("timeseries.csv")).unwrap();
    big.set_len(5 << 30).unwrap();
    fails_with(
        &trackride(&["report", "run"], dir),
        &["run/timeseries.csv", "5 GiB, over the 4 GiB limit"],
    );
    no_page();
}
