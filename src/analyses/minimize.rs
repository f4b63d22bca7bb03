//! Global minimisers of a nonnegative rational function of u = sin²α on
//! α ∈ (0°, 90°), that is u ∈ (0, 1), exactly.
//!
//! For f = N/D in lowest terms: the critical points are the roots in (0, 1)
//! of the numerator of f′ = (N′D − ND′)/D² (isolated by Descartes' rule,
//! [`RealAlg::unit_roots`]); each critical value f(θ) is an exact algebraic
//! number ([`RealAlg::eval_ratfunc`]) when the work budget allows it; the limits
//! at u → 0⁺ and u → 1⁻ come from the lowest-order terms of N and D at 0 and 1; an
//! interior pole (a root of D) is a +∞ of f, since f ≥ 0 there (E_R² is a
//! mean of traces of inverses of positive semidefinite matrices). The global
//! minimisers are the critical points of least value, unless a boundary
//! limit is smaller still, when the infimum is not attained.
//!
//! **Past the budget of exact values**, a critical point θ stays exact (a root of an
//! exact polynomial in an isolating interval [a, b], refinable) and its value is
//! enclosed by the mean-value theorem: with m = (a + b)/2 and r = (b − a)/2,
//! f(θ) ∈ [f(m) − M·r, f(m) + M·r], f(m) exact (rational) and M ≥ |f′| on the interval
//! where θ was first enclosed (M a power of two above the interval Horner enclosure of
//! (N′D − ND′)/D² there, found once: it bounds |f′| on every narrower interval, and D
//! does not vanish there). The minimum is decided by separating enclosures: the
//! candidates are the critical values (an exact one by its isolating interval) and the
//! finite limits; the one of least upper end wins when that end is below every other
//! lower end (exact values are compared exactly among themselves). Overlapping
//! candidates are narrowed 2^32-fold, at most [`SEPARATION_ROUNDS`] times; candidates
//! that still overlap (possibly equal values, as the two minimisers of an array
//! symmetric under u ↔ 1 − u) leave the decision to the exact route, which the
//! budget has refused: the error is that refusal.

use crate::algebra::algebraic_eval::enclose_poly;
use crate::algebra::budget::WorkMeter;
use crate::algebra::f64_interval::F64Interval;
use crate::algebra::interval::Interval;
use crate::algebra::{AlgebraError, Field, Poly, RatFunc, RealAlg, Result, Ring, Q};

use num_rational::BigRational;
use num_traits::{Signed, Zero};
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
    /// Every critical point in (0, 1) whose value is exact, with its value.
    pub critical: Vec<(RealAlg, RealAlg)>,
    /// The critical points whose value was past the work budget of exact values: each
    /// exact, with a rigorous enclosure of its value (module doc; `None` where D could
    /// not be bounded away from 0 on its interval).
    pub enclosed: Vec<(RealAlg, Option<Interval>)>,
    /// When the minimum was decided by enclosures and is not exact: an interval that
    /// holds it (then [`Self::min_value`] is `None`, [`Self::minimizers`] exact).
    pub min_enclosure: Option<Interval>,
    /// The numerator of f′ (a certificate: its roots are the critical points).
    pub derivative_numerator: Poly<Q>,
    /// lim f at u → 0⁺.
    pub at_zero: Limit,
    /// lim f at u → 1⁻.
    pub at_one: Limit,
    /// The poles of f in (0, 1).
    pub poles: Vec<RealAlg>,
    /// `Some` when f was solved in t = tan(α/2) rather than u (an E_R² that depends on
    /// the signs of s and c, [`super::minimize_alpha`]): the minimisers in t, one per
    /// entry of [`Self::minimizers`] (which, with the critical points and poles, are
    /// given in u = 4t²/(1 + t²)² all the same); [`Self::derivative_numerator`] is then
    /// a polynomial in t.
    pub half_tan: Option<Vec<RealAlg>>,
}

impl Minimum {
    /// The minimum of an f that does not depend on u: its one value, with f's limits at
    /// 0⁺ and 1⁻ and its poles in (0, 1) (no minimiser, no critical point; f′ = 0).
    pub(crate) fn constant(
        value: RealAlg,
        at_zero: Limit,
        at_one: Limit,
        poles: Vec<RealAlg>,
    ) -> Self {
        Minimum {
            constant: Some(value),
            minimizers: Vec::new(),
            min_value: None,
            critical: Vec::new(),
            enclosed: Vec::new(),
            min_enclosure: None,
            derivative_numerator: Poly::zero(),
            at_zero,
            at_one,
            poles,
            half_tan: None,
        }
    }
}

fn order_at_zero(p: &Poly<Q>) -> (usize, Q) {
    let k = p.coeffs().iter().position(|c| !c.is_zero()).unwrap_or(0);
    (k, p.coeff(k))
}

/// lim N/D at u → 0⁺ for N/D in lowest terms (f ≥ 0).
fn limit_at_zero(numer: &Poly<Q>, denom: &Poly<Q>) -> Result<Limit> {
    let (kn, an) = order_at_zero(numer);
    let (kd, ad) = order_at_zero(denom);
    if numer.is_zero() || kn > kd {
        Ok(Limit::Finite(RealAlg::from_rational(&BigRational::zero())))
    } else if kn == kd {
        Ok(Limit::Finite(RealAlg::from_rational(&an.div(&ad)?.0)))
    } else {
        Ok(Limit::Infinite)
    }
}

/// The numerator of f′ in lowest terms: N′D − ND′ over the monic D², reduced. When D
/// is square-free (proved modulo a prime, [`crate::algebra::modular::squarefree_mod_p`])
/// gcd(N′D − ND′, D) = gcd(ND′, D) = 1 (N and D coprime, D and D′ coprime), so
/// N′D − ND′ is that numerator already and no gcd is taken; otherwise
/// [`RatFunc::derivative`] reduces it.
fn derivative_numerator(f: &RatFunc<Q>) -> Poly<Q> {
    let (n, d) = (f.numer(), f.denom());
    let coprime = d.is_constant()
        || crate::algebra::modular::squarefree_mod_p(
            &crate::algebra::algebraic::primitive_integer(d),
        );
    if coprime {
        n.derivative() * d - &(n.clone() * &d.derivative())
    } else {
        f.derivative().numer().clone()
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
    RealAlg::unit_roots(p)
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

/// [`minimize_unit`], calling `before_value(θ)` before f is evaluated exactly at each
/// critical point θ (the work meter's charge, [`crate::algebra::budget::WorkMeter`]):
/// where it refuses, f(θ) is enclosed instead (module doc). When enclosures cannot
/// decide the minimum, the first refusal is returned as the error.
pub fn minimize_unit_with(
    f: &RatFunc<Q>,
    before_value: &mut dyn FnMut(&RealAlg) -> Result<()>,
) -> Result<Minimum> {
    let (n, d) = (f.numer(), f.denom());
    let at_zero = limit_at_zero(n, d)?;
    // u ↦ 1 − u keeps N and D coprime: no reduction.
    let at_one = limit_at_zero(&reflect(n), &reflect(d))?;
    let poles = roots_in_unit(d)?;
    let dn = derivative_numerator(f);
    if dn.is_zero() {
        let v = f.numer().coeff(0).div(&f.denom().coeff(0))?;
        return Ok(Minimum::constant(
            RealAlg::from_rational(&v.0),
            at_zero,
            at_one,
            poles,
        ));
    }
    let mut critical = Vec::new();
    let mut pending = Vec::new();
    let mut refusal = None;
    for r in roots_in_unit(&dn)? {
        match before_value(&r) {
            Ok(()) => {
                let v = r.eval_ratfunc(f)?;
                critical.push((r, v));
            }
            Err(e) => {
                refusal.get_or_insert(e);
                pending.push(r);
            }
        }
    }
    let (minimizers, min_value, enclosed, min_enclosure) = match refusal {
        None => {
            let (ms, v) = global_minimizers(&critical, &at_zero, &at_one);
            (ms, v, Vec::new(), None)
        }
        Some(why) => {
            let mut enc = Enclosures::new(f, &dn, pending);
            match enc.decide(&critical, &at_zero, &at_one)? {
                Some(choice) => {
                    let enclosed = enc.finish();
                    (choice.minimizers, choice.value, enclosed, choice.enclosure)
                }
                None => return Err(why),
            }
        }
    };
    Ok(Minimum {
        constant: None,
        minimizers,
        min_value,
        critical,
        enclosed,
        min_enclosure,
        derivative_numerator: dn,
        at_zero,
        at_one,
        poles,
        half_tan: None,
    })
}

/// [`minimize_unit_with`] charged to `meter`: the roots of f′ first
/// ([`WorkMeter::check_minimizer`]), then each exact value ([`WorkMeter::check_value_at`],
/// enclosed where refused). `Ok(Err(why))` when the meter refuses the roots, or when the
/// enclosures do not separate after a refused value; `var` names f's variable in `why`.
pub fn minimize_unit_metered(
    f: &RatFunc<Q>,
    var: &str,
    meter: &mut WorkMeter,
) -> Result<std::result::Result<Minimum, String>> {
    if let Err(why) = meter.check_minimizer(f) {
        return Ok(Err(why));
    }
    let mut refused = None;
    let found = minimize_unit_with(f, &mut |r| {
        meter.check_value_at(f, r).map_err(|message| {
            refused.get_or_insert(message.clone());
            AlgebraError::Domain { message }
        })
    });
    match found {
        Ok(mm) => Ok(Ok(mm)),
        Err(AlgebraError::Domain { message }) if refused.as_ref() == Some(&message) => Ok(Err(
            format!(
                "the enclosures of two critical values of E_R²({var}) do not separate (possibly equal values) and {message}"
            ),
        )),
        Err(e) => Err(e),
    }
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

/// How many times overlapping enclosures are refined before the minimiser gives up on
/// separating them (each round narrows every overlapping critical point's interval
/// 2^[`NARROW_BITS`]-fold: after the last, to 2⁻²⁵⁶ of its first width).
pub const SEPARATION_ROUNDS: usize = 8;

/// The bits by which one round narrows an isolating interval.
pub const NARROW_BITS: usize = 32;

/// The least power of two ≥ x > 0 (or 0): a bound with small numbers.
fn dyadic_above(x: &BigRational) -> BigRational {
    if !x.is_positive() {
        return BigRational::zero();
    }
    let e = x.numer().bits() as i64 - x.denom().bits() as i64 + 1;
    let two = BigRational::from_integer(2.into());
    let p = if e >= 0 {
        two.pow(e as i32)
    } else {
        two.pow(-e as i32).recip()
    };
    debug_assert!(&p >= x);
    p
}

/// The relative width (2⁻⁶⁰) to which the winning enclosure is narrowed.
const FINAL_BITS: usize = 60;

/// The critical points whose values are enclosed, with f, N′D − ND′ and D² for the
/// mean-value form of the module doc.
struct Enclosures<'a> {
    f: &'a RatFunc<Q>,
    dn: &'a Poly<Q>,
    d2: Poly<Q>,
    points: Vec<RealAlg>,
    /// A bound M ≥ |f′| on an interval of each point (found once, valid on every
    /// narrower one).
    slopes: Vec<Option<BigRational>>,
}

/// What the enclosures decide.
struct Choice {
    minimizers: Vec<RealAlg>,
    value: Option<RealAlg>,
    enclosure: Option<Interval>,
}

fn rat(n: i64) -> BigRational {
    BigRational::from_integer(n.into())
}

impl<'a> Enclosures<'a> {
    fn new(f: &'a RatFunc<Q>, dn: &'a Poly<Q>, points: Vec<RealAlg>) -> Self {
        let d2 = f.denom().clone() * f.denom();
        let slopes = vec![None; points.len()];
        Enclosures {
            f,
            dn,
            d2,
            points,
            slopes,
        }
    }

    /// f(θᵢ) ∈ f(m) + [−M·r, M·r] on θᵢ's isolating interval [m − r, m + r], with M ≥ |f′|
    /// there; `None` while D may vanish on the interval where M is sought.
    fn enclose(&mut self, i: usize) -> Option<Interval> {
        let iv = self.points[i].interval().clone();
        if iv.is_exact() {
            let x = Q(iv.lo.clone());
            return self.f.eval(&x).ok().map(|v| Interval::point(v.0));
        }
        if self.slopes[i].is_none() {
            let x = Interval::new(iv.lo.clone(), iv.hi.clone());
            let slope = enclose_poly(self.dn, &x).div(&enclose_poly(&self.d2, &x))?;
            self.slopes[i] = Some(dyadic_above(&slope.lo.abs().max(slope.hi.abs())));
        }
        let m = Q((&iv.lo + &iv.hi) / rat(2));
        let fm = self.f.eval(&m).ok()?.0;
        let spread = self.slopes[i].as_ref()? * (iv.width() / rat(2));
        Some(Interval::new(&fm - &spread, &fm + &spread))
    }

    fn narrow(theta: &mut RealAlg) {
        let w = theta.interval().width()
            / BigRational::from_integer(num_bigint::BigInt::from(1) << NARROW_BITS);
        theta.refine(&w);
    }

    /// Decides the least value among the exact critical values, the finite limits and
    /// the enclosed points, or `None` when enclosures still overlap after
    /// [`SEPARATION_ROUNDS`] refinements.
    fn decide(
        &mut self,
        critical: &[(RealAlg, RealAlg)],
        at_zero: &Limit,
        at_one: &Limit,
    ) -> Result<Option<Choice>> {
        // The exact side, decided exactly: its least value and who attains it.
        let (ex_ms, ex_value) = global_minimizers(critical, &Limit::Infinite, &Limit::Infinite);
        let mut ex_min = ex_value.clone();
        let mut limit_below = false;
        for l in [at_zero, at_one] {
            if let Limit::Finite(x) = l {
                if ex_min.as_ref().is_none_or(|b| x.cmp(b) == Ordering::Less) {
                    ex_min = Some(x.clone());
                    limit_below = true;
                }
            }
        }
        let mut ex_iv = ex_min.clone();
        for _ in 0..SEPARATION_ROUNDS {
            let encs: Vec<Option<Interval>> =
                (0..self.points.len()).map(|i| self.enclose(i)).collect();
            let ex = ex_iv
                .as_ref()
                .map(|x| Interval::new(x.interval().lo.clone(), x.interval().hi.clone()));
            // The least upper end over every candidate that is enclosed at all.
            let mut best_hi: Option<BigRational> = ex.as_ref().map(|e| e.hi.clone());
            for e in encs.iter().flatten() {
                if best_hi.as_ref().is_none_or(|b| e.hi < *b) {
                    best_hi = Some(e.hi.clone());
                }
            }
            let Some(best_hi) = best_hi else {
                for t in self.points.iter_mut() {
                    Self::narrow(t);
                }
                continue;
            };
            // Candidates that may be the least: an unknown enclosure, or lo ≤ best_hi.
            let open: Vec<usize> = (0..self.points.len())
                .filter(|&i| encs[i].as_ref().is_none_or(|e| e.lo <= best_hi))
                .collect();
            let ex_open = ex.as_ref().is_some_and(|e| e.lo <= best_hi);
            if open.is_empty() && ex_open {
                // Every enclosure lies above the exact least value.
                let (minimizers, value) = if limit_below {
                    (Vec::new(), None)
                } else {
                    (ex_ms, ex_value)
                };
                return Ok(Some(Choice {
                    minimizers,
                    value,
                    enclosure: None,
                }));
            }
            if open.len() == 1 && !ex_open {
                // Its upper end is best_hi, below every other lower end.
                return Ok(Some(self.winner(open[0])?));
            }
            for &i in &open {
                Self::narrow(&mut self.points[i]);
            }
            if ex_open {
                if let Some(x) = ex_iv.as_mut() {
                    Self::narrow(x);
                }
            }
        }
        Ok(None)
    }

    /// The enclosed point `i` as the minimiser: its interval narrowed until the value's
    /// enclosure has relative width 2⁻⁶⁰ (or after [`SEPARATION_ROUNDS`] steps).
    fn winner(&mut self, i: usize) -> Result<Choice> {
        let tiny = BigRational::new(1.into(), num_bigint::BigInt::from(1) << FINAL_BITS);
        let mut e = self.enclose(i).ok_or(AlgebraError::Domain {
            message: "internal: the minimum's enclosure was lost".into(),
        })?;
        for _ in 0..SEPARATION_ROUNDS {
            if e.width() <= &e.lo.abs() * &tiny {
                break;
            }
            Self::narrow(&mut self.points[i]);
            if let Some(x) = self.enclose(i) {
                e = x;
            }
        }
        Ok(Choice {
            minimizers: vec![self.points[i].clone()],
            value: None,
            enclosure: Some(e),
        })
    }

    /// Every enclosed point with the enclosure of its value on its last interval
    /// (`None` where D could not be bounded away from 0 there).
    fn finish(mut self) -> Vec<(RealAlg, Option<Interval>)> {
        (0..self.points.len())
            .map(|i| (self.points[i].clone(), self.enclose(i)))
            .collect()
    }
}

/// α in degrees for u = sin²α: asin(√u)·180/π, the midpoint of [`alpha_deg_enclosure`]
/// (print it by its enclosure: `outputs::accuracy::alpha_text`).
pub fn alpha_deg(u: &RealAlg) -> f64 {
    alpha_deg_enclosure(u).mid()
}

/// An interval of degrees holding the exact α = asin(√u)·180/π of an exact u ∈ [0, 1]:
/// u enclosed in f64 ([`RealAlg::f64_enclosure`]), then
/// [`F64Interval::sin2_to_degrees`] (its model of asin and of the conversion).
pub fn alpha_deg_enclosure(u: &RealAlg) -> F64Interval {
    u.f64_enclosure().sin2_to_degrees()
}

/// [`alpha_deg_enclosure`] as a value and an absolute bound (midpoint, radius).
pub fn alpha_deg_bounded(u: &RealAlg) -> (f64, f64) {
    let e = alpha_deg_enclosure(u);
    (e.mid(), e.radius())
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
