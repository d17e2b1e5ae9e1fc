//! Sensitivity sweeps and calibration (issue 5) on the reduced sample of
//! `configs/small.toml` (about 100 spheres of 6 mm), so that the whole file
//! runs in about a minute or two in release on 2 cores.

use hygrobond::run::calibrate::{self, CalibrateOptions, Conditions};
use hygrobond::run::sweep::{self, Parallelism, SweepKind, SweepOptions};
use hygrobond_dem::config::Config;
use hygrobond_dem::experiment::uct::{self, Silent};
use std::time::Instant;

fn small() -> Config {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../configs/small.toml");
    let text = std::fs::read_to_string(path).expect("configs/small.toml");
    Config::load(Some(&text), &[]).expect("small config loads")
}

fn with_bond(mut c: Config, sigma_max: f64, tau_max: f64, t63: f64, storage: f64) -> Config {
    c.run.bond.sigma_max_pa = sigma_max;
    c.run.bond.tau_max_pa = tau_max;
    c.run.bond.t63_h = t63;
    c.run.bond.storage_time_h = storage;
    c
}

/// Simulate the two laboratory tests with known parameters, calibrate from
/// their strengths, and recover the parameters.
#[test]
fn calibration_round_trip_recovers_the_parameters() {
    // Known parameters: sigma_max != the configuration's 1 MPa (so the
    // search has to move), tau_max = sigma_max (the default ratio 1), and
    // t63 != the closed-form guess. t1 = 96 h = 19 t63: complete
    // crystallisation (1 - exp(-19) = 1 - 6e-9); t2 = 3 h = 0.6 t63.
    let (sigma_max, t63, t1, t2) = (6.0e5, 5.0, 96.0, 3.0);
    let base = small();
    let truth = with_bond(base.clone(), sigma_max, sigma_max, t63, t1);
    let cp = uct::prepare_packing(&truth, &mut Silent).unwrap();
    let sigma1 = uct::crush_from(&truth.run, cp.clone(), &mut Silent, Instant::now())
        .unwrap()
        .compressive_strength_pa;
    let test2 = with_bond(base.clone(), sigma_max, sigma_max, t63, t2);
    let sigma2 = uct::crush_from(&test2.run, cp, &mut Silent, Instant::now())
        .unwrap()
        .compressive_strength_pa;
    assert!(sigma2 < sigma1, "{sigma2} {sigma1}");

    // The calibration starts from the configuration's 1 MPa and 12 h.
    let o = CalibrateOptions::new(base, sigma1, t1, sigma2, t2);
    let cal = calibrate::calibrate(&o).unwrap();

    // Both simulated strengths meet the stated tolerance.
    assert!((cal.simulated_sigma1_pa / sigma1 - 1.0).abs() <= o.rel_tol);
    assert!((cal.simulated_sigma2_pa / sigma2 - 1.0).abs() <= o.rel_tol);
    // Parameter tolerances, from the strength tolerance rel_tol = 1 %:
    // * sigma_max: strength is proportional to sigma_max at fixed bond
    //   sizes (measured slope d ln sigma_c / d ln sigma_max = 1.03), so a
    //   1 % strength error is a 1 % sigma_max error; 1.5 % allows the slope
    //   to fall to 0.67.
    // * t63: test 2 is met within 1 % with a sigma_max that may be 1 % off,
    //   2 % in all; |d ln sigma_c / d ln t63| at t2 = 0.6 t63 is about 1.5
    //   (area law: 2 x e^-x / (1 - e^-x) = 1.46), so 2 %/1.46 = 1.4 %;
    //   3 % allows the slope to fall to 0.67.
    let e_sigma = cal.sigma_max_pa / sigma_max - 1.0;
    let e_tau = cal.tau_max_pa / sigma_max - 1.0;
    let e_t63 = cal.t63_h / t63 - 1.0;
    eprintln!(
        "round trip: sigma_max {:.6e} ({:+.3} %), t63 {:.5} h ({:+.3} %), {} simulations; first guesses {:+.2} % / {:+.2} %",
        cal.sigma_max_pa,
        100.0 * e_sigma,
        cal.t63_h,
        100.0 * e_t63,
        cal.simulations,
        100.0 * cal.first_guess.sigma_max_rel_distance,
        100.0 * cal.first_guess.t63_rel_distance
    );
    assert!(e_sigma.abs() <= 0.015, "sigma_max off by {e_sigma}");
    assert!(e_tau.abs() <= 0.015, "tau_max off by {e_tau}");
    assert!(e_t63.abs() <= 0.03, "t63 off by {e_t63}");
    // Every simulation is reported, each with its target.
    assert_eq!(cal.iterations.len(), cal.simulations);
    assert!(cal
        .iterations
        .iter()
        .all(|it| it.target_pa == sigma1 || it.target_pa == sigma2));

    // The material file is a configuration that `uct --config` accepts, and
    // running it repeats test 1 (the same keys and seed: the same packing)
    // within the tolerance. Not bit for bit: the last test-1 simulation may
    // precede the final t63 step, which changes the radii at t1 by less
    // than 1 % of rel_tol (the check is skipped then).
    let text = calibrate::material_toml(&cal);
    let c = Config::load(Some(&text), &[]).expect("material file loads");
    assert_eq!(c.run.bond.storage_time_h, t1);
    let r = uct::run(&c, &mut Silent).unwrap();
    assert!(
        (r.compressive_strength_pa / sigma1 - 1.0).abs() <= o.rel_tol,
        "{} vs {sigma1}",
        r.compressive_strength_pa
    );
}

#[test]
fn calibration_rejects_targets_it_cannot_reach() {
    let base = small();
    let err = |o: CalibrateOptions| calibrate::calibrate(&o).unwrap_err().0;
    // The second test is the weaker one.
    let e = err(CalibrateOptions::new(base.clone(), 1e5, 96.0, 1e5, 3.0));
    assert!(
        e.contains("--sigma2-pa") && e.contains("--sigma1-pa"),
        "{e}"
    );
    // ... and the shorter one.
    let e = err(CalibrateOptions::new(base.clone(), 1e5, 3.0, 5e4, 96.0));
    assert!(e.contains("--t2-h"), "{e}");
    // 50 % RH lies on the flat start of the isotherm: X = 0.11 % gives
    // S = 0.0016 by (16), far below the pendular range 0.05-0.3.
    let mut o = CalibrateOptions::new(base.clone(), 1e5, 96.0, 5e4, 3.0);
    o.conditions = Conditions {
        relative_humidity_pct: Some(50.0),
        ..Conditions::default()
    };
    let e = err(o);
    assert!(
        e.contains("--relative-humidity-pct") && e.contains("pendular"),
        "{e}"
    );
    // Outside the isotherm's table (12-97 %).
    let mut o = CalibrateOptions::new(base.clone(), 1e5, 96.0, 5e4, 3.0);
    o.conditions.relative_humidity_pct = Some(99.0);
    let e = err(o);
    assert!(e.contains("--relative-humidity-pct"), "{e}");
    // Outside Table 3 (0-100 °C).
    let mut o = CalibrateOptions::new(base, 1e5, 96.0, 5e4, 3.0);
    o.conditions.temperature_c = Some(120.0);
    let e = err(o);
    assert!(e.contains("--temperature-c"), "{e}");
}

#[test]
fn closed_form_t63_guess_inverts_the_area_law() {
    // sigma2/sigma1 = (1 - exp(-t2/t63))^2 must give back t63.
    let (t2, t63) = (3.0, 5.0);
    let ratio = calibrate::progress(t2, t63).powi(2);
    let back = calibrate::t63_first_guess(1.0, ratio, t2);
    // Round-off only: a few ulps through exp, sqrt and ln.
    assert!((back / t63 - 1.0).abs() < 1e-12, "{back}");
}

fn sweep_opts(kind: SweepKind, values: Vec<f64>, seeds: usize, p: Parallelism) -> SweepOptions {
    SweepOptions {
        kind,
        config: small(),
        values: Some(values),
        seeds,
        parallelism: p,
        progress: false,
    }
}

fn means(r: &sweep::SweepResult) -> Vec<f64> {
    r.points.iter().map(|p| p.strength_mean_pa).collect()
}

#[test]
fn strength_rises_with_saturation_and_with_storage_time() {
    let seeds = 2;
    // Saturation over the pendular range (Figure 7).
    let r = sweep::run(&sweep_opts(
        SweepKind::Saturation,
        vec![0.05, 0.15, 0.3],
        seeds,
        Parallelism::Threads(0),
    ))
    .unwrap();
    assert_eq!(
        r.packings, seeds,
        "one packing per seed, shared by the values"
    );
    let m = means(&r);
    assert!(m.windows(2).all(|w| w[1] > w[0]), "saturation: {m:?}");
    // Storage time from well below to well above t63 = 12 h (Figure 8).
    let r = sweep::run(&sweep_opts(
        SweepKind::StorageTime,
        vec![3.0, 12.0, 48.0],
        seeds,
        Parallelism::Threads(0),
    ))
    .unwrap();
    let m = means(&r);
    assert!(m.windows(2).all(|w| w[1] > w[0]), "storage time: {m:?}");
}

#[test]
fn a_parallel_sweep_gives_the_numbers_of_a_serial_one() {
    // Pressure: each (value, seed) its own packing; saturation: packings
    // shared. Both must not depend on how the runs are spread on threads.
    for (kind, values) in [
        (SweepKind::Pressure, vec![1000.0, 8000.0]),
        (SweepKind::Saturation, vec![0.1, 0.3]),
    ] {
        let serial = sweep::run(&sweep_opts(kind, values.clone(), 2, Parallelism::Serial)).unwrap();
        let parallel = sweep::run(&sweep_opts(
            kind,
            values.clone(),
            2,
            Parallelism::Threads(2),
        ))
        .unwrap();
        // Bit for bit: every run, then every point (means and scatter).
        for (a, b) in serial.runs.iter().zip(&parallel.runs) {
            assert_eq!(
                (
                    a.value,
                    a.seed,
                    a.compressive_strength_pa.to_bits(),
                    a.porosity.to_bits()
                ),
                (
                    b.value,
                    b.seed,
                    b.compressive_strength_pa.to_bits(),
                    b.porosity.to_bits()
                ),
                "{kind:?}"
            );
        }
        assert_eq!(serial.runs.len(), values.len() * 2);
        assert_eq!(serial.runs.len(), parallel.runs.len());
        assert_eq!(serial.points, parallel.points, "{kind:?}");
    }
}

#[test]
fn sweep_values_are_checked_before_anything_runs() {
    let e = sweep::parse_values("0.1,x").unwrap_err().0;
    assert!(e.contains("--values"), "{e}");
    // Saturation 1.5 is outside the configuration's range: an error that
    // names --values and the key, before any simulation.
    let t = Instant::now();
    let e = sweep::run(&sweep_opts(
        SweepKind::Saturation,
        vec![0.2, 1.5],
        1,
        Parallelism::Serial,
    ))
    .unwrap_err()
    .0;
    assert!(
        e.contains("--values") && e.contains("moisture.saturation"),
        "{e}"
    );
    // No packing was made: a fill and settle alone takes about 0.5 s on the small sample.
    assert!(t.elapsed().as_secs_f64() < 0.5, "{:?}", t.elapsed());
}
