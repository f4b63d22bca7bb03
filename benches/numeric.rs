//! Benchmarks of the float path. Run: `cargo bench --bench numeric`
//! (figures recorded in docs/numeric.md).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use redimu::numeric::{failures_all, simulate, LstsqOptions, SimConfig};
use std::time::Duration;

fn six_s(s2: f64) -> Vec<[f64; 3]> {
    let s = s2.sqrt();
    let c = (1.0 - s2).sqrt();
    vec![
        [s, 0.0, c],
        [-s, 0.0, c],
        [c, s, 0.0],
        [c, -s, 0.0],
        [0.0, c, s],
        [0.0, c, -s],
    ]
}

/// 10⁶ single-fault 6S trials at one bias: χ² detection and GLT isolation.
fn bench_simulate(c: &mut Criterion) {
    let ax = six_s((5.0 - 5f64.sqrt()) / 10.0);
    let mut cfg = SimConfig::new(&ax, 42);
    cfg.trials = 1_000_000;
    cfg.biases = vec![4.0];
    c.bench_function("simulate 6S 1e6 trials k=1 b=4", |b| {
        b.iter(|| simulate(black_box(&cfg)).unwrap())
    });
    cfg.biases = vec![0.0];
    c.bench_function("simulate 6S 1e6 trials b=0 (false alarms)", |b| {
        b.iter(|| simulate(black_box(&cfg)).unwrap())
    });
}

/// E_R(6, m), m = 0..=3, at 50 angles in (0°, 90°): 50 × 42 thin SVDs.
fn bench_cross_check(c: &mut Criterion) {
    let arrays: Vec<Vec<[f64; 3]>> = (1..=50)
        .map(|i| {
            let alpha = (i as f64) * std::f64::consts::FRAC_PI_2 / 51.0;
            six_s(alpha.sin().powi(2))
        })
        .collect();
    let opts = LstsqOptions::default();
    c.bench_function("E_R(6, 0..=3) of 6S at 50 angles", |b| {
        b.iter(|| {
            arrays
                .iter()
                .map(|ax| failures_all(black_box(ax), &opts).unwrap())
                .collect::<Vec<_>>()
        })
    });
}

fn config() -> Criterion {
    Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
}

criterion_group! {
    name = benches;
    config = config();
    targets = bench_simulate, bench_cross_check
}
criterion_main!(benches);
