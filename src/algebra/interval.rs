//! Closed intervals with rational ends, and the arithmetic that encloses
//! every value: the rigorous bridge between an isolating interval and the
//! value of a function there.

use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// `[lo, hi]` with `lo ≤ hi`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Interval {
    /// Lower end.
    pub lo: BigRational,
    /// Upper end.
    pub hi: BigRational,
}

impl Interval {
    /// `[lo, hi]` (the ends are swapped if given the wrong way round).
    pub fn new(lo: BigRational, hi: BigRational) -> Self {
        if lo <= hi {
            Interval { lo, hi }
        } else {
            Interval { lo: hi, hi: lo }
        }
    }
    /// The point `[q, q]`.
    pub fn point(q: BigRational) -> Self {
        Interval {
            lo: q.clone(),
            hi: q,
        }
    }
    /// Whether 0 is inside.
    pub fn contains_zero(&self) -> bool {
        !self.lo.is_positive() && !self.hi.is_negative()
    }
    /// The sum.
    pub fn add(&self, o: &Interval) -> Interval {
        Interval::new(&self.lo + &o.lo, &self.hi + &o.hi)
    }
    /// The difference.
    pub fn sub(&self, o: &Interval) -> Interval {
        Interval::new(&self.lo - &o.hi, &self.hi - &o.lo)
    }
    /// The product: the hull of the four end products.
    pub fn mul(&self, o: &Interval) -> Interval {
        let p = [
            &self.lo * &o.lo,
            &self.lo * &o.hi,
            &self.hi * &o.lo,
            &self.hi * &o.hi,
        ];
        let lo = p.iter().min().expect("four").clone();
        let hi = p.iter().max().expect("four").clone();
        Interval { lo, hi }
    }
    /// The quotient, `None` when the divisor contains 0.
    pub fn div(&self, o: &Interval) -> Option<Interval> {
        if o.contains_zero() {
            return None;
        }
        let inv = Interval::new(o.hi.recip(), o.lo.recip());
        Some(self.mul(&inv))
    }
    /// A rigorous enclosure of Σ cₖ xᵏ over x ∈ `self`, by Horner's rule
    /// (…(c_n·x + c_{n−1})·x + …)·x + c₀, each cₖ enclosed by `enclose`.
    pub fn horner<T>(&self, coeffs: &[T], enclose: impl Fn(&T) -> Interval) -> Interval {
        let mut acc = Interval::point(BigRational::zero());
        for c in coeffs.iter().rev() {
            acc = acc.mul(self).add(&enclose(c));
        }
        acc
    }
    /// The width `hi − lo`.
    pub fn width(&self) -> BigRational {
        &self.hi - &self.lo
    }
    /// Whether the interval is `[0, 0]`.
    pub fn is_zero_point(&self) -> bool {
        self.lo.is_zero() && self.hi.is_zero()
    }
}
