//! `hygrobond compare packing`: our strength against YADE's, per seed and
//! on average (docs/yade-packing-comparison.md).
//!
//! Reads the committed results of the same packings from both codes:
//!
//! * YADE: `reference-data/packing_strength_yade.csv` and
//!   `packing_force_displacement_yade_<name>.csv`, written by
//!   `yade-scripts/packing_strength.py` from the exports in
//!   `reference-data/packing_exports/<name>/`;
//! * ours: `reference-data/packing_strength_hygrobond.csv` and
//!   `packing_force_displacement_hygrobond_<name>.csv`, written by
//!   `yade-scripts/packing_hygrobond.sh` (the run that wrote the exports,
//!   in the YADE-comparable configuration).
//!
//! Both codes take the same steps (same unload and crush rule, same dt),
//! so the curves are compared row by row at the same crushing step, i.e.
//! at the same plate displacement. It prints per seed the strengths and
//! their deviation, the displacement at the peak, the broken bonds, the
//! last crushing step up to which the plate forces agree to
//! [`SAME_TRAJECTORY_RTOL`] (the step-by-step agreement, before round-off
//! differences grow by the chaos of the many-body dynamics) and the RMS
//! force difference up to the peak; then the mean deviation, and a PNG plot
//! of the stress-displacement curves.
//!
//! Pass criterion, per seed: if YADE's peak lies within the stretch where
//! the two trajectories are the same ([`SAME_TRAJECTORY_RTOL`]), the
//! strengths must agree within [`SAME_PEAK_RTOL`]; if the trajectories
//! separated before the peak, the two runs are two chaotic realizations of
//! one packing, and the deviation must stay within [`CHAOS_SIGMAS`] times
//! the seed-to-seed coefficient of variation of YADE's strengths (with a
//! single seed, within [`MEAN_TOLERANCE_FLOOR`]).

pub mod analyse;
pub mod load;
pub mod replay;
pub mod report;
pub mod steps;

pub use analyse::{CHAOS_SIGMAS, MEAN_TOLERANCE_FLOOR, SAME_PEAK_RTOL, SAME_TRAJECTORY_RTOL};

use crate::error::CliError;
use crate::reference::reference_dir;
use std::path::Path;

/// Options of `hygrobond compare packing`.
#[derive(Debug, Clone, Default)]
pub struct PackingCompareOptions {
    pub json: bool,
}

/// Compare the committed packing references; returns the JSON summary.
pub fn run(opts: &PackingCompareOptions) -> Result<serde_json::Value, CliError> {
    let seeds = load::load_reference(&reference_dir()?)?;
    let mut c = analyse::analyse(&seeds)?;
    c.plots = report::plot_curves(&seeds, Path::new("out/compare-packing"))?;
    let steps = steps::analyse(&reference_dir()?)?;
    let mut v = serde_json::to_value(&c).map_err(|e| CliError::new(e.to_string()))?;
    v["step_by_step"] = serde_json::to_value(&steps).map_err(|e| CliError::new(e.to_string()))?;
    if opts.json {
        println!("{v}");
    } else {
        print!("{}", report::render(&c));
        print!("{}", steps::render(&steps));
        println!("\nplots:");
        for f in &c.plots {
            println!("  {}", f.display());
        }
    }
    if !c.pass {
        return Err(CliError::new(
            "compare packing: the mean strength deviation from YADE exceeds its tolerance",
        ));
    }
    if !steps.iter().all(|s| s.pass) {
        return Err(CliError::new(
            "compare packing: the step-by-step forces before the first break differ from YADE's beyond their tolerance",
        ));
    }
    Ok(v)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The committed packing references pass the comparison (the same check
    /// as `hygrobond compare packing`, on the committed CSVs only).
    #[test]
    fn committed_packing_strengths_agree_with_yade() {
        let dir = reference_dir().expect("reference-data");
        if !dir.join("packing_strength_yade.csv").is_file() {
            panic!("reference-data/packing_strength_yade.csv is missing");
        }
        let plots = std::env::temp_dir().join(format!(
            "hygrobond-compare-packing-test-{}",
            std::process::id()
        ));
        let seeds = load::load_reference(&dir).expect("load");
        let c = analyse::analyse(&seeds).expect("analyse");
        report::plot_curves(&seeds, &plots).expect("plot");
        assert!(
            c.seeds.len() >= 3,
            "the issue asks for several seeds; found {}",
            c.seeds.len()
        );
        for s in &c.seeds {
            assert!(
                s.pass,
                "{}: deviation {:e} beyond {:e}",
                s.name, s.deviation, s.tolerance
            );
            assert_eq!(
                s.unload_steps_hygrobond, s.unload_steps_yade,
                "{}: unload steps",
                s.name
            );
        }
        assert!(c.pass);
        let _ = std::fs::remove_dir_all(plots);
    }
}
