//! Solid bridges between particles: their state. The laws that move them
//! are [`crate::law::bond_potyondy2004`] (the paper's parallel bond) and
//! [`crate::law::bond_yade_cohfrict`] (YADE comparison only).

use super::reindex::{kept_index, Permutation, Reindex};
use crate::math::Vec3;
use serde::{Deserialize, Serialize};

/// Counters of bond events.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct BondCounts {
    pub created: u64,
    pub broken_tensile: u64,
    pub broken_shear: u64,
}

/// State of a bond.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum BondState {
    Intact,
    /// Broken by the normal stress (tension plus bending).
    BrokenTension,
    /// Broken by the shear stress (shear plus twist).
    BrokenShear,
    /// YADE-comparable only: cohesion lost in shear, the interaction goes on
    /// frictionally until the surfaces separate.
    Frictional,
}

impl BondState {
    pub fn is_intact(self) -> bool {
        matches!(self, BondState::Intact)
    }
    /// Integer code for output files: 0 intact, 1 tension, 2 shear, 3 frictional.
    pub fn code(self) -> u8 {
        match self {
            BondState::Intact => 0,
            BondState::BrokenTension => 1,
            BondState::BrokenShear => 2,
            BondState::Frictional => 3,
        }
    }
}

/// One bond between particles `i < j` (memory indices).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bond {
    pub i: u32,
    pub j: u32,
    /// Bond radius `R_B` (m).
    pub radius: f64,
    /// Surface gap at creation (m), negative for overlap.
    pub gap_at_creation: f64,
    /// Liquid-bridge volume at creation (m^3), for the liquid-volume check.
    pub liquid_volume: f64,
    /// Normal stiffness per area `k_N` (N/m^3), (17)-(18).
    pub kn_per_area: f64,
    /// Shear stiffness per area `k_T` (N/m^3), (17), (19).
    pub ks_per_area: f64,
    /// Normal force on `i` along `n` (N), tension positive.
    pub normal_force: f64,
    /// Shear force on `i` (N) (YADE law: shear force on `j`).
    pub shear_force: Vec3,
    /// Twisting moment on `i` (N m), along `n`.
    pub twist_moment: Vec3,
    /// Bending moment on `i` (N m), normal to `n`.
    pub bend_moment: Vec3,
    /// Normal of the previous step (zero before the first).
    pub normal: Vec3,
    /// YADE law: plastic normal reference `unp` (m).
    pub unp: f64,
    pub state: BondState,
}

impl Bond {
    /// Exchange the roles of `i` and `j`: every state stated for `i`
    /// becomes the opposite vector.
    pub fn flip(&mut self) {
        self.shear_force = -self.shear_force;
        self.twist_moment = -self.twist_moment;
        self.bend_moment = -self.bend_moment;
        self.normal = -self.normal;
    }

    pub fn new(
        i: u32,
        j: u32,
        radius: f64,
        gap: f64,
        liquid_volume: f64,
        kn_per_area: f64,
        ks_per_area: f64,
    ) -> Self {
        Self {
            i,
            j,
            radius,
            gap_at_creation: gap,
            liquid_volume,
            kn_per_area,
            ks_per_area,
            normal_force: 0.0,
            shear_force: Vec3::zeros(),
            twist_moment: Vec3::zeros(),
            bend_moment: Vec3::zeros(),
            normal: Vec3::zeros(),
            unp: -gap,
            state: BondState::Intact,
        }
    }

    /// Cross-section `A = pi R_B^2` (m^2).
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * self.radius * self.radius
    }

    /// Second moment of area `I = pi R_B^4 / 4` (m^4).
    pub fn second_moment(&self) -> f64 {
        0.25 * std::f64::consts::PI * self.radius.powi(4)
    }

    /// Polar moment `J = pi R_B^4 / 2` (m^4).
    pub fn polar_moment(&self) -> f64 {
        0.5 * std::f64::consts::PI * self.radius.powi(4)
    }
}

/// The bonds of a world, sorted by `(i, j)`.
impl Reindex for Vec<Bond> {
    fn permute(&mut self, p: &Permutation) {
        for b in self.iter_mut() {
            let (a, c) = (
                p.new_of_old[b.i as usize] as u32,
                p.new_of_old[b.j as usize] as u32,
            );
            if a < c {
                (b.i, b.j) = (a, c);
            } else {
                (b.i, b.j) = (c, a);
                b.flip();
            }
        }
        self.sort_by_key(|b| (b.i, b.j));
    }

    fn retain(&mut self, keep: &[bool]) {
        let new_index = kept_index(keep);
        Vec::retain(self, |b| keep[b.i as usize] && keep[b.j as usize]);
        for b in self.iter_mut() {
            (b.i, b.j) = (new_index[b.i as usize], new_index[b.j as usize]);
        }
    }
}
