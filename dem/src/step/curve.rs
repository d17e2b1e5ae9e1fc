//! A space-filling curve for memory order: the Morton (Z-order) code of the
//! cell a particle lies in, 21 bits per axis.

use crate::math::Vec3;

/// Spread the low 21 bits of `v` to every third bit.
fn spread(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | x << 32) & 0x1f00000000ffff;
    x = (x | x << 16) & 0x1f0000ff0000ff;
    x = (x | x << 8) & 0x100f00f00f00f00f;
    x = (x | x << 4) & 0x10c30c30c30c30c3;
    x = (x | x << 2) & 0x1249249249249249;
    x
}

/// Morton code of the cell `(ix, iy, iz)`.
pub fn morton(ix: u64, iy: u64, iz: u64) -> u64 {
    spread(ix) | spread(iy) << 1 | spread(iz) << 2
}

/// The order of particles along the curve through cells of side `cell`
/// (`perm[k]` is the old index of the particle that goes to place `k`);
/// ties broken by `id`, so the order is unique.
pub fn morton_order(pos: &[Vec3], id: &[u32], cell: f64) -> Vec<usize> {
    let mut lo = pos.first().copied().unwrap_or_else(Vec3::zeros);
    for p in pos {
        lo = lo.inf(p);
    }
    let cell = if cell > 0.0 { cell } else { 1.0 };
    let key = |p: &Vec3| {
        let c = |k: usize| (((p[k] - lo[k]) / cell) as u64).min(0x1f_ffff);
        morton(c(0), c(1), c(2))
    };
    let mut order: Vec<(u64, u32, usize)> = pos
        .iter()
        .zip(id)
        .enumerate()
        .map(|(k, (p, &i))| (key(p), i, k))
        .collect();
    order.sort_unstable();
    order.into_iter().map(|(_, _, k)| k).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn morton_interleaves_bits() {
        assert_eq!(morton(1, 0, 0), 0b001);
        assert_eq!(morton(0, 1, 0), 0b010);
        assert_eq!(morton(0, 0, 1), 0b100);
        assert_eq!(morton(3, 3, 3), 0b111_111);
        assert_eq!(morton(0x1f_ffff, 0, 0), 0x1249249249249249);
    }

    #[test]
    fn order_is_a_permutation_grouping_cells() {
        let pos: Vec<Vec3> = (0..64)
            .map(|k| Vec3::new((k % 4) as f64, ((k / 4) % 4) as f64, (k / 16) as f64) * 1.5)
            .rev()
            .collect();
        let id: Vec<u32> = (0..64).collect();
        let perm = morton_order(&pos, &id, 3.0);
        let mut seen = perm.clone();
        seen.sort_unstable();
        assert_eq!(seen, (0..64).collect::<Vec<_>>());
        // The first 8 places hold the 2 x 2 x 2 spheres of the first cell.
        assert!(perm[..8].iter().all(|&k| pos[k].iter().all(|&c| c < 3.0)));
    }
}
