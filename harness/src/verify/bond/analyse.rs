//! The replay of each YADE case in our engine and its comparison with
//! YADE's rows: typed results, no output.

use super::load::{series, YadeCase};
use crate::error::CliError;
use hygrobond_dem::law::{BondLaw, ContactModel};
use hygrobond_dem::state::{Bond, BondState, Material};
use hygrobond_dem::{StepParams, StepWorkspace, Vec3, World};
use serde::Serialize;

/// The relative tolerance of the issue: the law is the same, so only
/// rounding may separate the two (see [`FORCE_FLOOR_OF_ADHESION`]).
pub const RTOL: f64 = 1e-6;

/// Forces smaller than this fraction of the normal adhesion are "zero" for
/// the relative deviation (a nominally zero component, e.g. the shear force
/// of a pure pull, carries rounding of the order of 1e-16 of the forces
/// around it, and its relative error means nothing); their absolute
/// deviation is still reported and bounded by `RTOL` times this floor.
pub const FORCE_FLOOR_OF_ADHESION: f64 = 1e-6;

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
/// [`hygrobond_dem::law::yade_linear::series_stiffness`]: the case's own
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
    let model = ContactModel::yade_linear(ks_over_kn);
    // YADE's collider sweep distance: half the smaller radius.
    let skin = 0.5 * case.radius1.min(case.radius2);
    let mut w = World::new(vec![material], model, skin);
    let params = StepParams {
        gravity: Vec3::zeros(),
        ..StepParams::new(case.dt)
    };
    let mut ws = StepWorkspace::new();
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
        hygrobond_dem::step(&mut w, &params, &mut ws);
        let state = w.bonds()[0].state;
        if break_step.is_none() && !state.is_intact() {
            break_step = Some(step);
        }
        if next < case.rows.len() && case.rows[next].step == step {
            let f2 = w.particles.force[b];
            let fnn = f2.dot(&n);
            let touching = w.contacts.pairs().iter().any(|p| p.touching);
            let bond_acts = match law {
                OurLaw::YadeCohesive => matches!(state, BondState::Intact | BondState::Frictional),
                OurLaw::Parallel => state.is_intact(),
            };
            // The YADE-cohesive part's own state where it acts (its stored
            // shear force is YADE's `phys.shearForce`, first-order rotated and
            // so not exactly normal to n); else the applied force split along n.
            let (normal_force, shear_force) = match law {
                OurLaw::YadeCohesive if bond_acts => {
                    (-w.bonds()[0].normal_force, w.bonds()[0].shear_force)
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
        final_state: w.bonds()[0].state,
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
