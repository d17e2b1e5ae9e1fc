//! Every function of the C ABI called with NaN, infinities, negative, zero,
//! tiny and huge values (every combination for the scalar functions), bad
//! choice codes and NULL pointers: it returns a status, never panics, never
//! returns a non-finite number with `HB_OK`, and its error names the parameter.

use hygrobond_c::*;
use std::ffi::CStr;
use std::ptr::{null, null_mut};

const SPECIAL: [f64; 11] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    -1.0,
    -1.0e300,
    1.0e300,
    0.0,
    1.0e-300,
    0.3,
    12.0,
    f64::MAX,
];
const CHOICES: [u32; 4] = [0, 1, 2, u32::MAX];

fn blank() -> HbError {
    HbError {
        status: -1,
        index: -2,
        value: 0.0,
        min: 0.0,
        max: 0.0,
        min_inclusive: 0,
        max_inclusive: 0,
        parameter: [0; 32],
        message: [0; 256],
    }
}

/// The f64 fields of an output, to check that `HB_OK` never comes with NaN or inf.
trait Numbers {
    fn numbers(&self) -> Vec<f64>;
}
impl Numbers for f64 {
    fn numbers(&self) -> Vec<f64> {
        vec![*self]
    }
}
impl Numbers for HbBulkState {
    fn numbers(&self) -> Vec<f64> {
        vec![self.mean_filling_angle_deg, self.f_pk]
    }
}
impl Numbers for HbToroidalBridge {
    fn numbers(&self) -> Vec<f64> {
        let (a, b, c) = (self.filling_angle_deg, self.r1_over_dp, self.r2_over_dp);
        vec![a, b, c, self.volume_over_dp3, self.force_over_pi_gamma_dp]
    }
}
impl Numbers for HbTwoSphereBridge {
    fn numbers(&self) -> Vec<f64> {
        let (a, b) = (self.filling_angle_large_deg, self.filling_angle_small_deg);
        let (c, d) = (self.neck_radius_over_dp, self.volume_over_dp3);
        vec![a, b, c, d, self.force_over_pi_gamma_dp]
            .into_iter()
            .chain([self.f_pk, self.rupture_gap_ratio])
            .collect()
    }
}
impl Numbers for HbFastBridge {
    fn numbers(&self) -> Vec<f64> {
        let (a, b) = (self.filling_angle_large_deg, self.filling_angle_small_deg);
        vec![a, b, self.neck_radius_over_dp, self.force_over_pi_gamma_dp]
            .into_iter()
            .chain([self.rupture_gap_ratio])
            .collect()
    }
}
impl Numbers for HbRupture {
    fn numbers(&self) -> Vec<f64> {
        vec![self.gap_ratio, self.filling_angle_deg]
    }
}
impl Numbers for HbCubicRoot {
    fn numbers(&self) -> Vec<f64> {
        vec![
            self.filling_angle_deg,
            self.r2_over_dp,
            self.rupture_gap_ratio,
        ]
    }
}
impl Numbers for HbRadii {
    fn numbers(&self) -> Vec<f64> {
        vec![self.r1_over_dp, self.r2_over_dp]
    }
}
impl Numbers for HbPairBond {
    fn numbers(&self) -> Vec<f64> {
        vec![
            self.filling_angle_deg,
            self.liquid_bridge_radius_over_dp,
            self.bond_radius_over_dp,
            self.liquid_volume_over_dp3,
        ]
    }
}
impl Numbers for HbBondResult {
    fn numbers(&self) -> Vec<f64> {
        let i = self.info;
        let mut v = vec![i.f_pk, i.mean_filling_angle_deg, i.rupture_gap_ratio];
        v.extend([i.solubility, i.crystallisation_progress]);
        v.extend(self.pair.numbers());
        v
    }
}

/// Check one call's status, output and error; `nan_in` says an input was NaN.
fn assess<T: Numbers>(what: &str, args: &[f64], status: HbStatus, out: &T, err: &HbError) {
    assert!(
        [
            HB_OK,
            HB_ERR_OUT_OF_RANGE,
            HB_ERR_OUTSIDE_MODEL_VALIDITY,
            HB_ERR_INVALID_ARGUMENT
        ]
        .contains(&status),
        "{what}{args:?}: status {status}"
    );
    if status == HB_OK {
        assert!(
            out.numbers().iter().all(|x| x.is_finite()),
            "{what}{args:?}: HB_OK with {:?}",
            out.numbers()
        );
        assert!(
            !args.iter().any(|x| x.is_nan()),
            "{what}{args:?}: a NaN input accepted"
        );
        assert_eq!(err.status, -1, "{what}: err written on success");
    } else {
        assert_eq!(err.status, status, "{what}{args:?}");
        let param = CStr::from_bytes_until_nul(bytemuck(&err.parameter)).expect("NUL");
        let msg = CStr::from_bytes_until_nul(bytemuck(&err.message)).expect("NUL");
        let (param, msg) = (param.to_str().unwrap(), msg.to_str().unwrap());
        assert!(
            !param.is_empty() && msg.contains(param),
            "{what}{args:?}: {param:?} / {msg:?}"
        );
    }
}

fn bytemuck(chars: &[core::ffi::c_char]) -> &[u8] {
    // SAFETY: c_char and u8 have the same size and alignment.
    unsafe { core::slice::from_raw_parts(chars.as_ptr().cast(), chars.len()) }
}

/// Call `f` on every combination of `n` special values.
fn grid(n: usize, mut f: impl FnMut(&[f64])) {
    let mut idx = vec![0usize; n];
    loop {
        let args: Vec<f64> = idx.iter().map(|&k| SPECIAL[k]).collect();
        f(&args);
        let mut k = 0;
        loop {
            if k == n {
                return;
            }
            idx[k] += 1;
            if idx[k] < SPECIAL.len() {
                break;
            }
            idx[k] = 0;
            k += 1;
        }
    }
}

macro_rules! scalar_grid {
    ($f:ident, $out:ty, $n:literal, |$a:ident| $($arg:expr),*) => {{
        let (mut ok, mut failed) = (0, 0);
        grid($n, |$a| {
            let mut out = <$out>::default();
            let mut err = blank();
            // SAFETY: valid pointers to locals.
            let s = unsafe { $f($($arg,)* &mut out, &mut err) };
            assess(stringify!($f), $a, s, &out, &err);
            if s == HB_OK { ok += 1 } else { failed += 1 }
            // NULL out is an error, NULL err is allowed.
            let s = unsafe { $f($($arg,)* null_mut(), null_mut()) };
            assert_eq!(s, HB_ERR_NULL_POINTER);
        });
        (ok, failed)
    }};
}

#[test]
fn scalar_functions_on_every_combination_of_special_values() {
    // The grid reaches both outcomes (0.3 and 12 are valid inputs somewhere),
    // except with an invalid validity code, where every call fails.
    let both = |(ok, failed): (usize, usize), what: &str| {
        assert!(ok > 0 && failed > 0, "{what}: {ok} ok, {failed} failed")
    };
    for v in CHOICES {
        let b = scalar_grid!(hb_bulk_state, HbBulkState, 3, |a| a[0], a[1], a[2], v);
        let c = scalar_grid!(
            hb_cubic_filling_angle,
            HbCubicRoot,
            3,
            |a| a[0],
            a[1],
            a[2],
            v
        );
        if v < 2 {
            both(b, "hb_bulk_state");
            both(c, "hb_cubic_filling_angle");
        } else {
            assert_eq!((b.0, c.0), (0, 0), "invalid validity code {v} accepted");
        }
    }
    let t = scalar_grid!(
        hb_toroidal_bridge,
        HbToroidalBridge,
        3,
        |a| a[0],
        a[1],
        a[2]
    );
    both(t, "hb_toroidal_bridge");
    both(
        scalar_grid!(hb_toroidal_rupture, HbRupture, 2, |a| a[0], a[1]),
        "hb_toroidal_rupture",
    );
    both(
        scalar_grid!(hb_bridge_radii, HbRadii, 3, |a| a[0], a[1], a[2]),
        "hb_bridge_radii",
    );
    both(
        scalar_grid!(hb_sorption_moisture_content, f64, 1, |a| a[0]),
        "hb_sorption_moisture_content",
    );
    scalar_grid!(
        hb_saturation_from_moisture,
        f64,
        4,
        |a| a[0],
        a[1],
        a[2],
        a[3]
    );
    both(
        scalar_grid!(hb_saturation_from_volumes, f64, 3, |a| a[0], a[1], a[2]),
        "hb_saturation_from_volumes",
    );
    both(
        scalar_grid!(hb_moisture_content, f64, 2, |a| a[0], a[1]),
        "hb_moisture_content",
    );
    both(
        scalar_grid!(hb_water_density, f64, 1, |a| a[0]),
        "hb_water_density",
    );
    both(
        scalar_grid!(hb_water_surface_tension, f64, 1, |a| a[0]),
        "hb_water_surface_tension",
    );
    both(
        scalar_grid!(hb_solubility, f64, 1, |a| a[0]),
        "hb_solubility",
    );
    both(
        scalar_grid!(hb_bond_radius, f64, 4, |a| a[0], a[1], a[2], a[3]),
        "hb_bond_radius",
    );
    both(
        scalar_grid!(hb_normal_stiffness_per_area, f64, 2, |a| a[0], a[1]),
        "hb_normal_stiffness_per_area",
    );
    both(
        scalar_grid!(hb_shear_stiffness_per_area, f64, 2, |a| a[0], a[1]),
        "hb_shear_stiffness_per_area",
    );
}

/// The two-sphere bridges (Laplace-Young and toroid, pressure and volume
/// routes) on every combination of the special values, with every geometry
/// code (2 and u32::MAX are invalid).
#[test]
fn two_sphere_bridges_on_every_combination_of_special_values() {
    for g in CHOICES {
        let (ok, failed) = scalar_grid!(
            hb_two_sphere_bridge,
            HbTwoSphereBridge,
            4,
            |a| g,
            a[0],
            a[1],
            a[2],
            a[3]
        );
        if g < 2 {
            assert!(
                ok > 0 && failed > 0,
                "geometry {g}: {ok} ok, {failed} failed"
            );
        } else {
            assert_eq!(ok, 0, "invalid geometry code {g} accepted");
        }
    }
    let (ok, failed) = scalar_grid!(
        hb_laplace_young_bridge_for_volume,
        HbTwoSphereBridge,
        4,
        |a| a[0],
        a[1],
        a[2],
        a[3]
    );
    assert!(
        ok > 0 && failed > 0,
        "volume route: {ok} ok, {failed} failed"
    );
    let (ok, failed) = scalar_grid!(
        hb_laplace_young_table_bridge,
        HbFastBridge,
        4,
        |a| a[0],
        a[1],
        a[2],
        a[3]
    );
    assert!(ok > 0 && failed > 0, "table: {ok} ok, {failed} failed");
}

fn valid_inputs() -> HbBondInputs {
    HbBondInputs {
        saturation: 0.3,
        porosity: 0.46,
        contact_angle_deg: 0.0,
        storage_time_h: 12.0,
        t63_h: 12.0,
        solubility: 1.0,
        temperature_c: 20.0,
        solubility_source: HB_SOLUBILITY_GIVEN,
        method: HB_METHOD_CUBIC,
        validity: HB_VALIDITY_STRICT,
    }
}

/// Each input field of the bond model, one at a time, over the special values
/// (with each method, validity and solubility source), then every gap.
#[test]
fn bond_sizer_with_every_special_input_and_gap() {
    let setters: [fn(&mut HbBondInputs, f64); 7] = [
        |i, v| i.saturation = v,
        |i, v| i.porosity = v,
        |i, v| i.contact_angle_deg = v,
        |i, v| i.storage_time_h = v,
        |i, v| i.t63_h = v,
        |i, v| i.solubility = v,
        |i, v| i.temperature_c = v,
    ];
    for (method, validity, source) in [
        (0, 0, 0),
        (1, 0, 1),
        (0, 1, 1),
        (1, 1, 0),
        (2, 0, 0),
        (0, 2, 0),
        (0, 0, 2),
    ] {
        for (k, set) in setters.iter().enumerate() {
            for &v in &SPECIAL {
                let mut inputs = HbBondInputs {
                    method,
                    validity,
                    solubility_source: source,
                    ..valid_inputs()
                };
                set(&mut inputs, v);
                // A NaN only counts where the field is used.
                let used = k < 5 || (k == 5 && source == 0) || (k == 6 && source == 1);
                let args = if used { vec![v] } else { vec![] };
                let mut sizer = null_mut();
                let mut err = blank();
                // SAFETY: valid pointers to locals.
                let s = unsafe { hb_bond_sizer_new(&inputs, &mut sizer, &mut err) };
                assess("hb_bond_sizer_new", &args, s, &0.0, &err);
                assert_eq!(s == HB_OK, !sizer.is_null());
                for &gap in &SPECIAL {
                    let mut out = HbBondResult::default();
                    let mut err = blank();
                    let s2 = unsafe { hb_bond_pair(&inputs, gap, &mut out, &mut err) };
                    let mut all = args.clone();
                    all.push(gap);
                    assess("hb_bond_pair", &all, s2, &out, &err);
                    if s != HB_OK {
                        assert_eq!(s2, s, "hb_bond_pair fails as the sizer");
                        continue;
                    }
                    let mut p = HbPairBond::default();
                    let mut err = blank();
                    let s3 = unsafe { hb_bond_sizer_pair(sizer, gap, &mut p, &mut err) };
                    assess("hb_bond_sizer_pair", &[gap], s3, &p, &err);
                    assert_eq!(s3, s2);
                }
                unsafe { hb_bond_sizer_free(sizer) };
            }
        }
    }
}

#[test]
fn null_pointers_are_errors() {
    let inputs = valid_inputs();
    let mut sizer = null_mut();
    let mut err = blank();
    unsafe {
        assert_eq!(
            hb_bond_sizer_new(null(), &mut sizer, &mut err),
            HB_ERR_NULL_POINTER
        );
        assert!(sizer.is_null());
        assert_eq!(
            hb_bond_sizer_new(&inputs, null_mut(), &mut err),
            HB_ERR_NULL_POINTER
        );
        let mut p = HbPairBond::default();
        assert_eq!(
            hb_bond_sizer_pair(null(), 0.0, &mut p, &mut err),
            HB_ERR_NULL_POINTER
        );
        let mut info = HbSizerInfo::default();
        assert_eq!(
            hb_bond_sizer_info(null(), &mut info, null_mut()),
            HB_ERR_NULL_POINTER
        );
        let mut r = HbBondResult::default();
        assert_eq!(
            hb_bond_pair(null(), 0.0, &mut r, &mut err),
            HB_ERR_NULL_POINTER
        );
        assert_eq!(hb_bond_sizer_new(&inputs, &mut sizer, &mut err), HB_OK);
        let gaps = [0.0; 3];
        let mut radii = [0.0; 3];
        assert_eq!(
            hb_bond_sizer_bond_radii(sizer, null(), 3, radii.as_mut_ptr(), &mut err),
            HB_ERR_NULL_POINTER
        );
        assert_eq!(
            hb_bond_sizer_bond_radii(sizer, gaps.as_ptr(), 3, null_mut(), &mut err),
            HB_ERR_NULL_POINTER
        );
        assert_eq!(
            hb_bond_sizer_pairs(sizer, null(), 0, null_mut(), &mut err),
            HB_OK
        );
        assert_eq!(
            hb_bond_sizer_pairs(null(), gaps.as_ptr(), 3, null_mut(), &mut err),
            HB_ERR_NULL_POINTER
        );
        hb_bond_sizer_free(sizer);
        hb_bond_sizer_free(null_mut());
        assert_eq!(hb_error_message(null(), null_mut(), 0), 0);
    }
}

#[test]
fn array_calls_report_the_index_of_the_first_bad_gap() {
    let mut sizer = null_mut();
    let mut err = blank();
    unsafe {
        assert_eq!(
            hb_bond_sizer_new(&valid_inputs(), &mut sizer, &mut err),
            HB_OK
        );
        for bad in [f64::NAN, f64::INFINITY, -1.0e300, 1.0e300, -2.0] {
            let gaps = [0.0, 0.01, bad, 0.02];
            let mut out = [HbPairBond::default(); 4];
            let mut err = blank();
            let s = hb_bond_sizer_pairs(sizer, gaps.as_ptr(), 4, out.as_mut_ptr(), &mut err);
            assert_eq!(s, HB_ERR_OUT_OF_RANGE, "gap {bad}");
            assert_eq!(err.index, 2);
            assert_eq!(out[1].bridge, 1, "elements before the bad one are written");
            let mut buf = [0 as core::ffi::c_char; 16];
            let len = hb_error_message(&err, buf.as_mut_ptr(), buf.len());
            assert!(len > 15, "the full length is returned");
            assert_eq!(buf[15], 0, "truncated and NUL-terminated");
            let mut radii = [0.0; 4];
            let s = hb_bond_sizer_bond_radii(sizer, gaps.as_ptr(), 4, radii.as_mut_ptr(), &mut err);
            assert_eq!((s, err.index), (HB_ERR_OUT_OF_RANGE, 2));
        }
        hb_bond_sizer_free(sizer);
    }
}

#[test]
fn status_names_are_static_strings() {
    for s in [
        HB_OK,
        HB_ERR_OUT_OF_RANGE,
        HB_ERR_OUTSIDE_MODEL_VALIDITY,
        HB_ERR_INVALID_ARGUMENT,
        HB_ERR_NULL_POINTER,
        HB_ERR_PANIC,
        -7,
    ] {
        let name = unsafe { CStr::from_ptr(hb_status_name(s)) };
        assert!(!name.to_bytes().is_empty());
    }
    assert_eq!(
        hb_abi_version(),
        HB_ABI_VERSION_MAJOR << 16 | HB_ABI_VERSION_MINOR << 8 | HB_ABI_VERSION_PATCH
    );
}

impl Numbers for HbTwoSphereBond {
    fn numbers(&self) -> Vec<f64> {
        let (a, b, c) = (self.f_pk, self.mean_filling_angle_deg, self.pair_f_pk);
        let (d, e) = (self.crystallisation_progress, self.rupture_gap_m);
        let (f, g) = (self.filling_angle_a_deg, self.filling_angle_b_deg);
        let (h, i) = (self.neck_radius_m, self.bond_radius_m);
        let (j, k) = (self.liquid_volume_m3, self.force_over_pi_gamma_dl);
        vec![a, b, c, d, e, f, g, h, i, j, k]
    }
}

fn valid_two_sphere_inputs(geometry: u32, validity: u32) -> HbTwoSphereInputs {
    HbTwoSphereInputs {
        // 0.1, not 0.3: at 0.3 and 20 deg the bulk F_pK is negative, outside
        // the two-sphere solvers' range (the CLI rejects it as well).
        saturation: 0.1,
        porosity: 0.46,
        contact_angle_deg: 20.0,
        storage_time_h: 12.0,
        t63_h: 12.0,
        solubility: 1.0,
        reference_diameter_m: 1.0e-3,
        geometry,
        validity,
    }
}

/// `hb_two_sphere_bond`: each input field over the special values with every
/// geometry code (2 and u32::MAX invalid) and validity code (2 invalid), then
/// every combination of special radii and gap with both geometries; NULL
/// `inputs` and `out` are errors, a NULL `err` is allowed.
#[test]
fn two_sphere_bond_on_special_inputs_radii_and_gaps() {
    let setters: [fn(&mut HbTwoSphereInputs, f64); 7] = [
        |i, v| i.saturation = v,
        |i, v| i.porosity = v,
        |i, v| i.contact_angle_deg = v,
        |i, v| i.storage_time_h = v,
        |i, v| i.t63_h = v,
        |i, v| i.solubility = v,
        |i, v| i.reference_diameter_m = v,
    ];
    let (ra, rb, gap) = (0.5e-3, 0.3e-3, 1.0e-5);
    for g in CHOICES {
        for validity in [0, 1, 2] {
            let (mut ok, mut failed) = (0, 0);
            for set in &setters {
                for &v in &SPECIAL {
                    let mut inputs = valid_two_sphere_inputs(g, validity);
                    set(&mut inputs, v);
                    let mut out = HbTwoSphereBond::default();
                    let mut err = blank();
                    // SAFETY: valid pointers to locals.
                    let s = unsafe { hb_two_sphere_bond(&inputs, ra, rb, gap, &mut out, &mut err) };
                    assess("hb_two_sphere_bond", &[v], s, &out, &err);
                    if s == HB_OK {
                        ok += 1
                    } else {
                        failed += 1
                    }
                }
            }
            if g < 2 && validity < 2 {
                assert!(
                    ok > 0 && failed > 0,
                    "geometry {g}, validity {validity}: {ok} ok, {failed} failed"
                );
            } else {
                assert_eq!(
                    ok, 0,
                    "invalid code (geometry {g}, validity {validity}) accepted"
                );
            }
        }
    }
    for g in [HB_GEOMETRY_LAPLACE_YOUNG, HB_GEOMETRY_TOROID] {
        // Radii of the special values (0.3, 12 m) are bridged at the bulk
        // pressure of d_ref = 1 m; with 1 mm their pressure lies past F_pK's range.
        let inputs = HbTwoSphereInputs {
            reference_diameter_m: 1.0,
            ..valid_two_sphere_inputs(g, HB_VALIDITY_STRICT)
        };
        let (ok, failed) = scalar_grid!(
            hb_two_sphere_bond,
            HbTwoSphereBond,
            3,
            |a| &inputs,
            a[0],
            a[1],
            a[2]
        );
        assert!(
            ok > 0 && failed > 0,
            "geometry {g}: {ok} ok, {failed} failed"
        );
    }
    let inputs = valid_two_sphere_inputs(HB_GEOMETRY_TOROID, HB_VALIDITY_STRICT);
    let mut out = HbTwoSphereBond::default();
    let mut err = blank();
    unsafe {
        assert_eq!(
            hb_two_sphere_bond(null(), ra, rb, gap, &mut out, &mut err),
            HB_ERR_NULL_POINTER
        );
        assert_eq!(err.status, HB_ERR_NULL_POINTER);
        assert_eq!(
            hb_two_sphere_bond(&inputs, ra, rb, gap, null_mut(), null_mut()),
            HB_ERR_NULL_POINTER
        );
        assert_eq!(
            hb_two_sphere_bond(&inputs, ra, rb, gap, &mut out, null_mut()),
            HB_OK
        );
        assert_eq!(
            out.bridge, 1,
            "a 10 um gap between 0.6 and 1 mm spheres is bridged"
        );
    }
}
