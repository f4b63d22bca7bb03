//! Resultants over a field, and polynomials recovered from their values.
//!
//! res(a, b) = ∏ b(αᵢ)·lc(a)^deg b over the roots αᵢ of a; by Euclid,
//! res(a, b) = (−1)^(deg a·deg b) · lc(b)^(deg a − deg r) · res(b, r) with
//! r = a mod b, and res(a, c) = c^deg a for a constant c.

use super::error::{AlgebraError, Result};
use super::field::Field;
use super::poly::Poly;

/// The resultant of two polynomials over a field (zero when they share a root).
///
/// # Examples
/// ```
/// use redimu::algebra::{Poly, Q};
/// use redimu::algebra::resultant::resultant;
/// // res(x² − 2, x − 1) = (1 − 2)·… = −1
/// let a: Poly<Q> = Poly::from_ints(&[-2, 0, 1]);
/// let b: Poly<Q> = Poly::from_ints(&[-1, 1]);
/// assert_eq!(resultant(&a, &b), Q::int(-1));
/// ```
pub fn resultant<F: Field>(a: &Poly<F>, b: &Poly<F>) -> F {
    let (Some(da), Some(db)) = (a.degree(), b.degree()) else {
        return F::zero();
    };
    if db == 0 {
        return b.coeff(0).pow(da as u32);
    }
    if da == 0 {
        return a.coeff(0).pow(db as u32);
    }
    let r = a.divrem(b).expect("b is nonzero").1;
    let Some(dr) = r.degree() else {
        return F::zero();
    };
    let sign = if (da * db) % 2 == 1 {
        -F::one()
    } else {
        F::one()
    };
    sign * &b.lead().expect("nonzero").pow((da - dr) as u32) * &resultant(b, &r)
}

/// The polynomial of degree < n through n points (xᵢ, yᵢ) with distinct xᵢ
/// (Newton's divided differences).
pub fn interpolate<F: Field>(xs: &[F], ys: &[F]) -> Result<Poly<F>> {
    if xs.len() != ys.len() {
        return Err(AlgebraError::Domain {
            message: "interpolation needs as many values as points".into(),
        });
    }
    let n = xs.len();
    let mut coef: Vec<F> = ys.to_vec();
    for j in 1..n {
        for i in (j..n).rev() {
            let den = xs[i].clone() - &xs[i - j];
            coef[i] = (coef[i].clone() - &coef[i - 1]).div(&den)?;
        }
    }
    let mut p = Poly::zero();
    for i in (0..n).rev() {
        p = p * &Poly::new(vec![-xs[i].clone(), F::one()]) + &Poly::constant(coef[i].clone());
    }
    Ok(p)
}

/// The polynomial whose roots are the values N(θ)/D(θ) at the roots θ of `a`
/// (nonconstant, over any field): R(y) = ∏_{a(θ)=0} (N(θ) − y·D(θ)) =
/// res(a, N − y·D)/lc(a)^deg(N − y·D), whatever the degree of N − y·D,
/// interpolated from y = 0, 1, …, deg a.
pub fn value_polynomial<F: Field>(a: &Poly<F>, n: &Poly<F>, d: &Poly<F>) -> Result<Poly<F>> {
    let k = a.degree().unwrap_or(0);
    let lead = a.lead().ok_or_else(|| AlgebraError::Domain {
        message: "the value polynomial of the zero polynomial".into(),
    })?;
    let mut ys = Vec::with_capacity(k + 1);
    let mut vs = Vec::with_capacity(k + 1);
    for j in 0..=k as i64 {
        let y = F::from_int(j);
        let g = n.clone() - &d.scale(&y);
        let lc = lead.pow(g.degree().unwrap_or(0) as u32);
        ys.push(y);
        vs.push(resultant(a, &g).div(&lc)?);
    }
    interpolate(&ys, &vs)
}
