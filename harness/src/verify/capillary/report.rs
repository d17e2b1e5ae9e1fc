//! The text tables and the PNG plots of the capillary comparison.

use super::analyse::{in_dem, CapillaryComparison, DEM_MIN_GAP_RATIO};
use super::load::LyReference;
use super::model::{model_at_angle, model_at_gap, Model};
use crate::error::CliError;
use crate::report::plot::{self, Series, Style};
use crate::report::table::opt_f64 as opt;
use std::path::{Path, PathBuf};

/// The text tables.
pub fn render(c: &CapillaryComparison) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "Rupture distance and filling angle at contact: models against Laplace-Young (YADE)\n"
    );
    let _ = writeln!(
        s,
        "{:>7} {:>10} {:>8} {:>10} {:>8} {:>8} {:>10} {:>8} {:>8} | {:>8} {:>8} {:>8}",
        "F_pK",
        "LY a/dp",
        "LY beta",
        "tor a/dp",
        "tor %",
        "tor beta",
        "cub a/dp",
        "cub %",
        "cub beta",
        "LY b(a=0)",
        "tor-LY",
        "cub-LY"
    );
    for r in &c.rupture {
        let _ = writeln!(
            s,
            "{:>7} {:>10.6} {:>8.3} {} {} {} {} {} {} | {:>9.4} {} {}",
            r.f_pk,
            r.ly_a_over_dp,
            r.ly_beta_deg,
            opt(r.toroidal_a_over_dp, 10, 6),
            opt(r.toroidal_pct, 8, 2),
            opt(r.toroidal_beta_deg, 8, 3),
            opt(r.cubic_a_over_dp, 10, 6),
            opt(r.cubic_pct, 8, 2),
            opt(r.cubic_beta_deg, 8, 3),
            r.ly_contact_beta_deg,
            opt(
                r.toroidal_contact_beta_deg
                    .map(|b| b - r.ly_contact_beta_deg),
                8,
                3
            ),
            opt(
                r.cubic_contact_beta_deg.map(|b| b - r.ly_contact_beta_deg),
                8,
                3
            ),
        );
    }
    for model in Model::ALL {
        let _ = writeln!(
            s,
            "\n{} against Laplace-Young, stable branch with a/dp >= {DEM_MIN_GAP_RATIO} \
             (largest deviation, signed; gap in dp, angle in deg, V and F in %)\n",
            model.name()
        );
        let _ = writeln!(
            s,
            "{:>7} {:>4} | {:>10} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>9} | {:>8} {:>8} {:>8}",
            "F_pK",
            "rows",
            "eqbeta da",
            "V %",
            "F %",
            "eqgap db",
            "V %",
            "F %",
            "no bridge",
            "a=0 db",
            "a=0 F %",
            "rupt %"
        );
        for p in c.pressures.iter().filter(|p| p.model == model) {
            let _ = writeln!(
                s,
                "{:>7} {:>4} | {} {} {} | {} {} {} {:>9} | {} {} {}",
                p.f_pk,
                p.rows,
                opt(p.angle_gap_diff, 10, 6),
                opt(p.angle_volume_pct, 8, 2),
                opt(p.angle_force_pct, 8, 2),
                opt(p.gap_beta_diff_deg, 8, 3),
                opt(p.gap_volume_pct, 8, 2),
                opt(p.gap_force_pct, 8, 2),
                p.gap_no_bridge,
                opt(p.contact_beta_diff_deg, 8, 3),
                opt(p.contact_force_pct, 8, 2),
                opt(p.rupture_pct, 8, 2),
            );
        }
    }
    let _ = writeln!(
        s,
        "\nToroid: gorge force x (1 - eps^2) / Laplace-Young force - 1, eps = R1 (1 - sin beta) / R2, \
         max over all rows: {:.2e} (an identity: the error of the toroid's force at equal filling angle \
         is eps^2 / (1 - eps^2))",
        c.toroidal_contact_line_identity_max_rel
    );
    let _ = writeln!(
        s,
        "\nOver branches (all pressures; largest deviation, signed)\n"
    );
    let _ = writeln!(
        s,
        "{:<9} {:<22} {:>5} | {:>10} {:>9} {:>9} | {:>8} {:>9} {:>9} {:>9}",
        "model", "branch", "rows", "eqbeta da", "V %", "F %", "eqgap db", "V %", "F %", "no bridge"
    );
    for b in &c.branches {
        let _ = writeln!(
            s,
            "{:<9} {:<22} {:>5} | {} {} {} | {} {} {} {:>9}",
            b.model.name(),
            b.branch,
            b.rows,
            opt(b.angle_gap_diff, 10, 6),
            opt(b.angle_volume_pct, 9, 2),
            opt(b.angle_force_pct, 9, 2),
            opt(b.gap_beta_diff_deg, 8, 3),
            opt(b.gap_volume_pct, 9, 2),
            opt(b.gap_force_pct, 9, 2),
            b.gap_no_bridge,
        );
    }
    s
}

/// Pressures drawn in the isobar and force plots.
const PLOT_F_PK: [f64; 3] = [0.1, 2.0, 16.745];

/// Write the PNG plots into `dir`; returns their paths.
pub fn plots(
    c: &CapillaryComparison,
    ly: &LyReference,
    dir: &Path,
) -> Result<Vec<PathBuf>, CliError> {
    let mut out = Vec::new();
    let pressures: Vec<f64> = ly
        .pressures()
        .into_iter()
        .filter(|f| PLOT_F_PK.contains(f))
        .collect();
    // 1. Isobars a/dp(beta).
    let mut series = Vec::new();
    for &f in &pressures {
        let pts: Vec<(f64, f64)> = ly
            .points
            .iter()
            .filter(|p| p.f_pk == f)
            .map(|p| (p.beta_deg, p.a_over_dp))
            .collect();
        series.push(Series::new(
            format!("Laplace-Young, F_pK = {f}"),
            pts,
            Style::Markers,
        ));
        for model in Model::ALL {
            let pts: Vec<(f64, f64)> = (10..=600)
                .map(|k| k as f64 / 10.0)
                .filter_map(|b| model_at_angle(model, f, b).map(|m| (b, m.a_over_dp)))
                .collect();
            series.push(Series::new(
                format!("{}, F_pK = {f}", model.name()),
                pts,
                Style::Line,
            ));
        }
    }
    let p = dir.join("capillary_isobars.png");
    plot::xy_chart(
        &p,
        "Gap against filling angle at fixed pressure",
        "filling angle beta (deg)",
        "gap a/dp (-)",
        &series,
        false,
    )?;
    out.push(p);
    // 2. Rupture distance against F_pK.
    let r = &c.rupture;
    let series = vec![
        Series::new(
            "Laplace-Young (YADE)",
            r.iter().map(|r| (r.f_pk, r.ly_a_over_dp)).collect(),
            Style::LineMarkers,
        ),
        Series::new(
            "toroidal",
            r.iter()
                .filter_map(|r| r.toroidal_a_over_dp.map(|a| (r.f_pk, a)))
                .collect(),
            Style::LineMarkers,
        ),
        Series::new(
            "cubic (9)-(12)",
            r.iter()
                .filter_map(|r| r.cubic_a_over_dp.map(|a| (r.f_pk, a)))
                .collect(),
            Style::LineMarkers,
        ),
    ];
    let p = dir.join("capillary_rupture.png");
    plot::xy_chart(
        &p,
        "Rupture distance",
        "dimensionless pressure F_pK (-)",
        "rupture distance a/dp (-)",
        &series,
        true,
    )?;
    out.push(p);
    // 3. Force at equal gap on the stable branch.
    let mut series = Vec::new();
    for &f in &pressures {
        let mut pts: Vec<(f64, f64)> = ly
            .points
            .iter()
            .filter(|p| p.f_pk == f && p.stable && in_dem(p.a_over_dp))
            .map(|p| (p.a_over_dp, p.force_over_pi_gamma_dp))
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (lo, hi) = match (pts.first(), pts.last()) {
            (Some(a), Some(b)) => (a.0, b.0),
            _ => continue,
        };
        series.push(Series::new(
            format!("Laplace-Young, F_pK = {f}"),
            pts,
            Style::Markers,
        ));
        for model in Model::ALL {
            let pts: Vec<(f64, f64)> = (0..=200)
                .map(|k| lo + (hi - lo) * k as f64 / 200.0)
                .filter_map(|a| {
                    model_at_gap(model, f, a)
                        .and_then(|m| m.force_over_pi_gamma_dp)
                        .map(|x| (a, x))
                })
                .collect();
            if !pts.is_empty() {
                series.push(Series::new(
                    format!("{}, F_pK = {f}", model.name()),
                    pts,
                    Style::Line,
                ));
            }
        }
    }
    let p = dir.join("capillary_force_equal_gap.png");
    plot::xy_chart(
        &p,
        "Capillary force at equal gap (stable branch)",
        "gap a/dp (-)",
        "F / (pi gamma dp) (-)",
        &series,
        false,
    )?;
    out.push(p);
    // 4. Filling-angle difference at equal gap, every pressure, toroid.
    let mut series = Vec::new();
    for (model, rows) in &c.gap {
        if *model != Model::Toroidal {
            continue;
        }
        for f in ly.pressures() {
            let mut pts: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.f_pk == f && in_dem(r.a_over_dp))
                .filter_map(|r| r.beta_diff_deg.map(|d| (r.a_over_dp, d)))
                .collect();
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            if !pts.is_empty() {
                series.push(Series::new(format!("F_pK = {f}"), pts, Style::LineMarkers));
            }
        }
    }
    let p = dir.join("capillary_filling_angle_diff_equal_gap.png");
    plot::xy_chart(
        &p,
        "Toroidal minus Laplace-Young filling angle at equal gap",
        "gap a/dp (-)",
        "beta_toroidal - beta_LY (deg)",
        &series,
        false,
    )?;
    out.push(p);
    Ok(out)
}
