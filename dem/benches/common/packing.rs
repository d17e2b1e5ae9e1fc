//! Dense, settled packings of equal spheres for benchmarks and scaling
//! studies: one block is settled under gravity in a square box, and copies
//! of it are laid side by side on the floor to reach any size.
//!
//! A tiled packing is as dense, and has as many contacts per sphere, as its
//! block; the side walls are removed after settling, so the blocks' edges
//! relax slowly (negligible over the few hundred steps of a benchmark).
//!
//! Fixtures of the benchmarks and tests, not library API: included by
//! `dem/benches/step.rs` and `dem/tests/common/mod.rs` through `#[path]`.
#![allow(dead_code)]

use hygrobond_dem::config::{Config, ParticlesConfig};
use hygrobond_dem::law::{BondLaw, ContactModel};
use hygrobond_dem::state::{Material, Wall, WallMotion, WallShape};
use hygrobond_dem::step::timestep;
use hygrobond_dem::{step, Par, StepParams, StepWorkspace, Vec3, World};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The default particle material: urea prills (docs/dem.md).
pub fn urea() -> Material {
    ParticlesConfig::default().material()
}

/// A world with the parameters and the workspace of its steps.
pub struct Sim {
    pub world: World,
    pub params: StepParams,
    pub ws: StepWorkspace,
}

impl Sim {
    pub fn new(world: World, params: StepParams) -> Self {
        Self {
            world,
            params,
            ws: StepWorkspace::new(),
        }
    }

    pub fn step(&mut self) {
        step(&mut self.world, &self.params, &mut self.ws);
    }

    /// Run the parallel passes wherever the pool has threads (for the
    /// threads tests and benchmarks); call inside the pool.
    pub fn parallel_from_zero(&mut self) {
        self.params.par = Par::auto(self.world.particles.len(), 0);
    }
}

impl Clone for Sim {
    /// The same world and parameters, with a workspace of its own.
    fn clone(&self) -> Self {
        Self::new(self.world.clone(), self.params)
    }
}

impl std::ops::Deref for Sim {
    type Target = World;
    fn deref(&self) -> &World {
        &self.world
    }
}

impl std::ops::DerefMut for Sim {
    fn deref_mut(&mut self) -> &mut World {
        &mut self.world
    }
}

/// The critical time step at the default safety factors (s).
pub fn critical_dt(w: &World) -> f64 {
    timestep::critical(w, timestep::DEFAULT_SAFETY, timestep::DEFAULT_SPRING_SAFETY)
}

/// A settled block: its spheres' centres and the side of its square box (m).
#[derive(Debug, Clone)]
pub struct Block {
    pub centres: Vec<Vec3>,
    pub radius: f64,
    pub side: f64,
}

fn plane(point: Vec3, normal: Vec3) -> Wall {
    Wall::new(WallShape::Plane { point, normal }, WallMotion::Fixed, 0)
}

/// Settle `layers` layers of `per_side x per_side` spheres of `radius`
/// (started on a loose lattice whose layers are staggered by half a pitch,
/// with random jitter, so that spheres fall into the hollows) in a square
/// box, under gravity with local damping, until the mean speed is below
/// 1 mm/s (or 0.5 s of simulated time).
pub fn settle_block(
    per_side: usize,
    layers: usize,
    radius: f64,
    material: Material,
    seed: u64,
) -> Block {
    let d = 2.0 * radius;
    let pitch = 1.1 * d;
    let side = (per_side as f64 + 0.5) * pitch;
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut w = World::new(vec![material], ContactModel::hertz_mindlin(), 0.2 * d);
    for k in 0..layers {
        let shift = if k % 2 == 0 { 0.0 } else { 0.5 * pitch };
        for j in 0..per_side {
            for i in 0..per_side {
                let jitter =
                    Vec3::new(rng.random::<f64>() - 0.5, rng.random::<f64>() - 0.5, 0.0) * 0.08 * d;
                let x = Vec3::new(
                    (i as f64 + 0.5) * pitch + shift,
                    (j as f64 + 0.5) * pitch + shift,
                    radius + k as f64 * 1.05 * d,
                );
                w.add_sphere(x + jitter, radius, 0);
            }
        }
    }
    w.add_wall(plane(Vec3::zeros(), Vec3::z()));
    w.add_wall(plane(Vec3::zeros(), Vec3::x()));
    w.add_wall(plane(Vec3::new(side, 0.0, 0.0), -Vec3::x()));
    w.add_wall(plane(Vec3::zeros(), Vec3::y()));
    w.add_wall(plane(Vec3::new(0.0, side, 0.0), -Vec3::y()));
    let dt = critical_dt(&w);
    let params = StepParams {
        local_damping: 0.7,
        ..StepParams::new(dt)
    };
    let mut w = Sim::new(w, params);
    let budget = (0.5 / dt) as u64;
    for k in 0..budget {
        w.step();
        if k % 200 == 0 && k > 1000 {
            let v: f64 =
                w.particles.vel.iter().map(|v| v.norm()).sum::<f64>() / w.particles.len() as f64;
            if v < 1e-3 {
                break;
            }
        }
    }
    Block {
        centres: w.particles.pos.clone(),
        radius,
        side,
    }
}

/// A world of `nx x ny` copies of `block` on a floor (no side walls),
/// sphere order block by block: the order a particle generator gives, not
/// sorted in space across blocks.
pub fn tiled_world(
    block: &Block,
    nx: usize,
    ny: usize,
    material: Material,
    model: ContactModel,
) -> Sim {
    let mut w = World::new(vec![material], model, 0.2 * 2.0 * block.radius);
    for by in 0..ny {
        for bx in 0..nx {
            let offset = Vec3::new(bx as f64 * block.side, by as f64 * block.side, 0.0);
            for c in &block.centres {
                w.add_sphere(c + offset, block.radius, 0);
            }
        }
    }
    w.add_wall(plane(Vec3::zeros(), Vec3::z()));
    let dt = critical_dt(&w);
    Sim::new(w, StepParams::new(dt))
}

/// Bond every pair of `w` as the default configuration's kernel sizes it
/// (bulk porosity `porosity` in (2)), with parallel bonds breaking at
/// `sigma_max` and `tau_max` (Pa); returns the number of bonds. The time
/// step is left as it is.
pub fn bond_with_defaults(w: &mut World, porosity: f64, sigma_max: f64, tau_max: f64) -> usize {
    let c = Config::default();
    let s = hygrobond_dem::bonding::create_bonds(&c, w, porosity)
        .expect("the default configuration sizes bonds");
    let n = s.bonds.len();
    w.set_bonds(s.bonds, BondLaw::Parallel { sigma_max, tau_max });
    n
}
