//! One interaction's force in one step: a candidate particle pair, a bond,
//! a particle against a wall. [`crate::world::World::step`] calls these for
//! every pair, bond and wall contact, either in parallel (per-interaction
//! outputs, then the deterministic gather of [`crate::gather`]) or, on one
//! thread, in one pass that adds each result to its particles at once. Both
//! add each particle's contributions in the same order (its interactions in
//! list order), so they give bit-identical sums.

use crate::bond::{self, Bond, BondEvent, BondGeometry, BondLaw};
use crate::contact::{
    normal::yade_normal_stiffness, ContactGeometry, ContactHistory, ContactModel, PairLaw,
};
use crate::gather::PairOutput;
use crate::neighbour::Pair;
use crate::particles::Vec3;
use crate::walls::{Wall, WallContact};

/// The particle state the force laws read (borrowed from [`crate::particles::Particles`]).
#[derive(Clone, Copy)]
pub struct State<'a> {
    pub pos: &'a [Vec3],
    pub vel: &'a [Vec3],
    pub omega: &'a [Vec3],
    pub radius: &'a [f64],
    pub mass: &'a [f64],
    pub inertia: &'a [f64],
    pub material: &'a [u16],
}

/// What the laws need besides the particles.
#[derive(Clone, Copy)]
pub struct Laws<'a> {
    pub model: ContactModel,
    /// Pair laws, `a * n_materials + b`.
    pub pair_laws: &'a [PairLaw],
    pub n_materials: usize,
    pub dt: f64,
}

impl<'a> Laws<'a> {
    pub fn new(model: ContactModel, pair_laws: &'a [PairLaw], n_materials: usize, dt: f64) -> Self {
        Self {
            model,
            pair_laws,
            n_materials,
            dt,
        }
    }

    #[inline(always)]
    fn pair(&self, a: u16, b: u16) -> &PairLaw {
        &self.pair_laws[a as usize * self.n_materials + b as usize]
    }
}

/// Relative margin of the squared-distance pre-test: far above the
/// rounding of `|d|^2` and `(r_i + r_j)^2` (a few 1e-16), so a pair it
/// rejects has `r_i + r_j - sqrt(|d|^2) <= 0` exactly as computed.
const SEPARATION_MARGIN: f64 = 1e-12;

/// The contact force of a candidate pair, `None` if it does not touch (or
/// its bond replaces the contact); keeps the pair's history and flag.
#[inline(always)]
pub fn pair_contact(
    s: &State,
    laws: &Laws,
    pair: &mut Pair,
    history: &mut ContactHistory,
) -> Option<PairOutput> {
    let (i, j) = (pair.i as usize, pair.j as usize);
    let mut separate = |pair: &mut Pair| {
        // A pair that is not touching holds the default history already:
        // write only on separation (saves memory traffic).
        if pair.touching {
            pair.touching = false;
            *history = Default::default();
        }
        None
    };
    if pair.bonded {
        return separate(pair);
    }
    let d = s.pos[j] - s.pos[i];
    let (ri, rj) = (s.radius[i], s.radius[j]);
    let reach = ri + rj;
    let d2 = d.norm_squared();
    if d2 > reach * reach * (1.0 + SEPARATION_MARGIN) {
        return separate(pair);
    }
    let dist = d2.sqrt();
    let overlap = reach - dist;
    if overlap <= 0.0 || dist == 0.0 {
        return separate(pair);
    }
    let (mi, mj) = (s.mass[i], s.mass[j]);
    let g = ContactGeometry {
        normal: d / dist,
        overlap,
        distance: dist,
        r_i: ri,
        r_j: rj,
        r_eff: ri * rj / (ri + rj),
        m_eff: mi * mj / (mi + mj),
        rolling_inertia: 1.0
            / (1.0 / (s.inertia[i] + mi * ri * ri) + 1.0 / (s.inertia[j] + mj * rj * rj)),
        dv: s.vel[i] - s.vel[j],
        omega_i: s.omega[i],
        omega_j: s.omega[j],
        dt: laws.dt,
    };
    let law = laws.pair(s.material[i], s.material[j]);
    pair.touching = true;
    let f = laws.model.interact(&g, law, history);
    Some(PairOutput {
        active: true,
        force_i: f.force_i,
        torque_i: f.torque_i,
        torque_j: f.torque_j,
    })
}

/// A bond's constants that the step needs and the bond does not store:
/// its pair's friction and, for the YADE law, its contact stiffness.
#[derive(Debug, Clone, Copy, Default)]
pub struct BondConstants {
    /// YADE law: the pair's linear normal stiffness (N/m), else 0.
    pub contact_stiffness: f64,
    /// The pair's sliding friction `tan(phi)` (-).
    pub friction: f64,
}

impl BondConstants {
    /// The constants of bond `b` under `law` (fixed while the bond lives).
    pub fn new(s: &State, laws: &Laws, law: BondLaw, b: &Bond) -> Self {
        let (i, j) = (b.i as usize, b.j as usize);
        let pl = laws.pair(s.material[i], s.material[j]);
        let contact_stiffness = match law {
            BondLaw::Parallel { .. } => 0.0,
            BondLaw::YadeCohesive { .. } => yade_normal_stiffness(s.radius[i], s.radius[j], pl),
        };
        Self {
            contact_stiffness,
            friction: pl.material.sliding_friction,
        }
    }
}

/// Advance one bond by one step under `law`: its forces on `i` and `j`
/// (inactive once broken) and what happened to it.
#[inline(always)]
pub fn bond_force(
    s: &State,
    dt: f64,
    law: BondLaw,
    c: &BondConstants,
    b: &mut Bond,
) -> (PairOutput, BondEvent) {
    let (i, j) = (b.i as usize, b.j as usize);
    let d = s.pos[j] - s.pos[i];
    let dist = d.norm();
    let (ri, rj) = (s.radius[i], s.radius[j]);
    let g = BondGeometry {
        normal: if dist > 0.0 { d / dist } else { Vec3::z() },
        overlap: ri + rj - dist,
        distance: dist,
        r_i: ri,
        r_j: rj,
        dv: s.vel[i] - s.vel[j],
        omega_i: s.omega[i],
        omega_j: s.omega[j],
        dt,
        contact_stiffness: c.contact_stiffness,
        friction: c.friction,
    };
    match law {
        BondLaw::Parallel { sigma_max, tau_max } => {
            bond::parallel::apply(b, &g, sigma_max, tau_max)
        }
        BondLaw::YadeCohesive {
            sigma_max,
            tau_max,
            ks_over_kn,
        } => bond::yade::apply(b, &g, sigma_max, tau_max, ks_over_kn),
    }
}

/// What one wall contact adds to its particle.
#[derive(Debug, Clone, Copy, Default)]
pub struct WallOutput {
    pub active: bool,
    pub force: Vec3,
    pub torque: Vec3,
    /// Normal tangent stiffness (N/m), for the servo.
    pub stiffness: f64,
}

/// The force of `wall` on particle `i`, `None` if they do not touch; keeps
/// the contact's history.
#[inline(always)]
pub fn wall_contact(
    s: &State,
    laws: &Laws,
    wall: &Wall,
    i: usize,
    c: &mut WallContact,
) -> Option<WallOutput> {
    let (overlap, normal) = match wall.contact(&s.pos[i], s.radius[i]) {
        Some((d, n)) if d > 0.0 => (d, n),
        _ => {
            if c.touching {
                *c = WallContact::default();
            }
            return None;
        }
    };
    let (m, r) = (s.mass[i], s.radius[i]);
    let g = ContactGeometry {
        normal,
        overlap,
        distance: r - overlap,
        r_i: r,
        r_j: f64::INFINITY,
        r_eff: r,
        m_eff: m,
        rolling_inertia: s.inertia[i] + m * r * r,
        dv: s.vel[i] - wall.velocity,
        omega_i: s.omega[i],
        omega_j: Vec3::zeros(),
        dt: laws.dt,
    };
    let law = laws.pair(s.material[i], wall.material);
    c.touching = true;
    let f = laws.model.interact(&g, law, &mut c.history);
    Some(WallOutput {
        active: true,
        force: f.force_i,
        torque: f.torque_i,
        stiffness: f.normal_stiffness,
    })
}

/// Add a pair's output to its two particles, as the gather does.
#[inline(always)]
pub fn scatter(o: &PairOutput, i: usize, j: usize, force: &mut [Vec3], torque: &mut [Vec3]) {
    force[i] += o.force_i;
    torque[i] += o.torque_i;
    force[j] -= o.force_i;
    torque[j] += o.torque_j;
}
