//! Benchmarks of issue 3 (accuracy) and of the whole ledger:
//! (a) every closed form E_R(n,m)², its minimisers, minimum and singular
//!     angles for the five skewed systems, every m: once with the float
//!     cross-check (`accuracy`, what `redimu accuracy` runs) and once exact
//!     only (`accuracy_exact`); the arrays are built outside the loop;
//! (b) `redimu::claims::registry::verify(None)`, all 87 claims.
//!
//! Run with `cargo bench --bench accuracy -- --warm-up-time 1 --measurement-time 3 --sample-size 10`.

use criterion::{criterion_group, criterion_main, Criterion};
use redimu::analyses::accuracy_report::{accuracy, accuracy_exact};
use redimu::array::system;
use redimu::array::systems::SKEWED_NAMES;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let arrays: Vec<_> = SKEWED_NAMES.iter().map(|s| system(s).unwrap()).collect();
    c.bench_function("accuracy: five skewed systems, exact + float check", |b| {
        b.iter(|| {
            for a in &arrays {
                black_box(accuracy(black_box(a)).unwrap());
            }
        })
    });
    c.bench_function("accuracy: five skewed systems, exact only", |b| {
        b.iter(|| {
            for a in &arrays {
                black_box(accuracy_exact(black_box(a)).unwrap());
            }
        })
    });
    for a in &arrays {
        c.bench_function(&format!("accuracy_exact: {}", a.name), |b| {
            b.iter(|| black_box(accuracy_exact(black_box(a)).unwrap()))
        });
    }
    c.bench_function("ledger: verify(None), 87 claims", |b| {
        b.iter(|| black_box(redimu::claims::registry::verify(None).unwrap()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
