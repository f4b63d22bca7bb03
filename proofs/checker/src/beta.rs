//! `app2.5S-beta`: what the 5S relations need of β, with β a parameter.
//!
//! The kind `beta` reads the stated components of the 5S root again (eqs
//! 13–18, the constants cb, sb, ch, sh as symbols) with each constant the
//! function of the half angle its meaning names: σ = sin(β/2), γ = cos(β/2),
//! w = σ² (the ring of [`Alpha`], its s, c, u read as σ, γ, w), and
//! cos β = 1 − 2w, sin β = 2σγ, cos(β/2) = γ, sin(β/2) = σ. Each entry is
//! parsed as a linear form sin α·A + cos α·B ([`Lin`]: a product of two
//! terms in sin α, cos α, or a part free of them, is refused), so
//! rᵀH = sin α·Σ rᵢAᵢ + cos α·Σ rᵢBᵢ, which is 0 for every α exactly when
//! the six conditions Σ rᵢAᵢₖ = Σ rᵢBᵢₖ = 0 (k = 1, 2, 3) hold (sin α and
//! cos α are independent functions). A component the equations leave out is
//! 0 by unit length for every α and β: (sin α·A + cos α·B)² summed over the
//! given ones is 1 = sin²α + cos²α exactly when Σ A² = Σ B² = 1 and
//! Σ AB = 0. The conditions' common zeros with 0° < β/2 < 90° are those of
//! [`zeros`] (norms to Q, their gcd solved, each candidate tested).
//!
//! The rule `beta`: holds when the zeros of every relation are one w, and
//! that w is the printed β: cos β = 1 − 2w is cos of the printed degrees
//! ([`is_cos_of`]); fails otherwise.

use super::parity::zeros;
use super::{arr, cmp, ensure, s, same_alpha, scope, Checker, Fact, R};
use crate::axes::is_cos_of;
use crate::expr::{self, Val};
use crate::ring::{Alpha, Frac};
use crate::tower::Num;
use num_bigint::BigInt;
use serde_json::Value;

/// The rules decided in this file.
pub(super) const RULES: &[&str] = &["beta"];

/// p + sin α·a + cos α·b over the half-angle field.
#[derive(Clone)]
struct Lin {
    p: Frac,
    a: Frac,
    b: Frac,
}

fn zero() -> Frac {
    Frac::of(Alpha::default())
}

fn nonzero(f: &Frac) -> Result<bool, String> {
    Ok(!f.n.is_zero()?)
}

impl Lin {
    fn pure(p: Frac) -> Lin {
        Lin {
            p,
            a: zero(),
            b: zero(),
        }
    }
    fn linear(&self) -> Result<bool, String> {
        Ok(nonzero(&self.a)? || nonzero(&self.b)?)
    }
}

/// s = sin α and c = cos α as linear forms; `None` for any other name.
fn sin_cos_alpha(n: &str) -> Option<Lin> {
    let one = Frac::of(Alpha::int(1));
    match n {
        "s" => Some(Lin {
            p: zero(),
            a: one,
            b: zero(),
        }),
        "c" => Some(Lin {
            p: zero(),
            a: zero(),
            b: one,
        }),
        _ => None,
    }
}

impl Val for Lin {
    fn int(n: BigInt) -> Lin {
        Lin::pure(Frac::int(n))
    }
    fn add(&self, o: &Lin) -> Result<Lin, String> {
        Ok(Lin {
            p: self.p.add(&o.p)?,
            a: self.a.add(&o.a)?,
            b: self.b.add(&o.b)?,
        })
    }
    fn neg(&self) -> Lin {
        Lin {
            p: self.p.neg(),
            a: self.a.neg(),
            b: self.b.neg(),
        }
    }
    fn mul(&self, o: &Lin) -> Result<Lin, String> {
        ensure(
            !(self.linear()? && o.linear()?),
            "a product of two terms in sin α, cos α",
        )?;
        Ok(Lin {
            p: self.p.mul(&o.p)?,
            a: self.p.mul(&o.a)?.add(&o.p.mul(&self.a)?)?,
            b: self.p.mul(&o.b)?.add(&o.p.mul(&self.b)?)?,
        })
    }
    fn div(&self, o: &Lin) -> Result<Lin, String> {
        ensure(!o.linear()?, "a division by a term in sin α, cos α")?;
        Ok(Lin {
            p: self.p.div(&o.p)?,
            a: self.a.div(&o.p)?,
            b: self.b.div(&o.p)?,
        })
    }
    fn sqrt(&self) -> Result<Lin, String> {
        ensure(!self.linear()?, "a square root of a term in sin α, cos α")?;
        Ok(Lin::pure(self.p.sqrt()?))
    }
}

/// The half-angle function a constant's meaning names.
fn half_angle(means: &str) -> R<Frac> {
    let v = |t: &str| Alpha::var(t).expect("s, c, u");
    let x = match means {
        "cos β" => Alpha::int(1).sub(&v("u").scale(&Num::int(2))),
        "sin β" => v("s").mul(&v("c")).scale(&Num::int(2)),
        "cos(β/2)" => v("c"),
        "sin(β/2)" => v("s"),
        m => return Err(format!("unknown meaning '{m}'")),
    };
    Ok(Frac::of(x))
}

/// (A, B) of an entry sin α·A + cos α·B.
type Split = (Alpha, Alpha);

/// The stated rows of an accepted root as linear forms in sin α, cos α.
fn split_rows(root: &Value) -> R<Vec<[Split; 3]>> {
    let mut consts: Vec<(String, Lin)> = Vec::new();
    for c in arr(root, "constants")? {
        consts.push((
            s(c, "name")?.to_string(),
            Lin::pure(half_angle(s(c, "means")?)?),
        ));
    }
    let names = |n: &str| -> Option<Lin> {
        sin_cos_alpha(n).or_else(|| consts.iter().find(|(k, _)| k == n).map(|(_, v)| v.clone()))
    };
    let whole = |f: &Frac| f.whole().ok_or("an entry divides by a function of β");
    let mut rows = Vec::new();
    for row in arr(root, "stated")? {
        let mut out: [Split; 3] = Default::default();
        for (k, x) in row.as_array().ok_or("a row expected")?.iter().enumerate() {
            if x.is_null() {
                continue;
            }
            let e: Lin = expr::eval(s(x, "expr")?, &names)?;
            ensure(
                !nonzero(&e.p)?,
                format!("'{}' is not sin α·A(β) + cos α·B(β)", s(x, "expr")?),
            )?;
            out[k] = (whole(&e.a)?, whole(&e.b)?);
        }
        // unit length for every α and β: Σ A² = Σ B² = 1, Σ AB = 0
        let sum = |f: &dyn Fn(&Split) -> Alpha| {
            out.iter().fold(Alpha::default(), |acc, x| acc.add(&f(x)))
        };
        let one = Alpha::int(1);
        ensure(
            same_alpha(&sum(&|x| x.0.mul(&x.0)), &one)?
                && same_alpha(&sum(&|x| x.1.mul(&x.1)), &one)?
                && sum(&|x| x.0.mul(&x.1)).is_zero()?,
            "a row is not of unit length for every β",
        )?;
        rows.push(out);
    }
    Ok(rows)
}

impl Checker<'_> {
    /// A `beta` certificate: the conditions of every relation of the system,
    /// re-derived from the root and the relations, and their common zeros.
    pub(super) fn check_beta(&self, v: &Value, deps: &[String]) -> R<Fact> {
        let sys = s(v, "system")?;
        let roots = self.deps_of(deps, "axes");
        ensure(
            roots.len() == 1 && roots[0].0["system"] == sys,
            format!("must rest on the axes of {sys}"),
        )?;
        let rows = split_rows(roots[0].0)?;
        let rels = self.relations(deps, sys)?;
        let listed = arr(v, "relations")?;
        ensure(listed.len() == rels.len(), "not one entry per relation")?;
        let mut out = Vec::new();
        for rel in &rels {
            let e = listed
                .iter()
                .find(|e| e["relation"] == rel.name.as_str())
                .ok_or_else(|| format!("no entry for {}", rel.name))?;
            ensure(rel.r.len() == rows.len(), "r has the wrong length")?;
            let mut r = Vec::new();
            for x in &rel.r {
                r.push(x.as_num().ok_or("a coefficient of r is not a constant")?);
            }
            let mut conds = Vec::new();
            for k in 0..3 {
                for part in 0..2 {
                    conds.push(
                        rows.iter()
                            .zip(&r)
                            .fold(Alpha::default(), |acc, (row, ri)| {
                                let x = if part == 0 { &row[k].0 } else { &row[k].1 };
                                acc.add(&x.scale(ri))
                            }),
                    );
                }
            }
            let printed = super::strs(&e["conditions"])?;
            ensure(printed.len() == 6, "six conditions expected")?;
            for (a, b) in conds.iter().zip(&printed) {
                ensure(
                    same_alpha(a, &expr::alpha(b)?)?,
                    format!("{}: a condition is not Σ rᵢAᵢₖ or Σ rᵢBᵢₖ", rel.name),
                )?;
            }
            let mut every = true;
            for x in &conds {
                every &= x.is_zero()?;
            }
            let found = if every { None } else { Some(zeros(&conds)?) };
            let stated: Vec<Num> = super::strs(&e["zeros"])?
                .iter()
                .map(|x| expr::num(x))
                .collect::<R<_>>()?;
            match (&found, s(e, "valid")?) {
                (None, "every β") => {}
                (Some(z), "at" | "never") => {
                    ensure(
                        z.len() == stated.len() && (z.is_empty() == (s(e, "valid")? == "never")),
                        format!("{}: not the zeros of its conditions", rel.name),
                    )?;
                    for x in &stated {
                        let mut hit = false;
                        for y in z {
                            hit |= cmp(x, y)? == 0;
                        }
                        ensure(hit, format!("{}: a listed zero is not one", rel.name))?;
                    }
                }
                _ => return Err(format!("{}: wrong validity", rel.name)),
            }
            out.push((rel.name.clone(), found));
        }
        Ok(Fact::Beta { relations: out })
    }

    /// The rule `beta` (module doc).
    pub(super) fn decide_beta(&self, deps: &[String]) -> R<&'static str> {
        self.about(deps, "beta")?;
        let facts = self.deps_of(deps, "beta");
        ensure(facts.len() == 1, "must rest on one beta certificate")?;
        let Fact::Beta { relations } = facts[0].1 else {
            return Err("not beta".into());
        };
        let printed = self
            .deps_of(deps, "printed")
            .into_iter()
            .find(|(p, _)| p.get("degrees").is_some())
            .ok_or("rests on no printed β")?
            .0;
        ensure(
            scope(s(facts[0].0, "id")?) == s(printed, "about")?,
            "the printed β is about another system",
        )?;
        let degrees = s(printed, "degrees")?;
        let mut all = true;
        for (_, z) in relations {
            all &= match z {
                Some(z) if z.len() == 1 => is_cos_of(
                    &Num::int(1)
                        .sub(&z[0].scale(&num_rational::BigRational::from_integer(2.into()))),
                    degrees,
                )?,
                _ => false,
            };
        }
        Ok(super::word(all))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lin(t: &str) -> Result<Lin, String> {
        let names = |n: &str| -> Option<Lin> {
            match n {
                "cb" => half_angle("cos β").ok().map(Lin::pure),
                _ => sin_cos_alpha(n),
            }
        };
        expr::eval(t, &names)
    }

    #[test]
    fn entries_split_as_sin_alpha_a_plus_cos_alpha_b() {
        // s·cb = sin α·(1 − 2w)
        let e = lin("-s*cb").expect("linear");
        let want = expr::alpha("2*u - 1").expect("parses");
        assert!(same_alpha(e.a.whole().as_ref().expect("whole"), &want).expect("decided"));
        assert!(!nonzero(&e.b).expect("decided") && !nonzero(&e.p).expect("decided"));
        // a product of sin α and cos α is no linear form
        assert!(lin("s*c").is_err());
    }
}
