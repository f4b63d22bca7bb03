//! The chain: every certificate is accepted only after everything it rests
//! on, and its check uses only the facts of those certificates, never a
//! value it states about itself without recomputing or checking it.
//! See `src/outputs/derive/cert.rs` of redimu for the kinds; this file is
//! the independent reading of them.

use crate::expr;
use crate::poly::{roots_in_unit, sign_changes, sign_on_unit, sturm_chain, QPoly};
use crate::read::Cert;
use crate::ring::{adjugate, det, gram, trace, Alpha, Frac, Mat};
use crate::tower::{sqrt, Num};
use num_rational::BigRational as Q;
use num_traits::{One, Zero};
use serde_json::Value;
use std::collections::HashMap;

#[path = "beta.rs"]
mod beta;
#[path = "order.rs"]
mod order;
#[path = "parity.rs"]
mod parity;

/// A claim decided by the checker.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ClaimVerdict {
    /// The claim's id.
    pub id: String,
    /// `holds`, `fails` or `conditional`.
    pub verdict: String,
    /// Whether the verdict follows from accepted certificates (always, here).
    pub certified: bool,
}

/// The first certificate that did not hold.
#[derive(Clone, Debug)]
pub struct Failure {
    /// File name.
    pub file: String,
    /// Line of the certificate.
    pub line: usize,
    /// Its id.
    pub id: String,
    /// What did not hold.
    pub what: String,
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}: {}: {}", self.file, self.line, self.id, self.what)
    }
}

/// What an accepted certificate established.
// A few hundred facts per run: their size does not matter, plain fields read best.
#[allow(clippy::large_enum_variant)]
#[derive(Clone, Debug)]
pub(crate) enum Fact {
    Axes {
        sensors: Vec<String>,
        h: Mat,
        /// Which components the root gives (the others solved by unit length).
        given: Vec<[bool; 3]>,
    },
    Printed {
        text: String,
        value: Option<Frac>,
        list: Vec<Alpha>,
        about: Option<String>,
    },
    Residual {
        r: Vec<Alpha>,
        res: Vec<Alpha>,
        zero: bool,
        at: bool,
    },
    Er2 {
        n: QPoly,
        d: QPoly,
        /// (number of sensors, m).
        size: (usize, usize),
        /// E_T² = tr adj G / det G of each failure set.
        sets: Vec<Frac>,
    },
    Derivative {
        num: QPoly,
    },
    Sturm {
        p: QPoly,
        roots: Vec<(Q, Q)>,
    },
    Value {
        u: Num,
        value: Num,
    },
    Minimum {
        minimizers: Vec<Num>,
        value: Num,
    },
    Rank(crate::rank::Rank),
    /// Per relation, the zeros w = sin²(β/2) of its conditions in (0, 1)
    /// (None: every β).
    Beta {
        relations: Vec<(String, Option<Vec<Num>>)>,
    },
    Verdict,
    Done,
}

pub(crate) type R<T> = Result<T, String>;

pub(crate) fn s<'a>(v: &'a Value, k: &str) -> R<&'a str> {
    v[k].as_str().ok_or_else(|| format!("field '{k}' missing"))
}

pub(crate) fn arr<'a>(v: &'a Value, k: &str) -> R<&'a Vec<Value>> {
    v[k].as_array()
        .ok_or_else(|| format!("field '{k}' missing"))
}

pub(crate) fn strs(v: &Value) -> R<Vec<String>> {
    v.as_array()
        .ok_or("a list of strings expected")?
        .iter()
        .map(|x| {
            x.as_str()
                .map(String::from)
                .ok_or("a string expected".into())
        })
        .collect()
}

/// A list of distinct names (systems, claims): a name listed twice is an error,
/// not a second entry.
pub(crate) fn names(v: &Value) -> R<Vec<String>> {
    let out = strs(v)?;
    for (k, x) in out.iter().enumerate() {
        ensure(!out[..k].contains(x), format!("'{x}' is listed twice"))?;
    }
    Ok(out)
}

pub(crate) fn matrix(v: &Value) -> R<Mat> {
    v.as_array()
        .ok_or("a matrix expected")?
        .iter()
        .map(|r| strs(r)?.iter().map(|x| expr::alpha(x)).collect())
        .collect()
}

pub(crate) fn same_alpha(a: &Alpha, b: &Alpha) -> R<bool> {
    a.sub(b).is_zero()
}

pub(crate) fn same_matrix(a: &Mat, b: &Mat) -> R<bool> {
    if a.len() != b.len() {
        return Ok(false);
    }
    for (x, y) in a.iter().zip(b) {
        if x.len() != y.len() {
            return Ok(false);
        }
        for (p, q) in x.iter().zip(y) {
            if !same_alpha(p, q)? {
                return Ok(false);
            }
        }
    }
    Ok(true)
}

pub(crate) fn ensure(ok: bool, what: impl Into<String>) -> R<()> {
    if ok {
        Ok(())
    } else {
        Err(what.into())
    }
}

/// The sign of a − b.
pub(crate) fn cmp(a: &Num, b: &Num) -> R<i32> {
    a.sub(b).sign()
}

/// Σ_{k=0}^{n} C(n, k) … : the binomial coefficient.
fn binomial(n: usize, k: usize) -> usize {
    (0..k).fold(1, |acc, i| acc * (n - i) / (i + 1))
}

/// The limit of N/D as u → x from inside (0, 1) (x = 0 from above, x = 1 from
/// below): Some(value) when finite, None for +∞; −∞ is an error (no minimum).
fn limit(n: &QPoly, d: &QPoly, at_one: bool) -> R<Option<Q>> {
    let x = if at_one { Q::one() } else { Q::zero() };
    let lin = QPoly(vec![-x.clone(), Q::one()]);
    let (mut n, mut d) = (n.clone(), d.clone());
    while n.eval(&x).is_zero() && d.eval(&x).is_zero() && !d.is_zero() {
        n = n.divrem(&lin).0;
        d = d.divrem(&lin).0;
    }
    if !d.eval(&x).is_zero() {
        return Ok(Some(n.eval(&x) / d.eval(&x)));
    }
    let mut k = 0;
    while d.eval(&x).is_zero() {
        d = d.divrem(&lin).0;
        k += 1;
    }
    // near x, D ≈ d(x)·(u − x)^k; u − x < 0 near 1 from below
    let side = if at_one && k % 2 == 1 { -1 } else { 1 };
    let sign = n.sign_at(&x) * d.sign_at(&x) * side;
    ensure(sign > 0, "E_R² tends to −∞ at an end")?;
    Ok(None)
}

/// The checker's state: the certificates by id and what was established.
pub struct Checker<'a> {
    certs: &'a [Cert],
    index: HashMap<String, usize>,
    facts: HashMap<String, Fact>,
    busy: Vec<String>,
    /// The claims decided, in the order their certificates were accepted.
    pub verdicts: Vec<ClaimVerdict>,
}

impl<'a> Checker<'a> {
    /// Indexes the certificates; fails on a missing or repeated id.
    pub fn new(certs: &'a [Cert]) -> Result<Checker<'a>, Failure> {
        let mut index = HashMap::new();
        for (i, c) in certs.iter().enumerate() {
            let fail = |what: &str| Failure {
                file: c.file.clone(),
                line: c.line,
                id: c.v["id"].as_str().unwrap_or("?").to_string(),
                what: what.to_string(),
            };
            let id = c.v["id"].as_str().ok_or_else(|| fail("no id"))?;
            if index.insert(id.to_string(), i).is_some() {
                return Err(fail("the id is used twice"));
            }
        }
        Ok(Checker {
            certs,
            index,
            facts: HashMap::new(),
            busy: Vec::new(),
            verdicts: Vec::new(),
        })
    }

    /// Checks every certificate; the first failure in file order is returned.
    pub fn run(&mut self) -> Result<(), Failure> {
        for i in 0..self.certs.len() {
            self.accept_index(i)?;
        }
        Ok(())
    }

    fn fail(&self, i: usize, what: String) -> Failure {
        let c = &self.certs[i];
        Failure {
            file: c.file.clone(),
            line: c.line,
            id: c.v["id"].as_str().unwrap_or("?").to_string(),
            what,
        }
    }

    /// Accepts certificate `i` after everything it rests on, or fails.
    pub fn accept_index(&mut self, i: usize) -> Result<(), Failure> {
        let c = &self.certs[i];
        let id = c.v["id"].as_str().unwrap_or("?").to_string();
        if self.facts.contains_key(&id) {
            return Ok(());
        }
        if self.busy.contains(&id) {
            return Err(self.fail(i, "rests on itself (a cycle)".into()));
        }
        let deps = strs(&c.v["rests_on"]).map_err(|e| self.fail(i, format!("rests_on: {e}")))?;
        self.busy.push(id.clone());
        for d in &deps {
            let j = *self
                .index
                .get(d)
                .ok_or_else(|| self.fail(i, format!("rests on '{d}', which is not certified")))?;
            self.accept_index(j)?;
        }
        self.busy.pop();
        self.scoped(i, &id, &deps)?;
        let fact = self.check(&c.v, &deps).map_err(|e| self.fail(i, e))?;
        self.facts.insert(id, fact);
        Ok(())
    }

    /// A certificate about a system (and m, and set) rests on the facts of
    /// that same system: the scope of an id is what follows its kind,
    /// `gram:4S-1:a` → `4S-1:a`, and every `axes`, `er2`, `derivative` or
    /// `sturm` it rests on must have a scope that is a prefix of its own; the
    /// values a `minimum` rests on must lie in its scope.
    fn scoped(&self, i: usize, id: &str, deps: &[String]) -> Result<(), Failure> {
        let c = &self.certs[i];
        let kind = c.v["kind"].as_str().unwrap_or("");
        if kind == "verdict" {
            return Ok(());
        }
        let mine = scope(id);
        if let Some(sys) = c.v["system"].as_str() {
            if mine != sys && !mine.starts_with(&format!("{sys}:")) {
                return Err(self.fail(i, format!("the id is not about system {sys}")));
            }
        }
        for d in deps {
            let dk = self.certs[self.index[d]].v["kind"].as_str().unwrap_or("");
            let theirs = scope(d);
            let ok = match dk {
                "axes" | "er2" | "derivative" | "sturm" => {
                    mine == theirs || mine.starts_with(&format!("{theirs}:"))
                }
                "value" => kind == "minimum" && theirs.starts_with(&format!("{mine}:")),
                _ => true,
            };
            if !ok {
                return Err(self.fail(i, format!("rests on '{d}', which is about something else")));
            }
        }
        Ok(())
    }

    /// The facts of the certificates of one kind among `deps`.
    pub(crate) fn deps_of(&self, deps: &[String], kind: &str) -> Vec<(&'a Value, &Fact)> {
        deps.iter()
            .filter_map(|d| {
                let c = &self.certs[self.index[d]];
                (c.v["kind"] == kind).then(|| (&c.v, &self.facts[d]))
            })
            .collect()
    }

    fn one(&self, deps: &[String], kind: &str) -> R<&Fact> {
        let v = self.deps_of(deps, kind);
        ensure(v.len() == 1, format!("must rest on exactly one '{kind}'"))?;
        Ok(v[0].1)
    }

    pub(crate) fn axes(&self, deps: &[String]) -> R<(Vec<String>, Mat)> {
        match self.one(deps, "axes")? {
            Fact::Axes { sensors, h, .. } => Ok((sensors.clone(), h.clone())),
            _ => Err("not axes".into()),
        }
    }

    fn er2(&self, deps: &[String]) -> R<(QPoly, QPoly)> {
        match self.one(deps, "er2")? {
            Fact::Er2 { n, d, .. } => Ok((n.clone(), d.clone())),
            _ => Err("not er2".into()),
        }
    }

    fn sturm(&self, deps: &[String]) -> R<(QPoly, Vec<(Q, Q)>)> {
        match self.one(deps, "sturm")? {
            Fact::Sturm { p, roots } => Ok((p.clone(), roots.clone())),
            _ => Err("not sturm".into()),
        }
    }

    fn check(&mut self, v: &Value, deps: &[String]) -> R<Fact> {
        match s(v, "kind")? {
            "axes" => {
                let b = crate::axes::build(v)?;
                Ok(Fact::Axes {
                    sensors: b.sensors,
                    h: b.h,
                    given: b.given,
                })
            }
            "printed" => {
                let text = v["expr"].as_str().unwrap_or("").to_string();
                let value = expr::frac(&text).ok();
                let list = match v.get("list") {
                    Some(l) => strs(l)?.iter().map(|x| expr::alpha(x)).collect::<R<_>>()?,
                    None => Vec::new(),
                };
                let about = v["about"].as_str().map(String::from);
                Ok(Fact::Printed {
                    text,
                    value,
                    list,
                    about,
                })
            }
            // |h_i|² = 1 identically, and the components the root gives and
            // those unit length solved are the ones listed
            "unit" => {
                let Fact::Axes { sensors, h, given } = self.one(deps, "axes")? else {
                    return Err("not axes".into());
                };
                for (k, r) in h.iter().enumerate() {
                    let len = r.iter().fold(Alpha::default(), |a, x| a.add(&x.mul(x)));
                    ensure(
                        same_alpha(&len, &Alpha::int(1))?,
                        format!("axis {} is not of unit length", k + 1),
                    )?;
                }
                let built = crate::axes::Built {
                    sensors: sensors.clone(),
                    h: Vec::new(),
                    given: given.clone(),
                };
                let (g, solved) = crate::axes::components(&built);
                ensure(strs(&v["given"])? == g, "not the components the root gives")?;
                ensure(
                    strs(&v["solved"])? == solved,
                    "not the components unit length solves",
                )?;
                Ok(Fact::Done)
            }
            "gram" => {
                let (sensors, h) = self.axes(deps)?;
                let kept = kept_rows(&sensors, &strs(&v["failed"])?)?;
                let g = gram(&kept.iter().map(|&k| h[k].clone()).collect());
                let (adj, dt) = (adjugate(&g), det(&g));
                ensure(same_matrix(&g, &matrix(&v["G"])?)?, "G ≠ HᵀH")?;
                ensure(same_matrix(&adj, &matrix(&v["adj"])?)?, "adj ≠ adj G")?;
                ensure(same_alpha(&dt, &expr::alpha(s(v, "det")?)?)?, "det ≠ det G")?;
                ensure(!dt.is_zero()?, "det G = 0: no left inverse")?;
                Ok(Fact::Done)
            }
            "er2" => self.check_er2(v, deps),
            "gcd" => {
                let (n, d) = self.er2(deps)?;
                let p = |k: &str| -> R<QPoly> { expr::qpoly(s(v, k)?) };
                let (a, b, g, x, y) = (p("a")?, p("b")?, p("g")?, p("s")?, p("t")?);
                ensure(a.mul(&d) == b.mul(&n), "a/b is not the closed form")?;
                ensure(x.mul(&a).add(&y.mul(&b)) == g, "s·a + t·b ≠ g")?;
                ensure(
                    !g.is_zero() && g.degree() == 0,
                    "g is not a non-zero constant",
                )?;
                Ok(Fact::Done)
            }
            "derivative" => {
                let (n, d) = self.er2(deps)?;
                let num = expr::qpoly(s(v, "numerator")?)?;
                let den = expr::qpoly(s(v, "denominator")?)?;
                ensure(!den.is_zero(), "zero denominator")?;
                let fresh = n.derivative().mul(&d).sub(&n.mul(&d.derivative()));
                ensure(
                    num.mul(&d.mul(&d)) == fresh.mul(&den),
                    "numerator/denominator ≠ f′",
                )?;
                Ok(Fact::Derivative { num })
            }
            "sturm" => {
                let num = match self.one(deps, "derivative")? {
                    Fact::Derivative { num } => num.clone(),
                    _ => return Err("not a derivative".into()),
                };
                check_sturm(v, &num)
            }
            "value" => self.check_value(v, deps),
            "minimum" => self.check_minimum(v, deps),
            "residual" => self.check_residual(v, deps),
            "reliability" => self.check_reliability(v, deps),
            "rank" => crate::rank::check_rank(self, v, deps),
            "beta" => self.check_beta(v, deps),
            "verdict" => self.check_verdict(v, deps),
            k => Err(format!("unknown kind '{k}'")),
        }
    }

    fn check_er2(&self, v: &Value, deps: &[String]) -> R<Fact> {
        let (sensors, h) = self.axes(deps)?;
        let n = sensors.len();
        let m = v["m"].as_u64().ok_or("field 'm' missing")? as usize;
        ensure(m + 3 <= n, "m > n − 3")?;
        let sets = arr(v, "sets")?;
        ensure(
            v["n"].as_u64() == Some(n as u64),
            "n is not the number of sensors",
        )?;
        ensure(
            v["count"].as_u64() == Some(binomial(n, m) as u64),
            "count ≠ C(n, m)",
        )?;
        ensure(
            sets.len() == binomial(n, m),
            "not every failure set of size m is listed",
        )?;
        let mut seen: Vec<Vec<usize>> = Vec::new();
        let mut groups: Vec<(Alpha, Alpha)> = Vec::new();
        let mut per_set = Vec::new();
        for x in sets {
            let failed = strs(&x["failed"])?;
            ensure(failed.len() == m, "a set of the wrong size")?;
            let kept = kept_rows(&sensors, &failed)?;
            ensure(!seen.contains(&kept), "a failure set is listed twice")?;
            seen.push(kept.clone());
            let g = gram(&kept.iter().map(|&k| h[k].clone()).collect());
            let (dt, tr) = (det(&g), trace(&adjugate(&g)));
            ensure(same_alpha(&dt, &expr::alpha(s(x, "det")?)?)?, "det ≠ det G")?;
            ensure(
                same_alpha(&tr, &expr::alpha(s(x, "trace_adj")?)?)?,
                "trace_adj ≠ tr adj G",
            )?;
            ensure(!dt.is_zero()?, "a failure set with det G = 0")?;
            per_set.push(Frac {
                n: tr.clone(),
                d: dt.clone(),
            });
            match groups.iter_mut().find(|(d, _)| *d == dt) {
                Some(g) => g.1 = g.1.add(&tr),
                None => groups.push((dt, tr)),
            }
        }
        let mut sum = Frac::of(Alpha::default());
        for (d, t) in groups {
            sum = sum.add(&Frac { n: t, d })?;
        }
        let cf = expr::frac(s(v, "closed_form")?)?;
        let count = Frac::of(Alpha::int(binomial(n, m) as i64));
        ensure(
            sum.same(&cf.mul(&count)?)?,
            "Σ tr adj/det ≠ C(n,m)·closed_form",
        )?;
        let (nq, dq) = (
            cf.n.as_qpoly().ok_or("closed form not over Q")?,
            cf.d.as_qpoly().ok_or("closed form not over Q")?,
        );
        Ok(Fact::Er2 {
            n: nq,
            d: dq,
            size: (n, m),
            sets: per_set,
        })
    }

    fn check_value(&self, v: &Value, deps: &[String]) -> R<Fact> {
        let (n, d) = self.er2(deps)?;
        let (p, roots) = self.sturm(deps)?;
        let u = expr::num(s(v, "u")?)?;
        let value = expr::num(s(v, "value")?)?;
        ensure(
            p.eval_num(&u).is_zero()?,
            "u is not a root of the derivative",
        )?;
        ensure(
            roots.iter().any(|(lo, hi)| {
                cmp(&u, &Num::rat(lo.clone())).is_ok_and(|x| x >= 0)
                    && cmp(&u, &Num::rat(hi.clone())).is_ok_and(|x| x <= 0)
            }),
            "u is in no isolating interval",
        )?;
        let du = d.eval_num(&u);
        ensure(!du.is_zero()?, "a pole")?;
        ensure(
            value.mul(&du).sub(&n.eval_num(&u)).is_zero()?,
            "f(u) ≠ value",
        )?;
        Ok(Fact::Value { u, value })
    }

    fn check_minimum(&self, v: &Value, deps: &[String]) -> R<Fact> {
        let (n, d) = self.er2(deps)?;
        let (_, roots) = self.sturm(deps)?;
        // the Sturm certificate must cover (0, 1]: checked in check_sturm via lo/hi
        let inner: Vec<&(Q, Q)> = roots
            .iter()
            .filter(|(lo, hi)| !(lo == hi && lo.is_one()))
            .collect();
        let vals: Vec<(Num, Num)> = self
            .deps_of(deps, "value")
            .into_iter()
            .filter_map(|(_, f)| match f {
                Fact::Value { u, value } => Some((u.clone(), value.clone())),
                _ => None,
            })
            .collect();
        ensure(!vals.is_empty(), "no critical point")?;
        for (lo, hi) in &inner {
            let k = vals
                .iter()
                .filter(|(u, _)| {
                    cmp(u, &Num::rat(lo.clone())).is_ok_and(|x| x >= 0)
                        && cmp(u, &Num::rat(hi.clone())).is_ok_and(|x| x <= 0)
                })
                .count();
            ensure(k == 1, "a critical point without exactly one value")?;
        }
        ensure(
            vals.len() == inner.len(),
            "values outside the critical points",
        )?;
        // at a pole inside (0, 1) E_R² must tend to +∞: N·D ≥ 0 on (0, 1)
        if roots_in_unit(&d) > 0 {
            ensure(
                sign_on_unit(&n.mul(&d)) == Some(1),
                "E_R² has a pole inside (0, 1) where it may tend to −∞",
            )?;
        }
        let mut best = vals[0].1.clone();
        for (_, x) in &vals {
            if cmp(x, &best)? < 0 {
                best = x.clone();
            }
        }
        for end in [false, true] {
            if let Some(l) = limit(&n, &d, end)? {
                ensure(
                    cmp(&best, &Num::rat(l))? <= 0,
                    "the least critical value exceeds a limit at an end",
                )?;
            }
        }
        let mut mins = Vec::new();
        for (u, x) in &vals {
            if cmp(x, &best)? == 0 {
                mins.push(u.clone());
            }
        }
        let printed: Vec<Num> = strs(&v["minimizers"])?
            .iter()
            .map(|x| expr::num(x))
            .collect::<R<_>>()?;
        ensure(printed.len() == mins.len(), "wrong number of minimisers")?;
        for p in &printed {
            let mut found = false;
            for q in &mins {
                found |= cmp(p, q)? == 0;
            }
            ensure(found, "a listed minimiser is not one")?;
        }
        ensure(
            cmp(&expr::num(s(v, "value")?)?, &best)? == 0,
            "wrong minimum",
        )?;
        Ok(Fact::Minimum {
            minimizers: mins,
            value: best,
        })
    }

    fn check_residual(&self, v: &Value, deps: &[String]) -> R<Fact> {
        let (sensors, h) = self.axes(deps)?;
        let r: Vec<Alpha> = strs(&v["r"])?
            .iter()
            .map(|x| expr::alpha(x))
            .collect::<R<_>>()?;
        ensure(r.len() == sensors.len(), "r has the wrong length")?;
        let fresh: Vec<Alpha> = (0..3)
            .map(|j| {
                r.iter()
                    .zip(&h)
                    .fold(Alpha::default(), |a, (x, row)| a.add(&x.mul(&row[j])))
            })
            .collect();
        let printed: Vec<Alpha> = strs(&v["residual"])?
            .iter()
            .map(|x| expr::alpha(x))
            .collect::<R<_>>()?;
        ensure(printed.len() == 3, "residual has the wrong length")?;
        for (a, b) in fresh.iter().zip(&printed) {
            ensure(same_alpha(a, b)?, "residual ≠ rᵀH")?;
        }
        let mut zero = true;
        for x in &fresh {
            zero &= x.is_zero()?;
        }
        match s(v, "valid")? {
            "identically" => ensure(zero, "rᵀH is not identically 0")?,
            "at" => {
                ensure(!zero, "rᵀH is identically 0")?;
                let u = expr::num(s(v, "at_u")?)?;
                ensure(
                    u.sign()? > 0 && cmp(&u, &Num::int(1))? < 0,
                    "at_u outside 0 < u < 1",
                )?;
                let (sn, cs) = (sqrt(&u)?, sqrt(&Num::int(1).sub(&u))?);
                for x in &fresh {
                    ensure(x.at(&u, &sn, &cs).is_zero()?, "rᵀH ≠ 0 at at_u")?;
                }
            }
            "never" => ensure(!zero, "rᵀH is identically 0")?,
            k => return Err(format!("unknown validity '{k}'")),
        }
        let at = s(v, "valid")? == "at";
        Ok(Fact::Residual {
            r,
            res: fresh,
            zero,
            at,
        })
    }

    fn check_reliability(&self, v: &Value, deps: &[String]) -> R<Fact> {
        let (sensors, h) = self.axes(deps)?;
        let n = sensors.len();
        ensure(n <= 12, "too many sensors")?;
        ensure(
            v["n"].as_u64() == Some(n as u64),
            "n is not the number of sensors",
        )?;
        let mut working: Vec<Vec<usize>> = Vec::new();
        let r = QPoly(vec![Q::zero(), Q::one()]);
        let one_minus = QPoly(vec![Q::one(), -Q::one()]);
        let mut poly = QPoly::default();
        for mask in 0u32..(1 << n) {
            let kept: Vec<usize> = (0..n).filter(|i| mask & (1 << i) == 0).collect();
            if kept.len() < 3 {
                continue;
            }
            let g = gram(&kept.iter().map(|&k| h[k].clone()).collect());
            if det(&g).is_zero()? {
                continue;
            }
            working.push(kept.clone());
            let k = n - kept.len();
            let mut t = QPoly::constant(Q::one());
            for _ in 0..kept.len() {
                t = t.mul(&r);
            }
            for _ in 0..k {
                t = t.mul(&one_minus);
            }
            poly = poly.add(&t);
        }
        let listed = arr(v, "working")?;
        ensure(listed.len() == working.len(), "not the sets that span")?;
        for w in listed {
            let kept = kept_rows(&sensors, &strs(w)?)?;
            ensure(working.contains(&kept), "a listed set does not span")?;
        }
        ensure(
            expr::qpoly(s(v, "polynomial")?)? == poly,
            "polynomial ≠ Σ R^(n−k)(1−R)^k over the spanning sets",
        )?;
        Ok(Fact::Done)
    }

    fn printed(&self, deps: &[String]) -> Vec<(String, Option<Frac>)> {
        self.deps_of(deps, "printed")
            .into_iter()
            .filter_map(|(_, f)| match f {
                Fact::Printed { text, value, .. } => Some((text.clone(), value.clone())),
                _ => None,
            })
            .collect()
    }

    /// Every printed root names the derived fact it is about (`about`, the
    /// scope of an id); the facts of `kind` the verdict rests on must be those.
    fn about(&self, deps: &[String], kind: &str) -> R<()> {
        let facts: Vec<&String> = deps
            .iter()
            .filter(|d| self.certs[self.index[*d]].v["kind"] == kind)
            .collect();
        for (_, f) in self.deps_of(deps, "printed") {
            if let Fact::Printed { about, .. } = f {
                let a = about
                    .as_deref()
                    .ok_or("a printed root says not what it is about")?;
                for d in &facts {
                    ensure(
                        scope(d) == a || scope(d).starts_with(&format!("{a}:")),
                        format!("'{d}' is not the fact the paper's text is about ({a})"),
                    )?;
                }
            }
        }
        Ok(())
    }

    fn minimizers(&self, deps: &[String]) -> R<Vec<Num>> {
        match self.one(deps, "minimum")? {
            Fact::Minimum { minimizers, .. } => Ok(minimizers.clone()),
            _ => Err("not a minimum".into()),
        }
    }

    fn check_verdict(&mut self, v: &Value, deps: &[String]) -> R<Fact> {
        let claim = s(v, "claim")?.to_string();
        let printed = self.printed(deps);
        let value = |k: usize| -> R<Num> {
            printed
                .get(k)
                .and_then(|p| p.1.as_ref())
                .and_then(|f| f.whole())
                .and_then(|a| a.as_num())
                .ok_or_else(|| "a printed number expected".to_string())
        };
        let verdict: &str = match s(v, "rule")? {
            "er2-equals" => {
                self.about(deps, "er2")?;
                let (n, d) = self.er2(deps)?;
                ensure(printed.len() == 1, "one printed formula expected")?;
                let p = printed[0]
                    .1
                    .clone()
                    .ok_or("the printed formula does not parse")?;
                let derived = Frac {
                    n: Alpha::num(Num::default()).add(&poly_alpha(&n)),
                    d: poly_alpha(&d),
                };
                word(derived.same(&p)?)
            }
            "minimiser" => {
                self.about(deps, "minimum")?;
                let mins = self.minimizers(deps)?;
                ensure(printed.len() == 2, "u and α printed expected")?;
                let u = value(0)?;
                let deg: f64 = printed[1].0.parse().map_err(|_| "α is not a decimal")?;
                let mut is_min = false;
                for m in &mins {
                    is_min |= cmp(m, &u)? == 0;
                }
                let got = u.to_f64()?.sqrt().asin().to_degrees();
                word(is_min && (got - deg).abs() < 5e-5)
            }
            "two-minimisers" => {
                self.about(deps, "minimum")?;
                let mins = self.minimizers(deps)?;
                ensure(printed.len() == 2, "two printed values expected")?;
                let (a, b) = (value(0)?, value(1)?);
                let mut both = mins.len() == 2;
                for p in [&a, &b] {
                    let mut f = false;
                    for m in &mins {
                        f |= cmp(m, p)? == 0;
                    }
                    both &= f;
                }
                word(both && cmp(&mins[0].add(&mins[1]), &Num::int(1))? == 0)
            }
            "relation" => {
                self.about(deps, "residual")?;
                let (r, res, zero, at_some) = match self.one(deps, "residual")? {
                    Fact::Residual { r, res, zero, at } => (r.clone(), res.clone(), *zero, *at),
                    _ => return Err("not a residual".into()),
                };
                let lists: Vec<Vec<Alpha>> = self
                    .deps_of(deps, "printed")
                    .into_iter()
                    .filter_map(|(_, f)| match f {
                        Fact::Printed { list, .. } if !list.is_empty() => Some(list.clone()),
                        _ => None,
                    })
                    .collect();
                ensure(lists.len() == 1, "one printed relation expected")?;
                ensure(
                    lists[0].len() == r.len(),
                    "the printed relation has another length",
                )?;
                for (a, b) in lists[0].iter().zip(&r) {
                    ensure(same_alpha(a, b)?, "r is not the paper's relation")?;
                }
                let stated: Vec<Num> = printed
                    .iter()
                    .filter_map(|p| p.1.as_ref()?.whole()?.as_num())
                    .collect();
                if zero {
                    "holds"
                } else if let Some(u) = stated.first() {
                    let (sn, cs) = (sqrt(u)?, sqrt(&Num::int(1).sub(u))?);
                    let mut at = true;
                    for x in &res {
                        at &= x.at(u, &sn, &cs).is_zero()?;
                    }
                    if at {
                        "holds"
                    } else {
                        "fails"
                    }
                } else if at_some {
                    "conditional"
                } else {
                    return Err("'never' cannot be decided by this checker".into());
                }
            }
            r if order::RULES.contains(&r) => self.decide_order(r, v, deps)?,
            r if beta::RULES.contains(&r) => self.decide_beta(deps)?,
            r if parity::RULES.contains(&r) => self.decide_parity(r, v, deps)?,
            r => crate::rules::decide(self, r, deps)?,
        };
        ensure(
            s(v, "verdict")? == verdict,
            format!(
                "the verdict is '{verdict}' by the rule, not '{}'",
                s(v, "verdict")?
            ),
        )?;
        self.verdicts.push(ClaimVerdict {
            id: claim,
            verdict: verdict.into(),
            certified: true,
        });
        Ok(Fact::Verdict)
    }
}

/// `holds` or `fails`.
fn word(b: bool) -> &'static str {
    if b {
        "holds"
    } else {
        "fails"
    }
}

/// What an id is about: the text after its kind.
fn scope(id: &str) -> &str {
    id.split_once(':').map(|(_, r)| r).unwrap_or("")
}

/// A polynomial in u over Q as an α-ring element.
pub(crate) fn poly_alpha(p: &QPoly) -> Alpha {
    let u = Alpha::var("u").expect("u");
    p.0.iter().rev().fold(Alpha::default(), |acc, c| {
        acc.mul(&u).add(&Alpha::num(Num::rat(c.clone())))
    })
}

/// The rows left after the named sensors failed.
pub(crate) fn kept_rows(sensors: &[String], failed: &[String]) -> R<Vec<usize>> {
    for f in failed {
        ensure(sensors.contains(f), format!("no sensor '{f}'"))?;
    }
    let mut uniq = failed.to_vec();
    uniq.sort();
    uniq.dedup();
    ensure(uniq.len() == failed.len(), "a failed sensor repeats")?;
    Ok((0..sensors.len())
        .filter(|&i| !failed.contains(&sensors[i]))
        .collect())
}

fn check_sturm(v: &Value, num: &QPoly) -> R<Fact> {
    let p = expr::qpoly(s(v, "p")?)?;
    ensure(p == *num, "p is not the derivative's numerator")?;
    let (lo, hi) = (expr::rat(s(v, "lo")?)?, expr::rat(s(v, "hi")?)?);
    ensure(lo.is_zero() && hi.is_one(), "the interval is not (0, 1]")?;
    let ch = sturm_chain(&p);
    let count = |k: &str| v[k].as_u64().map(|x| x as usize);
    ensure(
        count("v_lo") == Some(sign_changes(&ch, &lo)),
        "v_lo is wrong",
    )?;
    ensure(
        count("v_hi") == Some(sign_changes(&ch, &hi)),
        "v_hi is wrong",
    )?;
    let mut roots = Vec::new();
    let mut exact_hi = 0;
    for r in arr(v, "roots")? {
        let (a, b) = (expr::rat(s(r, "lo")?)?, expr::rat(s(r, "hi")?)?);
        ensure(lo <= a && b <= hi && a <= b, "an interval outside (lo, hi]")?;
        if a == b {
            ensure(p.eval(&a).is_zero(), "an exact root is no root")?;
            ensure(a > lo, "a root at lo")?;
            if a == hi {
                exact_hi = 1;
            }
        } else {
            ensure(
                !p.eval(&a).is_zero() && !p.eval(&b).is_zero(),
                "a root at an end of an interval",
            )?;
            let (va, vb) = (sign_changes(&ch, &a), sign_changes(&ch, &b));
            ensure(va == vb + 1, "not exactly one root in an interval")?;
        }
        if let Some((_, prev)) = roots.last() {
            ensure(*prev <= a, "intervals overlap")?;
            ensure(*prev < a || !p.eval(&a).is_zero(), "a root counted twice")?;
        }
        roots.push((a, b));
    }
    let total = sign_changes(&ch, &lo) - sign_changes(&ch, &hi);
    let at_hi = usize::from(p.eval(&hi).is_zero());
    // Sturm: V(lo) − V(hi) distinct roots in (lo, hi]; a root at hi may be
    // listed as the exact interval [hi, hi]
    ensure(
        total + exact_hi == roots.len() + at_hi,
        "not every root in (lo, hi] is listed",
    )?;
    Ok(Fact::Sturm { p, roots })
}
