//! The `[terrain]` TOML table: defaults are the paper's road, and every inconsistent or
//! out-of-range key is an error that names the dotted key and the reason.

use trackride_terrain::spec::{EnvelopeKind, RoughnessKind};
use trackride_terrain::{Envelope, Roughness, SpecError, Terrain, TerrainSpec, Tracks};

fn parse(text: &str) -> TerrainSpec {
    toml::from_str(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn validate(text: &str) -> Result<Terrain, SpecError> {
    parse(text).validate()
}

fn error_key(text: &str) -> String {
    match validate(text) {
        Err(e) => e.key,
        Ok(t) => panic!("expected an error for {text:?}, got {t:?}"),
    }
}

#[test]
fn defaults_validate_to_the_papers_road() {
    let t = TerrainSpec::default().validate().unwrap();
    let Roughness::ShapingFilter { gd_n0_m3, a_per_m } = t.roughness else {
        panic!("{:?}", t.roughness)
    };
    assert_eq!(gd_n0_m3, 262144e-6);
    // a = π² G_d n0² / σ² = 0.40426 1/m.
    assert!((a_per_m - 0.404_259).abs() < 1e-5, "{a_per_m}");
    assert!((t.target_variance_m2().unwrap() - 0.064).abs() < 1e-15);
    assert_eq!(t.tracks, Tracks::Independent);
    assert_eq!((t.seed, t.spacing_m, t.ramp_m), (1, 0.05, 20.0));
    assert_eq!(
        t.envelope,
        Envelope::Disc {
            radius_m: 0.35,
            pitch_m: 0.184
        }
    );
    // An empty table means the same road, and so does the serialised default.
    assert_eq!(validate("").unwrap(), t);
    let written = toml::to_string(&TerrainSpec::default()).unwrap();
    assert_eq!(parse(&written), TerrainSpec::default());
    assert_eq!(parse(&written).validate().unwrap(), t);
}

#[test]
fn documented_example_parses() {
    let t = validate(
        r#"
        kind = "shaping-filter"
        class = "H"
        variance_m2 = 0.064
        tracks = "independent"
        seed = 1
        spacing_m = 0.05
        ramp_m = 20.0
        [envelope]
        kind = "disc"
        radius_m = 0.35
        pitch_m = 0.184
        "#,
    )
    .unwrap();
    assert_eq!(t, TerrainSpec::default().validate().unwrap());
}

#[test]
fn each_kind_validates_with_its_own_keys() {
    let t = validate(
        "kind = \"harmonic\"\ngd_n0_m3 = 65536e-6\nwaviness = 2.5\ncomponents = 100\n\
         n_min_cycles_per_m = 0.02\nn_max_cycles_per_m = 5.0\ntracks = \"coherent\"\ncoherence = 0.3",
    )
    .unwrap();
    assert_eq!(
        t.roughness,
        Roughness::Harmonic {
            gd_n0_m3: 65536e-6,
            waviness: 2.5,
            n_min_cycles_per_m: 0.02,
            n_max_cycles_per_m: 5.0,
            components: 100
        }
    );
    assert_eq!(t.tracks, Tracks::Coherent { coherence: 0.3 });

    let t = validate("kind = \"harmonic\"").unwrap();
    assert!(matches!(
        t.roughness,
        Roughness::Harmonic {
            components: 2000,
            ..
        }
    ));

    let t =
        validate("kind = \"measured\"\nfile = \"road.csv\"\n[envelope]\nkind = \"none\"").unwrap();
    assert_eq!(
        t.roughness,
        Roughness::Measured {
            file: "road.csv".into(),
            resampled: false
        },
        "a measured profile is used at its own resolution unless a grid is asked for"
    );
    assert_eq!(t.envelope, Envelope::None);
    let t = validate("kind = \"measured\"\nfile = \"road.csv\"\nspacing_m = 0.05").unwrap();
    assert_eq!(
        t.roughness,
        Roughness::Measured {
            file: "road.csv".into(),
            resampled: true
        }
    );

    let t = validate("kind = \"flat\"\n[envelope]\nkind = \"moving-average\"").unwrap();
    assert_eq!(t.roughness, Roughness::Flat);
    assert_eq!(t.envelope, Envelope::MovingAverage { window_m: 0.184 });

    let t = validate("n00_cycles_per_m = 0.1\nclass = \"C\"\ntracks = \"identical\"").unwrap();
    let Roughness::ShapingFilter { gd_n0_m3, a_per_m } = t.roughness else {
        panic!()
    };
    assert_eq!(gd_n0_m3, 256e-6);
    assert!((a_per_m - 2.0 * std::f64::consts::PI * 0.1).abs() < 1e-15);
    assert_eq!(t.tracks, Tracks::Identical);
}

#[test]
fn class_and_level_together_is_an_error() {
    let e = validate("class = \"G\"\ngd_n0_m3 = 65536e-6").unwrap_err();
    assert_eq!(e.key, "terrain.gd_n0_m3");
    assert!(e.reason.contains("either `class` or `gd_n0_m3`"), "{e}");
    assert_eq!(
        error_key("variance_m2 = 0.1\nn00_cycles_per_m = 0.1"),
        "terrain.n00_cycles_per_m"
    );
}

#[test]
fn a_key_of_another_kind_is_an_error() {
    let e = validate("components = 10").unwrap_err();
    assert_eq!(e.key, "terrain.components");
    assert_eq!(e.reason, "`components` only applies to kind = \"harmonic\"");
    assert_eq!(
        e.to_string(),
        "terrain.components: `components` only applies to kind = \"harmonic\""
    );
    assert_eq!(
        error_key("kind = \"harmonic\"\nvariance_m2 = 0.1"),
        "terrain.variance_m2"
    );
    let e = validate("kind = \"flat\"\nclass = \"A\"").unwrap_err();
    assert_eq!(e.key, "terrain.class");
    assert_eq!(
        e.reason,
        "`class` only applies to kind = \"shaping-filter\" or \"harmonic\""
    );
    assert_eq!(error_key("kind = \"flat\"\nseed = 3"), "terrain.seed");
    assert_eq!(
        error_key("kind = \"measured\"\nfile = \"a.csv\"\ntracks = \"identical\""),
        "terrain.tracks"
    );
    assert_eq!(error_key("file = \"a.csv\""), "terrain.file");
    assert_eq!(
        error_key("[envelope]\nkind = \"none\"\nradius_m = 0.3"),
        "terrain.envelope.radius_m"
    );
    assert_eq!(
        error_key("[envelope]\nwindow_m = 0.3"),
        "terrain.envelope.window_m"
    );
    assert_eq!(
        error_key("[envelope]\nkind = \"moving-average\"\npitch_m = 0.3"),
        "terrain.envelope.pitch_m"
    );
    assert_eq!(error_key("coherence = 0.5"), "terrain.coherence");
}

#[test]
fn out_of_range_values_name_their_key() {
    let e = validate("spacing_m = -0.05").unwrap_err();
    assert_eq!(e.key, "terrain.spacing_m");
    assert!(e.reason.contains("plausible range 0.001 to 1 m"), "{e}");
    for (text, key) in [
        ("spacing_m = 0.0", "terrain.spacing_m"),
        ("ramp_m = -1.0", "terrain.ramp_m"),
        ("ramp_m = nan", "terrain.ramp_m"),
        ("gd_n0_m3 = 0.0", "terrain.gd_n0_m3"),
        ("variance_m2 = -0.064", "terrain.variance_m2"),
        ("n00_cycles_per_m = inf", "terrain.n00_cycles_per_m"),
        ("tracks = \"coherent\"", "terrain.coherence"),
        (
            "tracks = \"coherent\"\ncoherence = 1.01",
            "terrain.coherence",
        ),
        (
            "tracks = \"coherent\"\ncoherence = -0.1",
            "terrain.coherence",
        ),
        ("kind = \"harmonic\"\ncomponents = 0", "terrain.components"),
        (
            "kind = \"harmonic\"\nn_min_cycles_per_m = 0.0",
            "terrain.n_min_cycles_per_m",
        ),
        (
            "kind = \"harmonic\"\nn_min_cycles_per_m = 3.0",
            "terrain.n_max_cycles_per_m",
        ),
        (
            "kind = \"harmonic\"\nn_max_cycles_per_m = 11.0",
            "terrain.n_max_cycles_per_m",
        ),
        ("kind = \"harmonic\"\nwaviness = -2.0", "terrain.waviness"),
        ("kind = \"measured\"", "terrain.file"),
        ("kind = \"measured\"\nfile = \"\"", "terrain.file"),
        ("[envelope]\nradius_m = 0.0", "terrain.envelope.radius_m"),
        ("[envelope]\npitch_m = -0.1", "terrain.envelope.pitch_m"),
        (
            "[envelope]\nkind = \"moving-average\"\nwindow_m = 0.0",
            "terrain.envelope.window_m",
        ),
    ] {
        assert_eq!(error_key(text), key, "{text}");
    }
    // The Nyquist limit follows the spacing.
    assert!(validate("kind = \"harmonic\"\nn_max_cycles_per_m = 11.0\nspacing_m = 0.02").is_ok());
}

#[test]
fn unknown_keys_and_names_are_rejected_by_the_parser() {
    assert!(toml::from_str::<TerrainSpec>("spacing = 0.05").is_err());
    assert!(toml::from_str::<TerrainSpec>("kind = \"shaping_filter\"").is_err());
    assert!(toml::from_str::<TerrainSpec>("class = \"I\"").is_err());
    assert!(toml::from_str::<TerrainSpec>("[envelope]\nradius = 0.3").is_err());
    assert!(toml::from_str::<TerrainSpec>("seed = -1").is_err());
    let spec = parse("kind = \"flat\"\n[envelope]\nkind = \"disc\"");
    assert_eq!(spec.kind, Some(RoughnessKind::Flat));
    assert_eq!(spec.envelope.unwrap().kind, Some(EnvelopeKind::Disc));
}

/// Values that parse but mean nothing (a road flat to the last digit, a disc as wide as a
/// county, a half-round as tall as the sky) are refused with the plausible range in the
/// message (docs/RANGES.md), for every key of the table.
#[test]
fn implausible_values_are_refused_with_their_range() {
    for (text, key, range) in [
        ("spacing_m = 1e300", "terrain.spacing_m", "0.001 to 1 m"),
        ("spacing_m = 1e-9", "terrain.spacing_m", "0.001 to 1 m"),
        ("ramp_m = 1e300", "terrain.ramp_m", "0 to 1000 m"),
        ("variance_m2 = 1e300", "terrain.variance_m2", "1e-8 to 1 m²"),
        (
            "n00_cycles_per_m = 1e300",
            "terrain.n00_cycles_per_m",
            "1e-5 to 1 cycles/m",
        ),
        ("gd_n0_m3 = 1e300", "terrain.gd_n0_m3", "1e-7 to 1 m³"),
        (
            "class = \"A\"\nvariance_m2 = 0.064",
            "terrain.variance_m2",
            "cut-on",
        ),
        (
            "kind = \"harmonic\"\nwaviness = 1e300",
            "terrain.waviness",
            "0.5 to 5",
        ),
        (
            "kind = \"harmonic\"\nn_min_cycles_per_m = 1e-300",
            "terrain.n_min_cycles_per_m",
            "1e-5 to 100 cycles/m",
        ),
        (
            "[envelope]\nradius_m = 1e300",
            "terrain.envelope.radius_m",
            "0.05 to 2 m",
        ),
        (
            "[envelope]\npitch_m = 1e300",
            "terrain.envelope.pitch_m",
            "0.01 to 2 m",
        ),
        (
            "[envelope]\nkind = \"moving-average\"\nwindow_m = 1e9",
            "terrain.envelope.window_m",
            "0.001 to 100 m",
        ),
        (
            "[[obstacles]]\nkind = \"half-round\"\nat_m = 60.0\nheight_m = 1e50",
            "terrain.obstacles[0].height_m",
            "0 to 2 m",
        ),
        (
            "[[obstacles]]\nkind = \"step\"\nat_m = 60.0\nheight_m = -1e300",
            "terrain.obstacles[0].height_m",
            "-2 to 2 m",
        ),
        (
            "[[obstacles]]\nkind = \"washboard\"\nat_m = 1.0\namplitude_m = 0.1\nwavelength_m = 1e-300\ncycles = 3",
            "terrain.obstacles[0].wavelength_m",
            "0.05 to 100 m",
        ),
        (
            "[[obstacles]]\nkind = \"trench\"\nat_m = inf\ndepth_m = 0.1\nwidth_m = 1.0",
            "terrain.obstacles[0].at_m",
            "≥ 0 m",
        ),
    ] {
        let e = validate(text).unwrap_err();
        assert_eq!(e.key, key, "{text}");
        assert!(e.reason.contains(range), "{text}: {e}");
    }
    let many = "[[obstacles]]\nkind = \"step\"\nat_m = 1.0\nheight_m = 0.0\n".repeat(10_001);
    assert_eq!(validate(&many).unwrap_err().key, "terrain.obstacles");
}
