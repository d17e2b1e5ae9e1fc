//! The world and its time step. One call of [`World::step`], top to bottom:
//!
//! 1. neighbour search: rebuild the Verlet list if a particle moved more
//!    than half the skin;
//! 2. contact forces: each candidate pair on its own ([`crate::forces`]),
//!    summed per particle in a fixed order (in parallel: per-pair outputs,
//!    then the gather; on one thread: added at once, in the same order);
//! 3. bond forces: each bond on its own, summed the same way;
//! 4. wall forces, per particle;
//! 5. integration: leap-frog with gravity and optional local damping
//!    (orientations only if tracked);
//! 6. walls move (prescribed velocity or servo).

use crate::bond::{Bond, BondEvent, BondLaw, BondState};
use crate::contact::{ContactModel, PairLaw};
use crate::forces::{
    bond_force, pair_contact, scatter, wall_contact, BondConstants, Laws, WallOutput,
};
use crate::gather::{Adjacency, PairOutput};
use crate::material::{Material, PairMaterial};
use crate::neighbour::NeighbourList;
use crate::particles::{Particles, Vec3};
use crate::walls::{Wall, WallContact};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Default of [`World::parallel_min_particles`]: on the development machine
/// (README, Performance) two threads lose against one at 1e3 particles and
/// gain at 1e4.
pub const DEFAULT_PARALLEL_MIN_PARTICLES: usize = 5_000;

fn default_parallel_min_particles() -> usize {
    DEFAULT_PARALLEL_MIN_PARTICLES
}

/// Simulation settings that are not per particle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Settings {
    pub gravity: Vec3,
    /// Time step (s).
    pub dt: f64,
    /// Cundall's local (non-viscous) damping factor alpha (-), 0 = off:
    /// each acceleration component is scaled by
    /// `1 - alpha sign(a (v + a dt/2))`, for rotations alike.
    pub local_damping: f64,
    /// Verlet skin (m).
    pub skin: f64,
}

/// Counters of bond events.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct BondCounts {
    pub created: u64,
    pub broken_tensile: u64,
    pub broken_shear: u64,
}

/// Everything that evolves in a simulation.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct World {
    pub particles: Particles,
    pub materials: Vec<Material>,
    pub contact_model: ContactModel,
    pub walls: Vec<Wall>,
    pub wall_contacts: Vec<Vec<WallContact>>,
    pub bonds: Vec<Bond>,
    pub bond_law: Option<BondLaw>,
    pub bond_counts: BondCounts,
    pub settings: Settings,
    pub time: f64,
    pub steps: u64,
    /// Contact pairs with their histories (positions at the last build
    /// included, so a restored world rebuilds the same list).
    pub pair_state: Vec<(u32, u32, bool, crate::contact::ContactHistory)>,
    pub reference_positions: Vec<Vec3>,
    /// Re-sort the particles along a space-filling curve every this many
    /// steps (and at step 0); 0 = never.
    #[serde(default)]
    pub sort_every_steps: u64,
    /// Integrate orientations (off: they stay as they are; no force law
    /// reads them).
    #[serde(default)]
    pub track_orientation: bool,
    /// Below this many particles the step runs on the calling thread
    /// whatever the pool (threads cost more than they bring there).
    #[serde(default = "default_parallel_min_particles")]
    pub parallel_min_particles: usize,
    #[serde(skip)]
    scratch: Scratch,
}

/// Buffers of the time loop, rebuilt from the state when needed.
#[derive(Debug, Clone, Default)]
struct Scratch {
    pair_laws: Vec<PairLaw>,
    neighbours: NeighbourList,
    pair_out: Vec<PairOutput>,
    pair_adj: Adjacency,
    bond_out: Vec<PairOutput>,
    bond_events: Vec<BondEvent>,
    bond_adj: Adjacency,
    bond_pair: Vec<u32>,
    bond_constants: Vec<BondConstants>,
    wall_out: Vec<WallOutput>,
    ready: bool,
}

impl World {
    pub fn new(materials: Vec<Material>, contact_model: ContactModel, settings: Settings) -> Self {
        Self {
            particles: Particles::default(),
            materials,
            contact_model,
            walls: Vec::new(),
            wall_contacts: Vec::new(),
            bonds: Vec::new(),
            bond_law: None,
            bond_counts: BondCounts::default(),
            settings,
            time: 0.0,
            steps: 0,
            pair_state: Vec::new(),
            reference_positions: Vec::new(),
            sort_every_steps: 0,
            track_orientation: false,
            parallel_min_particles: DEFAULT_PARALLEL_MIN_PARTICLES,
            scratch: Scratch::default(),
        }
    }

    pub fn add_wall(&mut self, wall: Wall) -> usize {
        self.walls.push(wall);
        self.wall_contacts
            .push(vec![WallContact::default(); self.particles.len()]);
        self.walls.len() - 1
    }

    pub fn add_sphere(&mut self, pos: Vec3, radius: f64, material: u16) -> usize {
        let density = self.materials[material as usize].density;
        let k = self.particles.push_sphere(pos, radius, density, material);
        for w in &mut self.wall_contacts {
            w.push(WallContact::default());
        }
        self.scratch.ready = false;
        k
    }

    /// Remove every particle for which `remove(position, radius)` holds,
    /// with its contacts (bonds must not exist yet); returns how many went.
    pub fn remove_particles(&mut self, remove: impl Fn(&Vec3, f64) -> bool) -> usize {
        assert!(
            self.bonds.is_empty(),
            "particles are removed before bonds exist"
        );
        let p = &self.particles;
        let keep: Vec<bool> = (0..p.len())
            .map(|i| !remove(&p.pos[i], p.radius[i]))
            .collect();
        let removed = keep.iter().filter(|k| !**k).count();
        if removed == 0 {
            return 0;
        }
        // Keep the contact histories of the pairs that stay.
        self.sync_contacts();
        let mut new_index = vec![u32::MAX; keep.len()];
        let mut k = 0u32;
        for (i, &kept) in keep.iter().enumerate() {
            if kept {
                new_index[i] = k;
                k += 1;
            }
        }
        self.pair_state
            .retain(|s| keep[s.0 as usize] && keep[s.1 as usize]);
        for s in &mut self.pair_state {
            s.0 = new_index[s.0 as usize];
            s.1 = new_index[s.1 as usize];
        }
        let mut kept_pos = Vec::with_capacity(k as usize);
        for (i, &kept) in keep.iter().enumerate() {
            if kept {
                kept_pos.push(self.reference_positions[i]);
            }
        }
        self.reference_positions = kept_pos;
        for contacts in &mut self.wall_contacts {
            let mut i = 0;
            contacts.retain(|_| {
                i += 1;
                keep[i - 1]
            });
        }
        self.particles.retain(&keep);
        self.scratch.ready = false;
        removed
    }

    /// Re-order the particles along a Morton (Z-order) curve through the
    /// neighbour cells, so that neighbours sit close in memory; contacts,
    /// wall contacts and bonds follow their particles. Deterministic (ties
    /// by permanent id); the next step rebuilds the Verlet list.
    pub fn sort_along_curve(&mut self) {
        self.prepare();
        let n = self.particles.len();
        if n < 2 {
            return;
        }
        let perm = crate::curve::morton_order(
            &self.particles.pos,
            &self.particles.id,
            2.0 * self.particles.radius.iter().cloned().fold(0.0, f64::max) + self.settings.skin,
        );
        let mut new_of_old = vec![0usize; n];
        for (new, &old) in perm.iter().enumerate() {
            new_of_old[old] = new;
        }
        self.particles.permute(&perm);
        for contacts in &mut self.wall_contacts {
            let old = std::mem::take(contacts);
            contacts.extend(perm.iter().map(|&k| old[k]));
        }
        self.scratch.neighbours.permute(&new_of_old);
        for b in &mut self.bonds {
            let (a, c) = (
                new_of_old[b.i as usize] as u32,
                new_of_old[b.j as usize] as u32,
            );
            if a < c {
                (b.i, b.j) = (a, c);
            } else {
                (b.i, b.j) = (c, a);
                b.flip();
            }
        }
        self.bonds.sort_by_key(|b| (b.i, b.j));
        self.rebuild_bond_adjacency();
        self.pair_state.clear();
        self.reference_positions.clear();
    }

    /// The contact coefficients of materials `a` and `b`.
    pub fn pair_law(&mut self, a: u16, b: u16) -> PairLaw {
        self.prepare();
        self.scratch.pair_laws[a as usize * self.materials.len() + b as usize]
    }

    /// Prepare the loop's buffers (pair laws, neighbour list, adjacency).
    fn prepare(&mut self) {
        if self.scratch.ready {
            return;
        }
        let m = &self.materials;
        self.scratch.pair_laws = (0..m.len() * m.len())
            .map(|k| PairLaw::new(PairMaterial::new(&m[k / m.len()], &m[k % m.len()])))
            .collect();
        self.particles.ensure_buffers();
        let mut nl = NeighbourList::new(self.settings.skin);
        if !self.reference_positions.is_empty()
            && self.reference_positions.len() == self.particles.len()
        {
            // Restore the list exactly as it was built.
            nl.rebuild(&self.reference_positions, &self.particles.radius);
            let mut k = 0;
            for (p, h) in nl.pairs.iter_mut().zip(nl.histories.iter_mut()) {
                while k < self.pair_state.len()
                    && (self.pair_state[k].0, self.pair_state[k].1) < (p.i, p.j)
                {
                    k += 1;
                }
                if k < self.pair_state.len()
                    && (self.pair_state[k].0, self.pair_state[k].1) == (p.i, p.j)
                {
                    p.touching = self.pair_state[k].2;
                    *h = self.pair_state[k].3;
                }
            }
        } else {
            nl.rebuild(&self.particles.pos, &self.particles.radius);
        }
        self.scratch.neighbours = nl;
        self.after_rebuild();
        self.rebuild_bond_adjacency();
        self.scratch.ready = true;
    }

    /// Adjacency and bond flags after the Verlet list changed.
    fn after_rebuild(&mut self) {
        let n = self.particles.len();
        let s = &mut self.scratch;
        s.pair_out.clear();
        s.pair_out
            .resize(s.neighbours.pairs.len(), PairOutput::default());
        s.pair_adj
            .build(n, s.neighbours.pairs.iter().map(|p| (p.i, p.j)));
        // Mark pairs whose bond replaces the contact (YADE law), merge on (i, j).
        let replaces = self.bond_law.is_some_and(|l| l.replaces_contact());
        s.bond_pair.clear();
        s.bond_pair.resize(self.bonds.len(), u32::MAX);
        let mut k = 0;
        for (bi, b) in self.bonds.iter().enumerate() {
            while k < s.neighbours.pairs.len()
                && (s.neighbours.pairs[k].i, s.neighbours.pairs[k].j) < (b.i, b.j)
            {
                k += 1;
            }
            if k < s.neighbours.pairs.len()
                && (s.neighbours.pairs[k].i, s.neighbours.pairs[k].j) == (b.i, b.j)
            {
                s.bond_pair[bi] = k as u32;
                s.neighbours.pairs[k].bonded =
                    replaces && matches!(b.state, BondState::Intact | BondState::Frictional);
            }
        }
    }

    fn rebuild_bond_adjacency(&mut self) {
        let n = self.particles.len();
        let s = &mut self.scratch;
        s.bond_out.clear();
        s.bond_out.resize(self.bonds.len(), PairOutput::default());
        s.bond_events.clear();
        s.bond_events.resize(self.bonds.len(), BondEvent::None);
        s.bond_adj.build(n, self.bonds.iter().map(|b| (b.i, b.j)));
        s.bond_constants.clear();
        if let Some(law) = self.bond_law {
            let laws = Laws::new(
                self.contact_model,
                &s.pair_laws,
                self.materials.len(),
                self.settings.dt,
            );
            let (state, _, _) = self.particles.split_sums();
            s.bond_constants.extend(
                self.bonds
                    .iter()
                    .map(|b| BondConstants::new(&state, &laws, law, b)),
            );
        }
    }

    /// Replace the bond list (sorted by `(i, j)` here) and its law.
    pub fn set_bonds(&mut self, mut bonds: Vec<Bond>, law: BondLaw) {
        bonds.sort_by_key(|b| (b.i, b.j));
        self.bond_counts.created += bonds.len() as u64;
        self.bonds = bonds;
        self.bond_law = Some(law);
        self.prepare();
        self.after_rebuild();
        self.rebuild_bond_adjacency();
    }

    /// Copy the Verlet list's histories and reference positions into the
    /// serialisable state (call before saving a checkpoint).
    pub fn sync_contacts(&mut self) {
        self.prepare();
        let nl = &self.scratch.neighbours;
        self.pair_state = nl
            .pairs
            .iter()
            .zip(&nl.histories)
            .map(|(p, h)| (p.i, p.j, p.touching, *h))
            .collect();
        self.reference_positions = nl.reference.clone();
    }

    /// Forget every contact's history (particle pairs and walls), as if
    /// the contacts were new: for a checkpoint continued with another
    /// contact model, whose histories mean something else.
    pub fn clear_contact_histories(&mut self) {
        for s in &mut self.pair_state {
            s.3 = Default::default();
        }
        for h in &mut self.scratch.neighbours.histories {
            *h = Default::default();
        }
        for w in &mut self.wall_contacts {
            w.iter_mut().for_each(|c| c.history = Default::default());
        }
    }

    /// Number of touching particle pairs.
    pub fn touching_pairs(&mut self) -> usize {
        self.prepare();
        self.scratch
            .neighbours
            .pairs
            .iter()
            .filter(|p| p.touching)
            .count()
    }

    /// Number of Verlet-list builds so far.
    pub fn neighbour_builds(&self) -> u64 {
        self.scratch.neighbours.builds
    }

    /// Set the time step (s).
    pub fn set_time_step(&mut self, dt: f64) {
        self.settings.dt = dt;
    }

    /// The current Verlet list (built on first use).
    pub fn neighbour_pairs(&mut self) -> &[crate::neighbour::Pair] {
        self.prepare();
        &self.scratch.neighbours.pairs
    }

    /// Advance the world by one time step.
    pub fn step(&mut self) {
        self.prepare();
        let dt = self.settings.dt;
        // 1. Neighbour search (after a re-sort, which forces a rebuild).
        if self.sort_every_steps > 0 && self.steps % self.sort_every_steps == 0 {
            self.sort_along_curve();
        }
        if self.scratch.neighbours.needs_rebuild(&self.particles.pos) {
            self.scratch
                .neighbours
                .rebuild(&self.particles.pos, &self.particles.radius);
            self.after_rebuild();
        }
        self.particles
            .force
            .iter_mut()
            .for_each(|f| *f = Vec3::zeros());
        self.particles
            .torque
            .iter_mut()
            .for_each(|t| *t = Vec3::zeros());
        // 2. Contact forces, per pair, then gathered.
        self.contact_forces(dt);
        // 3. Bond forces.
        self.bond_forces(dt);
        // 4. Walls.
        self.wall_forces(dt);
        // 5. Integration.
        self.integrate(dt);
        // 6. Walls move.
        for w in &mut self.walls {
            w.advance(dt);
        }
        self.time += dt;
        self.steps += 1;
    }

    /// True if this step runs on the calling thread alone.
    fn serial(&self) -> bool {
        rayon::current_num_threads() == 1 || self.particles.len() < self.parallel_min_particles
    }

    fn contact_forces(&mut self, dt: f64) {
        let serial = self.serial();
        let laws = Laws::new(
            self.contact_model,
            &self.scratch.pair_laws,
            self.materials.len(),
            dt,
        );
        let (s, force, torque) = self.particles.split_sums();
        let nl = &mut self.scratch.neighbours;
        let (pairs, histories) = (&mut nl.pairs, &mut nl.histories);
        if serial {
            for (pair, h) in pairs.iter_mut().zip(histories.iter_mut()) {
                if let Some(o) = pair_contact(&s, &laws, pair, h) {
                    scatter(&o, pair.i as usize, pair.j as usize, force, torque);
                }
            }
            return;
        }
        pairs
            .par_iter_mut()
            .zip(histories.par_iter_mut())
            .zip(self.scratch.pair_out.par_iter_mut())
            .with_min_len(512)
            .for_each(|((pair, h), out)| {
                // Most candidates do not touch: clear only the flag.
                match pair_contact(&s, &laws, pair, h) {
                    Some(o) => *out = o,
                    None => out.active = false,
                }
            });
        self.scratch
            .pair_adj
            .gather(&self.scratch.pair_out, force, torque);
    }

    fn bond_forces(&mut self, dt: f64) {
        let Some(law) = self.bond_law else { return };
        if self.bonds.is_empty() {
            return;
        }
        if self.scratch.bond_constants.len() != self.bonds.len() {
            // Bonds changed behind `set_bonds`' back: rebuild what goes with them.
            self.after_rebuild();
            self.rebuild_bond_adjacency();
        }
        let serial = self.serial();
        let Scratch {
            neighbours,
            bond_out,
            bond_events,
            bond_adj,
            bond_pair,
            bond_constants,
            ..
        } = &mut self.scratch;
        let (s, force, torque) = self.particles.split_sums();
        let counts = &mut self.bond_counts;
        // Count an event; release the pair of a YADE bond that ended.
        let mut after = |k: usize, b: &Bond, e: BondEvent| {
            match e {
                BondEvent::BrokeTension => counts.broken_tensile += 1,
                BondEvent::BrokeShear => counts.broken_shear += 1,
                BondEvent::None => {}
            }
            if law.replaces_contact()
                && matches!(b.state, BondState::BrokenTension | BondState::BrokenShear)
            {
                let pk = bond_pair[k];
                if pk != u32::MAX {
                    neighbours.pairs[pk as usize].bonded = false;
                }
            }
        };
        if serial {
            for (k, (b, c)) in self.bonds.iter_mut().zip(bond_constants.iter()).enumerate() {
                let (o, e) = bond_force(&s, dt, law, c, b);
                if o.active {
                    scatter(&o, b.i as usize, b.j as usize, force, torque);
                }
                after(k, b, e);
            }
            return;
        }
        self.bonds
            .par_iter_mut()
            .zip(bond_out.par_iter_mut())
            .zip(bond_events.par_iter_mut())
            .zip(bond_constants.par_iter())
            .with_min_len(512)
            .for_each(|(((b, out), event), c)| {
                (*out, *event) = bond_force(&s, dt, law, c, b);
            });
        for (k, b) in self.bonds.iter().enumerate() {
            after(k, b, bond_events[k]);
        }
        bond_adj.gather(bond_out, force, torque);
    }

    fn wall_forces(&mut self, dt: f64) {
        let serial = self.serial();
        let laws = Laws::new(
            self.contact_model,
            &self.scratch.pair_laws,
            self.materials.len(),
            dt,
        );
        let (s, force, torque) = self.particles.split_sums();
        for (wall, contacts) in self.walls.iter_mut().zip(&mut self.wall_contacts) {
            wall.force = Vec3::zeros();
            wall.stiffness = 0.0;
            if !wall.active {
                contacts
                    .iter_mut()
                    .filter(|c| c.touching)
                    .for_each(|c| *c = WallContact::default());
                continue;
            }
            let wall_now = *wall;
            // Particles receive their wall force; the wall sums in index order.
            let mut add = |i: usize, o: &WallOutput| {
                force[i] += o.force;
                torque[i] += o.torque;
                wall.force -= o.force;
                wall.stiffness += o.stiffness;
            };
            if serial {
                for (i, c) in contacts.iter_mut().enumerate() {
                    if let Some(o) = wall_contact(&s, &laws, &wall_now, i, c) {
                        add(i, &o);
                    }
                }
                continue;
            }
            let out = &mut self.scratch.wall_out;
            out.resize(s.pos.len(), WallOutput::default());
            contacts
                .par_iter_mut()
                .zip(out.par_iter_mut())
                .enumerate()
                .with_min_len(512)
                .for_each(
                    |(i, (c, o))| match wall_contact(&s, &laws, &wall_now, i, c) {
                        Some(w) => *o = w,
                        None => o.active = false,
                    },
                );
            for (i, o) in out.iter().enumerate() {
                if o.active {
                    add(i, o);
                }
            }
        }
    }

    fn integrate(&mut self, dt: f64) {
        let serial = self.serial();
        let alpha = self.settings.local_damping;
        let g = self.settings.gravity;
        let track_orientation = self.track_orientation;
        let p = &mut self.particles;
        let damp = |a: &mut Vec3, v: &Vec3| {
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
        };
        // One particle's leap-frog step.
        let advance = |x: &mut Vec3,
                       v: &mut Vec3,
                       w: &mut Vec3,
                       q: &mut nalgebra::UnitQuaternion<f64>,
                       f: &Vec3,
                       t: &Vec3,
                       m: f64,
                       inertia: f64,
                       kinematic: bool| {
            if kinematic {
                *x += *v * dt;
                return;
            }
            let mut a = f / m + g;
            damp(&mut a, v);
            *v += a * dt;
            *x += *v * dt;
            let mut alpha_r = t / inertia;
            damp(&mut alpha_r, w);
            *w += alpha_r * dt;
            if !track_orientation {
                return;
            }
            let angle = w.norm() * dt;
            if angle > 0.0 {
                let axis = nalgebra::Unit::new_unchecked(*w / w.norm());
                *q = nalgebra::UnitQuaternion::from_axis_angle(&axis, angle) * *q;
                q.renormalize();
            }
        };
        if serial {
            for k in 0..p.pos.len() {
                advance(
                    &mut p.pos[k],
                    &mut p.vel[k],
                    &mut p.omega[k],
                    &mut p.orientation[k],
                    &p.force[k],
                    &p.torque[k],
                    p.mass[k],
                    p.inertia[k],
                    p.kinematic[k],
                );
            }
            return;
        }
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
            .with_min_len(1024)
            .for_each(|((((((((x, v), w), q), f), t), m), inertia), &kinematic)| {
                advance(x, v, w, q, f, t, *m, *inertia, kinematic)
            });
    }
}
