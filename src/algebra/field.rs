//! The algebraic traits every exact algorithm is generic over.
//!
//! * [`Ring`]: a commutative ring with 1 that contains the integers and the
//!   rationals (every ring here is a Q-algebra, or f64).
//! * [`Field`]: a ring with a division that reports zero divisors as errors.
//! * [`ToF64`]: conversion to a float with a stated relative error bound.
//! * [`OrderedField`]: a real field with an *exact* sign.

use super::error::Result;
use num_rational::BigRational;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A commutative ring with identity that contains Q (or approximates it, for f64).
///
/// Arithmetic is through the std operators with a borrowed right-hand side,
/// `a.clone() + &b`, so generic code never consumes what it reads.
/// `Display` prints the expression syntax of the command-line contract.
pub trait Ring:
    Clone
    + PartialEq
    + fmt::Debug
    + fmt::Display
    + for<'a> Add<&'a Self, Output = Self>
    + for<'a> Sub<&'a Self, Output = Self>
    + for<'a> Mul<&'a Self, Output = Self>
    + Neg<Output = Self>
{
    /// The additive identity.
    fn zero() -> Self;
    /// The multiplicative identity.
    fn one() -> Self;
    /// Exact zero test.
    fn is_zero(&self) -> bool;
    /// The image of an integer.
    fn from_int(n: i64) -> Self;
    /// The image of a rational.
    fn from_rational(q: &BigRational) -> Self;

    /// Exact one test.
    fn is_one(&self) -> bool {
        *self == Self::one()
    }

    /// `self^e` by repeated squaring; `x^0 = 1`.
    fn pow(&self, mut e: u32) -> Self {
        let mut base = self.clone();
        let mut acc = Self::one();
        while e > 0 {
            if e & 1 == 1 {
                acc = acc * &base;
            }
            e >>= 1;
            if e > 0 {
                base = base.clone() * &base;
            }
        }
        acc
    }

    /// `self²`.
    fn square(&self) -> Self {
        self.clone() * self
    }
}

/// A field: every nonzero element has an inverse. Division by zero is an
/// error ([`super::AlgebraError::DivisionByZero`]), never a panic.
pub trait Field: Ring {
    /// `1/self`, or an error when `self` is zero.
    fn inv(&self) -> Result<Self>;

    /// `self/other`, or an error when `other` is zero.
    fn div(&self, other: &Self) -> Result<Self> {
        Ok(self.clone() * &other.inv()?)
    }

    /// c·rem(a, b) for some c > 0 of the field, for polynomials a, b (coefficients
    /// lowest degree first, b nonzero), when the field has one cheaper than the
    /// remainder itself: what the Euclidean chain of a gcd and a Sturm chain need,
    /// since both keep a step's roots and signs under a positive factor. `None` (the
    /// default): use the remainder. [`super::Q`] gives a primitive integer
    /// pseudo-remainder, which no fraction of the chain has to reduce.
    fn chain_rem(_a: &[Self], _b: &[Self]) -> Option<Vec<Self>> {
        None
    }
}

/// Conversion to the nearest float, with a bound on the relative error.
pub trait ToF64 {
    /// The value as an f64.
    fn to_f64(&self) -> f64;
    /// A bound `b` with `|to_f64(x) − x| ≤ b·|x|`.
    fn f64_rel_error_bound(&self) -> f64;
}

/// A subfield of R with an exact sign: Q and its real quadratic towers.
pub trait OrderedField: Field + ToF64 {
    /// The exact sign: −1, 0 or 1.
    fn signum(&self) -> i32;
    /// A rational `B ≥ |self|`, cheap and not necessarily tight.
    fn abs_upper_bound(&self) -> BigRational;

    /// Exact comparison.
    fn cmp_exact(&self, other: &Self) -> std::cmp::Ordering {
        (self.clone() - other).signum().cmp(&0)
    }
    /// The exact sign of `Σ coeffs[k]·x^k` at a rational `x` (Horner's rule
    /// in the field by default; [`super::Q`] overrides it with integer
    /// arithmetic, which avoids a gcd per step).
    fn sign_of_poly_at(coeffs: &[Self], x: &BigRational) -> i32 {
        let xf = Self::from_rational(x);
        let mut acc = Self::zero();
        for a in coeffs.iter().rev() {
            acc = acc * &xf + a;
        }
        acc.signum()
    }
    /// `|self|`.
    fn abs(&self) -> Self {
        if self.signum() < 0 {
            -self.clone()
        } else {
            self.clone()
        }
    }
}
