//! The two-sphere bond sizing (kernel/src/sizing_two.rs) against
//! independent routes: the paper's equal-sphere exact toroid
//! ([`BondSizer`] with `ExactToroidal`, a different parametrisation and
//! code) at `Q = 1`, swap symmetry, monotonicity in the gap, the
//! `delta -> 0` limit, the scaling of the pair's pressure with the larger
//! diameter, and (17)-(18) for two radii.

use approx::assert_relative_eq;
use hygrobond_kernel::laplace_young as ly;
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::sizing_two::{
    normal_stiffness_per_area, spheres_of, BridgeGeometry, TwoSphereInputs, TwoSphereSizer,
};
use hygrobond_kernel::{stiffness, Validity};
use proptest::prelude::*;

fn inputs(s: f64, eps: f64, delta: f64, d_ref: f64, geometry: BridgeGeometry) -> TwoSphereInputs {
    TwoSphereInputs {
        saturation: s,
        porosity: eps,
        contact_angle_rad: delta,
        storage_time_h: 12.0,
        t63_h: 12.0,
        solubility: 1.3,
        reference_diameter_m: d_ref,
        geometry,
    }
}

fn sizer(s: f64, eps: f64, delta: f64, d_ref: f64, g: BridgeGeometry) -> TwoSphereSizer {
    TwoSphereSizer::new(inputs(s, eps, delta, d_ref, g), Validity::Strict).unwrap()
}

fn config(cases: u32) -> ProptestConfig {
    ProptestConfig {
        cases,
        ..ProptestConfig::default()
    }
}

proptest! {
    #![proptest_config(config(64))]

    /// Q = 1, delta = 0: the two-radius toroid (closed form in the meniscus
    /// radius, laplace_young/toroid.rs) against the paper's exact toroidal
    /// route (closed form in the filling angle, toroidal.rs, (6)-(8), (14)).
    /// Both solve their root with Brent to machine precision, so they agree
    /// to round-off: 1e-11 relative allows for the conditioning of the
    /// root near rupture (the gaps reach 99 % of the rupture distance, where
    /// d beta / d a grows like 1/sqrt(a_rup - a)); measured: 1e-12 passes.
    #[test]
    fn equal_spheres_toroid_is_the_papers_exact_toroid(
        s in 0.05f64..0.3, eps in 0.3f64..0.5, frac in -0.2f64..0.99, dp in 1e-3f64..1e-2,
    ) {
        let two = sizer(s, eps, 0.0, dp, BridgeGeometry::Toroid);
        let paper = BondSizer::new(
            BondInputs {
                saturation: s,
                porosity: eps,
                contact_angle_rad: 0.0,
                storage_time_h: 12.0,
                t63_h: 12.0,
                solubility: 1.3,
                method: FillingAngleMethod::ExactToroidal,
            },
            Validity::Strict,
        )
        .unwrap();
        prop_assert_eq!(two.f_pk, paper.f_pk);
        prop_assert_eq!(two.radius_factor, paper.radius_factor);
        let a_rup = paper.rupture_gap_ratio;
        let gap = frac * a_rup;
        let r = 0.5 * dp;
        let want = paper.pair(gap).unwrap().unwrap();
        let got = two.pair(r, r, gap * dp).unwrap().unwrap();
        assert_relative_eq!(got.filling_angle_a_rad, want.filling_angle_rad, max_relative = 1e-11);
        assert_relative_eq!(got.filling_angle_b_rad, want.filling_angle_rad, max_relative = 1e-11);
        assert_relative_eq!(got.neck_radius_m, want.liquid_bridge_radius_over_dp * dp, max_relative = 1e-11);
        assert_relative_eq!(got.bond_radius_m, want.bond_radius_over_dp * dp, max_relative = 1e-11);
        assert_relative_eq!(got.liquid_volume_m3, want.liquid_volume_over_dp3 * dp.powi(3), max_relative = 1e-11);
        assert_relative_eq!(two.rupture_gap_m(r, r).unwrap(), a_rup * dp, max_relative = 1e-11);
    }

    /// Exchanging the spheres exchanges the filling angles and changes
    /// nothing else, to the last bit (both solvers parametrise by the
    /// smaller sphere).
    #[test]
    fn swapping_the_spheres_swaps_the_filling_angles(
        q in 0.25f64..1.0, d in 0.0f64..0.6, frac in -0.1f64..0.95, ly_geom in any::<bool>(),
    ) {
        let g = if ly_geom { BridgeGeometry::LaplaceYoung } else { BridgeGeometry::Toroid };
        let z = sizer(0.2, 0.4, d, 0.004, g);
        let (ra, rb) = (0.002, 0.002 * q);
        let gap = frac * z.rupture_gap_m(ra, rb).unwrap();
        let x = z.pair(ra, rb, gap).unwrap().unwrap();
        let y = z.pair(rb, ra, gap).unwrap().unwrap();
        prop_assert_eq!(x.filling_angle_a_rad, y.filling_angle_b_rad);
        prop_assert_eq!(x.filling_angle_b_rad, y.filling_angle_a_rad);
        prop_assert_eq!(x.neck_radius_m, y.neck_radius_m);
        prop_assert_eq!(x.bond_radius_m, y.bond_radius_m);
        prop_assert_eq!(x.liquid_volume_m3, y.liquid_volume_m3);
        prop_assert_eq!(x.pair_f_pk, y.pair_f_pk);
        // The smaller sphere carries the larger filling angle (q < 1).
        if q < 0.99 {
            prop_assert!(x.filling_angle_b_rad > x.filling_angle_a_rad);
        }
    }

    /// At a fixed pressure the stable bridge thins as the gap opens: the
    /// neck and the bond fall, and past rupture there is none. (The volume
    /// does not: at constant pressure it first grows with the gap, to a
    /// maximum near 0.2 a_rup, then falls, for the toroid as for
    /// Laplace-Young and for equal spheres as well; so it is not asserted.)
    #[test]
    fn the_bond_shrinks_as_the_gap_opens(
        q in 0.25f64..1.0, d in 0.0f64..0.6, f1 in -0.1f64..0.98, step in 0.01f64..0.5, ly_geom in any::<bool>(),
    ) {
        let g = if ly_geom { BridgeGeometry::LaplaceYoung } else { BridgeGeometry::Toroid };
        let z = sizer(0.15, 0.4, d, 0.004, g);
        let (ra, rb) = (0.002 * q, 0.002);
        let a_rup = z.rupture_gap_m(ra, rb).unwrap();
        // Below 0.999 a_rup: at a_rup itself the gap's round trip through a/d_L
        // may land past the rupture point.
        let (g1, g2) = (f1 * a_rup, (f1 + step).min(0.999) * a_rup);
        let x = z.pair(ra, rb, g1).unwrap().unwrap();
        let y = z.pair(ra, rb, g2).unwrap().unwrap();
        prop_assert!(y.neck_radius_m < x.neck_radius_m);
        prop_assert!(y.bond_radius_m < x.bond_radius_m);
        prop_assert!(z.pair(ra, rb, a_rup * (1.0 + 1e-6)).unwrap().is_none());
    }
}

/// delta -> 0: the bond at a contact angle of 1e-7 rad lies within
/// 1e-5 relative of the bond at 0 (the derivative in delta is of order 1
/// per radian, so the difference is about 1e-7; the margin is 100x), for
/// both geometries and unequal spheres.
#[test]
fn the_contact_angle_limit_is_continuous() {
    for g in [BridgeGeometry::Toroid, BridgeGeometry::LaplaceYoung] {
        for q in [0.3, 0.6, 1.0] {
            let (ra, rb) = (0.002, 0.002 * q);
            let z0 = sizer(0.2, 0.4, 0.0, 0.004, g);
            let z1 = sizer(0.2, 0.4, 1e-7, 0.004, g);
            for frac in [-0.1, 0.0, 0.5, 0.9] {
                let gap = frac * z0.rupture_gap_m(ra, rb).unwrap();
                let x = z0.pair(ra, rb, gap).unwrap().unwrap();
                let y = z1.pair(ra, rb, gap).unwrap().unwrap();
                assert_relative_eq!(x.bond_radius_m, y.bond_radius_m, max_relative = 1e-5);
                assert_relative_eq!(x.liquid_volume_m3, y.liquid_volume_m3, max_relative = 1e-5);
                assert_relative_eq!(
                    x.filling_angle_b_rad,
                    y.filling_angle_b_rad,
                    max_relative = 1e-5
                );
            }
        }
    }
}

/// One bulk pressure: a pair whose larger sphere is twice the reference
/// diameter sees twice `F_pK`, and its bridge is the kernel's bridge of
/// that pressure over `d_L`; at `d_L = d_ref` the pressure is `F_pK`
/// exactly.
#[test]
fn the_pair_pressure_scales_with_the_larger_diameter() {
    let d_ref = 0.0025;
    for g in [BridgeGeometry::Toroid, BridgeGeometry::LaplaceYoung] {
        let z = sizer(0.2, 0.4, 0.3, d_ref, g);
        let at_ref = z.pair(0.5 * d_ref, 0.3 * d_ref, 0.0).unwrap().unwrap();
        assert_eq!(at_ref.pair_f_pk, z.f_pk);
        let (ra, rb, gap) = (d_ref, 0.6 * d_ref, 1e-5);
        let p = z.pair(ra, rb, gap).unwrap().unwrap();
        assert_eq!(p.pair_f_pk, 2.0 * z.f_pk);
        let (s, d_l) = spheres_of(ra, rb, 0.3).unwrap();
        assert_eq!(d_l, 2.0 * ra);
        let b = match g {
            BridgeGeometry::Toroid => ly::toroid::bridge(2.0 * z.f_pk, &s, gap / d_l),
            BridgeGeometry::LaplaceYoung => ly::bridge(2.0 * z.f_pk, &s, gap / d_l),
        }
        .unwrap()
        .unwrap();
        assert_eq!(p.filling_angle_a_rad, b.filling_angle_a_rad);
        assert_eq!(p.neck_radius_m, b.neck_radius_over_dp * d_l);
        assert_eq!(
            p.bond_radius_m,
            z.radius_factor * (b.neck_radius_over_dp * d_l)
        );
        assert_eq!(p.liquid_volume_m3, b.volume_over_dp3 * d_l * d_l * d_l);
    }
}

/// Laplace-Young and the toroid differ by design (the circular meniscus is
/// an approximation), but little at contact: the neck within 5 % at
/// `a = 0`, the band of the YADE comparison (docs/laplace-young.md: the
/// toroid's force is 2-3 % off at contact); and Laplace-Young's rupture
/// distance is the longer, as measured there (13-22 % for equal spheres).
#[test]
fn laplace_young_and_the_toroid_agree_at_contact_and_differ_at_rupture() {
    for q in [0.25, 0.5, 1.0] {
        let (ra, rb) = (0.003, 0.003 * q);
        let t = sizer(0.2, 0.4, 0.0, 0.006, BridgeGeometry::Toroid);
        let l = sizer(0.2, 0.4, 0.0, 0.006, BridgeGeometry::LaplaceYoung);
        let x = t.pair(ra, rb, 0.0).unwrap().unwrap();
        let y = l.pair(ra, rb, 0.0).unwrap().unwrap();
        assert_relative_eq!(x.neck_radius_m, y.neck_radius_m, max_relative = 0.05);
        assert!(l.rupture_gap_m(ra, rb).unwrap() > t.rupture_gap_m(ra, rb).unwrap());
    }
}

/// (17)-(18) for two radii: `E/(r_a + r_b)`, and for equal spheres the
/// paper's `E/dp` to the last bit.
#[test]
fn normal_stiffness_uses_the_centre_distance() {
    let e = 1.0e8;
    for r in [0.0005, 0.003, 0.0031] {
        assert_eq!(
            normal_stiffness_per_area(e, r, r).unwrap(),
            stiffness::normal_stiffness_per_area(e, 2.0 * r).unwrap()
        );
    }
    assert_relative_eq!(
        normal_stiffness_per_area(e, 0.002, 0.0005).unwrap(),
        1.0e8 / 0.0025,
        max_relative = f64::EPSILON
    );
    assert!(normal_stiffness_per_area(e, 0.0, 0.001).is_err());
    assert!(normal_stiffness_per_area(e, 0.001, f64::NAN).is_err());
}

/// The pair's spheres: the larger at exactly 0.5 over `d_L`, the order kept.
#[test]
fn spheres_of_keeps_the_order_and_scales_by_the_larger() {
    let (s, d) = spheres_of(0.001, 0.004, 0.2).unwrap();
    assert_eq!((s.radius_a, s.radius_b, d), (0.125, 0.5, 0.008));
    let (s, d) = spheres_of(0.004, 0.001, 0.2).unwrap();
    assert_eq!((s.radius_a, s.radius_b, d), (0.5, 0.125, 0.008));
    // Below the solver's Q = 0.01: an error naming the radius ratio.
    let e = spheres_of(0.001, 0.2, 0.0).unwrap_err();
    assert_eq!(e.param, hygrobond_kernel::Param::RadiusRatio);
}

// The two-sphere sizing runs without touching the heap (as
// tests/no_alloc_laplace_young.rs, whose counting allocator this copies:
// only the counting test's own thread counts, proptest's threads allocate).
mod no_alloc {
    use super::*;
    use std::alloc::{GlobalAlloc, Layout, System};
    use std::cell::Cell;
    use std::hint::black_box;
    use std::sync::atomic::{AtomicUsize, Ordering};

    struct Counting;
    static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);
    thread_local! {
        static COUNTED: Cell<bool> = const { Cell::new(false) };
    }
    fn count() {
        if COUNTED.try_with(Cell::get).unwrap_or(false) {
            ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
        }
    }
    // SAFETY: forwards to the system allocator unchanged, only counting calls.
    unsafe impl GlobalAlloc for Counting {
        unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
            count();
            unsafe { System.alloc(layout) }
        }
        unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
            unsafe { System.dealloc(ptr, layout) }
        }
    }
    #[global_allocator]
    static GLOBAL: Counting = Counting;

    #[test]
    fn two_sphere_sizing_does_not_allocate() {
        COUNTED.with(|c| c.set(true));
        let before = ALLOCATIONS.load(Ordering::SeqCst);
        for g in [BridgeGeometry::Toroid, BridgeGeometry::LaplaceYoung] {
            for (s, d, ra, rb, gap) in [
                (0.3, 0.0, 0.003, 0.003, 0.0),
                (0.1, 0.5, 0.002, 0.0005, 1e-5),
                (0.5, 0.0, 0.002, 0.0, 0.0),
                (f64::NAN, 0.0, 0.002, 0.001, 0.0),
                (0.2, 0.0, 0.002, 0.001, 1.0),
            ] {
                let z = TwoSphereSizer::new(inputs(s, 0.4, d, 0.004, g), Validity::Permissive);
                if let Ok(z) = black_box(z) {
                    let _ = black_box(z.pair(ra, rb, gap));
                    let _ = black_box(z.rupture_gap_m(ra, rb));
                }
                let _ = black_box(normal_stiffness_per_area(1e8, ra, rb));
            }
        }
        let after = ALLOCATIONS.load(Ordering::SeqCst);
        assert_eq!(after - before, 0);
        let v: Vec<u8> = black_box(Vec::with_capacity(16));
        assert!(ALLOCATIONS.load(Ordering::SeqCst) > after);
        drop(v);
    }
}
