//! `docs/errata.md`: every claim whose verdict is not `holds`, with its exact
//! evidence, where the paper makes it, and an explanation built from the evidence.

use super::{Doc, Run};
use crate::claims::ledger::CLAIMS;
use crate::claims::verdict::Verdict;
use crate::error::Result;
use serde_json::Value;

/// The scalar fields that name what an evidence object is about.
fn label(o: &serde_json::Map<String, Value>) -> String {
    let mut parts = Vec::new();
    for k in ["system", "m", "k", "sensors", "other", "relation"] {
        match o.get(k) {
            Some(Value::String(s)) => parts.push(format!("{k} {s}")),
            Some(Value::Number(x)) => parts.push(format!("{k} = {x}")),
            _ => {}
        }
    }
    parts.join(", ")
}

fn short(v: &Value) -> String {
    let s = match v {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    };
    if s.chars().count() > 160 {
        format!("{}…", s.chars().take(160).collect::<String>())
    } else {
        s
    }
}

/// The facts of the evidence that make the verdict: every `false` test
/// with what it is about, and every stated condition or exception.
fn facts(v: &Value, out: &mut Vec<String>) {
    match v {
        Value::Object(o) => {
            let l = label(o);
            for (k, x) in o {
                match x {
                    Value::Bool(false) if k != "constant" => out.push(if l.is_empty() {
                        format!("`{k}` is false")
                    } else {
                        format!("for {l}, `{k}` is false")
                    }),
                    Value::String(_) | Value::Array(_)
                        if [
                            "condition",
                            "exceptions",
                            "need_optimum",
                            "tolerated_by_geometry_not_described",
                            "rank_exceptions",
                            "percent",
                        ]
                        .contains(&k.as_str())
                            && x != &Value::Array(vec![]) =>
                    {
                        out.push(format!("`{k}`: {}", short(x)))
                    }
                    _ => {}
                }
                if !matches!(k.as_str(), "exceptions" | "rank_exceptions") {
                    facts(x, out);
                }
            }
        }
        Value::Array(a) => a.iter().for_each(|x| facts(x, out)),
        _ => {}
    }
}

/// The document: the ledger's claims that are not `holds`, then the section
/// "Later literature" (the statements of `proofs/literature.toml` that are not `holds`).
pub fn document(run: &Run, lit: &crate::claims::user::Checked) -> Result<String> {
    let mut d = Doc::new(
        "Errata of NAL TM-296",
        "Every claim of the ledger whose exact verdict is not `holds`: `fails` (false; the evidence gives the counter-result) or `conditional` (true only under a further condition the paper does not state). Written by `redimu derive` from the verdicts of `redimu verify`; the derivations are in [`proofs/`](../proofs/README.md).",
    );
    let mut count = 0;
    for c in CLAIMS {
        let r = run.result(c.id)?;
        if r.verdict == Verdict::Holds {
            continue;
        }
        count += 1;
        d.h(2, &format!("`{}` — {}", c.id, r.verdict));
        d.p(&format!(
            "**Paper:** {}  \n**Claim:** {}",
            c.paper_ref, c.statement
        ));
        let mut f = Vec::new();
        facts(&r.evidence, &mut f);
        f.dedup();
        let lead = match r.verdict {
            Verdict::Fails => "The exact computation shows this is false",
            _ => "The exact computation shows this is true only under a condition the paper does not state",
        };
        let mut para = format!(
            "{lead} ({}): {}.",
            r.method.as_str(),
            r.summary.trim_end_matches('.')
        );
        if !f.is_empty() {
            let shown: Vec<String> = f.iter().take(8).cloned().collect();
            para.push_str(&format!(
                " The decisive data of the evidence: {}{}.",
                shown.join("; "),
                if f.len() > 8 {
                    format!("; and {} more", f.len() - 8)
                } else {
                    String::new()
                }
            ));
        }
        d.p(&para);
        let ev = crate::outputs::json_text::to_string_fitted(&r.evidence);
        d.details("Exact evidence", &format!("```json\n{ev}\n```"));
    }
    d.p(&format!(
        "{count} of {} claims are not `holds`.",
        CLAIMS.len()
    ));
    literature(&mut d, lit);
    Ok(d.finish())
}

/// "Later literature": every statement of `proofs/literature.toml` whose verdict is not
/// `holds`, with its source and evidence (derivations in `proofs/literature.md`).
fn literature(d: &mut Doc, lit: &crate::claims::user::Checked) {
    d.h(2, "Later literature");
    d.p("Statements of later papers, transcribed into [`proofs/literature.toml`](../proofs/literature.toml) and decided by `redimu check proofs/literature.toml` (derivations in [`proofs/literature.md`](../proofs/literature.md); the vocabulary and the lemmas in `docs/claims.md`). Those whose verdict is not `holds`:");
    let mut count = 0;
    for (c, r) in lit.file.claims.iter().zip(&lit.results) {
        if r.verdict == Verdict::Holds {
            continue;
        }
        count += 1;
        d.h(3, &format!("`{}` — {}", c.id, r.verdict));
        d.p(&format!(
            "**Source:** {}  \n**Statement:** {}",
            c.source, c.statement
        ));
        d.p(&format!(
            "{} ({}).",
            r.summary.trim_end_matches('.'),
            r.method.as_str()
        ));
        let ev = crate::outputs::json_text::to_string_fitted(&r.evidence);
        d.details("Exact evidence", &format!("```json\n{ev}\n```"));
    }
    d.p(&format!(
        "{count} of {} statements are not `holds`.",
        lit.results.len()
    ));
}
