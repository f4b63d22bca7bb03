//! Benchmarks of `redimu optimize`: one objective evaluation with its gradient, whole
//! searches, the rigid-triad search (`optimize FILE --rigid`), and the table of
//! docs/optimal-arrays.md.
//! Run: `cargo bench --bench optimize` (figures in docs/performance.md).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use rand::SeedableRng;
use redimu::analyses::design::report::{run, Request};
use redimu::analyses::design::search::random_axes;
use redimu::analyses::design::{FailureTable, Objective, SearchOptions};
use std::time::Duration;

fn search(n: usize, objective: &str, starts: usize) -> f64 {
    let req = Request {
        objective: Objective::parse(objective).unwrap(),
        n,
        given: Vec::new(),
        options: SearchOptions {
            starts,
            seed: 1,
            max_iters: 300,
        },
    };
    run(&req, &mut |_, _| {}).unwrap().result.value
}

fn bench(c: &mut Criterion) {
    let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(7);
    let a10 = random_axes(&mut rng, 10);
    for text in ["er(2)", "worst(2)", "parity"] {
        let o = Objective::parse(text).unwrap();
        let table = FailureTable::new(10, o.max_failures(10)).unwrap();
        let mut g = vec![[0.0; 3]; 10];
        c.bench_function(&format!("value and gradient, n = 10, {text}"), |b| {
            b.iter(|| {
                g.iter_mut().for_each(|x| *x = [0.0; 3]);
                black_box(o.value_grad(&table, black_box(&a10), 1e3, Some(&mut g)))
            })
        });
    }
    let mut group = c.benchmark_group("search");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(5));
    for (n, text) in [(6, "er(1)"), (6, "parity"), (10, "er(2)"), (10, "worst(2)")] {
        group.bench_function(format!("n = {n}, {text}, 32 starts"), |b| {
            b.iter(|| black_box(search(n, text, 32)))
        });
    }
    // optimize FILE --rigid: one rotation per triad of the four-IMU example, then the
    // free-axis search of the same n it is compared with (both searches are timed).
    let imu4 = redimu::array::file::read(std::path::Path::new("tests/data/imu4_groups.toml"))
        .expect("tests/data/imu4_groups.toml reads");
    for text in ["parts(1)", "parity"] {
        let objective = Objective::parse(text).unwrap();
        let options = SearchOptions {
            starts: 16,
            seed: 1,
            max_iters: 300,
        };
        group.bench_function(
            format!("--rigid, four IMUs (n = 12), {text}, 16 starts"),
            |b| {
                b.iter(|| {
                    let r = redimu::analyses::design::rigid::run(
                        &imu4,
                        &objective,
                        &options,
                        &mut |_, _| {},
                    )
                    .unwrap();
                    black_box(r.result.value)
                })
            },
        );
    }
    group.bench_function("docs/optimal-arrays.md (47 searches of 24 starts)", |b| {
        b.iter(|| black_box(redimu::outputs::optimal_arrays::document().unwrap().len()))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
