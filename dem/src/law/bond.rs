//! The bond part of the model: which bond law acts and what it reads.
//!
//! * [`BondLaw::Parallel`]: the parallel bond of Potyondy & Cundall (2004),
//!   the bond of the paper, sized by the kernel and stiffened per unit area
//!   by (17)-(19); acts in parallel with the contact law
//!   ([`super::bond_potyondy2004`]).
//! * [`BondLaw::YadeCohesive`]: YADE 2023.02a's cohesive-frictional law
//!   (docs/yade-cohesive-law.md), for the comparison with YADE only; it
//!   replaces the contact law of its pair while it lives
//!   ([`super::bond_yade_cohfrict`]).

use super::geometry::{BondEvent, BondGeometry, PairOutput};
use crate::state::Bond;
use serde::{Deserialize, Serialize};

/// The bond law and its strengths.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum BondLaw {
    /// Potyondy & Cundall parallel bond with breaking stresses (Pa).
    Parallel { sigma_max: f64, tau_max: f64 },
    /// YADE's CohFrictPhys law: adhesions `sigma_max A`, `tau_max A`, YADE's
    /// linear contact stiffness, `ks = ks_over_kn kn`.
    YadeCohesive {
        sigma_max: f64,
        tau_max: f64,
        ks_over_kn: f64,
    },
}

impl BondLaw {
    /// True if, while the bond lives, it is the pair's only interaction.
    pub fn replaces_contact(&self) -> bool {
        matches!(self, BondLaw::YadeCohesive { .. })
    }

    /// Advance bond `b` by one step: its forces on `i` and `j` (inactive
    /// once broken) and what happened to it.
    #[inline(always)]
    pub fn apply(&self, b: &mut Bond, g: &BondGeometry) -> (PairOutput, BondEvent) {
        match *self {
            BondLaw::Parallel { sigma_max, tau_max } => {
                super::bond_potyondy2004::apply(b, g, sigma_max, tau_max)
            }
            BondLaw::YadeCohesive {
                sigma_max,
                tau_max,
                ks_over_kn,
            } => super::bond_yade_cohfrict::apply(b, g, sigma_max, tau_max, ks_over_kn),
        }
    }
}
