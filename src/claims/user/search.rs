//! Claims about all arrays of n axes, decided against the seeded search of
//! `redimu optimize` (`analyses::design`).
//!
//! The search works in f64. What it finds is moved to an exact array: each unit axis
//! a is mapped by stereographic projection to the plane, rounded there to a rational
//! point p, and mapped back, a = (2p₁, 2p₂, ±(1 − |p|²))/(1 + |p|²), a rational point of
//! the unit sphere. The objective of that exact array is computed exactly (E_R² as the
//! accuracy report computes a fixed array's, `accuracy_report::fixed_er2`, its sweep and
//! each distinct det G_S charged to the run's work meter before they are formed; the
//! parity index by `analyses::fdi`). A value
//! strictly below the claimed optimum is then a proof that the claim fails. A search
//! that finds nothing better proves nothing: the verdict is `conditional`, method
//! `sampled`, and the evidence says "supported by search, not proved" — unless a
//! lemma proves optimality outright (the trace bound for E_R(n,0), the Welch bound or
//! the plane bound for the parity index), in which case the search is a cross-check.

use super::decide::{fixed_h, Decider, Outcome};
use super::spec::{ClaimSpec, Kind, Objective};
use crate::algebra::parity_work::parity_index_ops;
use crate::algebra::{
    AlphaPoly, Env, Field, Matrix, OrderedField, Poly, Ring, Surd, ToF64, Tower, Q,
};
use crate::analyses::accuracy_report::{fixed_er2, FixedEr2};
use crate::analyses::design::{search, FailureTable, Objective as SearchObjective, SearchOptions};
use crate::analyses::fdi::{column_cos2, parity_projector};
use crate::array::SensorArray;
use crate::claims::verdict::{Method, Verdict};
use crate::error::{Error, Result};
use num_bigint::BigInt;
use num_rational::BigRational;
use serde_json::{json, Value};

/// The rational point of the unit sphere near the unit vector `a` (stereographic
/// projection from the pole farther from `a`, rounded to denominator 2⁴⁰).
///
/// ```
/// use redimu::claims::user::search::rational_unit;
/// use redimu::algebra::{Field, Ring, Q};
/// let a = rational_unit(&[0.6, 0.0, 0.8]);
/// let n2 = a[0].clone() * &a[0] + &(a[1].clone() * &a[1]) + &(a[2].clone() * &a[2]);
/// assert_eq!(n2, Q::one());
/// ```
pub fn rational_unit(a: &[f64; 3]) -> [Q; 3] {
    let up = a[2] >= 0.0;
    let d = if up { 1.0 + a[2] } else { 1.0 - a[2] };
    let scale = BigInt::from(1u64 << 40);
    let round = |x: f64| {
        let v = (x * (1u64 << 40) as f64).round();
        Q(BigRational::new(BigInt::from(v as i64), scale.clone()))
    };
    let (p1, p2) = (round(a[0] / d), round(a[1] / d));
    let r2 = p1.clone() * &p1 + &(p2.clone() * &p2);
    let den = Q::one() + &r2;
    let two = Q::int(2);
    let z = if up {
        Q::one() - &r2
    } else {
        r2.clone() - &Q::one()
    };
    [
        (two.clone() * &p1).div(&den).expect("1 + |p|² > 0"),
        (two * &p2).div(&den).expect("1 + |p|² > 0"),
        z.div(&den).expect("1 + |p|² > 0"),
    ]
}

/// max cos² between two columns of V (`None` when a column of V vanishes: a sensor in
/// no parity relation).
pub fn parity_index2<F: OrderedField>(h: &Matrix<F>) -> Option<F> {
    let p = parity_projector(h).ok()?;
    if (0..h.rows()).any(|i| p.get(i, i).is_zero()) {
        return None;
    }
    column_cos2(&p)
        .into_iter()
        .map(|(_, _, c)| c)
        .reduce(|a, b| if (b.clone() - &a).signum() > 0 { b } else { a })
}

/// Charges the parity-column index of the fixed array `h` (array `array` of claim
/// `claim`) to the run's meter before it is formed
/// ([`crate::algebra::budget::WorkMeter::check_parity_index`], the model of
/// [`parity_index_ops`]); a refusal names the file, the claim and the array.
fn charge_parity_index(
    d: &Decider,
    claim: &str,
    array: &str,
    h: &Matrix<AlphaPoly<Surd>>,
) -> Result<()> {
    let (ops, bits, depth) = parity_index_ops(h);
    let mut m = d.meter();
    m.check_parity_index(ops, || {
        format!(
            "P = I − H G⁻¹ Hᵀ of {} sensors ({bits}-bit rows over one denominator, {depth} \
             level(s) of square roots)",
            h.rows()
        )
    })
    .map_err(|why| super::relations::refused(&m, claim, array, "the parity-column index", &why))
}

fn objective_text(o: Objective) -> String {
    match o {
        Objective::Er(m) => format!("er({m})"),
        Objective::Parity => "parity".into(),
    }
}

fn quantity(o: Objective, n: usize) -> String {
    match o {
        Objective::Er(m) => format!("E_R({n},{m})²"),
        Objective::Parity => "the parity-column index² (max cos² between columns of V)".into(),
    }
}

/// What a search found, made exact.
struct Found {
    axes: Vec<[Q; 3]>,
    exact: Option<Q>,
    best_f64: f64,
    hits: usize,
    starts: usize,
}

/// The exact objective of the search's rational array `axes` for claim `claim`: E_R² as
/// the accuracy report computes a fixed array's ([`fixed_er2`]), its sweep charged to the
/// run's set work and every distinct det G_S to bits of sums of its own (the budget of
/// one report, [`crate::algebra::budget::MAX_SUM_BITS`]) before they are formed; a
/// refusal names the file, the claim and the array searched. `None`: undefined.
fn exact_candidate(d: &Decider, claim: &str, axes: &[[Q; 3]], o: Objective) -> Result<Option<Q>> {
    let n = axes.len();
    let rows: Vec<Vec<AlphaPoly<Surd>>> = axes
        .iter()
        .map(|a| {
            a.iter()
                .map(|x| AlphaPoly::scalar(Poly::constant(Surd::Rat(x.0.clone()))))
                .collect()
        })
        .collect();
    let arr = SensorArray {
        name: format!("the search's rational array of {n} axes"),
        sensors: (0..n).map(|j| format!("s{j}")).collect(),
        h: Matrix::from_rows(rows),
        tower: Tower::new(),
    };
    let Objective::Er(m) = o else {
        charge_parity_index(d, claim, &arr.name, &arr.h)?;
        let h = Matrix::from_rows(axes.iter().map(|a| a.to_vec()).collect());
        return Ok(parity_index2(&h));
    };
    let what = format!("E_R({n},{m})²");
    // The bits of sums of this array alone (one report's budget), its sweep on the run's
    // set work.
    let got = {
        let mut meter = d.meter();
        let run = meter.swap_sum_bits(0);
        let got = fixed_er2(&arr, m, &mut meter);
        meter.swap_sum_bits(run);
        got?
    };
    match got {
        Ok(Some(FixedEr2::Value(Surd::Rat(v)))) => Ok(Some(Q(v))),
        Ok(Some(FixedEr2::NeverSpans(_))) => Ok(None),
        Ok(Some(FixedEr2::Value(_)) | None) => Err(Error::Inconsistency(format!(
            "claim '{claim}': {what} of {} is not a rational number of its exact sweep",
            arr.name
        ))),
        Err(why) => Err(super::relations::refused(
            &d.meter(),
            claim,
            &arr.name,
            &what,
            &why,
        )),
    }
}

fn run_search(
    d: &Decider,
    claim: &str,
    o: Objective,
    n: usize,
    given: &[Vec<[f64; 3]>],
    starts: usize,
    seed: u64,
) -> Result<Found> {
    let obj = SearchObjective::parse(&objective_text(o)).map_err(Error::Inconsistency)?;
    let table = FailureTable::new(n, obj.max_failures(n)).map_err(Error::Usage)?;
    let opts = SearchOptions {
        starts,
        seed,
        ..SearchOptions::default()
    };
    let r = search(&obj, &table, given, &opts, &mut |_, _| {}).map_err(Error::Inconsistency)?;
    let axes: Vec<[Q; 3]> = r.axes.iter().map(rational_unit).collect();
    let exact = exact_candidate(d, claim, &axes, o)?;
    Ok(Found {
        axes,
        exact,
        best_f64: r.value,
        hits: r.hits(),
        starts: r.starts.len(),
    })
}

fn found_json(f: &Found) -> Value {
    json!({
        "starts": f.starts,
        "hits_within_1e-6": f.hits,
        "best_f64": f.best_f64,
        "rational_axes": f.axes.iter().map(|a| a.iter().map(|x| x.to_string()).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "exact_value": f.exact.as_ref().map(|x| x.to_string()),
        "exact_value_f64": f.exact.as_ref().map(|x| x.to_f64()),
    })
}

/// A lemma's lower bound on the objective over all arrays of n axes, when it is
/// attained by `value`: (the bound, the lemma).
fn proved_optimal(
    o: Objective,
    n: usize,
    value: &Surd,
    tower: &Tower,
) -> Option<(String, &'static str)> {
    let bound: Surd = match (o, n) {
        (Objective::Er(0), _) => Surd::frac(9, n as i64),
        (Objective::Parity, 4) => Surd::one(),
        (Objective::Parity, 5) => {
            let mut t = tower.clone();
            crate::algebra::parse_surd("(3 + sqrt(5))/8", &mut t).ok()?
        }
        (Objective::Parity, _) => Surd::frac(3, ((n - 3) * (n - 1)) as i64),
        _ => return None,
    };
    if value != &bound {
        return None;
    }
    let lemma = match o {
        Objective::Er(_) => "trace bound: tr G⁻¹ ≥ 9/tr G = 9/n for n unit axes (AM–HM on the eigenvalues of G)",
        Objective::Parity if n == 4 => "n = 4: the parity space is a line, every two columns of V are parallel, the index is 1 for every array",
        Objective::Parity if n == 5 => "n = 5: five lines through the origin of a plane have two at an angle ≤ π/5, so max cos² ≥ cos²(π/5) = (3 + √5)/8",
        Objective::Parity => "Welch bound: n unit vectors in R^(n−3) have max cos² ≥ 3/((n − 3)(n − 1))",
    };
    Some((bound.to_string(), lemma))
}

/// `optimal`: the array is optimal among all arrays of its n for the objective.
pub fn optimal(
    d: &Decider,
    c: &ClaimSpec,
    i: usize,
    o: Objective,
    starts: usize,
    seed: u64,
) -> Result<Outcome> {
    let a = &d.file.arrays[i];
    let n = a.array.n();
    let what = quantity(o, n);
    // The array's own value: E_R² as `er2` claims compute it, charged first.
    let mine = match o {
        Objective::Er(m) => d.fixed_er2(&c.id, i, m)?.ok(),
        Objective::Parity => {
            charge_parity_index(d, &c.id, &a.id, &a.array.h)?;
            parity_index2(&fixed_h(&a.array))
        }
    };
    let Some(mine) = mine else {
        return Ok(Outcome::new(
            Verdict::Fails,
            Method::Exact,
            format!(
                "{what} of {} is undefined (rank or a vanishing column of V)",
                a.id
            ),
            json!({"objective": objective_text(o), "undefined": true}),
        ));
    };
    let given = vec![crate::algebra::sym3::unit_rows(&a.array.h_f64(0.0))];
    let f = run_search(d, &c.id, o, n, &given, starts, seed)?;
    let proof = proved_optimal(o, n, &mine, &a.array.tower);
    let better = f
        .exact
        .as_ref()
        .is_some_and(|x| (Surd::Rat(x.0.clone()) - &mine).signum() < 0);
    let mut ev = json!({
        "objective": objective_text(o),
        "quantity": what,
        "value": mine.to_string(),
        "value_f64": mine.to_f64(),
        "search": found_json(&f),
        "seed": seed,
    });
    let obj = ev.as_object_mut().expect("object");
    if better {
        if proof.is_some() {
            return Err(Error::Inconsistency(format!(
                "claim '{}': the search found an exact array below a proved lower bound",
                c.id
            )));
        }
        let x = f.exact.as_ref().expect("better");
        obj.insert("counterexample".into(), Value::Bool(true));
        return Ok(Outcome::new(
            Verdict::Fails,
            Method::Exact,
            format!("not optimal: the search (seed {seed}) found rational unit axes with {what} = {} < {} = {:.9} (exact)", x.to_f64(), mine, mine.to_f64()),
            ev,
        ));
    }
    if let Some((bound, lemma)) = proof {
        obj.insert("lower_bound".into(), Value::String(bound.clone()));
        obj.insert("proof".into(), Value::String(lemma.into()));
        return Ok(Outcome::new(
            Verdict::Holds,
            Method::Exact,
            format!("{what} = {mine} attains the lower bound {bound} over all arrays of {n} (proved); the search found nothing below it"),
            ev,
        ));
    }
    obj.insert(
        "proof".into(),
        Value::String("none: supported by search, not proved".into()),
    );
    Ok(Outcome::new(
        Verdict::Conditional,
        Method::Sampled,
        format!("supported by search, not proved: {} starts (seed {seed}) found nothing below {what} = {:.9}; best found exactly {}", f.starts, mine.to_f64(), f.exact.as_ref().map_or("undefined".into(), |x| format!("{:.9}", x.to_f64()))),
        ev,
    ))
}

/// `lower_bound`: no array of n axes has E_R(n,m)² below value(n), for each n listed.
pub fn lower_bound(d: &Decider, c: &ClaimSpec) -> Result<Outcome> {
    let Kind::LowerBound {
        m,
        n,
        value,
        starts,
        seed,
    } = &c.kind
    else {
        unreachable!("a lower_bound claim")
    };
    let mut rows = Vec::new();
    let mut counter = Vec::new();
    for &k in n {
        let mut env: Env<Surd> = Env::new(Tower::new());
        env.bind("n", Surd::int(k as i64));
        let bound = env
            .eval_str(value)
            .map_err(|e| d.bad(&c.id, format!("value '{value}' at n = {k}: {e}")))?;
        let f = run_search(d, &c.id, Objective::Er(*m), k, &[], *starts, *seed)?;
        let below = f
            .exact
            .as_ref()
            .is_some_and(|x| (Surd::Rat(x.0.clone()) - &bound).signum() < 0);
        if below {
            counter.push(k);
        }
        rows.push(json!({"n": k, "bound": bound.to_string(), "bound_f64": bound.to_f64(), "below_bound": below, "search": found_json(&f)}));
    }
    let ev = json!({"m": m, "bound": value, "by_n": rows, "seed": seed, "proof": if counter.is_empty() { "none: supported by search, not proved" } else { "a counterexample, checked exactly" }});
    if !counter.is_empty() {
        return Ok(Outcome::new(
            Verdict::Fails,
            Method::Exact,
            format!(
                "the search found exact arrays with E_R(n,{m})² below {value} for n = {counter:?}"
            ),
            ev,
        ));
    }
    Ok(Outcome::new(
        Verdict::Conditional,
        Method::Sampled,
        format!("supported by search, not proved: for n = {n:?}, {starts} starts each (seed {seed}) found no array with E_R(n,{m})² below {value}"),
        ev,
    ))
}
