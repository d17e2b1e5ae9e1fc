//! `hygrobond compare bond`: our two-sphere bond against YADE's
//! (`reference-data/cohesive_two_sphere.csv` and `_summary.csv`, written by
//! `yade-scripts/cohesive_two_sphere.py`; the law is documented in
//! docs/yade-cohesive-law.md).
//!
//! Each YADE case is replayed in our engine ([`World::step`]) with the same
//! spheres, the same time step and the same kinematic loading: sphere 1
//! fixed at the origin, sphere 2 started at the case's step-0 position and
//! given, before every step, the velocity and spin of the CSV row at or
//! before that step (the schedule is piecewise constant and every change is
//! recorded densely). Both spheres are kinematic, so `x += v dt` after the
//! forces, as in YADE's `NewtonIntegrator` for blocked bodies.
//!
//! * **YADE-cohesive bond part** ([`BondLaw::YadeCohesive`], the DEM's
//!   implementation of YADE's law), with YADE's interaction values mapped
//!   onto our parameters: the contact stiffness `kn = E R` from the same
//!   Young's modulus (or from the `kn` YADE used, when the case set it from
//!   Python), `ks/kn`, `tan(phi)` as YADE's friction, and a bond radius with
//!   `pi R_B^2 = R^2` so that `sigma_max A`, `tau_max A` are YADE's
//!   `normalAdhesion = Cn R^2`, `shearAdhesion = Cs R^2`; the bond's normal
//!   reference `unp` is YADE's initial `unp` (0 by default, so a bond made
//!   across a gap starts in tension, as in YADE).
//! * **Parallel bond** (for information only): the Potyondy-Cundall bond of
//!   the paper with `k_N A = kn`, `k_T A = ks` and the same strengths
//!   `sigma_max A`, `tau_max A`, in parallel with the YADE-comparable
//!   contact law. It is a different law (force-free at creation, stiffness
//!   added to the contact's in compression, shear strength without a
//!   friction term, bending stress in the tensile criterion), so its
//!   deviations from YADE measure the difference of the laws.
//!
//! Scope of the comparison of the YADE-cohesive part: every recorded row of
//! fragile cases; for YADE's non-fragile bonds (`fragile = False`, perfectly
//! plastic in tension and in shear), which our part does not implement, the
//! rows before the step in which our fragile part breaks, i.e. before YADE's
//! first plastic step; moments (`momentRotationLaw`) are not part of our
//! bond, so for those cases the torques are not compared (the forces are:
//! YADE's moments act on the kinematic sphere's torque only).

pub mod analyse;
pub mod load;
pub mod report;

pub use analyse::{FORCE_FLOOR_OF_ADHESION, RTOL};

use crate::error::CliError;
use crate::reference::reference_dir;
use std::path::PathBuf;

/// Options of `hygrobond compare bond`.
#[derive(Debug, Clone, Default)]
pub struct BondCompareOptions {
    pub json: bool,
    /// Directory of the PNG plots (default `out/compare-bond`).
    pub out: Option<PathBuf>,
}

/// `hygrobond compare bond`.
pub fn run(opts: &BondCompareOptions) -> Result<serde_json::Value, CliError> {
    let cases = load::load_reference(&reference_dir()?)?;
    let b = analyse::analyse(&cases)?;
    let dir = opts
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/compare-bond"));
    let files = report::plots(&b, &cases, &dir)?;
    let mut v = serde_json::to_value(&b).map_err(|e| CliError::new(e.to_string()))?;
    v["plots"] = serde_json::json!(files);
    if opts.json {
        println!("{v}");
    } else {
        print!("{}", report::render(&b, &cases));
        println!("\nplots:");
        for f in &files {
            println!("  {}", f.display());
        }
    }
    if !b.all_pass {
        return Err(CliError::new(
            "compare bond: the YADE-cohesive bond part deviates from YADE beyond the tolerance",
        ));
    }
    Ok(v)
}
