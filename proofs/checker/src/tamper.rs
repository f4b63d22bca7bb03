//! The tamper harness (not part of the trusted base): seeded mutations of the
//! certificates, each one a change of the mathematics, every one of which the
//! checker must reject. `redimu-check DIR --tamper N [--seed S]` prints
//! "N tampers, K rejected" and the survivors.
//!
//! Mutations: a digit of a value changed (only when the value parsed before
//! and after differs), a value's sign flipped, a JSON count changed by one, a
//! listed set, root, case, system or statement dropped or duplicated, a root interval moved, a link of
//! `rests_on` redirected to another certificate of the same kind, a root input
//! (`axes`, `printed`) changed, a zero of a `rank` set dropped or added, a
//! verdict changed; of a stated `axes` root also a stated component made
//! silent, a silent one stated, an equal-dots pair changed (its constants'
//! values and β's degrees are values like any other).

use crate::check::Checker;
use crate::expr;
use crate::poly::{sign_changes, sturm_chain, QPoly};
use crate::read::Cert;
use num_rational::BigRational as Q;
use num_traits::{One, Zero};
use serde_json::Value;
use std::collections::HashMap;

/// A small seeded generator (xorshift64*), enough to pick mutations.
pub struct Rng(u64);

impl Rng {
    /// A generator from a seed.
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    /// The next number below n (n > 0).
    pub fn below(&mut self, n: usize) -> usize {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 33) as usize % n
    }
}

const LABELS: &[&str] = &[
    // names (of systems, sensors, formulas): labels, see docs/robustness.md
    "kind",
    "id",
    "system",
    "what",
    "claim",
    "rule",
    "var",
    "relation",
    "valid",
    "verdict",
    "about",
    "failed",
    "sensors",
    "working",
    "rests_on",
    "pairs",
    "source",
    "means",
    "name",
    "symbol",
    "half_angle",
    "given",
    "solved",
];

/// Paths (keys and indices) to the string leaves that hold mathematics.
fn math_leaves(v: &Value, path: &mut Vec<Value>, out: &mut Vec<Vec<Value>>) {
    match v {
        Value::String(_) => out.push(path.clone()),
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Value::from(i));
                math_leaves(x, path, out);
                path.pop();
            }
        }
        Value::Object(o) => {
            for (k, x) in o {
                if LABELS.contains(&k.as_str()) {
                    continue;
                }
                path.push(Value::from(k.clone()));
                math_leaves(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

fn at<'v>(v: &'v mut Value, path: &[Value]) -> &'v mut Value {
    path.iter().fold(v, |acc, p| match p {
        Value::String(k) => &mut acc[k.as_str()],
        Value::Number(i) => &mut acc[i.as_u64().unwrap_or(0) as usize],
        _ => acc,
    })
}

/// Whether two value strings differ as mathematics (a text that does not parse differs).
fn differs(a: &str, b: &str) -> bool {
    match (expr::frac(a), expr::frac(b)) {
        (Ok(x), Ok(y)) => !x.same(&y).unwrap_or(false),
        _ => a != b,
    }
}

/// Whether the H the checker builds from a mutated `axes` root is the old H
/// with some rows reversed (sensors turned round): G = HᵀH, every det, the
/// spanning sets and unit lengths are unchanged by it, so it is no change
/// of what is certified. A root that no longer builds is a change.
fn rows_reversed(old: &Value, new: &Value) -> bool {
    let (Ok(a), Ok(b)) = (crate::axes::build(old), crate::axes::build(new)) else {
        return false;
    };
    a.h.len() == b.h.len()
        && a.h.iter().zip(&b.h).all(|(x, y)| {
            let same = |sign: bool| {
                x.iter().zip(y).all(|(p, q)| {
                    let q = if sign { q.neg() } else { q.clone() };
                    p.sub(&q).is_zero().unwrap_or(false)
                })
            };
            same(false) || same(true)
        })
}

/// A mutation of what a stated `axes` root says: a stated component made
/// silent, a silent one stated, or a pair of its equal dot products changed
/// to one whose dot product differs.
fn mutate_stated(old: &Value, rng: &mut Rng) -> Option<(String, Value)> {
    let mut v = old.clone();
    let n = v["stated"].as_array()?.len();
    if rng.below(2) == 0 || v["equal_dots"].is_null() {
        let (i, k) = (rng.below(n), rng.below(3));
        let cell = &mut v["stated"][i][k];
        let what = if cell.is_null() {
            let e = ["0", "s", "c", "1/2"][rng.below(4)];
            *cell = serde_json::json!({"expr": e, "source": "tampered"});
            "a silent component stated"
        } else {
            *cell = Value::Null;
            "a stated component made silent"
        };
        return Some((format!("axes: {what}"), v));
    }
    let built = crate::axes::build(old).ok()?;
    let pairs = v["equal_dots"]["pairs"].as_array_mut()?;
    let j = rng.below(pairs.len());
    let dot = |p: &Value| -> Option<crate::ring::Alpha> {
        let idx = |x: &Value| built.sensors.iter().position(|y| x == y.as_str());
        let (a, b) = (idx(&p[0])?, idx(&p[1])?);
        Some((0..3).fold(crate::ring::Alpha::default(), |acc, k| {
            acc.add(&built.h[a][k].mul(&built.h[b][k]))
        }))
    };
    let before = dot(&pairs[j])?;
    pairs[j][1] = Value::from(built.sensors[rng.below(n)].clone());
    let after = dot(&pairs[j])?;
    if before.sub(&after).is_zero().unwrap_or(true) {
        return None;
    }
    Some(("axes: an equal-dots pair changed".into(), v))
}

/// Roots of p in the closed interval [lo, hi].
fn roots_closed(p: &QPoly, lo: &Q, hi: &Q) -> usize {
    if lo > hi {
        return 0;
    }
    let ch = sturm_chain(p);
    sign_changes(&ch, lo) - sign_changes(&ch, hi) + usize::from(p.eval(lo).is_zero())
}

/// Whether every root interval of a mutated `sturm` certificate still
/// isolates the same root as before (a valid certificate of the same fact).
fn same_roots(old: &Value, new: &Value) -> bool {
    let Ok(p) = expr::qpoly(old["p"].as_str().unwrap_or("")) else {
        return false;
    };
    let iv = |r: &Value| -> Option<(Q, Q)> {
        Some((
            expr::rat(r["lo"].as_str()?).ok()?,
            expr::rat(r["hi"].as_str()?).ok()?,
        ))
    };
    let (Some(a), Some(b)) = (old["roots"].as_array(), new["roots"].as_array()) else {
        return false;
    };
    a.len() == b.len()
        && a.iter().zip(b).all(|(x, y)| match (iv(x), iv(y)) {
            (Some((a0, a1)), Some((b0, b1))) => {
                let (lo, hi) = (a0.clone().max(b0.clone()), a1.clone().min(b1.clone()));
                b0 >= Q::zero()
                    && b1 <= Q::one()
                    && roots_closed(&p, &b0, &b1) == 1
                    && roots_closed(&p, &lo, &hi) == 1
            }
            _ => false,
        })
}

/// Whether two `printed` roots state the same (everything but their id and
/// description equal: the Table 3 u and the u of §7 about one E_R, say): a
/// link moved from one to the other is no change of the mathematics.
fn same_statement(certs: &[Cert], a: &str, b: &str) -> bool {
    let body = |id: &str| {
        certs.iter().find(|c| c.v["id"] == id).map(|c| {
            let mut v = c.v.clone();
            if let Some(o) = v.as_object_mut() {
                o.remove("id");
                o.remove("what");
            }
            v
        })
    };
    let (x, y) = (body(a), body(b));
    x.is_some() && x == y && x.as_ref().is_some_and(|v| v["kind"] == "printed")
}

/// One mutation of certificate `i`; None when the chosen one does not apply.
fn mutate(certs: &[Cert], i: usize, rng: &mut Rng) -> Option<(String, Value)> {
    let mut v = certs[i].v.clone();
    let kind = v["kind"].as_str().unwrap_or("").to_string();
    match rng.below(9) {
        0 | 1 => {
            let mut leaves = Vec::new();
            math_leaves(&v, &mut Vec::new(), &mut leaves);
            if leaves.is_empty() {
                return None;
            }
            let path = &leaves[rng.below(leaves.len())];
            let old = at(&mut v, path).as_str()?.to_string();
            let new = if rng.below(2) == 0 {
                let digits: Vec<usize> = old
                    .char_indices()
                    .filter(|(_, c)| c.is_ascii_digit())
                    .map(|(k, _)| k)
                    .collect();
                if digits.is_empty() {
                    return None;
                }
                let k = digits[rng.below(digits.len())];
                let d = old.as_bytes()[k] - b'0';
                let nd = (d + 1 + rng.below(9) as u8) % 10;
                format!("{}{}{}", &old[..k], nd, &old[k + 1..])
            } else {
                format!("-({old})")
            };
            if !differs(&old, &new) {
                return None;
            }
            *at(&mut v, path) = Value::String(new);
            if kind == "axes" && rows_reversed(&certs[i].v, &v) {
                return None;
            }
            if kind == "sturm" && same_roots(&certs[i].v, &v) {
                return None;
            }
            Some((format!("{kind}: value {path:?} changed"), v))
        }
        2 => {
            let key = ["v_lo", "v_hi", "m", "n", "count", "left", "sensors"]
                .into_iter()
                .find(|k| v[*k].is_u64())?;
            let x = v[key].as_u64()?;
            v[key] = Value::from(if x == 0 { 1 } else { x - 1 });
            Some((format!("{kind}: {key} changed"), v))
        }
        3 | 4 => {
            let key = [
                "sets",
                "working",
                "roots",
                "failed",
                "minimizers",
                "r",
                "cases",
                "systems",
                "statements",
                "stated",
                "relations",
                "given",
                "solved",
            ]
            .into_iter()
            .find(|k| v[*k].as_array().is_some_and(|a| !a.is_empty()))?;
            let a = v[key].as_array_mut()?;
            let k = rng.below(a.len());
            if rng.below(2) == 0 {
                a.remove(k);
                Some((format!("{kind}: an element of {key} dropped"), v))
            } else {
                let x = a[k].clone();
                a.insert(k, x);
                Some((format!("{kind}: an element of {key} duplicated"), v))
            }
        }
        5 => {
            let roots = v["roots"].as_array_mut()?;
            if roots.is_empty() {
                return None;
            }
            let k = rng.below(roots.len());
            for end in ["lo", "hi"] {
                let old = roots[k][end].as_str()?.to_string();
                roots[k][end] = Value::String(format!("({old}) + 1/7"));
            }
            if same_roots(&certs[i].v, &v) {
                return None;
            }
            Some(("sturm: a root interval moved".into(), v))
        }
        6 => {
            let deps = v["rests_on"].as_array()?.clone();
            if deps.is_empty() {
                return None;
            }
            let k = rng.below(deps.len());
            let old = deps[k].as_str()?;
            let dk = certs.iter().find(|c| c.v["id"] == old)?.v["kind"].clone();
            let others: Vec<&str> = certs
                .iter()
                .filter(|c| c.v["kind"] == dk && c.v["id"] != old)
                .filter_map(|c| c.v["id"].as_str())
                .filter(|id| !deps.iter().any(|d| d == id))
                .collect();
            if others.is_empty() {
                return None;
            }
            let new = others[rng.below(others.len())];
            if same_statement(certs, old, new) {
                return None;
            }
            v["rests_on"][k] = Value::from(new);
            Some((format!("{kind}: a link redirected"), v))
        }
        7 if kind == "axes" && v.get("stated").is_some() => mutate_stated(&certs[i].v, rng),
        7 if kind == "rank" => {
            let sets = v["sets"].as_array_mut()?;
            let k = rng.below(sets.len());
            let zeros = sets[k]["zeros"].as_array_mut()?;
            if zeros.is_empty() {
                let x = ["1/2", "1/3", "(5 - sqrt(5))/10"][rng.below(3)];
                zeros.push(Value::from(x));
                Some(("rank: a zero added".into(), v))
            } else {
                zeros.remove(rng.below(zeros.len()));
                Some(("rank: a zero dropped".into(), v))
            }
        }
        _ => {
            if kind == "verdict" {
                let old = v["verdict"].as_str()?.to_string();
                v["verdict"] = Value::from(if old == "holds" { "fails" } else { "holds" });
                return Some(("verdict changed".into(), v));
            }
            None
        }
    }
}

/// Whether the checker rejects the certificates with `certs[i]` replaced by
/// `v`: the mutated one, what it rests on, and everything that rests on it
/// (transitively) are checked; the rest is untouched and checked before.
fn rejected(certs: &[Cert], dependents: &HashMap<String, Vec<usize>>, i: usize, v: Value) -> bool {
    let mut all = certs.to_vec();
    all[i].v = v;
    let Ok(mut c) = Checker::new(&all) else {
        return true;
    };
    let mut todo = vec![i];
    let mut seen = vec![false; all.len()];
    while let Some(k) = todo.pop() {
        if seen[k] {
            continue;
        }
        seen[k] = true;
        if c.accept_index(k).is_err() {
            return true;
        }
        let id = certs[k].v["id"].as_str().unwrap_or("");
        todo.extend(dependents.get(id).into_iter().flatten());
    }
    false
}

/// Runs `n` seeded mutations; returns (tampers, rejected, the survivors' descriptions).
pub fn run(certs: &[Cert], n: usize, seed: u64) -> (usize, usize, Vec<String>) {
    let mut dependents: HashMap<String, Vec<usize>> = HashMap::new();
    for (k, c) in certs.iter().enumerate() {
        for d in c.v["rests_on"].as_array().into_iter().flatten() {
            if let Some(d) = d.as_str() {
                dependents.entry(d.to_string()).or_default().push(k);
            }
        }
    }
    let mut rng = Rng::new(seed);
    let (mut tampers, mut rej, mut survivors) = (0, 0, Vec::new());
    let mut tries = 0;
    while tampers < n && tries < 100 * n {
        tries += 1;
        let i = rng.below(certs.len());
        let Some((what, v)) = mutate(certs, i, &mut rng) else {
            continue;
        };
        tampers += 1;
        if rejected(certs, &dependents, i, v) {
            rej += 1;
        } else {
            survivors.push(format!(
                "{}:{}: {}: {what}",
                certs[i].file, certs[i].line, certs[i].v["id"]
            ));
        }
    }
    (tampers, rej, survivors)
}
