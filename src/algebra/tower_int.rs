//! Fraction-free arithmetic in a real quadratic tower, for sweeps that do the
//! same few products many times (the exact sweep of a fixed array).
//!
//! A [`Surd`] reduces every rational coordinate by a gcd after each operation.
//! Here an element of the tower Q(r₁)…(r_D) (r_k = √d_k) is held as its 2^D
//! **integer** coordinates on the basis
//!
//! β_e = ∏_{k ∈ e} β_k,  β_k = λ_k·r_k,
//!
//! with λ_k the least positive integer that makes the coordinates of
//! β_k² = λ_k²·d_k on the basis of the levels below integers. The integral
//! elements so written are closed under +, − and ×:
//!
//! (a + b·β_k)(c + e·β_k) = (ac + be·β_k²) + (ae + bc)·β_k
//!
//! with a, b, c, e one level down, so a product never divides and no gcd is
//! ever taken. A caller scales its rational inputs by one common denominator
//! ([`IntBasis::common_denominator`]) and divides once at the end
//! ([`IntBasis::to_surd`]).
//!
//! Coordinates are indexed by the bit mask e of the levels in the monomial
//! (bit k − 1 for β_k): the first half of a vector of level k is a, the
//! second b, of a + b·β_k.
//!
//! # Examples
//! ```
//! use redimu::algebra::{tower_int::IntBasis, Surd, Tower, Ring};
//! let mut t = Tower::new();
//! let r5 = t.sqrt(&Surd::int(5)).unwrap();
//! let basis = IntBasis::new(&t).unwrap();
//! // x = 1/2 + √5/3: coordinates (1/2, 1/3) on (1, √5); over 6: (3, 2).
//! let x = Surd::frac(1, 2) + &(Surd::frac(1, 3) * &r5);
//! let q = basis.coords(&x).unwrap();
//! let den = basis.common_denominator([&q]);
//! let xi = basis.scale(&q, &den);
//! assert_eq!(xi, vec![3.into(), 2.into()]);
//! // x² = 1/4 + 5/9 + √5/3, here as (6x)² over 36.
//! let sq = basis.mul(&xi, &xi);
//! assert_eq!(basis.to_surd(&sq, &(&den * &den)), x.square());
//! ```

use super::field::Ring;
use super::tower::{Surd, Tower};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// Integer coordinates of one tower element (length 2^depth).
pub type IntElem = Vec<BigInt>;

/// The scaled power basis of a tower and its multiplication table.
#[derive(Clone, Debug)]
pub struct IntBasis {
    depth: usize,
    /// r_k from the bottom up (as [`Surd`]s of the tower).
    roots: Vec<Surd>,
    /// λ_k.
    lambda: Vec<BigInt>,
    /// β_k² = λ_k² d_k: integer coordinates on the basis of level k − 1.
    squares: Vec<IntElem>,
    /// β_e for every mask e, as [`Surd`]s (for the way back).
    monomials: Vec<Surd>,
}

impl IntBasis {
    /// The basis of `tower`; `None` past 2^16 coordinates (never for the
    /// budget's towers, depth ≤ 4).
    pub fn new(tower: &Tower) -> Option<IntBasis> {
        let roots = tower.roots();
        let depth = roots.len();
        if depth > 16 {
            return None;
        }
        let mut basis = IntBasis {
            depth: 0,
            roots: Vec::new(),
            lambda: Vec::new(),
            squares: Vec::new(),
            monomials: vec![Surd::one()],
        };
        for r in roots {
            let d = r.square();
            let q = basis.coords_at(&d, basis.depth)?;
            let lambda = q.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
            let l2 = BigRational::from_integer(&lambda * &lambda);
            let square = q.iter().map(|c| (c * &l2).to_integer()).collect();
            let beta = Surd::Rat(BigRational::from_integer(lambda.clone())) * &r;
            let upper: Vec<Surd> = basis.monomials.iter().map(|m| m.clone() * &beta).collect();
            basis.monomials.extend(upper);
            basis.lambda.push(lambda);
            basis.squares.push(square);
            basis.roots.push(r);
            basis.depth += 1;
        }
        Some(basis)
    }

    /// The number of coordinates, 2^depth.
    pub fn len(&self) -> usize {
        1 << self.depth
    }

    /// Always false: Q itself has one coordinate.
    pub fn is_empty(&self) -> bool {
        false
    }

    /// The rational coordinates of `x` on the basis β_e; `None` when `x`
    /// does not lie in this tower.
    pub fn coords(&self, x: &Surd) -> Option<Vec<BigRational>> {
        self.coords_at(x, self.depth)
    }

    fn coords_at(&self, x: &Surd, k: usize) -> Option<Vec<BigRational>> {
        if k == 0 {
            return x.as_rational().map(|q| vec![q.clone()]);
        }
        if x.depth() > k {
            return None;
        }
        let half = 1usize << (k - 1);
        if x.depth() < k {
            let mut lo = self.coords_at(x, k - 1)?;
            lo.resize(2 * half, BigRational::zero());
            return Some(lo);
        }
        // x = a + b·r_k = a + (b/λ_k)·β_k
        let (a, b, d) = x.top_parts()?;
        if d != self.roots[k - 1].square() {
            return None;
        }
        let mut out = self.coords_at(&a, k - 1)?;
        let l = BigRational::from_integer(self.lambda[k - 1].clone());
        out.extend(self.coords_at(&b, k - 1)?.into_iter().map(|c| c / &l));
        Some(out)
    }

    /// The least common multiple of the denominators of every coordinate given.
    pub fn common_denominator<'a>(
        &self,
        coords: impl IntoIterator<Item = &'a Vec<BigRational>>,
    ) -> BigInt {
        coords
            .into_iter()
            .flatten()
            .fold(BigInt::one(), |l, c| l.lcm(c.denom()))
    }

    /// `den`·coordinates, integers when `den` is a common denominator.
    pub fn scale(&self, q: &[BigRational], den: &BigInt) -> IntElem {
        let d = BigRational::from_integer(den.clone());
        q.iter().map(|c| (c * &d).to_integer()).collect()
    }

    /// The zero element.
    pub fn zero(&self) -> IntElem {
        vec![BigInt::zero(); self.len()]
    }

    /// x + y.
    pub fn add(&self, x: &[BigInt], y: &[BigInt]) -> IntElem {
        x.iter().zip(y).map(|(a, b)| a + b).collect()
    }

    /// x − y.
    pub fn sub(&self, x: &[BigInt], y: &[BigInt]) -> IntElem {
        x.iter().zip(y).map(|(a, b)| a - b).collect()
    }

    /// x·y, by (a + bβ)(c + eβ) = (ac + be·β²) + (ae + bc)β level by level.
    pub fn mul(&self, x: &[BigInt], y: &[BigInt]) -> IntElem {
        self.mul_at(x, y, self.depth)
    }

    fn mul_at(&self, x: &[BigInt], y: &[BigInt], k: usize) -> IntElem {
        if k == 0 {
            return vec![&x[0] * &y[0]];
        }
        let half = 1usize << (k - 1);
        let (a, b) = x.split_at(half);
        let (c, e) = y.split_at(half);
        let zero = |v: &[BigInt]| v.iter().all(Zero::is_zero);
        let (bz, ez) = (zero(b), zero(e));
        let mut lo = self.mul_at(a, c, k - 1);
        let mut hi = if ez {
            vec![BigInt::zero(); half]
        } else {
            self.mul_at(a, e, k - 1)
        };
        if !bz {
            let bc = self.mul_at(b, c, k - 1);
            hi.iter_mut().zip(bc).for_each(|(h, t)| *h += t);
            if !ez {
                let be = self.mul_at(b, e, k - 1);
                let bed = self.mul_at(&be, &self.squares[k - 1], k - 1);
                lo.iter_mut().zip(bed).for_each(|(l, t)| *l += t);
            }
        }
        lo.extend(hi);
        lo
    }

    /// Whether x = 0.
    pub fn is_zero(&self, x: &[BigInt]) -> bool {
        x.iter().all(Zero::is_zero)
    }

    /// The element Σ_e (x_e/den)·β_e as a [`Surd`].
    pub fn to_surd(&self, x: &[BigInt], den: &BigInt) -> Surd {
        x.iter()
            .zip(&self.monomials)
            .filter(|(c, _)| !c.is_zero())
            .fold(Surd::zero(), |acc, (c, m)| {
                acc + &(Surd::Rat(BigRational::new(c.clone(), den.clone())) * m)
            })
    }

    /// The largest bit length of a coordinate of `x`.
    pub fn bits(&self, x: &[BigInt]) -> u64 {
        x.iter().map(BigInt::bits).max().unwrap_or(0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::Field;

    #[test]
    fn products_agree_with_the_tower_in_a_nested_tower() {
        // Q(√5)(√((5+√5)/8)): sin 72°, whose radicand has rational coordinates.
        let mut t = Tower::new();
        let r5 = t.sqrt(&Surd::int(5)).unwrap();
        let s72 = t.sqrt(&((Surd::int(5) + &r5) * &Surd::frac(1, 8))).unwrap();
        let b = IntBasis::new(&t).unwrap();
        let xs = [
            Surd::frac(3, 7) + &(Surd::frac(-2, 5) * &r5),
            s72.clone() * &Surd::frac(5, 3) + &Surd::frac(1, 11),
            s72.clone() * &r5 + &Surd::int(-4),
            Surd::zero(),
        ];
        let q: Vec<_> = xs.iter().map(|x| b.coords(x).unwrap()).collect();
        let den = b.common_denominator(&q);
        let xi: Vec<_> = q.iter().map(|c| b.scale(c, &den)).collect();
        let d2 = &den * &den;
        for i in 0..xs.len() {
            assert_eq!(b.to_surd(&xi[i], &den), xs[i]);
            for j in 0..xs.len() {
                let p = b.mul(&xi[i], &xi[j]);
                assert_eq!(b.to_surd(&p, &d2), xs[i].clone() * &xs[j], "{i} {j}");
                let s = b.add(&xi[i], &xi[j]);
                assert_eq!(b.to_surd(&s, &den), xs[i].clone() + &xs[j]);
            }
        }
        // A product that is rational comes back rational.
        let inv = xs[0].inv().unwrap();
        let qi = b.coords(&inv).unwrap();
        let di = b.common_denominator([&qi]);
        let p = b.mul(&xi[0], &b.scale(&qi, &di));
        assert_eq!(b.to_surd(&p, &(&den * &di)), Surd::one());
    }
}
