//! Rational enclosures of e^x, π, sin and cos: exact arithmetic with a bounded
//! remainder, no rounding.
//!
//! - e^x, x ≥ 0: the Taylor sum S_N and S_N + t_{N+1}/(1 − x/(N + 2)), since past N
//!   the terms fall at least geometrically (ratio x/(n + 1) ≤ x/(N + 2) < 1);
//! - π = 16 atan(1/5) − 4 atan(1/239) (Machin), each atan(1/k) = Σ (−1)ʲ/((2j + 1)k^{2j+1})
//!   bracketed by two consecutive partial sums (alternating, terms falling);
//! - sin r and cos r for 0 ≤ r ≤ 2: their alternating Taylor series, whose terms fall
//!   for r ≤ 2 from the first on, so again two consecutive partial sums bracket them.
//!
//! Sums are formed by Horner's rule as one unreduced fraction (no gcd per term).

use super::interval::Interval;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// More terms than this in one series and the enclosure is not attempted (x past
/// about 10⁴, a threshold no sensor array has).
pub const MAX_TERMS: usize = 40_000;

/// 1 + r₁(1 + r₂(1 + … (1 + r_N))) with r_k = (a/b)/d_k, as one unreduced fraction:
/// each step maps num/den to (b·d·den + a·num)/(b·d·den).
pub fn horner(a: &BigInt, b: &BigInt, ds: impl DoubleEndedIterator<Item = u64>) -> BigRational {
    let (mut num, mut den) = (BigInt::one(), BigInt::one());
    for d in ds.rev() {
        let bd = b * BigInt::from(d);
        let bdd = &bd * &den;
        num = &bdd + a * &num;
        den = bdd;
    }
    BigRational::new(num, den)
}

/// The number of terms N ≥ `min_n` after which the tail of a series with t₀ = 1 and
/// ratios t_n/t_(n−1) = e^{ln_ratio(n)} is below e^{−bits·ln 2 − 4} times e^{ln_sum},
/// with every later ratio below ½: a float estimate of where to stop (the enclosure's
/// remainder is computed exactly, so the estimate only sets the width).
pub fn terms_needed(
    min_n: usize,
    bits: u32,
    ln_sum: f64,
    ln_ratio: impl Fn(usize) -> f64,
) -> Option<usize> {
    let goal = ln_sum - f64::from(bits) * std::f64::consts::LN_2 - 4.0;
    let mut lt = 0.0;
    let mut n = 0;
    loop {
        n += 1;
        lt += ln_ratio(n);
        if n > MAX_TERMS {
            return None;
        }
        if n >= min_n && ln_ratio(n) < -std::f64::consts::LN_2 && lt < goal {
            return Some(n);
        }
    }
}

/// An enclosure of e^x for a rational x ≥ 0, of relative width about 2^−bits.
pub fn exp_enclosure(x: &BigRational, bits: u32) -> Option<Interval> {
    if x.is_negative() {
        return None;
    }
    if x.is_zero() {
        return Some(Interval::point(BigRational::one()));
    }
    let xf = x.to_f64()?;
    let n = terms_needed(0, bits, xf, |n| xf.ln() - (n as f64).ln())?;
    let (a, b) = (x.numer(), x.denom());
    let s = horner(a, b, 1..=n as u64);
    // t_{n+1} = x^{n+1}/(n+1)!, the tail ≤ t_{n+1}/(1 − x/(n+2)), n + 2 > 2x here
    let fact: BigInt = (1..=n as u64 + 1).map(BigInt::from).product();
    let t = BigRational::new(a.pow(n as u32 + 1), b.pow(n as u32 + 1) * fact);
    let ratio = x / BigRational::from_integer(BigInt::from(n as u64 + 2));
    let tail = t / (BigRational::one() - ratio);
    Some(Interval::new(s.clone(), s + tail))
}

/// Bracket of atan(1/k), k ≥ 2, by partial sums of Σ (−1)ʲ/((2j + 1)k^{2j+1}) to
/// width below 2^−bits.
fn atan_inv(k: u64, bits: u32) -> Interval {
    let k2 = BigInt::from(k * k);
    let mut pow = BigInt::from(k);
    let mut sum = BigRational::zero();
    let mut j: u64 = 0;
    loop {
        let term = BigRational::new(BigInt::one(), BigInt::from(2 * j + 1) * &pow);
        let next = if j.is_multiple_of(2) {
            &sum + &term
        } else {
            &sum - &term
        };
        // consecutive partial sums bracket the alternating series
        if term.denom().bits() > u64::from(bits) + 2 {
            return Interval::new(sum, next);
        }
        sum = next;
        pow *= &k2;
        j += 1;
    }
}

/// An enclosure of π of width below about 2^−bits (Machin's formula).
pub fn pi_enclosure(bits: u32) -> Interval {
    let a = atan_inv(5, bits + 6);
    let b = atan_inv(239, bits + 6);
    let c16 = Interval::point(BigRational::from_integer(16.into()));
    let c4 = Interval::point(BigRational::from_integer(4.into()));
    c16.mul(&a).sub(&c4.mul(&b))
}

/// Brackets of sin r and cos r for a rational 0 ≤ r ≤ 2, each of width below 2^−bits:
/// the partial sums of Σ (−1)ʲ r^{2j+1}/(2j+1)! and Σ (−1)ʲ r^{2j}/(2j)! (terms falling
/// for r ≤ 2, so consecutive partial sums bracket the value).
pub fn sin_cos_enclosure(r: &BigRational, bits: u32) -> Option<(Interval, Interval)> {
    if r.is_negative() || r > &BigRational::from_integer(2.into()) {
        return None;
    }
    let goal = BigRational::new(BigInt::one(), BigInt::one() << (bits as usize + 2));
    let alternating = |first: BigRational, start: u64| -> Interval {
        // term_{j+1} = −term_j · r²/((k+1)(k+2)), k = start + 2j
        let r2 = r * r;
        let mut term = first;
        let mut sum = BigRational::zero();
        let mut k = start;
        loop {
            let next = &sum + &term;
            if term.abs() < goal {
                return Interval::new(sum, next);
            }
            sum = next;
            term = -(term * &r2) / BigRational::from_integer(BigInt::from((k + 1) * (k + 2)));
            k += 2;
        }
    };
    Some((
        alternating(r.clone(), 1),
        alternating(BigRational::one(), 0),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    #[test]
    fn pi_and_exp_hold_their_values() {
        let pi = pi_enclosure(100);
        // 3.14159265358979323846264338327950288 (the known decimals)
        let known = q(314_159_265_358_979_323, 100_000_000_000_000_000);
        assert!(pi.lo > known && pi.hi < &known + q(1, 10_000_000_000_000_000));
        assert!(pi.width() < q(1, 1 << 40).pow(2));
        let e = exp_enclosure(&q(1, 1), 80).unwrap();
        let (lo, hi) = (e.lo.to_f64().unwrap(), e.hi.to_f64().unwrap());
        assert!(
            lo <= std::f64::consts::E * (1.0 + 1e-15) && hi >= std::f64::consts::E * (1.0 - 1e-15)
        );
        assert!(e.width() < q(1, 1 << 60));
    }

    #[test]
    fn sin_cos_hold_their_values() {
        let (s, c) = sin_cos_enclosure(&q(1, 2), 80).unwrap();
        let (sf, cf) = (0.5f64.sin(), 0.5f64.cos());
        assert!(
            s.lo.to_f64().unwrap() <= sf * (1.0 + 1e-15)
                && s.hi.to_f64().unwrap() >= sf * (1.0 - 1e-15)
        );
        assert!(
            c.lo.to_f64().unwrap() <= cf * (1.0 + 1e-15)
                && c.hi.to_f64().unwrap() >= cf * (1.0 - 1e-15)
        );
        assert!(s.width() < q(1, 1 << 60) && c.width() < q(1, 1 << 60));
        // sin² + cos² = 1 lies in the product enclosure
        let one = s.mul(&s).add(&c.mul(&c));
        assert!(one.lo <= BigRational::one() && one.hi >= BigRational::one());
    }
}
