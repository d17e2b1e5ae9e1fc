//! `hygrobond reference regenerate [--quick]`: rerun every script of
//! `reference-data/MANIFEST.toml` into a scratch directory and compare each
//! regenerated CSV with the committed one.
//!
//! The manifest is the only list: each `[[reference]]` entry names its CSV,
//! the command that writes it (run from the repository root with
//! `--out-dir DIR` appended, as `yade-scripts/manifest.py` specifies), the
//! key columns that identify a row and the tolerances `rtol`, `atol` of the
//! other columns: `|new - committed| <= atol + rtol |committed|`. Several
//! entries written by one command share one run. With `--quick` the entry's
//! `quick_command` runs instead (entries with `quick = false` are skipped);
//! a quick run may write a subset of the rows, so only the rows present in
//! both files are compared (at least one must be). A full run must
//! reproduce exactly the committed set of rows.
//!
//! Columns listed in `volatile_columns` (in the entry or in its
//! `[reference.parameters]`, e.g. wall-clock times) are not compared.
//! Non-numeric fields must be equal as text; an empty field must stay empty.

use crate::error::CliError;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The Debian package that provides `yade`.
pub const YADE_PACKAGE: &str = "yade";
/// The interpreter the Python scripts are written for (numpy and scipy from
/// Debian's `python3-numpy`, `python3-scipy`).
pub const DEBIAN_PYTHON: &str = "/usr/bin/python3";

/// The repository root: the first directory upwards from the current one
/// that holds `reference-data/MANIFEST.toml`, else the workspace this binary
/// was built from.
pub fn repo_root() -> Result<PathBuf, CliError> {
    if let Ok(cwd) = std::env::current_dir() {
        for dir in cwd.ancestors() {
            if dir.join("reference-data").join("MANIFEST.toml").is_file() {
                return Ok(dir.to_path_buf());
            }
        }
    }
    let built = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    if built.join("reference-data").join("MANIFEST.toml").is_file() {
        return Ok(built);
    }
    Err(CliError::new(
        "cannot find reference-data/MANIFEST.toml: run from the hygrobond repository",
    ))
}

/// `reference-data/` of the repository.
pub fn reference_dir() -> Result<PathBuf, CliError> {
    Ok(repo_root()?.join("reference-data"))
}

/// A CSV as its header and its records (text fields).
#[derive(Debug, Clone, Default)]
pub struct CsvTable {
    pub headers: Vec<String>,
    pub rows: Vec<Vec<String>>,
}

impl CsvTable {
    /// Index of column `name`.
    pub fn column(&self, name: &str) -> Result<usize, CliError> {
        self.headers
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| CliError::new(format!("CSV has no column '{name}'")))
    }
}

/// Read a CSV file (lines starting with `#` are comments).
pub fn read_csv(path: &Path) -> Result<CsvTable, CliError> {
    let err = |e: csv::Error| CliError::new(format!("{}: {e}", path.display()));
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .from_path(path)
        .map_err(err)?;
    let headers = reader
        .headers()
        .map_err(err)?
        .iter()
        .map(String::from)
        .collect();
    let mut rows = Vec::new();
    for r in reader.records() {
        rows.push(r.map_err(err)?.iter().map(String::from).collect());
    }
    Ok(CsvTable { headers, rows })
}

/// A numeric field of a CSV, with the file and column in the error.
pub fn parse_f64(text: &str, what: &str) -> Result<f64, CliError> {
    text.trim()
        .parse()
        .map_err(|_| CliError::new(format!("{what}: '{text}' is not a number")))
}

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
    fn empty(e: &ManifestEntry, rows_committed: usize) -> Self {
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

/// Options of `hygrobond reference regenerate`.
#[derive(Debug, Clone, Default)]
pub struct RegenerateOptions {
    pub quick: bool,
    pub json: bool,
    /// Keep the regenerated files here (default: a temporary directory, removed).
    pub out: Option<PathBuf>,
}

/// One script run.
#[derive(Debug, Clone, Serialize)]
pub struct CommandRun {
    pub command: String,
    pub interpreter: String,
    pub files: Vec<String>,
    pub seconds: f64,
    pub ok: bool,
    pub message: String,
}

/// Whether the interpreter of a manifest entry can run here; `Err` says why not.
fn check_interpreter(interpreter: &str, program: &str) -> Result<(), String> {
    let found = if program.contains('/') {
        Path::new(program).is_file()
    } else {
        std::env::var_os("PATH")
            .map(|p| std::env::split_paths(&p).any(|d| d.join(program).is_file()))
            .unwrap_or(false)
    };
    if found {
        return Ok(());
    }
    Err(match interpreter {
        "yade" => format!(
            "yade is not installed ('{program}' not found): install the Debian package `{YADE_PACKAGE}` \
             (apt-get install -y {YADE_PACKAGE}), YADE 2023.02a"
        ),
        "python" => format!(
            "'{program}' not found: the Python scripts need Debian's {DEBIAN_PYTHON} with python3-numpy and python3-scipy"
        ),
        other => format!("'{program}' (interpreter '{other}') not found"),
    })
}

/// Last `n` lines of a text.
fn tail(text: &str, n: usize) -> String {
    let lines: Vec<&str> = text.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// Run one command line (whitespace-separated words, no shell) from `root`
/// with `--out-dir dir` appended.
fn run_command(root: &Path, command: &str, interpreter: &str, dir: &Path) -> (bool, String) {
    let words: Vec<&str> = command.split_whitespace().collect();
    let Some((program, args)) = words.split_first() else {
        return (false, "empty command".into());
    };
    if let Err(why) = check_interpreter(interpreter, program) {
        return (false, why);
    }
    let out = Command::new(program)
        .args(args)
        .arg("--out-dir")
        .arg(dir)
        .current_dir(root)
        .output();
    match out {
        Err(e) => (false, format!("cannot start '{program}': {e}")),
        Ok(o) if o.status.success() => (true, String::new()),
        Ok(o) => (
            false,
            format!(
                "exit status {}: {}",
                o.status,
                tail(
                    &format!(
                        "{}\n{}",
                        String::from_utf8_lossy(&o.stdout),
                        String::from_utf8_lossy(&o.stderr)
                    ),
                    12
                )
            ),
        ),
    }
}

/// A unique scratch directory under the system's temporary directory.
fn scratch_dir() -> Result<PathBuf, CliError> {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos())
        .unwrap_or(0);
    let dir = std::env::temp_dir().join(format!(
        "hygrobond-regenerate-{}-{nanos}",
        std::process::id()
    ));
    std::fs::create_dir_all(&dir).map_err(|e| CliError::new(format!("{}: {e}", dir.display())))?;
    Ok(dir)
}

/// The SHA-256 of a file by `sha256sum` (coreutils), if available.
fn sha256(path: &Path) -> Option<String> {
    let out = Command::new("sha256sum").arg(path).output().ok()?;
    if !out.status.success() {
        return None;
    }
    String::from_utf8(out.stdout)
        .ok()?
        .split_whitespace()
        .next()
        .map(String::from)
}

/// `hygrobond reference regenerate`: returns the report; an error (non-zero
/// exit) if any file failed, after printing the report.
pub fn regenerate(opts: &RegenerateOptions) -> Result<serde_json::Value, CliError> {
    let root = repo_root()?;
    let reference = root.join("reference-data");
    let entries = read_manifest(&reference)?;
    if entries.is_empty() {
        return Err(CliError::new(
            "reference-data/MANIFEST.toml lists no reference",
        ));
    }
    let (dir, temporary) = match &opts.out {
        Some(d) => {
            std::fs::create_dir_all(d)
                .map_err(|e| CliError::new(format!("--out {}: {e}", d.display())))?;
            let d = std::fs::canonicalize(d)
                .map_err(|e| CliError::new(format!("--out {}: {e}", d.display())))?;
            if d == std::fs::canonicalize(&reference).unwrap_or_default() {
                return Err(CliError::new(
                    "--out must not be reference-data/: the committed files are the reference",
                ));
            }
            (d, false)
        }
        None => (scratch_dir()?, true),
    };
    // One run per distinct command, in manifest order.
    let mut commands: BTreeMap<usize, (String, String, Vec<String>)> = BTreeMap::new();
    let mut order: Vec<String> = Vec::new();
    let mut skipped = Vec::new();
    for e in &entries {
        match e.command_for(opts.quick) {
            Some(c) => {
                let pos = order.iter().position(|o| o == c).unwrap_or_else(|| {
                    order.push(c.to_string());
                    order.len() - 1
                });
                commands
                    .entry(pos)
                    .or_insert_with(|| (c.to_string(), e.interpreter.clone(), Vec::new()))
                    .2
                    .push(e.file.clone());
            }
            None => skipped.push(e.file.clone()),
        }
    }
    let mut runs = Vec::new();
    let total = Instant::now();
    for (command, interpreter, files) in commands.into_values() {
        if !opts.json {
            eprintln!("running: {command}");
        }
        let t = Instant::now();
        let (ok, message) = run_command(&root, &command, &interpreter, &dir);
        runs.push(CommandRun {
            command,
            interpreter,
            files,
            seconds: t.elapsed().as_secs_f64(),
            ok,
            message,
        });
    }
    let mut files = Vec::new();
    for e in &entries {
        let Some(run) = runs.iter().find(|r| r.files.contains(&e.file)) else {
            continue;
        };
        let committed_path = reference.join(&e.file);
        let mut cmp = match read_csv(&committed_path) {
            Err(err) => failed(e, 0, format!("committed file: {err}")),
            Ok(committed) => {
                if !run.ok {
                    failed(
                        e,
                        committed.rows.len(),
                        format!("not regenerated: '{}' failed: {}", run.command, run.message),
                    )
                } else {
                    match read_csv(&dir.join(&e.file)) {
                        Err(err) => {
                            failed(e, committed.rows.len(), format!("regenerated file: {err}"))
                        }
                        Ok(new) => compare_tables(e, &committed, &new, opts.quick),
                    }
                }
            }
        };
        // The committed file must still be the one the manifest recorded.
        if let Ok(t) = read_csv(&committed_path) {
            if let Some(rows) = e.rows {
                if rows as usize != t.rows.len() {
                    cmp.pass = false;
                    cmp.problems.push(format!(
                        "committed file has {} rows, the manifest records {rows}",
                        t.rows.len()
                    ));
                }
            }
        }
        if let (Some(want), Some(have)) = (&e.sha256, sha256(&committed_path)) {
            if *want != have {
                cmp.pass = false;
                cmp.problems.push(format!(
                    "committed file's sha256 {have} differs from the manifest's {want}"
                ));
            }
        }
        files.push(cmp);
    }
    if temporary {
        let _ = std::fs::remove_dir_all(&dir);
    }
    let n_fail = files.iter().filter(|f| !f.pass).count();
    let report = serde_json::json!({
        "quick": opts.quick,
        "ok": n_fail == 0,
        "seconds": total.elapsed().as_secs_f64(),
        "runs": runs,
        "files": files,
        "skipped_no_quick_run": skipped,
        "regenerated_dir": if temporary { serde_json::Value::Null } else { serde_json::json!(dir) },
    });
    if opts.json {
        println!("{report}");
    } else {
        print!("{}", render(&runs, &files, &skipped, opts.quick));
    }
    if n_fail > 0 {
        let not_run = runs.iter().filter(|r| !r.ok).count();
        return Err(CliError::new(format!(
            "reference regenerate: {n_fail} of {} files failed ({not_run} of {} runs did not complete)",
            files.len(),
            runs.len()
        )));
    }
    Ok(report)
}

fn failed(e: &ManifestEntry, rows_committed: usize, why: String) -> FileComparison {
    let mut out = FileComparison::empty(e, rows_committed);
    out.problems.push(why);
    out
}

fn render(
    runs: &[CommandRun],
    files: &[FileComparison],
    skipped: &[String],
    quick: bool,
) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "reference regenerate{}: {} runs",
        if quick { " --quick" } else { "" },
        runs.len()
    );
    for r in runs {
        let _ = writeln!(
            s,
            "  {:>7.1} s  {}  {}",
            r.seconds,
            if r.ok { "ok    " } else { "FAILED" },
            r.command
        );
        if !r.ok {
            for line in r.message.lines() {
                let _ = writeln!(s, "             {line}");
            }
        }
    }
    let _ = writeln!(
        s,
        "\n{:<38} {:>9} {:>9} {:>9} {:>11} {:>11} {:>9} {:>8}  result",
        "file", "committed", "regen.", "compared", "max |diff|", "max rel", "rtol", "tol used"
    );
    for f in files {
        let _ = writeln!(
            s,
            "{:<38} {:>9} {:>9} {:>9} {:>11.3e} {:>11.3e} {:>9.0e} {:>8.2}  {}",
            f.file,
            f.rows_committed,
            f.rows_regenerated,
            f.rows_compared,
            f.max_abs_diff,
            f.max_rel_diff,
            f.rtol,
            f.max_tolerance_ratio,
            if f.pass { "pass" } else { "FAIL" }
        );
        for p in &f.problems {
            let _ = writeln!(s, "    {p}");
        }
    }
    for k in skipped {
        let _ = writeln!(s, "{k:<38} skipped: its manifest entry has quick = false");
    }
    let _ = writeln!(
        s,
        "('tol used' = max |diff| / (atol + rtol |committed|); <= 1 passes)"
    );
    s
}

#[cfg(test)]
mod tests {
    use super::*;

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
