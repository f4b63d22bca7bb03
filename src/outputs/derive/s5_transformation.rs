//! §5: G = HᵀH, its determinant and adjugate, so M = adj(G)Hᵀ/det G.

use super::cert;
use super::latex::{matrix, set_name, Tex};
use super::{Doc, Run};
use crate::algebra::Ring;
use crate::array::failure_sets::{binomial, combinations};
use crate::array::systems::SYSTEM_NAMES;
use crate::error::Result;
use crate::paper::formulas::EQ37_COUNTS;

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "§5 Transformation matrices",
        "The least-squares transformation is $M = (H^\\mathsf{T}H)^{-1}H^\\mathsf{T} = \\operatorname{adj}(G)\\,H^\\mathsf{T}/\\det G$ with $G = H^\\mathsf{T}H$ (eqs 28–36), so $MH = I$ exactly when $\\operatorname{adj}(G)\\,G = \\det(G)\\, I$ and $\\det G \\ne 0$. For each array the full $G$, $\\det G$ and $\\operatorname{adj} G$ follow, with a `gram` certificate ($H^\\mathsf{T}H = G$, $G\\operatorname{adj}G = \\operatorname{adj}G\\,G = \\det G\\,I$); the certificates of every tolerated failure set are collapsed below each array.",
    );
    let mut total = 0;
    let mut on: Vec<String> = SYSTEM_NAMES.iter().map(|s| format!("rank:{s}")).collect();
    for name in SYSTEM_NAMES {
        let arr = run.array(name)?;
        let n = arr.n();
        d.h(2, &format!("Array {name}"));
        let (c, g, adj, det) = cert::gram(name, &arr.sensors, &[], &arr.h);
        d.math(&format!("G = {}", matrix(&g)));
        d.math(&format!(
            "\\det G = {}, \\qquad \\operatorname{{adj}} G = {}",
            det.tex(),
            matrix(&adj)
        ));
        on.push(c["id"].as_str().unwrap_or("").to_string());
        d.cert(&c);
        total += 1;
        let mut body = String::new();
        let mut count = 0;
        for k in 1..=n - 3 {
            for failed in combinations(n, k) {
                let (c, _, _, det) = cert::gram(name, &arr.sensors, &failed, &arr.h);
                if det.is_zero() {
                    continue;
                }
                body.push_str(&format!(
                    "Failed {}: $\\det G = {}$\n\n",
                    set_name(&arr.sensors, &failed),
                    det.tex()
                ));
                on.push(c["id"].as_str().unwrap_or("").to_string());
                body.push_str(&cert::block(&c));
                count += 1;
            }
        }
        total += count;
        if count > 0 {
            d.details(&format!("{count} failure sets of {name} that span"), &body);
        }
    }
    d.h(2, "The claims");
    d.claim_head("tm.left-inverse")?;
    d.p(&format!("{total} `gram` certificates above, one per spanning failure set of the ten arrays (the full array included)."));
    d.cert(&cert::verdict(
        "tm.left-inverse",
        "left-inverse",
        run.result("tm.left-inverse")?.verdict.as_str(),
        &on,
    ));
    d.verdict(run.result("tm.left-inverse")?);
    let rows: Vec<Vec<String>> = EQ37_COUNTS
        .iter()
        .map(|c| {
            vec![
                c.family.to_string(),
                c.n.to_string(),
                c.m.to_string(),
                c.count.to_string(),
                binomial(c.n, c.m).to_string(),
                combinations(c.n, c.m).count().to_string(),
            ]
        })
        .collect();
    let mut t = Doc::default();
    t.table(
        &[
            "family",
            "n",
            "m",
            "paper",
            "$\\binom{n}{m}$",
            "sets enumerated",
        ],
        &rows,
    );
    d.claim_head("tm.eq37")?;
    d.p(&t.finish());
    // per n, the stated counts for m = 1, 2, … in order
    let mut by_n: Vec<(usize, Vec<String>)> = Vec::new();
    for c in EQ37_COUNTS {
        match by_n.last_mut() {
            Some((n, sets)) if *n == c.n => sets.push(c.count.to_string()),
            _ => by_n.push((c.n, vec![c.count.to_string()])),
        }
    }
    let counts: Vec<serde_json::Value> = by_n
        .iter()
        .map(|(n, sets)| serde_json::json!({"n": n.to_string(), "sets": sets}))
        .collect();
    d.cert(&cert::printed_fields(
        "eq37",
        "§5: the numbers of failure sets, C(n, m) by eq (37)",
        serde_json::json!({"counts": counts}),
    ));
    d.cert(&cert::verdict(
        "tm.eq37",
        "counts",
        run.result("tm.eq37")?.verdict.as_str(),
        &["paper:eq37".to_string()],
    ));
    d.verdict(run.result("tm.eq37")?);
    Ok(d.finish())
}
