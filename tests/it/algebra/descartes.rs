//! Descartes' rule with the Vincent–Collins–Akritas bisection (`algebra::descartes`)
//! against Sturm isolation (`Poly::isolate_squarefree_roots`) on random polynomials.

use super::gen::{check, ensure};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use redimu::algebra::algebraic::primitive_integer;
use redimu::algebra::descartes::{real_roots, unit_roots};
use redimu::algebra::{Poly, RootInterval, Q};

fn ints(c: &[i64]) -> Vec<BigInt> {
    c.iter().map(|&x| BigInt::from(x)).collect()
}

fn as_poly(c: &[BigInt]) -> Poly<Q> {
    Poly::new(
        c.iter()
            .map(|x| Q(BigRational::from_integer(x.clone())))
            .collect(),
    )
}

/// Each interval isolates one root (sign change or exact root), and the count is
/// Sturm's.
fn agrees_with_sturm(c: &[BigInt]) -> bool {
    let p = as_poly(c);
    if p.is_constant() {
        return true;
    }
    let sf = p.squarefree_part();
    let ints = primitive_integer(&sf);
    let sturm = sf.isolate_squarefree_roots();
    let all = real_roots(&ints);
    let unit = unit_roots(&ints);
    let (zero, one) = (BigRational::zero(), BigRational::one());
    let sturm_unit = sturm
        .iter()
        .filter(|iv| {
            let x = (*iv).clone();
            let inside = |t: &BigRational| t > &zero && t < &one;
            if x.is_exact() {
                inside(&x.lo)
            } else {
                // Sturm's interval may straddle 0 or 1: count by the root itself.
                let r = sf.refine(&x, &BigRational::new(1.into(), BigInt::one() << 200usize));
                inside(&r.lo) && inside(&r.hi)
            }
        })
        .count();
    let isolates = |iv: &RootInterval| {
        if iv.is_exact() {
            sf.sign_at(&iv.lo) == 0
        } else {
            sf.sign_at(&iv.lo) * sf.sign_at(&iv.hi) < 0
                && sf.count_roots(&iv.lo, &iv.hi).ok() == Some(1)
        }
    };
    all.len() == sturm.len()
        && unit.len() == sturm_unit
        && all.iter().all(isolates)
        && unit.iter().all(isolates)
        && all.windows(2).all(|w| w[0].hi <= w[1].lo)
}

#[test]
fn exact_and_close_roots() {
    // (x − 1/2)(x − 1/2 − 2⁻³⁰)(x − 1/3)(x + 5)(x − 7)
    let p = as_poly(&ints(&[-1, 2]))
        * &as_poly(&[
            -(BigInt::from(1) << 29usize) - 1,
            BigInt::from(1) << 30usize,
        ])
        * &as_poly(&ints(&[-1, 3]))
        * &as_poly(&ints(&[5, 1]))
        * &as_poly(&ints(&[-7, 1]));
    let c = primitive_integer(&p);
    assert_eq!(unit_roots(&c).len(), 3);
    assert_eq!(real_roots(&c).len(), 5);
    assert!(agrees_with_sturm(&c));
    // Roots at the ends are outside (0, 1).
    assert!(unit_roots(&ints(&[0, -1, 1])).is_empty());
}

/// Random integer polynomials times linear factors with small rational roots (so that
/// roots fall in (0, 1), repeat, and land on dyadic midpoints): Descartes' intervals
/// isolate the roots Sturm's count, in (0, 1) and on the whole line.
#[test]
fn random_polynomials_agree_with_sturm() {
    check("descartes against sturm", 300, 24, |d| {
        let coeffs: Vec<BigInt> = (0..=d.below(8))
            .map(|_| BigInt::from(d.small(40)))
            .collect();
        let mut p = as_poly(&coeffs);
        if p.is_zero() {
            p = Poly::from_ints(&[1]);
        }
        for _ in 0..d.below(6) {
            let (a, b) = (d.small(9), 1 + d.below(8) as i64);
            p = p * &as_poly(&ints(&[-a, b]));
        }
        ensure(
            p.is_constant() || agrees_with_sturm(&primitive_integer(&p)),
            || format!("Descartes and Sturm disagree on {}", p.fmt_var("x")),
        )
    });
}
