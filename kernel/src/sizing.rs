//! Bond sizing for one pair, the chain of equations (2)-(14) that a DEM code
//! runs at `t_create`: bulk state -> mean filling angle (2) -> bulk pressure
//! `F_pK` (6)-(8) -> local filling angle at the pair's gap (exact toroid or
//! cubic (9)-(12)) -> neck radius `R2` (7) -> bond radius (13)-(14).

use crate::capillary::{bulk_pressure, radii};
use crate::error::{check, Result, ValidRange};
use crate::filling::mean_filling_angle;
use crate::param::Param;
use crate::policy::{Checked, Validity};
use crate::toroidal::{self, Rupture};

/// How the local filling angle at a gap is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum FillingAngleMethod {
    /// The paper's cubic (9)-(12) with its closed-form root (`delta = 0` only).
    #[default]
    Cubic,
    /// The exact toroidal isobar, bracketed root solve.
    ExactToroidal,
}

/// Inputs of the bond model (Table 2), SI except times (hours, as the paper).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BondInputs {
    /// Bulk liquid saturation `S` (-).
    pub saturation: f64,
    /// Bulk porosity `eps` (-).
    pub porosity: f64,
    /// Contact angle `delta` (rad).
    pub contact_angle_rad: f64,
    /// Storage time `t_storage` (h).
    pub storage_time_h: f64,
    /// Crystallisation time `t63` (h).
    pub t63_h: f64,
    /// Solubility `L` (g/g) of (14); 1 gives (13).
    pub solubility: f64,
    pub method: FillingAngleMethod,
}

/// The liquid bridge and solid bond of one pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PairBond {
    /// Local half filling angle (rad).
    pub filling_angle_rad: f64,
    /// Liquid-bridge (neck) radius `R2/dp`, equation (7).
    pub liquid_bridge_radius_over_dp: f64,
    /// Bond radius `R_B/dp`, equation (14).
    pub bond_radius_over_dp: f64,
    /// Toroidal liquid volume `V/dp^3` at this filling angle and gap.
    pub liquid_volume_over_dp3: f64,
}

/// The bond model evaluated for one bulk state; cheap to query per pair.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BondSizer {
    inputs: BondInputs,
    validity: Validity,
    /// Mean filling angle (2), rad.
    pub mean_filling_angle_rad: f64,
    /// Bulk dimensionless pressure `F_pK` (8) at `a = 0`.
    pub f_pk: f64,
    /// Rupture point of the exact toroidal isobar.
    pub toroidal_rupture: Rupture,
    /// Rupture distance `a/dp` of the chosen method: pairs beyond it get no bond.
    pub rupture_gap_ratio: f64,
    /// `L (1 - exp(-t/t63))`, the factor from `R2` to `R_B`.
    pub radius_factor: f64,
    /// True if any input lay outside the model's validity range.
    pub extrapolated: bool,
}

impl BondSizer {
    /// Evaluate (2), (6)-(8) and the time factor of (14) for a bulk state.
    pub fn new(inputs: BondInputs, validity: Validity) -> Result<Self> {
        let beta_bar = mean_filling_angle(
            inputs.saturation,
            inputs.porosity,
            inputs.contact_angle_rad,
            None,
            validity,
        )?;
        let f_pk = bulk_pressure(beta_bar.value, inputs.contact_angle_rad)?;
        let toroidal_rupture = toroidal::rupture(f_pk, inputs.contact_angle_rad)?;
        let mut extrapolated = beta_bar.extrapolated;
        let rupture_gap_ratio = match inputs.method {
            FillingAngleMethod::ExactToroidal => toroidal_rupture.gap_ratio,
            FillingAngleMethod::Cubic => {
                // Validates F_pK and delta for the cubic once, here.
                let probe =
                    crate::cubic::filling_angle(f_pk, 0.0, inputs.contact_angle_rad, validity)?;
                extrapolated |= probe.extrapolated;
                probe.value.rupture_gap_ratio
            }
        };
        let radius_factor =
            crate::bond::bond_radius(1.0, inputs.storage_time_h, inputs.t63_h, inputs.solubility)?;
        Ok(Self {
            inputs,
            validity,
            mean_filling_angle_rad: beta_bar.value,
            f_pk,
            toroidal_rupture,
            rupture_gap_ratio,
            radius_factor,
            extrapolated,
        })
    }

    pub fn inputs(&self) -> BondInputs {
        self.inputs
    }

    /// Local filling angle (rad) at gap `a/dp`, `None` past rupture.
    pub fn filling_angle(&self, gap_ratio: f64) -> Result<Option<f64>> {
        let d = self.inputs.contact_angle_rad;
        match self.inputs.method {
            FillingAngleMethod::ExactToroidal => {
                check(
                    Param::GapRatio,
                    gap_ratio,
                    ValidRange::open(toroidal::min_gap_ratio(d), 1.0e3),
                )?;
                Ok(toroidal::filling_angle_on_branch(
                    self.f_pk,
                    gap_ratio,
                    d,
                    self.toroidal_rupture,
                ))
            }
            FillingAngleMethod::Cubic => {
                Ok(
                    crate::cubic::filling_angle(self.f_pk, gap_ratio, d, self.validity)?
                        .value
                        .filling_angle_rad,
                )
            }
        }
    }

    /// Liquid bridge and bond of a pair at gap `a/dp`: equations (7), (14)
    /// at the local filling angle; `None` past the rupture distance.
    pub fn pair(&self, gap_ratio: f64) -> Result<Option<PairBond>> {
        let Some(beta) = self.filling_angle(gap_ratio)? else {
            return Ok(None);
        };
        let d = self.inputs.contact_angle_rad;
        let r = radii(beta, gap_ratio, d)?;
        let b = toroidal::bridge_at(beta, gap_ratio, d)?;
        Ok(Some(PairBond {
            filling_angle_rad: beta,
            liquid_bridge_radius_over_dp: r.r2,
            bond_radius_over_dp: self.radius_factor * r.r2,
            liquid_volume_over_dp3: b.volume_over_dp3,
        }))
    }
}

/// Convenience: (2)-(14) for one pair in one call, with the validity flag.
pub fn pair_bond(
    inputs: BondInputs,
    gap_ratio: f64,
    validity: Validity,
) -> Result<Checked<Option<PairBond>>> {
    let sizer = BondSizer::new(inputs, validity)?;
    Ok(Checked {
        value: sizer.pair(gap_ratio)?,
        extrapolated: sizer.extrapolated,
    })
}
