//! `redimu accuracy SYSTEM`: the report as text and as JSON.

use super::exact_text::dec;
use crate::algebra::algebraic::sqrt_text;
use crate::algebra::RealAlg;
use crate::algebra::{Surd, ToF64};
use crate::analyses::accuracy_report::{AccuracyReport, ByFailures, Er2Skipped, TowerKind};
use crate::analyses::at_angle::{er2_at, near_exception, sqrt_f64, At};
use crate::analyses::minimize::{alpha_deg_bounded, alpha_deg_enclosure, Limit};
use crate::numeric::certify::fmt_enclosed;
use crate::words::count;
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

/// The minimisers of a non-constant E_R(n,m)² and the minimum, as text.
fn minimum_lines(out: &mut String, b: &ByFailures, m: &crate::analyses::minimize::Minimum) {
    if m.minimizers.is_empty() {
        let _ = writeln!(
            out,
            "  no minimum in (0°, 90°): the infimum is approached at an end"
        );
    }
    for (i, u) in m.minimizers.iter().enumerate() {
        let _ = writeln!(
            out,
            "  minimiser    u = {u} = {}   α = {}°",
            real_text(u, 6),
            alpha_text(u)
        );
        if let Some(t) = m.half_tan.as_ref().and_then(|h| h.get(i)) {
            let _ = writeln!(
                out,
                "  solved in    t = tan(α/2) = {t} = {} (E_R² depends on the signs of s and c)",
                real_text(t, 6)
            );
        }
    }
    if let (Some(t), Some(x)) = (min_er_text(b), &b.min_er) {
        let _ = writeln!(out, "  minimum      E_R = {t} = {}", real_text(x, 6));
    }
    if let Some(e) = &b.min_er_enclosure {
        let (lo, hi) = enclosure_decimals(&e.er);
        let _ = writeln!(
            out,
            "  minimum      E_R = {}… ∈ [{lo}, {hi}] (exact closed form; minimum enclosed)",
            common_digits(&lo, &hi)
        );
        if let Some(x) = e.float_er {
            let _ = writeln!(
                out,
                "  float        E_R at the minimiser = {} (inside)",
                dec(x)
            );
        }
    }
}

/// An exact real in at most `decimals` decimals, each certified: the digits common to
/// both ends of its f64 enclosure ([`RealAlg::f64_enclosure`]).
pub fn real_text(x: &RealAlg, decimals: usize) -> String {
    let e = x.f64_enclosure();
    fmt_enclosed(e.lo, e.hi, decimals).unwrap_or_else(|| format!("{:e} (not certified)", e.mid()))
}

/// α = asin(√u) in degrees of an exact u, to at most 4 decimals, each certified: the
/// digits common to both ends of [`alpha_deg_enclosure`].
pub fn alpha_text(u: &RealAlg) -> String {
    crate::numeric::certify::fmt_degrees(&alpha_deg_enclosure(u), 4)
}

/// The ends of an enclosure as decimals of 17 significant digits, rounded outward
/// (the lower end down, the upper end up).
pub fn enclosure_decimals(e: &crate::algebra::interval::Interval) -> (String, String) {
    (decimal_outward(&e.lo, false), decimal_outward(&e.hi, true))
}

fn decimal_outward(q: &num_rational::BigRational, up: bool) -> String {
    use num_traits::{Signed, Zero};
    if q.is_zero() {
        return "0".into();
    }
    let mag = crate::algebra::rational::rational_to_f64(&q.abs())
        .log10()
        .floor() as i64;
    let k = (16 - mag).max(0) as u32;
    let scale = num_bigint::BigInt::from(10).pow(k);
    let x = q * num_rational::BigRational::from_integer(scale);
    let n = if up { x.ceil() } else { x.floor() }.to_integer();
    let neg = n.is_negative();
    let digits = n.abs().to_string();
    let k = k as usize;
    let digits = format!("{digits:0>width$}", width = k + 1);
    let (int, frac) = digits.split_at(digits.len() - k);
    let sign = if neg { "-" } else { "" };
    if k == 0 {
        format!("{sign}{int}")
    } else {
        format!("{sign}{int}.{frac}")
    }
}

/// The leading characters two decimals share: digits of every number between them.
pub fn common_digits(lo: &str, hi: &str) -> String {
    lo.chars()
        .zip(hi.chars())
        .take_while(|(a, b)| a == b)
        .map(|(a, _)| a)
        .collect()
}

/// The closed forms not formed, once per run of m: (the run's first m, its line). A run
/// is an m whose own charge was refused and the m skipped after it
/// ([`Er2Skipped::after`]); `n` is the number of sensors.
pub fn er2_skipped_lines<'a>(
    n: usize,
    rows: impl IntoIterator<Item = (usize, &'a Er2Skipped)>,
) -> Vec<(usize, String)> {
    let mut runs: Vec<(usize, usize, &str)> = Vec::new();
    for (m, s) in rows {
        match (s.after, runs.last_mut()) {
            (Some(m0), Some(run)) if run.0 == m0 && run.1 + 1 == m => run.1 = m,
            _ => runs.push((m, m, s.why.as_str())),
        }
    }
    runs.into_iter()
        .map(|(a, b, why)| {
            let more = match b - a {
                0 => String::new(),
                1 => format!(
                    "; nor that of m = {b}, not attempted (as many failure sets or more, same tower)"
                ),
                _ => format!(
                    "; nor those of m = {} … {b}, not attempted (as many failure sets or more, same tower)",
                    a + 1
                ),
            };
            (a, format!("E_R({n},{a})²: closed form not formed: {why}{more}"))
        })
        .collect()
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
                        .enumerate()
                        .map(|(i, u)| {
                            let (a, e) = alpha_deg_bounded(u);
                            let mut x = json!({"u": u.to_string(), "u_f64": u.to_f64(), "alpha_deg": a, "alpha_deg_bound": e});
                            // Solved in t = tan(α/2) (an E_R² of the α-field): t as well.
                            if let Some(t) = m.half_tan.as_ref().and_then(|h| h.get(i)) {
                                x["t"] = json!(t.to_string());
                                x["t_f64"] = json!(t.to_f64());
                            }
                            x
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
                "singular_alpha_deg": b.singular.iter().map(|s| alpha_deg_bounded(&s.u).0).collect::<Vec<_>>(),
                "singular": b.singular.iter().map(|s| json!({
                    "u": s.u.to_string(),
                    "alpha_deg": alpha_deg_bounded(&s.u).0,
                    "alpha_deg_bound": alpha_deg_bounded(&s.u).1,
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
            if let Some(why) = &b.minimum_skipped {
                row["minimizers_not_computed"] = json!(why);
            }
            if let Some(s) = &b.er2_skipped {
                row["er2_skipped"] = json!(s.why);
            }
            if let Some(e) = &b.min_er_enclosure {
                // The minimisers are exact; min E_R is enclosed (outward decimals, and
                // the exact rational ends of E_R² where they come from the minimiser).
                let (lo, hi) = enclosure_decimals(&e.er);
                row["min_er_enclosure"] = json!([lo, hi]);
                row["min_enclosed"] = json!(true);
                row["min_er_enclosure_f64_at_minimizer"] = json!(e.float_er);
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
        "er2_skipped_count": r.er2_skipped_count(),
    })
}

/// The readable report: per m, the exact E_R², its minimisers and minimum
/// with decimals beside them, and the singular angles.
pub fn human(r: &AccuracyReport) -> String {
    let n = r.sensors.len();
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{}: {} sensors ({}), {}",
        r.system,
        n,
        r.sensors.join(" "),
        if r.parametric {
            "E_R as a function of u = sin²α"
        } else {
            "a fixed array (no angle α)"
        }
    );
    let skipped = er2_skipped_lines(
        n,
        r.by_failures
            .iter()
            .filter_map(|b| Some((b.m, b.er2_skipped.as_ref()?))),
    );
    for b in &r.by_failures {
        let _ = writeln!(
            out,
            "\nm = {} failed ({})",
            b.m,
            count(b.sets, "failure set", "failure sets")
        );
        if b.er2_skipped.is_some() {
            for (_, line) in skipped.iter().filter(|(m, _)| *m == b.m) {
                let _ = writeln!(out, "  {line}");
            }
            continue;
        }
        match (&b.er2, &b.er2_tower) {
            (None, Some(t)) => {
                let _ = writeln!(out, "  E_R({n},{})²  = {}", b.m, t.text);
                let _ = writeln!(out, "  coefficients {}", tower_note(t.kind));
                match (&b.minimum, &b.minimum_skipped) {
                    (Some(m), _) => minimum_lines(&mut out, b, m),
                    (None, Some(why)) => {
                        let _ = writeln!(out, "  minimisers   not sought: {why}");
                    }
                    (None, None) => {
                        if let Some(x) = &b.min_er {
                            let _ = writeln!(out, "  constant     E_R = {x} = {}", real_text(x, 6));
                        }
                    }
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
                        let _ = writeln!(out, "  constant     E_R = {t} = {}", real_text(x, 6));
                    }
                } else if let Some(m) = &b.minimum {
                    minimum_lines(&mut out, b, m);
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
                "  singular at  u = {} (α = {}°): losing {}",
                s.u,
                alpha_text(&s.u),
                sets.join(", ")
            );
        }
        if let Some(fc) = &b.float {
            let _ = writeln!(
                out,
                "  float check  {}, largest relative difference {:.1e} (tolerance {:.0e})",
                count(fc.points as u64, "angle", "angles"),
                fc.max_rel_diff,
                fc.tolerance
            );
            if let Some(why) = &fc.skipped {
                let _ = writeln!(out, "  float check  skipped where {why}");
            }
        }
    }
    out
}

/// The value of E_R(n,m)² at the angle as text: exact with `--u`, else the f64 of the
/// exact value at the f64 u, each with the relative error of the rounding.
fn at_value(x: &Surd, at: &At) -> String {
    let e = x.f64_rel_error_bound();
    let (er, ee) = sqrt_f64(x);
    if at.exact {
        format!(
            "E_R² = {x} ≈ {:.12}, E_R ≈ {er:.12} (relative error ≤ {:.0e})",
            x.to_f64(),
            e.max(ee)
        )
    } else {
        format!(
            "E_R² ≈ {:.12}, E_R ≈ {er:.12} (exact at this u, rounded: relative error ≤ {:.0e})",
            x.to_f64(),
            e.max(ee)
        )
    }
}

/// The angle's place in text: `α = 30° (u = sin²α = 1/4)`.
fn place(at: &At) -> String {
    if at.exact {
        format!("α = {} (u = sin²α = {})", at.alpha_text(), at.u)
    } else {
        format!(
            "α = {} (u = sin²α rounded to f64 = {}, taken exactly)",
            at.alpha_text(),
            at.u_f64()
        )
    }
}

/// The lines `accuracy --alpha/--u` adds: E_R(n,m) at that angle for every m.
pub fn at_angle_human(r: &AccuracyReport, at: &At) -> String {
    let n = r.sensors.len();
    let mut out = format!("\nat {}:\n", place(at));
    let singular: Vec<(String, crate::algebra::f64_interval::F64Interval)> = r
        .by_failures
        .iter()
        .flat_map(|b| {
            b.singular
                .iter()
                .map(|s| (s.u.to_string(), alpha_deg_enclosure(&s.u)))
        })
        .collect();
    for (b, v) in r.by_failures.iter().zip(er2_at(r, at)) {
        let _ = match v {
            Some(x) => writeln!(out, "  m = {}: {}", b.m, at_value(&x, at)),
            None if b.er2_skipped.is_some() => writeln!(
                out,
                "  m = {}: E_R({n},{}) not computed here (its closed form was not formed)",
                b.m, b.m
            ),
            None => writeln!(
                out,
                "  m = {}: E_R({n},{}) undefined here (a failure set loses rank)",
                b.m, b.m
            ),
        };
    }
    if !at.exact {
        if let Some((u, a)) = near_exception(at.alpha_deg, &singular) {
            let _ = writeln!(
                out,
                "  note: α is within 1e-9° of the singular angle {}° (u = {u}); --u gives it exactly",
                crate::numeric::certify::fmt_degrees(&a, 9)
            );
        }
    }
    out
}

/// Adds `alpha_deg`, `u`, `u_f64`, `u_exact` at the top level and `at_angle` (`er2`
/// exact with `--u`, `er2_f64`, `er_f64`, `rel_error_bound`; null where E_R is
/// undefined there) to each `by_failures` row.
pub fn add_at_angle_json(r: &AccuracyReport, at: &At, v: &mut Value) {
    v["alpha_deg"] = json!(at.alpha_deg);
    v["alpha_deg_bound"] = json!(at.alpha_deg_bound());
    v["u"] = json!(at.u.to_string());
    v["u_f64"] = json!(at.u_f64());
    v["u_exact"] = json!(at.exact);
    let values = er2_at(r, at);
    if let Some(rows) = v["by_failures"].as_array_mut() {
        for (row, x) in rows.iter_mut().zip(values) {
            row["at_angle"] = match x {
                Some(x) => {
                    let (er, ee) = sqrt_f64(&x);
                    json!({
                        "er2": at.exact.then(|| x.to_string()),
                        "er2_f64": x.to_f64(),
                        "er_f64": er,
                        "rel_error_bound": x.f64_rel_error_bound().max(ee),
                    })
                }
                None => Value::Null,
            };
        }
    }
}
