//! Real roots of polynomials with tower coefficients, as real algebraic
//! numbers over Q.
//!
//! The norm N(p) = p·σ(p), with σ the automorphism r_L → −r_L of the top
//! level L among the coefficients, has coefficients one level down;
//! repeating reaches Q. Every root of p is a root of N(p); the roots of p
//! itself are isolated by Sturm sequences over the tower and each is matched
//! to the one root of N(p) inside its (refined) interval.

use super::algebraic::RealAlg;
use super::error::Result;

use super::poly::Poly;
use super::rational::Q;
use super::tower::Surd;
use num_bigint::BigInt;
use num_rational::BigRational;
use std::cmp::Ordering;

/// The norm of p down to Q: a polynomial over Q vanishing at every root of p.
pub fn norm_to_q(p: &Poly<Surd>) -> Poly<Q> {
    let mut cur = p.clone();
    loop {
        let depth = cur.coeffs().iter().map(|c| c.depth()).max().unwrap_or(0);
        if depth == 0 {
            return cur.map(|c| Q(c.as_rational().expect("depth 0 is rational").clone()));
        }
        let conj = cur.map(|c| c.conjugate_at(depth));
        cur = cur * &conj;
    }
}

/// Every distinct real root of p in the open interval (lo, hi), increasing.
pub fn real_roots_between(
    p: &Poly<Surd>,
    lo: &BigRational,
    hi: &BigRational,
) -> Result<Vec<RealAlg>> {
    let sf = p.squarefree_part();
    let q = norm_to_q(&sf);
    let candidates = RealAlg::roots_of(&q)?;
    let (l, h) = (RealAlg::from_rational(lo), RealAlg::from_rational(hi));
    let mut out = Vec::new();
    for iv in sf.isolate_real_roots()? {
        let mut iv = iv;
        loop {
            let inside: Vec<&RealAlg> = candidates
                .iter()
                .filter(|c| {
                    if iv.is_exact() {
                        c.as_rational().as_ref() == Some(&iv.lo)
                    } else {
                        c.cmp(&RealAlg::from_rational(&iv.lo)) == Ordering::Greater
                            && c.cmp(&RealAlg::from_rational(&iv.hi)) == Ordering::Less
                    }
                })
                .collect();
            if inside.len() == 1 {
                let r = inside[0].clone();
                if r.cmp(&l) == Ordering::Greater && r.cmp(&h) == Ordering::Less {
                    out.push(r);
                }
                break;
            }
            let w = iv.width() / BigRational::from_integer(BigInt::from(8));
            iv = sf.refine(&iv, &w);
        }
    }
    Ok(out)
}
