//! The rules of §5, Appendix 1 and Table 2, on `gram`, `er2`, `axes` and
//! `rank` facts.
//!
//! - `left-inverse`: M = adj(G)·H_Sᵀ/det G gives M·H_S = adj(G)·G/det G, so
//!   M·H_S = I exactly when adj(G)·G = det(G)·I; checked for the G, adj G of
//!   every accepted `gram` certificate (recomputed from H when accepted), one
//!   per spanning failure set of every `rank` fact.
//! - `counts` (eq 37): the failure sets of m among n, enumerated, against
//!   the stated count and n!/(m!(n − m)!).
//! - `errors` (Appendix 1): E_xk² = adj(G)_kk/det G, E_T² = tr adj(G)/det G,
//!   E_R(n, m)² the closed form of `er2` (Σ over the sets / C(n, m)),
//!   compared exactly with the squares of the printed values.
//! - `table2`: Table 2's column equals H entry by entry, and the dot
//!   products that eq (8) or (12) says are equal are.
//! - `all-unit`: a `unit` fact (every row of H of squared length 1) for
//!   each of the systems a printed root names, and no other.

use crate::check::{
    arr, ensure, matrix, poly_alpha, s, same_alpha, same_matrix, strs, Checker, Fact, R,
};
use crate::expr;
use crate::rank::{rank_of, rank_systems};
use crate::ring::{trace, Alpha, Frac, Mat};
use crate::rules::{int, root, word};
use num_bigint::BigInt;
use serde_json::Value;

fn same_set(a: &[String], b: &[String]) -> bool {
    let (mut a, mut b) = (a.to_vec(), b.to_vec());
    a.sort();
    b.sort();
    a == b
}

fn product(a: &Mat, b: &Mat) -> Mat {
    (0..3)
        .map(|i| {
            (0..3)
                .map(|j| (0..3).fold(Alpha::default(), |acc, k| acc.add(&a[i][k].mul(&b[k][j]))))
                .collect()
        })
        .collect()
}

/// adj(G)·G = G·adj(G) = det(G)·I for the G, adj, det of a `gram` certificate.
fn inverse_holds(v: &Value) -> R<bool> {
    let (g, adj, d) = (
        matrix(&v["G"])?,
        matrix(&v["adj"])?,
        expr::alpha(s(v, "det")?)?,
    );
    for p in [product(&adj, &g), product(&g, &adj)] {
        for (i, row) in p.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                let want = if i == j { d.clone() } else { Alpha::default() };
                if !same_alpha(x, &want)? {
                    return Ok(false);
                }
            }
        }
    }
    Ok(true)
}

/// The `gram` certificate among `deps` of `system` without `failed`.
fn gram_of<'a>(grams: &[(&'a Value, &Fact)], system: &str, failed: &[String]) -> R<&'a Value> {
    let mut found = Vec::new();
    for (v, _) in grams {
        if v["system"] == system && same_set(&strs(&v["failed"])?, failed) {
            found.push(*v);
        }
    }
    ensure(
        found.len() == 1,
        format!("no gram certificate of {system} without {failed:?}"),
    )?;
    Ok(found[0])
}

/// `left-inverse`: M·H = I for every spanning set of every system.
pub(crate) fn left_inverse(c: &Checker, deps: &[String]) -> R<&'static str> {
    let grams = c.deps_of(deps, "gram");
    let systems = rank_systems(c, deps);
    ensure(!systems.is_empty(), "no rank certificate")?;
    let (mut covered, mut all) = (0, true);
    for sys in &systems {
        for set in rank_of(c, deps, sys)?.sets.iter().filter(|x| x.spans) {
            all &= inverse_holds(gram_of(&grams, sys, &set.failed)?)?;
            covered += 1;
        }
    }
    ensure(
        covered == grams.len(),
        "rests on a gram certificate of no spanning set",
    )?;
    Ok(word(all))
}

fn factorial(n: usize) -> BigInt {
    (1..=n).fold(BigInt::from(1), |a, k| a * BigInt::from(k))
}

/// `counts`: the stated counts of failure sets of n sensors, for
/// m = 1, 2, … in order, are C(n, m), by enumeration and by eq (37).
pub(crate) fn counts(c: &Checker, deps: &[String]) -> R<&'static str> {
    let list = arr(root(c, deps, "counts")?, "counts")?;
    ensure(!list.is_empty(), "no count")?;
    let mut all = true;
    for x in list {
        let n = int(s(x, "n")?)?;
        let stated = strs(&x["sets"])?;
        ensure(
            stated.len() <= n && n <= 12,
            "more counts than n, or n > 12",
        )?;
        for (k, count) in stated.iter().enumerate() {
            let (m, count) = (k + 1, int(count)?);
            let enumerated = (0u32..1 << n)
                .filter(|k| k.count_ones() as usize == m)
                .count();
            let formula = factorial(n) / (factorial(m) * factorial(n - m));
            all &= enumerated == count && formula == BigInt::from(count);
        }
    }
    Ok(word(all))
}

/// `all-unit`: one accepted `unit` fact per system of the root, no other.
pub(crate) fn all_unit(c: &Checker, deps: &[String]) -> R<&'static str> {
    let systems = strs(&root(c, deps, "systems")?["systems"])?;
    let units: Vec<&str> = c
        .deps_of(deps, "unit")
        .into_iter()
        .filter_map(|(v, _)| v["system"].as_str())
        .collect();
    for (k, x) in systems.iter().enumerate() {
        ensure(!systems[..k].contains(x), format!("{x} is named twice"))?;
        ensure(
            units.contains(&x.as_str()),
            format!("no unit certificate of {x}"),
        )?;
    }
    ensure(
        units.len() == systems.len(),
        "a unit certificate of a system not named",
    )?;
    Ok("holds")
}

/// `errors`: every printed squared value of Appendix 1 equals the derived one.
pub(crate) fn errors(c: &Checker, deps: &[String]) -> R<&'static str> {
    let values = arr(root(c, deps, "values")?, "values")?;
    let grams = c.deps_of(deps, "gram");
    let er2s = c.deps_of(deps, "er2");
    let mut used: Vec<String> = Vec::new();
    let mut all = true;
    for x in values {
        let (sys, q) = (s(x, "system")?, s(x, "quantity")?);
        let printed = expr::frac(s(x, "squared")?)?;
        let derived = if let Some(nm) = q.strip_prefix("E_R(").and_then(|r| r.strip_suffix(')')) {
            let (n, m) = nm.split_once(',').ok_or("E_R(n,m) expected")?;
            let id = format!("er2:{sys}:{m}");
            let found: Vec<&(&Value, &Fact)> = er2s
                .iter()
                .filter(|(v, _)| v["id"] == id.as_str())
                .collect();
            ensure(found.len() == 1, format!("must rest on {id}"))?;
            ensure(
                found[0].0["n"].as_u64().map(|k| k.to_string()) == Some(n.to_string()),
                format!("{q}: {sys} has not n = {n} sensors"),
            )?;
            used.push(id);
            match found[0].1 {
                Fact::Er2 { n, d, .. } => Frac {
                    n: poly_alpha(n),
                    d: poly_alpha(d),
                },
                _ => return Err("not er2".into()),
            }
        } else {
            let g = gram_of(&grams, sys, &strs(&x["failed"])?)?;
            used.push(s(g, "id")?.to_string());
            let adj = matrix(&g["adj"])?;
            let d = expr::alpha(s(g, "det")?)?;
            let n = match q {
                "E_x1" => adj[0][0].clone(),
                "E_x2" => adj[1][1].clone(),
                "E_x3" => adj[2][2].clone(),
                "E_T" => trace(&adj),
                _ => return Err(format!("unknown quantity '{q}'")),
            };
            Frac { n, d }
        };
        all &= derived.same(&printed)?;
    }
    for (v, _) in grams.iter().chain(er2s.iter()) {
        let id = s(v, "id")?;
        ensure(
            used.iter().any(|u| u == id),
            format!("rests on {id}, not used"),
        )?;
    }
    Ok(word(all))
}

/// `table2`: the printed column is H, and the named dot products are equal.
pub(crate) fn table2(c: &Checker, deps: &[String]) -> R<&'static str> {
    let (sensors, h) = c.axes(deps)?;
    ensure(
        c.deps_of(deps, "printed").len() == 1,
        "one printed root expected",
    )?;
    let p = root(c, deps, "rows")?;
    let axes = c.deps_of(deps, "axes")[0].0;
    ensure(axes["system"] == p["of"], "the column is of another system")?;
    let same = same_matrix(&matrix(&p["rows"])?, &h)?;
    let mut dots: Vec<Alpha> = Vec::new();
    for pair in arr(p, "equal_dots")? {
        let ab = strs(pair)?;
        ensure(ab.len() == 2, "a pair expected")?;
        let idx = |x: &String| {
            sensors
                .iter()
                .position(|y| y == x)
                .ok_or(format!("no sensor '{x}'"))
        };
        let (i, j) = (idx(&ab[0])?, idx(&ab[1])?);
        dots.push((0..3).fold(Alpha::default(), |a, k| a.add(&h[i][k].mul(&h[j][k]))));
    }
    let mut equal = true;
    for d in dots.iter().skip(1) {
        equal &= same_alpha(d, &dots[0])?;
    }
    Ok(word(same && equal))
}
