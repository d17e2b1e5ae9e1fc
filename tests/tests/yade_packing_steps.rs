//! Our engine against YADE 2023.02a step by step on the bonded packings,
//! up to the first bond break (docs/yade-packing-comparison.md, "Step by
//! step up to the first break").
//!
//! Runs our crush (`uct::crush_from`, the path of
//! `yade-scripts/packing_hygrobond.sh`) on each committed export
//! `reference-data/packing_exports/seed-N/` and compares, at every crushing
//! step while every bond is intact, the plate force with YADE's committed
//! `packing_steps_yade_seed-N.csv`; after crushing step 7000 every bond's
//! normal and shear force and every sphere's position, velocity and spin
//! with `packing_steps_{bonds,spheres}_yade_seed-N.csv`. The analysis is
//! the one `hygrobond compare packing` prints (`hygrobond::packing_steps`).
//!
//! The strength comparison (`compare_packing`'s unit test) is the second,
//! looser check: it cannot see a formula error (the crush is chaotic after
//! the first breaks), these step-by-step forces can.

use hygrobond::reference::reference_dir;
use hygrobond::verify::packing::steps::{
    analyse, DISPLACEMENT_ATOL_M, ELASTIC_FORCE_RTOL, ELASTIC_STEPS, SAME_AS_COMMITTED_RTOL,
    STATE_FORCE_RTOL, STATE_MOTION_RTOL, STATE_POSITION_ATOL_M, STEP_FORCE_RTOL,
};

#[test]
fn our_crush_follows_yade_step_by_step_up_to_the_first_break() {
    let dir = reference_dir().expect("reference-data");
    let seeds = analyse(&dir).expect("step-by-step comparison");
    assert!(
        seeds.len() >= 3,
        "three seeds expected, found {}",
        seeds.len()
    );
    for s in &seeds {
        println!("{s:?}");
        // Up to the first break in every committed seed: the first bonds
        // break after crushing step 7400 (the committed curves).
        assert!(s.steps >= 7000, "{}: only {} steps", s.name, s.steps);
        // Tolerances and their reasons: hygrobond::packing_steps.
        for (what, d, tol) in [
            (
                "plate force, first steps",
                s.max_plate_force_difference_elastic,
                ELASTIC_FORCE_RTOL,
            ),
            ("plate force", s.max_plate_force_difference, STEP_FORCE_RTOL),
            (
                "plate displacement (m)",
                s.max_displacement_difference_m,
                DISPLACEMENT_ATOL_M,
            ),
            (
                "our rerun against our committed curve",
                s.max_difference_to_committed_ours,
                SAME_AS_COMMITTED_RTOL,
            ),
        ] {
            assert!(
                d <= tol,
                "{}: {what} differs by {d:e} (tolerance {tol:e}; largest at step {})",
                s.name,
                s.at_step
            );
        }
        assert!(s.steps > ELASTIC_STEPS);
        assert_eq!(s.state_step, Some(7000), "{}: state step", s.name);
        for (what, d, tol) in [
            (
                "bond normal force",
                s.max_bond_normal_force_difference,
                STATE_FORCE_RTOL,
            ),
            (
                "bond shear force",
                s.max_bond_shear_force_difference,
                STATE_FORCE_RTOL,
            ),
            (
                "sphere position (m)",
                s.max_position_difference_m,
                STATE_POSITION_ATOL_M,
            ),
            (
                "sphere velocity",
                s.max_velocity_difference,
                STATE_MOTION_RTOL,
            ),
            ("sphere spin", s.max_spin_difference, STATE_MOTION_RTOL),
        ] {
            assert!(
                d <= tol,
                "{}: {what} differs by {d:e} (tolerance {tol:e})",
                s.name
            );
        }
        assert!(s.pass, "{}", s.name);
    }
}
