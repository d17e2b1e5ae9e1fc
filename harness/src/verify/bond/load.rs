//! The two-sphere YADE references as typed cases.

use crate::error::CliError;
use crate::reference::csv::{read_csv, CsvTable};
use hygrobond_dem::Vec3;
use std::path::Path;

/// One recorded YADE step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YadeRow {
    pub step: u64,
    pub pos2: Vec3,
    pub vel2: Vec3,
    pub angvel2: Vec3,
    pub real: bool,
    pub bonded: bool,
    pub penetration: f64,
    pub unp: f64,
    /// `Fn`, compression positive.
    pub normal_force: f64,
    pub shear_force: Vec3,
    pub normal: Vec3,
    pub force2: Vec3,
    pub torque2: Vec3,
}

/// One YADE case: its summary and its rows.
#[derive(Debug, Clone)]
pub struct YadeCase {
    pub name: String,
    pub description: String,
    pub dt: f64,
    pub n_steps: u64,
    pub radius1: f64,
    pub radius2: f64,
    pub density: f64,
    pub young: f64,
    pub fragile: bool,
    pub moments: bool,
    pub initial_unp: f64,
    /// The interaction values YADE used (derived from the materials where
    /// the summary has none, i.e. the bond did not survive its first step).
    pub kn: f64,
    pub ks: f64,
    pub normal_adhesion: f64,
    pub shear_adhesion: f64,
    pub tan_phi: f64,
    /// First step without a bond; `None`: never broke.
    pub break_step: Option<u64>,
    pub break_mode: String,
    pub rows: Vec<YadeRow>,
}

fn vec3(t: &CsvTable, row: &[String], prefix: &str, suffix: &str) -> Result<Vec3, CliError> {
    Ok(Vec3::new(
        t.num(row, &format!("{prefix}x{suffix}"))?,
        t.num(row, &format!("{prefix}y{suffix}"))?,
        t.num(row, &format!("{prefix}z{suffix}"))?,
    ))
}

/// YADE's `2 a b / (a + b)` of two springs (`Ip2_CohFrictMat_CohFrictMat_CohFrictPhys`).
pub fn series(a: f64, b: f64) -> f64 {
    2.0 * a * b / (a + b)
}

/// Read both two-sphere CSVs from `dir`.
pub fn load_reference(dir: &Path) -> Result<Vec<YadeCase>, CliError> {
    let sname = "cohesive_two_sphere_summary.csv";
    let s = read_csv(&dir.join(sname))?;
    let rname = "cohesive_two_sphere.csv";
    let r = read_csv(&dir.join(rname))?;
    let mut cases = Vec::new();
    for row in &s.rows {
        let name = s.text(row, "case")?.to_string();
        let (r1, r2) = (s.num(row, "radius1_m")?, s.num(row, "radius2_m")?);
        let young = s.num(row, "young_pa")?;
        let poisson = s.num(row, "poisson")?;
        let rmin = r1.min(r2);
        let kn = s
            .opt_num(row, "kn_n_m")?
            .unwrap_or(series(young * r1, young * r2));
        let ks = s
            .opt_num(row, "ks_n_m")?
            .unwrap_or(series(young * r1 * poisson, young * r2 * poisson));
        let na = s
            .opt_num(row, "normal_adhesion_n")?
            .unwrap_or(s.num(row, "normal_cohesion_pa")? * rmin * rmin);
        let sa = s
            .opt_num(row, "shear_adhesion_n")?
            .unwrap_or(s.num(row, "shear_cohesion_pa")? * rmin * rmin);
        let tan_phi = s
            .opt_num(row, "tan_friction_angle")?
            .unwrap_or(s.num(row, "friction_angle_rad")?.tan());
        let bs = s.num(row, "break_step")?;
        let mut rows = Vec::new();
        for rr in r
            .rows
            .iter()
            .filter(|x| r.text(x, "case").ok() == Some(name.as_str()))
        {
            rows.push(YadeRow {
                step: r.num(rr, "step")? as u64,
                pos2: vec3(&r, rr, "pos2_", "_m")?,
                vel2: vec3(&r, rr, "vel2_", "_m_s")?,
                angvel2: vec3(&r, rr, "angvel2_", "_rad_s")?,
                real: r.num(rr, "interaction_real")? == 1.0,
                bonded: r.num(rr, "bonded")? == 1.0,
                penetration: r.num(rr, "penetration_depth_m")?,
                unp: r.num(rr, "unp_m")?,
                normal_force: r.num(rr, "normal_force_n")?,
                shear_force: vec3(&r, rr, "shear_force_", "_n")?,
                normal: vec3(&r, rr, "normal_", "")?,
                force2: vec3(&r, rr, "force2_", "_n")?,
                torque2: vec3(&r, rr, "torque2_", "_nm")?,
            });
        }
        rows.sort_by_key(|x| x.step);
        if rows.first().map(|x| x.step) != Some(0) {
            return Err(CliError::new(format!("{rname}: case {name} has no step 0")));
        }
        cases.push(YadeCase {
            description: s.text(row, "description")?.to_string(),
            dt: s.num(row, "dt_s")?,
            n_steps: s.num(row, "n_steps")? as u64,
            radius1: r1,
            radius2: r2,
            density: s.num(row, "density_kg_m3")?,
            young,
            fragile: s.num(row, "fragile")? == 1.0,
            moments: s.num(row, "moment_rotation_law")? == 1.0,
            initial_unp: s.num(row, "initial_unp_m")?,
            kn,
            ks,
            normal_adhesion: na,
            shear_adhesion: sa,
            tan_phi,
            // 0 = broken inside the creation step, -1 = never.
            break_step: if bs < 0.0 { None } else { Some(bs as u64) },
            break_mode: s.text(row, "break_mode")?.to_string(),
            rows,
            name,
        });
    }
    if cases.is_empty() {
        return Err(CliError::new(format!("{sname}: no cases")));
    }
    Ok(cases)
}
