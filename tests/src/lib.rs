//! Helpers shared by the cross-crate tests. The committed reference CSVs
//! of `reference-data/` are read by the harness's one CSV reader
//! (`hygrobond::reference::csv`); these wrappers only panic with the file
//! and the column instead of returning errors.

use hygrobond::reference::csv::{read_csv, row_num};
use std::path::PathBuf;

pub use hygrobond::reference::csv::Row;

/// Path of a file in the repository's `reference-data/`.
pub fn reference_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("reference-data")
        .join(name)
}

/// All rows of a reference CSV (lines starting with `#` are comments).
pub fn read_rows(name: &str) -> Vec<Row> {
    let path = reference_path(name);
    read_csv(&path)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()))
        .to_rows()
}

/// A numeric field; `None` if empty.
pub fn num(row: &Row, key: &str) -> Option<f64> {
    row_num(row, key).unwrap_or_else(|e| panic!("{e}"))
}

/// A numeric field that must be present.
pub fn req(row: &Row, key: &str) -> f64 {
    num(row, key).unwrap_or_else(|| panic!("column {key} empty in {row:?}"))
}

/// `|a - b| <= rtol |b| + atol`, with a message naming the quantity.
#[track_caller]
pub fn assert_close(what: &str, ours: f64, reference: f64, rtol: f64, atol: f64) {
    assert!(
        (ours - reference).abs() <= rtol * reference.abs() + atol,
        "{what}: ours {ours:e}, reference {reference:e}, difference {:e}",
        ours - reference
    );
}
