//! Our DEM's YADE-cohesive bond part (`dem/src/bond/yade.rs`, driven by
//! `World::step`) against YADE 2023.02a's two-sphere runs
//! (`reference-data/cohesive_two_sphere.csv`, `_summary.csv`;
//! docs/yade-cohesive-law.md). The replay is `hygrobond::verify::bond`:
//! same spheres, time step and kinematic loading, YADE's interaction values
//! mapped onto our parameters (see that module).
//!
//! Tolerance: 1e-6 relative (forces below 1e-6 of the adhesion, where a
//! relative error means nothing, to 1e-6 of that floor), and the same break
//! step. The law is the same, so the two agree to rounding; a tolerance is
//! needed at all because the floating-point operations are not the same
//! ones in the same order: YADE forms `shearInc = dt v` and then
//! `ks shearInc`, we form `ks v dt`; YADE sums the force on a body in its
//! own order; the stored shear force is
//! rotated and summed over up to 900 steps, so such last-bit differences
//! can accumulate; the Young's modulus of a case whose `kn` was set from
//! Python is `kn/R`, which returns `kn` only to rounding. Measured: at most
//! 5e-16 relative (docs/verification.md), i.e. a few ulps, so 1e-6 is
//! ten orders of magnitude of margin for another CPU or libm, and yet a
//! wrong order of the leap-frog step (the force of step n computed with the
//! velocity of step n - 1) or a stiffness off by 10 ppm fails it: the last
//! two tests show that.

use hygrobond::verify::bond::analyse::{self as compare_bond, OurLaw, RTOL};
use hygrobond::verify::bond::load::{self, YadeCase, YadeRow};
use hygrobond_tests::reference_path;

fn cases() -> Vec<YadeCase> {
    let dir = reference_path("cohesive_two_sphere.csv");
    let cases = load::load_reference(dir.parent().unwrap()).unwrap();
    assert_eq!(cases.len(), 12, "the 12 cases of cohesive_two_sphere.py");
    cases
}

#[test]
fn yade_cohesive_bond_part_reproduces_yade_two_sphere_runs() {
    for case in &cases() {
        let ours = compare_bond::replay(case, OurLaw::YadeCohesive).unwrap();
        assert_eq!(
            ours.rows.len(),
            case.rows.len(),
            "{}: every recorded step replayed",
            case.name
        );
        let c = compare_bond::compare(case, OurLaw::YadeCohesive, &ours);
        eprintln!(
            "{:<26} rows {:>3}  Fn rel {:.1e} abs {:.1e} N  Fs rel {:.1e} abs {:.1e} N  F2 {:.1e}  pos {:.1e}  break {:?}/{:?}",
            c.case,
            c.rows_compared,
            c.normal_force.max_rel,
            c.normal_force.max_abs,
            c.shear_force.max_rel,
            c.shear_force.max_abs,
            c.force2.max_scaled,
            c.position.max_scaled,
            c.yade_break_step,
            c.our_break_step
        );
        assert_eq!(
            c.flag_mismatches, 0,
            "{}: interaction/bond flags differ from step {:?}",
            c.case, c.first_flag_mismatch_step
        );
        for (what, d) in [
            ("position", &c.position),
            ("penetration", &c.penetration),
            ("normal force", &c.normal_force),
            ("shear force", &c.shear_force),
            ("force on sphere 2", &c.force2),
        ] {
            assert!(
                d.within(RTOL),
                "{}: {what} deviates {:e} (scaled) at step {:?}",
                c.case,
                d.max_scaled,
                d.at_step
            );
        }
        if let Some(t) = &c.torque2 {
            assert!(
                t.within(RTOL),
                "{}: torque deviates {:e} at step {:?}",
                c.case,
                t.max_scaled,
                t.at_step
            );
        } else {
            assert!(
                case.moments,
                "{}: torques are skipped only where YADE's moments act",
                c.case
            );
        }
        if case.fragile {
            // Whole run compared, break in the same step.
            assert_eq!(c.rows_compared, case.rows.len(), "{}", c.case);
            assert_eq!(c.our_break_step, case.break_step, "{}: break step", c.case);
        }
        assert!(compare_bond::passes(&c, case), "{}", c.case);
    }
}

/// Our part's final state is YADE's break mode: a tension break erases the
/// interaction (ours: BrokenTension; a bond made across a gap of 0.01 dp
/// with YADE's default reference, contact, breaks in its creation step); a
/// shear break leaves a frictional contact (ours: Frictional while the
/// spheres are pressed together or touch, BrokenShear once they separate).
#[test]
fn break_modes_are_yades() {
    use hygrobond_dem::state::BondState;
    for case in cases().iter().filter(|c| c.fragile) {
        let ours = compare_bond::replay(case, OurLaw::YadeCohesive).unwrap();
        let last = case.rows.last().unwrap();
        let expected = match case.break_mode.as_str() {
            "tension" | "tension_at_creation" => vec![BondState::BrokenTension],
            "shear" if last.real => vec![BondState::Frictional],
            "shear" => vec![BondState::BrokenShear],
            "none" => vec![BondState::Intact],
            other => panic!("{}: unexpected mode {other}", case.name),
        };
        assert!(
            expected.contains(&ours.final_state),
            "{}: YADE {} (last row real: {}), ours {:?}",
            case.name,
            case.break_mode,
            last.real,
            ours.final_state
        );
    }
}

/// YADE's non-fragile bonds (not part of our law) turn perfectly plastic
/// exactly where our fragile part breaks: in tension (`unp` starts to
/// follow the pull) and in shear (the force stays at the strength
/// `shearAdhesion + Fn tan(phi)`). YADE's rows are decimated, so the check
/// is that the last elastic row lies before our break step and the first
/// plastic row at or after it.
#[test]
fn non_fragile_yade_bonds_turn_plastic_where_our_fragile_part_breaks() {
    let all = cases();
    let mut checked = 0;
    for case in all.iter().filter(|c| !c.fragile) {
        let ours = compare_bond::replay(case, OurLaw::YadeCohesive).unwrap();
        let s = ours.break_step.expect("our fragile part breaks");
        let plastic = |r: &YadeRow| {
            let tension = r.unp != case.initial_unp;
            // The strength uses the trial Fn = kn (un - unp); YADE writes
            // Fn = 0 in a sliding step with Fn < 0 (it applies no normal force then).
            let fn_trial = case.kn * (r.penetration - r.unp);
            let strength = case.shear_adhesion + fn_trial * case.tan_phi;
            let sliding = r.real
                && r.bonded
                && r.shear_force.norm() > 0.0
                && (r.shear_force.norm() - strength).abs() <= 1e-12 * strength;
            tension || sliding || !r.real
        };
        let last_elastic = case
            .rows
            .iter()
            .filter(|r| !plastic(r))
            .map(|r| r.step)
            .max()
            .unwrap();
        let first_plastic = case
            .rows
            .iter()
            .filter(|r| plastic(r))
            .map(|r| r.step)
            .min()
            .unwrap();
        eprintln!("{}: YADE elastic to row {last_elastic}, plastic from row {first_plastic}; ours breaks at {s}", case.name);
        assert!(
            last_elastic < s && s <= first_plastic,
            "{}: YADE elastic to {last_elastic}, plastic from {first_plastic}, ours breaks at {s}",
            case.name
        );
        checked += 1;
    }
    assert_eq!(
        checked, 3,
        "f_pull_nonfragile_unpmax, f_pull_nonfragile_default, g_shear_nonfragile"
    );
}

/// The comparison can fail: with the velocity schedule applied one step
/// late (the leap-frog ordering error the tolerance must catch) the replay
/// leaves the tolerance by orders of magnitude.
#[test]
fn a_one_step_lag_of_the_loading_fails_the_comparison() {
    let case = cases().into_iter().find(|c| c.name == "b_shear").unwrap();
    let mut lagged = case.clone();
    // Row k gets the velocity in force one step before it (every schedule
    // change is recorded densely, so the row at step - 1 exists there).
    for k in 0..lagged.rows.len() {
        let step = case.rows[k].step;
        let before = case
            .rows
            .iter()
            .rfind(|r| r.step < step)
            .unwrap_or(&case.rows[0]);
        lagged.rows[k].vel2 = before.vel2;
        lagged.rows[k].angvel2 = before.angvel2;
    }
    let ours = compare_bond::replay(&lagged, OurLaw::YadeCohesive).unwrap();
    let c = compare_bond::compare(&case, OurLaw::YadeCohesive, &ours);
    eprintln!(
        "one-step lag: shear {:.2e}, normal {:.2e}, position {:.2e}",
        c.shear_force.max_scaled, c.normal_force.max_scaled, c.position.max_scaled
    );
    assert!(
        c.shear_force.max_scaled > 100.0 * RTOL,
        "lagged replay: shear deviation only {:e}",
        c.shear_force.max_scaled
    );
    assert!(!compare_bond::passes(&c, &case));
}

/// ... and with a shear stiffness off by 10 ppm it fails too.
#[test]
fn a_stiffness_off_by_ten_ppm_fails_the_comparison() {
    let case = cases().into_iter().find(|c| c.name == "b_shear").unwrap();
    let mut off = case.clone();
    off.ks *= 1.0 + 1e-5;
    let ours = compare_bond::replay(&off, OurLaw::YadeCohesive).unwrap();
    let c = compare_bond::compare(&case, OurLaw::YadeCohesive, &ours);
    eprintln!("ks + 10 ppm: shear {:.2e}", c.shear_force.max_scaled);
    assert!(
        c.shear_force.max_scaled > 5.0 * RTOL,
        "shear deviation only {:e}",
        c.shear_force.max_scaled
    );
    assert!(!compare_bond::passes(&c, &case));
}
