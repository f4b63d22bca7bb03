//! The `parity` command's output: readable text and the JSON of the contract.

use crate::algebra::alpha_zeros::{AngleValue, Vanishing};
use crate::algebra::expr::surd_text;
use crate::analyses::fdi::{Confusion, FdiRow, Unseen};
use crate::analyses::parity::ParityReport;
use crate::analyses::parity_float::SimStudy;
use crate::numeric::certify::fmt_degrees as degrees_text;
use crate::numeric::SimReport;
use crate::words::count;
use serde_json::{json, Value};
use std::fmt::Write;

/// `identically`, `at` or `never`.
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
                "valid": c.validity.word(),
                "valid_alpha_deg": angles(&c.validity).iter().map(|a| a.degrees).collect::<Vec<_>>(),
                "valid_alpha_deg_bound": angles(&c.validity).iter().map(|a| a.degrees_enclosure.radius()).collect::<Vec<_>>(),
                "valid_u": angles(&c.validity).iter().map(|a| surd_text(&a.u)).collect::<Vec<_>>(),
                "coefficients": c.coefficients.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
                "residual": c.residual.iter().map(|x| x.to_string()).collect::<Vec<_>>(),
            });
            if let Some(h) = c.holds_at_alpha {
                o["holds_at_alpha"] = json!(h);
            }
            if let Some(r) = c.residual_at_alpha {
                o["residual_at_alpha"] = json!(r.at.mid());
                o["residual_at_alpha_bound"] = json!(r.at.radius());
                o["residual_over_interval"] = json!([r.over.lo, r.over.hi]);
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
        "u": r.point.as_ref().map(|p| surd_text(&p.u)),
        "alpha_deg": r.alpha_deg,
        "dimension": r.dimension,
        "basis": r.basis,
        "relations": relations,
        "beta": r.beta.iter().map(|b| json!({
            "name": b.name,
            "valid": b.validity.word(),
            "valid_beta_deg": angles(&b.validity).iter().map(|a| 2.0 * a.degrees).collect::<Vec<_>>(),
            "valid_beta_deg_bound": angles(&b.validity).iter().map(|a| 2.0 * a.degrees_enclosure.radius()).collect::<Vec<_>>(),
            "valid_half_beta_u": angles(&b.validity).iter().map(|a| surd_text(&a.u)).collect::<Vec<_>>(),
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
            "max_abs_cos_enclosure": ci.max_enclosure.map(|(lo, hi)| [lo, hi]),
            "max_abs_cos_bound": ci.max.as_ref().zip(ci.max_enclosure).map(|(m, (lo, hi))| (m.3 - lo).max(hi - m.3)),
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
    if r.relations.is_empty() {
        let _ = writeln!(o, "paper relations (Appendix 2): none for {}", r.system);
    } else {
        let _ = writeln!(o, "paper relations (Appendix 2):");
    }
    for c in &r.relations {
        let at: Vec<String> = angles(&c.validity)
            .iter()
            .map(|a| {
                format!(
                    "sin²α = {} (α = {}°)",
                    surd_text(&a.u),
                    degrees_text(&a.degrees_enclosure, 6)
                )
            })
            .collect();
        let holds = c.holds_at_alpha.map_or(String::new(), |h| {
            format!(
                "; at this α: {}{}",
                if h { "holds" } else { "fails" },
                c.residual_at_alpha.map_or(String::new(), |r| {
                    use crate::numeric::certify::{fmt_enclosed_sci, fmt_sci_outward};
                    let at = fmt_enclosed_sci(r.at.lo, r.at.hi, 6);
                    format!(
                        " (residual ‖rᵀĤ‖/‖r‖ {}{at} at the typed decimal, in [{}, {}] over the typed interval)",
                        if at.starts_with('≤') { "" } else { "= " },
                        fmt_sci_outward(r.over.lo, false),
                        fmt_sci_outward(r.over.hi, true)
                    )
                })
            )
        });
        // 5S: the same relation with the azimuth step β free (eqs 13–18 with β in place of 72°)
        let beta = r
            .beta
            .iter()
            .find(|b| b.name == c.name)
            .map_or(String::new(), |b| {
                let at: Vec<String> = angles(&b.validity)
                    .iter()
                    .map(|a| {
                        let e = a.degrees_enclosure;
                        let beta = crate::algebra::f64_interval::F64Interval {
                            lo: 2.0 * e.lo,
                            hi: 2.0 * e.hi,
                        };
                        format!(
                            "β = {}° (sin²(β/2) = {})",
                            degrees_text(&beta, 6),
                            surd_text(&a.u)
                        )
                    })
                    .collect();
                format!(
                    "; with the azimuth step β free, valid for every α {}",
                    match &b.validity {
                        Vanishing::Identically => "at every β".to_string(),
                        Vanishing::Never => "at no β".to_string(),
                        Vanishing::At(_) => format!("only at {}", at.join(", ")),
                    }
                )
            });
        let _ = writeln!(
            o,
            "  {:<4} {}{}{}{}",
            c.name,
            c.validity.word(),
            if at.is_empty() {
                String::new()
            } else {
                format!(" {}", at.join(", "))
            },
            holds,
            beta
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
            let _ = writeln!(
                o,
                "      … {} more",
                count(
                    (row.unseen.len() - 6) as u64,
                    "undetected set",
                    "undetected sets"
                )
            );
        }
        for c in row.confused.iter().take(6) {
            let _ = writeln!(o, "      confused: {}", confusion_text(r, c));
        }
        if row.confused.len() > 6 {
            let _ = writeln!(
                o,
                "      … {} more",
                count(
                    (row.confused.len() - 6) as u64,
                    "confused pair",
                    "confused pairs"
                )
            );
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
            let value = match r.column_index.max_enclosure {
                Some((lo, hi)) => crate::numeric::certify::fmt_between(lo, hi, 12),
                None => format!("{f:.12} (f64, not certified)"),
            };
            let at = if r.column_index.at_float_alpha {
                ", the largest over the pairs at the typed α"
            } else {
                ""
            };
            let _ = writeln!(
                o,
                "column index: max |cos| = {value} between {} and {} (cos² = {x}{at})",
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
        "float cross-check: {}, max principal angle {:.1e}; {}, max {:.1e}",
        count(f.angles_deg.len() as u64, "angle", "angles"),
        f.max_principal_angle,
        count(f.residuals as u64, "residual", "residuals"),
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
        sim_table(&s.report)
    )
}

/// A simulation's table with its legend; each rate, an estimate, with the larger half
/// of its Wilson score interval ([`crate::numeric::simulate::rate_cell`]).
pub fn sim_table(r: &SimReport) -> String {
    use crate::numeric::simulate::rate_cell;
    let mut o = String::new();
    let _ = writeln!(
        o,
        "seed {}  trials {} per b  noise σ {}  χ² test with {} degrees of freedom, P_FA {}, threshold {}",
        r.seed,
        r.trials,
        r.sigma,
        r.dof,
        r.p_fa,
        r.threshold_text()
    );
    let _ = writeln!(
        o,
        "legend: b = fault size, a bias of b·σ on one sensor drawn at random in each trial (b = 0: no fault);\n\
         \x20 detect = the χ² test alarms (at b = 0 the false-alarm rate); missed = 1 − detect;\n\
         \x20 correct / wrong = detected and the generalised likelihood test names the faulty / another sensor;\n\
         \x20 pattern = detected and the pattern of the paper's relations names the faulty sensor;\n\
         \x20 every rate is a Monte Carlo estimate (a fraction of the {} trials of its row); ± h: the larger side of\n\
         \x20 its {} interval at {} % (rate ± h holds the interval; the JSON gives the intervals);\n\
         \x20 threshold: {}",
        r.trials,
        r.ci_method,
        r.ci_level * 100.0,
        if r.threshold_bound.is_some() {
            "the digits shown are certified (the true T with P(χ² > T) = P_FA lies in an exact enclosure)"
        } else {
            "not certified (the f64 value)"
        }
    );
    let _ = writeln!(
        o,
        "{:>6}  {:<17}  {:<17}  {:<17}  {:<17}  {:<17}",
        "b", "detect", "missed", "correct", "wrong", "pattern"
    );
    let opt = |x: Option<(f64, (f64, f64))>| x.map_or("-".to_string(), |(v, c)| rate_cell(v, c));
    for b in &r.rows {
        let _ = writeln!(
            o,
            "{:>6}  {:<17}  {:<17}  {:<17}  {:<17}  {:<17}",
            b.b,
            rate_cell(b.detection_rate, b.detection_ci),
            opt(b.missed_detection_rate.zip(b.missed_detection_ci)),
            opt(b.isolation.map(|i| (i.correct, i.correct_ci))),
            opt(b.isolation.map(|i| (i.wrong, i.wrong_ci))),
            opt(b.pattern_isolation.map(|i| (i.correct, i.correct_ci))),
        );
    }
    o
}

/// The JSON of `parity --simulate --json`.
pub fn simulation_json(s: &SimStudy) -> Value {
    let mut v = sim_report_json(&s.report);
    if let Some(o) = v.as_object_mut() {
        o.insert("system".into(), json!(s.system));
        o.insert("alpha_deg".into(), json!(s.alpha_deg));
        o.insert("pattern_relations".into(), json!(s.relations));
    }
    v
}

/// The JSON of a simulation's table (seed, trials, σ, the test, one row per b).
pub fn sim_report_json(r: &SimReport) -> Value {
    let pair = |c: (f64, f64)| json!([c.0, c.1]);
    let rates = |x: Option<crate::numeric::IsolationRates>| {
        x.map(|i| {
            json!({
                "correct": i.correct, "wrong": i.wrong, "ambiguous": i.ambiguous,
                "correct_ci": pair(i.correct_ci), "wrong_ci": pair(i.wrong_ci),
                "ambiguous_ci": pair(i.ambiguous_ci),
            })
        })
    };
    json!({
        "seed": r.seed,
        "trials": r.trials,
        "sigma": r.sigma,
        "dof": r.dof,
        "p_fa": r.p_fa,
        "threshold": r.threshold,
        "threshold_bound": r.threshold_bound.map(|(lo, hi)| (r.threshold - lo).max(hi - r.threshold)),
        "threshold_enclosure": r.threshold_bound.map(|(lo, hi)| [lo, hi]),
        "ci_level": r.ci_level,
        "ci_method": r.ci_method,
        "rates": "Monte Carlo estimates (fractions of trials); each *_ci is its interval at ci_level",
        "rows": r.rows.iter().map(|b| json!({
            "b": b.b,
            "detection_rate": b.detection_rate,
            "detection_ci": pair(b.detection_ci),
            "false_alarm_rate": b.false_alarm_rate,
            "false_alarm_ci": b.false_alarm_ci.map(pair),
            "missed_detection_rate": b.missed_detection_rate,
            "missed_detection_ci": b.missed_detection_ci.map(pair),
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
