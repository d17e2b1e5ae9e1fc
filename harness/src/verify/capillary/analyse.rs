//! The comparison of both models with the Laplace-Young references: pure
//! functions of the loaded rows, returning typed results.

use super::load::LyReference;
use super::model::{
    ly_contact_line_force, model_at_angle, model_at_gap, model_rupture, toroid_epsilon, Model,
};
use hygrobond_kernel::capillary;
use serde::Serialize;

/// The DEM's range of gaps: `a/dp >= DEM_MIN_GAP_RATIO` (see the module doc of `verify::capillary`).
pub const DEM_MIN_GAP_RATIO: f64 = -0.01;
fn pct(model: f64, reference: f64) -> f64 {
    100.0 * (model / reference - 1.0)
}

/// One row of the equal-filling-angle comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AngleRow {
    pub f_pk: f64,
    pub beta_deg: f64,
    pub stable: bool,
    pub ly_a_over_dp: f64,
    pub model_a_over_dp: Option<f64>,
    /// `a_model - a_LY` (in `dp`).
    pub gap_diff: Option<f64>,
    /// `100 (V_model / V_LY - 1)`.
    pub volume_pct: Option<f64>,
    /// `100 (F_model / F_LY - 1)`.
    pub force_pct: Option<f64>,
    /// [`toroid_epsilon`] of the model's bridge.
    pub epsilon: Option<f64>,
}

/// One row of the equal-gap comparison (stable Laplace-Young rows only).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct GapRow {
    pub f_pk: f64,
    pub a_over_dp: f64,
    pub ly_beta_deg: f64,
    /// `None`: no bridge in the model at this gap.
    pub model_beta_deg: Option<f64>,
    /// `beta_model - beta_LY` (deg).
    pub beta_diff_deg: Option<f64>,
    pub volume_pct: Option<f64>,
    pub force_pct: Option<f64>,
}

/// Equal filling angle.
pub fn angle_rows(model: Model, ly: &LyReference) -> Vec<AngleRow> {
    ly.points
        .iter()
        .map(|p| {
            let m = model_at_angle(model, p.f_pk, p.beta_deg);
            AngleRow {
                f_pk: p.f_pk,
                beta_deg: p.beta_deg,
                stable: p.stable,
                ly_a_over_dp: p.a_over_dp,
                model_a_over_dp: m.map(|m| m.a_over_dp),
                gap_diff: m.map(|m| m.a_over_dp - p.a_over_dp),
                volume_pct: m
                    .and_then(|m| m.volume_over_dp3)
                    .map(|v| pct(v, p.volume_over_dp3)),
                force_pct: m
                    .and_then(|m| m.force_over_pi_gamma_dp)
                    .map(|f| pct(f, p.force_over_pi_gamma_dp)),
                epsilon: m.and_then(|m| {
                    let beta = m.beta_deg.to_radians();
                    capillary::radii(beta, m.a_over_dp, 0.0)
                        .ok()
                        .map(|r| toroid_epsilon(r, beta))
                }),
            }
        })
        .collect()
}

/// Equal gap, on the stable Laplace-Young rows.
pub fn gap_rows(model: Model, ly: &LyReference) -> Vec<GapRow> {
    ly.points
        .iter()
        .filter(|p| p.stable)
        .map(|p| {
            let m = model_at_gap(model, p.f_pk, p.a_over_dp);
            GapRow {
                f_pk: p.f_pk,
                a_over_dp: p.a_over_dp,
                ly_beta_deg: p.beta_deg,
                model_beta_deg: m.map(|m| m.beta_deg),
                beta_diff_deg: m.map(|m| m.beta_deg - p.beta_deg),
                volume_pct: m
                    .and_then(|m| m.volume_over_dp3)
                    .map(|v| pct(v, p.volume_over_dp3)),
                force_pct: m
                    .and_then(|m| m.force_over_pi_gamma_dp)
                    .map(|f| pct(f, p.force_over_pi_gamma_dp)),
            }
        })
        .collect()
}

/// The rupture and contact comparison of one pressure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RuptureRow {
    pub f_pk: f64,
    pub ly_a_over_dp: f64,
    pub ly_beta_deg: f64,
    pub toroidal_a_over_dp: Option<f64>,
    pub toroidal_beta_deg: Option<f64>,
    /// `100 (a_rupture,toroidal / a_rupture,LY - 1)`.
    pub toroidal_pct: Option<f64>,
    pub cubic_a_over_dp: Option<f64>,
    pub cubic_beta_deg: Option<f64>,
    pub cubic_pct: Option<f64>,
    /// Filling angle at `a = 0` (deg).
    pub ly_contact_beta_deg: f64,
    pub toroidal_contact_beta_deg: Option<f64>,
    pub cubic_contact_beta_deg: Option<f64>,
    /// Force `F/(pi gamma dp)` at `a = 0`: Laplace-Young's from YADE's
    /// contact-line formula at its contact filling angle (see
    /// [`ly_contact_line_force`]), the models' (%) at theirs.
    pub ly_contact_force: f64,
    pub toroidal_contact_force_pct: Option<f64>,
    pub cubic_contact_force_pct: Option<f64>,
}

pub fn rupture_rows(ly: &LyReference) -> Vec<RuptureRow> {
    ly.ruptures
        .iter()
        .map(|r| {
            let t = model_rupture(Model::Toroidal, r.f_pk);
            let c = model_rupture(Model::Cubic, r.f_pk);
            let contact = |m| model_at_gap(m, r.f_pk, 0.0);
            let ly_force = ly_contact_line_force(r.f_pk, r.beta_at_contact_deg.to_radians());
            let force_pct = |m| {
                contact(m)
                    .and_then(|b| b.force_over_pi_gamma_dp)
                    .map(|f| pct(f, ly_force))
            };
            RuptureRow {
                f_pk: r.f_pk,
                ly_a_over_dp: r.a_over_dp,
                ly_beta_deg: r.beta_deg,
                toroidal_a_over_dp: t.map(|t| t.0),
                toroidal_beta_deg: t.map(|t| t.1),
                toroidal_pct: t.map(|t| pct(t.0, r.a_over_dp)),
                cubic_a_over_dp: c.map(|c| c.0),
                cubic_beta_deg: c.map(|c| c.1),
                cubic_pct: c.map(|c| pct(c.0, r.a_over_dp)),
                ly_contact_beta_deg: r.beta_at_contact_deg,
                toroidal_contact_beta_deg: contact(Model::Toroidal).map(|b| b.beta_deg),
                cubic_contact_beta_deg: contact(Model::Cubic).map(|b| b.beta_deg),
                ly_contact_force: ly_force,
                toroidal_contact_force_pct: force_pct(Model::Toroidal),
                cubic_contact_force_pct: force_pct(Model::Cubic),
            }
        })
        .collect()
}

/// The signed value of largest magnitude (`None` if there is none).
fn worst(values: impl Iterator<Item = Option<f64>>) -> Option<f64> {
    values
        .flatten()
        .fold(None, |acc: Option<f64>, x| match acc {
            Some(a) if a.abs() >= x.abs() => Some(a),
            _ => Some(x),
        })
}

/// Deviation maxima of one model at one pressure (signed: the value with
/// the largest magnitude), over the stable branch with `a/dp >= -0.01`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct PressureSummary {
    pub f_pk: f64,
    pub model: Model,
    /// Stable Laplace-Young rows with `a/dp >= -0.01`.
    pub rows: usize,
    /// Equal filling angle: gap difference (dp), volume and force (%).
    pub angle_gap_diff: Option<f64>,
    pub angle_volume_pct: Option<f64>,
    pub angle_force_pct: Option<f64>,
    /// Equal gap: filling-angle difference (deg), volume and force (%).
    pub gap_beta_diff_deg: Option<f64>,
    pub gap_volume_pct: Option<f64>,
    pub gap_force_pct: Option<f64>,
    /// Force at contact `a = 0` (%), see [`RuptureRow`].
    pub contact_force_pct: Option<f64>,
    /// Stable Laplace-Young rows (`a >= -0.01 dp`) at which the model has no bridge.
    pub gap_no_bridge: usize,
    /// Rupture distance (%).
    pub rupture_pct: Option<f64>,
    /// Filling angle at contact, model minus Laplace-Young (deg).
    pub contact_beta_diff_deg: Option<f64>,
}

/// Maxima over a whole branch.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BranchSummary {
    pub model: Model,
    pub branch: &'static str,
    pub rows: usize,
    pub angle_gap_diff: Option<f64>,
    pub angle_volume_pct: Option<f64>,
    pub angle_force_pct: Option<f64>,
    pub gap_beta_diff_deg: Option<f64>,
    pub gap_volume_pct: Option<f64>,
    pub gap_force_pct: Option<f64>,
    pub gap_no_bridge: usize,
}

/// The whole comparison.
#[derive(Debug, Clone, Serialize)]
pub struct CapillaryComparison {
    pub pressures: Vec<PressureSummary>,
    pub branches: Vec<BranchSummary>,
    pub rupture: Vec<RuptureRow>,
    /// Largest `|F_gorge (1 - eps^2) / F_LY - 1|` of the toroid at equal
    /// filling angle over all rows: the identity of [`toroid_epsilon`]
    /// (round-off and the 12 digits of the CSV only).
    pub toroidal_contact_line_identity_max_rel: f64,
    /// Largest `|rupture %|` per model, signed.
    pub max_rupture_pct_toroidal: Option<f64>,
    pub max_rupture_pct_cubic: Option<f64>,
    /// The comparisons row by row (not in the JSON output).
    #[serde(skip)]
    pub angle: Vec<(Model, Vec<AngleRow>)>,
    #[serde(skip)]
    pub gap: Vec<(Model, Vec<GapRow>)>,
}

/// Within the DEM's range of gaps, `a/dp >= DEM_MIN_GAP_RATIO`.
pub fn in_dem(a: f64) -> bool {
    a >= DEM_MIN_GAP_RATIO
}

/// Compare both models with the Laplace-Young references.
pub fn analyse(ly: &LyReference) -> CapillaryComparison {
    let rupture = rupture_rows(ly);
    let mut pressures = Vec::new();
    let mut branches = Vec::new();
    let mut angle_all = Vec::new();
    let mut gap_all = Vec::new();
    for model in Model::ALL {
        let angle = angle_rows(model, ly);
        let gap = gap_rows(model, ly);
        for f in ly.pressures() {
            let a: Vec<&AngleRow> = angle
                .iter()
                .filter(|r| r.f_pk == f && r.stable && in_dem(r.ly_a_over_dp))
                .collect();
            let g: Vec<&GapRow> = gap
                .iter()
                .filter(|r| r.f_pk == f && in_dem(r.a_over_dp))
                .collect();
            let rr = rupture.iter().find(|r| r.f_pk == f);
            let (rup_pct, contact, contact_force) = match (model, rr) {
                (Model::Toroidal, Some(r)) => (
                    r.toroidal_pct,
                    r.toroidal_contact_beta_deg
                        .map(|b| b - r.ly_contact_beta_deg),
                    r.toroidal_contact_force_pct,
                ),
                (Model::Cubic, Some(r)) => (
                    r.cubic_pct,
                    r.cubic_contact_beta_deg.map(|b| b - r.ly_contact_beta_deg),
                    r.cubic_contact_force_pct,
                ),
                _ => (None, None, None),
            };
            pressures.push(PressureSummary {
                f_pk: f,
                model,
                rows: a.len(),
                angle_gap_diff: worst(a.iter().map(|r| r.gap_diff)),
                angle_volume_pct: worst(a.iter().map(|r| r.volume_pct)),
                angle_force_pct: worst(a.iter().map(|r| r.force_pct)),
                gap_beta_diff_deg: worst(g.iter().map(|r| r.beta_diff_deg)),
                gap_volume_pct: worst(g.iter().map(|r| r.volume_pct)),
                gap_force_pct: worst(g.iter().map(|r| r.force_pct)),
                contact_force_pct: contact_force,
                gap_no_bridge: g.iter().filter(|r| r.model_beta_deg.is_none()).count(),
                rupture_pct: rup_pct,
                contact_beta_diff_deg: contact,
            });
        }
        type Sel = fn(bool, f64) -> bool;
        let sets: [(&'static str, Sel); 3] = [
            ("stable, a/dp >= -0.01", |s, a| s && a >= DEM_MIN_GAP_RATIO),
            ("stable, all", |s, _| s),
            ("unstable", |s, _| !s),
        ];
        for (name, sel) in sets {
            let a: Vec<&AngleRow> = angle
                .iter()
                .filter(|r| sel(r.stable, r.ly_a_over_dp))
                .collect();
            let g: Vec<&GapRow> = gap.iter().filter(|r| sel(true, r.a_over_dp)).collect();
            let unstable = name == "unstable";
            branches.push(BranchSummary {
                model,
                branch: name,
                rows: a.len(),
                angle_gap_diff: worst(a.iter().map(|r| r.gap_diff)),
                angle_volume_pct: worst(a.iter().map(|r| r.volume_pct)),
                angle_force_pct: worst(a.iter().map(|r| r.force_pct)),
                gap_beta_diff_deg: if unstable {
                    None
                } else {
                    worst(g.iter().map(|r| r.beta_diff_deg))
                },
                gap_volume_pct: if unstable {
                    None
                } else {
                    worst(g.iter().map(|r| r.volume_pct))
                },
                gap_force_pct: if unstable {
                    None
                } else {
                    worst(g.iter().map(|r| r.force_pct))
                },
                gap_no_bridge: if unstable {
                    0
                } else {
                    g.iter().filter(|r| r.model_beta_deg.is_none()).count()
                },
            });
        }
        angle_all.push((model, angle));
        gap_all.push((model, gap));
    }
    let identity = angle_all
        .iter()
        .filter(|(m, _)| *m == Model::Toroidal)
        .flat_map(|(_, rows)| rows.iter())
        .filter_map(|r| Some((r.force_pct? / 100.0 + 1.0) * (1.0 - r.epsilon?.powi(2)) - 1.0))
        .fold(0.0f64, |m, x| m.max(x.abs()));
    CapillaryComparison {
        toroidal_contact_line_identity_max_rel: identity,
        max_rupture_pct_toroidal: worst(rupture.iter().map(|r| r.toroidal_pct)),
        max_rupture_pct_cubic: worst(rupture.iter().map(|r| r.cubic_pct)),
        pressures,
        branches,
        rupture,
        angle: angle_all,
        gap: gap_all,
    }
}
