//! The text tables and the PNG plots of the two-sphere comparison.

use super::analyse::{passes, BondComparison, FORCE_FLOOR_OF_ADHESION, RTOL};
use super::load::YadeCase;
use crate::error::CliError;
use crate::report::plot::{self, Series, Style};
use crate::report::table::opt_step;
use hygrobond_dem::Vec3;
use std::path::{Path, PathBuf};

fn step_text(s: Option<u64>) -> String {
    opt_step(s, "none")
}

/// The text tables.
pub fn render(b: &BondComparison, cases: &[YadeCase]) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Our YADE-cohesive bond part against YADE 2023.02a (two spheres, same loading); \
         tolerance {RTOL:e} relative (forces below {FORCE_FLOOR_OF_ADHESION:e} x the adhesion: absolute)\n"
    );
    let _ = writeln!(
        s,
        "{:<26} {:>5} {:>5} {:>11} {:>11} {:>10} {:>10} {:>10} {:>10} {:>10}  result",
        "case",
        "rows",
        "flags",
        "break YADE",
        "break ours",
        "Fn abs N",
        "Fn rel",
        "Fs abs N",
        "Fs rel",
        "F2 rel"
    );
    for (c, case) in b.yade_cohesive.iter().zip(cases) {
        let _ = writeln!(
            s,
            "{:<26} {:>5} {:>5} {:>11} {:>11} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.2e} {:>10.2e}  {}",
            c.case,
            c.rows_compared,
            c.flag_mismatches,
            step_text(c.yade_break_step),
            step_text(c.our_break_step),
            c.normal_force.max_abs,
            c.normal_force.max_rel,
            c.shear_force.max_abs,
            c.shear_force.max_rel,
            c.force2.max_rel,
            if passes(c, case) { "pass" } else { "FAIL" }
        );
        if c.scope != "all recorded steps" {
            let _ = writeln!(s, "{:<26}   scope: {}", "", c.scope);
        }
    }
    let _ = writeln!(
        s,
        "\nFor information: our parallel bond (Potyondy-Cundall, k_N A = kn, k_T A = ks, same strengths) \
         under the same loading\n"
    );
    let _ = writeln!(
        s,
        "{:<26} {:>11} {:>11} {:>14} {:>10}  our final state",
        "case", "break YADE", "break ours", "max |dF2| N", "YADE |F2|"
    );
    for c in &b.parallel {
        let _ = writeln!(
            s,
            "{:<26} {:>11} {:>11} {:>14.4e} {:>10.4}  {}",
            c.case,
            step_text(c.yade_break_step),
            step_text(c.our_break_step),
            c.force2.max_abs,
            c.max_force_n,
            c.our_final_state
        );
    }
    s
}

/// The imposed motion of sphere 2 up to each recorded row: path length of
/// its centre (um), or, for pure rotations, the angle turned (mrad).
fn motion_axis(case: &YadeCase) -> (Vec<f64>, &'static str) {
    let translates = case.rows.iter().any(|r| r.vel2 != Vec3::zeros());
    let mut out = Vec::with_capacity(case.rows.len());
    let (mut acc, mut k) = (0.0, 0usize);
    for step in 0..case.n_steps {
        while k < case.rows.len() && case.rows[k].step == step {
            out.push(acc);
            k += 1;
        }
        // Velocity in force during `step` (the row at or before it).
        let r = case.rows[..k.max(1)]
            .last()
            .copied()
            .unwrap_or(case.rows[0]);
        let rate = if translates {
            r.vel2.norm() * 1e6
        } else {
            r.angvel2.norm() * 1e3
        };
        acc += rate * case.dt;
    }
    (
        out,
        if translates {
            "imposed displacement of sphere 2 (um)"
        } else {
            "imposed rotation of sphere 2 (mrad)"
        },
    )
}

/// Write one PNG per case: normal and shear force against the imposed motion.
pub fn plots(b: &BondComparison, cases: &[YadeCase], dir: &Path) -> Result<Vec<PathBuf>, CliError> {
    let mut files = Vec::new();
    for (case, (name, ours, parallel)) in cases.iter().zip(&b.replays) {
        let (x, x_label) = motion_axis(case);
        let pick = |f: &dyn Fn(usize) -> f64| -> Vec<(f64, f64)> {
            (0..case.rows.len().min(x.len()))
                .map(|i| (x[i], f(i)))
                .collect()
        };
        let series = vec![
            Series::new(
                "YADE Fn",
                pick(&|i| case.rows[i].normal_force),
                Style::Markers,
            ),
            Series::new(
                "YADE |Fs|",
                pick(&|i| case.rows[i].shear_force.norm()),
                Style::Markers,
            ),
            Series::new(
                "ours (YADE-cohesive) Fn",
                pick(&|i| ours.rows[i].normal_force),
                Style::Line,
            ),
            Series::new(
                "ours (YADE-cohesive) |Fs|",
                pick(&|i| ours.rows[i].shear_force.norm()),
                Style::Line,
            ),
            Series::new(
                "parallel bond Fn",
                pick(&|i| parallel.rows[i].normal_force),
                Style::Line,
            ),
            Series::new(
                "parallel bond |Fs|",
                pick(&|i| parallel.rows[i].shear_force.norm()),
                Style::Line,
            ),
        ];
        let p = dir.join(format!("bond_{name}.png"));
        plot::xy_chart(
            &p,
            &format!("Two-sphere bond, {name} (Fn > 0 compression)"),
            x_label,
            "force on sphere 2 (N)",
            &series,
            false,
        )?;
        files.push(p);
    }
    Ok(files)
}
