//! §7: the improvements over E_S at the optimum, and the optimal angle per m.

use super::cert;
use super::latex::real_alg;
use super::s6_error_analysis::{er_facts, skewed_cases, table3_m, verdict_block};
use super::{Doc, Run};
use crate::array::systems::SKEWED_NAMES;
use crate::claims::ledger::CLAIMS;
use crate::error::{Error, Result};
use crate::paper::formulas::{IMPROVEMENTS, TABLE3};
use serde_json::json;

/// The roots and the verdict certificate of a §7 claim: comparisons of the
/// certified E_R values of §6 (rules `improvement`, `alpha-independent`,
/// `axes-differ` of the checker).
fn claim_certs(run: &Run, id: &str) -> Result<String> {
    if let Some(imp) = IMPROVEMENTS
        .iter()
        .find(|i| id == format!("concl.improvement.{}S", i.sensors))
    {
        let n = imp.sensors;
        let p = cert::printed(
            &format!("improvement.{n}S"),
            "1 − E_R/E_S in per cent (§7, abstract)",
            imp.percent,
            &format!("{n}S"),
        );
        let (mut cases, mut rests) = (Vec::new(), vec![cert::mid("er2", "3S", 0)]);
        for &sys in SKEWED_NAMES {
            if run.array(sys)?.n() == n {
                cases.push(format!("{sys}:0"));
                rests.extend(er_facts(run, sys, 0)?);
            }
        }
        rests.push(p["id"].as_str().unwrap_or_default().to_string());
        let fields = json!({"reference": "3S:0", "sensors": n, "cases": cases});
        return Ok(format!(
            "{}{}",
            cert::block(&p),
            verdict_block(run, id, "improvement", &rests, fields)?
        ));
    }
    match id {
        "concl.alpha-independent" => {
            let (cases, rests) = skewed_cases(run, |n| (0..=n - 3).collect())?;
            verdict_block(
                run,
                id,
                "alpha-independent",
                &rests,
                json!({"cases": cases}),
            )
        }
        "concl.axes-differ" => {
            let mut out = String::new();
            let mut rests = Vec::new();
            for t in TABLE3 {
                let mm = table3_m(t)?;
                let p = cert::printed(
                    &format!("axes-differ.{}", t.system),
                    "sin²α (Table 3), the optimum",
                    t.u,
                    &format!("{}:{mm}", t.system),
                );
                out.push_str(&cert::block(&p));
                rests.push(cert::axes_id(t.system));
                rests.push(cert::mid("minimum", t.system, mm));
                rests.push(p["id"].as_str().unwrap_or_default().to_string());
            }
            out.push_str(&verdict_block(run, id, "axes-differ", &rests, json!({}))?);
            Ok(out)
        }
        _ => Err(Error::Inconsistency(format!("{id}: no certificate"))),
    }
}

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "§7 Conclusions and abstract",
        "The minima and minimisers of $E_R(n,m)$ derived in [§6](s6-error-analysis.md), gathered per system; $E_S = \\sqrt{3}$.",
    );
    let mut rows = Vec::new();
    for name in SKEWED_NAMES {
        let rep = run.accuracy(name)?;
        for b in &rep.by_failures {
            let (arg, kind) = match &b.minimum {
                Some(mm) if mm.constant.is_some() => ("every $\\alpha$".to_string(), "constant"),
                Some(mm) => (
                    mm.minimizers
                        .iter()
                        .map(|u| {
                            format!(
                                "$u = {}$ ({}°)",
                                real_alg(u),
                                crate::outputs::accuracy::alpha_text(u)
                            )
                        })
                        .collect::<Vec<_>>()
                        .join(", "),
                    "minimum",
                ),
                None => (String::new(), ""),
            };
            let er = b
                .min_er
                .as_ref()
                .map(|v| format!("${}$", real_alg(v)))
                .unwrap_or_default();
            let imp = b
                .min_er
                .as_ref()
                .map(|v| format!("{:.1} %", 100.0 * (1.0 - v.to_f64() / 3f64.sqrt())))
                .unwrap_or_default();
            rows.push(vec![
                name.to_string(),
                b.m.to_string(),
                kind.to_string(),
                arg,
                er,
                imp,
            ]);
        }
    }
    d.table(
        &["system", "m", "", "minimiser", "min $E_R$", "$1 - E_R/E_S$"],
        &rows,
    );
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("concl.")) {
        let body = format!("From the table above.\n\n{}", claim_certs(run, c.id)?);
        d.claim(run, c.id, &body)?;
    }
    Ok(d.finish())
}
