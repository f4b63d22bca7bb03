//! §3 and §5: Table 2 against the defining equations, unit axes, and the
//! left inverse M = (HᵀH)⁻¹Hᵀ.

use super::context::{err, Ctx};
use super::registry::Checker;
use super::verdict::{ClaimResult, Method, Verdict};
use crate::algebra::{AlphaPoly, Matrix, Ring, Surd};
use crate::analyses::accuracy::gram_parts;
use crate::array::failure_sets::{combinations, survivors};
use crate::array::systems::{
    given_axes, given_squared_length, table2_differences, GivenAxes, SKEWED_NAMES, SYSTEM_NAMES,
};
use crate::paper::systems::SKEWED;
use serde_json::json;

/// The checkers of this module.
pub fn checkers() -> Vec<(String, Checker)> {
    let mut out: Vec<(String, Checker)> = Vec::new();
    for &name in SKEWED_NAMES {
        let id = format!("geom.table2.{name}");
        let idc = id.clone();
        out.push((id, Box::new(move |ctx: &Ctx| table2(ctx, &idc, name))));
    }
    out.push(("geom.unit".into(), Box::new(unit)));
    out.push(("tm.left-inverse".into(), Box::new(left_inverse)));
    out
}

/// Table 2's column equals the array of the defining equations entry by
/// entry, and the pairwise dot products of eq (8) / (12) are equal.
fn table2(ctx: &Ctx, id: &str, name: &str) -> super::verdict::CheckResult {
    let diffs = table2_differences(name).map_err(|e| err(id, e))?;
    let arr = ctx.array(id, name)?;
    let def = SKEWED
        .iter()
        .find(|d| d.system == name)
        .ok_or_else(|| err(id, "no definition"))?;
    let mut dots = Vec::new();
    let mut dots_equal = true;
    if let Some(eq) = &def.equal_dots {
        let mut first: Option<AlphaPoly<Surd>> = None;
        for (a, b) in eq.pairs {
            let (i, j) = (
                arr.index(a).ok_or_else(|| err(id, "sensor"))?,
                arr.index(b).ok_or_else(|| err(id, "sensor"))?,
            );
            let d = arr.dot(i, j);
            dots.push(json!({"pair": format!("i_{a}·i_{b}"), "value": d.to_string()}));
            match &first {
                None => first = Some(d),
                Some(f) => dots_equal &= f == &d,
            }
        }
    }
    let ok = diffs.is_empty() && dots_equal;
    let summary = match (diffs.is_empty(), def.equal_dots.is_some(), dots_equal) {
        (true, false, _) => format!("all {}×3 entries of Table 2 equal the array of the defining equations", arr.n()),
        (true, true, true) => format!(
            "all {}×3 entries of Table 2 equal the array of the defining equations, and the dot products of eq ({}) are equal",
            arr.n(),
            def.equal_dots.map_or(0, |e| e.equation)
        ),
        (false, _, _) => format!("{} entries of Table 2 differ from the defining equations", diffs.len()),
        (true, true, false) => "the dot products the paper says are equal are not".into(),
    };
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(ok),
        Method::Exact,
        summary,
        json!({
            "H": (0..arr.n()).map(|i| json!({"sensor": arr.sensors[i], "axis": arr.h.row(i).iter().map(|x| x.to_string()).collect::<Vec<_>>()})).collect::<Vec<_>>(),
            "differences": diffs.iter().map(|(i, j, p, d)| json!({"row": i + 1, "column": j + 1, "printed": p, "derived": d})).collect::<Vec<_>>(),
            "equal_dots": dots,
        }),
    ))
}

/// hᵢ·hᵢ = 1 identically in α for every sensor of every system, decided on
/// the components the paper states: where eqs (1)–(22) give all three,
/// Σ h_ik² = 1; where they leave components out, the stated ones must
/// already have Σ h_ik² = 1, which is what forces the others to 0 (the build
/// of [`crate::array::systems::system`] relies on it). The evidence lists,
/// per axis, which components were stated and which were solved.
fn unit(_ctx: &Ctx) -> super::verdict::CheckResult {
    let id = "geom.unit";
    let mut systems = Vec::new();
    for &name in SYSTEM_NAMES {
        systems.push((name, given_axes(name).map_err(|e| err(id, e))?));
    }
    unit_rule(id, &systems)
}

/// The rule of `geom.unit` on stated components (see [`unit`]).
fn unit_rule(id: &str, systems: &[(&str, GivenAxes)]) -> super::verdict::CheckResult {
    let mut bad = Vec::new();
    let mut axes = Vec::new();
    let (mut count, mut solved_count) = (0, 0);
    for (name, given) in systems {
        for (i, row) in given.rows.iter().enumerate() {
            count += 1;
            let stated: Vec<usize> = (0..3)
                .filter(|&k| row[k].is_some())
                .map(|k| k + 1)
                .collect();
            let solved: Vec<usize> = (0..3)
                .filter(|&k| row[k].is_none())
                .map(|k| k + 1)
                .collect();
            solved_count += solved.len();
            let l = given_squared_length(row);
            if !l.is_one() {
                bad.push(json!({"system": name, "sensor": given.sensors[i], "stated": stated, "stated_squared_length": l.to_string()}));
            }
            if !solved.is_empty() {
                axes.push(json!({"system": name, "sensor": given.sensors[i], "stated": stated, "solved_to_zero": solved}));
            }
        }
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(bad.is_empty()),
        Method::Exact,
        if bad.is_empty() {
            format!(
                "all {count} axes of the ten systems have unit length identically in α: the components the paper states have Σ h² = 1 (s² + c² = 1), so the {solved_count} components it leaves out are 0"
            )
        } else {
            format!(
                "{} axes: the components the paper states do not have squared length 1",
                bad.len()
            )
        },
        json!({"axes_checked": count, "not_unit": bad, "components_solved": axes}),
    ))
}

/// adj(G)·G = det(G)·I for G = H_SᵀH_S of every failure set that spans,
/// which is M_S·H_S = I with M_S = adj(G)·H_Sᵀ/det G (eqs 30–36).
fn left_inverse(ctx: &Ctx) -> super::verdict::CheckResult {
    let id = "tm.left-inverse";
    let mut checked = 0;
    let mut bad = Vec::new();
    for &name in SYSTEM_NAMES {
        let arr = ctx.array(id, name)?;
        let n = arr.n();
        for m in 0..=n - 3 {
            for failed in combinations(n, m) {
                let keep = survivors(n, &failed);
                let (det, adj) = gram_parts(&arr.h, &keep);
                if det.is_zero() {
                    continue;
                }
                let g = arr.h.select_rows(&keep).gram();
                let lhs = adj * &g;
                let rhs = Matrix::identity(3).map(|x: &AlphaPoly<Surd>| x.clone() * &det);
                checked += 1;
                if lhs != rhs {
                    bad.push(json!({"system": name, "failed": failed}));
                }
            }
        }
    }
    Ok(ClaimResult::new(
        id,
        Verdict::from_bool(bad.is_empty()),
        Method::Exact,
        format!(
            "M·H = I identically for all {checked} spanning failure sets of the ten systems (certificate adj(G)·G = det(G)·I)"
        ),
        json!({"sets_checked": checked, "failures": bad}),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::Alpha;
    use crate::array::sensor_array::to_alpha_poly;

    /// A stated axis (s, s, c) has squared length 1 + u, not 1: the rule
    /// says `fails`, where the build would have had nothing to solve.
    #[test]
    fn unit_can_fail_on_stated_components() {
        let s = to_alpha_poly(&Alpha::s()).expect("s");
        let c = to_alpha_poly(&Alpha::c()).expect("c");
        let good = GivenAxes {
            sensors: vec!["a".into()],
            rows: vec![vec![Some(s.clone()), None, Some(c.clone())]],
            tower: crate::algebra::Tower::new(),
        };
        let bad = GivenAxes {
            sensors: vec!["a".into()],
            rows: vec![vec![Some(s.clone()), Some(s), Some(c)]],
            tower: crate::algebra::Tower::new(),
        };
        let r = unit_rule("t", &[("good", good)]).expect("decided");
        assert_eq!(r.verdict, Verdict::Holds);
        assert_eq!(r.evidence["components_solved"][0]["solved_to_zero"][0], 2);
        let r = unit_rule("t", &[("bad", bad)]).expect("decided");
        assert_eq!(r.verdict, Verdict::Fails);
    }
}
