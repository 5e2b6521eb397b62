//! The run and study reports as a reader gets them: rendered by a real browser (Chromium's
//! headless shell, `--dump-dom`), every chart is there with something drawn in it, the
//! Table-2, comfort and contact numbers are those of summary.json, and the page asks the
//! network for nothing (Chromium's own log of every request it makes, `--log-net-log`).
//!
//! The browser is found on PATH (`chromium-headless-shell`, `chromium`, `google-chrome`) or
//! named by TRACKRIDE_BROWSER. Without one the tests say so and pass, unless
//! TRACKRIDE_REQUIRE_BROWSER is set, as `.ci/run` sets it after installing Debian's
//! `chromium-headless-shell`.

mod common;

use common::{examples, ok, trackride};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The browser to use, or None (after saying why) when the test is to be skipped.
fn browser() -> Option<PathBuf> {
    let named = std::env::var_os("TRACKRIDE_BROWSER").map(PathBuf::from);
    let found = named.or_else(|| {
        let path = std::env::var_os("PATH")?;
        ["chromium-headless-shell", "chromium", "google-chrome"]
            .iter()
            .flat_map(|name| std::env::split_paths(&path).map(move |d| d.join(name)))
            .find(|p| p.is_file())
    });
    if found.is_none() {
        assert!(
            std::env::var_os("TRACKRIDE_REQUIRE_BROWSER").is_none(),
            "TRACKRIDE_REQUIRE_BROWSER is set but no headless browser was found: install Debian's chromium-headless-shell or set TRACKRIDE_BROWSER"
        );
        eprintln!(
            "skipped: no headless browser on PATH (install Debian's chromium-headless-shell, or set TRACKRIDE_BROWSER); CI installs it"
        );
    }
    found
}

/// The page as the browser built it, and every URL the browser asked for.
fn render(browser: &Path, page: &Path, scratch: &Path) -> (String, Vec<String>) {
    let netlog = scratch.join("netlog.json");
    let profile = scratch.join("profile");
    let out = Command::new(browser)
        .args([
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--dump-dom",
        ])
        .arg(format!("--user-data-dir={}", profile.display()))
        .arg(format!("--log-net-log={}", netlog.display()))
        .arg(format!("file://{}", page.display()))
        .output()
        .expect("the browser starts");
    assert!(
        out.status.success(),
        "the browser failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let dom = String::from_utf8(out.stdout).expect("the DOM is UTF-8");
    let log = std::fs::read_to_string(&netlog).expect("the browser wrote its network log");
    let urls: Vec<String> = log
        .split("\"url\":\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .map(str::to_string)
        .collect();
    (dom, urls)
}

fn assert_nothing_external(dom: &str, urls: &[String]) {
    let external: Vec<&String> = urls
        .iter()
        .filter(|u| !(u.starts_with("file:") || u.starts_with("data:") || u.starts_with("about:")))
        .collect();
    assert!(external.is_empty(), "the page requested {external:?}");
    assert!(!dom.contains("<script"), "the page has a script");
    for attr in [
        "src=\"http",
        "href=\"http",
        "src=\"//",
        "href=\"//",
        "url(http",
    ] {
        assert!(
            !dom.contains(attr),
            "the page refers outside itself: {attr}"
        );
    }
}

/// The inner text of the `<table id="…">` rows: cells per row, tags removed.
fn table_rows(dom: &str, id: &str) -> Vec<Vec<String>> {
    let start = dom
        .find(&format!("<table id=\"{id}\">"))
        .unwrap_or_else(|| panic!("no table {id}"));
    let body = &dom[start..start + dom[start..].find("</table>").unwrap()];
    body.split("<tr>")
        .skip(1)
        .map(|row| {
            row.split("<td")
                .skip(1)
                .map(|cell| {
                    let inner = &cell[cell.find('>').unwrap() + 1..];
                    let inner = &inner[..inner.find("</td>").unwrap_or(inner.len())];
                    let mut text = String::new();
                    let mut in_tag = false;
                    for c in inner.chars() {
                        match c {
                            '<' => in_tag = true,
                            '>' => in_tag = false,
                            c if !in_tag => text.push(c),
                            _ => {}
                        }
                    }
                    text.replace("&amp;", "&")
                })
                .collect()
        })
        .filter(|cells: &Vec<String>| !cells.is_empty())
        .collect()
}

/// A figure's markup by id, with a check that its chart has lines drawn in it.
fn assert_chart(dom: &str, id: &str) {
    let start = dom
        .find(&format!("<figure id=\"{id}\""))
        .unwrap_or_else(|| panic!("no chart {id}"));
    let figure = &dom[start..start + dom[start..].find("</figure>").unwrap()];
    assert!(figure.contains("<svg"), "{id}: no SVG");
    let drawn = figure.matches("<polyline").count() + figure.matches("<path").count();
    assert!(drawn >= 3, "{id}: only {drawn} lines drawn");
    assert!(figure.contains("<figcaption>"), "{id}: no caption");
}

fn close(text: &str, value: f64, what: &str) {
    let shown: f64 = text
        .split_whitespace()
        .next()
        .unwrap()
        .parse()
        .unwrap_or_else(|_| panic!("{what}: `{text}` is not a number"));
    assert!(
        (shown - value).abs() <= 0.006 * value.abs().max(1e-9),
        "{what}: the page shows {shown}, summary.json has {value}"
    );
}

#[test]
fn a_run_report_renders_with_its_numbers_and_every_chart_offline() {
    let Some(browser) = browser() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let o = trackride(
        &["simulate", "--duration", "12", "--report", "--out", "run"],
        tmp.path(),
    );
    ok(&o);
    let dir = tmp.path().join("run");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    let (dom, urls) = render(&browser, &dir.join("report.html"), tmp.path());
    assert_nothing_external(&dom, &urls);

    for id in [
        "chart-driver-acc",
        "chart-pitch-acc",
        "chart-roll-acc",
        "chart-bounce",
        "chart-wheel-load-stations",
        "chart-wheel-load-l",
        "chart-wheel-load-r",
        "chart-travel-stations",
        "chart-travel-l",
        "chart-travel-r",
        "chart-gas-pressure-stations",
        "chart-gas-pressure-l",
        "chart-gas-pressure-r",
        "chart-terrain",
        "chart-terrain-detail",
        "chart-psd-vertical",
        "chart-psd-rotational",
        "chart-fdp",
    ] {
        assert_chart(&dom, id);
    }
    // the fade-in is marked on the time charts
    assert!(dom.contains("until every wheel is past the fade-in ramp"));

    // Table 2 beside the paper (the default run is the paper's case A)
    let t2 = table_rows(&dom, "table2");
    for (row, key, paper) in [
        (0, "driver_acc_peak_g", 1.26),
        (1, "driver_acc_rms_g", 0.19),
        (2, "pitch_acc_peak", 2.0),
        (3, "pitch_acc_rms", 0.29),
        (4, "roll_acc_peak", 6.55),
        (5, "roll_acc_rms", 1.0),
    ] {
        close(&t2[row][2], summary[key].as_f64().unwrap(), key);
        close(&t2[row][3], paper, &format!("paper {key}"));
    }
    close(
        &t2[7][2],
        summary["bounce_rms_m"].as_f64().unwrap() * 1e3,
        "bounce RMS",
    );

    // ride comfort
    let comfort = table_rows(&dom, "comfort");
    close(
        &comfort[0][1],
        summary["comfort"]["aw_wk"].as_f64().unwrap(),
        "a_w",
    );
    close(
        &comfort[1][1],
        summary["comfort"]["vdv"].as_f64().unwrap(),
        "VDV",
    );
    assert!(comfort[0][2].contains(summary["comfort"]["comfort"].as_str().unwrap()));
    let absorbed = comfort.iter().find(|r| r[0] == "absorbed power").unwrap();
    close(
        &absorbed[1],
        summary["comfort"]["absorbed_power_w"].as_f64().unwrap(),
        "absorbed power",
    );

    // one contact row per station, in order, with its lift-off count
    let contacts = table_rows(&dom, "contacts");
    let stations = summary["stations"].as_array().unwrap();
    assert_eq!(contacts.len(), stations.len());
    for (row, st) in contacts.iter().zip(stations) {
        assert_eq!(row[0], st["station"].as_str().unwrap());
        let count = row[3].split(" · ").next().unwrap();
        assert_eq!(count, st["lift_off_count"].to_string(), "{}", row[0]);
    }

    // the run's identity
    let identity = table_rows(&dom, "identity");
    let value = |k: &str| {
        identity
            .iter()
            .find(|r| r[0] == k)
            .unwrap_or_else(|| panic!("no identity row {k}"))[1]
            .clone()
    };
    assert!(value("scenario").contains("paper-calibrated-case-a"));
    assert!(value("command-line overrides").contains("--duration 12"));
    assert!(value("terrain").contains("seed = 1"));
    assert!(value("integrator").starts_with("tsit5"));
    assert!(value("trackride version").contains(env!("CARGO_PKG_VERSION")));
}

#[test]
fn a_study_report_renders_its_table_and_charts_offline() {
    let Some(browser) = browser() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let study = tmp.path().join("study.toml");
    let scenario = examples().join("paper-calibrated-case-a.toml");
    std::fs::write(
        &study,
        format!(
            "name = \"classes\"\nscenario = {:?}\nseeds = [1, 2]\ncharts = [\"driver_acc_rms_g\", \"roll_acc_rms\"]\n\n[[parameter]]\npath = \"terrain.class\"\nvalues = [\"D\", \"E\"]\n\n[[parameter]]\npath = \"duration_s\"\nvalues = [8.0]\n",
            scenario.to_str().unwrap()
        ),
    )
    .unwrap();
    let o = trackride(
        &["sweep", study.to_str().unwrap(), "--out", "s", "--report"],
        tmp.path(),
    );
    ok(&o);
    let (dom, urls) = render(&browser, &tmp.path().join("s/report.html"), tmp.path());
    assert_nothing_external(&dom, &urls);
    let rows = table_rows(&dom, "study-table");
    assert_eq!(rows.len(), 2, "one row per case");
    assert_eq!(rows[0][1], "D");
    assert_eq!(rows[1][1], "E");
    let cases = std::fs::read_to_string(tmp.path().join("s/cases.csv")).unwrap();
    let mut lines = cases.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = header
        .iter()
        .position(|h| *h == "driver_acc_rms_g_mean")
        .unwrap();
    for (row, line) in rows.iter().zip(lines) {
        let mean: f64 = line.split(',').nth(col).unwrap().parse().unwrap();
        close(&row[4], mean, "study table driver RMS");
    }
    for id in [
        "chart-0-driver_acc_rms_g-vs-terrain-class",
        "chart-1-roll_acc_rms-vs-terrain-class",
    ] {
        assert_chart(&dom, id);
    }
    // the class is on a categorical axis: its level names are the tick labels
    let start = dom.find("chart-0-driver_acc_rms_g").unwrap();
    let chart = &dom[start..start + dom[start..].find("</figure>").unwrap()];
    let texts: Vec<&str> = chart
        .split("<text")
        .skip(1)
        .filter_map(|t| {
            let inner = &t[t.find('>')? + 1..];
            Some(inner[..inner.find("</text>")?].trim())
        })
        .collect();
    assert!(
        texts.contains(&"D") && texts.contains(&"E"),
        "tick labels {texts:?}"
    );
}

#[test]
fn the_network_check_sees_a_page_that_reaches_out() {
    // The check above is only as good as the browser's log: a page with one external image
    // must show up in it, and the DOM check must catch it too.
    let Some(browser) = browser() else { return };
    let tmp = tempfile::tempdir().unwrap();
    let page = tmp.path().join("outside.html");
    std::fs::write(
        &page,
        "<!DOCTYPE html><html><body><img src=\"http://127.0.0.1:9/x.png\"></body></html>",
    )
    .unwrap();
    let (dom, urls) = render(&browser, &page, tmp.path());
    assert!(
        urls.iter().any(|u| u == "http://127.0.0.1:9/x.png"),
        "the request is logged: {urls:?}"
    );
    let caught = std::panic::catch_unwind(|| assert_nothing_external(&dom, &urls));
    assert!(caught.is_err(), "an external request fails the check");
}
