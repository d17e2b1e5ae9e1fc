//! The coefficients of a contact between two materials: the mixing rule
//! and the damping that gives the pair's restitution, derived once per pair
//! of materials.

use super::restitution_tsuji1992 as restitution;
use crate::state::Material;
use serde::{Deserialize, Serialize};

/// Effective properties of a contact between materials `a` and `b`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PairMaterial {
    /// `1/E* = (1 - nu_a^2)/E_a + (1 - nu_b^2)/E_b` (Pa).
    pub e_star: f64,
    /// `1/G* = 2 (2 - nu_a)(1 + nu_a)/E_a + 2 (2 - nu_b)(1 + nu_b)/E_b` (Pa).
    pub g_star: f64,
    /// Restitution: mean of the two (-).
    pub restitution: f64,
    /// Sliding friction: mean of the two (-).
    pub sliding_friction: f64,
    /// Rolling friction: mean of the two (-).
    pub rolling_friction: f64,
    /// Rolling damping ratio: mean of the two (-).
    pub rolling_damping: f64,
    /// Young's moduli of the two (for YADE-comparable stiffness), Pa.
    pub youngs_a: f64,
    pub youngs_b: f64,
}

impl PairMaterial {
    /// The mixing rule of Hertz-Mindlin codes (e.g. Di Renzo & Di Maio
    /// 2004): series elastic moduli `E*`, `G*`; arithmetic means of
    /// restitution, friction and rolling parameters.
    pub fn di_renzo_mixing(a: &Material, b: &Material) -> Self {
        let e_star = 1.0
            / ((1.0 - a.poisson_ratio.powi(2)) / a.youngs_modulus
                + (1.0 - b.poisson_ratio.powi(2)) / b.youngs_modulus);
        let g = |m: &Material| {
            2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus
        };
        Self {
            e_star,
            g_star: 1.0 / (g(a) + g(b)),
            restitution: 0.5 * (a.restitution + b.restitution),
            sliding_friction: 0.5 * (a.sliding_friction + b.sliding_friction),
            rolling_friction: 0.5 * (a.rolling_friction + b.rolling_friction),
            rolling_damping: 0.5 * (a.rolling_damping + b.rolling_damping),
            youngs_a: a.youngs_modulus,
            youngs_b: b.youngs_modulus,
        }
    }
}

/// Mixed properties and damping coefficients of one pair of materials.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PairCoeffs {
    pub material: PairMaterial,
    /// Hertz damping `eta` giving the pair's restitution (Tsuji et al. 1992).
    pub hertz_eta: f64,
    /// Linear damping `2 zeta` giving the pair's restitution.
    pub linear_two_zeta: f64,
}

impl PairCoeffs {
    pub fn new(a: &Material, b: &Material) -> Self {
        let material = PairMaterial::di_renzo_mixing(a, b);
        let e = material.restitution;
        Self {
            material,
            hertz_eta: restitution::damping_for(restitution::Law::Hertz, e),
            linear_two_zeta: restitution::damping_for(restitution::Law::Linear, e),
        }
    }
}

/// The coefficients of every pair of materials, `a * n + b`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct CoeffTable {
    materials: Vec<Material>,
    table: Vec<PairCoeffs>,
}

impl CoeffTable {
    pub fn new(materials: &[Material]) -> Self {
        let m = materials;
        Self {
            materials: m.to_vec(),
            table: (0..m.len() * m.len())
                .map(|k| PairCoeffs::new(&m[k / m.len()], &m[k % m.len()]))
                .collect(),
        }
    }

    /// True if the table was made from these materials.
    pub fn is_for(&self, materials: &[Material]) -> bool {
        self.materials == materials
    }

    /// The coefficients of materials `a` and `b`.
    #[inline(always)]
    pub fn pair(&self, a: u16, b: u16) -> &PairCoeffs {
        &self.table[a as usize * self.materials.len() + b as usize]
    }
}
