//! The certified χ² threshold: rationals T_lo < T_hi around a float threshold with
//! Q(T_lo) > P > Q(T_hi), Q(T) = P(χ²_k > T), decided in exact rationals, so the true
//! threshold (Q decreasing) lies in [T_lo, T_hi].
//!
//! Q has closed forms, with x = T/2:
//!
//! - k = 2m even: Q = e^{−x} Σ_{i<m} xⁱ/i!;
//! - k = 2m + 1 odd: Q = erfc(√x) + e^{−x} Σ_{i<m} x^{i+½}/Γ(i + 3/2)
//!   = 1 − 2√(x/π) e^{−x} Σ_{n≥m} (2x)ⁿ/(2n + 1)!!
//!   (the series of erf, erf(√x) = 2√(x/π) e^{−x} Σ_{n≥0} (2x)ⁿ/(2n + 1)!!, less its
//!   first m terms, which are the finite sum).
//!
//! Each factor is enclosed by rationals: e^x and π by [`crate::algebra::elementary`];
//! the series of erf by its sum to N and the tail bound t_{N+1}/(1 − 2x/(2N + 5)) (the
//! ratio of its terms, 2x/(2n + 3), falls with n); √ of a rational by the integer
//! square root. The sums are formed by Horner's rule as one unreduced fraction.

use crate::algebra::elementary::{exp_enclosure, horner, pi_enclosure, terms_needed};
use crate::algebra::interval::Interval;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive};

/// √q below (`up` false) or above, for a rational q > 0, to relative 2^−bits:
/// √(p/d) = √(p·d)/d, and ⌊√(p·d·4ˢ)⌋/(d·2ˢ) ≤ √q ≤ (⌊…⌋ + 1)/(d·2ˢ).
fn sqrt_end(q: &BigRational, bits: u32, up: bool) -> BigRational {
    let pd = q.numer() * q.denom();
    let half = pd.bits() / 2;
    let s = (u64::from(bits) + 2).saturating_sub(half);
    let r = (pd << (2 * s) as usize).sqrt();
    let r = if up { r + 1 } else { r };
    BigRational::new(r, q.denom() << s as usize)
}

/// An enclosure of Q(t) = P(χ²_dof > t) for a rational t > 0: the factors of the
/// closed form (module doc) to relative width about 2^−bits each, so the width of Q is
/// about 2^{−bits} times Q (even dof) or times 1 (odd dof: 1 − A with A ≤ 1).
/// `None` where a series would take more than `elementary::MAX_TERMS` terms.
pub fn chi2_survival(dof: usize, t: &BigRational, bits: u32) -> Option<Interval> {
    if dof == 0 || !t.is_positive() {
        return None;
    }
    let x = t / BigRational::from_integer(2.into());
    let e = exp_enclosure(&x, bits)?;
    let m = dof / 2;
    if dof.is_multiple_of(2) {
        // Σ_{i<m} xⁱ/i! = 1 + x/1 (1 + x/2 (… (1 + x/(m−1))))
        let f = Interval::point(horner(x.numer(), x.denom(), 1..m as u64));
        return f.div(&e);
    }
    // B = Σ_{n≥m} (2x)ⁿ/(2n+1)!! = t_m (1 + 2x/(2m+3)(1 + …)), tail past N exact
    let xf = x.to_f64()?;
    let y = &x * BigRational::from_integer(2.into());
    let n_last = terms_needed(m, bits, xf, |n| (2.0 * xf).ln() - ((2 * n + 1) as f64).ln())?;
    let (a, b) = (y.numer(), y.denom());
    let odd = |n: usize| -> BigInt { (0..=n as u64).map(|i| BigInt::from(2 * i + 1)).product() };
    let t_m = BigRational::new(a.pow(m as u32), b.pow(m as u32) * odd(m));
    let s = t_m * horner(a, b, (m as u64 + 1..=n_last as u64).map(|n| 2 * n + 1));
    let n1 = n_last + 1;
    let t_n1 = BigRational::new(a.pow(n1 as u32), b.pow(n1 as u32) * odd(n1));
    let ratio = &y / BigRational::from_integer(BigInt::from(2 * n_last as u64 + 5));
    let tail = t_n1 / (BigRational::one() - ratio);
    let series = Interval::new(s.clone(), s + tail);
    // √(x/π)
    let pi = pi_enclosure(bits + 4);
    let ratio = Interval::point(x.clone()).div(&pi)?;
    let root = Interval::new(
        sqrt_end(&ratio.lo, bits + 4, false),
        sqrt_end(&ratio.hi, bits + 4, true),
    );
    let two = Interval::point(BigRational::from_integer(2.into()));
    let a = two.mul(&root).mul(&series).div(&e)?;
    Some(Interval::point(BigRational::one()).sub(&a))
}

/// P below 2⁻²⁰⁰ (about 6·10⁻⁶¹) or T past 4000 is not certified: the rationals grow to
/// thousands of digits (P = 10⁻¹⁰⁰ took 0.5 s) for a test no array runs.
const MAX_P_BITS: u32 = 200;

/// An f64 as the exact rational it is.
fn exact(x: f64) -> Option<BigRational> {
    BigRational::from_float(x)
}

/// The certified threshold: f64 ends T_lo < t < T_hi with Q(T_lo) > p > Q(T_hi), so
/// the threshold T with Q(T) = p lies in [T_lo, T_hi]. The ends start at t(1 ∓ 2⁻⁴⁰)
/// and widen (2⁻³⁰, 2⁻²⁰, 2⁻¹⁰, 2⁻⁴) while undecided or when t is off by more;
/// `None` when none decides, past `MAX_P_BITS`, or t is not a positive finite number.
///
/// ```
/// use num_rational::BigRational;
/// let p = BigRational::new(1.into(), 1000.into()); // P_FA = 0.001, typed
/// let t = redimu::numeric::chi2_quantile(3, 0.999).unwrap();
/// let (lo, hi) = redimu::numeric::chi2_bound::certify_threshold(3, &p, t).unwrap();
/// assert!(lo < t && t < hi && hi - lo < 1e-9);
/// ```
pub fn certify_threshold(dof: usize, p: &BigRational, t: f64) -> Option<(f64, f64)> {
    if !(t.is_finite() && t > 0.0 && p.is_positive()) || p >= &BigRational::one() {
        return None;
    }
    let pf = p.to_f64()?;
    let p_bits = (-pf.log2()).max(0.0).ceil() as u32;
    if p_bits > MAX_P_BITS || t > 4000.0 {
        return None;
    }
    for w_exp in [40, 30, 20, 10, 4] {
        let w = 2f64.powi(-w_exp);
        let lo = (t * (1.0 - w)).next_down();
        let hi = (t * (1.0 + w)).next_up();
        let bits = w_exp as u32 + p_bits + 16;
        let q_lo = chi2_survival(dof, &exact(lo)?, bits)?;
        let q_hi = chi2_survival(dof, &exact(hi)?, bits)?;
        if &q_lo.lo > p && &q_hi.hi < p {
            return Some((lo, hi));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn survival_matches_statrs_and_closed_forms() {
        use statrs::distribution::{ChiSquared, ContinuousCDF};
        for dof in 1..=7 {
            for t in [0.5, 3.0, 16.0, 40.0] {
                let s = chi2_survival(dof, &exact(t).unwrap(), 60).unwrap();
                let f = ChiSquared::new(dof as f64).unwrap().sf(t);
                let (lo, hi) = (s.lo.to_f64().unwrap(), s.hi.to_f64().unwrap());
                assert!(
                    lo <= hi && (lo - f).abs() <= 1e-10 * f + 1e-17,
                    "{dof} {t}: {lo} {hi} {f}"
                );
            }
        }
    }
}
