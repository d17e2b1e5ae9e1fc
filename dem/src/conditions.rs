//! Local storage conditions: each bond gets the history of conditions at
//! its position (`[storage]`: the history, the spatial field) and its bond
//! radius at the end of storage by the kernel's equivalent-time rule
//! ([`hygrobond_kernel::history`]).
//!
//! For a pair at surface gap `a` and midpoint height `z`, each history
//! point `k` gives local conditions `(RH_k, T_k)` (the field row at `z` or
//! at the depth below the free surface), then
//!
//! - the saturation `S_k`: the isotherm at `RH_k` and (16) with the
//!   porosity of `[moisture]` (or `moisture.saturation` with
//!   `storage.moisture = "saturation"`),
//! - the liquid-bridge radius `R2_k` of the pair at its gap at `S_k`, by
//!   the route `bonding` gives the pair: the kernel's [`BondSizer`] for the
//!   paper's pairs ([`LocalConditions::pair`], `R2/dp`), its
//!   [`TwoSphereSizer`] (the neck, in m) for every other pair
//!   ([`LocalConditions::pair_two`]); 0 past its rupture distance: no bridge
//!   in that piece,
//! - the solubility `L_k` from Table 3 at `T_k`,
//!
//! and `R_B/dp` is integrated over the pieces. The pair has a bond if
//! `R_B > 0` at the end; its liquid volume is that of the last piece.
//! Layer 4 before `bonding`, which calls it (`BondingPlan::bond_with_radius`
//! makes the bond and its stiffnesses).

use crate::config::storage::{self, field_at, local, FieldKind, StorageMoisture};
use crate::config::{key, Config};
use crate::error::{permissive_would_help, DemError};
use hygrobond_kernel::history::{self, HistoryPoint, Isotherm, Piece};
use hygrobond_kernel::sizing::{BondInputs, BondSizer};
use hygrobond_kernel::sizing_two::{TwoSphereInputs, TwoSphereSizer};
use hygrobond_kernel::KernelError;
use std::collections::HashMap;

/// Why a piece's bridge could not be had: the bulk state at its saturation
/// (reported with the piece's conditions) or the pair.
enum SizeError {
    Bulk(KernelError),
    Pair(DemError),
}

impl From<KernelError> for SizeError {
    fn from(e: KernelError) -> Self {
        SizeError::Bulk(e)
    }
}

impl From<DemError> for SizeError {
    fn from(e: DemError) -> Self {
        SizeError::Pair(e)
    }
}

/// The bulk part of the model at each distinct saturation, built once.
struct Sizers {
    base: BondInputs,
    base_two: TwoSphereInputs,
    validity: hygrobond_kernel::Validity,
    by_saturation: HashMap<u64, BondSizer>,
    two_by_saturation: HashMap<u64, TwoSphereSizer>,
}

impl Sizers {
    fn at(&mut self, saturation: f64) -> Result<&BondSizer, KernelError> {
        let k = saturation.to_bits();
        if !self.by_saturation.contains_key(&k) {
            let inputs = BondInputs {
                saturation,
                ..self.base
            };
            self.by_saturation
                .insert(k, BondSizer::new(inputs, self.validity)?);
        }
        Ok(&self.by_saturation[&k])
    }

    /// The two-sphere sizer (the plan's geometry and reference diameter) at `saturation`.
    fn two_at(&mut self, saturation: f64) -> Result<&TwoSphereSizer, KernelError> {
        let k = saturation.to_bits();
        if !self.two_by_saturation.contains_key(&k) {
            let inputs = TwoSphereInputs {
                saturation,
                ..self.base_two
            };
            self.two_by_saturation
                .insert(k, TwoSphereSizer::new(inputs, self.validity)?);
        }
        Ok(&self.two_by_saturation[&k])
    }
}

/// The storage conditions of a run, ready for its pairs.
pub struct LocalConditions {
    points: Vec<HistoryPoint>,
    mean: (f64, f64),
    storage_time_h: f64,
    t63_h: f64,
    field: FieldKind,
    table: Vec<storage::FieldRow>,
    surface_z_m: f64,
    moisture: StorageMoisture,
    saturation: f64,
    porosity: f64,
    particle_density: f64,
    isotherm: (Vec<f64>, Vec<f64>),
    sizers: Sizers,
}

/// What one pair's history gave.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairHistory {
    /// `R_B/dp` at the end of storage.
    pub bond_radius_over_dp: f64,
    /// `V/dp^3` of the last piece's bridge (0 if none).
    pub liquid_volume_over_dp3: f64,
}

/// What one pair's history gave on the two-sphere route.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoSphereHistory {
    /// `R_B` (m) at the end of storage.
    pub bond_radius_m: f64,
    /// The liquid volume (m^3) of the last piece's bridge (0 if none).
    pub liquid_volume_m3: f64,
}

impl LocalConditions {
    /// From a validated configuration, the bulk inputs `base` of the
    /// constant path (porosity, contact angle, method; its saturation is
    /// replaced per piece), those of the two-sphere route `base_two`
    /// (geometry, reference diameter; likewise) and the top of the packing
    /// `top_z_m` (m, for a depth field with the surface from the packing).
    pub fn new(
        c: &Config,
        base: BondInputs,
        base_two: TwoSphereInputs,
        top_z_m: f64,
    ) -> Result<Self, DemError> {
        let s = &c.run.storage;
        let points = s.points()?;
        let storage_time_h = c.run.bond.storage_time_h;
        Ok(Self {
            mean: storage::mean_conditions(&points, storage_time_h),
            points,
            storage_time_h,
            t63_h: c.run.bond.t63_h,
            field: s.field,
            table: s.field_table.clone(),
            surface_z_m: if s.surface_from_packing {
                top_z_m
            } else {
                s.surface_z_m
            },
            moisture: s.moisture,
            saturation: c.run.moisture.saturation,
            porosity: base.porosity,
            particle_density: c.packing.particles.density_kg_m3,
            isotherm: s.isotherm_columns(),
            sizers: Sizers {
                base,
                base_two,
                validity: c.run.bond.validity.into(),
                by_saturation: HashMap::new(),
                two_by_saturation: HashMap::new(),
            },
        })
    }

    /// The field's coordinate of height `z` (m): `z`, or the depth below
    /// the free surface.
    fn coordinate(&self, z: f64) -> f64 {
        match self.field {
            FieldKind::Depth => self.surface_z_m - z,
            FieldKind::Uniform | FieldKind::Height => z,
        }
    }

    /// The local history at height `z` (m).
    pub fn local_history(&self, z: f64) -> Vec<HistoryPoint> {
        let f = field_at(&self.table, self.coordinate(z));
        self.points
            .iter()
            .map(|p| local(p, self.mean, &f))
            .collect()
    }

    /// The saturation of the conditions `p`.
    fn saturation(&self, p: &HistoryPoint) -> Result<f64, KernelError> {
        match self.moisture {
            StorageMoisture::Saturation => Ok(self.saturation),
            StorageMoisture::Isotherm => {
                let iso = Isotherm::new(&self.isotherm.0, &self.isotherm.1)?;
                iso.saturation(
                    p.rh_pct,
                    p.temperature_c,
                    self.porosity,
                    self.particle_density,
                )
            }
        }
    }

    /// `R_B/dp` at the end of storage of a pair of equal spheres on the
    /// paper's route at gap ratio `a/dp` whose midpoint is at height `z` (m).
    pub fn pair(&mut self, z: f64, gap_ratio: f64) -> Result<PairHistory, DemError> {
        let (r, v) = self.integrate(z, gap_ratio, |sizers, s| {
            let pb = sizers
                .at(s)?
                .pair(gap_ratio)
                .map_err(|source| DemError::PairSizing { gap_ratio, source })?;
            Ok(pb.map_or((0.0, 0.0), |b| {
                (b.liquid_bridge_radius_over_dp, b.liquid_volume_over_dp3)
            }))
        })?;
        Ok(PairHistory {
            bond_radius_over_dp: r,
            liquid_volume_over_dp3: v,
        })
    }

    /// `R_B` (m) at the end of storage of a pair of radii `r_i`, `r_j` (m)
    /// on the two-sphere route (`bond.bridge_geometry`, one bulk pressure
    /// over the reference diameter: [`TwoSphereSizer`]) at surface gap `gap`
    /// (m) whose midpoint is at height `z` (m). The neck of each piece's
    /// bridge is its `R2`.
    pub fn pair_two(
        &mut self,
        z: f64,
        r_i: f64,
        r_j: f64,
        gap: f64,
    ) -> Result<TwoSphereHistory, DemError> {
        let gap_ratio = gap / (2.0 * r_i.max(r_j));
        // One solve per distinct saturation (a history repeats its values).
        let mut seen: Vec<(u64, (f64, f64))> = Vec::new();
        let (r, v) = self.integrate(z, gap_ratio, |sizers, s| {
            if let Some(&(_, rv)) = seen.iter().find(|(k, _)| *k == s.to_bits()) {
                return Ok(rv);
            }
            let pb = sizers
                .two_at(s)?
                .pair(r_i, r_j, gap)
                .map_err(|source| DemError::PairSizing { gap_ratio, source })?;
            let rv = pb.map_or((0.0, 0.0), |b| (b.neck_radius_m, b.liquid_volume_m3));
            seen.push((s.to_bits(), rv));
            Ok(rv)
        })?;
        Ok(TwoSphereHistory {
            bond_radius_m: r,
            liquid_volume_m3: v,
        })
    }

    /// The bond radius at the end of storage and the last piece's liquid
    /// volume of a pair at height `z` (m) and gap ratio `gap_ratio` (for
    /// errors), `bridge(sizers, S)` giving its `(R2, V)` at saturation `S`
    /// (`(0, 0)` past rupture).
    fn integrate(
        &mut self,
        z: f64,
        gap_ratio: f64,
        mut bridge: impl FnMut(&mut Sizers, f64) -> Result<(f64, f64), SizeError>,
    ) -> Result<(f64, f64), DemError> {
        let local = self.local_history(z);
        let mut pieces = Vec::with_capacity(local.len());
        let mut volume = 0.0;
        let strict = self.sizers.validity == hygrobond_kernel::Validity::Strict;
        for (d, p) in history::pieces(&local, self.storage_time_h) {
            let isotherm = self.moisture == StorageMoisture::Isotherm;
            let fail = |e: KernelError| DemError::Kernel {
                key: "storage.history".into(),
                source: e,
                note: Some(format!(
                    "at t = {} h, RH = {} %, T = {} °C (local, z = {z} m){}",
                    p.time_h,
                    p.rh_pct,
                    p.temperature_c,
                    match (isotherm, key(e.param)) {
                        (true, Some("moisture.saturation")) => {
                            "; S from the isotherm and (16) (storage.moisture = \"isotherm\"; \
                             the exact toroid, bond.filling_angle_method = \"exact\", has no \
                             range limit)"
                                .to_string()
                        }
                        (_, Some(k)) => format!("; {k}"),
                        (_, None) => String::new(),
                    }
                )),
                permissive_helps: permissive_would_help(&e, strict),
            };
            let s = self.saturation(&p).map_err(fail)?;
            let (r2, v) = bridge(&mut self.sizers, s).map_err(|e| match e {
                SizeError::Bulk(e) => fail(e),
                SizeError::Pair(e) => e,
            })?;
            volume = v;
            let solubility = hygrobond_kernel::bond::solubility(p.temperature_c).map_err(fail)?;
            pieces.push(Piece {
                duration_h: d,
                t63_h: self.t63_h,
                solubility,
                liquid_bridge_radius: r2,
            });
        }
        let r = history::bond_radius(pieces)
            .map_err(|source| DemError::PairSizing { gap_ratio, source })?;
        Ok((r, volume))
    }

    /// The sizer of the last history point's conditions without field (for
    /// the run's summary), if it can be built.
    pub fn last_sizer(&mut self) -> Option<BondSizer> {
        let last = *self.points.last()?;
        let s = self.saturation(&last).ok()?;
        self.sizers.at(s).ok().copied()
    }
}
