//! Discharge: the slide opens, the bulk flows out of the outlet, bonds
//! break as it moves. Particles whose centre falls `silo.sink_below_outlet_m`
//! below the outlet plane have left: they are removed (with their bonds)
//! and counted, every `silo.record_every_s`. The run ends when the silo is
//! empty, when no particle has left for `silo.flow_stop_time_s`, or at
//! `silo.discharge_time_s`.
//!
//! When the flow stops with spheres left, what stopped it is named by
//! where they rest: an **arch** if spheres rest over the opening (centre
//! within half the outlet radius of the axis, above the outlet plane; the
//! arch height is the lowest underside `z - r` among them); else a
//! **rathole** if the residual bulk stands higher than a cohesionless
//! heap could (above a 45-degree slope from the outlet's edge to the wall,
//! or the hopper's top, plus one diameter); else the silo has **drained**
//! (the stagnant heap of a flat bottom).

use super::fill::{blown_up, mean_speed, params};
use super::geometry::{self, Geometry};
use super::measure::ProfileRow;
use super::{SiloCheckpoint, SiloObserver};
use crate::config::silo::SiloConfig;
use crate::error::DemError;
use crate::step::{step, StepWorkspace, World};
use serde::Serialize;
use std::time::Instant;

/// One row of the discharge curve (CSV columns, stable).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DischargePoint {
    /// Time since the slide opened (s).
    pub time_s: f64,
    pub discharged_mass_kg: f64,
    pub discharged_particles: usize,
    pub residual_particles: usize,
    pub bonds_intact: u64,
    pub bonds_broken_tensile: u64,
    pub bonds_broken_shear: u64,
    /// Bonds that left with a discharged sphere (intact or not).
    pub bonds_removed_with_particles: u64,
    pub mean_speed_m_s: f64,
}

/// Why the discharge ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum StopReason {
    Empty,
    Drained,
    Arch,
    Rathole,
    TimeLimit,
    Interrupted,
}

/// Wall time of each phase (s).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize)]
pub struct PhaseTimes {
    pub fill: f64,
    pub storage: f64,
    pub discharge: f64,
}

/// The silo's result (`--json`, `result.json`).
#[derive(Debug, Clone, Serialize)]
pub struct SiloResult {
    pub particles: usize,
    pub particle_diameter_m: f64,
    pub bulk_density_kg_m3: f64,
    pub bulk_density_filled_kg_m3: f64,
    pub porosity: f64,
    pub fill_height_m: f64,
    pub silo_diameter_m: f64,
    pub outlet_diameter_m: f64,
    pub hopper_half_angle_deg: f64,
    pub youngs_modulus_pa: f64,
    pub wall_friction: f64,
    /// Mean `sigma_rr / sigma_zz` over the middle of the fill at the end of filling.
    pub lateral_pressure_ratio: Option<f64>,
    pub lateral_pressure_ratio_stored: Option<f64>,
    /// The wall friction mobilised over the middle of the fill at the end of
    /// filling: upward wall shear over wall normal stress.
    pub wall_friction_mobilised: Option<f64>,
    pub wall_friction_mobilised_stored: Option<f64>,
    pub bonds_enabled: bool,
    pub bonds_created: u64,
    pub mean_bond_radius_over_dp: f64,
    pub bonds_intact: u64,
    pub bonds_broken_tensile: u64,
    pub bonds_broken_shear: u64,
    pub bonds_removed_with_particles: u64,
    pub filled_mass_kg: f64,
    pub discharged_mass_kg: f64,
    pub residual_mass_kg: f64,
    pub discharged_particles: usize,
    pub residual_particles: usize,
    /// Slope of a least-squares line through the discharge curve between
    /// 20 % and 80 % of the discharged mass (kg/s); null with fewer than 3 rows.
    pub mean_flow_rate_kg_s: Option<f64>,
    pub flow_stopped: bool,
    pub stop_reason: StopReason,
    pub arch_height_m: Option<f64>,
    pub discharge_time_s: f64,
    pub time_step_s: f64,
    pub steps: u64,
    pub discharge_particle_steps_per_s: f64,
    pub wall_time_s: f64,
    pub phase_wall_time_s: PhaseTimes,
    pub filled_settled: bool,
    #[serde(skip)]
    pub curve: Vec<DischargePoint>,
    #[serde(skip)]
    pub profile_filled: Vec<ProfileRow>,
    #[serde(skip)]
    pub profile_stored: Vec<ProfileRow>,
}

/// The mean flow rate of the steady part: a least-squares line through
/// the rows between 20 % and 80 % of the final discharged mass.
pub fn steady_rate(curve: &[DischargePoint]) -> Option<f64> {
    let total = curve.last()?.discharged_mass_kg;
    let rows: Vec<(f64, f64)> = curve
        .iter()
        .filter(|r| r.discharged_mass_kg >= 0.2 * total && r.discharged_mass_kg <= 0.8 * total)
        .map(|r| (r.time_s, r.discharged_mass_kg))
        .collect();
    if total <= 0.0 || rows.len() < 3 {
        return None;
    }
    let n = rows.len() as f64;
    let (mt, mm) = rows
        .iter()
        .fold((0.0, 0.0), |a, r| (a.0 + r.0 / n, a.1 + r.1 / n));
    let (sxy, sxx) = rows.iter().fold((0.0, 0.0), |a, r| {
        (a.0 + (r.0 - mt) * (r.1 - mm), a.1 + (r.0 - mt).powi(2))
    });
    (sxx > 0.0).then(|| sxy / sxx)
}

/// What the spheres left after the flow stopped say (see the module doc).
pub fn classify(world: &World, g: &Geometry) -> (StopReason, Option<f64>) {
    let p = &world.particles;
    if p.is_empty() {
        return (StopReason::Empty, None);
    }
    let r_axis = 0.5 * g.outlet_radius;
    let arch = p
        .pos
        .iter()
        .zip(&p.radius)
        .filter(|(x, _)| x.z > 0.0 && x.x * x.x + x.y * x.y < r_axis * r_axis)
        .map(|(x, r)| x.z - r)
        .fold(f64::INFINITY, f64::min);
    if arch.is_finite() {
        return (StopReason::Arch, Some(arch.max(0.0)));
    }
    let d = 2.0 * p.radius.iter().cloned().fold(0.0, f64::max);
    let heap = g.hopper_height.max(g.radius - g.outlet_radius) + d;
    let top = p
        .pos
        .iter()
        .zip(&p.radius)
        .map(|(x, r)| x.z + r)
        .fold(f64::NEG_INFINITY, f64::max);
    if top > heap {
        (StopReason::Rathole, None)
    } else {
        (StopReason::Drained, None)
    }
}

fn row(world: &World, t: f64, mass: f64, out: usize, removed_bonds: u64) -> DischargePoint {
    DischargePoint {
        time_s: t,
        discharged_mass_kg: mass,
        discharged_particles: out,
        residual_particles: world.particles.len(),
        bonds_intact: world.bonds().iter().filter(|b| b.state.is_intact()).count() as u64,
        bonds_broken_tensile: world.bond_counts.broken_tensile,
        bonds_broken_shear: world.bond_counts.broken_shear,
        bonds_removed_with_particles: removed_bonds,
        mean_speed_m_s: mean_speed(world),
    }
}

/// Discharge from the checkpoint `stored`.
pub fn run(
    c: &SiloConfig,
    cp: SiloCheckpoint,
    obs: &mut dyn SiloObserver,
    started: Instant,
) -> Result<SiloResult, DemError> {
    let t0 = Instant::now();
    let s = &c.silo;
    let g = cp.geometry;
    let storage = cp
        .storage
        .clone()
        .ok_or_else(|| DemError::config("", "discharge needs a stored checkpoint"))?;
    let dt = cp.time_step_s;
    let mut world = cp.world;
    blown_up(&world, "storage", dt)?;
    world.set_contact_model(c.base.run.contact_model());
    geometry::open_slide(&mut world, &cp.walls);
    let n = &c.base.run.numerics;
    let mut p = params(c, &world, dt, 0.0);
    let mut ws = StepWorkspace::new();
    let budget = (s.discharge_time_s / dt).ceil() as u64;
    let record = ((s.record_every_s / dt).round() as u64).max(1);
    let vtk = if s.vtk_every_s > 0.0 {
        ((s.vtk_every_s / dt).round() as u64).max(1)
    } else {
        0
    };
    let t_open = world.time;
    let filled = world.particles.len();
    let filled_mass: f64 = world.particles.mass.iter().sum();
    let (mut out, mut mass_out, mut bonds_out) = (0usize, 0.0f64, 0u64);
    let mut last_exit = 0.0f64;
    let mut curve = vec![row(&world, 0.0, 0.0, 0, 0)];
    let mut reason = StopReason::TimeLimit;
    let mut particle_steps = 0.0f64;
    let mut snapshots = 0u32;
    obs.phase("discharge", budget);
    let sink = -s.sink_below_outlet_m;
    for k in 1..=budget {
        if obs.stop() {
            reason = StopReason::Interrupted;
            break;
        }
        particle_steps += world.particles.len() as f64;
        step(&mut world, &p, &mut ws);
        if world.fault().is_some() {
            break;
        }
        let t = world.time - t_open;
        if vtk > 0 && k % vtk == 0 {
            snapshots += 1;
            obs.snapshot(&format!("discharge_{snapshots:04}"), &world);
        }
        if k % record != 0 && k != budget {
            continue;
        }
        let before: f64 = world.particles.mass.iter().sum();
        let (gone, bonds_gone) = world.remove_particles_and_bonds(|x, _| x.z < sink);
        if gone > 0 {
            let after: f64 = world.particles.mass.iter().sum();
            out += gone;
            // The removed spheres' masses, summed (not the difference of
            // two large sums): exact count, mass to the last bits.
            mass_out += before - after;
            bonds_out += bonds_gone as u64;
            last_exit = t;
            p.par = crate::step::Par::auto(world.particles.len(), n.parallel_min_particles);
        }
        curve.push(row(&world, t, mass_out, out, bonds_out));
        obs.progress(
            k,
            &format!("{out}/{filled} out, {:.3} kg, t = {t:.2} s", mass_out),
        );
        if world.particles.is_empty() {
            reason = StopReason::Empty;
            break;
        }
        if t - last_exit >= s.flow_stop_time_s {
            reason = classify(&world, &g).0;
            break;
        }
    }
    blown_up(&world, "the discharge", dt)?;
    obs.snapshot("end", &world);
    let arch_height_m = match reason {
        StopReason::Arch => classify(&world, &g).1,
        _ => None,
    };
    let wall_discharge = t0.elapsed().as_secs_f64();
    let residual_mass: f64 = world.particles.mass.iter().sum();
    let times = PhaseTimes {
        fill: cp.fill.wall_time_s,
        storage: storage.wall_time_s,
        discharge: wall_discharge,
    };
    let filled_wall = super::measure::wall_state(&cp.fill.profile, &g, cp.fill.fill_height_m);
    let stored_wall = super::measure::wall_state(&storage.profile, &g, storage.fill_height_m);
    Ok(SiloResult {
        particles: filled,
        particle_diameter_m: c.base.packing.particles.nominal_diameter_m(),
        bulk_density_kg_m3: storage.bulk_density_kg_m3,
        bulk_density_filled_kg_m3: cp.fill.bulk_density_kg_m3,
        porosity: storage.porosity,
        fill_height_m: storage.fill_height_m,
        silo_diameter_m: 2.0 * g.radius,
        outlet_diameter_m: 2.0 * g.outlet_radius,
        hopper_half_angle_deg: g.half_angle_rad.to_degrees(),
        youngs_modulus_pa: s.youngs_modulus_pa,
        wall_friction: c.base.packing.walls.sliding_friction,
        lateral_pressure_ratio: filled_wall.0,
        lateral_pressure_ratio_stored: stored_wall.0,
        wall_friction_mobilised: filled_wall.1,
        wall_friction_mobilised_stored: stored_wall.1,
        bonds_enabled: c.bond_enabled,
        bonds_created: storage.bonds_created,
        mean_bond_radius_over_dp: storage.mean_bond_radius_over_dp,
        bonds_intact: world.bonds().iter().filter(|b| b.state.is_intact()).count() as u64,
        bonds_broken_tensile: world.bond_counts.broken_tensile,
        bonds_broken_shear: world.bond_counts.broken_shear,
        bonds_removed_with_particles: bonds_out,
        filled_mass_kg: filled_mass,
        discharged_mass_kg: mass_out,
        residual_mass_kg: residual_mass,
        discharged_particles: out,
        residual_particles: world.particles.len(),
        mean_flow_rate_kg_s: steady_rate(&curve),
        flow_stopped: matches!(reason, StopReason::Arch | StopReason::Rathole),
        stop_reason: reason,
        arch_height_m,
        discharge_time_s: world.time - t_open,
        time_step_s: dt,
        steps: world.steps,
        discharge_particle_steps_per_s: particle_steps / wall_discharge.max(1e-9),
        wall_time_s: started.elapsed().as_secs_f64(),
        phase_wall_time_s: times,
        filled_settled: cp.fill.settled,
        curve,
        profile_filled: cp.fill.profile,
        profile_stored: storage.profile,
    })
}
