//! Tangential contact laws, each with a Coulomb limit and its history
//! carried between steps.
//!
//! * Mindlin no-slip (Mindlin 1949; Di Renzo & Di Maio 2004): stiffness
//!   `k_t = 8 G* sqrt(R* delta)`, damping `2 sqrt(5/6) beta sqrt(k_t m*)`
//!   with `beta = eta/sqrt(5)` the normal law's damping in EDEM's
//!   convention, spring displacement `xi` accumulated from the tangential
//!   contact velocity.
//! * Linear spring `k_t = ratio k_n` with damping `2 zeta sqrt(k_t m*)`.
//! * YADE-comparable incremental shear force (`Law2_ScGeom6D_CohFrictPhys_
//!   CohesionMoment`, see docs/yade-cohesive-law.md), comparison only.
//!
//! Mindlin and linear: the history is rotated onto the current tangent
//! plane keeping its length, then `xi += v_t dt`; the trial force
//! `-k_t xi - c_t v_t` is capped at `mu F_n` and, when capped, the spring
//! is reset to match the capped force (Luding 2008).

use super::{ContactGeometry, ContactHistory, NormalForce, PairLaw};
use crate::particles::Vec3;
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum TangentialLaw {
    Mindlin,
    Linear {
        stiffness_ratio: f64,
    },
    /// YADE's incremental shear with `ks = ks_over_kn kn`.
    YadeIncremental {
        ks_over_kn: f64,
    },
    None,
}

/// `v` projected onto the plane normal to `n`, rescaled to `v`'s length.
#[inline(always)]
pub fn rotate_onto_plane(v: Vec3, n: &Vec3) -> Vec3 {
    let len = v.norm();
    if len == 0.0 {
        return v;
    }
    let p = v - n * n.dot(&v);
    let plen = p.norm();
    if plen == 0.0 {
        Vec3::zeros()
    } else {
        p * (len / plen)
    }
}

impl TangentialLaw {
    /// Tangential force on `i` (N).
    #[inline(always)]
    pub fn force(
        &self,
        g: &ContactGeometry,
        law: &PairLaw,
        n: &NormalForce,
        h: &mut ContactHistory,
    ) -> Vec3 {
        let normal = g.normal;
        let mu = law.material.sliding_friction;
        let spring_damper = |k_t: f64, c_t: f64, h: &mut ContactHistory| {
            let vc = g.contact_velocity();
            let vt = vc - normal * normal.dot(&vc);
            let xi = rotate_onto_plane(h.tangential, &normal) + vt * g.dt;
            let trial = -k_t * xi - c_t * vt;
            let limit = mu * n.force;
            let t = trial.norm();
            if t > limit && t > 0.0 {
                let capped = trial * (limit / t);
                h.tangential = if k_t > 0.0 {
                    -(capped + c_t * vt) / k_t
                } else {
                    Vec3::zeros()
                };
                capped
            } else {
                h.tangential = xi;
                trial
            }
        };
        match *self {
            TangentialLaw::Mindlin => {
                let k_t = 8.0 * law.material.g_star * (g.r_eff * g.overlap.max(0.0)).sqrt();
                let beta = law.hertz_eta / 5f64.sqrt();
                let c_t = 2.0 * (5.0f64 / 6.0).sqrt() * beta * (k_t * g.m_eff).sqrt();
                spring_damper(k_t, c_t, h)
            }
            TangentialLaw::Linear { stiffness_ratio } => {
                let k_t = stiffness_ratio * n.stiffness;
                let c_t = law.linear_two_zeta * (k_t * g.m_eff).sqrt();
                spring_damper(k_t, c_t, h)
            }
            TangentialLaw::YadeIncremental { ks_over_kn } => {
                yade_shear(g, ks_over_kn * n.stiffness, law, n.force, h)
            }
            TangentialLaw::None => Vec3::zeros(),
        }
    }
}

/// YADE's incremental shear update (docs/yade-cohesive-law.md, sections 4.2
/// and 5): the stored shear force on `j`, rotated by the change of normal
/// (`Fs -= Fs x (n_old x n)`) and by the mean spin about the old normal,
/// plus `-ks shearInc`. Returns the trial force before any cap.
#[inline(always)]
pub fn yade_shear_trial(g: &ContactGeometry, ks: f64, fs_prev: Vec3, n_prev: Vec3) -> Vec3 {
    let n = g.normal;
    let mut fs = fs_prev;
    if n_prev != Vec3::zeros() {
        let orth = n_prev.cross(&n);
        let twist_axis = n_prev * (0.5 * g.dt * n_prev.dot(&(g.omega_i + g.omega_j)));
        fs -= fs.cross(&orth);
        fs -= fs.cross(&twist_axis);
    }
    let v12 = yade_relative_velocity(g);
    fs - ks * (v12 - n * n.dot(&v12)) * g.dt
}

/// The YADE contact (no adhesion): trial shear capped at
/// `max(0, F_n tan(phi))`. Returns the force on `i` (`-Fs`).
#[inline(always)]
fn yade_shear(
    g: &ContactGeometry,
    ks: f64,
    law: &PairLaw,
    normal_force: f64,
    h: &mut ContactHistory,
) -> Vec3 {
    let mut fs = yade_shear_trial(g, ks, h.tangential, h.normal);
    let max_fs = (normal_force * law.material.sliding_friction).max(0.0);
    let len = fs.norm();
    if len > max_fs {
        fs *= if len > 0.0 { max_fs / len } else { 0.0 };
    }
    h.tangential = fs;
    -fs
}

/// YADE's `v12 = alpha (v2 - v1) + w2 x (-r2 n) - w1 x (r1 n)` with the
/// ratcheting correction `alpha = (r1 + r2)/(r1 + r2 - u_n)`
/// (`ScGeom::getIncidentVel`). Between spheres `r1 + r2 - u_n` is the
/// distance. Against a wall YADE's `Ig2_Wall_Sphere_ScGeom` gives the wall
/// the sphere's radius (`radius1 = radius2 = r`) and applies the correction
/// too (`noRatch = True`), so `alpha = 2 r/(2 r - u_n)`; the wall does not
/// spin. (YADE's facets, `Ig2_Facet_Sphere_ScGeom`, skip the correction:
/// our cylinder differs from YADE's facet cylinder by `u_n/2r`, about 1e-4.)
#[inline(always)]
pub fn yade_relative_velocity(g: &ContactGeometry) -> Vec3 {
    let n = g.normal;
    let dv21 = -g.dv;
    if g.r_j.is_finite() {
        let alpha = (g.r_i + g.r_j) / g.distance;
        dv21 * alpha + g.omega_j.cross(&(-g.r_j * n)) - g.omega_i.cross(&(g.r_i * n))
    } else {
        let alpha = 2.0 * g.r_i / (2.0 * g.r_i - g.overlap);
        dv21 * alpha - g.omega_i.cross(&(g.r_i * n))
    }
}
