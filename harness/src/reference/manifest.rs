//! `reference-data/MANIFEST.toml`: one entry per committed CSV (its
//! script, commands, key columns and tolerances), and the comparison of a
//! regenerated file with the committed one that those entries define.

use crate::error::CliError;
use crate::reference::csv::CsvTable;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::Path;

/// One `[[reference]]` entry of the manifest (fields this command uses).
#[derive(Debug, Clone, Deserialize)]
pub struct ManifestEntry {
    pub file: String,
    pub script: String,
    pub interpreter: String,
    pub command: String,
    pub quick_command: Option<String>,
    pub rows: Option<u64>,
    pub sha256: Option<String>,
    pub key_columns: Vec<String>,
    pub rtol: f64,
    pub atol: f64,
    #[serde(default = "default_true")]
    pub quick: bool,
    #[serde(default)]
    pub volatile_columns: Vec<String>,
    #[serde(default)]
    pub parameters: toml::Table,
}

fn default_true() -> bool {
    true
}

impl ManifestEntry {
    /// Columns not compared: `volatile_columns` of the entry and of its parameters.
    pub fn volatile(&self) -> Vec<String> {
        let mut v = self.volatile_columns.clone();
        if let Some(toml::Value::Array(a)) = self.parameters.get("volatile_columns") {
            v.extend(a.iter().filter_map(|x| x.as_str().map(String::from)));
        }
        v
    }

    /// The command of this run mode, if the entry takes part in it.
    pub fn command_for(&self, quick: bool) -> Option<&str> {
        if !quick {
            Some(&self.command)
        } else if self.quick {
            Some(self.quick_command.as_deref().unwrap_or(&self.command))
        } else {
            None
        }
    }
}

#[derive(Debug, Deserialize)]
struct Manifest {
    #[serde(default)]
    reference: Vec<ManifestEntry>,
}

/// All entries of `reference-data/MANIFEST.toml`.
pub fn read_manifest(reference_dir: &Path) -> Result<Vec<ManifestEntry>, CliError> {
    let path = reference_dir.join("MANIFEST.toml");
    let text = std::fs::read_to_string(&path)
        .map_err(|e| CliError::new(format!("{}: {e}", path.display())))?;
    let m: Manifest =
        toml::from_str(&text).map_err(|e| CliError::new(format!("{}: {e}", path.display())))?;
    Ok(m.reference)
}

/// Result of comparing one regenerated CSV with the committed one.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct FileComparison {
    pub file: String,
    pub rows_committed: usize,
    pub rows_regenerated: usize,
    /// Rows present in both (matched on the key columns).
    pub rows_compared: usize,
    /// Numeric fields compared.
    pub values_compared: usize,
    pub max_abs_diff: f64,
    /// Largest `|new - committed| / |committed|` over fields with a non-zero committed value.
    pub max_rel_diff: f64,
    /// Largest `|new - committed| / (atol + rtol |committed|)`: <= 1 passes.
    pub max_tolerance_ratio: f64,
    /// Column and key of the field with the largest tolerance ratio.
    pub worst: Option<String>,
    pub rtol: f64,
    pub atol: f64,
    pub skipped_columns: Vec<String>,
    pub pass: bool,
    /// Why it failed (first problems), empty when it passed.
    pub problems: Vec<String>,
}

/// Normalised key: numbers by their value (so `1`, `1.0` match), text as is.
fn key_of(row: &[String], idx: &[usize]) -> Vec<String> {
    idx.iter()
        .map(|&k| {
            let t = row[k].trim();
            match t.parse::<f64>() {
                Ok(x) => format!("{x:?}"),
                Err(_) => t.to_string(),
            }
        })
        .collect()
}

const MAX_PROBLEMS: usize = 8;

impl FileComparison {
    /// Nothing compared yet (not passed): the entry's file, tolerances and
    /// volatile columns.
    pub fn empty(e: &ManifestEntry, rows_committed: usize) -> Self {
        Self {
            file: e.file.clone(),
            rows_committed,
            rows_regenerated: 0,
            rows_compared: 0,
            values_compared: 0,
            max_abs_diff: 0.0,
            max_rel_diff: 0.0,
            max_tolerance_ratio: 0.0,
            worst: None,
            rtol: e.rtol,
            atol: e.atol,
            skipped_columns: e.volatile(),
            pass: false,
            problems: Vec::new(),
        }
    }
}

/// Compare `new` with `committed` on the key columns of `entry`.
/// `subset_allowed`: rows of `committed` may be missing from `new` (quick runs).
pub fn compare_tables(
    entry: &ManifestEntry,
    committed: &CsvTable,
    new: &CsvTable,
    subset_allowed: bool,
) -> FileComparison {
    let mut out = FileComparison::empty(entry, committed.rows.len());
    out.rows_regenerated = new.rows.len();
    let volatile = out.skipped_columns.clone();
    let problem = |out: &mut FileComparison, p: String| {
        if out.problems.len() < MAX_PROBLEMS {
            out.problems.push(p);
        }
    };
    // Columns: the same set in both files.
    for h in &committed.headers {
        if !new.headers.contains(h) {
            problem(
                &mut out,
                format!("column '{h}' missing from the regenerated file"),
            );
        }
    }
    for h in &new.headers {
        if !committed.headers.contains(h) {
            problem(
                &mut out,
                format!("new column '{h}' not in the committed file"),
            );
        }
    }
    let idx = |t: &CsvTable| -> Option<Vec<usize>> {
        entry
            .key_columns
            .iter()
            .map(|k| t.headers.iter().position(|h| h == k))
            .collect()
    };
    let (Some(kc), Some(kn)) = (idx(committed), idx(new)) else {
        problem(
            &mut out,
            format!("key columns {:?} not in both files", entry.key_columns),
        );
        return out;
    };
    let mut new_rows: HashMap<Vec<String>, usize> = HashMap::new();
    for (r, row) in new.rows.iter().enumerate() {
        if new_rows.insert(key_of(row, &kn), r).is_some() {
            problem(
                &mut out,
                format!(
                    "duplicate key {:?} in the regenerated file",
                    key_of(row, &kn)
                ),
            );
        }
    }
    let compared_cols: Vec<(usize, usize, &String)> = committed
        .headers
        .iter()
        .enumerate()
        .filter(|(_, h)| !entry.key_columns.contains(h) && !volatile.contains(h))
        .filter_map(|(c, h)| new.headers.iter().position(|x| x == h).map(|n| (c, n, h)))
        .collect();
    let mut seen = 0usize;
    for row in &committed.rows {
        let key = key_of(row, &kc);
        let Some(&r) = new_rows.get(&key) else {
            if !subset_allowed {
                problem(
                    &mut out,
                    format!("row {key:?} missing from the regenerated file"),
                );
            }
            continue;
        };
        seen += 1;
        let new_row = &new.rows[r];
        for &(c, n, name) in &compared_cols {
            let (a, b) = (new_row[n].trim(), row[c].trim());
            match (a.parse::<f64>(), b.parse::<f64>()) {
                (Ok(x), Ok(y)) => {
                    out.values_compared += 1;
                    let d = (x - y).abs();
                    let same = x == y || (x.is_nan() && y.is_nan());
                    let d = if same { 0.0 } else { d };
                    out.max_abs_diff = out.max_abs_diff.max(d);
                    if y != 0.0 && d > 0.0 {
                        out.max_rel_diff = out.max_rel_diff.max(d / y.abs());
                    }
                    let allowed = entry.atol + entry.rtol * y.abs();
                    let ratio = if d == 0.0 {
                        0.0
                    } else if allowed > 0.0 {
                        d / allowed
                    } else {
                        f64::INFINITY
                    };
                    if ratio > out.max_tolerance_ratio || !d.is_finite() {
                        out.max_tolerance_ratio = ratio.max(out.max_tolerance_ratio);
                        out.worst = Some(format!("{name} at {key:?}: {x:e} vs {y:e}"));
                    }
                    if ratio > 1.0 || !d.is_finite() {
                        problem(
                            &mut out,
                            format!(
                                "{name} at {key:?}: regenerated {x:e}, committed {y:e} (|diff| {d:e} > {allowed:e})"
                            ),
                        );
                    }
                }
                _ => {
                    if a != b {
                        problem(
                            &mut out,
                            format!("{name} at {key:?}: regenerated '{a}', committed '{b}'"),
                        );
                    }
                }
            }
        }
    }
    out.rows_compared = seen;
    if !subset_allowed && new.rows.len() != committed.rows.len() {
        problem(
            &mut out,
            format!(
                "{} rows regenerated, {} committed",
                new.rows.len(),
                committed.rows.len()
            ),
        );
    }
    if seen == 0 {
        problem(
            &mut out,
            "no row of the regenerated file matches a committed row".into(),
        );
    }
    out.pass = out.problems.is_empty();
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::reference::csv::read_csv;

    fn entry(keys: &[&str], rtol: f64, atol: f64) -> ManifestEntry {
        ManifestEntry {
            file: "x.csv".into(),
            script: "s.py".into(),
            interpreter: "python".into(),
            command: "c".into(),
            quick_command: None,
            rows: None,
            sha256: None,
            key_columns: keys.iter().map(|k| k.to_string()).collect(),
            rtol,
            atol,
            quick: true,
            volatile_columns: vec![],
            parameters: toml::Table::new(),
        }
    }

    fn table(h: &[&str], rows: &[&[&str]]) -> CsvTable {
        CsvTable {
            source: "t.csv".into(),
            headers: h.iter().map(|x| x.to_string()).collect(),
            rows: rows
                .iter()
                .map(|r| r.iter().map(|x| x.to_string()).collect())
                .collect(),
        }
    }

    /// Every manifest entry names a committed CSV whose key columns exist and
    /// identify its rows, with the recorded row count; the file compares
    /// equal to itself; a full run has a command and a quick run a command or
    /// an explicit opt-out.
    #[test]
    fn committed_manifest_is_usable_by_regenerate() {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../reference-data");
        let entries = read_manifest(&dir).unwrap();
        assert!(entries.len() >= 10, "{} entries", entries.len());
        for e in &entries {
            let t = read_csv(&dir.join(&e.file)).unwrap();
            if let Some(rows) = e.rows {
                assert_eq!(rows as usize, t.rows.len(), "{}", e.file);
            }
            let r = compare_tables(e, &t, &t, false);
            assert!(r.pass, "{}: {:?}", e.file, r.problems);
            assert_eq!(r.rows_compared, t.rows.len(), "{}: keys unique", e.file);
            assert!(e.rtol >= 0.0 && e.atol >= 0.0, "{}", e.file);
            assert!(!e.command.trim().is_empty());
            assert!(e.command_for(true).is_some() || !e.quick, "{}", e.file);
        }
    }

    #[test]
    fn tolerance_decides_and_keys_match_by_value() {
        let e = entry(&["k"], 1e-6, 0.0);
        let committed = table(&["k", "v"], &[&["1", "1.0"], &["2", "2.0"]]);
        let ok = table(&["k", "v"], &[&["2.0", "2.0000019"], &["1.0", "1"]]);
        let r = compare_tables(&e, &committed, &ok, false);
        assert!(r.pass, "{r:?}");
        assert_eq!(r.rows_compared, 2);
        let bad = table(&["k", "v"], &[&["1", "1.0"], &["2", "2.0000021"]]);
        let r = compare_tables(&e, &committed, &bad, false);
        assert!(!r.pass);
        assert!(r.max_tolerance_ratio > 1.0);
    }

    #[test]
    fn rows_missing_fail_a_full_run_only_and_volatile_columns_are_skipped() {
        let mut e = entry(&["k"], 0.0, 0.0);
        e.parameters.insert(
            "volatile_columns".into(),
            toml::Value::Array(vec![toml::Value::String("wall_s".into())]),
        );
        let committed = table(
            &["k", "v", "wall_s"],
            &[&["1", "a", "3.0"], &["2", "b", "4"]],
        );
        let new = table(&["k", "v", "wall_s"], &[&["1", "a", "9.5"]]);
        assert!(compare_tables(&e, &committed, &new, true).pass);
        assert!(!compare_tables(&e, &committed, &new, false).pass);
        let text_differs = table(&["k", "v", "wall_s"], &[&["1", "c", "3.0"]]);
        assert!(!compare_tables(&e, &committed, &text_differs, true).pass);
        let no_match = table(&["k", "v", "wall_s"], &[&["7", "a", "3.0"]]);
        assert!(!compare_tables(&e, &committed, &no_match, true).pass);
    }
}
