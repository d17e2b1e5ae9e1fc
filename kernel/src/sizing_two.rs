//! Bond sizing for a pair of spheres of any two radii and a contact angle
//! (issue 14): the paper's chain (2)-(14) of [`crate::sizing`] with the
//! equal-sphere bridge replaced by a two-sphere geometry, the two-radius
//! toroid ([`crate::laplace_young::toroid`]) or the exact Laplace-Young
//! bridge ([`crate::laplace_young::bridge`]).
//!
//! The rules, in order (documented with their reasons in
//! `docs/size-distribution.md`):
//!
//! 1. **One bulk pressure.** (2) gives the mean filling angle of the bulk,
//!    (6)-(8) at `a = 0` the dimensionless pressure `F_pK` of equal spheres
//!    of a reference diameter `d_ref` (the engine passes the packing's
//!    Sauter mean diameter `d32`, exactly `dp` when all spheres are equal):
//!    the liquid of the bulk is at one capillary pressure
//!    `p_K = F_pK gamma / d_ref`. A pair whose larger sphere has the diameter
//!    `d_L` sees `F = p_K d_L / gamma = F_pK d_L / d_ref`: the kernel's
//!    two-sphere solvers take lengths and pressures over `d_L`.
//! 2. **The bridge at the pair's gap** on the stable branch of that isobar
//!    (`None` past its rupture distance): both filling angles, the neck
//!    radius `R2` (the meniscus's smallest radius) and the liquid volume.
//! 3. **The solid bond** by (13)-(14): `R_B = L R2 (1 - exp(-t/t63))` with
//!    the neck radius of the two-sphere bridge. The paper's (14) scales a
//!    radius by the solubility, so it is kept as written (a rule from the
//!    crystallised mass `L rho_l V` would not reproduce the paper at
//!    `Q = 1`); the neck is the bridge's narrowest cross-section, which is
//!    what (7)'s `R2` is for equal spheres.
//! 4. **Stiffnesses** (17)-(19): `k_N = E / (r_a + r_b)` (the bond's length,
//!    centre to centre at contact; (18)'s `dp` for equal spheres, and the
//!    two half-bonds of lengths `r_a`, `r_b` in series), `k_T = E / (2 R_B)`
//!    as (19). See [`normal_stiffness_per_area`].
//!
//! For `r_a = r_b` and `delta = 0` the toroid route is the paper's exact
//! toroidal route of [`crate::sizing::BondSizer`] (`ExactToroidal`) to
//! round-off (tested in `tests/two_sphere_bond.rs`); the cubic differs from
//! it by the cubic's fit error, and Laplace-Young from the toroid by design.

use crate::capillary::bulk_pressure;
use crate::error::{check, Result, ValidRange};
use crate::filling::mean_filling_angle;
use crate::laplace_young::{self as ly, toroid, Bridge, Spheres};
use crate::param::Param;
use crate::policy::Validity;

/// The shape of the liquid bridge between two spheres.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BridgeGeometry {
    /// The circular meniscus (Pietsch-Rumpf toroid) for two radii and a
    /// contact angle, closed form: the paper's geometry.
    #[default]
    Toroid,
    /// The exact axisymmetric Laplace-Young meniscus (shooting solve).
    LaplaceYoung,
}

/// Inputs of the two-sphere bond model: Table 2 plus the geometry and the
/// reference diameter of the bulk pressure. SI except times (hours).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoSphereInputs {
    /// Bulk liquid saturation `S` (-).
    pub saturation: f64,
    /// Bulk porosity `eps` (-).
    pub porosity: f64,
    /// Contact angle `delta` (rad), the same on both spheres.
    pub contact_angle_rad: f64,
    /// Storage time `t_storage` (h).
    pub storage_time_h: f64,
    /// Crystallisation time `t63` (h).
    pub t63_h: f64,
    /// Solubility `L` (g/g) of (14); 1 gives (13).
    pub solubility: f64,
    /// Diameter `d_ref` (m) of the equal spheres at which (6)-(8) give the
    /// bulk `F_pK` (the bulk pressure is `p_K = F_pK gamma / d_ref`).
    pub reference_diameter_m: f64,
    /// The bridge's shape.
    pub geometry: BridgeGeometry,
}

/// The liquid bridge and solid bond of one pair, in SI units. "A" and "B"
/// are the spheres in the order they were given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoSphereBond {
    /// Half filling angle on sphere A (rad).
    pub filling_angle_a_rad: f64,
    /// Half filling angle on sphere B (rad).
    pub filling_angle_b_rad: f64,
    /// The pair's dimensionless pressure `F = p_K d_L / gamma` (over the larger diameter).
    pub pair_f_pk: f64,
    /// Neck radius `R2` (m): the meniscus's smallest radius.
    pub neck_radius_m: f64,
    /// Bond radius `R_B = L R2 (1 - exp(-t/t63))` (m), (13)-(14).
    pub bond_radius_m: f64,
    /// Liquid volume of the bridge (m^3).
    pub liquid_volume_m3: f64,
    /// Capillary force over `pi gamma d_L` (-).
    pub force_over_pi_gamma_dl: f64,
}

/// The two-sphere bond model for one bulk state: cheap to build, then
/// queried per pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoSphereSizer {
    inputs: TwoSphereInputs,
    /// Mean filling angle (2), rad.
    pub mean_filling_angle_rad: f64,
    /// Bulk `F_pK` (8) at `a = 0`, over `d_ref`.
    pub f_pk: f64,
    /// `L (1 - exp(-t/t63))`, the factor from `R2` to `R_B`.
    pub radius_factor: f64,
    /// True if the saturation lay outside the model's validity range (permissive).
    pub extrapolated: bool,
}

/// Two radii (m) as the kernel's [`Spheres`] over the larger diameter, and
/// that diameter (m). The larger sphere's radius is exactly `0.5`.
pub fn spheres_of(
    radius_a_m: f64,
    radius_b_m: f64,
    contact_angle_rad: f64,
) -> Result<(Spheres, f64)> {
    let ra = check(Param::LengthM, radius_a_m, ValidRange::positive())?;
    let rb = check(Param::LengthM, radius_b_m, ValidRange::positive())?;
    let (q, a_larger) = if ra >= rb {
        (rb / ra, true)
    } else {
        (ra / rb, false)
    };
    let s = Spheres::from_ratio(q, contact_angle_rad)?;
    let d_l = 2.0 * ra.max(rb);
    Ok((if a_larger { s } else { s.swapped() }, d_l))
}

impl TwoSphereSizer {
    /// Evaluate (2), (6)-(8) and the time factor of (14) for a bulk state.
    pub fn new(inputs: TwoSphereInputs, validity: Validity) -> Result<Self> {
        check(
            Param::DiameterM,
            inputs.reference_diameter_m,
            ValidRange::positive(),
        )?;
        let beta_bar = mean_filling_angle(
            inputs.saturation,
            inputs.porosity,
            inputs.contact_angle_rad,
            None,
            validity,
        )?;
        let f_pk = bulk_pressure(beta_bar.value, inputs.contact_angle_rad)?;
        let radius_factor =
            crate::bond::bond_radius(1.0, inputs.storage_time_h, inputs.t63_h, inputs.solubility)?;
        Ok(Self {
            inputs,
            mean_filling_angle_rad: beta_bar.value,
            f_pk,
            radius_factor,
            extrapolated: beta_bar.extrapolated,
        })
    }

    pub fn inputs(&self) -> TwoSphereInputs {
        self.inputs
    }

    /// The same bulk state with another reference diameter `d_ref` (m).
    pub fn with_reference_diameter(self, reference_diameter_m: f64) -> Result<Self> {
        let d = check(
            Param::DiameterM,
            reference_diameter_m,
            ValidRange::positive(),
        )?;
        Ok(Self {
            inputs: TwoSphereInputs {
                reference_diameter_m: d,
                ..self.inputs
            },
            ..self
        })
    }

    /// The pair's spheres over `d_L`, `d_L` (m) and the pair's `F = F_pK d_L / d_ref`.
    fn pair_state(&self, radius_a_m: f64, radius_b_m: f64) -> Result<(Spheres, f64, f64)> {
        let (s, d_l) = spheres_of(radius_a_m, radius_b_m, self.inputs.contact_angle_rad)?;
        // Exactly F_pK when d_L = d_ref (the ratio is then 1).
        let f = self.f_pk * (d_l / self.inputs.reference_diameter_m);
        Ok((s, d_l, f))
    }

    /// The stable bridge (lengths over `d_L`) of the pair at surface gap
    /// `gap_m` (m), `None` past the rupture distance.
    pub fn bridge(&self, radius_a_m: f64, radius_b_m: f64, gap_m: f64) -> Result<Option<Bridge>> {
        let (s, d_l, f) = self.pair_state(radius_a_m, radius_b_m)?;
        let a = gap_m / d_l;
        match self.inputs.geometry {
            BridgeGeometry::Toroid => toroid::bridge(f, &s, a),
            BridgeGeometry::LaplaceYoung => ly::bridge(f, &s, a),
        }
    }

    /// The rupture distance (m) of the pair: the largest gap a bridge spans.
    pub fn rupture_gap_m(&self, radius_a_m: f64, radius_b_m: f64) -> Result<f64> {
        let (s, d_l, f) = self.pair_state(radius_a_m, radius_b_m)?;
        let r = match self.inputs.geometry {
            BridgeGeometry::Toroid => toroid::rupture(f, &s)?,
            BridgeGeometry::LaplaceYoung => ly::rupture(f, &s)?,
        };
        Ok(r.gap_ratio * d_l)
    }

    /// Bridge and bond of the pair of radii `radius_a_m`, `radius_b_m` (m)
    /// at surface gap `gap_m` (m, negative: overlap); `None` past the
    /// rupture distance.
    pub fn pair(
        &self,
        radius_a_m: f64,
        radius_b_m: f64,
        gap_m: f64,
    ) -> Result<Option<TwoSphereBond>> {
        let (_, d_l, f) = self.pair_state(radius_a_m, radius_b_m)?;
        let Some(b) = self.bridge(radius_a_m, radius_b_m, gap_m)? else {
            return Ok(None);
        };
        let neck = b.neck_radius_over_dp * d_l;
        Ok(Some(TwoSphereBond {
            filling_angle_a_rad: b.filling_angle_a_rad,
            filling_angle_b_rad: b.filling_angle_b_rad,
            pair_f_pk: f,
            neck_radius_m: neck,
            bond_radius_m: self.radius_factor * neck,
            liquid_volume_m3: b.volume_over_dp3 * d_l * d_l * d_l,
            force_over_pi_gamma_dl: b.force_over_pi_gamma_dp,
        }))
    }
}

/// (17)-(18) for two spheres: `k_N = E / (r_a + r_b)` (N/m^3), the bond's
/// length centre to centre at contact. For equal spheres `r_a + r_b = dp`,
/// (18) exactly. It is also the series stiffness of the two half-bonds
/// `E/r_a`, `E/r_b` (the convention of PFC's linear parallel bond,
/// `k_n = E/(R_A + R_B)`). The reduced radius would instead give
/// `E/(4 r_a r_b/(r_a + r_b))`, stiffer by up to `(r_a + r_b)^2/(4 r_a r_b)`
/// (1.56 at `Q = 0.25`) for a bond whose elastic length is not shorter.
pub fn normal_stiffness_per_area(
    youngs_modulus_pa: f64,
    radius_a_m: f64,
    radius_b_m: f64,
) -> Result<f64> {
    let ra = check(Param::LengthM, radius_a_m, ValidRange::positive())?;
    let rb = check(Param::LengthM, radius_b_m, ValidRange::positive())?;
    crate::stiffness::stiffness_per_area(youngs_modulus_pa, ra + rb)
}
