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

/// `(sin, cos)` of `angle` (rad). The per-step angles of a DEM step are
/// tiny: below 1e-2 rad they come from the Taylor series to the seventh
/// order (truncation below 2e-18, under the rounding of the result), a few
/// multiplications instead of a `sin_cos`.
#[inline(always)]
pub fn sin_cos(angle: f64) -> (f64, f64) {
    if angle.abs() < 1e-2 {
        let a2 = angle * angle;
        (
            angle * (1.0 - a2 / 6.0 * (1.0 - a2 / 20.0 * (1.0 - a2 / 42.0))),
            1.0 - a2 / 2.0 * (1.0 - a2 / 12.0 * (1.0 - a2 / 30.0)),
        )
    } else {
        angle.sin_cos()
    }
}

/// `v` rotated by `angle` (rad, right-handed) about the unit vector `axis`
/// (Rodrigues' formula).
#[inline(always)]
pub fn rotate_about(v: Vec3, axis: &Vec3, angle: f64) -> Vec3 {
    let (s, c) = sin_cos(angle);
    v * c + axis.cross(&v) * s + axis * (axis.dot(&v) * (1.0 - c))
}

/// How a pair's stored vectors turn in one step: by `spin` (rad) about the
/// old unit normal `from`, then by the smallest rotation that takes `from`
/// onto the new unit normal `to` (about `from x to`; Rodrigues' formula with
/// `(1 - cos)/sin^2 = 1/(1 + cos)`, no square root). Both rotations are
/// exact, so lengths and angles are kept to rounding. Set up once per pair
/// and step, applied to each stored vector.
#[derive(Debug, Clone, Copy)]
pub struct Turn {
    from: Vec3,
    spin_sin: f64,
    spin_cos: f64,
    /// `from x to` (its length is the tilt's sine) and the tilt's cosine.
    tilt_axis: Vec3,
    tilt_cos: f64,
}

impl Turn {
    #[inline(always)]
    pub fn new(from: Vec3, to: Vec3, spin: f64) -> Self {
        let (spin_sin, spin_cos) = sin_cos(spin);
        Self {
            from,
            spin_sin,
            spin_cos,
            tilt_axis: from.cross(&to),
            tilt_cos: from.dot(&to),
        }
    }

    #[inline(always)]
    pub fn apply(&self, v: Vec3) -> Vec3 {
        let (f, k) = (&self.from, &self.tilt_axis);
        let v = v * self.spin_cos
            + f.cross(&v) * self.spin_sin
            + f * (f.dot(&v) * (1.0 - self.spin_cos));
        if *k == Vec3::zeros() {
            return v;
        }
        v * self.tilt_cos + k.cross(&v) + k * (k.dot(&v) / (1.0 + self.tilt_cos))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The series branch against `sin_cos` at its edge and below (rounding:
    /// a few ulps of a unit vector).
    #[test]
    fn small_angle_rotation_matches_the_exact_one() {
        let axis = Vec3::new(1.0, -2.0, 0.5).normalize();
        let v = Vec3::new(0.3, 0.1, -0.7);
        for angle in [9.99e-3, -5e-3, 1e-4, 1e-8, 0.5] {
            let (s, c) = f64::sin_cos(angle);
            let exact = v * c + axis.cross(&v) * s + axis * (axis.dot(&v) * (1.0 - c));
            let ours = rotate_about(v, &axis, angle);
            assert!(
                (ours - exact).norm() <= 4.0 * f64::EPSILON * v.norm(),
                "{angle}"
            );
        }
    }

    /// The tilt takes `from` onto `to` and keeps lengths; the spin turns
    /// about `from` as `rotate_about` does.
    #[test]
    fn turn_takes_one_normal_onto_the_other() {
        let from = Vec3::new(0.0, 0.6, 0.8);
        let to = Vec3::new(0.1, 0.5, 0.9).normalize();
        let tilt = Turn::new(from, to, 0.0);
        assert!((tilt.apply(from) - to).norm() < 4.0 * f64::EPSILON);
        let v = Vec3::new(1.0, 0.2, -0.3);
        assert!((tilt.apply(v).norm() - v.norm()).abs() < 4.0 * f64::EPSILON);
        let spin = Turn::new(from, from, 3e-3);
        let expected = rotate_about(v, &from, 3e-3);
        assert!((spin.apply(v) - expected).norm() < 4.0 * f64::EPSILON);
    }
}
