//! Bad input: every refusal is a typed error with a message (and a column
//! where the input is text), never a panic.

use redimu::algebra::expr::MAX_DEPTH;
use redimu::algebra::{
    parse, parse_alpha, parse_real_alg, parse_surd, AlgebraError, Alpha, Field, Matrix, Poly,
    RatFunc, RealAlg, Ring, Surd, Tower, Q,
};

#[test]
fn division_by_zero_is_an_error_everywhere() {
    let dz = |r: Result<(), AlgebraError>| {
        let e = r.unwrap_err();
        assert!(matches!(e, AlgebraError::DivisionByZero { .. }), "{e:?}");
        assert!(e.to_string().contains("division by zero"), "{e}");
    };
    dz(Q::zero().inv().map(drop));
    dz(Q::int(3).div(&Q::zero()).map(drop));
    dz(0.0f64.inv().map(drop));
    dz(Surd::zero().inv().map(drop));
    dz(RatFunc::<Q>::zero().inv().map(drop));
    dz(RatFunc::new(Poly::<Q>::one(), Poly::zero()).map(drop));
    dz(RatFunc::<Q>::x()
        .eval(&Q::zero())
        .and_then(|_| RatFunc::<Q>::x().inv()?.eval(&Q::zero()))
        .map(drop));
    dz(Alpha::<Q>::zero().inv().map(drop));
    dz(Poly::<Q>::x().divrem(&Poly::zero()).map(drop));
    dz(Matrix::<Q>::zeros(2, 2).inverse().map(drop));
    let e = parse_surd("1/(2-2)", &mut Tower::new()).unwrap_err();
    assert_eq!(
        e,
        AlgebraError::Parse {
            column: 2,
            message: "division by zero".into()
        }
    );
    let e = parse_surd("(sqrt(2)-sqrt(2))^-1", &mut Tower::new()).unwrap_err();
    // Named at its `^` (column 18), as every error of a text is.
    assert!(
        matches!(&e, AlgebraError::Parse { column: 18, message } if message.contains("division by zero")),
        "{e:?}"
    );
    // s² + c² − 1 is zero in the α-field.
    let e = parse_alpha("1/(s^2 + c^2 - 1)", &mut Tower::new()).unwrap_err();
    assert!(matches!(e, AlgebraError::Parse { column: 2, .. }), "{e:?}");
}

#[test]
fn refused_radicands() {
    let mut t = Tower::new();
    let r2 = t.adjoin(&Surd::int(2)).unwrap();
    for d in [Surd::int(-3), Surd::zero(), Surd::one() - &r2] {
        let e = t.adjoin(&d).unwrap_err();
        assert!(
            matches!(e, AlgebraError::NonPositiveRadicand { .. }),
            "{d}: {e:?}"
        );
        assert!(e.to_string().contains("not positive"), "{e}");
    }
    for (d, root) in [
        (Surd::int(8), "2*sqrt(2)"),
        (Surd::frac(9, 4), "3/2"),
        (Surd::int(3) + &(Surd::int(2) * &r2), "1 + sqrt(2)"),
        (Surd::int(2), "sqrt(2)"),
    ] {
        let e = t.adjoin(&d).unwrap_err();
        assert!(
            matches!(e, AlgebraError::AlreadySquare { .. }),
            "{d}: {e:?}"
        );
        assert!(e.to_string().contains(root), "{e}");
    }
    assert_eq!(t.depth(), 1);
    let e = t.sqrt(&Surd::int(-1)).unwrap_err();
    assert!(matches!(e, AlgebraError::NonPositiveRadicand { .. }));
    let e = parse_surd("sqrt(1 - sqrt(2))", &mut t).unwrap_err();
    match e {
        AlgebraError::Parse { column, message } => {
            assert_eq!(column, 1);
            assert!(message.contains("not positive"), "{message}");
        }
        e => panic!("{e:?}"),
    }
    // A radicand from outside the tower.
    let e = Tower::new().adjoin(&r2).unwrap_err();
    assert!(matches!(e, AlgebraError::Domain { .. }), "{e:?}");
}

#[test]
fn root_isolation_of_a_constant() {
    for p in [Poly::<Q>::zero(), Poly::constant(Q::int(3))] {
        assert_eq!(
            p.isolate_real_roots().unwrap_err(),
            AlgebraError::ConstantPolynomial
        );
        assert!(p.count_roots(&Q::int(0).0, &Q::int(1).0).is_err());
        assert_eq!(
            RealAlg::roots_of(&p).unwrap_err(),
            AlgebraError::ConstantPolynomial
        );
    }
    let e = parse_real_alg("root(3, 0, 1)").unwrap_err();
    assert!(e.to_string().contains("constant"), "{e}");
}

/// Each malformed string: the column (1-based) and a word of the message.
#[test]
fn malformed_expressions() {
    let cases: &[(&str, usize, &str)] = &[
        ("", 1, "empty"),
        ("   ", 1, "empty"),
        ("(1 + 2", 7, "expected ')'"),
        ("sqrt(2", 7, "expected ')'"),
        ("1 + 2)", 6, "after the expression"),
        ("2 3", 3, "after the expression"),
        ("2sqrt(2)", 2, "after the expression"),
        ("1 +", 4, "end"),
        ("1 + * 2", 5, "unexpected character '*'"),
        ("foo + 1", 1, "unknown name 'foo'"),
        ("1 + s", 5, "unknown name 's'"),
        ("sqrt 2", 6, "expected '('"),
        ("2^x", 3, "integer exponent"),
        ("2^", 3, "integer exponent"),
        ("2^100000", 3, "larger than 1000"),
        ("#", 1, "unexpected character"),
        (".", 1, "needs digits"),
        ("root(x^2 - 2, 1)", 16, "expected ','"),
    ];
    for (text, col, word) in cases {
        let e = parse_surd(text, &mut Tower::new()).unwrap_err();
        match &e {
            AlgebraError::Parse { column, message } => {
                assert_eq!(column, col, "{text:?}: {message}");
                assert!(message.contains(word), "{text:?}: {message}");
                assert!(e.to_string().starts_with(&format!("column {col}: ")));
            }
            e => panic!("{text:?}: not a parse error: {e:?}"),
        }
    }
}

#[test]
fn root_intervals_with_zero_or_two_roots() {
    for (text, n) in [
        ("root(x^2 - 2, 2, 3)", "0 roots"),
        ("root(x^2 - 2, -2, 2)", "2 roots"),
        ("root(x^2 + 1, -5, 5)", "0 roots"),
        ("root(x^3 - x, -1, 1)", "1 roots"), // the open interval holds only 0 — fine
    ] {
        let r = parse_real_alg(text);
        if n == "1 roots" {
            assert_eq!(r.unwrap().to_string(), "0");
            continue;
        }
        let e = r.unwrap_err();
        assert!(e.to_string().contains(n), "{text}: {e}");
        let e = parse_surd(text, &mut Tower::new()).unwrap_err();
        assert!(
            matches!(e, AlgebraError::Parse { column: 1, .. }),
            "{text}: {e:?}"
        );
        assert!(e.to_string().contains(n), "{text}: {e}");
    }
    // Not a polynomial, bad bounds, irrational bounds.
    for text in [
        "root(1/x, 0, 1)",
        "root(x^2 - 2, 2, 1)",
        "root(x^2 - 2, sqrt(2), 3)",
        "root(x^2 - sqrt(2), 0, 3)",
        "root(y^2 - 2, 0, 3)",
    ] {
        assert!(parse_real_alg(text).is_err(), "{text}");
    }
    // Degree 3: fine for RealAlg, not a tower element.
    assert!(parse_real_alg("root(x^3 - 2, 1, 2)").is_ok());
    assert!(parse_surd("root(x^3 - 2, 1, 2)", &mut Tower::new()).is_err());
}

#[test]
fn alpha_syntax_errors() {
    let mut t = Tower::new();
    assert!(matches!(
        parse_alpha("sqrt(s)", &mut t).unwrap_err(),
        AlgebraError::Parse { column: 1, .. }
    ));
    assert!(matches!(
        parse_alpha("s + x", &mut t).unwrap_err(),
        AlgebraError::Parse { column: 5, .. }
    ));
    assert_eq!(parse_alpha("s^2 + c^2", &mut t).unwrap().to_string(), "1");
    assert_eq!(
        parse_alpha("s*c/u", &mut t).unwrap().to_string(),
        "(1/(u))*s*c"
    );
}

/// Pathological text is refused with a column instead of overflowing the
/// stack (it aborted the whole process before `expr::MAX_DEPTH`).
#[test]
fn deep_and_long_expressions() {
    let refused = |text: &str| {
        let e = parse(text).unwrap_err();
        assert!(matches!(e, AlgebraError::Parse { .. }), "{e:?}");
        assert!(e.to_string().contains("nested deeper than"), "{e}");
    };
    // Within the byte budget, the nesting limit refuses; past it, the length.
    refused(&format!("{}1{}", "(".repeat(1500), ")".repeat(1500)));
    refused(&format!("{}1", "-".repeat(1500)));
    refused(&format!("{}1", "+".repeat(1500)));
    refused(&vec!["1"; 1500].join("+"));
    refused(&vec!["2"; 1500].join("*"));
    let long = format!("{}2{}", "sqrt(".repeat(5_000), ")".repeat(5_000));
    let e = parse(&long).unwrap_err().to_string();
    assert!(e.contains("over the budget") && e.contains("bytes"), "{e}");
    // Up to the limit, parsing and evaluating (here into the α-field) work, on a stack
    // of the command line's size.
    std::thread::Builder::new()
        .stack_size(redimu::STACK_BYTES)
        .spawn(deep_expressions_evaluate_up_to_the_limit)
        .unwrap()
        .join()
        .unwrap();
}

fn deep_expressions_evaluate_up_to_the_limit() {
    let n = MAX_DEPTH - 2;
    let sum = vec!["s"; n].join(" + ");
    let v = parse_alpha(&sum, &mut Tower::new()).unwrap();
    assert_eq!(v.to_string(), format!("{n}*s"));
    let nested = format!("{}c{}", "(".repeat(n), ")".repeat(n));
    assert_eq!(
        parse_alpha(&nested, &mut Tower::new()).unwrap().to_string(),
        "c"
    );
}
