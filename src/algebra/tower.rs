//! Real quadratic towers Q ⊂ Q(√d₁) ⊂ Q(√d₁)(√d₂) ⊂ …, with exact sign.
//!
//! A [`Tower`] is a chain of levels; level k adjoins r_k = √d_k where d_k > 0
//! lies in level k−1 and is not a square there. An element [`Surd`] of level k
//! is `a + b·r_k` with `a, b` of lower levels and `b ≠ 0` (enforced by every
//! constructor), so each element has one representation and equality is
//! structural. The real embedding takes every r_k > 0; the sign is exact:
//!
//! sign(a + b√d) = sign(a) when sign(a) = sign(b) or b = 0, sign(b) when
//! a = 0, else sign(a)·sign(a² − b²d).
//!
//! Elements of one tower, at any of its levels, mix freely; mixing two
//! towers that do not share their chain is a programming error and panics.
//!
//! # Examples
//! ```
//! use redimu::algebra::{Tower, Surd, Ring, OrderedField};
//! let mut t = Tower::new();
//! let r5 = t.sqrt(&Surd::int(5)).unwrap();
//! // sin 72° = √((5+√5)/8)
//! let s72 = t.sqrt(&((Surd::int(5) + &r5) * &Surd::frac(1, 8))).unwrap();
//! assert_eq!(s72.square(), (Surd::int(5) + &r5) * &Surd::frac(1, 8));
//! assert_eq!(s72.signum(), 1);
//! assert_eq!(s72.to_string(), "sqrt(5/8 + 1/8*sqrt(5))");
//! ```

use super::error::{AlgebraError, Result};
use super::field::{Field, OrderedField, Ring, ToF64};
use super::rational::{fmt_rational, rational_sqrt, rational_to_f64};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};
use std::rc::Rc;

/// One level of a tower: the adjoined root √radicand over its parent.
#[derive(Debug)]
pub struct Level {
    depth: usize,
    radicand: Surd,
    parent: Option<Rc<Level>>,
}

impl Level {
    /// 1 for the first adjoined root.
    pub fn depth(&self) -> usize {
        self.depth
    }
    /// d with r = √d.
    pub fn radicand(&self) -> &Surd {
        &self.radicand
    }
}

/// The node of a non-rational element: a + b·√d over the level's parent.
#[derive(Debug)]
pub struct ExtNode {
    level: Rc<Level>,
    a: Surd,
    b: Surd,
}

/// An element of a real quadratic tower over Q.
#[derive(Clone, Debug)]
pub enum Surd {
    /// A rational, valid in every tower.
    Rat(BigRational),
    /// `a + b·√d` at a level, `b ≠ 0`.
    Ext(Rc<ExtNode>),
}

/// A tower under construction: where `sqrt` adjoins what it must.
#[derive(Clone, Debug, Default)]
pub struct Tower {
    top: Option<Rc<Level>>,
}

fn same_level(a: &Rc<Level>, b: &Rc<Level>) -> bool {
    if Rc::ptr_eq(a, b) {
        return true;
    }
    assert!(
        a.depth != b.depth,
        "elements of two different quadratic towers were mixed"
    );
    false
}

/// Two elements, not both rational, brought to the level L of the higher one
/// (r = √d the root of L): that one's node a + b·r, and the other as c + e·r
/// (c, e below L; e = 0 when it lies below L). Shared by `+` and `×`.
fn aligned<'a>(x: &'a Surd, y: &'a Surd) -> (&'a ExtNode, (Surd, Surd)) {
    let (hi, lo) = if x.depth() >= y.depth() {
        (x, y)
    } else {
        (y, x)
    };
    let Surd::Ext(n) = hi else {
        unreachable!("one of the two is not rational")
    };
    (n, lo.split_at(&n.level))
}

/// sign(a + b√d) for d > 0 from σa = sign a, σb = sign b and, called only
/// when σa = −σb ≠ 0, σN = sign(a² − b²d):
///
/// sign(a + b√d) = σa when σb = 0 or σa = σb; σb when σa = 0; else σa·σN,
///
/// since a + b√d = (a² − b²d)/(a − b√d) and sign(a − b√d) = σa then.
pub(crate) fn sign_with_root(sa: i32, sb: i32, norm_sign: impl FnOnce() -> i32) -> i32 {
    if sb == 0 || sa == sb {
        sa
    } else if sa == 0 {
        sb
    } else {
        sa * norm_sign()
    }
}

impl ExtNode {
    /// N(a + b√d) = (a + b√d)(a − b√d) = a² − b²d, one level down; nonzero
    /// for a nonzero element because d is not a square there.
    fn norm(&self) -> Surd {
        self.a.square() - &(self.b.square() * &self.level.radicand)
    }
}

impl Surd {
    /// The integer `n`.
    pub fn int(n: i64) -> Surd {
        Surd::Rat(BigRational::from_integer(BigInt::from(n)))
    }
    /// The rational `n/d`; panics only if `d == 0` (a literal in code).
    pub fn frac(n: i64, d: i64) -> Surd {
        assert!(d != 0, "Surd::frac with a zero denominator");
        Surd::Rat(BigRational::new(BigInt::from(n), BigInt::from(d)))
    }
    /// The level this element needs: 0 for a rational.
    pub fn depth(&self) -> usize {
        match self {
            Surd::Rat(_) => 0,
            Surd::Ext(n) => n.level.depth,
        }
    }
    /// The rational value, when the element is rational.
    pub fn as_rational(&self) -> Option<&BigRational> {
        match self {
            Surd::Rat(q) => Some(q),
            Surd::Ext(_) => None,
        }
    }

    fn mk(level: &Rc<Level>, a: Surd, b: Surd) -> Surd {
        if b.is_zero() {
            a
        } else {
            Surd::Ext(Rc::new(ExtNode {
                level: level.clone(),
                a,
                b,
            }))
        }
    }

    /// `(a, b)` with `self = a + b·√d` at `level` (b = 0 when self is lower).
    fn split_at(&self, level: &Rc<Level>) -> (Surd, Surd) {
        match self {
            Surd::Ext(n) if n.level.depth == level.depth => {
                assert!(
                    Rc::ptr_eq(&n.level, level),
                    "elements of two different quadratic towers were mixed"
                );
                (n.a.clone(), n.b.clone())
            }
            _ => (self.clone(), Surd::zero()),
        }
    }

    /// The conjugate a − b√d at the top level of this element.
    pub fn conjugate(&self) -> Surd {
        match self {
            Surd::Rat(_) => self.clone(),
            Surd::Ext(n) => Surd::mk(&n.level, n.a.clone(), -n.b.clone()),
        }
    }

    /// `(a, b, d)` with `self = a + b·√d` at its top level; `None` for a rational.
    pub fn top_parts(&self) -> Option<(Surd, Surd, Surd)> {
        match self {
            Surd::Rat(_) => None,
            Surd::Ext(n) => Some((n.a.clone(), n.b.clone(), n.level.radicand.clone())),
        }
    }

    /// r = √d of this element's top level (`None` for a rational).
    pub fn top_root(&self) -> Option<Surd> {
        match self {
            Surd::Rat(_) => None,
            Surd::Ext(n) => Some(Surd::mk(&n.level, Surd::zero(), Surd::one())),
        }
    }

    /// The conjugate under r_depth → −r_depth: the identity on lower levels.
    pub fn conjugate_at(&self, depth: usize) -> Surd {
        if self.depth() == depth {
            self.conjugate()
        } else {
            self.clone()
        }
    }

    /// The nonnegative square root of `self` inside the tower ending at `top`,
    /// when there is one.
    fn sqrt_in(&self, top: Option<&Rc<Level>>) -> Option<Surd> {
        if self.signum() < 0 {
            return None;
        }
        let Some(level) = top else {
            return rational_sqrt(self.as_rational()?).map(Surd::Rat);
        };
        if self.depth() > level.depth {
            return None;
        }
        let parent = level.parent.as_ref();
        let (a, b) = self.split_at(level);
        let r = Surd::mk(level, Surd::zero(), Surd::one());
        if b.is_zero() {
            if let Some(p) = a.sqrt_in(parent) {
                return Some(p);
            }
            let q = a.div(&level.radicand).ok()?.sqrt_in(parent)?;
            return Some(q * &r);
        }
        // (p + q r)² = a + b r  ⇔  p² + q² d = a, 2pq = b, so p² = (a ± √(a² − b²d))/2.
        let n = a.square() - &(b.square() * &level.radicand);
        let rn = n.sqrt_in(parent)?;
        let half = Surd::frac(1, 2);
        for t in [(a.clone() + &rn) * &half, (a.clone() - &rn) * &half] {
            if let Some(p) = t.sqrt_in(parent) {
                if p.is_zero() {
                    continue;
                }
                let q = b.div(&(p.clone() * &Surd::int(2))).ok()?;
                let root = p + &(q * &r);
                return Some(if root.signum() < 0 { -root } else { root });
            }
        }
        None
    }

    /// Writes the element as a sum of monomials `coef*sqrt(d1)*sqrt(d2)…`.
    fn monomials(&self, factor: &str, out: &mut Vec<(BigRational, String)>) {
        match self {
            Surd::Rat(q) => {
                if !q.is_zero() {
                    out.push((q.clone(), factor.to_string()));
                }
            }
            Surd::Ext(n) => {
                n.a.monomials(factor, out);
                let root = format!("sqrt({})", n.level.radicand);
                let f = if factor.is_empty() {
                    root
                } else {
                    format!("{root}*{factor}")
                };
                n.b.monomials(&f, out);
            }
        }
    }
}

impl PartialEq for Surd {
    fn eq(&self, other: &Surd) -> bool {
        match (self, other) {
            (Surd::Rat(p), Surd::Rat(q)) => p == q,
            (Surd::Ext(x), Surd::Ext(y)) => {
                same_level(&x.level, &y.level) && x.a == y.a && x.b == y.b
            }
            _ => false,
        }
    }
}

impl Eq for Surd {}

impl<'a> Add<&'a Surd> for Surd {
    type Output = Surd;
    fn add(self, o: &'a Surd) -> Surd {
        match (&self, o) {
            (_, Surd::Rat(q)) if q.is_zero() => self,
            (Surd::Rat(p), _) if p.is_zero() => o.clone(),
            (Surd::Rat(p), Surd::Rat(q)) => Surd::Rat(p + q),
            _ => {
                let (n, (ya, yb)) = aligned(&self, o);
                Surd::mk(&n.level, n.a.clone() + &ya, n.b.clone() + &yb)
            }
        }
    }
}

impl<'a> Sub<&'a Surd> for Surd {
    type Output = Surd;
    fn sub(self, o: &'a Surd) -> Surd {
        self + &(-o.clone())
    }
}

impl<'a> Mul<&'a Surd> for Surd {
    type Output = Surd;
    fn mul(self, o: &'a Surd) -> Surd {
        match (&self, o) {
            (Surd::Rat(p), _) if p.is_zero() => self,
            (_, Surd::Rat(q)) if q.is_zero() => Surd::zero(),
            (_, Surd::Rat(q)) if q.is_one() => self,
            (Surd::Rat(p), _) if p.is_one() => o.clone(),
            (Surd::Rat(p), Surd::Rat(q)) => Surd::Rat(p * q),
            _ => {
                let (n, (ya, yb)) = aligned(&self, o);
                if yb.is_zero() {
                    return Surd::mk(&n.level, n.a.clone() * &ya, n.b.clone() * &ya);
                }
                // (a + b r)(c + e r) = (ac + be·d) + (ae + bc) r
                let a = n.a.clone() * &ya + &(n.b.clone() * &yb * &n.level.radicand);
                let b = n.a.clone() * &yb + &(n.b.clone() * &ya);
                Surd::mk(&n.level, a, b)
            }
        }
    }
}

impl Neg for Surd {
    type Output = Surd;
    fn neg(self) -> Surd {
        match self {
            Surd::Rat(q) => Surd::Rat(-q),
            Surd::Ext(n) => Surd::mk(&n.level, -n.a.clone(), -n.b.clone()),
        }
    }
}

impl Ring for Surd {
    fn zero() -> Surd {
        Surd::Rat(BigRational::zero())
    }
    fn one() -> Surd {
        Surd::Rat(BigRational::one())
    }
    fn is_zero(&self) -> bool {
        matches!(self, Surd::Rat(q) if q.is_zero())
    }
    fn from_int(n: i64) -> Surd {
        Surd::int(n)
    }
    fn from_rational(q: &BigRational) -> Surd {
        Surd::Rat(q.clone())
    }
}

impl Field for Surd {
    /// (a + b r)⁻¹ = (a − b r)/(a² − b² d); the denominator is nonzero
    /// because d is not a square one level down.
    fn inv(&self) -> Result<Surd> {
        match self {
            Surd::Rat(q) if q.is_zero() => Err(AlgebraError::DivisionByZero {
                what: "a quadratic tower",
            }),
            Surd::Rat(q) => Ok(Surd::Rat(q.recip())),
            Surd::Ext(n) => {
                let k = n.norm().inv()?;
                Ok(Surd::mk(&n.level, n.a.clone() * &k, -(n.b.clone() * &k)))
            }
        }
    }

    /// Where every coefficient is rational: [`super::Q`]'s primitive integer
    /// pseudo-remainder (a positive multiple of the remainder); else none.
    fn chain_rem(a: &[Surd], b: &[Surd]) -> Option<Vec<Surd>> {
        let q = |p: &[Surd]| -> Option<Vec<super::Q>> {
            p.iter()
                .map(|x| match x {
                    Surd::Rat(r) => Some(super::Q(r.clone())),
                    Surd::Ext(_) => None,
                })
                .collect()
        };
        let r = super::Q::chain_rem(&q(a)?, &q(b)?)?;
        Some(r.into_iter().map(|x| Surd::Rat(x.0)).collect())
    }
}

impl ToF64 for Surd {
    /// Without cancellation: when a and b differ in sign,
    /// a + b√d = (a² − b²d)/(a − b√d), whose denominator adds like signs.
    fn to_f64(&self) -> f64 {
        match self {
            Surd::Rat(q) => rational_to_f64(q),
            Surd::Ext(n) => {
                let (fa, fb) = (n.a.to_f64(), n.b.to_f64());
                let root = n.level.radicand.to_f64().sqrt();
                if n.a.signum() * n.b.signum() >= 0 {
                    fa + fb * root
                } else {
                    n.norm().to_f64() / (fa - fb * root)
                }
            }
        }
    }
    /// e₀ = ε for a rational; e_k = 3·e_{k−1} + 4ε one level up (a bound
    /// that covers both branches of [`Self::to_f64`]).
    fn f64_rel_error_bound(&self) -> f64 {
        let mut e = f64::EPSILON;
        for _ in 0..self.depth() {
            e = 3.0 * e + 4.0 * f64::EPSILON;
        }
        e
    }
}

impl OrderedField for Surd {
    fn signum(&self) -> i32 {
        match self {
            Surd::Rat(q) => {
                if q.is_zero() {
                    0
                } else if q.is_negative() {
                    -1
                } else {
                    1
                }
            }
            Surd::Ext(n) => sign_with_root(n.a.signum(), n.b.signum(), || n.norm().signum()),
        }
    }
    /// |a| + |b|·⌈√⌈|d|⌉⌉, recursively.
    fn abs_upper_bound(&self) -> BigRational {
        match self {
            Surd::Rat(q) => q.abs(),
            Surd::Ext(n) => {
                let d = n.level.radicand.abs_upper_bound().ceil().to_integer();
                let mut r = d.sqrt();
                if &r * &r < d {
                    r += 1;
                }
                n.a.abs_upper_bound() + n.b.abs_upper_bound() * BigRational::from_integer(r)
            }
        }
    }
}

impl fmt::Display for Surd {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let mut terms = Vec::new();
        self.monomials("", &mut terms);
        if terms.is_empty() {
            return write!(f, "0");
        }
        for (i, (coef, factor)) in terms.iter().enumerate() {
            let mag = coef.abs();
            if i == 0 {
                if coef.is_negative() {
                    write!(f, "-")?;
                }
            } else if coef.is_negative() {
                write!(f, " - ")?;
            } else {
                write!(f, " + ")?;
            }
            if factor.is_empty() {
                fmt_rational(&mag, f)?;
            } else if mag.is_one() {
                write!(f, "{factor}")?;
            } else {
                fmt_rational(&mag, f)?;
                write!(f, "*{factor}")?;
            }
        }
        Ok(())
    }
}

impl Tower {
    /// Q itself.
    pub fn new() -> Tower {
        Tower { top: None }
    }
    /// How many roots have been adjoined.
    pub fn depth(&self) -> usize {
        self.top.as_ref().map_or(0, |l| l.depth)
    }
    /// The radicands d₁, d₂, … from the bottom up.
    pub fn radicands(&self) -> Vec<Surd> {
        let mut out = Vec::new();
        let mut l = self.top.clone();
        while let Some(level) = l {
            out.push(level.radicand.clone());
            l = level.parent.clone();
        }
        out.reverse();
        out
    }

    /// The adjoined roots r₁, r₂, … from the bottom up (r_k = √d_k > 0).
    pub fn roots(&self) -> Vec<Surd> {
        let mut out = Vec::new();
        let mut l = self.top.clone();
        while let Some(level) = l {
            out.push(Surd::mk(&level, Surd::zero(), Surd::one()));
            l = level.parent.clone();
        }
        out.reverse();
        out
    }

    /// Adjoins √d as a new level. Refused, with an error that says why, when
    /// d ≤ 0 or when d is already a square in the tower.
    ///
    /// ```
    /// use redimu::algebra::{Tower, Surd};
    /// let mut t = Tower::new();
    /// let r2 = t.adjoin(&Surd::int(2)).unwrap();
    /// // 3 + 2√2 = (1 + √2)²
    /// let err = t.adjoin(&(Surd::int(3) + &(Surd::int(2) * &r2))).unwrap_err();
    /// assert!(err.to_string().contains("1 + sqrt(2)"));
    /// ```
    pub fn adjoin(&mut self, d: &Surd) -> Result<Surd> {
        if d.depth() > self.depth() {
            return Err(AlgebraError::Domain {
                message: format!("the radicand {d} is not in this tower"),
            });
        }
        if d.signum() <= 0 {
            return Err(AlgebraError::NonPositiveRadicand {
                radicand: d.to_string(),
            });
        }
        if let Some(root) = d.sqrt_in(self.top.as_ref()) {
            return Err(AlgebraError::AlreadySquare {
                radicand: d.to_string(),
                root: root.to_string(),
            });
        }
        Ok(self.push_level(d))
    }

    /// Adjoins √d for a d > 0 of this tower that the caller has found is not a square
    /// in it (the search of [`Surd::sqrt_in`] is not repeated).
    fn push_level(&mut self, d: &Surd) -> Surd {
        let level = Rc::new(Level {
            depth: self.depth() + 1,
            radicand: d.clone(),
            parent: self.top.clone(),
        });
        let r = Surd::mk(&level, Surd::zero(), Surd::one());
        self.top = Some(level);
        r
    }

    /// √d ≥ 0: found in the tower when d is a square there, else adjoined.
    /// An error when d < 0.
    pub fn sqrt(&mut self, d: &Surd) -> Result<Surd> {
        if d.signum() < 0 {
            return Err(AlgebraError::NonPositiveRadicand {
                radicand: d.to_string(),
            });
        }
        if d.depth() > self.depth() {
            // Refused by `adjoin`, with its message.
            return self.adjoin(d);
        }
        // One search: a d ≥ 0 that is not a square is > 0 and adjoined as it is.
        match d.sqrt_in(self.top.as_ref()) {
            Some(r) => Ok(r),
            None => Ok(self.push_level(d)),
        }
    }

    /// √d ≥ 0 when d is a square in the tower as it stands.
    pub fn sqrt_exact(&self, d: &Surd) -> Option<Surd> {
        if d.depth() > self.depth() {
            return None;
        }
        d.sqrt_in(self.top.as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::budget::{sqrt_ops, WorkMeter, SQRT_OPS_PER_UNIT};

    #[test]
    fn tower_sqrt_finds_a_square_and_adjoins_a_non_square_once() {
        let mut t = Tower::new();
        let r2 = t.sqrt(&Surd::int(2)).unwrap();
        // 3 + 2√2 = (1 + √2)²: found, the tower unchanged.
        let sq = Surd::int(3) + &(Surd::int(2) * &r2);
        assert_eq!(t.sqrt(&sq).unwrap(), Surd::int(1) + &r2);
        assert_eq!(t.depth(), 1);
        // 1 + √2 is not a square in Q(√2): one new level, whose square is it.
        let d = Surd::int(1) + &r2;
        let r = t.sqrt(&d).unwrap();
        assert_eq!(t.depth(), 2);
        assert_eq!(r.clone() * &r, d);
        assert_eq!(t.radicands()[1], d);
        // Below zero, or from outside the tower: refused.
        assert!(t.sqrt(&Surd::int(-1)).is_err());
        let mut other = Tower::new();
        let r3 = other.adjoin(&Surd::int(3)).unwrap();
        let r3b = other.adjoin(&Surd::int(5)).unwrap() * &r3;
        let mut small = Tower::new();
        assert!(small.sqrt(&(Surd::int(7) + &r3b)).is_err());
        assert_eq!(small.depth(), 0);
    }

    #[test]
    fn tower_sqrt_charge_is_six_to_the_depth_by_words() {
        // Depth 0, one word each: 1; depth 4 of 64-bit d, radicands of 128 bits: 6⁴·2·3.
        assert_eq!(sqrt_ops(0, 0, 0), 1.0);
        assert_eq!(sqrt_ops(4, 64, 128), 1296.0 * 2.0 * 3.0);
        // Each level multiplies it by 6.
        assert_eq!(sqrt_ops(5, 64, 128), 6.0 * sqrt_ops(4, 64, 128));
        // √(1 + √p) over four levels is charged and taken; over eight it alone is past
        // the set budget (6⁸·(1 + 1/64)·(1 + 5/64)/100 > 10000 units), refused before
        // it runs, with the step named.
        let mut t = Tower::new();
        let mut m = WorkMeter::default();
        for (k, p) in [2, 3, 5, 7, 11, 13, 17, 19].into_iter().enumerate() {
            let d = Surd::int(1) + &t.adjoin(&Surd::int(p)).unwrap();
            let charged = m.check_tower_sqrt(&d, &t, || "the root".into());
            if k < 3 {
                assert!(charged.is_ok(), "{charged:?}");
            }
            if k == 7 {
                let e = charged.unwrap_err();
                assert!(
                    e.starts_with("the root:") && e.contains("work budget"),
                    "{e}"
                );
            }
        }
        assert!(sqrt_ops(8, 1, 5) / SQRT_OPS_PER_UNIT > 10_000.0);
    }
}
