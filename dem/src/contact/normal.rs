//! Normal contact laws.
//!
//! * Hertz (1882) with restitution-based damping after Tsuji et al. (1992):
//!   `F = 4/3 E* sqrt(R*) delta^(3/2) + eta sqrt(K m*) delta^(1/4) d(delta)/dt`,
//!   `K = 4/3 E* sqrt(R*)`, `eta` from the target restitution
//!   ([`super::restitution`]). Tangent stiffness `2 E* sqrt(R* delta)`.
//! * Linear spring-dashpot (Cundall & Strack 1979):
//!   `F = k delta + 2 zeta sqrt(k m*) d(delta)/dt`.
//! * Linear spring without dashpot, stiffness as YADE's `Ip2_CohFrictMat_*`
//!   derives it (`k = 2 E_i r_i E_j r_j/(E_i r_i + E_j r_j)`; for a wall
//!   `2 E_i E_w r_i/(E_i + E_w)`, see [`yade_normal_stiffness`]): only for
//!   the YADE-comparable configuration.
//!
//! The total force is clamped at zero: the dashpot never pulls.

use super::{ContactGeometry, NormalForce, PairLaw};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum NormalLaw {
    Hertz,
    LinearSpringDashpot { stiffness_n_m: f64 },
    YadeLinear,
}

impl NormalLaw {
    #[inline(always)]
    pub fn force(&self, g: &ContactGeometry, law: &PairLaw) -> NormalForce {
        let d = g.overlap.max(0.0);
        let rate = g.dv.dot(&g.normal); // d(delta)/dt, > 0 approaching
        match *self {
            NormalLaw::Hertz => {
                let k = 4.0 / 3.0 * law.material.e_star * g.r_eff.sqrt();
                let root = d.sqrt();
                let elastic = k * d * root;
                let damping = law.hertz_eta * (k * g.m_eff).sqrt() * root.sqrt() * rate;
                NormalForce {
                    force: (elastic + damping).max(0.0),
                    elastic,
                    stiffness: 1.5 * k * root,
                }
            }
            NormalLaw::LinearSpringDashpot { stiffness_n_m: k } => {
                let elastic = k * d;
                let damping = law.linear_two_zeta * (k * g.m_eff).sqrt() * rate;
                NormalForce {
                    force: (elastic + damping).max(0.0),
                    elastic,
                    stiffness: k,
                }
            }
            NormalLaw::YadeLinear => {
                let k = yade_normal_stiffness(g.r_i, g.r_j, law);
                NormalForce {
                    force: k * d,
                    elastic: k * d,
                    stiffness: k,
                }
            }
        }
    }
}

/// YADE's `kn` for `CohFrictMat` pairs (`Ip2_CohFrictMat_CohFrictMat_
/// CohFrictPhys`): `2 E_a R_a E_b R_b/(E_a R_a + E_b R_b)`, the series springs
/// `E R` of the two, with `R_a, R_b` the geometry's `radius1, radius2`.
/// Between spheres these are the radii. Against a wall (our infinite
/// radius) YADE's `Ig2_Wall_Sphere_ScGeom` sets `radius1 = radius2 = r`, the
/// sphere's radius for both sides (YADE 2023.02a source, `hertzian = False`
/// by default), so `k_n = 2 E_a E_b r/(E_a + E_b)`, `E r` for equal moduli:
/// pass `r_j = f64::INFINITY` for a wall.
/// (YADE's facets set `radius1 = 2 r` instead, `4/3 E r`; the comparison
/// script gives its facet cylinder a modulus that restores ours.)
#[inline(always)]
pub fn yade_normal_stiffness(r_i: f64, r_j: f64, law: &PairLaw) -> f64 {
    let (ea, eb) = (law.material.youngs_a, law.material.youngs_b);
    let ra = r_i;
    let rb = if r_j.is_finite() { r_j } else { r_i };
    2.0 * ea * ra * eb * rb / (ea * ra + eb * rb)
}
