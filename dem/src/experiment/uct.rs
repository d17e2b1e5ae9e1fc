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

pub use super::checkpoint::{particle_count, prepare_packing, Checkpoint, Rig};
pub use crate::bonding::{create_bonds, BondSummary};

use super::preflight;
use crate::config::{BondModel, Config, PackingConfig, RunConfig, RunNumerics};
use crate::error::DemError;
use crate::law::BondLaw;
use crate::math::Vec3;
use crate::state::WallMotion;
use crate::step::{
    blowup, step, timestep, Par, StepParams, StepWorkspace, World, STANDARD_GRAVITY,
};
use serde::Serialize;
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
    /// True to stop at the next step (e.g. after SIGINT): each phase's loop
    /// asks before every step and ends early; the result then holds what
    /// was done. The observer that said stop knows the run is incomplete.
    fn stop(&self) -> bool {
        false
    }
}

/// An observer that does nothing.
pub struct Silent;
impl Observer for Silent {}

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

/// Why the crush stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopReason {
    /// The stopping rule: the force fell below
    /// `test.stop_below_peak_fraction` of its peak, 1 % of the height past
    /// it. The peak is a peak: the strength is reported.
    PeakDetected,
    /// The plate reached `test.max_strain` before the force fell: no peak
    /// was detected, the largest force is not a strength.
    MaxStrain,
}

/// Results of one compression test.
#[derive(Debug, Clone, Serialize)]
pub struct UctResult {
    /// True only if the stopping rule detected a peak (`stop`): only then
    /// is `compressive_strength_pa` the sample's strength; otherwise it is
    /// the largest stress seen, and [`UctResult::strength`] refuses it.
    pub peak: bool,
    pub stop: StopReason,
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

impl UctResult {
    /// The compressive strength (Pa), if the stopping rule detected a
    /// peak; otherwise an error that says why there is none.
    pub fn strength(&self) -> Result<f64, DemError> {
        if self.peak {
            return Ok(self.compressive_strength_pa);
        }
        Err(DemError::NoPeak {
            message: format!(
                "no strength: the force never peaked (the stopping rule did not fire before \
                 test.max_strain; largest stress {} Pa at {} m of plate travel, {} spheres, \
                 {} bonds){}",
                crate::error::Num(self.compressive_strength_pa),
                crate::error::Num(self.displacement_at_peak_m),
                self.particles,
                self.bonds_created,
                if self.particles < 10 || self.bonds_created == 0 {
                    ": too few spheres or bonds to form a sample that fails"
                } else {
                    "; raise test.max_strain or lower test.stop_below_peak_fraction"
                }
            ),
        })
    }
}

/// The kinetic-energy check of the unloading and the crush, every
/// [`blowup::SPEED_CHECK_EVERY`] steps (read-only): a kinetic energy
/// that is not finite, or that grew by more than [`KE_GROWTH`] over the
/// last [`KE_WINDOWS`] checks (from at least [`KE_FLOOR`] of the
/// sample's potential energy `m g H`), is the exponential growth of an unstable
/// integration (a bond or contact spring stepped above its bound grows by
/// a factor of 4 or more per step); a plate at constant speed loads the
/// sample gradually (measured: at most 5.6e2 in the small and 3.9e2 in the
/// default run, 1.9e5 at 1.5e-5 s on the small one; docs/reliability.md).
struct EnergyWatch {
    recent: [f64; KE_WINDOWS],
    seen: usize,
    floor: f64,
}

/// Growth of the kinetic energy that is a blow-up.
pub const KE_GROWTH: f64 = 1e4;
/// Checks over which the growth is measured.
pub const KE_WINDOWS: usize = 4;
/// Kinetic energy below this fraction of `m g H` is a resting packing's.
pub const KE_FLOOR: f64 = 1e-6;

impl EnergyWatch {
    fn new(world: &World, height: f64) -> Self {
        let m: f64 = world.particles.mass.iter().sum();
        Self {
            recent: [f64::INFINITY; KE_WINDOWS],
            seen: 0,
            floor: KE_FLOOR * m * STANDARD_GRAVITY.norm() * height,
        }
    }

    /// Look at the world after step `k` of a phase; an error if it blew up.
    fn check(
        &mut self,
        world: &World,
        k: u64,
        phase: &'static str,
        dt: f64,
    ) -> Result<(), DemError> {
        if k % blowup::SPEED_CHECK_EVERY != 0 {
            return Ok(());
        }
        let ke = world.particles.kinetic_energy();
        // The lowest recent energy, but not below the floor: growth out of
        // a resting packing's noise is the plate starting to load it.
        let low = self
            .recent
            .iter()
            .cloned()
            .fold(f64::INFINITY, f64::min)
            .max(self.floor);
        let grew = ke > KE_GROWTH * low;
        if !ke.is_finite() || grew {
            return Err(DemError::BlowUp {
                phase,
                message: format!(
                    "the simulation blew up during {phase}: the kinetic energy grew from {:.3e} J \
                     to {:.3e} J within {} steps at step {}; the likely cause is a time step \
                     ({} s) above the stability bound (numerics.time_step_s, \
                     numerics.allow_unstable_time_step)",
                    low,
                    ke,
                    KE_WINDOWS as u64 * blowup::SPEED_CHECK_EVERY,
                    world.steps,
                    crate::error::Num(dt)
                ),
            });
        }
        self.recent[self.seen % KE_WINDOWS] = ke;
        self.seen += 1;
        Ok(())
    }
}

/// The error of a world whose step found a blow-up, in `phase`.
fn blown_up(world: &World, phase: &'static str, dt: f64) -> Result<(), DemError> {
    match world.fault() {
        None => Ok(()),
        Some(b) => Err(DemError::BlowUp {
            phase,
            message: format!(
                "the simulation blew up during {phase}: {b}; the likely cause is a time step \
                 ({} s) above the stability bound (numerics.time_step_s, \
                 numerics.allow_unstable_time_step)",
                crate::error::Num(dt)
            ),
        }),
    }
}

#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct PhaseTimes {
    pub fill_and_settle: f64,
    pub precompression: f64,
    pub bonds: f64,
    pub crush: f64,
}

/// The cross-section of the sample (m^2).
pub(super) fn area(c: &PackingConfig) -> f64 {
    std::f64::consts::PI * (0.5 * c.test.cylinder_diameter_m).powi(2)
}

pub(super) fn mean_speed(w: &World) -> f64 {
    let p = &w.particles;
    if p.is_empty() {
        return 0.0;
    }
    p.vel.iter().map(|v| v.norm()).sum::<f64>() / p.len() as f64
}

/// How the steps of the test run: time step `dt`, local damping `damping`,
/// the curve-sort interval of the packing, the run's numerics and the
/// parallelism for this world (call inside the thread pool).
pub(super) fn step_params(
    sort_every: u64,
    n: &RunNumerics,
    world: &World,
    dt: f64,
    damping: f64,
) -> StepParams {
    StepParams {
        dt,
        gravity: STANDARD_GRAVITY,
        local_damping: damping,
        sort_every,
        track_orientation: n.track_orientation,
        par: Par::auto(world.particles.len(), n.parallel_min_particles),
    }
}

pub(super) fn plate_z(w: &World, rig: &Rig) -> f64 {
    w.walls[rig.plate].plane_point().map(|p| p.z).unwrap_or(0.0)
}

/// The bond law of a run.
pub fn bond_law(run: &RunConfig) -> BondLaw {
    let b = &run.bond;
    match b.model {
        BondModel::YadeCohesive => BondLaw::YadeCohesive {
            sigma_max: b.sigma_max_pa,
            tau_max: b.tau_max_pa,
            ks_over_kn: b.yade_ks_over_kn,
        },
        BondModel::Parallel => BondLaw::Parallel {
            sigma_max: b.sigma_max_pa,
            tau_max: b.tau_max_pa,
        },
    }
}

/// Bonds, unloading, mould removal and crushing, from a checkpoint: what
/// made the packing comes from the checkpoint, what the run does from `run`.
pub fn crush_from(
    run: &RunConfig,
    cp: Checkpoint,
    obs: &mut dyn Observer,
    started: Instant,
) -> Result<UctResult, DemError> {
    let c = &Config {
        packing: cp.packing,
        run: run.clone(),
    };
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
    blown_up(&world, "fill, settling or pre-compression", cp_dt)?;
    // A checkpoint continued with another contact model: its histories
    // mean something else, so every contact starts afresh.
    world.set_contact_model(run.contact_model());
    let t_bonds = Instant::now();
    let summary = create_bonds(c, &world, cp.porosity)?;
    let pore_volume = cp.porosity * area(&c.packing) * cp.sample_height_m;
    let n_bonds = summary.bonds.len();
    let mean_rb = summary.bonds.iter().map(|b| b.radius).sum::<f64>() / n_bonds.max(1) as f64;
    let law = bond_law(run);
    let mut bonds = summary.bonds;
    if law.replaces_contact() {
        // YADE-comparable law: an overlapping pair keeps its contact force
        // (u_np = 0, as YADE's Ip2 makes it), a gap bond starts force-free
        // (u_np = its initial u_n); docs/yade-packing-comparison.md.
        bonds.iter_mut().for_each(|b| b.unp = b.unp.min(0.0));
    }
    world.set_bonds(bonds, law);
    let n = &run.numerics;
    let dt = if n.time_step_s > 0.0 {
        n.time_step_s
    } else {
        cp_dt.min(timestep::critical(
            &world,
            n.time_step_safety,
            n.spring_time_step_safety,
        ))
    };
    // The bonds' share of the stability bound, and the step budgets with
    // the packing's height and this time step.
    if n.time_step_s > 0.0 {
        preflight::check_time_step(
            run,
            timestep::critical_bound(&world, n.time_step_safety, n.spring_time_step_safety),
            "of the contacts and bonds",
        )?;
    }
    let v = run.crush.plate_speed_m_s;
    let z0_before = plate_z(&world, &rig);
    let keys = "test.plate_speed_m_s or numerics.time_step_s";
    let unload_steps = preflight::unload_steps(cp.sample_height_m, v, dt);
    preflight::check_budget("unload", unload_steps + 10.0, dt, keys)?;
    // The crush starts where the unloading leaves the plate: at most half
    // the height higher.
    let gap = (z0_before - cp.sample_height_m).max(0.0) + 0.5 * cp.sample_height_m;
    let crush_steps = preflight::crush_steps(run, cp.sample_height_m, gap, dt);
    preflight::check_budget("crush", crush_steps + 1.0, dt, keys)?;
    // How to run, not what: from the configuration of this run.
    let params = step_params(
        c.packing.numerics.sort_every_steps,
        n,
        &world,
        dt,
        n.local_damping_crush,
    );
    let mut ws = StepWorkspace::new();
    obs.snapshot("bonded", &world);
    times.bonds = t_bonds.elapsed().as_secs_f64();

    // Unload: lift the plate until it is free; then remove the mould.
    let t_crush = Instant::now();
    world.walls[rig.plate].motion = WallMotion::Velocity {
        velocity: Vec3::new(0.0, 0.0, v),
    };
    world.walls[rig.plate].velocity = Vec3::new(0.0, 0.0, v);
    let budget = preflight::budget(unload_steps, 10);
    obs.phase("unload", budget);
    let mut watch = EnergyWatch::new(&world, cp.sample_height_m);
    for k in 0..budget {
        if obs.stop() {
            break;
        }
        step(&mut world, &params, &mut ws);
        if world.fault().is_some() {
            break;
        }
        watch.check(&world, k, "the unloading", dt)?;
        if world.walls[rig.plate].normal_load() == 0.0 && world.walls[rig.plate].stiffness == 0.0 {
            break;
        }
        if k % 500 == 0 {
            obs.progress(k, "lifting the plate");
        }
    }
    blown_up(&world, "the unloading", dt)?;
    world.walls[rig.cylinder].active = false;

    // Crush at constant speed.
    world.walls[rig.plate].motion = WallMotion::Velocity {
        velocity: Vec3::new(0.0, 0.0, -v),
    };
    world.walls[rig.plate].velocity = Vec3::new(0.0, 0.0, -v);
    let z0 = plate_z(&world, &rig);
    let height = cp.sample_height_m;
    let budget = preflight::budget(
        preflight::crush_steps(run, height, (z0 - height).max(0.0), dt),
        1,
    );
    obs.phase("crush", budget);
    let a = area(&c.packing);
    let mut curve = Vec::new();
    let (mut peak, mut peak_disp) = (0.0f64, 0.0f64);
    let mut peak_world_saved = false;
    let mut stop = StopReason::MaxStrain;
    for k in 0..budget {
        if obs.stop() {
            break;
        }
        step(&mut world, &params, &mut ws);
        if world.fault().is_some() {
            break;
        }
        watch.check(&world, k, "the crush", dt)?;
        let disp = z0 - plate_z(&world, &rig);
        let force = world.walls[rig.plate].normal_load();
        if force > peak {
            peak = force;
            peak_disp = disp;
            peak_world_saved = false;
        }
        if k % run.output.record_every_steps == 0 {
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
                && force < run.crush.stop_below_peak_fraction * peak
                && disp > peak_disp + 0.01 * height
            {
                stop = StopReason::PeakDetected;
                break;
            }
        }
    }
    blown_up(&world, "the crush", dt)?;
    obs.snapshot("end", &world);
    times.crush = t_crush.elapsed().as_secs_f64();
    let strength = peak / a;
    let d = c.packing.particles.nominal_diameter_m();
    let inertial = if strength > 0.0 {
        v / height * d * (c.packing.particles.density_kg_m3 / strength).sqrt()
    } else {
        f64::INFINITY
    };
    Ok(UctResult {
        peak: stop == StopReason::PeakDetected,
        stop,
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
        saturation_input: run.moisture.saturation,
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
pub fn run(c: &Config, obs: &mut dyn Observer) -> Result<UctResult, DemError> {
    let started = Instant::now();
    preflight::check(c)?;
    let cp = prepare_packing(c, obs)?;
    crush_from(&c.run, cp, obs, started)
}
