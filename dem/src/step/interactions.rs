//! The three interactions of a step, as [`Interaction`]s: a candidate
//! particle pair, a bond, a particle against a wall; and where their
//! results are summed.

use super::accumulate::{Interaction, Slot, Sums};
use super::gather::Adjacency;
use crate::law::{
    BondEvent, BondGeometry, BondLaw, CoeffTable, ContactGeometry, ContactModel, PairOutput,
    Partner,
};
use crate::math::Vec3;
use crate::state::{Bond, ContactHistory, Pair, ParticleView, Wall, WallContact};

/// Relative margin of the squared-distance pre-test: far above the
/// rounding of `|d|^2` and `(r_i + r_j)^2` (a few 1e-16), so a pair it
/// rejects has `r_i + r_j - sqrt(|d|^2) <= 0` exactly as computed.
const SEPARATION_MARGIN: f64 = 1e-12;

impl Slot for PairOutput {
    #[inline(always)]
    fn clear(&mut self) {
        self.active = false;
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

impl Slot for WallOutput {
    #[inline(always)]
    fn clear(&mut self) {
        self.active = false;
    }
}

/// Contacts between particles: the contact model on every candidate pair.
pub struct SphereContacts<'a> {
    pub view: ParticleView<'a>,
    pub coeffs: &'a CoeffTable,
    pub model: ContactModel,
    pub dt: f64,
}

impl<'a, 'b> Interaction<(&'b mut Pair, &'b mut ContactHistory)> for SphereContacts<'a> {
    type Target = (u32, u32);
    type Output = PairOutput;

    /// The contact force of a candidate pair, `None` if it does not touch
    /// (or a bond replaces its contact); keeps the pair's history and flag.
    #[inline(always)]
    fn eval(
        &self,
        _k: usize,
        (pair, history): (&'b mut Pair, &'b mut ContactHistory),
    ) -> Option<((u32, u32), PairOutput)> {
        let s = &self.view;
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
        if pair.suppressed {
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
            partner: Partner::Sphere {
                radius: rj,
                omega: s.omega[j],
            },
            r_eff: ri * rj / (ri + rj),
            m_eff: mi * mj / (mi + mj),
            rolling_inertia: 1.0
                / (1.0 / (s.inertia[i] + mi * ri * ri) + 1.0 / (s.inertia[j] + mj * rj * rj)),
            dv: s.vel[i] - s.vel[j],
            omega_i: s.omega[i],
            dt: self.dt,
        };
        let c = self.coeffs.pair(s.material[i], s.material[j]);
        pair.touching = true;
        let f = self.model.interact(&g, c, history);
        let out = PairOutput {
            active: true,
            force_i: f.force_i,
            torque_i: f.torque_i,
            torque_j: f.torque_j,
        };
        Some(((pair.i, pair.j), out))
    }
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
    pub fn new(s: &ParticleView, coeffs: &CoeffTable, law: BondLaw, b: &Bond) -> Self {
        let (i, j) = (b.i as usize, b.j as usize);
        let c = coeffs.pair(s.material[i], s.material[j]);
        let contact_stiffness = match law {
            BondLaw::Parallel { .. } => 0.0,
            BondLaw::YadeCohesive { .. } => {
                crate::law::yade_linear::series_stiffness(s.radius[i], s.radius[j], c)
            }
        };
        Self {
            contact_stiffness,
            friction: c.material.sliding_friction,
        }
    }
}

/// Bonds under one bond law.
pub struct Bonds<'a> {
    pub view: ParticleView<'a>,
    pub law: BondLaw,
    pub dt: f64,
}

impl<'a, 'b> Interaction<((&'b mut Bond, &'b BondConstants), &'b mut BondEvent)> for Bonds<'a> {
    type Target = (u32, u32);
    type Output = PairOutput;

    /// Advance one bond by one step; its event is kept beside it.
    #[inline(always)]
    fn eval(
        &self,
        _k: usize,
        ((b, c), event): ((&'b mut Bond, &'b BondConstants), &'b mut BondEvent),
    ) -> Option<((u32, u32), PairOutput)> {
        let s = &self.view;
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
            dt: self.dt,
            contact_stiffness: c.contact_stiffness,
            friction: c.friction,
        };
        let (o, e) = self.law.apply(b, &g);
        *event = e;
        o.active.then_some(((b.i, b.j), o))
    }
}

/// Contacts of the particles with one wall.
pub struct WallContactsOf<'a> {
    pub view: ParticleView<'a>,
    pub coeffs: &'a CoeffTable,
    pub model: ContactModel,
    pub dt: f64,
    /// The wall as it is at the start of the pass.
    pub wall: Wall,
}

impl<'a, 'b> Interaction<&'b mut WallContact> for WallContactsOf<'a> {
    type Target = usize;
    type Output = WallOutput;

    /// The force of the wall on particle `i`, `None` if they do not touch;
    /// keeps the contact's history.
    #[inline(always)]
    fn eval(&self, i: usize, c: &'b mut WallContact) -> Option<(usize, WallOutput)> {
        let s = &self.view;
        let (overlap, normal) = match self.wall.contact(&s.pos[i], s.radius[i]) {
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
            partner: Partner::Wall,
            r_eff: r,
            m_eff: m,
            rolling_inertia: s.inertia[i] + m * r * r,
            dv: s.vel[i] - self.wall.velocity,
            omega_i: s.omega[i],
            dt: self.dt,
        };
        let coeffs = self.coeffs.pair(s.material[i], self.wall.material);
        c.touching = true;
        let f = self.model.interact(&g, coeffs, &mut c.history);
        Some((
            i,
            WallOutput {
                active: true,
                force: f.force_i,
                torque: f.torque_i,
                stiffness: f.normal_stiffness,
            },
        ))
    }
}

/// Pair results summed into the particles' forces and torques.
pub struct PairSums<'a> {
    pub force: &'a mut [Vec3],
    pub torque: &'a mut [Vec3],
    /// The pairs of each particle, in list order (for the gather).
    pub adjacency: &'a Adjacency,
}

impl Sums<(u32, u32), PairOutput> for PairSums<'_> {
    #[inline(always)]
    fn add(&mut self, (i, j): (u32, u32), o: &PairOutput) {
        let (i, j) = (i as usize, j as usize);
        self.force[i] += o.force_i;
        self.torque[i] += o.torque_i;
        self.force[j] -= o.force_i;
        self.torque[j] += o.torque_j;
    }

    fn gather(&mut self, slots: &[PairOutput]) {
        self.adjacency.gather(slots, self.force, self.torque);
    }
}

/// Wall results: each particle receives its wall force; the wall sums the
/// reactions in particle order.
pub struct WallSums<'a> {
    pub force: &'a mut [Vec3],
    pub torque: &'a mut [Vec3],
    pub wall: &'a mut Wall,
}

impl Sums<usize, WallOutput> for WallSums<'_> {
    #[inline(always)]
    fn add(&mut self, i: usize, o: &WallOutput) {
        self.force[i] += o.force;
        self.torque[i] += o.torque;
        self.wall.force -= o.force;
        self.wall.stiffness += o.stiffness;
    }

    fn gather(&mut self, slots: &[WallOutput]) {
        for (i, o) in slots.iter().enumerate() {
            if o.active {
                self.add(i, o);
            }
        }
    }
}
