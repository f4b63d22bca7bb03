//! The exact sign pattern of a rational function on the open interval (0, 1).
//!
//! For f = p/q in lowest terms, the real roots of p·q in (0, 1) cut the interval into
//! open pieces on each of which f has one constant nonzero sign; the sign on a piece is
//! the exact sign of f at a rational point of it (the simplest rational between the
//! isolating intervals of its two ends). At a root of p, f = 0; at a root of q, f is
//! undefined. Nothing here uses a float.

use super::algebraic::{simplest_between, RealAlg};
use super::{Poly, RatFunc, Result, Q};
use num_rational::BigRational;
use num_traits::{One, Zero};

/// One piece of (0, 1): a root of p or q, or the open interval between two of them.
#[derive(Clone, Debug)]
pub enum Piece {
    /// The open interval (lo, hi), ends `None` for 0 and 1; `sign` is that of f on it.
    Open {
        /// Lower end (`None`: 0).
        lo: Option<RealAlg>,
        /// Upper end (`None`: 1).
        hi: Option<RealAlg>,
        /// ±1 (0 only when f ≡ 0, the one piece).
        sign: i32,
    },
    /// A zero of f.
    Zero(RealAlg),
    /// A pole of f (f undefined).
    Pole(RealAlg),
}

/// The pieces of (0, 1) for `f`, in increasing order.
///
/// ```
/// use redimu::algebra::{expr::eval_ratfunc_q, parse, unit_sign::{pieces, Piece}};
/// let f = eval_ratfunc_q(&parse("u - 1/2").unwrap(), "u").unwrap();
/// let p = pieces(&f).unwrap();
/// assert!(matches!(p[0], Piece::Open { sign: -1, .. }));
/// assert!(matches!(p[1], Piece::Zero(_)));
/// assert!(matches!(p[2], Piece::Open { sign: 1, .. }));
/// ```
pub fn pieces(f: &RatFunc<Q>) -> Result<Vec<Piece>> {
    let zero = BigRational::zero();
    let one = BigRational::one();
    if f.numer().is_zero() {
        // f ≡ 0: one piece, sign 0.
        return Ok(vec![Piece::Open {
            lo: None,
            hi: None,
            sign: 0,
        }]);
    }
    let roots = |p: &Poly<Q>| -> Result<Vec<RealAlg>> {
        if p.is_constant() {
            Ok(Vec::new())
        } else {
            RealAlg::roots_between(p, &zero, &one)
        }
    };
    // One isolation of p·q: its roots are distinct and in order; each is a zero or a pole.
    let mut ends: Vec<(RealAlg, bool)> = roots(&(f.numer().clone() * f.denom()))?
        .into_iter()
        .map(|r| {
            let z = r.sign_of(f.numer()) == 0;
            (r, z)
        })
        .collect();
    // Narrow neighbouring intervals until they are disjoint (and inside (0, 1)).
    let mut w = BigRational::new(1.into(), 4.into());
    while (1..ends.len()).any(|k| ends[k - 1].0.interval().hi >= ends[k].0.interval().lo)
        || ends.first().is_some_and(|e| e.0.interval().lo <= zero)
        || ends.last().is_some_and(|e| e.0.interval().hi >= one)
    {
        for e in ends.iter_mut() {
            e.0.refine(&w);
        }
        w /= BigRational::from_integer(2.into());
    }
    let sign_at = |x: &BigRational| -> Result<i32> {
        let v = f.eval(&Q(x.clone()))?;
        Ok(if v.0.is_zero() {
            0
        } else if v.0 > zero {
            1
        } else {
            -1
        })
    };
    let mut out = Vec::new();
    let mut lo: Option<RealAlg> = None;
    for k in 0..=ends.len() {
        let a = lo
            .as_ref()
            .map_or(zero.clone(), |r| r.interval().hi.clone());
        let b = ends
            .get(k)
            .map_or(one.clone(), |(r, _)| r.interval().lo.clone());
        // Strictly inside (a, b): the simplest fraction there, else the midpoint.
        let simplest = simplest_between(&a, &b);
        let sample = if simplest == a || simplest == b {
            (a.clone() + &b) / BigRational::from_integer(2.into())
        } else {
            simplest
        };
        let sign = sign_at(&sample)?;
        if sign == 0 {
            return Err(super::AlgebraError::Domain {
                message: format!("a sample point {sample} of a piece is a root"),
            });
        }
        out.push(Piece::Open {
            lo: lo.clone(),
            hi: ends.get(k).map(|(r, _)| r.clone()),
            sign,
        });
        if let Some((r, is_zero)) = ends.get(k) {
            out.push(if *is_zero {
                Piece::Zero(r.clone())
            } else {
                Piece::Pole(r.clone())
            });
            lo = Some(r.clone());
        }
    }
    Ok(out)
}
