//! `redimu optimize FILE --rigid`: the rigid-triad search as text and JSON, and the
//! best orientations as an array file of `[[triad]]`s.

use super::optimize::{bound_of, capped_text, certified_or, f};
use crate::analyses::design::rigid::RigidReport;
use serde_json::{json, Value};
use std::fmt::Write;

fn opt(x: Option<f64>) -> String {
    x.map_or("undefined".into(), |v| format!("{v:.9}"))
}

/// rigid / free of the certified values at the written axes, with its bound where
/// both are certified (else the f64 ratio of the searches).
pub fn ratio_to_free(r: &RigidReport) -> (f64, Option<f64>) {
    match (r.certified.value, r.free.certified.value) {
        (Some((a, ea)), Some((b, eb))) if eb < b => {
            let q = a / b;
            (
                q,
                Some((ea + q * eb) / (b - eb) * (1.0 + 1.0 / 1_048_576.0) + 2.0 * f64::EPSILON * q),
            )
        }
        _ => (r.ratio_to_free(), None),
    }
}

/// The text report.
pub fn human(r: &RigidReport) -> String {
    let mut s = String::new();
    let res = &r.result;
    let n = res.axes.len();
    let _ = writeln!(
        s,
        "optimize --rigid: '{}', {} triads (n = {n} axes), each turned as one body; objective {}",
        r.name,
        r.triads.len(),
        r.objective
    );
    let _ = writeln!(
        s,
        "search: one unit quaternion per triad (the first triad fixed: the objectives do not \
         change when the whole array turns), gradient by the chain rule;\n 1 given (the file's \
         orientations) + {} random starts (seed {}), L-BFGS with Moré–Thuente line search, at \
         most {} iterations a stage; {} evaluations{}",
        r.options.starts,
        r.options.seed,
        r.options.max_iters,
        res.evaluations,
        capped_text(res, r.options.max_iters)
    );
    let _ = writeln!(
        s,
        "{} of {} starts reached the best value (within a relative 1e-6); the best is from start {}",
        res.hits(),
        res.starts.len(),
        res.start + 1
    );
    let c = &r.certified;
    let _ = writeln!(
        s,
        "rigid best {}   file's orientations {}   lower bound {}",
        certified_or(c.value, res.value, 9),
        opt(r.file_value),
        certified_or(Some(c.lower_bound), r.lower_bound, 9)
    );
    let _ = writeln!(
        s,
        "free axes, same objective and parts (the search over the sphere, {} starts): {}",
        r.free.result.starts.len(),
        certified_or(r.free.certified.value, r.free.result.value, 9)
    );
    let (ratio, ratio_bound) = ratio_to_free(r);
    let pct = ratio_bound.map(|e| ((ratio - 1.0) * 100.0, 100.0 * e + 1e-13));
    let _ = writeln!(
        s,
        "rigid / free = {} (the cost of keeping each triad rigid: {} %)",
        certified_or(ratio_bound.map(|e| (ratio, e)), ratio, 9),
        pct.map_or(
            format!("{:+.4} (not certified)", (ratio - 1.0) * 100.0),
            |(p, e)| {
                let t = crate::numeric::certify::fmt_certified(p, e, 4);
                if t.starts_with('-') {
                    t
                } else {
                    format!("+{t}")
                }
            }
        )
    );
    if r.ratio_to_free() < 1.0 - 1e-9 {
        let _ = writeln!(
            s,
            "note: the rigid value is below the free one, so the free search missed its \
             optimum (free axes can take any rigid orientation): give it more --starts"
        );
    }
    let _ = writeln!(s);
    if !r.part_rows.is_empty() {
        let _ = writeln!(
            s,
            "E_R over m failed parts at the rigid best (the part-failure analysis):"
        );
        for (m, er) in &r.part_rows {
            let e = er.map_or("undefined".into(), |(v, b)| {
                crate::numeric::certify::fmt_certified(v, b, 9)
            });
            let _ = writeln!(s, "  m = {m}  {e}");
        }
    }
    let _ = writeln!(
        s,
        "each triad's axes orthonormal to {:.1e} (max |aᵢ·aⱼ − δᵢⱼ|)",
        r.orthonormality
    );
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "the best orientations (quaternion w, x, y, z with w ≥ 0; axes x, y, z to 6 decimals):"
    );
    for t in &r.triads {
        let q = t.quaternion;
        let _ = writeln!(
            s,
            "  {}{}  q = ({:.6}, {:.6}, {:.6}, {:.6})",
            t.name,
            t.group
                .as_ref()
                .map_or(String::new(), |g| format!(" (group {g})")),
            q[0],
            q[1],
            q[2],
            q[3]
        );
        for (a, axis) in ["x", "y", "z"].iter().zip(&t.axes) {
            let [x, y, z] = axis.map(|v| super::optimize::shown(v, 6));
            let _ = writeln!(s, "    {a}  {x:>10.6} {y:>10.6} {z:>10.6}");
        }
    }
    s
}

/// The JSON document.
pub fn json(r: &RigidReport) -> Value {
    let res = &r.result;
    json!({
        "name": r.name,
        "rigid": true,
        "n": res.axes.len(),
        "objective": r.objective.to_string(),
        "seed": r.options.seed,
        "random_starts": r.options.starts,
        "max_iters": r.options.max_iters,
        "evaluations": res.evaluations,
        "capped_stages": res.capped_stages,
        "value": r.certified.value.map_or(res.value, |x| x.0),
        "value_bound": bound_of(r.certified.value),
        "value_search_f64": res.value,
        "file_value": f(r.file_value),
        "lower_bound": r.lower_bound,
        "lower_bound_bound": r.certified.lower_bound.1,
        "hits": res.hits(),
        "best_start": res.start,
        "starts": res.starts.iter().map(|s| f(s.value)).collect::<Vec<_>>(),
        "triads": r.triads.iter().map(|t| json!({
            "name": t.name,
            "group": t.group,
            "quaternion": t.quaternion,
            "axes": t.axes,
        })).collect::<Vec<_>>(),
        "orthonormality": r.orthonormality,
        "parts_er_f64": r.part_rows.iter().map(|(m, e)| json!({"m": m, "er_f64": f(e.map(|x| x.0)), "er_bound": e.map(|x| x.1)})).collect::<Vec<_>>(),
        "free": {
            "value": r.free.certified.value.map_or(r.free.result.value, |x| x.0),
            "value_bound": bound_of(r.free.certified.value),
            "starts": r.free.result.starts.len(),
            "axes": r.free.axes,
        },
        "rigid_over_free": ratio_to_free(r).0,
        "rigid_over_free_bound": f(ratio_to_free(r).1),
    })
}

/// The best orientations as an array file of `[[triad]]`s (rotation rows = the axes,
/// plain numbers to 15 decimals, groups and failure rates kept; σ is not written: the
/// search takes one σ for all), with the command that wrote it.
pub fn array_file(r: &RigidReport, command: &str) -> String {
    let mut s = format!(
        "# Written by `{command}`.\n# Objective {}: rigid value {} at these axes (free axes {}).\n\
         name = \"{} (rigid optimum)\"\n",
        r.objective,
        certified_or(r.certified.value, r.result.value, 12),
        certified_or(r.free.certified.value, r.free.result.value, 12),
        r.name.replace('\\', "\\\\").replace('"', "\\\"")
    );
    let quote = |x: &str| format!("\"{}\"", x.replace('\\', "\\\\").replace('"', "\\\""));
    for t in &r.triads {
        let _ = writeln!(s, "\n[[triad]]\nname = {}", quote(&t.name));
        if let Some(g) = &t.group {
            let _ = writeln!(s, "group = {}", quote(g));
        }
        if t.rate != crate::algebra::Q::int(1) {
            let _ = writeln!(s, "failure_rate = {}", quote(&t.rate.to_string()));
        }
        let rows: Vec<String> = t
            .axes
            .iter()
            .map(|a| {
                let c: Vec<String> = a
                    .iter()
                    .map(|&v| format!("{:.15}", super::optimize::shown(v, 15)))
                    .collect();
                format!("[{}]", c.join(", "))
            })
            .collect();
        let _ = writeln!(s, "rotation = [{}]", rows.join(", "));
    }
    s
}
