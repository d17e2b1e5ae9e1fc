//! The text tables and the PNG plot of the packing comparison.

use super::analyse::{PackingComparison, CHAOS_SIGMAS, SAME_PEAK_RTOL, SAME_TRAJECTORY_RTOL};
use super::load::Seed;
use crate::error::CliError;
use crate::report::plot::{self, Series, Style};
use crate::report::table::{opt_step, right_aligned_row};
use std::path::{Path, PathBuf};

/// The stress-displacement curves of every seed, both codes, into `plot_dir`.
pub fn plot_curves(seeds: &[Seed], plot_dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    std::fs::create_dir_all(plot_dir)
        .map_err(|e| CliError::new(format!("{}: {e}", plot_dir.display())))?;
    let mut series = Vec::new();
    for (k, s) in seeds.iter().enumerate() {
        // One colour per seed, the plot's palette but for its pale yellow and black.
        let colour = crate::report::plot::PALETTE[k % 6];
        for (code, style, c) in [
            ("hygrobond", Style::Line, &s.ours_curve),
            ("yade", Style::Markers, &s.yade_curve),
        ] {
            let pts = c
                .disp
                .iter()
                .zip(&c.stress)
                .map(|(d, st)| (d * 1e3, st * 1e-3))
                .collect();
            let label = format!(
                "{} {}",
                s.yade.name,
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

/// The text tables.
pub fn render(c: &PackingComparison) -> String {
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
        let cells: Vec<&str> = head
            .iter()
            .map(|(a, b)| if line == 0 { *a } else { *b })
            .collect();
        s.push_str(&right_aligned_row(&cells, &widths));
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
            opt_step(r.same_trajectory_until_step, "-"),
            format!("{:.1e}", r.rms_force_difference_to_peak),
            format!("{:.1e}", r.tolerance),
            (if r.pass { "ok" } else { "FAIL" }).to_string(),
        ];
        s.push_str(&right_aligned_row(&cells, &widths));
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
