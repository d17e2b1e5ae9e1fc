//! The parallel bond in LAMMPS (the plugin in `lammps/`, `bond_style hygrobond`) against
//! our law (`dem::law::bond_potyondy2004::apply`) on two spheres, and the bonds that the
//! plugin's `fix hygrobond/create` sizes through the C ABI against our
//! `dem::bonding::BondingPlan::bond_for` (`reference-data/lammps_*.csv`, written by
//! `lammps/scripts/two_sphere.py`; docs/lammps.md).
//!
//! The driver here gives our law the kinematics that LAMMPS's `fix move linear` gives its
//! spheres: positions `x0 + v (k dt)` (LAMMPS's own formula, the same operations), constant
//! velocities and angular velocities; step k of LAMMPS is step k here (LAMMPS's setup
//! evaluation at step 0 does not advance the bond). So the two differ only where the C++
//! and the Rust compute the same formula with other roundings.
//!
//! Tolerance: 1e-9 of the case's largest |force| (or |torque|) per quantity, the issue's
//! figure; a component that passes through zero has no relative error of its own, so the
//! scale is the case's largest value. The law is the same formula in the same order of
//! operations (lammps/src/hygrobond_law.h mirrors `math::Turn` and `math::sin_cos`), so
//! we expect a few ulps over the 2000 steps; the last test shows that a stiffness off by
//! 1e-7 fails the comparison.

use hygrobond::reference::csv::{read_csv, CsvTable};
use hygrobond_dem::bonding::BondingPlan;
use hygrobond_dem::config::{BondConfig, MoistureConfig};
use hygrobond_dem::law::bond_potyondy2004::apply;
use hygrobond_dem::law::{BondEvent, BondGeometry};
use hygrobond_dem::state::Bond;
use hygrobond_dem::Vec3;
use hygrobond_tests::reference_path;

/// Relative to the case's largest value (see the module documentation).
const RTOL: f64 = 1e-9;

struct Case {
    name: String,
    steps: usize,
    dt: f64,
    r: f64,
    bond_radius: f64,
    kn: f64,
    kt: f64,
    sigma_max: f64,
    tau_max: f64,
    x_i: Vec3,
    x_j: Vec3,
    v_i: Vec3,
    v_j: Vec3,
    w_i: Vec3,
    w_j: Vec3,
}

/// One step's outputs: force on i, torque on i, force on j, torque on j, normal force,
/// state (0 intact, 1 broken in tension, 2 broken in shear).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Step {
    f_i: Vec3,
    t_i: Vec3,
    f_j: Vec3,
    t_j: Vec3,
    normal_force: f64,
    state: u8,
}

fn vec3(t: &CsvTable, row: &[String], q: &str) -> Vec3 {
    let c = |ax: &str| t.num(row, &format!("{q}_{ax}")).unwrap();
    Vec3::new(c("x"), c("y"), c("z"))
}

fn cases() -> Vec<Case> {
    let t = read_csv(&reference_path("lammps_two_sphere_cases.csv")).unwrap();
    t.rows
        .iter()
        .map(|row| Case {
            name: t.text(row, "case").unwrap().to_string(),
            steps: t.num(row, "steps").unwrap() as usize,
            dt: t.num(row, "dt").unwrap(),
            r: t.num(row, "r").unwrap(),
            bond_radius: t.num(row, "bond_radius").unwrap(),
            kn: t.num(row, "kn_per_area").unwrap(),
            kt: t.num(row, "kt_per_area").unwrap(),
            sigma_max: t.num(row, "sigma_max").unwrap(),
            tau_max: t.num(row, "tau_max").unwrap(),
            x_i: vec3(&t, row, "x_i"),
            x_j: vec3(&t, row, "x_j"),
            v_i: vec3(&t, row, "v_i"),
            v_j: vec3(&t, row, "v_j"),
            w_i: vec3(&t, row, "w_i"),
            w_j: vec3(&t, row, "w_j"),
        })
        .collect()
}

fn lammps_history(name: &str) -> Vec<Step> {
    let t = read_csv(&reference_path("lammps_two_sphere.csv")).unwrap();
    t.rows
        .iter()
        .filter(|row| t.text(row, "case").unwrap() == name)
        .map(|row| Step {
            f_i: vec3(&t, row, "f_i"),
            t_i: vec3(&t, row, "t_i"),
            f_j: vec3(&t, row, "f_j"),
            t_j: vec3(&t, row, "t_j"),
            normal_force: t.num(row, "normal_force").unwrap(),
            state: t.num(row, "state").unwrap() as u8,
        })
        .collect()
}

/// Our law driven with the case's prescribed motion, steps 1..=steps; `kn_scale`
/// perturbs the normal stiffness (1 for the comparison itself).
fn our_history(c: &Case, kn_scale: f64) -> Vec<Step> {
    let gap = (c.x_j - c.x_i).norm() - 2.0 * c.r;
    let mut b = Bond::new(0, 1, c.bond_radius, gap, 0.0, c.kn * kn_scale, c.kt);
    let mut out = Vec::with_capacity(c.steps);
    for k in 1..=c.steps {
        let delta = k as f64 * c.dt;
        let x_i = c.x_i + c.v_i * delta;
        let x_j = c.x_j + c.v_j * delta;
        let d = x_j - x_i;
        let dist = d.norm();
        let g = BondGeometry {
            normal: d / dist,
            overlap: c.r + c.r - dist,
            distance: dist,
            r_i: c.r,
            r_j: c.r,
            dv: c.v_i - c.v_j,
            omega_i: c.w_i,
            omega_j: c.w_j,
            dt: c.dt,
            contact_stiffness: 0.0,
            friction: 0.0,
        };
        let (o, e) = apply(&mut b, &g, c.sigma_max, c.tau_max);
        let state = match (e, b.state.is_intact()) {
            (_, true) => 0,
            (BondEvent::BrokeShear, _) => 2,
            (BondEvent::BrokeTension, _) => 1,
            (BondEvent::None, false) => out.last().map(|s: &Step| s.state).unwrap_or(0),
        };
        out.push(Step {
            f_i: o.force_i,
            t_i: o.torque_i,
            f_j: -o.force_i,
            t_j: o.torque_j,
            normal_force: b.normal_force,
            state,
        });
    }
    out
}

struct Agreement {
    force: f64,
    torque: f64,
    normal_force: f64,
    break_lammps: Option<usize>,
    break_ours: Option<usize>,
    states_differ: usize,
}

fn max_by(h: &[Step], f: impl Fn(&Step) -> f64) -> f64 {
    h.iter().map(f).fold(0.0, f64::max)
}

fn compare(lmp: &[Step], ours: &[Step]) -> Agreement {
    let fscale = max_by(lmp, |s| s.f_i.norm().max(s.f_j.norm()));
    let tscale = max_by(lmp, |s| s.t_i.norm().max(s.t_j.norm()));
    let nscale = max_by(lmp, |s| s.normal_force.abs());
    let rel = |e: f64, s: f64| if s > 0.0 { e / s } else { e };
    let mut a = Agreement {
        force: 0.0,
        torque: 0.0,
        normal_force: 0.0,
        break_lammps: lmp.iter().position(|s| s.state != 0).map(|k| k + 1),
        break_ours: ours.iter().position(|s| s.state != 0).map(|k| k + 1),
        states_differ: 0,
    };
    for (l, o) in lmp.iter().zip(ours) {
        let df = (l.f_i - o.f_i).norm().max((l.f_j - o.f_j).norm());
        let dt = (l.t_i - o.t_i).norm().max((l.t_j - o.t_j).norm());
        a.force = a.force.max(rel(df, fscale));
        a.torque = a.torque.max(rel(dt, tscale));
        // the stored normal force is frozen at the break in both codes
        a.normal_force = a
            .normal_force
            .max(rel((l.normal_force - o.normal_force).abs(), nscale));
        a.states_differ += usize::from(l.state != o.state);
    }
    a
}

#[test]
fn lammps_plugin_reproduces_our_parallel_bond_on_two_spheres() {
    let cases = cases();
    let names: Vec<&str> = cases.iter().map(|c| c.name.as_str()).collect();
    assert_eq!(
        names,
        ["pull", "shear", "bend", "twist", "oblique", "spin"],
        "the cases of two_sphere.py"
    );
    for c in &cases {
        let lmp = lammps_history(&c.name);
        assert_eq!(lmp.len(), c.steps, "{}: every step recorded", c.name);
        let ours = our_history(c, 1.0);
        let a = compare(&lmp, &ours);
        eprintln!(
            "{:<8} force {:.1e}  torque {:.1e}  Fn {:.1e}  break LAMMPS {:?} ours {:?}",
            c.name, a.force, a.torque, a.normal_force, a.break_lammps, a.break_ours
        );
        assert!(a.force <= RTOL, "{}: force {:.2e}", c.name, a.force);
        assert!(a.torque <= RTOL, "{}: torque {:.2e}", c.name, a.torque);
        assert!(
            a.normal_force <= RTOL,
            "{}: Fn {:.2e}",
            c.name,
            a.normal_force
        );
        assert_eq!(a.break_lammps, a.break_ours, "{}: break step", c.name);
        assert_eq!(a.states_differ, 0, "{}: tension/shear state", c.name);
    }
}

/// The per-bond state survives a restart: the oblique case written to a restart file at
/// step 300 and read back into a new LAMMPS (two_sphere.py's `run_restart`), against our
/// law run straight through 600 steps.
#[test]
fn lammps_bond_state_survives_a_restart_file() {
    let cases = cases();
    let mut c = cases.into_iter().find(|c| c.name == "oblique").unwrap();
    c.steps = 600;
    let lmp = lammps_history("oblique_restart");
    assert_eq!(lmp.len(), 600, "steps 1..600 across the restart");
    let a = compare(&lmp, &our_history(&c, 1.0));
    eprintln!(
        "oblique through a restart: force {:.1e} torque {:.1e} Fn {:.1e}",
        a.force, a.torque, a.normal_force
    );
    assert!(a.force <= RTOL && a.torque <= RTOL && a.normal_force <= RTOL);
    assert_eq!(a.states_differ, 0);
}

/// The cases load the bond as intended: each of pull, shear, bend, twist breaks by
/// its own criterion, the oblique case breaks, the spin case stays intact and turns.
#[test]
fn the_cases_break_as_designed() {
    let expect = [
        ("pull", Some(1)),
        ("shear", Some(2)),
        ("bend", Some(1)),
        ("twist", Some(2)),
        ("oblique", Some(2)),
        ("spin", None),
    ];
    for (name, state) in expect {
        let lmp = lammps_history(name);
        let last = lmp.last().unwrap().state;
        assert_eq!(
            state.unwrap_or(0),
            last,
            "{name}: final state in LAMMPS ({last})"
        );
    }
}

/// The comparison discriminates: a normal stiffness off by 1e-7 relative is seen.
#[test]
fn a_stiffness_off_by_1e_minus_7_fails_the_comparison() {
    let cases = cases();
    let c = cases.iter().find(|c| c.name == "pull").unwrap();
    let a = compare(&lammps_history("pull"), &our_history(c, 1.0 + 1e-7));
    assert!(a.force > RTOL, "force {:.2e}", a.force);
}

/// fix hygrobond/create (LAMMPS, through libhygrobond_c) against `BondingPlan::bond_for`:
/// the same compiled kernel and the same operations for dp, the gap ratio and (17)-(19),
/// so bit for bit. The gap is the one both codes measure from the data file's positions
/// (`|x_j - x_i| - r_i - r_j`, as `BondingPlan::bonds`), not the nominal gap of the row.
/// Three runs (lammps/scripts/two_sphere.py, CREATION_RUNS): the reference diameter given
/// as 2 r of the equal pairs (they take the paper's route, the unequal ones the two-radius
/// toroid), the default reference diameter (the group's Sauter mean, so every pair takes
/// the two-sphere route), and Laplace-Young.
#[test]
fn lammps_bond_creation_sizes_the_pairs_as_our_bonding() {
    use hygrobond_dem::config::BridgeGeometry;
    let t = read_csv(&reference_path("lammps_bond_creation.csv")).unwrap();
    // the inputs two_sphere.py gives the fix (its MOISTURE): our defaults, porosity 0.42
    let m = MoistureConfig::default();
    assert_eq!((m.saturation, m.contact_angle_deg), (0.3, 0.0));
    let mut seen = std::collections::BTreeMap::<String, (usize, usize, usize)>::new();
    for row in &t.rows {
        let run = t.text(row, "run").unwrap().to_string();
        let geometry = match run.as_str() {
            "given" | "sauter" => BridgeGeometry::Toroid,
            "laplace_young" => BridgeGeometry::LaplaceYoung,
            other => panic!("unknown run {other}"),
        };
        let b = BondConfig {
            bridge_geometry: geometry,
            ..BondConfig::default()
        };
        assert_eq!((b.storage_time_h, b.t63_h, b.solubility), (12.0, 12.0, 1.0));
        assert_eq!(b.range_over_dp, 0.05);
        let d_ref = t.num(row, "reference_diameter_m").unwrap();
        if run == "sauter" {
            // the fix's default is the Sauter mean of the group, as BondingPlan::bonds;
            // summed in the same (tag) order on one rank, so exactly
            let radii: Vec<f64> = t
                .rows
                .iter()
                .filter(|r| t.text(r, "run").unwrap() == "sauter")
                .flat_map(|r| [t.num(r, "r_i").unwrap(), t.num(r, "r_j").unwrap()])
                .collect();
            assert_eq!(d_ref, BondingPlan::reference_diameter(&radii), "d32");
        } else {
            assert_eq!(d_ref, 0.006, "the given reference diameter");
        }
        let plan = BondingPlan::new(&m, &b, 0.42, 1.0e8)
            .unwrap()
            .with_reference_diameter(d_ref)
            .unwrap();
        let (ri, rj) = (t.num(row, "r_i").unwrap(), t.num(row, "r_j").unwrap());
        let gap = (vec3(&t, row, "x_j") - vec3(&t, row, "x_i")).norm() - ri - rj;
        let ours = plan.bond_for(0, 1, ri, rj, gap).unwrap();
        let lmp_bonded = t.num(row, "bonded").unwrap() == 1.0;
        assert_eq!(
            lmp_bonded,
            ours.is_some(),
            "{run}: pair r {ri} {rj} gap {gap}"
        );
        let counts = seen.entry(run.clone()).or_default();
        if let Some(o) = ours {
            counts.0 += 1;
            if plan.papers_route(ri, rj) {
                counts.1 += 1;
            } else {
                counts.2 += 1;
            }
            assert_eq!(
                t.num(row, "radius").unwrap(),
                o.radius,
                "{run}: R_B, gap {gap}"
            );
            assert_eq!(
                t.num(row, "kn_per_area").unwrap(),
                o.kn_per_area,
                "{run}: k_N"
            );
            assert_eq!(
                t.num(row, "kt_per_area").unwrap(),
                o.ks_per_area,
                "{run}: k_T"
            );
        }
    }
    // every run bonds some pairs and leaves some; the paper's route is taken by the equal
    // pairs of the "given" run only, the two-sphere route by unequal pairs in every run
    assert_eq!(seen.len(), 3, "{seen:?}");
    let n = t.rows.len() / 3;
    for (run, &(bonded, papers, two)) in &seen {
        assert!(
            bonded >= 5 && bonded < n,
            "{run}: bonded and unbonded pairs {bonded}/{n}"
        );
        assert!(two >= 3, "{run}: two-sphere bonds {two}");
        assert_eq!(papers > 0, run == "given", "{run}: paper's route {papers}");
    }
}
