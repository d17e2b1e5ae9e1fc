//! What the laws read and return for one interaction in one step.
//!
//! Conventions: the pair is `(i, j)`, the unit normal `n` points from `i`
//! to `j`, the overlap `delta > 0` when the surfaces interpenetrate. Forces
//! and torques are returned for `i`; `j` receives the opposite force.

use crate::math::Vec3;

/// The other side of a contact.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Partner {
    /// A sphere of `radius` (m) spinning at `omega` (rad/s).
    Sphere { radius: f64, omega: Vec3 },
    /// A wall: infinite radius and mass, no spin.
    Wall,
}

impl Partner {
    /// The partner's angular velocity (rad/s); zero for a wall.
    #[inline(always)]
    pub fn omega(&self) -> Vec3 {
        match *self {
            Partner::Sphere { omega, .. } => omega,
            Partner::Wall => Vec3::zeros(),
        }
    }
}

/// Geometry and kinematics of one contact in one step (inputs of the laws).
#[derive(Debug, Clone, Copy)]
pub struct ContactGeometry {
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Overlap `delta = r_i + r_j - |x_j - x_i|` (m), > 0 in contact.
    pub overlap: f64,
    /// Centre-to-centre distance (m); for a wall, `r_i - delta`.
    pub distance: f64,
    /// Radius of `i` (m).
    pub r_i: f64,
    pub partner: Partner,
    /// Effective radius `R* = r_i r_j/(r_i + r_j)` (m), `r_i` for a wall.
    pub r_eff: f64,
    /// Effective mass `m* = m_i m_j/(m_i + m_j)` (kg), `m_i` for a wall.
    pub m_eff: f64,
    /// Rolling inertia `(1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2))^-1` (kg m^2).
    pub rolling_inertia: f64,
    /// Velocity of `i` minus velocity of `j` (centres), m/s.
    pub dv: Vec3,
    /// Angular velocity of `i` (rad/s).
    pub omega_i: Vec3,
    /// Time step (s).
    pub dt: f64,
}

/// Lever arm from a centre of radius `r` to the contact point (m), the
/// point midway through the overlap.
#[inline(always)]
pub fn lever(r: f64, overlap: f64) -> f64 {
    r - 0.5 * overlap
}

impl ContactGeometry {
    /// Velocity of `i`'s material point at the contact relative to `j`'s (m/s).
    #[inline(always)]
    pub fn contact_velocity(&self) -> Vec3 {
        let a_i = lever(self.r_i, self.overlap);
        let spin = match self.partner {
            Partner::Sphere { radius, omega } => {
                self.omega_i * a_i + omega * lever(radius, self.overlap)
            }
            Partner::Wall => self.omega_i * a_i,
        };
        self.dv + spin.cross(&self.normal)
    }

    /// The relative motion YADE's shear law reads.
    #[inline(always)]
    pub fn shear_motion(&self) -> ShearMotion {
        ShearMotion {
            normal: self.normal,
            overlap: self.overlap,
            distance: self.distance,
            r_i: self.r_i,
            partner: self.partner,
            dv: self.dv,
            omega_i: self.omega_i,
            dt: self.dt,
        }
    }
}

/// The relative motion of two surfaces (input of YADE's incremental
/// shear, shared by its contact and its cohesive bond).
#[derive(Debug, Clone, Copy)]
pub struct ShearMotion {
    pub normal: Vec3,
    pub overlap: f64,
    pub distance: f64,
    pub r_i: f64,
    pub partner: Partner,
    pub dv: Vec3,
    pub omega_i: Vec3,
    pub dt: f64,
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

/// What one pair interaction (contact or bond) adds to its two particles.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PairOutput {
    /// False: the pair adds nothing this step (not touching, broken).
    pub active: bool,
    /// Force on `i`; `j` receives `-force_i`.
    pub force_i: Vec3,
    pub torque_i: Vec3,
    pub torque_j: Vec3,
}

/// Inputs of a bond law for one bond in one step.
#[derive(Debug, Clone, Copy)]
pub struct BondGeometry {
    /// Unit normal from `i` to `j`.
    pub normal: Vec3,
    /// Overlap `r_i + r_j - |x_j - x_i|` (m).
    pub overlap: f64,
    pub distance: f64,
    pub r_i: f64,
    pub r_j: f64,
    pub dv: Vec3,
    pub omega_i: Vec3,
    pub omega_j: Vec3,
    pub dt: f64,
    /// YADE law: the pair's normal stiffness (N/m) and friction tan(phi).
    pub contact_stiffness: f64,
    pub friction: f64,
}

/// What a bond did this step.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum BondEvent {
    #[default]
    None,
    BrokeTension,
    BrokeShear,
}
