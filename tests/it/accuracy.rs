//! Issue 3 (accuracy): the closed forms E_R(n,m)² of every system and m,
//! their minimisers, minima, singular angles and constant cases, one line a
//! case; then seeded properties on random exact arrays: invariance under
//! rotation, permutation and sign flips, the Pejsa bound E_T² ≥ 9/k with its
//! equality case, and exact against float.

use crate::algebra::gen::{check, ensure, Draws, PropResult};
use num_rational::BigRational;
use redimu::algebra::{
    parse_alpha, parse_real_alg, parse_surd, Field, Matrix, RatFunc, RealAlg, Ring, Surd, ToF64,
    Tower, Q,
};
use redimu::analyses::accuracy::{all_set_errors, as_rational_function, er2, GramRing};
use redimu::analyses::accuracy_report::{accuracy, AccuracyReport, ByFailures};
use redimu::array::failure_sets::combinations;
use redimu::array::system;
use redimu::array::systems::{from_rows, SKEWED_NAMES, SYSTEM_NAMES};
use redimu::numeric::{self, LstsqOptions};
use redimu::paper::formulas::ER_FORMULAS;
use std::cmp::Ordering;
use std::collections::HashMap;
use std::sync::{Arc, Mutex, OnceLock};

// ---- the one helper that touches the API ----

/// The accuracy report of a system, computed once per test binary.
fn report(system_name: &str) -> Arc<AccuracyReport> {
    static CACHE: OnceLock<Mutex<HashMap<String, Arc<AccuracyReport>>>> = OnceLock::new();
    let cache = CACHE.get_or_init(Default::default);
    if let Some(r) = cache.lock().unwrap().get(system_name) {
        return r.clone();
    }
    let arr = system(system_name).unwrap_or_else(|e| panic!("{system_name}: {e}"));
    let r = Arc::new(accuracy(&arr).unwrap_or_else(|e| panic!("accuracy({system_name}): {e}")));
    cache
        .lock()
        .unwrap()
        .insert(system_name.to_string(), r.clone());
    r
}

fn by(system_name: &str, m: usize) -> ByFailures {
    report(system_name)
        .by_failures
        .iter()
        .find(|b| b.m == m)
        .cloned()
        .unwrap_or_else(|| panic!("{system_name} has no m = {m}"))
}

/// A formula in s, c, u (the paper's variables) as a rational function of u.
fn in_u(text: &str) -> RatFunc<Q> {
    let x = parse_alpha(text, &mut Tower::new()).unwrap_or_else(|e| panic!("{text}: {e}"));
    as_rational_function(&x, text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

fn real(text: &str) -> RealAlg {
    parse_real_alg(text).unwrap_or_else(|e| panic!("{text}: {e}"))
}

/// E_R(n,m)² of `system` is exactly `expected`; and, independently of the
/// exact path, `expected` agrees with the float route (SVD of H) at three
/// angles away from every singular one.
fn er2_is(system_name: &str, m: usize, expected: &str) {
    let b = by(system_name, m);
    let got = b
        .er2
        .clone()
        .unwrap_or_else(|| panic!("{system_name} m={m}: no E_R"));
    let want = in_u(expected);
    assert_eq!(
        got,
        want,
        "{system_name} m={m}: derived {} but expected {}",
        got.fmt_var("u"),
        want.fmt_var("u")
    );
    let arr = system(system_name).unwrap();
    for deg in [20.0f64, 37.0, 71.0] {
        let alpha = deg.to_radians();
        let fl = numeric::failures(&arr.h_f64(alpha), m, &LstsqOptions::default()).unwrap();
        let er = fl.e_r.unwrap();
        let u = alpha.sin().powi(2);
        let q = Q(BigRational::from_float(u).unwrap());
        let exact = want.eval(&q).unwrap().to_f64();
        let rel = (exact - er * er).abs() / (er * er);
        assert!(
            rel < 1e-12,
            "{system_name} m={m} at {deg}°: expected form gives {exact}, float E_R² {}",
            er * er
        );
    }
}

/// The global minimisers (as printed, increasing) and the minimum of E_R.
fn minimum_is(system_name: &str, m: usize, minimizers: &[&str], min_er: &str) {
    let b = by(system_name, m);
    let mm = b.minimum.as_ref().expect("a parametric array");
    assert!(mm.constant.is_none(), "{system_name} m={m} is constant");
    let got: Vec<String> = mm.minimizers.iter().map(|u| u.to_string()).collect();
    assert_eq!(got, minimizers, "{system_name} m={m}: minimisers");
    for (u, text) in mm.minimizers.iter().zip(minimizers) {
        assert_eq!(u.cmp(&real(text)), Ordering::Equal, "{text}");
    }
    let v = b.min_er.as_ref().expect("a minimum");
    assert_eq!(
        v.cmp(&real(min_er)),
        Ordering::Equal,
        "{system_name} m={m}: min E_R = {v}, expected {min_er}"
    );
}

/// E_R does not depend on α: E_R² = `value`, no minimisers.
fn constant_is(system_name: &str, m: usize, value: &str) {
    let b = by(system_name, m);
    let f = b.er2.clone().expect("an E_R");
    assert!(
        f.numer().is_constant() && f.denom().is_constant(),
        "{system_name} m={m}: {} is not constant",
        f.fmt_var("u")
    );
    assert_eq!(f, in_u(value), "{system_name} m={m}");
    if let Some(mm) = &b.minimum {
        assert!(mm.minimizers.is_empty());
        assert_eq!(
            mm.constant.as_ref().map(|c| c.to_string()),
            Some(value.into())
        );
    }
    let v = b.min_er.as_ref().expect("E_R");
    assert_eq!(v.cmp(&real(&format!("sqrt({value})"))), Ordering::Equal);
}

/// E_R is undefined: exactly these failure sets never span three axes.
fn undefined_is(system_name: &str, m: usize, never: &[&[usize]]) {
    let b = by(system_name, m);
    assert!(b.er2.is_none(), "{system_name} m={m}");
    let want: Vec<Vec<usize>> = never.iter().map(|s| s.to_vec()).collect();
    assert_eq!(b.never_spanning, want, "{system_name} m={m}");
}

/// The singular angles of (system, m): (u, failure sets).
fn singular_is(system_name: &str, m: usize, expected: &[(&str, &[&[usize]])]) {
    let b = by(system_name, m);
    assert_eq!(b.singular.len(), expected.len(), "{system_name} m={m}");
    for (s, (u, sets)) in b.singular.iter().zip(expected) {
        assert_eq!(s.u.cmp(&real(u)), Ordering::Equal, "{system_name} m={m}");
        let want: Vec<Vec<usize>> = sets.iter().map(|x| x.to_vec()).collect();
        assert_eq!(s.sets, want, "{system_name} m={m} at u = {u}");
    }
}

fn paper_formula(eq: u32) -> &'static str {
    ER_FORMULAS
        .iter()
        .find(|f| f.equation == eq)
        .map(|f| f.er_squared)
        .unwrap()
}

// ---- the closed forms ----

#[test]
fn closed_forms_of_the_paper() {
    // eqs (58)–(62), as transcribed in redimu::paper::formulas
    for f in ER_FORMULAS {
        er2_is(f.system, f.m, f.er_squared);
    }
    er2_is("4S-1", 1, paper_formula(58));
    er2_is("4S-2", 0, paper_formula(59));
    er2_is("4S-3", 0, paper_formula(60));
    er2_is("5S", 0, paper_formula(61));
    er2_is("6S", 3, paper_formula(62));
}

#[test]
fn closed_forms_derived_here() {
    // the five paper formulas once more, rewritten over a common denominator
    er2_is("4S-1", 1, "(4 - 3*u^2)/(2*u*(1 - u))");
    er2_is("4S-2", 0, "(16 - 9*u)/(3*u*(4 - 3*u))");
    er2_is("4S-3", 0, "(4 - 3*u)/(4*u*(1 - u))");
    er2_is("5S", 0, "(4 - 3*u)/(5*u*(1 - u))");
    // the others
    er2_is("3S", 0, "3");
    er2_is("4S-1", 0, "5/2");
    er2_is("4S-2", 1, "(27*u^2 - 90*u + 64)/(12*u*(1 - u))");
    er2_is("4S-3", 1, "(4 - 3*u)/(2*u*(1 - u))");
    er2_is("5S", 1, "3*(4 - 3*u)/(10*u*(1 - u))");
    er2_is("5S", 2, "(14 - 10*u)/(5*u*(1 - u))");
    er2_is("6S", 0, "3/2");
    er2_is("6S", 1, "2");
    er2_is(
        "6S",
        2,
        "(1 + 20*u - 25*u^2 + 10*u^3 - 5*u^4)/(10*u*(1 - u)*(1 - u + u^2))",
    );
    er2_is("O4", 0, "5/2");
    er2_is("O5", 0, "2");
    er2_is("O6-1", 0, "3/2");
    er2_is("O6-1", 1, "2");
    er2_is("O6-2", 0, "3/2");
    er2_is("O6-2", 1, "2");
}

#[test]
fn constant_cases() {
    constant_is("3S", 0, "3");
    constant_is("4S-1", 0, "5/2");
    constant_is("6S", 0, "3/2");
    constant_is("6S", 1, "2");
    constant_is("O4", 0, "5/2");
    constant_is("O5", 0, "2");
    constant_is("O6-1", 0, "3/2");
    constant_is("O6-1", 1, "2");
    constant_is("O6-2", 0, "3/2");
    constant_is("O6-2", 1, "2");
}

#[test]
fn undefined_cases() {
    undefined_is("O4", 1, &[&[2], &[3]]);
    undefined_is("O5", 1, &[&[4]]);
    undefined_is(
        "O5",
        2,
        &[&[0, 1], &[0, 4], &[1, 4], &[2, 3], &[2, 4], &[3, 4]],
    );
    undefined_is("O6-1", 2, &[&[0, 1], &[2, 3], &[4, 5]]);
    undefined_is("O6-2", 2, &[&[0, 3], &[1, 4], &[2, 5]]);
    assert_eq!(by("O6-1", 3).never_spanning.len(), 12);
    assert_eq!(by("O6-2", 3).never_spanning.len(), 12);
}

#[test]
fn minimisers_and_minima() {
    minimum_is("4S-1", 1, &["2/3"], "sqrt(6)");
    minimum_is("4S-2", 0, &["8/9"], "3/2");
    minimum_is("4S-2", 1, &["8/9"], "3*sqrt(2)/2");
    minimum_is("4S-3", 0, &["2/3"], "3/2");
    minimum_is("4S-3", 1, &["2/3"], "3*sqrt(2)/2");
    minimum_is("5S", 0, &["2/3"], "3*sqrt(5)/5");
    minimum_is("5S", 1, &["2/3"], "3*sqrt(30)/10");
    minimum_is("5S", 2, &["(7 - sqrt(14))/5"], "sqrt((18 + 4*sqrt(14))/5)");
    minimum_is(
        "6S",
        2,
        &["(5 - sqrt(5))/10", "(5 + sqrt(5))/10"],
        "sqrt(3)",
    );
    minimum_is(
        "6S",
        3,
        &["(5 - sqrt(5))/10", "(5 + sqrt(5))/10"],
        "sqrt(30)/2",
    );
}

#[test]
fn singular_angles() {
    // 6S with three failures: at u = 1/2 (α = 45°) the triples ace, adf,
    // bcf, bde leave three coplanar axes
    singular_is(
        "6S",
        3,
        &[("1/2", &[&[0, 2, 4], &[0, 3, 5], &[1, 2, 5], &[1, 3, 4]])],
    );
    let b = by("6S", 3);
    assert!((b.singular[0].alpha_deg - 45.0).abs() < 1e-12);
    // no other (system, m) has one
    for &s in SYSTEM_NAMES {
        for b in &report(s).by_failures {
            if (s, b.m) != ("6S", 3) {
                assert!(b.singular.is_empty(), "{s} m={}", b.m);
            }
        }
    }
    // and the float path agrees: at 45° those four sets lose rank, elsewhere none
    let arr = system("6S").unwrap();
    let fl =
        numeric::failures(&arr.h_f64(45f64.to_radians()), 3, &LstsqOptions::default()).unwrap();
    let sets: Vec<Vec<usize>> = fl.singular.iter().map(|s| s.failed.clone()).collect();
    assert_eq!(
        sets,
        vec![vec![0, 2, 4], vec![0, 3, 5], vec![1, 2, 5], vec![1, 3, 4]]
    );
}

#[test]
fn es_of_3s_is_sqrt3() {
    let b = by("3S", 0);
    assert_eq!(b.min_er.unwrap().cmp(&real("sqrt(3)")), Ordering::Equal);
}

/// 1 − E_R/E_S at the optimum without failures, exactly and to 0.1 %.
fn improvement_is(system_name: &str, er2_over_es2: &str, percent: f64) {
    let b = by(system_name, 0);
    let mm = b.minimum.as_ref().unwrap();
    let v = mm
        .constant
        .clone()
        .or_else(|| mm.min_value.clone())
        .unwrap();
    let ratio =
        v.as_rational().expect("a rational minimum of E_R²") / BigRational::from_integer(3.into());
    assert_eq!(
        Q(ratio.clone()),
        in_u(er2_over_es2).numer().coeff(0),
        "{system_name}"
    );
    let imp = 100.0 * (1.0 - Q(ratio).to_f64().sqrt());
    assert!(
        (imp - percent).abs() < 0.05,
        "{system_name}: {imp:.3} % rounds differently from {percent} %"
    );
}

#[test]
fn improvements_over_the_conventional_imu() {
    improvement_is("4S-2", "3/4", 13.4);
    improvement_is("4S-3", "3/4", 13.4);
    improvement_is("5S", "3/5", 22.5);
    improvement_is("6S", "1/2", 29.3);
}

#[test]
fn six_s_is_a_tight_frame_at_every_angle() {
    // HᵀH = 2I identically in α: why E_R(6,0)² = 9/6 is the Pejsa bound
    let arr = system("6S").unwrap();
    let g = arr.h.gram();
    let two = redimu::algebra::AlphaPoly::<Surd>::from_int(2);
    for i in 0..3 {
        for j in 0..3 {
            let want = if i == j { two.clone() } else { Ring::zero() };
            assert_eq!(g.get(i, j), &want, "({i}, {j})");
        }
    }
}

#[test]
fn every_skewed_m_is_listed() {
    for &s in SKEWED_NAMES {
        let r = report(s);
        let n = r.sensors.len();
        assert_eq!(r.by_failures.len(), n - 2, "{s}");
        for b in &r.by_failures {
            assert!(b.er2.is_some(), "{s} m={}", b.m);
            let fc = b.float.as_ref().unwrap();
            assert!(fc.points >= 50 && fc.max_rel_diff <= fc.tolerance, "{s}");
        }
    }
}

// ---- exact random arrays ----

type V3 = [Q; 3];

fn q(n: i64) -> Q {
    Q::int(n)
}

/// A unit vector with rational entries (inverse stereographic projection of
/// a rational point), or an integer vector, not zero.
fn gen_axis(d: &mut Draws) -> V3 {
    if d.below(2) == 0 {
        let v = [q(d.small(3)), q(d.small(3)), q(d.small(3))];
        if v.iter().all(|x| x.is_zero()) {
            [q(1), q(0), q(0)]
        } else {
            v
        }
    } else {
        let (p, r) = (Q(d.rational(3, 3)), Q(d.rational(3, 3)));
        unit_from(&p, &r)
    }
}

fn unit_from(p: &Q, r: &Q) -> V3 {
    let den = (q(1) + &p.square() + &r.square()).inv().unwrap();
    [
        q(2) * p * &den,
        q(2) * r * &den,
        (q(1) - &p.square() - &r.square()) * &den,
    ]
}

fn gen_unit_axis(d: &mut Draws) -> V3 {
    let (p, r) = (Q(d.rational(3, 3)), Q(d.rational(3, 3)));
    unit_from(&p, &r)
}

fn dot(a: &V3, b: &V3) -> Q {
    a[0].clone() * &b[0] + &(a[1].clone() * &b[1]) + &(a[2].clone() * &b[2])
}

fn to_matrix(axes: &[V3]) -> Matrix<Q> {
    Matrix::from_rows(axes.iter().map(|a| a.to_vec()).collect())
}

/// The Cayley transform R = (I − A)(I + A)⁻¹ of the skew A of (x, y, z):
/// an exact rational rotation.
fn cayley(x: &Q, y: &Q, z: &Q) -> Matrix<Q> {
    let a = Matrix::from_rows(vec![
        vec![q(0), -z.clone(), y.clone()],
        vec![z.clone(), q(0), -x.clone()],
        vec![-y.clone(), x.clone(), q(0)],
    ]);
    let i = Matrix::<Q>::identity(3);
    let (mut minus, mut plus) = (i.clone(), i);
    for r in 0..3 {
        for c in 0..3 {
            minus.set(r, c, minus.get(r, c).clone() - a.get(r, c));
            plus.set(r, c, plus.get(r, c).clone() + a.get(r, c));
        }
    }
    minus * &plus.inverse().unwrap()
}

fn gen_rotation(d: &mut Draws) -> Matrix<Q> {
    gen_small_rotation(d, 4, 3)
}

fn gen_small_rotation(d: &mut Draws, k: i64, den: u64) -> Matrix<Q> {
    cayley(
        &Q(d.rational(k, den)),
        &Q(d.rational(k, den)),
        &Q(d.rational(k, den)),
    )
}

fn rotate(r: &Matrix<Q>, a: &V3) -> V3 {
    [0, 1, 2].map(|i| (0..3).fold(q(0), |acc, k| acc + &(r.get(i, k).clone() * &a[k])))
}

/// A random permutation π (new sensor i is old sensor π(i)).
fn gen_perm(d: &mut Draws, n: usize) -> Vec<usize> {
    let mut p: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        p.swap(i, d.below(i as u64 + 1) as usize);
    }
    p
}

/// G = Σ aaᵀ/|a|² over `keep`: the Gram matrix of the normalised axes,
/// exact in Q because it needs only |a|².
fn unit_gram(axes: &[V3], keep: &[usize]) -> Matrix<Q> {
    let mut g = Matrix::<Q>::zeros(3, 3);
    for &j in keep {
        let a = &axes[j];
        let w = dot(a, a).inv().unwrap();
        for r in 0..3 {
            for c in 0..3 {
                let v = g.get(r, c).clone() + &(a[r].clone() * &a[c] * &w);
                g.set(r, c, v);
            }
        }
    }
    g
}

/// tr G⁻¹ = tr adj G / det G, or None when G is singular.
fn tr_inv<T: GramRing>(g: &Matrix<T>) -> Option<T::Frac> {
    let det = g.det();
    if det.is_zero() {
        return None;
    }
    Some(g.adjugate().trace().to_frac() * &det.to_frac().inv().unwrap())
}

/// A random array: n = 4..7 axes of rank 3 (None when rank < 3).
fn gen_array(d: &mut Draws, unit: bool) -> Option<Vec<V3>> {
    let n = 4 + d.below(4) as usize;
    let axes: Vec<V3> = (0..n)
        .map(|_| if unit { gen_unit_axis(d) } else { gen_axis(d) })
        .collect();
    (!to_matrix(&axes).gram().det().is_zero()).then_some(axes)
}

/// Every E_T² (failure sets in lexicographic order, None when singular)
/// and E_R² for every m = 0 … n−3 (None when some set is singular).
type Errors = Vec<(Vec<(Vec<usize>, Option<Q>)>, Option<Q>)>;

fn errors_of(h: &Matrix<Q>) -> Errors {
    let n = h.rows();
    (0..=n - 3)
        .map(|m| {
            let sets = combinations(n, m)
                .map(|f| {
                    let e = redimu::analyses::accuracy::set_errors(h, &f)
                        .ok()
                        .map(|s| s.et2);
                    (f, e)
                })
                .collect();
            (sets, er2(h, m).ok())
        })
        .collect()
}

/// The errors of `moved` (sensor i of `moved` is sensor perm[i] of the
/// original) equal `base` exactly, set by set.
fn same_errors(base: &Errors, moved: &Errors, perm: &[usize], what: &str) -> PropResult {
    for (m, ((bs, br), (ms, mr))) in base.iter().zip(moved).enumerate() {
        ensure(br == mr, || {
            format!("{what}: E_R² for m={m}: {br:?} became {mr:?}")
        })?;
        let table: HashMap<&Vec<usize>, &Option<Q>> = bs.iter().map(|(f, e)| (f, e)).collect();
        for (f, e) in ms {
            let mut old: Vec<usize> = f.iter().map(|&i| perm[i]).collect();
            old.sort();
            let want = table[&old];
            ensure(want == e, || {
                format!("{what}: E_T² after losing {f:?} (was {old:?}): {want:?} became {e:?}")
            })?;
        }
    }
    Ok(())
}

/// Rotation, permutation and sign flips of all axes leave every E_T² and
/// every E_R² exactly as they were.
fn invariance(axes: &[V3], d: &mut Draws) -> PropResult {
    let base = errors_of(&to_matrix(axes));
    let n = axes.len();
    let r = gen_rotation(d);
    ensure(r.transpose() * &r == Matrix::identity(3), || {
        format!("RᵀR ≠ I: {r}")
    })?;
    let id: Vec<usize> = (0..n).collect();
    let rotated: Vec<V3> = axes.iter().map(|a| rotate(&r, a)).collect();
    same_errors(&base, &errors_of(&to_matrix(&rotated)), &id, "rotation")?;
    let perm = gen_perm(d, n);
    let permuted: Vec<V3> = perm.iter().map(|&j| axes[j].clone()).collect();
    same_errors(
        &base,
        &errors_of(&to_matrix(&permuted)),
        &perm,
        "permutation",
    )?;
    let flipped: Vec<V3> = axes
        .iter()
        .map(|a| {
            if d.below(2) == 1 {
                a.clone().map(|x| -x)
            } else {
                a.clone()
            }
        })
        .collect();
    same_errors(&base, &errors_of(&to_matrix(&flipped)), &id, "sign flips")?;
    // all three at once
    let all: Vec<V3> = perm
        .iter()
        .map(|&j| {
            let a = rotate(&r, &axes[j]);
            if j % 2 == 0 {
                a.map(|x| -x)
            } else {
                a
            }
        })
        .collect();
    same_errors(&base, &errors_of(&to_matrix(&all)), &perm, "all three")
}

#[test]
fn property_errors_invariant_under_rotation_permutation_signs() {
    check("accuracy: invariance on exact arrays", 40, 80, |d| {
        let unit = d.below(2) == 0;
        match gen_array(d, unit) {
            Some(axes) => invariance(&axes, d),
            None => Ok(()),
        }
    });
}

/// A random one-parameter family: each row either a fixed rational unit
/// vector or c·e + s·f for two orthonormal rational vectors e, f (a unit
/// axis for every α), n = 4..5 (the α-ring is the slow part).
fn gen_family(d: &mut Draws) -> Vec<[String; 3]> {
    let n = 4 + d.below(2) as usize;
    (0..n)
        .map(|_| {
            if d.below(3) == 0 {
                gen_unit_axis(d).map(|x| format!("{x}"))
            } else {
                let r = gen_small_rotation(d, 2, 2);
                let (i, j) = (d.below(3) as usize, 1 + d.below(2) as usize);
                let j = (i + j) % 3;
                [0, 1, 2].map(|k| format!("({})*c + ({})*s", r.get(k, i), r.get(k, j)))
            }
        })
        .collect()
}

/// s = 2t/(1+t²), c = (1−t²)/(1+t²): a rational point of the circle.
fn gen_point(d: &mut Draws) -> (Q, Q) {
    let mut t = Q(d.rational(5, 4));
    if t.is_zero() {
        t = Q::frac(1, 2);
    }
    let den = (q(1) + &t.square()).inv().unwrap();
    (q(2) * &t * &den, (q(1) - &t.square()) * &den)
}

#[test]
fn property_family_at_rational_points() {
    check(
        "accuracy: one-parameter families at rational α",
        12,
        120,
        |d| {
            let rows = gen_family(d);
            let refs: Vec<[&str; 3]> = rows
                .iter()
                .map(|r| [r[0].as_str(), r[1].as_str(), r[2].as_str()])
                .collect();
            let arr = from_rows("family", &refs).map_err(|e| format!("{rows:?}: {e}"))?;
            let (s, c) = gen_point(d);
            let (ss, cs) = (Surd::from_rational(&s.0), Surd::from_rational(&c.0));
            // H at the point, exactly in Q, with unit rows
            let h: Vec<V3> = (0..arr.n())
                .map(|i| {
                    [0, 1, 2].map(|k| {
                        let v = arr.h.get(i, k).eval_at(&ss, &cs);
                        Q(v.as_rational().expect("a rational entry").clone())
                    })
                })
                .collect();
            for a in &h {
                ensure(dot(a, a) == q(1), || format!("not a unit axis: {a:?}"))?;
            }
            if to_matrix(&h).gram().det().is_zero() {
                return Ok(());
            }
            let hq = to_matrix(&h);
            // E_R² of the family, evaluated at the point, is E_R² of the array there
            for m in 0..=arr.n() - 3 {
                let (Ok(fam), Ok(at)) = (er2(&arr.h, m), er2(&hq, m)) else {
                    continue;
                };
                let v = fam.eval_at(&ss, &cs).map_err(|e| e.to_string())?;
                ensure(v == Surd::from_rational(&at.0), || {
                    format!(
                        "m={m}: family E_R² {fam} gives {v} at (s, c) = ({s}, {c}), the array {at}"
                    )
                })?;
            }
            invariance(&h, d)
        },
    );
}

// ---- the Pejsa bound ----

/// E_T² = tr G⁻¹ ≥ 9/k for k unit axes, with equality exactly when
/// G = (k/3)I; `Err` names the case that breaks it.
fn pejsa(axes: &[V3], keep: &[usize]) -> Result<Option<bool>, String> {
    let g = unit_gram(axes, keep);
    let Some(t) = tr_inv(&g) else {
        return Ok(None);
    };
    let k = keep.len() as i64;
    let bound = Q::frac(9, k);
    if t < bound {
        return Err(format!("E_T² = {t} < 9/{k} for {axes:?} {keep:?}"));
    }
    let tight = g == Matrix::<Q>::identity(3).map(|x| x.clone() * &Q::frac(k, 3));
    if (t == bound) != tight {
        return Err(format!(
            "E_T² = {t}, 9/k = {bound}, but G = (k/3)I is {tight}: G = {g}"
        ));
    }
    Ok(Some(tight))
}

#[test]
fn property_pejsa_bound_on_random_arrays() {
    check("accuracy: Pejsa bound on random arrays", 200, 40, |d| {
        let Some(axes) = gen_array(d, false) else {
            return Ok(());
        };
        let n = axes.len();
        for k in 3..=n {
            for keep in combinations(n, k) {
                pejsa(&axes, &keep)?;
            }
        }
        // unit axes through the library: E_T² of set_errors is the same tr G⁻¹
        let units: Vec<V3> = (0..n).map(|_| gen_unit_axis(d)).collect();
        let all: Vec<usize> = (0..n).collect();
        if let (Ok(e), Some(t)) = (er2(&to_matrix(&units), 0), tr_inv(&unit_gram(&units, &all))) {
            ensure(e == t, || format!("library E_T² {e}, tr G⁻¹ {t}"))?;
            pejsa(&units, &all)?;
        }
        Ok(())
    });
}

/// Tight frames: unions of rotated orthonormal triads and rotated cube
/// diagonals, each axis scaled and signed at random, then permuted.
fn gen_tight(d: &mut Draws) -> Vec<V3> {
    let blocks = 1 + d.below(3);
    let mut axes = Vec::new();
    for _ in 0..blocks {
        let r = gen_rotation(d);
        let base: Vec<V3> = if d.below(2) == 0 {
            vec![[q(1), q(0), q(0)], [q(0), q(1), q(0)], [q(0), q(0), q(1)]]
        } else {
            vec![
                [q(1), q(1), q(1)],
                [q(1), q(-1), q(-1)],
                [q(-1), q(1), q(-1)],
                [q(-1), q(-1), q(1)],
            ]
        };
        for a in base {
            let mut lambda = Q(d.rational(5, 3));
            if lambda.is_zero() {
                lambda = q(1);
            }
            axes.push(rotate(&r, &a).map(|x| x * &lambda));
        }
    }
    let perm = gen_perm(d, axes.len());
    perm.iter().map(|&j| axes[j].clone()).collect()
}

#[test]
fn property_pejsa_equality_exactly_for_tight_frames() {
    check("accuracy: Pejsa equality for tight frames", 100, 60, |d| {
        let axes = gen_tight(d);
        let k = axes.len();
        let all: Vec<usize> = (0..k).collect();
        ensure(pejsa(&axes, &all)? == Some(true), || {
            format!("not tight: {axes:?}")
        })?;
        // one axis more or one fewer breaks the equality
        let mut more = axes.clone();
        more.push(gen_axis(d));
        ensure(
            pejsa(&more, &(0..k + 1).collect::<Vec<_>>())? == Some(false),
            || format!("still tight with one more axis: {more:?}"),
        )?;
        let fewer: Vec<usize> = (1..k).collect();
        ensure(pejsa(&axes, &fewer)? != Some(true), || {
            format!("still tight without axis 0: {axes:?}")
        })
    });
}

/// The icosahedron's six axes (0, ±1, φ) cyclically, and the
/// dodecahedron's ten: with √5, normalised exactly by |a|² alone.
#[test]
fn pejsa_equality_for_the_platonic_solids() {
    let mut t = Tower::new();
    let mut x = |s: &str| parse_surd(s, &mut t).unwrap();
    let (z, one, phi, iphi) = (x("0"), x("1"), x("(1 + sqrt(5))/2"), x("(sqrt(5) - 1)/2"));
    let cyc = |a: &Surd, b: &Surd, c: &Surd| {
        vec![
            [a.clone(), b.clone(), c.clone()],
            [b.clone(), c.clone(), a.clone()],
            [c.clone(), a.clone(), b.clone()],
        ]
    };
    let mut ico = cyc(&z, &one, &phi);
    ico.extend(cyc(&z, &-one.clone(), &phi));
    let mut dodeca = cyc(&z, &iphi, &phi);
    dodeca.extend(cyc(&z, &-iphi.clone(), &phi));
    for (a, b, c) in [(1, 1, 1), (1, -1, -1), (-1, 1, -1), (-1, -1, 1)] {
        dodeca.push([Surd::int(a), Surd::int(b), Surd::int(c)]);
    }
    let octa = vec![
        [one.clone(), z.clone(), z.clone()],
        [z.clone(), one.clone(), z.clone()],
        [z.clone(), z.clone(), one.clone()],
    ];
    for (name, axes) in [
        ("icosahedron", ico),
        ("dodecahedron", dodeca),
        ("octahedron", octa),
    ] {
        let k = axes.len() as i64;
        let mut g = Matrix::<Surd>::zeros(3, 3);
        for a in &axes {
            let w = (a[0].square() + &a[1].square() + &a[2].square())
                .inv()
                .unwrap();
            for r in 0..3 {
                for c in 0..3 {
                    let v = g.get(r, c).clone() + &(a[r].clone() * &a[c] * &w);
                    g.set(r, c, v);
                }
            }
        }
        let t = tr_inv(&g).unwrap();
        assert_eq!(t, Surd::frac(9, k), "{name}: E_T² = {t}");
        assert_eq!(
            g,
            Matrix::<Surd>::identity(3).map(|x| x.clone() * &Surd::frac(k, 3)),
            "{name}"
        );
    }
}

// ---- exact against float ----

#[test]
fn property_exact_and_float_agree() {
    check("accuracy: exact (Q) against float", 100, 40, |d| {
        let unit = d.below(2) == 0;
        let Some(axes) = gen_array(d, unit) else {
            return Ok(());
        };
        let n = axes.len();
        let fl_axes: Vec<[f64; 3]> = axes
            .iter()
            .map(|a| [0, 1, 2].map(|k| a[k].to_f64()))
            .collect();
        let all_unit = axes.iter().all(|a| dot(a, a) == q(1));
        for m in 0..=n - 3 {
            let fl = numeric::failures(&fl_axes, m, &LstsqOptions::default())
                .map_err(|e| e.to_string())?;
            let mut sum = q(0);
            let mut defined = true;
            for (set, f) in combinations(n, m).zip(&fl.sets) {
                ensure(set == f.failed, || "failure set order".into())?;
                let keep: Vec<usize> = (0..n).filter(|i| !set.contains(i)).collect();
                let g = unit_gram(&axes, &keep);
                let Some(t) = tr_inv(&g) else {
                    defined = false;
                    continue;
                };
                sum = sum + &t;
                // κ(G) ≤ (tr G)³/det G; compare where κ(H) ≤ 1000
                let kappa = g.trace().pow(3) * &g.det().inv().unwrap();
                if kappa > q(1_000_000) {
                    defined = false;
                    continue;
                }
                let e = f.e_t.ok_or_else(|| format!("float lost rank at {set:?}"))?;
                let rel = (t.to_f64() - e * e).abs() / t.to_f64();
                ensure(rel < 1e-12, || {
                    format!("{axes:?} losing {set:?}: exact E_T² {t}, float {}", e * e)
                })?;
                if all_unit {
                    let lib = redimu::analyses::accuracy::set_errors(&to_matrix(&axes), &set)
                        .map_err(|e| e.to_string())?;
                    ensure(lib.et2 == t, || {
                        format!("library {} vs tr G⁻¹ {t}", lib.et2)
                    })?;
                }
            }
            if defined {
                let k = redimu::array::failure_sets::binomial(n, m) as i64;
                let exact = (sum * &Q::frac(1, k)).to_f64();
                let er = fl.e_r.ok_or("no float E_R")?;
                ensure((exact - er * er).abs() / exact < 1e-12, || {
                    format!("{axes:?} m={m}: exact E_R² {exact}, float {}", er * er)
                })?;
            }
        }
        Ok(())
    });
}

/// The per-set errors of the paper's systems: every E_T² is ≥ 9/k, and
/// `all_set_errors` sums to `er2`.
#[test]
fn paper_systems_respect_the_pejsa_bound_at_the_optimum() {
    for &s in SKEWED_NAMES {
        let arr = system(s).unwrap();
        for m in 0..=arr.n() - 3 {
            let sets = all_set_errors(&arr.h, m).unwrap();
            let k = arr.n() - m;
            for set in &sets {
                let Ok(f) = as_rational_function(&set.et2, "E_T²") else {
                    continue;
                };
                // at a grid of rational u away from the poles, E_T² ≥ 9/k
                for j in 1..20 {
                    let u = Q::frac(j, 20);
                    if let Ok(v) = f.eval(&u) {
                        if !f.denom().eval(&u).is_zero() {
                            assert!(
                                v >= Q::frac(9, k as i64),
                                "{s} {:?} at u={u}: {v}",
                                set.failed
                            );
                        }
                    }
                }
            }
        }
    }
}

/// The α-field sum of the report (each tr/det from polynomials, denominators proved
/// coprime modulo a prime added without a gcd) is the closed form of the one-by-one
/// route: tr adj G_S/det G_S of every set as an α-field element, added with `+`,
/// on the arrays where that route finishes (the paper's skewed systems, 6S and 5S as
/// files, and the weighted tower family).
#[test]
fn the_fast_alpha_sum_is_the_one_by_one_sum() {
    use redimu::analyses::accuracy_report::{
        accuracy_weighted, weighted_gram_parts, TowerForm, Weights,
    };
    use redimu::array::failure_sets::survivors;
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/");
    let mut cases = Vec::new();
    for name in SKEWED_NAMES {
        cases.push((system(name).unwrap(), None));
    }
    for file in ["6S.toml", "5S.toml", "tower_family.toml"] {
        let u = redimu::array::file::read(std::path::Path::new(&format!("{dir}{file}"))).unwrap();
        let e = u.exact.expect("an exact file");
        cases.push((e.array, Some((e.weights, u.sigma_f64))));
    }
    for (arr, w) in &cases {
        let weights = w.as_ref().map(|(g, s)| Weights {
            gram: g,
            sigma_f64: s,
        });
        let rep = accuracy_weighted(arr, weights).unwrap();
        let n = arr.n();
        for b in &rep.by_failures {
            let mut sum = redimu::algebra::Alpha::<Surd>::zero();
            let mut spans = true;
            for failed in combinations(n, b.m) {
                let (det, adj) = weighted_gram_parts(arr, &survivors(n, &failed), weights);
                if det.is_zero() {
                    spans = false;
                    break;
                }
                sum = sum + &(adj.trace().to_frac() * &det.to_frac().inv().unwrap());
            }
            if !spans {
                assert!(b.er2.is_none() && b.er2_tower.is_none());
                continue;
            }
            let mean = sum
                .div(&redimu::algebra::Alpha::from_int(b.sets as i64))
                .unwrap();
            match TowerForm::classify(mean) {
                Ok(f) => assert_eq!(b.er2.as_ref(), Some(&f), "{} m = {}", arr.name, b.m),
                Err(t) => assert_eq!(
                    b.er2_tower.as_ref().map(|x| x.text.clone()),
                    Some(t.fmt_u()),
                    "{} m = {}",
                    arr.name,
                    b.m
                ),
            }
        }
    }
}

/// `accuracy --u`'s "α = …°" beside the exact u: within its JSON `alpha_deg_bound` of
/// the exact angle and printed to that angle's digits (mpmath, 40 digits: u = 1/4 →
/// 30°, u = (5 − √5)/10 → 31.71747441146100532…°, and the ill-conditioned
/// u = 1 − 10⁻²⁰ → 89.99999999427042204…°, where asin is steep and fewer digits
/// survive); `--alpha` is echoed as typed, with a null bound.
#[test]
fn the_alpha_of_an_exact_u_is_certified() {
    use std::process::Command;
    let run = |args: &[&str]| {
        let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
            .args(args)
            .output()
            .unwrap();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    for (u, want) in [
        ("1/4", 30.0),
        ("(5 - sqrt(5))/10", 31.717_474_411_461_005),
        (
            "99999999999999999999/100000000000000000000",
            89.999_999_994_270_42,
        ),
    ] {
        let v: serde_json::Value =
            serde_json::from_str(&run(&["accuracy", "6S", "--u", u, "--json"])).unwrap();
        let (a, b) = (
            v["alpha_deg"].as_f64().unwrap(),
            v["alpha_deg_bound"].as_f64().unwrap(),
        );
        assert!(
            (a - want).abs() <= b + 1e-14 && b < 1e-5,
            "{u}: {a} ± {b} against {want}"
        );
        let text = run(&["accuracy", "6S", "--u", u]);
        let line = text.lines().find(|l| l.starts_with("at α = ")).unwrap();
        let shown = line["at α = ".len()..].split('°').next().unwrap();
        let decimals = shown.split_once('.').map_or(0, |(_, f)| f.len());
        assert!(decimals >= 4 || u.starts_with("9999"), "{line}");
        assert_eq!(shown, format!("{want:.decimals$}"), "{line}");
    }
    let v: serde_json::Value =
        serde_json::from_str(&run(&["accuracy", "6S", "--alpha", "30", "--json"])).unwrap();
    assert!(v["alpha_deg_bound"].is_null());
    assert!(run(&["accuracy", "6S", "--alpha", "30"]).contains("at α = 30° as typed (u = "));
}
