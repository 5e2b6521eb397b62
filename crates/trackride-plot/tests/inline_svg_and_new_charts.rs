//! Charts rendered into memory for a page that embeds them: the SVG document scales to its
//! container (a view box, no fixed size) and carries the same text as the file would; the
//! category chart names every category and writes valid files; a shaded span shows in the
//! drawing and the legend.

mod common;

use common::{assert_valid_png, signal};
use trackride_plot::{
    CategorySeries, ChartTarget, PlotError, Series, ShadedSpan, TimeHistoryOptions, category_chart,
    time_history, time_history_with,
};

const CANVAS: (u32, u32) = (1000, 650);

#[test]
fn an_inline_svg_scales_and_matches_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let (t, a) = signal(100.0, 5.0);
    let series = [Series {
        label: "driver",
        x: &t,
        y: &a,
    }];
    let mut svg = String::new();
    time_history(
        ChartTarget::Svg {
            name: "driver chart",
            out: &mut svg,
        },
        "Driver acceleration",
        "acceleration (g)",
        &series,
    )
    .unwrap();
    let file = dir.path().join("d.svg");
    time_history(&file, "Driver acceleration", "acceleration (g)", &series).unwrap();
    let from_file = std::fs::read_to_string(&file).unwrap();
    let root = &svg[svg.find("<svg").unwrap()..];
    let root = &root[..root.find('>').unwrap()];
    assert!(root.contains("viewBox=\"0 0 1000 650\""), "{root}");
    assert!(
        !root.contains("width=") && !root.contains("height="),
        "{root}"
    );
    // the same drawing apart from the root's size
    assert_eq!(
        svg,
        from_file.replacen("width=\"1000\" height=\"650\" ", "", 1)
    );
    for text in [
        "Driver acceleration",
        "acceleration (g)",
        "time (s)",
        "driver",
    ] {
        assert!(svg.contains(text), "{text}");
    }
}

#[test]
fn errors_name_an_inline_chart_by_its_name() {
    let mut svg = String::from("old");
    let e = time_history(
        ChartTarget::Svg {
            name: "pitch chart",
            out: &mut svg,
        },
        "t",
        "y",
        &[],
    )
    .unwrap_err();
    assert!(matches!(e, PlotError::NoSeries { .. }));
    assert!(e.to_string().contains("pitch chart"), "{e}");
    assert_eq!(svg, "old", "a failed chart leaves the string as it was");
}

#[test]
fn a_shaded_span_is_drawn_and_named_in_the_legend() {
    let (t, a) = signal(100.0, 10.0);
    let series = [Series {
        label: "driver",
        x: &t,
        y: &a,
    }];
    let draw = |shaded| {
        let mut svg = String::new();
        time_history_with(
            ChartTarget::Svg {
                name: "c",
                out: &mut svg,
            },
            "Driver",
            "acceleration (g)",
            &series,
            &TimeHistoryOptions {
                x_label: "distance (m)",
                shaded,
            },
        )
        .map(|()| svg)
    };
    let plain = draw(None).unwrap();
    let shaded = draw(Some(ShadedSpan {
        from: 0.0,
        to: 2.5,
        label: "fade-in",
    }))
    .unwrap();
    assert!(plain.contains("distance (m)") && !plain.contains("fade-in"));
    assert!(shaded.contains("fade-in"));
    let rects = |s: &str| s.matches("<rect").count();
    assert!(rects(&shaded) > rects(&plain), "the span adds a rectangle");
    let bad = draw(Some(ShadedSpan {
        from: 3.0,
        to: 1.0,
        label: "x",
    }));
    assert!(matches!(bad, Err(PlotError::InvalidParameter { .. })));
}

#[test]
fn a_category_chart_names_its_categories_and_writes_both_formats() {
    let dir = tempfile::tempdir().unwrap();
    let names = ["L1", "L2", "L3", "R1", "R2", "R3"];
    let mean = [40.0, 35.0, 33.0, 41.0, 36.0, 32.0];
    let lo = [10.0, 12.0, 0.0, 11.0, 13.0, 1.0];
    let hi = [90.0, 70.0, 66.0, 88.0, 72.0, 64.0];
    let series = [CategorySeries {
        label: "mean, with min to max",
        y: &mean,
        range: Some((&lo, &hi)),
    }];
    for name in ["c.png", "c.svg"] {
        category_chart(
            &dir.path().join(name),
            "Wheel load by station",
            ("station", "wheel load (kN)"),
            &names,
            &series,
            false,
        )
        .unwrap();
    }
    assert_valid_png(&dir.path().join("c.png"), CANVAS);
    let svg = std::fs::read_to_string(dir.path().join("c.svg")).unwrap();
    for text in names.iter().chain(&[
        "Wheel load by station",
        "wheel load (kN)",
        "mean, with min to max",
    ]) {
        assert!(
            svg.contains(&format!(">{text}<")) || svg.contains(text),
            "{text}"
        );
    }
    assert_eq!(
        svg.matches("<circle").count(),
        6 + 1,
        "a marker per station and one in the legend"
    );
    // mismatched lengths are an error naming the series
    let e = category_chart(
        &dir.path().join("bad.svg"),
        "t",
        ("x", "y"),
        &names,
        &[CategorySeries {
            label: "short",
            y: &mean[..3],
            range: None,
        }],
        false,
    )
    .unwrap_err();
    assert!(e.to_string().contains("short"), "{e}");
    assert!(!dir.path().join("bad.svg").exists());
}
