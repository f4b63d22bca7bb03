//! §7: the improvements over E_S at the optimum, and the optimal angle per m.

use super::latex::real_alg;
use super::{Doc, Run};
use crate::analyses::minimize::alpha_deg;
use crate::array::systems::SKEWED_NAMES;
use crate::claims::ledger::CLAIMS;
use crate::error::Result;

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
                        .map(|u| format!("$u = {}$ ({:.4}°)", real_alg(u), alpha_deg(u)))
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
        d.claim(run, c.id, "From the table above.")?;
    }
    Ok(d.finish())
}
