//! A single parallel bond pulled apart and sheared: stiffness `k_N A`,
//! `k_T A`; breaks at `sigma_max A` and `tau_max A` (A = pi R_B^2).

mod common;
use common::*;
use hygrobond_dem::law::{BondLaw, ContactModel, NormalLaw, RollingLaw, TangentialLaw};
use hygrobond_dem::state::{Bond, BondState};
use hygrobond_dem::Vec3;

const RB: f64 = 0.0006;
const SIGMA: f64 = 1.0e6;
const TAU: f64 = 0.7e6;
const KN: f64 = 1.0e8 / 0.006; // (17)-(18): E/dp
const KT: f64 = 1.0e8 / (2.0 * RB); // (19): E/(2 R_B)
const SPEED: f64 = 1.0e-3; // m/s, kinematic
const DT: f64 = 1.0e-6;

/// Two kinematic spheres, bonded at surface gap `gap`; sphere 1 moves at `vel`.
/// Returns the force on sphere 1 per step (N) until and including the break step.
fn run(gap: f64, vel: Vec3) -> (Vec<Vec3>, BondState, f64) {
    let model = ContactModel {
        normal: NormalLaw::Hertz,
        tangential: TangentialLaw::Mindlin,
        rolling: RollingLaw::None,
    };
    let mut w = world(material(0.5, 0.5, 0.0), model, DT, Vec3::zeros());
    let a = w.add_sphere(Vec3::new(-R - 0.5 * gap, 0.0, 0.0), R, 0);
    let b = w.add_sphere(Vec3::new(R + 0.5 * gap, 0.0, 0.0), R, 0);
    for k in [a, b] {
        w.particles.kinematic[k] = true;
    }
    w.particles.vel[b] = vel;
    let bond = Bond::new(a as u32, b as u32, RB, gap, 0.0, KN, KT);
    w.set_bonds(
        vec![bond],
        BondLaw::Parallel {
            sigma_max: SIGMA,
            tau_max: TAU,
        },
    );
    let mut forces = Vec::new();
    for _ in 0..1_000_000 {
        w.step();
        forces.push(w.particles.force[b]);
        if !w.bonds()[0].state.is_intact() {
            break;
        }
    }
    (forces, w.bonds()[0].state, w.bonds()[0].radius)
}

fn area() -> f64 {
    std::f64::consts::PI * RB * RB
}

#[test]
fn pulled_bond_has_stiffness_kn_a_and_breaks_at_sigma_a() {
    // Start with a small gap so the contact law never acts: the force is the bond's.
    let (f, state, _) = run(1e-5, Vec3::new(SPEED, 0.0, 0.0));
    assert_eq!(state, BondState::BrokenTension);
    let k = KN * area();
    // Force after n steps: -k * n * v dt (tension pulls sphere 2 back).
    for (n, fk) in f.iter().enumerate().take(f.len() - 1).step_by(97) {
        let expected = -k * (n as f64 + 1.0) * SPEED * DT;
        // Increments are summed step by step: a few ulps per step.
        assert!(
            (fk.x / expected - 1.0).abs() < 1e-10,
            "step {n}: {} vs {expected}",
            fk.x
        );
        assert!(fk.y.abs() < 1e-12 * k && fk.z.abs() < 1e-12 * k);
    }
    // The last intact step carries at most sigma A; the next increment exceeds it.
    let last = -f[f.len() - 2].x;
    let limit = SIGMA * area();
    assert!(
        last <= limit && last + k * SPEED * DT > limit,
        "last intact {last}, limit {limit}"
    );
    assert_eq!(*f.last().unwrap(), Vec3::zeros(), "no force once broken");
}

#[test]
fn sheared_bond_has_stiffness_kt_a_and_breaks_at_tau_a() {
    let (f, state, _) = run(1e-5, Vec3::new(0.0, SPEED, 0.0));
    assert_eq!(state, BondState::BrokenShear);
    let k = KT * area();
    let n_break = f.len() - 1;
    // Displacement at break: tau A / k_T A = tau / k_T.
    let expected_steps = TAU / KT / (SPEED * DT);
    assert!(
        (n_break as f64 - expected_steps).abs() <= 2.0,
        "break after {n_break} steps, expected {expected_steps}"
    );
    let mid = n_break / 2;
    let fm = f[mid];
    let d = (mid as f64 + 1.0) * SPEED * DT;
    // The normal turns by d/(2R) ~ 1e-2 rad: the tangential force follows
    // the rotated plane; its magnitude keeps k_T A d to second order (1e-4).
    assert!(
        (fm.norm() / (k * d) - 1.0).abs() < 1e-3,
        "{} vs {}",
        fm.norm(),
        k * d
    );
    let last = f[n_break - 1].norm();
    assert!(
        last <= TAU * area() * (1.0 + 1e-3),
        "last intact {last} vs {}",
        TAU * area()
    );
}

#[test]
fn bond_across_gap_starts_force_free() {
    let (f, _, _) = run(0.02 * 2.0 * R, Vec3::zeros());
    assert!(f.len() > 100, "a bond at rest never breaks");
    assert_eq!(f[0], Vec3::zeros());
}

/// A bond added on its own (`add_bond`, after an empty `set_bonds`) acts as
/// one set with the list: the step rebuilds what goes with the bond list.
#[test]
fn bond_pushed_directly_acts_like_one_set() {
    let set_up = |direct: bool| {
        let mut w = world(material(0.5, 0.5, 0.0), hertz_only(), DT, Vec3::zeros());
        let a = w.add_sphere(Vec3::new(-R, 0.0, 0.0), R, 0);
        let b = w.add_sphere(Vec3::new(R, 0.0, 0.0), R, 0);
        w.particles.kinematic[a] = true;
        w.particles.kinematic[b] = true;
        w.particles.vel[b] = Vec3::new(SPEED, 0.0, 0.0);
        let law = BondLaw::Parallel {
            sigma_max: SIGMA,
            tau_max: TAU,
        };
        w.set_bonds(Vec::new(), law);
        w.step();
        let bond = Bond::new(a as u32, b as u32, RB, 0.0, 0.0, KN, KT);
        if direct {
            w.add_bond(bond);
        } else {
            w.set_bonds(vec![bond], law);
        }
        for _ in 0..100 {
            w.step();
        }
        w.particles.force[b]
    };
    let (direct, set) = (set_up(true), set_up(false));
    assert!(
        direct.x < 0.0,
        "the stretched bond pulls b back: {direct:?}"
    );
    assert_eq!(direct, set);
}
