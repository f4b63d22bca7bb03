//! Global minimisers on u ∈ (0, 1) of a nonnegative E_R²(u) whose coefficients lie in a
//! tower of square roots K = Q(√d₁)…(√d_L) (an array whose axes carry, say, √2 beside
//! s and c), exactly: the same rule as [`super::minimize`] for rational coefficients,
//! over the tower.
//!
//! For f = N/D in lowest terms over K: the critical points are the roots in (0, 1) of
//! the numerator of f′ = (N′D − ND′)/D², isolated over the tower by exact sign (Sturm
//! sequences over K, each root identified as a real algebraic number over Q by the norm,
//! [`real_roots_between`]); each critical value f(θ) is exact
//! ([`values_at_roots`], one resultant over the tower for all of them); the limits at 0⁺ and 1⁻ are tower numbers (lowest-order
//! terms of N and D there), made real algebraic numbers; interior poles are the roots of
//! D in (0, 1). The choice among them is [`global_minimizers`], the one of the rational
//! case.

use super::minimize::{global_minimizers, Limit, Minimum};
use crate::algebra::expr::surd_to_real_alg;
use crate::algebra::tower_eval::values_at_roots;
use crate::algebra::tower_roots::{norm_to_q, real_roots_between};
use crate::algebra::{Field, Poly, RatFunc, RealAlg, Result, Ring, Surd, Tower};
use num_rational::BigRational;
use num_traits::{One, Zero};

/// lim f at u → 0⁺ for f = N/D over the tower (f ≥ 0).
fn limit_at_zero(n: &Poly<Surd>, d: &Poly<Surd>, tower: &Tower) -> Result<Limit> {
    let order = |p: &Poly<Surd>| p.coeffs().iter().position(|c| !c.is_zero()).unwrap_or(0);
    let (kn, kd) = (order(n), order(d));
    if n.is_zero() || kn > kd {
        Ok(Limit::Finite(RealAlg::from_rational(&BigRational::zero())))
    } else if kn == kd {
        let v = n.coeff(kn).div(&d.coeff(kd))?;
        Ok(Limit::Finite(surd_to_real_alg(&v, tower)?))
    } else {
        Ok(Limit::Infinite)
    }
}

/// The roots of p in (0, 1), increasing (none for a constant).
fn roots_in_unit(p: &Poly<Surd>) -> Result<Vec<RealAlg>> {
    if p.is_constant() {
        return Ok(Vec::new());
    }
    real_roots_between(p, &BigRational::zero(), &BigRational::one())
}

/// The global minimisers of f ≥ 0 on u ∈ (0, 1), f with coefficients in `tower`.
/// [`Minimum::derivative_numerator`] is then the norm down to Q of the numerator of f′
/// (it vanishes at every critical point, and at their conjugates).
///
/// ```
/// use redimu::algebra::{parse_surd, Poly, RatFunc, Ring, Surd, Tower};
/// use redimu::analyses::minimize_tower::minimize_tower;
/// let mut t = Tower::new();
/// let r2 = parse_surd("sqrt(2)", &mut t).unwrap();
/// // f = (u − √2/2)² + 1: its minimum 1 at u = √2/2
/// let c = r2.clone() * &Surd::from_int(-1) * &parse_surd("1/2", &mut t).unwrap();
/// let p = Poly::new(vec![c.clone() * &c + &Surd::from_int(1), c * &Surd::from_int(2), Surd::from_int(1)]);
/// let m = minimize_tower(&RatFunc::poly(p), &t).unwrap();
/// assert_eq!(m.minimizers[0].to_string(), "sqrt(2)/2");
/// assert_eq!(m.min_value.unwrap().to_string(), "1");
/// ```
pub fn minimize_tower(f: &RatFunc<Surd>, tower: &Tower) -> Result<Minimum> {
    let (n, d) = (f.numer(), f.denom());
    let reflect = |p: &Poly<Surd>| p.compose(&Poly::new(vec![Surd::one(), -Surd::one()]));
    let at_zero = limit_at_zero(n, d, tower)?;
    let at_one = limit_at_zero(&reflect(n), &reflect(d), tower)?;
    let poles = roots_in_unit(d)?;
    let fp = f.derivative();
    if fp.is_zero() {
        let v = n.coeff(0).div(&d.coeff(0))?;
        return Ok(Minimum::constant(
            surd_to_real_alg(&v, tower)?,
            at_zero,
            at_one,
            poles,
        ));
    }
    let numerator = fp.numer().squarefree_part();
    let roots = roots_in_unit(&numerator)?;
    let values = values_at_roots(&numerator, f, &roots)?;
    let critical: Vec<(RealAlg, RealAlg)> = roots.into_iter().zip(values).collect();
    let (minimizers, min_value) = global_minimizers(&critical, &at_zero, &at_one);
    Ok(Minimum {
        constant: None,
        minimizers,
        min_value,
        critical,
        enclosed: Vec::new(),
        min_enclosure: None,
        derivative_numerator: norm_to_q(fp.numer()),
        at_zero,
        at_one,
        poles,
        half_tan: None,
    })
}
