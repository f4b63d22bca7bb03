//! The minimiser's enclosure route (`analyses::minimize`, past the budget of exact
//! values) against its exact route on random E_R²-like functions (the generator of
//! `examples/budget_grid.rs`, small): the enclosure holds the exact minimum and the
//! minimisers are the exact ones.

use crate::algebra::gen::{check, ensure};
use num_bigint::BigInt;
use num_rational::BigRational;
use redimu::algebra::{AlgebraError, Poly, RatFunc, RealAlg, Q};
use redimu::analyses::minimize::{minimize_unit, minimize_unit_with};
use std::cmp::Ordering;

#[test]
fn enclosures_hold_the_exact_minimum() {
    check("enclosure route against the exact route", 60, 24, |d| {
        // f = N/(u(1 − u)·D): N of degree k, D of degree k − 2, positive coefficients of
        // up to 6 bits, so f > 0 on (0, 1), f → ∞ at both ends, an interior minimum.
        let k = 2 + d.below(3) as usize;
        let mut coeff = || {
            Q(BigRational::from_integer(BigInt::from(
                1 + d.below(63) as i64,
            )))
        };
        let n = Poly::new((0..=k).map(|_| coeff()).collect());
        let den = Poly::new((0..=k - 2).map(|_| coeff()).collect()) * &Poly::from_ints(&[0, 1, -1]);
        let f = RatFunc::new(n, den).map_err(|e| e.to_string())?;
        let exact = minimize_unit(&f).map_err(|e| e.to_string())?;
        let enclosed = minimize_unit_with(&f, &mut |_| {
            Err(AlgebraError::Domain {
                message: "past the budget".into(),
            })
        });
        let Ok(enc) = enclosed else {
            // Only equal values may stay unseparated.
            return ensure(exact.minimizers.len() > 1, || {
                format!("f = {}: enclosures did not separate", f.fmt_var("u"))
            });
        };
        ensure(enc.minimizers == exact.minimizers, || {
            format!("f = {}: minimisers differ", f.fmt_var("u"))
        })?;
        match (&exact.min_value, &enc.min_enclosure) {
            (Some(v), Some(e)) => {
                let lo = RealAlg::from_rational(&e.lo);
                let hi = RealAlg::from_rational(&e.hi);
                ensure(
                    v.cmp(&lo) != Ordering::Less && v.cmp(&hi) != Ordering::Greater,
                    || format!("f = {}: {v} outside [{}, {}]", f.fmt_var("u"), e.lo, e.hi),
                )
            }
            (v, e) => ensure(
                v.is_none() == e.is_none() || v.is_some() && enc.min_value == *v,
                || {
                    format!(
                        "f = {}: one route found a minimum, the other not",
                        f.fmt_var("u")
                    )
                },
            ),
        }
    });
}
