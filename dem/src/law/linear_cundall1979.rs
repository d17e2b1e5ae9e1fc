//! The linear spring-dashpot of Cundall & Strack (1979), normal
//! `F = k delta + 2 zeta sqrt(k m*) d(delta)/dt` (clamped at zero: the
//! dashpot never pulls), and its tangential spring `k_t = ratio k_n` with
//! damping `2 zeta sqrt(k_t m*)` and the Coulomb cap of
//! [`super::mindlin1949::capped_spring`].

use super::geometry::{ContactGeometry, NormalForce};
use super::mindlin1949::capped_spring;
use super::pair_coeffs::PairCoeffs;
use super::restitution_tsuji1992::linear_dashpot;
use crate::math::Vec3;
use crate::state::ContactHistory;

#[inline(always)]
pub fn normal_force(g: &ContactGeometry, c: &PairCoeffs, k: f64) -> NormalForce {
    let d = g.overlap.max(0.0);
    let rate = g.dv.dot(&g.normal);
    let elastic = k * d;
    let damping = linear_dashpot(c.linear_two_zeta, k, g.m_eff, rate);
    NormalForce {
        force: (elastic + damping).max(0.0),
        elastic,
        stiffness: k,
    }
}

/// Tangential force on `i` (N).
#[inline(always)]
pub fn tangential_force(
    g: &ContactGeometry,
    c: &PairCoeffs,
    n: &NormalForce,
    stiffness_ratio: f64,
    h: &mut ContactHistory,
) -> Vec3 {
    let k_t = stiffness_ratio * n.stiffness;
    let c_t = c.linear_two_zeta * (k_t * g.m_eff).sqrt();
    capped_spring(g, k_t, c_t, c.material.sliding_friction * n.force, h)
}
