//! Objectivity of the parallel bond (Potyondy & Cundall 2004): a loaded
//! bonded pair turned rigidly, about its own axis or about an axis across
//! it, carries its forces and moments with it. In the pair's frame nothing
//! changes; in space every stored vector and every output turns by the
//! pair's rotation. Before the stored vectors were turned by the pair's
//! mean spin, a pair spun by 90 degrees about its axis kept its shear force
//! fixed in space: an error of sqrt(2) |F_s|.
//!
//! The rigid motion is given to the law exactly (each step's normal from
//! the exact rotation, the velocities of a rigid body `v = Omega x r`), so
//! the only errors are rounding: a tolerance of 1e-12 relative, about 1e4
//! ulps over the 2000 steps of a quarter turn.

use approx::assert_relative_eq;
use hygrobond_dem::law::bond_potyondy2004::apply;
use hygrobond_dem::law::{BondGeometry, PairOutput};
use hygrobond_dem::math::rotate_about;
use hygrobond_dem::state::Bond;
use hygrobond_dem::Vec3;

const R: f64 = 0.003; // sphere radius (m)
const OVERLAP: f64 = 1e-6; // m
const STEPS: usize = 2000;
/// Rounding over the quarter turn (see the module documentation).
const TOL: f64 = 1e-12;

/// A bond with a tensile force, a shear force, a twisting and a bending
/// moment, stated for the normal `n0` (strengths far above its stresses).
fn loaded_bond(n0: Vec3) -> Bond {
    let mut b = Bond::new(
        0,
        1,
        0.4 * R,
        -OVERLAP,
        0.0,
        1.0e8 / (2.0 * R),
        1.0e8 / (0.8 * R),
    );
    let t1 = if n0.x.abs() < 0.9 {
        Vec3::x()
    } else {
        Vec3::y()
    };
    let t1 = (t1 - n0 * n0.dot(&t1)).normalize();
    let t2 = n0.cross(&t1);
    b.normal_force = 0.3;
    b.shear_force = 0.2 * t1 - 0.1 * t2;
    b.twist_moment = 1e-5 * n0;
    b.bend_moment = -2e-5 * t1 + 3e-5 * t2;
    b.normal = n0;
    b
}

/// The geometry of step `k` of a rigid rotation at `omega` (rad/s) about the
/// pair's centre, starting with the normal `n0`.
fn rigid_geometry(n0: Vec3, omega: Vec3, dt: f64, k: usize) -> BondGeometry {
    let w = omega.norm();
    let n = rotate_about(n0, &(omega / w), w * dt * k as f64);
    let distance = 2.0 * R - OVERLAP;
    // x_i = -distance/2 n, x_j = +distance/2 n: v_i - v_j = omega x (x_i - x_j).
    BondGeometry {
        normal: n,
        overlap: OVERLAP,
        distance,
        r_i: R,
        r_j: R,
        dv: omega.cross(&(-distance * n)),
        omega_i: omega,
        omega_j: omega,
        dt,
        contact_stiffness: 0.0,
        friction: 0.0,
    }
}

/// The geometry of the pair at rest with the normal `n0`.
fn at_rest(n0: Vec3) -> BondGeometry {
    BondGeometry {
        omega_i: Vec3::zeros(),
        omega_j: Vec3::zeros(),
        dv: Vec3::zeros(),
        ..rigid_geometry(n0, Vec3::z(), 1e-6, 0)
    }
}

fn assert_turned(what: &str, now: Vec3, before: Vec3, axis: &Vec3, angle: f64, scale: f64) {
    let expected = rotate_about(before, axis, angle);
    let err = (now - expected).norm() / scale;
    assert!(
        err < TOL,
        "{what}: {now:?} against the turned {expected:?} (error {err:.2e} of its size)"
    );
}

/// Turn a loaded bond by a quarter turn about `axis` (through the pair's
/// centre) and check every stored vector and output against the rotation.
fn quarter_turn(n0: Vec3, axis: Vec3) {
    let axis = axis.normalize();
    let (w, dt) = (10.0, (std::f64::consts::FRAC_PI_2 / 10.0) / STEPS as f64);
    let omega = axis * w;
    let start = loaded_bond(n0);
    // The outputs before the turn: the loaded pair at rest at k = 0.
    let (first, _) = apply(&mut start.clone(), &at_rest(n0), 1e12, 1e12);
    let mut b = start;
    let mut last = PairOutput::default();
    for k in 1..=STEPS {
        let (out, _) = apply(&mut b, &rigid_geometry(n0, omega, dt, k), 1e12, 1e12);
        assert!(out.active, "the bond stays intact");
        last = out;
    }
    let angle = w * dt * STEPS as f64;
    assert_relative_eq!(angle, std::f64::consts::FRAC_PI_2, max_relative = 1e-14);
    assert_relative_eq!(b.normal_force, start.normal_force, max_relative = TOL);
    let fs = start.shear_force.norm();
    assert_turned(
        "shear force",
        b.shear_force,
        start.shear_force,
        &axis,
        angle,
        fs,
    );
    let mt = start.twist_moment.norm().max(start.bend_moment.norm());
    assert_turned(
        "twisting moment",
        b.twist_moment,
        start.twist_moment,
        &axis,
        angle,
        mt,
    );
    assert_turned(
        "bending moment",
        b.bend_moment,
        start.bend_moment,
        &axis,
        angle,
        mt,
    );
    let f = first.force_i.norm();
    assert_turned("force on i", last.force_i, first.force_i, &axis, angle, f);
    let t = first.torque_i.norm().max(first.torque_j.norm());
    assert_turned(
        "torque on i",
        last.torque_i,
        first.torque_i,
        &axis,
        angle,
        t,
    );
    assert_turned(
        "torque on j",
        last.torque_j,
        first.torque_j,
        &axis,
        angle,
        t,
    );
}

#[test]
fn a_quarter_turn_about_the_bond_axis_carries_the_bond_forces() {
    let n0 = Vec3::new(1.0, 2.0, -0.5).normalize();
    quarter_turn(n0, n0);
}

#[test]
fn a_quarter_turn_across_the_bond_carries_the_bond_forces() {
    let n0 = Vec3::new(1.0, 2.0, -0.5).normalize();
    let across = n0.cross(&Vec3::z());
    quarter_turn(n0, across);
}

#[test]
fn a_bond_at_rest_is_unchanged() {
    // Limit case: no motion, no rotation, no increment: bit for bit (a
    // zero spin and a zero tilt are the identity exactly).
    let n0 = Vec3::new(0.0, 0.6, 0.8);
    let mut b = loaded_bond(n0);
    let start = b;
    for _ in 0..10 {
        apply(&mut b, &at_rest(n0), 1e12, 1e12);
    }
    assert_eq!(b, start);
}
