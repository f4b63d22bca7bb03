//! Global minimisers of a nonnegative rational function of u = sin²α on
//! α ∈ (0°, 90°), that is u ∈ (0, 1), exactly.
//!
//! For f = N/D in lowest terms: the critical points are the roots in (0, 1)
//! of the numerator of f′ = (N′D − ND′)/D²; each critical value f(θ) is an
//! exact algebraic number ([`RealAlg::eval_ratfunc`]); the limits at u → 0⁺
//! and u → 1⁻ come from the lowest-order terms of N and D at 0 and 1; an
//! interior pole (a root of D) is a +∞ of f, since f ≥ 0 there (E_R² is a
//! mean of traces of inverses of positive semidefinite matrices). The global
//! minimisers are the critical points of least value, unless a boundary
//! limit is smaller still, when the infimum is not attained.

use crate::algebra::{Field, Poly, RatFunc, RealAlg, Result, Ring, Q};

use num_rational::BigRational;
use num_traits::{One, Zero};
use std::cmp::Ordering;

/// The limit of f at an end of (0, 1).
#[derive(Clone, Debug)]
pub enum Limit {
    /// A finite limit.
    Finite(RealAlg),
    /// +∞ (f ≥ 0 on its domain).
    Infinite,
}

/// What [`minimize_unit`] finds.
#[derive(Clone, Debug)]
pub struct Minimum {
    /// The constant value, when f does not depend on u.
    pub constant: Option<RealAlg>,
    /// Every global minimiser in (0, 1), increasing (empty when constant or
    /// when the infimum is not attained).
    pub minimizers: Vec<RealAlg>,
    /// f at the minimisers.
    pub min_value: Option<RealAlg>,
    /// Every critical point in (0, 1) with its value.
    pub critical: Vec<(RealAlg, RealAlg)>,
    /// The numerator of f′ (a certificate: its roots are the critical points).
    pub derivative_numerator: Poly<Q>,
    /// lim f at u → 0⁺.
    pub at_zero: Limit,
    /// lim f at u → 1⁻.
    pub at_one: Limit,
    /// The poles of f in (0, 1).
    pub poles: Vec<RealAlg>,
}

fn order_at_zero(p: &Poly<Q>) -> (usize, Q) {
    let k = p.coeffs().iter().position(|c| !c.is_zero()).unwrap_or(0);
    (k, p.coeff(k))
}

fn limit_at_zero(f: &RatFunc<Q>) -> Result<Limit> {
    let (kn, an) = order_at_zero(f.numer());
    let (kd, ad) = order_at_zero(f.denom());
    if f.numer().is_zero() || kn > kd {
        Ok(Limit::Finite(RealAlg::from_rational(&BigRational::zero())))
    } else if kn == kd {
        Ok(Limit::Finite(RealAlg::from_rational(&an.div(&ad)?.0)))
    } else {
        Ok(Limit::Infinite)
    }
}

/// u ↦ 1 − u.
pub fn reflect(p: &Poly<Q>) -> Poly<Q> {
    p.compose(&Poly::from_ints(&[1, -1]))
}

fn roots_in_unit(p: &Poly<Q>) -> Result<Vec<RealAlg>> {
    if p.is_constant() {
        return Ok(Vec::new());
    }
    RealAlg::roots_between(p, &BigRational::zero(), &BigRational::one())
}

/// The global minimisers of f ≥ 0 on u ∈ (0, 1).
///
/// ```
/// use redimu::algebra::{expr::eval_ratfunc_q, parse};
/// use redimu::analyses::minimize::minimize_unit;
/// // eq (58) squared: (3 + 4/u + 1/(1 − u))/2 has its minimum at u = 2/3
/// let f = eval_ratfunc_q(&parse("(3 + 4/u + 1/(1-u))/2").unwrap(), "u").unwrap();
/// let m = minimize_unit(&f).unwrap();
/// assert_eq!(m.minimizers[0].to_string(), "2/3");
/// assert_eq!(m.min_value.unwrap().to_string(), "6");
/// ```
pub fn minimize_unit(f: &RatFunc<Q>) -> Result<Minimum> {
    minimize_unit_with(f, &mut |_| Ok(()))
}

/// [`minimize_unit`], calling `before_value(θ)` before f is evaluated at each
/// critical point θ (the work meter's charge, [`crate::algebra::budget::WorkMeter`]);
/// an error from it stops the search.
pub fn minimize_unit_with(
    f: &RatFunc<Q>,
    before_value: &mut dyn FnMut(&RealAlg) -> Result<()>,
) -> Result<Minimum> {
    let fp = f.derivative();
    let at_zero = limit_at_zero(f)?;
    let at_one = limit_at_zero(&RatFunc::new(reflect(f.numer()), reflect(f.denom()))?)?;
    let poles = roots_in_unit(f.denom())?;
    if fp.is_zero() {
        let v = f.numer().coeff(0).div(&f.denom().coeff(0))?;
        return Ok(Minimum {
            constant: Some(RealAlg::from_rational(&v.0)),
            minimizers: Vec::new(),
            min_value: None,
            critical: Vec::new(),
            derivative_numerator: Poly::zero(),
            at_zero,
            at_one,
            poles,
        });
    }
    let dn = fp.numer().clone();
    let mut critical = Vec::new();
    for r in roots_in_unit(&dn)? {
        before_value(&r)?;
        let v = r.eval_ratfunc(f)?;
        critical.push((r, v));
    }
    let (minimizers, min_value) = global_minimizers(&critical, &at_zero, &at_one);
    Ok(Minimum {
        constant: None,
        minimizers,
        min_value,
        critical,
        derivative_numerator: dn,
        at_zero,
        at_one,
        poles,
    })
}

/// The global minimisers among the critical points (u, f(u)) and the least value, by
/// exact comparison: the critical points of least value, unless a finite limit at an
/// end of (0, 1) is smaller still (or there is no critical point and some limit is
/// finite), when the infimum is not attained (no minimiser, no value).
pub fn global_minimizers(
    critical: &[(RealAlg, RealAlg)],
    at_zero: &Limit,
    at_one: &Limit,
) -> (Vec<RealAlg>, Option<RealAlg>) {
    let mut best: Option<RealAlg> = None;
    for (_, v) in critical {
        if best.as_ref().is_none_or(|b| v.cmp(b) == Ordering::Less) {
            best = Some(v.clone());
        }
    }
    let boundary_below = [at_zero, at_one].iter().any(|l| match (l, &best) {
        (Limit::Finite(x), Some(b)) => x.cmp(b) == Ordering::Less,
        (Limit::Finite(_), None) => true,
        _ => false,
    });
    if boundary_below {
        return (Vec::new(), None);
    }
    let ms = critical
        .iter()
        .filter(|(_, v)| best.as_ref().is_some_and(|b| v.cmp(b) == Ordering::Equal))
        .map(|(u, _)| u.clone())
        .collect();
    (ms, best)
}

/// α in degrees for u = sin²α: asin(√u)·180/π.
pub fn alpha_deg(u: &RealAlg) -> f64 {
    u.to_f64().clamp(0.0, 1.0).sqrt().asin().to_degrees()
}

/// What it costs to take E_R at u₀ instead of at its minimiser u*, in the paper's terms:
/// E_R(u₀) = √f(u₀) and E_R* = √f(u*) exactly, the penalty E_R(u₀)/E_R* − 1 and the
/// angle distance |α₀ − α*|, for f = E_R² and f's minimum `m`.
#[derive(Clone, Debug)]
pub struct Cost {
    /// E_R at u₀, exactly.
    pub er_at: RealAlg,
    /// The minimum E_R*, exactly.
    pub er_min: RealAlg,
    /// 100 (E_R(u₀)/E_R* − 1), from the exact values (each rounded to f64 once).
    pub percent: f64,
    /// |α₀ − α*| in degrees, to the nearest minimiser.
    pub alpha_distance_deg: f64,
}

/// The [`Cost`] of u₀ for f with minimum `m` (`None` when f has no attained minimum).
pub fn cost_of(f: &RatFunc<Q>, m: &Minimum, u0: &RealAlg) -> crate::algebra::Result<Option<Cost>> {
    let (Some(v), Some(_)) = (&m.min_value, m.minimizers.first()) else {
        return Ok(None);
    };
    let er_at = u0.eval_ratfunc(f)?.sqrt()?;
    let er_min = v.sqrt()?;
    let a0 = alpha_deg(u0);
    let alpha_distance_deg = m
        .minimizers
        .iter()
        .map(|u| (alpha_deg(u) - a0).abs())
        .fold(f64::INFINITY, f64::min);
    Ok(Some(Cost {
        percent: 100.0 * (er_at.to_f64() / er_min.to_f64() - 1.0),
        er_at,
        er_min,
        alpha_distance_deg,
    }))
}
