//! Rolling resistance: the elastic-plastic spring-dashpot model (type C of
//! Ai, Chen, Rotter & Ooi 2011, Powder Technology 206, 269-282).
//!
//! Spring: `k_r = 2.25 k_n mu_r^2 R*^2` with `k_n` the normal tangent
//! stiffness; torque increment `-k_r dtheta_r`, `dtheta_r` the tangential
//! part of `(omega_i - omega_j) dt`; limit `mu_r R* F_n` (full mobilisation).
//! Dashpot: `-eta_r C_crit omega_r`, `C_crit = 2 sqrt(I_r k_r)`, only while
//! the spring is below its limit (Ai's `f = 0`).

use super::tangential::rotate_onto_plane;
use super::{ContactGeometry, ContactHistory, NormalForce, PairLaw};
use crate::particles::Vec3;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum RollingLaw {
    ElasticPlastic,
    None,
}

impl RollingLaw {
    /// Rolling torque on `i` (N m); `j` receives the opposite.
    #[inline(always)]
    pub fn torque(
        &self,
        g: &ContactGeometry,
        law: &PairLaw,
        n: &NormalForce,
        h: &mut ContactHistory,
    ) -> Vec3 {
        let mu_r = law.material.rolling_friction;
        if matches!(self, RollingLaw::None) || mu_r == 0.0 {
            return Vec3::zeros();
        }
        let normal = g.normal;
        let w = if g.r_j.is_finite() {
            g.omega_i - g.omega_j
        } else {
            g.omega_i
        };
        let w_roll = w - normal * normal.dot(&w);
        let k_r = 2.25 * n.stiffness * mu_r * mu_r * g.r_eff * g.r_eff;
        let spring = rotate_onto_plane(h.rolling, &normal) - k_r * w_roll * g.dt;
        let limit = mu_r * g.r_eff * n.force;
        let len = spring.norm();
        if len > limit {
            h.rolling = if len > 0.0 {
                spring * (limit / len)
            } else {
                spring
            };
            h.rolling
        } else {
            h.rolling = spring;
            let c_crit = 2.0 * (g.rolling_inertia * k_r).sqrt();
            spring - law.material.rolling_damping * c_crit * w_roll
        }
    }
}
