//! The checks of a compression test before anything is allocated or
//! stepped: what derives from several keys of a valid configuration
//! ([`crate::config::validate`] has checked each key's range). Each
//! refusal names the key to change and states its bound.
//!
//! * the particle count (explicit, or from the diameter and the mould)
//!   against [`limits::MAX_PARTICLES`], and its memory estimate against the
//!   memory the machine has available;
//! * a fixed time step against the stability bound of the contact law
//!   (the bonds' share is checked when they exist, in `uct::crush_from`);
//! * the step budget of every phase against [`limits::MAX_STEPS_PER_PHASE`];
//! * the model's validity: everything the kernel can check without the
//!   packing (with `moisture.porosity` set, the whole bulk model).

use super::checkpoint::{materials, particle_count};
use crate::bonding::BondingPlan;
use crate::config::{limits, Config, FillingAngleMethod, PackingConfig, RunConfig, Validity};
use crate::error::{permissive_would_help, DemError, Num};
use crate::state::Material;
use crate::step::timestep::{self, Bound};
use hygrobond_kernel::policy::{CUBIC_CONTACT_ANGLE_VALIDITY, SATURATION_VALIDITY};
use hygrobond_kernel::{KernelError, Param};

/// Simulated time of the settling phase (s): its budget is this over the step.
pub const SETTLE_TIME_S: f64 = 2.0;
/// Simulated time of the pre-compression phase (s).
pub const PRECOMPRESS_TIME_S: f64 = 3.0;

/// Steps of the unloading, before its 10 extra: the plate lifts by half
/// the sample height at most, at `plate_speed_m_s`, in steps of `dt`.
pub fn unload_steps(height_m: f64, plate_speed_m_s: f64, dt: f64) -> f64 {
    0.5 * height_m / plate_speed_m_s / dt
}

/// Steps of the crush, before its 1 extra: `max_strain` of the sample
/// height, plus the gap `gap_m` between the plate and the sample, at the
/// plate speed.
pub fn crush_steps(run: &RunConfig, height_m: f64, gap_m: f64, dt: f64) -> f64 {
    (run.crush.max_strain * height_m + gap_m.max(0.0)) / run.crush.plate_speed_m_s / dt
}

/// A phase's step limit: `steps` (truncated) plus `extra`, saturating
/// (never wrapping: [`check_budget`] has refused what does not fit).
pub fn budget(steps: f64, extra: u64) -> u64 {
    (steps as u64).saturating_add(extra)
}

/// Refuse a phase whose step budget exceeds [`limits::MAX_STEPS_PER_PHASE`];
/// `keys` names what sets it.
pub fn check_budget(phase: &str, steps: f64, dt: f64, keys: &str) -> Result<(), DemError> {
    if steps <= limits::MAX_STEPS_PER_PHASE {
        return Ok(());
    }
    Err(DemError::Limit {
        key: "numerics.time_step_s".into(),
        message: format!(
            "the {phase} phase would take {} steps of {} s, more than the bound of {} steps \
             per phase; change {keys}",
            Num(steps),
            Num(dt),
            Num(limits::MAX_STEPS_PER_PHASE)
        ),
    })
}

/// Refuse a fixed time step above `bound` (unless allowed).
pub fn check_time_step(run: &RunConfig, bound: Bound, when: &str) -> Result<(), DemError> {
    let n = &run.numerics;
    if n.time_step_s <= bound.dt || n.allow_unstable_time_step {
        return Ok(());
    }
    let factor = if bound.what.contains("Rayleigh") {
        "numerics.time_step_safety"
    } else {
        "numerics.spring_time_step_safety"
    };
    Err(DemError::Limit {
        key: "numerics.time_step_s".into(),
        message: format!(
            "numerics.time_step_s = {} s is above the stable time step {} s {when} \
             (safety factor {factor} = {} times {} = {} s); set a smaller step, 0 for the \
             automatic one, or numerics.allow_unstable_time_step = true to run anyway",
            Num(n.time_step_s),
            Num(bound.dt),
            Num(bound.safety),
            bound.what,
            Num(bound.raw)
        ),
    })
}

/// Refuse a preparation step (`factor` times the test's step `dt`) above
/// the preparation bound (unless a fixed unstable step is allowed).
pub fn check_preparation_step(c: &Config, dt: f64) -> Result<(), DemError> {
    let factor = c.packing.numerics.preparation_time_step_factor;
    if factor == 1.0 || c.run.numerics.allow_unstable_time_step {
        return Ok(());
    }
    let bound = bound_with(
        c,
        timestep::PREPARATION_MAX_SAFETY,
        timestep::PREPARATION_MAX_SPRING_SAFETY,
    );
    if factor * dt <= bound.dt {
        return Ok(());
    }
    Err(DemError::Limit {
        key: "numerics.preparation_time_step_factor".into(),
        message: format!(
            "numerics.preparation_time_step_factor = {} makes the preparation's step {} s \
             ({} times the test's {} s), above its bound {} s (safety factor {} times {} = {} s); \
             the largest factor here is {}",
            Num(factor),
            Num(factor * dt),
            Num(factor),
            Num(dt),
            Num(bound.dt),
            Num(bound.safety),
            bound.what,
            Num(bound.raw),
            Num(bound.dt / dt)
        ),
    })
}

/// The smallest and largest radius of the fill (m).
fn radii(pk: &PackingConfig) -> (f64, f64) {
    let (lo, hi) = pk.particles.number_sizes().diameter_range();
    (0.5 * lo, 0.5 * hi)
}

/// The stability bound of the contact law before the packing is made.
pub fn contact_bound(c: &Config) -> Bound {
    let n = &c.run.numerics;
    bound_with(c, n.time_step_safety, n.spring_time_step_safety)
}

/// [`contact_bound`] for the particle material `particle` instead of
/// `[particles]`' (the silo's, with `silo.youngs_modulus_pa`).
pub fn contact_bound_for(c: &Config, particle: &Material) -> Bound {
    let n = &c.run.numerics;
    bound_of(c, particle, n.time_step_safety, n.spring_time_step_safety)
}

/// The contact law's bound before the packing with the given safety factors.
fn bound_with(c: &Config, safety: f64, spring_safety: f64) -> Bound {
    let mats = materials(&c.packing.particles, &c.packing.walls);
    bound_of(c, &mats[0], safety, spring_safety)
}

/// The bound of the fill's smallest and largest spheres of `particle`.
fn bound_of(c: &Config, particle: &Material, safety: f64, spring_safety: f64) -> Bound {
    let (r_min, r_max) = radii(&c.packing);
    timestep::before_packing(
        particle,
        r_min,
        r_max,
        c.run.contact_model().normal,
        safety,
        spring_safety,
    )
}

/// The particle count and its memory.
fn check_size(pk: &PackingConfig) -> Result<(), DemError> {
    let count = particle_count(pk) as f64;
    if count > limits::MAX_PARTICLES {
        return Err(DemError::Limit {
            key: "particles.diameter_m".into(),
            message: format!(
                "the mould of {} m x {} m holds {} spheres of particles.diameter_m = {} m at \
                 test.fill_solid_fraction = {}, more than the bound of {}; use larger spheres \
                 or a smaller mould",
                Num(pk.test.cylinder_diameter_m),
                Num(pk.test.cylinder_height_m),
                Num(count),
                Num(pk.particles.diameter_m),
                Num(pk.test.fill_solid_fraction),
                Num(limits::MAX_PARTICLES)
            ),
        });
    }
    if let Some(avail) = limits::available_memory_bytes() {
        let need = limits::memory_estimate(count);
        if need > avail {
            return Err(DemError::Limit {
                key: "particles.count".into(),
                message: format!(
                    "{} spheres need about {:.1} GiB ({} bytes per sphere, from measurement), more \
                     than the {:.1} GiB this machine has available (MemAvailable of \
                     /proc/meminfo); use fewer spheres",
                    Num(count),
                    need / 1073741824.0,
                    limits::BYTES_PER_PARTICLE,
                    avail / 1073741824.0
                ),
            });
        }
    }
    Ok(())
}

/// A kernel error of `key` in the configuration's terms.
fn kernel(key: &str, e: KernelError, strict: bool) -> DemError {
    DemError::Kernel {
        key: key.to_string(),
        source: e,
        note: None,
        permissive_helps: permissive_would_help(&e, strict),
    }
}

/// The model's validity, as far as the configuration decides it.
pub fn check_model(c: &Config) -> Result<(), DemError> {
    let (m, b) = (&c.run.moisture, &c.run.bond);
    if m.porosity != 0.0 {
        // The whole bulk model: the porosity does not come from the packing.
        BondingPlan::new(m, b, m.porosity, c.packing.particles.youngs_modulus_pa)?;
        return Ok(());
    }
    let strict = b.validity == Validity::Strict;
    let policy: hygrobond_kernel::Validity = b.validity.into();
    policy
        .assess(Param::Saturation, m.saturation, SATURATION_VALIDITY)
        .map_err(|e| kernel("moisture.saturation", e, strict))?;
    // Under Laplace-Young the cubic sizes no pair (bonding.rs).
    if b.filling_angle_method == FillingAngleMethod::Cubic
        && b.bridge_geometry == crate::config::BridgeGeometry::Toroid
    {
        policy
            .assess(
                Param::ContactAngleRad,
                m.contact_angle_deg.to_radians(),
                CUBIC_CONTACT_ANGLE_VALIDITY,
            )
            .map_err(|e| kernel("moisture.contact_angle_deg", e, strict))?;
    }
    let solubility = if b.temperature_c >= 0.0 {
        hygrobond_kernel::bond::solubility(b.temperature_c)
            .map_err(|e| kernel("bond.temperature_c", e, strict))?
    } else {
        b.solubility
    };
    hygrobond_kernel::bond::bond_radius(1.0, b.storage_time_h, b.t63_h, solubility).map_err(
        |e| {
            let key = crate::config::key(e.param).unwrap_or(e.param.name());
            kernel(key, e, strict)
        },
    )?;
    Ok(())
}

/// Every check of a whole test before the fill.
pub fn check(c: &Config) -> Result<(), DemError> {
    c.validate()?;
    check_size(&c.packing)?;
    check_model(c)?;
    check_run(c, c.packing.test.cylinder_height_m, None)
}

/// The checks of the run's side: the fixed time step against the contact
/// law's bound and the step budgets, for a sample of height `height_m`
/// (the mould's before the packing), with the packing's time step
/// `packed_dt` if the packing exists.
pub fn check_run(c: &Config, height_m: f64, packed_dt: Option<f64>) -> Result<(), DemError> {
    let bound = contact_bound(c);
    let n = &c.run.numerics;
    check_time_step(&c.run, bound, "of the contact law")?;
    let dt = if n.time_step_s > 0.0 {
        n.time_step_s
    } else {
        packed_dt.unwrap_or(bound.dt).min(bound.dt)
    };
    let dt_keys = "numerics.time_step_s (or the particles' size and stiffness)";
    if packed_dt.is_none() {
        check_preparation_step(c, dt)?;
        check_budget("settle", SETTLE_TIME_S / dt, dt, dt_keys)?;
        check_budget("pre-compression", PRECOMPRESS_TIME_S / dt, dt, dt_keys)?;
    }
    let v = c.run.crush.plate_speed_m_s;
    let speed_keys = "test.plate_speed_m_s or numerics.time_step_s";
    check_budget(
        "unload",
        unload_steps(height_m, v, dt) + 10.0,
        dt,
        speed_keys,
    )?;
    check_budget(
        "crush",
        crush_steps(&c.run, height_m, 0.0, dt) + 1.0,
        dt,
        speed_keys,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::step::World;

    fn small() -> Config {
        let mut c = Config::default();
        c.packing.test.cylinder_diameter_m = 0.03;
        c.packing.test.cylinder_height_m = 0.036;
        c.run.moisture.porosity = 0.48;
        c
    }

    /// The bound before the packing is the bound [`timestep::critical`]
    /// takes from a world of the same spheres (no bonds): equal.
    #[test]
    fn the_bound_before_the_packing_is_the_worlds() {
        let c = small();
        let b = contact_bound(&c);
        let mats = materials(&c.packing.particles, &c.packing.walls);
        let mut w = World::new(mats, c.run.contact_model(), 1e-3);
        w.add_sphere(crate::math::Vec3::zeros(), 0.003, 0);
        let n = &c.run.numerics;
        let dt = timestep::critical(&w, n.time_step_safety, n.spring_time_step_safety);
        assert_eq!(b.dt, dt);
        assert_eq!(b.dt, b.safety * b.raw);
    }

    /// A fixed step just above the bound is refused, naming the bound and
    /// the safety factor; just below, or with the override, it is not.
    #[test]
    fn a_fixed_step_above_the_bound_is_refused() {
        let mut c = small();
        let b = contact_bound(&c);
        c.run.numerics.time_step_s = b.dt * (1.0 + 1e-12);
        let e = check(&c).unwrap_err().to_string();
        assert!(
            e.contains("stable time step") && e.contains("safety factor"),
            "{e}"
        );
        c.run.numerics.allow_unstable_time_step = true;
        check(&c).unwrap();
        c.run.numerics.allow_unstable_time_step = false;
        c.run.numerics.time_step_s = b.dt * (1.0 - 1e-12);
        check(&c).unwrap();
    }

    /// The preparation's factor: up to the preparation bound (Rayleigh time
    /// times 0.4 for Hertz: twice the default 0.2), refused above it with
    /// the key, the bound and the largest factor.
    #[test]
    fn a_preparation_step_above_its_bound_is_refused() {
        let mut c = small();
        let b = contact_bound(&c);
        assert_eq!(b.safety, timestep::DEFAULT_SAFETY);
        let largest = timestep::PREPARATION_MAX_SAFETY / timestep::DEFAULT_SAFETY;
        c.packing.numerics.preparation_time_step_factor = largest * (1.0 - 1e-12);
        check(&c).unwrap();
        c.packing.numerics.preparation_time_step_factor = largest * (1.0 + 1e-9);
        let e = check(&c).unwrap_err().to_string();
        assert!(
            e.contains("numerics.preparation_time_step_factor")
                && e.contains("above its bound")
                && e.contains("the largest factor here is"),
            "{e}"
        );
        // A fixed test step halves the bound's share left to the factor.
        c.run.numerics.time_step_s = 0.5 * b.dt;
        c.packing.numerics.preparation_time_step_factor = 3.9;
        check(&c).unwrap();
        c.packing.numerics.preparation_time_step_factor = 4.1;
        assert!(check(&c).is_err());
    }

    /// Step budgets: refused above the bound, never wrapping.
    #[test]
    fn budgets_saturate_and_are_bounded() {
        assert_eq!(budget(f64::INFINITY, 10), u64::MAX);
        assert_eq!(budget(5.9, 10), 15);
        assert!(check_budget("crush", limits::MAX_STEPS_PER_PHASE, 1.0, "x").is_ok());
        assert!(check_budget("crush", 2.0 * limits::MAX_STEPS_PER_PHASE, 1.0, "x").is_err());
        assert!(check_budget("crush", f64::NAN, 1.0, "x").is_err());
        let mut c = small();
        c.run.crush.plate_speed_m_s = 1e-300;
        assert!(check(&c).unwrap_err().to_string().contains("unload phase"));
    }

    /// Model validity before the fill: the strict saturation range and the
    /// cubic's contact angle, with the permissive hint; permissive passes.
    #[test]
    fn model_validity_is_checked_before_the_fill() {
        let mut c = Config::default();
        c.run.moisture.saturation = 0.4;
        let e = check_model(&c).unwrap_err().to_string();
        assert!(e.contains("permissive"), "{e}");
        c.run.bond.validity = Validity::Permissive;
        check_model(&c).unwrap();
        let mut c = Config::default();
        c.run.moisture.contact_angle_deg = 10.0;
        let e = check_model(&c).unwrap_err().to_string();
        assert!(e.contains("contact_angle_deg = 10 deg"), "{e}");
        c.run.bond.filling_angle_method = FillingAngleMethod::Exact;
        check_model(&c).unwrap();
    }
}
