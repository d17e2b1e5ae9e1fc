//! Command-line errors: one line on stderr, exit status 2, naming the flag
//! (or configuration key), its value and the valid range.

use hygrobond_kernel::{ErrorKind, KernelError, ValidRange};
use std::fmt;

/// A user-facing error; `main` prints it as one line and exits with 2.
#[derive(Debug, Clone, PartialEq)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

impl CliError {
    pub fn new(msg: impl Into<String>) -> Self {
        Self(msg.into())
    }
}

/// How a kernel parameter appears to the user: its flag or key, and the
/// factor from the kernel's unit to the user's (e.g. rad -> deg).
#[derive(Debug, Clone, Copy)]
pub struct Alias {
    pub kernel: &'static str,
    pub user: &'static str,
    pub scale: f64,
}

pub const fn alias(kernel: &'static str, user: &'static str) -> Alias {
    Alias {
        kernel,
        user,
        scale: 1.0,
    }
}

pub const fn alias_scaled(kernel: &'static str, user: &'static str, scale: f64) -> Alias {
    Alias {
        kernel,
        user,
        scale,
    }
}

fn scaled(r: ValidRange, k: f64) -> ValidRange {
    ValidRange {
        min: r.min * k,
        max: r.max * k,
        ..r
    }
}

struct Range<'a>(&'a ValidRange, &'a str);
impl fmt::Display for Range<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.describe(self.1, f)
    }
}

/// Translate a kernel error into the user's names and units. Parameters
/// without an alias are derived quantities: say what they derive from.
pub fn from_kernel(err: KernelError, aliases: &[Alias], derived_from: &str) -> CliError {
    let what = match err.kind {
        ErrorKind::OutOfRange => "is out of range",
        ErrorKind::OutsideModelValidity => {
            "is outside the model's validity range (use --permissive to compute it anyway, flagged as extrapolated)"
        }
    };
    match aliases.iter().find(|a| a.kernel == err.parameter) {
        Some(a) => {
            let valid = scaled(err.valid, a.scale);
            CliError(format!(
                "{} = {} {what}; valid: {}",
                a.user,
                err.value * a.scale,
                Range(&valid, a.user)
            ))
        }
        None => CliError(format!(
            "{} = {} (derived from {derived_from}) {what}; valid: {}",
            err.parameter,
            err.value,
            Range(&err.valid, err.parameter)
        )),
    }
}

/// Reject non-finite numbers early with the flag's name (clap accepts "NaN"
/// and "inf" as f64).
pub fn finite(flag: &str, value: f64) -> Result<f64, CliError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(CliError(format!("{flag} = {value} is not a finite number")))
    }
}

/// Check `value` against `valid`, naming `flag`.
pub fn in_range(flag: &str, value: f64, valid: ValidRange) -> Result<f64, CliError> {
    if valid.contains(value) {
        Ok(value)
    } else {
        Err(CliError(format!(
            "{flag} = {value} is out of range; valid: {}",
            Range(&valid, flag)
        )))
    }
}
