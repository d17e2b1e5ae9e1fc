//! The validity policy: what to do with inputs that are physically possible
//! but outside the range in which the paper's model was built.
//!
//! The paper's ranges: saturation `0.05 <= S <= 0.3` (section 2.1, the range
//! of (2) and of the cubic), dimensionless pressure `0.1 <= F_pK <= 18`
//! (validity range of (9)-(12)), and contact angle `delta = 0` for the cubic
//! (the cubic carries no dependence on `delta`).

use crate::error::{ErrorKind, KernelError, Result, ValidRange};
use crate::param::Param;

/// Saturation range of the model, section 2.1 of the paper.
pub const SATURATION_VALIDITY: ValidRange = ValidRange::closed(0.05, 0.3);
/// `F_pK` range of the cubic (9)-(12), section 2.1 of the paper.
pub const F_PK_VALIDITY: ValidRange = ValidRange::closed(0.1, 18.0);
/// The cubic (9)-(12) holds for `delta = 0` only.
pub const CUBIC_CONTACT_ANGLE_VALIDITY: ValidRange = ValidRange::closed(0.0, 0.0);

/// How to treat inputs outside the model's validity range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Validity {
    /// Out-of-validity inputs are errors ([`ErrorKind::OutsideModelValidity`]).
    #[default]
    Strict,
    /// Out-of-validity inputs are computed and flagged as extrapolated.
    Permissive,
}

/// A result with a flag that says whether any input lay outside the model's
/// validity range (possible only under [`Validity::Permissive`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Checked<T> {
    pub value: T,
    pub extrapolated: bool,
}

impl<T> Checked<T> {
    pub fn map<U>(self, f: impl FnOnce(T) -> U) -> Checked<U> {
        Checked {
            value: f(self.value),
            extrapolated: self.extrapolated,
        }
    }
}

impl Validity {
    /// `Ok(false)` inside `valid`, `Ok(true)` outside under `Permissive`,
    /// an error outside under `Strict`.
    pub fn assess(self, param: Param, value: f64, valid: ValidRange) -> Result<bool> {
        if valid.contains(value) {
            return Ok(false);
        }
        match self {
            Validity::Permissive => Ok(true),
            Validity::Strict => Err(KernelError {
                param,
                value,
                valid,
                kind: ErrorKind::OutsideModelValidity,
            }),
        }
    }
}
