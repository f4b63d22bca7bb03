//! Tests of the exact engine (`src/algebra`).
//!
//! * `gen`: reproducible quickcheck properties (fixed, printed seed; recipes
//!   that shrink);
//! * `structs`: the `Valid` invariant of each structure and its generators;
//! * `props`, `roots`: the generic laws, written once, run below for Q,
//!   Q(√2, √3), Q(√5, sin 72°), polynomials, rational functions and the α-ring;
//! * `identities`: the paper's trigonometric identities and tower facts;
//! * `descartes`: Descartes isolation against Sturm's, on random polynomials;
//! * `bad_input`: every refused input is a typed error, never a panic;
//! * `regressions`: the bugs these tests found.

mod bad_input;
mod descartes;
pub(crate) mod gen;
mod identities;
mod props;
mod regressions;
mod roots;
mod structs;

use gen::{check, ensure, Draws};
use num_rational::BigRational;
use props::{field_axioms, ordered_field_props, poly_props, ring_axioms};
use redimu::algebra::expr::{eval_poly_q, eval_ratfunc_q};
use redimu::algebra::{
    parse, parse_alpha, parse_surd, Alpha, AlphaPoly, Field, RatFunc, Ring, Surd, Q,
};
use structs::{gen_alpha, gen_poly, gen_q, gen_ratfunc, gen_surd, tower_2_3, tower_5_s72, Valid};

fn q_small(d: &mut Draws) -> Q {
    Q(d.rational(5, 4))
}

// ---- Q and the two towers ----

#[test]
fn field_axioms_q() {
    field_axioms("Q", 300, gen_q);
}

#[test]
fn field_axioms_q_sqrt2_sqrt3() {
    let (_t, basis) = tower_2_3();
    field_axioms("Q(√2, √3)", 200, move |d| gen_surd(d, &basis));
}

#[test]
fn field_axioms_q_sqrt5_sin72() {
    let (_t, basis) = tower_5_s72();
    field_axioms("Q(√5, sin 72°)", 150, move |d| gen_surd(d, &basis));
}

#[test]
fn exact_order_q() {
    ordered_field_props("Q", 300, gen_q);
}

#[test]
fn exact_order_q_sqrt2_sqrt3() {
    let (_t, basis) = tower_2_3();
    ordered_field_props("Q(√2, √3)", 200, move |d| gen_surd(d, &basis));
}

#[test]
fn exact_order_q_sqrt5_sin72() {
    let (_t, basis) = tower_5_s72();
    ordered_field_props("Q(√5, sin 72°)", 150, move |d| gen_surd(d, &basis));
}

// ---- polynomials and rational functions ----

#[test]
fn ring_axioms_poly_q() {
    ring_axioms("Q[x]", 150, |d| gen_poly(d, 5, &gen_q));
}

#[test]
fn ring_axioms_poly_q_sqrt5_sin72() {
    let (_t, basis) = tower_5_s72();
    ring_axioms("Q(√5, sin 72°)[x]", 40, move |d| {
        gen_poly(d, 3, &|d: &mut Draws| gen_surd(d, &basis))
    });
}

#[test]
fn poly_laws_q() {
    poly_props("Q", 150, 5, q_small);
}

#[test]
fn poly_laws_q_sqrt2_sqrt3() {
    let (_t, basis) = tower_2_3();
    poly_props("Q(√2, √3)", 30, 3, move |d| gen_surd(d, &basis));
}

#[test]
fn field_axioms_ratfunc_q() {
    field_axioms("Q(u)", 100, |d| gen_ratfunc(d, 3, &q_small));
}

// ---- the α-ring ----

#[test]
fn ring_axioms_alpha_poly_q() {
    ring_axioms("α-ring over Q[u]", 100, |d| {
        gen_alpha(d, &|d: &mut Draws| gen_poly(d, 3, &q_small))
    });
}

#[test]
fn field_axioms_alpha_q() {
    field_axioms("α-field over Q(u)", 50, |d| {
        gen_alpha(d, &|d: &mut Draws| gen_ratfunc(d, 2, &q_small))
    });
}

#[test]
fn field_axioms_alpha_q_sqrt5_sin72() {
    let (_t, basis) = tower_5_s72();
    field_axioms("α-field over Q(√5, sin 72°)(u)", 20, move |d| {
        let coef = |d: &mut Draws| gen_surd(d, &basis);
        gen_alpha(d, &|d: &mut Draws| gen_ratfunc(d, 2, &coef))
    });
}

/// The product table against evaluation at a rational angle
/// (sin α = 3/5, cos α = 4/5): evaluation is a ring homomorphism.
#[test]
fn alpha_evaluation_is_a_homomorphism() {
    check(
        "α-ring: eval_at(3/5, 4/5) is a homomorphism",
        150,
        48,
        |d| {
            let g = |d: &mut Draws| gen_alpha(d, &|d: &mut Draws| gen_poly(d, 3, &q_small));
            let (a, b): (AlphaPoly<Q>, AlphaPoly<Q>) = (g(d), g(d));
            let (s, c) = (Q::frac(3, 5), Q::frac(4, 5));
            let ev = |x: &AlphaPoly<Q>| x.eval_at(&s, &c);
            ensure(ev(&(a.clone() * &b)) == ev(&a) * &ev(&b), || {
                format!("({a})({b})")
            })?;
            ensure(ev(&(a.clone() + &b)) == ev(&a) + &ev(&b), || "sum".into())?;
            let n = a.norm();
            ensure(
                n == (a.clone() * &a.flip_c() * &a.flip_s() * &a.flip_s().flip_c())
                    .to_even()
                    .unwrap(),
                || "norm".into(),
            )?;
            // The rational-function form agrees, and inverts where it is defined.
            let af: Alpha<Q> = a.map(|p| RatFunc::poly(p.clone()));
            ensure(af.eval_at(&s, &c).unwrap() == ev(&a), || {
                "Alpha eval".into()
            })?;
            if !a.is_zero() && !ev(&a).is_zero() {
                let inv = af.inv().map_err(|e| e.to_string())?;
                if let Ok(x) = inv.eval_at(&s, &c) {
                    ensure(x * &ev(&a) == Q::one(), || format!("1/({a}) at (3/5, 4/5)"))?;
                }
            }
            Ok(())
        },
    );
}

// ---- printing then parsing ----

#[test]
fn print_parse_surd() {
    for (name, (t, basis)) in [
        ("Q(√2, √3)", tower_2_3()),
        ("Q(√5, sin 72°)", tower_5_s72()),
    ] {
        check(
            &format!("print → parse_surd: {name}"),
            150,
            32,
            move |d| {
                let x = gen_surd(d, &basis) * &gen_surd(d, &basis) + &gen_surd(d, &basis);
                let mut t2 = t.clone();
                let text = x.to_string();
                let back =
                    parse_surd(&text, &mut t2).map_err(|e| format!("parse_surd({text}): {e}"))?;
                ensure(back == x, || format!("{text} parses back as {back}"))?;
                ensure(t2.depth() == t.depth(), || {
                    format!("parsing {text} grew the tower")
                })
            },
        );
    }
}

#[test]
fn print_parse_poly_and_ratfunc_q() {
    check("print → eval_poly_q / eval_ratfunc_q", 200, 32, |d| {
        let p = gen_poly(d, 6, &gen_q);
        let text = p.to_string();
        let back = eval_poly_q(&parse(&text).map_err(|e| e.to_string())?, "x")
            .map_err(|e| format!("{text}: {e}"))?;
        ensure(back == p, || format!("{text} parses back as {back}"))?;
        let f = gen_ratfunc(d, 4, &gen_q);
        let text = f.to_string();
        let back = eval_ratfunc_q(&parse(&text).map_err(|e| e.to_string())?, "u")
            .map_err(|e| format!("{text}: {e}"))?;
        ensure(back == f, || format!("{text} parses back as {back}"))
    });
}

#[test]
fn print_parse_alpha() {
    let (t, basis) = tower_5_s72();
    check(
        "print → parse_alpha: α-field over Q(√5, sin 72°)(u)",
        60,
        48,
        move |d| {
            let coef = |d: &mut Draws| gen_surd(d, &basis);
            let x: Alpha<Surd> = gen_alpha(d, &|d: &mut Draws| gen_ratfunc(d, 3, &coef));
            x.valid()?;
            let mut t2 = t.clone();
            let text = x.to_string();
            let back =
                parse_alpha(&text, &mut t2).map_err(|e| format!("parse_alpha({text}): {e}"))?;
            ensure(back == x, || format!("{text} parses back as {back}"))?;
            ensure(t2.depth() == t.depth(), || {
                format!("parsing {text} grew the tower")
            })
        },
    );
    check("print → parse_alpha: α-field over Q(u)", 100, 48, |d| {
        let x: Alpha<Q> = gen_alpha(d, &|d: &mut Draws| gen_ratfunc(d, 3, &gen_q));
        let text = x.to_string();
        let mut t = redimu::algebra::Tower::new();
        let back = parse_alpha(&text, &mut t).map_err(|e| format!("parse_alpha({text}): {e}"))?;
        let want: Alpha<Surd> = x.map(|f| f.map(|q| Surd::Rat(q.0.clone())).unwrap());
        ensure(back == want, || format!("{text} parses back as {back}"))
    });
}

// ---- roots ----

#[test]
fn root_isolation_q() {
    roots::isolation_props("Q", 150, 6, |d| {
        Q(BigRational::new(d.small(3).into(), 32.into()))
    });
}

#[test]
fn root_isolation_q_sqrt5_sin72() {
    let (_t, basis) = tower_5_s72();
    roots::isolation_props("Q(√5, sin 72°)", 25, 4, move |d| {
        let k = d.below(4) as usize;
        basis[k].clone() * &Surd::frac(d.small(1), 32)
    });
}

#[test]
fn real_algebraic_numbers() {
    roots::real_alg_props(60);
}
