//! Real roots of a square-free integer polynomial by Descartes' rule of signs and the
//! Vincent–Collins–Akritas bisection: integer coefficients only, no rationals, no gcds.
//!
//! **The rule of signs.** The number of positive roots of q, counted with multiplicity,
//! is at most the number V(q) of sign changes in its coefficient sequence (zeros
//! skipped), and has the parity of V(q). The roots of p of degree n in (0, 1) are, by
//! x = 1/(y + 1), the positive roots of T(p)(y) = (y + 1)ⁿ·p(1/(y + 1)), whose
//! coefficients are those of p reversed and then shifted y → y + 1 (a Taylor shift).
//! So V(T p) = 0 proves that p has no root in (0, 1), and V(T p) = 1 that it has
//! exactly one.
//!
//! **The bisection.** The interval (c/2ᵏ, (c + 1)/2ᵏ) is held by the integer polynomial
//! q(x) = 2^(kn)·p((x + c)/2ᵏ) on (0, 1). Its halves are held by
//! L(x) = 2ⁿ·q(x/2) (coefficient i times 2^(n−i)) and R(x) = L(x + 1); the midpoint
//! (2c + 1)/2^(k+1) is a root of p exactly when R(0) = 0, and it is then recorded as an
//! exact root. An interval with V = 1 is returned when neither of its ends is a root
//! (so p changes sign across it); one with V ≥ 2, or V = 1 and a root at an end, is
//! halved. For square-free p the recursion ends (Vincent's theorem; Obreshkoff's
//! circles: V(T q) ≤ 1 once the interval is small against the root separation).
//!
//! Every coefficient is an integer; a common power of two is shifted out at each node.

use super::roots::RootInterval;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The Taylor shift q(x) ↦ q(x + 1) in place: n(n + 1)/2 integer additions.
fn taylor_shift_one(a: &mut [BigInt]) {
    let n = a.len();
    for i in 0..n {
        for j in (i..n - 1).rev() {
            let next = a[j + 1].clone();
            a[j] += next;
        }
    }
}

/// The sign changes V of a coefficient sequence, zeros skipped.
fn sign_changes(a: &[BigInt]) -> usize {
    let mut last = 0i8;
    let mut n = 0;
    for c in a {
        let s = if c.is_positive() {
            1
        } else if c.is_negative() {
            -1
        } else {
            continue;
        };
        if last != 0 && s != last {
            n += 1;
        }
        last = s;
    }
    n
}

/// V(T q): the rule-of-signs bound on the roots of q in (0, 1), stopping at 2.
fn unit_bound(q: &[BigInt]) -> usize {
    let mut t: Vec<BigInt> = q.iter().rev().cloned().collect();
    taylor_shift_one(&mut t);
    sign_changes(&t).min(2)
}

/// Divides every coefficient by their common power of two (a positive multiple keeps
/// every root).
fn shift_out_twos(q: &mut [BigInt]) {
    let tz = q
        .iter()
        .filter(|c| !c.is_zero())
        .filter_map(|c| c.trailing_zeros())
        .min()
        .unwrap_or(0);
    if tz > 0 {
        for c in q.iter_mut() {
            *c >>= tz as usize;
        }
    }
}

/// The interval between a and b, whichever is smaller.
fn ordered(a: BigRational, b: BigRational) -> RootInterval {
    if a <= b {
        RootInterval { lo: a, hi: b }
    } else {
        RootInterval { lo: b, hi: a }
    }
}

fn dyadic(c: &BigInt, k: usize) -> BigRational {
    BigRational::new(c.clone(), BigInt::one() << k)
}

/// Isolating intervals of the roots in the open interval (0, 1) of a square-free integer
/// polynomial `p` (coefficients from the constant up; nonzero), increasing: each either
/// an exact dyadic root (`lo == hi`) or a dyadic (c/2ᵏ, (c + 1)/2ᵏ) holding exactly one
/// root with p(lo)·p(hi) < 0, as [`RootInterval`] requires.
///
/// ```
/// use num_bigint::BigInt;
/// use redimu::algebra::descartes::unit_roots;
/// // (2x − 1)(4x − 1)(x − 3) = 8x³ − 30x² + 19x − 3: the roots 1/4 and 1/2 in (0, 1)
/// let p: Vec<BigInt> = [-3, 19, -30, 8].iter().map(|&c| BigInt::from(c)).collect();
/// let r = unit_roots(&p);
/// assert_eq!(r.len(), 2);
/// assert!(r.iter().all(|iv| iv.is_exact()));
/// assert_eq!(r[1].lo.to_string(), "1/2");
/// ```
pub fn unit_roots(p: &[BigInt]) -> Vec<RootInterval> {
    let mut q: Vec<BigInt> = p.to_vec();
    while q.last().is_some_and(Zero::is_zero) {
        q.pop();
    }
    if q.len() < 2 {
        return Vec::new();
    }
    // A root at 0 is outside (0, 1): the left end is a root; the same at 1.
    let at_zero = q[0].is_zero();
    let at_one = q.iter().fold(BigInt::zero(), |s, c| s + c).is_zero();
    let mut out = Vec::new();
    // (q, k, c, left end is a root, right end is a root)
    let mut stack = vec![(q, 0usize, BigInt::zero(), at_zero, at_one)];
    while let Some((q, k, c, left_root, right_root)) = stack.pop() {
        let v = unit_bound(&q);
        if v == 0 {
            continue;
        }
        if v == 1 && !left_root && !right_root {
            out.push(RootInterval {
                lo: dyadic(&c, k),
                hi: dyadic(&(&c + 1), k),
            });
            continue;
        }
        let n = q.len() - 1;
        let mut l: Vec<BigInt> = q.iter().enumerate().map(|(i, a)| a << (n - i)).collect();
        shift_out_twos(&mut l);
        let mut r = l.clone();
        taylor_shift_one(&mut r);
        let mid_root = r[0].is_zero();
        let c2 = &c * 2;
        if mid_root {
            let x = dyadic(&(&c2 + 1), k + 1);
            out.push(RootInterval {
                lo: x.clone(),
                hi: x,
            });
        }
        // The right half first on the stack, so that the left is taken first.
        stack.push((r, k + 1, &c2 + 1, mid_root, right_root));
        stack.push((l, k + 1, c2, left_root, mid_root));
    }
    out.sort_by(|a, b| a.lo.cmp(&b.lo));
    out
}

/// Isolating intervals of every real root of a square-free integer polynomial `p`,
/// increasing, as [`unit_roots`] gives them: the roots in (0, 1) of p and of p(−x), and
/// those past 1 in absolute value as the inverses of the roots in (0, 1) of the
/// reversed polynomials (the outermost interval closed by Cauchy's bound), and the
/// exact roots among 0, 1 and −1.
pub fn real_roots(p: &[BigInt]) -> Vec<RootInterval> {
    let mut q: Vec<BigInt> = p.to_vec();
    while q.last().is_some_and(Zero::is_zero) {
        q.pop();
    }
    if q.len() < 2 {
        return Vec::new();
    }
    let mut out = Vec::new();
    let point = |x: BigRational| RootInterval {
        lo: x.clone(),
        hi: x,
    };
    if q[0].is_zero() {
        out.push(point(BigRational::zero()));
    }
    // Cauchy: every root below 1 + max |aᵢ/a_n| in absolute value.
    let lead = q.last().expect("nonconstant").abs();
    let top = q[..q.len() - 1]
        .iter()
        .map(|a| BigRational::new(a.abs(), lead.clone()))
        .max()
        .unwrap_or_else(BigRational::zero)
        + BigRational::one();
    for sign in [1i32, -1] {
        let s: Vec<BigInt> = q
            .iter()
            .enumerate()
            .map(|(i, a)| {
                if sign < 0 && i % 2 == 1 {
                    -a
                } else {
                    a.clone()
                }
            })
            .collect();
        let flip = |x: &BigRational| if sign < 0 { -x } else { x.clone() };
        if s.iter().fold(BigInt::zero(), |t, c| t + c).is_zero() {
            out.push(point(flip(&BigRational::one())));
        }
        for iv in unit_roots(&s) {
            out.push(ordered(flip(&iv.lo), flip(&iv.hi)));
        }
        let rev: Vec<BigInt> = s.iter().rev().cloned().collect();
        for iv in unit_roots(&rev) {
            // y in (lo, hi) ⊂ (0, 1) ↔ x = 1/y in (1/hi, 1/lo); lo = 0 ↔ x up to the bound.
            let hi = if iv.lo.is_zero() {
                top.clone()
            } else {
                iv.lo.recip()
            };
            out.push(ordered(flip(&iv.hi.recip()), flip(&hi)));
        }
    }
    out.sort_by(|a, b| a.lo.cmp(&b.lo));
    out
}

/// 2^(k·n)·p(a/2ᵏ) for p of degree n: the integer Σ cᵢ·aⁱ·2^(k(n−i)), by Horner's rule
/// acc ← acc·a + cᵢ·2^(k(n−i)) from the top (exact; its sign is the sign of p(a/2ᵏ)).
pub fn scaled_at_dyadic(p: &[BigInt], a: &BigInt, k: usize) -> BigInt {
    let n = p.len().saturating_sub(1);
    let mut acc = BigInt::zero();
    for (i, c) in p.iter().enumerate().rev() {
        acc = acc * a + (c << (k * (n - i)));
    }
    acc
}
