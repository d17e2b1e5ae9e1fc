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
use crate::reference::csv::read_csv;
use crate::reference::manifest::{compare_tables, read_manifest, FileComparison, ManifestEntry};
use crate::reference::repo_root;
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

/// The Debian package that provides `yade`.
pub const YADE_PACKAGE: &str = "yade";
/// The interpreter the Python scripts are written for (numpy and scipy from
/// Debian's `python3-numpy`, `python3-scipy`).
pub const DEBIAN_PYTHON: &str = "/usr/bin/python3";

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
