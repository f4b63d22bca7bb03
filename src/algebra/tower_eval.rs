//! Values of a rational function with tower coefficients at the real roots of a
//! polynomial over the same tower, exactly.
//!
//! For A over the tower K = Q(√d₁)…(√d_L), square-free, and f = N/D over K with D ≠ 0
//! at the roots of A, the values f(θ) at the roots θ of A are the roots of
//!
//! R(y) = ∏_{A(θ')=0} (N(θ') − y·D(θ')) = res_u(A, N − y·D)/lc(A)^deg(N − yD) ∈ K\[y\],
//!
//! a polynomial of degree at most deg A in y, recovered from its values at deg A + 1
//! integers (each resultant over K). Its norm down to Q ([`norm_to_q`]) vanishes at
//! every f(θ); which of its real roots is f(θ) is decided, for each θ, as in
//! [`RealAlg::eval_ratfunc`] (the rational case): by rigorous enclosures of f, its
//! coefficients enclosed by [`enclose_surd`], on ever finer isolating intervals of θ.
//! One R serves every root of A.

use super::algebraic::RealAlg;
use super::alpha_zeros::enclose_surd;
use super::error::{AlgebraError, Result};
use super::poly::Poly;
use super::ratfunc::RatFunc;
use super::resultant::value_polynomial;
use super::tower::Surd;
use super::tower_roots::norm_to_q;

/// f(θ) exactly at each θ of `roots`, real roots of the square-free `a` over the tower;
/// an error when D vanishes at one of them.
///
/// ```
/// use redimu::algebra::{parse_real_alg, parse_surd, Poly, RatFunc, Ring, Surd, Tower};
/// use redimu::algebra::tower_eval::values_at_roots;
/// let mut t = Tower::new();
/// let r2 = parse_surd("sqrt(2)", &mut t).unwrap();
/// // f(u) = √2·u + 1 at the root u = 1/2 of 2u − 1: 1 + √2/2
/// let f = RatFunc::poly(Poly::new(vec![Surd::one(), r2]));
/// let a = Poly::new(vec![Surd::from_int(-1), Surd::from_int(2)]);
/// let v = values_at_roots(&a, &f, &[parse_real_alg("1/2").unwrap()]).unwrap();
/// assert!((v[0].to_f64() - (1.0 + 0.5f64.sqrt())).abs() < 1e-15);
/// ```
pub fn values_at_roots(
    a: &Poly<Surd>,
    f: &RatFunc<Surd>,
    roots: &[RealAlg],
) -> Result<Vec<RealAlg>> {
    if roots.is_empty() {
        return Ok(Vec::new());
    }
    let (n, d) = (f.numer(), f.denom());
    let r = value_polynomial(a, n, d)?;
    if r.is_zero() {
        return Err(AlgebraError::Domain {
            message: "a tower rational function at one of its poles".into(),
        });
    }
    let candidates = RealAlg::roots_of(&norm_to_q(&r))?;
    roots
        .iter()
        .map(|theta| {
            theta
                .identify(&candidates, |x| {
                    x.horner(n.coeffs(), enclose_surd)
                        .div(&x.horner(d.coeffs(), enclose_surd))
                })
                .map(|i| candidates[i].clone())
        })
        .collect()
}
