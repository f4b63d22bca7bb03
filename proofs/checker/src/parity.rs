//! The rules of the Appendix 2 claims about the relations as a whole: where
//! each relation is valid (identically, or exactly at which angles), whether
//! the relations span the parity space (dimension n − 3, by rank), and the
//! elimination of eq (3) from eq (1). The relations of a system are all the
//! `residual` certificates of that system in the documents; a verdict must
//! rest on every one of them.

use super::{cmp, ensure, matrix, s, same_matrix, scope, strs, Checker, Fact, R};
use crate::poly::{gcd, roots_in_unit, QPoly};
use crate::ring::{det, gram, Alpha, Frac};
use crate::tower::{sqrt, Num};
use num_rational::BigRational as Q;
use serde_json::Value;

/// The rules decided in this file.
pub(super) const RULES: &[&str] = &["identically", "need-angle", "span", "eliminates", "fdi"];

#[path = "fdi.rs"]
mod fdi;
use fdi::Ability;

/// One relation r of a system with rᵀH, recomputed by its residual certificate.
pub(super) struct Relation {
    pub(super) name: String,
    pub(super) r: Vec<Alpha>,
    pub(super) res: Vec<Alpha>,
    pub(super) zero: bool,
}

/// The exact u of (0, 1) where every component of rᵀH vanishes. A zero of
/// x = A + B·s + C·c + D·s·c is a root of its norm to Q ([`Alpha::norm_q`]),
/// a polynomial in u; the candidates are the roots in (0, 1) of the gcd of
/// the norms, solved exactly (degree ≤ 2 after the square-free part and
/// without the factors u and 1 − u of the ends) and each
/// tested in the tower.
pub(super) fn zeros(xs: &[Alpha]) -> R<Vec<Num>> {
    let mut g: Option<QPoly> = None;
    for x in xs {
        if x.is_zero()? {
            continue;
        }
        let p = x
            .norm_q()
            .ok_or("the norm of rᵀH has parts in s, c: where it vanishes is not decided here")?;
        g = Some(match g {
            None => p,
            Some(q) => gcd(&q, &p),
        });
    }
    let g = g.ok_or("rᵀH is identically 0")?;
    let mut sf = g.divrem(&gcd(&g, &g.derivative())).0;
    // the ends u = 0 and u = 1 are no candidates: divide their factors out
    for end in [Q::from_integer(0.into()), Q::from_integer(1.into())] {
        if sf.degree() > 0 && sf.eval(&end) == Q::from_integer(0.into()) {
            sf = sf.divrem(&QPoly(vec![-end, Q::from_integer(1.into())])).0;
        }
    }
    if roots_in_unit(&sf) == 0 {
        return Ok(Vec::new());
    }
    let c = &sf.0;
    let candidates = match sf.degree() {
        1 => vec![Num::rat(-c[0].clone() / c[1].clone())],
        2 => {
            let disc = &c[1] * &c[1] - Q::from_integer(4.into()) * &c[0] * &c[2];
            let root = sqrt(&Num::rat(disc))?;
            let den = Q::from_integer(2.into()) * &c[2];
            let b = Num::rat(-c[1].clone());
            vec![b.add(&root), b.sub(&root)]
                .into_iter()
                .map(|x| x.scale(&(Q::from_integer(1.into()) / &den)))
                .collect()
        }
        _ => return Err("the zeros of rᵀH need roots of degree > 2: not decided here".into()),
    };
    let mut out = Vec::new();
    for u in candidates {
        if u.sign()? <= 0 || cmp(&u, &Num::int(1))? >= 0 {
            continue;
        }
        let (sn, cs) = (sqrt(&u)?, sqrt(&Num::int(1).sub(&u))?);
        let mut all = true;
        for x in xs {
            all &= x.at(&u, &sn, &cs).is_zero()?;
        }
        if all {
            out.push(u);
        }
    }
    Ok(out)
}

/// A matrix of α-ring elements at an angle, as constants.
fn at(m: &[Vec<Alpha>], u: &Num) -> R<Vec<Vec<Alpha>>> {
    let (sn, cs) = (sqrt(u)?, sqrt(&Num::int(1).sub(u))?);
    Ok(m.iter()
        .map(|r| r.iter().map(|x| Alpha::num(x.at(u, &sn, &cs))).collect())
        .collect())
}

/// The determinant of a k×k matrix, k ≤ 3, by cofactors.
fn minor(m: &[Vec<Alpha>]) -> Alpha {
    match m.len() {
        0 => Alpha::int(1),
        1 => m[0][0].clone(),
        2 => m[0][0].mul(&m[1][1]).sub(&m[0][1].mul(&m[1][0])),
        _ => det(&m.to_vec()),
    }
}

/// The k-subsets of 0..n in lexicographic order.
fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    (0u32..1 << n)
        .filter(|m| m.count_ones() as usize == k)
        .map(|m| (0..n).filter(|i| m & (1 << i) != 0).collect())
        .collect()
}

/// Whether some k×k minor of m is non-zero (k ≤ 3): then rank m ≥ k.
fn rank_at_least(m: &[Vec<Alpha>], k: usize) -> R<bool> {
    if m.len() < k || k > 3 {
        return Ok(false);
    }
    let cols = m.first().map_or(0, |r| r.len());
    for rows in subsets(m.len(), k) {
        for cs in subsets(cols, k) {
            let sub: Vec<Vec<Alpha>> = rows
                .iter()
                .map(|&i| cs.iter().map(|&j| m[i][j].clone()).collect())
                .collect();
            if !minor(&sub).is_zero()? {
                return Ok(true);
            }
        }
    }
    Ok(false)
}

impl Checker<'_> {
    /// The relations of `sys` the verdict rests on: every residual
    /// certificate of that system in the documents, and at least one.
    pub(super) fn relations(&self, deps: &[String], sys: &str) -> R<Vec<Relation>> {
        let mine = |id: &str| scope(id).split(':').next() == Some(sys);
        let all = self
            .certs
            .iter()
            .filter(|c| c.v["kind"] == "residual" && mine(c.v["id"].as_str().unwrap_or("")))
            .count();
        let out: Vec<Relation> = deps
            .iter()
            .filter(|d| self.certs[self.index[*d]].v["kind"] == "residual" && mine(d))
            .filter_map(|d| match &self.facts[d] {
                Fact::Residual { r, res, zero, .. } => Some(Relation {
                    name: scope(d).rsplit(':').next().unwrap_or("").to_string(),
                    r: r.clone(),
                    res: res.clone(),
                    zero: *zero,
                }),
                _ => None,
            })
            .collect();
        ensure(
            !out.is_empty() && out.len() == all,
            format!("does not rest on every relation of {sys}"),
        )?;
        Ok(out)
    }

    /// The printed u of a system (`about` = SYS), if the verdict rests on one.
    fn stated_u(&self, deps: &[String], sys: &str) -> R<Option<Num>> {
        let mut out = None;
        for (pv, f) in self.deps_of(deps, "printed") {
            if let (Some(a), Fact::Printed { value: Some(v), .. }) = (pv["about"].as_str(), f) {
                if a == sys {
                    ensure(out.is_none(), format!("two printed angles of {sys}"))?;
                    out = Some(v.whole().and_then(|x| x.as_num()).ok_or("u is no number")?);
                }
            }
        }
        Ok(out)
    }

    /// The `systems` of the verdict, distinct, and no axes or residual
    /// rested on of another system.
    fn names(&self, v: &Value, deps: &[String]) -> R<Vec<String>> {
        let names = match v.get("systems") {
            Some(x) => strs(x)?,
            None => vec![s(v, "system")?.to_string()],
        };
        ensure(!names.is_empty(), "no systems")?;
        for (k, x) in names.iter().enumerate() {
            ensure(!names[..k].contains(x), format!("{x} twice"))?;
        }
        for d in deps {
            let kind = &self.certs[self.index[d]].v["kind"];
            if kind == "axes" || kind == "residual" {
                let sys = scope(d).split(':').next().unwrap_or("");
                ensure(
                    names.iter().any(|n| n == sys),
                    format!("rests on '{d}', of a system it does not name"),
                )?;
            }
        }
        Ok(names)
    }

    /// The systems of the verdict, each with its axes rested on.
    fn systems(&self, v: &Value, deps: &[String]) -> R<Vec<(String, Vec<Vec<Alpha>>)>> {
        let names = self.names(v, deps)?;
        let mut out = Vec::new();
        for sys in names {
            let h = self
                .deps_of(deps, "axes")
                .into_iter()
                .find_map(|(a, f)| match f {
                    Fact::Axes { h, .. } if scope(a["id"].as_str().unwrap_or("")) == sys => {
                        Some(h.clone())
                    }
                    _ => None,
                })
                .ok_or_else(|| format!("rests on no axes of {sys}"))?;
            out.push((sys, h));
        }
        Ok(out)
    }

    /// The relations of a system where the paper states them (every α, or
    /// the printed u) as rows, and whether they span the parity space there:
    /// all hold, rank H = 3 (so they lie in a space of dimension n − 3) and
    /// some (n − 3)-minor of theirs is non-zero.
    fn place(
        &self,
        deps: &[String],
        sys: &str,
        h: &[Vec<Alpha>],
    ) -> R<(bool, Vec<Relation>, Vec<Vec<Alpha>>)> {
        let rels = self.relations(deps, sys)?;
        let n = h.len();
        ensure(n > 3, format!("{sys}: no redundancy"))?;
        let mut rm: Vec<Vec<Alpha>> = rels.iter().map(|r| r.r.clone()).collect();
        let mut hm = h.to_vec();
        let mut valid = true;
        if let Some(u) = self.stated_u(deps, sys)? {
            let (sn, cs) = (sqrt(&u)?, sqrt(&Num::int(1).sub(&u))?);
            for r in &rels {
                for x in &r.res {
                    valid &= x.at(&u, &sn, &cs).is_zero()?;
                }
            }
            rm = at(&rm, &u)?;
            hm = at(&hm, &u)?;
        } else {
            valid = rels.iter().all(|r| r.zero);
        }
        let rank_h = !det(&gram(&hm)).is_zero()?;
        let spans = valid && rank_h && rank_at_least(&rm, n - 3)?;
        Ok((spans, rels, rm))
    }

    /// The paper's FDI statements (a printed root: `statements` of k and
    /// ability, optionally `moves`, the relations one failed sensor moves,
    /// and `after_removal`, the ability for a second failure once the first
    /// sensor is removed) against detection and isolation recomputed from
    /// the relations, which must span the parity space where stated.
    fn fdi(&self, v: &Value, deps: &[String]) -> R<&'static str> {
        let p = self
            .deps_of(deps, "printed")
            .into_iter()
            .find(|(p, _)| p.get("statements").is_some())
            .map(|(p, _)| p)
            .ok_or("rests on no printed FDI statements")?;
        let ability = |t: &str| -> R<(Ability, Ability)> {
            match t {
                "detected and isolated" => Ok((Ability::Yes, Ability::Yes)),
                "detected only" => Ok((Ability::Yes, Ability::No)),
                _ => Err(format!("unknown ability '{t}'")),
            }
        };
        let mut verdict = "holds";
        for (sys, h) in self.systems(v, deps)? {
            let (spans, rels, rm) = self.place(deps, &sys, &h)?;
            ensure(
                spans,
                format!("{sys}: the relations do not span the parity space"),
            )?;
            let n = h.len();
            let fm: fdi::FMat = rm
                .iter()
                .map(|r| r.iter().map(|x| Frac::of(x.clone())).collect())
                .collect();
            let basis = fdi::row_basis(&fm)?;
            ensure(basis.len() == n - 3, "the parity matrix has the wrong rank")?;
            let sts = p["statements"]
                .as_array()
                .ok_or("statements: a list expected")?;
            ensure(
                sts.len() == n - 3,
                "not one statement for each k = 1 … n − 3",
            )?;
            for (st, want_k) in sts.iter().zip(1..) {
                let k = st["failures"].as_u64().ok_or("failures missing")? as usize;
                ensure(k == want_k, "the statements are not k = 1 … n − 3 in order")?;
                let (wd, wi) = ability(st["ability"].as_str().unwrap_or(""))?;
                let (d, i) = fdi::fdi_k(&basis, n, k)?;
                judge(&mut verdict, wd, d);
                judge(&mut verdict, wi, i);
            }
            if let Some(mv) = p.get("moves") {
                let sensors = match self.dep_in_axes(deps, &sys) {
                    Some(x) => x,
                    None => return Err(format!("rests on no axes of {sys}")),
                };
                let j = sensors
                    .iter()
                    .position(|x| Some(x.as_str()) == mv["failed"].as_str())
                    .ok_or("moves: no such sensor")?;
                let mut moved = Vec::new();
                for (r, row) in rels.iter().zip(&rm) {
                    if !row[j].is_zero()? {
                        moved.push(r.name.clone());
                    }
                }
                if moved != strs(&mv["relations"])? {
                    verdict = "fails";
                }
            }
            if let Some(t) = p["after_removal"].as_str() {
                let (wd, wi) = ability(t)?;
                for i in 0..n {
                    if let Some(b) = fdi::after_removal(&basis, i)? {
                        let (d, iso) = fdi::fdi_k(&b, n - 1, 1)?;
                        if (d, iso) != (wd, wi) {
                            verdict = "fails";
                        }
                    }
                }
            }
        }
        Ok(verdict)
    }

    /// The sensor names of the axes of `sys` rested on.
    fn dep_in_axes(&self, deps: &[String], sys: &str) -> Option<Vec<String>> {
        self.deps_of(deps, "axes")
            .into_iter()
            .find_map(|(a, f)| match f {
                Fact::Axes { sensors, .. } if scope(a["id"].as_str().unwrap_or("")) == sys => {
                    Some(sensors.clone())
                }
                _ => None,
            })
    }

    /// Decides a claim by one of [`RULES`].
    pub(super) fn decide_parity(&self, rule: &str, v: &Value, deps: &[String]) -> R<&'static str> {
        match rule {
            // every relation of every listed system has rᵀH = 0 identically
            "identically" => {
                let mut all = true;
                for sys in self.names(v, deps)? {
                    for r in self.relations(deps, &sys)? {
                        all &= r.zero;
                    }
                }
                Ok(word(all))
            }
            // holds when every relation vanishes exactly at the stated u and
            // nowhere else; conditional when, besides such, some vanish for
            // every α; fails otherwise
            "need-angle" => {
                let sys = &self.names(v, deps)?[0];
                let u = self
                    .stated_u(deps, sys)?
                    .ok_or("rests on no printed angle")?;
                let (mut every, mut only, mut other) = (0, 0, 0);
                for r in self.relations(deps, sys)? {
                    if r.zero {
                        every += 1;
                        continue;
                    }
                    let z = zeros(&r.res)?;
                    if z.len() == 1 && cmp(&z[0], &u)? == 0 {
                        only += 1;
                    } else {
                        other += 1;
                    }
                }
                Ok(match (other, every, only) {
                    (0, 0, _) => "holds",
                    (0, _, 1..) => "conditional",
                    _ => "fails",
                })
            }
            // where the relations are stated (every α, or the printed u), all
            // hold and rank H = 3, so they lie in a space of dimension n − 3;
            // a non-zero (n − 3)-minor of the relations makes them span it
            "span" => {
                let mut all = true;
                for (sys, h) in self.systems(v, deps)? {
                    all &= self.place(deps, &sys, &h)?.0;
                }
                Ok(word(all))
            }
            "fdi" => self.fdi(v, deps),
            // eq (1) as printed is H; the printed eq (3) r ≠ 0 has rᵀH = 0
            // identically and rank H = 3 = n − 1: the left null space of eq
            // (1), what eliminating the body rates leaves, is spanned by r
            "eliminates" => {
                let (_, h) = self.systems(v, deps)?.pop().ok_or("no system")?;
                let model = self
                    .deps_of(deps, "printed")
                    .into_iter()
                    .find(|(p, _)| p.get("rows").is_some())
                    .map(|(p, _)| matrix(&p["rows"]))
                    .ok_or("rests on no printed measurement model")??;
                let rel: Vec<Alpha> = self
                    .deps_of(deps, "printed")
                    .into_iter()
                    .find_map(|(_, f)| match f {
                        Fact::Printed { list, .. } if !list.is_empty() => Some(list.clone()),
                        _ => None,
                    })
                    .ok_or("rests on no printed relation")?;
                ensure(rel.len() == model.len(), "the relation has another length")?;
                let is_h = same_matrix(&model, &h)?;
                let mut zero = true;
                let mut nonzero = false;
                for x in &rel {
                    nonzero |= !x.is_zero()?;
                }
                for j in 0..3 {
                    let c = rel
                        .iter()
                        .zip(&model)
                        .fold(Alpha::default(), |a, (x, row)| a.add(&x.mul(&row[j])));
                    zero &= c.is_zero()?;
                }
                let rank3 = !det(&gram(&model)).is_zero()?;
                // n − rank H = 1: one relation is the whole left null space
                Ok(word(is_h && zero && nonzero && rank3 && model.len() == 4))
            }
            r => Err(format!("unknown rule '{r}'")),
        }
    }
}

/// A shortfall only on a lower-dimensional set of faults (`conditional`
/// where the paper says yes) makes the verdict conditional, any other fails.
fn judge(verdict: &mut &'static str, want: Ability, got: Ability) {
    if want != got {
        *verdict = match (*verdict, got) {
            ("fails", _) => "fails",
            (_, Ability::Conditional) if want == Ability::Yes => "conditional",
            _ => "fails",
        };
    }
}

/// `holds` or `fails`.
fn word(b: bool) -> &'static str {
    super::word(b)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr;

    fn num(t: &str) -> Num {
        expr::num(t).expect("parses")
    }

    #[test]
    fn zeros_of_the_6s_residual_are_the_optimum_only() {
        // 1 − 2u − s·c vanishes at u = (5 − √5)/10, not at its complement
        let x = expr::alpha("-2*u + 1 - s*c").expect("parses");
        let z = zeros(&[x.clone(), Alpha::default(), x]).expect("decided");
        assert_eq!(z.len(), 1);
        assert_eq!(cmp(&z[0], &num("(5 - sqrt(5))/10")).expect("sign"), 0);
    }

    #[test]
    fn a_residual_without_zeros_has_none() {
        let x = expr::alpha("1 + s*c").expect("parses");
        assert!(zeros(&[x]).expect("decided").is_empty());
        assert_eq!(subsets(4, 2).len(), 6);
    }
}
