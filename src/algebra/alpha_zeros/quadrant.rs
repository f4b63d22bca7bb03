//! Zeros of one element of K[u][s, c] in (0°, 90°): the roots of its norm,
//! decided by rigorous enclosures of its conjugates (parent module doc).

use crate::algebra::algebraic::RealAlg;
use crate::algebra::algebraic_eval::enclose_sqrt;
use crate::algebra::alpha::AlphaPoly;
use crate::algebra::error::{AlgebraError, Result};
use crate::algebra::interval::Interval;
use crate::algebra::tower::Surd;
use crate::algebra::tower_roots::real_roots_between;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};

/// The conjugates x(±s, ±c) other than x, each once: x may be fixed by a
/// flip, e.g. x(−s, −c) = x when x has parts only in 1 and sc.
fn other_conjugates(x: &AlphaPoly<Surd>) -> Vec<AlphaPoly<Surd>> {
    let mut out = Vec::new();
    for y in [x.flip_s(), x.flip_c(), x.flip_s().flip_c()] {
        if &y != x && !out.contains(&y) {
            out.push(y);
        }
    }
    out
}

/// A rigorous rational enclosure of a tower element:
/// a + b·√d ∈ \[a] + \[b]·√\[d], recursively down to rationals.
pub fn enclose_surd(x: &Surd) -> Interval {
    match x {
        Surd::Rat(q) => Interval::point(q.clone()),
        Surd::Ext(_) => {
            let (a, b, d) = x.top_parts().expect("an extension element");
            let r = enclose_sqrt(&enclose_surd(&d));
            enclose_surd(&a).add(&enclose_surd(&b).mul(&r))
        }
    }
}

/// A rigorous enclosure of x = A + B·s + C·c + D·sc over u ∈ `u` ⊂ [0, 1],
/// with s = √u ∈ √\[u] and c = √(1 − u) ∈ √\[1 − u], both ≥ 0.
pub fn enclose_alpha(x: &AlphaPoly<Surd>, u: &Interval) -> Interval {
    let one = BigRational::one();
    let s = enclose_sqrt(u);
    let c = enclose_sqrt(&Interval::new(&one - &u.hi, &one - &u.lo));
    let p = x.parts();
    let part = |k: usize| u.horner(p[k].coeffs(), enclose_surd);
    part(0)
        .add(&part(1).mul(&s))
        .add(&part(2).mul(&c))
        .add(&part(3).mul(&s.mul(&c)))
}

/// Every u ∈ (0, 1) at which x vanishes with sin α, cos α > 0, increasing
/// (module doc): for x = p(u) the roots of p, else the roots θ of N(x) at
/// which the enclosures show x(θ) = 0.
pub fn quadrant_zeros(x: &AlphaPoly<Surd>) -> Result<Vec<RealAlg>> {
    let (zero, one) = (BigRational::zero(), BigRational::one());
    if let Some(p) = x.to_even() {
        if p.is_constant() {
            return Ok(Vec::new());
        }
        return real_roots_between(&p, &zero, &one);
    }
    let others = other_conjugates(x);
    let mut out = Vec::new();
    for mut theta in real_roots_between(&x.norm(), &zero, &one)? {
        if vanishes_at(x, &others, &mut theta)? {
            out.push(theta);
        }
    }
    Ok(out)
}

/// Whether x vanishes at a root θ ∈ (0, 1) of N(x), `others` its other
/// conjugates: on ever finer intervals U ∋ θ, U ⊂ [0, 1] (θ refined in
/// place), no when 0 ∉ x(U), yes when 0 ∉ y(U) for every y in `others`;
/// an error when neither happens (two conjugates vanish at θ).
fn vanishes_at(
    x: &AlphaPoly<Surd>,
    others: &[AlphaPoly<Surd>],
    theta: &mut RealAlg,
) -> Result<bool> {
    let (zero, one) = (BigRational::zero(), BigRational::one());
    for _ in 0..300 {
        let iv = theta.interval().clone();
        if iv.lo >= zero && iv.hi <= one {
            let u = Interval::new(iv.lo.clone(), iv.hi.clone());
            if !enclose_alpha(x, &u).contains_zero() {
                return Ok(false);
            }
            if others.iter().all(|y| !enclose_alpha(y, &u).contains_zero()) {
                return Ok(true);
            }
        }
        let w = iv.width() / BigRational::from_integer(BigInt::from(16));
        theta.refine(&w);
    }
    Err(AlgebraError::Domain {
        message: format!(
            "could not decide whether {x} vanishes at u = {theta} (two conjugates vanish there)"
        ),
    })
}
