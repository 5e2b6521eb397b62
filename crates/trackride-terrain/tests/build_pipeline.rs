//! The build pipeline of MODEL.md §6: start height removed, half-cosine fade-in, enveloping,
//! measured profiles resampled, and the errors for inputs that do not fit together.

use trackride_terrain::{Envelope, Profile, Roughness, Terrain, TerrainError, TerrainSpec, Track};

fn paper() -> Terrain {
    TerrainSpec::default().validate().unwrap()
}

#[test]
fn road_starts_at_zero_and_equals_the_shifted_road_past_the_ramp() {
    let unfaded = Terrain {
        ramp_m: 0.0,
        envelope: Envelope::None,
        ..paper()
    }
    .build(100.0, None)
    .unwrap();
    let faded = Terrain {
        envelope: Envelope::None,
        ..paper()
    }
    .build(100.0, None)
    .unwrap();
    for t in [Track::Left, Track::Right] {
        // With no ramp the road is z - z0: it starts at 0 but is not faded.
        let (plain, ramped) = (unfaded.raw.track(t), faded.raw.track(t));
        assert_eq!(plain[0], 0.0);
        assert_eq!(ramped[0], 0.0);
        assert_eq!(&ramped[400..], &plain[400..]);
        // At half the ramp the weight is ½.
        assert!((ramped[200] - 0.5 * plain[200]).abs() < 1e-15);
        assert!(
            ramped[..400]
                .iter()
                .zip(plain)
                .all(|(r, p)| r.abs() <= p.abs())
        );
        assert!(plain[1..].iter().any(|&v| v != 0.0));
    }
}

#[test]
fn grid_covers_the_requested_length() {
    let p = paper().build(10.0, None).unwrap();
    assert_eq!(p.raw.len(), 201);
    assert!((p.raw.length_m() - 10.0).abs() < 1e-12);
    let p = paper().build(10.01, None).unwrap();
    assert_eq!(p.raw.len(), 202);
    assert_eq!(p.enveloped.len(), p.raw.len());
    assert_eq!(p.enveloped.spacing_m(), 0.05);
}

#[test]
fn enveloped_profile_is_the_envelope_of_the_raw_one() {
    let terrain = paper();
    let p = terrain.build(200.0, None).unwrap();
    for t in [Track::Left, Track::Right] {
        assert_eq!(
            p.enveloped.track(t),
            terrain.envelope.apply(p.raw.track(t), terrain.spacing_m)
        );
    }
}

#[test]
fn flat_road_is_zero_everywhere() {
    let terrain = Terrain {
        roughness: Roughness::Flat,
        ..paper()
    };
    let p = terrain.build(50.0, None).unwrap();
    assert!(p.raw.track(Track::Left).iter().all(|&v| v == 0.0));
    assert!(p.enveloped.track(Track::Right).iter().all(|&v| v == 0.0));
    assert_eq!(terrain.target_variance_m2(), None);
}

#[test]
fn measured_profile_asked_onto_a_grid_is_resampled_shifted_and_faded() {
    // A 0.1 m grid of z = 0.5 + 0.01 s (left) and 0.2 sin(s) (right), 60 m long.
    let s: Vec<f64> = (0..=600).map(|k| k as f64 * 0.1).collect();
    let measured = Profile::new(
        0.1,
        s.iter().map(|x| 0.5 + 0.01 * x).collect(),
        s.iter().map(|x| 0.2 * x.sin()).collect(),
    )
    .unwrap();
    let terrain = Terrain {
        roughness: Roughness::Measured {
            file: "road.csv".into(),
            resampled: true,
        },
        envelope: Envelope::None,
        ..paper()
    };
    let p = terrain.build(50.0, Some(&measured)).unwrap();
    assert_eq!(p.raw.spacing_m(), 0.05);
    assert_eq!(p.raw.len(), 1001);
    for j in 400..=1000 {
        let x = j as f64 * 0.05;
        assert!((p.raw.track(Track::Left)[j] - 0.01 * x).abs() < 1e-12);
        // Linear interpolation of sin between 0.1 m samples: error ≤ 0.2 · 0.1²/8.
        assert!((p.raw.track(Track::Right)[j] - 0.2 * x.sin()).abs() < 3e-4);
    }
    assert_eq!(terrain.target_variance_m2(), None);

    assert_eq!(
        terrain.build(70.0, Some(&measured)),
        Err(TerrainError::MeasuredTooShort {
            available_m: measured.length_m(),
            needed_m: 70.0
        })
    );
    assert!(matches!(
        terrain.build(50.0, None),
        Err(TerrainError::MeasuredMissing { .. })
    ));
    assert_eq!(
        paper().build(50.0, Some(&measured)),
        Err(TerrainError::MeasuredUnexpected {
            kind: "shaping-filter"
        })
    );
}

#[test]
fn bad_lengths_and_overridden_fields_are_errors() {
    for length_m in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            paper().build(length_m, None),
            Err(TerrainError::InvalidLength { .. })
        ));
    }
    assert!(matches!(
        paper().build(1e9, None),
        Err(TerrainError::TooManySamples { .. })
    ));
    let field = |t: Terrain| match t.build(10.0, None) {
        Err(TerrainError::InvalidParameter { field, .. }) => field,
        other => panic!("expected an invalid parameter, got {other:?}"),
    };
    assert_eq!(
        field(Terrain {
            spacing_m: -0.05,
            ..paper()
        }),
        "spacing_m"
    );
    assert_eq!(
        field(Terrain {
            ramp_m: f64::NAN,
            ..paper()
        }),
        "ramp_m"
    );
    assert_eq!(
        field(Terrain {
            envelope: Envelope::Disc {
                radius_m: 0.0,
                pitch_m: 0.184
            },
            ..paper()
        }),
        "envelope.radius_m"
    );
    assert_eq!(
        field(Terrain {
            tracks: trackride_terrain::Tracks::Coherent { coherence: 1.5 },
            ..paper()
        }),
        "tracks.coherence"
    );
    assert_eq!(
        field(Terrain {
            roughness: Roughness::Harmonic {
                gd_n0_m3: 1e-3,
                waviness: 2.0,
                n_min_cycles_per_m: 0.01,
                n_max_cycles_per_m: 12.0,
                components: 10
            },
            ..paper()
        }),
        "roughness.n_max_cycles_per_m"
    );
}

/// A 0.02 m survey is used as surveyed: the raw profile holds its samples (less the start
/// height, faded in), on its own grid, not those of the scenario's 0.05 m spacing; so a
/// 0.1 m wavelength, which 0.05 m sampling would alias to nothing, survives.
#[test]
fn measured_profile_is_used_at_its_own_resolution() {
    let n = 5001; // 100 m at 0.02 m
    let wave = |k: usize| 0.01 * (std::f64::consts::TAU * k as f64 * 0.02 / 0.1).sin();
    let left: Vec<f64> = (0..n).map(|k| 0.3 + wave(k)).collect();
    let right: Vec<f64> = (0..n).map(|k| -0.1 + 2.0 * wave(k)).collect();
    let measured = Profile::new(0.02, left.clone(), right.clone()).unwrap();
    let terrain = Terrain {
        roughness: Roughness::Measured {
            file: "survey.csv".into(),
            resampled: false,
        },
        envelope: Envelope::None,
        ramp_m: 20.0,
        ..paper()
    };
    assert_eq!(terrain.grid_spacing_m(Some(&measured)), 0.02);
    let p = terrain.build(90.0, Some(&measured)).unwrap();
    assert_eq!(p.raw.spacing_m(), 0.02);
    assert_eq!(p.raw.len(), 4501);
    for j in 1000..4501 {
        assert_eq!(p.raw.track(Track::Left)[j], left[j] - left[0]);
        assert_eq!(p.raw.track(Track::Right)[j], right[j] - right[0]);
    }
    let peak = p.raw.track(Track::Left)[1000..]
        .iter()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(peak > 0.009, "the 0.1 m wavelength is kept: {peak}");
}

/// An obstacle the run never reaches is an error, not a road without it.
#[test]
fn an_obstacle_past_the_end_of_the_course_is_an_error() {
    let mut t = paper();
    t.obstacles = vec![trackride_terrain::Obstacle {
        shape: trackride_terrain::ObstacleShape::HalfRound { height_m: 0.2 },
        at_m: 600.0,
        tracks: trackride_terrain::ObstacleTracks::Both,
    }];
    let e = t.build(400.0, None).unwrap_err();
    assert!(
        matches!(e, TerrainError::ObstaclePastTheEnd { index: 0, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("600 m"), "{e}");
    assert!(t.build(700.0, None).is_ok());
}

/// A harmonic road whose sum would take hours is refused before it starts.
#[test]
fn a_harmonic_road_over_the_work_limit_is_refused() {
    let t = Terrain {
        roughness: Roughness::Harmonic {
            gd_n0_m3: 1e-3,
            waviness: 2.0,
            n_min_cycles_per_m: 0.01,
            n_max_cycles_per_m: 2.0,
            components: 1_000_000,
        },
        ..paper()
    };
    assert!(matches!(
        t.build(1e6, None),
        Err(TerrainError::TooMuchWork { .. })
    ));
}
