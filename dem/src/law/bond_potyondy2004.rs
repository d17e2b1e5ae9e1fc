//! The parallel bond of Potyondy & Cundall (2004), Int. J. Rock Mech. Min.
//! Sci. 41, 1329-1364, section 2.2.2, with the stiffnesses per unit area of
//! the paper's (17)-(19).
//!
//! A disc of radius `R_B` (area `A`, second moment `I`, polar moment `J`)
//! between the two particles, force-free when created (also across a gap).
//! Each step, with the relative motion of `j` against `i`:
//! `F_n += k_N A du_n` (tension positive), `F_s -= k_T A du_s`,
//! `M_t += k_T J dtheta_n`, `M_b += k_N I dtheta_s`, where `du_n`, `du_s` are
//! the normal (opening) and tangential displacement increments at the bond
//! and `dtheta = (omega_j - omega_i) dt` split along and across `n`. Stored
//! shear force and moments turn with the pair before the increment, as in
//! PFC (Potyondy & Cundall 2004) and YADE's `ScGeom::rotate`: first by the
//! pair's mean spin about the old normal, `dt n_old . (omega_i + omega_j)/2`,
//! then by the smallest rotation that takes the old normal onto the new one
//! (both exact rotations, `math::Turn`, so a rigid rotation of a loaded pair leaves its
//! forces unchanged in the pair's frame: `dem/tests/bond_objectivity.rs`).
//! It breaks for good when
//! `sigma = F_n/A + |M_b| R_B/I > sigma_max` (tensile break) or
//! `tau = |F_s|/A + |M_t| R_B/J > tau_max` (shear break), the tensile
//! criterion tested first.

use super::geometry::{BondEvent, BondGeometry, PairOutput};
use crate::math::{Turn, Vec3};
use crate::state::{Bond, BondState};

/// Normal and shear stress of a bond (Pa): `(sigma, tau)`.
pub fn stresses(b: &Bond) -> (f64, f64) {
    let sigma = b.normal_force / b.area() + b.bend_moment.norm() * b.radius / b.second_moment();
    let tau = b.shear_force.norm() / b.area() + b.twist_moment.norm() * b.radius / b.polar_moment();
    (sigma, tau)
}

/// Advance one intact bond by one step and return its forces on `i`, `j`.
#[inline(always)]
pub fn apply(
    b: &mut Bond,
    g: &BondGeometry,
    sigma_max: f64,
    tau_max: f64,
) -> (PairOutput, BondEvent) {
    if !b.state.is_intact() {
        return (PairOutput::default(), BondEvent::None);
    }
    let n = g.normal;
    let (a_i, a_j) = (g.r_i - 0.5 * g.overlap, g.r_j - 0.5 * g.overlap);
    // Turn the stored vectors with the pair: its mean spin about the old
    // normal, then the tilt of the normal.
    if b.normal != Vec3::zeros() {
        let old = b.normal;
        let turn = Turn::new(old, n, 0.5 * g.dt * old.dot(&(g.omega_i + g.omega_j)));
        b.shear_force = turn.apply(b.shear_force);
        b.bend_moment = turn.apply(b.bend_moment);
        b.twist_moment = n * b.twist_moment.dot(&old);
    }
    b.normal = n;
    let (area, inertia, polar) = (b.area(), b.second_moment(), b.polar_moment());
    // Velocity of i's bond point relative to j's.
    let vc = g.dv + (g.omega_i * a_i + g.omega_j * a_j).cross(&n);
    let opening = -vc.dot(&n) * g.dt; // du_n > 0 when the bond is stretched
    let vt = vc - n * vc.dot(&n);
    b.normal_force += b.kn_per_area * area * opening;
    b.shear_force -= b.ks_per_area * area * vt * g.dt;
    let dtheta = (g.omega_j - g.omega_i) * g.dt;
    let dtheta_n = n * n.dot(&dtheta);
    b.twist_moment += b.ks_per_area * polar * dtheta_n;
    b.bend_moment += b.kn_per_area * inertia * (dtheta - dtheta_n);
    let (sigma, tau) = stresses(b);
    if sigma > sigma_max {
        b.state = BondState::BrokenTension;
        return (PairOutput::default(), BondEvent::BrokeTension);
    }
    if tau > tau_max {
        b.state = BondState::BrokenShear;
        return (PairOutput::default(), BondEvent::BrokeShear);
    }
    let force_i = b.normal_force * n + b.shear_force;
    let moment_i = b.twist_moment + b.bend_moment;
    let out = PairOutput {
        active: true,
        force_i,
        torque_i: (n * a_i).cross(&b.shear_force) + moment_i,
        torque_j: (n * a_j).cross(&b.shear_force) - moment_i,
    };
    (out, BondEvent::None)
}
