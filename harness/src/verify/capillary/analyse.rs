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
//! and over the unstable branch (equal filling angle only).

use crate::error::CliError;
use crate::reference::csv::{parse_f64, read_csv, CsvTable};
use crate::reference::reference_dir;
use crate::report::plot::{self, Series, Style};
use hygrobond_kernel::{capillary, cubic, toroidal, Validity};
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The DEM's range of gaps: `a/dp >= DEM_MIN_GAP_RATIO` (see the module doc).
pub const DEM_MIN_GAP_RATIO: f64 = -0.01;

/// One Laplace-Young row.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LyPoint {
    pub f_pk: f64,
    pub beta_deg: f64,
    pub a_over_dp: f64,
    pub volume_over_dp3: f64,
    pub force_over_pi_gamma_dp: f64,
    pub stable: bool,
}

/// The Laplace-Young rupture distance and contact filling angle of one pressure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct LyRupture {
    pub f_pk: f64,
    pub a_over_dp: f64,
    pub beta_deg: f64,
    pub beta_at_contact_deg: f64,
}

/// The committed Laplace-Young references.
#[derive(Debug, Clone)]
pub struct LyReference {
    pub points: Vec<LyPoint>,
    pub ruptures: Vec<LyRupture>,
}

impl LyReference {
    /// The pressures, ascending.
    pub fn pressures(&self) -> Vec<f64> {
        let mut f: Vec<f64> = self.ruptures.iter().map(|r| r.f_pk).collect();
        f.sort_by(f64::total_cmp);
        f.dedup();
        f
    }
}

fn field(t: &CsvTable, row: &[String], col: &str, file: &str) -> Result<f64, CliError> {
    let k = t
        .column(col)
        .map_err(|e| CliError::new(format!("{file}: {e}")))?;
    parse_f64(&row[k], &format!("{file} column {col}"))
}

/// Read both Laplace-Young CSVs from `dir`.
pub fn load_reference(dir: &Path) -> Result<LyReference, CliError> {
    let grid_name = "capillary_laplace_young.csv";
    let grid = read_csv(&dir.join(grid_name))?;
    let mut points = Vec::with_capacity(grid.rows.len());
    for r in &grid.rows {
        points.push(LyPoint {
            f_pk: field(&grid, r, "f_pk", grid_name)?,
            beta_deg: field(&grid, r, "beta_deg", grid_name)?,
            a_over_dp: field(&grid, r, "a_over_dp", grid_name)?,
            volume_over_dp3: field(&grid, r, "volume_over_dp3", grid_name)?,
            force_over_pi_gamma_dp: field(&grid, r, "force_over_pi_gamma_dp", grid_name)?,
            stable: field(&grid, r, "stable", grid_name)? == 1.0,
        });
    }
    let rup_name = "capillary_rupture_laplace_young.csv";
    let rup = read_csv(&dir.join(rup_name))?;
    let mut ruptures = Vec::with_capacity(rup.rows.len());
    for r in &rup.rows {
        ruptures.push(LyRupture {
            f_pk: field(&rup, r, "f_pk", rup_name)?,
            a_over_dp: field(&rup, r, "rupture_a_over_dp", rup_name)?,
            beta_deg: field(&rup, r, "rupture_beta_deg", rup_name)?,
            beta_at_contact_deg: field(&rup, r, "beta_at_contact_deg", rup_name)?,
        });
    }
    if points.is_empty() || ruptures.is_empty() {
        return Err(CliError::new(format!(
            "{}: the Laplace-Young references are empty",
            dir.display()
        )));
    }
    Ok(LyReference { points, ruptures })
}

/// The two models compared with Laplace-Young.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// The kernel's exact toroid (`toroidal`).
    Toroidal,
    /// The paper's cubic (9)-(12) with the refitted C (`cubic`).
    Cubic,
}

impl Model {
    pub const ALL: [Model; 2] = [Model::Toroidal, Model::Cubic];
    pub fn name(self) -> &'static str {
        match self {
            Model::Toroidal => "toroidal",
            Model::Cubic => "cubic",
        }
    }
}

/// A model's bridge: filling angle, gap, volume and force (`None` where the
/// geometry (6)-(7) has no bridge, e.g. `R2 <= 0`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ModelBridge {
    pub beta_deg: f64,
    pub a_over_dp: f64,
    pub volume_over_dp3: Option<f64>,
    pub force_over_pi_gamma_dp: Option<f64>,
}

fn bridge_at(beta_rad: f64, a: f64) -> ModelBridge {
    let (volume, force) = match capillary::radii(beta_rad, a, 0.0) {
        Ok(r) => (
            toroidal::bridge_volume(beta_rad, a, 0.0).ok(),
            Some(toroidal::gorge_force_over_pi_gamma_dp(r)),
        ),
        Err(_) => (None, None),
    };
    ModelBridge {
        beta_deg: beta_rad.to_degrees(),
        a_over_dp: a,
        volume_over_dp3: volume,
        force_over_pi_gamma_dp: force,
    }
}

/// The model's gap at filling angle `beta_deg` on the isobar `F_pK`, and
/// its bridge there.
pub fn model_at_angle(model: Model, f_pk: f64, beta_deg: f64) -> Option<ModelBridge> {
    let beta = beta_deg.to_radians();
    let a = match model {
        Model::Toroidal => toroidal::isobar_gap_ratio(f_pk, beta, 0.0).ok()?,
        Model::Cubic => cubic::coefficients(f_pk, Validity::Strict)
            .ok()?
            .value
            .gap_ratio(beta_deg),
    };
    Some(bridge_at(beta, a))
}

/// The model's stable bridge at gap `a/dp`; `None` past its rupture distance
/// (or below the end of the cubic's stable branch).
pub fn model_at_gap(model: Model, f_pk: f64, a: f64) -> Option<ModelBridge> {
    let beta = match model {
        Model::Toroidal => toroidal::filling_angle(f_pk, a, 0.0).ok()??,
        Model::Cubic => {
            cubic::filling_angle(f_pk, a, 0.0, Validity::Strict)
                .ok()?
                .value
                .filling_angle_rad?
        }
    };
    Some(bridge_at(beta, a))
}

/// The model's rupture distance `a/dp` and its filling angle (deg).
pub fn model_rupture(model: Model, f_pk: f64) -> Option<(f64, f64)> {
    match model {
        Model::Toroidal => {
            let r = toroidal::rupture(f_pk, 0.0).ok()?;
            Some((r.gap_ratio, r.filling_angle_rad.to_degrees()))
        }
        Model::Cubic => {
            let k = cubic::coefficients(f_pk, Validity::Strict).ok()?.value;
            let (beta_max, _) = k.stable_branch_deg()?;
            Some((k.gap_ratio(beta_max), beta_max))
        }
    }
}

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

/// The exact capillary force of a Laplace-Young bridge with filling angle
/// `beta` (contact angle 0) at pressure `F_pK`, over `pi gamma dp`: surface
/// tension on the contact line plus suction on its disc,
/// `sin^2(beta) + (F_pK/4) sin^2(beta)`. This is YADE's `cstC`
/// (`sin d1 sin(d1 + theta) + uStar/2 sin^2 d1` with `uStar = F_pK/2`), the
/// force column of the reference; it depends on the contact line only.
pub fn ly_contact_line_force(f_pk: f64, beta_rad: f64) -> f64 {
    let s = beta_rad.sin();
    s * s * (1.0 + 0.25 * f_pk)
}

/// `eps = R1 (1 - sin beta) / R2`: the relative change of the azimuthal
/// radius across the toroidal meniscus, from the neck (`R2`) to the contact
/// line (`dp/2 sin beta = R2 + R1 (1 - sin beta)`), for contact angle 0.
/// The toroid's gorge force is the exact (contact-line) force times
/// `1/(1 - eps^2)`: with `u = 1 - sin beta`, the contact-line force of the
/// toroid is `2 rho_c sin beta + rho_c^2 F_pK` with `rho_c = R2 + R1 u`,
/// which reduces to the gorge force `R2 (R1 + R2)/R1` minus
/// `R1 u^2 (R1 + R2)/R2` (all over `dp`).
pub fn toroid_epsilon(radii: capillary::Radii, beta_rad: f64) -> f64 {
    radii.r1 * (1.0 - beta_rad.sin()) / radii.r2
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

fn in_dem(a: f64) -> bool {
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

fn opt(x: Option<f64>, width: usize, prec: usize) -> String {
    match x {
        Some(v) => format!("{v:>width$.prec$}"),
        None => format!("{:>width$}", "-"),
    }
}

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
    let ly = load_reference(&reference_dir()?)?;
    let c = analyse(&ly);
    let dir = opts
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/compare-capillary"));
    let files = plots(&c, &ly, &dir)?;
    let mut v = serde_json::to_value(&c).map_err(|e| CliError::new(e.to_string()))?;
    v["dem_min_gap_ratio"] = serde_json::json!(DEM_MIN_GAP_RATIO);
    v["plots"] = serde_json::json!(files);
    if opts.json {
        println!("{v}");
    } else {
        print!("{}", render(&c));
        println!("\nplots:");
        for f in &files {
            println!("  {}", f.display());
        }
    }
    Ok(v)
}
