//! Errors of the C ABI and the Python package: a status code, the parameter
//! in the caller's names and units (degrees, not the kernel's radians), its
//! value and its valid range, and the message.

use core::fmt;
use hygrobond_kernel::{ErrorKind, KernelError, ValidRange};

/// Status codes returned by every `hb_*` function that can fail.
pub type HbStatus = i32;
/// Success.
pub const HB_OK: HbStatus = 0;
/// An input lies outside the physical or mathematical domain.
pub const HB_ERR_OUT_OF_RANGE: HbStatus = 1;
/// An input is possible but outside the paper's validity range (strict validity only).
pub const HB_ERR_OUTSIDE_MODEL_VALIDITY: HbStatus = 2;
/// A choice (method, validity, solubility source) is not one of its constants,
/// or two inputs exclude each other.
pub const HB_ERR_INVALID_ARGUMENT: HbStatus = 3;
/// A required pointer was NULL.
pub const HB_ERR_NULL_POINTER: HbStatus = 4;
/// A Rust panic was caught at the boundary (a bug: please report it).
pub const HB_ERR_PANIC: HbStatus = 5;

const DEG: f64 = 180.0 / core::f64::consts::PI;

/// The one place that reads the kernel's parameter name.
pub fn param_name(e: &KernelError) -> &'static str {
    e.param.name()
}

/// A rejected input, in the names and units of this API.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApiError {
    pub status: HbStatus,
    source: Source,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Source {
    /// The kernel rejected it; `name` and `scale` (rad -> deg) are this API's.
    Kernel {
        err: KernelError,
        name: &'static str,
        scale: f64,
    },
    /// This API rejected it; `choices` describes valid choices or pointers.
    Api {
        parameter: &'static str,
        value: f64,
        valid: ValidRange,
        choices: &'static str,
    },
}

impl ApiError {
    /// An input of this API (not the kernel's) outside `valid`.
    pub fn out_of_range(parameter: &'static str, value: f64, valid: ValidRange) -> Self {
        Self {
            status: HB_ERR_OUT_OF_RANGE,
            source: Source::Api {
                parameter,
                value,
                valid,
                choices: "",
            },
        }
    }

    fn with(status: HbStatus, parameter: &'static str, value: f64, choices: &'static str) -> Self {
        Self {
            status,
            source: Source::Api {
                parameter,
                value,
                valid: ValidRange::closed(0.0, 0.0),
                choices,
            },
        }
    }

    /// A choice that is none of its constants.
    pub fn invalid_choice(parameter: &'static str, value: f64, choices: &'static str) -> Self {
        Self::with(HB_ERR_INVALID_ARGUMENT, parameter, value, choices)
    }

    /// A NULL pointer where one was required.
    pub fn null(parameter: &'static str) -> Self {
        Self::with(HB_ERR_NULL_POINTER, parameter, 0.0, "a non-NULL pointer")
    }

    /// A caught panic (never expected).
    pub fn panic() -> Self {
        Self::with(
            HB_ERR_PANIC,
            "internal",
            0.0,
            "no panic (a bug in hygrobond)",
        )
    }

    /// The parameter's name in this API (`contact_angle_deg`, `gap_ratio`, `f_pk`, ...).
    pub fn parameter(&self) -> &'static str {
        match self.source {
            Source::Kernel { name, .. } => name,
            Source::Api { parameter, .. } => parameter,
        }
    }

    /// The rejected value, in this API's unit.
    pub fn value(&self) -> f64 {
        match self.source {
            Source::Kernel { err, scale, .. } => err.value * scale,
            Source::Api { value, .. } => value,
        }
    }

    /// The valid range, in this API's unit (for a choice: meaningless, see the message).
    pub fn valid(&self) -> ValidRange {
        match self.source {
            Source::Kernel { err, scale, .. } => ValidRange {
                min: err.valid.min * scale,
                max: err.valid.max * scale,
                ..err.valid
            },
            Source::Api { valid, .. } => valid,
        }
    }
}

impl From<KernelError> for ApiError {
    /// Translate the kernel's radians into this API's degrees.
    fn from(err: KernelError) -> Self {
        let (name, scale) = match param_name(&err) {
            "contact_angle_rad" => ("contact_angle_deg", DEG),
            "filling_angle_rad" => ("filling_angle_deg", DEG),
            other => (other, 1.0),
        };
        Self {
            status: match err.kind {
                ErrorKind::OutOfRange => HB_ERR_OUT_OF_RANGE,
                ErrorKind::OutsideModelValidity => HB_ERR_OUTSIDE_MODEL_VALIDITY,
            },
            source: Source::Kernel { err, name, scale },
        }
    }
}

struct Range<'a>(&'a ValidRange, &'a str);
impl fmt::Display for Range<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        self.0.describe(self.1, f)
    }
}

impl fmt::Display for ApiError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.source {
            // The kernel's own message where its names and units are ours.
            Source::Kernel {
                err, scale: 1.0, ..
            } => write!(f, "{err}"),
            Source::Api { choices, .. } if !choices.is_empty() => write!(
                f,
                "{} = {} is invalid; valid: {choices}",
                self.parameter(),
                self.value()
            ),
            _ => {
                let what = if self.status == HB_ERR_OUTSIDE_MODEL_VALIDITY {
                    "is outside the model's validity range"
                } else {
                    "is out of range"
                };
                let name = self.parameter();
                write!(f, "{name} = {} {what}; valid: ", self.value())?;
                write!(f, "{}", Range(&self.valid(), name))
            }
        }
    }
}

/// Check an input of this API against `valid`.
pub fn check(parameter: &'static str, value: f64, valid: ValidRange) -> Result<f64, ApiError> {
    if valid.contains(value) {
        Ok(value)
    } else {
        Err(ApiError::out_of_range(parameter, value, valid))
    }
}
