//! Q: arbitrary-precision rationals, and f64 as an inexact ring.
//!
//! [`Q`] wraps `num_rational::BigRational`, whose constructor always reduces,
//! so equality is structural. Unlike `BigRational::recip`, [`Field::inv`]
//! reports a zero instead of panicking.

use super::error::{AlgebraError, Result};
use super::field::{Field, OrderedField, Ring, ToF64};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// An exact rational number.
///
/// # Examples
/// ```
/// use redimu::algebra::{Q, Field};
/// let x = Q::frac(2, 3);
/// assert_eq!((x.clone() * &x.inv().unwrap()).to_string(), "1");
/// assert_eq!(Q::frac(6, -4).to_string(), "-3/2");
/// ```
#[derive(Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Debug)]
pub struct Q(pub BigRational);

impl Q {
    /// `n/d` in lowest terms; panics only if `d == 0` (a literal in code).
    pub fn frac(n: i64, d: i64) -> Q {
        assert!(d != 0, "Q::frac with a zero denominator");
        Q(BigRational::new(BigInt::from(n), BigInt::from(d)))
    }
    /// The integer `n`.
    pub fn int(n: i64) -> Q {
        Q(BigRational::from_integer(BigInt::from(n)))
    }
    /// The numerator (sign carried here).
    pub fn numer(&self) -> &BigInt {
        self.0.numer()
    }
    /// The positive denominator.
    pub fn denom(&self) -> &BigInt {
        self.0.denom()
    }
    /// The exact square root when `self` is the square of a rational ≥ 0.
    pub fn sqrt_exact(&self) -> Option<Q> {
        rational_sqrt(&self.0).map(Q)
    }
}

/// The nonnegative rational square root of `q`, if it has one.
pub fn rational_sqrt(q: &BigRational) -> Option<BigRational> {
    if q.is_negative() {
        return None;
    }
    let n = q.numer().sqrt();
    let d = q.denom().sqrt();
    if &(&n * &n) == q.numer() && &(&d * &d) == q.denom() {
        Some(BigRational::new(n, d))
    } else {
        None
    }
}

/// Prints a rational in the expression syntax: `p` or `p/q`.
pub fn fmt_rational(q: &BigRational, f: &mut fmt::Formatter<'_>) -> fmt::Result {
    if q.denom().is_one() {
        write!(f, "{}", q.numer())
    } else {
        write!(f, "{}/{}", q.numer(), q.denom())
    }
}

/// A rational `≥ |q|`: `|q|` itself.
pub fn rational_abs(q: &BigRational) -> BigRational {
    q.abs()
}

/// Σ qᵢuⁱ at a rational u = n/d, with integers only (no gcd on the way, one at the end):
/// with L the lcm of the denominators of the qᵢ and âᵢ = L·qᵢ, Horner's steps
/// acc ← acc·n + âᵢ·d^(k−i) give acc = d^k·L·Σ qᵢuⁱ for k the degree, so the value is
/// acc/(L·d^k).
///
/// ```
/// use num_rational::BigRational;
/// use redimu::algebra::rational::horner_at_rational;
/// let q = |a: i64, b: i64| BigRational::new(a.into(), b.into());
/// // 1/3 + u/2 + u² at u = 2/7: 1/3 + 1/7 + 4/49 = 82/147
/// let c = [q(1, 3), q(1, 2), q(1, 1)];
/// assert_eq!(horner_at_rational(&c.iter().collect::<Vec<_>>(), &q(2, 7)), q(82, 147));
/// ```
pub fn horner_at_rational(q: &[&BigRational], u: &BigRational) -> BigRational {
    use num_integer::Integer;
    if q.is_empty() {
        return BigRational::zero();
    }
    let l = q.iter().fold(BigInt::one(), |l, x| l.lcm(x.denom()));
    let (n, d) = (u.numer(), u.denom());
    let mut acc = BigInt::zero();
    let mut dp = BigInt::one();
    for x in q.iter().rev() {
        let a = (*x * BigRational::from_integer(l.clone())).to_integer();
        acc = acc * n + a * &dp;
        dp *= d;
    }
    // dp = d^(k+1) now; the value is acc/(L·d^k).
    BigRational::new(acc, l * (dp / d))
}

/// p(u)/q(u) for polynomials over Q at a rational u, by [`horner_at_rational`]; an error
/// at a zero of q.
pub fn ratfunc_at_rational(
    p: &super::Poly<Q>,
    q: &super::Poly<Q>,
    u: &BigRational,
) -> Result<BigRational> {
    let at = |f: &super::Poly<Q>| {
        horner_at_rational(&f.coeffs().iter().map(|c| &c.0).collect::<Vec<_>>(), u)
    };
    let den = at(q);
    if den.is_zero() {
        return Err(AlgebraError::DivisionByZero {
            what: "a rational function at a zero of its denominator",
        });
    }
    Ok(at(p) / den)
}

/// f64 of a rational (num-rational rounds the quotient of the two big integers).
pub fn rational_to_f64(q: &BigRational) -> f64 {
    q.to_f64().unwrap_or(if q.is_negative() {
        f64::NEG_INFINITY
    } else {
        f64::INFINITY
    })
}

impl fmt::Display for Q {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt_rational(&self.0, f)
    }
}

impl<'a> Add<&'a Q> for Q {
    type Output = Q;
    fn add(self, o: &'a Q) -> Q {
        Q(self.0 + &o.0)
    }
}
impl<'a> Sub<&'a Q> for Q {
    type Output = Q;
    fn sub(self, o: &'a Q) -> Q {
        Q(self.0 - &o.0)
    }
}
impl<'a> Mul<&'a Q> for Q {
    type Output = Q;
    fn mul(self, o: &'a Q) -> Q {
        Q(self.0 * &o.0)
    }
}
impl Neg for Q {
    type Output = Q;
    fn neg(self) -> Q {
        Q(-self.0)
    }
}

impl Ring for Q {
    fn zero() -> Q {
        Q(BigRational::zero())
    }
    fn one() -> Q {
        Q(BigRational::one())
    }
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
    fn from_int(n: i64) -> Q {
        Q::int(n)
    }
    fn from_rational(q: &BigRational) -> Q {
        Q(q.clone())
    }
}

impl Field for Q {
    fn inv(&self) -> Result<Q> {
        if self.0.is_zero() {
            Err(AlgebraError::DivisionByZero { what: "Q" })
        } else {
            Ok(Q(self.0.recip()))
        }
    }

    /// With A = L·a and B = M·b integer (L, M > 0 the lcms of the denominators)
    /// and l = |lc B|: each step r ← l·r − sign(lc B)·t·x^(k−deg B)·B removes the
    /// leading term t·x^k, so the end is l^j·L·rem(a, b) for some j ≥ 0; divided by
    /// the (positive) gcd of its coefficients.
    fn chain_rem(a: &[Q], b: &[Q]) -> Option<Vec<Q>> {
        let (mut r, b) = (integer_multiple(a), integer_multiple(b));
        let db = b.len().checked_sub(1)?;
        let l = b[db].abs();
        let neg = b[db].is_negative();
        while r.len() > db {
            let t = r.pop().unwrap_or_default();
            if t.is_zero() {
                continue;
            }
            let t = if neg { -t } else { t };
            let k = r.len() - db;
            for x in r.iter_mut() {
                *x *= &l;
            }
            for (j, bj) in b[..db].iter().enumerate() {
                r[k + j] -= &t * bj;
            }
        }
        while r.last().is_some_and(Zero::is_zero) {
            r.pop();
        }
        let g = r
            .iter()
            .fold(BigInt::zero(), |g, x| num_integer::Integer::gcd(&g, x));
        Some(
            r.into_iter()
                .map(|x| {
                    Q(BigRational::from_integer(if g.is_one() {
                        x
                    } else {
                        x / &g
                    }))
                })
                .collect(),
        )
    }
}

/// L·p for L > 0 the lcm of the denominators of `p`: integers.
fn integer_multiple(p: &[Q]) -> Vec<BigInt> {
    let mut l = BigInt::one();
    for c in p {
        if !c.0.denom().is_one() {
            l = num_integer::Integer::lcm(&l, c.0.denom());
        }
    }
    p.iter()
        .map(|c| {
            if l.is_one() {
                c.0.numer().clone()
            } else {
                c.0.numer() * (&l / c.0.denom())
            }
        })
        .collect()
}

impl ToF64 for Q {
    fn to_f64(&self) -> f64 {
        rational_to_f64(&self.0)
    }
    fn f64_rel_error_bound(&self) -> f64 {
        f64::EPSILON
    }
}

impl OrderedField for Q {
    fn signum(&self) -> i32 {
        if self.0.is_zero() {
            0
        } else if self.0.is_negative() {
            -1
        } else {
            1
        }
    }
    fn abs_upper_bound(&self) -> BigRational {
        self.0.abs()
    }
    /// With x = n/d (d > 0) and L the lcm of the coefficient denominators,
    /// sign p(x) = sign Σ (L·cₖ)·nᵏ·d^(deg−k): big integers only, no gcd.
    fn sign_of_poly_at(coeffs: &[Q], x: &BigRational) -> i32 {
        let Some(top) = coeffs.len().checked_sub(1) else {
            return 0;
        };
        let mut l = BigInt::one();
        for c in coeffs {
            if !c.denom().is_one() {
                l = num_integer::Integer::lcm(&l, c.denom());
            }
        }
        let int = |c: &Q| -> BigInt {
            if l.is_one() {
                c.numer().clone()
            } else {
                c.numer() * (&l / c.denom())
            }
        };
        let (n, d) = (x.numer(), x.denom());
        let mut acc = int(&coeffs[top]);
        let mut dp = BigInt::one();
        for c in coeffs[..top].iter().rev() {
            dp *= d;
            acc *= n;
            if !c.is_zero() {
                acc += int(c) * &dp;
            }
        }
        match acc.sign() {
            num_bigint::Sign::Minus => -1,
            num_bigint::Sign::NoSign => 0,
            num_bigint::Sign::Plus => 1,
        }
    }
}

/// f64 is an inexact ring: it serves the float analysis of arrays given in
/// plain numbers, through the same generic code as the exact fields.
impl Ring for f64 {
    fn zero() -> f64 {
        0.0
    }
    fn one() -> f64 {
        1.0
    }
    fn is_zero(&self) -> bool {
        *self == 0.0
    }
    fn from_int(n: i64) -> f64 {
        n as f64
    }
    fn from_rational(q: &BigRational) -> f64 {
        rational_to_f64(q)
    }
}

impl Field for f64 {
    fn inv(&self) -> Result<f64> {
        if *self == 0.0 {
            Err(AlgebraError::DivisionByZero { what: "f64" })
        } else {
            Ok(1.0 / self)
        }
    }
}

impl ToF64 for f64 {
    fn to_f64(&self) -> f64 {
        *self
    }
    fn f64_rel_error_bound(&self) -> f64 {
        0.0
    }
}
