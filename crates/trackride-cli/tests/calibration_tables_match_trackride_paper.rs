//! docs/CALIBRATION.md shows what `trackride paper` prints for the shipped calibrated files:
//! its Table 2 (every cell, seeds 1-4), the number of Table 2 checks passed, and the driver
//! RMS at which each case's spectrum would meet the paper's FDP time.

mod common;

use common::repo;
use std::process::Command;

/// Cells of the printed table row: label, then mean ± s.d., paper, ratio for A and for B.
fn printed_cells(line: &str) -> (String, Vec<String>) {
    let label_end = line
        .find(|c: char| c.is_ascii_digit())
        .expect("a row has numbers");
    let label = line[..label_end].trim().to_string();
    let words: Vec<&str> = line[label_end..].split_whitespace().collect();
    // "0.983 ± 0.100 1.26 0.78 1.833 ± 0.234 2.77 0.66"
    let cells = vec![
        format!("{} ± {}", words[0], words[2]),
        words[3].to_string(),
        words[4].to_string(),
        format!("{} ± {}", words[5], words[7]),
        words[8].to_string(),
        words[9].to_string(),
    ];
    (label, cells)
}

#[test]
fn calibration_tables_match_trackride_paper() {
    let tmp = tempfile::tempdir().unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_trackride"))
        .args(["paper", "--calibrated-only", "--seeds", "4", "--examples"])
        .arg(repo().join("examples"))
        .arg("--out")
        .arg(tmp.path())
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let printed = String::from_utf8(out.stdout).unwrap();
    let doc = std::fs::read_to_string(repo().join("docs/CALIBRATION.md")).unwrap();
    let table_start = doc
        .find("| | case A (ours) | paper | ratio | case B (ours) | paper | ratio |")
        .expect("the Table 2 table in docs/CALIBRATION.md");
    let doc_rows: Vec<Vec<String>> = doc[table_start..]
        .lines()
        .skip(2)
        .take_while(|l| l.starts_with('|'))
        .map(|l| {
            l.trim_matches('|')
                .split('|')
                .map(|c| c.trim().to_string())
                .collect()
        })
        .collect();
    let printed_rows: Vec<(String, Vec<String>)> = printed
        .lines()
        .filter(|l| l.contains(" ± "))
        .map(printed_cells)
        .collect();
    assert_eq!(doc_rows.len(), 7, "seven rows in the doc's table");
    assert_eq!(printed_rows.len(), 7, "seven rows printed:\n{printed}");
    for (doc_row, (label, cells)) in doc_rows.iter().zip(&printed_rows) {
        assert_eq!(&doc_row[0], label, "row order");
        assert_eq!(
            &doc_row[1..],
            &cells[..],
            "docs/CALIBRATION.md row `{label}` differs from `trackride paper`:\n{printed}"
        );
    }
    let checks = printed
        .lines()
        .find_map(|l| l.trim().strip_prefix("Table 2 checks: "))
        .expect("the checks line");
    let passed = checks.split(" pass").next().unwrap();
    assert!(
        doc.contains(&format!("({passed} checks pass)")),
        "docs/CALIBRATION.md should say ({passed} checks pass)"
    );
    for line in printed.lines().filter(|l| l.contains("scaled to FDP")) {
        // "... has driver RMS 0.056 g (×0.28)"
        let tail = line.split("driver RMS ").nth(1).unwrap();
        let (rms, scale) = tail.split_once(" g ").unwrap();
        let stated = format!("{rms} g {scale}");
        assert!(
            doc.replace('\n', " ").contains(&format!("{rms} g ("))
                && doc.contains(scale.trim_start_matches('(').split(')').next().unwrap()),
            "docs/CALIBRATION.md should give `{stated}`"
        );
    }
}
