//! Reliability (§4, Table 1, Figs 12–13): the ten systems by both routes,
//! the report's outputs, the claims, and exact properties of random arrays.

use quickcheck::{Gen, QuickCheck, TestResult};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use redimu::algebra::alpha_zeros::sign_at_u;
use redimu::algebra::budget::WorkMeter;
use redimu::algebra::expr::{eval_poly_q, parse};
use redimu::algebra::interval_sign::{sign_pattern, unit_interval};
use redimu::algebra::{AlphaPoly, Matrix, Poly, RealAlg, Surd, Tower, Q};
use redimu::analyses::blocks::{eq27, Block};
use redimu::analyses::reliability::{geometric, report, report_for_array};
use redimu::analyses::reliability_poly::{compare, harmonic_tail, mttf};
use redimu::array::SensorArray;
use redimu::outputs::reliability::{fig13_series, human, json};

/// Seed of every property run; change it to explore, it is printed on failure.
const QC_SEED: u64 = 0x2E1_296;

fn poly(text: &str) -> Poly<Q> {
    eval_poly_q(&parse(text).unwrap(), "R").unwrap()
}

fn q(text: &str) -> Q {
    let p = poly(text);
    assert!(p.is_constant(), "{text} is not a constant");
    p.coeff(0)
}

/// One system: its polynomial as designed, the geometric one, the MTTF in
/// t0, and the sin²α at which its rank pattern changes.
fn check(sys: &str, design: &str, geometry: &str, mttf_t0: &str, exceptional_u: &[&str]) {
    let r = report(sys).unwrap();
    assert_eq!(r.polynomial, poly(design), "{sys}: design polynomial");
    assert_eq!(
        r.geometric.polynomial,
        poly(geometry),
        "{sys}: geometric polynomial"
    );
    assert_eq!(r.mttf, q(mttf_t0), "{sys}: MTTF");
    assert_eq!(r.mttf, mttf(&r.polynomial).unwrap());
    assert_eq!(
        r.routes_agree,
        design == geometry || poly(design) == poly(geometry)
    );
    let us: Vec<String> = r
        .geometric
        .exceptions
        .iter()
        .map(|e| e.u.to_string())
        .collect();
    assert_eq!(us, exceptional_u, "{sys}: exceptional angles");
    // The factored form parses back to the polynomial.
    assert_eq!(
        poly(&r.factored.to_string()),
        r.polynomial,
        "{sys}: factored"
    );
    assert_eq!(
        poly(&r.geometric_factored.to_string()),
        r.geometric.polynomial
    );
    assert!(
        r.geometric.unsupported.is_empty(),
        "{sys}: {:?}",
        r.geometric.unsupported
    );
    if let Some(p) = &r.paper {
        assert_eq!(p.polynomial, r.polynomial, "{sys}: Table 1 {}", p.name);
    }
}

#[test]
fn the_ten_systems() {
    check("3S", "R^3", "R^3", "1/3", &[]);
    check("4S-1", "R^3*(4-3*R)", "R^3*(4-3*R)", "7/12", &[]);
    check("4S-2", "R^3*(4-3*R)", "R^3*(4-3*R)", "7/12", &[]);
    check("4S-3", "R^3*(4-3*R)", "R^3*(4-3*R)", "7/12", &[]);
    check(
        "5S",
        "R^3*(10-15*R+6*R^2)",
        "R^3*(10-15*R+6*R^2)",
        "47/60",
        &[],
    );
    check(
        "6S",
        "R^3*(20-45*R+36*R^2-10*R^3)",
        "R^3*(20-45*R+36*R^2-10*R^3)",
        "19/20",
        &["1/2"],
    );
    check("O4", "R^3*(2-R)", "R^3*(2-R)", "5/12", &[]);
    check("O5", "R^3*(2-R)^2", "R^3*(2-R)^2", "8/15", &[]);
    check("O6-1", "R^3*(2-R)^3", "R^3*(2-R)^3", "7/10", &[]);
    check("O6-2", "R^3*(2-R^3)", "R^3*(2-R)^3", "1/2", &[]);
}

#[test]
fn factored_forms_read_like_the_paper() {
    for (sys, text) in [
        ("4S-1", "R^3*(4 - 3*R)"),
        ("5S", "R^3*(10 - 15*R + 6*R^2)"),
        ("O5", "R^3*(2 - R)^2"),
        ("O6-2", "R^3*(2 - R^3)"),
    ] {
        assert_eq!(report(sys).unwrap().factored.to_string(), text);
    }
}

#[test]
fn six_s_at_45_degrees_loses_four_triples() {
    let r = report("6S").unwrap();
    let e = &r.geometric.exceptions[0];
    let lost: Vec<String> = e.singular.iter().map(|k| r.names(k)).collect();
    assert_eq!(lost, ["bdf", "bce", "ade", "acf"]);
    assert!((e.alpha_deg - 45.0).abs() < 1e-12);
    // P there is P7 − 4 R³(1 − R)³.
    assert_eq!(
        e.polynomial,
        poly("R^3*(20-45*R+36*R^2-10*R^3) - 4*R^3*(1-R)^3")
    );
    // Float cross-check: the kept axes a, c, f are coplanar at 45° only.
    let det = |deg: f64| {
        let (s, c) = deg.to_radians().sin_cos();
        let m = [[s, 0.0, c], [c, s, 0.0], [0.0, c, -s]];
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    assert!(det(45.0).abs() < 1e-15);
    assert!(det(44.0).abs() > 1e-2 && det(46.0).abs() > 1e-2);
}

#[test]
fn o6_2_differs_from_its_geometry_on_twelve_sets() {
    let r = report("O6-2").unwrap();
    assert!(!r.routes_agree);
    let d: Vec<String> = r.differences.iter().map(|d| r.names(&d.failed)).collect();
    assert_eq!(d.len(), 12);
    assert_eq!(d[0], "ae");
    assert!(r
        .differences
        .iter()
        .all(|d| d.geometry_works && !d.model_works));
    assert_eq!(r.geometric_mttf, Q::frac(7, 10));
}

#[test]
fn json_has_the_contract_keys() {
    for sys in redimu::array::systems::SYSTEM_NAMES {
        let r = report(sys).unwrap();
        let j = json(&r);
        assert_eq!(j["system"], *sys);
        assert_eq!(poly(j["polynomial"].as_str().unwrap()), r.polynomial);
        assert_eq!(q(j["mttf"].as_str().unwrap()), r.mttf);
        let f = j["mttf_f64"].as_f64().unwrap();
        assert!((f - redimu::algebra::ToF64::to_f64(&r.mttf)).abs() < 1e-15);
        assert!(j["working_sets"].is_array() && j["rank_exceptions"].is_array());
        assert!(human(&r).contains("MTTF"));
    }
}

#[test]
fn fig13_data() {
    let s = fig13_series();
    let labels: Vec<&str> = s.iter().map(|(l, _)| l.as_str()).collect();
    assert_eq!(labels, ["3S", "4S", "5S", "6S", "O4", "O5", "O6-1", "O6-2"]);
    for (l, pts) in &s {
        assert_eq!(pts.len(), 201, "{l}");
        assert_eq!(pts[0], (0.0, 1.0), "{l}");
        assert!((pts[200].0 - 2.0).abs() < 1e-12);
        assert!(
            pts.windows(2).all(|w| w[1].1 <= w[0].1 + 1e-15),
            "{l} not decreasing"
        );
    }
    // 3S at t = t0: e^(−3).
    assert!((s[0].1[100].1 - (-3.0f64).exp()).abs() < 1e-15);
}

#[test]
fn claims_of_this_module() {
    let expected = [
        ("rel.eq27", "holds"),
        ("rel.table1.P1", "holds"),
        ("rel.table1.P2", "holds"),
        ("rel.table1.P3", "holds"),
        ("rel.table1.P4", "holds"),
        ("rel.table1.P5", "holds"),
        ("rel.table1.P6", "holds"),
        ("rel.table1.P7", "conditional"),
        ("rel.table1.cmp", "holds"),
        ("rel.abstract", "holds"),
        ("rel.fig13", "holds"),
        ("geom.tolerance.4S-1", "holds"),
        ("geom.tolerance.4S-2", "holds"),
        ("geom.tolerance.4S-3", "holds"),
        ("geom.tolerance.5S", "holds"),
        ("geom.tolerance.6S", "conditional"),
        ("geom.tolerance.orth", "conditional"),
        ("tm.eq37", "holds"),
    ];
    let got = redimu::claims::rel::checkers();
    assert_eq!(got.len(), expected.len());
    // One cache for the module, as in a verify run; each claim also decided with a
    // fresh cache gives the same result (a report read from the cache is the report).
    let shared = redimu::claims::context::Ctx::new();
    for ((id, f), (eid, verdict)) in got.into_iter().zip(expected) {
        assert_eq!(id, eid);
        let r = f(&shared).unwrap();
        let alone = f(&redimu::claims::context::Ctx::new()).unwrap();
        assert_eq!(r.verdict, alone.verdict, "{id}");
        assert_eq!(r.summary, alone.summary, "{id}");
        assert_eq!(r.evidence, alone.evidence, "{id}");
        assert_eq!(r.id, id);
        assert_eq!(r.verdict.as_str(), verdict, "{id}: {}", r.summary);
        assert_eq!(r.method.as_str(), "exact");
        if verdict == "conditional" {
            let ev = r.evidence.to_string();
            assert!(ev.contains("\"1/2\"") || ev.contains("ae"), "{id}: {ev}");
        }
    }
}

#[test]
fn block_formulas_of_section_4_2() {
    let abc: Vec<Block> = ["a", "b", "c"].iter().map(|s| Block::sensor(s)).collect();
    assert_eq!(
        Block::series(abc.clone()).reliability().unwrap(),
        poly("R^3")
    );
    assert_eq!(
        Block::parallel(abc.clone()).reliability().unwrap(),
        poly("1-(1-R)^3")
    );
    assert_eq!(
        Block::k_of_n(2, abc.clone()).reliability().unwrap(),
        eq27(3, 1)
    );
    let twice = Block::series(vec![Block::sensor("a"), Block::sensor("a")]);
    assert!(twice.reliability().is_err());
}

// ---- properties ----

fn qc() -> QuickCheck {
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, QC_SEED))
        .tests(60)
}

fn det3(a: [i64; 3], b: [i64; 3], c: [i64; 3]) -> i64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
        + a[2] * (b[0] * c[1] - b[1] * c[0])
}

fn random_axes(rng: &mut Pcg64Mcg, n: usize) -> Vec<[i64; 3]> {
    (0..n)
        .map(|_| loop {
            let v = [0; 3].map(|_| rng.random_range(-3..=3i64));
            if v != [0, 0, 0] {
                break v;
            }
        })
        .collect()
}

fn no_three_coplanar(ax: &[[i64; 3]]) -> bool {
    let n = ax.len();
    (0..n).all(|i| (i + 1..n).all(|j| (j + 1..n).all(|k| det3(ax[i], ax[j], ax[k]) != 0)))
}

fn exact_array(ax: &[[i64; 3]]) -> SensorArray {
    let rows = ax
        .iter()
        .map(|v| {
            v.iter()
                .map(|&x| AlphaPoly::scalar(Poly::constant(Surd::int(x))))
                .collect()
        })
        .collect();
    SensorArray {
        name: "random".into(),
        sensors: (0..ax.len()).map(|i| format!("s{i}")).collect(),
        h: Matrix::from_rows(rows),
        tower: Tower::new(),
    }
}

fn prop_generic_is_3_of_n(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let n = rng.random_range(3..=7usize);
    let ax = random_axes(&mut rng, n);
    if !no_three_coplanar(&ax) {
        return TestResult::discard();
    }
    let r = report_for_array(&exact_array(&ax), &mut WorkMeter::default()).unwrap();
    let ok = r.polynomial == eq27(n, n - 3) && r.mttf == harmonic_tail(3, n);
    if ok {
        TestResult::passed()
    } else {
        TestResult::error(format!(
            "seed {seed} (QC_SEED {QC_SEED:#x}): {ax:?} gives {}",
            r.factored
        ))
    }
}

#[test]
fn property_no_three_coplanar_is_3_out_of_n() {
    qc().min_tests_passed(20)
        .quickcheck(prop_generic_is_3_of_n as fn(u64) -> TestResult);
}

/// P(0) = 0, P(1) = 1, and P′ ≥ 0 on [0, 1] exactly (root isolation of P′).
fn prop_endpoints_and_monotone(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let n = rng.random_range(3..=7usize);
    let ax = random_axes(&mut rng, n);
    let g = geometric(&exact_array(&ax)).unwrap();
    if !g.works(&[]) {
        return TestResult::discard();
    }
    let p = &g.polynomial;
    let (lo, hi) = unit_interval();
    let monotone = sign_pattern(&p.derivative(), &lo, &hi)
        .unwrap()
        .nonnegative();
    if p.eval(&Q::int(0)) == Q::int(0) && p.eval(&Q::int(1)) == Q::int(1) && monotone {
        TestResult::passed()
    } else {
        TestResult::error(format!("seed {seed}: {ax:?} gives {}", p.fmt_var("R")))
    }
}

#[test]
fn property_p0_p1_and_nondecreasing() {
    qc().min_tests_passed(30)
        .quickcheck(prop_endpoints_and_monotone as fn(u64) -> TestResult);
}

fn prop_adding_a_sensor(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let n = rng.random_range(3..=6usize);
    let ax = random_axes(&mut rng, n + 1);
    let small = geometric(&exact_array(&ax[..n])).unwrap().polynomial;
    let big = geometric(&exact_array(&ax)).unwrap().polynomial;
    let c = compare(&big, &small).unwrap();
    if c.ge() {
        TestResult::passed()
    } else {
        TestResult::error(format!(
            "seed {seed}: adding {:?} to {:?} lowers P",
            ax[n],
            &ax[..n]
        ))
    }
}

#[test]
fn property_adding_a_sensor_never_lowers_p() {
    qc().quickcheck(prop_adding_a_sensor as fn(u64) -> TestResult);
}

fn prop_k_of_n_mttf(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let n = rng.random_range(1..=10usize);
    let k = rng.random_range(1..=n);
    let parts = (0..n).map(|i| Block::sensor(&format!("s{i}"))).collect();
    let p = Block::k_of_n(k, parts).reliability().unwrap();
    if mttf(&p).unwrap() == harmonic_tail(k, n) && p == eq27(n, n - k) {
        TestResult::passed()
    } else {
        TestResult::error(format!("seed {seed}: {k}-of-{n}"))
    }
}

#[test]
fn property_k_of_n_mttf_is_harmonic_tail() {
    qc().tests(200)
        .quickcheck(prop_k_of_n_mttf as fn(u64) -> TestResult);
}

/// The exact sign of a random element of Z[u][s, c] at a rational u agrees
/// with f64 wherever the value is not tiny.
fn prop_sign_at_u(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut part = || Poly::<Q>::from_ints(&[0; 3].map(|_| rng.random_range(-3..=3i64)));
    let x = AlphaPoly::new(part(), part(), part(), part());
    let den = rng.random_range(2..=12i64);
    let num = rng.random_range(1..den);
    let u = Q::frac(num, den);
    let exact = sign_at_u(&x, &RealAlg::from_rational(&u.0)).unwrap();
    let uf = num as f64 / den as f64;
    let (s, c) = (uf.sqrt(), (1.0 - uf).sqrt());
    let ev = |p: &Poly<Q>| {
        p.coeffs()
            .iter()
            .rev()
            .fold(0.0, |a, k| a * uf + redimu::algebra::ToF64::to_f64(k))
    };
    let [a0, a1, a2, a3] = x.parts();
    let v = ev(a0) + ev(a1) * s + ev(a2) * c + ev(a3) * s * c;
    let float_sign = if v > 0.0 { 1 } else { -1 };
    if v.abs() < 1e-9 || float_sign == exact {
        TestResult::passed()
    } else {
        TestResult::error(format!(
            "seed {seed}: sign {exact} but f64 {v} for {} at u = {u}",
            x.fmt_u()
        ))
    }
}

#[test]
fn property_exact_sign_matches_float() {
    qc().tests(300)
        .quickcheck(prop_sign_at_u as fn(u64) -> TestResult);
}

#[test]
fn user_arrays_with_exceptional_angles() {
    use redimu::array::systems::from_rows;
    // det = u² + u − 1: rank 2 at sin²α = (√5 − 1)/2 only.
    let arr = from_rows(
        "golden",
        &[["1", "0", "0"], ["0", "u", "1"], ["0", "1-u", "u"]],
    )
    .unwrap();
    let r = report_for_array(&arr, &mut WorkMeter::default()).unwrap();
    assert_eq!(r.polynomial, poly("R^3"));
    let e = &r.geometric.exceptions;
    assert_eq!(e.len(), 1);
    assert_eq!(e[0].u.to_string(), "(-1 + sqrt(5))/2");
    assert_eq!(e[0].polynomial, poly("0"));
    // det = c + √2·s: Gram det 1 + u + 2√2·s·c has tower coefficients mixed
    // with rational ones; the first-quadrant zeros are still decided exactly
    // (there are none: c + √2·s > 0 for s, c > 0).
    let arr = from_rows(
        "odd",
        &[
            ["1", "0", "0"],
            ["0", "1", "0"],
            ["0", "s", "c + sqrt(2)*s"],
        ],
    )
    .unwrap();
    let r = report_for_array(&arr, &mut WorkMeter::default()).unwrap();
    assert!(
        r.geometric.unsupported.is_empty(),
        "{:?}",
        r.geometric.unsupported
    );
    assert!(r.geometric.exceptions.is_empty());
    // det = s³ + c³ > 0 on (0°, 90°) although its norm vanishes at 45°.
    let arr = from_rows(
        "6S-ace",
        &[["s", "0", "c"], ["c", "s", "0"], ["0", "c", "s"]],
    )
    .unwrap();
    assert!(report_for_array(&arr, &mut WorkMeter::default())
        .unwrap()
        .geometric
        .exceptions
        .is_empty());
}

fn prop_factored_round_trip(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let mut p: Poly<Q> = Poly::constant(Q::frac(
        rng.random_range(-9..=9i64),
        rng.random_range(1..=4i64),
    ));
    for _ in 0..rng.random_range(0..=5usize) {
        let f = match rng.random_range(0..4u8) {
            0 => Poly::x(),
            1 => Poly::from_ints(&[1, -1]),
            2 => Poly::from_ints(&[rng.random_range(-5..=5i64), rng.random_range(1..=4i64)]),
            _ => Poly::from_ints(&[
                rng.random_range(-5..=5i64),
                0,
                1,
                rng.random_range(-2..=2i64),
            ]),
        };
        p = p * &f;
    }
    if p.is_zero() {
        return TestResult::discard();
    }
    let f = redimu::analyses::reliability_poly::factor(&p).unwrap();
    if poly(&f.to_string()) == p {
        TestResult::passed()
    } else {
        TestResult::error(format!("seed {seed}: {} printed {f}", p.fmt_var("R")))
    }
}

#[test]
fn property_factored_form_parses_back() {
    qc().tests(200)
        .quickcheck(prop_factored_round_trip as fn(u64) -> TestResult);
}

#[test]
fn a_flat_array_never_works() {
    let arr = redimu::array::systems::from_rows(
        "flat",
        &[
            ["1", "0", "0"],
            ["0", "1", "0"],
            ["1", "1", "0"],
            ["1", "-1", "0"],
        ],
    )
    .unwrap();
    let r = report_for_array(&arr, &mut WorkMeter::default()).unwrap();
    assert!(r.polynomial.is_zero());
    assert_eq!(r.factored.to_string(), "0");
    assert_eq!(r.mttf, Q::int(0));
}
