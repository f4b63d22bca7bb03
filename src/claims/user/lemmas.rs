//! Statements about every array of n axes that a search cannot settle, proved once as
//! lemmas (the proofs are in `docs/claims.md`, "Lemmas") and instantiated on the
//! arrays a claim names. The verdict of a lemma claim is `holds` by the proof; each
//! instance is computed exactly when the claim is decided, and an instance that
//! contradicts the lemma is a defect of redimu (exit status 1), never a verdict.
//!
//! * **trace-bound.** For n unit axes, E_R(n,0)² = tr G⁻¹ ≥ 9/tr G = 9/n, with equality
//!   iff G = (n/3)·I: by AM–HM on the eigenvalues λᵢ > 0 of G, Σ 1/λᵢ ≥ 9/Σ λᵢ, and
//!   tr G = Σ |aⱼ|² = n. Tight frames exist for every n ≥ 3 (n axes equally spaced in
//!   azimuth on the cone cos²θ = 1/3).
//! * **sherman-morrison.** If G = (n/3)·I (n ≥ 4), removing the unit axis a gives
//!   G' = (n/3)I − aaᵀ, whose eigenvalues are n/3 (twice) and n/3 − 1, so
//!   E_T² = 6/n + 3/(n − 3) = 9(n − 2)/(n(n − 3)) after any one failure.
//! * **spanning.** A fault f on S (all entries nonzero) is unseen iff f, padded with
//!   zeros, is Hw for some w; faults on S and S′ give one parity vector iff their
//!   difference is some Hw. So k faults are detected when every n − k axes span R³, and
//!   isolated when every n − 2k axes do (n − 2k ≥ 3). Conversely, for n = 4 and n = 5
//!   (k = 1), three coplanar axes (normal w) make x = Hw ≠ 0 vanish on them: for n = 4 the
//!   fault x on the fourth sensor is unseen; for n = 5 either one of the other two
//!   carries no x (its fault is unseen) or x confuses a fault on one with a fault on the
//!   other.
//! * **six-double.** No rank-3 array of six isolates every double fault: see
//!   `docs/claims.md` (a vector Hw vanishing on two well-chosen sensors has support
//!   of 2 to 4 entries, and any such support gives two pairs with nonzero faults and
//!   one parity vector).

use super::decide::{fdi_ability, fixed_h, is_tight, one_failure_values, Decider, Outcome};
use super::spec::{ClaimSpec, Lemma};
use crate::algebra::unit_sign::{pieces, Piece};
use crate::algebra::{OrderedField, RatFunc, Ring, Surd, Q};
use crate::analyses::fdi::Ability;
use crate::array::failure_sets::combinations;
use crate::claims::verdict::{Method, Verdict};
use crate::error::{Error, Result};
use serde_json::{json, Value};

/// The lemma in one line.
pub fn statement(l: Lemma) -> &'static str {
    match l {
        Lemma::TraceBound => "for n unit axes, E_R(n,0)² = tr G⁻¹ ≥ 9/n, with equality iff G = (n/3)·I (AM–HM on the eigenvalues of G; tight frames exist for every n ≥ 3)",
        Lemma::ShermanMorrison => "a tight frame of n ≥ 4 unit axes has E_T² = 9(n−2)/(n(n−3)) after any one failure (Sherman–Morrison), so E_R(n,1)² = 9(n−2)/(n(n−3))",
        Lemma::Spanning => "k faults are detected when every n−k axes span R³ and isolated when every n−2k axes do; for n = 4 and 5 (k = 1) three coplanar axes break detection (n = 4) or detection-and-isolation (n = 5)",
        Lemma::SixDouble => "no rank-3 array of six sensors isolates every double fault: two pairs of sensors carry nonzero faults with one parity vector",
    }
}

fn name(l: Lemma) -> &'static str {
    match l {
        Lemma::TraceBound => "trace-bound",
        Lemma::ShermanMorrison => "sherman-morrison",
        Lemma::Spanning => "spanning",
        Lemma::SixDouble => "six-double",
    }
}

fn broken(c: &ClaimSpec, l: Lemma, array: &str, what: String) -> Error {
    Error::Inconsistency(format!(
        "claim '{}': lemma {} contradicted on array '{array}': {what}",
        c.id,
        name(l)
    ))
}

/// Whether the rows `set` of array `i` span R³ (generic α for a family), its det G
/// charged to the run's meter first, priced at the set's rows over one denominator
/// ([`Decider::charge_set`]).
fn spans(d: &Decider, id: &str, i: usize, set: &[usize]) -> Result<bool> {
    d.charge_set(id, i, "the rank of a set of sensors", set)?;
    Ok(!d.file.arrays[i]
        .array
        .h
        .select_rows(set)
        .gram()
        .det()
        .is_zero())
}

/// Every `size`-subset of array `i` spans R³.
fn all_span(d: &Decider, id: &str, i: usize, size: usize) -> Result<bool> {
    if !(3..=d.file.arrays[i].array.n()).contains(&size) {
        return Ok(false);
    }
    for s in combinations(d.file.arrays[i].array.n(), size) {
        if !spans(d, id, i, &s)? {
            return Ok(false);
        }
    }
    Ok(true)
}

/// E_R(n,m)² of the fixed array `i` ([`Decider::fixed_er2`]), which a lemma's
/// instance needs defined.
fn fixed_er2(d: &Decider, c: &ClaimSpec, l: Lemma, i: usize, m: usize) -> Result<Surd> {
    d.fixed_er2(&c.id, i, m)?
        .map_err(|why| broken(c, l, &d.file.arrays[i].id, why))
}

/// The claim decided: `holds` by the lemma, each instance computed.
pub fn decide(d: &Decider, c: &ClaimSpec, l: Lemma) -> Result<Outcome> {
    let mut instances = Vec::new();
    for &i in &c.arrays {
        let spec = &d.file.arrays[i];
        let a = &spec.array;
        let n = a.n();
        let inst = match l {
            Lemma::TraceBound => {
                let nine_n = Surd::frac(9, n as i64);
                if a.is_parametric() {
                    d.need_er2(&c.id, i, 0)?;
                    let f = d.report(i)?.by_failures[0]
                        .er2
                        .clone()
                        .ok_or_else(|| broken(c, l, &spec.id, "E_R(n,0) undefined".into()))?;
                    let diff = f.clone() - &RatFunc::constant(Q::frac(9, n as i64));
                    let mut eq = Vec::new();
                    for p in pieces(&diff)? {
                        match p {
                            Piece::Open { sign, .. } if sign < 0 => {
                                return Err(broken(
                                    c,
                                    l,
                                    &spec.id,
                                    format!("E_R² = {} dips below 9/{n}", f.fmt_var("u")),
                                ))
                            }
                            Piece::Zero(u) => eq.push(u.to_string()),
                            _ => {}
                        }
                    }
                    json!({"array": spec.id, "n": n, "er2": f.fmt_var("u"), "bound": format!("9/{n}"), "equal_at_u": eq})
                } else {
                    let h = fixed_h(a);
                    let t = fixed_er2(d, c, l, i, 0)?;
                    let sign = (t.clone() - &nine_n).signum();
                    d.charge_sets(&c.id, i, "G = HᵀH", n, 1)?;
                    let tight = is_tight(&h);
                    if sign < 0 || (sign == 0) != tight {
                        return Err(broken(
                            c,
                            l,
                            &spec.id,
                            format!("tr G⁻¹ = {t}, tight = {tight}"),
                        ));
                    }
                    json!({"array": spec.id, "n": n, "er2": t.to_string(), "bound": format!("9/{n}"), "tight": tight, "attains": sign == 0})
                }
            }
            Lemma::ShermanMorrison => {
                if a.is_parametric() {
                    return Err(d.bad(&c.id, format!("lemma sherman-morrison instantiates on fixed arrays; '{}' depends on α (declare it with u)", spec.id)));
                }
                let h = fixed_h(a);
                d.charge_sets(&c.id, i, "G = HᵀH", n, 1)?;
                let tight = is_tight(&h);
                let want = Surd::frac(9 * (n as i64 - 2), (n * (n - 3)) as i64);
                d.charge_sets(&c.id, i, "E_T² after one failure", n - 1, n as u64)?;
                let vals = one_failure_values(&h)?;
                if tight && vals.iter().any(|v| v != &want) {
                    return Err(broken(
                        c,
                        l,
                        &spec.id,
                        "a one-failure E_T² differs from 9(n−2)/(n(n−3))".into(),
                    ));
                }
                let e1 = fixed_er2(d, c, l, i, 1)?;
                json!({"array": spec.id, "n": n, "tight": tight, "one_failure_et2": vals.iter().map(|v| v.to_string()).collect::<Vec<_>>(), "er2_1": e1.to_string(), "formula": want.to_string()})
            }
            Lemma::Spanning => {
                let kmax = (n - 3).min(2);
                let mut rows = Vec::new();
                let mut coplanar: Vec<String> = Vec::new();
                for s in combinations(n, 3) {
                    if !spans(d, &c.id, i, &s)? {
                        coplanar.push(crate::analyses::reliability::names(a, &s));
                    }
                }
                for k in 1..=kmax {
                    let r = fdi_ability(&c.id, a, k, &mut d.meter())?;
                    let det_cond = all_span(d, &c.id, i, n - k)?;
                    let iso_cond = all_span(d, &c.id, i, n.saturating_sub(2 * k))?;
                    if det_cond && r.detected != Ability::Yes {
                        return Err(broken(
                            c,
                            l,
                            &spec.id,
                            format!("every {} axes span but k = {k} is not detected", n - k),
                        ));
                    }
                    if iso_cond && r.isolated != Ability::Yes {
                        return Err(broken(
                            c,
                            l,
                            &spec.id,
                            format!("every {} axes span but k = {k} is not isolated", n - 2 * k),
                        ));
                    }
                    if k == 1 && !coplanar.is_empty() {
                        let bad = match n {
                            4 => r.detected == Ability::Yes,
                            5 => r.detected == Ability::Yes && r.isolated == Ability::Yes,
                            _ => false,
                        };
                        if bad {
                            return Err(broken(c, l, &spec.id, "three coplanar axes, yet single faults are detected (and isolated)".into()));
                        }
                    }
                    rows.push(json!({"k": k, "every_n_minus_k_span": det_cond, "every_n_minus_2k_span": iso_cond, "detected": r.detected.as_str(), "isolated": r.isolated.as_str()}));
                }
                json!({"array": spec.id, "n": n, "coplanar_triples": coplanar, "fdi": rows})
            }
            Lemma::SixDouble => {
                let r = fdi_ability(&c.id, a, 2, &mut d.meter())?;
                if r.isolated == Ability::Yes {
                    return Err(broken(c, l, &spec.id, "double faults isolated".into()));
                }
                let ex = r.confused.first().map(|x| json!({"sensors": crate::analyses::reliability::names(a, &x.set), "other": crate::analyses::reliability::names(a, &x.other), "kernel_basis": x.pairs.iter().map(|(f, g)| json!({"fault": f, "other_fault": g})).collect::<Vec<_>>()}));
                json!({"array": spec.id, "n": n, "isolated_k2": r.isolated.as_str(), "confused_pairs": r.confused.len(), "example": ex})
            }
        };
        instances.push(inst);
    }
    Ok(Outcome::new(
        Verdict::Holds,
        Method::Exact,
        format!("proved (lemma {}, docs/claims.md); its instances on {} array(s), computed exactly, agree", name(l), instances.len()),
        json!({"lemma": name(l), "statement": statement(l), "proof": "docs/claims.md, Lemmas", "instances": Value::Array(instances)}),
    ))
}
