//! The packing comparison with YADE step by step, up to the first bond
//! break (docs/yade-packing-comparison.md, "Step by step up to the first
//! break"): our engine is run on the committed export
//! ([`packing_replay::crush_export`]) and compared with YADE's committed
//! history of the same crush (`yade-scripts/packing_strength.py`):
//!
//! * `packing_steps_yade_<name>.csv`: the plate force of every crushing
//!   step while every bond is intact;
//! * `packing_steps_bonds_yade_<name>.csv`, `packing_steps_spheres_yade_<name>.csv`:
//!   every bond's normal and shear force and every sphere's position,
//!   velocity and spin after one crushing step before the first break.
//!
//! Before any bond breaks the two codes differ only by the order in which
//! they add forces, about 1e-11 of the force; a wrong formula (a stiffness
//! off by 0.1 %, gravity left out) shows at 1e-3 or more. The strength
//! comparison (`compare_packing`) is the second, looser check.

use super::replay::{crush_export, ReplayRun};
use crate::error::CliError;
use crate::reference::csv::{parse_f64, read_csv, CsvTable};
use serde::Serialize;
use std::path::Path;

// Measured on the three committed seeds (docs/yade-packing-comparison.md,
// "Step by step up to the first break"). The smallest formula error tried,
// the wall contacts' ratcheting correction left out of our shear law (an
// effect of u_n/2r, about 1e-4, on one term), gives 7.3e-4 on the plate
// force, 6.6e-3 on the bond forces, 0.12 on the velocities and 1.7e-5 m
// on the positions (seed 1); each tolerance is far below its figure.

/// Plate force over the first [`ELASTIC_STEPS`] crushing steps, once it
/// has reached [`ELASTIC_FROM_FORCE_N`], relative to the largest YADE force
/// so far. Measured at most 4.4e-11 (seed 3): the two codes differ only by
/// the order in which they add forces. 20 times that leaves room for
/// another build's round-off of the same kind.
pub const ELASTIC_FORCE_RTOL: f64 = 1e-9;

/// The first force of the plate's first contacts is resolved only to the
/// round-off of the overlap, `ulp(z) = 1.4e-17 m` of an overlap
/// `F/k_n`: 3e-10 relative after one step (0.013 N, measured 8.6e-10 at
/// step 1 of seed 3), 4e-12 at 1 N (3.3 um). From 1 N on, the tighter
/// [`ELASTIC_FORCE_RTOL`] applies.
pub const ELASTIC_FROM_FORCE_N: f64 = 1.0;

/// The first crushing steps, in which the round-off difference stays flat
/// (1e-12..3e-11, measured).
pub const ELASTIC_STEPS: usize = 5000;

/// Plate force over every step of the history, up to the first break.
/// Measured at most 1.1e-8 (seed 3, the last step before its first break):
/// the difference grows tenfold in about 1000 steps as the sample nears its
/// first break (contacts slide and open). 100 times that leaves room for
/// another build, whose round-off grows the same way; still 700 times below
/// the error above.
pub const STEP_FORCE_RTOL: f64 = 1e-6;

/// Every bond's normal and shear force after the state step, relative to
/// the largest YADE one. Measured at most 1.7e-7 (seed 2, 400 steps before
/// its first break); 60 times that, 600 times below the error above.
pub const STATE_FORCE_RTOL: f64 = 1e-5;

/// Every sphere's velocity and spin after the state step, relative to the
/// largest YADE one. Measured at most 2.5e-6 (seed 2): the spheres are
/// nearly in equilibrium, so their velocities come from small differences
/// of forces; 40 times that, 1000 times below the error above.
pub const STATE_MOTION_RTOL: f64 = 1e-4;

/// Every sphere's position after the state step (m). Measured at most
/// 5.0e-11 m (seed 2); 100 times that, 3000 times below the error above.
pub const STATE_POSITION_ATOL_M: f64 = 5e-9;

/// The plate displacement (m): both codes advance the plate by `v dt` per
/// step in the same order, so it is bit-identical (measured 0).
pub const DISPLACEMENT_ATOL_M: f64 = 1e-15;

/// Our rerun from the export against our committed curve: the manifest's
/// rerun tolerance of that file. Measured: bit-identical for seeds 1 and
/// 2, 2.1e-14 for seed 3 (a different summation order after the rebuilt
/// neighbour list).
pub const SAME_AS_COMMITTED_RTOL: f64 = 1e-9;

/// Step-by-step agreement of one seed.
#[derive(Debug, Clone, Serialize)]
pub struct SeedSteps {
    pub name: String,
    /// Crushing steps compared (0..steps), every bond intact in both codes.
    pub steps: usize,
    /// Max over the steps of `|F_ours - F_yade| / max_{j<=k} |F_yade(j)|`:
    /// the plate-force difference relative to the largest load so far (the
    /// first contacts of the plate carry tiny forces whose own relative
    /// round-off is large).
    pub max_plate_force_difference: f64,
    pub at_step: u64,
    /// The same over the first [`ELASTIC_STEPS`] steps.
    pub max_plate_force_difference_elastic: f64,
    /// Max pointwise `|F_ours/F_yade - 1|` over the steps with `|F_yade|`
    /// above 1 % of the final force (information).
    pub max_pointwise_plate_force_difference: f64,
    /// Max `|x_ours - x_yade|` of the plate displacement (m).
    pub max_displacement_difference_m: f64,
    /// Max `|F/F_committed - 1|` of this rerun against our committed curve
    /// (`packing_force_displacement_hygrobond_<name>.csv`, every 200th
    /// step, from the checkpoint that wrote the export) over the steps it
    /// shares with the history: the rerun from the export is our run.
    pub max_difference_to_committed_ours: f64,
    /// The crushing step of the state comparison, if YADE wrote one.
    pub state_step: Option<u64>,
    /// Max bond normal / shear force difference over the largest YADE one.
    pub max_bond_normal_force_difference: f64,
    pub max_bond_shear_force_difference: f64,
    /// Max sphere position difference (m) and velocity / spin difference
    /// over the largest YADE one.
    pub max_position_difference_m: f64,
    pub max_velocity_difference: f64,
    pub max_spin_difference: f64,
    pub pass: bool,
}

fn col(t: &CsvTable, r: &[String], c: &str, file: &str) -> Result<f64, CliError> {
    parse_f64(&r[t.column(c)?], &format!("{file}: {c}"))
}

fn max_rel(diffs: impl Iterator<Item = (f64, f64)>) -> f64 {
    let (mut d, mut scale) = (0.0f64, 0.0f64);
    for (dk, sk) in diffs {
        d = d.max(dk);
        scale = scale.max(sk);
    }
    if scale > 0.0 {
        d / scale
    } else {
        d
    }
}

fn vec_diff(a: [f64; 3], b: [f64; 3]) -> (f64, f64) {
    let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    (d, (b[0] * b[0] + b[1] * b[1] + b[2] * b[2]).sqrt())
}

/// Compare one seed: YADE's files in `reference`, the export in
/// `reference/packing_exports/<name>`; `unload_steps` from YADE's summary.
pub fn compare_seed(
    reference: &Path,
    name: &str,
    unload_steps: u64,
) -> Result<SeedSteps, CliError> {
    let export = reference.join("packing_exports").join(name);
    let file = format!("packing_steps_yade_{name}.csv");
    let t = read_csv(&reference.join(&file))?;
    let n = t.rows.len();
    if n == 0 {
        return Err(CliError::new(format!("{file}: no rows")));
    }
    let mut yade_f = Vec::with_capacity(n);
    let mut yade_x = Vec::with_capacity(n);
    for (k, r) in t.rows.iter().enumerate() {
        if col(&t, r, "crush_step", &file)? != k as f64 {
            return Err(CliError::new(format!(
                "{file}: row {k} is not crushing step {k}"
            )));
        }
        yade_f.push(col(&t, r, "plate_force_n", &file)?);
        yade_x.push(col(&t, r, "plate_displacement_m", &file)?);
    }
    let ours = crush_export(&export, n as u64, None)?;
    let nb = ours.bonds.len() as u64;
    if let Some(k) = ours.bonds_intact.iter().position(|&b| b != nb) {
        return Err(CliError::new(format!(
            "{name}: a bond broke in our crush at step {k}, before the end of YADE's intact history ({n} steps)"
        )));
    }
    let (mut max_d, mut at, mut running, mut point, mut dx) =
        (0.0f64, 0u64, 0.0f64, 0.0f64, 0.0f64);
    let f_end = yade_f[n - 1].abs();
    let mut elastic = 0.0f64;
    for k in 0..n {
        let (a, b) = (ours.plate_force_n[k], yade_f[k]);
        running = running.max(b.abs());
        let d = if a == b {
            0.0
        } else {
            (a - b).abs() / running.max(f64::MIN_POSITIVE)
        };
        if k < ELASTIC_STEPS && running >= ELASTIC_FROM_FORCE_N {
            elastic = elastic.max(d);
        }
        if d > max_d {
            max_d = d;
            at = k as u64;
        }
        if b.abs() > 0.01 * f_end {
            point = point.max((a / b - 1.0).abs());
        }
        dx = dx.max((ours.displacement_m[k] - yade_x[k]).abs());
    }
    let committed = same_as_committed(reference, name, &ours.plate_force_n)?;
    let mut s = SeedSteps {
        name: name.to_string(),
        steps: n,
        max_plate_force_difference: max_d,
        at_step: at,
        max_plate_force_difference_elastic: elastic,
        max_pointwise_plate_force_difference: point,
        max_displacement_difference_m: dx,
        max_difference_to_committed_ours: committed,
        state_step: None,
        max_bond_normal_force_difference: f64::NAN,
        max_bond_shear_force_difference: f64::NAN,
        max_position_difference_m: f64::NAN,
        max_velocity_difference: f64::NAN,
        max_spin_difference: f64::NAN,
        pass: false,
    };
    compare_state(reference, name, unload_steps, &export, &mut s)?;
    let state_ok = s.state_step.is_none()
        || (s.max_bond_normal_force_difference <= STATE_FORCE_RTOL
            && s.max_bond_shear_force_difference <= STATE_FORCE_RTOL
            && s.max_position_difference_m <= STATE_POSITION_ATOL_M
            && s.max_velocity_difference <= STATE_MOTION_RTOL
            && s.max_spin_difference <= STATE_MOTION_RTOL);
    s.pass = max_d <= STEP_FORCE_RTOL
        && elastic <= ELASTIC_FORCE_RTOL
        && dx <= DISPLACEMENT_ATOL_M
        && committed <= SAME_AS_COMMITTED_RTOL
        && state_ok;
    Ok(s)
}

fn same_as_committed(reference: &Path, name: &str, force: &[f64]) -> Result<f64, CliError> {
    let file = format!("packing_force_displacement_hygrobond_{name}.csv");
    let t = read_csv(&reference.join(&file))?;
    let mut d = 0.0f64;
    let mut shared = 0;
    for r in &t.rows {
        let k = col(&t, r, "crush_step", &file)? as usize;
        if k < force.len() {
            let f = col(&t, r, "plate_force_n", &file)?;
            shared += 1;
            if force[k] != f {
                d = d.max((force[k] / f - 1.0).abs());
            }
        }
    }
    if shared == 0 {
        return Err(CliError::new(format!("{file}: no row within the history")));
    }
    Ok(d)
}

/// The bond and sphere state after YADE's state step, against ours crushed
/// for exactly as many steps.
fn compare_state(
    reference: &Path,
    name: &str,
    unload_steps: u64,
    export: &Path,
    s: &mut SeedSteps,
) -> Result<(), CliError> {
    let bf = format!("packing_steps_bonds_yade_{name}.csv");
    let sf = format!("packing_steps_spheres_yade_{name}.csv");
    if !reference.join(&bf).is_file() {
        return Ok(()); // YADE's history ended before the state step
    }
    let bt = read_csv(&reference.join(&bf))?;
    let st = read_csv(&reference.join(&sf))?;
    let Some(first) = bt.rows.first() else {
        return Err(CliError::new(format!("{bf}: no rows")));
    };
    let step = col(&bt, first, "crush_step", &bf)? as u64;
    let ours: ReplayRun = crush_export(export, step + 1, Some(unload_steps))?;
    let mut by_pair = std::collections::HashMap::new();
    for b in &ours.bonds {
        let flip = if b.i < b.j { 1.0 } else { -1.0 };
        let f = b.shear_force * flip; // on the higher index, as YADE's id2
        by_pair.insert(
            (b.i.min(b.j), b.i.max(b.j)),
            (b.normal_force, [f.x, f.y, f.z]),
        );
    }
    let (mut normal, mut shear) = (Vec::new(), Vec::new());
    for r in &bt.rows {
        let key = (
            col(&bt, r, "id1", &bf)? as u32,
            col(&bt, r, "id2", &bf)? as u32,
        );
        let Some(&(fn_o, fs_o)) = by_pair.get(&key) else {
            return Err(CliError::new(format!(
                "{bf}: bond {key:?} is not one of ours"
            )));
        };
        let fn_y = col(&bt, r, "normal_force_n", &bf)?;
        normal.push(((fn_o - fn_y).abs(), fn_y.abs()));
        let fs_y = [
            col(&bt, r, "shear_force_x_n", &bf)?,
            col(&bt, r, "shear_force_y_n", &bf)?,
            col(&bt, r, "shear_force_z_n", &bf)?,
        ];
        shear.push(vec_diff(fs_o, fs_y));
    }
    if normal.len() != by_pair.len() {
        return Err(CliError::new(format!(
            "{bf}: {} bonds, ours {}",
            normal.len(),
            by_pair.len()
        )));
    }
    let (mut dpos, mut vel, mut spin) = (0.0f64, Vec::new(), Vec::new());
    for r in &st.rows {
        let i = col(&st, r, "id", &sf)? as usize;
        let y = |c: [&str; 3]| -> Result<[f64; 3], CliError> {
            Ok([
                col(&st, r, c[0], &sf)?,
                col(&st, r, c[1], &sf)?,
                col(&st, r, c[2], &sf)?,
            ])
        };
        let o = |v: hygrobond_dem::Vec3| [v.x, v.y, v.z];
        dpos = dpos.max(vec_diff(o(ours.pos[i]), y(["x_m", "y_m", "z_m"])?).0);
        vel.push(vec_diff(o(ours.vel[i]), y(["vx_m_s", "vy_m_s", "vz_m_s"])?));
        spin.push(vec_diff(
            o(ours.omega[i]),
            y(["wx_rad_s", "wy_rad_s", "wz_rad_s"])?,
        ));
    }
    s.state_step = Some(step);
    s.max_bond_normal_force_difference = max_rel(normal.into_iter());
    s.max_bond_shear_force_difference = max_rel(shear.into_iter());
    s.max_position_difference_m = dpos;
    s.max_velocity_difference = max_rel(vel.into_iter());
    s.max_spin_difference = max_rel(spin.into_iter());
    Ok(())
}

/// Every seed of YADE's summary (`packing_strength_yade.csv`) that has a
/// step history.
pub fn analyse(reference: &Path) -> Result<Vec<SeedSteps>, CliError> {
    let file = "packing_strength_yade.csv";
    let t = read_csv(&reference.join(file))?;
    let mut out = Vec::new();
    for r in &t.rows {
        let name = &r[t.column("name")?];
        if !reference
            .join(format!("packing_steps_yade_{name}.csv"))
            .is_file()
        {
            return Err(CliError::new(format!(
                "{name}: reference-data/packing_steps_yade_{name}.csv is missing"
            )));
        }
        let unload = col(&t, r, "unload_steps", file)? as u64;
        out.push(compare_seed(reference, name, unload)?);
    }
    Ok(out)
}

/// The table that `hygrobond compare packing` prints.
pub fn render(seeds: &[SeedSteps]) -> String {
    let mut s = String::from(
        "\nStep by step up to the first bond break (our engine rerun on the committed export):\n",
    );
    s.push_str(&format!(
        "{:>7} {:>6} {:>11} {:>11} {:>6} {:>11} {:>10} {:>7} {:>11} {:>11} {:>10} {:>11} {:>11} {:>4}\n",
        "seed",
        "steps",
        "F <5000",
        "plate force",
        "at",
        "pointwise",
        "vs ours",
        "state",
        "bond Fn",
        "bond Fs",
        "pos (m)",
        "velocity",
        "spin",
        ""
    ));
    let e = |x: f64| {
        if x.is_nan() {
            "-".to_string()
        } else {
            format!("{x:.1e}")
        }
    };
    for r in seeds {
        s.push_str(&format!(
            "{:>7} {:>6} {:>11} {:>11} {:>6} {:>11} {:>10} {:>7} {:>11} {:>11} {:>10} {:>11} {:>11} {:>4}\n",
            r.name,
            r.steps,
            e(r.max_plate_force_difference_elastic),
            e(r.max_plate_force_difference),
            r.at_step,
            e(r.max_pointwise_plate_force_difference),
            e(r.max_difference_to_committed_ours),
            r.state_step
                .map(|k| k.to_string())
                .unwrap_or_else(|| "-".into()),
            e(r.max_bond_normal_force_difference),
            e(r.max_bond_shear_force_difference),
            e(r.max_position_difference_m),
            e(r.max_velocity_difference),
            e(r.max_spin_difference),
            if r.pass { "ok" } else { "FAIL" }
        ));
    }
    s.push_str(&format!(
        "plate force: max over the steps of |ours - YADE| / (largest YADE force so far), tolerance {STEP_FORCE_RTOL:e}; \
         F <5000: the same over the first {ELASTIC_STEPS} steps from {ELASTIC_FROM_FORCE_N} N on, tolerance {ELASTIC_FORCE_RTOL:e}; pointwise: |ours/YADE - 1| \
         where YADE's force is above 1 % of its last; vs ours: this rerun against our committed curve (tolerance \
         {SAME_AS_COMMITTED_RTOL:e}); state: every bond and sphere after that crushing step: forces (tolerance \
         {STATE_FORCE_RTOL:e}), positions ({STATE_POSITION_ATOL_M:e} m), velocities and spins ({STATE_MOTION_RTOL:e}), \
         relative to the largest YADE value\n"
    ));
    s
}
