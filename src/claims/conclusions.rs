//! §7 and the abstract: the improvements over 3S, the α that serves every
//! number of failures, and the per-axis errors at the optimum.

use super::context::{err, Ctx};
use super::registry::Checker;
use super::support::{angle_in, at, contains, minimizers, paper_number, u_json};
use super::verdict::{CheckResult, ClaimResult, Method, Verdict};
use crate::algebra::algebraic::sqrt_text;
use crate::algebra::{parse_real_alg, RealAlg, Ring, Surd};
use crate::analyses::minimize::{alpha_deg, cost_of};
use crate::array::systems::SKEWED_NAMES;
use crate::paper::formulas::{IMPROVEMENTS, TABLE3};
use serde_json::json;
use std::cmp::Ordering;

/// The checkers of this module.
pub fn checkers() -> Vec<(String, Checker)> {
    let mut out: Vec<(String, Checker)> = Vec::new();
    for imp in IMPROVEMENTS {
        out.push((
            format!("concl.improvement.{}S", imp.sensors),
            Box::new(move |ctx: &Ctx| improvement(ctx, imp.sensors, imp.percent)),
        ));
    }
    out.push((
        "concl.alpha-independent".into(),
        Box::new(alpha_independent),
    ));
    out.push(("concl.axes-differ".into(), Box::new(axes_differ)));
    out
}

fn systems_with(n: usize) -> Vec<&'static str> {
    SKEWED_NAMES
        .iter()
        .copied()
        .filter(|s| crate::paper::systems::system(s).is_some_and(|i| i.sensors.len() == n))
        .collect()
}

/// 1 − min E_R(n,0)/E_S, exactly, against the printed percentage to ±0.05.
fn improvement(ctx: &Ctx, n: usize, percent: &str) -> CheckResult {
    let id = format!("concl.improvement.{n}S");
    let p = paper_number(&id, percent)?;
    let lo = parse_real_alg(&format!("1 - ({p})/100 - 1/2000")).map_err(|e| err(&id, e))?;
    let hi = parse_real_alg(&format!("1 - ({p})/100 + 1/2000")).map_err(|e| err(&id, e))?;
    let mut rows = Vec::new();
    let mut matching = Vec::new();
    let names = systems_with(n);
    for &name in &names {
        let b = ctx.by_failures(&id, name, 0)?;
        let er = b.min_er.clone().ok_or_else(|| err(&id, "no minimum"))?;
        // E_R/E_S = √(E_R²/3)
        let ratio2 = er
            .eval_ratfunc(
                &crate::algebra::expr::eval_ratfunc_q(
                    &crate::algebra::parse("u^2/3").map_err(|e| err(&id, e))?,
                    "u",
                )
                .map_err(|e| err(&id, e))?,
            )
            .map_err(|e| err(&id, e))?;
        let ratio = ratio2.sqrt().map_err(|e| err(&id, e))?;
        let ok = ratio.cmp(&lo) != Ordering::Less && ratio.cmp(&hi) != Ordering::Greater;
        if ok {
            matching.push(name);
        }
        rows.push(json!({
            "system": name,
            "min_er": er.to_string(),
            "er_over_es": sqrt_text(&ratio2, &ratio),
            "improvement_percent": 100.0 * (1.0 - ratio.to_f64()),
            "matches": ok,
        }));
    }
    let verdict = Verdict::from_cases(matching.len(), names.len() - matching.len());
    let summary = match verdict {
        Verdict::Holds => format!(
            "at the optimum, 1 − E_R({n},0)/E_S rounds to {percent} % for {}",
            names.join(", ")
        ),
        Verdict::Conditional => format!(
            "{percent} % holds for {} only; {} gives {}",
            matching.join(", "),
            names
                .iter()
                .filter(|x| !matching.contains(x))
                .copied()
                .collect::<Vec<_>>()
                .join(", "),
            rows.iter()
                .filter(|r| r["matches"] == false)
                .map(|r| format!("{:.1} %", r["improvement_percent"].as_f64().unwrap_or(0.0)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Verdict::Fails => format!("no {n}-sensor system improves by {percent} %"),
    };
    Ok(ClaimResult::new(
        &id,
        verdict,
        Method::Exact,
        summary,
        json!({"percent": percent, "systems": rows}),
    ))
}

fn alpha_independent(ctx: &Ctx) -> CheckResult {
    let id = "concl.alpha-independent";
    let mut rows = Vec::new();
    let mut bad = Vec::new();
    for &name in SKEWED_NAMES {
        let arr = ctx.array(id, name)?;
        let mut sets: Vec<(usize, Vec<RealAlg>)> = Vec::new();
        for m in 0..=arr.n() - 3 {
            if let Some(ms) = minimizers(&ctx.by_failures(id, name, m)?) {
                sets.push((m, ms));
            }
        }
        let first = sets.first().map(|(_, v)| v.clone()).unwrap_or_default();
        let same = sets
            .iter()
            .all(|(_, v)| v.len() == first.len() && v.iter().all(|u| contains(&first, u)));
        // the size of the finding: each E_R(n,m) at the first m's optimum against its own
        let mut costs = Vec::new();
        if let (false, Some(u0)) = (same, first.first()) {
            for (m, v) in &sets {
                if v.len() == first.len() && v.iter().all(|u| contains(&first, u)) {
                    continue;
                }
                let b = ctx.by_failures(id, name, *m)?;
                if let (Some(f), Some(mm)) = (&b.er2, &b.minimum) {
                    if let Some(c) = cost_of(f, mm, u0).map_err(|e| err(id, e))? {
                        costs.push((*m, c));
                    }
                }
            }
        }
        if !same {
            let m0 = sets.first().map_or(0, |s| s.0);
            bad.push(format!(
                "{name}: {}{}",
                sets.iter()
                    .map(|(m, v)| format!(
                        "m = {m} at α = {}",
                        v.iter()
                            .map(|u| format!("{:.4}°", alpha_deg(u)))
                            .collect::<Vec<_>>()
                            .join("/")
                    ))
                    .collect::<Vec<_>>()
                    .join(", "),
                costs
                    .iter()
                    .map(|(m, c)| format!(
                        "; at the m = {m0} optimum E_R({},{m}) = {:.6} against {:.6} (+{:.2} %, {:.4}° away)",
                        arr.n(),
                        c.er_at.to_f64(),
                        c.er_min.to_f64(),
                        c.percent,
                        c.alpha_distance_deg
                    ))
                    .collect::<String>()
            ));
        }
        rows.push(json!({"system": name, "by_m": sets.iter().map(|(m, v)| json!({"m": m, "minimizers": u_json(v)})).collect::<Vec<_>>(), "same": same,
            "cost": costs.iter().map(|(m, c)| json!({
                "m": m, "er_at_first_optimum": c.er_at.to_string(), "er_at_first_optimum_f64": c.er_at.to_f64(),
                "er_min": c.er_min.to_string(), "er_min_f64": c.er_min.to_f64(),
                "penalty_percent": c.percent, "alpha_distance_deg": c.alpha_distance_deg,
            })).collect::<Vec<_>>()}));
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(bad.is_empty()),
        Method::Exact,
        if bad.is_empty() {
            "every skewed system has one optimal α for all numbers of failures".to_string()
        } else {
            format!(
                "the optimal α changes with the number of failures: {}",
                bad.join("; ")
            )
        },
        json!({"systems": rows}),
    ))
}

/// The RMS over the failure sets of each E_xi² at the Table 3 optimum.
fn axes_differ(ctx: &Ctx) -> CheckResult {
    let id = "concl.axes-differ";
    let mut rows = Vec::new();
    let (mut differ, mut equal) = (Vec::new(), Vec::new());
    for t in TABLE3 {
        let arr = ctx.array(id, t.system)?;
        let u = paper_number(id, t.u)?;
        let (_, s, c) = angle_in(id, &u, &arr.tower)?;
        for m in 0..=arr.n() - 3 {
            let sets = ctx.set_errors(id, t.system, m)?;
            let mut acc = [Surd::zero(), Surd::zero(), Surd::zero()];
            for set in sets.iter() {
                for (k, a) in acc.iter_mut().enumerate() {
                    *a = a.clone() + &at(id, &set.ex2[k], &s, &c)?;
                }
            }
            let k = Surd::int(sets.len() as i64);
            let ex2: Vec<Surd> = acc
                .iter()
                .map(|a| crate::algebra::Field::div(a, &k).map_err(|e| err(id, e)))
                .collect::<Result<_, _>>()?;
            // §7: "それぞれ異なっている", each differs from the others.
            let each_differs = ex2[0] != ex2[1] && ex2[1] != ex2[2] && ex2[0] != ex2[2];
            let all_equal = ex2[0] == ex2[1] && ex2[1] == ex2[2];
            let tag = format!("{} m = {m}", t.system);
            if each_differs {
                differ.push(tag)
            } else {
                equal.push(tag)
            }
            rows.push(json!({"system": t.system, "u": t.u, "m": m, "ex2_rms": ex2.iter().map(|x| x.to_string()).collect::<Vec<_>>(), "all_equal": all_equal, "each_differs": each_differs}));
        }
    }
    let verdict = Verdict::from_cases(differ.len(), equal.len());
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::Exact,
        match verdict {
            Verdict::Holds => {
                "at the optimum the three per-axis errors differ for every system and m".to_string()
            }
            _ => format!(
                "at the optimum two or all three of E_x1, E_x2, E_x3 are equal exactly for {} (all equal wherever HᵀH = (n/3)I){}",
                equal.join(", "),
                if differ.is_empty() {
                    String::new()
                } else {
                    format!("; each differs only for {}", differ.join(", "))
                }
            ),
        },
        json!({"cases": rows}),
    ))
}
