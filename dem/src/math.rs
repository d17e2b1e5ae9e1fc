//! The vector type and the one geometric helper the laws share.

use nalgebra::Vector3;

pub type Vec3 = Vector3<f64>;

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
