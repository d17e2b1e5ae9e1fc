//! Bond creation at `t_create`, the only place that sizes bonds: for a
//! pair (i, j, r_i, r_j, gap) the kernel's [`BondSizer`] gives the liquid
//! bridge and the bond radius by (2)-(14), and the kernel's (17)-(19)
//! ([`hygrobond_kernel::stiffness`]) its stiffnesses per area.

use crate::bond::Bond;
use crate::config::{key, BondConfig, Config, MoistureConfig, Validity};
use crate::error::{permissive_would_help, DemError};
use crate::neighbour::NeighbourList;
use crate::world::World;
use hygrobond_kernel::sizing::{BondInputs, BondSizer};
use hygrobond_kernel::stiffness::{normal_stiffness_per_area, shear_stiffness_per_area};
use hygrobond_kernel::{KernelError, Param};

/// The bond model for one bulk state and one material: cheap per pair.
#[derive(Debug, Clone, Copy)]
pub struct BondingPlan {
    sizer: BondSizer,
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
        let inputs = BondInputs {
            saturation: moisture.saturation,
            porosity: eps,
            contact_angle_rad: moisture.contact_angle_deg.to_radians(),
            storage_time_h: bond.storage_time_h,
            t63_h: bond.t63_h,
            solubility,
            method: bond.filling_angle_method.into(),
        };
        let sizer = BondSizer::new(inputs, bond.validity.into()).map_err(translate)?;
        Ok(Self {
            sizer,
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

    /// The diameter `dp` that sizes a pair: the harmonic-mean diameter
    /// `4 r_i r_j / (r_i + r_j)`. For equal spheres it is the spheres'
    /// diameter; for unequal spheres it is the diameter of the equal spheres
    /// that have the pair's reduced radius `r_i r_j / (r_i + r_j)`, which is
    /// what the bridge between them sees at small gaps (the Derjaguin
    /// approximation, e.g. Willett et al. 2000).
    pub fn pair_diameter(r_i: f64, r_j: f64) -> f64 {
        4.0 * r_i * r_j / (r_i + r_j)
    }

    /// The bond of pair `(i, j)` of radii `r_i`, `r_j` (m) at surface gap
    /// `gap` (m): `None` beyond the bond range or the rupture distance, or
    /// while no solid has formed (`t_storage = 0`).
    pub fn bond_for(
        &self,
        i: u32,
        j: u32,
        r_i: f64,
        r_j: f64,
        gap: f64,
    ) -> Result<Option<Bond>, DemError> {
        let dp = Self::pair_diameter(r_i, r_j);
        if gap > self.range_over_dp * dp {
            return Ok(None);
        }
        let gap_ratio = gap / dp;
        let sizing = |source| DemError::PairSizing { gap_ratio, source };
        let Some(pb) = self.sizer.pair(gap_ratio).map_err(sizing)? else {
            return Ok(None);
        };
        let radius = pb.bond_radius_over_dp * dp;
        if radius <= 0.0 {
            return Ok(None); // t_storage = 0: no solid yet
        }
        let e = self.youngs_modulus_pa;
        let kn = match self.kn_override {
            Some(k) => k,
            None => normal_stiffness_per_area(e, r_i + r_j).map_err(sizing)?,
        };
        let kt = match self.kt_override {
            Some(k) => k,
            None => shear_stiffness_per_area(e, radius).map_err(sizing)?,
        };
        let volume = pb.liquid_volume_over_dp3 * dp.powi(3);
        Ok(Some(Bond::new(i, j, radius, gap, volume, kn, kt)))
    }

    /// Every bond of the packing in `world`: the pairs within the bond range
    /// of the largest sphere are searched, then each is sized by
    /// [`Self::bond_for`].
    pub fn bonds(&self, world: &World) -> Result<BondSummary, DemError> {
        let p = &world.particles;
        let d_max = p.radius.iter().cloned().fold(0.0, f64::max) * 2.0;
        let mut search = NeighbourList::new(self.range_over_dp * d_max);
        search.rebuild(&p.pos, &p.radius);
        let mut bonds = Vec::new();
        let mut liquid = 0.0;
        for pair in &search.pairs {
            let (i, j) = (pair.i as usize, pair.j as usize);
            let (ri, rj) = (p.radius[i], p.radius[j]);
            let gap = (p.pos[j] - p.pos[i]).norm() - ri - rj;
            if let Some(b) = self.bond_for(pair.i, pair.j, ri, rj, gap)? {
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
pub fn create_bonds(c: &Config, world: &World, porosity: f64) -> Result<BondSummary, DemError> {
    BondingPlan::new(
        &c.run.moisture,
        &c.run.bond,
        porosity,
        c.packing.particles.youngs_modulus_pa,
    )?
    .bonds(world)
}
