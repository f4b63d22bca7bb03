//! Benchmarks of `redimu check`: deciding the committed claims files in process (the
//! literature's seventeen seeded searches included).
//! Run: `cargo bench --bench claims` (figures in docs/performance.md).

use criterion::{criterion_group, criterion_main, Criterion};
use redimu::claims::user::check_str;
use std::path::Path;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("check");
    g.sample_size(10)
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(10));
    for (name, src) in [
        (
            "proofs/literature.toml",
            include_str!("../proofs/literature.toml"),
        ),
        ("proofs/tm296.toml", include_str!("../proofs/tm296.toml")),
    ] {
        g.bench_function(name, |b| {
            b.iter(|| check_str(src, name, Path::new("proofs")).expect("decided"))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
