//! Materials of particles and walls.

use serde::{Deserialize, Serialize};

/// Elastic and frictional properties of one material (particles or walls).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Material {
    /// Density (kg/m^3).
    pub density: f64,
    /// Young's modulus E (Pa).
    pub youngs_modulus: f64,
    /// Poisson's ratio nu (-).
    pub poisson_ratio: f64,
    /// Coefficient of restitution e (-) of a normal impact.
    pub restitution: f64,
    /// Coulomb sliding friction mu (-).
    pub sliding_friction: f64,
    /// Rolling friction mu_r (-): rolling torque limit `mu_r R* F_n`.
    pub rolling_friction: f64,
    /// Viscous damping ratio eta_r (-) of the rolling spring (Ai et al. 2011).
    pub rolling_damping: f64,
}

/// Shear modulus `G = E / (2 (1 + nu))` (Pa).
pub fn shear_modulus(m: &Material) -> f64 {
    m.youngs_modulus / (2.0 * (1.0 + m.poisson_ratio))
}

/// Rayleigh time of a sphere of radius `r` (s):
/// `pi r sqrt(rho/G) / (0.1631 nu + 0.8766)` (e.g. Li et al. 2005).
pub fn rayleigh_time(m: &Material, radius: f64) -> f64 {
    std::f64::consts::PI * radius * (m.density / shear_modulus(m)).sqrt()
        / (0.1631 * m.poisson_ratio + 0.8766)
}
