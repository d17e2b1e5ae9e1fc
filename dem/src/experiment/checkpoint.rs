//! The packing of the compression test and its checkpoint: fill the
//! cylinder without overlaps, settle under gravity, strike off at the rim,
//! pre-compress with the top plate to the target pressure and hold until
//! the kinetic energy has died down. The state there (`t_create`) is the
//! [`Checkpoint`], from which later runs continue (`--from-checkpoint`).

use super::fill::fill_cylinder;
use super::uct::{area, mean_speed, plate_z, step_params, Observer};
use crate::config::{Config, PackingConfig, ParticlesConfig, WallsConfig};
use crate::error::DemError;
use crate::math::Vec3;
use crate::state::{Material, Wall, WallMotion, WallShape};
use crate::step::{step, timestep, Par, StepWorkspace, World};
use serde::{Deserialize, Serialize};
use std::time::Instant;

mod checks;

/// The version of the checkpoint format this build writes (and the newest
/// it reads). A file without `version` is version 1.
pub const CHECKPOINT_VERSION: u32 = 1;

fn version_1() -> u32 {
    1
}

/// Walls of the test, by index in the world.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Rig {
    pub bottom: usize,
    pub cylinder: usize,
    pub plate: usize,
}

/// The state after pre-compression (`--from-checkpoint`).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Checkpoint {
    /// Format version ([`CHECKPOINT_VERSION`]); absent in older files: 1.
    #[serde(default = "version_1")]
    pub version: u32,
    /// The configuration that made the packing; a run that continues from
    /// here brings its own [`crate::config::RunConfig`].
    pub packing: PackingConfig,
    pub world: World,
    pub rig: Rig,
    pub porosity: f64,
    pub sample_height_m: f64,
    pub steps_before: u64,
    /// The test's time step (s): the bonds and the crush start from it; the
    /// preparation ran with `numerics.preparation_time_step_factor` times it.
    pub time_step_s: f64,
    /// True if settling reached the rest criterion within its budget.
    #[serde(default)]
    pub settled: bool,
    /// Spheres removed when the settled fill was struck off at the rim.
    #[serde(default)]
    pub struck_off: usize,
    /// Wall time of the settling and pre-compression that made it (s).
    #[serde(default)]
    pub wall_time_s: [f64; 2],
}

impl Checkpoint {
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("serialisable")
    }
    /// Read and check a checkpoint: nothing in the file is trusted
    /// (lengths, indices, finite and physical values, the rig); the first
    /// failure names its field ([`DemError::CheckpointField`]).
    pub fn from_json(text: &str) -> Result<Self, DemError> {
        let cp: Self = serde_json::from_str(text).map_err(DemError::Checkpoint)?;
        cp.check()?;
        Ok(cp)
    }

    /// The checks of [`Checkpoint::from_json`], for a checkpoint built or
    /// edited in memory.
    pub fn check(&self) -> Result<(), DemError> {
        checks::check(self)
    }
}

/// The materials of the test: the particles', then the walls'.
pub fn materials(p: &ParticlesConfig, w: &WallsConfig) -> Vec<Material> {
    vec![
        p.material(),
        Material {
            density: p.density_kg_m3,
            youngs_modulus: w.youngs_modulus_pa,
            poisson_ratio: w.poisson_ratio,
            restitution: w.restitution,
            sliding_friction: w.sliding_friction,
            rolling_friction: w.rolling_friction,
            rolling_damping: p.rolling_damping,
        },
    ]
}

/// Number of spheres of the test (explicit, or from the solid fraction).
pub fn particle_count(c: &PackingConfig) -> usize {
    if c.particles.count > 0 {
        return c.particles.count;
    }
    let r = 0.5 * c.test.cylinder_diameter_m;
    let v = std::f64::consts::PI * r * r * c.test.cylinder_height_m;
    let vp = c.particles.mean_volume_m3();
    (c.test.fill_solid_fraction * v / vp).round().max(1.0) as usize
}

/// Fill, settle and pre-compress: the state at `t_create`. The packing
/// is stepped with the run's contact law, time step and way of running.
/// If the observer says stop, the phases end early and the packing is
/// unfinished: the caller that stopped it must not use it.
pub fn prepare_packing(c: &Config, obs: &mut dyn Observer) -> Result<Checkpoint, DemError> {
    // Before any allocation: sizes, budgets, time step, model (R1's hook).
    super::preflight::check(c)?;
    let (pk, n) = (&c.packing, &c.run.numerics);
    let count = particle_count(pk);
    let rc = 0.5 * pk.test.cylinder_diameter_m;
    let d = pk.particles.nominal_diameter_m();
    let fill = fill_cylinder(count, &pk.particles.number_sizes(), rc, pk.test.seed);
    let mut world = World::new(
        materials(&pk.particles, &pk.walls),
        c.run.contact_model(),
        pk.numerics.skin_over_dp * d,
    );
    for (x, r) in fill.centres.iter().zip(&fill.radii) {
        world.add_sphere(*x, *r, 0);
    }
    let top = fill.height.max(pk.test.cylinder_height_m) + d;
    let bottom = world.add_wall(Wall::new(
        WallShape::Plane {
            point: Vec3::zeros(),
            normal: Vec3::z(),
        },
        WallMotion::Fixed,
        1,
    ));
    // The mould reaches above the loose fill while it settles (a filling sleeve).
    let cylinder = world.add_wall(Wall::new(
        WallShape::CylinderInside {
            radius: rc,
            z_min: 0.0,
            z_max: top + d,
        },
        WallMotion::Fixed,
        1,
    ));
    let target = pk.test.precompression_pa * area(pk);
    let t_start = Instant::now();
    let plate = world.add_wall(Wall::new(
        WallShape::Plane {
            point: Vec3::new(0.0, 0.0, top),
            normal: -Vec3::z(),
        },
        WallMotion::Fixed,
        1,
    ));
    let rig = Rig {
        bottom,
        cylinder,
        plate,
    };
    let dt = if n.time_step_s > 0.0 {
        n.time_step_s
    } else {
        timestep::critical(&world, n.time_step_safety, n.spring_time_step_safety)
    };
    // The preparation's step (checked in the preflight); the checkpoint
    // keeps the test's, which the bonds and the crush start from.
    let dt_test = dt;
    let dt = dt_test * pk.numerics.preparation_time_step_factor;
    let mut params = step_params(
        pk.numerics.sort_every_steps,
        n,
        &world,
        dt,
        pk.numerics.local_damping_settle,
    );
    let mut ws = StepWorkspace::new();

    // Settle under gravity.
    let budget = (2.0 / dt) as u64;
    obs.phase("settle", budget);
    let min_steps = (0.05 / dt) as u64;
    let mut settled = false;
    for k in 0..budget {
        if obs.stop() {
            break;
        }
        step(&mut world, &params, &mut ws);
        if k % 200 == 0 {
            let v = mean_speed(&world);
            obs.progress(k, &format!("mean speed {v:.2e} m/s"));
            if k > min_steps && v < pk.test.rest_speed_m_s {
                settled = true;
                break;
            }
        }
    }
    obs.snapshot("settled", &world);
    // Strike off at the mould's rim, as in the laboratory: spheres that
    // stand out above the cylinder height are removed.
    let rim = pk.test.cylinder_height_m;
    let struck_off = world.remove_particles(|x, r| x.z + r > rim);
    params.par = Par::auto(world.particles.len(), n.parallel_min_particles);
    let t_settle = t_start.elapsed().as_secs_f64();

    // Pre-compress: servo the plate down to the target force and hold.
    let highest = world
        .particles
        .pos
        .iter()
        .zip(&world.particles.radius)
        .map(|(x, r)| x.z + r)
        .fold(0.0, f64::max);
    if let WallShape::Plane { ref mut point, .. } = world.walls[plate].shape {
        point.z = highest + 0.1 * d;
    }
    world.walls[plate].motion = WallMotion::Servo {
        target_n: target,
        gain: 0.05,
        max_speed: 0.05,
    };
    let budget = (3.0 / dt) as u64;
    obs.phase("precompress", budget);
    let mut held = 0u64;
    let hold_steps = (0.02 / dt) as u64;
    for k in 0..budget {
        if obs.stop() {
            break;
        }
        step(&mut world, &params, &mut ws);
        let load = world.walls[plate].normal_load();
        let ok = (load - target).abs() <= pk.test.servo_tolerance * target;
        held = if ok { held + 1 } else { 0 };
        if k % 200 == 0 {
            let v = mean_speed(&world);
            obs.progress(
                k,
                &format!("plate load {load:.2} N of {target:.2} N, mean speed {v:.2e} m/s"),
            );
            if held >= hold_steps && v < pk.test.rest_speed_m_s {
                break;
            }
        }
    }
    let height = plate_z(&world, &rig);
    let porosity = 1.0 - world.particles.volume() / (area(pk) * height);
    obs.snapshot("precompressed", &world);
    let cp = Checkpoint {
        version: CHECKPOINT_VERSION,
        packing: *pk,
        steps_before: world.steps,
        time_step_s: dt_test,
        world,
        rig,
        porosity,
        sample_height_m: height,
        settled,
        struck_off,
        wall_time_s: [t_settle, t_start.elapsed().as_secs_f64() - t_settle],
    };
    obs.checkpoint(&cp);
    Ok(cp)
}
