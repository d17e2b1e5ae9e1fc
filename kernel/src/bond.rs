//! Bond radius against storage time, equations (13)-(14), and the
//! solubility of urea in water, Table 3.

use crate::error::{check, Result, ValidRange};
use crate::param::Param;

/// Table 3: temperature (°C) of the urea solubility table (Meessen 2012).
pub const SOLUBILITY_T_C: [f64; 6] = [0.0, 20.0, 40.0, 60.0, 80.0, 100.0];
/// Table 3: solubility `L` of urea in water (g/g) at [`SOLUBILITY_T_C`].
pub const SOLUBILITY_G_G: [f64; 6] = [0.65, 1.07, 1.65, 2.53, 4.05, 7.40];

/// Table 3: solubility `L` (g/g) of urea in water at `temperature_c` (°C),
/// interpolated linearly in `ln L` between the table's points (exact at
/// them; solubility grows about exponentially with temperature, which this
/// follows between points). Outside 0-100 °C an error.
pub fn solubility(temperature_c: f64) -> Result<f64> {
    check(
        Param::TemperatureC,
        temperature_c,
        ValidRange::closed(0.0, 100.0),
    )?;
    let mut ln_l = [0.0; 6];
    for (dst, &l) in ln_l.iter_mut().zip(SOLUBILITY_G_G.iter()) {
        *dst = libm::log(l);
    }
    Ok(libm::exp(crate::interp::piecewise_linear(
        &SOLUBILITY_T_C,
        &ln_l,
        temperature_c,
    )))
}

/// Crystallisation progress `1 - exp(-t_storage/t63)` (-) of (13)-(14).
/// `storage_time_h` >= 0, `t63_h` > 0 (both in hours, only their ratio counts).
pub fn crystallisation_progress(storage_time_h: f64, t63_h: f64) -> Result<f64> {
    check(
        Param::StorageTimeH,
        storage_time_h,
        ValidRange::non_negative(),
    )?;
    check(Param::T63H, t63_h, ValidRange::positive())?;
    // -expm1(-x) keeps full precision for short storage times.
    Ok(-libm::expm1(-storage_time_h / t63_h))
}

/// Equation (14): bond radius `R_B = L R2 (1 - exp(-t_storage/t63))` (same
/// unit as `liquid_bridge_radius`, e.g. m or `R2/dp`). Equation (13) is the
/// case `solubility = 1`. `R_B` rises with storage time towards `L R2`.
pub fn bond_radius(
    liquid_bridge_radius: f64,
    storage_time_h: f64,
    t63_h: f64,
    solubility_g_g: f64,
) -> Result<f64> {
    check(
        Param::LiquidBridgeRadius,
        liquid_bridge_radius,
        ValidRange::non_negative(),
    )?;
    check(Param::Solubility, solubility_g_g, ValidRange::positive())?;
    let progress = crystallisation_progress(storage_time_h, t63_h)?;
    crate::moisture::finite(
        Param::BondRadius,
        solubility_g_g * liquid_bridge_radius * progress,
    )
}
