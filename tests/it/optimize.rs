//! `redimu optimize`: the search over the sphere against exact results of the engine,
//! the exact family mode, the written array file read back by `analyze`, determinism,
//! bad usage, and seeded properties of the objectives.

use crate::bin::{json, ok, run, usage_error};
use quickcheck::{Gen, QuickCheck, TestResult};
use redimu::analyses::accuracy_report::accuracy;
use redimu::analyses::design::report::{run as search, Request};
use redimu::analyses::design::{FailureTable, Objective, SearchOptions};
use redimu::array::system;

fn value(v: &serde_json::Value) -> f64 {
    v["value"].as_f64().expect("value")
}

/// The exact minimum of E_R(n,m) over a paper family, from the engine.
fn exact_min(sys: &str, m: usize) -> f64 {
    let r = accuracy(&system(sys).unwrap()).unwrap();
    r.by_failures[m]
        .min_er
        .as_ref()
        .expect("a minimum")
        .to_f64()
}

#[test]
fn search_reaches_the_exact_minima_of_the_paper_families() {
    // E_R(5,2): the exact minimum of 5S is at an irrational angle; the search over the
    // whole sphere lands on the same value.
    for (n, m, sys) in [(5, 2, "5S"), (6, 2, "6S"), (4, 1, "4S-3"), (5, 1, "5S")] {
        let v = json(&[
            "optimize",
            "--n",
            &n.to_string(),
            "--objective",
            &format!("er({m})"),
            "--starts",
            "12",
            "--json",
            "--quiet",
        ]);
        let found = value(&v);
        let exact = exact_min(sys, m);
        assert!(
            (found - exact).abs() <= 1e-9 * exact,
            "n = {n}, er({m}): found {found}, exact minimum of {sys} {exact}"
        );
        assert!(found >= v["lower_bound"].as_f64().unwrap() - 1e-12);
        assert_eq!(v["comparison"]["verdict"], "equal to", "{v}");
    }
}

#[test]
fn parity_index_of_six_reaches_the_welch_bound() {
    let v = json(&[
        "optimize",
        "--n",
        "6",
        "--objective",
        "parity",
        "--json",
        "--starts",
        "8",
    ]);
    let welch = (1.0f64 / 5.0).sqrt();
    assert!((v["parity_bound"].as_f64().unwrap() - welch).abs() < 1e-15);
    let found = value(&v);
    assert!(
        found >= welch - 1e-12 && found - welch < 1e-7,
        "{found} vs {welch}"
    );
    // and the six axes are pairwise at the icosahedral angle arccos(1/√5) = 63.43°
    let axes: Vec<[f64; 3]> = serde_json::from_value(v["axes"].clone()).unwrap();
    for i in 0..6 {
        for j in i + 1..6 {
            let c: f64 = (0..3).map(|k| axes[i][k] * axes[j][k]).sum();
            assert!(
                (c.abs() - welch).abs() < 1e-5,
                "axes {i}, {j}: |cos| {}",
                c.abs()
            );
        }
    }
}

#[test]
fn er1_found_is_the_tight_frame_value() {
    // Every array with HᵀH = (n/3)I has E_R(n,1)² = 9(n − 2)/(n(n − 3)) (Sherman–Morrison);
    // the search lands there, and the table's check (`tight_frame_er1`) says the same.
    for n in 4..=9 {
        let v = json(&["optimize", "--n", &n.to_string(), "--starts", "6", "--json"]);
        let nf = n as f64;
        let tight = (9.0 * (nf - 2.0) / (nf * (nf - 3.0))).sqrt();
        assert!(
            (value(&v) - tight).abs() <= 1e-9 * tight,
            "n = {n}: {}",
            value(&v)
        );
        assert!((redimu::outputs::optimal_arrays::tight_frame_er1(n) - tight).abs() < 1e-15);
    }
}

#[test]
fn parity_index_of_five_reaches_cos_pi_over_5() {
    // five parity columns in a plane: equally spaced lines, max |cos| = cos 36°
    let v = json(&[
        "optimize",
        "--n",
        "5",
        "--objective",
        "parity",
        "--json",
        "--starts",
        "8",
    ]);
    let bound = (std::f64::consts::PI / 5.0).cos();
    assert!((v["parity_bound"].as_f64().unwrap() - bound).abs() < 1e-15);
    assert!((value(&v) - bound).abs() < 1e-7, "{}", value(&v));
}

#[test]
fn er0_attains_the_bound_for_every_n() {
    for n in 3..=9 {
        let v = json(&[
            "optimize",
            "--n",
            &n.to_string(),
            "--objective",
            "er(0)",
            "--starts",
            "4",
            "--json",
        ]);
        let bound = 3.0 / (n as f64).sqrt();
        assert!(
            (value(&v) - bound).abs() < 1e-9 * bound,
            "n = {n}: {}",
            value(&v)
        );
        assert!((v["ratio"].as_f64().unwrap() - 1.0).abs() < 1e-9);
    }
}

#[test]
fn family_mode_is_the_exact_accuracy_report() {
    for sys in ["5S", "4S-2"] {
        assert_eq!(
            ok(&["optimize", sys, "--json"]),
            ok(&["accuracy", sys, "--json"])
        );
    }
    // a file with α: the same exact report as `analyze` builds for it
    let v = json(&["optimize", "tests/data/5S.toml", "--json"]);
    let a = json(&["accuracy", "5S", "--json"]);
    for m in 0..3 {
        assert_eq!(
            v["by_failures"][m]["er2"], a["by_failures"][m]["er2"],
            "m = {m}"
        );
    }
}

#[test]
fn written_array_reads_back_and_analyze_agrees() {
    let dir = std::env::temp_dir().join(format!("redimu-opt-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("best.toml");
    let f = file.to_str().unwrap();
    let v = json(&[
        "optimize",
        "O6-1",
        "--objective",
        "er(1)",
        "--starts",
        "6",
        "--write",
        f,
        "--json",
    ]);
    // the given start is O6-1 itself, valued before the search
    assert_eq!(v["starts"][0]["kind"], "given");
    assert!((v["given"][0]["value"].as_f64().unwrap() - 2f64.sqrt()).abs() < 1e-12);
    assert!(value(&v) <= v["given"][0]["value"].as_f64().unwrap() + 1e-12);
    let a = json(&["analyze", f, "--json"]);
    assert_eq!(a["n"], 6);
    assert_eq!(a["exact"], false);
    for m in 0..=3 {
        let x = a["by_failures"][m]["er_f64"].as_f64().unwrap();
        let y = v["by_failures"][m]["er_f64"].as_f64().unwrap();
        assert!(
            (x - y).abs() < 1e-9 * y,
            "m = {m}: analyze {x}, optimize {y}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn objective_syntax_details() {
    // a repeated term adds its weights; an exponent's sign is not a term separator
    let o = Objective::parse("er(1) + 2*er(1) + 1e+0*parity").unwrap();
    assert_eq!(o.to_string(), "3*er(1) + parity");
    let v = json(&[
        "optimize",
        "--n",
        "5",
        "--objective",
        "er(1)+er(1)",
        "--starts",
        "2",
        "--json",
    ]);
    assert_eq!(v["objective"], "2*er(1)");
    let e = json(&["optimize", "--n", "5", "--starts", "2", "--json"]);
    assert!((value(&v) - 2.0 * value(&e)).abs() < 1e-9);
}

#[test]
fn same_seed_same_result() {
    let args = [
        "optimize",
        "--n",
        "7",
        "--objective",
        "worst(2) + 0.5*parity",
        "--starts",
        "5",
        "--seed",
        "9",
        "--json",
    ];
    assert_eq!(ok(&args), ok(&args));
}

#[test]
fn bad_usage_exits_2() {
    usage_error(&["optimize", "--n", "6", "--objective", "bogus"]);
    usage_error(&["optimize", "--n", "6", "--objective", "er(4)"]);
    usage_error(&["optimize", "--n", "6", "--objective", "-1*er(1)"]);
    usage_error(&["optimize", "--n", "2"]);
    usage_error(&["optimize", "--n", "257", "--objective", "er(0)"]);
    usage_error(&["optimize", "--n", "3", "--objective", "parity"]);
    usage_error(&["optimize"]);
    usage_error(&["optimize", "5S", "--n", "5"]);
    usage_error(&["optimize", "O4", "--n", "5", "--objective", "er(0)"]);
    usage_error(&["optimize", "no-such-file.toml"]);
    usage_error(&["optimize", "tests/data/tetra_triad.toml"]);
    usage_error(&["optimize", "--n", "40", "--objective", "worst"]);
    usage_error(&["optimize", "--n", "6", "--starts", "0"]);
    usage_error(&["optimize", "--n", "6", "--starts", "18446744073709551615"]);
    usage_error(&["optimize", "O4", "--starts", "18446744073709551615"]);
    usage_error(&["optimize", "--n", "6", "--objective", "1e13*er(1)"]);
    usage_error(&["optimize", "--n", "100", "--objective", "er(3) + worst(3)"]);
    let many: Vec<String> = (0..17).map(|m| format!("er({m})")).collect();
    usage_error(&["optimize", "--n", "30", "--objective", &many.join("+")]);
    // a family gives exact minimisers: search options are refused, not ignored
    usage_error(&["optimize", "5S", "--objective", "parity"]);
    usage_error(&["optimize", "5S", "--starts", "3"]);
    usage_error(&["optimize", "--table", "target/x.md", "--starts", "3"]);
    // a --write path that is a folder is refused before the search
    usage_error(&["optimize", "--n", "4", "--write", "tests"]);
    // a bad file is a bad file here too
    usage_error(&["optimize", "tests/data/bad/duplicate.toml"]);
    let out = run(&["optimize", "--n", "6", "--objective", "er(1) + bogus"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("term 2") && err.contains("bogus"), "{err}");
    // nothing half-written: a file in a missing folder is not created
    let dir = std::env::temp_dir().join(format!("redimu-missing-{}", std::process::id()));
    let f = dir.join("x.toml");
    usage_error(&[
        "optimize",
        "--n",
        "4",
        "--starts",
        "1",
        "--write",
        f.to_str().unwrap(),
    ]);
    assert!(!f.exists());
}

/// Every objective is invariant under a rotation of the array and the sign of each
/// axis (the search relies on it only for showing results; a failure here would mean
/// a wrong formula).
fn prop_invariant(seed: u64) -> TestResult {
    use rand::RngExt;
    let mut rng = <rand_pcg::Pcg64Mcg as rand::SeedableRng>::seed_from_u64(seed);
    let n = rng.random_range(4..9usize);
    let axes = redimu::analyses::design::search::random_axes(&mut rng, n);
    let r = crate::numeric::random_rotation(&mut rng);
    let moved: Vec<[f64; 3]> = axes
        .iter()
        .map(|a| {
            let s = if rng.random_range(0..2) == 0 {
                1.0
            } else {
                -1.0
            };
            std::array::from_fn(|i| s * (r[i][0] * a[0] + r[i][1] * a[1] + r[i][2] * a[2]))
        })
        .collect();
    let o = Objective::parse("er(0) + er(1) + worst + parity").unwrap();
    let table = FailureTable::new(n, n - 3).unwrap();
    match (o.evaluate(&table, &axes), o.evaluate(&table, &moved)) {
        // to a relative 1e-7: a nearly coplanar triple amplifies round-off (E_T up to ~10³)
        (Some(x), Some(y)) if (x - y).abs() <= 1e-7 * x.abs().max(1.0) => TestResult::passed(),
        (None, None) => TestResult::discard(),
        (x, y) => TestResult::error(format!("seed {seed}, n = {n}: {x:?} and {y:?}")),
    }
}

#[test]
fn objectives_are_invariant_under_rotation_and_sign() {
    let seed = 0x0071_2026;
    eprintln!("objectives_are_invariant_under_rotation_and_sign: seed {seed}");
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, seed))
        .tests(200)
        .quickcheck(prop_invariant as fn(u64) -> TestResult);
}

/// The search never ends above a start it was given.
fn prop_not_worse_than_given(seed: u64) -> TestResult {
    let mut rng = <rand_pcg::Pcg64Mcg as rand::SeedableRng>::seed_from_u64(seed);
    let n = 4 + (seed % 4) as usize;
    let start = redimu::analyses::design::search::random_axes(&mut rng, n);
    let objective = Objective::parse(if seed.is_multiple_of(2) {
        "er(1)"
    } else {
        "worst(1) + parity"
    })
    .unwrap();
    let table = FailureTable::new(n, objective.max_failures(n)).unwrap();
    let Some(before) = objective.evaluate(&table, &start) else {
        return TestResult::discard();
    };
    let req = Request {
        objective,
        n,
        given: vec![("start".into(), start)],
        options: SearchOptions {
            starts: 0,
            seed,
            max_iters: 100,
        },
    };
    let r = search(&req, &mut |_, _| {}).unwrap();
    TestResult::from_bool(r.result.value <= before * (1.0 + 1e-12))
}

#[test]
fn search_is_never_worse_than_its_given_start() {
    let seed = 0x0072_2026;
    eprintln!("search_is_never_worse_than_its_given_start: seed {seed}");
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, seed))
        .tests(40)
        .quickcheck(prop_not_worse_than_given as fn(u64) -> TestResult);
}

/// Objective texts from pieces of the syntax, shuffled: parsing, checking and evaluating
/// never panic, and what parses prints back to a text that parses to the same objective.
fn prop_objective_text(seed: u64) -> TestResult {
    use rand::RngExt;
    const PIECES: &[&str] = &[
        "er",
        "(",
        ")",
        "0",
        "1",
        "2",
        "7",
        "12",
        "*",
        "+",
        "worst",
        "parity",
        " ",
        "-",
        ".",
        "0.5",
        "1e3",
        "nan",
        "inf",
        "er(1)",
        "worst(2)",
        "x",
        "((",
        "99999999999999999999",
    ];
    let mut rng = <rand_pcg::Pcg64Mcg as rand::SeedableRng>::seed_from_u64(seed);
    let k = rng.random_range(1..10usize);
    let text: String = (0..k)
        .map(|_| PIECES[rng.random_range(0..PIECES.len())])
        .collect();
    let Ok(o) = Objective::parse(&text) else {
        return TestResult::passed();
    };
    let back = Objective::parse(&o.to_string());
    if back.as_ref() != Ok(&o) {
        return TestResult::error(format!("'{text}' → '{o}' → {back:?}"));
    }
    for n in 3..8 {
        if o.check(n).is_ok() {
            let axes = redimu::analyses::design::search::random_axes(&mut rng, n);
            if let Ok(table) = FailureTable::new(n, o.max_failures(n)) {
                let _ = o.evaluate(&table, &axes);
            }
        }
    }
    TestResult::passed()
}

#[test]
fn objective_texts_never_panic_and_print_back() {
    let seed = 0x0073_2026;
    let cases = 2000;
    eprintln!("objective_texts_never_panic_and_print_back: seed {seed}, {cases} cases");
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, seed))
        .tests(cases)
        .max_tests(cases)
        .quickcheck(prop_objective_text as fn(u64) -> TestResult);
}

/// E_R(n,m)² of rational axes by exact rationals, written here (not by redimu): the mean
/// over the m-failure sets of tr G⁻¹ = tr adj G / det G, G = Σ xxᵀ/|x|² over the kept axes;
/// `None` when a set is singular.
fn er2_rational(
    axes: &[[num_rational::BigRational; 3]],
    m: usize,
) -> Option<num_rational::BigRational> {
    use num_rational::BigRational as R;
    use num_traits::Zero;
    let n = axes.len();
    let mut sum = R::zero();
    let mut count = 0u32;
    for failed in (0..1u32 << n).filter(|b| b.count_ones() as usize == m) {
        let mut g = vec![vec![R::zero(); 3]; 3];
        for (j, x) in axes.iter().enumerate() {
            if failed >> j & 1 == 1 {
                continue;
            }
            let l = &x[0] * &x[0] + &x[1] * &x[1] + &x[2] * &x[2];
            for (ga, xa) in g.iter_mut().zip(x) {
                for (gab, xb) in ga.iter_mut().zip(x) {
                    *gab += xa * xb / &l;
                }
            }
        }
        let minor =
            |a: usize, b: usize, c: usize, d: usize| &g[a][c] * &g[b][d] - &g[a][d] * &g[b][c];
        let tr_adj = minor(1, 2, 1, 2) + minor(0, 2, 0, 2) + minor(0, 1, 0, 1);
        let det = &g[0][0] * minor(1, 2, 1, 2) - &g[0][1] * minor(1, 2, 0, 2)
            + &g[0][2] * minor(1, 2, 0, 1);
        if det.is_zero() {
            return None;
        }
        sum += tr_adj / det;
        count += 1;
    }
    Some(sum / R::from_integer(count.into()))
}

fn sqrt_f64(q: &num_rational::BigRational) -> f64 {
    num_traits::ToPrimitive::to_f64(q).unwrap().sqrt()
}

/// The paper's arrays `optimize` compares with: each value is the exact objective of the
/// system at the rational point of the circle the JSON names (tan(α/2) = tan_half_alpha),
/// within its bound; the exact value from the engine's E_R²(u) of the family (accuracy,
/// at u = s²), the orthogonal systems by exact rationals written here.
#[test]
fn paper_baselines_hold_their_exact_values() {
    use num_rational::BigRational as R;
    use redimu::algebra::{Surd, ToF64};
    for (n, objective) in [(6, "er(1)"), (6, "worst"), (4, "er(0)"), (5, "er(2)")] {
        let v = json(&[
            "optimize",
            "--n",
            &n.to_string(),
            "--objective",
            objective,
            "--starts",
            "2",
            "--json",
            "--quiet",
        ]);
        let o = Objective::parse(objective).unwrap();
        for p in v["paper"].as_array().unwrap() {
            let sys = p["system"].as_str().unwrap();
            let arr = system(sys).unwrap();
            let er = |m: usize| -> Option<f64> {
                match p["tan_half_alpha"].as_f64() {
                    Some(t) => {
                        let t = R::from_float(t).unwrap();
                        let one = R::from_integer(1.into());
                        let s = R::from_integer(2.into()) * &t / (&one + &t * &t);
                        let acc = accuracy(&arr).unwrap();
                        let f = acc.by_failures[m].er2.as_ref()?;
                        let x = redimu::analyses::at_angle::eval(f, &Surd::Rat(&s * &s))?;
                        let b = x.f64_rel_error_bound();
                        assert!(b < 1e-15);
                        Some(x.to_f64().sqrt())
                    }
                    None => {
                        let axes: Vec<[R; 3]> = arr
                            .h_f64(0.0)
                            .iter()
                            .map(|r| r.map(|x| R::from_float(x).unwrap()))
                            .collect();
                        er2_rational(&axes, m).map(|q| sqrt_f64(&q))
                    }
                }
            };
            let exact = match o.terms.as_slice() {
                [(_, redimu::analyses::design::Term::Er(m))] => er(*m),
                _ => (0..=n - 3)
                    .map(|m| er(m).map(|e| e * ((n - m) as f64).sqrt() / 3.0))
                    .try_fold(0f64, |a, x| x.map(|x| a.max(x))),
            };
            match exact {
                None => assert!(p["value"].is_null(), "{sys}: {p}"),
                Some(x) => {
                    let got = p["value"].as_f64().unwrap();
                    let bound = p["value_bound"].as_f64().expect("a bound");
                    assert!(bound < 1e-12, "{sys} {objective}: bound {bound}");
                    assert!(
                        (got - x).abs() <= bound + 4.0 * f64::EPSILON * x,
                        "{sys} {objective}: printed {got} ± {bound}, exact {x}"
                    );
                }
            }
        }
    }
}

/// A given start is valued at the decimals the file writes: the value and its bound
/// hold E_R(6,1) computed here in exact rationals on those decimals; the text says where
/// it is certified.
#[test]
fn given_start_holds_its_exact_value() {
    use num_rational::BigRational as R;
    let dir = std::env::temp_dir().join(format!("redimu-given-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("start.toml");
    let rows = [
        [0.9, 0.1, 0.3],
        [0.2, 0.8, -0.1],
        [0.1, 0.3, 0.7],
        [0.5, -0.6, 0.4],
        [-0.3, 0.5, 0.6],
        [0.7, 0.2, -0.6],
    ];
    let mut text = String::from("name = \"six decimals\"\n");
    for (j, r) in rows.iter().enumerate() {
        text += &format!(
            "[[sensor]]\nname = \"s{j}\"\naxis = [{}, {}, {}]\n",
            r[0], r[1], r[2]
        );
    }
    std::fs::write(&file, text).unwrap();
    let f = file.to_str().unwrap();
    let v = json(&[
        "optimize",
        f,
        "--objective",
        "er(1)",
        "--starts",
        "1",
        "--json",
        "--quiet",
    ]);
    let axes: Vec<[R; 3]> = rows
        .iter()
        .map(|r| r.map(|x| redimu::array::file::decimal(x).unwrap()))
        .collect();
    let exact = sqrt_f64(&er2_rational(&axes, 1).unwrap());
    let g = &v["given"][0];
    assert_eq!(g["certified_at"], "file_decimals", "{g}");
    let (got, bound) = (
        g["value"].as_f64().unwrap(),
        g["value_bound"].as_f64().unwrap(),
    );
    assert!(
        bound < 1e-12 && (got - exact).abs() <= bound + 4.0 * f64::EPSILON * exact,
        "{g} {exact}"
    );
    let t = ok(&[
        "optimize",
        f,
        "--objective",
        "er(1)",
        "--starts",
        "1",
        "--quiet",
    ]);
    assert!(t.contains("(certified at the file's decimals)"), "{t}");
    // a paper system given as a start: exactly the system (E_R(6,1) of O6-1 is √2)
    let v = json(&[
        "optimize",
        "O6-1",
        "--objective",
        "er(1)",
        "--starts",
        "1",
        "--json",
        "--quiet",
    ]);
    let g = &v["given"][0];
    assert_eq!(g["certified_at"], "exact", "{g}");
    let (got, bound) = (
        g["value"].as_f64().unwrap(),
        g["value_bound"].as_f64().unwrap(),
    );
    assert!(
        bound < 1e-12 && (got - 2f64.sqrt()).abs() <= bound + 4.0 * f64::EPSILON,
        "{g}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The per-m rows (E_R(n,m) and the worst E_T) are certified at the decimals `--write`
/// writes (the JSON `axes`, each the decimal it prints as, 0 below 5·10⁻¹⁶): each lies
/// within its bound of exact rational arithmetic on those decimals
/// (`certified::Reference`, written independently of the library), on a converged search
/// and on the barely moved random start of a one-iteration one.
#[test]
fn per_m_rows_are_certified_at_the_written_decimals() {
    use crate::certified::{sqrt_within, subsets, Reference};
    use num_rational::BigRational;
    for args in [
        vec!["optimize", "--n", "6", "--starts", "2", "--json"],
        vec![
            "optimize",
            "--n",
            "7",
            "--objective",
            "er(1)",
            "--starts",
            "1",
            "--iters",
            "1",
            "--json",
        ],
    ] {
        let v = json(&args);
        let axes: Vec<[f64; 3]> = v["axes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| {
                let x = |k: usize| a[k].as_f64().unwrap();
                [x(0), x(1), x(2)].map(|x| if x.abs() < 5e-16 { 0.0 } else { x })
            })
            .collect();
        let n = axes.len();
        let refr = Reference::new(&axes, &vec![1.0; n]);
        let rows = v["by_failures"].as_array().unwrap();
        assert!(rows.len() >= 3, "{args:?}");
        for row in rows {
            let m = row["m"].as_u64().unwrap() as usize;
            let mut sum = BigRational::from_integer(0.into());
            let mut worst = BigRational::from_integer(0.into());
            let mut singular = false;
            let sets = subsets(n, m);
            for failed in &sets {
                let kept: Vec<usize> = (0..n).filter(|j| !failed.contains(j)).collect();
                if !refr.spans(&kept) {
                    singular = true;
                    continue;
                }
                let (et2, _) = refr.et2_ex2(&kept);
                if et2 > worst {
                    worst = et2.clone();
                }
                sum += et2;
            }
            if singular {
                assert!(row["er_f64"].is_null(), "{args:?} m = {m}");
                continue;
            }
            let er2 = sum / BigRational::from_integer((sets.len() as u64).into());
            let (er, b) = (
                row["er_f64"].as_f64().unwrap(),
                row["er_bound"].as_f64().unwrap(),
            );
            assert!(
                b < 1e-9 && sqrt_within(&er2, er, b),
                "{args:?} m = {m}: E_R {er} ± {b}"
            );
            let (w, bw) = (
                row["worst_et_f64"].as_f64().unwrap(),
                row["worst_et_bound"].as_f64().unwrap(),
            );
            assert!(
                bw < 1e-9 && sqrt_within(&worst, w, bw),
                "{args:?} m = {m}: worst {w} ± {bw}"
            );
        }
    }
}

/// On n = 4 every array's parity index is 1; a search of many starts finds one whose f64
/// value rounds about 10⁻¹¹ below it. That is no defect: the value certified at the
/// written axes decides it (exit 0, the certified value 1 within its bound), where the
/// f64 value alone made it exit 1.
#[test]
fn a_rounded_value_below_the_bound_is_decided_by_the_certified_one() {
    let v = json(&[
        "optimize",
        "--n",
        "4",
        "--objective",
        "parity",
        "--starts",
        "6000",
        "--iters",
        "30",
        "--json",
    ]);
    let num = |k: &str| v[k].as_f64().unwrap_or_else(|| panic!("{k}: {v}"));
    assert!((num("value") - 1.0).abs() <= num("value_bound"), "{v}");
    assert_eq!(num("lower_bound"), 1.0, "{v}");
}
