//! Mindlin's no-slip tangential contact (Mindlin 1949; Di Renzo & Di Maio
//! 2004): stiffness `k_t = 8 G* sqrt(R* delta)`, damping
//! `2 sqrt(5/6) beta sqrt(k_t m*)` with `beta = eta/sqrt(5)` the normal
//! law's damping in EDEM's convention, spring displacement `xi` accumulated
//! from the tangential contact velocity.
//!
//! The history (the spring's displacement, m) is rotated onto the current
//! tangent plane keeping its length, then `xi += v_t dt`; the trial force
//! `-k_t xi - c_t v_t` is capped at `mu F_n` and, when capped, the spring
//! is reset to match the capped force (Luding 2008).

use super::geometry::{ContactGeometry, NormalForce};
use super::pair_coeffs::PairCoeffs;
use crate::math::{rotate_onto_plane, Vec3};
use crate::state::ContactHistory;

/// Tangential force on `i` (N).
#[inline(always)]
pub fn tangential_force(
    g: &ContactGeometry,
    c: &PairCoeffs,
    n: &NormalForce,
    h: &mut ContactHistory,
) -> Vec3 {
    let k_t = 8.0 * c.material.g_star * (g.r_eff * g.overlap.max(0.0)).sqrt();
    let beta = c.hertz_eta / 5f64.sqrt();
    let c_t = 2.0 * (5.0f64 / 6.0).sqrt() * beta * (k_t * g.m_eff).sqrt();
    capped_spring(g, k_t, c_t, c.material.sliding_friction * n.force, h)
}

/// A tangential spring-dashpot `(k_t, c_t)` capped at `limit` (N), with
/// the spring reset when capped (Luding 2008); shared by the linear law.
#[inline(always)]
pub fn capped_spring(
    g: &ContactGeometry,
    k_t: f64,
    c_t: f64,
    limit: f64,
    h: &mut ContactHistory,
) -> Vec3 {
    let normal = g.normal;
    let xi_stored = h.spring_displacement();
    let vc = g.contact_velocity();
    let vt = vc - normal * normal.dot(&vc);
    let xi = rotate_onto_plane(*xi_stored, &normal) + vt * g.dt;
    let trial = -k_t * xi - c_t * vt;
    let t = trial.norm();
    if t > limit && t > 0.0 {
        let capped = trial * (limit / t);
        *xi_stored = if k_t > 0.0 {
            -(capped + c_t * vt) / k_t
        } else {
            Vec3::zeros()
        };
        capped
    } else {
        *xi_stored = xi;
        trial
    }
}
