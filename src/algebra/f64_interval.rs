//! Closed intervals with f64 ends, rounded outward: the cheap certified evaluation of an
//! exact closed form (the float cross-check of `analyses::accuracy_report`).
//!
//! Every operation computes its ends in round-to-nearest, which errs by at most half an
//! ulp, and then moves each end one ulp outward (`f64::next_down`, `f64::next_up`), so the
//! result holds the exact result of the exact operation on any points of the operands.
//! An exact value x with a stated relative error bound b (`|fl(x) − x| ≤ b·|x|`,
//! [`ToF64`]) is enclosed by [`F64Interval::enclose`]: x ∈ fl(x) ± b·|fl(x)|/(1 − b),
//! refused (`None`) where fl(x) is not a normal number (the bound is relative only in
//! the normal range). A non-finite end makes an interval unusable ([`F64Interval::is_finite`]);
//! the caller then takes the exact route.
//!
//! # Examples
//! ```
//! use redimu::algebra::{f64_interval::F64Interval, Q};
//! // 1/3 is not an f64; its enclosure holds it, and 3·(1/3) encloses 1.
//! let third = F64Interval::enclose(&Q::frac(1, 3)).unwrap();
//! let one = third.mul(&F64Interval::point(3.0));
//! assert!(one.lo <= 1.0 && 1.0 <= one.hi && one.hi - one.lo < 1e-14);
//! ```

use super::field::{Ring, ToF64};

/// `[lo, hi]`, `lo ≤ hi`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct F64Interval {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// `[lo, hi]` moved one ulp outward on each side.
fn outward(lo: f64, hi: f64) -> F64Interval {
    F64Interval {
        lo: lo.next_down(),
        hi: hi.next_up(),
    }
}

impl F64Interval {
    /// The point `[x, x]` of an f64 taken as exact.
    pub fn point(x: f64) -> Self {
        F64Interval { lo: x, hi: x }
    }

    /// An enclosure of the exact value `x` from its f64 rounding and its error bound
    /// ([`ToF64::f64_rel_error_bound`]): the point 0 for 0, `None` where the rounding of
    /// a nonzero value is not a normal f64.
    pub fn enclose<T: ToF64 + Ring>(x: &T) -> Option<Self> {
        if x.is_zero() {
            return Some(F64Interval::point(0.0));
        }
        let v = x.to_f64();
        if !v.is_normal() {
            return None;
        }
        let b = x.f64_rel_error_bound();
        if b.is_nan() || b >= 0.5 {
            return None;
        }
        // |x| ≤ |v|/(1 − b), so |v − x| ≤ b|x| ≤ b|v|/(1 − b) ≤ 2b|v|.
        let r = (2.0 * b * v.abs()).next_up();
        Some(outward(v - r, v + r))
    }

    /// Whether both ends are finite.
    pub fn is_finite(&self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    /// The sum.
    pub fn add(&self, o: &Self) -> Self {
        outward(self.lo + o.lo, self.hi + o.hi)
    }

    /// The difference.
    pub fn sub(&self, o: &Self) -> Self {
        outward(self.lo - o.hi, self.hi - o.lo)
    }

    /// The product: the hull of the four end products.
    pub fn mul(&self, o: &Self) -> Self {
        let p = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        let lo = p.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = p.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        outward(lo, hi)
    }

    /// The quotient; `None` when the divisor contains 0 or is not finite.
    pub fn div(&self, o: &Self) -> Option<Self> {
        if !(o.lo > 0.0 || o.hi < 0.0) || !o.is_finite() {
            return None;
        }
        let inv = outward(1.0 / o.hi, 1.0 / o.lo);
        Some(self.mul(&inv))
    }

    /// Σ cₖ xᵏ over x ∈ `self` by Horner's rule, each cₖ given as its enclosure.
    pub fn horner(&self, coeffs: &[F64Interval]) -> Self {
        let mut acc = F64Interval::point(0.0);
        for c in coeffs.iter().rev() {
            acc = acc.mul(self).add(c);
        }
        acc
    }

    /// √x over x ∈ `self` (the ends clamped at 0), `None` when `hi` < 0 or an end is
    /// not finite. IEEE square root is correctly rounded, so one ulp outward holds it.
    pub fn sqrt(&self) -> Option<Self> {
        if !(self.is_finite() && self.hi >= 0.0) {
            return None;
        }
        let lo = self.lo.max(0.0).sqrt().next_down().max(0.0);
        Some(F64Interval {
            lo,
            hi: self.hi.sqrt().next_up(),
        })
    }

    /// The degrees α = asin(√u)·180/π over u ∈ `self` (u = sin²α, clamped to [0, 1]): √
    /// at both ends rounded outward (IEEE square root is correctly rounded), then the
    /// increasing asin and the conversion to degrees at each end, widened outward by 8u
    /// of the angle and kept in [0°, 90°]. The model (as for the arccos of
    /// `analyses::design::certified`): libm's asin within 4 ulp (glibc states 1), the
    /// constant 180/π and the product within 2u, so 8u of the angle covers both with room.
    /// The one conversion of an enclosed sin²α to degrees (minimisers, singular angles,
    /// the angles where a relation holds, β of Appendix 2).
    pub fn sin2_to_degrees(&self) -> Self {
        let lo = if self.lo.is_finite() {
            self.lo.clamp(0.0, 1.0)
        } else {
            0.0
        };
        let hi = if self.hi.is_finite() {
            self.hi.clamp(0.0, 1.0)
        } else {
            1.0
        };
        let s = F64Interval { lo, hi }
            .sqrt()
            .unwrap_or(F64Interval { lo: 0.0, hi: 1.0 });
        let deg = |x: f64| x.min(1.0).asin().to_degrees();
        let (lo, hi) = (deg(s.lo), deg(s.hi));
        let w = 8.0 * (f64::EPSILON / 2.0);
        F64Interval {
            lo: (lo - w * lo).next_down().max(0.0),
            hi: (hi + w * hi).next_up().min(90.0),
        }
    }

    /// The midpoint.
    pub fn mid(&self) -> f64 {
        self.lo / 2.0 + self.hi / 2.0
    }

    /// An upper bound of the distance from the midpoint to either end.
    pub fn radius(&self) -> f64 {
        (self.hi / 2.0 - self.lo / 2.0).next_up()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{Field, Surd, Tower, Q};
    use num_traits::ToPrimitive;

    #[test]
    fn the_enclosure_of_a_tower_number_holds_it() {
        // x = 1 + √2 − √3 (√2) as a nested tower element, checked against its square.
        let mut t = Tower::new();
        let r2 = t.sqrt(&Surd::int(2)).unwrap();
        let r3 = t.sqrt(&Surd::int(3)).unwrap();
        let x = Surd::one() + &r2 - &(r3.clone() * &r2);
        let e = F64Interval::enclose(&x).unwrap();
        let v = 1.0 + 2f64.sqrt() - 6f64.sqrt();
        assert!(e.lo <= v + 1e-15 && v - 1e-15 <= e.hi);
        assert!(e.hi - e.lo < 1e-14);
        // A product and a quotient keep the exact value inside.
        let y = x.clone() * &x.inv().unwrap();
        assert!(y.is_one());
        let q = e.mul(&e.div(&e).unwrap());
        assert!(q.lo <= v && v <= q.hi);
    }

    #[test]
    fn outward_rounding_holds_the_exact_rational_result() {
        // Σ (1/k) for k = 1 … 50 by intervals against the exact rational.
        let mut acc = F64Interval::point(0.0);
        let mut exact = Q::zero();
        for k in 1..=50 {
            let q = Q::frac(1, k);
            acc = acc.add(&F64Interval::enclose(&q).unwrap());
            exact = exact + &q;
        }
        let lo = Q(num_rational::BigRational::from_float(acc.lo).unwrap());
        let hi = Q(num_rational::BigRational::from_float(acc.hi).unwrap());
        assert!(lo.0 <= exact.0 && exact.0 <= hi.0);
        assert!(acc.radius() < 1e-13 * exact.0.to_f64().unwrap());
    }

    #[test]
    fn values_outside_the_normal_range_are_not_enclosed() {
        assert_eq!(
            F64Interval::enclose(&Q::frac(0, 1)),
            Some(F64Interval::point(0.0))
        );
        let tiny = Q(num_rational::BigRational::new(
            1.into(),
            num_bigint::BigInt::from(10).pow(320),
        ));
        assert!(F64Interval::enclose(&tiny).is_none());
        assert!(F64Interval::point(1.0)
            .div(&F64Interval { lo: -1.0, hi: 1.0 })
            .is_none());
    }
}
