//! The sections of the configuration, with typed law selectors and the
//! documented defaults (the paper's case). The TOML layout the user writes
//! is `[particles] [walls] [moisture] [bond] [test] [numerics] [output]`;
//! in Rust each section belongs to the packing or to the run, and the two
//! sections that hold keys of both (`[test]`, `[numerics]`) are split in
//! two structs, one on each side.

use crate::law::ContactModel;
use serde::{Deserialize, Serialize};

/// Particle material and size. Defaults: urea prills.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ParticlesConfig {
    /// Sphere diameter (m). Paper, section 5: 6 mm.
    pub diameter_m: f64,
    /// Relative half-width of a uniform diameter distribution (0 = equal
    /// spheres), for `size_distribution.kind = "spread"` only.
    pub size_spread: f64,
    /// The sizes of the fill (default: "spread", from `diameter_m` and
    /// `size_spread`); see [`super::size_distribution`].
    pub size_distribution: super::size_distribution::SizeDistribution,
    /// Particle density (kg/m^3). Urea: about 1330.
    pub density_kg_m3: f64,
    /// Young's modulus (Pa). Reduced from urea's GPa range, as usual in DEM,
    /// to keep the time step affordable; it also sets the bond stiffness (17).
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
    /// Coefficient of restitution (-).
    pub restitution: f64,
    /// Sliding friction (-): 0.27, calibrated for urea by Bu et al. (2022).
    pub sliding_friction: f64,
    /// Rolling friction (-): 0.11, Bu et al. (2022).
    pub rolling_friction: f64,
    /// Rolling damping ratio (-): 0.3, Ai et al. (2011).
    pub rolling_damping: f64,
    /// Number of spheres; 0 = from the cylinder volume and `test.fill_solid_fraction`.
    pub count: usize,
}

impl ParticlesConfig {
    /// The fill's diameters by number.
    pub fn number_sizes(&self) -> super::size_distribution::NumberSizes {
        super::size_distribution::NumberSizes::new(
            &self.size_distribution,
            self.diameter_m,
            self.size_spread,
        )
    }

    /// The diameter (m) that scales the packing's lengths (Verlet skin,
    /// headroom, inertial number): `diameter_m` for "spread", otherwise the
    /// diameter of the mean sphere volume.
    pub fn nominal_diameter_m(&self) -> f64 {
        match self.size_distribution {
            super::size_distribution::SizeDistribution::Spread => self.diameter_m,
            _ => self.number_sizes().moment(3).cbrt(),
        }
    }

    /// The mean sphere volume (m^3) by number: `pi/6 diameter_m^3` for
    /// "spread" (as the fill's count has always taken it), otherwise the
    /// distribution's, in closed form.
    pub fn mean_volume_m3(&self) -> f64 {
        match self.size_distribution {
            super::size_distribution::SizeDistribution::Spread => {
                std::f64::consts::PI / 6.0 * self.diameter_m.powi(3)
            }
            _ => self.number_sizes().mean_volume_m3(),
        }
    }

    /// The particle material of this section (default: urea prills).
    pub fn material(&self) -> crate::state::Material {
        crate::state::Material {
            density: self.density_kg_m3,
            youngs_modulus: self.youngs_modulus_pa,
            poisson_ratio: self.poisson_ratio,
            restitution: self.restitution,
            sliding_friction: self.sliding_friction,
            rolling_friction: self.rolling_friction,
            rolling_damping: self.rolling_damping,
        }
    }
}

impl Default for ParticlesConfig {
    fn default() -> Self {
        Self {
            diameter_m: 0.006,
            size_spread: 0.0,
            size_distribution: super::size_distribution::SizeDistribution::Spread,
            density_kg_m3: 1330.0,
            youngs_modulus_pa: 1.0e8,
            poisson_ratio: 0.25,
            restitution: 0.5,
            sliding_friction: 0.27,
            rolling_friction: 0.11,
            rolling_damping: 0.3,
            count: 0,
        }
    }
}

/// Wall material (cylinder, bottom, plate). Defaults: as the particles.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct WallsConfig {
    pub youngs_modulus_pa: f64,
    pub poisson_ratio: f64,
    pub restitution: f64,
    pub sliding_friction: f64,
    pub rolling_friction: f64,
}

impl Default for WallsConfig {
    fn default() -> Self {
        let p = ParticlesConfig::default();
        Self {
            youngs_modulus_pa: p.youngs_modulus_pa,
            poisson_ratio: p.poisson_ratio,
            restitution: p.restitution,
            sliding_friction: p.sliding_friction,
            rolling_friction: p.rolling_friction,
        }
    }
}

/// The packing's keys of `[test]`: the cylinder, the fill, the settling
/// and the pre-compression (paper, section 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SampleConfig {
    /// Cylinder inner diameter (m): 61 mm.
    pub cylinder_diameter_m: f64,
    /// Cylinder height (m): 85 mm.
    pub cylinder_height_m: f64,
    /// Pre-compression pressure on the top plate (Pa): 4 kPa.
    pub precompression_pa: f64,
    /// Random seed of the fill.
    pub seed: u64,
    /// Solid fraction used to choose the particle count when particles.count = 0.
    pub fill_solid_fraction: f64,
    /// Settling and holding end when the mean particle speed is below this (m/s).
    pub rest_speed_m_s: f64,
    /// Servo: relative force tolerance of the pre-compression.
    pub servo_tolerance: f64,
}

impl Default for SampleConfig {
    fn default() -> Self {
        Self {
            cylinder_diameter_m: 0.061,
            cylinder_height_m: 0.085,
            precompression_pa: 4000.0,
            seed: 1,
            fill_solid_fraction: 0.58,
            rest_speed_m_s: 2.0e-3,
            servo_tolerance: 0.01,
        }
    }
}

/// The packing's keys of `[numerics]`: the settling damping and the
/// neighbour search, stored in the packing's world.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PackingNumerics {
    /// Local damping during fill, settling and pre-compression.
    pub local_damping_settle: f64,
    /// Verlet skin over the diameter.
    pub skin_over_dp: f64,
    /// Re-sort the particles along a Morton curve every this many steps
    /// (and at the first step), for memory locality; 0 = never.
    pub sort_every_steps: u64,
    /// Fill, settling and pre-compression run with this many times the
    /// test's time step (1 to 10; default 1: the same step). The larger step
    /// must stay below the preparation bound (the Rayleigh time times 0.4,
    /// the upper end of the usual 20-40 %, and `sqrt(m/k)` of linear
    /// contacts times 0.5); the bonds and the crush keep the test's step.
    /// Its effect on porosity and strength: docs/performance.md.
    pub preparation_time_step_factor: f64,
}

impl Default for PackingNumerics {
    fn default() -> Self {
        Self {
            local_damping_settle: 0.3,
            skin_over_dp: 0.2,
            sort_every_steps: 20_000,
            preparation_time_step_factor: 1.0,
        }
    }
}

/// Moisture state of the bulk.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MoistureConfig {
    /// Liquid saturation S (-). Paper: 0.3 for its Figures 6 and 8.
    pub saturation: f64,
    /// Contact angle (degrees); the cubic needs 0.
    pub contact_angle_deg: f64,
    /// Bulk porosity for (2); 0 = measured from the pre-compressed packing.
    pub porosity: f64,
}

impl Default for MoistureConfig {
    fn default() -> Self {
        Self {
            saturation: 0.3,
            contact_angle_deg: 0.0,
            porosity: 0.0,
        }
    }
}

/// `bond.model`: the bond law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BondModel {
    /// Potyondy & Cundall (2004) parallel bond.
    #[default]
    Parallel,
    /// YADE's CohFrictPhys law (the YADE comparison).
    YadeCohesive,
}

/// `bond.filling_angle_method`: a serde mirror of the kernel's
/// [`hygrobond_kernel::sizing::FillingAngleMethod`] (the kernel is serde-free).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FillingAngleMethod {
    /// The paper's cubic (9)-(12).
    #[default]
    Cubic,
    /// The exact toroidal isobar.
    Exact,
}

impl From<FillingAngleMethod> for hygrobond_kernel::sizing::FillingAngleMethod {
    fn from(m: FillingAngleMethod) -> Self {
        match m {
            FillingAngleMethod::Cubic => Self::Cubic,
            FillingAngleMethod::Exact => Self::ExactToroidal,
        }
    }
}

/// `bond.bridge_geometry`: a serde mirror of the kernel's
/// [`hygrobond_kernel::sizing_two::BridgeGeometry`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum BridgeGeometry {
    /// The circular meniscus: equal spheres of the reference size by the
    /// paper's route (`bond.filling_angle_method`), all other pairs by the
    /// two-radius toroid.
    #[default]
    Toroid,
    /// The exact Laplace-Young meniscus for every pair.
    LaplaceYoung,
}

impl From<BridgeGeometry> for hygrobond_kernel::sizing_two::BridgeGeometry {
    fn from(g: BridgeGeometry) -> Self {
        match g {
            BridgeGeometry::Toroid => Self::Toroid,
            BridgeGeometry::LaplaceYoung => Self::LaplaceYoung,
        }
    }
}

/// `bond.validity`: a serde mirror of the kernel's [`hygrobond_kernel::Validity`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Validity {
    #[default]
    Strict,
    Permissive,
}

impl From<Validity> for hygrobond_kernel::Validity {
    fn from(v: Validity) -> Self {
        match v {
            Validity::Strict => Self::Strict,
            Validity::Permissive => Self::Permissive,
        }
    }
}

/// The hygroscopic bond model (Table 2).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BondConfig {
    /// "parallel" (Potyondy & Cundall) or "yade-cohesive" (YADE comparison).
    pub model: BondModel,
    /// Local filling angle by "cubic" (the paper's (9)-(12)) or "exact" (toroid),
    /// for the pairs of equal spheres of the reference size under the toroid.
    pub filling_angle_method: FillingAngleMethod,
    /// Liquid-bridge shape: "toroid" (the paper's) or "laplace-young" (exact).
    /// Unequal spheres always use the two-sphere geometry of this kind.
    pub bridge_geometry: BridgeGeometry,
    /// Bond range a_max/dp: pairs with a larger surface gap are not searched.
    /// Paper: 0.02-0.05 for many cases.
    pub range_over_dp: f64,
    /// Storage time (h). Default: t63, as the paper's Figures 6 and 7.
    pub storage_time_h: f64,
    /// Crystallisation time t63 (h).
    pub t63_h: f64,
    /// Solubility L (g/g) in (14); 1 = equation (13). Ignored if temperature_c is set.
    pub solubility: f64,
    /// Temperature (°C) for L from Table 3; negative = not used.
    pub temperature_c: f64,
    /// Normal breaking stress sigma_max (Pa).
    pub sigma_max_pa: f64,
    /// Shear breaking stress tau_max (Pa).
    pub tau_max_pa: f64,
    /// Bond normal stiffness per area (N/m^3); 0 = E/dp by (17)-(18).
    pub kn_per_area_n_m3: f64,
    /// Bond shear stiffness per area (N/m^3); 0 = E/(2 R_B) by (17), (19).
    pub kt_per_area_n_m3: f64,
    /// "strict" or "permissive" validity policy of the kernel.
    pub validity: Validity,
    /// YADE-comparable law: ks/kn (YADE's CohFrictMat.poisson).
    pub yade_ks_over_kn: f64,
}

impl Default for BondConfig {
    fn default() -> Self {
        Self {
            model: BondModel::Parallel,
            filling_angle_method: FillingAngleMethod::Cubic,
            bridge_geometry: BridgeGeometry::Toroid,
            range_over_dp: 0.05,
            storage_time_h: 12.0,
            t63_h: 12.0,
            solubility: 1.0,
            temperature_c: -1.0,
            sigma_max_pa: 1.0e6,
            tau_max_pa: 1.0e6,
            kn_per_area_n_m3: 0.0,
            kt_per_area_n_m3: 0.0,
            validity: Validity::Strict,
            yade_ks_over_kn: 0.3,
        }
    }
}

/// The run's keys of `[test]`: the crush.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CrushConfig {
    /// Crushing speed of the plate (m/s): 0.02, quasi-static (inertial
    /// number about 2e-4; halving it changes the strength by 1.5 %,
    /// docs/dem.md).
    pub plate_speed_m_s: f64,
    /// Crushing stops at this plate travel over the sample height...
    pub max_strain: f64,
    /// ...or once the force has fallen below this fraction of its peak.
    pub stop_below_peak_fraction: f64,
}

impl Default for CrushConfig {
    fn default() -> Self {
        Self {
            plate_speed_m_s: 0.02,
            max_strain: 0.15,
            stop_below_peak_fraction: 0.3,
        }
    }
}

/// `numerics.contact_model`: the contact law.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ContactModelKind {
    /// Hertz-Mindlin with Tsuji damping and rolling resistance (Ai et al.).
    #[default]
    HertzMindlin,
    /// YADE's linear law (the YADE comparison).
    YadeLinear,
}

impl ContactModelKind {
    /// The engine's contact model; `ks_over_kn` is YADE's shear ratio
    /// (`bond.yade_ks_over_kn`).
    pub fn model(self, ks_over_kn: f64) -> ContactModel {
        match self {
            ContactModelKind::HertzMindlin => ContactModel::hertz_mindlin(),
            ContactModelKind::YadeLinear => ContactModel::yade_linear(ks_over_kn),
        }
    }
}

/// The run's keys of `[numerics]`: the contact law and the time step (a
/// run from a checkpoint may crush with others than made the packing: the
/// contact histories then start afresh, and the time step is at most the
/// packing's), the crush damping and how to run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RunNumerics {
    /// Safety factor on the Rayleigh time.
    pub time_step_safety: f64,
    /// Safety factor on the spring bound sqrt(m/k) of bonds and linear contacts.
    pub spring_time_step_safety: f64,
    /// Fixed time step (s); 0 = from the critical time step. A fixed step
    /// above the stability bound (the critical step with its safety
    /// factor) is refused unless `allow_unstable_time_step` is set.
    pub time_step_s: f64,
    /// Run a fixed `time_step_s` above the stability bound anyway (for
    /// experts; a blow-up is still detected and reported as an error).
    pub allow_unstable_time_step: bool,
    /// Local damping while the sample is crushed (off by default).
    pub local_damping_crush: f64,
    /// Contact model: "hertz-mindlin" or "yade-linear" (YADE comparison).
    pub contact_model: ContactModelKind,
    /// Rayon threads; 0 = all cores.
    pub threads: usize,
    /// Integrate the particles' orientations (unit quaternions). No force
    /// law and no output reads them (spheres, as in LIGGGHTS'
    /// `atom_style sphere`), so they are off by default; on costs a sincos
    /// per particle and step.
    pub track_orientation: bool,
    /// Below this many particles a step runs on one thread whatever
    /// `threads` says (two threads lose against one at 1e3 spheres and gain
    /// at 1e4 on the development machine); results are the same either way.
    pub parallel_min_particles: usize,
}

impl Default for RunNumerics {
    fn default() -> Self {
        Self {
            time_step_safety: crate::step::timestep::DEFAULT_SAFETY,
            spring_time_step_safety: crate::step::timestep::DEFAULT_SPRING_SAFETY,
            time_step_s: 0.0,
            allow_unstable_time_step: false,
            local_damping_crush: 0.0,
            contact_model: ContactModelKind::HertzMindlin,
            threads: 0,
            track_orientation: false,
            parallel_min_particles: crate::step::DEFAULT_PARALLEL_MIN_PARTICLES,
        }
    }
}

/// Output settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct OutputConfig {
    /// Write VTK files at the test's key moments.
    pub vtk: bool,
    /// Record the force-displacement curve every this many steps.
    pub record_every_steps: u64,
}

impl Default for OutputConfig {
    fn default() -> Self {
        Self {
            vtk: true,
            record_every_steps: 200,
        }
    }
}

/// The TOML spelling of a law selector (as serde writes it) and its Display.
macro_rules! spelled {
    ($t:ty { $($v:ident => $s:literal),+ $(,)? }) => {
        impl $t {
            /// The value's spelling in the configuration.
            pub const fn name(self) -> &'static str {
                match self {
                    $(<$t>::$v => $s),+
                }
            }
            /// Every value.
            pub const ALL: &'static [$t] = &[$(<$t>::$v),+];
        }
        impl std::fmt::Display for $t {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.name())
            }
        }
    };
}

spelled!(BondModel { Parallel => "parallel", YadeCohesive => "yade-cohesive" });
spelled!(FillingAngleMethod { Cubic => "cubic", Exact => "exact" });
spelled!(BridgeGeometry { Toroid => "toroid", LaplaceYoung => "laplace-young" });
spelled!(Validity { Strict => "strict", Permissive => "permissive" });
spelled!(ContactModelKind { HertzMindlin => "hertz-mindlin", YadeLinear => "yade-linear" });
