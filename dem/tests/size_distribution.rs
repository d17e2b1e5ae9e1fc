//! `particles.size_distribution`: the configuration (keys, values, ranges
//! refused before any work), the mass-to-number conversion on a hand case,
//! the closed-form moments against quadrature, and the fill's sampled sizes
//! against the requested distribution (Kolmogorov-Smirnov).

use hygrobond_dem::config::size_distribution::{
    number_fractions, Basis, NumberSizes, SizeDistribution,
};
use hygrobond_dem::config::Config;
use hygrobond_dem::experiment::fill::fill_cylinder;

fn load(sets: &[&str]) -> Result<Config, String> {
    let v: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    Config::load(None, &v).map_err(|e| e.to_string())
}

/// Mass to number by hand: classes of 2^-10 m and 2^-9 m (about 1 and
/// 2 mm; powers of two, so that d^3 and w/d^3 are exact) of equal mass
/// hold number fractions in the ratio 2^3 = 8 : 1, so 8/9 and 1/9, each
/// rounded once as the literal is: equal to the last bit.
#[test]
fn mass_fractions_convert_to_number_fractions_exactly() {
    let (d1, d2) = (2f64.powi(-10), 2f64.powi(-9));
    let n = number_fractions(&[d1, d2], &[0.5, 0.5], Basis::Mass);
    assert_eq!(n, vec![8.0 / 9.0, 1.0 / 9.0]);
    // Three classes, mass 1:2:1 at 1, 2, 4 mm: weights 1, 2/8, 1/64,
    // sum 81/64: 64/81, 16/81, 1/81 (all exact in binary but the sums).
    let n = number_fractions(&[0.001, 0.002, 0.004], &[1.0, 2.0, 1.0], Basis::Mass);
    for (got, want) in n.iter().zip([64.0 / 81.0, 16.0 / 81.0, 1.0 / 81.0]) {
        approx::assert_relative_eq!(*got, want, max_relative = 4.0 * f64::EPSILON);
        // 3 roundings
    }
    // Number basis: only normalised.
    assert_eq!(
        number_fractions(&[0.001, 0.002], &[3.0, 1.0], Basis::Number),
        vec![0.75, 0.25]
    );
}

/// A mass-based lognormal is, by number, the lognormal of median
/// d50 exp(-3 sigma^2) (Hatch-Choate): checked by quadrature, the number
/// density times d^3, normalised, has its median at d50 (the mass median).
#[test]
fn a_mass_lognormal_has_its_mass_median_at_d50() {
    let dist = SizeDistribution::Lognormal {
        d50_m: 0.0025,
        gsd: 1.3,
        min_m: 1e-5,
        max_m: 1.0,
        basis: Basis::Mass,
    };
    let n = NumberSizes::new(&dist, 0.0, 0.0);
    // Mass below and above d50 by the midpoint rule in ln d of q0(d) d^3,
    // 20000 intervals on each side of ln d50 (so no interval straddles
    // it): error ~1e-8 relative; tolerance 1e-6.
    let density = |x: f64| {
        let (a, b) = (n.cdf((x - 1e-7).exp()), n.cdf((x + 1e-7).exp()));
        (b - a) / 2e-7 * x.exp().powi(3)
    };
    let mid = |a: f64, b: f64| {
        let m = 20_000;
        let h = (b - a) / m as f64;
        (0..m)
            .map(|k| density(a + h * (k as f64 + 0.5)) * h)
            .sum::<f64>()
    };
    let x50 = 0.0025f64.ln();
    let (below, above) = (mid(1e-5f64.ln(), x50), mid(x50, 0.0));
    approx::assert_relative_eq!(below / (below + above), 0.5, max_relative = 1e-6);
    let (lo, hi) = (1e-5f64.ln(), 0.0f64);
    let m = 20_000;
    let h = (hi - lo) / m as f64;
    // The number mean volume against the same quadrature.
    let mut v3 = 0.0;
    let mut v0 = 0.0;
    for k in 0..m {
        let x = lo + h * (k as f64 + 0.5);
        let (a, b) = (n.cdf((x - 0.5 * h).exp()), n.cdf((x + 0.5 * h).exp()));
        v0 += b - a;
        v3 += (b - a) * x.exp().powi(3);
    }
    approx::assert_relative_eq!(v3 / v0, n.moment(3), max_relative = 1e-6);
}

/// The fill's sizes against the requested number CDF: the
/// Kolmogorov-Smirnov distance of N samples stays below 1.63/sqrt(N), the
/// 1 % critical value (so a correct sampler fails 1 % of the seeds; the
/// seeds are fixed, and pass). Continuous and discrete, both bases.
#[test]
fn the_fill_samples_the_requested_distribution() {
    let cases = [
        SizeDistribution::Lognormal {
            d50_m: 0.0025,
            gsd: 1.3,
            min_m: 0.001,
            max_m: 0.004,
            basis: Basis::Mass,
        },
        SizeDistribution::Lognormal {
            d50_m: 0.002,
            gsd: 1.6,
            min_m: 0.0015,
            max_m: 0.004,
            basis: Basis::Number,
        },
        SizeDistribution::Uniform {
            min_m: 0.001,
            max_m: 0.003,
        },
    ];
    let n = 4000;
    for (k, dist) in cases.iter().enumerate() {
        let sizes = NumberSizes::new(dist, 0.0, 0.0);
        let f = fill_cylinder(n, &sizes, 0.05, 11 + k as u64);
        let mut d: Vec<f64> = f.radii.iter().map(|r| 2.0 * r).collect();
        d.sort_by(f64::total_cmp);
        let mut ks: f64 = 0.0;
        for (i, x) in d.iter().enumerate() {
            let c = sizes.cdf(*x);
            ks = ks
                .max((c - i as f64 / n as f64).abs())
                .max(((i + 1) as f64 / n as f64 - c).abs());
        }
        let critical = 1.63 / (n as f64).sqrt();
        assert!(ks < critical, "{dist:?}: KS {ks} >= {critical}");
        let (lo, hi) = sizes.diameter_range();
        assert!(d[0] >= lo && d[n - 1] <= hi);
    }
    // Discrete, mass basis: each class's count against its number
    // fraction, within 4 binomial standard deviations.
    let dist = SizeDistribution::Discrete {
        diameters_m: hygrobond_dem::config::size_distribution::Classes::new(&[0.002, 0.003, 0.004])
            .unwrap(),
        fractions: hygrobond_dem::config::size_distribution::Classes::new(&[0.2, 0.3, 0.5])
            .unwrap(),
        basis: Basis::Mass,
    };
    let sizes = NumberSizes::new(&dist, 0.0, 0.0);
    let f = fill_cylinder(n, &sizes, 0.05, 5);
    let p = number_fractions(&[0.002, 0.003, 0.004], &[0.2, 0.3, 0.5], Basis::Mass);
    for (dk, pk) in [0.002, 0.003, 0.004].iter().zip(&p) {
        let count = f.radii.iter().filter(|r| 2.0 * **r == *dk).count() as f64;
        let sd = (n as f64 * pk * (1.0 - pk)).sqrt();
        assert!((count - n as f64 * pk).abs() < 4.0 * sd, "{dk}: {count}");
    }
}

/// The TOML forms load; values, keys and combinations are refused before
/// any work, naming the key.
#[test]
fn the_configuration_is_validated_naming_the_keys() {
    let c = load(&[
        "particles.size_distribution={kind=\"lognormal\",d50_m=0.0025,gsd=1.3,min_m=0.001,max_m=0.004,basis=\"mass\"}",
    ])
    .unwrap();
    assert!(matches!(
        c.packing.particles.size_distribution,
        SizeDistribution::Lognormal {
            basis: Basis::Mass,
            ..
        }
    ));
    let text = "[particles.size_distribution]\nkind = \"discrete\"\ndiameters_m = [0.002, 0.004]\nfractions = [1, 3]\nbasis = \"number\"\n";
    let c = Config::load(Some(text), &[]).unwrap();
    let n = c.packing.particles.number_sizes();
    approx::assert_relative_eq!(
        n.moment(1),
        0.25 * 0.002 + 0.75 * 0.004,
        max_relative = 1e-15
    );
    // The default round-trips and is "spread".
    let d = Config::default();
    assert_eq!(Config::load(Some(&d.to_toml()), &[]).unwrap(), d);
    for (set, words) in [
        (
            "particles.size_distribution={kind=\"uniform\",min_m=0.003,max_m=0.002}",
            "particles.size_distribution.min_m",
        ),
        (
            "particles.size_distribution={kind=\"uniform\",min_m=-1,max_m=0.002}",
            "particles.size_distribution.min_m",
        ),
        (
            "particles.size_distribution={kind=\"lognormal\",d50_m=0.0025,gsd=1.0,min_m=0.001,max_m=0.004,basis=\"mass\"}",
            "particles.size_distribution.gsd",
        ),
        (
            "particles.size_distribution={kind=\"lognormal\",d50_m=0.0025,gsd=1.3,min_m=0.001,max_m=0.004}",
            "basis",
        ),
        (
            "particles.size_distribution={kind=\"lognormal\",d50_m=0.0025,gsd=1.3,min_m=0.001,max_m=0.004,basis=\"volume\"}",
            "volume",
        ),
        (
            "particles.size_distribution={kind=\"uniform\",min_m=0.001,max_m=0.004,gsd=2}",
            "gsd",
        ),
        (
            "particles.size_distribution={kind=\"bimodal\"}",
            "bimodal",
        ),
        (
            "particles.size_distribution={kind=\"discrete\",diameters_m=[0.002],fractions=[0.5,0.5],basis=\"mass\"}",
            "particles.size_distribution.fractions",
        ),
        (
            "particles.size_distribution={kind=\"discrete\",diameters_m=[0.002,0.003],fractions=[0,0],basis=\"mass\"}",
            "particles.size_distribution.fractions",
        ),
        (
            "particles.size_distribution={kind=\"discrete\",diameters_m=[0.002,nan],fractions=[1,1],basis=\"mass\"}",
            "particles.size_distribution.diameters_m",
        ),
        (
            "particles.size_distribution={kind=\"uniform\",min_m=0.00001,max_m=0.004}",
            "0.01",
        ),
        (
            "particles.size_distribution={kind=\"lognormal\",d50_m=0.0025,gsd=1.05,min_m=0.009,max_m=0.01,basis=\"number\"}",
            "almost no",
        ),
    ] {
        let e = load(&[set]).unwrap_err();
        assert!(e.contains(words), "{set}: {e}");
    }
    // size_spread belongs to "spread" only.
    let e = load(&[
        "particles.size_spread=0.1",
        "particles.size_distribution={kind=\"uniform\",min_m=0.001,max_m=0.004}",
    ])
    .unwrap_err();
    assert!(e.contains("particles.size_spread"), "{e}");
}

/// `size_spread` keeps drawing `d (1 + u spread)` from the same numbers as
/// before, and the default is monodisperse: every radius exactly d/2.
#[test]
fn the_spread_and_the_default_are_unchanged() {
    let c = Config::default();
    let n = c.packing.particles.number_sizes();
    let f = fill_cylinder(200, &n, 0.03, 1);
    assert!(f.radii.iter().all(|&r| r == 0.003));
    let sizes = NumberSizes::Spread {
        d: 0.006,
        spread: 0.1,
    };
    for u in [0.0, 0.25, 0.5, 0.9999] {
        let old = 0.5 * 0.006 * (1.0 + 0.1 * (2.0 * u - 1.0));
        assert_eq!(0.5 * sizes.diameter(u), old);
    }
}
