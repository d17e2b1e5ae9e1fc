//! YADE 2023.02a's cohesive-frictional law (`Law2_ScGeom6D_CohFrictPhys_
//! CohesionMoment` with fragile `CohFrictPhys`, moments off), as documented
//! in docs/yade-cohesive-law.md section 5, for the comparison with YADE only.
//!
//! One linear spring is both contact and bond: `F_n = k_n (u_n - u_np)`
//! (compression positive; `u_np` = the overlap at creation, so a bond made
//! across a gap starts force-free, as our export asks YADE to set it).
//! Tension break: `-F_n > sigma_max A` (no force in the break step).
//! Shear: YADE's incremental shear force, strength
//! `max(0, tau_max A + F_n tan(phi))`; exceeding it breaks the cohesion, caps
//! the force at `max(0, F_n tan(phi))` and zeroes a tensile normal force for
//! that step; the pair then goes on frictionally until it separates
//! (`F_n < 0`), when the ordinary contact law takes over.

use super::geometry::{BondEvent, BondGeometry, PairOutput, Partner, ShearMotion};
use super::yade_shear::shear_trial;
use crate::state::{Bond, BondState};

/// Advance one YADE-comparable bond by one step.
#[inline(always)]
pub fn apply(
    b: &mut Bond,
    g: &BondGeometry,
    sigma_max: f64,
    tau_max: f64,
    ks_over_kn: f64,
) -> (PairOutput, BondEvent) {
    if matches!(b.state, BondState::BrokenTension | BondState::BrokenShear) {
        return (PairOutput::default(), BondEvent::None);
    }
    let n = g.normal;
    let kn = g.contact_stiffness;
    let ks = ks_over_kn * kn;
    let cohesive = b.state.is_intact();
    let (normal_adhesion, shear_adhesion) = if cohesive {
        (sigma_max * b.area(), tau_max * b.area())
    } else {
        (0.0, 0.0)
    };
    let mut fn_ = kn * (g.overlap - b.unp);
    if -fn_ > normal_adhesion {
        // YADE erases the interaction: no force this step.
        let event = if cohesive {
            BondEvent::BrokeTension
        } else {
            BondEvent::None
        };
        b.state = if cohesive {
            BondState::BrokenTension
        } else {
            BondState::BrokenShear
        };
        return (PairOutput::default(), event);
    }
    let motion = ShearMotion {
        normal: n,
        overlap: g.overlap,
        distance: g.distance,
        r_i: g.r_i,
        partner: Partner::Sphere {
            radius: g.r_j,
            omega: g.omega_j,
        },
        dv: g.dv,
        omega_i: g.omega_i,
        dt: g.dt,
    };
    let mut fs = shear_trial(&motion, ks, b.shear_force, b.normal);
    b.normal = n;
    let mut max_fs = (shear_adhesion + fn_ * g.friction).max(0.0);
    let mut event = BondEvent::None;
    let len = fs.norm();
    if len > max_fs {
        if cohesive {
            b.state = BondState::Frictional;
            event = BondEvent::BrokeShear;
            max_fs = (fn_ * g.friction).max(0.0);
        }
        fs *= if len > 0.0 { max_fs / len } else { 0.0 };
        if fn_ < 0.0 {
            fn_ = 0.0;
        }
    }
    b.shear_force = fs;
    b.normal_force = -fn_; // stored tension positive, as the parallel bond
    let (a_i, a_j) = (g.r_i - 0.5 * g.overlap, g.r_j - 0.5 * g.overlap);
    let force_i = -fn_ * n - fs;
    let out = PairOutput {
        active: true,
        force_i,
        torque_i: (n * a_i).cross(&(-fs)),
        torque_j: (n * a_j).cross(&(-fs)),
    };
    (out, event)
}
