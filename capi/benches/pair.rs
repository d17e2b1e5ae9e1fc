//! Per-pair sizing through the C ABI against the Rust call, and the array
//! calls on 1e6 gaps (the figure the Python benchmark compares with).
//!
//! `cargo bench -p hygrobond-capi --bench pair`
//!
//! The bulk state is the default of `hygrobond uct` at the paper's porosity
//! (S = 0.3, eps = 0.46, t = t63), sized once; gaps cycle through 64 values
//! from an overlap of 0.5 % dp to 90 % of the rupture distance, as the
//! kernel's bond_radius benchmark. `hb_*` are called as C calls them: through
//! their `extern "C"` symbols, not inlined (no LTO across the crate boundary).

use criterion::{criterion_group, criterion_main, Criterion};
use hygrobond_c::*;
use hygrobond_kernel::sizing::{BondInputs, BondSizer, FillingAngleMethod};
use hygrobond_kernel::Validity;
use std::hint::black_box;

fn inputs(method: u32) -> HbBondInputs {
    HbBondInputs {
        saturation: 0.3,
        porosity: 0.46,
        contact_angle_deg: 0.0,
        storage_time_h: 12.0,
        t63_h: 12.0,
        solubility: 1.0,
        temperature_c: 0.0,
        solubility_source: HB_SOLUBILITY_GIVEN,
        method,
        validity: HB_VALIDITY_STRICT,
    }
}

fn rust_sizer(method: FillingAngleMethod) -> BondSizer {
    let i = BondInputs {
        saturation: 0.3,
        porosity: 0.46,
        contact_angle_rad: 0.0,
        storage_time_h: 12.0,
        t63_h: 12.0,
        solubility: 1.0,
        method,
    };
    BondSizer::new(i, Validity::Strict).expect("valid state")
}

fn gaps(rupture: f64, n: usize) -> Vec<f64> {
    (0..n)
        .map(|i| -0.005 + (0.9 * rupture + 0.005) * (i % 64) as f64 / 63.0)
        .collect()
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("capi");
    for (name, m, method) in [
        ("cubic", HB_METHOD_CUBIC, FillingAngleMethod::Cubic),
        ("exact", HB_METHOD_EXACT, FillingAngleMethod::ExactToroidal),
    ] {
        let rust = rust_sizer(method);
        let g = gaps(rust.rupture_gap_ratio, 64);
        let mut sizer = std::ptr::null_mut();
        // SAFETY: valid pointers to locals.
        assert_eq!(
            unsafe { hb_bond_sizer_new(&inputs(m), &mut sizer, std::ptr::null_mut()) },
            HB_OK
        );
        let mut i = 0usize;
        group.bench_function(format!("rust_pair_{name}"), |b| {
            b.iter(|| {
                i = (i + 1) & 63;
                black_box(rust.pair(black_box(g[i])).unwrap())
            })
        });
        group.bench_function(format!("c_pair_{name}"), |b| {
            let mut out = HbPairBond::default();
            b.iter(|| {
                i = (i + 1) & 63;
                let s = unsafe {
                    hb_bond_sizer_pair(sizer, black_box(g[i]), &mut out, std::ptr::null_mut())
                };
                black_box((s, out))
            })
        });
        unsafe { hb_bond_sizer_free(sizer) };
    }
    group.finish();

    // 1e6 gaps: the Rust loop and the C array call, bond radius only.
    let mut group = c.benchmark_group("array_1e6");
    group.sample_size(10);
    let rust = rust_sizer(FillingAngleMethod::Cubic);
    let g = gaps(rust.rupture_gap_ratio, 1_000_000);
    let mut out = vec![0.0; g.len()];
    group.bench_function("rust_loop_cubic", |b| {
        b.iter(|| {
            for (o, &x) in out.iter_mut().zip(&g) {
                *o = rust.pair(x).unwrap().map_or(0.0, |p| p.bond_radius_over_dp);
            }
            black_box(&out);
        })
    });
    let mut sizer = std::ptr::null_mut();
    unsafe { hb_bond_sizer_new(&inputs(HB_METHOD_CUBIC), &mut sizer, std::ptr::null_mut()) };
    group.bench_function("c_bond_radii_cubic", |b| {
        b.iter(|| {
            let s = unsafe {
                hb_bond_sizer_bond_radii(
                    sizer,
                    g.as_ptr(),
                    g.len(),
                    out.as_mut_ptr(),
                    std::ptr::null_mut(),
                )
            };
            black_box((s, &out));
        })
    });
    unsafe { hb_bond_sizer_free(sizer) };
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
