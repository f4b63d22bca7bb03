//! §4: the reliability polynomials, summed over the working failure sets.

use super::cert;
use super::latex::{poly_in, set_name};
use super::s3_geometry::DESCRIBED;
use super::{m, Doc, Run};
use crate::analyses::reliability::report;
use crate::array::failure_sets::binomial;
use crate::array::systems::SYSTEM_NAMES;
use crate::claims::ledger::CLAIMS;
use crate::error::Result;
use crate::paper::formulas::{TABLE1, TABLE1_COMPARISONS};
use serde_json::{json, Value};

/// The facts a claim about systems rests on: `rank:SYS`, and the described
/// tolerated sets of the orthogonal systems.
fn system_facts(systems: &[&str]) -> Vec<String> {
    let mut on = Vec::new();
    for s in systems {
        on.push(format!("rank:{s}"));
        if DESCRIBED.contains(s) {
            on.push(format!("paper:described.{s}"));
        }
    }
    on
}

/// Eq (27) written out for n sensors of which any m may fail:
/// R^n + C(n, n−1)·R^(n−1)·(1 − R) + … + C(n, n−m)·R^(n−m)·(1 − R)^m.
fn eq27_text(n: usize, m: usize) -> String {
    (0..=m)
        .map(|j| format!("{}*R^{}*(1-R)^{j}", binomial(n, n - j), n - j))
        .collect::<Vec<_>>()
        .join(" + ")
}

/// A claim's printed root, its rule and the other facts its verdict rests on.
fn claim_root(id: &str) -> Result<(Value, &'static str, Vec<String>)> {
    if id == "rel.eq27" {
        let cases: Vec<Value> = (1..=8usize)
            .flat_map(|n| (0..n).map(move |m| json!({"n": n.to_string(), "m": m.to_string(), "expr": eq27_text(n, m)})))
            .collect();
        let root = cert::printed_fields(
            "eq27",
            "eq (27), for 1 ≤ n ≤ 8, 0 ≤ m < n",
            json!({"cases": cases}),
        );
        return Ok((root, "eq27", Vec::new()));
    }
    if let Some(name) = id.strip_prefix("rel.table1.") {
        if let Some(e) = TABLE1.iter().find(|e| e.name == name) {
            let root = cert::printed_fields(
                &format!("table1.{name}"),
                &format!("Table 1, {name} ({})", e.printed_model),
                json!({"expr": e.polynomial, "systems": e.systems}),
            );
            return Ok((root, "reliability-equals", system_facts(e.systems)));
        }
        let pairs: Vec<[&str; 2]> = TABLE1_COMPARISONS
            .iter()
            .map(|c| [c.greater, c.lesser])
            .collect();
        let root = cert::printed_fields(
            "table1.cmp",
            "Table 1, the comparisons",
            json!({"pairs": pairs}),
        );
        let on = TABLE1
            .iter()
            .map(|e| format!("paper:table1.{}", e.name))
            .collect();
        return Ok((root, "printed-ge", on));
    }
    let (key, what, pairs, strict): (&str, &str, &[[&str; 2]], bool) = match id {
        "rel.abstract" => ("abstract.rel", "Abstract, §4.3: each skewed array more reliable than the orthogonal one of as many sensors (0 < R < 1)",
            &[["4S-1", "O4"], ["4S-2", "O4"], ["4S-3", "O4"], ["5S", "O5"], ["6S", "O6-1"], ["6S", "O6-2"]], true),
        "rel.fig13" => ("fig13", "Fig. 13: 6S ≥ 5S ≥ 4S ≥ 3S at every t > 0 (R = e^(−t/t0), 0 < R < 1)",
            &[["6S", "5S"], ["5S", "4S-1"], ["5S", "4S-2"], ["5S", "4S-3"], ["4S-1", "3S"], ["4S-2", "3S"], ["4S-3", "3S"]], false),
        _ => return Err(crate::error::Error::Inconsistency(format!("no certificate for {id}"))),
    };
    let mut systems: Vec<&str> = pairs.iter().flatten().copied().collect();
    systems.sort();
    systems.dedup();
    let root = cert::printed_fields(key, what, json!({"pairs": pairs, "strict": strict}));
    Ok((root, "dominates", system_facts(&systems)))
}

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
        d.claim_head(c.id)?;
        d.p("From the polynomials above.");
        let (root, rule, mut on) = claim_root(c.id)?;
        on.insert(0, root["id"].as_str().unwrap_or("").to_string());
        d.cert(&root);
        d.cert(&cert::verdict(
            c.id,
            rule,
            run.result(c.id)?.verdict.as_str(),
            &on,
        ));
        d.verdict(run.result(c.id)?);
    }
    Ok(d.finish())
}
