//! A storage history (`[storage]`) on the two-sphere route: pairs of
//! unequal spheres (both geometries) and every pair under Laplace-Young
//! get each piece's `R2` from the kernel's `TwoSphereSizer` (the neck) at
//! the piece's saturation, integrated by the kernel's equivalent-time rule;
//! a one-point history is the constant path to the last bit.

use hygrobond_dem::bonding::{create_bonds, BondingPlan};
use hygrobond_dem::config::Config;
use hygrobond_dem::law::ContactModel;
use hygrobond_dem::state::{Bond, Material};
use hygrobond_dem::{Vec3, World};
use hygrobond_kernel::history::{self, Piece, TABLE_4};
use hygrobond_kernel::sizing_two::{self, TwoSphereInputs, TwoSphereSizer};
use hygrobond_kernel::{bond, Validity};

const E: f64 = 1.0e8;
const EPS: f64 = 0.42;
const RI: f64 = 0.002;
const RJ: f64 = 0.0012;
const GAP: f64 = 2.0e-5;

fn material() -> Material {
    Material {
        density: 1330.0,
        youngs_modulus: E,
        poisson_ratio: 0.25,
        restitution: 0.5,
        sliding_friction: 0.27,
        rolling_friction: 0.11,
        rolling_damping: 0.3,
    }
}

/// Two spheres of radii `ri`, `rj` on the x axis at surface gap `gap`.
fn pair_world(ri: f64, rj: f64, gap: f64) -> World {
    let mut w = World::new(vec![material()], ContactModel::hertz_mindlin(), 0.0006);
    w.add_sphere(Vec3::new(0.0, 0.0, 0.0), ri, 0);
    w.add_sphere(Vec3::new(ri + rj + gap, 0.0, 0.0), rj, 0);
    w
}

fn bonds(toml: &str, w: &World) -> Vec<Bond> {
    let mut c = Config::load(Some(toml), &[]).unwrap();
    c.packing.particles.youngs_modulus_pa = E;
    create_bonds(&c, w, EPS).unwrap().bonds
}

fn same(a: &[Bond], b: &[Bond]) {
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b) {
        assert_eq!((x.i, x.j), (y.i, y.j));
        assert_eq!(x.radius.to_bits(), y.radius.to_bits());
        assert_eq!(x.kn_per_area.to_bits(), y.kn_per_area.to_bits());
        assert_eq!(x.ks_per_area.to_bits(), y.ks_per_area.to_bits());
        assert_eq!(x.liquid_volume.to_bits(), y.liquid_volume.to_bits());
    }
}

const GEOMETRIES: [(&str, sizing_two::BridgeGeometry); 2] = [
    ("toroid", sizing_two::BridgeGeometry::Toroid),
    ("laplace-young", sizing_two::BridgeGeometry::LaplaceYoung),
];

/// A one-point history (saturation held, T = 20 °C) is the constant path
/// at `bond.temperature_c = 20`, to the last bit: unequal spheres under
/// both geometries, and equal spheres under Laplace-Young.
#[test]
fn a_constant_history_is_the_two_sphere_constant_path_bit_for_bit() {
    for (g, _) in GEOMETRIES {
        for (ri, rj) in [(RI, RJ), (0.003, 0.003)] {
            if g == "toroid" && ri == rj {
                continue; // the paper's route: tests/storage_history.rs
            }
            let w = pair_world(ri, rj, GAP);
            let constant = bonds(
                &format!("[bond]\ntemperature_c = 20\nbridge_geometry = \"{g}\"\n"),
                &w,
            );
            assert_eq!(constant.len(), 1, "{g}");
            let one = bonds(
                &format!(
                    "[bond]\nbridge_geometry = \"{g}\"\n[storage]\nmoisture = \"saturation\"\n\
                     history = [{{ time_h = 0, rh_pct = 60, temperature_c = 20 }}]\n"
                ),
                &w,
            );
            same(&constant, &one);
            // Not the paper's equal-sphere stiffness: k_N = E/(r_i + r_j).
            assert_eq!(one[0].kn_per_area, E / (ri + rj));
        }
    }
}

/// A step change of humidity and temperature (isotherm): the engine's bond
/// between unequal spheres is the kernel's equivalent-time composition of
/// the two pieces, each `R2` the neck of the kernel's two-sphere bridge at
/// the piece's saturation (Table 4 and (16)), each `L` Table 3's; the
/// liquid volume is the last piece's.
#[test]
fn a_two_piece_history_is_the_kernels_two_sphere_composition() {
    let w = pair_world(RI, RJ, GAP);
    let gap = (w.particles.pos[1] - w.particles.pos[0]).norm() - RI - RJ;
    let d_ref = BondingPlan::reference_diameter(&[RI, RJ]);
    for (g, kg) in GEOMETRIES {
        let b = bonds(
            &format!(
                "[bond]\nbridge_geometry = \"{g}\"\nfilling_angle_method = \"exact\"\n\
                 validity = \"permissive\"\n\
                 [storage]\nhistory = [{{ time_h = 0, rh_pct = 55, temperature_c = 15 }},\n\
                 {{ time_h = 5, rh_pct = 70, temperature_c = 35 }}]\n"
            ),
            &w,
        );
        let neck = |rh: f64, t: f64| {
            let s = TABLE_4.saturation(rh, t, EPS, 1330.0).unwrap();
            let z = TwoSphereSizer::new(
                TwoSphereInputs {
                    saturation: s,
                    porosity: EPS,
                    contact_angle_rad: 0.0,
                    storage_time_h: 12.0,
                    t63_h: 12.0,
                    solubility: 1.0,
                    reference_diameter_m: d_ref,
                    geometry: kg,
                },
                Validity::Permissive,
            )
            .unwrap();
            let p = z.pair(RI, RJ, gap).unwrap().expect("a bridge at this gap");
            (p.neck_radius_m, p.liquid_volume_m3)
        };
        let piece = |d, rh, t| Piece {
            duration_h: d,
            t63_h: 12.0,
            solubility: bond::solubility(t).unwrap(),
            liquid_bridge_radius: neck(rh, t).0,
        };
        let rb = history::bond_radius([piece(5.0, 55.0, 15.0), piece(7.0, 70.0, 35.0)]).unwrap();
        assert_eq!(b.len(), 1, "{g}");
        // The same operations in the same order: equal to the last bit.
        assert_eq!(b[0].radius, rb, "{g}");
        assert_eq!(b[0].liquid_volume, neck(70.0, 35.0).1, "{g}");
        assert_eq!(b[0].kn_per_area, E / (RI + RJ), "{g}");
        assert_eq!(b[0].ks_per_area, E / (2.0 * rb), "{g}");
        // Between the two constant histories' radii, and not equal to either.
        let lo = history::bond_radius([piece(12.0, 55.0, 15.0)]).unwrap();
        let hi = history::bond_radius([piece(12.0, 70.0, 35.0)]).unwrap();
        assert!(lo < rb && rb < hi, "{g}: {lo} < {rb} < {hi}");
    }
}

/// A piece whose saturation the model refuses names the piece and its
/// conditions on the two-sphere route too (strict policy, S from the
/// isotherm far below the model's range).
#[test]
fn a_refused_piece_is_named_on_the_two_sphere_route() {
    let w = pair_world(RI, RJ, GAP);
    let c = Config::load(
        Some(
            "[bond]\nbridge_geometry = \"laplace-young\"\n\
             [storage]\nhistory = [{ time_h = 0, rh_pct = 55, temperature_c = 15 }]\n",
        ),
        &[],
    )
    .unwrap();
    let e = match create_bonds(&c, &w, EPS) {
        Ok(_) => panic!("S below the model's range under the strict policy was accepted"),
        Err(e) => e.to_string(),
    };
    assert!(
        e.starts_with("storage.history") && e.contains("RH = 55 %") && e.contains("saturation"),
        "{e}"
    );
}
