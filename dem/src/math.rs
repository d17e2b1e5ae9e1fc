//! The vector type and the geometric helpers the laws share.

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

/// `v` rotated by `angle` (rad, right-handed) about the unit vector `axis`
/// (Rodrigues' formula).
#[inline(always)]
pub fn rotate_about(v: Vec3, axis: &Vec3, angle: f64) -> Vec3 {
    if angle == 0.0 {
        return v;
    }
    let (s, c) = angle.sin_cos();
    v * c + axis.cross(&v) * s + axis * (axis.dot(&v) * (1.0 - c))
}

/// `v` rotated by the smallest rotation that takes the unit vector `from`
/// onto the unit vector `to` (about `from x to`); `v` unchanged when they
/// are parallel.
#[inline(always)]
pub fn rotate_between(v: Vec3, from: &Vec3, to: &Vec3) -> Vec3 {
    let k = from.cross(to);
    let s = k.norm();
    if s == 0.0 {
        return v;
    }
    let axis = k / s;
    let c = from.dot(to);
    v * c + axis.cross(&v) * s + axis * (axis.dot(&v) * (1.0 - c))
}
