//! Discrete obstacles laid on a flat or random road: they are added after the fade-in at full
//! size and then enveloped, so the rigid-disc wheel rides over a half-round on a lower, longer
//! bump and bridges a trench narrower than its diameter (MODEL.md §6).

use trackride_terrain::{Envelope, TerrainSpec, Track};

fn terrain(text: &str) -> trackride_terrain::Terrain {
    let spec: TerrainSpec = toml::from_str(text).unwrap();
    spec.validate().unwrap()
}

fn extent_above(z: &[f64], level: f64, spacing_m: f64) -> f64 {
    z.iter().filter(|&&v| v > level).count() as f64 * spacing_m
}

#[test]
fn disc_envelope_lowers_nothing_and_spreads_a_half_round() {
    let t = terrain(
        r#"
        kind = "flat"
        spacing_m = 0.01
        [[obstacles]]
        kind = "half-round"
        at_m = 5.0
        height_m = 0.2
        "#,
    );
    let p = t.build(12.0, None).unwrap();
    let raw = p.raw.track(Track::Left);
    let env = p.enveloped.track(Track::Left);
    let raw_peak = raw.iter().copied().fold(0.0, f64::max);
    let env_peak = env.iter().copied().fold(0.0, f64::max);
    assert!((raw_peak - 0.2).abs() < 1e-12, "crest sample {raw_peak}");
    // The disc's crest rides at the obstacle's crest; the pitch average takes a little off.
    assert!(
        env_peak <= raw_peak + 1e-12 && env_peak > 0.9 * raw_peak,
        "{env_peak}"
    );
    // Raw base is 2h = 0.4 m; the disc touches from 2√((R+h)² - R²) = 2√(0.55² - 0.35²) m.
    let raw_base = extent_above(raw, 1e-9, 0.01);
    let env_base = extent_above(env, 1e-9, 0.01);
    assert!((raw_base - 0.4).abs() < 0.03, "raw base {raw_base}");
    let disc_base = 2.0 * (0.55f64.powi(2) - 0.35f64.powi(2)).sqrt();
    assert!(
        env_base > disc_base,
        "enveloped base {env_base} vs {disc_base}"
    );
    assert_eq!(p.raw.track(Track::Right), raw, "both tracks by default");
}

#[test]
fn a_narrow_trench_is_bridged_and_a_one_track_obstacle_stays_on_its_track() {
    let t = terrain(
        r#"
        kind = "flat"
        spacing_m = 0.01
        [[obstacles]]
        kind = "trench"
        at_m = 4.0
        depth_m = 0.3
        width_m = 0.3
        tracks = "left"
        "#,
    );
    let p = t.build(10.0, None).unwrap();
    let raw_min = p.raw.track(Track::Left).iter().copied().fold(0.0, f64::min);
    let env_min = p
        .enveloped
        .track(Track::Left)
        .iter()
        .copied()
        .fold(0.0, f64::min);
    assert_eq!(raw_min, -0.3);
    // A 0.35 m disc sinks R - √(R² - (w/2)²) = 0.033 m into a 0.3 m trench.
    assert!(env_min > -0.05 && env_min < -0.01, "{env_min}");
    assert!(p.raw.track(Track::Right).iter().all(|&z| z == 0.0));
}

#[test]
fn obstacles_keep_full_size_inside_the_fade_in_and_add_to_a_random_road() {
    let mut base = TerrainSpec::default().validate().unwrap();
    base.envelope = Envelope::None;
    let mut with = base.clone();
    with.obstacles = terrain(
        r#"
        kind = "flat"
        [[obstacles]]
        kind = "step"
        at_m = 5.0
        height_m = 0.1
        "#,
    )
    .obstacles;
    let a = base.build(60.0, None).unwrap();
    let b = with.build(60.0, None).unwrap();
    for (j, (za, zb)) in a
        .raw
        .track(Track::Right)
        .iter()
        .zip(b.raw.track(Track::Right))
        .enumerate()
    {
        let expected = if j as f64 * 0.05 >= 5.0 { 0.1 } else { 0.0 };
        assert!((zb - za - expected).abs() < 1e-12, "sample {j}");
    }
}

#[test]
fn obstacle_errors_name_the_entry_and_the_key() {
    let cases = [
        (
            "[[obstacles]]\nkind = \"half-round\"\nat_m = 1.0\n",
            "terrain.obstacles[0].height_m",
            "required",
        ),
        (
            "[[obstacles]]\nkind = \"step\"\nat_m = 1.0\nheight_m = 0.1\n\
             [[obstacles]]\nkind = \"ramp\"\nat_m = 1.0\nheight_m = 0.1\nlength_m = -2.0\n",
            "terrain.obstacles[1].length_m",
            "plausible range 0.1 to 1000 m",
        ),
        (
            "[[obstacles]]\nkind = \"trench\"\nat_m = 1.0\ndepth_m = 0.1\nwidth_m = 1.0\n\
             height_m = 0.2\n",
            "terrain.obstacles[0].height_m",
            "does not apply",
        ),
        (
            "[[obstacles]]\nkind = \"half-round\"\nat_m = -3.0\nheight_m = 0.1\n",
            "terrain.obstacles[0].at_m",
            "≥ 0 m",
        ),
    ];
    for (text, key, why) in cases {
        let spec: TerrainSpec = toml::from_str(text).unwrap();
        let e = spec.validate().unwrap_err();
        assert_eq!(e.key, key, "{text}");
        assert!(e.reason.contains(why), "{}", e.reason);
    }
}
