//! The parity-relation kinds of a claims file: `relation` (vᵀω = 0 for error-free
//! outputs, identically / at α / never), `parity_span` (the relations span the parity
//! space) and `moves` (which relations a fault on one sensor moves).
//!
//! With error-free outputs ω = H ω_x (eq 28 of TM-296), a coefficient vector v gives a
//! relation vᵀω = 0 for every body rate iff vᵀH = 0. The three components of vᵀH are
//! computed over the α-field (`analyses::parity::residual`) and where they vanish
//! together for α ∈ (0°, 90°) is decided by `algebra::alpha_zeros::common_zeros`. A fixed
//! array is the same computation with constant entries: vᵀH is zero or it is not.

use super::decide::Outcome;
use super::spec::{ArraySpec, Relations, Validity};
use crate::algebra::alpha_zeros::{common_zeros, Vanishing};
use crate::algebra::budget::WorkMeter;
use crate::algebra::{linear, Alpha, Matrix, Poly, RatFunc, RealAlg, Ring, Surd};
use crate::analyses::parity::{h_alpha, residual};
use crate::analyses::parity_float::{alpha_f64, h_f64};
use crate::array::systems::paper_env;
use crate::claims::verdict::{Method, Verdict};
use crate::error::{Error, Result};
use serde_json::{json, Value};
use std::cmp::Ordering;

/// One relation evaluated on one array.
#[derive(Clone, Debug)]
pub struct Evaluated {
    /// Its name.
    pub name: String,
    /// v, over the α-field (constants for a fixed array).
    pub v: Vec<Alpha<Surd>>,
    /// vᵀH.
    pub residual: Vec<Alpha<Surd>>,
    /// Where vᵀH = 0 for α ∈ (0°, 90°) (a fixed array: `Identically` or `Never`).
    pub validity: Vanishing,
}

/// The coefficient vectors of relations on an array, with the tower they live in.
pub type Values = (Vec<Vec<Alpha<Surd>>>, crate::algebra::Tower);

/// The values of the relations' coefficients on an array (s, c, u are the family's
/// variables, or the instance's constants); the text of why one cannot be evaluated (a
/// variable of a fixed array, a division by zero) or is the zero vector.
pub fn coefficients(a: &ArraySpec, rels: &Relations) -> std::result::Result<Values, String> {
    let konst = |x: &Surd| Alpha::scalar(RatFunc::poly(Poly::constant(x.clone())));
    let mut env = if a.array.is_parametric() {
        paper_env(a.array.tower.clone(), false).map_err(|e| e.to_string())?
    } else {
        let mut env = crate::algebra::expr::Env::new(a.array.tower.clone());
        if let Some(u) = &a.u {
            let (t, s, c) = crate::claims::support::angle_in(&a.id, u, &a.array.tower)
                .map_err(|e| e.message)?;
            env.tower = t;
            env.bind("s", konst(&s));
            env.bind("c", konst(&c));
            env.bind("u", konst(&(s.clone() * &s)));
        }
        env
    };
    let mut out = Vec::new();
    for (name, row) in rels.names.iter().zip(&rels.coefficients) {
        let v = row
            .iter()
            .map(|t| {
                env.eval_str(t).map_err(|e| {
                    format!(
                        "relation '{name}', coefficient '{t}' on array '{}': {e}",
                        a.id
                    )
                })
            })
            .collect::<std::result::Result<Vec<Alpha<Surd>>, String>>()?;
        if v.iter().all(|x| x.is_zero()) {
            return Err(format!("relation '{name}' has every coefficient 0"));
        }
        out.push(v);
    }
    Ok((out, env.tower))
}

/// The input error of a charge refused by `meter` for claim `claim` on array `array`,
/// naming the meter's place (the file) first.
pub(super) fn refused(meter: &WorkMeter, claim: &str, array: &str, what: &str, why: &str) -> Error {
    let place = meter.place().map(|p| format!("{p}: ")).unwrap_or_default();
    Error::Input(crate::error::cut_quoted(&format!(
        "{place}claim '{claim}': array '{array}', {what}: {why}"
    )))
}

/// Evaluates the relations on an array: v ([`coefficients`]), vᵀH and where it
/// vanishes, each relation charged to `meter` before its residual is formed
/// ([`WorkMeter::check_relation`]) and before its common zeros are sought
/// ([`WorkMeter::check_zeros`]; past the budget, an input error naming the file,
/// the claim, the array and the relation). A coefficient that cannot be evaluated is an
/// input error naming the claim (the reader refuses such a file first, with its line).
pub fn evaluate(
    claim: &str,
    a: &ArraySpec,
    rels: &Relations,
    meter: &mut WorkMeter,
) -> Result<Vec<Evaluated>> {
    let (vs, mut tower) = coefficients(a, rels)
        .map_err(|e| Error::Input(crate::error::cut_quoted(&format!("claim '{claim}': {e}"))))?;
    let h = h_alpha(&a.array);
    let mut out = Vec::new();
    for (name, v) in rels.names.iter().zip(vs) {
        meter
            .check_relation(&v, &h)
            .map_err(|why| refused(meter, claim, &a.id, &format!("relation '{name}'"), &why))?;
        let res = residual(&h, &v);
        meter
            .check_zeros(&res)
            .map_err(|why| refused(meter, claim, &a.id, &format!("relation '{name}'"), &why))?;
        let validity = common_zeros(&res, &mut tower)?;
        out.push(Evaluated {
            name: name.clone(),
            v,
            residual: res,
            validity,
        });
    }
    Ok(out)
}

/// A float cross-check of a relation found valid: ‖vᵀH‖/‖v‖ in f64 (numeric's SVD-free
/// route on the normalised axes) at α = 45° for a family, or at the fixed array; a
/// residual ≥ 1e-12 is a defect of redimu.
fn cross_check(a: &ArraySpec, e: &Evaluated) -> Result<f64> {
    let (s, c) = 45.0_f64.to_radians().sin_cos();
    let v: Vec<f64> = e.v.iter().map(|x| alpha_f64(x, s, c)).collect();
    let r = crate::numeric::relation_residual(&h_f64(&a.array, s, c), &v)
        .map_err(|x| Error::Inconsistency(format!("relation {}: {x}", e.name)))?;
    // NaN fails too.
    if r.abs().partial_cmp(&1e-12) != Some(std::cmp::Ordering::Less) {
        return Err(Error::Inconsistency(format!(
            "relation {} on {}: vᵀH = 0 exactly but the f64 residual is {r:e}",
            e.name, a.id
        )));
    }
    Ok(r)
}

fn angles(v: &Vanishing) -> Vec<Value> {
    match v {
        Vanishing::At(z) => z
            .iter()
            .map(|p| json!({"u": p.u.to_string(), "alpha_deg": p.degrees, "alpha_deg_bound": p.degrees_enclosure.radius()}))
            .collect(),
        _ => Vec::new(),
    }
}

/// Whether the angles where a relation vanishes are exactly the claimed ones.
fn same_angles(v: &Vanishing, claimed: &[RealAlg]) -> Result<bool> {
    let Vanishing::At(z) = v else {
        return Ok(false);
    };
    if z.len() != claimed.len() {
        return Ok(false);
    }
    for p in z {
        let u = crate::algebra::parse_real_alg(&p.u.to_string())?;
        if !claimed.iter().any(|c| c.cmp(&u) == Ordering::Equal) {
            return Ok(false);
        }
    }
    Ok(true)
}

/// The verdict of one relation against the claimed validity. A family claimed valid
/// identically that holds at some angles only is `conditional` (the angles are the
/// condition); every other mismatch `fails`.
fn judge(truth: &Vanishing, claimed: &Validity) -> Result<Verdict> {
    Ok(match (claimed, truth) {
        (Validity::Identically, Vanishing::Identically) => Verdict::Holds,
        (Validity::Identically, Vanishing::At(_)) => Verdict::Conditional,
        (Validity::At(None), Vanishing::At(_)) => Verdict::Holds,
        (Validity::At(Some(us)), t @ Vanishing::At(_)) => Verdict::from_bool(same_angles(t, us)?),
        (Validity::Never, Vanishing::Never) => Verdict::Holds,
        _ => Verdict::Fails,
    })
}

fn claimed_word(v: &Validity) -> String {
    match v {
        Validity::Identically => "identically".into(),
        Validity::Never => "never".into(),
        Validity::At(None) => "at some α only".into(),
        Validity::At(Some(us)) => format!(
            "at u = {} only",
            us.iter()
                .map(|u| u.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

fn truth_word(a: &ArraySpec, v: &Vanishing) -> String {
    match (a.array.is_parametric(), v) {
        (false, v) => format!(
            "vᵀH {} 0{}",
            if matches!(v, Vanishing::Identically) {
                "="
            } else {
                "≠"
            },
            a.u.as_ref()
                .map(|u| format!(" at u = {u}"))
                .unwrap_or_default()
        ),
        (true, Vanishing::Identically) => "vᵀH = 0 identically in α".into(),
        (true, Vanishing::Never) => "vᵀH ≠ 0 for every α".into(),
        (true, Vanishing::At(z)) => format!(
            "vᵀH = 0 only at {}",
            z.iter()
                .map(|p| {
                    format!(
                        "u = {} (α = {}°)",
                        p.u,
                        crate::numeric::certify::fmt_degrees(&p.degrees_enclosure, 4)
                    )
                })
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

fn row_json(e: &Evaluated, verdict: Option<Verdict>, float: Option<f64>) -> Value {
    json!({
        "name": e.name,
        "v": e.v.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        "vTH": e.residual.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
        "valid": e.validity.word(),
        "at": angles(&e.validity),
        "verdict": verdict.map(|v| v.as_str()),
        "float_residual": float,
    })
}

/// `relation`: each relation valid as claimed; `holds` when every one is, `fails` when
/// none is, `conditional` otherwise (like a claim about several arrays).
pub fn relation(
    claim: &str,
    a: &ArraySpec,
    rels: &Relations,
    valid: &Validity,
    meter: &mut WorkMeter,
) -> Result<Outcome> {
    let evs = evaluate(claim, a, rels, meter)?;
    let mut vs = Vec::new();
    let mut rows = Vec::new();
    let mut words = Vec::new();
    for e in &evs {
        let v = judge(&e.validity, valid)?;
        let f = match e.validity {
            Vanishing::Identically => Some(cross_check(a, e)?),
            _ => None,
        };
        vs.push(v);
        words.push(format!("{}: {}", e.name, truth_word(a, &e.validity)));
        rows.push(row_json(e, Some(v), f));
    }
    let verdict = super::decide::combine(&vs);
    let summary = if evs.len() == 1 {
        words.pop().unwrap_or_default()
    } else {
        let held = vs.iter().filter(|v| **v == Verdict::Holds).count();
        format!(
            "{held} of {} relations valid {} as claimed{}",
            evs.len(),
            claimed_word(valid),
            if held == evs.len() {
                String::new()
            } else {
                format!(
                    "; not: {}",
                    evs.iter()
                        .zip(&vs)
                        .filter(|(_, v)| **v != Verdict::Holds)
                        .map(|(e, _)| format!("{} ({})", e.name, truth_word(a, &e.validity)))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        )
    };
    Ok(Outcome::new(
        verdict,
        Method::ExactFloat,
        summary,
        json!({"claimed_valid": claimed_word(valid), "relations": rows}),
    ))
}

/// Charges a row reduction of the array's own H or Hᵀ, `m` over the α-field (its rank,
/// or its null space), to `meter` before it runs ([`WorkMeter::check_h_rank`]); a refusal
/// names the file, claim `claim`, the array and the parity space.
pub(super) fn charge_h_rank(
    claim: &str,
    array: &str,
    what: &str,
    m: &Matrix<Alpha<Surd>>,
    meter: &mut WorkMeter,
) -> Result<()> {
    meter
        .check_h_rank(what, m)
        .map_err(|why| refused(meter, claim, array, "the parity space", &why))
}

/// The rank of `m` over the α-field, charged to `meter` first
/// ([`WorkMeter::check_rank`]).
fn rank_metered(
    claim: &str,
    a: &ArraySpec,
    what: &str,
    m: &Matrix<Alpha<Surd>>,
    meter: &mut WorkMeter,
) -> Result<usize> {
    meter
        .check_rank(what, m)
        .map_err(|why| refused(meter, claim, &a.id, "the parity space", &why))?;
    Ok(linear::rank(m))
}

/// `parity_span`: every relation is valid (identically in α for a family) and their rank
/// equals the dimension n − rank H of the parity space; the residuals and both ranks
/// charged to `meter` before they are computed.
pub fn parity_span(
    claim: &str,
    a: &ArraySpec,
    rels: &Relations,
    meter: &mut WorkMeter,
) -> Result<Outcome> {
    let evs = evaluate(claim, a, rels, meter)?;
    let invalid: Vec<&str> = evs
        .iter()
        .filter(|e| !matches!(e.validity, Vanishing::Identically))
        .map(|e| e.name.as_str())
        .collect();
    let h = h_alpha(&a.array);
    let dim = a.array.n() - rank_metered(claim, a, "H", &h, meter)?;
    let vs = Matrix::from_rows(evs.iter().map(|e| e.v.clone()).collect::<Vec<_>>());
    let rank = rank_metered(claim, a, "the relations", &vs, meter)?;
    let ok = invalid.is_empty() && rank == dim;
    let generic = if a.array.is_parametric() {
        " at generic α"
    } else {
        ""
    };
    Ok(Outcome::new(
        Verdict::from_bool(ok),
        Method::Exact,
        if invalid.is_empty() {
            format!(
                "rank of the {} relations = {rank}, dimension of the parity space n − rank H = {dim}{generic}",
                evs.len()
            )
        } else {
            format!("not valid for every α: {}", invalid.join(", "))
        },
        json!({"rank": rank, "dimension": dim, "not_valid": invalid, "relations": evs.iter().map(|e| row_json(e, None, None)).collect::<Vec<_>>()}),
    ))
}

/// `moves`: a fault b on sensor j adds b·v_j to each relation, so it moves exactly the
/// relations whose coefficient of j is not zero (as an element of the α-field: at
/// generic α); the relations charged to `meter` as [`evaluate`] does.
pub fn moves(
    claim: &str,
    a: &ArraySpec,
    rels: &Relations,
    failed: &str,
    claimed: &[String],
    meter: &mut WorkMeter,
) -> Result<Outcome> {
    let evs = evaluate(claim, a, rels, meter)?;
    let j = a.array.index(failed).ok_or_else(|| {
        Error::Input(format!(
            "claim '{claim}': no sensor {}",
            crate::error::quote(failed)
        ))
    })?;
    let moved: Vec<String> = evs
        .iter()
        .filter(|e| !e.v[j].is_zero())
        .map(|e| e.name.clone())
        .collect();
    let mut x = moved.clone();
    let mut y = claimed.to_vec();
    x.sort();
    y.sort();
    Ok(Outcome::new(
        Verdict::from_bool(x == y),
        Method::Exact,
        format!(
            "a fault on {failed} moves {} (the relations with a nonzero coefficient of {failed})",
            if moved.is_empty() {
                "none".to_string()
            } else {
                moved.join(", ")
            }
        ),
        json!({"failed": failed, "moves": moved, "claimed": claimed, "coefficients": evs.iter().map(|e| json!({"name": e.name, "coefficient": e.v[j].to_string()})).collect::<Vec<_>>()}),
    ))
}
