//! Re-verifies every certificate of the committed `proofs/` with code that
//! did not produce it: the strings are parsed afresh, products are taken with
//! the engine's Matrix product, Sturm chains are rebuilt here from scratch
//! (own remainder, own sign evaluation over BigRational), Bézout identities
//! and sums are recomputed.

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{Signed, Zero};
use redimu::algebra::expr::{eval_poly_q, eval_ratfunc_q};
use redimu::algebra::{
    parse, parse_alpha, parse_surd, Alpha, Field, Matrix, Poly, Ring, Surd, Tower, Q,
};
use serde_json::Value;
use std::path::Path;

fn certificates() -> Vec<(String, Value)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("proofs");
    let mut out = Vec::new();
    let mut names: Vec<_> = std::fs::read_dir(&dir)
        .expect("proofs/ is committed")
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    names.sort();
    for p in names {
        let text = std::fs::read_to_string(&p).unwrap();
        let mut lines = text.lines();
        while let Some(l) = lines.next() {
            if l.trim() == "```certificate" {
                let body: Vec<&str> = lines.by_ref().take_while(|l| l.trim() != "```").collect();
                let v: Value = serde_json::from_str(&body.join("\n"))
                    .unwrap_or_else(|e| panic!("{}: bad certificate JSON: {e}", p.display()));
                out.push((p.file_name().unwrap().to_string_lossy().into_owned(), v));
            }
        }
    }
    out
}

fn s<'a>(v: &'a Value, k: &str) -> &'a str {
    v[k].as_str()
        .unwrap_or_else(|| panic!("field {k} missing in {v}"))
}

fn alpha(t: &mut Tower, text: &str) -> Alpha<Surd> {
    parse_alpha(text, t).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn mat(t: &mut Tower, v: &Value) -> Matrix<Alpha<Surd>> {
    Matrix::from_rows(
        v.as_array()
            .unwrap()
            .iter()
            .map(|r| {
                r.as_array()
                    .unwrap()
                    .iter()
                    .map(|x| alpha(t, x.as_str().unwrap()))
                    .collect()
            })
            .collect(),
    )
}

fn poly(text: &str, var: &str) -> Poly<Q> {
    eval_poly_q(&parse(text).unwrap(), var).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn rat(text: &str) -> BigRational {
    let e = parse(text).unwrap();
    let mut t = Tower::new();
    let mut env: redimu::algebra::Env<Surd> = redimu::algebra::Env::new(Tower::new());
    let _ = &mut t;
    env.eval(&e)
        .unwrap()
        .as_rational()
        .cloned()
        .expect("a rational")
}

// --- an independent Sturm chain over BigRational, dense coefficient vectors ---

fn trim(mut p: Vec<BigRational>) -> Vec<BigRational> {
    while p.last().is_some_and(|c| c.is_zero()) {
        p.pop();
    }
    p
}

fn rem(a: &[BigRational], b: &[BigRational]) -> Vec<BigRational> {
    let mut r = a.to_vec();
    let db = b.len() - 1;
    while r.len() > db && !r.is_empty() {
        let k = r.len() - 1 - db;
        let q = r.last().unwrap() / b.last().unwrap();
        for (i, c) in b.iter().enumerate() {
            r[k + i] -= &q * c;
        }
        r.pop();
        r = trim(r);
    }
    r
}

fn deriv(p: &[BigRational]) -> Vec<BigRational> {
    trim(
        p.iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| c * BigRational::from_integer(BigInt::from(k)))
            .collect(),
    )
}

fn horner(p: &[BigRational], x: &BigRational) -> BigRational {
    p.iter()
        .rev()
        .fold(BigRational::zero(), |acc, c| acc * x + c)
}

fn chain(p: &[BigRational]) -> Vec<Vec<BigRational>> {
    let mut seq = vec![p.to_vec(), deriv(p)];
    loop {
        let n = seq.len();
        if seq[n - 1].is_empty() {
            seq.pop();
            break;
        }
        let r: Vec<BigRational> = rem(&seq[n - 2], &seq[n - 1])
            .into_iter()
            .map(|c| -c)
            .collect();
        if r.is_empty() {
            break;
        }
        seq.push(r);
    }
    seq
}

fn changes(ch: &[Vec<BigRational>], x: &BigRational) -> usize {
    let signs: Vec<bool> = ch
        .iter()
        .map(|p| horner(p, x))
        .filter(|v| !v.is_zero())
        .map(|v| v.is_positive())
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

fn check_sturm(v: &Value) {
    let p: Vec<BigRational> = poly(s(v, "p"), "u")
        .coeffs()
        .iter()
        .map(|c| c.0.clone())
        .collect();
    let ch = chain(&p);
    let (lo, hi) = (rat(s(v, "lo")), rat(s(v, "hi")));
    assert_eq!(changes(&ch, &lo) as u64, v["v_lo"].as_u64().unwrap(), "{v}");
    assert_eq!(changes(&ch, &hi) as u64, v["v_hi"].as_u64().unwrap(), "{v}");
    let roots = v["roots"].as_array().unwrap();
    let mut exact_at_hi = 0;
    for r in roots {
        let (a, b) = (rat(s(r, "lo")), rat(s(r, "hi")));
        assert!(
            lo <= a && b <= hi && (a < b || lo < a),
            "interval outside: {r}"
        );
        if a == b {
            assert!(horner(&p, &a).is_zero(), "not a root: {r}");
            if a == hi {
                exact_at_hi = 1;
            }
        } else {
            assert!(!horner(&p, &a).is_zero() && !horner(&p, &b).is_zero());
            let (va, vb) = (changes(&ch, &a), changes(&ch, &b));
            assert_eq!(va as u64, r["v_lo"].as_u64().unwrap(), "{r}");
            assert_eq!(vb as u64, r["v_hi"].as_u64().unwrap(), "{r}");
            assert_eq!(va - vb, 1, "not exactly one root in {r}");
        }
    }
    // every root in (lo, hi] is listed (intervals are disjoint and sorted)
    let total = changes(&ch, &lo) - changes(&ch, &hi);
    assert_eq!(
        total,
        roots.len() + (horner(&p, &hi).is_zero() as usize) - exact_at_hi,
        "{v}"
    );
    for w in roots.windows(2) {
        // sorted and disjoint: they may share an end, which is then no root
        assert!(
            rat(s(&w[0], "hi")) <= rat(s(&w[1], "lo")),
            "intervals overlap: {v}"
        );
    }
}

fn check_gram(v: &Value) {
    let mut t = Tower::new();
    let h = mat(&mut t, &v["H"]);
    let g = mat(&mut t, &v["G"]);
    let adj = mat(&mut t, &v["adj"]);
    let det = alpha(&mut t, s(v, "det"));
    assert!(!det.is_zero());
    assert_eq!(h.transpose() * &h, g, "HᵀH ≠ G: {}", v["system"]);
    let d = Matrix::identity(3).map(|x: &Alpha<Surd>| x.clone() * &det);
    assert_eq!(g.clone() * &adj, d, "G·adj ≠ det·I");
    assert_eq!(adj * &g, d, "adj·G ≠ det·I");
}

fn check_er2(v: &Value) {
    let mut t = Tower::new();
    let sets = v["sets"].as_array().unwrap();
    let count = v["count"].as_u64().unwrap() as usize;
    assert_eq!(sets.len(), count);
    let (n, m) = (v["n"].as_u64().unwrap(), v["m"].as_u64().unwrap());
    let binom = (0..m).fold(1u64, |acc, i| acc * (n - i) / (i + 1));
    assert_eq!(count as u64, binom);
    let mut names: Vec<&str> = sets.iter().map(|x| s(x, "failed")).collect();
    names.sort();
    names.dedup();
    assert_eq!(names.len(), count, "failure sets repeat");
    let mut sum = Alpha::<Surd>::zero();
    for x in sets {
        let det = alpha(&mut t, s(x, "det"));
        let tr = alpha(&mut t, s(x, "trace_adj"));
        sum = sum + &tr.div(&det).unwrap();
    }
    let mean = sum.div(&Alpha::from_int(count as i64)).unwrap();
    assert_eq!(
        mean,
        alpha(&mut t, s(v, "closed_form")),
        "{} m = {m}",
        v["system"]
    );
}

fn check_gcd(v: &Value) {
    let var = s(v, "var");
    let (a, b, g) = (
        poly(s(v, "a"), var),
        poly(s(v, "b"), var),
        poly(s(v, "g"), var),
    );
    let (x, y) = (poly(s(v, "s"), var), poly(s(v, "t"), var));
    assert_eq!(x * &a + &(y * &b), g, "Bézout fails: {v}");
    assert!(a.divrem(&g).unwrap().1.is_zero() && b.divrem(&g).unwrap().1.is_zero());
}

fn check_derivative(v: &Value) {
    let f = eval_ratfunc_q(&parse(s(v, "f")).unwrap(), "u").unwrap();
    let (n, d) = (f.numer(), f.denom());
    let lhs = n.derivative() * d - &(n.clone() * &d.derivative());
    let (num, den) = (poly(s(v, "numerator"), "u"), poly(s(v, "denominator"), "u"));
    assert_eq!(lhs * &den, num * &(d.clone() * d), "f′ differs: {v}");
}

fn check_value(v: &Value) {
    let mut t = Tower::new();
    let f = eval_ratfunc_q(&parse(s(v, "f")).unwrap(), "u").unwrap();
    let u = parse_surd(s(v, "u"), &mut t).unwrap();
    let val = parse_surd(s(v, "value"), &mut t).unwrap();
    let emb = |c: &Q| Surd::Rat(c.0.clone());
    let got = f
        .numer()
        .eval_in(&u, emb)
        .div(&f.denom().eval_in(&u, emb))
        .unwrap();
    assert_eq!(got, val, "{v}");
}

fn check_residual(v: &Value) {
    let mut t = Tower::new();
    let h = mat(&mut t, &v["H"]);
    let r: Vec<Alpha<Surd>> = v["r"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| alpha(&mut t, x.as_str().unwrap()))
        .collect();
    let res: Vec<Alpha<Surd>> = v["residual"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| alpha(&mut t, x.as_str().unwrap()))
        .collect();
    let row = Matrix::from_rows(vec![r]);
    let prod = row * &h;
    assert_eq!(
        prod.row(0),
        &res[..],
        "rᵀH differs: {} {}",
        v["system"],
        v["relation"]
    );
    if let Some(u) = v["at_u"].as_str() {
        let u = parse_surd(u, &mut t).unwrap();
        let sn = t.sqrt(&u).unwrap();
        let cs = t.sqrt(&(Surd::one() - &u)).unwrap();
        for x in &res {
            assert!(
                x.eval_at(&sn, &cs).unwrap().is_zero(),
                "rᵀH ≠ 0 at u: {}",
                v["relation"]
            );
        }
    } else {
        assert!(res.iter().all(|x| x.is_zero()) || v["relation"].is_string());
    }
}

fn check_reliability(v: &Value) {
    let n = v["n"].as_u64().unwrap() as u32;
    let r = Poly::<Q>::x();
    let one_minus = Poly::constant(Q::one()) - &r;
    let mut sum = Poly::<Q>::zero();
    let mut seen: Vec<&str> = Vec::new();
    for w in v["working"].as_array().unwrap() {
        let w = w.as_str().unwrap();
        assert!(!seen.contains(&w), "repeated set");
        seen.push(w);
        let k = if w == "∅" {
            0
        } else {
            w.chars().count() as u32
        };
        sum = sum + &(r.pow(n - k) * &one_minus.pow(k));
    }
    assert_eq!(
        sum,
        poly(s(v, "polynomial"), s(v, "var")),
        "{}",
        v["system"]
    );
}

fn check_unit(v: &Value) {
    let mut t = Tower::new();
    let h = mat(&mut t, &v["H"]);
    for i in 0..h.rows() {
        let l = h
            .row(i)
            .iter()
            .fold(Alpha::<Surd>::zero(), |a, x| a + &(x.clone() * x));
        assert!(l.is_one(), "row {i} of {} is not unit", v["system"]);
    }
}

#[test]
fn every_certificate_verifies() {
    let all = certificates();
    assert!(all.len() > 100, "only {} certificates", all.len());
    let mut kinds = std::collections::BTreeMap::new();
    for (file, v) in &all {
        let kind = s(v, "kind");
        *kinds.entry(kind.to_string()).or_insert(0) += 1;
        match kind {
            "gram" => check_gram(v),
            "er2" => check_er2(v),
            "gcd" => check_gcd(v),
            "derivative" => check_derivative(v),
            "sturm" => check_sturm(v),
            "value" => check_value(v),
            "residual" => check_residual(v),
            "reliability" => check_reliability(v),
            "unit" => check_unit(v),
            other => panic!("{file}: unknown certificate kind {other}"),
        }
    }
    for k in [
        "gram",
        "er2",
        "gcd",
        "derivative",
        "sturm",
        "value",
        "residual",
        "reliability",
        "unit",
    ] {
        assert!(kinds.contains_key(k), "no {k} certificate");
    }
}

#[test]
fn a_wrong_certificate_is_caught() {
    let (_, v) = certificates()
        .into_iter()
        .find(|(_, v)| v["kind"] == "gcd")
        .unwrap();
    let mut bad = v.clone();
    bad["g"] = Value::String("u".into());
    assert!(std::panic::catch_unwind(|| check_gcd(&bad)).is_err());
    let (_, v) = certificates()
        .into_iter()
        .find(|(_, v)| v["kind"] == "sturm" && !v["roots"].as_array().unwrap().is_empty())
        .unwrap();
    let mut bad = v.clone();
    bad["v_lo"] = Value::from(v["v_lo"].as_u64().unwrap() + 1);
    assert!(std::panic::catch_unwind(|| check_sturm(&bad)).is_err());
}
