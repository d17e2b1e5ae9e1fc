//! What the silo measures in its bed: the fill height, the bulk density,
//! and the stress profile in horizontal slices (the wall's normal stress,
//! the bulk's vertical and horizontal stresses and their ratio, Janssen's
//! lateral pressure ratio).
//!
//! The forces are those of the contacts, bonds and walls as the step
//! computes them, each evaluated once more on a copy of its history (the
//! world is not changed): at rest, the forces of the last step.

use super::geometry::{radial, Geometry, SiloWalls};
use crate::law::{BondEvent, CoeffTable};
use crate::math::Vec3;
use crate::state::WallShape;
use crate::step::accumulate::Interaction;
use crate::step::interactions::{BondConstants, Bonds, SphereContacts, WallContactsOf};
use crate::step::World;
use serde::{Deserialize, Serialize};

/// One slice of the stress profile (CSV columns, stable: S2 reads them).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ProfileRow {
    /// Height of the slice's middle above the outlet plane (m).
    pub z_m: f64,
    /// The side walls' (cylinder, hopper face) normal contact forces on the
    /// particles whose centre lies in the slice, over the slice's wall area (Pa).
    pub wall_normal_stress_pa: f64,
    /// The side walls' tangential contact forces on those particles along the
    /// wall's upward meridian (the cylinder's +z), over the same area (Pa):
    /// the wall shear that carries the bed's weight, positive upwards.
    pub wall_shear_stress_pa: f64,
    /// Slice average of the particle stress `sigma_zz` (Pa, compression > 0).
    pub vertical_stress_pa: f64,
    /// Slice average of `sigma_rr` (each particle's own radial direction) (Pa).
    pub horizontal_stress_pa: f64,
    /// `horizontal / vertical` (empty where the vertical stress is not positive).
    pub lateral_ratio: Option<f64>,
    /// Particles whose centre lies in the slice.
    pub particles: usize,
}

/// Height of the bed's surface above the outlet plane (m): the mean, over
/// columns of 2 d x 2 d inside 0.8 of the radius, of the highest sphere
/// top in each column that holds one.
pub fn fill_height(world: &World, g: &Geometry) -> f64 {
    let p = &world.particles;
    if p.is_empty() {
        return 0.0;
    }
    let d = 2.0 * p.radius.iter().cloned().fold(0.0, f64::max);
    let reach = 0.8 * g.radius;
    let n = ((2.0 * reach) / (2.0 * d)).ceil().max(1.0) as usize;
    let mut top = vec![f64::NEG_INFINITY; n * n];
    for (x, r) in p.pos.iter().zip(&p.radius) {
        if x.x * x.x + x.y * x.y > reach * reach {
            continue;
        }
        let i = (((x.x + reach) / (2.0 * d)) as usize).min(n - 1);
        let j = (((x.y + reach) / (2.0 * d)) as usize).min(n - 1);
        top[j * n + i] = top[j * n + i].max(x.z + r);
    }
    let tops: Vec<f64> = top.into_iter().filter(|t| t.is_finite()).collect();
    if tops.is_empty() {
        return 0.0;
    }
    tops.iter().sum::<f64>() / tops.len() as f64
}

/// Bulk density (kg/m^3) in the band from 0.2 to 0.8 of the fill height
/// `h` over the whole cross-section (wall zones included), counting each
/// sphere by its centre (unbiased inside a bed).
pub fn bulk_density(world: &World, g: &Geometry, h: f64) -> f64 {
    let (lo, hi) = (0.2 * h, 0.8 * h);
    let p = &world.particles;
    let mass: f64 = p
        .pos
        .iter()
        .zip(&p.mass)
        .filter(|(x, _)| x.z >= lo && x.z < hi)
        .map(|(_, m)| m)
        .sum();
    let v = g.volume_below(hi) - g.volume_below(lo);
    if v > 0.0 {
        mass / v
    } else {
        0.0
    }
}

/// Per particle: the sums of its contacts' `b (x) f` (branch from its centre
/// to the contact point, force on it) for zz and rr, and its side-wall
/// normal and upward shear forces.
#[derive(Debug, Clone, Copy, Default)]
struct Sums {
    zz: f64,
    rr: f64,
    wall_normal: f64,
    wall_shear: f64,
}

fn add(s: &mut Sums, x: &Vec3, b: Vec3, f: Vec3) {
    let er = radial(x);
    s.zz += b.z * f.z;
    s.rr += b.dot(&er) * f.dot(&er);
}

/// The stress profile in slices of `slice` (m) from the outlet plane to
/// the fill height `h`. Compression is positive: `sigma = -(1/V) sum b (x) f`
/// (Love-Weber) over the particles whose centre lies in the slice, `V` the
/// slice's volume of the silo.
pub fn profile(
    world: &World,
    g: &Geometry,
    walls: &SiloWalls,
    slice: f64,
    h: f64,
) -> Vec<ProfileRow> {
    let p = &world.particles;
    let n = p.len();
    let mut sums = vec![Sums::default(); n];
    let view = p.view();
    let coeffs = CoeffTable::new(&world.materials);
    let dt = 1e-12; // only the history's increment uses it: negligible
    let contacts = SphereContacts {
        view,
        coeffs: &coeffs,
        model: world.contact_model,
        dt,
    };
    let store = &world.contacts;
    for (k, (pair, hist)) in store.pairs.iter().zip(&store.histories).enumerate() {
        let (mut pc, mut hc) = (*pair, *hist);
        let Some(((i, j), out)) = contacts.eval(k, (&mut pc, &mut hc)) else {
            continue;
        };
        let (i, j) = (i as usize, j as usize);
        let d = p.pos[j] - p.pos[i];
        let dist = d.norm();
        let nrm = d / dist;
        let overlap = p.radius[i] + p.radius[j] - dist;
        let xc = p.pos[i] + nrm * (p.radius[i] - 0.5 * overlap);
        let fi = out.force_i;
        add(&mut sums[i], &p.pos[i], xc - p.pos[i], fi);
        add(&mut sums[j], &p.pos[j], xc - p.pos[j], -fi);
    }
    if let Some(law) = world.bond_law() {
        let bonds = Bonds { view, law, dt };
        for (k, b) in world.bonds().iter().enumerate() {
            if !b.state.is_intact() {
                continue;
            }
            let c = BondConstants::new(&view, &coeffs, law, b);
            let (mut bc, mut ev) = (*b, BondEvent::default());
            let Some(((i, j), out)) = bonds.eval(k, ((&mut bc, &c), &mut ev)) else {
                continue;
            };
            let (i, j) = (i as usize, j as usize);
            let xc = 0.5 * (p.pos[i] + p.pos[j]);
            add(&mut sums[i], &p.pos[i], xc - p.pos[i], out.force_i);
            add(&mut sums[j], &p.pos[j], xc - p.pos[j], -out.force_i);
        }
    }
    for (w, wall) in world.walls.iter().enumerate() {
        if !wall.active {
            continue;
        }
        let side = w == walls.cylinder
            || (w == walls.hopper
                && matches!(wall.shape, WallShape::Hopper { cos_a, .. } if cos_a > 0.0));
        let law = WallContactsOf {
            view,
            coeffs: &coeffs,
            model: world.contact_model,
            dt,
            wall: *wall,
        };
        for (i, c) in world.wall_contacts.of(w).iter().enumerate() {
            let mut cc = *c;
            let Some((_, out)) = law.eval(i, &mut cc) else {
                continue;
            };
            let Some((overlap, nrm)) = wall.contact(&p.pos[i], p.radius[i]) else {
                continue;
            };
            let b = nrm * (p.radius[i] - overlap);
            add(&mut sums[i], &p.pos[i], b, out.force);
            if side {
                // The normal force the wall takes: the part of the wall's
                // force on the particle against the normal towards the wall.
                sums[i].wall_normal += -out.force.dot(&nrm);
                // The shear: the tangential part along the wall's upward
                // meridian (e_z without its normal part).
                let up = Vec3::new(0.0, 0.0, 1.0);
                let meridian = up - nrm * up.dot(&nrm);
                let len = meridian.norm();
                if len > 0.0 {
                    let ft = out.force - nrm * out.force.dot(&nrm);
                    sums[i].wall_shear += ft.dot(&(meridian / len));
                }
            }
        }
    }
    let slices = (h / slice).ceil().max(1.0) as usize;
    let mut rows = Vec::with_capacity(slices);
    let mut acc = vec![(Sums::default(), 0usize); slices];
    for (i, x) in p.pos.iter().enumerate() {
        if x.z < 0.0 || x.z >= slices as f64 * slice {
            continue;
        }
        let k = ((x.z / slice) as usize).min(slices - 1);
        acc[k].0.zz += sums[i].zz;
        acc[k].0.rr += sums[i].rr;
        acc[k].0.wall_normal += sums[i].wall_normal;
        acc[k].0.wall_shear += sums[i].wall_shear;
        acc[k].1 += 1;
    }
    for (k, (s, count)) in acc.into_iter().enumerate() {
        let (z1, z2) = (k as f64 * slice, (k + 1) as f64 * slice);
        let v = g.volume_below(z2) - g.volume_below(z1);
        let wall_area = side_wall_area(g, z1, z2);
        let vertical = -s.zz / v;
        let horizontal = -s.rr / v;
        rows.push(ProfileRow {
            z_m: 0.5 * (z1 + z2),
            wall_normal_stress_pa: if wall_area > 0.0 {
                s.wall_normal / wall_area
            } else {
                0.0
            },
            wall_shear_stress_pa: if wall_area > 0.0 {
                s.wall_shear / wall_area
            } else {
                0.0
            },
            vertical_stress_pa: vertical,
            horizontal_stress_pa: horizontal,
            lateral_ratio: (vertical > 0.0).then(|| horizontal / vertical),
            particles: count,
        });
    }
    rows
}

/// Area of the side walls (the cylinder and a conical hopper's face, not a
/// flat floor) between heights `z1 < z2` (m^2).
pub fn side_wall_area(g: &Geometry, z1: f64, z2: f64) -> f64 {
    let pi = std::f64::consts::PI;
    let hc = g.hopper_height;
    let cyl = 2.0 * pi * g.radius * (z2.max(hc) - z1.max(hc));
    let (a, b) = (z1.min(hc), z2.min(hc));
    let cone = if b > a {
        let (r1, r2) = (g.section_radius(a), g.section_radius(b));
        pi * (r1 + r2) * ((b - a).powi(2) + (r2 - r1).powi(2)).sqrt()
    } else {
        0.0
    };
    cyl + cone
}

/// The middle of the fill: the slices whose middle lies between 0.25 and
/// 0.75 of the fill height `h` and above the hopper.
fn middle_of_fill<'a>(
    rows: &'a [ProfileRow],
    g: &Geometry,
    h: f64,
) -> impl Iterator<Item = &'a ProfileRow> {
    let floor = g.hopper_height;
    rows.iter()
        .filter(move |r| r.z_m >= 0.25 * h && r.z_m <= 0.75 * h && r.z_m >= floor)
}

/// The mean lateral ratio over the middle of the fill
/// ([`middle_of_fill`]); `None` if no slice there has one.
pub fn mean_lateral_ratio(rows: &[ProfileRow], g: &Geometry, h: f64) -> Option<f64> {
    let k: Vec<f64> = middle_of_fill(rows, g, h)
        .filter_map(|r| r.lateral_ratio)
        .collect();
    (!k.is_empty()).then(|| k.iter().sum::<f64>() / k.len() as f64)
}

/// The wall friction mobilised over the middle of the fill
/// ([`middle_of_fill`]): the side walls' upward shear over their normal
/// force, summed over those slices (`sum tau_w / sum sigma_w`, each slice
/// weighted by its wall area, equal for the cylinder); `None` without a
/// normal force there. Janssen's solution assumes it equals the wall's
/// friction coefficient (full mobilisation).
pub fn mobilised_wall_friction(rows: &[ProfileRow], g: &Geometry, h: f64) -> Option<f64> {
    let (mut tau, mut sigma) = (0.0, 0.0);
    for r in middle_of_fill(rows, g, h) {
        tau += r.wall_shear_stress_pa;
        sigma += r.wall_normal_stress_pa;
    }
    (sigma > 0.0).then(|| tau / sigma)
}

/// The wall state of a fill of height `h`: the mean lateral ratio `K` and
/// the mobilised wall friction over its middle
/// ([`mean_lateral_ratio`], [`mobilised_wall_friction`]).
pub fn wall_state(rows: &[ProfileRow], g: &Geometry, h: f64) -> (Option<f64>, Option<f64>) {
    (
        mean_lateral_ratio(rows, g, h),
        mobilised_wall_friction(rows, g, h),
    )
}
