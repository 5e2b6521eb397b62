//! docs/VEHICLE.md lists the plausible range of every vehicle-file number exactly as the
//! validation applies it.

use trackride_core::vehicle::limits::{LIMITS, number};

#[test]
fn every_plausible_range_is_in_the_vehicle_docs() {
    let doc_path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../docs/VEHICLE.md");
    let doc = std::fs::read_to_string(doc_path).unwrap();
    for l in LIMITS {
        let row = format!("| `{}` | {} | {} |", l.key, l.bounds.text(), l.unit);
        assert!(doc.contains(&row), "docs/VEHICLE.md lacks the row {row}");
    }
    let rows = doc
        .lines()
        .filter(|l| l.starts_with("| `") && (l.contains("| [") || l.contains("| (")))
        .count();
    assert_eq!(
        rows,
        LIMITS.len(),
        "docs/VEHICLE.md lists ranges the code does not have"
    );
    assert_eq!(number(2.0e5), "200000");
}
