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

use crate::cli_error::CliError;
use crate::plot::{self, Series, Style};
use crate::reference_cmd::{parse_f64, read_csv, reference_dir, CsvTable};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// Options of `hygrobond compare packing`.
#[derive(Debug, Clone, Default)]
pub struct PackingCompareOptions {
    pub json: bool,
}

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

/// One force-displacement curve: crushing step -> (displacement, force, stress).
struct Curve {
    steps: Vec<u64>,
    disp: Vec<f64>,
    force: Vec<f64>,
    stress: Vec<f64>,
}

fn num(t: &CsvTable, row: &[String], col: &str, file: &str) -> Result<f64, CliError> {
    parse_f64(&row[t.column(col)?], &format!("{file}: {col}"))
}

fn read_curve(path: &Path) -> Result<Curve, CliError> {
    let t = read_csv(path)?;
    let f = path.display().to_string();
    let mut c = Curve {
        steps: Vec::new(),
        disp: Vec::new(),
        force: Vec::new(),
        stress: Vec::new(),
    };
    for r in &t.rows {
        c.steps.push(num(&t, r, "crush_step", &f)? as u64);
        c.disp.push(num(&t, r, "plate_displacement_m", &f)?);
        c.force.push(num(&t, r, "plate_force_n", &f)?);
        c.stress.push(num(&t, r, "stress_pa", &f)?);
    }
    if c.steps.is_empty() {
        return Err(CliError::new(format!("{f}: no rows")));
    }
    Ok(c)
}

/// Rows of the summary CSV by name.
fn summary_rows(path: &Path) -> Result<(CsvTable, Vec<String>), CliError> {
    let t = read_csv(path)?;
    let c = t.column("name")?;
    let names = t.rows.iter().map(|r| r[c].clone()).collect();
    Ok((t, names))
}

fn compare_seed(
    dir: &Path,
    name: &str,
    ours: (&CsvTable, &[String]),
    yade: (&CsvTable, &[String]),
) -> Result<SeedComparison, CliError> {
    let (fo, fy) = (
        "packing_strength_hygrobond.csv",
        "packing_strength_yade.csv",
    );
    let g = |t: &(&CsvTable, &[String]), col: &str, file: &str| num(t.0, t.1, col, file);
    let co = read_curve(&dir.join(format!("packing_force_displacement_hygrobond_{name}.csv")))?;
    let cy = read_curve(&dir.join(format!("packing_force_displacement_yade_{name}.csv")))?;
    let peak_y = g(&yade, "peak_force_n", fy)?;
    let peak_step_y = g(&yade, "peak_crush_step", fy)? as u64;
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
    let so = g(&ours, "compressive_strength_pa", fo)?;
    let sy = g(&yade, "compressive_strength_pa", fy)?;
    Ok(SeedComparison {
        name: name.to_string(),
        particles: g(&yade, "particles", fy)? as u64,
        bonds: g(&yade, "bonds", fy)? as u64,
        strength_hygrobond_pa: so,
        strength_yade_pa: sy,
        deviation: so / sy - 1.0,
        displacement_at_peak_hygrobond_m: g(&ours, "displacement_at_peak_m", fo)?,
        displacement_at_peak_yade_m: g(&yade, "displacement_at_peak_m", fy)?,
        bonds_broken_hygrobond: g(&ours, "bonds_broken_at_end", fo)? as u64,
        bonds_broken_yade: g(&yade, "bonds_broken_at_end", fy)? as u64,
        unload_steps_hygrobond: g(&ours, "unload_steps", fo)? as u64,
        unload_steps_yade: g(&yade, "unload_steps", fy)? as u64,
        crush_steps_hygrobond: g(&ours, "crush_steps", fo)? as u64,
        crush_steps_yade: g(&yade, "crush_steps", fy)? as u64,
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

/// Compare the committed references in `dir`; plots into `plot_dir`.
pub fn analyse(dir: &Path, plot_dir: &Path) -> Result<PackingComparison, CliError> {
    let (to, no) = summary_rows(&dir.join("packing_strength_hygrobond.csv"))?;
    let (ty, ny) = summary_rows(&dir.join("packing_strength_yade.csv"))?;
    let mut seeds = Vec::new();
    for (iy, name) in ny.iter().enumerate() {
        let Some(io) = no.iter().position(|n| n == name) else {
            return Err(CliError::new(format!(
                "compare packing: {name} is in packing_strength_yade.csv but not in packing_strength_hygrobond.csv"
            )));
        };
        seeds.push(compare_seed(
            dir,
            name,
            (&to, &to.rows[io]),
            (&ty, &ty.rows[iy]),
        )?);
    }
    if seeds.is_empty() {
        return Err(CliError::new(
            "compare packing: packing_strength_yade.csv has no rows",
        ));
    }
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
    let plots = plot_curves(dir, &seeds, plot_dir)?;
    Ok(PackingComparison {
        mean_strength_hygrobond_pa: mo,
        mean_strength_yade_pa: my,
        mean_deviation: mean_dev,
        deviation_spread: sd_dev,
        yade_seed_to_seed_cv: cv,
        pass: seeds.iter().all(|s| s.pass),
        seeds,
        plots,
    })
}

fn plot_curves(
    dir: &Path,
    seeds: &[SeedComparison],
    plot_dir: &Path,
) -> Result<Vec<PathBuf>, CliError> {
    std::fs::create_dir_all(plot_dir)
        .map_err(|e| CliError::new(format!("{}: {e}", plot_dir.display())))?;
    let mut series = Vec::new();
    for (k, s) in seeds.iter().enumerate() {
        // One colour per seed, the plot's palette but for its pale yellow and black.
        let colour = crate::plot::PALETTE[k % 6];
        for (code, style) in [("hygrobond", Style::Line), ("yade", Style::Markers)] {
            let c =
                read_curve(&dir.join(format!("packing_force_displacement_{code}_{}.csv", s.name)))?;
            let pts = c
                .disp
                .iter()
                .zip(&c.stress)
                .map(|(d, st)| (d * 1e3, st * 1e-3))
                .collect();
            let label = format!(
                "{} {}",
                s.name,
                if code == "yade" { "YADE" } else { "hygrobond" }
            );
            series.push(Series::new(label, pts, style).with_color(colour));
        }
    }
    let path = plot_dir.join("packing_stress_displacement.png");
    plot::xy_chart(
        &path,
        "Bonded packing, YADE-comparable law: hygrobond (lines) and YADE 2023.02a (markers)",
        "plate displacement (mm)",
        "plate stress (kPa)",
        &series,
        false,
    )?;
    Ok(vec![path])
}

fn render(c: &PackingComparison) -> String {
    let mut s = String::new();
    s.push_str(
        "Bonded-packing strength, YADE-comparable configuration: hygrobond against YADE 2023.02a\n",
    );
    s.push_str(
        "(same packing, bonds, dt, plate speed and stop rule; docs/yade-packing-comparison.md)\n\n",
    );
    let head = [
        ("seed", ""),
        ("spheres", ""),
        ("bonds", ""),
        ("ours", "(Pa)"),
        ("YADE", "(Pa)"),
        ("deviation", "ours/YADE-1"),
        ("peak at", "ours (mm)"),
        ("peak at", "YADE (mm)"),
        ("broken", "ours"),
        ("broken", "YADE"),
        ("unload", "ours"),
        ("unload", "YADE"),
        ("same until", "(step)"),
        ("rms<peak", "(of peak)"),
        ("tolerance", ""),
        ("", ""),
    ];
    let widths = [7, 7, 6, 10, 10, 11, 9, 9, 6, 6, 6, 6, 10, 9, 9, 4];
    for line in 0..2 {
        for (k, (a, b)) in head.iter().enumerate() {
            let t = if line == 0 { a } else { b };
            s.push_str(&format!("{:>w$} ", t, w = widths[k]));
        }
        s.push('\n');
    }
    for r in &c.seeds {
        let cells = [
            r.name.clone(),
            r.particles.to_string(),
            r.bonds.to_string(),
            format!("{:.1}", r.strength_hygrobond_pa),
            format!("{:.1}", r.strength_yade_pa),
            format!("{:+.2e}", r.deviation),
            format!("{:.4}", r.displacement_at_peak_hygrobond_m * 1e3),
            format!("{:.4}", r.displacement_at_peak_yade_m * 1e3),
            r.bonds_broken_hygrobond.to_string(),
            r.bonds_broken_yade.to_string(),
            r.unload_steps_hygrobond.to_string(),
            r.unload_steps_yade.to_string(),
            r.same_trajectory_until_step
                .map(|x| x.to_string())
                .unwrap_or_else(|| "-".into()),
            format!("{:.1e}", r.rms_force_difference_to_peak),
            format!("{:.1e}", r.tolerance),
            (if r.pass { "ok" } else { "FAIL" }).to_string(),
        ];
        for (k, t) in cells.iter().enumerate() {
            s.push_str(&format!("{:>w$} ", t, w = widths[k]));
        }
        s.push('\n');
    }
    s.push_str(&format!(
        "\nmean strength: ours {:.1} Pa, YADE {:.1} Pa; mean deviation {:+.2e} (sample standard deviation of the \
         per-seed deviations {:.2e}); YADE seed-to-seed CV {:.2} %\n",
        c.mean_strength_hygrobond_pa,
        c.mean_strength_yade_pa,
        c.mean_deviation,
        c.deviation_spread,
        100.0 * c.yade_seed_to_seed_cv
    ));
    s.push_str(&format!(
        "tolerance per seed: {SAME_PEAK_RTOL:e} if YADE's peak lies on the shared trajectory, else {CHAOS_SIGMAS} x the \
         seed-to-seed CV: {}\n",
        if c.pass { "all pass" } else { "FAIL" }
    ));
    s.push_str(&format!(
        "\"same until\": last recorded crushing step up to which every plate force agrees within {SAME_TRAJECTORY_RTOL:e} \
         relative; \"rms<peak\": RMS force difference up to YADE's peak over YADE's peak force.\n"
    ));
    s
}

/// Compare the committed packing references; returns the JSON summary.
pub fn run(opts: &PackingCompareOptions) -> Result<serde_json::Value, CliError> {
    let c = analyse(&reference_dir()?, Path::new("out/compare-packing"))?;
    let steps = crate::packing_steps::analyse(&reference_dir()?)?;
    let mut v = serde_json::to_value(&c).map_err(|e| CliError::new(e.to_string()))?;
    v["step_by_step"] = serde_json::to_value(&steps).map_err(|e| CliError::new(e.to_string()))?;
    if opts.json {
        println!("{v}");
    } else {
        print!("{}", render(&c));
        print!("{}", crate::packing_steps::render(&steps));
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
        let c = analyse(&dir, &plots).expect("analyse");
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
