//! Where an α-ring element vanishes for α ∈ (0°, 90°), exactly.
//!
//! For x = A + B·s + C·c + D·sc (A…D ∈ K[u]) that is not a function of u
//! alone, every zero is a root of its norm N, the product of its distinct
//! conjugates x(±s, ±c), which lies in K[u]. For each
//! root θ ∈ (0, 1) of N the four conjugates are enclosed rigorously on ever
//! finer intervals around θ (s = √u, c = √(1 − u) enclosed from rational
//! square-root bounds): θ is a zero of x when the other three conjugates
//! are bounded away from 0 there (their product with x is N(θ) = 0), and
//! is not when x itself is bounded away from 0.

use super::algebraic::RealAlg;
use super::algebraic_eval::{sqrt_lower, sqrt_upper};
use super::alpha::AlphaPoly;
use super::error::{AlgebraError, Result};
use super::interval::Interval;
use super::poly::Poly;
use super::tower::Surd;
use super::tower_roots::real_roots_between;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// A rigorous rational enclosure of a tower element.
pub fn enclose_surd(x: &Surd) -> Interval {
    match x {
        Surd::Rat(q) => Interval::point(q.clone()),
        Surd::Ext(_) => {
            let (a, b, d) = x.top_parts().expect("an extension element");
            let di = enclose_surd(&d);
            let lo = if di.lo.is_positive() {
                sqrt_lower(&di.lo)
            } else {
                BigRational::zero()
            };
            let r = Interval::new(lo, sqrt_upper(&di.hi));
            enclose_surd(&a).add(&enclose_surd(&b).mul(&r))
        }
    }
}

fn enclose_poly_surd(p: &Poly<Surd>, u: &Interval) -> Interval {
    let mut acc = Interval::point(BigRational::zero());
    for c in p.coeffs().iter().rev() {
        acc = acc.mul(u).add(&enclose_surd(c));
    }
    acc
}

/// A rigorous enclosure of x over u ∈ `u` ⊂ [0, 1] with s, c ≥ 0.
pub fn enclose_alpha(x: &AlphaPoly<Surd>, u: &Interval) -> Interval {
    let one = BigRational::one();
    let s = Interval::new(sqrt_lower_or_zero(&u.lo), sqrt_upper(&u.hi));
    let w = Interval::new(&one - &u.hi, &one - &u.lo);
    let c = Interval::new(sqrt_lower_or_zero(&w.lo), sqrt_upper(&w.hi));
    let p = x.parts();
    enclose_poly_surd(&p[0], u)
        .add(&enclose_poly_surd(&p[1], u).mul(&s))
        .add(&enclose_poly_surd(&p[2], u).mul(&c))
        .add(&enclose_poly_surd(&p[3], u).mul(&s.mul(&c)))
}

fn sqrt_lower_or_zero(q: &BigRational) -> BigRational {
    if q.is_positive() {
        sqrt_lower(q)
    } else {
        BigRational::zero()
    }
}

/// Every u ∈ (0, 1) at which x vanishes with sin α, cos α > 0, increasing.
pub fn quadrant_zeros(x: &AlphaPoly<Surd>) -> Result<Vec<RealAlg>> {
    let (zero, one) = (BigRational::zero(), BigRational::one());
    if let Some(p) = x.to_even() {
        if p.is_constant() {
            return Ok(Vec::new());
        }
        return real_roots_between(&p, &zero, &one);
    }
    // The distinct conjugates other than x (x may be fixed by a flip, e.g.
    // by (s, c) → (−s, −c) when it has only parts in 1 and sc), and the
    // product of all distinct ones, which lies in K[u].
    let mut conj: Vec<AlphaPoly<Surd>> = Vec::new();
    for y in [x.flip_s(), x.flip_c(), x.flip_s().flip_c()] {
        if &y != x && !conj.contains(&y) {
            conj.push(y);
        }
    }
    let prod = conj.iter().fold(x.clone(), |acc, y| acc * y);
    let norm = prod.to_even().ok_or_else(|| AlgebraError::Domain {
        message: format!("internal: the norm of {x} is not a function of u"),
    })?;
    let mut out = Vec::new();
    for mut theta in real_roots_between(&norm, &zero, &one)? {
        let mut decided = false;
        for _ in 0..300 {
            let iv = theta.interval().clone();
            if iv.lo >= zero && iv.hi <= one {
                let u = Interval::new(iv.lo.clone(), iv.hi.clone());
                if !enclose_alpha(x, &u).contains_zero() {
                    decided = true;
                    break;
                }
                if conj.iter().all(|y| !enclose_alpha(y, &u).contains_zero()) {
                    out.push(theta.clone());
                    decided = true;
                    break;
                }
            }
            let w = iv.width() / BigRational::from_integer(BigInt::from(16));
            theta.refine(&w);
        }
        if !decided {
            return Err(AlgebraError::Domain {
                message: format!(
                    "could not decide whether {x} vanishes at u = {theta} (two conjugates vanish there)"
                ),
            });
        }
    }
    Ok(out)
}
