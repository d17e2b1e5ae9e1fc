//! Bond stiffnesses per unit bond area, equations (17)-(19).
//!
//! The paper's Table 2 gives them in N/m^3 (force per displacement per bond
//! area); Table 1's N/m^4 is a typo (see model-notes).

use crate::error::{check, Result, ValidRange};
use crate::param::Param;

/// Equation (17): stiffness per unit area `k = E / L0` (N/m^3) from the
/// elastic modulus `E` (Pa) and the length `L0` (m).
pub fn stiffness_per_area(youngs_modulus_pa: f64, length_m: f64) -> Result<f64> {
    check(
        Param::YoungsModulusPa,
        youngs_modulus_pa,
        ValidRange::positive(),
    )?;
    check(Param::LengthM, length_m, ValidRange::positive())?;
    crate::moisture::finite(Param::StiffnessPerArea, youngs_modulus_pa / length_m)
}

/// Equations (17)-(18): bond normal stiffness `k_N = E / dp` (N/m^3).
pub fn normal_stiffness_per_area(youngs_modulus_pa: f64, diameter_m: f64) -> Result<f64> {
    check(Param::DiameterM, diameter_m, ValidRange::positive())?;
    stiffness_per_area(youngs_modulus_pa, diameter_m)
}

/// Equations (17), (19): bond shear stiffness `k_T = E / (2 R_B)` (N/m^3).
pub fn shear_stiffness_per_area(youngs_modulus_pa: f64, bond_radius_m: f64) -> Result<f64> {
    check(Param::BondRadiusM, bond_radius_m, ValidRange::positive())?;
    stiffness_per_area(youngs_modulus_pa, 2.0 * bond_radius_m)
}
