//! Bond creation at `t_create`, the only place that sizes bonds: for a
//! pair (i, j, r_i, r_j, gap) the kernel gives the liquid bridge and the
//! bond radius by (2)-(14), and its stiffnesses per area by (17)-(19).
//!
//! Which kernel route a pair takes (docs/size-distribution.md):
//! - `bond.bridge_geometry = "toroid"` (default): a pair of equal spheres of
//!   the reference diameter (the packing's Sauter mean, exactly `dp` when
//!   all spheres are equal) by the paper's [`BondSizer`] (cubic or exact
//!   toroid, `bond.filling_angle_method`), bit for bit as before; every other
//!   pair by the two-radius toroid of [`TwoSphereSizer`] (the cubic has no
//!   two-radius form: such pairs are routed to the exact toroid);
//! - `"laplace-young"`: every pair by the exact Laplace-Young bridge of
//!   [`TwoSphereSizer`].
//!
//! The two-sphere route uses one bulk pressure for all pairs and
//! `k_N = E/(r_i + r_j)` ([`hygrobond_kernel::sizing_two`]).

use crate::conditions::LocalConditions;
use crate::config::{key, BondConfig, BridgeGeometry, Config, MoistureConfig, Validity};
use crate::error::{permissive_would_help, DemError};
use crate::state::Bond;
use crate::step::neighbour::pairs_within;
use crate::step::World;
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::sizing_two::{self, TwoSphereInputs, TwoSphereSizer};
use hygrobond_kernel::stiffness::{normal_stiffness_per_area, shear_stiffness_per_area};
use hygrobond_kernel::{KernelError, Param};

/// The bond model for one bulk state and one material: cheap per pair.
#[derive(Debug, Clone, Copy)]
pub struct BondingPlan {
    sizer: BondSizer,
    /// The two-sphere route (its reference diameter is set by
    /// [`Self::with_reference_diameter`] or by [`Self::bonds`]).
    two: TwoSphereSizer,
    /// The reference diameter `d_ref` (m) of the bulk pressure, once known.
    reference_diameter_m: Option<f64>,
    /// `bond.bridge_geometry`.
    pub geometry: BridgeGeometry,
    /// The porosity of (2): the packing's, unless `moisture.porosity` is set.
    pub porosity: f64,
    /// True if [`Self::porosity`] was measured in the packing.
    pub porosity_measured: bool,
    /// Bond range `a_max/dp`.
    pub range_over_dp: f64,
    /// Young's modulus of the bond material (Pa), (17).
    pub youngs_modulus_pa: f64,
    /// `bond.kn_per_area_n_m3`, `bond.kt_per_area_n_m3` if set (> 0).
    kn_override: Option<f64>,
    kt_override: Option<f64>,
}

/// What bond creation found.
pub struct BondSummary {
    pub bonds: Vec<Bond>,
    pub sizer: BondSizer,
    pub liquid_volume_m3: f64,
}

fn set(v: f64) -> Option<f64> {
    (v > 0.0).then_some(v)
}

impl BondingPlan {
    /// Evaluate the bulk part of the model, (2), (6)-(8) and the time factor
    /// of (14), for `moisture` and `bond`; `measured_porosity` is the
    /// packing's, used unless `moisture.porosity` is set.
    pub fn new(
        moisture: &MoistureConfig,
        bond: &BondConfig,
        measured_porosity: f64,
        youngs_modulus_pa: f64,
    ) -> Result<Self, DemError> {
        let porosity_measured = moisture.porosity == 0.0;
        let eps = if porosity_measured {
            measured_porosity
        } else {
            moisture.porosity
        };
        let strict = bond.validity == Validity::Strict;
        let translate = |e: KernelError| {
            let (key, note) = match (key(e.param), e.param) {
                (Some(k), Param::Porosity) if porosity_measured => (
                    k.to_string(),
                    Some(format!(
                        "measured {eps:.4} in the packing, as {k} = 0 asks; set {k} to override"
                    )),
                ),
                (Some(k), _) => (k.to_string(), None),
                (None, p) => (
                    p.name().to_string(),
                    Some(format!(
                        "derived from moisture.saturation = {} and porosity {eps:.4}",
                        moisture.saturation
                    )),
                ),
            };
            DemError::Kernel {
                key,
                source: e,
                note,
                permissive_helps: permissive_would_help(&e, strict),
            }
        };
        let solubility = if bond.temperature_c >= 0.0 {
            hygrobond_kernel::bond::solubility(bond.temperature_c).map_err(translate)?
        } else {
            bond.solubility
        };
        // Under Laplace-Young no pair takes the paper's route: its sizer
        // (the bulk state of the report) is the exact toroid, which holds
        // for any contact angle.
        let method = match bond.bridge_geometry {
            BridgeGeometry::Toroid => bond.filling_angle_method.into(),
            BridgeGeometry::LaplaceYoung => FillingAngleMethod::ExactToroidal,
        };
        let inputs = BondInputs {
            saturation: moisture.saturation,
            porosity: eps,
            contact_angle_rad: moisture.contact_angle_deg.to_radians(),
            storage_time_h: bond.storage_time_h,
            t63_h: bond.t63_h,
            solubility,
            method,
        };
        let sizer = BondSizer::new(inputs, bond.validity.into()).map_err(translate)?;
        let two = TwoSphereSizer::new(
            TwoSphereInputs {
                saturation: inputs.saturation,
                porosity: inputs.porosity,
                contact_angle_rad: inputs.contact_angle_rad,
                storage_time_h: inputs.storage_time_h,
                t63_h: inputs.t63_h,
                solubility,
                // Replaced by the packing's before any pair is sized.
                reference_diameter_m: 1.0,
                geometry: bond.bridge_geometry.into(),
            },
            bond.validity.into(),
        )
        .map_err(translate)?;
        Ok(Self {
            sizer,
            two,
            reference_diameter_m: None,
            geometry: bond.bridge_geometry,
            porosity: eps,
            porosity_measured,
            range_over_dp: bond.range_over_dp,
            youngs_modulus_pa,
            kn_override: set(bond.kn_per_area_n_m3),
            kt_override: set(bond.kt_per_area_n_m3),
        })
    }

    /// The kernel's sizer of this bulk state.
    pub fn sizer(&self) -> &BondSizer {
        &self.sizer
    }

    /// The two-sphere sizer (its reference diameter as set).
    pub fn two_sphere_sizer(&self) -> &TwoSphereSizer {
        &self.two
    }

    /// The reference diameter `d_ref` (m) of the bulk pressure, if set.
    pub fn reference_diameter_m(&self) -> Option<f64> {
        self.reference_diameter_m
    }

    /// This plan with the reference diameter `d_ref` (m): the pairs of
    /// equal spheres of diameter `d_ref` take the paper's route under the
    /// toroid, and every pair's pressure is `F_pK d_L / d_ref`.
    pub fn with_reference_diameter(mut self, d_ref: f64) -> Result<Self, DemError> {
        self.two = self
            .two
            .with_reference_diameter(d_ref)
            .map_err(|source| DemError::Kernel {
                key: "particles.diameter_m".into(),
                source,
                note: Some("the packing's Sauter mean diameter".into()),
                permissive_helps: false,
            })?;
        self.reference_diameter_m = Some(d_ref);
        Ok(self)
    }

    /// The reference diameter of a packing of spheres of `radii` (m): the
    /// Sauter mean `d32 = 2 sum r^3 / sum r^2` (the diameter of equal
    /// spheres of the same specific surface, the size that sets the pores
    /// in the Kozeny-Carman sense), exactly `2 r` if all radii are equal.
    pub fn reference_diameter(radii: &[f64]) -> f64 {
        let (lo, hi) = radii
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &r| (l.min(r), h.max(r)));
        if lo == hi {
            return 2.0 * hi;
        }
        let (s3, s2) = radii
            .iter()
            .fold((0.0, 0.0), |(a, b), &r| (a + r * r * r, b + r * r));
        2.0 * s3 / s2
    }

    /// True if the pair of radii `r_i`, `r_j` takes the paper's route.
    pub fn papers_route(&self, r_i: f64, r_j: f64) -> bool {
        self.geometry == BridgeGeometry::Toroid
            && r_i == r_j
            && self.reference_diameter_m.map_or(true, |d| 2.0 * r_i == d)
    }

    /// The bond of pair `(i, j)` of radii `r_i`, `r_j` (m) at surface gap
    /// `gap` (m): `None` beyond the bond range (`bond.range_over_dp` times
    /// the larger diameter) or the rupture distance, or while no solid has
    /// formed (`t_storage = 0`). A pair off the paper's route needs the
    /// reference diameter ([`Self::with_reference_diameter`]).
    pub fn bond_for(
        &self,
        i: u32,
        j: u32,
        r_i: f64,
        r_j: f64,
        gap: f64,
    ) -> Result<Option<Bond>, DemError> {
        if self.papers_route(r_i, r_j) {
            return self.papers_bond(i, j, r_i + r_j, gap);
        }
        let d_l = 2.0 * r_i.max(r_j);
        if gap > self.range_over_dp * d_l {
            return Ok(None);
        }
        let gap_ratio = gap / d_l;
        let sizing = |source| DemError::PairSizing { gap_ratio, source };
        if self.reference_diameter_m.is_none() {
            return Err(DemError::config(
                "particles.diameter_m",
                "a pair of unequal spheres (or under bond.bridge_geometry = \"laplace-young\") \
                 needs the packing's reference diameter: BondingPlan::with_reference_diameter",
            ));
        }
        let Some(pb) = self.two.pair(r_i, r_j, gap).map_err(sizing)? else {
            return Ok(None);
        };
        self.two_sphere_bond_with_radius(i, j, r_i, r_j, gap, pb.bond_radius_m, pb.liquid_volume_m3)
    }

    /// The hook for local conditions on the two-sphere route
    /// (`crate::conditions`): the bond of pair `(i, j)` of radii `r_i`,
    /// `r_j` (m) at gap `gap` (m) with its bond radius `radius_m` (m) and
    /// liquid volume `volume_m3` given; `k_N = E/(r_i + r_j)`,
    /// `k_T = E/(2 R_B)`; `None` while `R_B = 0`.
    #[allow(clippy::too_many_arguments)]
    pub fn two_sphere_bond_with_radius(
        &self,
        i: u32,
        j: u32,
        r_i: f64,
        r_j: f64,
        gap: f64,
        radius_m: f64,
        volume_m3: f64,
    ) -> Result<Option<Bond>, DemError> {
        let gap_ratio = gap / (2.0 * r_i.max(r_j));
        let sizing = |source| DemError::PairSizing { gap_ratio, source };
        if radius_m <= 0.0 {
            return Ok(None); // t_storage = 0: no solid yet
        }
        let e = self.youngs_modulus_pa;
        let kn = match self.kn_override {
            Some(k) => k,
            None => sizing_two::normal_stiffness_per_area(e, r_i, r_j).map_err(sizing)?,
        };
        let kt = match self.kt_override {
            Some(k) => k,
            None => shear_stiffness_per_area(e, radius_m).map_err(sizing)?,
        };
        Ok(Some(Bond::new(i, j, radius_m, gap, volume_m3, kn, kt)))
    }

    /// The paper's route for a pair of equal spheres of diameter `dp`.
    fn papers_bond(&self, i: u32, j: u32, dp: f64, gap: f64) -> Result<Option<Bond>, DemError> {
        if gap > self.range_over_dp * dp {
            return Ok(None);
        }
        let gap_ratio = gap / dp;
        let sizing = |source| DemError::PairSizing { gap_ratio, source };
        let Some(pb) = self.sizer.pair(gap_ratio).map_err(sizing)? else {
            return Ok(None);
        };
        self.bond_with_radius(
            i,
            j,
            dp,
            gap,
            pb.bond_radius_over_dp,
            pb.liquid_volume_over_dp3,
        )
    }

    /// The hook for local conditions (`crate::conditions`): the bond of
    /// pair `(i, j)` of equal spheres of diameter `dp` (m) on the paper's route at gap
    /// `gap` (m) with its bond radius `R_B/dp` and liquid volume `V/dp^3`
    /// given, its stiffnesses by (17)-(19); `None` while `R_B = 0`.
    pub fn bond_with_radius(
        &self,
        i: u32,
        j: u32,
        dp: f64,
        gap: f64,
        radius_over_dp: f64,
        volume_over_dp3: f64,
    ) -> Result<Option<Bond>, DemError> {
        let sizing = |source| DemError::PairSizing {
            gap_ratio: gap / dp,
            source,
        };
        let radius = radius_over_dp * dp;
        if radius <= 0.0 {
            return Ok(None); // t_storage = 0: no solid yet
        }
        let e = self.youngs_modulus_pa;
        let kn = match self.kn_override {
            Some(k) => k,
            None => normal_stiffness_per_area(e, dp).map_err(sizing)?,
        };
        let kt = match self.kt_override {
            Some(k) => k,
            None => shear_stiffness_per_area(e, radius).map_err(sizing)?,
        };
        let volume = volume_over_dp3 * dp.powi(3);
        Ok(Some(Bond::new(i, j, radius, gap, volume, kn, kt)))
    }

    /// Every bond of the packing in `world`: the pairs within the bond range
    /// of the largest sphere are searched, then each is sized by
    /// [`Self::bond_for`].
    pub fn bonds(&self, world: &World) -> Result<BondSummary, DemError> {
        let plan = self.with_packing_reference(world)?;
        plan.bonds_by(world, |i, j, ri, rj, gap, _z| {
            plan.bond_for(i, j, ri, rj, gap)
        })
    }

    /// This plan with the reference diameter of the packing in `world` (its
    /// Sauter mean, [`Self::reference_diameter`]) unless one is set.
    pub fn with_packing_reference(&self, world: &World) -> Result<Self, DemError> {
        let r = &world.particles.radius;
        match self.reference_diameter_m {
            Some(_) => Ok(*self),
            None if r.is_empty() => Ok(*self),
            None => self.with_reference_diameter(Self::reference_diameter(r)),
        }
    }

    /// The pair search of [`Self::bonds`] with each pair `(i, j, r_i, r_j,
    /// gap, z)` (z: the height of its midpoint, m) sized by `size`.
    fn bonds_by(
        &self,
        world: &World,
        mut size: impl FnMut(u32, u32, f64, f64, f64, f64) -> Result<Option<Bond>, DemError>,
    ) -> Result<BondSummary, DemError> {
        let p = &world.particles;
        let d_max = p.radius.iter().cloned().fold(0.0, f64::max) * 2.0;
        let pairs = pairs_within(&p.pos, &p.radius, self.range_over_dp * d_max);
        let mut bonds = Vec::new();
        let mut liquid = 0.0;
        for pair in &pairs {
            let (i, j) = (pair.i as usize, pair.j as usize);
            let (ri, rj) = (p.radius[i], p.radius[j]);
            let gap = (p.pos[j] - p.pos[i]).norm() - ri - rj;
            let z = 0.5 * (p.pos[i].z + p.pos[j].z);
            if let Some(b) = size(pair.i, pair.j, ri, rj, gap, z)? {
                liquid += b.liquid_volume;
                bonds.push(b);
            }
        }
        Ok(BondSummary {
            bonds,
            sizer: self.sizer,
            liquid_volume_m3: liquid,
        })
    }
}

/// Create the bonds of the packing at `t_create` for configuration `c`,
/// with the packing's measured `porosity`.
/// With a storage history (`[storage]`) each bond is sized from its local
/// conditions by `crate::conditions`.
pub fn create_bonds(c: &Config, world: &World, porosity: f64) -> Result<BondSummary, DemError> {
    create_bonds_with_modulus(c, world, porosity, c.packing.particles.youngs_modulus_pa)
}

/// [`create_bonds`] with the bond stiffnesses (17)-(19) from
/// `youngs_modulus_pa` (Pa) instead of `particles.youngs_modulus_pa`: the
/// silo's reduced modulus (`silo.youngs_modulus_pa`).
pub fn create_bonds_with_modulus(
    c: &Config,
    world: &World,
    porosity: f64,
    youngs_modulus_pa: f64,
) -> Result<BondSummary, DemError> {
    let plan = BondingPlan::new(&c.run.moisture, &c.run.bond, porosity, youngs_modulus_pa)?
        .with_packing_reference(world)?;
    if !c.run.storage.has_history() {
        return plan.bonds(world);
    }
    let p = &world.particles;
    let top = p.pos.iter().zip(&p.radius).map(|(x, r)| x.z + r);
    let top = top.fold(f64::NEG_INFINITY, f64::max);
    let mut local = LocalConditions::new(
        c,
        plan.sizer().inputs(),
        plan.two_sphere_sizer().inputs(),
        top,
    )?;
    let mut summary = plan.bonds_by(world, |i, j, ri, rj, gap, z| {
        if plan.papers_route(ri, rj) {
            let dp = ri + rj;
            if gap > plan.range_over_dp * dp {
                return Ok(None);
            }
            let h = local.pair(z, gap / dp)?;
            return plan.bond_with_radius(
                i,
                j,
                dp,
                gap,
                h.bond_radius_over_dp,
                h.liquid_volume_over_dp3,
            );
        }
        if gap > plan.range_over_dp * 2.0 * ri.max(rj) {
            return Ok(None);
        }
        let h = local.pair_two(z, ri, rj, gap)?;
        plan.two_sphere_bond_with_radius(i, j, ri, rj, gap, h.bond_radius_m, h.liquid_volume_m3)
    })?;
    if let Some(s) = local.last_sizer() {
        summary.sizer = s;
    }
    Ok(summary)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hygrobond_kernel::sizing::BondInputs;

    fn plan(porosity: f64, moisture: MoistureConfig, bond: BondConfig) -> BondingPlan {
        BondingPlan::new(&moisture, &bond, porosity, 1.0e8).unwrap()
    }

    /// One pair of equal spheres against the kernel called directly: R_B
    /// from `BondSizer::pair`, k_N = E/dp (18), k_T = E/(2 R_B) (19).
    #[test]
    fn a_pair_gets_the_kernels_radius_and_stiffnesses() {
        let (m, b) = (MoistureConfig::default(), BondConfig::default());
        let p = plan(0.42, m, b);
        let (r, e) = (0.003, 1.0e8);
        let dp = 2.0 * r;
        let gap = 0.01 * dp;
        let sizer = BondSizer::new(
            BondInputs {
                saturation: 0.3,
                porosity: 0.42,
                contact_angle_rad: 0.0,
                storage_time_h: 12.0,
                t63_h: 12.0,
                solubility: 1.0,
                method: hygrobond_kernel::sizing::FillingAngleMethod::Cubic,
            },
            hygrobond_kernel::Validity::Strict,
        )
        .unwrap();
        let pb = sizer.pair(gap / dp).unwrap().unwrap();
        let rb = pb.bond_radius_over_dp * dp;
        let bond = p.bond_for(3, 8, r, r, gap).unwrap().unwrap();
        // The same operations in the same order: equal to the last bit.
        assert_eq!((bond.i, bond.j), (3, 8));
        assert_eq!(bond.radius, rb);
        assert_eq!(bond.kn_per_area, e / dp);
        assert_eq!(bond.ks_per_area, e / (2.0 * rb));
        assert_eq!(bond.liquid_volume, pb.liquid_volume_over_dp3 * dp.powi(3));
        assert_eq!(bond.gap_at_creation, gap);
    }

    #[test]
    fn no_bond_beyond_the_range_or_the_rupture_or_before_any_solid() {
        let p = plan(0.42, MoistureConfig::default(), BondConfig::default());
        let dp = 0.006;
        // Beyond a_max = 0.05 dp.
        assert!(p
            .bond_for(0, 1, 0.003, 0.003, 0.051 * dp)
            .unwrap()
            .is_none());
        // Within a wide range but past the rupture distance.
        let wide = BondConfig {
            range_over_dp: 0.5,
            ..BondConfig::default()
        };
        let p = plan(0.42, MoistureConfig::default(), wide);
        let past = 1.01 * p.sizer().rupture_gap_ratio * dp;
        assert!(p.bond_for(0, 1, 0.003, 0.003, past).unwrap().is_none());
        // t_storage = 0: no solid yet.
        let fresh = BondConfig {
            storage_time_h: 0.0,
            ..BondConfig::default()
        };
        let p = plan(0.42, MoistureConfig::default(), fresh);
        assert!(p.bond_for(0, 1, 0.003, 0.003, 0.0).unwrap().is_none());
    }

    #[test]
    fn overrides_of_the_stiffnesses_are_used_as_given() {
        let b = BondConfig {
            kn_per_area_n_m3: 3.0e9,
            kt_per_area_n_m3: 2.0e9,
            ..BondConfig::default()
        };
        let p = plan(0.42, MoistureConfig::default(), b);
        let bond = p.bond_for(0, 1, 0.003, 0.003, 0.0).unwrap().unwrap();
        assert_eq!((bond.kn_per_area, bond.ks_per_area), (3.0e9, 2.0e9));
    }

    /// The porosity: the packing's unless set; an error says which it was,
    /// and suggests the permissive policy only for a validity range.
    #[test]
    fn errors_name_the_key_and_where_the_porosity_came_from() {
        let m = MoistureConfig::default();
        let b = BondConfig::default();
        // A measured porosity outside (0, 1) names the key and the packing.
        let e = BondingPlan::new(&m, &b, 1.5, 1.0e8)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("moisture.porosity (measured 1.5000 in the packing")
                && e.contains(": porosity = 1.5 is out of range"),
            "{e}"
        );
        let set = MoistureConfig {
            porosity: 0.42,
            ..m
        };
        let p = BondingPlan::new(&set, &b, 0.7, 1.0e8).unwrap();
        assert!(!p.porosity_measured && p.porosity == 0.42);
        // Outside the model's saturation range: strict refuses and says how
        // to extrapolate; the out-of-range error does not.
        let wet = MoistureConfig {
            saturation: 0.4,
            ..set
        };
        let e = BondingPlan::new(&wet, &b, 0.0, 1.0e8)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("moisture.saturation: saturation = 0.4 is outside"),
            "{e}"
        );
        assert!(
            e.ends_with("(set bond.validity = \"permissive\" to extrapolate)"),
            "{e}"
        );
        let hot = BondConfig {
            temperature_c: 150.0,
            ..b
        };
        let e = BondingPlan::new(&set, &hot, 0.0, 1.0e8)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("bond.temperature_c: temperature_c = 150"),
            "{e}"
        );
        assert!(!e.contains("permissive"), "{e}");
    }
}
