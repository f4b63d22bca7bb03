//! Mission reliability: the probability P(t) that the array still determines the three
//! body axes at time t (units of t0), for any failure rates.
//!
//! With λⱼ the failure rate of sensor j, sensor j works at t with probability e^(−λⱼt),
//! independently. Over the sets T of kept sensors that span,
//! P(t) = Σ_T c_T e^(−λ_T t), λ_T = Σ_{j∈T} λⱼ, with c_T from the Möbius transform of
//! the working indicator ([`super::analyze`]); for equal rates λ it is P(R) at
//! R = e^(−λt). Terms with the same λ_T are merged, so P(t) = Σ_k c_k e^(−r_k t) with
//! distinct exact rates r_k, and MTTF = ∫₀^∞ P(t) dt = Σ_k c_k / r_k.
//!
//! # Examples
//! ```
//! use redimu::algebra::{Poly, Q};
//! use redimu::analyses::mission::Mission;
//! // 5S: P(R) = 6R⁵ − 15R⁴ + 10R³, unit rates; MTTF = 47/60.
//! let p = Poly::new(vec![Q::int(0), Q::int(0), Q::int(0), Q::int(10), Q::int(-15), Q::int(6)]);
//! let m = Mission::from_polynomial(&p, &Q::int(1));
//! assert_eq!(m.to_string(), "10*exp(-3*t) - 15*exp(-4*t) + 6*exp(-5*t)");
//! assert_eq!(m.mttf().unwrap(), Q::frac(47, 60));
//! let (p1, err) = m.at(1.0);
//! assert!((p1 - (10.0 * (-3f64).exp() - 15.0 * (-4f64).exp() + 6.0 * (-5f64).exp())).abs() <= err);
//! ```

use crate::algebra::Poly;
use crate::algebra::{Field, OrderedField, Ring, ToF64, Q};
use std::fmt;

/// P(t) = Σ_k c_k e^(−r_k t), rates distinct and increasing, no zero coefficient.
#[derive(Clone, Debug, PartialEq)]
pub struct Mission {
    /// (c_k, r_k).
    pub terms: Vec<(Q, Q)>,
}

impl Mission {
    /// From (coefficient, rate) pairs: equal rates merged, zero coefficients dropped.
    pub fn from_terms(terms: impl IntoIterator<Item = (Q, Q)>) -> Mission {
        let mut all: Vec<(Q, Q)> = terms.into_iter().collect();
        all.sort_by(|a, b| a.1.cmp(&b.1));
        let mut out: Vec<(Q, Q)> = Vec::new();
        for (c, r) in all {
            match out.last_mut() {
                Some(last) if last.1 == r => last.0 = last.0.clone() + &c,
                _ => out.push((c, r)),
            }
        }
        out.retain(|(c, _)| !c.is_zero());
        Mission { terms: out }
    }

    /// P(R) at R = e^(−λt): the term a_k R^k is a_k e^(−kλ t).
    pub fn from_polynomial(p: &Poly<Q>, lambda: &Q) -> Mission {
        Mission::from_terms(
            p.coeffs()
                .iter()
                .enumerate()
                .map(|(k, a)| (a.clone(), Q::int(k as i64) * lambda)),
        )
    }

    /// MTTF = Σ c_k / r_k (an error if some rate is 0: P(t) does not tend to 0).
    pub fn mttf(&self) -> crate::algebra::Result<Q> {
        let mut t = Q::zero();
        for (c, r) in &self.terms {
            t = t + &c.div(r)?;
        }
        Ok(t)
    }

    /// P(t) in f64 and a bound on its absolute error: each term c_k e^(−r_k t) is
    /// formed with at most 4 roundings (c_k, r_k·t, exp, the product; exp within 1 ulp),
    /// and the sum of K terms adds K more, so |error| ≤ (K + 5)·ε·Σ|c_k e^(−r_k t)|.
    pub fn at(&self, t: f64) -> (f64, f64) {
        let mut sum = 0.0;
        let mut abs = 0.0;
        for (c, r) in &self.terms {
            let x = c.to_f64() * (-(r.to_f64() * t)).exp();
            sum += x;
            abs += x.abs();
        }
        let k = self.terms.len() as f64;
        (sum, (k + 5.0) * f64::EPSILON * abs * 1.01)
    }
}

impl fmt::Display for Mission {
    /// `10*exp(-3*t) - 15*exp(-4*t) + 6*exp(-5*t)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.terms.is_empty() {
            return write!(f, "0");
        }
        for (i, (c, r)) in self.terms.iter().enumerate() {
            let neg = OrderedField::signum(c) < 0;
            let a = if neg { -c.clone() } else { c.clone() };
            let sep = match (i, neg) {
                (0, false) => "",
                (0, true) => "-",
                (_, false) => " + ",
                (_, true) => " - ",
            };
            let coef = if a == Q::one() {
                String::new()
            } else {
                format!("{a}*")
            };
            if r.is_zero() {
                write!(f, "{sep}{a}")?;
            } else {
                write!(f, "{sep}{coef}exp(-{r}*t)")?;
            }
        }
        Ok(())
    }
}
