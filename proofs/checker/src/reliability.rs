//! The reliability rules of §4. Each sensor works with probability R; an
//! array works while the sensors left span, so its reliability is
//! P(R) = Σ_{S tolerated} R^(n−|S|)·(1 − R)^|S|. The tolerated sets are those
//! of the `rank` fact (det G ≢ 0), or, for an orthogonal system whose
//! tolerated failures §3 describes in words, the described sets; at an
//! exceptional u of a rank fact the sets with det G(u) = 0 drop out.
//! Polynomials on (0, 1) are compared by the exact sign of their difference
//! (Sturm chains, Yun's square-free parts: [`crate::poly::sign_on_unit`]).

use crate::check::{arr, cmp, ensure, names, s, strs, Checker, R};
use crate::expr;
use crate::poly::{sign_on_unit, QPoly};
use crate::rank::{described_roots, described_sets, rank_of, rank_systems, roots_open, Rank};
use crate::rules::{int, root, word};
use crate::tower::Num;
use num_rational::BigRational as Q;
use num_traits::{One, Zero};
use serde_json::Value;

/// Σ over the sets of R^(n−|S|)(1 − R)^|S|, a set given by its kept rows.
fn sum_over(n: usize, kept: &[&Vec<usize>]) -> QPoly {
    let r = QPoly(vec![Q::zero(), Q::one()]);
    let one_minus = QPoly(vec![Q::one(), -Q::one()]);
    let mut p = QPoly::default();
    for k in kept {
        let mut t = QPoly::constant(Q::one());
        for _ in 0..k.len() {
            t = t.mul(&r);
        }
        for _ in 0..n - k.len() {
            t = t.mul(&one_minus);
        }
        p = p.add(&t);
    }
    p
}

/// A system's reliability as designed (first) and at each exceptional u.
fn variants(c: &Checker, deps: &[String], sys: &str) -> R<Vec<QPoly>> {
    let r: &Rank = rank_of(c, deps, sys)?;
    let n = r.sensors.len();
    let design = match described_roots(c, deps).iter().find(|(x, _)| x == sys) {
        Some((_, root)) => {
            let d = described_sets(root, &r.sensors)?;
            sum_over(n, &d.iter().collect::<Vec<_>>())
        }
        None => sum_over(
            n,
            &r.sets
                .iter()
                .filter(|x| x.spans)
                .map(|x| &x.kept)
                .collect::<Vec<_>>(),
        ),
    };
    let mut out = vec![design];
    let mut seen: Vec<Num> = Vec::new();
    for z in r.sets.iter().flat_map(|x| x.zeros.iter()) {
        let mut new = true;
        for y in &seen {
            new &= cmp(y, z)? != 0;
        }
        if !new {
            continue;
        }
        seen.push(z.clone());
        let mut kept = Vec::new();
        for x in r.sets.iter().filter(|x| x.spans) {
            let mut zero_here = false;
            for y in &x.zeros {
                zero_here |= cmp(y, z)? == 0;
            }
            if !zero_here {
                kept.push(&x.kept);
            }
        }
        out.push(sum_over(n, &kept));
    }
    Ok(out)
}

/// Every rank and described fact among `deps` is of one of `systems`, and
/// the only other printed root is the rule's own.
fn all_used(c: &Checker, deps: &[String], systems: &[String]) -> R<()> {
    ensure(
        c.deps_of(deps, "printed").len() == described_roots(c, deps).len() + 1,
        "rests on a printed root the rule does not read",
    )?;
    for x in rank_systems(c, deps) {
        ensure(systems.contains(&x), format!("rests on rank:{x}, not used"))?;
    }
    for (x, _) in described_roots(c, deps) {
        ensure(
            systems.contains(&x),
            format!("a described root of {x}, not used"),
        )?;
    }
    Ok(())
}

/// p ≥ q on [0, 1] (`strict`: p > q on (0, 1)), by the sign of p − q.
fn ge(p: &QPoly, q: &QPoly, strict: bool) -> bool {
    let d = p.sub(q);
    if strict {
        !d.is_zero() && roots_open(&d) == 0 && sign_on_unit(&d) == Some(1)
    } else {
        d.is_zero() || sign_on_unit(&d) == Some(1)
    }
}

/// `reliability-equals` (Table 1): the printed polynomial is each named
/// system's reliability as designed (else fails), and also at every
/// exceptional angle (else conditional).
pub(crate) fn equals(c: &Checker, deps: &[String]) -> R<&'static str> {
    let p = root(c, deps, "systems")?;
    let printed = expr::qpoly(s(p, "expr")?)?;
    let systems = names(&p["systems"])?;
    all_used(c, deps, &systems)?;
    let (mut wrong, mut excepted) = (false, false);
    for sys in &systems {
        let v = variants(c, deps, sys)?;
        wrong |= v[0] != printed;
        excepted |= v[1..].iter().any(|x| *x != printed);
    }
    Ok(if wrong {
        "fails"
    } else if excepted {
        "conditional"
    } else {
        "holds"
    })
}

/// `printed-ge` (Table 1's comparisons): each pair [P, Q] of printed
/// polynomials has P ≥ Q on [0, 1].
pub(crate) fn printed_ge(c: &Checker, deps: &[String]) -> R<&'static str> {
    let pairs = arr(root(c, deps, "pairs")?, "pairs")?;
    let polys: Vec<(&str, &Value)> = c
        .deps_of(deps, "printed")
        .into_iter()
        .filter(|(v, _)| v.get("pairs").is_none())
        .map(|(v, _)| (v["id"].as_str().unwrap_or(""), v))
        .collect();
    let find = |name: &str| -> R<QPoly> {
        let f: Vec<&(&str, &Value)> = polys
            .iter()
            .filter(|(id, _)| id.ends_with(&format!(".{name}")))
            .collect();
        ensure(f.len() == 1, format!("no printed {name}"))?;
        expr::qpoly(s(f[0].1, "expr")?)
    };
    let mut used: Vec<String> = Vec::new();
    let mut all = true;
    for pair in pairs {
        let pq = strs(pair)?;
        ensure(pq.len() == 2, "a pair expected")?;
        all &= ge(&find(&pq[0])?, &find(&pq[1])?, false);
        used.extend(pq);
    }
    for (id, _) in &polys {
        ensure(
            used.iter().any(|u| id.ends_with(&format!(".{u}"))),
            format!("rests on {id}, not compared"),
        )?;
    }
    Ok(word(all))
}

/// `dominates` (abstract, Fig. 13): for each pair [A, B] of systems every
/// variant of A is ≥ (`strict`: >) every variant of B on (0, 1); holds when
/// all are, conditional when the designed ones are but an exceptional one is
/// not, fails otherwise. For Fig. 13, t > 0 is 0 < R < 1 (R = e^(−t/t0)).
pub(crate) fn dominates(c: &Checker, deps: &[String]) -> R<&'static str> {
    let p = root(c, deps, "pairs")?;
    let strict = p["strict"].as_bool().ok_or("field 'strict' missing")?;
    let (mut generic, mut all) = (true, true);
    let mut used: Vec<String> = Vec::new();
    let mut seen: Vec<Vec<String>> = Vec::new();
    for pair in arr(p, "pairs")? {
        let ab = strs(pair)?;
        ensure(ab.len() == 2, "a pair expected")?;
        ensure(!seen.contains(&ab), "a pair is listed twice")?;
        let (va, vb) = (variants(c, deps, &ab[0])?, variants(c, deps, &ab[1])?);
        for (i, x) in va.iter().enumerate() {
            for (j, y) in vb.iter().enumerate() {
                let ok = ge(x, y, strict);
                all &= ok;
                if i == 0 && j == 0 {
                    generic &= ok;
                }
            }
        }
        used.extend(ab.iter().cloned());
        seen.push(ab);
    }
    all_used(c, deps, &used)?;
    Ok(match (generic, all) {
        (true, true) => "holds",
        (true, false) => "conditional",
        _ => "fails",
    })
}

/// `eq27`: each printed case of eq (27) (n sensors, any m may fail) equals
/// Σ over every set of at most m failures, enumerated, of R^(n−|S|)(1 − R)^|S|.
pub(crate) fn eq27(c: &Checker, deps: &[String]) -> R<&'static str> {
    let cases = arr(root(c, deps, "cases")?, "cases")?;
    ensure(!cases.is_empty(), "no case")?;
    let (mut all, mut seen) = (true, Vec::new());
    for x in cases {
        let (n, m) = (int(s(x, "n")?)?, int(s(x, "m")?)?);
        ensure(m < n && n <= 12, "m ≥ n, or n > 12")?;
        ensure(
            !seen.contains(&(n, m)),
            format!("the case n = {n}, m = {m} twice"),
        )?;
        seen.push((n, m));
        let sets: Vec<Vec<usize>> = (0u32..1 << n)
            .filter(|k| k.count_ones() as usize <= m)
            .map(|k| (0..n).filter(|i| k & (1 << i) == 0).collect())
            .collect();
        let truth = sum_over(n, &sets.iter().collect::<Vec<_>>());
        all &= expr::qpoly(s(x, "expr")?)? == truth;
    }
    // every case 0 ≤ m < n ≤ N of the table, none left out
    let top = seen.iter().map(|&(n, _)| n).max().unwrap_or(0);
    ensure(
        seen.len() == top * (top + 1) / 2,
        format!("not every case m < n ≤ {top}"),
    )?;
    Ok(word(all))
}
