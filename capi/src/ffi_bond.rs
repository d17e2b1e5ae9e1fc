//! The bond sizer of the C ABI: one bulk state sized once (`hb_bond_sizer_new`),
//! then many pairs (`hb_bond_sizer_pair`, the arrays `hb_bond_sizer_pairs`
//! and `hb_bond_sizer_bond_radii`); `hb_bond_pair` does both for one pair.

use crate::api::{HbBondInputs, HbPairBond, HbSizerInfo, Sizer};
use crate::error::{ApiError, HbStatus};
use crate::{guarded, scalar, HbError};

/// A bulk state sized by equations (2), (6)-(8) and (14)'s time factor;
/// opaque, immutable after creation, shareable between threads.
pub struct HbBondSizer {
    sizer: Sizer,
}

/// `hygrobond bond --json` for one pair: the sizer's quantities and the pair's.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbBondResult {
    pub info: HbSizerInfo,
    pub pair: HbPairBond,
}

fn deref_inputs<'a>(p: *const HbBondInputs) -> Result<&'a HbBondInputs, ApiError> {
    // SAFETY: the caller passes NULL or a valid HbBondInputs.
    unsafe { p.as_ref() }.ok_or(ApiError::null("inputs"))
}

fn deref_sizer<'a>(p: *const HbBondSizer) -> Result<&'a Sizer, ApiError> {
    // SAFETY: the caller passes NULL or a sizer from hb_bond_sizer_new not yet freed.
    unsafe { p.as_ref() }
        .map(|s| &s.sizer)
        .ok_or(ApiError::null("sizer"))
}

/// Size a bulk state; on success `*out` is a new sizer (free it with
/// `hb_bond_sizer_free`). The only allocation of the ABI happens here.
///
/// # Safety
/// `inputs`, `out` and `err` are NULL or valid pointers.
#[no_mangle]
pub unsafe extern "C" fn hb_bond_sizer_new(
    inputs: *const HbBondInputs,
    out: *mut *mut HbBondSizer,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        let sizer = Sizer::new(deref_inputs(inputs)?)?;
        Ok(Box::into_raw(Box::new(HbBondSizer { sizer })))
    })
}

/// Free a sizer (NULL is ignored).
///
/// # Safety
/// `sizer` is NULL or from `hb_bond_sizer_new`, and is not used afterwards.
#[no_mangle]
pub unsafe extern "C" fn hb_bond_sizer_free(sizer: *mut HbBondSizer) {
    if !sizer.is_null() {
        // SAFETY: allocated by Box::into_raw in hb_bond_sizer_new.
        drop(unsafe { Box::from_raw(sizer) });
    }
}

/// The sizer's bulk quantities: F_pK, mean filling angle, rupture distance,
/// solubility, crystallisation progress, extrapolated flag.
///
/// # Safety
/// Pointers are NULL or valid.
#[no_mangle]
pub unsafe extern "C" fn hb_bond_sizer_info(
    sizer: *const HbBondSizer,
    out: *mut HbSizerInfo,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || Ok(deref_sizer(sizer)?.info))
}

/// Bond of one pair at gap `a/dp` (negative for overlap): equations (7), (9)-(14).
///
/// # Safety
/// Pointers are NULL or valid.
#[no_mangle]
pub unsafe extern "C" fn hb_bond_sizer_pair(
    sizer: *const HbBondSizer,
    gap_ratio: f64,
    out: *mut HbPairBond,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || deref_sizer(sizer)?.pair(gap_ratio))
}

/// Check the array pointers of an array call; `n = 0` accepts NULL.
fn arrays<'a, T>(
    gaps: *const f64,
    out: *mut T,
    n: usize,
) -> Result<(&'a [f64], &'a mut [T]), ApiError> {
    if n == 0 {
        return Ok((&[], &mut []));
    }
    if gaps.is_null() {
        return Err(ApiError::null("gap_ratios"));
    }
    if out.is_null() {
        return Err(ApiError::null("out"));
    }
    // SAFETY: the caller's contract: `gaps` and `out` hold `n` elements each.
    Ok(unsafe {
        (
            core::slice::from_raw_parts(gaps, n),
            core::slice::from_raw_parts_mut(out, n),
        )
    })
}

fn array_call<T>(
    sizer: *const HbBondSizer,
    gaps: *const f64,
    n: usize,
    out: *mut T,
    err: *mut HbError,
    each: impl Fn(&Sizer, f64) -> Result<T, ApiError>,
) -> HbStatus {
    let mut unit = ();
    guarded(err, &mut unit, || {
        let s = deref_sizer(sizer).map_err(|e| (e, -1))?;
        let (g, o) = arrays(gaps, out, n).map_err(|e| (e, -1))?;
        for (k, (dst, &gap)) in o.iter_mut().zip(g).enumerate() {
            *dst = each(s, gap).map_err(|e| (e, k as i64))?;
        }
        Ok(())
    })
}

/// Bonds of `n` pairs at gaps `gap_ratios[0..n]` into `out[0..n]`. Stops at
/// the first rejected gap: its index is `err->index`, the elements before it
/// are written.
///
/// # Safety
/// `gap_ratios` and `out` hold `n` elements (or are NULL with `n = 0`).
#[no_mangle]
pub unsafe extern "C" fn hb_bond_sizer_pairs(
    sizer: *const HbBondSizer,
    gap_ratios: *const f64,
    n: usize,
    out: *mut HbPairBond,
    err: *mut HbError,
) -> HbStatus {
    array_call(sizer, gap_ratios, n, out, err, |s, g| s.pair(g))
}

/// Bond radii `R_B/dp` of `n` pairs (0 past the rupture distance): the lean
/// array call of a DEM code's bond creation. Errors as `hb_bond_sizer_pairs`.
///
/// # Safety
/// `gap_ratios` and `bond_radius_over_dp` hold `n` elements (or are NULL with `n = 0`).
#[no_mangle]
pub unsafe extern "C" fn hb_bond_sizer_bond_radii(
    sizer: *const HbBondSizer,
    gap_ratios: *const f64,
    n: usize,
    bond_radius_over_dp: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    array_call(sizer, gap_ratios, n, bond_radius_over_dp, err, |s, g| {
        s.bond_radius(g)
    })
}

/// Size a bulk state and one pair: the numbers of `hygrobond bond --json`.
///
/// # Safety
/// Pointers are NULL or valid.
#[no_mangle]
pub unsafe extern "C" fn hb_bond_pair(
    inputs: *const HbBondInputs,
    gap_ratio: f64,
    out: *mut HbBondResult,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        let s = Sizer::new(deref_inputs(inputs)?)?;
        Ok(HbBondResult {
            info: s.info,
            pair: s.pair(gap_ratio)?,
        })
    })
}
