//! Benchmarks of `redimu analyze`'s float sweep and exact path.
//! Run: `cargo bench --bench analyze` (figures in docs/performance.md).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use redimu::numeric::sweep::{sweep, SweepInput, SweepOptions};
use std::time::Duration;

/// n axes spread over the sphere (a Fibonacci lattice on the upper half).
fn spread(n: usize) -> Vec<[f64; 3]> {
    let g = std::f64::consts::PI * (3.0 - 5f64.sqrt());
    (0..n)
        .map(|i| {
            let z = 1.0 - (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let p = g * i as f64;
            [r * p.cos(), r * p.sin(), z]
        })
        .collect()
}

/// 32 three-axis IMUs, each a rotated orthogonal triad.
fn imus(k: usize) -> Vec<[f64; 3]> {
    let mut out = Vec::new();
    for i in 0..k {
        let (a, b) = (0.37 * i as f64, 0.61 * i as f64);
        let (ca, sa, cb, sb) = (a.cos(), a.sin(), b.cos(), b.sin());
        // R = Rz(a) Rx(b)
        out.push([ca, sa, 0.0]);
        out.push([-sa * cb, ca * cb, sb]);
        out.push([sa * sb, -ca * sb, cb]);
    }
    out
}

fn bench(c: &mut Criterion) {
    let opts = SweepOptions::default();
    let a16 = spread(16);
    let w16 = vec![1.0; 16];
    c.bench_function(
        "f64 sweep, 16 sensors, every m = 0..=13 (65 399 sets)",
        |b| {
            b.iter(|| {
                (0..=13)
                    .map(|m| {
                        let inp = SweepInput {
                            unit: black_box(&a16),
                            sigma: &w16,
                            exact: None,
                        };
                        sweep(&inp, m, &opts).sum_et2
                    })
                    .sum::<f64>()
            })
        },
    );
    let a96 = imus(32);
    let w96 = vec![1.0; 96];
    c.bench_function(
        "f64 sweep, 96 sensors (32 IMUs), m = 0..=3 (147 537 sets)",
        |b| {
            b.iter(|| {
                (0..=3)
                    .map(|m| {
                        let inp = SweepInput {
                            unit: black_box(&a96),
                            sigma: &w96,
                            exact: None,
                        };
                        sweep(&inp, m, &opts).sum_et2
                    })
                    .sum::<f64>()
            })
        },
    );
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/oct8.toml");
    let arr = redimu::array::file::read(std::path::Path::new(path)).unwrap();
    let mut g = c.benchmark_group("exact");
    g.sample_size(10).measurement_time(Duration::from_secs(5));
    g.bench_function(
        "exact analyze, 8 exact sensors (oct8.toml), every m, reliability, exact FDI k <= 3",
        |b| {
            b.iter(|| {
                redimu::analyses::analyze::analyze(black_box(&arr), &Default::default()).unwrap()
            })
        },
    );
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/ico_dodeca16.toml");
    let arr16 = redimu::array::file::read(std::path::Path::new(path)).unwrap();
    g.bench_function(
        "exact analyze, 16 exact sensors (ico_dodeca16.toml), every m, reliability, exact FDI k <= 2",
        |b| {
            b.iter(|| {
                redimu::analyses::analyze::analyze(black_box(&arr16), &Default::default()).unwrap()
            })
        },
    );
    g.finish();
    // The 10-sensor parametric family (issue #12): every m exact, minimisers included.
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/families/6S_tetra.toml"
    );
    let fam = redimu::array::file::read(std::path::Path::new(path)).unwrap();
    let mut g = c.benchmark_group("family");
    g.sample_size(10).measurement_time(Duration::from_secs(60));
    g.bench_function(
        "exact analyze, 6S + tetrahedron (families/6S_tetra.toml), every m with its minimisers",
        |b| {
            b.iter(|| {
                redimu::analyses::analyze::analyze(black_box(&fam), &Default::default()).unwrap()
            })
        },
    );
    g.finish();
    let cone = redimu::array::file::parse_str(
        "[[cone]]\nname = \"k\"\nn = 100\nhalf_angle_deg = 54.7356\n",
        "cone100.toml",
    )
    .unwrap();
    let mut g = c.benchmark_group("float");
    g.sample_size(10).measurement_time(Duration::from_secs(20));
    g.bench_function(
        "f64 analyze, a cone of 100 sensors, default options (every m)",
        |b| {
            b.iter(|| {
                redimu::analyses::analyze::analyze(black_box(&cone), &Default::default()).unwrap()
            })
        },
    );
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
