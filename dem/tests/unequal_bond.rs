//! The engine's bond creation for unequal spheres and both bridge
//! geometries against the kernel called directly: a two-particle world
//! gets the kernel's two-sphere bond (R_B, k_N, k_T, liquid volume) to the
//! last bit; equal spheres of the reference size keep the paper's route;
//! the cubic refuses a contact angle before the fill, with its key.

use hygrobond_dem::bonding::{create_bonds, BondingPlan};
use hygrobond_dem::config::{BondConfig, BridgeGeometry, Config, MoistureConfig};
use hygrobond_dem::law::ContactModel;
use hygrobond_dem::state::Material;
use hygrobond_dem::{Vec3, World};
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::sizing_two::{self, TwoSphereInputs, TwoSphereSizer};
use hygrobond_kernel::stiffness;
use hygrobond_kernel::Validity;

const E: f64 = 1.0e8;
const EPS: f64 = 0.42;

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

fn config(geometry: BridgeGeometry) -> Config {
    let mut c = Config::default();
    c.run.bond.bridge_geometry = geometry;
    c.run.moisture.porosity = EPS;
    c
}

/// The kernel's two-sphere sizer for the default bulk state (S = 0.3,
/// t = t63, L = 1) at reference diameter `d_ref`.
fn kernel_two(geometry: sizing_two::BridgeGeometry, d_ref: f64) -> TwoSphereSizer {
    TwoSphereSizer::new(
        TwoSphereInputs {
            saturation: 0.3,
            porosity: EPS,
            contact_angle_rad: 0.0,
            storage_time_h: 12.0,
            t63_h: 12.0,
            solubility: 1.0,
            reference_diameter_m: d_ref,
            geometry,
        },
        Validity::Strict,
    )
    .unwrap()
}

/// A two-particle world of unequal spheres: the engine's bond is the
/// kernel's two-sphere bond, the same operations in the same order, so
/// equal to the last bit; d_ref is the pair's Sauter mean diameter.
#[test]
fn unequal_spheres_get_the_kernels_two_sphere_bond() {
    for (g, kg) in [
        (BridgeGeometry::Toroid, sizing_two::BridgeGeometry::Toroid),
        (
            BridgeGeometry::LaplaceYoung,
            sizing_two::BridgeGeometry::LaplaceYoung,
        ),
    ] {
        let (ri, rj) = (0.002, 0.0012);
        let gap = 2.0e-5;
        let w = pair_world(ri, rj, gap);
        let s = create_bonds(&config(g), &w, EPS).unwrap();
        assert_eq!(s.bonds.len(), 1, "{g}");
        let b = &s.bonds[0];
        let d32 = 2.0 * (ri.powi(3) + rj.powi(3)) / (ri * ri + rj * rj);
        let d_ref = BondingPlan::reference_diameter(&[ri, rj]);
        approx::assert_relative_eq!(d_ref, d32, max_relative = 4.0 * f64::EPSILON); // summation order
        let gap_engine = (w.particles.pos[1] - w.particles.pos[0]).norm() - ri - rj;
        let k = kernel_two(kg, d_ref)
            .pair(ri, rj, gap_engine)
            .unwrap()
            .unwrap();
        assert_eq!(b.radius, k.bond_radius_m, "{g}");
        assert_eq!(b.liquid_volume, k.liquid_volume_m3, "{g}");
        assert_eq!(
            b.kn_per_area,
            sizing_two::normal_stiffness_per_area(E, ri, rj).unwrap()
        );
        assert_eq!(b.kn_per_area, E / (ri + rj));
        assert_eq!(b.ks_per_area, E / (2.0 * k.bond_radius_m));
        assert_eq!(s.liquid_volume_m3, k.liquid_volume_m3);
    }
}

/// Equal spheres under the toroid (the default) take the paper's route,
/// bit for bit (`BondSizer` with the cubic, dp = 2r); under Laplace-Young
/// they take the kernel's Laplace-Young bridge.
#[test]
fn equal_spheres_keep_the_papers_route_under_the_toroid() {
    let r = 0.003;
    let gap = 3.0e-5;
    let w = pair_world(r, r, gap);
    let gap_engine = (w.particles.pos[1] - w.particles.pos[0]).norm() - 2.0 * r;
    let s = create_bonds(&config(BridgeGeometry::Toroid), &w, EPS).unwrap();
    let paper = BondSizer::new(
        BondInputs {
            saturation: 0.3,
            porosity: EPS,
            contact_angle_rad: 0.0,
            storage_time_h: 12.0,
            t63_h: 12.0,
            solubility: 1.0,
            method: FillingAngleMethod::Cubic,
        },
        Validity::Strict,
    )
    .unwrap();
    let dp = 2.0 * r;
    let pb = paper.pair(gap_engine / dp).unwrap().unwrap();
    let b = &s.bonds[0];
    assert_eq!(b.radius, pb.bond_radius_over_dp * dp);
    assert_eq!(
        b.kn_per_area,
        stiffness::normal_stiffness_per_area(E, dp).unwrap()
    );
    assert_eq!(b.liquid_volume, pb.liquid_volume_over_dp3 * dp.powi(3));

    let s = create_bonds(&config(BridgeGeometry::LaplaceYoung), &w, EPS).unwrap();
    let k = kernel_two(sizing_two::BridgeGeometry::LaplaceYoung, dp)
        .pair(r, r, gap_engine)
        .unwrap()
        .unwrap();
    assert_eq!(s.bonds[0].radius, k.bond_radius_m);
    // Laplace-Young's neck at this gap lies within 5 % of the toroid's
    // (the kernel's own comparison, tests/two_sphere_bond.rs).
    approx::assert_relative_eq!(k.bond_radius_m, b.radius, max_relative = 0.05);
}

/// Equal spheres of another size than the reference take the two-sphere
/// route at their own pressure `F_pK d/d_ref`: in a packing of two sizes,
/// the pair of small spheres sees half the pressure of the reference.
#[test]
fn equal_spheres_off_the_reference_size_see_the_bulk_pressure() {
    let plan = BondingPlan::new(
        &MoistureConfig {
            porosity: EPS,
            ..MoistureConfig::default()
        },
        &BondConfig::default(),
        EPS,
        E,
    )
    .unwrap()
    .with_reference_diameter(0.004)
    .unwrap();
    let r = 0.001;
    let b = plan.bond_for(0, 1, r, r, 0.0).unwrap().unwrap();
    let k = kernel_two(sizing_two::BridgeGeometry::Toroid, 0.004)
        .pair(r, r, 0.0)
        .unwrap()
        .unwrap();
    assert_eq!(k.pair_f_pk, 0.5 * plan.sizer().f_pk);
    assert_eq!(b.radius, k.bond_radius_m);
    // Without a reference diameter an unequal pair is refused, naming it.
    let bare =
        BondingPlan::new(&MoistureConfig::default(), &BondConfig::default(), EPS, E).unwrap();
    let e = bare
        .bond_for(0, 1, 0.002, 0.001, 0.0)
        .unwrap_err()
        .to_string();
    assert!(e.contains("reference diameter"), "{e}");
}

/// Swapping the two spheres of the world gives the same bond.
#[test]
fn the_order_of_the_spheres_does_not_matter() {
    for g in [BridgeGeometry::Toroid, BridgeGeometry::LaplaceYoung] {
        let a = create_bonds(&config(g), &pair_world(0.002, 0.001, 1e-5), EPS).unwrap();
        let b = create_bonds(&config(g), &pair_world(0.001, 0.002, 1e-5), EPS).unwrap();
        let (x, y) = (&a.bonds[0], &b.bonds[0]);
        // Positions differ in rounding (the centre distance is summed in
        // another order), so 1e-9 relative: the bond radius varies like
        // the gap, by about 1e-16 m here.
        approx::assert_relative_eq!(x.radius, y.radius, max_relative = 1e-9);
        assert_eq!(x.kn_per_area, y.kn_per_area);
    }
}

/// The cubic holds at delta = 0 only: with a contact angle the default
/// refuses before any work, naming the key; Laplace-Young or the exact
/// toroid accept it.
#[test]
fn the_cubic_refuses_a_contact_angle_and_laplace_young_takes_it() {
    let mut c = Config::default();
    c.run.moisture.contact_angle_deg = 20.0;
    let e = hygrobond_dem::experiment::preflight::check_model(&c)
        .unwrap_err()
        .to_string();
    assert!(e.contains("moisture.contact_angle_deg"), "{e}");
    c.run.bond.bridge_geometry = BridgeGeometry::LaplaceYoung;
    hygrobond_dem::experiment::preflight::check_model(&c).unwrap();
    c.run.moisture.porosity = EPS;
    let w = pair_world(0.002, 0.0015, 1e-5);
    let s = create_bonds(&c, &w, EPS).unwrap();
    assert_eq!(s.bonds.len(), 1);
}

/// The recovered saturation's liquid (`BondSummary::liquid_volume_m3`, over
/// the pore volume in `uct`) sums the two-sphere volumes of every bond:
/// three unequal spheres, each pair within range (three bonds, three
/// different pairs of radii), and a fourth far away (no bond). Each bond's
/// volume is the kernel's two-sphere volume of its pair at its gap, and the
/// summary is their sum in the order of the bonds, to the last bit.
#[test]
fn the_recovered_liquid_sums_the_two_sphere_volumes() {
    let (ra, rb, rc, g): (f64, f64, f64, f64) = (0.002, 0.0012, 0.0016, 2.0e-5);
    // C in the plane, at centre distances ra + rc + g from A and rb + rc + g from B.
    let (dab, dac, dbc) = (ra + rb + g, ra + rc + g, rb + rc + g);
    let cx = (dab * dab + dac * dac - dbc * dbc) / (2.0 * dab);
    let cy = (dac * dac - cx * cx).sqrt();
    for (g_, kg) in [
        (BridgeGeometry::Toroid, sizing_two::BridgeGeometry::Toroid),
        (
            BridgeGeometry::LaplaceYoung,
            sizing_two::BridgeGeometry::LaplaceYoung,
        ),
    ] {
        let mut w = World::new(vec![material()], ContactModel::hertz_mindlin(), 0.0006);
        w.add_sphere(Vec3::new(0.0, 0.0, 0.0), ra, 0);
        w.add_sphere(Vec3::new(dab, 0.0, 0.0), rb, 0);
        w.add_sphere(Vec3::new(cx, cy, 0.0), rc, 0);
        w.add_sphere(Vec3::new(0.0, 0.0, 0.05), 0.0014, 0);
        let s = create_bonds(&config(g_), &w, EPS).unwrap();
        assert_eq!(s.bonds.len(), 3, "{g_}");
        let p = &w.particles;
        let d_ref = BondingPlan::reference_diameter(&p.radius);
        let k = kernel_two(kg, d_ref);
        let mut sum = 0.0;
        for b in &s.bonds {
            let (i, j) = (b.i as usize, b.j as usize);
            let gap = (p.pos[j] - p.pos[i]).norm() - p.radius[i] - p.radius[j];
            let kb = k.pair(p.radius[i], p.radius[j], gap).unwrap().unwrap();
            assert_eq!(b.liquid_volume, kb.liquid_volume_m3, "{g_} ({i}, {j})");
            assert!(kb.liquid_volume_m3 > 0.0);
            sum += kb.liquid_volume_m3;
        }
        assert_eq!(s.liquid_volume_m3, sum, "{g_}");
    }
}
