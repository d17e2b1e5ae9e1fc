//! The mean filling angle of a bulk state: equations (2)-(4), after
//! Weigert & Ripperger (1999).

use crate::error::{check, ErrorKind, KernelError, Result, ValidRange};
use crate::param::Param;
use crate::policy::{Checked, Validity, SATURATION_VALIDITY};

/// Equation (3): gap correction `C_a = 1 + 6 a/dp` (-).
pub fn gap_correction(gap_ratio: f64) -> f64 {
    1.0 + 6.0 * gap_ratio
}

/// Equation (4): contact-angle correction `C_delta = 1 + 1.1 sin(delta)` (-),
/// `delta` in rad.
pub fn contact_angle_correction(contact_angle_rad: f64) -> f64 {
    1.0 + 1.1 * libm::sin(contact_angle_rad)
}

/// Valid contact angles (rad): `0 <= delta < 90 deg`.
pub const CONTACT_ANGLE_RANGE: ValidRange =
    ValidRange::closed_open(0.0, core::f64::consts::FRAC_PI_2);

/// Equation (2): mean half filling angle (rad)
/// `beta_bar = arcsin[(S/0.36 * eps^2/(1-eps) / C_a / C_delta)^(1/4)]`.
///
/// * `saturation` S (-), `porosity` eps (-), `contact_angle_rad` delta (rad);
/// * `gap_ratio_for_ca`: `None` omits `C_a` as the paper does (its average
///   gap in a packing is below zero); `Some(a/dp)` applies (3).
///
/// `C_delta` (4) is always applied; it is 1 at `delta = 0`. Outside
/// `0.05 <= S <= 0.3` the result is an error under [`Validity::Strict`] and
/// flagged under [`Validity::Permissive`]. A saturation so high that the
/// bracket exceeds 1 has no filling angle and is an error under both.
pub fn mean_filling_angle(
    saturation: f64,
    porosity: f64,
    contact_angle_rad: f64,
    gap_ratio_for_ca: Option<f64>,
    validity: Validity,
) -> Result<Checked<f64>> {
    check(
        Param::Saturation,
        saturation,
        ValidRange::open_closed(0.0, 1.0),
    )?;
    check(Param::Porosity, porosity, ValidRange::open(0.0, 1.0))?;
    check(
        Param::ContactAngleRad,
        contact_angle_rad,
        CONTACT_ANGLE_RANGE,
    )?;
    let c_a = match gap_ratio_for_ca {
        None => 1.0,
        Some(g) => gap_correction(check(
            Param::GapRatio,
            g,
            ValidRange::open(-1.0 / 6.0, 1.0e3),
        )?),
    };
    let extrapolated = validity.assess(Param::Saturation, saturation, SATURATION_VALIDITY)?;
    let c_delta = contact_angle_correction(contact_angle_rad);
    let group = porosity * porosity / (1.0 - porosity) / 0.36 / c_a / c_delta;
    let bracket = saturation * group;
    if !(bracket <= 1.0) {
        // sin(beta_bar) would exceed 1: name the saturation and its bound.
        return Err(KernelError {
            param: Param::Saturation,
            value: saturation,
            valid: ValidRange::open_closed(0.0, 1.0 / group),
            kind: ErrorKind::OutOfRange,
        });
    }
    let beta = libm::asin(libm::sqrt(libm::sqrt(bracket)));
    Ok(Checked {
        value: beta,
        extrapolated,
    })
}
