//! Contact laws as small composable parts, in the manner of LIGGGHTS'
//! contact model templates: a normal part, a tangential part and a rolling
//! part act on one contact's geometry and history; the bond (module
//! [`crate::bond`]) acts in parallel with them.
//!
//! Conventions: the pair is `(i, j)`, the unit normal `n` points from `i`
//! to `j`, the overlap `delta > 0` when the surfaces interpenetrate. Forces
//! and torques are returned for `i`; `j` receives the opposite force.

pub mod normal;
pub mod restitution;
pub mod rolling;
pub mod tangential;

use crate::material::PairMaterial;
use crate::particles::Vec3;
use serde::{Deserialize, Serialize};

pub use normal::NormalLaw;
pub use rolling::RollingLaw;
pub use tangential::TangentialLaw;

/// Geometry and kinematics of one contact in one step (inputs of the laws).
#[derive(Debug, Clone, Copy)]
pub struct ContactGeometry {
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Overlap `delta = r_i + r_j - |x_j - x_i|` (m), > 0 in contact.
    pub overlap: f64,
    /// Centre-to-centre distance (m); infinite radius stands for a wall.
    pub distance: f64,
    /// Radii (m); `r_j = f64::INFINITY` for a wall.
    pub r_i: f64,
    pub r_j: f64,
    /// Effective radius `R* = r_i r_j/(r_i + r_j)` (m), `r_i` for a wall.
    pub r_eff: f64,
    /// Effective mass `m* = m_i m_j/(m_i + m_j)` (kg), `m_i` for a wall.
    pub m_eff: f64,
    /// Rolling inertia `(1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2))^-1` (kg m^2).
    pub rolling_inertia: f64,
    /// Velocity of `i` minus velocity of `j` (centres), m/s.
    pub dv: Vec3,
    /// Angular velocities (rad/s).
    pub omega_i: Vec3,
    pub omega_j: Vec3,
    /// Time step (s).
    pub dt: f64,
}

impl ContactGeometry {
    /// Lever arms from the centres to the contact point (m), the point
    /// midway through the overlap.
    #[inline(always)]
    pub fn levers(&self) -> (f64, f64) {
        (self.r_i - 0.5 * self.overlap, self.r_j - 0.5 * self.overlap)
    }

    /// Velocity of `i`'s material point at the contact relative to `j`'s (m/s).
    #[inline(always)]
    pub fn contact_velocity(&self) -> Vec3 {
        let (a_i, a_j) = self.levers();
        let spin = if self.r_j.is_finite() {
            self.omega_i * a_i + self.omega_j * a_j
        } else {
            self.omega_i * a_i
        };
        self.dv + spin.cross(&self.normal)
    }
}

/// History carried by a contact between steps.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactHistory {
    /// Tangential state: the spring's displacement (m) for Mindlin and
    /// linear springs, the shear force on `j` (N) for the YADE-comparable law.
    pub tangential: Vec3,
    /// Rolling spring torque on `i` (N m).
    pub rolling: Vec3,
    /// Normal of the previous step (zero before the first).
    pub normal: Vec3,
}

/// Normal force magnitude and tangent stiffness returned by a normal law.
#[derive(Debug, Clone, Copy)]
pub struct NormalForce {
    /// Repulsive force magnitude (N), elastic plus damping, `>= 0`.
    pub force: f64,
    /// Elastic part alone (N).
    pub elastic: f64,
    /// Tangent stiffness `dF/d(delta)` (N/m).
    pub stiffness: f64,
}

/// Force and torques of one contact on `i` (and the torque on `j`).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ContactForce {
    pub force_i: Vec3,
    pub torque_i: Vec3,
    pub torque_j: Vec3,
    /// Normal force magnitude (N), compressive positive.
    pub normal_force: f64,
    /// Normal tangent stiffness (N/m), used by the servo wall.
    pub normal_stiffness: f64,
}

/// Damping coefficients derived once per pair of materials.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct PairLaw {
    pub material: PairMaterial,
    /// Hertz damping `eta` giving the pair's restitution (see [`restitution`]).
    pub hertz_eta: f64,
    /// Linear damping `2 zeta` giving the pair's restitution.
    pub linear_two_zeta: f64,
}

impl PairLaw {
    pub fn new(material: PairMaterial) -> Self {
        let e = material.restitution;
        Self {
            material,
            hertz_eta: restitution::damping_for(restitution::Law::Hertz, e),
            linear_two_zeta: restitution::damping_for(restitution::Law::Linear, e),
        }
    }
}

/// A contact model: one normal, one tangential and one rolling part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactModel {
    pub normal: NormalLaw,
    pub tangential: TangentialLaw,
    pub rolling: RollingLaw,
}

impl ContactModel {
    /// Hertz-Mindlin with restitution damping and elastic-plastic rolling
    /// resistance: the default for urea prills.
    pub fn hertz_mindlin() -> Self {
        Self {
            normal: NormalLaw::Hertz,
            tangential: TangentialLaw::Mindlin,
            rolling: RollingLaw::ElasticPlastic,
        }
    }

    /// Evaluate the three parts for a contact with `g.overlap > 0`.
    #[inline(always)]
    pub fn interact(
        &self,
        g: &ContactGeometry,
        law: &PairLaw,
        h: &mut ContactHistory,
    ) -> ContactForce {
        let n = g.normal;
        let fn_ = self.normal.force(g, law);
        let ft = self.tangential.force(g, law, &fn_, h);
        let mr = self.rolling.torque(g, law, &fn_, h);
        h.normal = n;
        let (a_i, a_j) = g.levers();
        // Normal force pushes i away from j; tangential acts at the contact point.
        let force_i = -fn_.force * n + ft;
        let t_shear = (n * a_i).cross(&ft);
        let torque_j = if g.r_j.is_finite() {
            (n * a_j).cross(&ft) - mr
        } else {
            Vec3::zeros()
        };
        ContactForce {
            force_i,
            torque_i: t_shear + mr,
            torque_j,
            normal_force: fn_.force,
            normal_stiffness: fn_.stiffness,
        }
    }
}
