//! The committed packing results of both codes as typed rows: the
//! per-seed summaries and the force-displacement curves.

use crate::error::CliError;
use crate::reference::csv::{read_csv, CsvTable};
use std::path::Path;

/// One force-displacement curve: crushing step -> (displacement, force, stress).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    pub steps: Vec<u64>,
    pub disp: Vec<f64>,
    pub force: Vec<f64>,
    pub stress: Vec<f64>,
}

/// Read a `packing_force_displacement_*.csv`.
pub fn read_curve(path: &Path) -> Result<Curve, CliError> {
    let t = read_csv(path)?;
    let mut c = Curve {
        steps: Vec::new(),
        disp: Vec::new(),
        force: Vec::new(),
        stress: Vec::new(),
    };
    for r in &t.rows {
        c.steps.push(t.num(r, "crush_step")? as u64);
        c.disp.push(t.num(r, "plate_displacement_m")?);
        c.force.push(t.num(r, "plate_force_n")?);
        c.stress.push(t.num(r, "stress_pa")?);
    }
    if c.steps.is_empty() {
        return Err(CliError::new(format!("{}: no rows", path.display())));
    }
    Ok(c)
}

/// One row of a `packing_strength_*.csv` summary.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    pub name: String,
    pub particles: u64,
    pub bonds: u64,
    pub compressive_strength_pa: f64,
    pub peak_force_n: f64,
    /// Crushing step of the peak (YADE's summary only).
    pub peak_crush_step: Option<u64>,
    pub displacement_at_peak_m: f64,
    pub bonds_broken_at_end: u64,
    pub unload_steps: u64,
    pub crush_steps: u64,
}

fn summary(t: &CsvTable, r: &[String]) -> Result<Summary, CliError> {
    let peak_crush_step = match t.column("peak_crush_step") {
        Ok(_) => Some(t.num(r, "peak_crush_step")? as u64),
        Err(_) => None,
    };
    Ok(Summary {
        name: t.text(r, "name")?.to_string(),
        particles: t.num(r, "particles")? as u64,
        bonds: t.num(r, "bonds")? as u64,
        compressive_strength_pa: t.num(r, "compressive_strength_pa")?,
        peak_force_n: t.num(r, "peak_force_n")?,
        peak_crush_step,
        displacement_at_peak_m: t.num(r, "displacement_at_peak_m")?,
        bonds_broken_at_end: t.num(r, "bonds_broken_at_end")? as u64,
        unload_steps: t.num(r, "unload_steps")? as u64,
        crush_steps: t.num(r, "crush_steps")? as u64,
    })
}

/// Every row of a summary CSV.
pub fn read_summaries(path: &Path) -> Result<Vec<Summary>, CliError> {
    let t = read_csv(path)?;
    t.rows.iter().map(|r| summary(&t, r)).collect()
}

/// One packing (seed) as both codes ran it.
#[derive(Debug, Clone, PartialEq)]
pub struct Seed {
    pub ours: Summary,
    pub yade: Summary,
    pub ours_curve: Curve,
    pub yade_curve: Curve,
}

/// Every seed of YADE's summary, with ours of the same name, from `dir`.
pub fn load_reference(dir: &Path) -> Result<Vec<Seed>, CliError> {
    let ours = read_summaries(&dir.join("packing_strength_hygrobond.csv"))?;
    let yade = read_summaries(&dir.join("packing_strength_yade.csv"))?;
    let mut seeds = Vec::new();
    for y in yade {
        let name = &y.name;
        let Some(o) = ours.iter().find(|o| &o.name == name) else {
            return Err(CliError::new(format!(
                "compare packing: {name} is in packing_strength_yade.csv but not in packing_strength_hygrobond.csv"
            )));
        };
        let curve = |code: &str| {
            read_curve(&dir.join(format!("packing_force_displacement_{code}_{name}.csv")))
        };
        seeds.push(Seed {
            ours_curve: curve("hygrobond")?,
            yade_curve: curve("yade")?,
            ours: o.clone(),
            yade: y,
        });
    }
    if seeds.is_empty() {
        return Err(CliError::new(
            "compare packing: packing_strength_yade.csv has no rows",
        ));
    }
    Ok(seeds)
}
