//! The checks of a checkpoint on load: nothing read from the file is
//! trusted. Lengths agree, indices are in range, every number is finite
//! and physical, the rig's walls are there and sane, and the particles are
//! inside the rig. The first failure is an error naming the field by its
//! path in the JSON file, e.g. `checkpoint field
//! world.particles.radius[17] = -1e-3 m: must be > 0`.

use super::{Checkpoint, CHECKPOINT_VERSION};
use crate::config::{Config, PackingConfig, RunConfig};
use crate::error::DemError;
use crate::law::BondLaw;
use crate::math::Vec3;
use crate::state::material::rayleigh_time;
use crate::state::{Bond, Material, Wall, WallMotion, WallShape};
use crate::step::World;

type Check = Result<(), DemError>;

/// Tolerance on unit vectors (wall normals) and unit quaternions: the
/// tool writes them normalised to rounding (1e-15); 1e-9 leaves room for
/// a file written by another program with fewer digits, and refuses an
/// edit that changes a component.
const UNIT_TOL: f64 = 1e-9;

/// The smallest time step accepted, as a fraction of the packing's Rayleigh
/// time: the tool writes `numerics.time_step_safety` (0.2 by default) times
/// it. A step 1e4 times below that would make the crush's step budget (and
/// its run time) 1e4 times the default's; a smaller one is taken for an edit.
const MIN_STEP_OF_RAYLEIGH: f64 = 1e-4;

fn fail(field: impl Into<String>, detail: impl Into<String>) -> DemError {
    DemError::CheckpointField {
        field: field.into(),
        detail: detail.into(),
    }
}

/// A number as the messages print it: short, in the unit given.
fn num(v: f64, unit: &str) -> String {
    if unit.is_empty() {
        format!("{v:e}")
    } else {
        format!("{v:e} {unit}")
    }
}

fn shape_name(s: &WallShape) -> &'static str {
    match s {
        WallShape::Plane { .. } => "plane",
        WallShape::CylinderInside { .. } => "cylinder-inside",
        WallShape::Hopper { .. } => "hopper",
        WallShape::Disc { .. } => "disc",
    }
}

fn vector(v: &Vec3) -> String {
    format!("[{:e}, {:e}, {:e}]", v.x, v.y, v.z)
}

fn finite(field: &dyn Fn() -> String, v: f64, unit: &str) -> Check {
    if v.is_finite() {
        Ok(())
    } else {
        Err(fail(field(), format!("= {}: must be finite", num(v, unit))))
    }
}

fn positive(field: &dyn Fn() -> String, v: f64, unit: &str) -> Check {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(fail(field(), format!("= {}: must be > 0", num(v, unit))))
    }
}

fn non_negative(field: &dyn Fn() -> String, v: f64, unit: &str) -> Check {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(fail(field(), format!("= {}: must be >= 0", num(v, unit))))
    }
}

/// `lo < v < hi` (`open`) or `lo < v <= hi`.
fn between(field: &dyn Fn() -> String, v: f64, lo: f64, hi: f64, hi_closed: bool) -> Check {
    let ok = v > lo && (v < hi || (hi_closed && v == hi));
    if ok {
        Ok(())
    } else {
        let close = if hi_closed { ']' } else { ')' };
        Err(fail(
            field(),
            format!("= {}: must be in ({lo}, {hi}{close}", num(v, "")),
        ))
    }
}

fn finite_vec(field: &dyn Fn() -> String, v: &Vec3, unit: &str) -> Check {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err(fail(
            field(),
            format!("= {} {unit}: must be finite", vector(v)),
        ))
    }
}

fn unit_vec(field: &dyn Fn() -> String, v: &Vec3) -> Check {
    if v.iter().all(|x| x.is_finite()) && (v.norm() - 1.0).abs() <= UNIT_TOL {
        Ok(())
    } else {
        Err(fail(
            field(),
            format!("= {}: must be a unit vector", vector(v)),
        ))
    }
}

fn index(field: &dyn Fn() -> String, v: usize, len: usize, of: &str) -> Check {
    if v < len {
        Ok(())
    } else {
        Err(fail(
            field(),
            format!("= {v}: must be an index below {len}, the number of {of}"),
        ))
    }
}

fn length(field: &str, got: usize, want: usize, why: &str) -> Check {
    if got == want {
        Ok(())
    } else {
        Err(fail(
            field,
            format!("has {got} entries: must have {want}, {why}"),
        ))
    }
}

/// Check everything [`Checkpoint`] holds (called by [`Checkpoint::from_json`]).
pub fn check(cp: &Checkpoint) -> Check {
    if cp.version == 0 || cp.version > CHECKPOINT_VERSION {
        return Err(fail(
            "version",
            format!(
                "= {}: this build reads checkpoint versions 1 to {CHECKPOINT_VERSION}",
                cp.version
            ),
        ));
    }
    packing(cp)?;
    let w = &cp.world;
    materials(&w.materials)?;
    materials_of_packing(cp)?;
    particles(w, &cp.packing)?;
    walls(w)?;
    rig(cp)?;
    contacts(w)?;
    bonds(w)?;
    finite(&|| "world.time".into(), w.time, "s")?;
    scalars(cp)?;
    inside_rig(cp)
}

/// The packing's configuration: its keys' ranges, as a configuration file's.
fn packing(cp: &Checkpoint) -> Check {
    let c = Config {
        packing: cp.packing,
        run: RunConfig::default(),
    };
    c.validate().map_err(|e| match e.key() {
        Some(key) => fail(format!("packing.{key}"), format!("is refused: {e}")),
        None => fail("packing", format!("is refused: {e}")),
    })
}

fn materials(m: &[Material]) -> Check {
    if m.is_empty() {
        return Err(fail(
            "world.materials",
            "has 0 entries: must have at least one",
        ));
    }
    for (k, m) in m.iter().enumerate() {
        let f = |name: &'static str| move || format!("world.materials[{k}].{name}");
        positive(&f("density"), m.density, "kg/m^3")?;
        positive(&f("youngs_modulus"), m.youngs_modulus, "Pa")?;
        between(&f("poisson_ratio"), m.poisson_ratio, -1.0, 0.5, false)?;
        between(&f("restitution"), m.restitution, 0.0, 1.0, true)?;
        non_negative(&f("sliding_friction"), m.sliding_friction, "")?;
        non_negative(&f("rolling_friction"), m.rolling_friction, "")?;
        non_negative(&f("rolling_damping"), m.rolling_damping, "")?;
    }
    Ok(())
}

/// The materials are the packing's (`checkpoint::materials`): an edit of
/// one is refused, naming the configuration key that sets it.
fn materials_of_packing(cp: &Checkpoint) -> Check {
    let want = super::materials(&cp.packing.particles, &cp.packing.walls);
    length(
        "world.materials",
        cp.world.materials.len(),
        want.len(),
        "the particles' and the walls' (packing.particles, packing.walls)",
    )?;
    for (k, (m, w)) in cp.world.materials.iter().zip(&want).enumerate() {
        let fields = [
            ("density", m.density, w.density),
            ("youngs_modulus", m.youngs_modulus, w.youngs_modulus),
            ("poisson_ratio", m.poisson_ratio, w.poisson_ratio),
            ("restitution", m.restitution, w.restitution),
            ("sliding_friction", m.sliding_friction, w.sliding_friction),
            ("rolling_friction", m.rolling_friction, w.rolling_friction),
            ("rolling_damping", m.rolling_damping, w.rolling_damping),
        ];
        for (name, got, expected) in fields {
            if got != expected {
                let side = if k == 0 { "particles" } else { "walls" };
                return Err(fail(
                    format!("world.materials[{k}].{name}"),
                    format!(
                        "= {}: must be {}, the packing's (packing.{side})",
                        num(got, ""),
                        num(expected, "")
                    ),
                ));
            }
        }
    }
    Ok(())
}

/// `got` agrees with `want` to a relative 1e-9: both come from the same
/// formula and are written exactly; the margin allows another program's
/// rounding and refuses an edit.
fn consistent(field: &dyn Fn() -> String, got: f64, want: f64, unit: &str, how: &str) -> Check {
    if (got - want).abs() <= 1e-9 * want.abs() {
        Ok(())
    } else {
        Err(fail(
            field(),
            format!("= {}: must be {} ({how})", num(got, unit), num(want, unit)),
        ))
    }
}

fn particles(w: &World, pk: &PackingConfig) -> Check {
    let p = &w.particles;
    let n = p.pos.len();
    if n == 0 {
        return Err(fail(
            "world.particles.pos",
            "has 0 entries: a checkpoint needs at least one particle",
        ));
    }
    let why = "one per particle (as world.particles.pos)";
    for (name, len) in [
        ("id", p.id.len()),
        ("vel", p.vel.len()),
        ("omega", p.omega.len()),
        ("orientation", p.orientation.len()),
        ("radius", p.radius.len()),
        ("mass", p.mass.len()),
        ("inertia", p.inertia.len()),
        ("material", p.material.len()),
        ("kinematic", p.kinematic.len()),
    ] {
        length(&format!("world.particles.{name}"), len, n, why)?;
    }
    for i in 0..n {
        let f = |name: &'static str| move || format!("world.particles.{name}[{i}]");
        finite_vec(&f("pos"), &p.pos[i], "m")?;
        finite_vec(&f("vel"), &p.vel[i], "m/s")?;
        finite_vec(&f("omega"), &p.omega[i], "rad/s")?;
        let q = p.orientation[i].quaternion();
        if !q.coords.iter().all(|x| x.is_finite()) || (q.norm() - 1.0).abs() > UNIT_TOL {
            return Err(fail(
                f("orientation")(),
                format!(
                    "= [{:e}, {:e}, {:e}, {:e}]: must be a unit quaternion",
                    q.i, q.j, q.k, q.w
                ),
            ));
        }
        positive(&f("radius"), p.radius[i], "m")?;
        size(&f("radius"), p.radius[i], pk)?;
        positive(&f("mass"), p.mass[i], "kg")?;
        positive(&f("inertia"), p.inertia[i], "kg m^2")?;
        index(
            &f("material"),
            p.material[i] as usize,
            w.materials.len(),
            "materials (world.materials)",
        )?;
        let m = &w.materials[p.material[i] as usize];
        let r = p.radius[i];
        let mass = m.density * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
        consistent(
            &f("mass"),
            p.mass[i],
            mass,
            "kg",
            "density 4/3 pi r^3 of its material",
        )?;
        let inertia = 0.4 * p.mass[i] * r * r;
        consistent(&f("inertia"), p.inertia[i], inertia, "kg m^2", "2/5 m r^2")?;
        let c = wave_speed(m);
        below_wave_speed(&f("vel"), p.vel[i].norm(), c)?;
        below_wave_speed(&f("omega"), p.omega[i].norm() * p.radius[i], c)?;
    }
    Ok(())
}

/// The elastic wave speed `sqrt(E / rho)` of a material (m/s).
fn wave_speed(m: &Material) -> f64 {
    (m.youngs_modulus / m.density).sqrt()
}

/// A speed (a particle's, a wall's, or a surface speed `|omega| r`) below
/// the elastic wave speed of its material: a contact cannot take a faster
/// impact (the overlap of one step outgrows the particle), so no packing
/// the tool makes has one, and a faster one is an edit.
fn below_wave_speed(field: &dyn Fn() -> String, speed: f64, c: f64) -> Check {
    if speed <= c {
        Ok(())
    } else {
        Err(fail(
            field(),
            format!(
                "has a speed of {}: must be below the material's elastic wave speed \
                 sqrt(E/rho) = {}",
                num(speed, "m/s"),
                num(c, "m/s")
            ),
        ))
    }
}

/// A radius from the packing's size distribution: within half its
/// smallest and largest diameter (`fill::fill_cylinder`).
fn size(field: &dyn Fn() -> String, r: f64, pk: &PackingConfig) -> Check {
    let pk = &pk.particles;
    // Relative 1e-12: the radii are computed once and written exactly
    // (float round trip); the margin covers the rounding of the bounds.
    let tol = 1e-12;
    let (d_lo, d_hi) = pk.number_sizes().diameter_range();
    let lo = 0.5 * d_lo * (1.0 - tol);
    let hi = 0.5 * d_hi * (1.0 + tol);
    if (lo..=hi).contains(&r) {
        Ok(())
    } else {
        Err(fail(
            field(),
            format!(
                "= {}: must be in [{}, {}], the packing's sizes \
                 (packing.particles.diameter_m, size_spread, size_distribution)",
                num(r, "m"),
                num(lo, "m"),
                num(hi, "m")
            ),
        ))
    }
}

fn wall(k: usize, wall: &Wall, materials: &[Material]) -> Check {
    let f = |name: &'static str| move || format!("world.walls[{k}].{name}");
    match wall.shape {
        WallShape::Plane { point, normal } => {
            finite_vec(&f("shape.point"), &point, "m")?;
            unit_vec(&f("shape.normal"), &normal)?;
        }
        WallShape::CylinderInside {
            radius,
            z_min,
            z_max,
        } => {
            positive(&f("shape.radius"), radius, "m")?;
            finite(&f("shape.z_min"), z_min, "m")?;
            finite(&f("shape.z_max"), z_max, "m")?;
            if z_max <= z_min {
                return Err(fail(
                    f("shape.z_max")(),
                    format!(
                        "= {}: must be above shape.z_min = {}",
                        num(z_max, "m"),
                        num(z_min, "m")
                    ),
                ));
            }
        }
        WallShape::Hopper {
            z_outlet,
            outlet_radius,
            sin_a,
            cos_a,
            ..
        } => {
            finite(&f("shape.z_outlet"), z_outlet, "m")?;
            positive(&f("shape.outlet_radius"), outlet_radius, "m")?;
            finite(&f("shape.sin_a"), sin_a, "")?;
            finite(&f("shape.cos_a"), cos_a, "")?;
        }
        WallShape::Disc { z, radius } => {
            finite(&f("shape.z"), z, "m")?;
            positive(&f("shape.radius"), radius, "m")?;
        }
    }
    match wall.motion {
        WallMotion::Fixed => {}
        WallMotion::Velocity { velocity } => {
            finite_vec(&f("motion.velocity"), &velocity, "m/s")?;
        }
        WallMotion::Servo {
            target_n,
            gain,
            max_speed,
        } => {
            non_negative(&f("motion.target_n"), target_n, "N")?;
            positive(&f("motion.gain"), gain, "")?;
            non_negative(&f("motion.max_speed"), max_speed, "m/s")?;
        }
    }
    finite_vec(&f("velocity"), &wall.velocity, "m/s")?;
    finite_vec(&f("force"), &wall.force, "N")?;
    non_negative(&f("stiffness"), wall.stiffness, "N/m")?;
    index(
        &f("material"),
        wall.material as usize,
        materials.len(),
        "materials (world.materials)",
    )?;
    let c = wave_speed(&materials[wall.material as usize]);
    below_wave_speed(&f("velocity"), wall.velocity.norm(), c)?;
    match wall.motion {
        WallMotion::Velocity { velocity } => {
            below_wave_speed(&f("motion.velocity"), velocity.norm(), c)
        }
        WallMotion::Servo { max_speed, .. } => {
            below_wave_speed(&f("motion.max_speed"), max_speed, c)
        }
        WallMotion::Fixed => Ok(()),
    }
}

fn walls(w: &World) -> Check {
    for (k, wl) in w.walls.iter().enumerate() {
        wall(k, wl, &w.materials)?;
    }
    let n = w.particles.len();
    length(
        "world.wall_contacts.per_wall",
        w.wall_contacts.walls(),
        w.walls.len(),
        "one per wall (as world.walls)",
    )?;
    for k in 0..w.walls.len() {
        let c = w.wall_contacts.of(k);
        length(
            &format!("world.wall_contacts.per_wall[{k}]"),
            c.len(),
            n,
            "one per particle (as world.particles.pos)",
        )?;
        if let Some(i) = c.iter().position(|c| !c.history.is_finite()) {
            return Err(fail(
                format!("world.wall_contacts.per_wall[{k}][{i}].history"),
                "holds a number that is not finite",
            ));
        }
    }
    Ok(())
}

/// The three walls of the rig: a bottom plane facing up, the mould (the
/// inside of a cylinder about the z axis, active or removed) and a plate
/// facing down above the bottom.
fn rig(cp: &Checkpoint) -> Check {
    let walls = &cp.world.walls;
    let r = cp.rig;
    for (name, k) in [
        ("bottom", r.bottom),
        ("cylinder", r.cylinder),
        ("plate", r.plate),
    ] {
        index(
            &|| format!("rig.{name}"),
            k,
            walls.len(),
            "walls (world.walls)",
        )?;
    }
    if r.bottom == r.cylinder || r.bottom == r.plate || r.cylinder == r.plate {
        return Err(fail(
            "rig",
            format!(
                "= (bottom {}, cylinder {}, plate {}): must name three different walls",
                r.bottom, r.cylinder, r.plate
            ),
        ));
    }
    let plane = |name: &str, k: usize, up: f64| -> Result<f64, DemError> {
        let wl = &walls[k];
        match wl.shape {
            WallShape::Plane { point, normal } if (normal.z - up).abs() <= UNIT_TOL => {
                if !wl.active {
                    return Err(fail(
                        format!("world.walls[{k}].active"),
                        format!("= false: the rig's {name} must be active"),
                    ));
                }
                Ok(point.z)
            }
            _ => Err(fail(
                format!("world.walls[{k}].shape"),
                format!(
                    "= {}: the rig's {name} must be a plane with normal [0, 0, {up}]",
                    shape_name(&wl.shape)
                ),
            )),
        }
    };
    let z_bottom = plane("bottom", r.bottom, 1.0)?;
    let z_plate = plane("plate", r.plate, -1.0)?;
    if z_plate <= z_bottom {
        return Err(fail(
            format!("world.walls[{}].shape.point[2]", r.plate),
            format!(
                "= {} (the plate): must be above the bottom at {}",
                num(z_plate, "m"),
                num(z_bottom, "m")
            ),
        ));
    }
    match walls[r.cylinder].shape {
        WallShape::CylinderInside { .. } => Ok(()),
        other => Err(fail(
            format!("world.walls[{}].shape", r.cylinder),
            format!(
                "= {}: the rig's cylinder must be a cylinder-inside",
                shape_name(&other)
            ),
        )),
    }
}

fn contacts(w: &World) -> Check {
    let c = &w.contacts;
    let n = w.particles.len();
    non_negative(&|| "world.contacts.skin".into(), c.skin, "m")?;
    length(
        "world.contacts.histories",
        c.histories.len(),
        c.pairs.len(),
        "one per pair (as world.contacts.pairs)",
    )?;
    if !c.reference.is_empty() {
        length(
            "world.contacts.reference",
            c.reference.len(),
            n,
            "one per particle (or none)",
        )?;
    }
    for (k, x) in c.reference.iter().enumerate() {
        finite_vec(&|| format!("world.contacts.reference[{k}]"), x, "m")?;
    }
    let mut previous = None;
    for (k, p) in c.pairs.iter().enumerate() {
        pair(
            &|| format!("world.contacts.pairs[{k}]"),
            p.i,
            p.j,
            n,
            &mut previous,
        )?;
        if !c.histories[k].is_finite() {
            return Err(fail(
                format!("world.contacts.histories[{k}]"),
                "holds a number that is not finite",
            ));
        }
    }
    Ok(())
}

/// A pair `i < j < n`, after the previous pair in `(i, j)` order.
fn pair(
    field: &dyn Fn() -> String,
    i: u32,
    j: u32,
    n: usize,
    previous: &mut Option<(u32, u32)>,
) -> Check {
    let ij = || format!("= (i {i}, j {j})");
    if (j as usize) >= n {
        return Err(fail(
            field(),
            format!(
                "{}: j must be an index below {n}, the number of particles",
                ij()
            ),
        ));
    }
    if i >= j {
        return Err(fail(field(), format!("{}: must have i < j", ij())));
    }
    if let Some(p) = *previous {
        if p >= (i, j) {
            return Err(fail(
                field(),
                format!(
                    "{}: must come after (i {}, j {}), in (i, j) order without repeats",
                    ij(),
                    p.0,
                    p.1
                ),
            ));
        }
    }
    *previous = Some((i, j));
    Ok(())
}

fn bond(k: usize, b: &Bond, n: usize, previous: &mut Option<(u32, u32)>) -> Check {
    let f = |name: &'static str| move || format!("world.bonds[{k}].{name}");
    pair(&|| format!("world.bonds[{k}]"), b.i, b.j, n, previous)?;
    positive(&f("radius"), b.radius, "m")?;
    finite(&f("gap_at_creation"), b.gap_at_creation, "m")?;
    non_negative(&f("liquid_volume"), b.liquid_volume, "m^3")?;
    positive(&f("kn_per_area"), b.kn_per_area, "N/m^3")?;
    positive(&f("ks_per_area"), b.ks_per_area, "N/m^3")?;
    finite(&f("normal_force"), b.normal_force, "N")?;
    finite_vec(&f("shear_force"), &b.shear_force, "N")?;
    finite_vec(&f("twist_moment"), &b.twist_moment, "N m")?;
    finite_vec(&f("bend_moment"), &b.bend_moment, "N m")?;
    finite_vec(&f("normal"), &b.normal, "")?;
    finite(&f("unp"), b.unp, "m")
}

fn bonds(w: &World) -> Check {
    let n = w.particles.len();
    let mut previous = None;
    for (k, b) in w.bonds().iter().enumerate() {
        bond(k, b, n, &mut previous)?;
    }
    match w.bond_law() {
        None => Ok(()),
        Some(BondLaw::Parallel { sigma_max, tau_max }) => {
            positive(&|| "world.bond_law.sigma_max".into(), sigma_max, "Pa")?;
            positive(&|| "world.bond_law.tau_max".into(), tau_max, "Pa")
        }
        Some(BondLaw::YadeCohesive {
            sigma_max,
            tau_max,
            ks_over_kn,
        }) => {
            positive(&|| "world.bond_law.sigma_max".into(), sigma_max, "Pa")?;
            positive(&|| "world.bond_law.tau_max".into(), tau_max, "Pa")?;
            positive(&|| "world.bond_law.ks_over_kn".into(), ks_over_kn, "")
        }
    }
}

fn scalars(cp: &Checkpoint) -> Check {
    between(&|| "porosity".into(), cp.porosity, 0.0, 1.0, false)?;
    positive(&|| "sample_height_m".into(), cp.sample_height_m, "m")?;
    positive(&|| "time_step_s".into(), cp.time_step_s, "s")?;
    for (k, t) in cp.wall_time_s.iter().enumerate() {
        non_negative(&|| format!("wall_time_s[{k}]"), *t, "s")?;
    }
    let w = &cp.world;
    let rayleigh = (0..w.particles.len())
        .map(|i| {
            rayleigh_time(
                &w.materials[w.particles.material[i] as usize],
                w.particles.radius[i],
            )
        })
        .fold(f64::INFINITY, f64::min);
    let least = MIN_STEP_OF_RAYLEIGH * rayleigh;
    if cp.time_step_s < least {
        return Err(fail(
            "time_step_s",
            format!(
                "= {}: must be at least {MIN_STEP_OF_RAYLEIGH:e} of the packing's Rayleigh \
                 time {} (the tool writes 0.2 of it by default)",
                num(cp.time_step_s, "s"),
                num(rayleigh, "s")
            ),
        ));
    }
    Ok(())
}

/// Every particle's centre lies inside the rig, up to its own radius (an
/// overlap with a wall is less than a radius in any packing the tool
/// makes); inside a removed mould, within twice the mould's radius.
fn inside_rig(cp: &Checkpoint) -> Check {
    let w = &cp.world;
    let z_of = |k: usize| w.walls[k].plane_point().map(|p| p.z).unwrap_or(0.0);
    let (z_bottom, z_plate) = (z_of(cp.rig.bottom), z_of(cp.rig.plate));
    let mould = &w.walls[cp.rig.cylinder];
    let rc = match mould.shape {
        WallShape::CylinderInside { radius, .. } => radius,
        _ => f64::INFINITY, // refused by `rig`
    };
    let p = &w.particles;
    for i in 0..p.len() {
        let (x, r) = (p.pos[i], p.radius[i]);
        let rho = (x.x * x.x + x.y * x.y).sqrt();
        let reach = if mould.active { rc + r } else { 2.0 * rc };
        let outside = if rho > reach {
            Some(format!(
                "is {} from the axis: must be within {} (the mould's radius {}{})",
                num(rho, "m"),
                num(reach, "m"),
                num(rc, "m"),
                if mould.active {
                    " plus the particle's radius"
                } else {
                    ", times 2 as the mould is removed"
                }
            ))
        } else if x.z < z_bottom - r || x.z > z_plate + r {
            Some(format!(
                "has z = {}: must be between the bottom ({}) and the plate ({}), \
                 up to the particle's radius {}",
                num(x.z, "m"),
                num(z_bottom, "m"),
                num(z_plate, "m"),
                num(r, "m")
            ))
        } else {
            None
        };
        if let Some(why) = outside {
            return Err(fail(
                format!("world.particles.pos[{i}]"),
                format!("= {} {why}", vector(&x)),
            ));
        }
    }
    Ok(())
}
