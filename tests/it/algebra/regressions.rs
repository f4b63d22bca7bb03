//! The bugs these tests found, one test each.

use num_bigint::BigInt;
use num_rational::BigRational;
use redimu::algebra::{parse_real_alg, Poly, RealAlg, Q};
use std::cmp::Ordering;

fn q(n: i64, d: i64) -> BigRational {
    BigRational::new(BigInt::from(n), BigInt::from(d))
}

/// `RealAlg::cmp_rational` had its two answers swapped for a rational
/// strictly inside the isolating interval: ∛2 (isolated in (−3, 3)) compared
/// below 0, and `root(x^2 - 2, -2, 2)` was accepted as naming one root.
/// Found by `real_algebraic_numbers` and `root_intervals_with_zero_or_two_roots`.
#[test]
fn real_alg_compares_with_a_rational_inside_its_interval() {
    let p: Poly<Q> = Poly::from_ints(&[-2, 0, 0, 1]);
    let r = &RealAlg::roots_of(&p).unwrap()[0];
    assert!(r.interval().lo < q(0, 1) && r.interval().hi > q(2, 1));
    for (x, want) in [
        (q(0, 1), Ordering::Greater),
        (q(5, 4), Ordering::Greater),
        (q(13, 10), Ordering::Less),
        (q(2, 1), Ordering::Less),
    ] {
        assert_eq!(r.cmp(&RealAlg::from_rational(&x)), want, "∛2 vs {x}");
    }
    assert!(parse_real_alg("root(x^2 - 2, -2, 2)").is_err());
    assert_eq!(
        parse_real_alg("root(x^2 - 2, 1, 2)").unwrap().to_string(),
        "sqrt(2)"
    );
    assert_eq!(
        parse_real_alg("root(x^2 - 2, -2, 1)").unwrap().to_string(),
        "-sqrt(2)"
    );
}

/// `root(P, q, q)` names the rational root q itself (documented in
/// `RealAlg::from_interval`), also when isolation did not land on q exactly.
#[test]
fn root_with_equal_bounds_names_the_rational_root() {
    assert_eq!(
        parse_real_alg("root(x^2 - 1, 1, 1)").unwrap().to_string(),
        "1"
    );
    assert_eq!(
        parse_real_alg("root(3*x - 1, 1/3, 1/3)")
            .unwrap()
            .to_string(),
        "1/3"
    );
    assert!(parse_real_alg("root(3*x - 1, 1/2, 1/2)").is_err());
}

/// The minimiser's speed-ups (issue 13) must not change a result. `simplest_between`
/// (now a continued fraction on integers): the fraction with the least denominator
/// in [lo, hi], checked against every denominator below it, on a seeded set of
/// intervals of both signs and of points.
#[test]
fn simplest_between_has_the_least_denominator() {
    use redimu::algebra::algebraic::simplest_between;
    let mut x: u64 = 296;
    let mut next = |m: i64| {
        x = x
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((x >> 33) as i64 % m) - m / 2
    };
    for _ in 0..400 {
        let (a, b) = (
            q(next(2000), 1 + next(600).abs()),
            q(next(2000), 1 + next(600).abs()),
        );
        let (lo, hi) = if a <= b { (a, b) } else { (b, a) };
        let s = simplest_between(&lo, &hi);
        assert!(lo <= s && s <= hi, "{s} outside [{lo}, {hi}]");
        let d: i64 = s.denom().try_into().unwrap();
        for e in 1..d {
            let e = BigInt::from(e);
            // the least numerator with n/e ≥ lo
            let n = (lo.clone() * BigRational::from_integer(e.clone())).ceil();
            assert!(
                n / BigRational::from_integer(e.clone()) > hi,
                "[{lo}, {hi}]: a denominator {e} below {s}'s"
            );
        }
    }
}

/// `Poly::refine` (now on integers over D·2^k) gives the intervals of halving
/// (lo + hi)/2 step by step, as before.
#[test]
fn refine_is_plain_bisection() {
    let half = q(1, 2);
    for (c, lo, hi) in [
        (vec![-2, 0, 1], q(1, 1), q(2, 1)),
        (vec![-2, 0, 0, 1], q(-3, 1), q(3, 1)),
        (vec![1, -7, 0, 3], q(1, 3), q(2, 3)),
        (vec![-1, 0, 0, 0, 0, 4], q(1, 7), q(5, 3)),
    ] {
        let p: Poly<Q> = Poly::from_ints(&c);
        let iv = redimu::algebra::RootInterval { lo, hi };
        for k in [1i64, 3, 40, 200] {
            let w = q(1, 1) / BigRational::from_integer(BigInt::from(2).pow(k as u32));
            let got = p.refine(&iv, &w);
            let mut want = iv.clone();
            let slo = p.sign_at(&want.lo);
            while want.width() > w {
                let mid = (&want.lo + &want.hi) * &half;
                match p.sign_at(&mid) {
                    0 => {
                        want = redimu::algebra::RootInterval {
                            lo: mid.clone(),
                            hi: mid,
                        };
                        break;
                    }
                    s if s == slo => want.lo = mid,
                    _ => want.hi = mid,
                }
            }
            assert_eq!(got, want, "{c:?} to 2^-{k}");
        }
    }
}

/// `no_small_factors` proves only what holds: (x² − 2)(x³ − 3x − 1)·x has a
/// rational root, so no prime may prove otherwise; x⁵ − x − 1 (irreducible) has
/// neither factor.
#[test]
fn modular_proofs_hold() {
    use redimu::algebra::modular::no_small_factors;
    let ints = |c: &[i64]| c.iter().map(|&x| BigInt::from(x)).collect::<Vec<_>>();
    let p = Poly::<Q>::from_ints(&[-2, 0, 1]) * &Poly::from_ints(&[-1, -3, 0, 1]);
    let p = p * &Poly::from_ints(&[0, 1]);
    let c: Vec<BigInt> = p.coeffs().iter().map(|x| x.0.to_integer()).collect();
    let r = no_small_factors(&c);
    assert!(!r.linear && !r.quadratic);
    let r = no_small_factors(&ints(&[-1, -1, 0, 0, 0, 1]));
    assert!(r.linear && r.quadratic);
}
