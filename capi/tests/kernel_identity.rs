//! The C ABI returns the kernel's numbers bit for bit (random inputs), its
//! array calls equal its scalar call, and one sizer shared by threads gives
//! the serial results.

use hygrobond_c::*;
use hygrobond_kernel::laplace_young as ly;
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::{capillary, filling, toroidal, Validity};
use proptest::prelude::*;
use std::ptr::null_mut;

fn c_inputs(s: f64, eps: f64, delta_deg: f64, t: f64, t63: f64, exact: bool) -> HbBondInputs {
    HbBondInputs {
        saturation: s,
        porosity: eps,
        contact_angle_deg: delta_deg,
        storage_time_h: t,
        t63_h: t63,
        solubility: 1.0,
        temperature_c: 0.0,
        solubility_source: HB_SOLUBILITY_GIVEN,
        method: exact as u32,
        validity: HB_VALIDITY_STRICT,
    }
}

fn kernel_sizer(i: &HbBondInputs) -> Result<BondSizer, hygrobond_kernel::KernelError> {
    let inputs = BondInputs {
        saturation: i.saturation,
        porosity: i.porosity,
        contact_angle_rad: i.contact_angle_deg.to_radians(),
        storage_time_h: i.storage_time_h,
        t63_h: i.t63_h,
        solubility: i.solubility,
        method: if i.method == HB_METHOD_EXACT {
            FillingAngleMethod::ExactToroidal
        } else {
            FillingAngleMethod::Cubic
        },
    };
    BondSizer::new(inputs, Validity::Strict)
}

fn new_sizer(i: &HbBondInputs) -> *mut HbBondSizer {
    let mut s = null_mut();
    // SAFETY: valid pointers.
    unsafe { hb_bond_sizer_new(i, &mut s, null_mut()) };
    s
}

/// The status the C ABI must return for a kernel error.
fn status_of(e: &hygrobond_kernel::KernelError) -> HbStatus {
    match e.kind {
        hygrobond_kernel::ErrorKind::OutOfRange => HB_ERR_OUT_OF_RANGE,
        hygrobond_kernel::ErrorKind::OutsideModelValidity => HB_ERR_OUTSIDE_MODEL_VALIDITY,
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn pair_is_the_kernels(
        s in 0.05f64..0.3, eps in 0.3f64..0.5, gaps in prop::collection::vec(-0.02f64..0.2, 1..40),
        t in 0.0f64..48.0, t63 in 0.5f64..24.0, exact: bool, delta in 0.0f64..40.0,
    ) {
        let inputs = c_inputs(s, eps, if exact { delta } else { 0.0 }, t, t63, exact);
        // Some random states lie outside the model (F_pK < 0): then both reject them.
        let sizer = new_sizer(&inputs);
        let kernel = match kernel_sizer(&inputs) {
            Ok(k) => k,
            Err(e) => {
                let mut err = HbError { status: 0, index: 0, value: 0.0, min: 0.0, max: 0.0, min_inclusive: 0, max_inclusive: 0, parameter: [0; 32], message: [0; 256] };
                let mut p = null_mut();
                prop_assert_eq!(unsafe { hb_bond_sizer_new(&inputs, &mut p, &mut err) }, status_of(&e));
                prop_assert!(sizer.is_null() && p.is_null());
                prop_assert_eq!(err.value.to_bits(), e.value.to_bits());
                return Ok(());
            }
        };
        let mut info = HbSizerInfo::default();
        unsafe { hb_bond_sizer_info(sizer, &mut info, null_mut()) };
        prop_assert_eq!(info.f_pk.to_bits(), kernel.f_pk.to_bits());
        prop_assert_eq!(info.rupture_gap_ratio.to_bits(), kernel.rupture_gap_ratio.to_bits());
        // The cubic's branch ends above some overlaps: keep the gaps the kernel accepts.
        let gaps: Vec<f64> = gaps.into_iter().filter(|&g| kernel.pair(g).is_ok()).collect();
        let mut arr = vec![HbPairBond::default(); gaps.len()];
        let mut radii = vec![0.0; gaps.len()];
        unsafe {
            prop_assert_eq!(hb_bond_sizer_pairs(sizer, gaps.as_ptr(), gaps.len(), arr.as_mut_ptr(), null_mut()), HB_OK);
            prop_assert_eq!(hb_bond_sizer_bond_radii(sizer, gaps.as_ptr(), gaps.len(), radii.as_mut_ptr(), null_mut()), HB_OK);
        }
        for (k, &g) in gaps.iter().enumerate() {
            let mut c = HbPairBond::default();
            prop_assert_eq!(unsafe { hb_bond_sizer_pair(sizer, g, &mut c, null_mut()) }, HB_OK);
            prop_assert_eq!(arr[k], c);
            match kernel.pair(g).expect("filtered") {
                Some(p) => {
                    prop_assert_eq!(c.bridge, 1);
                    prop_assert_eq!(c.filling_angle_deg.to_bits(), p.filling_angle_rad.to_degrees().to_bits());
                    prop_assert_eq!(c.bond_radius_over_dp.to_bits(), p.bond_radius_over_dp.to_bits());
                    prop_assert_eq!(radii[k].to_bits(), p.bond_radius_over_dp.to_bits());
                    prop_assert_eq!(c.liquid_bridge_radius_over_dp.to_bits(), p.liquid_bridge_radius_over_dp.to_bits());
                    prop_assert_eq!(c.liquid_volume_over_dp3.to_bits(), p.liquid_volume_over_dp3.to_bits());
                }
                None => prop_assert_eq!((c, radii[k]), (HbPairBond::default(), 0.0)),
            }
        }
        unsafe { hb_bond_sizer_free(sizer) };
    }

    #[test]
    fn bulk_state_and_toroid_are_the_kernels(
        s in 0.05f64..0.3, eps in 0.3f64..0.5, delta in 0.0f64..40.0, gap in -0.02f64..0.2,
    ) {
        let mut b = HbBulkState::default();
        let status = unsafe { hb_bulk_state(s, eps, delta, HB_VALIDITY_STRICT, &mut b, null_mut()) };
        let d = delta.to_radians();
        let beta = filling::mean_filling_angle(s, eps, d, None, Validity::Strict).unwrap().value;
        let f = match capillary::bulk_pressure(beta, d) {
            Ok(f) => f,
            Err(e) => {
                prop_assert_eq!(status, status_of(&e));
                return Ok(());
            }
        };
        prop_assert_eq!(status, HB_OK);
        prop_assert_eq!(b.f_pk.to_bits(), f.to_bits());
        prop_assert_eq!(b.mean_filling_angle_deg.to_bits(), beta.to_degrees().to_bits());
        let mut t = HbToroidalBridge::default();
        let status = unsafe { hb_toroidal_bridge(f, gap, delta, &mut t, null_mut()) };
        let exact = toroidal::bridge(f, gap, d);
        prop_assert_eq!(status, exact.as_ref().map_or_else(status_of, |_| HB_OK));
        match exact.unwrap_or(None) {
            Some(k) => {
                prop_assert_eq!(t.r2_over_dp.to_bits(), k.radii.r2.to_bits());
                prop_assert_eq!(t.force_over_pi_gamma_dp.to_bits(), k.force_over_pi_gamma_dp.to_bits());
                prop_assert_eq!(t.volume_over_dp3.to_bits(), k.volume_over_dp3.to_bits());
            }
            None => prop_assert_eq!(t, HbToroidalBridge::default()),
        }
    }
}

#[test]
fn one_sizer_shared_by_threads_gives_the_serial_results() {
    let inputs = c_inputs(0.3, 0.46, 0.0, 12.0, 12.0, true);
    let sizer = new_sizer(&inputs) as usize; // shared read-only; usize to cross threads
    let gaps: Vec<f64> = (0..4000)
        .map(|k| -0.01 + 0.14 * k as f64 / 4000.0)
        .collect();
    let serial: Vec<HbPairBond> = gaps
        .iter()
        .map(|&g| {
            let mut o = HbPairBond::default();
            unsafe { hb_bond_sizer_pair(sizer as *const _, g, &mut o, null_mut()) };
            o
        })
        .collect();
    std::thread::scope(|scope| {
        for part in 0..4 {
            let (gaps, serial) = (&gaps, &serial);
            scope.spawn(move || {
                for k in (part..gaps.len()).step_by(4) {
                    let mut o = HbPairBond::default();
                    unsafe { hb_bond_sizer_pair(sizer as *const _, gaps[k], &mut o, null_mut()) };
                    assert_eq!(o, serial[k]);
                }
            });
        }
    });
    unsafe { hb_bond_sizer_free(sizer as *mut _) };
}

/// The kernel's two-sphere bridge (sphere A the larger), as `hygrobond bridge --geometry`.
fn kernel_two_sphere(
    toroid: bool,
    q: f64,
    delta_deg: f64,
    f: f64,
    gap: f64,
) -> Result<(Option<ly::Bridge>, f64), hygrobond_kernel::KernelError> {
    let s = ly::Spheres::from_ratio(q, delta_deg.to_radians())?;
    Ok(if toroid {
        (
            ly::toroid::bridge(f, &s, gap)?,
            ly::toroid::rupture(f, &s)?.gap_ratio,
        )
    } else {
        (ly::bridge(f, &s, gap)?, ly::rupture(f, &s)?.gap_ratio)
    })
}

proptest! {
    // Each Laplace-Young case is two exact solves (~0.2 ms): 64 cases.
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn two_sphere_bridge_is_the_kernels(
        toroid in any::<bool>(), q in 0.2f64..1.0, delta in 0.0f64..45.0,
        f in 0.05f64..20.0, gap in -0.03f64..0.3,
    ) {
        let mut c = HbTwoSphereBridge::default();
        let geometry = if toroid { HB_GEOMETRY_TOROID } else { HB_GEOMETRY_LAPLACE_YOUNG };
        let status = unsafe { hb_two_sphere_bridge(geometry, q, delta, f, gap, &mut c, null_mut()) };
        let (b, rupture) = match kernel_two_sphere(toroid, q, delta, f, gap) {
            Ok(k) => k,
            Err(e) => {
                prop_assert_eq!(status, status_of(&e));
                return Ok(());
            }
        };
        prop_assert_eq!(status, HB_OK);
        prop_assert_eq!(c.rupture_gap_ratio.to_bits(), rupture.to_bits());
        prop_assert_eq!(c.has_rupture, 1);
        prop_assert_eq!(c.f_pk.to_bits(), f.to_bits());
        match b {
            Some(k) => {
                prop_assert_eq!((c.bridge, c.stable), (1, 1));
                let bits = |x: f64| x.to_bits();
                prop_assert_eq!(bits(c.filling_angle_large_deg), bits(k.filling_angle_a_rad.to_degrees()));
                prop_assert_eq!(bits(c.filling_angle_small_deg), bits(k.filling_angle_b_rad.to_degrees()));
                prop_assert_eq!(bits(c.neck_radius_over_dp), bits(k.neck_radius_over_dp));
                prop_assert_eq!(bits(c.volume_over_dp3), bits(k.volume_over_dp3));
                prop_assert_eq!(bits(c.force_over_pi_gamma_dp), bits(k.force_over_pi_gamma_dp));
            }
            None => {
                prop_assert_eq!((c.bridge, c.stable), (0, 0));
                prop_assert_eq!(c.filling_angle_large_deg, 0.0);
            }
        }
    }
}

proptest! {
    // Each case is a Brent search in F_pK over exact solves (~10 ms): 16 cases.
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn laplace_young_bridge_for_volume_is_the_kernels(
        q in 0.2f64..1.0, delta in 0.0f64..45.0, v in 1e-4f64..2e-2, gap in -0.02f64..0.2,
    ) {
        let mut c = HbTwoSphereBridge::default();
        let status = unsafe {
            hb_laplace_young_bridge_for_volume(q, delta, v, gap, &mut c, null_mut())
        };
        let kernel = ly::Spheres::from_ratio(q, delta.to_radians()).and_then(|s| {
            Ok((ly::bridge_for_volume(v, &s, gap)?, ly::rupture_for_volume(v, &s)?))
        });
        let (b, r) = match kernel {
            Ok(k) => k,
            Err(e) => {
                prop_assert_eq!(status, status_of(&e));
                return Ok(());
            }
        };
        prop_assert_eq!(status, HB_OK);
        prop_assert_eq!(c.has_rupture, r.is_some() as u32);
        prop_assert_eq!(c.rupture_gap_ratio.to_bits(), r.map_or(0.0, |r| r.gap_ratio).to_bits());
        prop_assert_eq!(c.bridge, b.is_some() as u32);
        if let Some(k) = b {
            let bits = |x: f64| x.to_bits();
            prop_assert_eq!(bits(c.f_pk), bits(k.f_pk));
            prop_assert_eq!(bits(c.filling_angle_small_deg), bits(k.filling_angle_b_rad.to_degrees()));
            prop_assert_eq!(bits(c.volume_over_dp3), bits(k.volume_over_dp3));
            prop_assert_eq!(bits(c.force_over_pi_gamma_dp), bits(k.force_over_pi_gamma_dp));
        }
    }

    /// The table's bridge through the C ABI is the kernel's `table::lookup`,
    /// bit for bit, and within 1e-5 rad of the exact bridge through the C ABI
    /// (the fast path's target, docs/laplace-young.md).
    #[test]
    fn laplace_young_table_bridge_is_the_kernels(
        q in 0.2f64..1.0, delta in 0.0f64..42.0, f in 0.05f64..20.0, frac in -0.1f64..1.05,
    ) {
        let d = delta.to_radians().min(ly::table::DELTA_RANGE.max);
        let rupture = ly::table::rupture_gap_ratio(f, q, d);
        let gap = match rupture {
            Ok(r) => -0.01 + frac * (r + 0.01),
            Err(_) => 0.01,
        };
        let mut c = HbFastBridge::default();
        let status = unsafe { hb_laplace_young_table_bridge(q, delta, f, gap, &mut c, null_mut()) };
        let kernel = if delta > 40.0 {
            prop_assert_eq!(status, HB_ERR_OUT_OF_RANGE);
            return Ok(());
        } else {
            ly::table::lookup(f, q, d, gap)
        };
        let b = match kernel {
            Ok(k) => k,
            Err(e) => {
                prop_assert_eq!(status, status_of(&e));
                return Ok(());
            }
        };
        prop_assert_eq!(status, HB_OK);
        let bits = |x: f64| x.to_bits();
        match b {
            Some(k) => {
                prop_assert_eq!((c.bridge, c.exact), (1, k.exact as u32));
                prop_assert_eq!(bits(c.filling_angle_large_deg), bits(k.filling_angle_large_rad.to_degrees()));
                prop_assert_eq!(bits(c.filling_angle_small_deg), bits(k.filling_angle_small_rad.to_degrees()));
                prop_assert_eq!(bits(c.force_over_pi_gamma_dp), bits(k.force_over_pi_gamma_dp));
                prop_assert_eq!(bits(c.rupture_gap_ratio), bits(k.rupture_gap_ratio));
                let mut x = HbTwoSphereBridge::default();
                let s = unsafe {
                    hb_two_sphere_bridge(HB_GEOMETRY_LAPLACE_YOUNG, q, delta, f, gap, &mut x, null_mut())
                };
                prop_assert_eq!((s, x.bridge), (HB_OK, 1));
                let e = (c.filling_angle_small_deg - x.filling_angle_small_deg).abs()
                    .max((c.filling_angle_large_deg - x.filling_angle_large_deg).abs());
                prop_assert!(e.to_radians() <= 1e-5, "angle error {e:e} deg");
            }
            None => {
                prop_assert_eq!(c.bridge, 0);
                prop_assert_eq!(bits(c.rupture_gap_ratio), bits(rupture.unwrap()));
            }
        }
    }
}

proptest! {
    // Each Laplace-Young case is two exact solves (~0.2 ms): 64 cases.
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// `hb_two_sphere_bond` is the kernel's `TwoSphereSizer::new(..).pair(..)`
    /// and `.rupture_gap_m(..)` bit for bit, or fails with the kernel's status.
    #[test]
    fn two_sphere_bond_is_the_kernels(
        toroid in any::<bool>(), permissive in any::<bool>(),
        s in 0.01f64..0.25, eps in 0.3f64..0.6, delta in 0.0f64..45.0,
        t in 0.0f64..48.0, t63 in 1.0f64..48.0, l in 0.2f64..1.5,
        d_ref in 1.0e-4f64..2.0e-3, ra in 1.0e-4f64..1.0e-3, rb in 1.0e-4f64..1.0e-3,
        gap in -2.0e-5f64..2.0e-4,
    ) {
        use hygrobond_kernel::sizing_two::{BridgeGeometry, TwoSphereInputs, TwoSphereSizer};
        let c_in = HbTwoSphereInputs {
            saturation: s, porosity: eps, contact_angle_deg: delta, storage_time_h: t,
            t63_h: t63, solubility: l, reference_diameter_m: d_ref,
            geometry: if toroid { HB_GEOMETRY_TOROID } else { HB_GEOMETRY_LAPLACE_YOUNG },
            validity: if permissive { HB_VALIDITY_PERMISSIVE } else { HB_VALIDITY_STRICT },
        };
        let mut c = HbTwoSphereBond::default();
        let status = unsafe { hb_two_sphere_bond(&c_in, ra, rb, gap, &mut c, null_mut()) };
        let kernel = || -> Result<_, hygrobond_kernel::KernelError> {
            let sizer = TwoSphereSizer::new(
                TwoSphereInputs {
                    saturation: s, porosity: eps, contact_angle_rad: delta.to_radians(),
                    storage_time_h: t, t63_h: t63, solubility: l, reference_diameter_m: d_ref,
                    geometry: if toroid { BridgeGeometry::Toroid } else { BridgeGeometry::LaplaceYoung },
                },
                if permissive { Validity::Permissive } else { Validity::Strict },
            )?;
            let pair = sizer.pair(ra, rb, gap)?;
            Ok((sizer, pair, sizer.rupture_gap_m(ra, rb)?))
        };
        let (sizer, pair, rupture) = match kernel() {
            Ok(k) => k,
            Err(e) => {
                prop_assert_eq!(status, status_of(&e));
                return Ok(());
            }
        };
        prop_assert_eq!(status, HB_OK);
        let bits = |x: f64| x.to_bits();
        prop_assert_eq!(c.extrapolated, sizer.extrapolated as u32);
        prop_assert_eq!(bits(c.f_pk), bits(sizer.f_pk));
        prop_assert_eq!(bits(c.mean_filling_angle_deg), bits(sizer.mean_filling_angle_rad.to_degrees()));
        prop_assert_eq!(bits(c.crystallisation_progress), bits(sizer.radius_factor / l));
        prop_assert_eq!(bits(c.rupture_gap_m), bits(rupture));
        match pair {
            Some(p) => {
                prop_assert_eq!(c.bridge, 1);
                prop_assert_eq!(bits(c.pair_f_pk), bits(p.pair_f_pk));
                prop_assert_eq!(bits(c.filling_angle_a_deg), bits(p.filling_angle_a_rad.to_degrees()));
                prop_assert_eq!(bits(c.filling_angle_b_deg), bits(p.filling_angle_b_rad.to_degrees()));
                prop_assert_eq!(bits(c.neck_radius_m), bits(p.neck_radius_m));
                prop_assert_eq!(bits(c.bond_radius_m), bits(p.bond_radius_m));
                prop_assert_eq!(bits(c.liquid_volume_m3), bits(p.liquid_volume_m3));
                prop_assert_eq!(bits(c.force_over_pi_gamma_dl), bits(p.force_over_pi_gamma_dl));
            }
            None => {
                prop_assert_eq!(c.bridge, 0);
                prop_assert_eq!(c.neck_radius_m, 0.0);
                prop_assert_eq!(c.bond_radius_m, 0.0);
            }
        }
    }
}
