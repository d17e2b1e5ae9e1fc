//! The paper's verification experiment (section 5): the uniaxial
//! (unconfined) compression test of a caked sample.
//!
//! Phases: fill the cylinder without overlaps; settle under gravity; pre-
//! compress with the top plate to the target pressure and hold until the
//! kinetic energy has died down (checkpoint here); measure the porosity;
//! create the bonds (`t_create`), each sized by the kernel from its own gap,
//! the saturation and the storage time; lift the plate; remove the
//! cylinder; crush at constant plate speed. The compressive strength is the
//! peak plate force over the cross-section.

use crate::config::{Config, ConfigError};
use crate::fill::fill_cylinder;
use crate::law::{BondLaw, ContactModel};
use crate::math::Vec3;
use crate::state::{Bond, Material, Wall, WallMotion, WallShape};
use crate::step::neighbour::pairs_within;
use crate::step::{step, timestep, Par, StepParams, StepWorkspace, World, STANDARD_GRAVITY};
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::Validity;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Receives progress and the moments worth saving; the command line draws
/// progress bars and writes files, tests ignore them.
pub trait Observer {
    /// A phase starts; `budget` is its step limit.
    fn phase(&mut self, _name: &str, _budget: u64) {}
    /// Steps done in the current phase, with a short status.
    fn progress(&mut self, _steps: u64, _status: &str) {}
    /// A moment of the test (`settled`, `precompressed`, `bonded`, `peak`, `end`).
    fn snapshot(&mut self, _moment: &str, _world: &World) {}
    /// The state after pre-compression, from which later runs can start.
    fn checkpoint(&mut self, _checkpoint: &Checkpoint) {}
}

/// An observer that does nothing.
pub struct Silent;
impl Observer for Silent {}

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
    /// The configuration that made the packing (its bond and moisture
    /// sections may differ in the run that continues from here).
    pub config: Config,
    pub world: World,
    pub rig: Rig,
    pub porosity: f64,
    pub sample_height_m: f64,
    pub steps_before: u64,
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
    pub fn from_json(text: &str) -> Result<Self, ConfigError> {
        serde_json::from_str(text)
            .map_err(|e| ConfigError(format!("checkpoint is not readable: {e}")))
    }
}

/// One row of the force-displacement curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvePoint {
    pub step: u64,
    pub time_s: f64,
    pub plate_displacement_m: f64,
    pub plate_force_n: f64,
    pub stress_pa: f64,
    pub bonds_intact: u64,
    pub bonds_broken_tensile: u64,
    pub bonds_broken_shear: u64,
    pub kinetic_energy_j: f64,
}

/// Results of one compression test.
#[derive(Debug, Clone, Serialize)]
pub struct UctResult {
    pub compressive_strength_pa: f64,
    pub peak_force_n: f64,
    pub displacement_at_peak_m: f64,
    pub porosity: f64,
    pub sample_height_m: f64,
    pub particles: usize,
    pub bonds_created: u64,
    pub bonds_broken_tensile: u64,
    pub bonds_broken_shear: u64,
    /// Liquid-volume check: toroidal bridge volumes at t_create over the pore volume.
    pub saturation_recovered: f64,
    pub saturation_input: f64,
    pub f_pk: f64,
    pub mean_filling_angle_deg: f64,
    pub rupture_gap_ratio: f64,
    pub mean_bond_radius_over_dp: f64,
    /// Inertial number of the crush at the peak, `(v/H) d sqrt(rho/sigma_c)`.
    pub inertial_number: f64,
    pub steps: u64,
    pub time_step_s: f64,
    pub wall_time_s: f64,
    pub settled: bool,
    /// Spheres removed at the rim before pre-compression.
    pub struck_off: usize,
    pub extrapolated: bool,
    pub phase_wall_time_s: PhaseTimes,
    #[serde(skip)]
    pub curve: Vec<CurvePoint>,
}

#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct PhaseTimes {
    pub fill_and_settle: f64,
    pub precompression: f64,
    pub bonds: f64,
    pub crush: f64,
}

fn materials(c: &Config) -> Vec<Material> {
    let p = &c.particles;
    let w = &c.walls;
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

/// The contact model of a configuration.
pub fn contact_model(c: &Config) -> ContactModel {
    match c.numerics.contact_model.as_str() {
        "yade-linear" => ContactModel::yade_linear(c.bond.yade_ks_over_kn),
        _ => ContactModel::hertz_mindlin(),
    }
}

/// Number of spheres of the test (explicit, or from the solid fraction).
pub fn particle_count(c: &Config) -> usize {
    if c.particles.count > 0 {
        return c.particles.count;
    }
    let r = 0.5 * c.test.cylinder_diameter_m;
    let v = std::f64::consts::PI * r * r * c.test.cylinder_height_m;
    let vp = std::f64::consts::PI / 6.0 * c.particles.diameter_m.powi(3);
    (c.test.fill_solid_fraction * v / vp).round().max(1.0) as usize
}

fn area(c: &Config) -> f64 {
    std::f64::consts::PI * (0.5 * c.test.cylinder_diameter_m).powi(2)
}

fn mean_speed(w: &World) -> f64 {
    let p = &w.particles;
    if p.is_empty() {
        return 0.0;
    }
    p.vel.iter().map(|v| v.norm()).sum::<f64>() / p.len() as f64
}

/// How the steps of the test run: time step `dt`, local damping `damping`,
/// the numerics of the configuration, the parallelism for this world.
fn step_params(c: &Config, world: &World, dt: f64, damping: f64) -> StepParams {
    StepParams {
        dt,
        gravity: STANDARD_GRAVITY,
        local_damping: damping,
        sort_every: c.numerics.sort_every_steps,
        track_orientation: c.numerics.track_orientation,
        par: Par::auto(world.particles.len(), c.numerics.parallel_min_particles),
    }
}

fn plate_z(w: &World, rig: &Rig) -> f64 {
    w.walls[rig.plate].plane_point().map(|p| p.z).unwrap_or(0.0)
}

/// Fill, settle and pre-compress: the state at `t_create`.
pub fn prepare_packing(c: &Config, obs: &mut dyn Observer) -> Result<Checkpoint, ConfigError> {
    let n = particle_count(c);
    let rc = 0.5 * c.test.cylinder_diameter_m;
    let d = c.particles.diameter_m;
    let fill = fill_cylinder(n, d, c.particles.size_spread, rc, c.test.seed);
    let mut world = World::new(materials(c), contact_model(c), c.numerics.skin_over_dp * d);
    for (x, r) in fill.centres.iter().zip(&fill.radii) {
        world.add_sphere(*x, *r, 0);
    }
    let top = fill.height.max(c.test.cylinder_height_m) + d;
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
    let target = c.test.precompression_pa * area(c);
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
    let dt = if c.numerics.time_step_s > 0.0 {
        c.numerics.time_step_s
    } else {
        timestep::critical(
            &world,
            c.numerics.time_step_safety,
            c.numerics.spring_time_step_safety,
        )
    };
    let mut params = step_params(c, &world, dt, c.numerics.local_damping_settle);
    let mut ws = StepWorkspace::new();

    // Settle under gravity.
    let budget = (2.0 / dt) as u64;
    obs.phase("settle", budget);
    let min_steps = (0.05 / dt) as u64;
    let mut settled = false;
    for k in 0..budget {
        step(&mut world, &params, &mut ws);
        if k % 200 == 0 {
            let v = mean_speed(&world);
            obs.progress(k, &format!("mean speed {v:.2e} m/s"));
            if k > min_steps && v < c.test.rest_speed_m_s {
                settled = true;
                break;
            }
        }
    }
    obs.snapshot("settled", &world);
    // Strike off at the mould's rim, as in the laboratory: spheres that
    // stand out above the cylinder height are removed.
    let rim = c.test.cylinder_height_m;
    let struck_off = world.remove_particles(|x, r| x.z + r > rim);
    params.par = Par::auto(world.particles.len(), c.numerics.parallel_min_particles);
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
        step(&mut world, &params, &mut ws);
        let load = world.walls[plate].normal_load();
        let ok = (load - target).abs() <= c.test.servo_tolerance * target;
        held = if ok { held + 1 } else { 0 };
        if k % 200 == 0 {
            let v = mean_speed(&world);
            obs.progress(
                k,
                &format!("plate load {load:.2} N of {target:.2} N, mean speed {v:.2e} m/s"),
            );
            if held >= hold_steps && v < c.test.rest_speed_m_s {
                break;
            }
        }
    }
    let height = plate_z(&world, &rig);
    let porosity = 1.0 - world.particles.volume() / (area(c) * height);
    obs.snapshot("precompressed", &world);
    let cp = Checkpoint {
        config: c.clone(),
        steps_before: world.steps,
        time_step_s: params.dt,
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

/// What bond creation found.
pub struct BondSummary {
    pub bonds: Vec<Bond>,
    pub sizer: BondSizer,
    pub liquid_volume_m3: f64,
}

/// The kernel's bond sizer for a configuration and a porosity.
pub fn bond_sizer(c: &Config, porosity: f64) -> Result<BondSizer, ConfigError> {
    let b = &c.bond;
    let eps = if c.moisture.porosity > 0.0 {
        c.moisture.porosity
    } else {
        porosity
    };
    let solubility = if b.temperature_c >= 0.0 {
        hygrobond_kernel::bond::solubility(b.temperature_c)
            .map_err(|e| ConfigError(format!("bond.temperature_c: {e}")))?
    } else {
        b.solubility
    };
    let inputs = BondInputs {
        saturation: c.moisture.saturation,
        porosity: eps,
        contact_angle_rad: c.moisture.contact_angle_deg.to_radians(),
        storage_time_h: b.storage_time_h,
        t63_h: b.t63_h,
        solubility,
        method: if b.filling_angle_method == "exact" {
            FillingAngleMethod::ExactToroidal
        } else {
            FillingAngleMethod::Cubic
        },
    };
    let validity = if b.validity == "permissive" {
        Validity::Permissive
    } else {
        Validity::Strict
    };
    BondSizer::new(inputs, validity).map_err(|e| {
        let key = match e.parameter {
            "saturation" => "moisture.saturation".to_string(),
            "porosity" => {
                format!("porosity (measured {eps:.4}; set moisture.porosity to override)")
            }
            "contact_angle_rad" => "moisture.contact_angle_deg".to_string(),
            "storage_time_h" => "bond.storage_time_h".to_string(),
            "t63_h" => "bond.t63_h".to_string(),
            "solubility" => "bond.solubility".to_string(),
            other => format!(
                "{other} (derived from moisture.saturation = {} and porosity {eps:.4})",
                c.moisture.saturation
            ),
        };
        ConfigError(format!(
            "{key}: {e} (set bond.validity = \"permissive\" to extrapolate)"
        ))
    })
}

/// Create the bonds of the packing at `t_create`: every pair with a surface
/// gap up to `a_max` gets the bond the kernel sizes from its own gap;
/// pairs past the rupture distance get none.
pub fn create_bonds(c: &Config, world: &World, porosity: f64) -> Result<BondSummary, ConfigError> {
    let sizer = bond_sizer(c, porosity)?;
    let p = &world.particles;
    let d_max = p.radius.iter().cloned().fold(0.0, f64::max) * 2.0;
    let pairs = pairs_within(&p.pos, &p.radius, c.bond.range_over_dp * d_max);
    let e = c.particles.youngs_modulus_pa;
    let mut bonds = Vec::new();
    let mut liquid = 0.0;
    for pair in &pairs {
        let (i, j) = (pair.i as usize, pair.j as usize);
        let (ri, rj) = (p.radius[i], p.radius[j]);
        let gap = (p.pos[j] - p.pos[i]).norm() - ri - rj;
        // Equal spheres: dp; unequal: the diameter of the harmonic-mean sphere.
        let dp = 4.0 * ri * rj / (ri + rj);
        if gap > c.bond.range_over_dp * dp {
            continue;
        }
        let Some(pb) = sizer
            .pair(gap / dp)
            .map_err(|e| ConfigError(format!("bond sizing at gap {:.3e} dp: {e}", gap / dp)))?
        else {
            continue;
        };
        let radius = pb.bond_radius_over_dp * dp;
        if radius <= 0.0 {
            continue; // t_storage = 0: no solid yet
        }
        let kn = if c.bond.kn_per_area_n_m3 > 0.0 {
            c.bond.kn_per_area_n_m3
        } else {
            e / (ri + rj)
        };
        let kt = if c.bond.kt_per_area_n_m3 > 0.0 {
            c.bond.kt_per_area_n_m3
        } else {
            e / (2.0 * radius)
        };
        let volume = pb.liquid_volume_over_dp3 * dp.powi(3);
        liquid += volume;
        bonds.push(Bond::new(pair.i, pair.j, radius, gap, volume, kn, kt));
    }
    Ok(BondSummary {
        bonds,
        sizer,
        liquid_volume_m3: liquid,
    })
}

fn bond_law(c: &Config) -> BondLaw {
    let b = &c.bond;
    if b.model == "yade-cohesive" {
        BondLaw::YadeCohesive {
            sigma_max: b.sigma_max_pa,
            tau_max: b.tau_max_pa,
            ks_over_kn: b.yade_ks_over_kn,
        }
    } else {
        BondLaw::Parallel {
            sigma_max: b.sigma_max_pa,
            tau_max: b.tau_max_pa,
        }
    }
}

/// Bonds, unloading, mould removal and crushing, from a checkpoint.
pub fn crush_from(
    c: &Config,
    cp: Checkpoint,
    obs: &mut dyn Observer,
    started: Instant,
) -> Result<UctResult, ConfigError> {
    let mut times = PhaseTimes {
        fill_and_settle: cp.wall_time_s[0],
        precompression: cp.wall_time_s[1],
        ..Default::default()
    };
    let rig = cp.rig;
    let cp_settled = cp.settled;
    let struck_off = cp.struck_off;
    let cp_dt = cp.time_step_s;
    let mut world = cp.world;
    // A checkpoint continued with another contact model: its histories
    // mean something else, so every contact starts afresh.
    world.set_contact_model(contact_model(c));
    let t_bonds = Instant::now();
    let summary = create_bonds(c, &world, cp.porosity)?;
    let pore_volume = cp.porosity * area(c) * cp.sample_height_m;
    let n_bonds = summary.bonds.len();
    let mean_rb = summary.bonds.iter().map(|b| b.radius).sum::<f64>() / n_bonds.max(1) as f64;
    let law = bond_law(c);
    let mut bonds = summary.bonds;
    if law.replaces_contact() {
        // YADE-comparable law: an overlapping pair keeps its contact force
        // (u_np = 0, as YADE's Ip2 makes it), a gap bond starts force-free
        // (u_np = its initial u_n); docs/yade-packing-comparison.md.
        bonds.iter_mut().for_each(|b| b.unp = b.unp.min(0.0));
    }
    world.set_bonds(bonds, law);
    let dt = if c.numerics.time_step_s > 0.0 {
        c.numerics.time_step_s
    } else {
        cp_dt.min(timestep::critical(
            &world,
            c.numerics.time_step_safety,
            c.numerics.spring_time_step_safety,
        ))
    };
    // How to run, not what: from the configuration of this run.
    let params = step_params(c, &world, dt, c.numerics.local_damping_crush);
    let mut ws = StepWorkspace::new();
    obs.snapshot("bonded", &world);
    times.bonds = t_bonds.elapsed().as_secs_f64();

    // Unload: lift the plate until it is free; then remove the mould.
    let t_crush = Instant::now();
    let v = c.test.plate_speed_m_s;
    world.walls[rig.plate].motion = WallMotion::Velocity {
        velocity: Vec3::new(0.0, 0.0, v),
    };
    world.walls[rig.plate].velocity = Vec3::new(0.0, 0.0, v);
    let budget = (0.5 * cp.sample_height_m / v / dt) as u64 + 10;
    obs.phase("unload", budget);
    for k in 0..budget {
        step(&mut world, &params, &mut ws);
        if world.walls[rig.plate].normal_load() == 0.0 && world.walls[rig.plate].stiffness == 0.0 {
            break;
        }
        if k % 500 == 0 {
            obs.progress(k, "lifting the plate");
        }
    }
    world.walls[rig.cylinder].active = false;

    // Crush at constant speed.
    world.walls[rig.plate].motion = WallMotion::Velocity {
        velocity: Vec3::new(0.0, 0.0, -v),
    };
    world.walls[rig.plate].velocity = Vec3::new(0.0, 0.0, -v);
    let z0 = plate_z(&world, &rig);
    let height = cp.sample_height_m;
    let budget = ((c.test.max_strain * height + (z0 - height).max(0.0)) / v / dt) as u64 + 1;
    obs.phase("crush", budget);
    let a = area(c);
    let mut curve = Vec::new();
    let (mut peak, mut peak_disp) = (0.0f64, 0.0f64);
    let mut peak_world_saved = false;
    for k in 0..budget {
        step(&mut world, &params, &mut ws);
        let disp = z0 - plate_z(&world, &rig);
        let force = world.walls[rig.plate].normal_load();
        if force > peak {
            peak = force;
            peak_disp = disp;
            peak_world_saved = false;
        }
        if k % c.output.record_every_steps == 0 {
            let intact = world.bonds().iter().filter(|b| b.state.is_intact()).count() as u64;
            curve.push(CurvePoint {
                step: world.steps,
                time_s: world.time,
                plate_displacement_m: disp,
                plate_force_n: force,
                stress_pa: force / a,
                bonds_intact: intact,
                bonds_broken_tensile: world.bond_counts.broken_tensile,
                bonds_broken_shear: world.bond_counts.broken_shear,
                kinetic_energy_j: world.particles.kinetic_energy(),
            });
            obs.progress(
                k,
                &format!("stress {:.0} Pa, peak {:.0} Pa", force / a, peak / a),
            );
            // Past the peak: stop once the force has fallen far enough.
            if peak > 0.0 && !peak_world_saved && force < 0.9 * peak {
                obs.snapshot("peak", &world);
                peak_world_saved = true;
            }
            if peak > 0.0
                && force < c.test.stop_below_peak_fraction * peak
                && disp > peak_disp + 0.01 * height
            {
                break;
            }
        }
    }
    obs.snapshot("end", &world);
    times.crush = t_crush.elapsed().as_secs_f64();
    let strength = peak / a;
    let d = c.particles.diameter_m;
    let inertial = if strength > 0.0 {
        v / height * d * (c.particles.density_kg_m3 / strength).sqrt()
    } else {
        f64::INFINITY
    };
    Ok(UctResult {
        compressive_strength_pa: strength,
        peak_force_n: peak,
        displacement_at_peak_m: peak_disp,
        porosity: cp.porosity,
        sample_height_m: height,
        particles: world.particles.len(),
        bonds_created: n_bonds as u64,
        bonds_broken_tensile: world.bond_counts.broken_tensile,
        bonds_broken_shear: world.bond_counts.broken_shear,
        saturation_recovered: summary.liquid_volume_m3 / pore_volume,
        saturation_input: c.moisture.saturation,
        f_pk: summary.sizer.f_pk,
        mean_filling_angle_deg: summary.sizer.mean_filling_angle_rad.to_degrees(),
        rupture_gap_ratio: summary.sizer.rupture_gap_ratio,
        mean_bond_radius_over_dp: mean_rb / d,
        inertial_number: inertial,
        steps: world.steps,
        time_step_s: dt,
        wall_time_s: started.elapsed().as_secs_f64(),
        settled: cp_settled,
        struck_off,
        extrapolated: summary.sizer.extrapolated,
        phase_wall_time_s: times,
        curve,
    })
}

/// The whole test from a configuration.
pub fn run(c: &Config, obs: &mut dyn Observer) -> Result<UctResult, ConfigError> {
    let started = Instant::now();
    let cp = prepare_packing(c, obs)?;
    crush_from(c, cp, obs, started)
}
