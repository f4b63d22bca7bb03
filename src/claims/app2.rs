//! Appendix 2: the parity relations and what they detect and isolate.
//! Every verdict is computed by [`crate::analyses::parity`] and
//! [`crate::analyses::fdi`] when the checker runs.

use super::verdict::{fail_check, CheckError, CheckResult, ClaimResult, Method, Verdict};
use crate::algebra::alpha_zeros::{AngleValue, Vanishing};
use crate::algebra::expr::surd_text;
use crate::algebra::{AlgebraError, Alpha, Surd, ToF64};
use crate::analyses::fdi::{fdi, fdi_after_removal, Ability, FdiRow};
use crate::analyses::parity::{
    angle, check_relations, clear_denominators, eq3_check, h_alpha, h_at, holds_at,
    moved_relations, parity_basis, span_checks, RelationCheck,
};
use crate::analyses::parity_beta::check_beta;
use crate::analyses::parity_float::{alpha_f64, h_f64};
use crate::array::systems::system;
use crate::array::SensorArray;
use crate::paper::parity::{self as paper, FdiAbility};
use serde_json::{json, Value};
use std::cell::RefCell;
use std::collections::HashMap;

type Checker = (&'static str, fn() -> CheckResult);

/// The checkers of this appendix, one per ledger id.
pub fn checkers() -> Vec<Checker> {
    vec![
        ("app2.eq3", eq3),
        ("app2.rel.4S-1", || rel("app2.rel.4S-1", "4S-1", "v")),
        ("app2.rel.4S-2", || rel("app2.rel.4S-2", "4S-2", "v")),
        ("app2.rel.4S-3", || rel("app2.rel.4S-3", "4S-3", "v")),
        ("app2.rel.5S.v1", || rel("app2.rel.5S.v1", "5S", "v1")),
        ("app2.rel.5S.v2", || rel("app2.rel.5S.v2", "5S", "v2")),
        ("app2.rel.5S.v3", || rel("app2.rel.5S.v3", "5S", "v3")),
        ("app2.rel.5S.v4", || rel("app2.rel.5S.v4", "5S", "v4")),
        ("app2.rel.5S.v5", || rel("app2.rel.5S.v5", "5S", "v5")),
        ("app2.rel.6S.v1", || rel("app2.rel.6S.v1", "6S", "v1")),
        ("app2.rel.6S.v2", || rel("app2.rel.6S.v2", "6S", "v2")),
        ("app2.rel.6S.v3", || rel("app2.rel.6S.v3", "6S", "v3")),
        ("app2.rel.6S.v4", || rel("app2.rel.6S.v4", "6S", "v4")),
        ("app2.rel.6S.v5", || rel("app2.rel.6S.v5", "6S", "v5")),
        ("app2.rel.6S.v6", || rel("app2.rel.6S.v6", "6S", "v6")),
        ("app2.rel.6S.v7", || rel("app2.rel.6S.v7", "6S", "v7")),
        ("app2.rel.6S.v8", || rel("app2.rel.6S.v8", "6S", "v8")),
        ("app2.rel.6S.v9", || rel("app2.rel.6S.v9", "6S", "v9")),
        ("app2.rel.6S.v10", || rel("app2.rel.6S.v10", "6S", "v10")),
        ("app2.rel.6S.v11", || rel("app2.rel.6S.v11", "6S", "v11")),
        ("app2.rel.6S.v12", || rel("app2.rel.6S.v12", "6S", "v12")),
        ("app2.rel.6S.v13", || rel("app2.rel.6S.v13", "6S", "v13")),
        ("app2.rel.6S.v14", || rel("app2.rel.6S.v14", "6S", "v14")),
        ("app2.rel.6S.v15", || rel("app2.rel.6S.v15", "6S", "v15")),
        ("app2.any-alpha", any_alpha),
        ("app2.5S-beta", five_s_beta),
        ("app2.6S-alpha", six_s_alpha),
        ("app2.span", span),
        ("app2.fdi.4S", fdi_4s),
        ("app2.fdi.5S", fdi_5s),
        ("app2.fdi.6S", fdi_6s),
    ]
}

thread_local! {
    static CHECKED: RefCell<HashMap<String, (SensorArray, Vec<RelationCheck>)>> =
        RefCell::new(HashMap::new());
}

/// The system and its paper relations decided (computed once per thread).
fn checked(name: &str) -> Result<(SensorArray, Vec<RelationCheck>), AlgebraError> {
    if let Some(x) = CHECKED.with(|c| c.borrow().get(name).cloned()) {
        return Ok(x);
    }
    let mut arr = system(name)?;
    let rels = check_relations(&mut arr)?;
    CHECKED.with(|c| {
        c.borrow_mut()
            .insert(name.to_string(), (arr.clone(), rels.clone()))
    });
    Ok((arr, rels))
}

/// The angle a system's relations are stated for: the 6S optimum, else none.
fn stated_u(name: &str) -> Option<&'static str> {
    paper::RELATION_CONDITIONS
        .iter()
        .find(|c| c.system == name)
        .and_then(|c| c.required_u)
}

fn vstr(v: &[Alpha<Surd>]) -> Vec<String> {
    v.iter().map(|x| x.to_string()).collect()
}

fn validity_json(v: &Vanishing) -> Value {
    let at: Vec<Value> = match v {
        Vanishing::At(z) => z
            .iter()
            .map(|a| json!({"u": surd_text(&a.u), "alpha_deg": a.degrees, "alpha_deg_bound": a.degrees_enclosure.radius()}))
            .collect(),
        _ => Vec::new(),
    };
    json!({"valid": v.word(), "at": at})
}

fn holds_at_stated(
    arr: &mut SensorArray,
    r: &RelationCheck,
) -> Result<Option<(AngleValue, bool)>, AlgebraError> {
    match stated_u(&arr.name) {
        Some(u) => {
            let p = angle(arr, u)?;
            let h = holds_at(r, &p)?;
            Ok(Some((p, h)))
        }
        None => Ok(None),
    }
}

fn eq3() -> CheckResult {
    let id = "app2.eq3";
    let e = eq3_check().map_err(fail_check(id))?;
    let ok = e.model_is_h && e.proportional;
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        if ok {
            "the left null space of eq (1)'s matrix is one-dimensional and proportional to eq (3)"
                .to_string()
        } else {
            "eq (3) is not what eliminating the body rates from eq (1) gives".to_string()
        },
        json!({
            "eq1_is_h_of_4S-1": e.model_is_h,
            "derived": e.derived.iter().map(|v| vstr(v)).collect::<Vec<_>>(),
            "printed": vstr(&e.printed),
            "proportional": e.proportional,
        }),
    ))
}

fn rel(id: &str, name: &str, rname: &str) -> CheckResult {
    let (mut arr, rels) = checked(name).map_err(fail_check(id))?;
    let r = rels
        .iter()
        .find(|r| r.name == rname)
        .ok_or_else(|| CheckError {
            id: id.into(),
            message: format!("{name} has no relation {rname}"),
        })?
        .clone();
    let stated = holds_at_stated(&mut arr, &r).map_err(fail_check(id))?;
    let (verdict, summary, float_at) = match (&r.validity, &stated) {
        (Vanishing::Identically, None) => (
            Verdict::Holds,
            format!("{name} {rname}: rᵀH = 0 identically in α"),
            vec![45.0_f64.to_radians().sin_cos()],
        ),
        (Vanishing::Identically, Some((p, _))) => (
            Verdict::Holds,
            format!(
                "{name} {rname}: rᵀH = 0 for every α (so also at the stated sin²α = {})",
                surd_text(&p.u)
            ),
            vec![(p.s.to_f64(), p.c.to_f64())],
        ),
        (_, Some((p, true))) => (
            Verdict::Holds,
            format!(
                "{name} {rname}: rᵀH = 0 at the stated sin²α = {} (and at no other α)",
                surd_text(&p.u)
            ),
            vec![(p.s.to_f64(), p.c.to_f64())],
        ),
        (Vanishing::At(z), _) => (
            if stated.is_some() {
                Verdict::Fails
            } else {
                Verdict::Conditional
            },
            format!(
                "{name} {rname}: holds only at α = {}°",
                crate::numeric::certify::fmt_degrees(&z[0].degrees_enclosure, 6)
            ),
            Vec::new(),
        ),
        (Vanishing::Never, _) => (
            Verdict::Fails,
            format!("{name} {rname}: rᵀH ≠ 0 for every α in (0°, 90°)"),
            Vec::new(),
        ),
    };
    let residuals: Vec<f64> = float_at
        .iter()
        .map(|&(s, c)| {
            let v: Vec<f64> = r.coefficients.iter().map(|x| alpha_f64(x, s, c)).collect();
            crate::numeric::relation_residual(&h_f64(&arr, s, c), &v).unwrap_or(f64::NAN)
        })
        .collect();
    if residuals.iter().any(|x| x.is_nan() || x.abs() >= 1e-12) {
        return Err(CheckError {
            id: id.into(),
            message: format!("internal inconsistency: exact holds, float residuals {residuals:?}"),
        });
    }
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::ExactFloat,
        summary,
        json!({
            "coefficients": vstr(&r.coefficients),
            "residual_rTH": vstr(&r.residual),
            "validity": validity_json(&r.validity),
            "stated_u": stated_u(name),
            "float_residuals": residuals,
        }),
    ))
}

fn any_alpha() -> CheckResult {
    let id = "app2.any-alpha";
    let mut rows = Vec::new();
    let mut bad = Vec::new();
    for name in ["4S-1", "4S-2", "4S-3", "5S"] {
        let (_, rels) = checked(name).map_err(fail_check(id))?;
        for r in &rels {
            if !matches!(r.validity, Vanishing::Identically) {
                bad.push(format!("{name} {}", r.name));
            }
            rows.push(
                json!({"system": name, "name": r.name, "validity": validity_json(&r.validity)}),
            );
        }
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(bad.is_empty()),
        Method::Exact,
        if bad.is_empty() {
            "every 4S and 5S relation has rᵀH = 0 identically in α".to_string()
        } else {
            format!("not identically valid: {}", bad.join(", "))
        },
        json!({"relations": rows, "not_identically_valid": bad}),
    ))
}

fn five_s_beta() -> CheckResult {
    let id = "app2.5S-beta";
    let mut arr = system("5S").map_err(fail_check(id))?;
    let mut rows = Vec::new();
    let mut only_72 = true;
    let target =
        crate::algebra::parse_surd("(5-sqrt(5))/8", &mut arr.tower).map_err(fail_check(id))?;
    for r in paper::relations("5S") {
        let b = check_beta(&mut arr, r).map_err(fail_check(id))?;
        let betas: Vec<(String, f64)> = match &b.validity {
            Vanishing::At(z) => z
                .iter()
                .map(|a| (surd_text(&a.u), 2.0 * a.degrees))
                .collect(),
            _ => Vec::new(),
        };
        let exact72 = matches!(&b.validity, Vanishing::At(z) if z.len() == 1 && z[0].u == target);
        only_72 &= exact72;
        rows.push(json!({
            "name": b.name,
            "valid": b.validity.word(),
            "beta_deg": betas.iter().map(|x| x.1).collect::<Vec<_>>(),
            "sin2_half_beta": betas.iter().map(|x| x.0.clone()).collect::<Vec<_>>(),
            "conditions": vstr(&b.conditions),
        }));
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(only_72),
        Method::Exact,
        if only_72 {
            "each 5S relation holds for every α exactly when β = 72° (β in (0°, 180°))".to_string()
        } else {
            "some 5S relation holds for a β other than 72° or not at 72°".to_string()
        },
        json!({
            "method_detail": "β as a parameter: cb = 1 − 2w, sb = 2σγ, ch = γ, sh = σ with σ = sin(β/2), γ = cos(β/2), w = σ²; each entry split as sin α·A(β) + cos α·B(β); rᵀH = 0 for every α iff Σ rᵢAᵢₖ = Σ rᵢBᵢₖ = 0",
            "relations": rows,
        }),
    ))
}

fn six_s_alpha() -> CheckResult {
    let id = "app2.6S-alpha";
    let (mut arr, rels) = checked("6S").map_err(fail_check(id))?;
    let opt =
        angle(&mut arr, stated_u("6S").unwrap_or("(5-sqrt(5))/10")).map_err(fail_check(id))?;
    let other = angle(&mut arr, "(5+sqrt(5))/10").map_err(fail_check(id))?;
    let mut every = Vec::new();
    let mut only_opt = Vec::new();
    let mut other_rows = Vec::new();
    for r in &rels {
        match &r.validity {
            Vanishing::Identically => every.push(r.name.clone()),
            Vanishing::At(z) if z.len() == 1 && z[0].u == opt.u => only_opt.push(r.name.clone()),
            _ => other_rows.push(r.name.clone()),
        }
    }
    let at_complement: Vec<String> = rels
        .iter()
        .filter(|r| holds_at(r, &other).unwrap_or(false))
        .map(|r| r.name.clone())
        .collect();
    let span_generic = span_checks(&arr, &rels).map_err(fail_check(id))?;
    let verdict = if other_rows.is_empty() && every.is_empty() {
        Verdict::Holds
    } else if other_rows.is_empty() && !only_opt.is_empty() {
        Verdict::Conditional
    } else {
        Verdict::Fails
    };
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::Exact,
        format!(
            "{} of 15 need sin²α = (5−√5)/10 (not the complementary (5+√5)/10); {} hold for every α",
            only_opt.len(),
            every.join(", ")
        ),
        json!({
            "need_optimum": only_opt,
            "valid_for_every_alpha": every,
            "other": other_rows,
            "valid_at_complementary_u": {"u": surd_text(&other.u), "relations": at_complement},
            "condition": "the restriction holds for the relations other than those valid for every α",
            "generic_span": span_generic.first().map(|s| json!({"relations": s.relations, "rank": s.rank, "dimension": s.dimension})),
        }),
    ))
}

fn span() -> CheckResult {
    let id = "app2.span";
    let mut rows = Vec::new();
    let mut ok = true;
    for name in ["4S-1", "4S-2", "4S-3", "5S", "6S"] {
        let (arr, rels) = checked(name).map_err(fail_check(id))?;
        let sp = span_checks(&arr, &rels).map_err(fail_check(id))?;
        // Where the paper states its relations: generic α, or the 6S optimum.
        let want = stated_u(name);
        let s = match want {
            None => sp.first(),
            Some(_) => sp.iter().find(|s| s.relations.len() == rels.len()),
        };
        let spans = s.is_some_and(|s| s.spans() && s.dimension == arr.n() - 3);
        ok &= spans;
        rows.push(json!({
            "system": name,
            "checks": sp.iter().map(|s| json!({"place": s.place, "relations": s.relations, "rank": s.rank, "dimension": s.dimension})).collect::<Vec<_>>(),
            "spans": spans,
        }));
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        if ok {
            "rank of the relations = n − 3 for 4S (1), 5S (2) and 6S (3) where they hold"
                .to_string()
        } else {
            "some system's relations do not span its parity space".to_string()
        },
        json!({"systems": rows}),
    ))
}

fn fdi_json(arr: &SensorArray, rows: &[FdiRow]) -> Value {
    let nm = |s: &[usize]| -> String { s.iter().map(|&i| arr.sensors[i].as_str()).collect() };
    json!(rows
        .iter()
        .map(|r| json!({
            "k": r.k,
            "detected": r.detected.as_str(),
            "isolated": r.isolated.as_str(),
            "undetected": r.unseen.iter().map(|u| json!({"sensors": nm(&u.sensors), "kernel_basis": u.directions, "all": u.all})).collect::<Vec<_>>(),
            "confused": r.confused.iter().map(|c| json!({
                "sensors": nm(&c.set), "other": nm(&c.other), "all": c.all,
                "kernel_basis": c.pairs.iter().map(|(f, g)| json!({"fault": f, "other_fault": g})).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        }))
        .collect::<Vec<_>>())
}

fn expect(ability: FdiAbility) -> (Ability, Ability) {
    match ability {
        FdiAbility::DetectedAndIsolated => (Ability::Yes, Ability::Yes),
        FdiAbility::DetectedOnly => (Ability::Yes, Ability::No),
    }
}

fn fdi_generic(arr: &SensorArray) -> Vec<FdiRow> {
    let v: Vec<Vec<Alpha<Surd>>> = parity_basis(&h_alpha(arr))
        .iter()
        .map(|v| clear_denominators(v))
        .collect();
    fdi(&v, arr.n(), arr.n() - 3)
}

/// Compares the simultaneous-failure table with the paper's statements;
/// a shortfall only on a lower-dimensional set of faults is conditional.
fn compare(system: &str, rows: &[FdiRow]) -> (Verdict, Vec<String>) {
    let mut verdict = Verdict::Holds;
    let mut notes = Vec::new();
    for st in paper::FDI_STATEMENTS.iter().filter(|s| s.system == system) {
        let (d, i) = expect(st.ability);
        let Some(row) = rows.iter().find(|r| r.k == st.failures) else {
            continue;
        };
        for (what, want, got) in [("detected", d, row.detected), ("isolated", i, row.isolated)] {
            if want == got {
                continue;
            }
            notes.push(format!(
                "k = {}: {what} is {}, the paper says {}",
                st.failures,
                got.as_str(),
                want.as_str()
            ));
            verdict = match (verdict, got) {
                (Verdict::Fails, _) => Verdict::Fails,
                (_, Ability::Conditional) if want == Ability::Yes => Verdict::Conditional,
                _ => Verdict::Fails,
            };
        }
    }
    (verdict, notes)
}

fn fdi_4s() -> CheckResult {
    let id = "app2.fdi.4S";
    let mut verdict = Verdict::Holds;
    let mut ev = Vec::new();
    let mut notes = Vec::new();
    for name in ["4S-1", "4S-2", "4S-3"] {
        let arr = system(name).map_err(fail_check(id))?;
        let rows = fdi_generic(&arr);
        let (v, n) = compare("4S", &rows);
        if v != Verdict::Holds {
            verdict = v;
        }
        notes.extend(n.into_iter().map(|x| format!("{name}: {x}")));
        ev.push(json!({"system": name, "place": "generic α", "fdi": fdi_json(&arr, &rows)}));
    }
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::Exact,
        if notes.is_empty() {
            "one parity relation: every single fault moves it, and all four columns of V are parallel".to_string()
        } else {
            notes.join("; ")
        },
        json!({"systems": ev, "notes": notes}),
    ))
}

fn fdi_5s() -> CheckResult {
    let id = "app2.fdi.5S";
    let (arr, rels) = checked("5S").map_err(fail_check(id))?;
    let rows = fdi_generic(&arr);
    let (mut verdict, mut notes) = compare("5S", &rows);
    let moved = moved_relations(&arr, &rels);
    let ex = paper::EXAMPLE_5S_A;
    let moved_a: Vec<String> = moved
        .iter()
        .find(|(s, _)| s == ex.failed)
        .map(|(_, m)| m.clone())
        .unwrap_or_default();
    if moved_a != ex.moves {
        verdict = Verdict::Fails;
        notes.push(format!(
            "a failure of a moves {}, not {}",
            moved_a.join(" "),
            ex.moves.join(" ")
        ));
    }
    let h = h_alpha(&arr);
    let mut after = Vec::new();
    for i in 0..arr.n() {
        if let Some(r) = fdi_after_removal(&h, &[i]) {
            if (r.detected, r.isolated) != (Ability::Yes, Ability::No) {
                verdict = Verdict::Fails;
                notes.push(format!(
                    "after removing {}: second failure detected {}, isolated {}",
                    arr.sensors[i],
                    r.detected.as_str(),
                    r.isolated.as_str()
                ));
            }
            after.push(json!({"removed": arr.sensors[i], "detected": r.detected.as_str(), "isolated": r.isolated.as_str()}));
        }
    }
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::Exact,
        if notes.is_empty() {
            "k = 1 detected and isolated (a moves v1–v4); a second failure, simultaneous or after removing the first, is detected but not isolated".to_string()
        } else {
            notes.join("; ")
        },
        json!({
            "place": "generic α, β = 72°",
            "fdi": fdi_json(&arr, &rows),
            "moved_relations": moved.iter().map(|(s, m)| json!({"sensor": s, "relations": m})).collect::<Vec<_>>(),
            "second_failure_after_removal": after,
            "notes": notes,
        }),
    ))
}

fn fdi_6s() -> CheckResult {
    let id = "app2.fdi.6S";
    let mut arr = system("6S").map_err(fail_check(id))?;
    let p = angle(&mut arr, stated_u("6S").unwrap_or("(5-sqrt(5))/10")).map_err(fail_check(id))?;
    let hp = h_at(&arr, &p.s, &p.c);
    let v = parity_basis(&hp);
    let rows = fdi(&v, arr.n(), 3);
    let (verdict, notes) = compare("6S", &rows);
    let mut after = Vec::new();
    let mut seq_ok = true;
    for first in 0..arr.n() {
        if let Some(r) = fdi_after_removal(&hp, &[first]) {
            seq_ok &= (r.detected, r.isolated) == (Ability::Yes, Ability::Yes);
            after.push(json!({"removed": arr.sensors[first], "detected": r.detected.as_str(), "isolated": r.isolated.as_str()}));
        }
    }
    let mut after2 = Vec::new();
    for set in crate::array::failure_sets::combinations(arr.n(), 2) {
        if let Some(r) = fdi_after_removal(&hp, &set) {
            seq_ok &= (r.detected, r.isolated) == (Ability::Yes, Ability::No);
            after2.push(json!({"removed": set.iter().map(|&i| arr.sensors[i].as_str()).collect::<String>(), "detected": r.detected.as_str(), "isolated": r.isolated.as_str()}));
        }
    }
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::Exact,
        if notes.is_empty() {
            "k = 1, 2 detected and isolated, k = 3 detected only".to_string()
        } else {
            format!(
                "{}: {} pairs of disjoint 2-sets confuse faults on an exact line each; read sequentially (failed sensors removed) the statement {}",
                notes.join("; "),
                rows.iter().find(|r| r.k == 2).map_or(0, |r| r.confused.len()),
                if seq_ok { "holds" } else { "fails too" }
            )
        },
        json!({
            "place": format!("sin²α = {}", surd_text(&p.u)),
            "fdi": fdi_json(&arr, &rows),
            "sequential": {"holds": seq_ok, "after_one_removed": after, "after_two_removed": after2},
            "notes": notes,
        }),
    ))
}
