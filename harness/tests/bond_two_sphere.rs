//! `hygrobond bond --geometry --radius-ratio`: the two-sphere bond on the
//! command line against the kernel called directly, the paper's route at
//! Q = 1, and the refusals.

use hygrobond_kernel::sizing_two::{BridgeGeometry, TwoSphereInputs, TwoSphereSizer};
use hygrobond_kernel::Validity;
use serde_json::Value;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_hygrobond"))
        .args(args)
        .output()
        .expect("runs")
}

fn json(args: &[&str]) -> Value {
    let out = run(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

const BASE: [&str; 11] = [
    "bond",
    "--saturation",
    "0.2",
    "--porosity",
    "0.4",
    "--storage-time-h",
    "6",
    "--t63-h",
    "12",
    "--solubility",
    "1.5",
];

fn bond(extra: &[&str]) -> Value {
    let mut a: Vec<&str> = BASE.to_vec();
    a.extend_from_slice(extra);
    a.push("--json");
    json(&a)
}

fn f(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"))
}

/// Unequal spheres with a contact angle: the kernel's `TwoSphereSizer`
/// with the larger diameter 1 (lengths over it), printed values equal to
/// the last bit (JSON writes the shortest round-trip form).
#[test]
fn the_two_sphere_bond_is_the_kernels() {
    for (g, kg) in [
        ("laplace-young", BridgeGeometry::LaplaceYoung),
        ("toroid", BridgeGeometry::Toroid),
    ] {
        let v = bond(&[
            "--geometry",
            g,
            "--radius-ratio",
            "0.4",
            "--contact-angle-deg",
            "25",
            "--gap-ratio",
            "0.004",
        ]);
        let z = TwoSphereSizer::new(
            TwoSphereInputs {
                saturation: 0.2,
                porosity: 0.4,
                contact_angle_rad: 25f64.to_radians(),
                storage_time_h: 6.0,
                t63_h: 12.0,
                solubility: 1.5,
                reference_diameter_m: 1.0,
                geometry: kg,
            },
            Validity::Strict,
        )
        .unwrap();
        let p = z.pair(0.5, 0.2, 0.004).unwrap().unwrap();
        assert_eq!(v["geometry"], g);
        assert_eq!(f(&v, "bond_radius_over_dp"), p.bond_radius_m);
        assert_eq!(f(&v, "liquid_bridge_radius_over_dp"), p.neck_radius_m);
        assert_eq!(f(&v, "volume_over_dp3"), p.liquid_volume_m3);
        assert_eq!(
            f(&v, "filling_angle_large_deg"),
            p.filling_angle_a_rad.to_degrees()
        );
        assert_eq!(
            f(&v, "filling_angle_small_deg"),
            p.filling_angle_b_rad.to_degrees()
        );
        assert_eq!(
            f(&v, "rupture_gap_ratio"),
            z.rupture_gap_m(0.5, 0.2).unwrap()
        );
        // The smaller sphere is wetted further round.
        assert!(f(&v, "filling_angle_small_deg") > f(&v, "filling_angle_large_deg"));
    }
}

/// Q = 1 with the toroid: the paper's exact toroidal route (`--method
/// exact`) within 1e-11 (two implementations of one closed form, each root
/// to machine precision; kernel/tests/two_sphere_bond.rs).
#[test]
fn equal_spheres_reproduce_the_papers_exact_route() {
    let two = bond(&["--geometry", "toroid", "--gap-ratio", "0.01"]);
    let paper = bond(&["--method", "exact", "--gap-ratio", "0.01"]);
    for k in [
        "bond_radius_over_dp",
        "liquid_bridge_radius_over_dp",
        "filling_angle_deg",
        "rupture_gap_ratio",
        "f_pk",
    ] {
        let (a, b) = (f(&two, k), f(&paper, k));
        assert!((a / b - 1.0).abs() < 1e-11, "{k}: {a} vs {b}");
    }
    assert_eq!(
        f(&two, "filling_angle_large_deg"),
        f(&two, "filling_angle_small_deg")
    );
    // Past rupture: no bridge, nulls.
    let past = bond(&["--radius-ratio", "0.5", "--gap-ratio", "0.5"]);
    assert_eq!(past["bridge"], false);
    assert!(past["bond_radius_over_dp"].is_null());
}

#[test]
fn out_of_range_ratios_are_refused_naming_the_flag() {
    for q in ["0.001", "1.5", "nan"] {
        let mut a: Vec<&str> = BASE.to_vec();
        a.extend_from_slice(&["--radius-ratio", q, "--gap-ratio", "0", "--json"]);
        let out = run(&a);
        assert_eq!(out.status.code(), Some(2), "{q}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert!(err.contains("--radius-ratio"), "{q}: {err}");
    }
}
