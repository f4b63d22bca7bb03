//! `redimu analyze FILE`: the report as text and as JSON.

use crate::analyses::analyze::AnalyzeReport;
use crate::numeric::certify::fmt_certified;
use crate::numeric::sweep::SWEEP_DET_RTOL;
use serde_json::{json, Value};
use std::fmt::Write;

fn names(r: &AnalyzeReport, set: &[usize]) -> Vec<String> {
    set.iter().map(|&i| r.array.sensors[i].clone()).collect()
}

fn joined(r: &AnalyzeReport, set: &[usize]) -> String {
    if set.is_empty() {
        "none".into()
    } else {
        names(r, set).join(",")
    }
}

/// The JSON document (`n`, `exact`, `by_failures` as in the contract, and more).
pub fn json(r: &AnalyzeReport) -> Value {
    let rows: Vec<Value> = r
        .rows
        .iter()
        .map(|b| {
            json!({
                "m": b.m,
                "sets": b.total,
                "examined": b.sweep.sets,
                "exhaustive": b.sweep.exhaustive,
                "er_f64": b.er_f64(),
                "er_bound": b.er_bound(),
                "er_standard_error": b.sweep.er_standard_error(),
                "er_ci95": b.sweep.er_interval95().map(|(l, h)| vec![l, h]),
                "exact_z": b.exact_z,
                "worst_et_bound": b.worst_et_bound(),
                "recomputed_sets": b.sweep.recomputed,
                "exact_sets": b.sweep.exact_sets,
                "uncertified_sets": b.sweep.loose,
                "rank_undecided_sets": b.sweep.rank_undecided,
                "er_spanning_f64": b.sweep.mean_et2_spanning().map(f64::sqrt),
                "er2": b.er2,
                "worst_et_f64": b.worst_et_f64(),
                "worst_set": b.sweep.worst.as_ref().map(|w| names(r, &w.0)),
                "worst_et2": b.worst_et2,
                "bound_f64": b.bound(),
                "efficiency": b.efficiency(),
                "worst_efficiency": b.worst_efficiency(),
                "singular_count": b.sweep.singular_count,
                "singular_sets": b.sweep.singular.iter().map(|s| names(r, s)).collect::<Vec<_>>(),
            })
        })
        .collect();
    let reliability = match &r.reliability {
        Ok(rel) => json!({
            "polynomial": rel.polynomial.as_ref().map(|p| p.fmt_var("R")),
            "mttf": rel.mttf.to_string(),
            "mttf_f64": crate::algebra::ToF64::to_f64(&rel.mttf),
            "method": rel.method,
        }),
        Err(why) => json!({ "not_computed": why }),
    };
    let parity = match &r.parity {
        Ok(p) => json!({
            "dimension": p.dimension,
            "fdi": p.fdi.iter().map(|f| json!({
                "k": f.k, "detected": f.detected.as_str(), "isolated": f.isolated.as_str()
            })).collect::<Vec<_>>(),
            "fdi_method": p.fdi_method,
            "column_index": p.columns.as_ref().map(|c| json!({
                "max_abs_cos": c.max_abs_cos,
                "pair": c.pair.map(|(a, b)| vec![r.array.sensors[a].clone(), r.array.sensors[b].clone()]),
                "zero_columns": names(r, &c.zero_columns),
            })),
        }),
        Err(why) => json!({ "not_computed": why }),
    };
    json!({
        "name": r.array.name,
        "n": r.array.n(),
        "exact": r.array.exact.is_some(),
        "parametric": r.array.parametric,
        "sensors": r.array.sensors,
        "alpha_deg": r.alpha_deg,
        "alpha_source": if r.alpha_deg.is_some() { Some(&r.alpha_source) } else { None },
        "sweep": {
            "exhaustive_limit": r.options.sweep.limit,
            "seed": r.options.sweep.seed,
            "det_rtol": SWEEP_DET_RTOL,
            "rank_rule": RANK_RULE,
            "bounds": "er_bound and worst_et_bound are rigorous absolute error bounds of er_f64 and worst_et_f64 against exact arithmetic on the input (docs/numeric.md); a sampled row (exhaustive false) is an estimate with er_standard_error and er_ci95",
        },
        "by_failures": rows,
        "reliability": reliability,
        "parity": parity,
        "accuracy": r.accuracy.as_ref().map(super::accuracy::json),
        "reliability_report": r.reliability_report.as_ref().map(super::reliability::json),
    })
}

/// The rank rule, as printed.
pub const RANK_RULE: &str =
    "a set spans when det G > 1e-10·(tr G/3)³ for the unweighted Gram G = Σ âⱼâⱼᵀ of its kept unit axes";

/// a/b from two certified values (relative bounds add, plus the division's rounding).
/// The worst set's own bound √(9/tr G) is printed only to the digits its E_T has.
fn ratio(a: Option<(f64, f64)>, b: Option<(f64, f64)>) -> String {
    match (a, b) {
        (Some((x, ex)), Some((y, ey))) if y > ey => {
            let r = x / y;
            let rel = ex / x.abs().max(f64::MIN_POSITIVE) + ey / (y - ey) + 1e-15;
            fmt_certified(r, r.abs() * rel * 1.01, 9)
        }
        _ => "—".into(),
    }
}

/// A value with its certified bound: only certified digits.
fn cert(x: Option<(f64, f64)>) -> String {
    x.map_or("—".into(), |(v, e)| fmt_certified(v, e, 9))
}

fn er_text(b: &crate::analyses::analyze::Row) -> String {
    match (b.sweep.er(), b.sweep.er_standard_error()) {
        (Some((v, e)), Some(se)) => {
            let (lo, hi) = b.sweep.er_interval95().unwrap_or((v, v));
            format!(
                "≈ {} ± {} (sampled: standard error {}, 95 % CI [{}, {}])",
                fmt_certified(v, e, 6),
                fmt_sig(1.96 * se),
                fmt_sig(se),
                fmt_sig(lo),
                fmt_sig(hi)
            )
        }
        (x, _) => cert(x),
    }
}

/// Four significant digits (for statistical figures, which are estimates).
fn fmt_sig(x: f64) -> String {
    format!("{:.4}", x)
        .parse::<f64>()
        .map_or(format!("{x:.3e}"), |_| {
            if x != 0.0 && (x.abs() < 1e-3 || x.abs() >= 1e6) {
                format!("{x:.3e}")
            } else {
                let d = (3 - x.abs().log10().floor() as i32).max(0) as usize;
                format!("{x:.d$}")
            }
        })
}

/// The text report.
pub fn human(r: &AnalyzeReport) -> String {
    let a = &r.array;
    let mut s = String::new();
    let _ = writeln!(
        s,
        "array {}: n = {}, {}{}",
        a.name,
        a.n(),
        if a.exact.is_some() {
            "exact"
        } else {
            "float (f64)"
        },
        if a.parametric { ", depends on α" } else { "" }
    );
    if let Some(d) = r.alpha_deg {
        let _ = writeln!(s, "float figures at α = {d:.6}° ({})", r.alpha_source);
    }
    let _ = writeln!(
        s,
        "failure sets: exhaustive up to {} per m, else {} sampled (seed {:#x}); rank rule: {}",
        r.options.sweep.limit, r.options.sweep.limit, r.options.sweep.seed, RANK_RULE
    );
    let _ = writeln!(
        s,
        "every E_R and E_T digit printed is certified against exact arithmetic on the input (docs/numeric.md)"
    );
    for b in &r.rows {
        let _ = writeln!(
            s,
            "\nm = {}: {} set(s){}",
            b.m,
            b.total,
            if b.sweep.exhaustive {
                String::new()
            } else {
                format!(", {} sampled", b.sweep.sets)
            }
        );
        if let Some(e) = &b.er2 {
            let _ = writeln!(s, "  E_R² = {e}");
        }
        let _ = writeln!(
            s,
            "  E_R = {}   bound 3/√k-type = {}   efficiency = {}",
            er_text(b),
            cert(b.sweep.bound()),
            ratio(b.sweep.bound(), b.sweep.er())
        );
        if let Some((set, _)) = &b.sweep.worst {
            let _ = writeln!(
                s,
                "  worst E_T = {} (failed: {}){}   efficiency = {}",
                cert(b.sweep.worst_et()),
                joined(r, set),
                b.worst_et2
                    .as_ref()
                    .map_or(String::new(), |e| format!(", E_T² = {e}")),
                ratio(
                    Some((b.sweep.worst_bound2.sqrt() * b.sweep.sigma_ref, 0.0)),
                    b.sweep.worst_et()
                )
            );
        }
        if b.sweep.singular_count > 0 {
            let list: Vec<String> = b.sweep.singular.iter().map(|x| joined(r, x)).collect();
            let _ = writeln!(
                s,
                "  singular failure sets ({}): {}{}",
                b.sweep.singular_count,
                list.join("; "),
                if (b.sweep.singular.len() as u64) < b.sweep.singular_count {
                    " …"
                } else {
                    ""
                }
            );
        }
    }
    let _ = writeln!(s);
    match &r.reliability {
        Ok(rel) => {
            if let Some(p) = &rel.polynomial {
                let _ = writeln!(s, "reliability P(R) = {}", p.fmt_var("R"));
            }
            let _ = writeln!(
                s,
                "MTTF = {} t0 ≈ {:.9} t0   ({})",
                rel.mttf,
                crate::algebra::ToF64::to_f64(&rel.mttf),
                rel.method
            );
        }
        Err(why) => {
            let _ = writeln!(s, "reliability: {why}");
        }
    }
    match &r.parity {
        Ok(p) => {
            let _ = writeln!(s, "parity space: dimension {}", p.dimension);
            for f in &p.fdi {
                let _ = writeln!(
                    s,
                    "  {} failure(s): detected {}, isolated {}",
                    f.k,
                    f.detected.as_str(),
                    f.isolated.as_str()
                );
            }
            let _ = writeln!(s, "  ({})", p.fdi_method);
            if let Some(c) = &p.columns {
                let _ = writeln!(
                    s,
                    "  column index max |cos| = {:.9}{}{}",
                    c.max_abs_cos,
                    c.pair.map_or(String::new(), |(i, j)| format!(
                        " ({}, {})",
                        a.sensors[i], a.sensors[j]
                    )),
                    if c.zero_columns.is_empty() {
                        String::new()
                    } else {
                        format!("; unseen sensors: {}", joined(r, &c.zero_columns))
                    }
                );
            }
        }
        Err(why) => {
            let _ = writeln!(s, "parity: {why}");
        }
    }
    s
}
