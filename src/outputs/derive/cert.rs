//! Certificates: machine-readable facts beside the algebraic steps that are
//! cheaper to check than to find, written in ```` ```certificate ```` blocks
//! and re-verified by `tests/it/certificates.rs` with code that did not
//! produce them. Every value is a string of the expression syntax.
//!
//! | kind | fields | what the checker recomputes |
//! |---|---|---|
//! | `gram` | H, G, adj, det | Hᵀ·H = G and G·adj = adj·G = det·I |
//! | `er2` | sets (failed, det, trace_adj), count, closed_form | (1/count)·Σ trace_adj/det = closed_form |
//! | `gcd` | a, b, g, s, t | s·a + t·b = g, and g divides a and b |
//! | `derivative` | f, numerator, denominator | f′ = numerator/denominator |
//! | `sturm` | p, lo, hi, v_lo, v_hi, roots (lo, hi, v_lo, v_hi) | the sign changes of a fresh Sturm chain |
//! | `value` | f, u, value | f(u) = value in the tower |
//! | `residual` | H, r, residual, at_u | rᵀH = residual, and = 0 at u when given |
//! | `reliability` | n, working, polynomial | Σ over working sets of R^(n−k)(1−R)^k |
//! | `unit` | H | every row has squared length 1 |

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

/// A `gram` certificate with G, adj G and det G.
pub type Gram = (
    Value,
    Matrix<AlphaPoly<Surd>>,
    Matrix<AlphaPoly<Surd>>,
    AlphaPoly<Surd>,
);

/// `gram`: H, G = HᵀH, adj G and det G.
pub fn gram(system: &str, failed: &str, h: &Matrix<AlphaPoly<Surd>>) -> Gram {
    let g = h.gram();
    let adj = g.adjugate();
    let det = g.det();
    let v = json!({
        "kind": "gram", "system": system, "failed": failed,
        "H": rows(h), "G": rows(&g), "adj": rows(&adj), "det": det.fmt_u(),
    });
    (v, g, adj, det)
}

/// `gcd`: Bézout cofactors of a and b.
pub fn gcd(what: &str, a: &Poly<Q>, b: &Poly<Q>) -> (Value, Poly<Q>) {
    let (g, s, t) = a.xgcd(b);
    let v = json!({
        "kind": "gcd", "what": what, "var": "u",
        "a": a.fmt_var("u"), "b": b.fmt_var("u"), "g": g.fmt_var("u"),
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
    what: &str,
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
        "kind": "sturm", "what": what, "var": "u", "p": p.fmt_var("u"),
        "lo": lo.to_string(), "hi": hi.to_string(),
        "v_lo": sign_changes(&chain, lo), "v_hi": sign_changes(&chain, hi),
        "roots": roots,
    });
    Ok((v, list))
}

/// `derivative`: f′ = numerator/denominator.
pub fn derivative(f: &RatFunc<Q>) -> (Value, RatFunc<Q>) {
    let d = f.derivative();
    let v = json!({
        "kind": "derivative", "var": "u", "f": f.to_string(),
        "numerator": d.numer().fmt_var("u"), "denominator": d.denom().fmt_var("u"),
    });
    (v, d)
}

/// `value`: f(u) = value.
pub fn value(f: &RatFunc<Q>, u: &str, val: &str) -> Value {
    json!({"kind": "value", "var": "u", "f": f.to_string(), "u": u, "value": val})
}

/// `residual`: rᵀH and, optionally, the angle where it must vanish.
pub fn residual(
    system: &str,
    relation: &str,
    h: &Matrix<AlphaPoly<Surd>>,
    r: &[Alpha<Surd>],
    res: &[Alpha<Surd>],
    at_u: Option<&str>,
) -> Value {
    json!({
        "kind": "residual", "system": system, "relation": relation, "H": rows(h),
        "r": r.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        "residual": res.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        "at_u": at_u,
    })
}
