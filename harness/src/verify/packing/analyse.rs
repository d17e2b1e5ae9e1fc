//! The comparison of the two codes' packings: per seed, row by row at equal
//! crushing step, and the mean; typed results, no output.

use super::load::Seed;
use crate::error::CliError;
use serde::Serialize;
use std::path::PathBuf;

/// Plate forces this close (relative to the larger) count as the same
/// trajectory. The two codes sum forces in different orders, so their
/// last bits differ from the first step on and the difference grows
/// (about tenfold per 1000 steps once bonds break, before the peak, in the
/// committed runs); 1e-6 of the plate force is far below the force step of
/// a single bond event (one bond's adhesion, about 4.5 N, is 1e-2 of the
/// peak force of about 460 N), so forces within it mean the same bond
/// events.
pub const SAME_TRAJECTORY_RTOL: f64 = 1e-6;

/// Strength tolerance when YADE's peak lies on the shared trajectory (a
/// recorded row at or after the peak step still agrees within
/// [`SAME_TRAJECTORY_RTOL`]): the peak is a maximum over unrecorded steps
/// too, over which the round-off grows by less than tenfold.
pub const SAME_PEAK_RTOL: f64 = 1e-5;

/// Once the trajectories have separated, ours and YADE's crush are two
/// realizations of the same packing that differ by round-off amplified by
/// the breakage cascade; their strengths may scatter like the strengths of
/// two packings, and two standard deviations of the seed-to-seed scatter
/// (YADE's strengths) bound 95 % of such differences for a normal spread.
pub const CHAOS_SIGMAS: f64 = 2.0;

/// With one seed there is no seed-to-seed scatter: the issue's "a few
/// percent" (2 %) stands in for it.
pub const MEAN_TOLERANCE_FLOOR: f64 = 0.02;

/// One seed compared.
#[derive(Debug, Clone, Serialize)]
pub struct SeedComparison {
    pub name: String,
    pub particles: u64,
    pub bonds: u64,
    pub strength_hygrobond_pa: f64,
    pub strength_yade_pa: f64,
    /// `ours/YADE - 1`.
    pub deviation: f64,
    pub displacement_at_peak_hygrobond_m: f64,
    pub displacement_at_peak_yade_m: f64,
    pub bonds_broken_hygrobond: u64,
    pub bonds_broken_yade: u64,
    pub unload_steps_hygrobond: u64,
    pub unload_steps_yade: u64,
    pub crush_steps_hygrobond: u64,
    pub crush_steps_yade: u64,
    /// Rows compared at equal crushing step.
    pub rows_compared: usize,
    /// Last recorded crushing step up to which every plate force agrees
    /// within [`SAME_TRAJECTORY_RTOL`] (`None`: not even the first).
    pub same_trajectory_until_step: Option<u64>,
    /// RMS of the plate-force difference over the rows up to YADE's peak,
    /// over YADE's peak force.
    pub rms_force_difference_to_peak: f64,
    /// YADE's peak lies within the shared trajectory.
    pub peak_on_same_trajectory: bool,
    /// The tolerance on `|deviation|` that applies (see the module notes).
    pub tolerance: f64,
    pub pass: bool,
}

/// Every seed compared, and the mean.
#[derive(Debug, Clone, Serialize)]
pub struct PackingComparison {
    pub seeds: Vec<SeedComparison>,
    pub mean_strength_hygrobond_pa: f64,
    pub mean_strength_yade_pa: f64,
    /// Mean of the per-seed deviations.
    pub mean_deviation: f64,
    /// Sample standard deviation of the per-seed deviations.
    pub deviation_spread: f64,
    /// Coefficient of variation of YADE's strength over the seeds.
    pub yade_seed_to_seed_cv: f64,
    pub pass: bool,
    pub plots: Vec<PathBuf>,
}

/// Compare one seed's curves row by row and its summaries.
pub fn compare_seed(seed: &Seed) -> Result<SeedComparison, CliError> {
    let (ours, yade) = (&seed.ours, &seed.yade);
    let name = &yade.name;
    let (co, cy) = (&seed.ours_curve, &seed.yade_curve);
    let peak_y = yade.peak_force_n;
    let peak_step_y = yade.peak_crush_step.ok_or_else(|| {
        CliError::new("packing_strength_yade.csv: CSV has no column 'peak_crush_step'")
    })?;
    let (mut rows, mut same_until, mut diverged, mut sq, mut n_sq) =
        (0usize, None, false, 0.0, 0usize);
    let mut j = 0usize;
    for (i, &s) in cy.steps.iter().enumerate() {
        while j < co.steps.len() && co.steps[j] < s {
            j += 1;
        }
        if j >= co.steps.len() || co.steps[j] != s {
            continue;
        }
        rows += 1;
        let (a, b) = (co.force[j], cy.force[i]);
        if !diverged {
            if (a - b).abs() <= SAME_TRAJECTORY_RTOL * a.abs().max(b.abs()) {
                same_until = Some(s);
            } else {
                diverged = true;
            }
        }
        if s <= peak_step_y {
            sq += (a - b).powi(2);
            n_sq += 1;
        }
    }
    if rows == 0 {
        return Err(CliError::new(format!(
            "{name}: the two curves share no crushing step"
        )));
    }
    let so = ours.compressive_strength_pa;
    let sy = yade.compressive_strength_pa;
    Ok(SeedComparison {
        name: name.to_string(),
        particles: yade.particles,
        bonds: yade.bonds,
        strength_hygrobond_pa: so,
        strength_yade_pa: sy,
        deviation: so / sy - 1.0,
        displacement_at_peak_hygrobond_m: ours.displacement_at_peak_m,
        displacement_at_peak_yade_m: yade.displacement_at_peak_m,
        bonds_broken_hygrobond: ours.bonds_broken_at_end,
        bonds_broken_yade: yade.bonds_broken_at_end,
        unload_steps_hygrobond: ours.unload_steps,
        unload_steps_yade: yade.unload_steps,
        crush_steps_hygrobond: ours.crush_steps,
        crush_steps_yade: yade.crush_steps,
        rows_compared: rows,
        same_trajectory_until_step: same_until,
        rms_force_difference_to_peak: if n_sq > 0 {
            (sq / n_sq as f64).sqrt() / peak_y
        } else {
            f64::NAN
        },
        peak_on_same_trajectory: same_until.is_some_and(|s| s >= peak_step_y),
        tolerance: f64::NAN,
        pass: false,
    })
}

fn mean_sd(v: &[f64]) -> (f64, f64) {
    let n = v.len() as f64;
    let m = v.iter().sum::<f64>() / n;
    let sd = if v.len() > 1 {
        (v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (n - 1.0)).sqrt()
    } else {
        f64::NAN
    };
    (m, sd)
}

/// Compare every seed; `plots` is left empty (see `report::plot_curves`).
pub fn analyse(seeds: &[Seed]) -> Result<PackingComparison, CliError> {
    let mut seeds = seeds
        .iter()
        .map(compare_seed)
        .collect::<Result<Vec<_>, _>>()?;
    let dev: Vec<f64> = seeds.iter().map(|s| s.deviation).collect();
    let (mean_dev, sd_dev) = mean_sd(&dev);
    let (mo, _) = mean_sd(
        &seeds
            .iter()
            .map(|s| s.strength_hygrobond_pa)
            .collect::<Vec<_>>(),
    );
    let (my, sdy) = mean_sd(&seeds.iter().map(|s| s.strength_yade_pa).collect::<Vec<_>>());
    let cv = sdy / my;
    let chaos_tol = if cv.is_finite() {
        CHAOS_SIGMAS * cv
    } else {
        MEAN_TOLERANCE_FLOOR
    };
    for s in &mut seeds {
        s.tolerance = if s.peak_on_same_trajectory {
            SAME_PEAK_RTOL
        } else {
            chaos_tol
        };
        s.pass = s.deviation.abs() <= s.tolerance;
    }
    Ok(PackingComparison {
        mean_strength_hygrobond_pa: mo,
        mean_strength_yade_pa: my,
        mean_deviation: mean_dev,
        deviation_spread: sd_dev,
        yade_seed_to_seed_cv: cv,
        pass: seeds.iter().all(|s| s.pass),
        seeds,
        plots: Vec::new(),
    })
}
