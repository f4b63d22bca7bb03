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
use super::f64_interval::F64Interval;
use super::field::Ring;
use super::poly::Poly;
use super::ratfunc::RatFunc;
use super::resultant::value_polynomial;
use super::tower::Surd;
use super::tower_roots::norm_to_q;
use crate::algebra::rational::horner_at_rational;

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

/// p(u) exactly at a rational u, for p over the tower: p = A + B·r split at its top level
/// r = √d (coefficient by coefficient), p(u) = A(u) + B(u)·r recursively, and each
/// polynomial over Q evaluated with integers, u = n/d:
/// Σ aᵢuⁱ = (Σ âᵢ nⁱ d^(k−i))/(L·d^k) with âᵢ = L·aᵢ (L the lcm of the denominators),
/// reduced once; no gcd per step of Horner's rule, as the tower's own evaluation
/// takes one in every coordinate.
///
/// ```
/// use redimu::algebra::{tower_eval::poly_at_rational, Poly, Surd, Tower, Ring};
/// use num_rational::BigRational;
/// let mut t = Tower::new();
/// let r2 = t.sqrt(&Surd::int(2)).unwrap();
/// let p = Poly::new(vec![Surd::frac(1, 3), r2.clone(), Surd::one()]); // u² + √2·u + 1/3
/// let u = BigRational::new(2.into(), 7.into());
/// assert_eq!(poly_at_rational(&p, &u), p.eval(&Surd::Rat(u.clone())));
/// ```
pub fn poly_at_rational(p: &Poly<Surd>, u: &num_rational::BigRational) -> Surd {
    match split_top(p) {
        None => Surd::Rat(rational_poly_at(p.coeffs(), u)),
        Some((a, b, root)) => poly_at_rational(&a, u) + &(poly_at_rational(&b, u) * &root),
    }
}

/// An enclosure of p(u) at a rational u with no tower arithmetic: the split of
/// [`poly_at_rational`], each polynomial over Q evaluated exactly with integers and its
/// value enclosed ([`F64Interval::enclose`]), then A(u) + B(u)·r in outward-rounded
/// intervals with r enclosed from its own rounding. `None` where a value lies outside
/// the normal f64 range.
pub fn poly_enclosure_at_rational(
    p: &Poly<Surd>,
    u: &num_rational::BigRational,
) -> Option<F64Interval> {
    let Some((a, b, root)) = split_top(p) else {
        return F64Interval::enclose(&Surd::Rat(rational_poly_at(p.coeffs(), u)));
    };
    let (ea, eb) = (
        poly_enclosure_at_rational(&a, u)?,
        poly_enclosure_at_rational(&b, u)?,
    );
    Some(ea.add(&eb.mul(&F64Interval::enclose(&root)?)))
}

/// The split of p over its top square root r (the root of greatest depth among its
/// coefficients): p = A + B·r with A, B over the tower below r; `None` when every
/// coefficient is rational.
fn split_top(p: &Poly<Surd>) -> Option<(Poly<Surd>, Poly<Surd>, Surd)> {
    let top = p.coeffs().iter().max_by_key(|c| c.depth());
    let root = top.and_then(Surd::top_root)?;
    let depth = root.depth();
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for c in p.coeffs() {
        match c.top_parts().filter(|_| c.depth() == depth) {
            Some((x, y, _)) => {
                a.push(x);
                b.push(y);
            }
            None => {
                a.push(c.clone());
                b.push(Surd::zero());
            }
        }
    }
    Some((Poly::new(a), Poly::new(b), root))
}

/// Σ cᵢuⁱ for rational cᵢ (as [`Surd::Rat`]) at a rational u ([`horner_at_rational`]).
fn rational_poly_at(c: &[Surd], u: &num_rational::BigRational) -> num_rational::BigRational {
    let q: Vec<&num_rational::BigRational> = c
        .iter()
        .map(|x| x.as_rational().expect("a rational coefficient"))
        .collect();
    horner_at_rational(&q, u)
}
