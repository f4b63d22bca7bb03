//! Benchmarks of the exact engine on the pentagonal 5S array of NAL TM-296,
//! over the α-ring of Q(√5, sin 72°):
//! (1) the exact inverse of its Gram matrix HᵀH over the α-field;
//! (2) E_R(5,2)², the mean over the ten 2-failure sets S of
//!     tr((H_Sᵀ H_S)⁻¹), as one reduced rational function of u, computed
//!     division-free with adj/det over K[u] and divided once per set.
//!
//! Run with `cargo bench --bench engine -- --warm-up-time 1 --measurement-time 3`.

use criterion::{criterion_group, criterion_main, Criterion};
use redimu::algebra::{parse_alpha, Alpha, AlphaPoly, Matrix, RatFunc, Ring, Surd, Tower};
use std::hint::black_box;

/// β = 72°: cb = cos 72°, sb = sin 72°, ch = cos 36°, sh = sin 36°.
const DEFS: [(&str, &str); 4] = [
    ("cb", "((sqrt(5)-1)/4)"),
    ("sb", "sqrt((5+sqrt(5))/8)"),
    ("ch", "((1+sqrt(5))/4)"),
    ("sh", "sqrt((5-sqrt(5))/8)"),
];

const ROWS: [[&str; 3]; 5] = [
    ["s", "0", "c"],
    ["s*cb", "s*sb", "c"],
    ["-s*ch", "s*sh", "c"],
    ["-s*ch", "-s*sh", "c"],
    ["s*cb", "-s*sb", "c"],
];

/// H of the 5S array, parsed with `parse_alpha`.
fn five_s(t: &mut Tower) -> Matrix<Alpha<Surd>> {
    let sub = |e: &str| {
        DEFS.iter()
            .fold(e.to_string(), |acc, (k, v)| acc.replace(k, v))
    };
    Matrix::from_rows(
        ROWS.iter()
            .map(|r| r.iter().map(|e| parse_alpha(&sub(e), t).unwrap()).collect())
            .collect(),
    )
}

/// The same H with polynomial coefficients (its entries have denominator 1).
fn to_poly(h: &Matrix<Alpha<Surd>>) -> Matrix<AlphaPoly<Surd>> {
    h.map(|x| {
        assert!(x.parts().iter().all(|p| p.is_poly()));
        x.map(|p| p.numer().clone())
    })
}

/// E_R(5,2)² = (1/10)·Σ_S tr(adj G_S)/det G_S over the 3-row subsets S.
fn er_5_2(hp: &Matrix<AlphaPoly<Surd>>) -> RatFunc<Surd> {
    let mut acc = RatFunc::<Surd>::zero();
    let n = hp.rows();
    for i in 0..n {
        for j in i + 1..n {
            for k in j + 1..n {
                let g = hp.select_rows(&[i, j, k]).gram();
                let tr = g
                    .adjugate()
                    .trace()
                    .to_even()
                    .expect("tr adj G even in (s, c)");
                let det = g.det().to_even().expect("det G even in (s, c)");
                acc = acc + &RatFunc::new(tr, det).expect("a nonsingular 3-subset");
            }
        }
    }
    acc * &RatFunc::constant(Surd::frac(1, 10))
}

fn check_rational(f: &RatFunc<Surd>) {
    for c in f.numer().coeffs().iter().chain(f.denom().coeffs()) {
        assert!(
            c.as_rational().is_some(),
            "coefficient {c} of {f} is not rational"
        );
    }
}

fn bench(c: &mut Criterion) {
    let mut t = Tower::new();
    let h = five_s(&mut t);
    assert_eq!(t.depth(), 2, "the 5S array lives in Q(√5, sin 72°)");
    let hp = to_poly(&h);

    let inv = h.gram().inverse().unwrap();
    let er0 = inv.trace();
    let want = parse_alpha("(4*c^2 + s^2)/(5*c^2*s^2)", &mut t).unwrap();
    assert_eq!(er0, want, "E_R(5,0)² = (4c²+s²)/(5c²s²), eq. (61)");
    let er2 = er_5_2(&hp);
    check_rational(&er2);
    println!("E_R(5,0)^2 = {er0}");
    println!("E_R(5,2)^2 = {er2}");

    c.bench_function(
        "5S: (H^T H)^-1 over the α-field of Q(√5, sin 72°)",
        |b| b.iter(|| black_box(&h).gram().inverse().unwrap()),
    );
    c.bench_function("5S: E_R(5,2)^2 as a rational function of u", |b| {
        b.iter(|| er_5_2(black_box(&hp)))
    });
    c.bench_function("5S: parse the rows with parse_alpha", |b| {
        b.iter(|| five_s(&mut Tower::new()))
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
