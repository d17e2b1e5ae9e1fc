//! Typed errors: every rejected input names the parameter, its value and the
//! valid range. No function of this crate panics or returns NaN.

use crate::param::Param;
use core::fmt;

/// A closed or open interval that an input must lie in.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ValidRange {
    pub min: f64,
    pub max: f64,
    pub min_inclusive: bool,
    pub max_inclusive: bool,
}

impl ValidRange {
    /// `min <= x <= max`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: true,
            max_inclusive: true,
        }
    }
    /// `min < x < max`.
    pub const fn open(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: false,
            max_inclusive: false,
        }
    }
    /// `min < x <= max`.
    pub const fn open_closed(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: false,
            max_inclusive: true,
        }
    }
    /// `min <= x < max`.
    pub const fn closed_open(min: f64, max: f64) -> Self {
        Self {
            min,
            max,
            min_inclusive: true,
            max_inclusive: false,
        }
    }
    /// `x > 0` and finite.
    pub const fn positive() -> Self {
        Self::open(0.0, f64::INFINITY)
    }
    /// `x >= 0` and finite.
    pub const fn non_negative() -> Self {
        Self::closed_open(0.0, f64::INFINITY)
    }

    /// True when `x` lies in the range (false for NaN; infinities only where
    /// an inclusive bound is infinite, which never happens here).
    pub fn contains(&self, x: f64) -> bool {
        let lo = if self.min_inclusive {
            x >= self.min
        } else {
            x > self.min
        };
        let hi = if self.max_inclusive {
            x <= self.max
        } else {
            x < self.max
        };
        lo && hi && x.is_finite()
    }
}

impl ValidRange {
    /// Write the range with `name` standing for the value, e.g. `0 < porosity < 1`.
    pub fn describe(&self, name: &str, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let lo = if self.min_inclusive { "<=" } else { "<" };
        let hi = if self.max_inclusive { "<=" } else { "<" };
        match (self.min.is_finite(), self.max.is_finite()) {
            (true, true) if self.min == self.max => write!(f, "{name} = {}", self.min),
            (true, true) => write!(f, "{} {lo} {name} {hi} {}", self.min, self.max),
            (true, false) => {
                let op = if self.min_inclusive { ">=" } else { ">" };
                write!(f, "{name} {op} {} (finite)", self.min)
            }
            (false, true) => write!(f, "{name} {hi} {} (finite)", self.max),
            (false, false) => write!(f, "{name} finite"),
        }
    }
}

impl fmt::Display for ValidRange {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.describe("x", f)
    }
}

/// What went wrong with an input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ErrorKind {
    /// The value lies outside the physical or mathematical domain.
    OutOfRange,
    /// The value is physically possible but outside the range where the
    /// paper's model is valid (rejected under [`crate::Validity::Strict`]).
    OutsideModelValidity,
}

/// An input that a kernel function rejects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KernelError {
    /// The offending parameter ([`Param::name`] is its name in the
    /// function's signature).
    pub param: Param,
    /// The value that was given (or derived, for derived groups like `f_pk`).
    pub value: f64,
    /// The range the value must lie in.
    pub valid: ValidRange,
    pub kind: ErrorKind,
}

impl fmt::Display for KernelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let what = match self.kind {
            ErrorKind::OutOfRange => "is out of range",
            ErrorKind::OutsideModelValidity => "is outside the model's validity range",
        };
        let name = self.param.name();
        write!(f, "{name} = {} {what}; valid: ", self.value)?;
        self.valid.describe(name, f)
    }
}

/// Result type of the kernel.
pub type Result<T> = core::result::Result<T, KernelError>;

/// Reject `value` unless it lies in `valid` (NaN and infinities never do).
pub fn check(param: Param, value: f64, valid: ValidRange) -> Result<f64> {
    if valid.contains(value) {
        Ok(value)
    } else {
        Err(KernelError {
            param,
            value,
            valid,
            kind: ErrorKind::OutOfRange,
        })
    }
}
