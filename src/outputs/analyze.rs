//! `redimu analyze FILE`: the report as text and as JSON.

use super::csv::{field, num, table};
use crate::algebra::ToF64;
use crate::analyses::analyze::AnalyzeReport;
use crate::analyses::part_failures::PartReport;
use crate::numeric::certify::{fmt_certified, AXIS_ERR_U, U};
use crate::numeric::sweep::SWEEP_DET_RTOL;
use crate::words::count;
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
                // A JSON number while it fits u64, else its exact digits as a string.
                "sets": u64::try_from(&b.total_exact).map_or_else(|_| json!(b.total_exact.to_string()), |k| json!(k)),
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
                "ex_rms_f64": b.sweep.ex_rms(),
                "ex_rms_bound": b.sweep.ex_rms_certified().map(|x| x.map(|v| v.1)),
                "ex_worst_f64": b.sweep.ex_worst(),
                "ex_worst_bound": b.sweep.ex_worst_certified().map(|x| x.map(|v| v.1)),
                "er2_at": r.options.at.as_ref().filter(|a| a.exact).and(b.er2_at.as_ref()).map(|x| x.to_string()),
                "er_at_f64": b.er2_at.as_ref().map(|x| x.to_f64().sqrt()),
                "singular_count": b.sweep.singular_count,
                "singular_sets": b.sweep.singular.iter().map(|s| names(r, s)).collect::<Vec<_>>(),
                "er2_skipped": b.er2_skipped.as_ref().map(|s| &s.why),
            })
        })
        .collect();
    let reliability = match &r.reliability {
        Ok(rel) => json!({
            "polynomial": rel.polynomial.as_ref().map(|p| p.fmt_var("R")),
            "mttf": rel.mttf.to_string(),
            "mttf_f64": crate::algebra::ToF64::to_f64(&rel.mttf),
            "method": rel.method,
            "p_t": rel.mission.to_string(),
            "working_sets": rel.working_sets,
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
            "column_index": p.columns.as_ref().map(|c| {
                let pair = p.index_certified.map_or(c.pair, |x| x.1);
                json!({
                    "max_abs_cos": p.index_certified.map_or(c.max_abs_cos, |x| x.0 .0),
                    "max_abs_cos_bound": p.index_certified.map(|x| x.0 .1),
                    "max_abs_cos_f64": c.max_abs_cos,
                    "pair": pair.map(|(a, b)| vec![r.array.sensors[a].clone(), r.array.sensors[b].clone()]),
                    "zero_columns": names(r, &c.zero_columns),
                })
            }),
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
        "alpha_deg_bound": r.alpha_enclosure.map(|e| e.radius()),
        "u": r.options.at.as_ref().map(|a| a.u.to_string()),
        "array": array_json(r),
        "m_matrix": r.m_columns.as_ref().map(|c| (0..3).map(|i| c.iter().map(|col| col[i].0).collect::<Vec<_>>()).collect::<Vec<_>>()),
        "m_matrix_bound": r.m_columns.as_ref().map(|c| (0..3).map(|i| c.iter().map(|col| finite(col[i].1)).collect::<Vec<_>>()).collect::<Vec<_>>()),
        "p_at": r.p_at.iter().map(|&(t, p, e)| json!({"t": t, "p_f64": p, "p_error_bound": e})).collect::<Vec<_>>(),
        "simulation": r.simulation.as_ref().map(super::parity::sim_report_json),
        "alpha_source": if r.alpha_deg.is_some() { Some(&r.alpha_source) } else { None },
        "sweep": {
            "exhaustive_limit": r.options.sweep.limit,
            "seed": r.options.sweep.seed,
            "det_rtol": SWEEP_DET_RTOL,
            "rank_rule": RANK_RULE,
            "bounds": "er_bound, worst_et_bound, ex_rms_bound and ex_worst_bound are rigorous absolute error bounds of er_f64, worst_et_f64, ex_rms_f64 and ex_worst_f64 against exact arithmetic on the input (docs/numeric.md); a sampled row (exhaustive false) is an estimate with er_standard_error and er_ci95 (its ex_rms_f64 too, over the sets drawn); m_matrix_bound bounds each entry of m_matrix and parity.column_index.max_abs_cos_bound the column index likewise (null: not certified)",
        },
        "by_failures": rows,
        "er2_skipped_count": r.rows.iter().filter(|b| b.er2_skipped.is_some()).count(),
        "reliability": reliability,
        "parity": parity,
        "accuracy": r.accuracy.as_ref().map(super::accuracy::json),
        "reliability_report": r.reliability_report.as_ref().map(super::reliability::json),
        "parts": r.parts.as_ref().map(|p| match p {
            Ok(p) => parts_json(r, p),
            Err(why) => json!({ "not_computed": why }),
        }),
    })
}

/// A bound for JSON: `null` where it is infinite (not certified).
fn finite(e: f64) -> Option<f64> {
    e.is_finite().then_some(e)
}

/// The `array` of the JSON: each sensor as built (unit axis at the α evaluated, σ, λ,
/// and its group where it belongs to one).
fn array_json(r: &AnalyzeReport) -> Value {
    let a = &r.array;
    Value::Array(
        (0..a.n())
            .map(|j| {
                let mut e = json!({
                    "name": a.sensors[j],
                    "axis": r.unit_axes[j],
                    "sigma": a.sigma_f64[j],
                    "failure_rate": a.failure_rates[j].to_f64(),
                });
                if let Some(g) = &a.groups[j] {
                    e["group"] = json!(g);
                }
                e
            })
            .collect(),
    )
}

fn part_names(p: &PartReport, set: &[usize]) -> Vec<String> {
    set.iter().map(|&i| p.parts[i].name.clone()).collect()
}

fn part_joined(p: &PartReport, set: &[usize]) -> String {
    if set.is_empty() {
        "none".into()
    } else {
        part_names(p, set).join(",")
    }
}

/// `parts`: the analysis over failures of whole parts.
fn parts_json(r: &AnalyzeReport, p: &PartReport) -> Value {
    let rel = &p.reliability;
    json!({
        "parts": p.parts.iter().map(|q| json!({
            "name": q.name,
            "sensors": names(r, &q.sensors),
            "failure_rate": q.rate.to_string(),
            "grouped": q.grouped,
        })).collect::<Vec<_>>(),
        "by_failures": p.rows.iter().map(|b| json!({
            "m": b.m,
            "sets": b.sets,
            "er2": b.er2,
            "er_f64": b.er.map(|x| x.0),
            "er_bound": b.er.map(|x| x.1),
            "worst_et_f64": b.worst_et.map(|x| x.0),
            "worst_et_bound": b.worst_et.map(|x| x.1),
            "worst_set": b.worst.as_ref().map(|w| part_names(p, &w.0)),
            "worst_et2": b.worst_et2,
            "recomputed_sets": b.sweep.recomputed,
            "exact_sets": b.sweep.exact_sets,
            "uncertified_sets": b.sweep.loose,
            "rank_undecided_sets": b.sweep.rank_undecided,
            "singular_count": b.sweep.singular_count,
            "singular_sets": b.singular.iter().map(|s| part_names(p, s)).collect::<Vec<_>>(),
        })).collect::<Vec<_>>(),
        "bounds": "er_bound and worst_et_bound are rigorous absolute error bounds of er_f64 and worst_et_f64 against exact arithmetic on the input (docs/numeric.md), by the routes of the sensor rows (recomputed_sets, exact_sets, uncertified_sets, rank_undecided_sets as there)",
        "reliability": {
            "polynomial": rel.polynomial.as_ref().map(|q| q.fmt_var("R")),
            "lambda": rel.lambda.as_ref().map(|l| l.to_string()),
            "polynomial_t0": rel.polynomial_t0.as_ref().map(|q| q.fmt_var("R")),
            "mttf": rel.mttf.to_string(),
            "mttf_f64": crate::algebra::ToF64::to_f64(&rel.mttf),
            "working_sets": rel.working,
            "method": rel.method,
        },
        "fdi": match &p.fdi {
            Ok(f) => json!({
                "k": 1,
                "detected": f.detected.as_str(),
                "isolated": f.isolated.as_str(),
                "ranks": f.ranks,
                "unseen": f.unseen.iter().map(|(i, a)| json!({
                    "part": p.parts[*i].name, "detected": a.as_str()
                })).collect::<Vec<_>>(),
                "confused": f.confused.iter().map(|(a, b, d, ab)| json!({
                    "parts": [p.parts[*a].name.clone(), p.parts[*b].name.clone()],
                    "shared_dimension": d,
                    "isolated": ab.as_str(),
                })).collect::<Vec<_>>(),
                "method": f.method,
            }),
            Err(why) => json!({ "not_computed": why }),
        },
    })
}

/// The text of the part-failure analysis.
fn parts_human(s: &mut String, r: &AnalyzeReport, p: &PartReport) {
    let list: Vec<String> = p
        .parts
        .iter()
        .filter(|q| q.grouped)
        .map(|q| format!("{} = {{{}}}", q.name, joined(r, &q.sensors)))
        .collect();
    let alone = p.parts.iter().filter(|q| !q.grouped).count();
    let _ = writeln!(
        s,
        "
failure groups: {} part{} ({}{})",
        p.parts.len(),
        if p.parts.len() == 1 { "" } else { "s" },
        list.join(", "),
        match alone {
            0 => String::new(),
            1 => ", and 1 sensor failing alone".into(),
            k => format!(", and {k} sensors failing alone"),
        }
    );
    for b in &p.rows {
        let _ = writeln!(
            s,
            "  {} failed part{} ({} set{}): E_R = {}{}",
            b.m,
            if b.m == 1 { "" } else { "s" },
            b.sets,
            if b.sets == 1 { "" } else { "s" },
            cert(b.er),
            b.er2
                .as_ref()
                .map_or(String::new(), |e| format!(", E_R² = {e}"))
        );
        if let Some((set, _)) = &b.worst {
            let _ = writeln!(
                s,
                "    worst E_T = {} (failed: {}){}",
                cert(b.worst_et),
                part_joined(p, set),
                b.worst_et2
                    .as_ref()
                    .map_or(String::new(), |e| format!(", E_T² = {e}"))
            );
        }
        if !b.singular.is_empty() {
            let l: Vec<String> = b.singular.iter().map(|x| part_joined(p, x)).collect();
            let _ = writeln!(
                s,
                "    fewer than three axes left after losing: {}{}",
                l.join("; "),
                if (b.singular.len() as u64) < b.sweep.singular_count {
                    format!(" … ({} sets)", b.sweep.singular_count)
                } else {
                    String::new()
                }
            );
        }
    }
    let rel = &p.reliability;
    let unit_rate = rel.lambda.as_ref() == Some(&crate::algebra::Q::int(1));
    if let (Some(q), Some(l)) = (&rel.polynomial, &rel.lambda) {
        let r = if unit_rate {
            "exp(−t/t0)".to_string()
        } else {
            format!("exp(−{l}·t/t0)")
        };
        let _ = writeln!(
            s,
            "  reliability over parts P(R) = {}   (R = {r}, the survival of one part)",
            q.fmt_var("R")
        );
    }
    if let (Some(q), false) = (&rel.polynomial_t0, unit_rate) {
        let _ = writeln!(
            s,
            "  in R = exp(−t/t0) (the part rates are integers): P = {}",
            q.fmt_var("R")
        );
    }
    let _ = writeln!(
        s,
        "  MTTF = {} t0 ≈ {} t0   ({} of {} sets of surviving parts work; {})",
        rel.mttf,
        super::exact_text::exact_dec(&rel.mttf, 9),
        rel.working,
        1usize << p.parts.len(),
        rel.method
    );
    match &p.fdi {
        Ok(f) => {
            let _ = writeln!(
                s,
                "  1 failed part: detected {}, isolated {}   ({})",
                f.detected.as_str(),
                f.isolated.as_str(),
                f.method
            );
            for (i, a) in &f.unseen {
                let q = &p.parts[*i];
                let _ = writeln!(
                    s,
                    "    {}: detected {} (rank of its parity columns {} of {})",
                    q.name,
                    a.as_str(),
                    f.ranks[*i],
                    q.sensors.len()
                );
            }
            for (a, b, d, ab) in &f.confused {
                let _ = writeln!(
                    s,
                    "    {} and {}: isolated {} (their parity columns share {d} dimension{})",
                    p.parts[*a].name,
                    p.parts[*b].name,
                    ab.as_str(),
                    if *d == 1 { "" } else { "s" }
                );
            }
        }
        Err(why) => {
            let _ = writeln!(s, "  detection/isolation of parts: {why}");
        }
    }
}

/// The names of the files [`csv_tables`] can write, in its order.
pub const CSV_NAMES: [&str; 4] = ["array.csv", "m_matrix.csv", "by_failures.csv", "p_at.csv"];

/// The CSV tables of `analyze --csv DIR`: `array.csv` (each sensor: unit axis, σ, λ and
/// its column of M), `m_matrix.csv` (M, one row per body axis), `by_failures.csv` (per
/// m: E_R, worst E_T, the bound, RMS and worst E_x1…E_x3, E_R² exactly) and, with
/// `--t`, `p_at.csv`.
pub fn csv_tables(r: &AnalyzeReport) -> Vec<(&'static str, String)> {
    let a = &r.array;
    let col = |j: usize, i: usize| num(r.m_columns.as_ref().map(|c| c[j][i].0));
    let col_bound = |j: usize, i: usize| num(r.m_columns.as_ref().and_then(|c| finite(c[j][i].1)));
    let sensors: Vec<Vec<String>> = (0..a.n())
        .map(|j| {
            let mut row = vec![field(&a.sensors[j])];
            row.extend(r.unit_axes[j].iter().map(|x| num(Some(*x))));
            row.push(num(Some(a.sigma_f64[j])));
            row.push(num(Some(a.failure_rates[j].to_f64())));
            row.extend((0..3).map(|i| col(j, i)));
            row.extend((0..3).map(|i| col_bound(j, i)));
            row
        })
        .collect();
    let mut out = vec![(
        CSV_NAMES[0],
        table(
            &[
                "name",
                "h1",
                "h2",
                "h3",
                "sigma",
                "failure_rate",
                "m1",
                "m2",
                "m3",
                "m1_bound",
                "m2_bound",
                "m3_bound",
            ],
            &sensors,
        ),
    )];
    let mut header = vec!["row".to_string()];
    header.extend(a.sensors.iter().cloned());
    let header: Vec<&str> = header.iter().map(String::as_str).collect();
    let m_rows: Vec<Vec<String>> = (0..3)
        .map(|i| {
            let mut row = vec![format!("x{}", i + 1)];
            row.extend((0..a.n()).map(|j| col(j, i)));
            row
        })
        .collect();
    out.push((CSV_NAMES[1], table(&header, &m_rows)));
    let ex = |x: Option<[f64; 3]>, i: usize| num(x.map(|v| v[i]));
    let rows: Vec<Vec<String>> = r
        .rows
        .iter()
        .map(|b| {
            let mut row = vec![
                b.m.to_string(),
                b.total_exact.to_string(),
                b.sweep.sets.to_string(),
                b.sweep.exhaustive.to_string(),
                num(b.er_f64()),
                num(b.worst_et_f64()),
                num(b.bound()),
                num(b.efficiency()),
            ];
            row.extend((0..3).map(|i| ex(b.sweep.ex_rms(), i)));
            row.extend((0..3).map(|i| ex(b.sweep.ex_worst(), i)));
            row.push(b.sweep.singular_count.to_string());
            row.push(field(b.er2.as_deref().unwrap_or("")));
            row.push(num(b.er_bound()));
            row.push(num(b.worst_et_bound()));
            row
        })
        .collect();
    out.push((
        CSV_NAMES[2],
        table(
            &[
                "m",
                "sets",
                "examined",
                "exhaustive",
                "er",
                "worst_et",
                "bound",
                "efficiency",
                "ex1_rms",
                "ex2_rms",
                "ex3_rms",
                "ex1_worst",
                "ex2_worst",
                "ex3_worst",
                "singular_count",
                "er2",
                "er_bound",
                "worst_et_bound",
            ],
            &rows,
        ),
    ));
    if !r.p_at.is_empty() {
        let rows: Vec<Vec<String>> = r
            .p_at
            .iter()
            .map(|&(t, p, e)| vec![num(Some(t)), num(Some(p)), num(Some(e))])
            .collect();
        out.push((CSV_NAMES[3], table(&["t", "p", "p_error_bound"], &rows)));
    }
    out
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
        // The f64 the float parts use, as it reads back (shortest round trip); where it
        // stands for an exact angle, that angle's certified digits and the distance.
        let exact = r.alpha_enclosure.map_or(String::new(), |e| {
            format!(
                "; the exact angle is {}°, within {:.1e}° of it",
                crate::numeric::certify::fmt_degrees(&e, 6),
                e.radius()
            )
        });
        let _ = writeln!(s, "float figures at α = {d}° ({}{exact})", r.alpha_source);
    }
    sensors_table(r, &mut s);
    let _ = writeln!(
        s,
        "failure sets: exhaustive up to {} per m, else up to {} sampled (seed {}), at least {} and stopping once SE(E_R) ≤ {:e}·E_R; rank rule: {}",
        r.options.sweep.limit,
        r.options.sweep.limit,
        r.options.sweep.seed,
        crate::numeric::sweep::SAMPLE_MIN.min(r.options.sweep.limit),
        crate::numeric::sweep::SAMPLE_SE_TARGET,
        RANK_RULE
    );
    let _ = writeln!(
        s,
        "every E_R, E_T, E_x, M and column-index digit printed is certified against exact arithmetic on the input, unless marked (not certified) (docs/numeric.md)"
    );
    let unit_sigma = a.sigma_f64.iter().all(|&x| x == 1.0);
    let bound_label = if unit_sigma {
        "bound 3/√(n−m)"
    } else {
        "bound √(mean 9/tr G_S)"
    };
    let _ = writeln!(
        s,
        "{bound_label}: the least E_R any n − m axes of these σ can have (E_T(S)² ≥ 9/tr G_S, \
         equality iff G_S is a multiple of I; 9/tr G_S = 9/(n − m) for unit σ); \
         efficiency = bound/E_R; E_x1…E_x3 = √(G_S⁻¹)ᵢᵢ, the error of each body axis"
    );
    // The closed forms not formed, once per run of m, with the angle of the float rows.
    let skipped = super::accuracy::er2_skipped_lines(
        a.n(),
        r.rows
            .iter()
            .filter_map(|b| Some((b.m, b.er2_skipped.as_ref()?))),
    );
    let floats = match r.alpha_deg {
        Some(d) => format!("the figures at α = {d}°"),
        None => "the figures".to_string(),
    };
    for b in &r.rows {
        let _ = writeln!(
            s,
            "\nm = {}: {}{}",
            b.m,
            match u64::try_from(&b.total_exact) {
                Ok(k) => count(k, "set", "sets"),
                Err(_) => format!(
                    "{} sets",
                    crate::array::failure_sets::count_text(&b.total_exact)
                ),
            },
            if b.sweep.exhaustive {
                String::new()
            } else {
                format!(", {} sampled", b.sweep.sets)
            }
        );
        if let Some(e) = &b.er2 {
            let _ = writeln!(s, "  E_R² = {e}");
        }
        for (_, line) in skipped.iter().filter(|(m, _)| *m == b.m) {
            let _ = writeln!(s, "  {line}; {floats} below are certified floats");
        }
        if let Some(at) = &r.options.at {
            match &b.er2_at {
                Some(x) if at.exact => {
                    let _ = writeln!(
                        s,
                        "  at this α: E_R² = {x} = {}",
                        crate::outputs::exact_text::exact_dec(x, 6)
                    );
                }
                Some(x) => {
                    let _ = writeln!(
                        s,
                        "  at this α: E_R² = {:.12} (exact at the f64 u, rounded: relative error ≤ {:.0e})",
                        x.to_f64(),
                        x.f64_rel_error_bound()
                    );
                }
                None if b.er2.is_some() => {
                    let _ = writeln!(
                        s,
                        "  at this α: E_R undefined (a failure set loses rank here)"
                    );
                }
                None => {}
            }
        }
        let _ = writeln!(
            s,
            "  E_R = {}   {bound_label} = {}   efficiency = {}",
            er_text(b),
            cert(b.sweep.bound()),
            ratio(b.sweep.bound(), b.sweep.er())
        );
        let three = |x: [(f64, f64); 3]| x.map(|v| cert(Some(v))).join(", ");
        match (b.sweep.ex_rms_certified(), b.sweep.ex_worst_certified()) {
            (Some(rms), Some(worst)) => {
                let _ = writeln!(
                    s,
                    "  E_x1, E_x2, E_x3: RMS {}{}   worst {}",
                    three(rms),
                    if b.sweep.exhaustive {
                        ""
                    } else {
                        " (over the sets drawn)"
                    },
                    three(worst)
                );
            }
            (None, Some(worst)) => {
                let _ = writeln!(
                    s,
                    "  E_x1, E_x2, E_x3: worst over the spanning sets {}",
                    three(worst)
                );
            }
            _ => {}
        }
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
                count(b.sweep.singular_count, "set", "sets"),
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
                "MTTF = {} t0 ≈ {} t0   ({})",
                rel.mttf,
                super::exact_text::exact_dec(&rel.mttf, 9),
                rel.method
            );
            if !r.p_at.is_empty() {
                let _ = writeln!(s, "P(t) = {}   (t in units of t0)", rel.mission);
                for &(t, p, e) in &r.p_at {
                    let _ = writeln!(s, "  P({t}) = {p:.12} (± {e:.1e})");
                }
            }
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
                    "  {}: detected {}, isolated {}",
                    count(f.k as u64, "failure", "failures"),
                    f.detected.as_str(),
                    f.isolated.as_str()
                );
            }
            let _ = writeln!(s, "  ({})", p.fdi_method);
            if let Some(c) = &p.columns {
                let (value, pair) = match p.index_certified {
                    Some((v, pair)) => (cert(Some(v)), pair),
                    None => (format!("{:.9} (not certified)", c.max_abs_cos), c.pair),
                };
                let _ = writeln!(
                    s,
                    "  column index max |cos| = {value}{}{}",
                    pair.map_or(String::new(), |(i, j)| format!(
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
    match &r.parts {
        Some(Ok(p)) => parts_human(&mut s, r, p),
        Some(Err(why)) => {
            let _ = writeln!(s, "\nfailure groups: {why}");
        }
        None => {}
    }
    if let Some(sim) = &r.simulation {
        let _ = writeln!(
            s,
            "\nsimulation at the α evaluated, every sensor with noise σ = {}{}:",
            sim.sigma,
            if a.sigma_f64.iter().all(|&x| x == 1.0) {
                ""
            } else {
                " (the file's σ are not used here)"
            }
        );
        s.push_str(&super::parity::sim_table(sim));
    }
    s
}

/// The sensors as built: unit axis (at the α evaluated), σ, λ and the column of M.
fn sensors_table(r: &AnalyzeReport, s: &mut String) {
    let a = &r.array;
    let w = a
        .sensors
        .iter()
        .map(|x| x.chars().count())
        .max()
        .unwrap_or(4)
        .max(4);
    let _ =
        writeln!(
        s,
        "H as built (unit axes), σ, λ (1/t0), and M = (HᵀWH)⁻¹HᵀW with W = diag(1/σ²), x̂ = M y{}:",
        if r.m_columns.is_none() { " (H has rank < 3 here: no M)" } else { "" }
    );
    let _ = writeln!(
        s,
        "  {:<w$} {:>12} {:>12} {:>12} {:>8} {:>8}   {:>12} {:>12} {:>12}",
        "name", "h1", "h2", "h3", "σ", "λ", "M 1j", "M 2j", "M 3j"
    );
    for j in 0..a.n() {
        let h = r.unit_axes[j];
        let m = r.m_columns.as_ref().map(|c| c[j]);
        let mc = |i: usize| m.map_or("—".to_string(), |c| cert(Some(c[i])));
        // Each unit-axis entry within AXIS_ERR_U·u of the exact one (the model of the
        // certified sweep, docs/numeric.md).
        let hc = |x: f64| fmt_certified(x, AXIS_ERR_U * U, 9);
        let _ = writeln!(
            s,
            "  {:<w$} {:>12} {:>12} {:>12} {:>8} {:>8}   {:>12} {:>12} {:>12}",
            a.sensors[j],
            hc(h[0]),
            hc(h[1]),
            hc(h[2]),
            a.sigma_f64[j],
            a.failure_rates[j].to_string(),
            mc(0),
            mc(1),
            mc(2)
        );
    }
}
