//! Layer 1: the laws, one file per law named after its source, each a pure
//! function of one interaction's geometry, its pair coefficients and its
//! own view of the stored history. A contact model combines a normal part,
//! a tangential part and a rolling part, in the manner of LIGGGHTS'
//! contact model templates; a bond law ([`bond`]) acts beside them.
//!
//! | part | law | file |
//! |---|---|---|
//! | normal | Hertz (1882) | [`hertz1882`] |
//! | normal damping | Tsuji et al. (1992), exact restitution map | [`restitution_tsuji1992`] |
//! | normal, tangential | linear spring-dashpot, Cundall & Strack (1979) | [`linear_cundall1979`] |
//! | normal | YADE's linear spring | [`yade_linear`] |
//! | tangential | Mindlin (1949) no-slip | [`mindlin1949`] |
//! | tangential | YADE's incremental shear | [`yade_shear`] |
//! | rolling | Ai et al. (2011) type C | [`rolling_ai2011`] |
//! | bond | Potyondy & Cundall (2004) parallel bond | [`bond_potyondy2004`] |
//! | bond | YADE's cohesive-frictional law | [`bond_yade_cohfrict`] |
//!
//! Mixing of two materials: [`pair_coeffs::PairMaterial::di_renzo_mixing`].

pub mod bond;
pub mod bond_potyondy2004;
pub mod bond_yade_cohfrict;
pub mod geometry;
pub mod hertz1882;
pub mod linear_cundall1979;
pub mod mindlin1949;
pub mod pair_coeffs;
pub mod restitution_tsuji1992;
pub mod rolling_ai2011;
pub mod yade_linear;
pub mod yade_shear;

pub use bond::BondLaw;
pub use geometry::{
    BondEvent, BondGeometry, ContactForce, ContactGeometry, NormalForce, PairOutput, Partner,
    ShearMotion,
};
pub use pair_coeffs::{CoeffTable, PairCoeffs, PairMaterial};

use crate::math::Vec3;
use crate::state::ContactHistory;
use geometry::lever;
use serde::{Deserialize, Serialize};

/// The normal part of a contact model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum NormalLaw {
    /// [`hertz1882`] with the [`restitution_tsuji1992`] dashpot.
    Hertz,
    /// [`linear_cundall1979`].
    LinearSpringDashpot { stiffness_n_m: f64 },
    /// [`yade_linear`] (YADE comparison only).
    YadeLinear,
}

/// The tangential part, each with a Coulomb limit and its own history.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum TangentialLaw {
    /// [`mindlin1949`].
    Mindlin,
    /// [`linear_cundall1979`]: `k_t = stiffness_ratio k_n`.
    Linear {
        stiffness_ratio: f64,
    },
    /// [`yade_shear`] with `ks = ks_over_kn kn`.
    YadeIncremental {
        ks_over_kn: f64,
    },
    None,
}

/// The rolling part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "law", rename_all = "kebab-case")]
pub enum RollingLaw {
    /// [`rolling_ai2011`].
    ElasticPlastic,
    None,
}

/// A contact model: one normal, one tangential and one rolling part.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactModel {
    pub normal: NormalLaw,
    pub tangential: TangentialLaw,
    pub rolling: RollingLaw,
}

impl ContactModel {
    /// Hertz-Mindlin with restitution damping and elastic-plastic rolling
    /// resistance: the default for urea prills.
    pub fn hertz_mindlin() -> Self {
        Self {
            normal: NormalLaw::Hertz,
            tangential: TangentialLaw::Mindlin,
            rolling: RollingLaw::ElasticPlastic,
        }
    }

    /// The YADE-comparable contact: YADE's linear normal spring and its
    /// incremental shear with `ks = ks_over_kn kn`, no rolling resistance.
    pub fn yade_linear(ks_over_kn: f64) -> Self {
        Self {
            normal: NormalLaw::YadeLinear,
            tangential: TangentialLaw::YadeIncremental { ks_over_kn },
            rolling: RollingLaw::None,
        }
    }

    #[inline(always)]
    fn normal_force(&self, g: &ContactGeometry, c: &PairCoeffs) -> NormalForce {
        match self.normal {
            NormalLaw::Hertz => hertz1882::normal_force(g, c),
            NormalLaw::LinearSpringDashpot { stiffness_n_m } => {
                linear_cundall1979::normal_force(g, c, stiffness_n_m)
            }
            NormalLaw::YadeLinear => yade_linear::normal_force(g, c),
        }
    }

    #[inline(always)]
    fn tangential_force(
        &self,
        g: &ContactGeometry,
        c: &PairCoeffs,
        n: &NormalForce,
        h: &mut ContactHistory,
    ) -> Vec3 {
        match self.tangential {
            TangentialLaw::Mindlin => mindlin1949::tangential_force(g, c, n, h),
            TangentialLaw::Linear { stiffness_ratio } => {
                linear_cundall1979::tangential_force(g, c, n, stiffness_ratio, h)
            }
            TangentialLaw::YadeIncremental { ks_over_kn } => {
                yade_shear::tangential_force(g, ks_over_kn * n.stiffness, c, n.force, h)
            }
            TangentialLaw::None => Vec3::zeros(),
        }
    }

    /// Evaluate the three parts for a contact with `g.overlap > 0`.
    #[inline(always)]
    pub fn interact(
        &self,
        g: &ContactGeometry,
        c: &PairCoeffs,
        h: &mut ContactHistory,
    ) -> ContactForce {
        let n = g.normal;
        let fn_ = self.normal_force(g, c);
        let ft = self.tangential_force(g, c, &fn_, h);
        let mr = match self.rolling {
            RollingLaw::ElasticPlastic => rolling_ai2011::torque(g, c, &fn_, h),
            RollingLaw::None => Vec3::zeros(),
        };
        h.set_normal(n);
        // Normal force pushes i away from j; tangential acts at the contact point.
        let force_i = -fn_.force * n + ft;
        let t_shear = (n * lever(g.r_i, g.overlap)).cross(&ft);
        let torque_j = match g.partner {
            Partner::Sphere { radius, .. } => (n * lever(radius, g.overlap)).cross(&ft) - mr,
            Partner::Wall => Vec3::zeros(),
        };
        ContactForce {
            force_i,
            torque_i: t_shear + mr,
            torque_j,
            normal_force: fn_.force,
            normal_stiffness: fn_.stiffness,
        }
    }
}
