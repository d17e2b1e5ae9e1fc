//! `hygrobond._native`: the kernel's operations over contiguous float64
//! arrays of equal length (the Python layer broadcasts and reshapes). Every
//! number comes from `hygrobond_c::api`, the layer under the C ABI, so C,
//! C++ and Python run the same code. Errors raise `ValueError` with the
//! parameter, its value, its valid range and the element's index.
//!
//! The array loops run without the GIL and, from [`PARALLEL_MIN_LEN`]
//! elements per thread on, split the arrays into one contiguous chunk per
//! thread (`std::thread::scope`). Each element is computed by the same call
//! on the same inputs wherever it runs, so the results are bit-identical for
//! any thread count (tests/test_threads.py), and an error reports the first
//! bad element, as the serial loop does. Threads: `set_threads(n)`, or a
//! call's own `threads`; by default the environment variable
//! `HYGROBOND_THREADS` (read when the module loads), else all cores.

use hygrobond_c::api::{self, HbBondInputs, Sizer};
use hygrobond_c::ApiError;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicUsize, Ordering};

type Arr<'py> = PyReadonlyArray1<'py, f64>;
type Out<'py> = Bound<'py, PyArray1<f64>>;

fn value_error(e: ApiError, index: Option<usize>) -> PyErr {
    match index {
        Some(k) => PyValueError::new_err(format!("{e} (element {k})")),
        None => PyValueError::new_err(e.to_string()),
    }
}

/// Threads of the array calls whose caller gives none (`set_threads`).
static THREADS: AtomicUsize = AtomicUsize::new(1);

/// Fewest elements per thread: shorter arrays, or their chunks, would cost
/// more to hand to a thread (tens of µs) than to compute (16384 elements of
/// even the cheapest function take longer).
const PARALLEL_MIN_LEN: usize = 16_384;

/// `HYGROBOND_THREADS` if it is a positive integer, else all cores.
fn default_threads() -> usize {
    std::env::var("HYGROBOND_THREADS")
        .ok()
        .and_then(|v| v.trim().parse::<usize>().ok())
        .filter(|&n| n > 0)
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
}

/// A call's thread count: its own (`threads > 0`), else the module's.
fn resolve_threads(threads: usize) -> usize {
    if threads > 0 {
        threads
    } else {
        THREADS.load(Ordering::Relaxed).max(1)
    }
}

/// Apply `f` elementwise to `N` equal-length arrays, giving `M` arrays, on
/// up to `threads` threads (0: the module's count); the loop runs without
/// the GIL.
fn map<'py, const N: usize, const M: usize>(
    py: Python<'py>,
    inputs: [&Arr<'py>; N],
    threads: usize,
    f: impl Fn([f64; N]) -> Result<[f64; M], ApiError> + Send + Sync,
) -> PyResult<[Out<'py>; M]> {
    let mut slices: [&[f64]; N] = [&[]; N];
    for (s, a) in slices.iter_mut().zip(inputs) {
        *s = a.as_slice()?;
    }
    let n = slices.first().map_or(0, |s| s.len());
    if slices.iter().any(|s| s.len() != n) {
        return Err(PyValueError::new_err("arrays of different lengths"));
    }
    let threads = resolve_threads(threads);
    let result = py.detach(|| map_chunked(&slices, n, threads, &f));
    let outs = result.map_err(|(e, k)| value_error(e, (n > 1).then_some(k)))?;
    Ok(outs.map(|v| v.into_pyarray(py)))
}

/// The loop of [`map`]: one chunk per thread, at least [`PARALLEL_MIN_LEN`]
/// elements each (one chunk, on the calling thread, below that). The first
/// bad element (lowest index) is reported, whichever chunk met it.
fn map_chunked<const N: usize, const M: usize>(
    slices: &[&[f64]; N],
    n: usize,
    threads: usize,
    f: &(impl Fn([f64; N]) -> Result<[f64; M], ApiError> + Sync),
) -> Result<[Vec<f64>; M], (ApiError, usize)> {
    let mut outs: [Vec<f64>; M] = std::array::from_fn(|_| vec![0.0; n]);
    let chunks = threads.min(n / PARALLEL_MIN_LEN).max(1);
    if chunks == 1 {
        fill(slices, 0, outs.each_mut().map(|o| o.as_mut_slice()), f)?;
        return Ok(outs);
    }
    let len = n.div_ceil(chunks);
    let mut parts = outs.each_mut().map(|o| o.chunks_mut(len));
    std::thread::scope(|scope| {
        let handles: Vec<_> = (0..chunks)
            .map(|c| {
                let part = parts.each_mut().map(|p| p.next().unwrap_or_default());
                scope.spawn(move || fill(slices, c * len, part, f))
            })
            .collect();
        let mut first: Option<(ApiError, usize)> = None;
        for h in handles {
            // `fill` does not panic (the kernel is panic-free); a panic would
            // be resumed here and become Python's PanicException.
            let r = h.join().unwrap_or_else(|p| std::panic::resume_unwind(p));
            if let Err((e, k)) = r {
                if first.as_ref().map_or(true, |(_, j)| k < *j) {
                    first = Some((e, k));
                }
            }
        }
        first.map_or(Ok(()), Err)
    })?;
    Ok(outs)
}

/// Elements `start..start + outs[0].len()` of the arrays into `outs`,
/// stopping at the first error.
fn fill<const N: usize, const M: usize>(
    slices: &[&[f64]; N],
    start: usize,
    mut outs: [&mut [f64]; M],
    f: &impl Fn([f64; N]) -> Result<[f64; M], ApiError>,
) -> Result<(), (ApiError, usize)> {
    let len = outs.first().map_or(0, |o| o.len());
    for i in 0..len {
        let k = start + i;
        let args: [f64; N] = std::array::from_fn(|j| slices[j][k]);
        let r = f(args).map_err(|e| (e, k))?;
        for (o, v) in outs.iter_mut().zip(r) {
            o[i] = v;
        }
    }
    Ok(())
}

fn flag(b: u32) -> f64 {
    b as f64
}

/// Equations (2)-(4), (6)-(8): (mean_filling_angle_deg, f_pk, extrapolated).
#[pyfunction]
fn bulk_state<'py>(
    py: Python<'py>,
    s: Arr<'py>,
    eps: Arr<'py>,
    delta: Arr<'py>,
    validity: u32,
) -> PyResult<[Out<'py>; 3]> {
    map(py, [&s, &eps, &delta], 0, |[s, e, d]| {
        let b = api::bulk_state(s, e, d, validity)?;
        Ok([b.mean_filling_angle_deg, b.f_pk, flag(b.extrapolated)])
    })
}

/// Exact toroid: (bridge, filling_angle_deg, r1, r2, volume, force).
#[pyfunction]
fn toroidal_bridge<'py>(
    py: Python<'py>,
    f_pk: Arr<'py>,
    gap: Arr<'py>,
    delta: Arr<'py>,
) -> PyResult<[Out<'py>; 6]> {
    map(py, [&f_pk, &gap, &delta], 0, |[f, g, d]| {
        let b = api::toroidal_bridge(f, g, d)?;
        Ok([
            flag(b.bridge),
            b.filling_angle_deg,
            b.r1_over_dp,
            b.r2_over_dp,
            b.volume_over_dp3,
            b.force_over_pi_gamma_dp,
        ])
    })
}

/// Exact toroid's rupture: (gap_ratio, filling_angle_deg).
#[pyfunction]
fn toroidal_rupture<'py>(
    py: Python<'py>,
    f_pk: Arr<'py>,
    delta: Arr<'py>,
) -> PyResult<[Out<'py>; 2]> {
    map(py, [&f_pk, &delta], 0, |[f, d]| {
        let r = api::toroidal_rupture(f, d)?;
        Ok([r.gap_ratio, r.filling_angle_deg])
    })
}

/// Equations (9)-(12): (bridge, filling_angle_deg, r2_over_dp, rupture_gap_ratio, extrapolated).
#[pyfunction]
fn cubic_filling_angle<'py>(
    py: Python<'py>,
    f_pk: Arr<'py>,
    gap: Arr<'py>,
    delta: Arr<'py>,
    validity: u32,
) -> PyResult<[Out<'py>; 5]> {
    map(py, [&f_pk, &gap, &delta], 0, |[f, g, d]| {
        let c = api::cubic_filling_angle(f, g, d, validity)?;
        Ok([
            flag(c.bridge),
            c.filling_angle_deg,
            c.r2_over_dp,
            c.rupture_gap_ratio,
            flag(c.extrapolated),
        ])
    })
}

/// Equations (6)-(7): (r1_over_dp, r2_over_dp).
#[pyfunction]
fn bridge_radii<'py>(
    py: Python<'py>,
    beta: Arr<'py>,
    gap: Arr<'py>,
    delta: Arr<'py>,
) -> PyResult<[Out<'py>; 2]> {
    map(py, [&beta, &gap, &delta], 0, |[b, g, d]| {
        let r = api::bridge_radii(b, g, d)?;
        Ok([r.r1_over_dp, r.r2_over_dp])
    })
}

/// The nine numbers of a two-sphere bridge, in the order of `hygrobond._native`'s
/// two-sphere functions.
fn two_sphere_row(b: api::HbTwoSphereBridge) -> [f64; 9] {
    [
        flag(b.bridge),
        b.f_pk,
        b.filling_angle_large_deg,
        b.filling_angle_small_deg,
        b.neck_radius_over_dp,
        b.volume_over_dp3,
        b.force_over_pi_gamma_dp,
        flag(b.has_rupture),
        b.rupture_gap_ratio,
    ]
}

/// Two-sphere bridge at a pressure (`hygrobond bridge --geometry ... --f-pk`):
/// (bridge, f_pk, filling_angle_large_deg, filling_angle_small_deg,
/// neck_radius_over_dp, volume_over_dp3, force_over_pi_gamma_dp, has_rupture,
/// rupture_gap_ratio).
#[pyfunction]
fn two_sphere_bridge<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    delta: Arr<'py>,
    f_pk: Arr<'py>,
    gap: Arr<'py>,
    geometry: u32,
) -> PyResult<[Out<'py>; 9]> {
    map(py, [&q, &delta, &f_pk, &gap], 0, |[q, d, f, g]| {
        Ok(two_sphere_row(api::two_sphere_bridge(
            geometry, q, d, f, g,
        )?))
    })
}

/// Laplace-Young bridge of a volume (`hygrobond bridge --volume-over-dp3`):
/// the nine numbers of [`two_sphere_bridge`].
#[pyfunction]
fn laplace_young_bridge_for_volume<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    delta: Arr<'py>,
    volume: Arr<'py>,
    gap: Arr<'py>,
) -> PyResult<[Out<'py>; 9]> {
    map(py, [&q, &delta, &volume, &gap], 0, |[q, d, v, g]| {
        Ok(two_sphere_row(api::laplace_young_bridge_for_volume(
            q, d, v, g,
        )?))
    })
}

/// Two-sphere bond (`hygrobond bond --geometry ... --radius-ratio Q --json`,
/// lengths over the larger diameter): (bridge, extrapolated, f_pk,
/// mean_filling_angle_deg, crystallisation_progress, rupture_gap_ratio,
/// filling_angle_large_deg, filling_angle_small_deg, neck_radius_over_dp,
/// bond_radius_over_dp, volume_over_dp3).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn two_sphere_bond<'py>(
    py: Python<'py>,
    s: Arr<'py>,
    eps: Arr<'py>,
    delta: Arr<'py>,
    t: Arr<'py>,
    t63: Arr<'py>,
    l: Arr<'py>,
    q: Arr<'py>,
    gap: Arr<'py>,
    geometry: u32,
    validity: u32,
) -> PyResult<[Out<'py>; 11]> {
    map(
        py,
        [&s, &eps, &delta, &t, &t63, &l, &q, &gap],
        0,
        |[s, eps, delta, t, t63, l, q, gap]| {
            let inputs = api::HbTwoSphereInputs {
                saturation: s,
                porosity: eps,
                contact_angle_deg: delta,
                storage_time_h: t,
                t63_h: t63,
                solubility: l,
                reference_diameter_m: 1.0,
                geometry,
                validity,
            };
            let b = api::two_sphere_bond_of_ratio(&inputs, q, gap)?;
            Ok([
                flag(b.bridge),
                flag(b.extrapolated),
                b.f_pk,
                b.mean_filling_angle_deg,
                b.crystallisation_progress,
                b.rupture_gap_m,
                b.filling_angle_a_deg,
                b.filling_angle_b_deg,
                b.neck_radius_m,
                b.bond_radius_m,
                b.liquid_volume_m3,
            ])
        },
    )
}

/// Laplace-Young bridge from the kernel's table (the fast path):
/// (bridge, exact, filling_angle_large_deg, filling_angle_small_deg,
/// neck_radius_over_dp, force_over_pi_gamma_dp, rupture_gap_ratio).
#[pyfunction]
fn laplace_young_table_bridge<'py>(
    py: Python<'py>,
    q: Arr<'py>,
    delta: Arr<'py>,
    f_pk: Arr<'py>,
    gap: Arr<'py>,
) -> PyResult<[Out<'py>; 7]> {
    map(py, [&q, &delta, &f_pk, &gap], 0, |[q, d, f, g]| {
        let b = api::laplace_young_table_bridge(q, d, f, g)?;
        Ok([
            flag(b.bridge),
            flag(b.exact),
            b.filling_angle_large_deg,
            b.filling_angle_small_deg,
            b.neck_radius_over_dp,
            b.force_over_pi_gamma_dp,
            b.rupture_gap_ratio,
        ])
    })
}

/// One-output functions of one to four arrays, by name.
macro_rules! unary {
    ($name:ident, $f:path, $($a:ident),+) => {
        #[pyfunction]
        fn $name<'py>(py: Python<'py>, $($a: Arr<'py>),+) -> PyResult<Out<'py>> {
            let [out] = map(py, [$(&$a),+], 0, |[$($a),+]| Ok([$f($($a),+)?]))?;
            Ok(out)
        }
    };
}

unary!(
    sorption_moisture_content,
    api::sorption_moisture_content,
    rh
);
unary!(
    saturation_from_moisture,
    api::saturation_from_moisture,
    x,
    eps,
    rho_p,
    rho_l
);
unary!(
    saturation_from_volumes,
    api::saturation_from_volumes,
    v_l,
    eps,
    v_t
);
unary!(moisture_content, api::moisture_content, m_l, m_dry);
unary!(water_density, api::water_density, t);
unary!(water_surface_tension, api::water_surface_tension, t);
unary!(solubility, api::solubility, t);
unary!(bond_radius, api::bond_radius, r2, t, t63, l);
unary!(
    normal_stiffness_per_area,
    api::normal_stiffness_per_area,
    e,
    dp
);
unary!(
    shear_stiffness_per_area,
    api::shear_stiffness_per_area,
    e,
    rb
);

/// A bulk state sized once (equations (2), (6)-(8), (14)'s time factor).
#[pyclass(frozen, module = "hygrobond._native")]
struct NativeSizer {
    sizer: Sizer,
}

#[pymethods]
impl NativeSizer {
    #[new]
    #[allow(clippy::too_many_arguments)]
    fn new(
        saturation: f64,
        porosity: f64,
        contact_angle_deg: f64,
        storage_time_h: f64,
        t63_h: f64,
        solubility: f64,
        temperature_c: f64,
        solubility_source: u32,
        method: u32,
        validity: u32,
    ) -> PyResult<Self> {
        let inputs = HbBondInputs {
            saturation,
            porosity,
            contact_angle_deg,
            storage_time_h,
            t63_h,
            solubility,
            temperature_c,
            solubility_source,
            method,
            validity,
        };
        let sizer = Sizer::new(&inputs).map_err(|e| value_error(e, None))?;
        Ok(Self { sizer })
    }

    /// (f_pk, mean_filling_angle_deg, rupture_gap_ratio, solubility,
    /// crystallisation_progress, extrapolated)
    fn info(&self) -> (f64, f64, f64, f64, f64, bool) {
        let i = self.sizer.info;
        (
            i.f_pk,
            i.mean_filling_angle_deg,
            i.rupture_gap_ratio,
            i.solubility,
            i.crystallisation_progress,
            i.extrapolated != 0,
        )
    }

    /// One pair: (bridge, filling_angle_deg, liquid_bridge_radius_over_dp,
    /// bond_radius_over_dp, liquid_volume_over_dp3).
    fn pair(&self, gap_ratio: f64) -> PyResult<(bool, f64, f64, f64, f64)> {
        let p = self
            .sizer
            .pair(gap_ratio)
            .map_err(|e| value_error(e, None))?;
        Ok((
            p.bridge != 0,
            p.filling_angle_deg,
            p.liquid_bridge_radius_over_dp,
            p.bond_radius_over_dp,
            p.liquid_volume_over_dp3,
        ))
    }

    /// The pairs of an array of gaps, as five arrays (bridge as 0/1), on
    /// `threads` threads (0: the module's count).
    fn pairs<'py>(
        &self,
        py: Python<'py>,
        gaps: Arr<'py>,
        threads: usize,
    ) -> PyResult<[Out<'py>; 5]> {
        let s = self.sizer;
        map(py, [&gaps], threads, move |[g]| {
            let p = s.pair(g)?;
            Ok([
                flag(p.bridge),
                p.filling_angle_deg,
                p.liquid_bridge_radius_over_dp,
                p.bond_radius_over_dp,
                p.liquid_volume_over_dp3,
            ])
        })
    }

    /// Bond radii R_B/dp of an array of gaps (0 past the rupture distance),
    /// on `threads` threads (0: the module's count).
    fn bond_radii<'py>(
        &self,
        py: Python<'py>,
        gaps: Arr<'py>,
        threads: usize,
    ) -> PyResult<Out<'py>> {
        let s = self.sizer;
        let [out] = map(py, [&gaps], threads, move |[g]| Ok([s.bond_radius(g)?]))?;
        Ok(out)
    }
}

/// `MAJOR << 16 | MINOR << 8 | PATCH` of the C ABI underneath.
#[pyfunction]
fn abi_version() -> u32 {
    hygrobond_c::hb_abi_version()
}

/// Threads of the array calls that are given none (at least 1).
#[pyfunction]
fn set_threads(n: usize) {
    THREADS.store(n.max(1), Ordering::Relaxed);
}

/// Threads of the array calls that are given none.
#[pyfunction]
fn get_threads() -> usize {
    THREADS.load(Ordering::Relaxed).max(1)
}

/// `HYGROBOND_THREADS` if set to a positive integer, else the number of cores.
#[pyfunction(name = "default_threads")]
fn default_threads_py() -> usize {
    default_threads()
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    THREADS.store(default_threads(), Ordering::Relaxed);
    m.add_class::<NativeSizer>()?;
    m.add_function(wrap_pyfunction!(set_threads, m)?)?;
    m.add_function(wrap_pyfunction!(get_threads, m)?)?;
    m.add_function(wrap_pyfunction!(default_threads_py, m)?)?;
    m.add_function(wrap_pyfunction!(abi_version, m)?)?;
    m.add_function(wrap_pyfunction!(bulk_state, m)?)?;
    m.add_function(wrap_pyfunction!(toroidal_bridge, m)?)?;
    m.add_function(wrap_pyfunction!(toroidal_rupture, m)?)?;
    m.add_function(wrap_pyfunction!(cubic_filling_angle, m)?)?;
    m.add_function(wrap_pyfunction!(bridge_radii, m)?)?;
    m.add_function(wrap_pyfunction!(two_sphere_bridge, m)?)?;
    m.add_function(wrap_pyfunction!(laplace_young_bridge_for_volume, m)?)?;
    m.add_function(wrap_pyfunction!(laplace_young_table_bridge, m)?)?;
    m.add_function(wrap_pyfunction!(two_sphere_bond, m)?)?;
    m.add_function(wrap_pyfunction!(sorption_moisture_content, m)?)?;
    m.add_function(wrap_pyfunction!(saturation_from_moisture, m)?)?;
    m.add_function(wrap_pyfunction!(saturation_from_volumes, m)?)?;
    m.add_function(wrap_pyfunction!(moisture_content, m)?)?;
    m.add_function(wrap_pyfunction!(water_density, m)?)?;
    m.add_function(wrap_pyfunction!(water_surface_tension, m)?)?;
    m.add_function(wrap_pyfunction!(solubility, m)?)?;
    m.add_function(wrap_pyfunction!(bond_radius, m)?)?;
    m.add_function(wrap_pyfunction!(normal_stiffness_per_area, m)?)?;
    m.add_function(wrap_pyfunction!(shear_stiffness_per_area, m)?)?;
    Ok(())
}
