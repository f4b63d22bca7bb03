//! Benchmarks of the exact minimiser (issue 13): `minimize_unit` and the square root of
//! the minimum, on the exact E_R(n,m)² of two user arrays that the work budget once
//! refused: 6S with σ = 0.001 on sensor c, m = 2 (degree 16, 130-bit coefficients), and
//! `tests/data/budget/family6.toml`, m = 1 (degree 2, 378-bit coefficients). E_R² is
//! computed outside the loop, with a meter that does not refuse.
//!
//! Run with `cargo bench --bench minimize -- --warm-up-time 1 --measurement-time 3 --sample-size 10`.

use criterion::{criterion_group, criterion_main, Criterion};
use redimu::algebra::budget::WorkMeter;
use redimu::analyses::analyze::exact_accuracy_metered;
use redimu::analyses::minimize::minimize_unit;
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let six = std::fs::read_to_string("tests/data/6S.toml").unwrap();
    let six = six.replacen("name = \"c\"", "name = \"c\"\nsigma = 0.001", 1);
    let fam = std::fs::read_to_string("tests/data/budget/family6.toml").unwrap();
    for (what, text, m) in [
        ("6S, sigma 0.001 on c, m = 2", six, 2),
        ("family6, m = 1", fam, 1),
    ] {
        let arr = redimu::array::file::parse_str(&text, "bench.toml").unwrap();
        let report = exact_accuracy_metered(&arr, &mut WorkMeter::unlimited());
        let f = report.unwrap().unwrap().by_failures[m].er2.clone().unwrap();
        c.bench_function(&format!("minimize_unit + sqrt: {what}"), |b| {
            b.iter(|| {
                let mm = minimize_unit(black_box(&f)).unwrap();
                black_box(mm.min_value.map(|v| v.sqrt().unwrap()))
            })
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
