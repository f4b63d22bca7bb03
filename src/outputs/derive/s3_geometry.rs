//! §3: the arrays from their defining equations, Table 2, unit length, and
//! the failure sets each array survives.

use super::cert;
use super::latex::{matrix, real_alg, set_name, Tex};
use super::{m, Doc, Run};
use crate::algebra::alpha_zeros::quadrant_zeros;
use crate::algebra::Ring;
use crate::array::failure_sets::{combinations, survivors};
use crate::array::systems::{table2_differences, SKEWED_NAMES, SYSTEM_NAMES};
use crate::claims::ledger::CLAIMS;
use crate::error::{Error, Result};
use crate::paper::systems::FailureTolerance;
use serde_json::{json, Value};

/// The systems whose tolerated failures §3 describes in words (§3.2.1,
/// §3.3.1, §3.4.1, §3.4.2), as the block models of Fig. 12 transcribe them.
pub const DESCRIBED: [&str; 5] = ["3S", "O4", "O5", "O6-1", "O6-2"];

/// `rank:SYS`: every failure set that leaves at least three sensors, its
/// det G and the angles 0 < u < 1 where det G vanishes (none when det G ≡ 0).
fn rank(name: &str) -> Result<Value> {
    let r = crate::analyses::reliability::report(name)?;
    let sets: Vec<Value> = r
        .geometric
        .sets
        .iter()
        .filter(|s| s.kept.len() >= 3)
        .map(|s| {
            json!({"failed": s.failed.iter().map(|&i| r.sensors[i].as_str()).collect::<Vec<_>>(),
                   "det": s.gram_det.fmt_u(),
                   "zeros": s.singular_u.iter().map(|u| u.to_string()).collect::<Vec<_>>()})
        })
        .collect();
    Ok(
        json!({"kind": "rank", "id": format!("rank:{name}"), "rests_on": [cert::axes_id(name)],
              "system": name, "sets": sets}),
    )
}

/// `axes:SYS`: what §3 states of a system's axes (the root of its chain):
/// per sensor and body axis the printed expression with its source, or null
/// where the equations are silent; for 5S the constants of β = 72° (eq 19)
/// and for 4S No3 and 5S the equal dot products of eqs (8) and (12).
fn stated_root(name: &str) -> Result<Value> {
    use crate::paper::systems::{self as paper, BETA_72};
    let info =
        paper::system(name).ok_or_else(|| Error::Inconsistency(format!("no system {name}")))?;
    let n = info.sensors.len();
    let idx = |s: &str| info.sensors.iter().position(|x| *x == s);
    let mut stated = vec![vec![Value::Null; 3]; n];
    let components = paper::stated_components(name)
        .ok_or_else(|| Error::Inconsistency(format!("no axes of {name}")))?;
    for x in components {
        let i = idx(x.sensor)
            .ok_or_else(|| Error::Inconsistency(format!("{name} has no sensor {}", x.sensor)))?;
        let source = match x.source {
            paper::Source::Equation(k) => format!("eq ({k})"),
            paper::Source::Prose => format!("prose, {}", info.section),
            paper::Source::Figure => format!("Fig. {}, {}", info.figure, info.section),
        };
        stated[i][x.axis] = json!({"expr": x.expr, "source": source});
    }
    let mut extra = json!({});
    if let Some(e) = paper::SKEWED
        .iter()
        .find(|d| d.system == name)
        .and_then(|d| d.equal_dots)
    {
        let pairs: Vec<[&str; 2]> = e.pairs.iter().map(|(a, b)| [*a, *b]).collect();
        extra["equal_dots"] = json!({"equation": e.equation, "pairs": pairs});
    }
    if name == "5S" {
        extra["angle"] = json!({"symbol": "β", "degrees": BETA_72.degrees, "source": "eq (19)"});
        extra["constants"] = json!([
            {"name": "cb", "means": "cos β", "value": BETA_72.cb},
            {"name": "sb", "means": "sin β", "value": BETA_72.sb},
            {"name": "ch", "means": "cos(β/2)", "value": BETA_72.ch},
            {"name": "sh", "means": "sin(β/2)", "value": BETA_72.sh},
        ]);
    }
    let sensors: Vec<String> = info.sensors.iter().map(|s| s.to_string()).collect();
    Ok(cert::axes_stated(name, &sensors, json!(stated), extra))
}

/// Which components of each row §3 states (the others unit length solves).
fn given_components(name: &str) -> Result<Vec<[bool; 3]>> {
    let g = crate::array::systems::given_axes(name)?;
    Ok(g.rows
        .iter()
        .map(|r| [r[0].is_some(), r[1].is_some(), r[2].is_some()])
        .collect())
}

/// The number of failures a skewed system is said to survive (§3).
fn tolerated_count(name: &str) -> Result<usize> {
    match crate::paper::systems::system(name).map(|s| s.tolerance) {
        Some(FailureTolerance::AnyUpTo(m)) => Ok(m),
        _ => Err(Error::Inconsistency(format!(
            "{name} is not a skewed system"
        ))),
    }
}

/// `printed`: the failure sets §3 describes as tolerated by an orthogonal
/// system, every set its block model (Fig. 12) survives.
pub fn described(name: &str) -> Result<Value> {
    let arr = crate::array::systems::system(name)?;
    let model = crate::analyses::blocks::paper_model(name)
        .ok_or_else(|| Error::Inconsistency(format!("no block model for {name}")))?;
    let n = arr.n();
    let mut tolerated = Vec::new();
    for k in 0..=n {
        for failed in combinations(n, k) {
            let names: Vec<&str> = failed.iter().map(|&i| arr.sensors[i].as_str()).collect();
            if model.works(&names) {
                tolerated.push(names.iter().map(|x| x.to_string()).collect::<Vec<_>>());
            }
        }
    }
    Ok(cert::printed_fields(
        &format!("described.{name}"),
        &format!("§3: the failures {name} tolerates as described ({model})"),
        json!({"of": name, "tolerated": tolerated}),
    ))
}

/// `printed`: Table 2's column of a system as printed, its β = 72° note
/// substituted, and the pairs whose dot products eq (8) or (12) says are equal.
fn table2_printed(name: &str) -> Result<Value> {
    let col = crate::paper::table2::column(name)
        .ok_or_else(|| Error::Inconsistency(format!("Table 2 has no column for {name}")))?;
    let beta = crate::paper::systems::BETA_72;
    let subst = |t: &str| -> String {
        let mut out = String::new();
        let mut word = String::new();
        for ch in t.chars().chain(std::iter::once(' ')) {
            if ch.is_ascii_alphanumeric() || ch == '_' {
                word.push(ch);
                continue;
            }
            out.push_str(&match word.as_str() {
                "cb" => format!("({})", beta.cb),
                "sb" => format!("({})", beta.sb),
                "ch" => format!("({})", beta.ch),
                "sh" => format!("({})", beta.sh),
                w => w.to_string(),
            });
            word.clear();
            out.push(ch);
        }
        out.pop();
        out
    };
    let rows: Vec<Vec<String>> = col
        .rows
        .iter()
        .map(|r| r.iter().map(|x| subst(x)).collect())
        .collect();
    let def = crate::paper::systems::SKEWED
        .iter()
        .find(|d| d.system == name)
        .ok_or_else(|| Error::Inconsistency(format!("no definition of {name}")))?;
    let pairs: Vec<[&str; 2]> = def
        .equal_dots
        .map(|e| e.pairs.iter().map(|(a, b)| [*a, *b]).collect())
        .unwrap_or_default();
    Ok(cert::printed_fields(
        &format!("table2.{name}"),
        &format!("Table 2, column {}", col.heading),
        json!({"of": name, "rows": rows, "equal_dots": pairs}),
    ))
}

fn tolerance_table(d: &mut Doc, run: &Run, name: &str, max_m: usize) -> Result<()> {
    let arr = run.array(name)?;
    let n = arr.n();
    let mut rows = Vec::new();
    for k in 0..=max_m {
        for failed in combinations(n, k) {
            let det = arr.h.select_rows(&survivors(n, &failed)).gram().det();
            let zeros = if det.is_zero() {
                "identically zero".to_string()
            } else if arr.is_parametric() {
                let z = quadrant_zeros(&det)?;
                if z.is_empty() {
                    "none".into()
                } else {
                    z.iter()
                        .map(|u| m(&format!("u = {}", real_alg(u))))
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            } else {
                "none".into()
            };
            rows.push(vec![set_name(&arr.sensors, &failed), m(&det.tex()), zeros]);
        }
    }
    d.p(&format!(
        "The sensors left after a failure set determine the three body axes exactly when $\\det G \\ne 0$, $G = H_S^\\mathsf{{T}} H_S$. Every failure set of at most {max_m} sensors of {name}, with the zeros of $\\det G$ for $0 < u < 1$ (exact roots of its $\\alpha$-ring norm where the determinant itself vanishes):"
    ));
    d.table(
        &["failed", "$\\det G$", "zeros in $0° < \\alpha < 90°$"],
        &rows,
    );
    Ok(())
}

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "§3 Geometry of the arrays",
        "Each skewed array is built from the dot products of its defining equations (eqs 1–22), each missing component fixed by unit length; the orthogonal arrays are the body axes. Entries are polynomials in $s = \\sin\\alpha$, $c = \\cos\\alpha$ (5S also uses the constants of $\\beta = 72°$). Each array is followed by its `axes` certificate (the root of every chain of certificates about it: what the paper states, per sensor and body axis the printed expression and its equation, or nothing where the equations are silent, from which the checker builds $H$ itself), a `unit` certificate (every row has squared length 1; which components were given and which solved by unit length) and a `rank` certificate (every failure set that keeps three sensors, its $\\det G$ and the angles $0 < u < 1$ where it vanishes).",
    );
    d.h(2, "The ten arrays");
    for name in SYSTEM_NAMES {
        let arr = run.array(name)?;
        d.h(3, &format!("Array {name}"));
        let lens = arr.squared_lengths();
        d.math(&format!(
            "H_{{\\mathrm{{{name}}}}} = {}, \\qquad |h_i|^2 = {}",
            matrix(&arr.h),
            lens.iter().map(|x| x.tex()).collect::<Vec<_>>().join(", ")
        ));
        d.cert(&stated_root(name)?);
        d.cert(&cert::unit(name, &arr.sensors, &given_components(name)?));
        d.cert(&rank(name)?);
    }
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("geom.")) {
        d.claim_head(c.id)?;
        if let Some(name) = c.id.strip_prefix("geom.table2.") {
            let diffs = table2_differences(name)?;
            if diffs.is_empty() {
                d.p(&format!("Every entry of Table 2's {name} column, read in the expression syntax, equals the entry of [Array {name}](#array-{}) derived above.", name.to_lowercase()));
            } else {
                let rows: Vec<Vec<String>> = diffs
                    .iter()
                    .map(|(i, j, p, q)| {
                        vec![
                            format!("{}", i + 1),
                            format!("{}", j + 1),
                            format!("`{p}`"),
                            format!("`{q}`"),
                        ]
                    })
                    .collect();
                d.p("Entries where Table 2 differs from the derived array:");
                d.table(&["row", "column", "printed", "derived"], &rows);
            }
            d.cert(&table2_printed(name)?);
            d.cert(&cert::verdict(
                c.id,
                "table2",
                run.result(c.id)?.verdict.as_str(),
                &[cert::axes_id(name), format!("paper:table2.{name}")],
            ));
        } else if c.id == "geom.unit" {
            d.p("The squared lengths are listed beside each array above and checked by its `unit` certificate.");
            let mut on: Vec<String> = SYSTEM_NAMES.iter().map(|s| format!("unit:{s}")).collect();
            d.cert(&cert::printed_fields(
                "systems",
                "§3: the ten arrays",
                json!({"systems": SYSTEM_NAMES}),
            ));
            on.push("paper:systems".into());
            d.cert(&cert::verdict(
                c.id,
                "all-unit",
                run.result(c.id)?.verdict.as_str(),
                &on,
            ));
        } else if let Some(name) = c.id.strip_prefix("geom.tolerance.") {
            if SKEWED_NAMES.contains(&name) {
                let arr = run.array(name)?;
                tolerance_table(&mut d, run, name, arr.n() - 3)?;
                let m = tolerated_count(name)?;
                d.cert(&cert::printed_fields(
                    &format!("tolerance.{name}"),
                    &format!("§3: {name} survives any {m} failures"),
                    json!({"of": name, "m": m}),
                ));
                d.cert(&cert::verdict(
                    c.id,
                    "tolerance",
                    run.result(c.id)?.verdict.as_str(),
                    &[format!("rank:{name}"), format!("paper:tolerance.{name}")],
                ));
            } else {
                for o in ["O4", "O5", "O6-1", "O6-2"] {
                    let arr = run.array(o)?;
                    tolerance_table(&mut d, run, o, arr.n() - 3)?;
                }
                let mut on = Vec::new();
                for o in DESCRIBED {
                    d.cert(&described(o)?);
                    on.push(format!("rank:{o}"));
                    on.push(format!("paper:described.{o}"));
                }
                d.cert(&cert::verdict(
                    c.id,
                    "described",
                    run.result(c.id)?.verdict.as_str(),
                    &on,
                ));
            }
        }
        d.verdict(run.result(c.id)?);
    }
    Ok(d.finish())
}
