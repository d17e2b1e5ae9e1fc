//! Rain filling from the top: the fill falls in batches, each a loose,
//! overlap-free random cloud (the compression test's random sequential
//! addition, [`crate::experiment::fill::fill_cylinder`]) released in a zone
//! above the bed once the previous batch has fallen below that zone; after
//! the last batch the bed settles under gravity until it is at rest.

use super::geometry::{self, Geometry};
use super::{measure, FillSummary, SiloCheckpoint, SiloObserver, Stage};
use crate::config::silo::SiloConfig;
use crate::config::size_distribution::{NumberSizes, SizeDistribution};
use crate::error::DemError;
use crate::experiment::fill::{fill_cylinder, LOOSE_FRACTION};
use crate::experiment::preflight;
use crate::math::Vec3;
use crate::step::timestep::{self, Bound};
use crate::step::{step, Par, StepParams, StepWorkspace, World, STANDARD_GRAVITY};
use std::time::Instant;

/// The rain's batches and where they are released.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rain {
    /// Spheres in all.
    pub count: usize,
    /// Spheres per batch (the last may hold fewer).
    pub per_batch: usize,
    /// Bottom of the release zone (m).
    pub release_z: f64,
    /// Height of one batch's cloud (m).
    pub cloud_height: f64,
}

impl Rain {
    /// `count` spheres of diameter `d` in `batches`, over a bed of about
    /// `fill_height` in the silo `g` (before `g.top` is known).
    pub fn plan(count: usize, batches: usize, d: f64, fill_height: f64, g: &Geometry) -> Self {
        let per_batch = count.div_ceil(batches.max(1)).max(1);
        let vp = std::f64::consts::PI / 6.0 * d.powi(3);
        let area = std::f64::consts::PI * g.radius * g.radius;
        let cloud_height = (per_batch as f64 * vp / (LOOSE_FRACTION * area)).max(2.0 * d);
        let release_z = fill_height.max(g.hopper_height) + 2.0 * d;
        Self {
            count,
            per_batch,
            release_z,
            cloud_height,
        }
    }

    /// Top of the cylinder: above the highest cloud (m).
    pub fn top(&self, d: f64) -> f64 {
        self.release_z + self.cloud_height * 1.2 + 2.0 * d
    }

    /// Add batch `k` (0-based) to `world` (material 0); returns how many
    /// spheres it added.
    pub fn release(
        &self,
        world: &mut World,
        k: usize,
        sizes: &NumberSizes,
        seed: u64,
        g: &Geometry,
    ) -> usize {
        let done = k * self.per_batch;
        let n = self.per_batch.min(self.count.saturating_sub(done));
        if n == 0 {
            return 0;
        }
        let cloud = fill_cylinder(n, sizes, g.radius, seed.wrapping_add(k as u64));
        let z0 = self.release_z;
        for (x, r) in cloud.centres.iter().zip(&cloud.radii) {
            world.add_sphere(*x + Vec3::new(0.0, 0.0, z0), *r, 0);
        }
        n
    }
}

/// The top of the highest sphere (m): a batch may be released once this
/// is below the release zone (so that no new sphere overlaps an old one).
pub fn highest_top(world: &World) -> f64 {
    let p = &world.particles;
    p.pos
        .iter()
        .zip(&p.radius)
        .map(|(x, r)| x.z + r)
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The number of spheres: `particles.count`, or the silo's volume up to
/// `silo.fill_height_m` at `silo.fill_solid_fraction`.
pub fn particle_count(c: &SiloConfig, g: &Geometry) -> usize {
    let p = &c.base.packing.particles;
    if p.count > 0 {
        return p.count;
    }
    let vp = p.mean_volume_m3();
    (c.silo.fill_solid_fraction * g.volume_below(c.silo.fill_height_m) / vp)
        .round()
        .max(1.0) as usize
}

/// The materials of the silo: the particles', the walls', both with the
/// silo's Young's modulus.
pub fn materials(c: &SiloConfig) -> Vec<crate::state::Material> {
    let mut m =
        crate::experiment::checkpoint::materials(&c.base.packing.particles, &c.base.packing.walls);
    for x in &mut m {
        x.youngs_modulus = c.silo.youngs_modulus_pa;
    }
    m
}

/// The step's settings in the silo: gravity, `damping`, the packing's sort
/// interval, the parallel passes above `numerics.parallel_min_particles`.
pub fn params(c: &SiloConfig, world: &World, dt: f64, damping: f64) -> StepParams {
    let n = &c.base.run.numerics;
    StepParams {
        dt,
        gravity: STANDARD_GRAVITY,
        local_damping: damping,
        sort_every: c.base.packing.numerics.sort_every_steps,
        track_orientation: n.track_orientation,
        par: Par::auto(world.particles.len(), n.parallel_min_particles),
    }
}

/// The mean particle speed (m/s).
pub fn mean_speed(w: &World) -> f64 {
    let p = &w.particles;
    if p.is_empty() {
        return 0.0;
    }
    p.vel.iter().map(|v| v.norm()).sum::<f64>() / p.len() as f64
}

/// The error of a world whose step found a blow-up, in `phase`.
pub fn blown_up(world: &World, phase: &str, dt: f64) -> Result<(), DemError> {
    match world.fault() {
        None => Ok(()),
        Some(b) => Err(DemError::BlowUp {
            phase: "silo",
            message: format!(
                "the simulation blew up during {phase}: {b}; the likely cause is a time step \
                 ({dt:e} s) above the stability bound (numerics.time_step_s, \
                 silo.youngs_modulus_pa)"
            ),
        }),
    }
}

/// The checks before the fill: the particle count against
/// [`crate::config::limits::MAX_PARTICLES`], and a fixed time step
/// (`numerics.time_step_s`) against [`contact_bound`], as the compression
/// test checks it (`numerics.allow_unstable_time_step` lets it run).
pub fn preflight(c: &SiloConfig, g: &Geometry) -> Result<usize, DemError> {
    preflight::check_time_step(
        &c.base.run,
        contact_bound(c),
        "of the silo's contacts (silo.youngs_modulus_pa)",
    )?;
    let count = particle_count(c, g);
    if count as f64 > crate::config::limits::MAX_PARTICLES {
        return Err(DemError::Limit {
            key: "silo.fill_height_m".into(),
            message: format!(
                "silo.fill_height_m = {} in a silo of silo.diameter_m = {} needs {count} spheres, \
                 more than the limit of {}",
                c.silo.fill_height_m,
                c.silo.diameter_m,
                crate::config::limits::MAX_PARTICLES
            ),
        });
    }
    Ok(count)
}

/// The contact law's stability bound before the fill: the smallest and
/// largest sphere the sizes can draw, with the silo's modulus.
pub fn contact_bound(c: &SiloConfig) -> Bound {
    preflight::contact_bound_for(&c.base, &materials(c)[0])
}

/// The time step from the first batch; for a size distribution, no longer
/// than [`contact_bound`] (a later batch may hold a smaller sphere than the
/// first). "spread" keeps the first batch's bound.
fn first_batch_time_step(c: &SiloConfig, world: &World) -> f64 {
    let n = &c.base.run.numerics;
    let dt = timestep::critical(world, n.time_step_safety, n.spring_time_step_safety);
    if c.base.packing.particles.size_distribution == SizeDistribution::Spread {
        return dt;
    }
    dt.min(contact_bound(c).dt)
}

/// Mobilise the wall friction: the cylinder slides up by
/// `silo.wall_mobilisation_over_d` diameters at
/// `silo.wall_mobilisation_speed_m_s` (its shape is unchanged: a cylinder
/// moving along its axis; only the contacts' slip sees the motion), then
/// the bed settles again under `silo.local_damping_settle` until it is at
/// rest or the fill's time limit. Returns whether it came to rest.
fn mobilise_wall_friction(
    c: &SiloConfig,
    world: &mut World,
    walls: &geometry::SiloWalls,
    p: &mut StepParams,
    ws: &mut StepWorkspace,
    obs: &mut dyn SiloObserver,
) -> Result<bool, DemError> {
    let s = &c.silo;
    let d = c.base.packing.particles.nominal_diameter_m();
    let u = s.wall_mobilisation_speed_m_s;
    let slide = (s.wall_mobilisation_over_d * d / u / p.dt).ceil() as u64;
    p.local_damping = s.local_damping_settle;
    world.walls[walls.cylinder].velocity = Vec3::new(0.0, 0.0, u);
    for _ in 0..slide {
        if obs.stop() || world.fault().is_some() {
            break;
        }
        step(world, p, ws);
    }
    world.walls[walls.cylinder].velocity = Vec3::zeros();
    blown_up(world, "the wall's slide", p.dt)?;
    let budget = (s.fill_time_limit_s / p.dt).ceil() as u64;
    for k in 0..budget {
        if obs.stop() || world.fault().is_some() {
            break;
        }
        step(world, p, ws);
        if k > 0 && k % 200 == 0 && mean_speed(world) < s.rest_speed_m_s {
            return Ok(true);
        }
    }
    blown_up(world, "the settling after the wall's slide", p.dt)?;
    Ok(false)
}

/// Fill: the rain, then settling. The checkpoint `filled`.
pub fn run(c: &SiloConfig, obs: &mut dyn SiloObserver) -> Result<SiloCheckpoint, DemError> {
    let t0 = Instant::now();
    let pk = &c.base.packing;
    let s = &c.silo;
    let d = pk.particles.nominal_diameter_m();
    let sizes = pk.particles.number_sizes();
    let g0 = Geometry::new(s, 0.0);
    let count = preflight(c, &g0)?;
    let d_max = sizes.diameter_range().1;
    let rain = Rain::plan(count, s.rain_batches as usize, d_max, s.fill_height_m, &g0);
    let g = Geometry::new(s, 2.0 * rain.top(d) + 1.0);
    let mut world = World::new(
        materials(c),
        c.base.run.contact_model(),
        pk.numerics.skin_over_dp * d,
    );
    let walls = geometry::build(&mut world, &g);
    let batches = count.div_ceil(rain.per_batch);
    let mut released = rain.release(&mut world, 0, &sizes, s.seed, &g);
    let n = &c.base.run.numerics;
    let dt = if n.time_step_s > 0.0 {
        n.time_step_s
    } else {
        first_batch_time_step(c, &world)
    };
    let mut p = params(c, &world, dt, 0.0);
    let mut ws = StepWorkspace::new();
    let budget = (s.fill_time_limit_s / dt).ceil() as u64;
    obs.phase("fill", budget);
    let mut next = 1usize;
    let fall = (2.0 * rain.top(d) / STANDARD_GRAVITY.norm()).sqrt() + 0.1;
    let mut last_release_t = world.time;
    let mut settled = false;
    for k in 0..budget {
        if obs.stop() {
            break;
        }
        step(&mut world, &p, &mut ws);
        if world.fault().is_some() {
            break;
        }
        if k % 100 != 0 {
            continue;
        }
        if next < batches && highest_top(&world) < rain.release_z {
            released += rain.release(&mut world, next, &sizes, s.seed, &g);
            next += 1;
            last_release_t = world.time;
            p.par = Par::auto(world.particles.len(), n.parallel_min_particles);
        }
        let landed = next >= batches && world.time - last_release_t > fall;
        if landed {
            p.local_damping = s.local_damping_settle;
        }
        if k % 200 == 0 {
            let v = mean_speed(&world);
            obs.progress(
                k,
                &format!("{released}/{count} spheres released, mean speed {v:.2e} m/s"),
            );
            if landed && v < s.rest_speed_m_s {
                settled = true;
                break;
            }
        }
    }
    blown_up(&world, "the fill", dt)?;
    if s.wall_mobilisation_over_d > 0.0 {
        settled = mobilise_wall_friction(c, &mut world, &walls, &mut p, &mut ws, obs)?;
    }
    let h = measure::fill_height(&world, &g);
    let profile = measure::profile(&world, &g, &walls, s.profile_slice_m, h);
    let fill = FillSummary {
        particles: world.particles.len(),
        mass_kg: world.particles.mass.iter().sum(),
        fill_height_m: h,
        bulk_density_kg_m3: measure::bulk_density(&world, &g, h),
        settled,
        wall_time_s: t0.elapsed().as_secs_f64(),
        profile,
    };
    obs.snapshot("filled", &world);
    let cp = SiloCheckpoint {
        version: super::SILO_CHECKPOINT_VERSION,
        stage: Stage::Filled,
        packing: *pk,
        silo: *s,
        geometry: g,
        walls,
        world,
        time_step_s: dt,
        fill,
        storage: None,
    };
    obs.checkpoint(&cp);
    Ok(cp)
}
