//! YADE's incremental shear force (`Law2_ScGeom6D_CohFrictPhys_
//! CohesionMoment`, docs/yade-cohesive-law.md), for the YADE-comparable
//! configuration only. Its history is the stored shear force on `j` (N).

use super::geometry::{ContactGeometry, Partner, ShearMotion};
use super::pair_coeffs::PairCoeffs;
use crate::math::Vec3;
use crate::state::ContactHistory;

/// YADE's incremental shear update (docs/yade-cohesive-law.md, sections 4.2
/// and 5): the stored shear force on `j`, rotated by the change of normal
/// (`Fs -= Fs x (n_old x n)`) and by the mean spin about the old normal,
/// plus `-ks shearInc`. Returns the trial force before any cap.
#[inline(always)]
pub fn shear_trial(m: &ShearMotion, ks: f64, fs_prev: Vec3, n_prev: Vec3) -> Vec3 {
    let n = m.normal;
    let mut fs = fs_prev;
    if n_prev != Vec3::zeros() {
        let orth = n_prev.cross(&n);
        let twist_axis = n_prev * (0.5 * m.dt * n_prev.dot(&(m.omega_i + m.partner.omega())));
        fs -= fs.cross(&orth);
        fs -= fs.cross(&twist_axis);
    }
    let v12 = relative_velocity(m);
    fs - ks * (v12 - n * n.dot(&v12)) * m.dt
}

/// The YADE contact (no adhesion): trial shear capped at
/// `max(0, F_n tan(phi))`. Returns the force on `i` (`-Fs`).
#[inline(always)]
pub fn tangential_force(
    g: &ContactGeometry,
    ks: f64,
    c: &PairCoeffs,
    normal_force: f64,
    h: &mut ContactHistory,
) -> Vec3 {
    let n_prev = h.previous_normal();
    let stored = h.yade_shear_force();
    let mut fs = shear_trial(&g.shear_motion(), ks, *stored, n_prev);
    let max_fs = (normal_force * c.material.sliding_friction).max(0.0);
    let len = fs.norm();
    if len > max_fs {
        fs *= if len > 0.0 { max_fs / len } else { 0.0 };
    }
    *stored = fs;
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
pub fn relative_velocity(m: &ShearMotion) -> Vec3 {
    let n = m.normal;
    let dv21 = -m.dv;
    match m.partner {
        Partner::Sphere { radius, omega } => {
            let alpha = (m.r_i + radius) / m.distance;
            dv21 * alpha + omega.cross(&(-radius * n)) - m.omega_i.cross(&(m.r_i * n))
        }
        Partner::Wall => {
            let alpha = 2.0 * m.r_i / (2.0 * m.r_i - m.overlap);
            dv21 * alpha - m.omega_i.cross(&(m.r_i * n))
        }
    }
}
