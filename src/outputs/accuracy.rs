//! `redimu accuracy SYSTEM`: the report as text and as JSON.

use super::exact_text::{dec, sqrt_text};
use crate::analyses::accuracy_report::{AccuracyReport, ByFailures, TowerKind};
use crate::analyses::minimize::{alpha_deg, Limit};
use serde_json::{json, Value};
use std::fmt::Write;

fn names(r: &AccuracyReport, set: &[usize]) -> Vec<String> {
    set.iter().map(|&i| r.sensors[i].clone()).collect()
}

/// The exact minimum of E_R(n,m) as text (a square root of the exact E_R² minimum).
pub fn min_er_text(b: &ByFailures) -> Option<String> {
    let root = b.min_er.as_ref()?;
    let m = b.minimum.as_ref();
    let v = m.and_then(|m| m.constant.clone().or_else(|| m.min_value.clone()));
    Some(match v {
        Some(v) => sqrt_text(&v, root),
        None => root.to_string(),
    })
}

fn is_constant(b: &ByFailures) -> bool {
    b.er2
        .as_ref()
        .is_some_and(|f| f.numer().is_constant() && f.denom().is_constant())
        || b.er2_tower
            .as_ref()
            .is_some_and(|t| t.kind == TowerKind::Value)
}

/// Where the coefficients of a tower form live.
pub fn tower_note(t: TowerKind) -> &'static str {
    match t {
        TowerKind::Value => "a number of the tower of the axes (not rational)",
        TowerKind::Even => "in the tower of the axes (not all rational), a function of u",
        TowerKind::Alpha => {
            "depends on the signs of s = sin α and c = cos α: an element of the α-field over the tower"
        }
    }
}

/// The JSON document of the contract.
pub fn json(r: &AccuracyReport) -> Value {
    let rows: Vec<Value> = r
        .by_failures
        .iter()
        .map(|b| {
            let minimizers: Vec<Value> = b
                .minimum
                .as_ref()
                .map(|m| {
                    m.minimizers
                        .iter()
                        .map(|u| {
                            json!({"u": u.to_string(), "u_f64": u.to_f64(), "alpha_deg": alpha_deg(u)})
                        })
                        .collect()
                })
                .unwrap_or_default();
            let infimum = b.minimum.as_ref().and_then(|m| {
                (m.constant.is_none() && m.minimizers.is_empty()).then(|| {
                    let lim = |l: &Limit| match l {
                        Limit::Finite(x) => Value::String(x.to_string()),
                        Limit::Infinite => Value::String("inf".into()),
                    };
                    json!({"attained": false, "limit_at_0deg": lim(&m.at_zero), "limit_at_90deg": lim(&m.at_one)})
                })
            });
            let mut row = json!({
                "m": b.m,
                "failure_sets": b.sets.to_string(),
                "er2": b.er2.as_ref().map(|f| f.fmt_var("u"))
                    .or_else(|| b.er2_tower.as_ref().map(|t| t.text.clone())),
                "constant": is_constant(b),
                "minimizers": minimizers,
                "infimum": infimum,
                "min_er": min_er_text(b),
                "min_er_f64": b.min_er.as_ref().map(|x| x.to_f64()),
                "singular_alpha_deg": b.singular.iter().map(|s| s.alpha_deg).collect::<Vec<_>>(),
                "singular": b.singular.iter().map(|s| json!({
                    "u": s.u.to_string(),
                    "alpha_deg": s.alpha_deg,
                    "failure_sets": s.sets.iter().map(|x| names(r, x)).collect::<Vec<_>>(),
                })).collect::<Vec<_>>(),
                "never_spanning": b.never_spanning.iter().map(|x| names(r, x)).collect::<Vec<_>>(),
                "float_check": b.float.as_ref().map(|f| {
                    let mut v = json!({
                        "points": f.points, "max_rel_diff": f.max_rel_diff, "tolerance": f.tolerance,
                    });
                    if let Some(why) = &f.skipped {
                        v["skipped"] = json!(why);
                    }
                    v
                }),
            });
            if let Some(t) = &b.er2_tower {
                row["er2_coefficients"] = json!(tower_note(t.kind));
            }
            row
        })
        .collect();
    json!({
        "system": r.system,
        "n": r.sensors.len(),
        "sensors": r.sensors,
        "parametric": r.parametric,
        "by_failures": rows,
    })
}

/// The readable report: per m, the exact E_R², its minimisers and minimum
/// with decimals beside them, and the singular angles.
pub fn human(r: &AccuracyReport) -> String {
    let n = r.sensors.len();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} sensors ({}), u = sin²α{}",
        r.system,
        n,
        r.sensors.join(" "),
        if r.parametric { "" } else { " (fixed array)" }
    );
    for b in &r.by_failures {
        let _ = writeln!(out, "\nm = {} failed ({} failure sets)", b.m, b.sets);
        match (&b.er2, &b.er2_tower) {
            (None, Some(t)) => {
                let _ = writeln!(out, "  E_R({n},{})²  = {}", b.m, t.text);
                let _ = writeln!(out, "  coefficients {}", tower_note(t.kind));
                if let Some(x) = &b.min_er {
                    let _ = writeln!(out, "  constant     E_R = {x} = {}", dec(x.to_f64()));
                }
            }
            (None, None) => {
                let sets: Vec<String> = b
                    .never_spanning
                    .iter()
                    .map(|s| format!("{{{}}}", names(r, s).join(",")))
                    .collect();
                let _ = writeln!(
                    out,
                    "  E_R({n},{})    undefined: losing {} leaves fewer than three independent axes",
                    b.m,
                    sets.join(" or ")
                );
            }
            (Some(f), _) => {
                let _ = writeln!(out, "  E_R({n},{})²  = {}", b.m, f.fmt_var("u"));
                if is_constant(b) {
                    if let (Some(t), Some(x)) = (min_er_text(b), &b.min_er) {
                        let _ = writeln!(out, "  constant     E_R = {t} = {}", dec(x.to_f64()));
                    }
                } else if let Some(m) = &b.minimum {
                    if m.minimizers.is_empty() {
                        let _ = writeln!(
                            out,
                            "  no minimum in (0°, 90°): the infimum is approached at an end"
                        );
                    }
                    for u in &m.minimizers {
                        let _ = writeln!(
                            out,
                            "  minimiser    u = {u} = {}   α = {:.4}°",
                            dec(u.to_f64()),
                            alpha_deg(u)
                        );
                    }
                    if let (Some(t), Some(x)) = (min_er_text(b), &b.min_er) {
                        let _ = writeln!(out, "  minimum      E_R = {t} = {}", dec(x.to_f64()));
                    }
                }
            }
        }
        for s in &b.singular {
            let sets: Vec<String> = s
                .sets
                .iter()
                .map(|x| format!("{{{}}}", names(r, x).join(",")))
                .collect();
            let _ = writeln!(
                out,
                "  singular at  u = {} (α = {:.4}°): losing {}",
                s.u,
                s.alpha_deg,
                sets.join(", ")
            );
        }
        if let Some(fc) = &b.float {
            let _ = writeln!(
                out,
                "  float check  {} angles, largest relative difference {:.1e} (tolerance {:.0e})",
                fc.points, fc.max_rel_diff, fc.tolerance
            );
            if let Some(why) = &fc.skipped {
                let _ = writeln!(out, "  float check  skipped where {why}");
            }
        }
    }
    out
}
