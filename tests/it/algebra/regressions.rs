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
