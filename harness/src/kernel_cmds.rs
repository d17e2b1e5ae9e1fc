//! The subcommands that expose the kernel: `bridge`, `bond`, `moisture`.
//! Each returns a JSON object; `main` prints it or a text rendering.

use crate::error::{finite, from_kernel, in_range, CliError};
use hygrobond_kernel::policy::SATURATION_VALIDITY;
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::{
    bond, capillary, cubic, filling, moisture, toroidal, water, ValidRange, Validity,
};
use serde_json::{json, Value};

fn validity(permissive: bool) -> Validity {
    if permissive {
        Validity::Permissive
    } else {
        Validity::Strict
    }
}

fn validity_name(v: Validity) -> &'static str {
    match v {
        Validity::Strict => "strict",
        Validity::Permissive => "permissive",
    }
}

fn contact_angle(deg: f64) -> Result<f64, CliError> {
    let d = in_range(
        "--contact-angle-deg",
        finite("--contact-angle-deg", deg)?,
        ValidRange::closed_open(0.0, 90.0),
    )?;
    Ok(d.to_radians())
}

/// `hygrobond bridge`: mean filling angle and pressure of a bulk state; with
/// a gap, the exact toroidal and cubic bridges there.
pub fn bridge(
    saturation: f64,
    porosity: f64,
    gap_ratio: Option<f64>,
    contact_angle_deg: f64,
    permissive: bool,
) -> Result<Value, CliError> {
    let policy = validity(permissive);
    let derived = "--saturation, --porosity and --contact-angle-deg";
    let ke = |e| from_kernel(e, derived);
    let saturation = finite("--saturation", saturation)?;
    let porosity = finite("--porosity", porosity)?;
    let delta = contact_angle(contact_angle_deg)?;
    let beta_bar =
        filling::mean_filling_angle(saturation, porosity, delta, None, policy).map_err(ke)?;
    let f_pk = capillary::bulk_pressure(beta_bar.value, delta).map_err(ke)?;
    let mut out = json!({
        "saturation": saturation,
        "porosity": porosity,
        "contact_angle_deg": contact_angle_deg,
        "mean_filling_angle_deg": beta_bar.value.to_degrees(),
        "f_pk": f_pk,
        "validity": validity_name(policy),
    });
    let mut extrapolated = beta_bar.extrapolated;
    if let Some(gap) = gap_ratio {
        let gap = finite("--gap-ratio", gap)?;
        let exact = toroidal::bridge(f_pk, gap, delta).map_err(ke)?;
        let rupture = toroidal::rupture(f_pk, delta).map_err(ke)?;
        let cub = cubic::filling_angle(f_pk, gap, delta, policy).map_err(ke)?;
        extrapolated |= cub.extrapolated;
        let beta_cubic = cub.value.filling_angle_rad;
        let r2_cubic = match beta_cubic {
            Some(b) => Some(capillary::radii(b, gap, delta).map_err(ke)?.r2),
            None => None,
        };
        let o = out.as_object_mut().expect("object");
        o.insert("gap_ratio".into(), json!(gap));
        o.insert("bridge".into(), json!(exact.is_some()));
        o.insert(
            "beta_exact_deg".into(),
            json!(exact.map(|b| b.filling_angle_rad.to_degrees())),
        );
        o.insert(
            "beta_cubic_deg".into(),
            json!(beta_cubic.map(f64::to_degrees)),
        );
        o.insert("r1_over_dp".into(), json!(exact.map(|b| b.radii.r1)));
        o.insert("r2_over_dp".into(), json!(exact.map(|b| b.radii.r2)));
        o.insert(
            "volume_over_dp3".into(),
            json!(exact.map(|b| b.volume_over_dp3)),
        );
        o.insert(
            "force_over_pi_gamma_dp".into(),
            json!(exact.map(|b| b.force_over_pi_gamma_dp)),
        );
        o.insert("rupture_gap_ratio".into(), json!(rupture.gap_ratio));
        o.insert(
            "rupture_beta_deg".into(),
            json!(rupture.filling_angle_rad.to_degrees()),
        );
        o.insert("bridge_cubic".into(), json!(beta_cubic.is_some()));
        o.insert("r2_over_dp_cubic".into(), json!(r2_cubic));
        o.insert(
            "rupture_gap_ratio_cubic".into(),
            json!(cub.value.rupture_gap_ratio),
        );
    }
    out["extrapolated"] = json!(extrapolated);
    Ok(out)
}

/// Inputs of `hygrobond bond`.
#[derive(Debug, Clone, Copy)]
pub struct BondArgs {
    pub saturation: f64,
    pub porosity: f64,
    pub gap_ratio: f64,
    pub storage_time_h: f64,
    pub t63_h: f64,
    pub solubility: Option<f64>,
    pub temperature_c: Option<f64>,
    pub contact_angle_deg: f64,
    pub method: FillingAngleMethod,
    /// Two spheres: the geometry (`None` with `radius_ratio`: the toroid).
    pub geometry: Option<crate::bridge_cmd::Geometry>,
    /// Two spheres: `Q = R_small / R_large`.
    pub radius_ratio: Option<f64>,
    pub permissive: bool,
}

/// `hygrobond bond`: bond radius of a pair by (2)-(14).
pub fn bond(a: BondArgs) -> Result<Value, CliError> {
    let policy = validity(a.permissive);
    let derived = "--saturation, --porosity and --contact-angle-deg";
    let ke = |e| from_kernel(e, derived);
    for (flag, v) in [
        ("--saturation", a.saturation),
        ("--porosity", a.porosity),
        ("--gap-ratio", a.gap_ratio),
        ("--storage-time-h", a.storage_time_h),
        ("--t63-h", a.t63_h),
    ] {
        finite(flag, v)?;
    }
    let solubility = match (a.solubility, a.temperature_c) {
        (Some(l), None) => finite("--solubility", l)?,
        (None, Some(t)) => bond::solubility(finite("--temperature-c", t)?).map_err(ke)?,
        (None, None) => 1.0,
        (Some(_), Some(_)) => {
            return Err(CliError::new(
                "--solubility and --temperature-c exclude each other: give one",
            ))
        }
    };
    let inputs = BondInputs {
        saturation: a.saturation,
        porosity: a.porosity,
        contact_angle_rad: contact_angle(a.contact_angle_deg)?,
        storage_time_h: a.storage_time_h,
        t63_h: a.t63_h,
        solubility,
        method: a.method,
    };
    if a.geometry.is_some() || a.radius_ratio.is_some() {
        return two_sphere_bond(&a, inputs, policy);
    }
    let sizer = BondSizer::new(inputs, policy).map_err(ke)?;
    let pair = sizer.pair(a.gap_ratio).map_err(ke)?;
    Ok(json!({
        "saturation": a.saturation,
        "porosity": a.porosity,
        "gap_ratio": a.gap_ratio,
        "storage_time_h": a.storage_time_h,
        "t63_h": a.t63_h,
        "method": match a.method { FillingAngleMethod::Cubic => "cubic", FillingAngleMethod::ExactToroidal => "exact" },
        "f_pk": sizer.f_pk,
        "mean_filling_angle_deg": sizer.mean_filling_angle_rad.to_degrees(),
        "rupture_gap_ratio": sizer.rupture_gap_ratio,
        "solubility": solubility,
        "crystallisation_progress": sizer.radius_factor / solubility,
        "bridge": pair.is_some(),
        "filling_angle_deg": pair.map(|p| p.filling_angle_rad.to_degrees()),
        "liquid_bridge_radius_over_dp": pair.map(|p| p.liquid_bridge_radius_over_dp),
        "bond_radius_over_dp": pair.map(|p| p.bond_radius_over_dp),
        "extrapolated": sizer.extrapolated,
        "validity": validity_name(policy),
    }))
}

/// `hygrobond bond --geometry G --radius-ratio Q`: the two-sphere bond of
/// `hygrobond_kernel::sizing_two`, lengths over the larger diameter (which
/// is also the reference diameter of `F_pK`, so the pair's pressure is the
/// bulk's). `filling_angle_deg` is the larger sphere's.
fn two_sphere_bond(a: &BondArgs, b: BondInputs, policy: Validity) -> Result<Value, CliError> {
    use crate::bridge_cmd::Geometry;
    use hygrobond_kernel::sizing_two::{BridgeGeometry, TwoSphereInputs, TwoSphereSizer};
    let ke = |e| {
        from_kernel(
            e,
            "--saturation, --porosity, --contact-angle-deg and --radius-ratio",
        )
    };
    let q = finite("--radius-ratio", a.radius_ratio.unwrap_or(1.0))?;
    let q = in_range(
        "--radius-ratio",
        q,
        hygrobond_kernel::laplace_young::solve::RADIUS_RATIO_RANGE,
    )?;
    let geometry = a.geometry.unwrap_or(Geometry::Toroid);
    let sizer = TwoSphereSizer::new(
        TwoSphereInputs {
            saturation: b.saturation,
            porosity: b.porosity,
            contact_angle_rad: b.contact_angle_rad,
            storage_time_h: b.storage_time_h,
            t63_h: b.t63_h,
            solubility: b.solubility,
            reference_diameter_m: 1.0,
            geometry: match geometry {
                Geometry::Toroid => BridgeGeometry::Toroid,
                Geometry::LaplaceYoung => BridgeGeometry::LaplaceYoung,
            },
        },
        policy,
    )
    .map_err(ke)?;
    // The larger sphere A of diameter 1, the smaller B: lengths over d_L.
    let (ra, rb) = (0.5, 0.5 * q);
    let pair = sizer.pair(ra, rb, a.gap_ratio).map_err(ke)?;
    let rupture = sizer.rupture_gap_m(ra, rb).map_err(ke)?;
    Ok(json!({
        "saturation": b.saturation,
        "porosity": b.porosity,
        "gap_ratio": a.gap_ratio,
        "storage_time_h": b.storage_time_h,
        "t63_h": b.t63_h,
        "geometry": match geometry {
            Geometry::Toroid => "toroid",
            Geometry::LaplaceYoung => "laplace-young",
        },
        "radius_ratio": q,
        "contact_angle_deg": a.contact_angle_deg,
        "f_pk": sizer.f_pk,
        "mean_filling_angle_deg": sizer.mean_filling_angle_rad.to_degrees(),
        "rupture_gap_ratio": rupture,
        "solubility": b.solubility,
        "crystallisation_progress": sizer.radius_factor / b.solubility,
        "bridge": pair.is_some(),
        "filling_angle_deg": pair.map(|p| p.filling_angle_a_rad.to_degrees()),
        "filling_angle_large_deg": pair.map(|p| p.filling_angle_a_rad.to_degrees()),
        "filling_angle_small_deg": pair.map(|p| p.filling_angle_b_rad.to_degrees()),
        "liquid_bridge_radius_over_dp": pair.map(|p| p.neck_radius_m),
        "bond_radius_over_dp": pair.map(|p| p.bond_radius_m),
        "volume_over_dp3": pair.map(|p| p.liquid_volume_m3),
        "extrapolated": sizer.extrapolated,
        "validity": validity_name(policy),
    }))
}

/// `hygrobond moisture`: Table 4 and (16). Without `--liquid-density` the
/// density of water at 25 °C (the isotherm's temperature) is used.
pub fn moisture(
    relative_humidity_pct: f64,
    porosity: f64,
    particle_density: f64,
    liquid_density: Option<f64>,
    permissive: bool,
) -> Result<Value, CliError> {
    let ke = |e| from_kernel(e, "the inputs");
    let rh = finite("--relative-humidity-pct", relative_humidity_pct)?;
    let rho_l = match liquid_density {
        Some(r) => finite("--liquid-density", r)?,
        None => water::liquid_density_kg_m3(25.0).map_err(ke)?,
    };
    let x = moisture::sorption_moisture_content(rh).map_err(ke)?;
    let s = moisture::saturation_from_moisture(
        x,
        finite("--porosity", porosity)?,
        finite("--particle-density", particle_density)?,
        rho_l,
    )
    .map_err(ke)?;
    if s > 1.0 && !permissive {
        return Err(CliError::new(format!(
            "saturation = {s} (derived from --relative-humidity-pct {rh}, --porosity {porosity}) exceeds 1: \
             this moisture content fills more than the pore volume; valid: saturation <= 1 (use --permissive to report it)"
        )));
    }
    Ok(json!({
        "relative_humidity_pct": rh,
        "porosity": porosity,
        "particle_density_kg_m3": particle_density,
        "liquid_density_kg_m3": rho_l,
        "moisture_content": x,
        "saturation": s,
        "saturation_within_model_range": SATURATION_VALIDITY.contains(s),
        "validity": validity_name(validity(permissive)),
    }))
}
