//! The kernel's scalar operations in the C ABI: bulk state, bridges (exact
//! toroid and cubic), moisture conversions, solubility, bond radius and
//! stiffnesses. Each writes its result to `*out` and returns a status.

use crate::api::{
    self, HbBulkState, HbCubicRoot, HbFastBridge, HbRadii, HbRupture, HbToroidalBridge,
    HbTwoSphereBond, HbTwoSphereBridge, HbTwoSphereInputs,
};
use crate::error::HbStatus;
use crate::{scalar, ApiError, HbError};

// Written out (not by a macro) so that cbindgen, which does not expand macros, sees them.

/// Equations (2)-(4), (6)-(8): mean filling angle and bulk pressure F_pK
/// of a bulk state (saturation, porosity, contact angle in degrees).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_bulk_state(
    saturation: f64,
    porosity: f64,
    contact_angle_deg: f64,
    validity: u32,
    out: *mut HbBulkState,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::bulk_state(saturation, porosity, contact_angle_deg, validity)
    })
}

/// The stable exact toroidal bridge at pressure F_pK and gap a/dp
/// (`bridge` 0 past the rupture distance).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_toroidal_bridge(
    f_pk: f64,
    gap_ratio: f64,
    contact_angle_deg: f64,
    out: *mut HbToroidalBridge,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::toroidal_bridge(f_pk, gap_ratio, contact_angle_deg)
    })
}

/// Rupture point (largest gap, filling angle there) of the exact toroidal isobar F_pK.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_toroidal_rupture(
    f_pk: f64,
    contact_angle_deg: f64,
    out: *mut HbRupture,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || api::toroidal_rupture(f_pk, contact_angle_deg))
}

/// Equations (9)-(12): filling angle on the cubic's stable branch at F_pK and a/dp.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_cubic_filling_angle(
    f_pk: f64,
    gap_ratio: f64,
    contact_angle_deg: f64,
    validity: u32,
    out: *mut HbCubicRoot,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::cubic_filling_angle(f_pk, gap_ratio, contact_angle_deg, validity)
    })
}

/// Equations (6)-(7): radii R1/dp, R2/dp at a filling angle (degrees) and gap.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_bridge_radii(
    filling_angle_deg: f64,
    gap_ratio: f64,
    contact_angle_deg: f64,
    out: *mut HbRadii,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::bridge_radii(filling_angle_deg, gap_ratio, contact_angle_deg)
    })
}

/// Table 4: moisture content X (fraction) of urea at relative humidity RH (%), 12-97 %.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_sorption_moisture_content(
    relative_humidity_pct: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::sorption_moisture_content(relative_humidity_pct)
    })
}

/// Equation (16): saturation S from moisture content X, porosity and densities (kg/m^3).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_saturation_from_moisture(
    moisture_content: f64,
    porosity: f64,
    particle_density_kg_m3: f64,
    liquid_density_kg_m3: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::saturation_from_moisture(
            moisture_content,
            porosity,
            particle_density_kg_m3,
            liquid_density_kg_m3,
        )
    })
}

/// Equation (1): saturation S from liquid volume, porosity and total volume (m^3).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_saturation_from_volumes(
    liquid_volume_m3: f64,
    porosity: f64,
    total_volume_m3: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::saturation_from_volumes(liquid_volume_m3, porosity, total_volume_m3)
    })
}

/// Equation (15): moisture content X from liquid and dry particle masses (kg).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_moisture_content(
    liquid_mass_kg: f64,
    dry_particle_mass_kg: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::moisture_content(liquid_mass_kg, dry_particle_mass_kg)
    })
}

/// Density of saturated liquid water (kg/m^3) at a temperature (°C), IAPWS.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_water_density(
    temperature_c: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || api::water_density(temperature_c))
}

/// Surface tension of water (N/m) at a temperature (°C), IAPWS R1-76.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_water_surface_tension(
    temperature_c: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || api::water_surface_tension(temperature_c))
}

/// Table 3: solubility L (g/g) of urea in water at 0-100 °C.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_solubility(
    temperature_c: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || api::solubility(temperature_c))
}

/// Equation (14): bond radius R_B = L R2 (1 - exp(-t_storage/t63)), unit of R2.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_bond_radius(
    liquid_bridge_radius: f64,
    storage_time_h: f64,
    t63_h: f64,
    solubility: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::bond_radius(liquid_bridge_radius, storage_time_h, t63_h, solubility)
    })
}

/// Equations (17)-(18): bond normal stiffness per area k_N = E/dp (N/m^3).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_normal_stiffness_per_area(
    youngs_modulus_pa: f64,
    diameter_m: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::normal_stiffness_per_area(youngs_modulus_pa, diameter_m)
    })
}

/// Equations (17), (19): bond shear stiffness per area k_T = E/(2 R_B) (N/m^3).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_shear_stiffness_per_area(
    youngs_modulus_pa: f64,
    bond_radius_m: f64,
    out: *mut f64,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::shear_stiffness_per_area(youngs_modulus_pa, bond_radius_m)
    })
}

/// The stable bridge between two spheres (`R_small/R_large = radius_ratio`,
/// lengths over the larger sphere's diameter) at pressure F_pK and gap a/dp:
/// the exact Laplace-Young meniscus (`HB_GEOMETRY_LAPLACE_YOUNG`) or the
/// two-radius toroid (`HB_GEOMETRY_TOROID`), as `hygrobond bridge --geometry
/// ... --f-pk F --json` (`bridge` 0 past the rupture distance).
/// docs/laplace-young.md.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_two_sphere_bridge(
    geometry: u32,
    radius_ratio: f64,
    contact_angle_deg: f64,
    f_pk: f64,
    gap_ratio: f64,
    out: *mut HbTwoSphereBridge,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::two_sphere_bridge(geometry, radius_ratio, contact_angle_deg, f_pk, gap_ratio)
    })
}

/// The stable Laplace-Young bridge of liquid volume V/dp^3 between two
/// spheres at gap a/dp, as `hygrobond bridge --volume-over-dp3 V --json`
/// (`f_pk` found on the stable branch; `bridge` 0 past rupture; the rupture
/// distance is the pressure-controlled one, a lower bound).
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_laplace_young_bridge_for_volume(
    radius_ratio: f64,
    contact_angle_deg: f64,
    volume_over_dp3: f64,
    gap_ratio: f64,
    out: *mut HbTwoSphereBridge,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::laplace_young_bridge_for_volume(
            radius_ratio,
            contact_angle_deg,
            volume_over_dp3,
            gap_ratio,
        )
    })
}

/// The stable Laplace-Young bridge from the kernel's committed table (the
/// fast path for a DEM's per-pair sizing, about 1 us; filling angles within
/// 1e-5 rad of `hb_two_sphere_bridge`'s exact solve, gaps within 1e-9 dp of
/// rupture solved exactly): `R_small/R_large = radius_ratio` in [0.25, 1],
/// contact angle 0-40 deg, F_pK in [0.1, 18], gap a/dp >= -0.01 (`bridge` 0
/// past the rupture distance). docs/laplace-young.md.
///
/// # Safety
/// `out` and `err` are NULL or valid pointers (a NULL `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_laplace_young_table_bridge(
    radius_ratio: f64,
    contact_angle_deg: f64,
    f_pk: f64,
    gap_ratio: f64,
    out: *mut HbFastBridge,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        api::laplace_young_table_bridge(radius_ratio, contact_angle_deg, f_pk, gap_ratio)
    })
}

/// The two-sphere bond (issue 14) of radii `radius_a_m`, `radius_b_m` (m) at
/// surface gap `gap_m` (m, negative: overlap) in the bulk state `inputs`:
/// (2), (6)-(8) at the reference diameter for the bulk pressure, the
/// Laplace-Young or two-radius toroidal bridge at the pair's gap, (13)-(14)
/// on its neck radius, and the pair's rupture distance; as `hygrobond bond
/// --geometry ... --radius-ratio ... --json` (`bridge` 0 past rupture).
/// The Laplace-Young route solves the bridge and the rupture exactly (a
/// shooting solve each, not the table's fast path). docs/size-distribution.md.
///
/// # Safety
/// Pointers are NULL or valid (a NULL `inputs` or `out` is `HB_ERR_NULL_POINTER`).
#[no_mangle]
pub unsafe extern "C" fn hb_two_sphere_bond(
    inputs: *const HbTwoSphereInputs,
    radius_a_m: f64,
    radius_b_m: f64,
    gap_m: f64,
    out: *mut HbTwoSphereBond,
    err: *mut HbError,
) -> HbStatus {
    scalar(err, out, || {
        // SAFETY: the caller passes NULL or a pointer to a readable HbTwoSphereInputs.
        let inputs = unsafe { inputs.as_ref() }.ok_or_else(|| ApiError::null("inputs"))?;
        api::two_sphere_bond(inputs, radius_a_m, radius_b_m, gap_m)
    })
}
