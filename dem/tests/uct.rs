//! The compression test as a whole: repeatability, checkpoints, weak bonds,
//! and the trends of the default case.

use hygrobond_dem::config::Config;
use hygrobond_dem::experiment::uct::{self, Silent, UctResult};
use std::time::Instant;

fn small(extra: &[&str]) -> Config {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../configs/small.toml"
    ))
    .unwrap();
    let set: Vec<String> = extra.iter().map(|s| s.to_string()).collect();
    Config::load(Some(&text), &set).unwrap()
}

/// Every number of two results, bit for bit (wall times excluded).
fn assert_identical(a: &UctResult, b: &UctResult) {
    assert_eq!(
        a.compressive_strength_pa.to_bits(),
        b.compressive_strength_pa.to_bits()
    );
    assert_eq!(a.porosity.to_bits(), b.porosity.to_bits());
    assert_eq!(
        a.saturation_recovered.to_bits(),
        b.saturation_recovered.to_bits()
    );
    assert_eq!(
        (
            a.bonds_created,
            a.bonds_broken_tensile,
            a.bonds_broken_shear
        ),
        (
            b.bonds_created,
            b.bonds_broken_tensile,
            b.bonds_broken_shear
        )
    );
    assert_eq!(a.steps, b.steps);
    assert_eq!(a.curve, b.curve);
}

#[test]
fn same_seed_repeats_bit_for_bit_and_another_seed_does_not() {
    let c = small(&[]);
    let a = uct::run(&c, &mut Silent).unwrap();
    let b = uct::run(&c, &mut Silent).unwrap();
    assert!(a.compressive_strength_pa > 0.0 && a.bonds_created > 0);
    assert_identical(&a, &b);
    let other = uct::run(&small(&["test.seed=2"]), &mut Silent).unwrap();
    assert_ne!(
        other.porosity.to_bits(),
        a.porosity.to_bits(),
        "a different seed must give a different packing"
    );
}

#[test]
fn run_from_a_checkpoint_equals_the_full_run() {
    let c = small(&[]);
    let full = uct::run(&c, &mut Silent).unwrap();
    let cp = uct::prepare_packing(&c, &mut Silent).unwrap();
    // Through the file format, as `--from-checkpoint` reads it.
    let restored = uct::Checkpoint::from_json(&cp.to_json()).unwrap();
    let resumed = uct::crush_from(&c.run, restored, &mut Silent, Instant::now()).unwrap();
    assert_identical(&full, &resumed);
}

#[test]
fn extremely_weak_bonds_behave_like_no_bonds() {
    let bonded = small(&[]);
    let cp = uct::prepare_packing(&bonded, &mut Silent).unwrap();
    let strong = uct::crush_from(&bonded.run, cp.clone(), &mut Silent, Instant::now()).unwrap();
    // 1e-6 Pa: a bond breaks at the first nanometre of relative motion.
    let weak_cfg = small(&["bond.sigma_max_pa=1e-6", "bond.tau_max_pa=1e-6"]);
    let weak = uct::crush_from(&weak_cfg.run, cp.clone(), &mut Silent, Instant::now()).unwrap();
    // No storage time: no solid, so no bonds at all.
    let none_cfg = small(&["bond.storage_time_h=0"]);
    let none = uct::crush_from(&none_cfg.run, cp, &mut Silent, Instant::now()).unwrap();
    assert_eq!(none.bonds_created, 0);
    assert_eq!(
        weak.bonds_broken_tensile + weak.bonds_broken_shear,
        weak.bonds_created,
        "every weak bond breaks"
    );
    // The bonded sample must be clearly stronger, or the comparison says nothing.
    assert!(strong.compressive_strength_pa > 10.0 * none.compressive_strength_pa.max(1.0));
    // The unbonded heap's peak is its own weight and friction at the plate;
    // the weak bonds perturb the first steps only, and the grains' chaotic
    // dynamics turn that into a different but statistically equal heap:
    // allow 5 % of the bonded strength.
    let diff = (weak.compressive_strength_pa - none.compressive_strength_pa).abs();
    assert!(
        diff < 0.05 * strong.compressive_strength_pa,
        "weak {} Pa vs none {} Pa (bonded {} Pa)",
        weak.compressive_strength_pa,
        none.compressive_strength_pa,
        strong.compressive_strength_pa
    );
}

#[test]
fn default_case_strength_rises_with_saturation_and_storage_time() {
    let base = Config::load(None, &["output.vtk=false".to_string()]).unwrap();
    let cp = uct::prepare_packing(&base, &mut Silent).unwrap();
    let strength = |set: &[&str]| {
        let mut s: Vec<String> = vec!["output.vtk=false".into()];
        s.extend(set.iter().map(|x| x.to_string()));
        let c = Config::load(None, &s).unwrap();
        let r = uct::crush_from(&c.run, cp.clone(), &mut Silent, Instant::now()).unwrap();
        assert!(r.compressive_strength_pa.is_finite() && r.compressive_strength_pa > 0.0);
        r.compressive_strength_pa
    };
    let at_t63 = strength(&[]);
    let dry = strength(&["moisture.saturation=0.1"]);
    let short = strength(&["bond.storage_time_h=3"]);
    let long = strength(&["bond.storage_time_h=48"]);
    assert!(dry < at_t63, "S = 0.1: {dry} Pa, S = 0.3: {at_t63} Pa");
    assert!(
        short < at_t63 && at_t63 < long,
        "t = 3 h: {short}, 12 h: {at_t63}, 48 h: {long} Pa"
    );
}
