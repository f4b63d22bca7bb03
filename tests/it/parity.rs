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

// ---- issue #12: every printed float of `parity` right to its digits ----

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

fn rat(s: &str) -> BigRational {
    // an exact decimal ("16.266236") as a rational
    let (int, frac) = s.split_once('.').unwrap_or((s, ""));
    let digits: BigInt = format!("{int}{frac}").parse().unwrap();
    BigRational::new(digits, num_traits::pow(BigInt::from(10), frac.len()))
}

/// Whether P(χ²_dof > t) > p (Some(true)), < p (Some(false)), for dof 2 or 4, decided
/// here with num-rational alone, by the closed form Q = e^{−x}(1 [+ x]), x = t/2:
/// Q > p ⇔ S > p·e^x, and e^x lies between its Taylor sum E_N (positive terms) and
/// E_N + 2·x^{N+1}/(N+1)! (for N + 2 ≥ 2x the tail falls by at least ½ per term).
fn chi2_above(dof: usize, t: &BigRational, p: &BigRational) -> Option<bool> {
    let x = t / BigRational::from_integer(2.into());
    let s = if dof == 2 {
        BigRational::one()
    } else {
        BigRational::one() + &x
    };
    let (mut sum, mut term, mut n) = (BigRational::zero(), BigRational::one(), 0u64);
    while n < 200
        || BigRational::from_integer(BigInt::from(n + 2)) < &x * BigRational::from_integer(2.into())
    {
        sum += &term;
        n += 1;
        term = term * &x / BigRational::from_integer(BigInt::from(n));
    }
    let hi = &sum + &term * BigRational::from_integer(2.into());
    if s > p * hi {
        Some(true)
    } else if s < p * sum {
        Some(false)
    } else {
        None
    }
}

#[test]
fn certified_chi2_threshold_brackets_statrs_and_its_digits_are_right() {
    use redimu::numeric::certify::fmt_between;
    use redimu::numeric::chi2_bound::{certify_threshold, chi2_survival};
    for p_text in ["0.001", "0.05", "1e-6", "1e-12", "0.5"] {
        let pf: f64 = p_text.parse().unwrap();
        let p = redimu::array::file::decimal(pf).unwrap();
        for dof in 1..=6 {
            let t = numeric::chi2_upper_quantile(dof, pf).unwrap();
            let (lo, hi) = certify_threshold(dof, &p, t).expect("certified");
            assert!(lo < t && t < hi, "dof {dof} P {p_text}: {lo} {t} {hi}");
            assert!(
                hi - lo <= 1e-9 * t,
                "dof {dof} P {p_text}: too wide {lo} {hi}"
            );
            // the printed digits d: the true T lies within half a unit of d's last place
            let d = fmt_between(lo, hi, 6);
            let decimals = d.split_once('.').map_or(0, |(_, f)| f.len()) as u32;
            assert!(decimals >= 5, "dof {dof} P {p_text}: only {d}");
            let half = BigRational::new(1.into(), BigInt::from(2) * BigInt::from(10).pow(decimals));
            let (below, above) = (rat(&d) - &half, rat(&d) + &half);
            if dof == 2 || dof == 4 {
                // independently: the closed form in num-rational, here
                assert_eq!(
                    chi2_above(dof, &below, &p),
                    Some(true),
                    "dof {dof} P {p_text} {d}"
                );
                assert_eq!(
                    chi2_above(dof, &above, &p),
                    Some(false),
                    "dof {dof} P {p_text} {d}"
                );
                let lo_q = BigRational::from_float(lo).unwrap();
                let hi_q = BigRational::from_float(hi).unwrap();
                assert_eq!(chi2_above(dof, &lo_q, &p), Some(true));
                assert_eq!(chi2_above(dof, &hi_q, &p), Some(false));
            } else {
                // odd dof: the crate's enclosure of Q at the printed ends
                let qa = chi2_survival(dof, &below, 80).unwrap();
                let qb = chi2_survival(dof, &above, 80).unwrap();
                assert!(qa.lo > p && qb.hi < p, "dof {dof} P {p_text} {d}");
            }
        }
    }
    // a P_FA whose 1 − P rounds to 1 still has a certified threshold
    let p = redimu::array::file::decimal(1e-20).unwrap();
    let t = numeric::chi2_upper_quantile(4, 1e-20).unwrap();
    let (lo, hi) = certify_threshold(4, &p, t).unwrap();
    assert_eq!(
        chi2_above(4, &BigRational::from_float(lo).unwrap(), &p),
        Some(true)
    );
    assert_eq!(
        chi2_above(4, &BigRational::from_float(hi).unwrap(), &p),
        Some(false)
    );
}

#[test]
fn simulation_json_has_an_interval_for_every_rate() {
    use redimu::analyses::parity_float::{simulate_at, SimOptions};
    let mut arr = system("6S").unwrap();
    let rels = check_relations(&mut arr).unwrap();
    let deg = (0.5f64 - 0.1 * 5f64.sqrt()).sqrt().asin().to_degrees();
    let opts = SimOptions {
        biases: vec![0.0, 3.0, 6.0],
        trials: 20_000,
        ..SimOptions::default()
    };
    let s = simulate_at(&arr, &rels, deg, &opts).unwrap();
    let j = redimu::outputs::parity::simulation_json(&s);
    let t = j["threshold"].as_f64().unwrap();
    let e = &j["threshold_enclosure"];
    let (lo, hi) = (e[0].as_f64().unwrap(), e[1].as_f64().unwrap());
    assert!(lo < t && t < hi);
    assert!(j["threshold_bound"].as_f64().unwrap() >= (t - lo).max(hi - t));
    let holds = |obj: &serde_json::Value, key: &str| -> usize {
        let rate = &obj[key];
        if rate.is_null() {
            return 0;
        }
        let ci = &obj[key.replace("_rate", "") + "_ci"];
        let (r, a, b) = (
            rate.as_f64().unwrap(),
            ci[0].as_f64().unwrap(),
            ci[1].as_f64().unwrap(),
        );
        assert!(a <= r && r <= b && a < b, "{key}: {r} not in [{a}, {b}]");
        1
    };
    let mut seen = 0;
    for row in j["rows"].as_array().unwrap() {
        for key in [
            "detection_rate",
            "false_alarm_rate",
            "missed_detection_rate",
        ] {
            seen += holds(row, key);
        }
        for iso in ["isolation", "pattern_isolation"] {
            if row[iso].is_null() {
                continue;
            }
            for key in ["correct", "wrong", "ambiguous"] {
                let o = serde_json::json!({"x_rate": row[iso][key], "x_ci": row[iso][format!("{key}_ci")]});
                seen += holds(&o, "x_rate");
            }
        }
        // every number in the row that is a rate has its interval
        for (k, v) in row.as_object().unwrap() {
            if k.ends_with("_rate") && v.is_number() {
                assert!(row[k.replace("_rate", "") + "_ci"].is_array(), "{k}");
            }
        }
    }
    // b = 0: detect, false alarm; b = 3, 6: detect, missed, 3 GLT, 3 pattern
    assert_eq!(seen, 2 + 2 * 8);
    let text = redimu::outputs::parity::simulation_human(&s);
    assert!(text.contains("Monte Carlo estimate") && text.contains("99.9 %"));
    assert!(text.contains(&format!(
        "threshold {}",
        redimu::numeric::certify::fmt_between(lo, hi, 6)
    )));
}

#[test]
fn column_index_digits_are_certified() {
    let line = |r: &redimu::analyses::parity::ParityReport| -> String {
        let text = redimu::outputs::parity::human(r);
        let l = text
            .lines()
            .find(|l| l.starts_with("column index: max |cos| = "))
            .unwrap();
        l["column index: max |cos| = ".len()..]
            .split(' ')
            .next()
            .unwrap()
            .to_string()
    };
    // exact cos² = 1/5 at the optimum: (d ∓ ½·10⁻¹²)² bracket 1/5, decided exactly
    let r = report("6S", At::U(OPT.into())).unwrap();
    let d = line(&r);
    assert_eq!(d.len(), "0.".len() + 12, "{d}");
    let half = BigRational::new(1.into(), BigInt::from(2) * BigInt::from(10).pow(12));
    let fifth = BigRational::new(1.into(), 5.into());
    let (a, b) = (rat(&d) - &half, rat(&d) + &half);
    assert!(&a * &a < fifth && fifth < &b * &b, "{d}");
    let j = redimu::outputs::parity::json(&r);
    let e = &j["column_index"]["max_abs_cos_enclosure"];
    let (lo, hi) = (e[0].as_f64().unwrap(), e[1].as_f64().unwrap());
    let (lo_q, hi_q) = (
        BigRational::from_float(lo).unwrap(),
        BigRational::from_float(hi).unwrap(),
    );
    assert!(&lo_q * &lo_q <= fifth && fifth <= &hi_q * &hi_q);
    assert!(j["column_index"]["max_abs_cos_bound"].as_f64().unwrap() < 1e-15);
    // at a typed α = 40°, 6S: cos² = u − u², so max |cos| = sin 40° cos 40° = sin 80°/2
    let r = report("6S", At::Degrees(40.0)).unwrap();
    let d: f64 = line(&r).parse().unwrap();
    let want = 80f64.to_radians().sin() / 2.0;
    assert!((d - want).abs() <= 5e-13 + 1e-15, "{d} vs {want}");
    let j = redimu::outputs::parity::json(&r);
    let e = &j["column_index"]["max_abs_cos_enclosure"];
    // (want is f64, within an ulp or two of sin 80°/2)
    assert!(e[0].as_f64().unwrap() <= want + 1e-15 && want - 1e-15 <= e[1].as_f64().unwrap());
}

/// The digits `text` prints of a value known to be `want` (a reference computed
/// independently, to far more digits than printed): the printed decimal must be the
/// rounding of `want` to its own number of decimals (a scientific mantissa likewise).
fn digits_right(text: &str, want: f64) -> bool {
    let (mant, exp) = text
        .split_once('e')
        .map_or((text, 0), |(m, e)| (m, e.parse().unwrap()));
    let decimals = mant.split_once('.').map_or(0, |(_, f)| f.len());
    let scaled = want / 10f64.powi(exp);
    let unit = 10f64.powi(-(decimals as i32));
    let printed: f64 = mant.parse().unwrap();
    (printed - scaled).abs() <= unit / 2.0 * (1.0 + 1e-9)
}

/// β of 5S's relations with the azimuth step free, by sin²(β/2) as printed (mpmath at
/// 40 digits: 2·asin √((5 − √5)/8) = 72° exactly, sin 36° = √((5 − √5)/8)).
const BETA_REFS: &[(&str, f64)] = &[("(5 - sqrt(5))/8", 72.0)];

/// The angles where a relation holds (6S, `valid_alpha_deg`) and 5S's β range
/// (`valid_beta_deg`), each within its printed bound of the exact angle (references by
/// mpmath at 40 digits: asin(√((5 ∓ √5)/10)) = 31.71747441146100532…°,
/// 58.28252558853899467…°), and printed to digits that are the exact angle's.
#[test]
fn relation_angles_and_beta_are_certified() {
    let r = report("6S", At::Generic).unwrap();
    let j = redimu::outputs::parity::json(&r);
    let text = redimu::outputs::parity::human(&r);
    let v2 = &j["relations"][1];
    let (a, b) = (
        v2["valid_alpha_deg"][0].as_f64().unwrap(),
        v2["valid_alpha_deg_bound"][0].as_f64().unwrap(),
    );
    assert!(b > 0.0 && b < 1e-12, "bound {b}");
    assert!((a - 31.717_474_411_461_005).abs() <= b + 1e-14, "{a} ± {b}");
    assert!(text.contains("(α = 31.717474°)"), "{text}");
    assert!(digits_right("31.717474", 31.717_474_411_461_005));
    for rel in j["relations"].as_array().unwrap() {
        for (k, u) in rel["valid_u"].as_array().unwrap().iter().enumerate() {
            let want = if u.as_str().unwrap().contains("5 - ") {
                31.717_474_411_461_005
            } else {
                58.282_525_588_538_995
            };
            let (a, b) = (
                rel["valid_alpha_deg"][k].as_f64().unwrap(),
                rel["valid_alpha_deg_bound"][k].as_f64().unwrap(),
            );
            assert!((a - want).abs() <= b + 1e-14, "{}: {a} ± {b}", rel["name"]);
        }
    }
    // 5S: β where a relation holds with the azimuth step free. β/2 = asin √u for the
    // exact u printed; each β checked against BETA_REFS (mpmath, 40 digits).
    let r = report("5S", At::Generic).unwrap();
    let j = redimu::outputs::parity::json(&r);
    let text = redimu::outputs::parity::human(&r);
    let mut seen = 0;
    for b in j["beta"].as_array().unwrap() {
        for (k, u) in b["valid_half_beta_u"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
        {
            let want = BETA_REFS
                .iter()
                .find(|(t, _)| *t == u.as_str().unwrap())
                .unwrap_or_else(|| panic!("no reference for u = {u}"))
                .1;
            let (a, e) = (
                b["valid_beta_deg"][k].as_f64().unwrap(),
                b["valid_beta_deg_bound"][k].as_f64().unwrap(),
            );
            assert!(
                e > 0.0 && e < 1e-12 && (a - want).abs() <= e + 1e-13,
                "β {a} ± {e} against {want}"
            );
            let shown = format!("β = {want:.6}°");
            assert!(text.contains(&shown), "{shown} in {text}");
            seen += 1;
        }
    }
    assert!(seen > 0);
}

/// An ill-conditioned angle: u = 1 − 10⁻²⁰, α = 90° − 5.73·10⁻⁹° (mpmath:
/// 89.99999999427042204869…°), where asin's slope is 10¹⁰ times its value's: the
/// enclosure holds the exact angle and the text keeps only the digits it certifies.
#[test]
fn an_angle_near_90_degrees_keeps_only_its_certified_digits() {
    use redimu::algebra::{alpha_zeros::AngleValue, Surd, Tower};
    let ten20 = BigInt::from(10).pow(20);
    let u = Surd::Rat(BigRational::new(&ten20 - 1, ten20));
    let a = AngleValue::from_u(&u, &mut Tower::new()).unwrap();
    let e = a.degrees_enclosure;
    let want = 89.999_999_994_270_42;
    assert!(e.lo <= want && want <= e.hi, "{e:?}");
    let t = redimu::numeric::certify::fmt_degrees(&e, 6);
    assert!(digits_right(&t, want), "{t}");
}

/// `parity 6S --alpha 40` (no angle of a relation within 40 ± 0.5°) and `--alpha
/// 31.71748` (5.6·10⁻⁶° from v2's angle, just outside ± 5·10⁻⁶°: residuals of 2·10⁻⁷,
/// small beside the entries): every residual is enclosed at the typed decimal around the
/// mpmath value (‖rᵀĤ‖/‖r‖ at 40 digits from the H of eqs (20)–(22) and the printed
/// coefficients: 0.31875569883917368…
/// at 40°, 2.1810250585996524…·10⁻⁷ at 31.71748°, 0 for v1, v6, v15 which hold
/// identically), the printed digits are that value's, the range over the typed interval
/// holds it, and only the identically holding relations hold.
#[test]
fn residuals_at_a_typed_alpha_are_enclosed() {
    for (deg, want) in [
        (40.0, 0.318_755_698_839_173_7),
        (31.71748, 2.181_025_058_599_652_5e-7),
    ] {
        let r = report("6S", At::Degrees(deg)).unwrap();
        let j = redimu::outputs::parity::json(&r);
        let text = redimu::outputs::parity::human(&r);
        for rel in j["relations"].as_array().unwrap() {
            let name = rel["name"].as_str().unwrap();
            let identically = ["v1", "v6", "v15"].contains(&name);
            let want = if identically { 0.0 } else { want };
            assert_eq!(rel["holds_at_alpha"], identically, "{name} at {deg}");
            let (m, b) = (
                rel["residual_at_alpha"].as_f64().unwrap(),
                rel["residual_at_alpha_bound"].as_f64().unwrap(),
            );
            assert!(
                (m - want).abs() <= b + 1e-16 * want,
                "{name} at {deg}: {m} ± {b} against {want}"
            );
            assert!(b <= 1e-13, "{name}: bound {b}");
            let over = rel["residual_over_interval"].as_array().unwrap();
            let (lo, hi) = (over[0].as_f64().unwrap(), over[1].as_f64().unwrap());
            assert!(lo <= want && want <= hi, "{name}: [{lo}, {hi}]");
            // Far from the relation's angle the range confirms that it fails
            // throughout; 6·10⁻⁷° from it the boxes of sin and cos reach 0.
            if !identically && deg == 40.0 {
                assert!(lo > 0.0, "{name} fails everywhere in the typed interval");
            }
        }
        // The printed residual of v2: its digits are the reference's.
        let line = text
            .lines()
            .find(|l| l.trim_start().starts_with("v2 "))
            .unwrap();
        let printed = line
            .split("‖rᵀĤ‖/‖r‖ = ")
            .nth(1)
            .and_then(|x| x.split(' ').next())
            .unwrap();
        assert!(
            digits_right(printed, want),
            "{printed} against {want} in {line}"
        );
    }
}

/// `parity 6S --u 1/3` and `--u 2/3` (natural angles, which the work meter refused
/// before its refit: `docs/robustness.md`, the parity analysis at an exact angle) exit 0
/// with the analysis: the dimension of the parity space is n − rank H at the angle and
/// the k = 1 row is what the columns of the parity basis say, both recomputed here
/// from H at the angle (a single failure of sensor j is detected iff column j is
/// nonzero, isolated iff besides no two columns are parallel: a 2 × 2 minor nonzero).
#[test]
fn natural_angles_of_6s_are_within_the_work_budget() {
    use redimu::algebra::Surd;
    use redimu::analyses::parity::{angle, h_at};
    for u in ["1/3", "2/3"] {
        let mut arr = system("6S").unwrap();
        let p = angle(&mut arr, u).unwrap();
        let hp = h_at(&arr, &p.s, &p.c);
        let n = arr.n();
        let dim = n - linear::rank(&hp);
        let basis = parity_basis(&hp);
        assert_eq!(basis.len(), dim, "{u}");
        let col = |j: usize| -> Vec<Surd> { basis.iter().map(|v| v[j].clone()).collect() };
        let nonzero = (0..n).all(|j| col(j).iter().any(|x| !x.is_zero()));
        let parallel = |i: usize, j: usize| {
            let (a, b) = (col(i), col(j));
            (0..dim).all(|r| {
                (0..dim).all(|s| (a[r].clone() * &b[s] - &(a[s].clone() * &b[r])).is_zero())
            })
        };
        let apart = (0..n).all(|i| (i + 1..n).all(|j| !parallel(i, j)));
        let word = |b: bool| if b { "yes" } else { "no" };

        let v = super::bin::json(&["parity", "6S", "--u", u, "--json"]);
        assert_eq!(v["dimension"], dim, "{u}");
        assert_eq!(v["n"], n, "{u}");
        let k1 = &v["fdi"][0];
        assert_eq!(k1["k"], 1, "{u}");
        assert_eq!(k1["detected"], word(nonzero), "{u}");
        assert_eq!(k1["isolated"], word(nonzero && apart), "{u}");
        let text = super::bin::ok(&["parity", "6S", "--u", u]);
        assert!(text.contains(&format!("at sin²α = {u} ")), "{u}: {text}");
        assert!(
            text.contains(&format!("dimension {dim} (n = {n})")),
            "{u}: {text}"
        );
    }
}
