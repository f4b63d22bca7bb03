//! Parity relations and failure detection (Appendix 2): data-driven cases
//! for every paper relation, detection/isolation tables, the claim
//! checkers, and properties of random exact arrays.

use quickcheck::{Gen, QuickCheck, TestResult};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use redimu::algebra::alpha_zeros::Vanishing;
use redimu::algebra::{linear, parse_surd, Matrix, Ring, ToF64, Q};
use redimu::analyses::fdi::fdi;
use redimu::analyses::parity::{check_relations, parity_basis, report, residual, At};
use redimu::array::systems::system;
use redimu::claims::app2;
use redimu::claims::verdict::Verdict;
use redimu::numeric::{self, SimConfig, DEFAULT_RANK_RTOL};

/// Seed of every property run; printed on failure.
const QC_SEED: u64 = 0x0002_96A2;

const OPT: &str = "(5-sqrt(5))/10";

/// One relation: its validity word and, for `at`, the exact u where it holds.
fn check(sys: &str, name: &str, valid: &str, at: &[&str]) {
    let mut arr = system(sys).unwrap();
    let rels = check_relations(&mut arr).unwrap();
    let r = rels.iter().find(|r| r.name == name).unwrap();
    let (word, us) = match &r.validity {
        Vanishing::Identically => ("identically", Vec::new()),
        Vanishing::Never => ("never", Vec::new()),
        Vanishing::At(z) => ("at", z.iter().map(|a| a.u.clone()).collect()),
    };
    assert_eq!(word, valid, "{sys} {name}");
    let want: Vec<_> = at
        .iter()
        .map(|t| parse_surd(t, &mut arr.tower).unwrap())
        .collect();
    assert_eq!(us, want, "{sys} {name}");
}

#[test]
fn every_paper_relation() {
    check("4S-1", "v", "identically", &[]);
    check("4S-2", "v", "identically", &[]);
    check("4S-3", "v", "identically", &[]);
    for v in ["v1", "v2", "v3", "v4", "v5"] {
        check("5S", v, "identically", &[]);
    }
    check("6S", "v1", "identically", &[]);
    check("6S", "v2", "at", &[OPT]);
    check("6S", "v3", "at", &[OPT]);
    check("6S", "v4", "at", &[OPT]);
    check("6S", "v5", "at", &[OPT]);
    check("6S", "v6", "identically", &[]);
    check("6S", "v7", "at", &[OPT]);
    check("6S", "v8", "at", &[OPT]);
    check("6S", "v9", "at", &[OPT]);
    check("6S", "v10", "at", &[OPT]);
    check("6S", "v11", "at", &[OPT]);
    check("6S", "v12", "at", &[OPT]);
    check("6S", "v13", "at", &[OPT]);
    check("6S", "v14", "at", &[OPT]);
    check("6S", "v15", "identically", &[]);
}

/// One line of a detection/isolation table.
fn fdi_case(sys: &str, u: Option<&str>, k: usize, detected: &str, isolated: &str) {
    let at = u.map_or(At::Generic, |t| At::U(t.to_string()));
    let r = report(sys, at).unwrap();
    let row = r.fdi.iter().find(|x| x.k == k).unwrap();
    assert_eq!(
        (row.detected.as_str(), row.isolated.as_str()),
        (detected, isolated),
        "{sys} k = {k}"
    );
}

#[test]
fn detection_and_isolation_tables() {
    fdi_case("4S-1", None, 1, "yes", "no");
    fdi_case("4S-2", None, 1, "yes", "no");
    fdi_case("4S-3", None, 1, "yes", "no");
    fdi_case("5S", None, 1, "yes", "yes");
    fdi_case("5S", None, 2, "yes", "no");
    fdi_case("6S", Some(OPT), 1, "yes", "yes");
    fdi_case("6S", Some(OPT), 2, "yes", "conditional");
    fdi_case("6S", Some(OPT), 3, "yes", "no");
    fdi_case("O4", None, 1, "no", "no");
}

#[test]
fn report_json_has_the_contract_keys() {
    let r = report("6S", At::U(OPT.into())).unwrap();
    let j = redimu::outputs::parity::json(&r);
    assert_eq!(j["system"], "6S");
    assert_eq!(j["dimension"], 3);
    assert_eq!(j["relations"].as_array().unwrap().len(), 15);
    assert_eq!(j["relations"][1]["valid"], "at");
    assert_eq!(j["relations"][1]["holds_at_alpha"], true);
    assert!((j["relations"][1]["valid_alpha_deg"][0].as_f64().unwrap() - 31.7174744).abs() < 1e-6);
    assert_eq!(j["fdi"][1]["isolated"], "conditional");
    assert_eq!(j["column_index"]["max_cos2"], "1/5");
    let text = redimu::outputs::parity::human(&r);
    assert!(text.contains("v15"));
    let d = report("4S-1", At::Degrees(30.0)).unwrap();
    assert_eq!(d.relations[0].holds_at_alpha, Some(true));
}

#[test]
fn app2_checkers_cover_the_ledger_and_decide() {
    let mut ids: Vec<&str> = app2::checkers().iter().map(|c| c.0).collect();
    let mut want = vec![
        "app2.eq3",
        "app2.rel.4S-1",
        "app2.rel.4S-2",
        "app2.rel.4S-3",
        "app2.any-alpha",
        "app2.5S-beta",
        "app2.6S-alpha",
        "app2.span",
        "app2.fdi.4S",
        "app2.fdi.5S",
        "app2.fdi.6S",
    ];
    let v5: Vec<String> = (1..=5).map(|i| format!("app2.rel.5S.v{i}")).collect();
    let v6: Vec<String> = (1..=15).map(|i| format!("app2.rel.6S.v{i}")).collect();
    want.extend(v5.iter().map(|s| s.as_str()));
    want.extend(v6.iter().map(|s| s.as_str()));
    ids.sort_unstable();
    want.sort_unstable();
    assert_eq!(ids, want);
    for (id, f) in app2::checkers() {
        let r = f().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(r.id, id);
        let expected = match id {
            "app2.6S-alpha" | "app2.fdi.6S" => Verdict::Conditional,
            _ => Verdict::Holds,
        };
        assert_eq!(r.verdict, expected, "{id}: {}", r.summary);
    }
}

// ---------------------------------------------------------------- properties

fn qc(tests: u64) -> QuickCheck {
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, QC_SEED))
        .tests(tests)
}

fn random_int_axes(rng: &mut Pcg64Mcg) -> Vec<[i64; 3]> {
    let n = rng.random_range(4..=7usize);
    (0..n)
        .map(|_| loop {
            let a = [0, 1, 2].map(|_| rng.random_range(-3..=3i64));
            if a != [0, 0, 0] {
                break a;
            }
        })
        .collect()
}

fn q_matrix(ax: &[[i64; 3]]) -> Matrix<Q> {
    Matrix::from_rows(
        ax.iter()
            .map(|a| a.iter().map(|&x| Q::int(x)).collect())
            .collect(),
    )
}

fn prop_exact_basis(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let ax = random_int_axes(&mut rng);
    let h = q_matrix(&ax);
    let b = parity_basis(&h);
    if b.len() != ax.len() - linear::rank(&h) {
        return TestResult::error(format!("seed {seed}: dimension {} for {ax:?}", b.len()));
    }
    for v in &b {
        if residual(&h, v).iter().any(|x| !x.is_zero()) {
            return TestResult::error(format!("seed {seed}: {v:?} not orthogonal to H {ax:?}"));
        }
    }
    TestResult::passed()
}

#[test]
fn property_exact_basis_is_orthogonal_with_dimension_n_minus_rank() {
    qc(200).quickcheck(prop_exact_basis as fn(u64) -> TestResult);
}

fn prop_float_agrees(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let ax = random_int_axes(&mut rng);
    let h = q_matrix(&ax);
    let axes: Vec<[f64; 3]> = ax.iter().map(|a| a.map(|x| x as f64)).collect();
    let Ok(fl) = numeric::parity_basis(&axes, DEFAULT_RANK_RTOL) else {
        return TestResult::discard();
    };
    if fl.rank != linear::rank(&h) || fl.singular_values[fl.rank - 1] < 1e-3 {
        return TestResult::discard();
    }
    // vᵀH = 0 for H with rows a_j ⇔ (v_j |a_j|)ᵀĤ = 0 for the unit rows â_j.
    let len: Vec<f64> = axes
        .iter()
        .map(|a| a.iter().map(|x| x * x).sum::<f64>().sqrt())
        .collect();
    let ex: Vec<Vec<f64>> = parity_basis(&h)
        .iter()
        .map(|v| v.iter().zip(&len).map(|(x, l)| x.to_f64() * l).collect())
        .collect();
    if ex.is_empty() {
        return TestResult::from_bool(fl.v.is_empty());
    }
    let th = numeric::principal_angles(&ex, &fl.v).unwrap();
    let m = th.iter().copied().fold(0.0, f64::max);
    if th.len() == ex.len() && m < 1e-10 {
        TestResult::passed()
    } else {
        TestResult::error(format!("seed {seed}: principal angles {th:?} for {ax:?}"))
    }
}

#[test]
fn property_float_and_exact_parity_spaces_agree() {
    qc(200).quickcheck(prop_float_agrees as fn(u64) -> TestResult);
}

fn prop_false_alarm(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let ax = random_int_axes(&mut rng);
    let axes: Vec<[f64; 3]> = ax.iter().map(|a| a.map(|x| x as f64)).collect();
    let mut cfg = SimConfig::new(&axes, seed);
    cfg.trials = 20_000;
    cfg.p_fa = 0.01;
    cfg.ci_level = 0.999_999;
    match numeric::simulate(&cfg) {
        Err(_) => TestResult::discard(),
        Ok(r) => {
            let (lo, hi) = r.rows[0].false_alarm_ci.unwrap();
            if lo <= cfg.p_fa && cfg.p_fa <= hi {
                TestResult::passed()
            } else {
                TestResult::error(format!(
                    "seed {seed}: false-alarm rate {} (interval {lo}..{hi}) for P_fa {} on {ax:?}",
                    r.rows[0].detection_rate, cfg.p_fa
                ))
            }
        }
    }
}

#[test]
fn property_chi2_false_alarm_rate_is_right() {
    qc(20).quickcheck(prop_false_alarm as fn(u64) -> TestResult);
}

#[test]
fn fdi_of_a_small_exact_matrix() {
    // One relation a − b: a and b are detected but confused; c unseen.
    let v = vec![vec![Q::int(1), Q::int(-1), Q::zero()]];
    let rows = fdi(&v, 3, 1);
    assert_eq!(rows[0].detected.as_str(), "no");
    assert_eq!(rows[0].isolated.as_str(), "no");
}

#[test]
fn simulation_glue_uses_the_paper_relations() {
    use redimu::analyses::parity_float::{simulate_at, SimOptions};
    let mut arr = system("6S").unwrap();
    let rels = check_relations(&mut arr).unwrap();
    let deg = (0.5f64 - 0.1 * 5f64.sqrt()).sqrt().asin().to_degrees();
    let opts = SimOptions {
        biases: vec![0.0, 8.0],
        trials: 20_000,
        ..SimOptions::default()
    };
    let s = simulate_at(&arr, &rels, deg, &opts).unwrap();
    assert_eq!(s.relations.len(), 15);
    assert!(s.report.rows[1].pattern_isolation.unwrap().correct > 0.5);
    let series = redimu::outputs::parity::simulation_series(&s);
    assert_eq!(series[0].1.len(), 2);
    assert!(
        redimu::outputs::parity::simulation_json(&s)["rows"][0]["false_alarm_rate"].is_number()
    );
}
