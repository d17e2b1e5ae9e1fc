//! Saturation and moisture: equations (1), (15), (16) and the urea sorption
//! isotherm of Table 4.

use crate::error::{check, ErrorKind, KernelError, Result, ValidRange};
use crate::param::Param;

/// Equation (1): liquid saturation `S = V_liquid / V_pores = V_liquid / (eps V_total)`.
///
/// `liquid_volume_m3` >= 0, `porosity` in (0, 1), `total_volume_m3` > 0. Returns `S` (-).
pub fn saturation_from_volumes(
    liquid_volume_m3: f64,
    porosity: f64,
    total_volume_m3: f64,
) -> Result<f64> {
    check(
        Param::LiquidVolumeM3,
        liquid_volume_m3,
        ValidRange::non_negative(),
    )?;
    check(Param::Porosity, porosity, ValidRange::open(0.0, 1.0))?;
    check(
        Param::TotalVolumeM3,
        total_volume_m3,
        ValidRange::positive(),
    )?;
    finite(
        Param::Saturation,
        liquid_volume_m3 / (porosity * total_volume_m3),
    )
}

/// Equation (15): mass-based moisture content `X = m_liquid / m_particle,dry` (-).
pub fn moisture_content(liquid_mass_kg: f64, dry_particle_mass_kg: f64) -> Result<f64> {
    check(
        Param::LiquidMassKg,
        liquid_mass_kg,
        ValidRange::non_negative(),
    )?;
    check(
        Param::DryParticleMassKg,
        dry_particle_mass_kg,
        ValidRange::positive(),
    )?;
    finite(
        Param::MoistureContent,
        liquid_mass_kg / dry_particle_mass_kg,
    )
}

/// Equation (16): saturation from moisture content,
/// `S = X (1 - eps)/eps * rho_particle/rho_liquid` (-).
///
/// `moisture_content` X >= 0 (a fraction, 0.0067 for 0.67 %), `porosity` in
/// (0, 1), densities in kg/m^3.
pub fn saturation_from_moisture(
    moisture_content: f64,
    porosity: f64,
    particle_density_kg_m3: f64,
    liquid_density_kg_m3: f64,
) -> Result<f64> {
    check(
        Param::MoistureContent,
        moisture_content,
        ValidRange::non_negative(),
    )?;
    check(Param::Porosity, porosity, ValidRange::open(0.0, 1.0))?;
    check(
        Param::ParticleDensityKgM3,
        particle_density_kg_m3,
        ValidRange::positive(),
    )?;
    check(
        Param::LiquidDensityKgM3,
        liquid_density_kg_m3,
        ValidRange::positive(),
    )?;
    finite(
        Param::Saturation,
        moisture_content * (1.0 - porosity) / porosity * particle_density_kg_m3
            / liquid_density_kg_m3,
    )
}

/// Table 4: relative humidity (%) of the urea sorption isotherm at 25 °C.
pub const SORPTION_RH_PCT: [f64; 6] = [12.0, 33.0, 53.0, 76.0, 92.0, 97.0];
/// Table 4: moisture content `X` (%) at [`SORPTION_RH_PCT`].
pub const SORPTION_X_PCT: [f64; 6] = [0.09, 0.11, 0.11, 0.67, 49.37, 58.50];

/// Table 4: moisture content `X` (fraction) of urea at 25 °C from the
/// relative humidity `RH` (%), by piecewise-linear interpolation of `X` in
/// `RH` between the table's points (exact at them; monotone, as the table).
/// `RH` outside 12-97 % is an error, never an extrapolation.
pub fn sorption_moisture_content(relative_humidity_pct: f64) -> Result<f64> {
    let valid = ValidRange::closed(SORPTION_RH_PCT[0], SORPTION_RH_PCT[5]);
    check(Param::RelativeHumidityPct, relative_humidity_pct, valid)?;
    let x_pct =
        crate::interp::piecewise_linear(&SORPTION_RH_PCT, &SORPTION_X_PCT, relative_humidity_pct);
    Ok(x_pct / 100.0)
}

/// Turn an overflow (huge but individually valid inputs) into an error
/// rather than an infinite result.
pub(crate) fn finite(param: Param, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(KernelError {
            param,
            value,
            valid: ValidRange::open(f64::NEG_INFINITY, f64::INFINITY),
            kind: ErrorKind::OutOfRange,
        })
    }
}
