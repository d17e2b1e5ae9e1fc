//! Leap-frog integration with gravity and Cundall's local damping, one
//! particle at a time, on one thread or on the pool (the same function).

use super::params::{Par, StepParams};
use crate::math::Vec3;
use crate::state::Particles;
use nalgebra::{Unit, UnitQuaternion};
use rayon::prelude::*;

/// Smallest number of particles per rayon task.
const MIN_PARTICLES_PER_TASK: usize = 1024;

/// `a_k *= 1 - alpha sign(a_k (v_k + a_k dt/2))` for each component.
#[inline(always)]
fn damp(a: &mut Vec3, v: &Vec3, alpha: f64, dt: f64) {
    if alpha > 0.0 {
        for k in 0..3 {
            let s = a[k] * (v[k] + 0.5 * dt * a[k]);
            a[k] *= 1.0
                - alpha
                    * if s > 0.0 {
                        1.0
                    } else if s < 0.0 {
                        -1.0
                    } else {
                        0.0
                    };
        }
    }
}

/// One particle's state in the integration.
type Slots<'a> = (
    (
        (
            (
                (
                    (
                        ((&'a mut Vec3, &'a mut Vec3), &'a mut Vec3),
                        &'a mut UnitQuaternion<f64>,
                    ),
                    &'a Vec3,
                ),
                &'a Vec3,
            ),
            &'a f64,
        ),
        &'a f64,
    ),
    &'a bool,
);

/// One particle's leap-frog step.
#[inline(always)]
fn advance(p: &StepParams, s: Slots) {
    let ((((((((x, v), w), q), f), t), &m), &inertia), &kinematic) = s;
    let dt = p.dt;
    if kinematic {
        *x += *v * dt;
        return;
    }
    let mut a = f / m + p.gravity;
    damp(&mut a, v, p.local_damping, dt);
    *v += a * dt;
    *x += *v * dt;
    let mut alpha_r = t / inertia;
    damp(&mut alpha_r, w, p.local_damping, dt);
    *w += alpha_r * dt;
    if !p.track_orientation {
        return;
    }
    let angle = w.norm() * dt;
    if angle > 0.0 {
        let axis = Unit::new_unchecked(*w / w.norm());
        *q = UnitQuaternion::from_axis_angle(&axis, angle) * *q;
        q.renormalize();
    }
}

/// Advance every particle by one step.
pub fn integrate(p: &mut Particles, params: &StepParams) {
    let min_len = match params.par {
        // One task: rayon runs it on the calling thread, in order.
        Par::Seq => usize::MAX,
        Par::Rayon(_) => MIN_PARTICLES_PER_TASK,
    };
    p.pos
        .par_iter_mut()
        .zip(p.vel.par_iter_mut())
        .zip(p.omega.par_iter_mut())
        .zip(p.orientation.par_iter_mut())
        .zip(p.force.par_iter())
        .zip(p.torque.par_iter())
        .zip(p.mass.par_iter())
        .zip(p.inertia.par_iter())
        .zip(p.kinematic.par_iter())
        .with_min_len(min_len)
        .for_each(|s| advance(params, s));
}
