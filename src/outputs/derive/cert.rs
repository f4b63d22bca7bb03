//! Certificates: machine-readable facts beside the algebraic steps, written
//! in ```` ```certificate ```` blocks and re-checked by the independent checker
//! `proofs/checker` (`redimu-check`), which shares no code with the engine.
//!
//! Every certificate has an `id` and `rests_on`, the ids of the certificates
//! it uses; the checker accepts one only when everything it rests on was
//! accepted. The roots are the paper's transcriptions: `axes` (the input axes
//! of an array, from its defining equations) and `printed` (a formula or
//! number as the paper prints it). Everything else is re-derived from them:
//!
//! | kind | id | rests on | fields | what the checker does |
//! |---|---|---|---|---|
//! | `axes` | `axes:SYS` | — | sensors, stated (constants, angle, equal_dots) or rows | builds H from the stated components (silent ones by unit length) or parses the rows |
//! | `printed` | `paper:KEY` | — | expr | parses the paper's expression |
//! | `unit` | `unit:SYS` | axes | given, solved | every row of H has squared length 1; the components given and solved |
//! | `gram` | `gram:SYS:SET` | axes | failed, G, adj, det | recomputes G = HᵀH, adj, det of the rows left |
//! | `er2` | `er2:SYS:m` | axes | m, sets (failed, det, trace_adj), closed_form | enumerates the sets, recomputes det, tr adj, and Σ tr adj/det = C(n,m)·closed_form |
//! | `gcd` | `gcd:SYS:m` | er2 | a, b, g, s, t | a, b are the closed form's parts; s·a + t·b = g, g constant |
//! | `derivative` | `derivative:SYS:m` | er2 | numerator, denominator | recomputes f′ and compares |
//! | `sturm` | `sturm:SYS:m` | derivative | p, lo, hi, roots | a fresh Sturm chain: every root of p in (lo, hi] isolated |
//! | `value` | `value:SYS:m:k` | er2, sturm | u, value | p(u) = 0, u in a root interval, f(u) = value |
//! | `minimum` | `minimum:SYS:m` | er2, sturm, values | minimizers, value | every critical point valued, the least one, the limits at the ends |
//! | `residual` | `residual:SYS:REL` | axes | r, residual, valid, at_u | recomputes rᵀH; zero identically or at u |
//! | `reliability` | `reliability:SYS` | axes | working, polynomial | recomputes which sets span and Σ R^(n−k)(1−R)^k |
//! | `beta` | `beta:5S` | axes, residuals | relations (conditions, valid, zeros) | the root read with β a parameter: conditions Σ rᵢAᵢₖ = Σ rᵢBᵢₖ = 0 and their zeros |
//! | `rank` | `rank:SYS` | axes | sets (failed, det, zeros) | every set keeping ≥ 3 sensors: det G, ≢ 0 or not, and every zero 0 < u < 1 |
//! | `verdict` | `claim:ID` | facts | claim, rule, verdict (and the rule's fields: cases, criterion, reference, systems, …) | decides the claim by its rule from the facts |

use crate::algebra::alpha::Alpha;
use crate::algebra::{AlphaPoly, Matrix, Poly, RatFunc, Surd, Q};
use num_rational::BigRational;
use serde_json::{json, Value};

/// The fenced block of a certificate.
pub fn block(v: &Value) -> String {
    format!(
        "```certificate\n{}\n```\n\n",
        serde_json::to_string(v).expect("JSON of strings")
    )
}

/// A matrix of α-ring polynomials as rows of strings.
pub fn rows(m: &Matrix<AlphaPoly<Surd>>) -> Value {
    Value::Array(
        (0..m.rows())
            .map(|i| Value::Array((0..m.cols()).map(|j| json!(m.get(i, j).fmt_u())).collect()))
            .collect(),
    )
}

/// The id of a system's axes (the root of its chain).
pub fn axes_id(system: &str) -> String {
    format!("axes:{system}")
}

/// `axes` of a user's array: the root of its chain, its rows as given.
pub fn axes(system: &str, sensors: &[String], h: &Matrix<AlphaPoly<Surd>>) -> Value {
    json!({"kind": "axes", "id": axes_id(system), "rests_on": [], "system": system,
           "sensors": sensors, "rows": rows(h)})
}

/// `axes` of a system of the paper: what the paper states, no H. `stated`
/// has a row per sensor of three components, each `{"expr", "source"}` or
/// null where the equations are silent; `extra` adds `constants`, `angle`
/// and `equal_dots` where the paper states them. The checker builds H.
pub fn axes_stated(system: &str, sensors: &[String], stated: Value, extra: Value) -> Value {
    let mut v = json!({"kind": "axes", "id": axes_id(system), "rests_on": [], "system": system,
           "sensors": sensors, "stated": stated});
    if let (Some(o), Value::Object(f)) = (v.as_object_mut(), extra) {
        o.extend(f);
    }
    v
}

/// `printed`: a root, a formula or number as the paper prints it, and the
/// derived fact it is about (`about`: SYS:m, the scope of that fact's id).
pub fn printed(key: &str, what: &str, expr: &str, about: &str) -> Value {
    json!({"kind": "printed", "id": format!("paper:{key}"), "rests_on": [], "what": what,
           "expr": expr, "about": about})
}

/// `printed` of a list: the coefficients of a relation as the paper prints them.
pub fn printed_list(key: &str, what: &str, list: &[&str], about: &str) -> Value {
    json!({"kind": "printed", "id": format!("paper:{key}"), "rests_on": [], "what": what,
           "list": list, "about": about})
}

/// `printed` with fields of its own (a table column, a count, a list of
/// failure sets, …): a root like [`printed`], read by the checker's rule.
pub fn printed_fields(key: &str, what: &str, fields: Value) -> Value {
    let mut v =
        json!({"kind": "printed", "id": format!("paper:{key}"), "rests_on": [], "what": what});
    if let (Some(o), Value::Object(f)) = (v.as_object_mut(), fields) {
        o.extend(f);
    }
    v
}

/// `unit`: every axis of the system has length 1; `given[i][k]` says whether
/// the root gives component x(k+1) of sensor i (else unit length solved it),
/// listed as `SENSOR:xK` in `given` and `solved`.
pub fn unit(system: &str, sensors: &[String], given: &[[bool; 3]]) -> Value {
    let (mut g, mut solved) = (Vec::new(), Vec::new());
    for (name, row) in sensors.iter().zip(given) {
        for (k, x) in row.iter().enumerate() {
            let c = format!("{name}:x{}", k + 1);
            if *x {
                g.push(c);
            } else {
                solved.push(c);
            }
        }
    }
    json!({"kind": "unit", "id": format!("unit:{system}"), "rests_on": [axes_id(system)],
           "system": system, "given": g, "solved": solved})
}

/// `verdict`: a claim decided by `rule` from the certificates it rests on.
pub fn verdict(claim: &str, rule: &str, verdict: &str, rests_on: &[String]) -> Value {
    json!({"kind": "verdict", "id": format!("claim:{claim}"), "rests_on": rests_on,
           "claim": claim, "rule": rule, "verdict": verdict})
}

/// `verdict` with the fields its rule reads (`cases`, `criterion`, `reference`, …).
pub fn verdict_with(
    claim: &str,
    rule: &str,
    verdict: &str,
    rests_on: &[String],
    fields: Value,
) -> Value {
    let mut v = self::verdict(claim, rule, verdict, rests_on);
    if let (Some(o), Value::Object(f)) = (v.as_object_mut(), fields) {
        o.extend(f);
    }
    v
}

/// A `gram` certificate with G, adj G and det G.
pub type Gram = (
    Value,
    Matrix<AlphaPoly<Surd>>,
    Matrix<AlphaPoly<Surd>>,
    AlphaPoly<Surd>,
);

/// `gram`: G = HᵀH of the rows of H left after `failed` (sensor names), adj G and det G.
pub fn gram(
    system: &str,
    sensors: &[String],
    failed: &[usize],
    h: &Matrix<AlphaPoly<Surd>>,
) -> Gram {
    let kept: Vec<usize> = (0..sensors.len()).filter(|i| !failed.contains(i)).collect();
    let g = h.select_rows(&kept).gram();
    let adj = g.adjugate();
    let det = g.det();
    let names: Vec<&str> = failed.iter().map(|&i| sensors[i].as_str()).collect();
    let v = json!({
        "kind": "gram", "id": format!("gram:{system}:{}", set_key(&names)),
        "rests_on": [axes_id(system)], "system": system, "failed": names,
        "G": rows(&g), "adj": rows(&adj), "det": det.fmt_u(),
    });
    (v, g, adj, det)
}

/// The key of a failure set in ids: the names joined by `+`, `none` when empty.
pub fn set_key(names: &[&str]) -> String {
    if names.is_empty() {
        "none".into()
    } else {
        names.join("+")
    }
}

/// The id of a per-(system, m) certificate.
pub fn mid(kind: &str, system: &str, m: usize) -> String {
    format!("{kind}:{system}:{m}")
}

/// `gcd`: Bézout cofactors of the closed form's numerator a and denominator b.
pub fn gcd(system: &str, m: usize, a: &Poly<Q>, b: &Poly<Q>) -> (Value, Poly<Q>) {
    let (g, s, t) = a.xgcd(b);
    let v = json!({
        "kind": "gcd", "id": mid("gcd", system, m), "rests_on": [mid("er2", system, m)],
        "var": "u", "a": a.fmt_var("u"), "b": b.fmt_var("u"), "g": g.fmt_var("u"),
        "s": s.fmt_var("u"), "t": t.fmt_var("u"),
    });
    (v, g)
}

/// Sign changes of a chain at x, zeros skipped.
pub fn sign_changes(chain: &[Poly<Q>], x: &BigRational) -> usize {
    let signs: Vec<i32> = chain
        .iter()
        .map(|p| p.sign_at(x))
        .filter(|&s| s != 0)
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// `sturm`: the roots of p in (lo, hi] with isolating intervals and the sign
/// changes of p's Sturm chain at every end. The intervals are those of the
/// square-free part, refined to lie in (lo, hi).
pub fn sturm(
    system: &str,
    m: usize,
    p: &Poly<Q>,
    lo: &BigRational,
    hi: &BigRational,
) -> crate::error::Result<(Value, Vec<(BigRational, BigRational)>)> {
    let chain = p.sturm_sequence();
    let sf = p.squarefree_part();
    let mut roots = Vec::new();
    let mut list = Vec::new();
    if !sf.is_constant() {
        for mut iv in sf.isolate_real_roots()? {
            if iv.hi < *lo || iv.lo > *hi {
                continue;
            }
            // A root exactly at an end: lo is outside (lo, hi], hi is the exact root hi.
            if iv.lo <= *lo && *lo <= iv.hi && sf.sign_at(lo) == 0 {
                continue;
            }
            if iv.lo <= *hi && *hi <= iv.hi && sf.sign_at(hi) == 0 {
                iv = crate::algebra::RootInterval {
                    lo: hi.clone(),
                    hi: hi.clone(),
                };
            }
            while !iv.is_exact() && (iv.lo < *lo || iv.hi > *hi) && iv.hi >= *lo && iv.lo <= *hi {
                let w = iv.width() / BigRational::from_integer(4.into());
                iv = sf.refine(&iv, &w);
            }
            if iv.lo < *lo || iv.hi > *hi || (!iv.is_exact() && (iv.hi == *lo || iv.lo == *hi)) {
                continue;
            }
            let entry = if iv.is_exact() {
                json!({"lo": iv.lo.to_string(), "hi": iv.hi.to_string()})
            } else {
                json!({"lo": iv.lo.to_string(), "hi": iv.hi.to_string(),
                       "v_lo": sign_changes(&chain, &iv.lo), "v_hi": sign_changes(&chain, &iv.hi)})
            };
            roots.push(entry);
            list.push((iv.lo.clone(), iv.hi.clone()));
        }
    }
    let v = json!({
        "kind": "sturm", "id": mid("sturm", system, m), "rests_on": [mid("derivative", system, m)],
        "var": "u", "p": p.fmt_var("u"),
        "lo": lo.to_string(), "hi": hi.to_string(),
        "v_lo": sign_changes(&chain, lo), "v_hi": sign_changes(&chain, hi),
        "roots": roots,
    });
    Ok((v, list))
}

/// `derivative`: f′ = numerator/denominator of the closed form of `er2:SYS:m`.
pub fn derivative(system: &str, m: usize, f: &RatFunc<Q>) -> (Value, RatFunc<Q>) {
    let d = f.derivative();
    let v = json!({
        "kind": "derivative", "id": mid("derivative", system, m), "rests_on": [mid("er2", system, m)],
        "var": "u", "numerator": d.numer().fmt_var("u"), "denominator": d.denom().fmt_var("u"),
    });
    (v, d)
}

/// `value`: the closed form at the k-th critical point u.
pub fn value(system: &str, m: usize, k: usize, u: &str, val: &str) -> Value {
    json!({"kind": "value", "id": format!("value:{system}:{m}:{k}"),
           "rests_on": [mid("er2", system, m), mid("sturm", system, m)],
           "var": "u", "u": u, "value": val})
}

/// `minimum`: the global minimisers over 0 < u < 1 and the least value,
/// from the values at every critical point.
pub fn minimum(
    system: &str,
    m: usize,
    values: &[String],
    minimizers: &[String],
    val: &str,
) -> Value {
    let mut on = vec![mid("er2", system, m), mid("sturm", system, m)];
    on.extend(values.iter().cloned());
    json!({"kind": "minimum", "id": mid("minimum", system, m), "rests_on": on,
           "minimizers": minimizers, "value": val})
}

/// `residual`: rᵀH of a relation, and where it vanishes: `identically`, `at`
/// (then `at_u`, one angle where all components are 0) or `never`.
pub fn residual(
    system: &str,
    relation: &str,
    r: &[Alpha<Surd>],
    res: &[Alpha<Surd>],
    valid: &str,
    at_u: Option<&str>,
) -> Value {
    json!({
        "kind": "residual", "id": format!("residual:{system}:{relation}"),
        "rests_on": [axes_id(system)], "system": system, "relation": relation,
        "r": r.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        "residual": res.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        "valid": valid, "at_u": at_u,
    })
}
