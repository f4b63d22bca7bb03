//! Exact real-root isolation by Sturm sequences, for polynomials over any
//! [`OrderedField`] (Q and its real quadratic towers), and refinement by
//! exact bisection to any width.
//!
//! Sturm's theorem: for square-free p with Sturm chain p₀ = p, p₁ = p′,
//! p_{k+1} = −rem(p_{k−1}, p_k) (or any positive multiple of it, [`crate::algebra::Field::chain_rem`]),
//! the number of distinct real roots in
//! (a, b] is V(a) − V(b), where V counts sign changes along the chain.

use super::error::{AlgebraError, Result};
use super::field::OrderedField;
use super::poly::Poly;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::fmt;

/// An isolating interval with rational ends: either an exact rational root
/// (`lo == hi`), or `lo < hi` with exactly one root in the open interval and
/// p(lo)·p(hi) < 0.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RootInterval {
    /// Lower end.
    pub lo: BigRational,
    /// Upper end.
    pub hi: BigRational,
}

impl RootInterval {
    /// Whether the root is the rational `lo`.
    pub fn is_exact(&self) -> bool {
        self.lo == self.hi
    }
    /// `hi − lo`.
    pub fn width(&self) -> BigRational {
        &self.hi - &self.lo
    }
    /// The midpoint, as an f64.
    pub fn mid_f64(&self) -> f64 {
        super::rational::rational_to_f64(
            &((&self.lo + &self.hi) / BigRational::from_integer(2.into())),
        )
    }
}

impl fmt::Display for RootInterval {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "(")?;
        super::rational::fmt_rational(&self.lo, f)?;
        write!(f, ", ")?;
        super::rational::fmt_rational(&self.hi, f)?;
        write!(f, ")")
    }
}

fn half() -> BigRational {
    BigRational::new(BigInt::one(), BigInt::from(2))
}

impl<F: OrderedField> Poly<F> {
    /// The exact sign of p(x) at a rational x.
    pub fn sign_at(&self, x: &BigRational) -> i32 {
        F::sign_of_poly_at(self.coeffs(), x)
    }

    /// The Sturm chain p, p′, −rem(p, p′), … of `self`.
    pub fn sturm_sequence(&self) -> Vec<Poly<F>> {
        let mut seq = vec![self.clone()];
        let mut next = self.derivative();
        while !next.is_zero() {
            let last = seq.last().expect("nonempty");
            // A positive multiple of the remainder keeps every sign of the chain.
            let r = match F::chain_rem(last.coeffs(), next.coeffs()) {
                Some(c) => Poly::new(c),
                None => last.divrem(&next).expect("nonzero divisor").1,
            };
            seq.push(next);
            next = -r;
        }
        seq
    }

    /// A rational bound B with every real root in (−B, B): Cauchy's
    /// 1 + max |aᵢ/a_d|.
    pub fn root_bound(&self) -> BigRational {
        let monic = self.monic();
        let mut m = BigRational::zero();
        for a in &monic.coeffs()[..monic.coeffs().len().saturating_sub(1)] {
            let b = a.abs_upper_bound();
            if b > m {
                m = b;
            }
        }
        m + BigRational::one()
    }

    /// The number of distinct real roots in (lo, hi].
    pub fn count_roots(&self, lo: &BigRational, hi: &BigRational) -> Result<usize> {
        if self.is_constant() {
            return Err(AlgebraError::ConstantPolynomial);
        }
        let p = self.squarefree_part();
        let seq = p.sturm_sequence();
        Ok(sign_changes(&seq, lo).saturating_sub(sign_changes(&seq, hi)))
    }

    /// Isolating intervals of every distinct real root, in increasing order.
    ///
    /// ```
    /// use redimu::algebra::Poly;
    /// use redimu::algebra::Q;
    /// let p: Poly<Q> = Poly::from_ints(&[-2, 0, 1]); // x² − 2
    /// let roots = p.isolate_real_roots().unwrap();
    /// assert_eq!(roots.len(), 2);
    /// assert!(roots[1].mid_f64() > 1.0 && roots[1].mid_f64() < 2.0);
    /// ```
    pub fn isolate_real_roots(&self) -> Result<Vec<RootInterval>> {
        if self.is_constant() {
            return Err(AlgebraError::ConstantPolynomial);
        }
        Ok(self.squarefree_part().isolate_squarefree_roots())
    }

    /// [`Self::isolate_real_roots`] of a nonconstant `self` that is square-free
    /// already (as [`Poly::squarefree_part`] returns it), without computing that
    /// part again.
    pub fn isolate_squarefree_roots(&self) -> Vec<RootInterval> {
        let p = self;
        let seq = p.sturm_sequence();
        let b = p.root_bound();
        let mut out = Vec::new();
        let mut stack = vec![(
            -b.clone(),
            b.clone(),
            sign_changes(&seq, &-b.clone()),
            sign_changes(&seq, &b),
        )];
        while let Some((lo, hi, vlo, vhi)) = stack.pop() {
            let count = vlo.saturating_sub(vhi);
            if count == 0 {
                continue;
            }
            if count == 1 {
                out.push(p.tighten_one(lo, hi));
                continue;
            }
            let mid = (&lo + &hi) * half();
            let vmid = sign_changes(&seq, &mid);
            // Push the right half first so that the left is handled first.
            stack.push((mid.clone(), hi, vmid, vhi));
            stack.push((lo, mid, vlo, vmid));
        }
        out.sort_by(|x, y| x.lo.cmp(&y.lo));
        out
    }

    /// From (lo, hi] holding exactly one root of the square-free `self`, an
    /// isolating interval in the sense of [`RootInterval`].
    fn tighten_one(&self, mut lo: BigRational, hi: BigRational) -> RootInterval {
        if self.sign_at(&hi) == 0 {
            return RootInterval { lo: hi.clone(), hi };
        }
        let mut hi = hi;
        // The root is in the open (lo, hi); make p(lo) ≠ 0.
        while self.sign_at(&lo) == 0 {
            let mid = (&lo + &hi) * half();
            match self.sign_at(&mid) {
                0 => {
                    return RootInterval {
                        lo: mid.clone(),
                        hi: mid,
                    }
                }
                s if s == self.sign_at(&hi) => hi = mid,
                _ => lo = mid,
            }
        }
        RootInterval { lo, hi }
    }

    /// Bisects an isolating interval of the square-free `self` until it is
    /// no wider than `width` (or the root is found exactly).
    ///
    /// The points of the bisection are lo + L·t/2^k (L = hi − lo), held as the
    /// integers A·2^k + B·t over D·2^k (lo = a/b, L = l/e: A = a·e, B = l·b,
    /// D = b·e), so that no step reduces a fraction; the ends are reduced once,
    /// at the end. The intervals are those of halving (lo + hi)/2 step by step.
    pub fn refine(&self, iv: &RootInterval, width: &BigRational) -> RootInterval {
        if iv.is_exact() || iv.width() <= *width {
            return iv.clone();
        }
        let slo = self.sign_at(&iv.lo);
        let l = iv.width();
        let (a, b) = (iv.lo.numer(), iv.lo.denom());
        let (big_a, big_b, d) = (a * l.denom(), l.numer() * b, b * l.denom());
        let point = |t: &BigInt, k: usize| -> BigRational {
            BigRational::new_raw((&big_a << k) + &big_b * t, &d << k)
        };
        if !width.is_positive() {
            return iv.clone();
        }
        // k steps: the least k with L/2^k ≤ width, that is X ≤ Y·2^k.
        let x = l.numer() * width.denom();
        let y = width.numer() * l.denom();
        let mut k = x.bits().saturating_sub(y.bits()) as usize;
        while (&y << k) < x {
            k += 1;
        }
        while k > 0 && (&y << (k - 1)) >= x {
            k -= 1;
        }
        let mut t = BigInt::zero();
        for j in 1..=k {
            let mid = &t * 2 + 1;
            let s = self.sign_at(&point(&mid, j));
            if s == 0 {
                let x = point(&mid, j);
                let x = BigRational::new(x.numer().clone(), x.denom().clone());
                return RootInterval {
                    lo: x.clone(),
                    hi: x,
                };
            }
            t = if s == slo { mid } else { &t * 2 };
        }
        let lo = point(&t, k);
        let hi = point(&(&t + 1), k);
        RootInterval {
            lo: BigRational::new(lo.numer().clone(), lo.denom().clone()),
            hi: BigRational::new(hi.numer().clone(), hi.denom().clone()),
        }
    }

    /// The root in an isolating interval as an f64, refined to a relative
    /// width of 2⁻⁶⁰ first.
    pub fn root_to_f64(&self, iv: &RootInterval) -> f64 {
        if iv.is_exact() {
            return super::rational::rational_to_f64(&iv.lo);
        }
        let scale = if iv.lo.abs() > iv.hi.abs() {
            iv.lo.abs()
        } else {
            iv.hi.abs()
        };
        let tiny = BigRational::new(BigInt::one(), BigInt::one() << 60usize);
        let w = if scale.is_zero() {
            tiny.clone()
        } else {
            scale * tiny.clone()
        };
        let w = if w < tiny.clone() * tiny.clone() {
            tiny.clone() * tiny
        } else {
            w
        };
        self.refine(iv, &w).mid_f64()
    }
}

/// Sign changes of the chain at x, zeros skipped.
fn sign_changes<F: OrderedField>(seq: &[Poly<F>], x: &BigRational) -> usize {
    let mut last = 0;
    let mut n = 0;
    for p in seq {
        let s = p.sign_at(x);
        if s != 0 {
            if last != 0 && s != last {
                n += 1;
            }
            last = s;
        }
    }
    n
}
