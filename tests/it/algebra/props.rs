//! Generic properties, written once and run for every structure
//! (feanor-math's `generic_tests` habit). Every result is checked with
//! [`Valid`] as it is made.

use super::gen::{check, ensure, Draws, PropResult};
use super::structs::Valid;
use num_rational::BigRational;
use redimu::algebra::{AlgebraError, Field, OrderedField, Poly, Ring};
use std::cmp::Ordering;

/// Checks the invariant of a result and hands it back.
fn v<T: Valid + std::fmt::Display>(x: T, what: &str) -> Result<T, String> {
    x.valid().map_err(|e| format!("after {what}: {e}"))?;
    Ok(x)
}

fn eq<T: PartialEq + std::fmt::Display>(x: &T, y: &T, law: &str) -> PropResult {
    ensure(x == y, || format!("{law}: {x} ≠ {y}"))
}

/// The commutative-ring laws for three elements.
pub fn ring_laws<R: Ring + Valid>(a: &R, b: &R, c: &R) -> PropResult {
    for x in [a, b, c] {
        x.valid().map_err(|e| format!("generated: {e}"))?;
    }
    let ab = v(a.clone() + b, "a+b")?;
    eq(
        &v(ab.clone() + c, "(a+b)+c")?,
        &v(a.clone() + &v(b.clone() + c, "b+c")?, "a+(b+c)")?,
        "+ associative",
    )?;
    eq(&ab, &v(b.clone() + a, "b+a")?, "+ commutative")?;
    let m = v(a.clone() * b, "a*b")?;
    eq(
        &v(m.clone() * c, "(ab)c")?,
        &v(a.clone() * &v(b.clone() * c, "bc")?, "a(bc)")?,
        "* associative",
    )?;
    eq(&m, &v(b.clone() * a, "b*a")?, "* commutative")?;
    let lhs = v(a.clone() * &v(b.clone() + c, "b+c")?, "a(b+c)")?;
    let rhs = v(m.clone() + &v(a.clone() * c, "ac")?, "ab+ac")?;
    eq(&lhs, &rhs, "distributive")?;
    eq(
        &v(a.clone() + &R::zero(), "a+0")?,
        a,
        "0 is the additive identity",
    )?;
    eq(
        &v(a.clone() * &R::one(), "a*1")?,
        a,
        "1 is the multiplicative identity",
    )?;
    ensure(v(a.clone() * &R::zero(), "a*0")?.is_zero(), || {
        "a·0 ≠ 0".into()
    })?;
    let neg = v(-a.clone(), "-a")?;
    ensure(v(a.clone() + &neg, "a+(-a)")?.is_zero(), || {
        format!("a + (−a) ≠ 0 for a = {a}")
    })?;
    eq(
        &v(a.clone() - b, "a-b")?,
        &v(a.clone() + &v(-b.clone(), "-b")?, "a+(-b)")?,
        "a − b = a + (−b)",
    )?;
    eq(
        &v(a.clone() + a, "a+a")?,
        &v(R::from_int(2) * a, "2a")?,
        "a + a = 2a",
    )?;
    eq(
        &v(a.pow(3), "a^3")?,
        &v(a.square() * a, "a²·a")?,
        "a³ = a²·a",
    )?;
    ensure(
        R::one().is_one() && !R::zero().is_one() && R::zero().is_zero(),
        || "0/1 tests".into(),
    )?;
    ensure(a.is_zero() == (*a == R::zero()), || {
        format!("is_zero disagrees with == 0 for {a}")
    })?;
    Ok(())
}

/// The field laws (ring laws, inverses, division by zero is an error).
pub fn field_laws<F: Field + Valid>(a: &F, b: &F, c: &F) -> PropResult {
    ring_laws(a, b, c)?;
    ensure(
        matches!(F::zero().inv(), Err(AlgebraError::DivisionByZero { .. })),
        || "0⁻¹ is not a DivisionByZero error".into(),
    )?;
    ensure(
        matches!(a.div(&F::zero()), Err(AlgebraError::DivisionByZero { .. })),
        || "a/0 is not a DivisionByZero error".into(),
    )?;
    for x in [a, b] {
        if !x.is_zero() {
            let xi = v(x.inv().map_err(|e| format!("inv of {x}: {e}"))?, "inv")?;
            ensure(v(x.clone() * &xi, "a·a⁻¹")?.is_one(), || {
                format!("a·a⁻¹ ≠ 1 for a = {x} (a⁻¹ = {xi})")
            })?;
        }
    }
    if !b.is_zero() {
        let q = v(a.div(b).map_err(|e| e.to_string())?, "a/b")?;
        eq(&v(q * b, "(a/b)·b")?, a, "(a/b)·b = a")?;
        if !a.is_zero() {
            let l = v((a.clone() * b).inv().unwrap(), "(ab)⁻¹")?;
            eq(
                &l,
                &(a.inv().unwrap() * &b.inv().unwrap()),
                "(ab)⁻¹ = a⁻¹b⁻¹",
            )?;
        }
    }
    Ok(())
}

/// Runs the ring laws on generated triples.
pub fn ring_axioms<R, G>(name: &str, tests: u64, gen: G)
where
    R: Ring + Valid,
    G: Fn(&mut Draws) -> R + 'static,
{
    check(&format!("ring axioms: {name}"), tests, 48, move |d| {
        let (a, b, c) = (gen(d), gen(d), gen(d));
        ring_laws(&a, &b, &c).map_err(|e| format!("{e}\n  a = {a}\n  b = {b}\n  c = {c}"))
    });
}

/// Runs the field laws on generated triples.
pub fn field_axioms<F, G>(name: &str, tests: u64, gen: G)
where
    F: Field + Valid,
    G: Fn(&mut Draws) -> F + 'static,
{
    check(&format!("field axioms: {name}"), tests, 48, move |d| {
        let (a, b, c) = (gen(d), gen(d), gen(d));
        field_laws(&a, &b, &c).map_err(|e| format!("{e}\n  a = {a}\n  b = {b}\n  c = {c}"))
    });
}

fn f64_sign(x: f64) -> i32 {
    if x > 0.0 {
        1
    } else if x < 0.0 {
        -1
    } else {
        0
    }
}

/// |to_f64(x) − x| ≤ bound·|x|, checked EXACTLY in the field, and the exact
/// sign agrees with the sign of the float.
pub fn f64_laws<F: OrderedField>(x: &F) -> PropResult {
    let f = x.to_f64();
    ensure(f.is_finite(), || format!("to_f64({x}) = {f}"))?;
    ensure(x.signum() == f64_sign(f), || {
        format!("signum({x}) = {} but to_f64 = {f:e}", x.signum())
    })?;
    let b = x.f64_rel_error_bound();
    ensure(b < 1e-6, || format!("bound {b} of {x} is useless"))?;
    let fq = F::from_rational(&BigRational::from_float(f).unwrap());
    let bq = F::from_rational(&BigRational::from_float(b).unwrap());
    let slack = bq * &x.abs() - &(x.clone() - &fq).abs();
    ensure(slack.signum() >= 0, || {
        format!("to_f64({x}) = {f:e} is off by more than {b:e} relatively")
    })?;
    // abs_upper_bound really bounds.
    let ub = F::from_rational(&x.abs_upper_bound());
    ensure((ub - &x.abs()).signum() >= 0, || {
        format!("abs_upper_bound({x}) < |x|")
    })
}

/// The laws of an exact order: a total order compatible with + and with
/// multiplication by positives; sign multiplicative; squares ≥ 0.
pub fn order_laws<F: OrderedField>(a: &F, b: &F, c: &F) -> PropResult {
    for x in [a, b, c] {
        f64_laws(x)?;
    }
    let (ab, bc, ac) = (a.cmp_exact(b), b.cmp_exact(c), a.cmp_exact(c));
    ensure(ab == b.cmp_exact(a).reverse(), || {
        "cmp not antisymmetric".into()
    })?;
    ensure((ab == Ordering::Equal) == (a == b), || {
        "cmp = Equal iff ==".into()
    })?;
    if ab != Ordering::Greater && bc != Ordering::Greater {
        ensure(ac != Ordering::Greater, || "cmp not transitive".into())?;
    }
    ensure(ab == (a.clone() + c).cmp_exact(&(b.clone() + c)), || {
        "a < b but a + c ≥ b + c".into()
    })?;
    if c.signum() > 0 {
        ensure(ab == (a.clone() * c).cmp_exact(&(b.clone() * c)), || {
            "order not compatible with × by c > 0".into()
        })?;
    }
    ensure((a.clone() * b).signum() == a.signum() * b.signum(), || {
        "sign(ab) ≠ sign(a)·sign(b)".into()
    })?;
    ensure(a.square().signum() == i32::from(!a.is_zero()), || {
        "sign(a²)".into()
    })?;
    ensure((-a.clone()).signum() == -a.signum(), || "sign(−a)".into())?;
    if a.signum() == b.signum() {
        ensure((a.clone() + b).signum() == a.signum(), || {
            "sign of a sum of like signs".into()
        })?;
    }
    ensure(a.abs().signum() >= 0, || "|a| < 0".into())?;
    // An element right next to zero: x − (the rational nearest its float).
    let near = a.clone() - &F::from_rational(&BigRational::from_float(a.to_f64()).unwrap());
    f64_laws(&near)?;
    // ab − (the rational of the float of ab): also tiny.
    let m = a.clone() * b;
    f64_laws(&(m.clone() - &F::from_rational(&BigRational::from_float(m.to_f64()).unwrap())))
}

/// Runs the order and float laws.
pub fn ordered_field_props<F, G>(name: &str, tests: u64, gen: G)
where
    F: OrderedField,
    G: Fn(&mut Draws) -> F + 'static,
{
    check(&format!("exact order: {name}"), tests, 48, move |d| {
        let (a, b, c) = (gen(d), gen(d), gen(d));
        order_laws(&a, &b, &c).map_err(|e| format!("{e}\n  a = {a}\n  b = {b}\n  c = {c}"))
    });
}

/// divrem, gcd, xgcd, square-free decomposition and the derivative over a field.
pub fn poly_laws<F: Field + Valid>(a: &Poly<F>, b: &Poly<F>, c: &Poly<F>) -> PropResult {
    ensure(a.divrem(&Poly::zero()).is_err(), || {
        "divrem by 0 is not an error".into()
    })?;
    if !b.is_zero() {
        let (q, r) = a.divrem(b).map_err(|e| e.to_string())?;
        let (q, r) = (v(q, "divrem q")?, v(r, "divrem r")?);
        eq(&v(q * b + &r, "qb+r")?, a, "divrem reconstructs")?;
        ensure(r.is_zero() || r.degree() < b.degree(), || {
            "deg r ≥ deg b".into()
        })?;
    }
    let g = v(a.gcd(b), "gcd")?;
    if a.is_zero() && b.is_zero() {
        ensure(g.is_zero(), || "gcd(0, 0) ≠ 0".into())?;
    } else {
        ensure(g.lead().is_some_and(|l| l.is_one()), || {
            format!("gcd {g} not monic")
        })?;
        for x in [a, b] {
            ensure(x.divrem(&g).unwrap().1.is_zero(), || {
                format!("gcd {g} does not divide {x}")
            })?;
        }
        // The greatest: c divides gcd(ac, bc).
        if !c.is_zero() {
            let gc = a.clone() * c;
            let g2 = gc.gcd(&(b.clone() * c));
            ensure(g2.divrem(c).unwrap().1.is_zero(), || {
                "c ∤ gcd(ac, bc)".into()
            })?;
        }
    }
    let (xg, s, t) = a.xgcd(b);
    let (xg, s, t) = (v(xg, "xgcd g")?, v(s, "xgcd s")?, v(t, "xgcd t")?);
    eq(&xg, &g, "xgcd's g = gcd")?;
    eq(
        &v(s.clone() * a + &(t.clone() * b), "sa+tb")?,
        &xg,
        "xgcd cofactors",
    )?;
    // Leibniz, evaluation is a homomorphism, composition.
    eq(
        &v((a.clone() * b).derivative(), "(ab)'")?,
        &(a.derivative() * b + &(a.clone() * &b.derivative())),
        "(ab)' = a'b + ab'",
    )?;
    let x0 = F::from_rational(&BigRational::new(3.into(), 7.into()));
    eq(
        &(a.clone() * b).eval(&x0),
        &(a.eval(&x0) * &b.eval(&x0)),
        "(ab)(x) = a(x)b(x)",
    )?;
    eq(&a.compose(b).eval(&x0), &a.eval(&b.eval(&x0)), "a∘b")?;
    // A polynomial with repeated factors: a·b²·c³ (a, b, c as given).
    let f = a.clone() * b * b * c * c * c;
    squarefree_laws(&f)?;
    squarefree_laws(a)
}

fn squarefree_laws<F: Field + Valid>(f: &Poly<F>) -> PropResult {
    let dec = f.squarefree_decomposition();
    if f.is_constant() {
        return ensure(dec.is_empty(), || "decomposition of a constant".into());
    }
    let mut prod = Poly::constant(f.lead().unwrap().clone());
    for (i, (ai, k)) in dec.iter().enumerate() {
        ai.valid()?;
        ensure(
            ai.lead().is_some_and(|l| l.is_one()) && !ai.is_constant(),
            || format!("factor {ai} not monic or constant"),
        )?;
        ensure(ai.gcd(&ai.derivative()).is_one(), || {
            format!("factor {ai} not square-free")
        })?;
        for (aj, _) in &dec[i + 1..] {
            ensure(ai.gcd(aj).is_one(), || {
                format!("factors {ai}, {aj} not coprime")
            })?;
        }
        ensure(dec[..i].iter().all(|(_, kk)| kk < k), || {
            "multiplicities not increasing".into()
        })?;
        prod = prod * &ai.pow(*k);
    }
    eq(&prod, f, "square-free decomposition multiplies back")?;
    let sf = v(f.squarefree_part(), "squarefree_part")?;
    let expect = dec
        .iter()
        .fold(Poly::one(), |acc: Poly<F>, (ai, _)| acc * ai);
    eq(&sf, &expect, "square-free part = Π aᵢ")
}

/// Runs the polynomial laws.
pub fn poly_props<F, G>(name: &str, tests: u64, max_len: u64, coef: G)
where
    F: Field + Valid,
    G: Fn(&mut Draws) -> F + 'static,
{
    check(
        &format!("polynomial gcd/divrem/xgcd/squarefree: {name}"),
        tests,
        64,
        move |d| {
            let a = super::structs::gen_poly(d, max_len, &coef);
            let b = super::structs::gen_poly(d, max_len, &coef);
            let c = super::structs::gen_poly(d, 3, &coef);
            poly_laws(&a, &b, &c).map_err(|e| format!("{e}\n  a = {a}\n  b = {b}\n  c = {c}"))
        },
    );
}
