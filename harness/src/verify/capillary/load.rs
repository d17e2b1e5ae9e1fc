//! The Laplace-Young references as typed rows.

use crate::error::CliError;
use crate::reference::csv::read_csv;
use serde::Serialize;
use std::path::Path;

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

/// Read both Laplace-Young CSVs from `dir`.
pub fn load_reference(dir: &Path) -> Result<LyReference, CliError> {
    let grid_name = "capillary_laplace_young.csv";
    let grid = read_csv(&dir.join(grid_name))?;
    let mut points = Vec::with_capacity(grid.rows.len());
    for r in &grid.rows {
        points.push(LyPoint {
            f_pk: grid.num(r, "f_pk")?,
            beta_deg: grid.num(r, "beta_deg")?,
            a_over_dp: grid.num(r, "a_over_dp")?,
            volume_over_dp3: grid.num(r, "volume_over_dp3")?,
            force_over_pi_gamma_dp: grid.num(r, "force_over_pi_gamma_dp")?,
            stable: grid.num(r, "stable")? == 1.0,
        });
    }
    let rup_name = "capillary_rupture_laplace_young.csv";
    let rup = read_csv(&dir.join(rup_name))?;
    let mut ruptures = Vec::with_capacity(rup.rows.len());
    for r in &rup.rows {
        ruptures.push(LyRupture {
            f_pk: rup.num(r, "f_pk")?,
            a_over_dp: rup.num(r, "rupture_a_over_dp")?,
            beta_deg: rup.num(r, "rupture_beta_deg")?,
            beta_at_contact_deg: rup.num(r, "beta_at_contact_deg")?,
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
