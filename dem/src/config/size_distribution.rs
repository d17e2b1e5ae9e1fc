//! `[particles.size_distribution]`: the sizes of the fill's spheres.
//!
//! ```toml
//! [particles.size_distribution]
//! kind = "spread"      # default: particles.diameter_m (1 + u particles.size_spread), u uniform in [-1, 1]
//! kind = "uniform",   min_m = 0.001, max_m = 0.004          # uniform in d by number
//! kind = "lognormal", d50_m = 0.0025, gsd = 1.3, min_m = 0.001, max_m = 0.004, basis = "mass"
//! kind = "discrete",  diameters_m = [0.002, 0.003], fractions = [0.4, 0.6], basis = "number"
//! ```
//!
//! The fill draws diameters by number ([`NumberSizes`]). A mass basis is
//! converted exactly: a class of mass fraction `w_k` holds a number fraction
//! `n_k = (w_k / d_k^3) / sum_j (w_j / d_j^3)`; a lognormal mass
//! distribution of median `d50` and `sigma = ln gsd` is, by number, the
//! lognormal of the same `sigma` and median `d50 exp(-3 sigma^2)`
//! (Hatch-Choate: `q0(d) ~ q3(d)/d^3`, pointwise, so the truncation to
//! `[min_m, max_m]` carries over unchanged). Documented with the
//! verification in `docs/size-distribution.md`.

// `!(x < y)` is how NaN is rejected along with the out-of-range values.
#![allow(clippy::neg_cmp_op_on_partial_ord)]
// The discrete classes are stored inline (the configuration is `Copy`):
// half a kilobyte, copied once per run.
#![allow(clippy::large_enum_variant)]

use super::validate::Row;
use crate::error::DemError;
use hygrobond_kernel::ValidRange;
use serde::de::Error as _;
use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// Most classes of a discrete distribution.
pub const MAX_CLASSES: usize = 32;

/// A list of at most [`MAX_CLASSES`] numbers (a TOML array), stored inline
/// so that the configuration stays `Copy`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Classes {
    len: usize,
    values: [f64; MAX_CLASSES],
}

impl Classes {
    /// The list of `values`; `None` if longer than [`MAX_CLASSES`].
    pub fn new(values: &[f64]) -> Option<Self> {
        let mut c = Self {
            len: values.len(),
            values: [0.0; MAX_CLASSES],
        };
        c.values.get_mut(..values.len())?.copy_from_slice(values);
        Some(c)
    }
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

impl Serialize for Classes {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.as_slice().serialize(s)
    }
}

impl<'de> Deserialize<'de> for Classes {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        Classes::new(&v).ok_or_else(|| {
            D::Error::custom(format!(
                "{} classes: at most {MAX_CLASSES} are supported",
                v.len()
            ))
        })
    }
}

/// What the fractions of a distribution count.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Basis {
    /// Fractions of the mass (a sieve analysis).
    Mass,
    /// Fractions of the number of spheres.
    Number,
}

/// `particles.size_distribution`.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case", deny_unknown_fields)]
pub enum SizeDistribution {
    /// `particles.diameter_m (1 + u particles.size_spread)`, `u` uniform in
    /// [-1, 1] by number: equal spheres at `size_spread = 0` (the default).
    #[default]
    Spread,
    /// Uniform in the diameter between `min_m` and `max_m`, by number.
    Uniform { min_m: f64, max_m: f64 },
    /// Lognormal of median `d50_m` and geometric standard deviation `gsd`
    /// on the `basis`, truncated to `[min_m, max_m]`.
    Lognormal {
        d50_m: f64,
        gsd: f64,
        min_m: f64,
        max_m: f64,
        basis: Basis,
    },
    /// Diameters `diameters_m` with `fractions` (normalised) on the `basis`.
    Discrete {
        diameters_m: Classes,
        fractions: Classes,
        basis: Basis,
    },
}

const KEY: &str = "particles.size_distribution";

impl SizeDistribution {
    /// The ranges of this distribution's numbers (the rows of
    /// `config::rows`; none for `spread`, whose keys are the section's own).
    pub fn rows(&self) -> Vec<Row> {
        let size = ValidRange::open(0.0, 1.0);
        let row = |key, value, valid| Row {
            key,
            value,
            valid,
            applies: true,
        };
        match *self {
            SizeDistribution::Spread => Vec::new(),
            SizeDistribution::Uniform { min_m, max_m } => vec![
                row("particles.size_distribution.min_m", min_m, size),
                row("particles.size_distribution.max_m", max_m, size),
            ],
            SizeDistribution::Lognormal {
                d50_m,
                gsd,
                min_m,
                max_m,
                ..
            } => vec![
                row("particles.size_distribution.d50_m", d50_m, size),
                // gsd = 1 is a single size: use "spread" or "discrete".
                row(
                    "particles.size_distribution.gsd",
                    gsd,
                    ValidRange::open_closed(1.0, 10.0),
                ),
                row("particles.size_distribution.min_m", min_m, size),
                row("particles.size_distribution.max_m", max_m, size),
            ],
            SizeDistribution::Discrete {
                diameters_m,
                fractions,
                ..
            } => {
                let mut v: Vec<Row> = diameters_m
                    .as_slice()
                    .iter()
                    .map(|&d| row("particles.size_distribution.diameters_m", d, size))
                    .collect();
                v.extend(fractions.as_slice().iter().map(|&f| {
                    row(
                        "particles.size_distribution.fractions",
                        f,
                        ValidRange::closed(0.0, 1.0e12),
                    )
                }));
                v
            }
        }
    }

    /// The checks across values, after [`Self::rows`]: ordered bounds, a
    /// truncation that keeps some probability, lists of one length with a
    /// positive sum, and a ratio of sizes the bond solver covers.
    pub fn check(&self) -> Result<(), DemError> {
        let bad = |k: &str, m: String| Err(DemError::config(format!("{KEY}.{k}"), m));
        match *self {
            SizeDistribution::Spread => Ok(()),
            SizeDistribution::Uniform { min_m, max_m }
            | SizeDistribution::Lognormal { min_m, max_m, .. }
                if !(min_m < max_m) =>
            {
                bad(
                    "min_m",
                    format!("{KEY}.min_m = {min_m} must be below {KEY}.max_m = {max_m}"),
                )
            }
            SizeDistribution::Lognormal { .. } => {
                let n = NumberSizes::new(self, 0.0, 0.0);
                if let NumberSizes::Lognormal { p_lo, p_hi, .. } = n {
                    if !(p_hi - p_lo > 1e-9) {
                        return bad(
                            "d50_m",
                            format!(
                                "the lognormal of {KEY}.d50_m and {KEY}.gsd holds almost no \
                                 spheres (probability {:.1e}) in [{KEY}.min_m, {KEY}.max_m]",
                                p_hi - p_lo
                            ),
                        );
                    }
                }
                self.ratio_check()
            }
            SizeDistribution::Uniform { .. } => self.ratio_check(),
            SizeDistribution::Discrete {
                diameters_m,
                fractions,
                ..
            } => {
                let (d, f) = (diameters_m.as_slice(), fractions.as_slice());
                if d.is_empty() || d.len() != f.len() {
                    return bad(
                        "fractions",
                        format!(
                            "{KEY}.diameters_m has {} values and {KEY}.fractions {}: give one \
                             fraction per diameter (at least one)",
                            d.len(),
                            f.len()
                        ),
                    );
                }
                if !(f.iter().sum::<f64>() > 0.0) {
                    return bad(
                        "fractions",
                        format!("{KEY}.fractions sum to 0: at least one must be positive"),
                    );
                }
                self.ratio_check()
            }
        }
    }

    /// The smallest over the largest diameter at least 0.01, the two-sphere
    /// solvers' range of `Q` (kernel `laplace_young::solve::RADIUS_RATIO_RANGE`).
    fn ratio_check(&self) -> Result<(), DemError> {
        let (lo, hi) = NumberSizes::new(self, 0.0, 0.0).diameter_range();
        let q = lo / hi;
        let valid = hygrobond_kernel::laplace_young::solve::RADIUS_RATIO_RANGE;
        if valid.contains(q) {
            Ok(())
        } else {
            Err(DemError::config(
                KEY,
                format!(
                    "{KEY}: smallest over largest diameter {lo} / {hi} = {q:.4}, below the {} \
                     that the bridge between two spheres is solved for",
                    valid.min
                ),
            ))
        }
    }
}

/// The standard normal CDF.
fn phi(x: f64) -> f64 {
    0.5 * libm::erfc(-x / std::f64::consts::SQRT_2)
}

/// A distribution of diameters by number, ready to sample.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum NumberSizes {
    /// `d (1 + u spread)`, `u` uniform in [-1, 1].
    Spread {
        d: f64,
        spread: f64,
    },
    Uniform {
        min: f64,
        max: f64,
    },
    /// `ln d` normal (`mu`, `sigma`) truncated to `[min, max]`; `p_lo`,
    /// `p_hi` are the normal CDF at the bounds.
    Lognormal {
        mu: f64,
        sigma: f64,
        min: f64,
        max: f64,
        p_lo: f64,
        p_hi: f64,
    },
    /// Diameters and their cumulative number fractions (the last is 1).
    Discrete {
        len: usize,
        d: [f64; MAX_CLASSES],
        cumulative: [f64; MAX_CLASSES],
    },
}

/// Number fractions of discrete classes from fractions on `basis`
/// (normalised to sum 1).
pub fn number_fractions(diameters: &[f64], fractions: &[f64], basis: Basis) -> Vec<f64> {
    let w: Vec<f64> = diameters
        .iter()
        .zip(fractions)
        .map(|(&d, &f)| match basis {
            Basis::Number => f,
            Basis::Mass => f / (d * d * d),
        })
        .collect();
    let sum: f64 = w.iter().sum();
    w.iter().map(|x| x / sum).collect()
}

impl NumberSizes {
    /// The number distribution of `dist` (with the section's `diameter_m`
    /// and `size_spread` for `spread`). Call after [`SizeDistribution::check`].
    pub fn new(dist: &SizeDistribution, diameter_m: f64, size_spread: f64) -> Self {
        match *dist {
            SizeDistribution::Spread => NumberSizes::Spread {
                d: diameter_m,
                spread: size_spread,
            },
            SizeDistribution::Uniform { min_m, max_m } => NumberSizes::Uniform {
                min: min_m,
                max: max_m,
            },
            SizeDistribution::Lognormal {
                d50_m,
                gsd,
                min_m,
                max_m,
                basis,
            } => {
                let sigma = gsd.ln();
                let mu = match basis {
                    Basis::Number => d50_m.ln(),
                    // Hatch-Choate: the number median is d50 exp(-3 sigma^2).
                    Basis::Mass => d50_m.ln() - 3.0 * sigma * sigma,
                };
                NumberSizes::Lognormal {
                    mu,
                    sigma,
                    min: min_m,
                    max: max_m,
                    p_lo: phi((min_m.ln() - mu) / sigma),
                    p_hi: phi((max_m.ln() - mu) / sigma),
                }
            }
            SizeDistribution::Discrete {
                diameters_m,
                fractions,
                basis,
            } => {
                let n = number_fractions(diameters_m.as_slice(), fractions.as_slice(), basis);
                let mut d = [0.0; MAX_CLASSES];
                let mut cumulative = [0.0; MAX_CLASSES];
                let mut acc = 0.0;
                for (k, (&dk, nk)) in diameters_m.as_slice().iter().zip(&n).enumerate() {
                    acc += nk;
                    d[k] = dk;
                    cumulative[k] = acc;
                }
                if let Some(last) = cumulative.get_mut(n.len().wrapping_sub(1)) {
                    *last = 1.0;
                }
                NumberSizes::Discrete {
                    len: n.len(),
                    d,
                    cumulative,
                }
            }
        }
    }

    /// Draw one diameter (m) from a uniform `u` in [0, 1).
    pub fn diameter(&self, u: f64) -> f64 {
        match *self {
            // The same expression as the fill always had (bit-identity).
            NumberSizes::Spread { d, spread } => 2.0 * (0.5 * d * (1.0 + spread * (2.0 * u - 1.0))),
            NumberSizes::Uniform { min, max } => min + (max - min) * u,
            NumberSizes::Lognormal {
                mu,
                sigma,
                min,
                max,
                p_lo,
                p_hi,
            } => {
                // Inverse CDF by bisection in ln d: robust for any truncation.
                let target = p_lo + u * (p_hi - p_lo);
                let (mut lo, mut hi) = (min.ln(), max.ln());
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if phi((mid - mu) / sigma) < target {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                    if hi - lo <= 1e-15 * hi.abs().max(1.0) {
                        break;
                    }
                }
                (0.5 * (lo + hi)).exp().clamp(min, max)
            }
            NumberSizes::Discrete { len, d, cumulative } => {
                let k = cumulative[..len].partition_point(|&c| c <= u).min(len - 1);
                d[k]
            }
        }
    }

    /// The number CDF at diameter `x` (m): the fraction of spheres smaller.
    pub fn cdf(&self, x: f64) -> f64 {
        match *self {
            NumberSizes::Spread { d, spread } => {
                let (lo, hi) = (d * (1.0 - spread), d * (1.0 + spread));
                if hi == lo {
                    return if x < lo { 0.0 } else { 1.0 };
                }
                ((x - lo) / (hi - lo)).clamp(0.0, 1.0)
            }
            NumberSizes::Uniform { min, max } => ((x - min) / (max - min)).clamp(0.0, 1.0),
            NumberSizes::Lognormal {
                mu,
                sigma,
                min,
                max,
                p_lo,
                p_hi,
            } => {
                let x = x.clamp(min, max);
                (phi((x.ln() - mu) / sigma) - p_lo) / (p_hi - p_lo)
            }
            NumberSizes::Discrete { len, d, cumulative } => {
                let mut c = 0.0;
                let mut prev = 0.0;
                for k in 0..len {
                    if d[k] <= x {
                        c += cumulative[k] - prev;
                    }
                    prev = cumulative[k];
                }
                c
            }
        }
    }

    /// The smallest and largest diameter (m).
    pub fn diameter_range(&self) -> (f64, f64) {
        match *self {
            NumberSizes::Spread { d, spread } => (d * (1.0 - spread), d * (1.0 + spread)),
            NumberSizes::Uniform { min, max } | NumberSizes::Lognormal { min, max, .. } => {
                (min, max)
            }
            NumberSizes::Discrete { len, d, .. } => d[..len]
                .iter()
                .fold((f64::INFINITY, 0.0f64), |(l, h), &x| (l.min(x), h.max(x))),
        }
    }

    /// The mean of `d^k` by number (m^k), in closed form.
    pub fn moment(&self, k: i32) -> f64 {
        let kf = k as f64;
        match *self {
            NumberSizes::Spread { d, spread } => {
                let (a, b) = (d * (1.0 - spread), d * (1.0 + spread));
                if b == a {
                    return d.powi(k);
                }
                (b.powi(k + 1) - a.powi(k + 1)) / ((kf + 1.0) * (b - a))
            }
            NumberSizes::Uniform { min, max } => {
                (max.powi(k + 1) - min.powi(k + 1)) / ((kf + 1.0) * (max - min))
            }
            NumberSizes::Lognormal {
                mu,
                sigma,
                min,
                max,
                p_lo,
                p_hi,
            } => {
                // E[d^k] of the truncated lognormal.
                let z = |x: f64| (x.ln() - mu) / sigma - kf * sigma;
                (kf * mu + 0.5 * kf * kf * sigma * sigma).exp() * (phi(z(max)) - phi(z(min)))
                    / (p_hi - p_lo)
            }
            NumberSizes::Discrete { len, d, cumulative } => {
                let mut m = 0.0;
                let mut prev = 0.0;
                for k_ in 0..len {
                    m += (cumulative[k_] - prev) * d[k_].powi(k);
                    prev = cumulative[k_];
                }
                m
            }
        }
    }

    /// The mean sphere volume (m^3).
    pub fn mean_volume_m3(&self) -> f64 {
        std::f64::consts::PI / 6.0 * self.moment(3)
    }
}
