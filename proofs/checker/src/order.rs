//! The rules of the §6 and §7 claims that compare certified facts: E_R²
//! against E_S², the minimisers of one E_R(n,m) against another's, the E_T²
//! of the failure sets of one size, the angles between the axes at the
//! optimum (regular solids), the improvement 1 − E_R/E_S and the per-axis
//! errors E_xi² = [G⁻¹]_ii at the optimum. Every number is taken from an
//! accepted certificate or recomputed here; every order is an exact sign.
//!
//! The verdict certificates name what they compare by scope (`SYS:m`):
//! `cases` (and `criterion`, `reference`); each scope must be an `er2` the
//! verdict rests on, with its `minimum` when E_R² depends on α, and nothing
//! else of those kinds may be rested on.

use super::{cmp, ensure, scope, strs, Checker, Fact, R};
use crate::poly::{gcd, roots_in_unit, sign_on_unit, QPoly};
use crate::ring::{adjugate, det, gram, Alpha, Frac};
use crate::tower::{sqrt, Num};
use num_rational::BigRational as Q;
use serde_json::Value;

/// The rules decided in this file.
pub(super) const RULES: &[&str] = &[
    "select",
    "above-es",
    "below-es",
    "sets-differ",
    "solids",
    "improvement",
    "alpha-independent",
    "axes-differ",
];

/// E_R(n,m)² = num/den of one system and m, from accepted facts.
struct Case {
    sys: String,
    n: usize,
    m: usize,
    num: QPoly,
    den: QPoly,
    /// E_T² = tr adj G / det G of every failure set of size m.
    sets: Vec<Frac>,
    /// The value when E_R² does not depend on α (num·den′ = num′·den).
    constant: Option<Num>,
    /// The certified global minimisers and least value, when it does.
    min: Option<(Vec<Num>, Num)>,
}

impl Case {
    /// inf over 0 < u < 1 of E_R² (attained: the minimum certificate checks
    /// that no end limit lies below it and that poles tend to +∞).
    fn least(&self) -> Num {
        match (&self.constant, &self.min) {
            (Some(c), _) => c.clone(),
            (None, Some((_, v))) => v.clone(),
            (None, None) => Num::default(),
        }
    }
}

/// A system at its printed optimum: name, the printed root, u, H.
type Optimum<'v> = (String, &'v Value, Num, Vec<Vec<Alpha>>);

/// Whether x is one of xs, exactly.
fn among(xs: &[Num], x: &Num) -> R<bool> {
    for y in xs {
        if cmp(x, y)? == 0 {
            return Ok(true);
        }
    }
    Ok(false)
}

/// Whether two lists of numbers are the same set.
fn same_set(a: &[Num], b: &[Num]) -> R<bool> {
    if a.len() != b.len() {
        return Ok(false);
    }
    for x in a {
        if !among(b, x)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// holds when every case is as claimed, fails when none is, else conditional.
fn from_cases(yes: usize, no: usize) -> &'static str {
    match (yes, no) {
        (_, 0) => "holds",
        (0, _) => "fails",
        _ => "conditional",
    }
}

/// The system part of a scope `SYS:m`.
fn system_of(sc: &str) -> &str {
    sc.rsplit_once(':').map(|(a, _)| a).unwrap_or(sc)
}

/// A decimal as printed, `13.4`, exactly: 134/10.
fn decimal(text: &str) -> R<Num> {
    let (int, frac) = text.split_once('.').unwrap_or((text, ""));
    let digits = format!("{int}{frac}");
    ensure(
        !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()),
        format!("'{text}' is not a decimal"),
    )?;
    let n: num_bigint::BigInt = digits.parse().map_err(|_| "not a decimal")?;
    let d = num_traits::pow(num_bigint::BigInt::from(10), frac.len());
    Ok(Num::rat(Q::new(n, d)))
}

/// u in (0, 1) with s = √u, c = √(1 − u).
fn angle(u: &Num) -> R<(Num, Num)> {
    ensure(
        u.sign()? > 0 && cmp(u, &Num::int(1))? < 0,
        "u outside 0 < u < 1",
    )?;
    Ok((sqrt(u)?, sqrt(&Num::int(1).sub(u))?))
}

impl Checker<'_> {
    /// The accepted fact of the one dependency of `kind` with scope `sc`.
    fn dep_in(&self, deps: &[String], kind: &str, sc: &str) -> Option<&Fact> {
        deps.iter()
            .find(|d| self.certs[self.index[*d]].v["kind"] == kind && scope(d) == sc)
            .map(|d| &self.facts[d])
    }

    /// The case of scope `sc`: its er2 and, when E_R² depends on α, its minimum.
    fn case(&self, deps: &[String], sc: &str) -> R<Case> {
        let Some(Fact::Er2 {
            n: num,
            d: den,
            size,
            sets,
        }) = self.dep_in(deps, "er2", sc)
        else {
            return Err(format!("rests on no er2 of {sc}"));
        };
        let constant = (num.mul(&den.derivative()) == num.derivative().mul(den)).then(|| {
            match (num.0.last(), den.0.last()) {
                (Some(a), Some(b)) => Num::rat(a / b),
                _ => Num::default(),
            }
        });
        let min = match self.dep_in(deps, "minimum", sc) {
            Some(Fact::Minimum { minimizers, value }) => Some((minimizers.clone(), value.clone())),
            _ => None,
        };
        ensure(
            constant.is_some() != min.is_some(),
            format!("{sc}: a minimum must be certified exactly when E_R² depends on α"),
        )?;
        Ok(Case {
            sys: system_of(sc).to_string(),
            n: size.0,
            m: size.1,
            num: num.clone(),
            den: den.clone(),
            sets: sets.clone(),
            constant,
            min,
        })
    }

    /// The cases named by `key`, and no er2 or minimum rested on besides
    /// those named by `key` and `extra`.
    fn cases(&self, v: &Value, deps: &[String], key: &str, extra: &[String]) -> R<Vec<Case>> {
        let names = strs(&v[key])?;
        ensure(!names.is_empty(), format!("no {key}"))?;
        for (k, x) in names.iter().enumerate() {
            ensure(!names[..k].contains(x), format!("{x} twice"))?;
        }
        for d in deps {
            let k = &self.certs[self.index[d]].v["kind"];
            if k == "er2" || k == "minimum" {
                let sc = scope(d).to_string();
                ensure(
                    names.contains(&sc) || extra.contains(&sc),
                    format!("rests on '{d}', which it does not compare"),
                )?;
            }
        }
        names.iter().map(|sc| self.case(deps, sc)).collect()
    }

    /// E_S² of the conventional array, the constant of the `reference` case.
    fn reference(&self, v: &Value, deps: &[String]) -> R<(String, Num)> {
        let sc = super::s(v, "reference")?.to_string();
        let c = self.case(deps, &sc)?;
        let es = c.constant.ok_or("E_S² is not a constant")?;
        Ok((sc, es))
    }

    /// The printed roots with their JSON.
    fn printed_values(&self, deps: &[String]) -> Vec<(&Value, Option<Num>)> {
        self.deps_of(deps, "printed")
            .into_iter()
            .map(|(v, f)| match f {
                Fact::Printed { value, .. } => {
                    (v, value.as_ref().and_then(|x| x.whole()?.as_num()))
                }
                _ => (v, None),
            })
            .collect()
    }

    /// The printed optimum u of each system with that system's axes: the
    /// printed root is about `SYS:m`, and u must be a certified minimiser of
    /// E_R(n,m)² (`minimum:SYS:m`, rested on), so u is the optimum.
    fn at_optimum(&self, deps: &[String]) -> R<Vec<Optimum<'_>>> {
        let mut out: Vec<Optimum<'_>> = Vec::new();
        for (pv, u) in self.printed_values(deps) {
            let about = pv["about"].as_str().ok_or("a printed u names no E_R")?;
            let sys = system_of(about);
            let u = u.ok_or("the printed u is not a number")?;
            let Some(Fact::Minimum { minimizers, .. }) = self.dep_in(deps, "minimum", about) else {
                return Err(format!("rests on no minimum of {about}"));
            };
            ensure(
                among(minimizers, &u)?,
                format!("the printed u is no minimiser of {about}"),
            )?;
            let Some(Fact::Axes { h, .. }) = self.dep_in(deps, "axes", sys) else {
                return Err(format!("rests on no axes of {sys}"));
            };
            ensure(out.iter().all(|o| o.0 != sys), format!("{sys} twice"))?;
            out.push((sys.to_string(), pv, u, h.clone()));
        }
        let (axes, mins) = (self.deps_of(deps, "axes"), self.deps_of(deps, "minimum"));
        ensure(
            out.len() == axes.len() && out.len() == mins.len() && !out.is_empty(),
            "one printed u, axes and minimum per system expected",
        )?;
        Ok(out)
    }

    /// Decides a claim by one of [`RULES`].
    pub(super) fn decide_order(&self, rule: &str, v: &Value, deps: &[String]) -> R<&'static str> {
        match rule {
            "select" => self.select(v, deps),
            "above-es" => {
                let (r, es) = self.reference(v, deps)?;
                let left = v["left"].as_u64().ok_or("field 'left' missing")? as usize;
                let mut all = true;
                for c in self.cases(v, deps, "cases", &[r])? {
                    ensure(
                        c.n == c.m + left,
                        format!("{}: not {left} sensors left", c.sys),
                    )?;
                    all &= above_everywhere(&c, &es);
                }
                Ok(word(all))
            }
            "below-es" => {
                let (r, es) = self.reference(v, deps)?;
                let m = v["m"].as_u64().ok_or("field 'm' missing")? as usize;
                let mut all = true;
                for c in self.cases(v, deps, "cases", &[r])? {
                    ensure(c.m == m, format!("{}: not m = {m}", c.sys))?;
                    all &= cmp(&c.least(), &es)? < 0;
                }
                Ok(word(all))
            }
            "sets-differ" => {
                let (mut differ, mut equal) = (0, 0);
                for c in self.cases(v, deps, "cases", &[])? {
                    ensure(c.m >= 1, "a case without failures")?;
                    let mut one = true;
                    for x in &c.sets {
                        one &= x.same(&c.sets[0])?;
                    }
                    if one {
                        equal += 1;
                    } else {
                        differ += 1;
                    }
                }
                Ok(from_cases(differ, equal))
            }
            "solids" => self.solids(deps),
            "improvement" => self.improvement(v, deps),
            "alpha-independent" => self.alpha_independent(v, deps),
            "axes-differ" => self.axes_differ(deps),
            r => Err(format!("unknown rule '{r}'")),
        }
    }

    /// The minimisers of E_R(n, criterion)² minimise each case's E_R² (a
    /// constant one trivially); where one does not, E_R² there exceeds that
    /// case's certified minimum by an exact positive amount.
    fn select(&self, v: &Value, deps: &[String]) -> R<&'static str> {
        let csc = super::s(v, "criterion")?.to_string();
        let crit = self.case(deps, &csc)?;
        let (cmins, _) = crit
            .min
            .as_ref()
            .ok_or("the criterion's E_R² does not depend on α")?;
        let mut ok = true;
        for c in self.cases(v, deps, "cases", std::slice::from_ref(&csc))? {
            ensure(c.sys == crit.sys, format!("{} is another system", c.sys))?;
            let Some((mins, best)) = &c.min else {
                continue;
            };
            for u in cmins {
                if !among(mins, u)? {
                    ok = false;
                    let at = c.num.eval_num(u).mul(&c.den.eval_num(u).inv()?);
                    ensure(
                        cmp(&at, best)? > 0,
                        "E_R² at the criterion's minimiser is not above the minimum",
                    )?;
                }
            }
        }
        Ok(word(ok))
    }

    /// 1 − E_R(n,0)/E_S within ±0.05 % of the printed percentage p:
    /// (1 − p/100 − 1/2000)² ≤ min E_R²/E_S² ≤ (1 − p/100 + 1/2000)².
    fn improvement(&self, v: &Value, deps: &[String]) -> R<&'static str> {
        let (r, es) = self.reference(v, deps)?;
        let printed = self.printed_values(deps);
        ensure(printed.len() == 1, "one printed percentage expected")?;
        let p = decimal(printed[0].0["expr"].as_str().unwrap_or(""))?;
        let sensors = v["sensors"].as_u64().ok_or("field 'sensors' missing")? as usize;
        let base = Num::int(1).sub(&p.scale(&Q::new(1.into(), 100.into())));
        let half = Num::rat(Q::new(1.into(), 2000.into()));
        let (lo, hi) = (base.sub(&half), base.add(&half));
        ensure(lo.sign()? > 0, "the percentage is not below 100")?;
        let (mut yes, mut no) = (0, 0);
        for c in self.cases(v, deps, "cases", &[r])? {
            ensure(
                c.n == sensors && c.m == 0,
                format!("{}: not {sensors} sensors, m = 0", c.sys),
            )?;
            let ratio2 = c.least().mul(&es.inv()?);
            if cmp(&lo.mul(&lo), &ratio2)? <= 0 && cmp(&ratio2, &hi.mul(&hi))? <= 0 {
                yes += 1;
            } else {
                no += 1;
            }
        }
        Ok(from_cases(yes, no))
    }

    /// For each system, the minimisers of every E_R(n,m)² that depends on α
    /// are one set; the cases of a system are m = 0 … n − 3, all of them.
    fn alpha_independent(&self, v: &Value, deps: &[String]) -> R<&'static str> {
        let cases = self.cases(v, deps, "cases", &[])?;
        let mut ok = true;
        let mut systems: Vec<&str> = cases.iter().map(|c| c.sys.as_str()).collect();
        systems.dedup();
        for sys in systems {
            let of: Vec<&Case> = cases.iter().filter(|c| c.sys == sys).collect();
            let ms: Vec<usize> = of.iter().map(|c| c.m).collect();
            ensure(
                ms == (0..=of[0].n - 3).collect::<Vec<_>>(),
                format!("{sys}: not every m = 0 … n − 3, in order"),
            )?;
            let sets: Vec<&Vec<Num>> = of
                .iter()
                .filter_map(|c| c.min.as_ref().map(|x| &x.0))
                .collect();
            for s in &sets {
                ok &= same_set(s, sets[0])?;
            }
        }
        Ok(word(ok))
    }

    /// At the printed u of each system the pairwise cosines of its axes are
    /// those of the face normals of the printed solid: tetrahedron cos = −1/3,
    /// octahedron cos² = 1/9, dodecahedron cos² = 1/5.
    fn solids(&self, deps: &[String]) -> R<&'static str> {
        let mut all = true;
        for (_, pv, u, h) in self.at_optimum(deps)? {
            let (target, signed) = match pv["solid"].as_str() {
                Some("regular tetrahedron") => (Q::new((-1).into(), 3.into()), true),
                Some("regular octahedron") => (Q::new(1.into(), 9.into()), false),
                Some("regular dodecahedron") => (Q::new(1.into(), 5.into()), false),
                _ => return Err("an unknown solid".into()),
            };
            let (s, c) = angle(&u)?;
            let rows: Vec<Vec<Num>> = h
                .iter()
                .map(|r| r.iter().map(|x| x.at(&u, &s, &c)).collect())
                .collect();
            for i in 0..rows.len() {
                for j in i + 1..rows.len() {
                    let d = (0..3).fold(Num::default(), |a, k| a.add(&rows[i][k].mul(&rows[j][k])));
                    let got = if signed { d } else { d.mul(&d) };
                    all &= cmp(&got, &Num::rat(target.clone()))? == 0;
                }
            }
        }
        Ok(word(all))
    }

    /// At the printed u of each system, for every m = 0 … n − 3, the mean
    /// over the failure sets of E_xi² = adj(G)_ii / det G: whether the three
    /// differ pairwise; holds when they do in every case, fails in none.
    fn axes_differ(&self, deps: &[String]) -> R<&'static str> {
        let (mut differ, mut not) = (0, 0);
        for (sys, _, u, h) in self.at_optimum(deps)? {
            let (s, c) = angle(&u)?;
            let n = h.len();
            ensure(
                (3..=12).contains(&n),
                format!("{sys}: 3 to 12 sensors expected"),
            )?;
            for m in 0..=n - 3 {
                let mut ex2 = [Num::default(), Num::default(), Num::default()];
                let mut count = 0i64;
                for mask in 0u32..(1 << n) {
                    if mask.count_ones() as usize != m {
                        continue;
                    }
                    let kept: Vec<Vec<Alpha>> = (0..n)
                        .filter(|i| mask & (1 << i) == 0)
                        .map(|i| h[i].clone())
                        .collect();
                    let g = gram(&kept);
                    let dt = det(&g).at(&u, &s, &c);
                    ensure(
                        !dt.is_zero()?,
                        format!("{sys}: a failure set loses rank at u"),
                    )?;
                    let inv = dt.inv()?;
                    let adj = adjugate(&g);
                    for (k, e) in ex2.iter_mut().enumerate() {
                        *e = e.add(&adj[k][k].at(&u, &s, &c).mul(&inv));
                    }
                    count += 1;
                }
                let k = Num::int(count).inv()?;
                let e: Vec<Num> = ex2.iter().map(|x| x.mul(&k)).collect();
                if cmp(&e[0], &e[1])? != 0 && cmp(&e[1], &e[2])? != 0 && cmp(&e[0], &e[2])? != 0 {
                    differ += 1;
                } else {
                    not += 1;
                }
            }
        }
        Ok(from_cases(differ, not))
    }
}

/// E_R² > E_S² at every u of (0, 1) where it is defined: with num/den
/// reduced by their gcd, diff = num − E_S²·den has no root in (0, 1) (so
/// E_R² ≠ E_S² anywhere, a pole being no root of diff) and diff·den > 0
/// there away from its roots (Sturm counts, square-free parts).
fn above_everywhere(c: &Case, es: &Num) -> bool {
    let Some(es) = es.as_rat() else {
        return false;
    };
    let g = gcd(&c.num, &c.den);
    let (n, d) = (c.num.divrem(&g).0, c.den.divrem(&g).0);
    let diff = n.sub(&d.scale(&es));
    !diff.is_zero() && roots_in_unit(&diff) == 0 && sign_on_unit(&diff.mul(&d)) == Some(1)
}

/// `holds` or `fails`.
fn word(b: bool) -> &'static str {
    super::word(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_cases_has_three_outcomes() {
        assert_eq!(from_cases(2, 0), "holds");
        assert_eq!(from_cases(0, 2), "fails");
        assert_eq!(from_cases(1, 1), "conditional");
    }
}
