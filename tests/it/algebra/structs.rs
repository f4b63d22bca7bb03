//! The structures under test: an invariant check for each (in the spirit of
//! malachite's `is_valid()`), and element generators that read a recipe.

use super::gen::{ensure, Draws, PropResult};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed};
use redimu::algebra::{AlphaOver, Field, Poly, RatFunc, Ring, Surd, Tower, UVar, Q};

/// The canonical-form invariant of a value, checked after every operation.
pub trait Valid {
    fn valid(&self) -> PropResult;
}

fn rational_valid(q: &BigRational) -> PropResult {
    ensure(q.denom().is_positive(), || format!("{q}: denominator ≤ 0"))?;
    ensure(q.numer().gcd(q.denom()).is_one(), || {
        format!("{q}: not in lowest terms")
    })
}

impl Valid for Q {
    fn valid(&self) -> PropResult {
        rational_valid(&self.0)
    }
}

impl Valid for Surd {
    /// Rational: lowest terms. `a + b·r_k`: b ≠ 0 (x differs from its
    /// conjugate), and a = (x + x̄)/2 and b²d = ((x − x̄)/2)² lie strictly
    /// lower and are valid themselves.
    fn valid(&self) -> PropResult {
        match self {
            Surd::Rat(q) => rational_valid(q),
            Surd::Ext(_) => {
                let k = self.depth();
                let conj = self.conjugate();
                ensure(conj != *self, || format!("{self}: b = 0 at level {k}"))?;
                let half = Surd::frac(1, 2);
                let a = (self.clone() + &conj) * &half;
                let b2d = ((self.clone() - &conj) * &half).square();
                for part in [&a, &b2d] {
                    ensure(part.depth() < k, || {
                        format!("{self}: a part {part} is not below level {k}")
                    })?;
                    part.valid()?;
                }
                Ok(())
            }
        }
    }
}

impl<F: Ring + Valid> Valid for Poly<F> {
    fn valid(&self) -> PropResult {
        if let Some(l) = self.lead() {
            ensure(!l.is_zero(), || format!("{self}: a trailing zero"))?;
        }
        self.coeffs().iter().try_for_each(|c| c.valid())
    }
}

impl<F: Field + Valid> Valid for RatFunc<F> {
    fn valid(&self) -> PropResult {
        self.numer().valid()?;
        self.denom().valid()?;
        let d = self.denom();
        ensure(d.lead().is_some_and(|l| l.is_one()), || {
            format!("{self}: the denominator is not monic")
        })?;
        if self.numer().is_zero() {
            return ensure(d.is_one(), || format!("{self}: zero with denominator ≠ 1"));
        }
        ensure(self.numer().gcd(d).is_one(), || {
            format!("{self}: not in lowest terms")
        })
    }
}

impl<C: UVar + Valid> Valid for AlphaOver<C> {
    fn valid(&self) -> PropResult {
        self.parts().iter().try_for_each(|c| c.valid())
    }
}

// ---- generators ----

/// A small rational.
pub fn gen_q(d: &mut Draws) -> Q {
    Q(d.rational(12, 8))
}

/// Q(√2, √3): the tower and its basis 1, √2, √3, √6.
pub fn tower_2_3() -> (Tower, Vec<Surd>) {
    let mut t = Tower::new();
    let r2 = t.sqrt(&Surd::int(2)).unwrap();
    let r3 = t.sqrt(&Surd::int(3)).unwrap();
    let r6 = r2.clone() * &r3;
    (t, vec![Surd::one(), r2, r3, r6])
}

/// Q(√5, sin 72°) with sin 72° = √((5+√5)/8): the tower and its basis
/// 1, √5, sin 72°, √5·sin 72°.
pub fn tower_5_s72() -> (Tower, Vec<Surd>) {
    let mut t = Tower::new();
    let r5 = t.sqrt(&Surd::int(5)).unwrap();
    let s72 = t.sqrt(&((Surd::int(5) + &r5) * &Surd::frac(1, 8))).unwrap();
    let b3 = r5.clone() * &s72;
    (t, vec![Surd::one(), r5, s72, b3])
}

/// Σ qᵢ·basisᵢ with sparse small rationals qᵢ.
pub fn gen_surd(d: &mut Draws, basis: &[Surd]) -> Surd {
    let mut acc = Surd::zero();
    for b in basis {
        let q = d.sparse_rational(9, 6);
        acc = acc + &(Surd::Rat(q) * b);
    }
    acc
}

/// A polynomial of degree < `max_len` with coefficients from `coef`.
pub fn gen_poly<F: Ring>(d: &mut Draws, max_len: u64, coef: &impl Fn(&mut Draws) -> F) -> Poly<F> {
    let n = d.below(max_len + 1);
    Poly::new((0..n).map(|_| coef(d)).collect())
}

/// A rational function with numerator and denominator of degree < `max_len`.
pub fn gen_ratfunc<F: Field>(
    d: &mut Draws,
    max_len: u64,
    coef: &impl Fn(&mut Draws) -> F,
) -> RatFunc<F> {
    let n = gen_poly(d, max_len, coef);
    let mut den = gen_poly(d, max_len, coef);
    if den.is_zero() {
        den = Poly::one();
    }
    RatFunc::new(n, den).expect("nonzero denominator")
}

/// An α-ring element with each of its four parts from `part` (zero a third of the time).
pub fn gen_alpha<C: UVar>(d: &mut Draws, part: &impl Fn(&mut Draws) -> C) -> AlphaOver<C> {
    let p = |d: &mut Draws| {
        if d.below(3) == 0 {
            C::zero()
        } else {
            part(d)
        }
    };
    let a0 = p(d);
    let a1 = p(d);
    let a2 = p(d);
    let a3 = p(d);
    AlphaOver::new(a0, a1, a2, a3)
}

/// An integer as a BigRational.
pub fn bq(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}
