//! Values of rational functions at real algebraic numbers, and square
//! roots of real algebraic numbers, exactly.
//!
//! For θ a root of p and f = N/D with D(θ) ≠ 0, y = f(θ) is a root of
//! R(y) = ∏_{p(θ')=0} (N(θ') − y·D(θ')) = res_u(p, N − y·D)/lc(p)^deg(N − yD).
//! R is recovered from its values at deg p + 1 integers; which real root of
//! R is f(θ) is decided by rigorous interval enclosures of f on ever finer
//! isolating intervals of θ, until the enclosure meets exactly one of R's
//! (disjoint) isolating intervals.

use super::algebraic::{isolated_roots, RealAlg, RootCache};
use super::error::{AlgebraError, Result};
use super::field::Ring;
use super::interval::Interval;
use super::poly::Poly;
use super::ratfunc::RatFunc;
use super::rational::Q;
use super::resultant::value_polynomial;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// A rigorous enclosure of p over `x`, by Horner's rule in interval arithmetic.
pub fn enclose_poly(p: &Poly<Q>, x: &Interval) -> Interval {
    x.horner(p.coeffs(), |c| Interval::point(c.0.clone()))
}

fn rat(n: i64) -> BigRational {
    BigRational::from_integer(BigInt::from(n))
}

impl RealAlg {
    /// f(θ) exactly; an error when θ is a pole of f.
    ///
    /// ```
    /// use redimu::algebra::{parse_real_alg, expr::eval_ratfunc_q, RealAlg};
    /// let theta = parse_real_alg("sqrt(2)").unwrap();
    /// let f = eval_ratfunc_q(&redimu::algebra::parse("(u^2 + 1)/u").unwrap(), "u").unwrap();
    /// // (2 + 1)/√2 = 3√2/2
    /// assert_eq!(theta.eval_ratfunc(&f).unwrap().to_string(), "3*sqrt(2)/2");
    /// ```
    pub fn eval_ratfunc(&self, f: &RatFunc<Q>) -> Result<RealAlg> {
        let (n, d) = (f.numer(), f.denom());
        if self.sign_of(d) == 0 {
            return Err(AlgebraError::DivisionByZero {
                what: "a rational function at one of its poles",
            });
        }
        if let Some(q) = self.as_rational() {
            let x = Q(q);
            let v = n.eval(&x).0 / d.eval(&x).0;
            return Ok(RealAlg::from_rational(&v));
        }
        let p = self.poly();
        let r = value_polynomial(p, n, d)?;
        // Identify f(θ) among R's isolated roots first, then reduce that one only.
        let (sf, ivs) = isolated_roots(&r)?;
        let candidates: Vec<RealAlg> = ivs.iter().map(|iv| RealAlg::reduce_no(&sf, iv)).collect();
        let i = self.identify(&candidates, |x| enclose_poly(n, x).div(&enclose_poly(d, x)))?;
        Ok(RealAlg::reduce_root(
            &sf,
            &ivs,
            i,
            &RootCache::new(ivs.len()),
        ))
    }

    /// Which of `candidates` (distinct, from one polynomial) is g(θ), given a
    /// rigorous enclosure of g over an interval (`None` where it cannot enclose):
    /// its index.
    pub(crate) fn identify(
        &self,
        candidates: &[RealAlg],
        enclose: impl Fn(&Interval) -> Option<Interval>,
    ) -> Result<usize> {
        let mut theta = self.clone();
        let mut cands: Vec<RealAlg> = candidates.to_vec();
        for _ in 0..400 {
            let iv = theta.interval();
            if let Some(e) = enclose(&Interval::new(iv.lo.clone(), iv.hi.clone())) {
                let hits: Vec<usize> = (0..cands.len())
                    .filter(|&i| {
                        let c = cands[i].interval();
                        !(c.hi < e.lo || e.hi < c.lo)
                    })
                    .collect();
                if hits.len() == 1 {
                    return Ok(hits[0]);
                }
                if hits.is_empty() {
                    return Err(AlgebraError::Domain {
                        message: "internal: no candidate value matched its enclosure".into(),
                    });
                }
            }
            let w = theta.interval().width() / rat(16);
            theta.refine(&w);
            for c in cands.iter_mut() {
                let w = c.interval().width() / rat(16);
                c.refine(&w);
            }
        }
        Err(AlgebraError::Domain {
            message: "internal: value identification did not converge".into(),
        })
    }

    /// √θ for θ ≥ 0; an error for θ < 0.
    ///
    /// ```
    /// use redimu::algebra::{parse_real_alg};
    /// let x = parse_real_alg("5/2").unwrap().sqrt().unwrap();
    /// assert_eq!(x.to_string(), "sqrt(10)/2");
    /// ```
    pub fn sqrt(&self) -> Result<RealAlg> {
        let zero = RealAlg::from_rational(&BigRational::zero());
        match self.cmp(&zero) {
            std::cmp::Ordering::Less => {
                return Err(AlgebraError::NonPositiveRadicand {
                    radicand: self.to_string(),
                })
            }
            std::cmp::Ordering::Equal => return Ok(zero),
            _ => {}
        }
        if let Some(q) = self.as_rational() {
            if let Some(r) = super::rational::rational_sqrt(&q) {
                return Ok(RealAlg::from_rational(&r));
            }
            // q is not a rational square: x² − q is irreducible, √q its only
            // root in [√q⁻, √q⁺] once the lower end is positive.
            let iv = enclose_sqrt(&Interval::new(q.clone(), q.clone()));
            if iv.lo.is_positive() {
                let p = Poly::new(vec![Q(-q.clone()), Q::zero(), Q::one()]);
                return Ok(RealAlg::from_minimal_isolated(p, iv.lo, iv.hi));
            }
        }
        // p(x²) has the roots ±√θ' for the roots θ' of p; √θ is its only root
        // in (√lo, √hi) once the interval of θ is positive.
        let p = self.poly();
        let x2 = Poly::new(vec![Q::zero(), Q::zero(), Q::one()]);
        let q = p.compose(&x2);
        let (sf, ivs) = isolated_roots(&q)?;
        let positive: Vec<usize> = (0..ivs.len())
            .filter(|&i| RealAlg::reduce_no(&sf, &ivs[i]).cmp(&zero) == std::cmp::Ordering::Greater)
            .collect();
        let candidates: Vec<RealAlg> = positive
            .iter()
            .map(|&i| RealAlg::reduce_no(&sf, &ivs[i]))
            .collect();
        let k = self.identify(&candidates, |x| {
            if !x.lo.is_positive() {
                return None;
            }
            Some(enclose_sqrt(x))
        })?;
        Ok(RealAlg::reduce_root(
            &sf,
            &ivs,
            positive[k],
            &RootCache::new(ivs.len()),
        ))
    }
}

const SQRT_BITS: usize = 200;

/// [√lo, √hi] widened outward to rationals: an enclosure of √x over x ∈ `x`
/// (a lower end ≤ 0 gives the lower bound 0).
pub(crate) fn enclose_sqrt(x: &Interval) -> Interval {
    let lo = if x.lo.is_positive() {
        sqrt_lower(&x.lo)
    } else {
        BigRational::zero()
    };
    Interval::new(lo, sqrt_upper(&x.hi))
}

/// A rational ≤ √q for q > 0, within 2⁻²⁰⁰ relative.
fn sqrt_lower(q: &BigRational) -> BigRational {
    let scale = BigInt::one() << (2 * SQRT_BITS);
    let n = (q * BigRational::from_integer(scale)).floor().to_integer();
    BigRational::new(n.sqrt(), BigInt::one() << SQRT_BITS)
}

/// A rational ≥ √q for q > 0.
fn sqrt_upper(q: &BigRational) -> BigRational {
    let scale = BigInt::one() << (2 * SQRT_BITS);
    let n = (q * BigRational::from_integer(scale)).ceil().to_integer();
    let r = n.sqrt();
    let r = if &r * &r < n { r + 1 } else { r };
    BigRational::new(r, BigInt::one() << SQRT_BITS)
}
