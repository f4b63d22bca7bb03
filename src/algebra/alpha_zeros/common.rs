//! Common zeros of elements of K(u)[s, c] in (0°, 90°), written exactly in
//! the tower (parent module doc).

use crate::algebra::alpha::Alpha;
use crate::algebra::error::{AlgebraError, Result};
use crate::algebra::f64_interval::F64Interval;
use crate::algebra::field::{Field, OrderedField, Ring, ToF64};
use crate::algebra::poly::Poly;
use crate::algebra::tower::{Surd, Tower};
use num_rational::BigRational;

/// Whether 0 < u < 1, that is, u = sin²α for an α ∈ (0°, 90°).
fn in_open_unit(u: &Surd) -> bool {
    u.signum() > 0 && (Surd::one() - u).signum() > 0
}

/// An angle α in (0°, 90°) given exactly by u = sin²α, with s = sin α and
/// c = cos α in the tower.
#[derive(Clone, Debug)]
pub struct AngleValue {
    /// u = sin²α, exactly.
    pub u: Surd,
    /// sin α > 0.
    pub s: Surd,
    /// cos α > 0.
    pub c: Surd,
    /// u as an f64.
    pub u_f64: f64,
    /// α in degrees: the midpoint of [`Self::degrees_enclosure`].
    pub degrees: f64,
    /// An enclosure of the exact α in degrees (u enclosed by its f64 rounding and
    /// error bound, then [`F64Interval::sin2_to_degrees`]).
    pub degrees_enclosure: F64Interval,
}

impl AngleValue {
    /// The angle with sin²α = u, 0 < u < 1 (an error otherwise); s = √u and
    /// c = √(1 − u) are found in or adjoined to `tower`.
    pub fn from_u(u: &Surd, tower: &mut Tower) -> Result<AngleValue> {
        if !in_open_unit(u) {
            return Err(AlgebraError::Domain {
                message: format!("u = sin²α = {u} is not in (0, 1)"),
            });
        }
        let s = tower.sqrt(u)?;
        let c = tower.sqrt(&(Surd::one() - u))?;
        let u_f64 = u.to_f64();
        let degrees_enclosure = F64Interval::enclose(u)
            .unwrap_or(F64Interval { lo: 0.0, hi: 1.0 })
            .sin2_to_degrees();
        Ok(AngleValue {
            u: u.clone(),
            s,
            c,
            u_f64,
            degrees: degrees_enclosure.mid(),
            degrees_enclosure,
        })
    }
}

/// Where a list of α-field elements vanishes together, for α in (0°, 90°).
#[derive(Clone, Debug)]
pub enum Vanishing {
    /// Every element is zero for every α.
    Identically,
    /// Only at these angles (sorted by u, nonempty).
    At(Vec<AngleValue>),
    /// At no α in (0°, 90°).
    Never,
}

impl Vanishing {
    /// The contract's word for it: `identically`, `at` or `never`.
    pub fn word(&self) -> &'static str {
        match self {
            Vanishing::Identically => "identically",
            Vanishing::At(_) => "at",
            Vanishing::Never => "never",
        }
    }
}

/// The common zeros of `xs` with α in (0°, 90°) (module doc). `tower` must
/// hold the constants of `xs`; the roots needed are adjoined to it.
pub fn common_zeros(xs: &[Alpha<Surd>], tower: &mut Tower) -> Result<Vanishing> {
    let nonzero: Vec<&Alpha<Surd>> = xs.iter().filter(|x| !x.is_zero()).collect();
    if nonzero.is_empty() {
        return Ok(Vanishing::Identically);
    }
    let mut g: Option<Poly<Surd>> = None;
    for x in &nonzero {
        let n = x.norm().numer().clone();
        g = Some(match g {
            None => n.monic(),
            Some(g) => g.gcd(&n),
        });
    }
    let mut g = g.expect("nonempty").squarefree_part();
    // u = 0 and u = 1 are outside the open quadrant.
    for f in [Poly::x(), Poly::new(vec![-Surd::one(), Surd::one()])] {
        if let Ok(q) = g.exact_div(&f) {
            g = q;
        }
    }
    let mut found = Vec::new();
    for u0 in roots_in_tower(&g, tower)? {
        if !in_open_unit(&u0) {
            continue;
        }
        let at = AngleValue::from_u(&u0, tower)?;
        let mut all = true;
        for x in &nonzero {
            if !x.eval_at(&at.s, &at.c)?.is_zero() {
                all = false;
                break;
            }
        }
        if all {
            found.push(at);
        }
    }
    found.sort_by(|a, b| a.u.cmp_exact(&b.u));
    Ok(if found.is_empty() {
        Vanishing::Never
    } else {
        Vanishing::At(found)
    })
}

/// The real roots of g (degree ≤ 2) in the tower: −g₀/g₁, or
/// (−b ± √(b² − 4ac))/2a for g = a u² + b u + c (√ found or adjoined); an
/// error for a higher degree.
fn roots_in_tower(g: &Poly<Surd>, tower: &mut Tower) -> Result<Vec<Surd>> {
    Ok(match g.degree() {
        None | Some(0) => Vec::new(),
        Some(1) => vec![-(g.coeff(0).div(&g.coeff(1))?)],
        Some(2) => {
            let (a, b, c) = (g.coeff(2), g.coeff(1), g.coeff(0));
            let disc = b.square() - &(Surd::int(4) * &a * &c);
            let two_a = Surd::int(2) * &a;
            match disc.signum() {
                -1 => Vec::new(),
                0 => vec![(-b).div(&two_a)?],
                _ => {
                    let r = nice_sqrt(&disc, tower)?;
                    vec![(-b.clone() - &r).div(&two_a)?, (-b + &r).div(&two_a)?]
                }
            }
        }
        Some(d) => {
            return Err(AlgebraError::Domain {
                message: format!(
                    "the common zeros need the roots of a polynomial of degree {d} over the \
                     tower ({}), which this decision procedure does not write in radicals",
                    g.fmt_var("u")
                ),
            })
        }
    })
}

/// √d in the tower; for a rational d = p/q, as √(pq)/q so that the
/// adjoined root is of an integer (√5 rather than √(1/5)).
fn nice_sqrt(d: &Surd, tower: &mut Tower) -> Result<Surd> {
    match d.as_rational() {
        Some(q) => {
            let den = Surd::Rat(BigRational::from_integer(q.denom().clone()));
            let r = tower.sqrt(&(d.clone() * &den * &den))?;
            r.div(&den)
        }
        None => tower.sqrt(d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::parse_alpha;

    fn zeros(texts: &[&str]) -> Vanishing {
        let mut t = Tower::new();
        let xs: Vec<Alpha<Surd>> = texts
            .iter()
            .map(|e| parse_alpha(e, &mut t).unwrap())
            .collect();
        common_zeros(&xs, &mut t).unwrap()
    }

    #[test]
    fn identically_never_and_at() {
        assert!(matches!(
            zeros(&["s^2 + c^2 - 1", "0"]),
            Vanishing::Identically
        ));
        assert!(matches!(zeros(&["s"]), Vanishing::Never));
        assert!(matches!(zeros(&["s + c"]), Vanishing::Never));
        // s = c only at 45°; s = −c never in the first quadrant
        let Vanishing::At(z) = zeros(&["s - c"]) else {
            panic!()
        };
        assert_eq!(z[0].u.to_string(), "1/2");
        // the complementary root (5 + √5)/10 of 5u² − 5u + 1 is rejected
        let Vanishing::At(z) = zeros(&["1 - 2*u - s*c", "c^2 - s^2 - s*c"]) else {
            panic!()
        };
        assert_eq!(z.len(), 1);
        assert!(matches!(zeros(&["1 - 2*u + s*c"]), Vanishing::At(_)));
        assert!(matches!(
            zeros(&["s - c", "1 - 2*u - s*c"]),
            Vanishing::Never
        ));
    }
}
