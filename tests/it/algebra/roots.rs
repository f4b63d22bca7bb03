//! Root isolation against a fine f64 sampling, and real algebraic numbers.

use super::gen::{check, ensure, Draws, PropResult};
use super::structs::bq;
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::Signed;
use redimu::algebra::{parse_real_alg, OrderedField, Poly, RealAlg, Ring, ToF64, Q};

/// Sign changes of the f64 image of p on [−6, 6] with step 1/256: the cells
/// (left ends) where the sign changes, zeros skipped.
fn sampled_changes<F: OrderedField>(p: &Poly<F>) -> Vec<f64> {
    let pf: Vec<f64> = p.coeffs().iter().map(|c| c.to_f64()).collect();
    let eval = |x: f64| pf.iter().rev().fold(0.0, |acc, c| acc * x + c);
    let mut out = Vec::new();
    let (mut last, mut last_x) = (0.0f64, -6.0);
    let n = 12 * 256;
    for i in 0..=n {
        let x = -6.0 + f64::from(i) / 256.0;
        let y = eval(x);
        if y != 0.0 {
            if last != 0.0 && (y > 0.0) != (last > 0.0) {
                out.push(last_x);
            }
            last = y;
            last_x = x;
        }
    }
    out
}

/// p = lead·Π(x − rᵢ)·(maybe x² + k) + (maybe a tiny perturbation), with
/// rᵢ = kᵢ/2 + shiftᵢ, distinct integers kᵢ in [−8, 8] and |shiftᵢ| < 1/8.
fn gen_separated<F: OrderedField>(
    d: &mut Draws,
    max_roots: u64,
    shift: &impl Fn(&mut Draws) -> F,
) -> Poly<F> {
    let n = 1 + d.below(max_roots) as usize;
    let mut ks: Vec<i64> = Vec::new();
    for _ in 0..n {
        let k = d.small(8);
        if !ks.contains(&k) {
            ks.push(k);
        }
    }
    let lead = 1 + d.small(4).abs();
    let mut p = Poly::constant(F::from_int(if d.one_in(2) { -lead } else { lead }));
    for k in &ks {
        let r = F::from_rational(&BigRational::new(BigInt::from(*k), BigInt::from(2))) + &shift(d);
        p = p * &Poly::new(vec![-r, F::one()]);
    }
    if d.one_in(3) {
        p = p * &Poly::from_ints(&[1 + d.below(4) as i64, 0, 1]);
    }
    if d.one_in(2) {
        // ε·x^j below the leading term, ε ~ 10⁻⁷: the roots move a little.
        let deg = p.degree().unwrap_or(0);
        let j = d.below(deg.max(1) as u64) as usize;
        let eps = BigRational::new(BigInt::from(d.small(9)), BigInt::from(10_000_000));
        p = p + &Poly::monomial(F::from_rational(&eps), j);
    }
    p
}

pub fn isolation_laws<F: OrderedField>(p: &Poly<F>) -> PropResult {
    let roots = p.isolate_real_roots().map_err(|e| e.to_string())?;
    let sampled = sampled_changes(p);
    ensure(roots.len() == sampled.len(), || {
        format!(
            "isolation found {} roots, f64 sampling sees {} sign changes at {sampled:?}: {roots:?}",
            roots.len(),
            sampled.len()
        )
    })?;
    let sf = p.squarefree_part();
    for (i, iv) in roots.iter().enumerate() {
        if i > 0 {
            ensure(roots[i - 1].hi <= iv.lo, || {
                "intervals overlap or are unsorted".into()
            })?;
        }
        if iv.is_exact() {
            ensure(p.sign_at(&iv.lo) == 0, || {
                format!("exact root {} is not a root", iv.lo)
            })?;
        } else {
            ensure(iv.lo < iv.hi, || "lo > hi".into())?;
            ensure(sf.sign_at(&iv.lo) * sf.sign_at(&iv.hi) < 0, || {
                format!("no sign change over {iv}")
            })?;
            // (count_roots rebuilds the Sturm chain: check the first only.)
            ensure(i > 0 || p.count_roots(&iv.lo, &iv.hi).unwrap() == 1, || {
                format!("{iv} does not hold exactly one root")
            })?;
        }
        let x = sf.root_to_f64(iv);
        let cell = sampled[i];
        ensure(x >= cell - 1e-9 && x <= cell + 1.0 / 256.0 + 1e-9, || {
            format!("root {i} at {x} is not in the sampled cell [{cell}, {cell}+1/256]")
        })?;
    }
    // Multiplicity does not change the distinct roots.
    if p.degree().unwrap_or(0) > 5 {
        return Ok(());
    }
    let lin = Poly::new(vec![F::from_int(0), F::one()]);
    let q = p.clone() * p * &lin;
    let rq = q.isolate_real_roots().map_err(|e| e.to_string())?;
    let has_zero = p.sign_at(&bq(0)) == 0;
    ensure(rq.len() == roots.len() + usize::from(!has_zero), || {
        format!(
            "p²·x has {} distinct roots, p has {}",
            rq.len(),
            roots.len()
        )
    })
}

/// Root isolation for polynomials with well separated roots over F.
pub fn isolation_props<F, G>(name: &str, tests: u64, max_roots: u64, shift: G)
where
    F: OrderedField,
    G: Fn(&mut Draws) -> F + 'static,
{
    check(
        &format!("root isolation vs f64 sampling: {name}"),
        tests,
        48,
        move |d| {
            let p = gen_separated(d, max_roots, &shift);
            isolation_laws(&p).map_err(|e| format!("{e}\n  p = {p}"))
        },
    );
}

/// A polynomial over Q with rational and quadratic real roots.
fn gen_alg_poly(d: &mut Draws) -> Poly<Q> {
    let mut p: Poly<Q> = Poly::one();
    let factors = 1 + d.below(3);
    for _ in 0..factors {
        match d.below(3) {
            0 => p = p * &Poly::new(vec![Q(-d.rational(9, 4)), Q::one()]),
            1 => {
                // (x − a)² − m for a small non-square-or-not m ≥ 1.
                let a = Q(d.rational(6, 3));
                let m = Q(bq(1 + d.below(12) as i64));
                let xa = Poly::new(vec![-a, Q::one()]);
                p = p * &(xa.clone() * &xa - &Poly::constant(m));
            }
            _ => p = p * &Poly::from_ints(&[-(2 + d.below(5) as i64), 0, 0, 1]), // x³ − k
        }
    }
    p
}

/// Real algebraic numbers: sorted, printing then parsing gives them back,
/// the order agrees with f64 where apart, sign_of agrees with f64.
pub fn real_alg_props(tests: u64) {
    check("real algebraic numbers", tests, 32, |d| {
        let p = gen_alg_poly(d);
        let rs = RealAlg::roots_of(&p).map_err(|e| e.to_string())?;
        for (i, r) in rs.iter().enumerate() {
            let f = r.to_f64();
            ensure(
                p.eval(&Q(BigRational::from_float(f).unwrap())).0.abs() < bq(1) / bq(1_000_000),
                || format!("{r} ≈ {f} is not near a root of {p}"),
            )?;
            if i > 0 {
                ensure(rs[i - 1].cmp(r).is_lt(), || {
                    format!("roots unsorted: {} !< {r}", rs[i - 1])
                })?;
                ensure(r.cmp(&rs[i - 1]).is_gt(), || {
                    "cmp not antisymmetric".to_string()
                })?;
            }
            let text = r.to_string();
            let back = parse_real_alg(&text).map_err(|e| format!("parse_real_alg({text}): {e}"))?;
            ensure(back == *r, || format!("{text} parses to {back}"))?;
            ensure(r.cmp(r).is_eq(), || "x ≠ x".into())?;
            // The same number as a root of a different polynomial.
            let p2 = p.clone() * &Poly::from_ints(&[-7, 0, 0, 0, 0, 1]);
            let same = RealAlg::roots_of(&p2).unwrap().into_iter().find(|x| x == r);
            ensure(same.is_some(), || {
                format!("{r} not found among the roots of {p2}")
            })?;
            // sign_of against f64 where q(θ) is not tiny.
            let q: Poly<Q> = Poly::new(vec![
                Q(d.rational(9, 5)),
                Q(d.rational(9, 5)),
                Q(d.rational(9, 5)),
            ]);
            let qf = q
                .coeffs()
                .iter()
                .rev()
                .fold(0.0, |acc, c| acc * f + c.to_f64());
            if qf.abs() > 1e-6 {
                ensure(r.sign_of(&q) == if qf > 0.0 { 1 } else { -1 }, || {
                    format!(
                        "sign of {q} at {r} ≈ {f}: exact {} but f64 {qf}",
                        r.sign_of(&q)
                    )
                })?;
            }
            // Rationals strictly inside the interval compare right.
            let iv = r.interval();
            let mid = (&iv.lo + &iv.hi) / bq(2);
            let m = RealAlg::from_rational(&mid);
            let midf = Q(mid).to_f64();
            if (midf - f).abs() > 1e-9 {
                ensure(r.cmp(&m) == f.partial_cmp(&midf).unwrap(), || {
                    format!("{r} ≈ {f} vs the rational {midf}: cmp says {:?}", r.cmp(&m))
                })?;
            }
        }
        Ok(())
    });
}
