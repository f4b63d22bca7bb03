//! `rank` certificates and the tolerance rules of §3.
//!
//! A failure set S spans the three body axes at α exactly when
//! det G(α) ≠ 0, G = H_SᵀH_S. For every set that keeps three sensors or more
//! the checker recomputes det G in the s, c ring, decides det G ≢ 0, and
//! certifies the exceptional angles: every listed u is checked exactly
//! (det G = 0 at s = √u, c = √(1 − u) in the tower), and that no other u of
//! (0, 1) is a zero is counted by Sturm chains:
//!
//! - det G = A(u), a polynomial: its zeros are the roots of A in (0, 1);
//! - det G = A(u) + D(u)·s·c: with w = s·c = √(u(1 − u)) > 0, A + D·w = 0
//!   exactly where N = A² − D²·u(1 − u) = 0 and A·D < 0, or A = D = 0. The
//!   first are counted by a Tarski query (Sturm–Tarski: the signed remainder
//!   chain of N, N′·A·D gives #{N = 0, AD > 0} − #{N = 0, AD < 0}), the
//!   second are the roots of gcd(A, D).
//!
//! Any other shape (terms in s or c alone) is an error: not decided here.

use crate::check::{arr, cmp, ensure, kept_rows, s, same_alpha, strs, Checker, Fact, R};
use crate::expr;
use crate::poly::{gcd, sign_changes, QPoly};
use crate::ring::{det, gram, Alpha};
use crate::tower::{sqrt, Num};
use num_rational::BigRational as Q;
use num_traits::{One, Zero};
use serde_json::Value;

/// One failure set of a `rank` certificate.
#[derive(Clone, Debug)]
pub struct SetRank {
    /// The rows kept (indices into the sensors).
    pub kept: Vec<usize>,
    /// The sensors failed.
    pub failed: Vec<String>,
    /// det G ≢ 0.
    pub spans: bool,
    /// The u in (0, 1) where det G = 0.
    pub zeros: Vec<Num>,
}

/// What a `rank` certificate established about a system.
#[derive(Clone, Debug)]
pub struct Rank {
    /// The system.
    pub system: String,
    /// Its sensors.
    pub sensors: Vec<String>,
    /// Every failure set that keeps three sensors or more.
    pub sets: Vec<SetRank>,
}

/// Checks a `rank` certificate against the axes it rests on.
pub(crate) fn check_rank(c: &Checker, v: &Value, deps: &[String]) -> R<Fact> {
    let (sensors, h) = c.axes(deps)?;
    let n = sensors.len();
    ensure(n <= 12, "too many sensors")?;
    let mut sets: Vec<SetRank> = Vec::new();
    for x in arr(v, "sets")? {
        let failed = strs(&x["failed"])?;
        let kept = kept_rows(&sensors, &failed)?;
        ensure(kept.len() >= 3, "a set keeps fewer than three sensors")?;
        ensure(
            !sets.iter().any(|s| s.kept == kept),
            "a failure set is listed twice",
        )?;
        let dt = det(&gram(&kept.iter().map(|&k| h[k].clone()).collect()));
        ensure(same_alpha(&dt, &expr::alpha(s(x, "det")?)?)?, "det ≠ det G")?;
        let spans = !dt.is_zero()?;
        let zeros: Vec<Num> = strs(&x["zeros"])?
            .iter()
            .map(|z| expr::num(z))
            .collect::<R<_>>()?;
        if spans {
            check_zeros(&dt, &zeros)?;
        } else {
            ensure(zeros.is_empty(), "zeros listed where det G ≡ 0")?;
        }
        sets.push(SetRank {
            kept,
            failed,
            spans,
            zeros,
        });
    }
    let all = (0u32..1 << n)
        .filter(|m| n - m.count_ones() as usize >= 3)
        .count();
    ensure(
        sets.len() == all,
        "not every failure set that keeps three sensors is listed",
    )?;
    Ok(Fact::Rank(Rank {
        system: s(v, "system")?.to_string(),
        sensors,
        sets,
    }))
}

/// Every listed zero is one, in (0, 1), listed once, and there are no others.
fn check_zeros(dt: &Alpha, zeros: &[Num]) -> R<()> {
    for (k, z) in zeros.iter().enumerate() {
        ensure(
            z.sign()? > 0 && cmp(z, &Num::int(1))? < 0,
            "a zero outside 0 < u < 1",
        )?;
        for y in &zeros[..k] {
            ensure(cmp(y, z)? != 0, "a zero listed twice")?;
        }
        let (sn, cs) = (sqrt(z)?, sqrt(&Num::int(1).sub(z))?);
        ensure(dt.at(z, &sn, &cs).is_zero()?, "det G ≠ 0 at a listed zero")?;
    }
    ensure(
        zeros.len() == zero_count(dt)?,
        "not every zero of det G in 0 < u < 1 is listed",
    )
}

/// A part of an α-ring element as a polynomial over Q, after division by `k`.
fn part_q(a: &Alpha, part: usize, k: &Num) -> R<QPoly> {
    let inv = k.inv()?;
    let c: Option<Vec<Q>> = a.part(part).iter().map(|x| x.mul(&inv).as_rat()).collect();
    Ok(QPoly(c.ok_or("det G is not a multiple of a polynomial over Q")?).trim())
}

/// The number of u in (0, 1) where det G = 0 (det G ≢ 0).
fn zero_count(dt: &Alpha) -> R<usize> {
    ensure(
        dt.part(1).is_empty() && dt.part(2).is_empty(),
        "det G has terms in s or c alone: not decided by this checker",
    )?;
    let lead = dt
        .part(0)
        .last()
        .or(dt.part(3).last())
        .ok_or("det G = 0")?
        .clone();
    let (a, d) = (part_q(dt, 0, &lead)?, part_q(dt, 3, &lead)?);
    if d.is_zero() {
        return Ok(roots_open(&a));
    }
    // N = A² − D²·u(1 − u)
    let w2 = QPoly(vec![Q::zero(), Q::one(), -Q::one()]);
    let norm = a.mul(&a).sub(&d.mul(&d).mul(&w2));
    ensure(!norm.is_zero(), "the norm of det G vanishes")?;
    Ok(negative_at_roots(&norm, &a.mul(&d)) + roots_open(&gcd(&a, &d)))
}

/// p with its roots at 0 and 1 divided out.
fn strip_ends(p: &QPoly) -> QPoly {
    let mut p = p.clone();
    for x in [Q::zero(), Q::one()] {
        let lin = QPoly(vec![-x.clone(), Q::one()]);
        while !p.is_zero() && p.eval(&x).is_zero() {
            p = p.divrem(&lin).0;
        }
    }
    p
}

/// Var(0) − Var(1) of the signed remainder chain of p, q.
fn var_drop(p: &QPoly, q: &QPoly) -> i64 {
    let mut ch = vec![p.clone(), q.clone()];
    while !ch.last().expect("two").is_zero() {
        let k = ch.len();
        let r = ch[k - 2].divrem(&ch[k - 1]).1.scale(&-Q::one());
        ch.push(r);
    }
    ch.pop();
    sign_changes(&ch, &Q::zero()) as i64 - sign_changes(&ch, &Q::one()) as i64
}

/// Distinct roots of p (≢ 0) in the open interval (0, 1), by Sturm.
pub(crate) fn roots_open(p: &QPoly) -> usize {
    let p = strip_ends(p);
    var_drop(&p, &p.derivative()) as usize
}

/// #{u ∈ (0, 1): p(u) = 0, q(u) < 0} for p ≢ 0: with c₀ the common roots,
/// c₊ + c₋ = roots of p − c₀ and c₊ − c₋ = TaQ(q, p) (Sturm–Tarski).
fn negative_at_roots(p: &QPoly, q: &QPoly) -> usize {
    let p = strip_ends(p);
    let total = var_drop(&p, &p.derivative());
    let c0 = roots_open(&gcd(&p, q)) as i64;
    let taq = var_drop(&p, &p.derivative().mul(q));
    ((total - c0 - taq) / 2) as usize
}

/// The rank fact of `system` among the facts a verdict rests on.
pub(crate) fn rank_of<'c>(c: &'c Checker, deps: &[String], system: &str) -> R<&'c Rank> {
    let found: Vec<&Rank> = c
        .deps_of(deps, "rank")
        .into_iter()
        .filter_map(|(_, f)| match f {
            Fact::Rank(r) if r.system == system => Some(r),
            _ => None,
        })
        .collect();
    ensure(
        found.len() == 1,
        format!("must rest on exactly one rank certificate of {system}"),
    )?;
    Ok(found[0])
}

/// The systems of the rank facts among `deps`.
pub(crate) fn rank_systems(c: &Checker, deps: &[String]) -> Vec<String> {
    c.deps_of(deps, "rank")
        .into_iter()
        .filter_map(|(_, f)| match f {
            Fact::Rank(r) => Some(r.system.clone()),
            _ => None,
        })
        .collect()
}

/// `tolerance`: the printed root says the system survives any m failures,
/// m = n − 3 (§3: whichever m fail, the three sensors left measure).
/// Fails when a set of at most m failures has det G ≡ 0; conditional when
/// one has a zero in 0 < u < 1 (the exceptional angles, certified above);
/// holds otherwise.
pub(crate) fn tolerance(c: &Checker, deps: &[String]) -> R<&'static str> {
    let roots = c.deps_of(deps, "printed");
    ensure(roots.len() == 1, "one printed root expected")?;
    let sys = s(roots[0].0, "of")?;
    let m = roots[0].0["m"].as_u64().ok_or("field 'm' missing")? as usize;
    ensure(
        rank_systems(c, deps).len() == 1,
        "one rank certificate expected",
    )?;
    let r = rank_of(c, deps, sys)?;
    // the paper's statement: any m fail and the three sensors left measure
    ensure(
        m + 3 == r.sensors.len(),
        "m is not n − 3: not the paper's 'the three left measure'",
    )?;
    let within: Vec<&SetRank> = r.sets.iter().filter(|x| x.failed.len() <= m).collect();
    Ok(if within.iter().any(|x| !x.spans) {
        "fails"
    } else if within.iter().any(|x| !x.zeros.is_empty()) {
        "conditional"
    } else {
        "holds"
    })
}

/// The failure sets a `printed` root describes as tolerated (`tolerated`),
/// as kept rows of the system's sensors.
pub(crate) fn described_sets(root: &Value, sensors: &[String]) -> R<Vec<Vec<usize>>> {
    let mut out: Vec<Vec<usize>> = Vec::new();
    for t in arr(root, "tolerated")? {
        let kept = kept_rows(sensors, &strs(t)?)?;
        ensure(!out.contains(&kept), "a described set is listed twice")?;
        out.push(kept);
    }
    Ok(out)
}

/// The printed roots among `deps` that describe tolerated failures, by system.
pub(crate) fn described_roots<'a>(c: &Checker<'a>, deps: &[String]) -> Vec<(String, &'a Value)> {
    c.deps_of(deps, "printed")
        .into_iter()
        .filter(|(v, _)| v.get("tolerated").is_some())
        .filter_map(|(v, _)| Some((v["of"].as_str()?.to_string(), v)))
        .collect()
}

/// `described`: for every system with a described root, the described sets
/// against the sets that span: one described that does not span fails; one
/// that spans but is not described makes it conditional; else holds.
pub(crate) fn described(c: &Checker, deps: &[String]) -> R<&'static str> {
    let roots = described_roots(c, deps);
    ensure(!roots.is_empty(), "no described root")?;
    ensure(
        roots.len() == c.deps_of(deps, "printed").len(),
        "a printed root that describes nothing",
    )?;
    let systems = rank_systems(c, deps);
    ensure(
        systems.len() == roots.len(),
        "one rank certificate per described system expected",
    )?;
    let (mut looser, mut stricter) = (false, false);
    for (sys, root) in &roots {
        let r = rank_of(c, deps, sys)?;
        let desc = described_sets(root, &r.sensors)?;
        let spans: Vec<&Vec<usize>> = r.sets.iter().filter(|x| x.spans).map(|x| &x.kept).collect();
        looser |= desc.iter().any(|d| !spans.contains(&d));
        stricter |= spans.iter().any(|k| !desc.contains(k));
    }
    Ok(if looser {
        "fails"
    } else if stricter {
        "conditional"
    } else {
        "holds"
    })
}
