//! `redimu verify`: one row a claim, grouped by section, and a count.

use crate::claims::ledger::claim_info;
use crate::claims::verdict::{ClaimResult, Verdict};
use std::fmt::Write;

/// The human report.
pub fn human(results: &[ClaimResult]) -> String {
    let mut out = String::new();
    let mut section = "";
    let width = results.iter().map(|r| r.id.len()).max().unwrap_or(0);
    for r in results {
        let s = claim_info(&r.id).map_or("", |c| c.section);
        if s != section {
            let _ = writeln!(out, "\n{s}");
            section = s;
        }
        let _ = writeln!(
            out,
            "  {:<width$}  {:<11}  {}",
            r.id,
            r.verdict.as_str(),
            r.summary
        );
    }
    let count = |v: Verdict| results.iter().filter(|r| r.verdict == v).count();
    let _ = writeln!(
        out,
        "\n{}: {} holds, {} fails, {} conditional",
        crate::words::count(results.len() as u64, "claim", "claims"),
        count(Verdict::Holds),
        count(Verdict::Fails),
        count(Verdict::Conditional)
    );
    out
}
