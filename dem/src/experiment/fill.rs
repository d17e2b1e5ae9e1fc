//! Filling a cylinder with spheres without overlaps: random sequential
//! addition from a seeded ChaCha8 generator (the same seed gives the same
//! packing on every platform), in a column tall enough for the loose fill.

use crate::config::size_distribution::NumberSizes;
use crate::math::Vec3;
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A loose, overlap-free fill: centres and radii.
pub struct Fill {
    pub centres: Vec<Vec3>,
    pub radii: Vec<f64>,
    /// Top of the filled column (m).
    pub height: f64,
}

/// Solid fraction of the loose random fill; random sequential addition
/// jams near 0.38, so 0.30 leaves room for every sphere to find a place fast.
pub const LOOSE_FRACTION: f64 = 0.30;

/// Fill `count` spheres with diameters drawn from `sizes` (one uniform
/// number each, first all sizes, then the positions) into the cylinder of
/// inner radius `cyl_radius` from `z = 0`, sorted by height (bottom first).
pub fn fill_cylinder(count: usize, sizes: &NumberSizes, cyl_radius: f64, seed: u64) -> Fill {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let radii: Vec<f64> = (0..count)
        .map(|_| 0.5 * sizes.diameter(rng.random::<f64>()))
        .collect();
    let volume: f64 = radii
        .iter()
        .map(|r| 4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
        .sum();
    let area = std::f64::consts::PI * cyl_radius * cyl_radius;
    let r_max = radii.iter().cloned().fold(0.0, f64::max);
    let height = (volume / (LOOSE_FRACTION * area)).max(4.0 * r_max);
    // Grid of cell size 2 r_max for overlap checks.
    let cell = 2.0 * r_max;
    let nx = ((2.0 * cyl_radius) / cell).ceil() as usize + 1;
    let nz = (height / cell).ceil() as usize + 1;
    let mut grid: Vec<Vec<u32>> = vec![Vec::new(); nx * nx * nz];
    let key = |p: &Vec3| -> (usize, usize, usize) {
        (
            (((p.x + cyl_radius) / cell) as usize).min(nx - 1),
            (((p.y + cyl_radius) / cell) as usize).min(nx - 1),
            ((p.z / cell) as usize).min(nz - 1),
        )
    };
    let mut centres: Vec<Vec3> = Vec::with_capacity(count);
    let mut placed_radii = Vec::with_capacity(count);
    let mut extra = 0.0;
    for &r in &radii {
        let mut attempts = 0u64;
        loop {
            attempts += 1;
            if attempts % 100_000 == 0 {
                extra += r; // crowded: let the column grow a little
            }
            let reach = cyl_radius - r;
            let (x, y) = loop {
                let x = (2.0 * rng.random::<f64>() - 1.0) * reach;
                let y = (2.0 * rng.random::<f64>() - 1.0) * reach;
                if x * x + y * y <= reach * reach {
                    break (x, y);
                }
            };
            let z = r + rng.random::<f64>() * (height + extra - 2.0 * r);
            let c = Vec3::new(x, y, z);
            let (kx, ky, kz) = key(&c);
            let mut free = true;
            'search: for gz in kz.saturating_sub(1)..=(kz + 1).min(nz - 1) {
                for gy in ky.saturating_sub(1)..=(ky + 1).min(nx - 1) {
                    for gx in kx.saturating_sub(1)..=(kx + 1).min(nx - 1) {
                        for &o in &grid[(gz * nx + gy) * nx + gx] {
                            let o = o as usize;
                            let min = r + placed_radii[o];
                            if (centres[o] - c).norm_squared() < min * min {
                                free = false;
                                break 'search;
                            }
                        }
                    }
                }
            }
            if free {
                grid[(kz * nx + ky) * nx + kx].push(centres.len() as u32);
                centres.push(c);
                placed_radii.push(r);
                break;
            }
        }
    }
    // Bottom first: memory order follows height.
    let mut order: Vec<usize> = (0..count).collect();
    order.sort_by(|&a, &b| centres[a].z.total_cmp(&centres[b].z));
    Fill {
        centres: order.iter().map(|&k| centres[k]).collect(),
        radii: order.iter().map(|&k| placed_radii[k]).collect(),
        height: height + extra,
    }
}
