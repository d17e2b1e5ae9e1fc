//! YADE's linear normal spring without dashpot (`Ip2_CohFrictMat_CohFrictMat_
//! CohFrictPhys`), for the YADE-comparable configuration only.

use super::geometry::{ContactGeometry, NormalForce, Partner};
use super::pair_coeffs::PairCoeffs;

/// YADE's `kn` for `CohFrictMat` pairs: `2 E_a R_a E_b R_b/(E_a R_a + E_b R_b)`,
/// the series springs `E R` of the two, with `R_a, R_b` the geometry's
/// `radius1, radius2` (between spheres, their radii).
#[inline(always)]
pub fn series_stiffness(r_a: f64, r_b: f64, c: &PairCoeffs) -> f64 {
    let (ea, eb) = (c.material.youngs_a, c.material.youngs_b);
    2.0 * ea * r_a * eb * r_b / (ea * r_a + eb * r_b)
}

/// YADE's `kn` of a contact. Against a wall YADE's `Ig2_Wall_Sphere_ScGeom`
/// sets `radius1 = radius2 = r`, the sphere's radius for both sides (YADE
/// 2023.02a source, `hertzian = False` by default), so
/// `k_n = 2 E_a E_b r/(E_a + E_b)`, `E r` for equal moduli. (YADE's facets
/// set `radius1 = 2 r` instead, `4/3 E r`; the comparison script gives its
/// facet cylinder a modulus that restores ours.)
#[inline(always)]
pub fn normal_stiffness(g: &ContactGeometry, c: &PairCoeffs) -> f64 {
    let r_b = match g.partner {
        Partner::Sphere { radius, .. } => radius,
        Partner::Wall => g.r_i,
    };
    series_stiffness(g.r_i, r_b, c)
}

#[inline(always)]
pub fn normal_force(g: &ContactGeometry, c: &PairCoeffs) -> NormalForce {
    let d = g.overlap.max(0.0);
    let k = normal_stiffness(g, c);
    NormalForce {
        force: k * d,
        elastic: k * d,
        stiffness: k,
    }
}
