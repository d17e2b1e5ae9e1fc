//! Properties of liquid water, for converting the dimensionless results to
//! SI (capillary pressure, force) and moisture to saturation (16).
//! Valid from 0.01 °C to the critical point; here 0-100 °C.

use crate::error::{check, Result, ValidRange};
use crate::param::Param;

/// Critical temperature of water (K), IAPWS.
const T_CRIT_K: f64 = 647.096;
/// Critical density of water (kg/m^3), IAPWS.
const RHO_CRIT: f64 = 322.0;
const TEMPERATURE_RANGE: ValidRange = ValidRange::closed(0.0, 100.0);

fn tau(temperature_c: f64) -> Result<f64> {
    let t = check(Param::TemperatureC, temperature_c, TEMPERATURE_RANGE)?;
    Ok(1.0 - (t + 273.15) / T_CRIT_K)
}

/// Surface tension of water against its vapour (N/m), IAPWS R1-76(2014):
/// `sigma = 235.8e-3 tau^1.256 (1 - 0.625 tau)`, `tau = 1 - T/T_c`.
pub fn surface_tension_n_m(temperature_c: f64) -> Result<f64> {
    let tau = tau(temperature_c)?;
    Ok(235.8e-3 * libm::pow(tau, 1.256) * (1.0 - 0.625 * tau))
}

/// Density of saturated liquid water (kg/m^3), IAPWS SR1-86(1992) auxiliary
/// equation (Wagner & Pruss 2002, eq. 2.6). At atmospheric pressure the
/// liquid density differs from it by less than 5e-5 relative below 100 °C.
pub fn liquid_density_kg_m3(temperature_c: f64) -> Result<f64> {
    const B: [f64; 6] = [
        1.992_740_64,
        1.099_653_42,
        -0.510_839_303,
        -1.754_934_79,
        -45.517_035_2,
        -6.746_944_50e5,
    ];
    const EXP: [f64; 6] = [
        1.0 / 3.0,
        2.0 / 3.0,
        5.0 / 3.0,
        16.0 / 3.0,
        43.0 / 3.0,
        110.0 / 3.0,
    ];
    let tau = tau(temperature_c)?;
    let mut ratio = 1.0;
    for (b, e) in B.iter().zip(EXP.iter()) {
        ratio += b * libm::pow(tau, *e);
    }
    Ok(RHO_CRIT * ratio)
}
