//! The exact sign of a polynomial over Q on a closed interval [lo, hi]:
//! its distinct roots there (real algebraic numbers, by Sturm isolation) and
//! its sign on each open piece between consecutive roots, decided at a
//! rational point of the piece (a polynomial keeps its sign between roots).
//!
//! # Examples
//! ```
//! use redimu::algebra::{interval_sign::sign_pattern, Poly, Q};
//! use num_rational::BigRational;
//! // (2x − 1)² ≥ 0 on [0, 1], zero only at 1/2
//! let p: Poly<Q> = Poly::from_ints(&[1, -4, 4]);
//! let (lo, hi) = (BigRational::from_integer(0.into()), BigRational::from_integer(1.into()));
//! let sp = sign_pattern(&p, &lo, &hi).unwrap();
//! assert!(sp.nonnegative() && !sp.positive_inside());
//! assert_eq!(sp.roots[0].to_string(), "1/2");
//! ```

use super::algebraic::RealAlg;
use super::error::{AlgebraError, Result};
use super::field::Ring;
use super::poly::Poly;
use super::rational::Q;
use num_bigint::BigInt;
use num_rational::BigRational;
use std::cmp::Ordering;

/// The roots of p in [lo, hi] and its sign between them.
#[derive(Clone, Debug)]
pub struct SignPattern {
    /// Whether p is the zero polynomial (then `roots` is empty and the only
    /// piece has sign 0).
    pub zero: bool,
    /// The distinct roots in [lo, hi], increasing (endpoints included).
    pub roots: Vec<RealAlg>,
    /// A rational point of each open piece between lo, the roots inside
    /// (lo, hi), and hi, in order.
    pub samples: Vec<BigRational>,
    /// The sign of p on each piece (at its sample).
    pub signs: Vec<i32>,
}

impl SignPattern {
    /// p ≥ 0 on [lo, hi].
    pub fn nonnegative(&self) -> bool {
        self.signs.iter().all(|&s| s >= 0)
    }
    /// p ≤ 0 on [lo, hi].
    pub fn nonpositive(&self) -> bool {
        self.signs.iter().all(|&s| s <= 0)
    }
    /// p > 0 on the open (lo, hi).
    pub fn positive_inside(&self) -> bool {
        !self.zero && self.signs.iter().all(|&s| s > 0) && self.signs.len() == 1
    }
    /// A rational point of (lo, hi) where p < 0, if any.
    pub fn negative_at(&self) -> Option<&BigRational> {
        self.samples
            .iter()
            .zip(&self.signs)
            .find(|(_, &s)| s < 0)
            .map(|(x, _)| x)
    }
}

/// A rational strictly between `a < b`, refining their intervals as needed.
pub fn rational_between(a: &RealAlg, b: &RealAlg) -> BigRational {
    let (mut a, mut b) = (a.clone(), b.clone());
    let two = BigRational::from_integer(BigInt::from(2));
    loop {
        let (ahi, blo) = (a.interval().hi.clone(), b.interval().lo.clone());
        if ahi < blo {
            return (ahi + blo) / &two;
        }
        let wa = a.interval().width() / &two;
        let wb = b.interval().width() / &two;
        a.refine(&wa);
        b.refine(&wb);
    }
}

/// The sign pattern of `p` on [lo, hi], lo < hi.
pub fn sign_pattern(p: &Poly<Q>, lo: &BigRational, hi: &BigRational) -> Result<SignPattern> {
    if lo >= hi {
        return Err(AlgebraError::Domain {
            message: "sign_pattern needs lo < hi".into(),
        });
    }
    let two = BigRational::from_integer(BigInt::from(2));
    let mid = (lo + hi) / &two;
    if p.is_zero() {
        return Ok(SignPattern {
            zero: true,
            roots: vec![],
            samples: vec![mid],
            signs: vec![0],
        });
    }
    let (l, h) = (RealAlg::from_rational(lo), RealAlg::from_rational(hi));
    let roots: Vec<RealAlg> = if p.is_constant() {
        vec![]
    } else {
        RealAlg::roots_of(p)?
            .into_iter()
            .filter(|r| r.cmp(&l) != Ordering::Less && r.cmp(&h) != Ordering::Greater)
            .collect()
    };
    let mut breaks = vec![l.clone()];
    breaks.extend(
        roots
            .iter()
            .filter(|r| r.cmp(&l) == Ordering::Greater && r.cmp(&h) == Ordering::Less)
            .cloned(),
    );
    breaks.push(h);
    let samples: Vec<BigRational> = breaks
        .windows(2)
        .map(|w| rational_between(&w[0], &w[1]))
        .collect();
    let signs = samples.iter().map(|x| p.sign_at(x)).collect();
    Ok(SignPattern {
        zero: false,
        roots,
        samples,
        signs,
    })
}

/// [0, 1] as rationals.
pub fn unit_interval() -> (BigRational, BigRational) {
    (Q::zero().0, Q::one().0)
}
