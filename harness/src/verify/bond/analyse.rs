//! `hygrobond compare bond`: our two-sphere bond against YADE's
//! (`reference-data/cohesive_two_sphere.csv` and `_summary.csv`, written by
//! `yade-scripts/cohesive_two_sphere.py`; the law is documented in
//! docs/yade-cohesive-law.md).
//!
//! Each YADE case is replayed in our engine ([`World::step`]) with the same
//! spheres, the same time step and the same kinematic loading: sphere 1
//! fixed at the origin, sphere 2 started at the case's step-0 position and
//! given, before every step, the velocity and spin of the CSV row at or
//! before that step (the schedule is piecewise constant and every change is
//! recorded densely). Both spheres are kinematic, so `x += v dt` after the
//! forces, as in YADE's `NewtonIntegrator` for blocked bodies.
//!
//! * **YADE-cohesive bond part** ([`BondLaw::YadeCohesive`], the DEM's
//!   implementation of YADE's law), with YADE's interaction values mapped
//!   onto our parameters: the contact stiffness `kn = E R` from the same
//!   Young's modulus (or from the `kn` YADE used, when the case set it from
//!   Python), `ks/kn`, `tan(phi)` as YADE's friction, and a bond radius with
//!   `pi R_B^2 = R^2` so that `sigma_max A`, `tau_max A` are YADE's
//!   `normalAdhesion = Cn R^2`, `shearAdhesion = Cs R^2`; the bond's normal
//!   reference `unp` is YADE's initial `unp` (0 by default, so a bond made
//!   across a gap starts in tension, as in YADE).
//! * **Parallel bond** (for information only): the Potyondy-Cundall bond of
//!   the paper with `k_N A = kn`, `k_T A = ks` and the same strengths
//!   `sigma_max A`, `tau_max A`, in parallel with the YADE-comparable
//!   contact law. It is a different law (force-free at creation, stiffness
//!   added to the contact's in compression, shear strength without a
//!   friction term, bending stress in the tensile criterion), so its
//!   deviations from YADE measure the difference of the laws.
//!
//! Scope of the comparison of the YADE-cohesive part: every recorded row of
//! fragile cases; for YADE's non-fragile bonds (`fragile = False`, perfectly
//! plastic in tension and in shear), which our part does not implement, the
//! rows before the step in which our fragile part breaks, i.e. before YADE's
//! first plastic step; moments (`momentRotationLaw`) are not part of our
//! bond, so for those cases the torques are not compared (the forces are:
//! YADE's moments act on the kinematic sphere's torque only).

use crate::error::CliError;
use crate::reference::csv::{parse_f64, read_csv, CsvTable};
use crate::reference::reference_dir;
use crate::report::plot::{self, Series, Style};
use hygrobond_dem::bond::{Bond, BondLaw, BondState};
use hygrobond_dem::contact::{ContactModel, NormalLaw, RollingLaw, TangentialLaw};
use hygrobond_dem::material::Material;
use hygrobond_dem::world::{Settings, World};
use hygrobond_dem::Vec3;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// The relative tolerance of the issue: the law is the same, so only
/// rounding may separate the two (see [`FORCE_FLOOR_OF_ADHESION`]).
pub const RTOL: f64 = 1e-6;

/// Forces smaller than this fraction of the normal adhesion are "zero" for
/// the relative deviation (a nominally zero component, e.g. the shear force
/// of a pure pull, carries rounding of the order of 1e-16 of the forces
/// around it, and its relative error means nothing); their absolute
/// deviation is still reported and bounded by `RTOL` times this floor.
pub const FORCE_FLOOR_OF_ADHESION: f64 = 1e-6;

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

fn get(t: &CsvTable, row: &[String], col: &str, file: &str) -> Result<String, CliError> {
    let k = t
        .column(col)
        .map_err(|e| CliError::new(format!("{file}: {e}")))?;
    Ok(row[k].clone())
}

fn num(t: &CsvTable, row: &[String], col: &str, file: &str) -> Result<f64, CliError> {
    parse_f64(&get(t, row, col, file)?, &format!("{file} column {col}"))
}

fn opt_num(t: &CsvTable, row: &[String], col: &str, file: &str) -> Result<Option<f64>, CliError> {
    let s = get(t, row, col, file)?;
    if s.trim().is_empty() {
        Ok(None)
    } else {
        parse_f64(&s, &format!("{file} column {col}")).map(Some)
    }
}

fn vec3(
    t: &CsvTable,
    row: &[String],
    prefix: &str,
    suffix: &str,
    file: &str,
) -> Result<Vec3, CliError> {
    Ok(Vec3::new(
        num(t, row, &format!("{prefix}x{suffix}"), file)?,
        num(t, row, &format!("{prefix}y{suffix}"), file)?,
        num(t, row, &format!("{prefix}z{suffix}"), file)?,
    ))
}

/// YADE's `2 a b / (a + b)` of two springs (`Ip2_CohFrictMat_CohFrictMat_CohFrictPhys`).
fn series(a: f64, b: f64) -> f64 {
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
        let name = get(&s, row, "case", sname)?;
        let (r1, r2) = (
            num(&s, row, "radius1_m", sname)?,
            num(&s, row, "radius2_m", sname)?,
        );
        let young = num(&s, row, "young_pa", sname)?;
        let poisson = num(&s, row, "poisson", sname)?;
        let rmin = r1.min(r2);
        let kn = opt_num(&s, row, "kn_n_m", sname)?.unwrap_or(series(young * r1, young * r2));
        let ks = opt_num(&s, row, "ks_n_m", sname)?
            .unwrap_or(series(young * r1 * poisson, young * r2 * poisson));
        let na = opt_num(&s, row, "normal_adhesion_n", sname)?
            .unwrap_or(num(&s, row, "normal_cohesion_pa", sname)? * rmin * rmin);
        let sa = opt_num(&s, row, "shear_adhesion_n", sname)?
            .unwrap_or(num(&s, row, "shear_cohesion_pa", sname)? * rmin * rmin);
        let tan_phi = opt_num(&s, row, "tan_friction_angle", sname)?
            .unwrap_or(num(&s, row, "friction_angle_rad", sname)?.tan());
        let bs = num(&s, row, "break_step", sname)?;
        let mut rows = Vec::new();
        for rr in r
            .rows
            .iter()
            .filter(|x| get(&r, x, "case", rname).ok().as_deref() == Some(&name))
        {
            rows.push(YadeRow {
                step: num(&r, rr, "step", rname)? as u64,
                pos2: vec3(&r, rr, "pos2_", "_m", rname)?,
                vel2: vec3(&r, rr, "vel2_", "_m_s", rname)?,
                angvel2: vec3(&r, rr, "angvel2_", "_rad_s", rname)?,
                real: num(&r, rr, "interaction_real", rname)? == 1.0,
                bonded: num(&r, rr, "bonded", rname)? == 1.0,
                penetration: num(&r, rr, "penetration_depth_m", rname)?,
                unp: num(&r, rr, "unp_m", rname)?,
                normal_force: num(&r, rr, "normal_force_n", rname)?,
                shear_force: vec3(&r, rr, "shear_force_", "_n", rname)?,
                normal: vec3(&r, rr, "normal_", "", rname)?,
                force2: vec3(&r, rr, "force2_", "_n", rname)?,
                torque2: vec3(&r, rr, "torque2_", "_nm", rname)?,
            });
        }
        rows.sort_by_key(|x| x.step);
        if rows.first().map(|x| x.step) != Some(0) {
            return Err(CliError::new(format!("{rname}: case {name} has no step 0")));
        }
        cases.push(YadeCase {
            description: get(&s, row, "description", sname)?,
            dt: num(&s, row, "dt_s", sname)?,
            n_steps: num(&s, row, "n_steps", sname)? as u64,
            radius1: r1,
            radius2: r2,
            density: num(&s, row, "density_kg_m3", sname)?,
            young,
            fragile: num(&s, row, "fragile", sname)? == 1.0,
            moments: num(&s, row, "moment_rotation_law", sname)? == 1.0,
            initial_unp: num(&s, row, "initial_unp_m", sname)?,
            kn,
            ks,
            normal_adhesion: na,
            shear_adhesion: sa,
            tan_phi,
            // 0 = broken inside the creation step, -1 = never.
            break_step: if bs < 0.0 { None } else { Some(bs as u64) },
            break_mode: get(&s, row, "break_mode", sname)?,
            rows,
            name,
        });
    }
    if cases.is_empty() {
        return Err(CliError::new(format!("{sname}: no cases")));
    }
    Ok(cases)
}

/// Which of our bond laws to drive.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum OurLaw {
    YadeCohesive,
    Parallel,
}

/// Our state after one step, in YADE's conventions (forces on sphere 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OurRow {
    pub step: u64,
    /// Position of sphere 2 at the start of the step.
    pub pos2: Vec3,
    pub real: bool,
    pub bonded: bool,
    pub penetration: f64,
    /// `Fn`, compression positive: the bond part's own value while it acts
    /// (YADE-cohesive law), else `force2 . n`.
    pub normal_force: f64,
    /// The bond part's stored shear force on sphere 2 while it acts
    /// (YADE-cohesive law), else `force2 - (force2 . n) n`.
    pub shear_force: Vec3,
    pub force2: Vec3,
    pub torque2: Vec3,
}

/// A replay of one case.
#[derive(Debug, Clone)]
pub struct Replay {
    /// Our rows at YADE's recorded steps.
    pub rows: Vec<OurRow>,
    /// First step after which the bond is no longer intact; `None`: never.
    pub break_step: Option<u64>,
    pub final_state: BondState,
}

/// The bond radius whose area `pi R_B^2` is YADE's `min(R1, R2)^2`.
pub fn yade_equivalent_bond_radius(c: &YadeCase) -> f64 {
    c.radius1.min(c.radius2) / std::f64::consts::PI.sqrt()
}

/// Young's modulus that gives YADE's `kn` through our
/// [`hygrobond_dem::contact::normal::yade_normal_stiffness`]: the case's own
/// modulus if YADE derived `kn` from it, else `kn` over the series radius
/// (a `kn` set from Python, case `h_phys_override`).
pub fn equivalent_young(c: &YadeCase) -> f64 {
    let derived = series(c.young * c.radius1, c.young * c.radius2);
    if (derived - c.kn).abs() <= 1e-12 * c.kn {
        c.young
    } else {
        c.kn / series(c.radius1, c.radius2)
    }
}

/// Replay `case` in our engine with `law`.
pub fn replay(case: &YadeCase, law: OurLaw) -> Result<Replay, CliError> {
    if case.radius1 != case.radius2 {
        return Err(CliError::new(format!(
            "case {}: unequal radii are not replayed",
            case.name
        )));
    }
    let ks_over_kn = case.ks / case.kn;
    let material = Material {
        density: case.density,
        youngs_modulus: equivalent_young(case),
        // Not used by the YADE-comparable laws (ks = ks_over_kn kn, no damping).
        poisson_ratio: 0.3,
        restitution: 0.5,
        sliding_friction: case.tan_phi,
        rolling_friction: 0.0,
        rolling_damping: 0.0,
    };
    let model = ContactModel {
        normal: NormalLaw::YadeLinear,
        tangential: TangentialLaw::YadeIncremental { ks_over_kn },
        rolling: RollingLaw::None,
    };
    let mut w = World::new(
        vec![material],
        model,
        Settings {
            gravity: Vec3::zeros(),
            dt: case.dt,
            local_damping: 0.0,
            // YADE's collider sweep distance: half the smaller radius.
            skin: 0.5 * case.radius1.min(case.radius2),
        },
    );
    let first = case.rows[0];
    let a = w.add_sphere(Vec3::zeros(), case.radius1, 0);
    let b = w.add_sphere(first.pos2, case.radius2, 0);
    w.particles.kinematic[a] = true;
    w.particles.kinematic[b] = true;
    let gap = first.pos2.norm() - case.radius1 - case.radius2;
    let rb = yade_equivalent_bond_radius(case);
    let area = std::f64::consts::PI * rb * rb;
    let mut bond = Bond::new(
        a as u32,
        b as u32,
        rb,
        gap,
        0.0,
        case.kn / area,
        case.ks / area,
    );
    let bond_law = match law {
        OurLaw::YadeCohesive => {
            bond.unp = case.initial_unp;
            BondLaw::YadeCohesive {
                sigma_max: case.normal_adhesion / area,
                tau_max: case.shear_adhesion / area,
                ks_over_kn,
            }
        }
        OurLaw::Parallel => BondLaw::Parallel {
            sigma_max: case.normal_adhesion / area,
            tau_max: case.shear_adhesion / area,
        },
    };
    w.set_bonds(vec![bond], bond_law);
    let mut rows = Vec::with_capacity(case.rows.len());
    let mut next = 0usize;
    let mut schedule = 0usize;
    let mut break_step = None;
    for step in 0..case.n_steps {
        while schedule + 1 < case.rows.len() && case.rows[schedule + 1].step <= step {
            schedule += 1;
        }
        w.particles.vel[b] = case.rows[schedule].vel2;
        w.particles.omega[b] = case.rows[schedule].angvel2;
        let pos2 = w.particles.pos[b];
        let d = pos2 - w.particles.pos[a];
        let n = d / d.norm();
        w.step();
        let state = w.bonds[0].state;
        if break_step.is_none() && !state.is_intact() {
            break_step = Some(step);
        }
        if next < case.rows.len() && case.rows[next].step == step {
            let f2 = w.particles.force[b];
            let fnn = f2.dot(&n);
            let touching = w.neighbour_pairs().iter().any(|p| p.touching);
            let bond_acts = match law {
                OurLaw::YadeCohesive => matches!(state, BondState::Intact | BondState::Frictional),
                OurLaw::Parallel => state.is_intact(),
            };
            // The YADE-cohesive part's own state where it acts (its stored
            // shear force is YADE's `phys.shearForce`, first-order rotated and
            // so not exactly normal to n); else the applied force split along n.
            let (normal_force, shear_force) = match law {
                OurLaw::YadeCohesive if bond_acts => {
                    (-w.bonds[0].normal_force, w.bonds[0].shear_force)
                }
                _ => (fnn, f2 - n * fnn),
            };
            rows.push(OurRow {
                step,
                pos2,
                real: bond_acts || touching,
                bonded: state.is_intact(),
                penetration: case.radius1 + case.radius2 - d.norm(),
                normal_force,
                shear_force,
                force2: f2,
                torque2: w.particles.torque[b],
            });
            next += 1;
        }
    }
    Ok(Replay {
        rows,
        break_step,
        final_state: w.bonds[0].state,
    })
}

/// Largest deviations of one quantity, ours minus YADE's.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct Deviation {
    pub max_abs: f64,
    /// Largest `|d| / |y|` over values with `|y|` at least the floor.
    pub max_rel: f64,
    /// Largest `|d| / max(|y|, floor)`: the test quantity, `<= RTOL` passes.
    pub max_scaled: f64,
    /// Step of the largest scaled deviation.
    pub at_step: Option<u64>,
}

impl Deviation {
    fn add(&mut self, ours: f64, yade: f64, floor: f64, step: u64) {
        let d = (ours - yade).abs();
        self.max_abs = self.max_abs.max(d);
        if yade.abs() >= floor && yade != 0.0 {
            self.max_rel = self.max_rel.max(d / yade.abs());
        }
        let scaled = if d == 0.0 {
            0.0
        } else {
            d / yade.abs().max(floor)
        };
        if scaled > self.max_scaled || (scaled.is_nan() && !self.max_scaled.is_nan()) {
            self.max_scaled = scaled;
            self.at_step = Some(step);
        }
    }

    fn add_vec(&mut self, ours: Vec3, yade: Vec3, floor: f64, step: u64) {
        for k in 0..3 {
            self.add(ours[k], yade[k], floor, step);
        }
    }

    /// `|d| <= rtol max(|y|, floor)` for every value.
    pub fn within(&self, rtol: f64) -> bool {
        self.max_scaled <= rtol
    }
}

/// The comparison of one case.
#[derive(Debug, Clone, Serialize)]
pub struct CaseComparison {
    pub case: String,
    pub law: OurLaw,
    /// What is compared (see the module doc).
    pub scope: String,
    pub rows_compared: usize,
    /// Rows in which `interaction_real` or `bonded` differ.
    pub flag_mismatches: usize,
    pub first_flag_mismatch_step: Option<u64>,
    pub yade_break_step: Option<u64>,
    pub yade_break_mode: String,
    pub our_break_step: Option<u64>,
    pub our_final_state: String,
    /// Sphere 2's positions (our integration of the same velocities).
    pub position: Deviation,
    pub penetration: Deviation,
    pub normal_force: Deviation,
    pub shear_force: Deviation,
    pub force2: Deviation,
    /// `None` where the torques are not compared (YADE's moments on).
    pub torque2: Option<Deviation>,
    /// The floor of the relative force deviation (N).
    pub force_floor_n: f64,
    /// Largest |force| of the case (N), for scale.
    pub max_force_n: f64,
}

/// Compare one replay with its YADE case.
pub fn compare(case: &YadeCase, law: OurLaw, ours: &Replay) -> CaseComparison {
    let floor = FORCE_FLOOR_OF_ADHESION * case.normal_adhesion;
    let length_floor = floor / case.kn; // the displacement of the force floor
                                        // Non-fragile YADE bonds (plastic) are compared before our part breaks.
    let limit = if law == OurLaw::YadeCohesive && !case.fragile {
        ours.break_step
    } else {
        None
    };
    let mut scope = match (law, case.fragile, limit) {
        (OurLaw::Parallel, _, _) => "all recorded steps (a different law: information only)".to_string(),
        (_, true, _) => "all recorded steps".to_string(),
        (_, false, Some(s)) => format!(
            "steps before {s}, where our fragile part breaks and YADE's non-fragile bond turns plastic"
        ),
        (_, false, None) => "all recorded steps (non-fragile, never plastic)".to_string(),
    };
    if case.moments {
        scope.push_str("; forces only (YADE's moments are not part of our bond)");
    }
    let mut out = CaseComparison {
        case: case.name.clone(),
        law,
        scope,
        rows_compared: 0,
        flag_mismatches: 0,
        first_flag_mismatch_step: None,
        yade_break_step: case.break_step,
        yade_break_mode: case.break_mode.clone(),
        our_break_step: ours.break_step,
        our_final_state: format!("{:?}", ours.final_state),
        position: Deviation::default(),
        penetration: Deviation::default(),
        normal_force: Deviation::default(),
        shear_force: Deviation::default(),
        force2: Deviation::default(),
        torque2: if case.moments {
            None
        } else {
            Some(Deviation::default())
        },
        force_floor_n: floor,
        max_force_n: 0.0,
    };
    let lever = case.radius2;
    for (y, o) in case.rows.iter().zip(&ours.rows) {
        debug_assert_eq!(y.step, o.step);
        if limit.is_some_and(|s| y.step >= s) {
            break;
        }
        out.rows_compared += 1;
        if y.real != o.real || y.bonded != o.bonded {
            out.flag_mismatches += 1;
            out.first_flag_mismatch_step.get_or_insert(y.step);
        }
        out.max_force_n = out.max_force_n.max(y.force2.norm());
        out.position.add_vec(o.pos2, y.pos2, case.radius2, y.step);
        out.penetration
            .add(o.penetration, y.penetration, length_floor, y.step);
        out.normal_force
            .add(o.normal_force, y.normal_force, floor, y.step);
        out.shear_force
            .add_vec(o.shear_force, y.shear_force, floor, y.step);
        out.force2.add_vec(o.force2, y.force2, floor, y.step);
        if let Some(t) = out.torque2.as_mut() {
            t.add_vec(o.torque2, y.torque2, floor * lever, y.step);
        }
    }
    out
}

/// Whether the YADE-cohesive comparison of a case passes: equal flags,
/// the same break step (fragile cases), and positions, penetration, forces
/// and torques within [`RTOL`] of YADE's (relative, with the floors of
/// [`compare`]).
pub fn passes(c: &CaseComparison, case: &YadeCase) -> bool {
    let values = [
        &c.position,
        &c.penetration,
        &c.normal_force,
        &c.shear_force,
        &c.force2,
    ];
    let within = values.iter().all(|d| d.within(RTOL))
        && c.torque2.as_ref().map_or(true, |t| t.within(RTOL));
    let breaks = !case.fragile || c.yade_break_step == c.our_break_step;
    c.flag_mismatches == 0 && within && breaks && c.rows_compared > 0
}

/// Both laws for every case.
#[derive(Debug, Clone, Serialize)]
pub struct BondComparison {
    pub yade_cohesive: Vec<CaseComparison>,
    pub parallel: Vec<CaseComparison>,
    pub rtol: f64,
    pub all_pass: bool,
    /// Largest relative force deviation of the YADE-cohesive part over all cases.
    pub max_rel_force_deviation: f64,
    /// Largest absolute force deviation (N) of the YADE-cohesive part.
    pub max_abs_force_deviation_n: f64,
    #[serde(skip)]
    pub replays: Vec<(String, Replay, Replay)>,
}

/// Replay and compare every case.
pub fn analyse(cases: &[YadeCase]) -> Result<BondComparison, CliError> {
    let mut yade_cohesive = Vec::new();
    let mut parallel = Vec::new();
    let mut replays = Vec::new();
    let mut all_pass = true;
    let (mut max_rel, mut max_abs) = (0.0f64, 0.0f64);
    for c in cases {
        let y = replay(c, OurLaw::YadeCohesive)?;
        let p = replay(c, OurLaw::Parallel)?;
        let cy = compare(c, OurLaw::YadeCohesive, &y);
        all_pass &= passes(&cy, c);
        for d in [&cy.normal_force, &cy.shear_force, &cy.force2] {
            max_rel = max_rel.max(d.max_rel);
            max_abs = max_abs.max(d.max_abs);
        }
        yade_cohesive.push(cy);
        parallel.push(compare(c, OurLaw::Parallel, &p));
        replays.push((c.name.clone(), y, p));
    }
    Ok(BondComparison {
        yade_cohesive,
        parallel,
        rtol: RTOL,
        all_pass,
        max_rel_force_deviation: max_rel,
        max_abs_force_deviation_n: max_abs,
        replays,
    })
}

fn step_text(s: Option<u64>) -> String {
    s.map_or("none".into(), |s| s.to_string())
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

/// Options of `hygrobond compare bond`.
#[derive(Debug, Clone, Default)]
pub struct BondCompareOptions {
    pub json: bool,
    /// Directory of the PNG plots (default `out/compare-bond`).
    pub out: Option<PathBuf>,
}

/// `hygrobond compare bond`.
pub fn run(opts: &BondCompareOptions) -> Result<serde_json::Value, CliError> {
    let cases = load_reference(&reference_dir()?)?;
    let b = analyse(&cases)?;
    let dir = opts
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("out/compare-bond"));
    let files = plots(&b, &cases, &dir)?;
    let mut v = serde_json::to_value(&b).map_err(|e| CliError::new(e.to_string()))?;
    v["plots"] = serde_json::json!(files);
    if opts.json {
        println!("{v}");
    } else {
        print!("{}", render(&b, &cases));
        println!("\nplots:");
        for f in &files {
            println!("  {}", f.display());
        }
    }
    if !b.all_pass {
        return Err(CliError::new(
            "compare bond: the YADE-cohesive bond part deviates from YADE beyond the tolerance",
        ));
    }
    Ok(v)
}
