//! The `parity` command's output: readable text and the JSON of the contract.

use crate::algebra::alpha_zeros::{AngleValue, Vanishing};
use crate::analyses::fdi::{Confusion, FdiRow, Unseen};
use crate::analyses::parity::ParityReport;
use crate::analyses::parity_float::SimStudy;
use serde_json::{json, Value};
use std::fmt::Write;

/// `identically`, `at` or `never`.
pub fn validity_word(v: &Vanishing) -> &'static str {
    match v {
        Vanishing::Identically => "identically",
        Vanishing::At(_) => "at",
        Vanishing::Never => "never",
    }
}

fn angles(v: &Vanishing) -> &[AngleValue] {
    match v {
        Vanishing::At(z) => z,
        _ => &[],
    }
}

fn names(r: &ParityReport, set: &[usize]) -> String {
    set.iter().map(|&i| r.sensors[i].as_str()).collect()
}

fn unseen_text(r: &ParityReport, u: &Unseen) -> String {
    if u.all {
        return format!("every fault on {{{}}}", names(r, &u.sensors));
    }
    let dirs: Vec<String> = u
        .directions
        .iter()
        .map(|d| format!("({})", d.join(", ")))
        .collect();
    format!(
        "faults on {{{}}} in the span of {}",
        names(r, &u.sensors),
        dirs.join(", ")
    )
}

fn confusion_text(r: &ParityReport, c: &Confusion) -> String {
    let pairs: Vec<String> = c
        .pairs
        .iter()
        .map(|(f, g)| format!("({}) ~ ({})", f.join(", "), g.join(", ")))
        .collect();
    format!(
        "{{{}}} vs {{{}}}{}: {}",
        names(r, &c.set),
        names(r, &c.other),
        if c.all { " (almost every fault)" } else { "" },
        pairs.join("; ")
    )
}

fn fdi_json(r: &ParityReport, row: &FdiRow) -> Value {
    json!({
        "k": row.k,
        "detected": row.detected.as_str(),
        "isolated": row.isolated.as_str(),
        "undetected_faults": row.unseen.iter().map(|u| json!({
            "sensors": names(r, &u.sensors), "kernel_basis": u.directions, "all": u.all,
        })).collect::<Vec<_>>(),
        "confused_faults": row.confused.iter().map(|c| json!({
            "sensors": names(r, &c.set), "other": names(r, &c.other), "all": c.all,
            "kernel_basis": c.pairs.iter().map(|(f, g)| json!({"fault": f, "other_fault": g}))
                .collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
    })
}

/// The JSON of `parity --json`.
pub fn json(r: &ParityReport) -> Value {
    let relations: Vec<Value> = r
        .relations
        .iter()
        .map(|c| {
            let mut o = json!({
                "name": c.name,
                "valid": validity_word(&c.validity),
                "valid_alpha_deg": angles(&c.validity).iter().map(|a| a.degrees).collect::<Vec<_>>(),
                "valid_u": angles(&c.validity).iter().map(|a| fmt_u(&a.u)).collect::<Vec<_>>(),
                "coefficients": c.coefficients.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
                "residual": c.residual.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
            });
            if let Some(h) = c.holds_at_alpha {
                o["holds_at_alpha"] = json!(h);
            }
            if let Some((res, first)) = c.residual_at_alpha {
                o["residual_at_alpha"] = json!(res);
                o["residual_first_order"] = json!(first);
            }
            o
        })
        .collect();
    let ci = &r.column_index;
    json!({
        "system": r.system,
        "n": r.sensors.len(),
        "sensors": r.sensors,
        "place": r.place,
        "u": r.point.as_ref().map(|p| fmt_u(&p.u)),
        "alpha_deg": r.alpha_deg,
        "dimension": r.dimension,
        "basis": r.basis,
        "relations": relations,
        "beta": r.beta.iter().map(|b| json!({
            "name": b.name,
            "valid": validity_word(&b.validity),
            "valid_beta_deg": angles(&b.validity).iter().map(|a| 2.0 * a.degrees).collect::<Vec<_>>(),
            "valid_half_beta_u": angles(&b.validity).iter().map(|a| fmt_u(&a.u)).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "span": r.span.iter().map(|s| json!({
            "place": s.place, "relations": s.relations, "rank": s.rank,
            "dimension": s.dimension, "spans": s.spans(),
        })).collect::<Vec<_>>(),
        "eq3": r.eq3.as_ref().map(|e| json!({
            "model_is_h": e.model_is_h,
            "derived": e.derived.iter().map(|v| v.iter().map(|x| x.to_string()).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "printed": e.printed.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
            "proportional": e.proportional,
        })),
        "fdi_place": r.fdi_place,
        "fdi": r.fdi.iter().map(|row| fdi_json(r, row)).collect::<Vec<_>>(),
        "moved_relations": r.moved.iter().map(|(s, m)| json!({"sensor": s, "relations": m})).collect::<Vec<_>>(),
        "column_index": json!({
            "max_cos2": ci.max.as_ref().map(|m| m.2.clone()),
            "max_abs_cos_f64": ci.max.as_ref().map(|m| m.3),
            "pair": ci.max.as_ref().map(|m| format!("{}{}", r.sensors[m.0], r.sensors[m.1])),
            "pairs": ci.pairs.iter().map(|p| json!({
                "pair": format!("{}{}", r.sensors[p.0], r.sensors[p.1]), "cos2": p.2, "cos2_f64": p.3,
            })).collect::<Vec<_>>(),
        }),
        "float_check": json!({
            "angles_deg": r.float_check.angles_deg,
            "skipped_deg": r.float_check.skipped_deg,
            "max_principal_angle": r.float_check.max_principal_angle,
            "relation_residuals": r.float_check.residuals,
            "max_relation_residual": r.float_check.max_residual,
        }),
    })
}

/// The readable report of `parity`.
pub fn human(r: &ParityReport) -> String {
    let mut o = String::new();
    let _ = writeln!(o, "{} — parity analysis at {}", r.system, r.place);
    let _ = writeln!(
        o,
        "parity space {{v : vᵀH = 0}}: dimension {} (n = {})",
        r.dimension,
        r.sensors.len()
    );
    for (i, v) in r.basis.iter().enumerate() {
        let _ = writeln!(o, "  basis {}: ({})", i + 1, v.join(", "));
    }
    if !r.relations.is_empty() {
        let _ = writeln!(o, "paper relations (Appendix 2):");
    }
    for c in &r.relations {
        let at: Vec<String> = angles(&c.validity)
            .iter()
            .map(|a| format!("sin²α = {} (α = {:.6}°)", fmt_u(&a.u), a.degrees))
            .collect();
        let holds = c.holds_at_alpha.map_or(String::new(), |h| {
            format!(
                "; at this α: {}{}",
                if h { "holds" } else { "fails" },
                c.residual_at_alpha.map_or(String::new(), |(r, f)| format!(
                    " (residual ‖rᵀH‖/‖r‖ = {r:.2e}, first-order size over the typed interval {f:.2e})"
                ))
            )
        });
        let _ = writeln!(
            o,
            "  {:<4} {}{}{}",
            c.name,
            validity_word(&c.validity),
            if at.is_empty() {
                String::new()
            } else {
                format!(" {}", at.join(", "))
            },
            holds
        );
    }
    for b in &r.beta {
        let at: Vec<String> = angles(&b.validity)
            .iter()
            .map(|a| format!("β = {:.6}° (sin²(β/2) = {})", 2.0 * a.degrees, fmt_u(&a.u)))
            .collect();
        let _ = writeln!(
            o,
            "  {:<4} for every α needs: {} {}",
            b.name,
            validity_word(&b.validity),
            at.join(", ")
        );
    }
    for s in &r.span {
        let _ = writeln!(
            o,
            "span at {}: rank {} of {} ({}) [{}]",
            s.place,
            s.rank,
            s.dimension,
            if s.spans() { "spans" } else { "does not span" },
            s.relations.join(" ")
        );
    }
    if let Some(e) = &r.eq3 {
        let _ = writeln!(
            o,
            "eq (3) from eq (1): derived ({}) {} the printed ({})",
            e.derived.first().map_or(String::new(), |v| v
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")),
            if e.proportional {
                "is proportional to"
            } else {
                "DIFFERS from"
            },
            e.printed
                .iter()
                .map(|x| x.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let _ = writeln!(o, "detection and isolation ({}):", r.fdi_place);
    let _ = writeln!(o, "  {:>2}  {:<12} {:<12}", "k", "detected", "isolated");
    for row in &r.fdi {
        let _ = writeln!(
            o,
            "  {:>2}  {:<12} {:<12}",
            row.k,
            row.detected.as_str(),
            row.isolated.as_str()
        );
        for u in row.unseen.iter().take(6) {
            let _ = writeln!(o, "      undetected: {}", unseen_text(r, u));
        }
        if row.unseen.len() > 6 {
            let _ = writeln!(o, "      … {} more undetected sets", row.unseen.len() - 6);
        }
        for c in row.confused.iter().take(6) {
            let _ = writeln!(o, "      confused: {}", confusion_text(r, c));
        }
        if row.confused.len() > 6 {
            let _ = writeln!(o, "      … {} more confused pairs", row.confused.len() - 6);
        }
    }
    if r.moved.iter().any(|(_, m)| !m.is_empty()) {
        let _ = writeln!(o, "relations moved by a single failure:");
        for (s, m) in &r.moved {
            let _ = writeln!(o, "  {s}: {}", m.join(" "));
        }
    }
    match &r.column_index.max {
        Some((i, j, x, f)) => {
            let _ = writeln!(
                o,
                "column index: max |cos| = {f:.12} between {} and {} (cos² = {x})",
                r.sensors[*i], r.sensors[*j]
            );
        }
        None if !r.column_index.pairs.is_empty() => {
            let _ = writeln!(o, "column index: depends on α; give --alpha or --u");
        }
        None => {}
    }
    let f = &r.float_check;
    let _ = writeln!(
        o,
        "float cross-check: {} angles, max principal angle {:.1e}; {} residuals, max {:.1e}",
        f.angles_deg.len(),
        f.max_principal_angle,
        f.residuals,
        f.max_residual
    );
    o
}

/// The readable table of `parity --simulate`.
pub fn simulation_human(s: &SimStudy) -> String {
    format!(
        "{} at α = {}°, pattern relations: {}\n{}",
        s.system,
        s.alpha_deg,
        if s.relations.is_empty() {
            "none".to_string()
        } else {
            s.relations.join(" ")
        },
        s.report
    )
}

/// The JSON of `parity --simulate --json`.
pub fn simulation_json(s: &SimStudy) -> Value {
    let r = &s.report;
    let rates = |x: Option<crate::numeric::IsolationRates>| {
        x.map(|i| json!({"correct": i.correct, "wrong": i.wrong, "ambiguous": i.ambiguous}))
    };
    json!({
        "system": s.system,
        "alpha_deg": s.alpha_deg,
        "pattern_relations": s.relations,
        "seed": r.seed,
        "trials": r.trials,
        "sigma": r.sigma,
        "dof": r.dof,
        "p_fa": r.p_fa,
        "threshold": r.threshold,
        "ci_level": r.ci_level,
        "ci_method": r.ci_method,
        "rows": r.rows.iter().map(|b| json!({
            "b": b.b,
            "detection_rate": b.detection_rate,
            "detection_ci": [b.detection_ci.0, b.detection_ci.1],
            "false_alarm_rate": b.false_alarm_rate,
            "missed_detection_rate": b.missed_detection_rate,
            "isolation": rates(b.isolation),
            "pattern_isolation": rates(b.pattern_isolation),
        })).collect::<Vec<_>>(),
    })
}

/// Rates against the bias b, one series per rate, for the figure.
pub fn simulation_series(s: &SimStudy) -> Vec<(String, Vec<(f64, f64)>)> {
    let rows = &s.report.rows;
    let mut out = vec![(
        "detection".to_string(),
        rows.iter().map(|r| (r.b, r.detection_rate)).collect(),
    )];
    let iso: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| r.isolation.map(|i| (r.b, i.correct)))
        .collect();
    if !iso.is_empty() {
        out.push(("isolation (GLT) correct".to_string(), iso));
    }
    let pat: Vec<(f64, f64)> = rows
        .iter()
        .filter_map(|r| r.pattern_isolation.map(|i| (r.b, i.correct)))
        .collect();
    if !pat.is_empty() {
        out.push(("isolation (relation pattern) correct".to_string(), pat));
    }
    out
}

/// An exact u for printing: a square-root form such as `(5 - sqrt(5))/10`
/// where the value has degree ≤ 2 over Q, else the tower's own form.
pub fn fmt_u(u: &crate::algebra::Surd) -> String {
    let t = crate::algebra::Tower::new();
    match crate::algebra::expr::surd_to_real_alg(u, &t) {
        Ok(r) => r.to_string(),
        Err(_) => u.to_string(),
    }
}
