//! Rolling resistance: the elastic-plastic spring-dashpot model (type C of
//! Ai, Chen, Rotter & Ooi 2011, Powder Technology 206, 269-282).
//!
//! Spring: `k_r = 2.25 k_n mu_r^2 R*^2` with `k_n` the normal tangent
//! stiffness; torque increment `-k_r dtheta_r`, `dtheta_r` the tangential
//! part of `(omega_i - omega_j) dt`; limit `mu_r R* F_n` (full mobilisation).
//! Dashpot: `-eta_r C_crit omega_r`, `C_crit = 2 sqrt(I_r k_r)`, only while
//! the spring is below its limit (Ai's `f = 0`).

use super::geometry::{ContactGeometry, NormalForce, Partner};
use super::pair_coeffs::PairCoeffs;
use crate::math::{rotate_onto_plane, Vec3};
use crate::state::ContactHistory;

/// Rolling torque on `i` (N m); `j` receives the opposite.
#[inline(always)]
pub fn torque(
    g: &ContactGeometry,
    c: &PairCoeffs,
    n: &NormalForce,
    h: &mut ContactHistory,
) -> Vec3 {
    let mu_r = c.material.rolling_friction;
    if mu_r == 0.0 {
        return Vec3::zeros();
    }
    let normal = g.normal;
    let w = match g.partner {
        Partner::Sphere { omega, .. } => g.omega_i - omega,
        Partner::Wall => g.omega_i,
    };
    let w_roll = w - normal * normal.dot(&w);
    let k_r = 2.25 * n.stiffness * mu_r * mu_r * g.r_eff * g.r_eff;
    let stored = h.rolling_torque();
    let spring = rotate_onto_plane(*stored, &normal) - k_r * w_roll * g.dt;
    let limit = mu_r * g.r_eff * n.force;
    let len = spring.norm();
    if len > limit {
        *stored = if len > 0.0 {
            spring * (limit / len)
        } else {
            spring
        };
        *stored
    } else {
        *stored = spring;
        let c_crit = 2.0 * (g.rolling_inertia * k_r).sqrt();
        spring - c.material.rolling_damping * c_crit * w_roll
    }
}
