//! The normal contact of Hertz (1882) with the dashpot of Tsuji et al.
//! (1992): `F = 4/3 E* sqrt(R*) delta^(3/2) + eta sqrt(K m*) delta^(1/4)
//! d(delta)/dt`, `K = 4/3 E* sqrt(R*)`, `eta` from the target restitution
//! ([`super::restitution_tsuji1992`]). Tangent stiffness `2 E* sqrt(R* delta)`.
//! The total force is clamped at zero: the dashpot never pulls.

use super::geometry::{ContactGeometry, NormalForce};
use super::pair_coeffs::PairCoeffs;
use super::restitution_tsuji1992::hertz_dashpot;

#[inline(always)]
pub fn normal_force(g: &ContactGeometry, c: &PairCoeffs) -> NormalForce {
    let d = g.overlap.max(0.0);
    let rate = g.dv.dot(&g.normal); // d(delta)/dt, > 0 approaching
    let k = 4.0 / 3.0 * c.material.e_star * g.r_eff.sqrt();
    let root = d.sqrt();
    let elastic = k * d * root;
    let damping = hertz_dashpot(c.hertz_eta, k, g.m_eff, root, rate);
    NormalForce {
        force: (elastic + damping).max(0.0),
        elastic,
        stiffness: 1.5 * k * root,
    }
}
