//! Storage: the bonds of the caked bulk. On the settled bed, which carries
//! its own weight (the consolidation pressure is the bulk's, no plate),
//! every pair within `a_max` (`bond.range_over_dp`, as in the compression
//! test) gets a bond sized by the compression test's path
//! ([`create_bonds_with_modulus`]) from its own gap, the saturation and the
//! storage time, or from its local conditions under a `[storage]` history
//! and field (`crate::conditions`); the bulk's porosity for (2) is the
//! bed's, measured in the middle band of the fill. The bonds see the
//! stress through the gaps: the pairs pressed together by the weight above
//! overlap and get the larger bonds of negative gaps. The bonds are
//! created force-free; the bed is then stepped for `silo.storage_settle_s`
//! with the bonds in place.

use super::fill::{blown_up, mean_speed, params};
use super::{measure, SiloCheckpoint, SiloObserver, Stage, StorageSummary};
use crate::bonding::create_bonds_with_modulus;
use crate::config::silo::SiloConfig;
use crate::error::DemError;
use crate::experiment::preflight;
use crate::experiment::uct::bond_law;
use crate::step::{step, timestep, StepWorkspace};
use std::time::Instant;

/// Storage from the checkpoint `filled`; the checkpoint `stored`.
pub fn run(
    c: &SiloConfig,
    cp: SiloCheckpoint,
    obs: &mut dyn SiloObserver,
) -> Result<SiloCheckpoint, DemError> {
    let t0 = Instant::now();
    let mut cp = cp;
    let g = cp.geometry;
    let s = &c.silo;
    let world = &mut cp.world;
    blown_up(world, "the fill", cp.time_step_s)?;
    world.set_contact_model(c.base.run.contact_model());
    let h = measure::fill_height(world, &g);
    let rho_b = measure::bulk_density(world, &g, h);
    let porosity = 1.0 - rho_b / cp.packing.particles.density_kg_m3;
    let mut bonds_created = 0u64;
    let mut mean_rb = 0.0;
    if c.bond_enabled {
        let summary = create_bonds_with_modulus(&c.base, world, porosity, s.youngs_modulus_pa)?;
        let law = bond_law(&c.base.run);
        let mut bonds = summary.bonds;
        if law.replaces_contact() {
            // As the compression test: an overlapping pair keeps its contact force.
            bonds.iter_mut().for_each(|b| b.unp = b.unp.min(0.0));
        }
        bonds_created = bonds.len() as u64;
        let dp = cp.packing.particles.nominal_diameter_m();
        mean_rb = bonds.iter().map(|b| b.radius).sum::<f64>() / bonds.len().max(1) as f64 / dp;
        world.set_bonds(bonds, law);
    }
    let n = &c.base.run.numerics;
    let dt = if n.time_step_s > 0.0 {
        n.time_step_s
    } else {
        cp.time_step_s.min(timestep::critical(
            world,
            n.time_step_safety,
            n.spring_time_step_safety,
        ))
    };
    // The bonds' share of the bound, as the compression test checks it.
    if n.time_step_s > 0.0 {
        preflight::check_time_step(
            &c.base.run,
            timestep::critical_bound(world, n.time_step_safety, n.spring_time_step_safety),
            "of the silo's contacts and bonds",
        )?;
    }
    let p = params(c, world, dt, s.local_damping_settle);
    let mut ws = StepWorkspace::new();
    let budget = (s.storage_settle_s / dt).ceil() as u64;
    obs.phase("storage", budget);
    for k in 0..budget {
        if obs.stop() {
            break;
        }
        step(world, &p, &mut ws);
        if world.fault().is_some() {
            break;
        }
        if k % 200 == 0 {
            let intact = world.bonds().iter().filter(|b| b.state.is_intact()).count();
            obs.progress(
                k,
                &format!(
                    "{intact} bonds intact, mean speed {:.2e} m/s",
                    mean_speed(world)
                ),
            );
        }
    }
    blown_up(world, "storage", dt)?;
    let h = measure::fill_height(world, &g);
    let profile = measure::profile(world, &g, &cp.walls, s.profile_slice_m, h);
    cp.storage = Some(StorageSummary {
        bonds_created,
        porosity,
        bulk_density_kg_m3: measure::bulk_density(world, &g, h),
        fill_height_m: h,
        mean_bond_radius_over_dp: mean_rb,
        time_step_s: dt,
        wall_time_s: t0.elapsed().as_secs_f64(),
        profile,
    });
    cp.stage = Stage::Stored;
    cp.time_step_s = dt;
    obs.snapshot("stored", &cp.world);
    obs.checkpoint(&cp);
    Ok(cp)
}
