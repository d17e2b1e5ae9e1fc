//! Spheres: state stored as one array per quantity (structure of arrays),
//! indexed by the particle's place in memory. `id` is the particle's
//! permanent number, kept when particles are re-ordered.

use crate::forces::State;
use nalgebra::{UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};

pub type Vec3 = Vector3<f64>;

/// All particles of a simulation.
#[derive(Debug, Clone, Default, Serialize, Deserialize, PartialEq)]
pub struct Particles {
    /// Permanent identifier (its index at creation).
    pub id: Vec<u32>,
    /// Centre position (m).
    pub pos: Vec<Vec3>,
    /// Velocity (m/s); under leap-frog the half-step velocity `v(t - dt/2)`.
    pub vel: Vec<Vec3>,
    /// Angular velocity (rad/s), half-step as `vel`.
    pub omega: Vec<Vec3>,
    /// Orientation; integrated only if the world tracks orientations
    /// (`World::track_orientation`: no law and no output reads it).
    pub orientation: Vec<UnitQuaternion<f64>>,
    /// Radius (m).
    pub radius: Vec<f64>,
    /// Mass (kg).
    pub mass: Vec<f64>,
    /// Moment of inertia about any axis, `2/5 m r^2` for a solid sphere (kg m^2).
    pub inertia: Vec<f64>,
    /// Index of the particle's material in the world's material table.
    pub material: Vec<u16>,
    /// Kinematic particles keep their velocities: forces do not move them.
    pub kinematic: Vec<bool>,
    /// Accumulated force of the current step (N).
    #[serde(skip)]
    pub force: Vec<Vec3>,
    /// Accumulated torque of the current step (N m).
    #[serde(skip)]
    pub torque: Vec<Vec3>,
}

impl Particles {
    pub fn len(&self) -> usize {
        self.pos.len()
    }

    pub fn is_empty(&self) -> bool {
        self.pos.is_empty()
    }

    /// Add a solid sphere at rest; returns its index.
    pub fn push_sphere(&mut self, pos: Vec3, radius: f64, density: f64, material: u16) -> usize {
        let mass = density * 4.0 / 3.0 * std::f64::consts::PI * radius.powi(3);
        self.id.push(self.pos.len() as u32);
        self.pos.push(pos);
        self.vel.push(Vec3::zeros());
        self.omega.push(Vec3::zeros());
        self.orientation.push(UnitQuaternion::identity());
        self.radius.push(radius);
        self.mass.push(mass);
        self.inertia.push(0.4 * mass * radius * radius);
        self.material.push(material);
        self.kinematic.push(false);
        self.force.push(Vec3::zeros());
        self.torque.push(Vec3::zeros());
        self.pos.len() - 1
    }

    /// Restore the per-step buffers after deserialising.
    pub fn ensure_buffers(&mut self) {
        self.force.resize(self.len(), Vec3::zeros());
        self.torque.resize(self.len(), Vec3::zeros());
    }

    /// The state the force laws read, beside the force and torque sums.
    pub fn split_sums(&mut self) -> (State<'_>, &mut [Vec3], &mut [Vec3]) {
        let state = State {
            pos: &self.pos,
            vel: &self.vel,
            omega: &self.omega,
            radius: &self.radius,
            mass: &self.mass,
            inertia: &self.inertia,
            material: &self.material,
        };
        (state, &mut self.force, &mut self.torque)
    }

    /// Total kinetic energy, translation and rotation (J).
    pub fn kinetic_energy(&self) -> f64 {
        (0..self.len())
            .map(|i| {
                0.5 * self.mass[i] * self.vel[i].norm_squared()
                    + 0.5 * self.inertia[i] * self.omega[i].norm_squared()
            })
            .sum()
    }

    /// Total particle volume (m^3).
    pub fn volume(&self) -> f64 {
        self.radius
            .iter()
            .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
            .sum()
    }

    /// Re-order all arrays by `perm` (new index k holds old particle `perm[k]`).
    pub fn permute(&mut self, perm: &[usize]) {
        fn apply<T: Clone>(v: &mut Vec<T>, perm: &[usize]) {
            let old = std::mem::take(v);
            v.extend(perm.iter().map(|&k| old[k].clone()));
        }
        apply(&mut self.id, perm);
        apply(&mut self.pos, perm);
        apply(&mut self.vel, perm);
        apply(&mut self.omega, perm);
        apply(&mut self.orientation, perm);
        apply(&mut self.radius, perm);
        apply(&mut self.mass, perm);
        apply(&mut self.inertia, perm);
        apply(&mut self.material, perm);
        apply(&mut self.kinematic, perm);
        apply(&mut self.force, perm);
        apply(&mut self.torque, perm);
    }

    /// Keep only the particles with `keep[i]`, in their order; identifiers
    /// are renumbered `0..len` (removal happens before any output).
    pub fn retain(&mut self, keep: &[bool]) {
        let perm: Vec<usize> = (0..self.len()).filter(|&i| keep[i]).collect();
        self.permute(&perm);
        for (k, id) in self.id.iter_mut().enumerate() {
            *id = k as u32;
        }
    }
}
