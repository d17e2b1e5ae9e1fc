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
    e.parameter
}

/// A rejected input, in the names and units of this API.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApiError {
    pub status: HbStatus,
    /// The parameter's name (`contact_angle_deg`, `gap_ratio`, `f_pk`, ...).
    pub parameter: &'static str,
    pub value: f64,
    /// The valid range; for `HB_ERR_INVALID_ARGUMENT` the valid choices' span.
    pub valid: ValidRange,
    /// The kernel's error when the kernel rejected the input.
    pub kernel: Option<KernelError>,
    /// Scale from the kernel's unit to this API's (rad -> deg), 1 otherwise.
    pub scale: f64,
    /// For `HB_ERR_INVALID_ARGUMENT`: what the valid choices are.
    pub choices: &'static str,
}

impl ApiError {
    /// An input of this API (not the kernel's) outside `valid`.
    pub fn out_of_range(parameter: &'static str, value: f64, valid: ValidRange) -> Self {
        Self {
            status: HB_ERR_OUT_OF_RANGE,
            parameter,
            value,
            valid,
            kernel: None,
            scale: 1.0,
            choices: "",
        }
    }

    /// A choice that is none of its constants.
    pub fn invalid_choice(parameter: &'static str, value: f64, choices: &'static str) -> Self {
        Self {
            status: HB_ERR_INVALID_ARGUMENT,
            choices,
            ..Self::out_of_range(parameter, value, ValidRange::closed(0.0, 1.0))
        }
    }

    /// A NULL pointer where one was required.
    pub fn null(parameter: &'static str) -> Self {
        Self {
            status: HB_ERR_NULL_POINTER,
            choices: "a non-NULL pointer",
            ..Self::out_of_range(parameter, 0.0, ValidRange::closed(0.0, 0.0))
        }
    }

    /// A caught panic (never expected).
    pub fn panic() -> Self {
        Self {
            status: HB_ERR_PANIC,
            choices: "no panic (this is a bug in hygrobond)",
            ..Self::null("internal")
        }
    }
}

impl From<KernelError> for ApiError {
    /// Translate the kernel's radians into this API's degrees.
    fn from(e: KernelError) -> Self {
        let (parameter, scale) = match param_name(&e) {
            "contact_angle_rad" => ("contact_angle_deg", DEG),
            "filling_angle_rad" => ("filling_angle_deg", DEG),
            other => (other, 1.0),
        };
        Self {
            status: match e.kind {
                ErrorKind::OutOfRange => HB_ERR_OUT_OF_RANGE,
                ErrorKind::OutsideModelValidity => HB_ERR_OUTSIDE_MODEL_VALIDITY,
            },
            parameter,
            value: e.value * scale,
            valid: ValidRange {
                min: e.valid.min * scale,
                max: e.valid.max * scale,
                ..e.valid
            },
            kernel: Some(e),
            scale,
            choices: "",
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
        match (self.kernel, self.status) {
            // The kernel's own message where its names are ours.
            (Some(k), _) if self.scale == 1.0 => write!(f, "{k}"),
            (_, HB_ERR_INVALID_ARGUMENT | HB_ERR_NULL_POINTER | HB_ERR_PANIC) => write!(
                f,
                "{} = {} is invalid; valid: {}",
                self.parameter, self.value, self.choices
            ),
            _ => {
                let what = if self.status == HB_ERR_OUTSIDE_MODEL_VALIDITY {
                    "is outside the model's validity range"
                } else {
                    "is out of range"
                };
                write!(
                    f,
                    "{} = {} {what}; valid: {}",
                    self.parameter,
                    self.value,
                    Range(&self.valid, self.parameter)
                )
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
