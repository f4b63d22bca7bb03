//! The exact sign of an α-ring element at one angle α ∈ (0°, 90°) given by
//! an algebraic u = sin²α, and α-ring elements over a tower written as a
//! tower constant times an element with rational coefficients.
//!
//! With s = √u > 0 and c = √(1 − u) > 0, write x = A + B·c, A = a₀ + a₁s,
//! B = a₂ + a₃s. Then, as for any a + b√d with d > 0,
//!
//! sign(A + B·c) = sign A when sign A = sign B or B = 0, sign B when A = 0,
//! and otherwise sign A · sign(A² − B²(1 − u)),
//!
//! where A² − B²(1 − u) = p + q·s with p, q ∈ Q[u], whose sign follows by the
//! same rule from the signs of p, q and p² − q²u at u. Every sign at u is
//! [`RealAlg::sign_of`] of a polynomial over Q: exact.
//!
//! # Examples
//! ```
//! use redimu::algebra::{alpha_sign::sign_at_u, AlphaPoly, Q, RealAlg, Ring};
//! // c³ − s³ vanishes at α = 45° (u = 1/2) and is positive below it.
//! let (s, c) = (AlphaPoly::<Q>::s(), AlphaPoly::<Q>::c());
//! let x = c.pow(3) - &s.pow(3);
//! let half = RealAlg::from_rational(&Q::frac(1, 2).0);
//! assert_eq!(sign_at_u(&x, &half).unwrap(), 0);
//! let third = RealAlg::from_rational(&Q::frac(1, 3).0);
//! assert_eq!(sign_at_u(&x, &third).unwrap(), 1);
//! ```

use super::algebraic::RealAlg;
use super::alpha::AlphaPoly;
use super::error::{AlgebraError, Result};
use super::field::{Field, Ring};
use super::poly::Poly;
use super::rational::Q;
use super::tower::Surd;
use std::cmp::Ordering;

/// sign(p + q·√u) at u, from the signs of p, q and p² − q²u.
fn sign_p_plus_q_s(p: &Poly<Q>, q: &Poly<Q>, u: &RealAlg) -> i32 {
    let (sp, sq) = (u.sign_of(p), u.sign_of(q));
    if sq == 0 || sp == sq {
        return sp;
    }
    if sp == 0 {
        return sq;
    }
    let d = p.clone() * p - &(q.clone() * q * &Poly::x());
    sp * u.sign_of(&d)
}

/// The exact sign of `x` at the angle α ∈ (0°, 90°) with sin²α = `u`
/// (s, c > 0); an error unless 0 < u < 1.
pub fn sign_at_u(x: &AlphaPoly<Q>, u: &RealAlg) -> Result<i32> {
    let zero = RealAlg::from_rational(&Q::zero().0);
    let one = RealAlg::from_rational(&Q::one().0);
    if u.cmp(&zero) != Ordering::Greater || u.cmp(&one) != Ordering::Less {
        return Err(AlgebraError::Domain {
            message: format!("u = {u} is not in (0, 1): no angle in (0°, 90°)"),
        });
    }
    let [a0, a1, a2, a3] = x.parts();
    let sa = sign_p_plus_q_s(a0, a1, u);
    let sb = sign_p_plus_q_s(a2, a3, u);
    if sb == 0 || sa == sb {
        return Ok(sa);
    }
    if sa == 0 {
        return Ok(sb);
    }
    // A² − B²(1 − u) = p + q s.
    let uu = Poly::x();
    let w = Poly::constant(Q::one()) - &uu;
    let p = a0.clone() * a0 + &(a1.clone() * a1 * &uu)
        - &(w.clone() * &(a2.clone() * a2 + &(a3.clone() * a3 * &uu)));
    let q = (a0.clone() * a1 - &(w * &(a2.clone() * a3))).scale(&Q::int(2));
    Ok(sa * sign_p_plus_q_s(&p, &q, u))
}

/// `x = k · y` with k a nonzero tower constant and `y` over Q (k is the
/// first nonzero coefficient of `x`, so `y` has a coefficient 1); `None`
/// when no constant factor makes every coefficient rational, or x = 0.
pub fn rational_multiple(x: &AlphaPoly<Surd>) -> Option<(Surd, AlphaPoly<Q>)> {
    let k = x
        .parts()
        .iter()
        .flat_map(|p| p.coeffs().iter())
        .find(|c| !c.is_zero())?
        .clone();
    let ki = k.inv().ok()?;
    let conv = |p: &Poly<Surd>| -> Option<Poly<Q>> {
        p.coeffs()
            .iter()
            .map(|c| (c.clone() * &ki).as_rational().map(|q| Q(q.clone())))
            .collect::<Option<Vec<Q>>>()
            .map(Poly::new)
    };
    let [a0, a1, a2, a3] = x.parts();
    Some((
        k,
        AlphaPoly::new(conv(a0)?, conv(a1)?, conv(a2)?, conv(a3)?),
    ))
}
