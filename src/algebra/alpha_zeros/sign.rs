//! The exact sign of an element of Q[u][s, c] at an algebraic u ∈ (0, 1)
//! (parent module doc), and tower-constant multiples of such elements.

use crate::algebra::algebraic::RealAlg;
use crate::algebra::alpha::AlphaPoly;
use crate::algebra::error::{AlgebraError, Result};
use crate::algebra::field::{Field, Ring};
use crate::algebra::poly::Poly;
use crate::algebra::rational::Q;
use crate::algebra::tower::{sign_with_root, Surd};
use std::cmp::Ordering;

/// The exact sign of `x` at the angle α ∈ (0°, 90°) with sin²α = `u`
/// (s, c > 0; module doc); an error unless 0 < u < 1.
pub fn sign_at_u(x: &AlphaPoly<Q>, u: &RealAlg) -> Result<i32> {
    let zero = RealAlg::from_rational(&Q::zero().0);
    let one = RealAlg::from_rational(&Q::one().0);
    if u.cmp(&zero) != Ordering::Greater || u.cmp(&one) != Ordering::Less {
        return Err(AlgebraError::Domain {
            message: format!("u = {u} is not in (0, 1): no angle in (0°, 90°)"),
        });
    }
    Ok(sign_at(x, u))
}

/// sign x at u ∈ (0, 1): x = a + b·r with r = c (or r = s when x has no c,
/// or x ∈ Q[u]), by [`sign_with_root`] with a² − b²r² = x·x(r → −r).
fn sign_at(x: &AlphaPoly<Q>, u: &RealAlg) -> i32 {
    let [a0, a1, a2, a3] = x.parts();
    let (a, b, conj) = if !(a2.is_zero() && a3.is_zero()) {
        // x = a + b·c with a = a₀ + a₁s, b = a₂ + a₃s
        let z = Poly::zero();
        let a = AlphaPoly::new(a0.clone(), a1.clone(), z.clone(), z.clone());
        (
            a,
            AlphaPoly::new(a2.clone(), a3.clone(), z.clone(), z),
            x.flip_c(),
        )
    } else if !a1.is_zero() {
        // x = a₀ + a₁·s
        let (a, b) = (AlphaPoly::scalar(a0.clone()), AlphaPoly::scalar(a1.clone()));
        (a, b, x.flip_s())
    } else {
        return u.sign_of(a0);
    };
    sign_with_root(sign_at(&a, u), sign_at(&b, u), || {
        sign_at(&(x.clone() * &conj), u)
    })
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
