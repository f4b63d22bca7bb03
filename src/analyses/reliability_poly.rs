//! What is read off a reliability polynomial P(R) = Σ a_k R^k: its factored
//! form, its mean time to failure, its value at a time, and its comparison
//! with another on [0, 1].
//!
//! * MTTF (eqs 23–24): with R = e^(−t/t0), ∫₀^∞ R^k dt = t0/k, so
//!   MTTF = t0 · Σ_k a_k / k (finite only when a₀ = P(0) = 0).
//! * Factored form: P = κ · R^a · (1 − R)^b · Π ℓᵢ^{mᵢ} · Q, the ℓᵢ integer
//!   linear factors of the other rational roots (found as [`RealAlg`]), Q the
//!   integer primitive rest, each factor signed to be positive at R = 1/2.
//!
//! # Examples
//! ```
//! use redimu::analyses::reliability_poly::{factor, mttf};
//! use redimu::algebra::{Poly, Q};
//! let p2: Poly<Q> = Poly::from_ints(&[0, 0, 0, 4, -3]); // R³(4 − 3R)
//! assert_eq!(factor(&p2).unwrap().to_string(), "R^3*(4 - 3*R)");
//! assert_eq!(mttf(&p2).unwrap(), Q::frac(7, 12)); // 1/3 + 1/4
//! ```

use crate::algebra::algebraic::primitive_integer;
use crate::algebra::interval_sign::{sign_pattern, unit_interval, SignPattern};
use crate::algebra::{AlgebraError, Field, Poly, RealAlg, Result, Ring, ToF64, Q};
use num_rational::BigRational;
use num_traits::Signed;
use std::fmt;

/// P = constant · R^r_power · (1 − R)^one_minus_r_power · Π linear · rest.
#[derive(Clone, Debug)]
pub struct Factored {
    /// κ.
    pub constant: Q,
    /// The power of R.
    pub r_power: u32,
    /// The power of 1 − R.
    pub one_minus_r_power: u32,
    /// The other rational roots: (root, integer linear factor, multiplicity).
    pub linear: Vec<(RealAlg, Poly<Q>, u32)>,
    /// The rest, integer and primitive, without rational roots (1 when none).
    pub rest: Poly<Q>,
}

fn int_primitive(p: &Poly<Q>) -> Poly<Q> {
    let ints = primitive_integer(p);
    let q = Poly::new(
        ints.into_iter()
            .map(|c| Q(BigRational::from_integer(c)))
            .collect(),
    );
    if q.eval(&Q::frac(1, 2)).0.is_negative() {
        -q
    } else {
        q
    }
}

/// The factored form of P as text in R (the expanded form where it does not
/// factor over Q).
pub fn factored_text(p: &Poly<Q>) -> String {
    factor(p)
        .map(|f| f.to_string())
        .unwrap_or_else(|_| p.fmt_var("R"))
}

/// The factored form of P (for P = 0, the constant 0).
pub fn factor(p: &Poly<Q>) -> Result<Factored> {
    if p.is_zero() {
        return Ok(Factored {
            constant: Q::zero(),
            r_power: 0,
            one_minus_r_power: 0,
            linear: vec![],
            rest: Poly::one(),
        });
    }
    let mut rest = p.clone();
    let mut r_power = 0;
    while rest.coeff(0).is_zero() {
        rest = rest.exact_div(&Poly::x())?;
        r_power += 1;
    }
    let one_minus_r: Poly<Q> = Poly::from_ints(&[1, -1]);
    let mut one_minus_r_power = 0;
    while !rest.is_constant() && rest.eval(&Q::one()).is_zero() {
        rest = rest.exact_div(&one_minus_r)?;
        one_minus_r_power += 1;
    }
    let mut linear = Vec::new();
    if !rest.is_constant() {
        for root in RealAlg::roots_of(&rest)? {
            let Some(q) = root.as_rational() else {
                continue;
            };
            let l = int_primitive(&Poly::new(vec![Q(-q), Q::one()]));
            let mut m = 0;
            while let Ok(d) = rest.exact_div(&l) {
                rest = d;
                m += 1;
            }
            linear.push((root, l, m));
        }
    }
    let (constant, rest) = if rest.is_constant() {
        (rest.coeff(0), Poly::one())
    } else {
        let prim = int_primitive(&rest);
        (
            rest.lead()
                .expect("nonconstant")
                .div(prim.lead().expect("nonconstant"))?,
            prim,
        )
    };
    Ok(Factored {
        constant,
        r_power,
        one_minus_r_power,
        linear,
        rest,
    })
}

/// An integer polynomial in R, lowest degree first: `20 - 45*R + 36*R^2`.
pub fn ascending(p: &Poly<Q>, var: &str) -> String {
    let mut out = String::new();
    for (k, a) in p.coeffs().iter().enumerate() {
        if a.is_zero() {
            continue;
        }
        let neg = a.0.is_negative();
        let mag = Q(a.0.abs());
        let power = match k {
            0 => String::new(),
            1 => var.to_string(),
            _ => format!("{var}^{k}"),
        };
        let term = if k == 0 {
            mag.to_string()
        } else if mag.is_one() {
            power
        } else {
            format!("{mag}*{power}")
        };
        match (out.is_empty(), neg) {
            (true, true) => out.push('-'),
            (true, false) => {}
            (false, true) => out.push_str(" - "),
            (false, false) => out.push_str(" + "),
        }
        out.push_str(&term);
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

impl fmt::Display for Factored {
    /// In the expression syntax with variable R, e.g. `R^3*(2 - R)^2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let pw = |base: String, e: u32| match e {
            1 => base,
            _ => format!("{base}^{e}"),
        };
        let mut parts = Vec::new();
        if self.r_power > 0 {
            parts.push(pw("R".into(), self.r_power));
        }
        if self.one_minus_r_power > 0 {
            parts.push(pw("(1 - R)".into(), self.one_minus_r_power));
        }
        for (_, l, m) in &self.linear {
            parts.push(pw(format!("({})", ascending(l, "R")), *m));
        }
        if !self.rest.is_constant() {
            parts.push(format!("({})", ascending(&self.rest, "R")));
        }
        let c = &self.constant;
        let body = parts.join("*");
        if body.is_empty() {
            write!(f, "{c}")
        } else if c.is_one() {
            write!(f, "{body}")
        } else if (-c.clone()).is_one() {
            write!(f, "-{body}")
        } else {
            write!(f, "{c}*{body}")
        }
    }
}

/// MTTF/t0 = ∫₀^∞ P(e^(−τ)) dτ = Σ_k a_k/k; an error when P(0) ≠ 0.
pub fn mttf(p: &Poly<Q>) -> Result<Q> {
    if !p.coeff(0).is_zero() {
        return Err(AlgebraError::Domain {
            message: format!(
                "P(0) = {} ≠ 0: the system never fails and its MTTF is infinite",
                p.coeff(0)
            ),
        });
    }
    let mut acc = Q::zero();
    for (k, a) in p.coeffs().iter().enumerate().skip(1) {
        acc = acc + &(a.clone() * &Q::frac(1, k as i64));
    }
    Ok(acc)
}

/// P(e^(−t/t0)) in f64, at τ = t/t0.
pub fn at_time(p: &Poly<Q>, tau: f64) -> f64 {
    let r = (-tau).exp();
    p.coeffs()
        .iter()
        .rev()
        .fold(0.0, |acc, a| acc * r + a.to_f64())
}

/// P ≥ Q on [0, 1] decided exactly: the sign pattern of P − Q.
#[derive(Clone, Debug)]
pub struct Comparison {
    /// P − Q.
    pub difference: Poly<Q>,
    /// Its roots in [0, 1] and signs between them.
    pub pattern: SignPattern,
}

impl Comparison {
    /// P ≥ Q on [0, 1].
    pub fn ge(&self) -> bool {
        self.pattern.nonnegative()
    }
    /// P > Q on (0, 1).
    pub fn gt_inside(&self) -> bool {
        self.pattern.positive_inside()
    }
    /// P = Q identically.
    pub fn identical(&self) -> bool {
        self.pattern.zero
    }
    /// The points of [0, 1] where P = Q, as strings (empty when identical).
    pub fn equal_at(&self) -> Vec<String> {
        self.pattern.roots.iter().map(|r| r.to_string()).collect()
    }
}

/// Compares P with Q on [0, 1].
pub fn compare(p: &Poly<Q>, q: &Poly<Q>) -> Result<Comparison> {
    let d = p.clone() - q;
    let (lo, hi) = unit_interval();
    Ok(Comparison {
        pattern: sign_pattern(&d, &lo, &hi)?,
        difference: d,
    })
}

/// Σ_S R^|S| (1 − R)^(n − |S|) over working sets S, from their sizes.
pub fn from_working_sizes(n: usize, sizes: impl IntoIterator<Item = usize>) -> Poly<Q> {
    let mut count = vec![0i64; n + 1];
    for k in sizes {
        count[k] += 1;
    }
    let one_minus: Poly<Q> = Poly::from_ints(&[1, -1]);
    count
        .iter()
        .enumerate()
        .filter(|(_, &w)| w != 0)
        .fold(Poly::zero(), |acc, (k, &w)| {
            let t = Poly::monomial(Q::int(w), k) * &one_minus.pow((n - k) as u32);
            acc + &t
        })
}

/// Σ_{i=k}^{n} 1/i, the MTTF/t0 of a k-out-of-n system.
pub fn harmonic_tail(k: usize, n: usize) -> Q {
    (k.max(1)..=n).fold(Q::zero(), |acc, i| acc + &Q::frac(1, i as i64))
}
