//! # hygrobond-kernel
//!
//! The equations (1)-(19) of Haber & Kartnig (2020), "Development of a new
//! DEM contact model for hygroscopic bulk solids", FME Transactions 48,
//! 432-438, as pure functions of SI values (dimensionless groups `a/dp`,
//! `F_pK` where the paper uses them). `no_std`, no heap allocation, no
//! `unsafe`, no panics: every fallible function returns a [`Result`] whose
//! [`KernelError`] names the parameter (a [`Param`]), its value and the valid range.
//!
//! | Equation | Function |
//! |---|---|
//! | (1) | [`moisture::saturation_from_volumes`] |
//! | (2) | [`filling::mean_filling_angle`] |
//! | (3), (4) | [`filling::gap_correction`], [`filling::contact_angle_correction`] |
//! | (5) | [`capillary::capillary_pressure_pa`] |
//! | (6), (7) | [`capillary::radii`] |
//! | (8) | [`capillary::dimensionless_pressure`], [`capillary::bulk_pressure`] |
//! | exact toroid | [`toroidal::filling_angle`], [`toroidal::rupture`], [`toroidal::bridge_volume`], [`toroidal::gorge_force_over_pi_gamma_dp`] |
//! | (9) | [`cubic::CubicCoefficients::gap_ratio`], [`cubic::real_roots_deg`], [`cubic::filling_angle`] |
//! | (10), (11) | [`cubic::coefficient_a`], [`cubic::coefficient_b`] |
//! | (12), refitted | [`cubic::coefficient_c`], [`cubic_fit`] |
//! | (13), (14) | [`bond::bond_radius`] |
//! | Table 3 | [`bond::solubility`] |
//! | (15), (16) | [`moisture::moisture_content`], [`moisture::saturation_from_moisture`] |
//! | Table 4 | [`moisture::sorption_moisture_content`] |
//! | (17)-(19) | [`stiffness::normal_stiffness_per_area`], [`stiffness::shear_stiffness_per_area`] |
//! | (2)-(14) chained | [`sizing::BondSizer`] |
//! | (2)-(14), (17)-(19) for two unequal spheres (toroid or Laplace-Young) | [`sizing_two::TwoSphereSizer`], [`sizing_two::normal_stiffness_per_area`] |
//! | (14) across a storage history (equivalent time), isotherm, CRH | [`history::continue_growth`], [`history::bond_radius`], [`history::Isotherm`], [`history::check_history`] |
//! | exact Laplace-Young, two radii, contact angle | [`laplace_young::bridge`], [`laplace_young::rupture`], [`laplace_young::bridge_for_volume`] |
//!
//! Angles are in radians except the cubic's variable, which the paper
//! writes in degrees (`*_deg`).
#![no_std]
#![forbid(unsafe_code)]
// `!(x > 0.0)` is how this crate rejects NaN along with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod bond;
pub mod capillary;
pub mod cubic;
pub mod cubic_fit;
pub mod error;
pub mod filling;
pub mod history;
mod interp;
pub mod laplace_young;
pub mod moisture;
pub mod param;
pub mod policy;
mod roots;
pub mod sizing;
pub mod sizing_two;
pub mod stiffness;
pub mod toroidal;
pub mod water;

pub use error::{ErrorKind, KernelError, Result, ValidRange};
pub use param::Param;
pub use policy::{Checked, Validity};
