//! The configuration of the uniaxial compression test: TOML with documented
//! defaults (the paper's case), `--set key=value` overrides, and errors that
//! name the key, its value and the valid range.

use serde::{Deserialize, Serialize};
use std::fmt;

/// Particle material and size. Defaults: urea prills.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ParticlesConfig {
    /// Sphere diameter (m). Paper, section 5: 6 mm.
    pub diameter_m: f64,
    /// Relative half-width of a uniform diameter distribution (0 = equal spheres).
    pub size_spread: f64,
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

impl Default for ParticlesConfig {
    fn default() -> Self {
        Self {
            diameter_m: 0.006,
            size_spread: 0.0,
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

impl ParticlesConfig {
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

/// The hygroscopic bond model (Table 2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BondConfig {
    /// "parallel" (Potyondy & Cundall) or "yade-cohesive" (YADE comparison).
    pub model: String,
    /// Local filling angle by "cubic" (the paper's (9)-(12)) or "exact" (toroid).
    pub filling_angle_method: String,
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
    pub validity: String,
    /// YADE-comparable law: ks/kn (YADE's CohFrictMat.poisson).
    pub yade_ks_over_kn: f64,
}

impl Default for BondConfig {
    fn default() -> Self {
        Self {
            model: "parallel".into(),
            filling_angle_method: "cubic".into(),
            range_over_dp: 0.05,
            storage_time_h: 12.0,
            t63_h: 12.0,
            solubility: 1.0,
            temperature_c: -1.0,
            sigma_max_pa: 1.0e6,
            tau_max_pa: 1.0e6,
            kn_per_area_n_m3: 0.0,
            kt_per_area_n_m3: 0.0,
            validity: "strict".into(),
            yade_ks_over_kn: 0.3,
        }
    }
}

/// The uniaxial compression test (paper, section 5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TestConfig {
    /// Cylinder inner diameter (m): 61 mm.
    pub cylinder_diameter_m: f64,
    /// Cylinder height (m): 85 mm.
    pub cylinder_height_m: f64,
    /// Pre-compression pressure on the top plate (Pa): 4 kPa.
    pub precompression_pa: f64,
    /// Crushing speed of the plate (m/s): 0.02, quasi-static (inertial
    /// number about 2e-4; halving it changes the strength by 1.5 %,
    /// docs/dem.md).
    pub plate_speed_m_s: f64,
    /// Random seed of the fill.
    pub seed: u64,
    /// Solid fraction used to choose the particle count when particles.count = 0.
    pub fill_solid_fraction: f64,
    /// Crushing stops at this plate travel over the sample height...
    pub max_strain: f64,
    /// ...or once the force has fallen below this fraction of its peak.
    pub stop_below_peak_fraction: f64,
    /// Settling and holding end when the mean particle speed is below this (m/s).
    pub rest_speed_m_s: f64,
    /// Servo: relative force tolerance of the pre-compression.
    pub servo_tolerance: f64,
}

impl Default for TestConfig {
    fn default() -> Self {
        Self {
            cylinder_diameter_m: 0.061,
            cylinder_height_m: 0.085,
            precompression_pa: 4000.0,
            plate_speed_m_s: 0.02,
            seed: 1,
            fill_solid_fraction: 0.58,
            max_strain: 0.15,
            stop_below_peak_fraction: 0.3,
            rest_speed_m_s: 2.0e-3,
            servo_tolerance: 0.01,
        }
    }
}

/// Numerical settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NumericsConfig {
    /// Safety factor on the Rayleigh time.
    pub time_step_safety: f64,
    /// Safety factor on the spring bound sqrt(m/k) of bonds and linear contacts.
    pub spring_time_step_safety: f64,
    /// Fixed time step (s); 0 = from the critical time step.
    pub time_step_s: f64,
    /// Local damping during fill, settling and pre-compression.
    pub local_damping_settle: f64,
    /// Local damping while the sample is crushed (off by default).
    pub local_damping_crush: f64,
    /// Verlet skin over the diameter.
    pub skin_over_dp: f64,
    /// Contact model: "hertz-mindlin" or "yade-linear" (YADE comparison).
    pub contact_model: String,
    /// Rayon threads; 0 = all cores.
    pub threads: usize,
    /// Re-sort the particles along a Morton curve every this many steps
    /// (and at the first step), for memory locality; 0 = never.
    pub sort_every_steps: u64,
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

impl Default for NumericsConfig {
    fn default() -> Self {
        Self {
            time_step_safety: crate::step::timestep::DEFAULT_SAFETY,
            spring_time_step_safety: crate::step::timestep::DEFAULT_SPRING_SAFETY,
            time_step_s: 0.0,
            local_damping_settle: 0.3,
            local_damping_crush: 0.0,
            skin_over_dp: 0.2,
            contact_model: "hertz-mindlin".into(),
            threads: 0,
            sort_every_steps: 20_000,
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

/// The whole configuration.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Config {
    pub particles: ParticlesConfig,
    pub walls: WallsConfig,
    pub moisture: MoistureConfig,
    pub bond: BondConfig,
    pub test: TestConfig,
    pub numerics: NumericsConfig,
    pub output: OutputConfig,
}

/// A configuration error naming the key.
#[derive(Debug, Clone, PartialEq)]
pub struct ConfigError(pub String);

impl fmt::Display for ConfigError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ConfigError {}

fn known_keys() -> toml::Table {
    toml::Table::try_from(Config::default()).expect("default serialises")
}

/// Parse `--set` values as TOML literals; bare words become strings.
fn parse_value(text: &str) -> toml::Value {
    let doc = format!("v = {text}");
    match doc.parse::<toml::Table>() {
        Ok(mut t) => t.remove("v").unwrap_or(toml::Value::String(text.into())),
        Err(_) => toml::Value::String(text.into()),
    }
}

impl Config {
    /// Build from an optional TOML text and `key=value` overrides, then validate.
    pub fn load(toml_text: Option<&str>, overrides: &[String]) -> Result<Config, ConfigError> {
        let mut table = match toml_text {
            Some(t) => t
                .parse::<toml::Table>()
                .map_err(|e| ConfigError(format!("configuration is not valid TOML: {e}")))?,
            None => toml::Table::new(),
        };
        let known = known_keys();
        for ov in overrides {
            let (key, value) = ov.split_once('=').ok_or_else(|| {
                ConfigError(format!(
                    "--set {ov}: expected key=value, e.g. moisture.saturation=0.2"
                ))
            })?;
            let (section, name) = key.trim().split_once('.').ok_or_else(|| {
                ConfigError(format!(
                    "--set {ov}: the key needs its section, e.g. test.seed"
                ))
            })?;
            let entry = table
                .entry(section.to_string())
                .or_insert_with(|| toml::Value::Table(toml::Table::new()));
            let Some(t) = entry.as_table_mut() else {
                return Err(ConfigError(format!("{section} is not a section")));
            };
            t.insert(name.to_string(), parse_value(value.trim()));
        }
        // Unknown keys, with the section's known ones.
        for (section, value) in &table {
            let Some(known_section) = known.get(section).and_then(|v| v.as_table()) else {
                let names: Vec<&String> = known.keys().collect();
                return Err(ConfigError(format!(
                    "unknown section [{section}]; known sections: {names:?}"
                )));
            };
            let Some(t) = value.as_table() else {
                return Err(ConfigError(format!(
                    "{section} must be a section ([{section}])"
                )));
            };
            for key in t.keys() {
                if !known_section.contains_key(key) {
                    let names: Vec<&String> = known_section.keys().collect();
                    return Err(ConfigError(format!(
                        "unknown key {section}.{key}; known keys in [{section}]: {names:?}"
                    )));
                }
            }
        }
        let config: Config = toml::Value::Table(table.clone())
            .try_into()
            .map_err(|e: toml::de::Error| wrong_type(&table, &known, e))?;
        config.validate()?;
        Ok(config)
    }

    /// The configuration as TOML (every key, with its value).
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("serialisable")
    }

    /// Check every value against its range.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let p = &self.particles;
        let w = &self.walls;
        let m = &self.moisture;
        let b = &self.bond;
        let t = &self.test;
        let n = &self.numerics;
        let open = |key: &str, v: f64, lo: f64, hi: f64| -> Result<(), ConfigError> {
            if v > lo && v < hi && v.is_finite() {
                Ok(())
            } else {
                Err(ConfigError(format!(
                    "{key} = {v} is out of range; valid: {lo} < {key} < {hi}"
                )))
            }
        };
        let closed = |key: &str, v: f64, lo: f64, hi: f64| -> Result<(), ConfigError> {
            if v >= lo && v <= hi && v.is_finite() {
                Ok(())
            } else {
                Err(ConfigError(format!(
                    "{key} = {v} is out of range; valid: {lo} <= {key} <= {hi}"
                )))
            }
        };
        let inf = f64::INFINITY;
        open("particles.diameter_m", p.diameter_m, 0.0, 1.0)?;
        closed("particles.size_spread", p.size_spread, 0.0, 0.5)?;
        open("particles.density_kg_m3", p.density_kg_m3, 0.0, 1e5)?;
        open(
            "particles.youngs_modulus_pa",
            p.youngs_modulus_pa,
            0.0,
            1e13,
        )?;
        open("particles.poisson_ratio", p.poisson_ratio, -1.0, 0.5)?;
        closed("particles.restitution", p.restitution, 0.01, 1.0)?;
        closed("particles.sliding_friction", p.sliding_friction, 0.0, 10.0)?;
        closed("particles.rolling_friction", p.rolling_friction, 0.0, 10.0)?;
        closed("particles.rolling_damping", p.rolling_damping, 0.0, 10.0)?;
        if p.count > 10_000_000 {
            return Err(ConfigError(format!(
                "particles.count = {} is out of range; valid: 0 <= particles.count <= 10000000",
                p.count
            )));
        }
        open("walls.youngs_modulus_pa", w.youngs_modulus_pa, 0.0, 1e13)?;
        open("walls.poisson_ratio", w.poisson_ratio, -1.0, 0.5)?;
        closed("walls.restitution", w.restitution, 0.01, 1.0)?;
        closed("walls.sliding_friction", w.sliding_friction, 0.0, 10.0)?;
        closed("walls.rolling_friction", w.rolling_friction, 0.0, 10.0)?;
        open("moisture.saturation", m.saturation, 0.0, 1.0)?;
        closed("moisture.contact_angle_deg", m.contact_angle_deg, 0.0, 89.0)?;
        if m.porosity != 0.0 {
            open("moisture.porosity", m.porosity, 0.0, 1.0)?;
        }
        if !["parallel", "yade-cohesive"].contains(&b.model.as_str()) {
            return Err(ConfigError(format!(
                "bond.model = \"{}\" is not known; valid: \"parallel\", \"yade-cohesive\"",
                b.model
            )));
        }
        if !["cubic", "exact"].contains(&b.filling_angle_method.as_str()) {
            return Err(ConfigError(format!(
                "bond.filling_angle_method = \"{}\" is not known; valid: \"cubic\", \"exact\"",
                b.filling_angle_method
            )));
        }
        if !["strict", "permissive"].contains(&b.validity.as_str()) {
            return Err(ConfigError(format!(
                "bond.validity = \"{}\" is not known; valid: \"strict\", \"permissive\"",
                b.validity
            )));
        }
        closed("bond.range_over_dp", b.range_over_dp, 0.0, 0.5)?;
        closed("bond.storage_time_h", b.storage_time_h, 0.0, 1e7)?;
        open("bond.t63_h", b.t63_h, 0.0, 1e7)?;
        open("bond.solubility", b.solubility, 0.0, 100.0)?;
        if b.temperature_c >= 0.0 {
            closed("bond.temperature_c", b.temperature_c, 0.0, 100.0)?;
        }
        open("bond.sigma_max_pa", b.sigma_max_pa, 0.0, inf)?;
        open("bond.tau_max_pa", b.tau_max_pa, 0.0, inf)?;
        closed("bond.kn_per_area_n_m3", b.kn_per_area_n_m3, 0.0, 1e20)?;
        closed("bond.kt_per_area_n_m3", b.kt_per_area_n_m3, 0.0, 1e20)?;
        closed("bond.yade_ks_over_kn", b.yade_ks_over_kn, 0.0, 10.0)?;
        open(
            "test.cylinder_diameter_m",
            t.cylinder_diameter_m,
            2.0 * p.diameter_m,
            100.0,
        )?;
        open(
            "test.cylinder_height_m",
            t.cylinder_height_m,
            2.0 * p.diameter_m,
            100.0,
        )?;
        open("test.precompression_pa", t.precompression_pa, 0.0, 1e9)?;
        open("test.plate_speed_m_s", t.plate_speed_m_s, 0.0, 100.0)?;
        closed(
            "test.fill_solid_fraction",
            t.fill_solid_fraction,
            0.05,
            0.74,
        )?;
        open("test.max_strain", t.max_strain, 0.0, 0.9)?;
        closed(
            "test.stop_below_peak_fraction",
            t.stop_below_peak_fraction,
            0.0,
            1.0,
        )?;
        open("test.rest_speed_m_s", t.rest_speed_m_s, 0.0, 10.0)?;
        open("test.servo_tolerance", t.servo_tolerance, 0.0, 0.5)?;
        open("numerics.time_step_safety", n.time_step_safety, 0.0, 1.0)?;
        open(
            "numerics.spring_time_step_safety",
            n.spring_time_step_safety,
            0.0,
            1.0,
        )?;
        closed("numerics.time_step_s", n.time_step_s, 0.0, 1.0)?;
        closed(
            "numerics.local_damping_settle",
            n.local_damping_settle,
            0.0,
            0.99,
        )?;
        closed(
            "numerics.local_damping_crush",
            n.local_damping_crush,
            0.0,
            0.99,
        )?;
        open("numerics.skin_over_dp", n.skin_over_dp, 0.0, 2.0)?;
        if !["hertz-mindlin", "yade-linear"].contains(&n.contact_model.as_str()) {
            return Err(ConfigError(format!(
                "numerics.contact_model = \"{}\" is not known; valid: \"hertz-mindlin\", \"yade-linear\"",
                n.contact_model
            )));
        }
        if self.output.record_every_steps == 0 {
            return Err(ConfigError("output.record_every_steps = 0 is out of range; valid: output.record_every_steps >= 1".into()));
        }
        Ok(())
    }
}

/// The error of a value of the wrong type, naming its key: each key is
/// tried alone (the other keys at their defaults) until one fails.
fn wrong_type(table: &toml::Table, known: &toml::Table, whole: toml::de::Error) -> ConfigError {
    for (section, values) in table {
        let Some(values) = values.as_table() else {
            continue;
        };
        for (key, value) in values {
            let mut one = toml::Table::new();
            let mut t = toml::Table::new();
            t.insert(key.clone(), value.clone());
            one.insert(section.clone(), toml::Value::Table(t));
            if let Err(e) = Config::deserialize(toml::Value::Table(one)) {
                let default = known
                    .get(section)
                    .and_then(|s| s.get(key))
                    .map(|d| format!(" (default {d})"))
                    .unwrap_or_default();
                return ConfigError(format!(
                    "{section}.{key} = {value}: {}{default}",
                    e.message()
                ));
            }
        }
    }
    ConfigError(format!("configuration: {}", whole.message()))
}
