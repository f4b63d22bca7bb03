//! §4: the reliability polynomials, summed over the working failure sets.

use super::latex::{poly_in, set_name};
use super::{m, Doc, Run};
use crate::analyses::reliability::report;
use crate::array::systems::SYSTEM_NAMES;
use crate::claims::ledger::CLAIMS;
use crate::error::Result;
use serde_json::json;

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "§4 Reliability",
        "Each sensor works with probability $R$, independently. An array works while the sensors left span three axes ($\\det G \\ne 0$, see [§3](s3-geometry.md)), so its reliability is $P(R) = \\sum_{F\\ \\mathrm{tolerated}} R^{n-|F|}(1-R)^{|F|}$. The `reliability` certificate lists the tolerated failure sets; the paper's block models (eqs 25–27) are the second route.",
    );
    for name in SYSTEM_NAMES {
        let arr = run.array(name)?;
        let r = report(name)?;
        let n = arr.n();
        d.h(2, &format!("System {name}"));
        let working: Vec<&crate::analyses::reliability::SetRank> =
            r.geometric.sets.iter().filter(|s| s.spans).collect();
        let mut by_size = vec![0usize; n + 1];
        for s in &working {
            by_size[s.failed.len()] += 1;
        }
        let counts: Vec<String> = by_size
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0)
            .map(|(k, c)| format!("{c} with {k} failed"))
            .collect();
        d.p(&format!(
            "Tolerated failure sets: {} ({}).",
            working.len(),
            counts.join(", ")
        ));
        let terms: Vec<String> = by_size
            .iter()
            .enumerate()
            .filter(|(_, c)| **c > 0)
            .map(|(k, c)| format!("{c}\\,R^{{{}}}(1-R)^{{{k}}}", n - k))
            .collect();
        d.math(&format!(
            "P_{{\\mathrm{{geometry}}}}(R) = {} = {}",
            terms.join(" + "),
            poly_in(&r.geometric.polynomial, "R")
        ));
        d.cert(&json!({
            "kind": "reliability", "id": format!("reliability:{name}"), "rests_on": [super::cert::axes_id(name)],
            "system": name, "n": n, "var": "R",
            "working": working.iter().map(|s| s.failed.iter().map(|&i| arr.sensors[i].as_str()).collect::<Vec<_>>()).collect::<Vec<_>>(),
            "polynomial": r.geometric.polynomial.fmt_var("R"),
        }));
        if let Some(b) = &r.block {
            d.p(&format!(
                "Block model `{}`: {}{}.",
                b.model,
                m(&format!("P(R) = {}", poly_in(&b.polynomial, "R"))),
                if r.routes_agree {
                    ", the same polynomial"
                } else {
                    ", which differs from the geometry"
                }
            ));
        }
        if let Some(p) = &r.paper {
            d.p(&format!(
                "Table 1 prints {} = `{}` = {}.",
                p.name,
                p.printed,
                m(&poly_in(&p.polynomial, "R"))
            ));
        }
        for e in &r.geometric.exceptions {
            d.p(&format!(
                "At $u = {}$ ({:.4}°) the kept sets {} lose rank, and there $P(R) = {}$.",
                super::latex::real_alg(&e.u),
                e.alpha_deg,
                e.singular
                    .iter()
                    .map(|k| set_name(&arr.sensors, k))
                    .collect::<Vec<_>>()
                    .join(", "),
                poly_in(&e.polynomial, "R")
            ));
        }
    }
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("rel.")) {
        d.claim(run, c.id, "From the polynomials above.")?;
    }
    Ok(d.finish())
}
