//! Appendix 1: the constant E_R of 4S No1 and of 6S, axis by axis.

use super::context::{err, Ctx};
use super::registry::Checker;
use super::support::paper_alpha;
use super::verdict::{CheckResult, ClaimResult, Method, Verdict};
use crate::algebra::{Alpha, Field, Ring, Surd};
use crate::analyses::accuracy::set_errors;
use crate::paper::formulas::{APP1_6S_SINGLE_FAILURE, APP1_VALUES};
use serde_json::{json, Value};

/// The checkers of this module.
pub fn checkers() -> Vec<(String, Checker)> {
    vec![
        (
            "app1.eq1-2".into(),
            Box::new(|ctx: &Ctx| values(ctx, "app1.eq1-2", &[1, 2])),
        ),
        (
            "app1.eq3".into(),
            Box::new(|ctx: &Ctx| values(ctx, "app1.eq3", &[3])),
        ),
        (
            "app1.eq4-5".into(),
            Box::new(|ctx: &Ctx| values(ctx, "app1.eq4-5", &[4, 5])),
        ),
        ("app1.eq6-8".into(), Box::new(eq6_8)),
        (
            "app1.eq9-10".into(),
            Box::new(|ctx: &Ctx| values(ctx, "app1.eq9-10", &[9, 10])),
        ),
    ]
}

/// The derived value of a quantity named as in the appendix.
fn derived(
    ctx: &Ctx,
    id: &str,
    system: &str,
    quantity: &str,
    failed: Option<&str>,
) -> Result<Alpha<Surd>, super::verdict::CheckError> {
    let arr = ctx.array(id, system)?;
    let f: Vec<usize> = failed.and_then(|x| arr.index(x)).into_iter().collect();
    match quantity {
        "E_x1" | "E_x2" | "E_x3" => {
            let k = quantity[3..].parse::<usize>().map_err(|e| err(id, e))? - 1;
            Ok(set_errors(&arr.h, &f).map_err(|e| err(id, e))?.ex2[k].clone())
        }
        "E_T" => Ok(set_errors(&arr.h, &f).map_err(|e| err(id, e))?.et2),
        q if q.starts_with("E_R(") => {
            let m: usize = q
                .trim_end_matches(')')
                .rsplit(',')
                .next()
                .unwrap_or("0")
                .parse()
                .map_err(|e| err(id, e))?;
            let mut acc = Alpha::zero();
            let sets = ctx.set_errors(id, system, m)?;
            for s in sets.iter() {
                acc = acc + &s.et2;
            }
            acc.div(&Alpha::from_int(sets.len() as i64))
                .map_err(|e| err(id, e))
        }
        _ => Err(err(id, format!("unknown quantity {quantity}"))),
    }
}

fn values(ctx: &Ctx, id: &str, equations: &[u32]) -> CheckResult {
    let mut rows: Vec<Value> = Vec::new();
    let mut ok = true;
    for v in APP1_VALUES
        .iter()
        .filter(|v| equations.contains(&v.equation))
    {
        let arr = ctx.array(id, v.system)?;
        let paper = paper_alpha(id, v.squared, &arr.tower)?;
        let d = derived(ctx, id, v.system, v.quantity, v.failed)?;
        let same = paper == d;
        ok &= same;
        rows.push(json!({
            "equation": v.equation, "system": v.system, "quantity": v.quantity, "failed": v.failed,
            "paper_squared": v.squared, "derived_squared": d.to_string(), "equal": same,
        }));
    }
    let eqs = format!(
        "{} {}",
        if equations.len() == 1 { "eq" } else { "eqs" },
        equations
            .iter()
            .map(|e| format!("({e})"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    let summary = if ok {
        format!("every value of Appendix 1 {eqs} equals the derived one exactly (as squares, identically in α)")
    } else {
        let bad = rows.iter().filter(|r| r["equal"] == false).count() as u64;
        format!(
            "{} of {eqs} differ from the derivation",
            crate::words::count(bad, "value", "values")
        )
    };
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        summary,
        json!({"values": rows}),
    ))
}

fn eq6_8(ctx: &Ctx) -> CheckResult {
    let id = "app1.eq6-8";
    let arr = ctx.array(id, "6S")?;
    let mut rows = Vec::new();
    let mut ok = true;
    for e in APP1_6S_SINGLE_FAILURE {
        let paper = paper_alpha(id, e.ex_squared, &arr.tower)?;
        let f = arr.index(e.failed).ok_or_else(|| err(id, "sensor"))?;
        let d = set_errors(&arr.h, &[f]).map_err(|x| err(id, x))?.ex2[e.axis as usize - 1].clone();
        let same = paper == d;
        ok &= same;
        rows.push(json!({"equation": e.equation, "failed": e.failed, "axis": e.axis, "paper_squared": e.ex_squared, "derived_squared": d.to_string(), "equal": same}));
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        if ok {
            "all 18 per-axis errors of 6S with one failure equal eqs (6)–(8) exactly".to_string()
        } else {
            format!(
                "{} of the 18 per-axis errors differ from eqs (6)–(8)",
                rows.iter().filter(|r| r["equal"] == false).count()
            )
        },
        json!({"values": rows}),
    ))
}
