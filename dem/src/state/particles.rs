//! Spheres: state stored as one array per quantity (structure of arrays),
//! indexed by the particle's place in memory. `id` is the particle's
//! permanent number, kept when particles are re-ordered.

use super::reindex::{permute_vec, Permutation, Reindex};
use crate::math::Vec3;
use nalgebra::UnitQuaternion;
use serde::{Deserialize, Serialize};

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
    /// Orientation; integrated only if the step tracks orientations
    /// (`StepParams::track_orientation`: no law and no output reads it).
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

/// The particle state the force laws read (borrowed from [`Particles`]).
#[derive(Clone, Copy)]
pub struct ParticleView<'a> {
    pub pos: &'a [Vec3],
    pub vel: &'a [Vec3],
    pub omega: &'a [Vec3],
    pub radius: &'a [f64],
    pub mass: &'a [f64],
    pub inertia: &'a [f64],
    pub material: &'a [u16],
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

    /// The state the force laws read.
    pub fn view(&self) -> ParticleView<'_> {
        ParticleView {
            pos: &self.pos,
            vel: &self.vel,
            omega: &self.omega,
            radius: &self.radius,
            mass: &self.mass,
            inertia: &self.inertia,
            material: &self.material,
        }
    }

    /// The state the force laws read, beside the force and torque sums.
    pub fn split_sums(&mut self) -> (ParticleView<'_>, &mut [Vec3], &mut [Vec3]) {
        let view = ParticleView {
            pos: &self.pos,
            vel: &self.vel,
            omega: &self.omega,
            radius: &self.radius,
            mass: &self.mass,
            inertia: &self.inertia,
            material: &self.material,
        };
        (view, &mut self.force, &mut self.torque)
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
}

impl Reindex for Particles {
    fn permute(&mut self, p: &Permutation) {
        permute_vec(&mut self.id, p);
        permute_vec(&mut self.pos, p);
        permute_vec(&mut self.vel, p);
        permute_vec(&mut self.omega, p);
        permute_vec(&mut self.orientation, p);
        permute_vec(&mut self.radius, p);
        permute_vec(&mut self.mass, p);
        permute_vec(&mut self.inertia, p);
        permute_vec(&mut self.material, p);
        permute_vec(&mut self.kinematic, p);
        permute_vec(&mut self.force, p);
        permute_vec(&mut self.torque, p);
    }

    /// Identifiers are renumbered `0..len` (removal happens before any output).
    fn retain(&mut self, keep: &[bool]) {
        let order: Vec<usize> = (0..self.len()).filter(|&i| keep[i]).collect();
        // A partial order: only `old_of_new` is read by `permute_vec`.
        let p = Permutation {
            old_of_new: order,
            new_of_old: Vec::new(),
        };
        self.permute(&p);
        for (k, id) in self.id.iter_mut().enumerate() {
            *id = k as u32;
        }
    }
}
