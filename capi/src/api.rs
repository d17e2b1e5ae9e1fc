//! The safe Rust layer under the C ABI and the Python package: the kernel's
//! user-facing operations with degrees for angles (as the `hygrobond` CLI),
//! plain `#[repr(C)]` results and [`ApiError`]s. Every conversion is the
//! CLI's (`to_radians`, `to_degrees`, `radius_factor / solubility`), so the
//! numbers are the CLI's to the last bit.

use crate::error::{check, ApiError};
use hygrobond_kernel::laplace_young as ly;
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::{
    bond, capillary, cubic, filling, moisture, stiffness, toroidal, water, ValidRange, Validity,
};

/// `method`: the paper's cubic (9)-(12).
pub const HB_METHOD_CUBIC: u32 = 0;
/// `method`: the exact toroidal isobar.
pub const HB_METHOD_EXACT: u32 = 1;
/// `validity`: inputs outside the paper's validity range are errors.
pub const HB_VALIDITY_STRICT: u32 = 0;
/// `validity`: inputs outside the paper's validity range are computed and flagged.
pub const HB_VALIDITY_PERMISSIVE: u32 = 1;
/// `solubility_source`: use `solubility` (g/g); 1 gives equation (13).
pub const HB_SOLUBILITY_GIVEN: u32 = 0;
/// `solubility_source`: urea's solubility at `temperature_c`, Table 3.
pub const HB_SOLUBILITY_UREA_AT_TEMPERATURE: u32 = 1;

/// Inputs of the bond model for one bulk state (Table 2), as `hygrobond bond`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HbBondInputs {
    /// Bulk liquid saturation S (-).
    pub saturation: f64,
    /// Bulk porosity eps (-).
    pub porosity: f64,
    /// Contact angle delta (degrees), 0 <= delta < 90.
    pub contact_angle_deg: f64,
    /// Storage time t_storage (h).
    pub storage_time_h: f64,
    /// Crystallisation time t63 (h).
    pub t63_h: f64,
    /// Solubility L (g/g), used with `HB_SOLUBILITY_GIVEN`.
    pub solubility: f64,
    /// Temperature (°C), used with `HB_SOLUBILITY_UREA_AT_TEMPERATURE`.
    pub temperature_c: f64,
    /// `HB_SOLUBILITY_GIVEN` or `HB_SOLUBILITY_UREA_AT_TEMPERATURE`.
    pub solubility_source: u32,
    /// `HB_METHOD_CUBIC` or `HB_METHOD_EXACT`.
    pub method: u32,
    /// `HB_VALIDITY_STRICT` or `HB_VALIDITY_PERMISSIVE`.
    pub validity: u32,
}

/// What a sizer derives from its bulk state, as `hygrobond bond --json`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbSizerInfo {
    /// Bulk dimensionless pressure F_pK, equation (8) at a = 0.
    pub f_pk: f64,
    /// Mean filling angle (degrees), equation (2).
    pub mean_filling_angle_deg: f64,
    /// Rupture distance a/dp of the chosen method: larger gaps get no bond.
    pub rupture_gap_ratio: f64,
    /// Solubility L (g/g) used in (14).
    pub solubility: f64,
    /// 1 - exp(-t_storage/t63) of (13)-(14).
    pub crystallisation_progress: f64,
    /// 1 if an input lay outside the model's validity range (permissive only).
    pub extrapolated: u32,
}

/// The liquid bridge and solid bond of one pair; all zero when `bridge` is 0
/// (the gap lies past the rupture distance).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbPairBond {
    /// 1 if the pair has a bridge (and a bond), 0 past the rupture distance.
    pub bridge: u32,
    /// Local half filling angle (degrees).
    pub filling_angle_deg: f64,
    /// Neck radius R2/dp, equation (7).
    pub liquid_bridge_radius_over_dp: f64,
    /// Bond radius R_B/dp, equations (13)-(14).
    pub bond_radius_over_dp: f64,
    /// Toroidal liquid volume V/dp^3.
    pub liquid_volume_over_dp3: f64,
}

/// A bulk state sized once; [`Sizer::pair`] is the per-pair hot path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sizer {
    pub kernel: BondSizer,
    pub info: HbSizerInfo,
}

pub fn validity(v: u32) -> Result<Validity, ApiError> {
    match v {
        HB_VALIDITY_STRICT => Ok(Validity::Strict),
        HB_VALIDITY_PERMISSIVE => Ok(Validity::Permissive),
        _ => Err(ApiError::invalid_choice(
            "validity",
            v as f64,
            "0 (strict) or 1 (permissive)",
        )),
    }
}

fn method(m: u32) -> Result<FillingAngleMethod, ApiError> {
    match m {
        HB_METHOD_CUBIC => Ok(FillingAngleMethod::Cubic),
        HB_METHOD_EXACT => Ok(FillingAngleMethod::ExactToroidal),
        _ => Err(ApiError::invalid_choice(
            "method",
            m as f64,
            "0 (cubic) or 1 (exact)",
        )),
    }
}

/// Contact angle (degrees) to the kernel's radians, checked as the CLI does.
pub fn contact_angle(deg: f64) -> Result<f64, ApiError> {
    Ok(check("contact_angle_deg", deg, ValidRange::closed_open(0.0, 90.0))?.to_radians())
}

impl Sizer {
    /// Equations (2), (6)-(8) and the time factor of (14) for a bulk state.
    pub fn new(inputs: &HbBondInputs) -> Result<Self, ApiError> {
        let policy = validity(inputs.validity)?;
        let method = method(inputs.method)?;
        let solubility = match inputs.solubility_source {
            HB_SOLUBILITY_GIVEN => inputs.solubility,
            HB_SOLUBILITY_UREA_AT_TEMPERATURE => bond::solubility(inputs.temperature_c)?,
            s => {
                return Err(ApiError::invalid_choice(
                    "solubility_source",
                    s as f64,
                    "0 (given) or 1 (urea at temperature_c)",
                ))
            }
        };
        let kernel = BondSizer::new(
            BondInputs {
                saturation: inputs.saturation,
                porosity: inputs.porosity,
                contact_angle_rad: contact_angle(inputs.contact_angle_deg)?,
                storage_time_h: inputs.storage_time_h,
                t63_h: inputs.t63_h,
                solubility,
                method,
            },
            policy,
        )?;
        let info = HbSizerInfo {
            f_pk: kernel.f_pk,
            mean_filling_angle_deg: kernel.mean_filling_angle_rad.to_degrees(),
            rupture_gap_ratio: kernel.rupture_gap_ratio,
            solubility,
            crystallisation_progress: kernel.radius_factor / solubility,
            extrapolated: kernel.extrapolated as u32,
        };
        Ok(Self { kernel, info })
    }

    /// Equations (7), (13)-(14) at the local filling angle of gap `a/dp`.
    #[inline]
    pub fn pair(&self, gap_ratio: f64) -> Result<HbPairBond, ApiError> {
        Ok(match self.kernel.pair(gap_ratio)? {
            Some(p) => HbPairBond {
                bridge: 1,
                filling_angle_deg: p.filling_angle_rad.to_degrees(),
                liquid_bridge_radius_over_dp: p.liquid_bridge_radius_over_dp,
                bond_radius_over_dp: p.bond_radius_over_dp,
                liquid_volume_over_dp3: p.liquid_volume_over_dp3,
            },
            None => HbPairBond::default(),
        })
    }

    /// Bond radius `R_B/dp` alone (0 past the rupture distance): the kernel's
    /// `BondSizer::bond_radius`, `BondSizer::pair` without the bridge volume,
    /// the same `radius_factor * R2` of the same (7), so the same bits
    /// (tests/kernel_identity.rs).
    #[inline]
    pub fn bond_radius(&self, gap_ratio: f64) -> Result<f64, ApiError> {
        Ok(self.kernel.bond_radius(gap_ratio)?)
    }
}

/// Mean filling angle (2) and bulk pressure F_pK (8) of a bulk state.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbBulkState {
    pub mean_filling_angle_deg: f64,
    pub f_pk: f64,
    pub extrapolated: u32,
}

/// Equations (2)-(4), (6)-(8): `hygrobond bridge` without a gap.
pub fn bulk_state(
    saturation: f64,
    porosity: f64,
    contact_angle_deg: f64,
    validity_code: u32,
) -> Result<HbBulkState, ApiError> {
    let policy = validity(validity_code)?;
    let delta = contact_angle(contact_angle_deg)?;
    let beta = filling::mean_filling_angle(saturation, porosity, delta, None, policy)?;
    let f_pk = capillary::bulk_pressure(beta.value, delta)?;
    Ok(HbBulkState {
        mean_filling_angle_deg: beta.value.to_degrees(),
        f_pk,
        extrapolated: beta.extrapolated as u32,
    })
}

/// The stable exact toroidal bridge at a pressure and gap; zero past rupture.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbToroidalBridge {
    pub bridge: u32,
    pub filling_angle_deg: f64,
    pub r1_over_dp: f64,
    pub r2_over_dp: f64,
    pub volume_over_dp3: f64,
    pub force_over_pi_gamma_dp: f64,
}

/// The exact toroidal bridge (6)-(8) at `F_pK` and `a/dp`.
pub fn toroidal_bridge(
    f_pk: f64,
    gap_ratio: f64,
    contact_angle_deg: f64,
) -> Result<HbToroidalBridge, ApiError> {
    let delta = contact_angle(contact_angle_deg)?;
    Ok(match toroidal::bridge(f_pk, gap_ratio, delta)? {
        Some(b) => HbToroidalBridge {
            bridge: 1,
            filling_angle_deg: b.filling_angle_rad.to_degrees(),
            r1_over_dp: b.radii.r1,
            r2_over_dp: b.radii.r2,
            volume_over_dp3: b.volume_over_dp3,
            force_over_pi_gamma_dp: b.force_over_pi_gamma_dp,
        },
        None => HbToroidalBridge::default(),
    })
}

/// Rupture point of the exact toroidal isobar.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbRupture {
    pub gap_ratio: f64,
    pub filling_angle_deg: f64,
}

pub fn toroidal_rupture(f_pk: f64, contact_angle_deg: f64) -> Result<HbRupture, ApiError> {
    let r = toroidal::rupture(f_pk, contact_angle(contact_angle_deg)?)?;
    Ok(HbRupture {
        gap_ratio: r.gap_ratio,
        filling_angle_deg: r.filling_angle_rad.to_degrees(),
    })
}

/// The cubic's filling angle at a gap; `bridge` 0 (and the angle and radius
/// 0) past its rupture distance.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbCubicRoot {
    pub bridge: u32,
    pub filling_angle_deg: f64,
    /// Neck radius R2/dp (7) at the cubic's filling angle and the gap.
    pub r2_over_dp: f64,
    /// The cubic's own rupture distance a/dp.
    pub rupture_gap_ratio: f64,
    pub extrapolated: u32,
}

/// Equations (9)-(12): the cubic's stable root at `F_pK` and `a/dp`.
pub fn cubic_filling_angle(
    f_pk: f64,
    gap_ratio: f64,
    contact_angle_deg: f64,
    validity_code: u32,
) -> Result<HbCubicRoot, ApiError> {
    let policy = validity(validity_code)?;
    let delta = contact_angle(contact_angle_deg)?;
    let c = cubic::filling_angle(f_pk, gap_ratio, delta, policy)?;
    let r2 = match c.value.filling_angle_rad {
        Some(b) => capillary::radii(b, gap_ratio, delta)?.r2,
        None => 0.0,
    };
    Ok(HbCubicRoot {
        bridge: c.value.filling_angle_rad.is_some() as u32,
        filling_angle_deg: c.value.filling_angle_rad.map_or(0.0, f64::to_degrees),
        r2_over_dp: r2,
        rupture_gap_ratio: c.value.rupture_gap_ratio,
        extrapolated: c.extrapolated as u32,
    })
}

/// Equations (6)-(7): `R1/dp`, `R2/dp` at filling angle (deg) and gap.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbRadii {
    pub r1_over_dp: f64,
    pub r2_over_dp: f64,
}

pub fn bridge_radii(
    filling_angle_deg: f64,
    gap_ratio: f64,
    contact_angle_deg: f64,
) -> Result<HbRadii, ApiError> {
    let r = capillary::radii(
        filling_angle_deg.to_radians(),
        gap_ratio,
        contact_angle(contact_angle_deg)?,
    )?;
    Ok(HbRadii {
        r1_over_dp: r.r1,
        r2_over_dp: r.r2,
    })
}

/// Table 4: moisture content X (fraction) of urea at RH (%).
pub fn sorption_moisture_content(relative_humidity_pct: f64) -> Result<f64, ApiError> {
    Ok(moisture::sorption_moisture_content(relative_humidity_pct)?)
}

/// Equation (16): saturation from moisture content.
pub fn saturation_from_moisture(x: f64, eps: f64, rho_p: f64, rho_l: f64) -> Result<f64, ApiError> {
    Ok(moisture::saturation_from_moisture(x, eps, rho_p, rho_l)?)
}

/// Equation (1): saturation from volumes.
pub fn saturation_from_volumes(v_l: f64, eps: f64, v_total: f64) -> Result<f64, ApiError> {
    Ok(moisture::saturation_from_volumes(v_l, eps, v_total)?)
}

/// Equation (15): moisture content from masses.
pub fn moisture_content(m_l: f64, m_dry: f64) -> Result<f64, ApiError> {
    Ok(moisture::moisture_content(m_l, m_dry)?)
}

/// IAPWS saturated-liquid density of water (kg/m^3) at `temperature_c`.
pub fn water_density(temperature_c: f64) -> Result<f64, ApiError> {
    Ok(water::liquid_density_kg_m3(temperature_c)?)
}

/// IAPWS surface tension of water (N/m) at `temperature_c`.
pub fn water_surface_tension(temperature_c: f64) -> Result<f64, ApiError> {
    Ok(water::surface_tension_n_m(temperature_c)?)
}

/// Table 3: solubility of urea (g/g) at `temperature_c`.
pub fn solubility(temperature_c: f64) -> Result<f64, ApiError> {
    Ok(bond::solubility(temperature_c)?)
}

/// Equation (14): `R_B = L R2 (1 - exp(-t/t63))`.
pub fn bond_radius(r2: f64, t: f64, t63: f64, l: f64) -> Result<f64, ApiError> {
    Ok(bond::bond_radius(r2, t, t63, l)?)
}

/// Equations (17)-(18): `k_N = E / dp` (N/m^3).
pub fn normal_stiffness_per_area(e: f64, dp: f64) -> Result<f64, ApiError> {
    Ok(stiffness::normal_stiffness_per_area(e, dp)?)
}

/// Equations (17), (19): `k_T = E / (2 R_B)` (N/m^3).
pub fn shear_stiffness_per_area(e: f64, rb: f64) -> Result<f64, ApiError> {
    Ok(stiffness::shear_stiffness_per_area(e, rb)?)
}

/// `geometry`: the exact axisymmetric (Laplace-Young) meniscus.
pub const HB_GEOMETRY_LAPLACE_YOUNG: u32 = 0;
/// `geometry`: the circular (toroidal, Pietsch-Rumpf) meniscus for two radii.
pub const HB_GEOMETRY_TOROID: u32 = 1;

/// A liquid bridge between two spheres of radii `R_large = dp/2` and
/// `R_small = Q dp/2`, as `hygrobond bridge --geometry ... --json` (lengths
/// over the LARGER sphere's diameter). Past the rupture distance `bridge`
/// is 0 and the bridge's values are 0 (the CLI's nulls).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbTwoSphereBridge {
    /// 1 if the gap has a (stable) bridge, 0 past the rupture distance.
    pub bridge: u32,
    /// 1 if the bridge lies on the pressure-stable branch (every returned bridge does).
    pub stable: u32,
    /// `F_pK = p_K dp / gamma` of the bridge (given, or found from the volume; 0 without a bridge
    /// on the volume route).
    pub f_pk: f64,
    /// Half filling angle on the larger sphere (degrees).
    pub filling_angle_large_deg: f64,
    /// Half filling angle on the smaller sphere (degrees).
    pub filling_angle_small_deg: f64,
    /// Smallest meniscus radius `R2/dp` (at the neck, or at a contact line if the neck lies
    /// outside the bridge).
    pub neck_radius_over_dp: f64,
    /// Liquid volume `V/dp^3`.
    pub volume_over_dp3: f64,
    /// Capillary force `F/(pi gamma dp)`, attractive positive.
    pub force_over_pi_gamma_dp: f64,
    /// 1 if `rupture_gap_ratio` is defined (always on the pressure route; on the volume route 0
    /// when no pressure-controlled rupture bridge has the volume).
    pub has_rupture: u32,
    /// Rupture distance `a/dp` (pressure route: of the isobar; volume route: the lower bound
    /// of `docs/laplace-young.md`), 0 when `has_rupture` is 0.
    pub rupture_gap_ratio: f64,
}

fn two_sphere(b: Option<ly::Bridge>, rupture: Option<f64>, f_pk: f64) -> HbTwoSphereBridge {
    let mut out = match b {
        Some(b) => HbTwoSphereBridge {
            bridge: 1,
            stable: 1,
            f_pk,
            // Sphere A is the larger one (Spheres::from_ratio), as in the CLI.
            filling_angle_large_deg: b.filling_angle_a_rad.to_degrees(),
            filling_angle_small_deg: b.filling_angle_b_rad.to_degrees(),
            neck_radius_over_dp: b.neck_radius_over_dp,
            volume_over_dp3: b.volume_over_dp3,
            force_over_pi_gamma_dp: b.force_over_pi_gamma_dp,
            ..HbTwoSphereBridge::default()
        },
        None => HbTwoSphereBridge {
            f_pk,
            ..HbTwoSphereBridge::default()
        },
    };
    if let Some(r) = rupture {
        out.has_rupture = 1;
        out.rupture_gap_ratio = r;
    }
    out
}

/// The stable two-sphere bridge at pressure `F_pK` and gap `a/dp`
/// (`hygrobond bridge --geometry laplace-young|toroid --radius-ratio Q
/// --contact-angle-deg D --f-pk F --gap-ratio A`): the same checks and
/// conversions as the CLI, so the same bits.
pub fn two_sphere_bridge(
    geometry_code: u32,
    radius_ratio: f64,
    contact_angle_deg: f64,
    f_pk: f64,
    gap_ratio: f64,
) -> Result<HbTwoSphereBridge, ApiError> {
    let geometry = match geometry_code {
        HB_GEOMETRY_LAPLACE_YOUNG | HB_GEOMETRY_TOROID => geometry_code,
        g => {
            return Err(ApiError::invalid_choice(
                "geometry",
                g as f64,
                "0 (laplace-young) or 1 (toroid)",
            ))
        }
    };
    let delta = contact_angle(contact_angle_deg)?;
    let spheres = ly::Spheres::from_ratio(radius_ratio, delta)?;
    let f = check("f_pk", f_pk, ly::solve::F_PK_RANGE)?;
    let (b, r) = if geometry == HB_GEOMETRY_LAPLACE_YOUNG {
        (
            ly::bridge(f, &spheres, gap_ratio)?,
            ly::rupture(f, &spheres)?,
        )
    } else {
        (
            ly::toroid::bridge(f, &spheres, gap_ratio)?,
            ly::toroid::rupture(f, &spheres)?,
        )
    };
    Ok(two_sphere(b, Some(r.gap_ratio), f))
}

/// The stable Laplace-Young bridge of liquid volume `V/dp^3` at gap `a/dp`
/// (`hygrobond bridge --radius-ratio Q --contact-angle-deg D --volume-over-dp3 V
/// --gap-ratio A`).
pub fn laplace_young_bridge_for_volume(
    radius_ratio: f64,
    contact_angle_deg: f64,
    volume_over_dp3: f64,
    gap_ratio: f64,
) -> Result<HbTwoSphereBridge, ApiError> {
    let delta = contact_angle(contact_angle_deg)?;
    let spheres = ly::Spheres::from_ratio(radius_ratio, delta)?;
    let b = ly::bridge_for_volume(volume_over_dp3, &spheres, gap_ratio)?;
    let r = ly::rupture_for_volume(volume_over_dp3, &spheres)?;
    Ok(two_sphere(
        b,
        r.map(|r| r.gap_ratio),
        b.map_or(0.0, |b| b.f_pk),
    ))
}

/// The fast path's Laplace-Young bridge (the kernel's committed table,
/// `laplace_young::table::lookup`; docs/laplace-young.md): filling angles
/// within 1e-5 rad of the exact solver (measured worst 7.5e-6), about 1 us per
/// pair. No volume (not tabulated). Past the rupture distance `bridge` is 0
/// and the bridge's values are 0.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbFastBridge {
    /// 1 if the gap has a (stable) bridge, 0 past the rupture distance.
    pub bridge: u32,
    /// 1 if the gap lay within 1e-9 dp of the rupture distance and the bridge
    /// was solved exactly instead (about 60 times the cost).
    pub exact: u32,
    /// Half filling angle on the larger sphere (degrees).
    pub filling_angle_large_deg: f64,
    /// Half filling angle on the smaller sphere (degrees).
    pub filling_angle_small_deg: f64,
    /// Smallest meniscus radius `R2/dp`.
    pub neck_radius_over_dp: f64,
    /// Capillary force `F/(pi gamma dp)`, attractive positive.
    pub force_over_pi_gamma_dp: f64,
    /// Rupture distance `a/dp` (interpolated; the exact one when `exact` is 1).
    pub rupture_gap_ratio: f64,
}

/// The stable Laplace-Young bridge from the fast path's table at `F_pK` and gap
/// `a/dp`. The table's ranges: `Q` 0.25-1, contact angle 0-40 deg, `F_pK`
/// 0.1-18, gap from -0.01 (overlap) up.
pub fn laplace_young_table_bridge(
    radius_ratio: f64,
    contact_angle_deg: f64,
    f_pk: f64,
    gap_ratio: f64,
) -> Result<HbFastBridge, ApiError> {
    let deg = check(
        "contact_angle_deg",
        contact_angle_deg,
        ValidRange::closed(0.0, 40.0),
    )?;
    // deg <= 40: to_radians may round 40 deg one ulp above the table's bound.
    let d = deg.to_radians().min(ly::table::DELTA_RANGE.max);
    Ok(match ly::table::lookup(f_pk, radius_ratio, d, gap_ratio)? {
        Some(b) => HbFastBridge {
            bridge: 1,
            exact: b.exact as u32,
            filling_angle_large_deg: b.filling_angle_large_rad.to_degrees(),
            filling_angle_small_deg: b.filling_angle_small_rad.to_degrees(),
            neck_radius_over_dp: b.neck_radius_over_dp,
            force_over_pi_gamma_dp: b.force_over_pi_gamma_dp,
            rupture_gap_ratio: b.rupture_gap_ratio,
        },
        None => HbFastBridge {
            rupture_gap_ratio: ly::table::rupture_gap_ratio(f_pk, radius_ratio, d)?,
            ..HbFastBridge::default()
        },
    })
}

/// Inputs of the two-sphere bond model for one bulk state (issue 14;
/// `hygrobond_kernel::sizing_two::TwoSphereInputs` with the angle in
/// degrees), as `hygrobond bond --geometry G --radius-ratio Q`.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HbTwoSphereInputs {
    /// Bulk liquid saturation S (-).
    pub saturation: f64,
    /// Bulk porosity eps (-).
    pub porosity: f64,
    /// Contact angle delta (degrees), 0 <= delta < 90, the same on both spheres.
    pub contact_angle_deg: f64,
    /// Storage time t_storage (h).
    pub storage_time_h: f64,
    /// Crystallisation time t63 (h).
    pub t63_h: f64,
    /// Solubility L (g/g) of (14); 1 gives (13) (`hb_solubility` gives urea's).
    pub solubility: f64,
    /// Diameter d_ref (m) of the equal spheres at which (6)-(8) give the bulk
    /// F_pK: the bulk pressure is `p_K = F_pK gamma / d_ref` (a packing's
    /// Sauter mean diameter d32; the CLI takes the pair's larger diameter).
    pub reference_diameter_m: f64,
    /// `HB_GEOMETRY_LAPLACE_YOUNG` or `HB_GEOMETRY_TOROID`.
    pub geometry: u32,
    /// `HB_VALIDITY_STRICT` or `HB_VALIDITY_PERMISSIVE`.
    pub validity: u32,
}

/// The two-sphere bond of one pair of radii at one gap (SI lengths; "a" and
/// "b" are the spheres in the order given), as `hygrobond bond --geometry G
/// --radius-ratio Q --json` (whose lengths are over the larger diameter:
/// radii 0.5 and 0.5 Q, `reference_diameter_m` 1). The pair's values are 0
/// when `bridge` is 0 (the gap lies past the rupture distance).
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HbTwoSphereBond {
    /// 1 if the pair has a bridge (and a bond), 0 past the rupture distance.
    pub bridge: u32,
    /// 1 if the saturation lay outside the model's validity range (permissive only).
    pub extrapolated: u32,
    /// Bulk F_pK (8) at a = 0, over `reference_diameter_m`.
    pub f_pk: f64,
    /// Mean filling angle (degrees), equation (2).
    pub mean_filling_angle_deg: f64,
    /// 1 - exp(-t_storage/t63) of (13)-(14).
    pub crystallisation_progress: f64,
    /// Rupture distance (m) of the pair: larger gaps get no bond.
    pub rupture_gap_m: f64,
    /// The pair's `F = F_pK d_L / d_ref` (over the larger diameter d_L).
    pub pair_f_pk: f64,
    /// Half filling angle on sphere a (degrees).
    pub filling_angle_a_deg: f64,
    /// Half filling angle on sphere b (degrees).
    pub filling_angle_b_deg: f64,
    /// Neck radius R2 (m), the meniscus's smallest radius.
    pub neck_radius_m: f64,
    /// Bond radius R_B = L R2 (1 - exp(-t/t63)) (m), (13)-(14).
    pub bond_radius_m: f64,
    /// Liquid volume of the bridge (m^3).
    pub liquid_volume_m3: f64,
    /// Capillary force over pi gamma d_L (-), attractive positive.
    pub force_over_pi_gamma_dl: f64,
}

/// The kernel's `TwoSphereSizer` of a bulk state, then `pair` and
/// `rupture_gap_m` of radii `radius_a_m`, `radius_b_m` (m) at surface gap
/// `gap_m` (m, negative: overlap): the CLI's conversions, so its bits.
pub fn two_sphere_bond(
    inputs: &HbTwoSphereInputs,
    radius_a_m: f64,
    radius_b_m: f64,
    gap_m: f64,
) -> Result<HbTwoSphereBond, ApiError> {
    use hygrobond_kernel::sizing_two::{BridgeGeometry, TwoSphereInputs, TwoSphereSizer};
    let geometry = match inputs.geometry {
        HB_GEOMETRY_LAPLACE_YOUNG => BridgeGeometry::LaplaceYoung,
        HB_GEOMETRY_TOROID => BridgeGeometry::Toroid,
        g => {
            return Err(ApiError::invalid_choice(
                "geometry",
                g as f64,
                "0 (laplace-young) or 1 (toroid)",
            ))
        }
    };
    let policy = validity(inputs.validity)?;
    let sizer = TwoSphereSizer::new(
        TwoSphereInputs {
            saturation: inputs.saturation,
            porosity: inputs.porosity,
            contact_angle_rad: contact_angle(inputs.contact_angle_deg)?,
            storage_time_h: inputs.storage_time_h,
            t63_h: inputs.t63_h,
            solubility: inputs.solubility,
            reference_diameter_m: inputs.reference_diameter_m,
            geometry,
        },
        policy,
    )?;
    // Any finite gap (negative: overlap); the kernel's solvers bound it further.
    let gap = check(
        "gap_m",
        gap_m,
        ValidRange::open(f64::NEG_INFINITY, f64::INFINITY),
    )?;
    let pair = sizer.pair(radius_a_m, radius_b_m, gap)?;
    let rupture = sizer.rupture_gap_m(radius_a_m, radius_b_m)?;
    let mut out = HbTwoSphereBond {
        extrapolated: sizer.extrapolated as u32,
        f_pk: sizer.f_pk,
        mean_filling_angle_deg: sizer.mean_filling_angle_rad.to_degrees(),
        crystallisation_progress: sizer.radius_factor / inputs.solubility,
        rupture_gap_m: rupture,
        ..HbTwoSphereBond::default()
    };
    if let Some(p) = pair {
        out.bridge = 1;
        out.pair_f_pk = p.pair_f_pk;
        out.filling_angle_a_deg = p.filling_angle_a_rad.to_degrees();
        out.filling_angle_b_deg = p.filling_angle_b_rad.to_degrees();
        out.neck_radius_m = p.neck_radius_m;
        out.bond_radius_m = p.bond_radius_m;
        out.liquid_volume_m3 = p.liquid_volume_m3;
        out.force_over_pi_gamma_dl = p.force_over_pi_gamma_dl;
    }
    Ok(out)
}

/// `hygrobond bond --geometry G --radius-ratio Q --gap-ratio A --json`'s
/// route: [`two_sphere_bond`] of the larger sphere of diameter 1 (radius
/// 0.5) and the smaller of radius `0.5 Q`, `reference_diameter_m` set to 1
/// (the given one is ignored), so every length is over the larger diameter
/// and the pair's pressure is the bulk's. `Q` is checked as the CLI does.
pub fn two_sphere_bond_of_ratio(
    inputs: &HbTwoSphereInputs,
    radius_ratio: f64,
    gap_ratio: f64,
) -> Result<HbTwoSphereBond, ApiError> {
    let q = check("radius_ratio", radius_ratio, ly::solve::RADIUS_RATIO_RANGE)?;
    let inputs = HbTwoSphereInputs {
        reference_diameter_m: 1.0,
        ..*inputs
    };
    two_sphere_bond(&inputs, 0.5, 0.5 * q, gap_ratio)
}
