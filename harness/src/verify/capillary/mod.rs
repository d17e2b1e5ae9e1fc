//! `hygrobond compare capillary`: the exact toroidal (Pietsch-Rumpf) bridge
//! of the kernel and the paper's cubic (9)-(12) against YADE's exact
//! Laplace-Young bridges (`reference-data/capillary_laplace_young.csv`,
//! `capillary_rupture_laplace_young.csv`; docs/reference-capillary-laplace-young.md).
//!
//! Two comparisons per pressure `F_pK` (equal spheres, contact angle 0):
//!
//! * **equal filling angle**: at each Laplace-Young row `(F_pK, beta)` the
//!   model's gap on its isobar (`a/dp` difference), and the volume and force
//!   of the model's bridge at that `(beta, a_model)` (percent);
//! * **equal gap**: at each stable Laplace-Young row `(F_pK, a)` the model's
//!   stable filling angle at the same gap (difference in degrees), and its
//!   volume and force there (percent); "no bridge" where the gap lies past
//!   the model's rupture distance;
//!
//! and the rupture distance (largest gap at the pressure, percent) and the
//! filling angle at contact `a = 0` (degrees).
//!
//! The cubic's bridge at `(beta, a)` is the toroidal geometry (6)-(7) at the
//! cubic's filling angle: what the DEM builds from it. Its volume and force
//! are those of that circle-arc meniscus.
//!
//! The toroid's force at equal filling angle is exactly `1/(1 - eps^2)`
//! times Laplace-Young's, `eps = R1 (1 - sin beta)/R2` ([`toroid_epsilon`]);
//! the comparison reports the largest departure from that identity as a
//! check of both sides' normalisation.
//!
//! Maxima are given over the stable branch within the DEM's range of gaps,
//! `a/dp >= -0.01` (overlaps of DEM contacts stay far below 1 % of dp; the
//! cubic was fitted down to it), and separately over the whole stable
//! branch (down to the deep overlaps of the reference grid, `a/dp = -0.45`)

pub mod analyse;
pub mod load;
pub mod model;
pub mod report;

pub use analyse::DEM_MIN_GAP_RATIO;

use crate::error::CliError;
use crate::reference::reference_dir;
use std::path::PathBuf;

/// Options of `hygrobond compare capillary`.
#[derive(Debug, Clone, Default)]
pub struct CapillaryCompareOptions {
    pub json: bool,
    /// Directory of the PNG plots (default `out/compare-capillary`).
    pub out: Option<PathBuf>,
}

/// `hygrobond compare capillary`: prints the tables (or one JSON object) and
/// writes the plots.
pub fn run(opts: &CapillaryCompareOptions) -> Result<serde_json::Value, CliError> {
    let ly = load::load_reference(&reference_dir()?)?;
    let c = analyse::analyse(&ly);
    let dir = opts
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/compare-capillary"));
    let files = report::plots(&c, &ly, &dir)?;
    let mut v = serde_json::to_value(&c).map_err(|e| CliError::new(e.to_string()))?;
    v["dem_min_gap_ratio"] = serde_json::json!(analyse::DEM_MIN_GAP_RATIO);
    v["plots"] = serde_json::json!(files);
    if opts.json {
        println!("{v}");
    } else {
        print!("{}", report::render(&c));
        println!("\nplots:");
        for f in &files {
            println!("  {}", f.display());
        }
    }
    Ok(v)
}
