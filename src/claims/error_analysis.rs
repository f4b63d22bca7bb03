//! §6: the closed forms (57)–(63), Table 3, and what §6 says of E_R.

use super::context::{err, Ctx, Sets};
use super::registry::Checker;
use super::support::{angle_in, contains, minimizers, paper_function, paper_number, u_json};
use super::verdict::{CheckError, CheckResult, ClaimResult, Method, Verdict};
use crate::algebra::{AlphaPoly, Matrix, Ring, Surd};
use crate::analyses::minimize::{alpha_deg, cost_of};
use crate::array::systems::SKEWED_NAMES;
use crate::paper::formulas::{
    ErFormula, Selection, EQ57_ES_SQUARED, ER_FORMULAS, OPTIMAL_SOLIDS, SELECTIONS, TABLE3,
    TABLE3_6S_BOTH_U,
};
use serde_json::json;
use std::cmp::Ordering;

/// The checkers of this module.
pub fn checkers() -> Vec<(String, Checker)> {
    let mut out: Vec<(String, Checker)> = vec![("err.eq57".into(), Box::new(eq57))];
    for f in ER_FORMULAS {
        out.push((
            format!("err.eq{}", f.equation),
            Box::new(move |ctx: &Ctx| formula(ctx, f)),
        ));
    }
    for t in TABLE3 {
        let id = format!("err.table3.{}", t.system);
        let idc = id.clone();
        out.push((
            id,
            Box::new(move |ctx: &Ctx| table3(ctx, &idc, t.system, t.u, t.alpha_deg, t.q_name)),
        ));
    }
    out.push(("err.table3.6S-two".into(), Box::new(six_two)));
    out.push(("err.table3.solids".into(), Box::new(solids)));
    out.push(("err.three-left".into(), Box::new(three_left)));
    out.push(("err.below-es".into(), Box::new(below_es)));
    out.push(("err.fail-sets-differ".into(), Box::new(fail_sets_differ)));
    for s in SELECTIONS {
        out.push((
            format!("err.select.{}", s.system),
            Box::new(move |ctx: &Ctx| select(ctx, s)),
        ));
    }
    out
}

fn eq57(ctx: &Ctx) -> CheckResult {
    let id = "err.eq57";
    let b = ctx.by_failures(id, "3S", 0)?;
    let derived = b.er2.clone().ok_or_else(|| err(id, "3S has no E_R"))?;
    let paper = paper_function(id, EQ57_ES_SQUARED)?;
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(derived == paper),
        Method::ExactFloat,
        format!("E_S² of 3S = tr (HᵀH)⁻¹ = {derived}, so E_S = √{derived}"),
        json!({"derived_es2": derived.to_string(), "paper_es2": paper.to_string()}),
    ))
}

/// The paper's E_R² against the derived one, as reduced rational functions of u.
fn formula(ctx: &Ctx, f: &ErFormula) -> CheckResult {
    let id = format!("err.eq{}", f.equation);
    let b = ctx.by_failures(&id, f.system, f.m)?;
    let derived = b.er2.clone().ok_or_else(|| err(&id, "no E_R"))?;
    let paper = paper_function(&id, f.er_squared)?;
    let same = derived == paper;
    let diff = derived.clone() - &paper;
    Ok(ClaimResult::new(
        &id,
        Verdict::from_bool(same),
        Method::ExactFloat,
        if same {
            format!(
                "{}² = E_R({},{})² of {} = {} exactly",
                f.q_name,
                f.n,
                f.m,
                f.system,
                derived.fmt_var("u")
            )
        } else {
            format!(
                "{}² differs from the derived E_R({},{})² of {} by {}",
                f.q_name,
                f.n,
                f.m,
                f.system,
                diff.fmt_var("u")
            )
        },
        json!({
            "system": f.system, "n": f.n, "m": f.m,
            "paper": f.er_squared,
            "paper_in_u": paper.fmt_var("u"),
            "derived": derived.fmt_var("u"),
            "difference": diff.fmt_var("u"),
        }),
    ))
}

fn formula_of(q_name: &str) -> Option<&'static ErFormula> {
    ER_FORMULAS.iter().find(|f| f.q_name == q_name)
}

fn table3(ctx: &Ctx, id: &str, system: &str, u_text: &str, deg_text: &str, q: &str) -> CheckResult {
    let f = formula_of(q).ok_or_else(|| err(id, "no formula"))?;
    let b = ctx.by_failures(id, system, f.m)?;
    let mins = minimizers(&b).ok_or_else(|| err(id, "constant E_R"))?;
    let u = paper_number(id, u_text)?;
    let is_min = contains(&mins, &u);
    let deg = alpha_deg(&u);
    let printed: f64 = deg_text.parse().map_err(|e| err(id, e))?;
    let deg_ok = (deg - printed).abs() < 5e-5;
    let verdict = Verdict::from_bool(is_min && deg_ok);
    let summary = if is_min && deg_ok {
        format!(
            "u = {u} is {} global minimiser of E_R({},{}) on (0°, 90°), α = {deg:.4}°",
            if mins.len() == 1 { "the" } else { "a" },
            f.n,
            f.m
        )
    } else if is_min {
        format!("u = {u} minimises, but α = {deg:.4}°, not {printed}°")
    } else {
        format!(
            "u = {u} does not minimise E_R({},{}); the minimisers are {}",
            f.n,
            f.m,
            u_json(&mins)
        )
    };
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::ExactFloat,
        summary,
        json!({
            "paper_u": u_text, "paper_alpha_deg": deg_text, "alpha_deg": deg,
            "minimizers": u_json(&mins),
            "derivative_numerator": b.minimum.as_ref().map(|m| m.derivative_numerator.fmt_var("u")),
        }),
    ))
}

fn six_two(ctx: &Ctx) -> CheckResult {
    let id = "err.table3.6S-two";
    let b = ctx.by_failures(id, "6S", 3)?;
    let mins = minimizers(&b).ok_or_else(|| err(id, "constant"))?;
    let paper: Vec<_> = TABLE3_6S_BOTH_U
        .iter()
        .map(|t| paper_number(id, t))
        .collect::<Result<_, _>>()?;
    let same = mins.len() == 2 && paper.iter().all(|p| contains(&mins, p));
    let complementary = mins.len() == 2 && {
        let sum = mins[0].to_f64() + mins[1].to_f64();
        // exact: u₂ = 1 − u₁ ⇔ the two are roots of one quadratic symmetric under u ↦ 1 − u
        let one_minus = crate::algebra::parse_real_alg(&format!("1 - ({})", mins[0]))
            .map(|x| x.cmp(&mins[1]) == Ordering::Equal)
            .unwrap_or(false);
        one_minus && (sum - 1.0).abs() < 1e-12
    };
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(same && complementary),
        Method::ExactFloat,
        format!(
            "E_R(6,3) has exactly {} global minimisers in (0°, 90°): {}{}",
            mins.len(),
            mins.iter()
                .map(|u| format!("u = {u} (α = {:.4}°)", alpha_deg(u)))
                .collect::<Vec<_>>()
                .join(" and "),
            if complementary {
                "; u₁ + u₂ = 1, so α₁ + α₂ = 90°"
            } else {
                ""
            }
        ),
        json!({"minimizers": u_json(&mins), "complementary": complementary}),
    ))
}

/// Face normals of the regular solids as line sets with their angles: a
/// tetrahedron's four are pairwise at cos = −1/3; an octahedron's four
/// axes (cube diagonals) at |cos| = 1/3; a dodecahedron's six axes at
/// |cos| = 1/√5. Such equiangular sets are unique up to rotation.
fn solids(ctx: &Ctx) -> CheckResult {
    let id = "err.table3.solids";
    let mut rows = Vec::new();
    let mut ok = true;
    for (system, solid) in OPTIMAL_SOLIDS {
        let t3 = TABLE3
            .iter()
            .find(|t| t.system == *system)
            .ok_or_else(|| err(id, "no Table 3"))?;
        let arr = ctx.array(id, system)?;
        let u = paper_number(id, t3.u)?;
        let (_, s, c) = angle_in(id, &u, &arr.tower)?;
        let n = arr.n();
        let mut dots = Vec::new();
        for i in 0..n {
            for j in i + 1..n {
                let d = arr.dot(i, j).eval_at(&s, &c);
                dots.push(d);
            }
        }
        let (target, signed) = match *solid {
            "regular tetrahedron" => (Surd::frac(-1, 3), true),
            "regular octahedron" => (Surd::frac(1, 9), false),
            _ => (Surd::frac(1, 5), false),
        };
        let good = dots.iter().all(|d| {
            if signed {
                d == &target
            } else {
                d.square() == target
            }
        });
        ok &= good;
        rows.push(json!({
            "system": system, "solid": solid, "u": t3.u,
            "pairwise_dots": dots.iter().map(|d| d.to_string()).collect::<Vec<_>>(),
            "required": if signed { format!("cos = {target}") } else { format!("cos² = {target}") },
            "holds": good,
        }));
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        "at the Table 3 optima the axes meet pairwise at the angles of the face normals: tetrahedron cos = −1/3 (4S-2), octahedron |cos| = 1/3 (4S-3), dodecahedron |cos| = 1/√5 (6S)",
        json!({"systems": rows}),
    ))
}

/// The infimum of E_R(n,m)² over (0°, 90°): the minimum, or the smaller
/// finite end limit.
fn infimum(b: &crate::analyses::accuracy_report::ByFailures) -> Option<crate::algebra::RealAlg> {
    use crate::analyses::minimize::Limit;
    let m = b.minimum.as_ref()?;
    if let Some(c) = &m.constant {
        return Some(c.clone());
    }
    let mut best = m.min_value.clone();
    for l in [&m.at_zero, &m.at_one] {
        if let Limit::Finite(x) = l {
            if best.as_ref().is_none_or(|b| x.cmp(b) == Ordering::Less) {
                best = Some(x.clone());
            }
        }
    }
    best
}

fn three_left(ctx: &Ctx) -> CheckResult {
    against_es(
        ctx,
        "err.three-left",
        |n| n - 3,
        Ordering::Greater,
        "with three sensors left, inf over α of E_R² exceeds E_S² = 3 for every skewed system",
    )
}

fn below_es(ctx: &Ctx) -> CheckResult {
    against_es(
        ctx,
        "err.below-es",
        |_| 0,
        Ordering::Less,
        "without failures, min over α of E_R² is below E_S² = 3 for every skewed system",
    )
}

/// For every skewed system, inf over α of E_R(n, m(n))² compared exactly
/// with E_S² = 3: the claim is that it is always on the `want` side.
fn against_es(
    ctx: &Ctx,
    id: &str,
    m_of: fn(usize) -> usize,
    want: Ordering,
    summary: &str,
) -> CheckResult {
    let three =
        crate::algebra::RealAlg::from_rational(&num_rational::BigRational::from_integer(3.into()));
    let mut rows = Vec::new();
    let mut ok = true;
    for &name in SKEWED_NAMES {
        let m = m_of(ctx.array(id, name)?.n());
        let b = ctx.by_failures(id, name, m)?;
        let inf = infimum(&b).ok_or_else(|| err(id, "no infimum"))?;
        let side = inf.cmp(&three) == want;
        ok &= side;
        rows.push(json!({"system": name, "m": m, "inf_er2": inf.to_string(), "inf_er2_f64": inf.to_f64(), "as_claimed": side}));
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        if ok {
            summary.to_string()
        } else {
            format!("not so: {}", serde_json::Value::Array(rows.clone()))
        },
        json!({"es2": "3", "systems": rows}),
    ))
}

fn fail_sets_differ(ctx: &Ctx) -> CheckResult {
    let id = "err.fail-sets-differ";
    let mut arrays = Vec::new();
    for &name in SKEWED_NAMES {
        arrays.push(ctx.array(id, name)?);
    }
    set_dependence(
        id,
        arrays.iter().map(|a| (a.name.as_str(), &a.h)),
        &|name, _, m| ctx.set_errors(id, name, m),
    )
}

/// The errors of the failure sets of size m of an array (name, H).
type SetsOf<'s> = dyn Fn(&str, &Matrix<AlphaPoly<Surd>>, usize) -> Result<Sets, CheckError> + 's;

/// The rule of `err.fail-sets-differ` over some arrays: for each array and
/// each m ≥ 1 with three sensors left, whether the E_T² of the C(n, m) sets
/// (as exact functions of α) are not all one function. `holds` when that is
/// so in every case, `fails` when in none, `conditional` naming the cases
/// where every set gives the same E_T. The sets come from `sets_of` (the run's
/// cache, [`Ctx::set_errors`], for the paper's systems).
fn set_dependence<'a>(
    id: &str,
    arrays: impl IntoIterator<Item = (&'a str, &'a Matrix<AlphaPoly<Surd>>)>,
    sets_of: &SetsOf<'_>,
) -> CheckResult {
    let mut rows = Vec::new();
    let mut equal_cases = Vec::new();
    for (name, h) in arrays {
        for m in 1..=h.rows().saturating_sub(3) {
            let sets = sets_of(name, h, m)?;
            let mut distinct: Vec<&crate::algebra::Alpha<Surd>> = Vec::new();
            for s in sets.iter() {
                if !distinct.contains(&&s.et2) {
                    distinct.push(&s.et2);
                }
            }
            if distinct.len() == 1 {
                equal_cases.push(json!({"system": name, "m": m, "et2": distinct[0].to_string()}));
            }
            rows.push(json!({"system": name, "m": m, "sets": sets.len(), "distinct_et2_functions": distinct.len()}));
        }
    }
    let verdict = Verdict::from_cases(rows.len() - equal_cases.len(), equal_cases.len());
    let exceptions = || {
        equal_cases
            .iter()
            .map(|c| format!("{} with m = {}", c["system"].as_str().unwrap_or(""), c["m"]))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let summary = match verdict {
        Verdict::Holds => {
            "for every system and m ≥ 1, E_T differs between failure sets of the same size"
                .to_string()
        }
        Verdict::Fails => format!(
            "in no case does E_T depend on which sensors failed: every failure set of the same size gives the same E_T ({})",
            exceptions()
        ),
        Verdict::Conditional => format!(
            "E_T depends on which sensors failed except in {}: there every failure set gives the same E_T",
            exceptions()
        ),
    };
    Ok(ClaimResult::new(
        id,
        verdict,
        Method::Exact,
        summary,
        json!({"cases": rows, "exceptions": equal_cases}),
    ))
}

fn select(ctx: &Ctx, s: &Selection) -> CheckResult {
    let id = format!("err.select.{}", s.system);
    let crit = ctx.by_failures(&id, s.system, s.criterion_m)?;
    let crit_min = minimizers(&crit);
    let mut rows = Vec::new();
    let mut ok = true;
    let mut failures = Vec::new();
    let n = ctx.array(&id, s.system)?.n();
    for &m in s.also_minimises {
        let b = ctx.by_failures(&id, s.system, m)?;
        let (good, mins) = match (&crit_min, minimizers(&b)) {
            (_, None) => (true, None),
            (None, Some(_)) => (false, None),
            (Some(c), Some(ms)) => (
                !c.is_empty() && c.iter().all(|u| contains(&ms, u)),
                Some(ms),
            ),
        };
        ok &= good;
        // the size of the finding: E_R at the criterion's angle against the true minimum
        let cost = match (
            good,
            crit_min.as_ref().and_then(|c| c.first()),
            &b.er2,
            &b.minimum,
        ) {
            (false, Some(u0), Some(f), Some(mm)) => cost_of(f, mm, u0).map_err(|e| err(&id, e))?,
            _ => None,
        };
        if !good {
            failures.push(format!(
                "E_R({},{}) is minimised at {}{}",
                n,
                m,
                mins.as_ref()
                    .map(|v| v
                        .iter()
                        .map(|u| format!("u = {u} (α = {:.4}°)", alpha_deg(u)))
                        .collect::<Vec<_>>()
                        .join(", "))
                    .unwrap_or_default(),
                cost.as_ref().map_or(String::new(), |c| format!(
                    "; at the criterion's α, E_R({n},{m}) = {:.6} against the optimum {:.6} (+{:.2} %, {:.4}° away)",
                    c.er_at.to_f64(),
                    c.er_min.to_f64(),
                    c.percent,
                    c.alpha_distance_deg
                ))
            ));
        }
        rows.push(json!({"m": m, "constant": mins.is_none(), "minimizers": mins.as_ref().map(|v| u_json(v)), "minimised_by_criterion": good,
            "cost": cost.as_ref().map(|c| json!({
                "er_at_criterion": c.er_at.to_string(), "er_at_criterion_f64": c.er_at.to_f64(),
                "er_min": c.er_min.to_string(), "er_min_f64": c.er_min.to_f64(),
                "penalty_percent": c.percent, "alpha_distance_deg": c.alpha_distance_deg,
            }))}));
    }
    let crit_text = crit_min
        .as_ref()
        .map(|v| {
            v.iter()
                .map(|u| format!("u = {u} (α = {:.4}°)", alpha_deg(u)))
                .collect::<Vec<_>>()
                .join(", ")
        })
        .unwrap_or_else(|| "every α (constant)".into());
    Ok(ClaimResult::new(
        &id,
        Verdict::from_bool(ok),
        Method::Exact,
        if ok {
            format!("the minimiser of E_R(·,{}) ({crit_text}) also minimises every E_R it is claimed to", s.criterion_m)
        } else {
            format!(
                "the minimiser of E_R(·,{}) ({crit_text}) does not minimise: {}",
                s.criterion_m,
                failures.join("; ")
            )
        },
        json!({"criterion_m": s.criterion_m, "criterion_minimizers": crit_min.as_ref().map(|v| u_json(v)), "others": rows}),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::analyses::accuracy::all_set_errors;
    use crate::array::systems::{from_rows, system};
    use std::rc::Rc;

    fn verdict_of(arrays: &[&crate::array::SensorArray]) -> Verdict {
        set_dependence(
            "t",
            arrays.iter().map(|a| (a.name.as_str(), &a.h)),
            &|_, h, m| Ok(Rc::new(all_set_errors(h, m).map_err(|e| err("t", e))?)),
        )
        .expect("decided")
        .verdict
    }

    /// The rule can give each of its three verdicts: a regular tetrahedron
    /// (every single failure leaves a congruent triple, so one E_T), 4S No1
    /// (E_T(d) differs from E_T(a)), and both together.
    #[test]
    fn fail_sets_differ_has_three_outcomes() {
        let tetra = from_rows(
            "tetra",
            &[
                ["1", "1", "1"],
                ["1", "-1", "-1"],
                ["-1", "1", "-1"],
                ["-1", "-1", "1"],
            ],
        )
        .expect("tetrahedron");
        let four = system("4S-1").expect("4S-1");
        assert_eq!(verdict_of(&[&tetra]), Verdict::Fails);
        assert_eq!(verdict_of(&[&four]), Verdict::Holds);
        assert_eq!(verdict_of(&[&four, &tetra]), Verdict::Conditional);
    }
}
