//! Known identities: the angles of the paper's pentagonal arrays, towers.

use redimu::algebra::{
    parse_real_alg, parse_surd, AlgebraError, Field, OrderedField, Poly, RatFunc, RealAlg, Ring,
    Surd, ToF64, Tower, Q,
};

/// Q(√5, sin 72°) with √5, sin 72°, cos 72°, cos 36°, sin 36°.
struct Pentagon {
    t: Tower,
    r5: Surd,
    s72: Surd,
    c72: Surd,
    c36: Surd,
    s36: Surd,
}

fn pentagon() -> Pentagon {
    let mut t = Tower::new();
    let r5 = parse_surd("sqrt(5)", &mut t).unwrap();
    let s72 = parse_surd("sqrt((5+sqrt(5))/8)", &mut t).unwrap();
    assert_eq!(t.depth(), 2);
    let c72 = parse_surd("(sqrt(5)-1)/4", &mut t).unwrap();
    let c36 = parse_surd("(1+sqrt(5))/4", &mut t).unwrap();
    let s36 = parse_surd("sqrt((5-sqrt(5))/8)", &mut t).unwrap();
    assert_eq!(t.depth(), 2, "sin 36° must be found inside Q(√5, sin 72°)");
    Pentagon {
        t,
        r5,
        s72,
        c72,
        c36,
        s36,
    }
}

#[test]
fn sin72_sin36_is_sqrt5_over_4() {
    let p = pentagon();
    assert_eq!(p.s72.clone() * &p.s36, p.r5.clone() * &Surd::frac(1, 4));
}

#[test]
fn cos36_minus_cos72_is_half() {
    let p = pentagon();
    assert_eq!(p.c36.clone() - &p.c72, Surd::frac(1, 2));
}

#[test]
fn sin72_squared() {
    let p = pentagon();
    assert_eq!(p.s72.square(), (Surd::int(5) + &p.r5) * &Surd::frac(1, 8));
    assert_eq!(p.s36.square(), (Surd::int(5) - &p.r5) * &Surd::frac(1, 8));
    // And the Pythagorean identities.
    assert!((p.s72.square() + &p.c72.square()).is_one());
    assert!((p.s36.square() + &p.c36.square()).is_one());
    // sin 72° = 2 sin 36° cos 36°, cos 72° = 2cos²36° − 1.
    assert_eq!(p.s72, Surd::int(2) * &p.s36 * &p.c36);
    assert_eq!(p.c72, Surd::int(2) * &p.c36.square() - &Surd::one());
    for x in [&p.s72, &p.s36, &p.c72, &p.c36] {
        assert_eq!(x.signum(), 1);
    }
    assert!((p.s72.to_f64() - 72f64.to_radians().sin()).abs() < 1e-15);
    assert!((p.s36.to_f64() - 36f64.to_radians().sin()).abs() < 1e-15);
}

#[test]
fn sin36_is_found_inside_the_tower() {
    let mut p = pentagon();
    let depth = p.t.depth();
    let d = (Surd::int(5) - &p.r5) * &Surd::frac(1, 8);
    let s36 = p.t.sqrt_exact(&d).expect("√((5−√5)/8) ∈ Q(√5, sin 72°)");
    assert_eq!(s36, p.s36);
    assert_eq!(p.t.sqrt(&d).unwrap(), s36);
    assert_eq!(p.t.depth(), depth);
    // It is sin 72°·(√5 − 1)/2.
    assert_eq!(
        s36,
        p.s72.clone() * &((p.r5.clone() - &Surd::one()) * &Surd::frac(1, 2))
    );
}

/// tan(½·arctan 2) = (√5 − 1)/2: with t = tan(θ/2) and tan θ = 2,
/// 2t/(1 − t²) = 2, i.e. t² + t − 1 = 0, whose positive root it is.
#[test]
fn tan_half_arctan_2() {
    let mut t = Tower::new();
    let want = parse_surd("(sqrt(5)-1)/2", &mut t).unwrap();
    let two_t = Surd::int(2) * &want;
    let lhs = two_t.div(&(Surd::one() - &want.square())).unwrap();
    assert_eq!(lhs, Surd::int(2));
    let p: Poly<Q> = Poly::from_ints(&[-1, 1, 1]);
    let roots = RealAlg::roots_of(&p).unwrap();
    assert_eq!(roots.len(), 2);
    let pos = roots.iter().find(|r| r.to_f64() > 0.0).unwrap();
    assert_eq!(pos.to_string(), "(-1 + sqrt(5))/2");
    assert_eq!(pos.to_surd(&mut t).unwrap(), want);
    assert_eq!(*pos, parse_real_alg("(sqrt(5)-1)/2").unwrap());
    // tan(2·atan t) in the rational-function field: 2t/(1−t²) at the root.
    let tt = RatFunc::<Q>::x();
    let f = (tt.clone() * &RatFunc::from_int(2))
        .div(&(RatFunc::one() - &tt.square()))
        .unwrap();
    assert_eq!(f.to_string(), "-2*u/(u^2 - 1)");
}

#[test]
fn adjoin_accepts_and_refuses() {
    let mut t = Tower::new();
    let r5 = t.adjoin(&Surd::int(5)).unwrap();
    t.adjoin(&((Surd::int(5) + &r5) * &Surd::frac(1, 8)))
        .expect("√((5+√5)/8) is a new level over Q(√5)");
    assert_eq!(t.depth(), 2);

    let mut t = Tower::new();
    let r2 = t.adjoin(&Surd::int(2)).unwrap();
    let e = t
        .adjoin(&(Surd::int(3) + &(Surd::int(2) * &r2)))
        .unwrap_err();
    assert!(matches!(e, AlgebraError::AlreadySquare { .. }), "{e:?}");
    assert!(e.to_string().contains("1 + sqrt(2)"), "{e}");
    assert_eq!(t.depth(), 1);
}

#[test]
fn q_sqrt2_sqrt3_contains_sqrt6_and_the_denested_root() {
    let mut t = Tower::new();
    let r2 = parse_surd("sqrt(2)", &mut t).unwrap();
    let r3 = parse_surd("sqrt(3)", &mut t).unwrap();
    let r6 = parse_surd("sqrt(6)", &mut t).unwrap();
    assert_eq!(t.depth(), 2);
    assert_eq!(r6, r2.clone() * &r3);
    let big = parse_surd("sqrt(5 + 2*sqrt(6))", &mut t).unwrap();
    assert_eq!(t.depth(), 2);
    assert_eq!(big, r2.clone() + &r3);
    let zero = parse_surd("sqrt(2) + sqrt(3) - sqrt(5+2*sqrt(6))", &mut t).unwrap();
    assert_eq!(zero.signum(), 0);
    assert!(zero.is_zero());
    // √(5 − 2√6) = √3 − √2 > 0; and near misses have the right sign.
    let small = parse_surd("sqrt(5 - 2*sqrt(6))", &mut t).unwrap();
    assert_eq!(small, r3.clone() - &r2);
    let a = parse_surd("sqrt(2) + sqrt(3) - 3146264/1000000", &mut t).unwrap();
    assert_eq!(a.signum(), 1); // √2 + √3 = 3.14626436…
    let b = parse_surd("sqrt(2) + sqrt(3) - 3146265/1000000", &mut t).unwrap();
    assert_eq!(b.signum(), -1);
    // (√2 + √3)⁻¹ = √3 − √2.
    assert_eq!(big.inv().unwrap(), small);
    assert_eq!(t.depth(), 2);
}

/// (5 − √5)/10 (= sin²α at the 6S optimum) is not a square in Q(√5):
/// sin α needs a new level.
#[test]
fn sin_alpha_at_the_6s_optimum_needs_a_new_level() {
    let mut t = Tower::new();
    let u = parse_surd("(5 - sqrt(5))/10", &mut t).unwrap();
    assert_eq!(t.depth(), 1);
    assert!(t.sqrt_exact(&u).is_none());
    let s = t.sqrt(&u).unwrap();
    assert_eq!(t.depth(), 2);
    assert_eq!(s.square(), u);
    // It is a root of 5u² − 5u + 1.
    let p: Poly<Q> = Poly::from_ints(&[1, -5, 5]);
    let roots = RealAlg::roots_of(&p).unwrap();
    assert_eq!(roots[0].to_string(), "(5 - sqrt(5))/10");
    assert!((roots[0].to_f64() - u.to_f64()).abs() < 1e-15);
}

#[test]
fn sqrt_of_a_product_inside_the_tower() {
    let mut t = Tower::new();
    parse_surd("sqrt(2)", &mut t).unwrap();
    parse_surd("sqrt(3)", &mut t).unwrap();
    // √12 = 2√3, √(3/2) = √6/2, √8 = 2√2, √(1/6) = √6/6.
    for (text, want) in [
        ("sqrt(12)", "2*sqrt(3)"),
        ("sqrt(3/2)", "1/2*sqrt(2)*sqrt(3)"),
        ("sqrt(8)", "2*sqrt(2)"),
        ("sqrt(1/6)", "1/6*sqrt(2)*sqrt(3)"),
        ("sqrt(0)", "0"),
        ("sqrt(9/4)", "3/2"),
    ] {
        assert_eq!(
            parse_surd(text, &mut t).unwrap().to_string(),
            want,
            "{text}"
        );
    }
    assert_eq!(t.depth(), 2);
}

/// H of the pentagonal 5S array (eqs 13–19) over the α-field, axes at azimuths
/// 0°, ±72°, ±144°.
fn pentagon_h(t: &mut Tower) -> redimu::algebra::Matrix<redimu::algebra::Alpha<Surd>> {
    let sub = |e: &str| {
        e.replace("cb", "((sqrt(5)-1)/4)")
            .replace("sb", "sqrt((5+sqrt(5))/8)")
            .replace("ch", "((1+sqrt(5))/4)")
            .replace("sh", "sqrt((5-sqrt(5))/8)")
    };
    let rows = [
        ["s", "0", "c"],
        ["s*cb", "s*sb", "c"],
        ["-s*ch", "s*sh", "c"],
        ["-s*ch", "-s*sh", "c"],
        ["s*cb", "-s*sb", "c"],
    ];
    redimu::algebra::Matrix::from_rows(
        rows.iter()
            .map(|r| {
                r.iter()
                    .map(|e| redimu::algebra::parse_alpha(&sub(e), t).unwrap())
                    .collect()
            })
            .collect(),
    )
}

/// E_R(5,0)² of the pentagonal 5S array: tr((HᵀH)⁻¹) = (4c² + s²)/(5c²s²),
/// eq. (61).
#[test]
fn pentagon_full_array_trace() {
    use redimu::algebra::parse_alpha;
    let mut t = Tower::new();
    let h = pentagon_h(&mut t);
    assert_eq!(t.depth(), 2);
    let tr = h.gram().inverse().unwrap().trace();
    let want = parse_alpha("(4*c^2 + s^2)/(5*c^2*s^2)", &mut t).unwrap();
    assert_eq!(tr, want);
    assert_eq!(tr.to_string(), "(3/5*u - 4/5)/(u^2 - u)");
}

/// E_R(5,2)² of the pentagonal 5S array, the mean over the ten 2-failure
/// sets of tr((H_Sᵀ H_S)⁻¹), by adj/det over K[u] as in `benches/engine.rs`:
/// free of s and c, with rational coefficients.
#[test]
fn pentagon_two_failure_trace() {
    use redimu::algebra::Matrix;
    let mut t = Tower::new();
    let h = pentagon_h(&mut t);
    let hp = Matrix::from_rows(
        (0..5)
            .map(|i| {
                (0..3)
                    .map(|j| h.get(i, j).map(|p| p.numer().clone()))
                    .collect()
            })
            .collect(),
    );
    let reps: usize = std::env::var("REDIMU_ER_REPS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    for _ in 0..reps {
        let mut acc = RatFunc::<Surd>::zero();
        let mut sets = 0;
        for i in 0..5 {
            for j in i + 1..5 {
                for k in j + 1..5 {
                    let g = hp.select_rows(&[i, j, k]).gram();
                    let tr = g.adjugate().trace().to_even().expect("even");
                    let det = g.det().to_even().expect("even");
                    acc = acc + &RatFunc::new(tr, det).unwrap();
                    sets += 1;
                }
            }
        }
        assert_eq!(sets, 10);
        let er = acc * &RatFunc::constant(Surd::frac(1, 10));
        for c in er.numer().coeffs().iter().chain(er.denom().coeffs()) {
            assert!(c.as_rational().is_some(), "{c}");
        }
        // (14c² + 4s²)/(5s²c²) = (14 − 10u)/(5u(1 − u)).
        assert_eq!(er.to_string(), "(2*u - 14/5)/(u^2 - u)");
    }
}
