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
    d.claim(run, "tm.left-inverse", &format!("{total} `gram` certificates above, one per spanning failure set of the ten arrays (the full array included)."))?;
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
    d.claim(run, "tm.eq37", &t.finish())?;
    Ok(d.finish())
}
