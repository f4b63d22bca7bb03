//! Every claim id with its checker, in the ledger's order.

use super::context::Ctx;
use super::ledger::CLAIMS;
use super::verdict::{CheckResult, ClaimResult};
use crate::error::{Error, Result};

/// A checker: computes its verdict when called.
pub type Checker = Box<dyn Fn(&Ctx) -> CheckResult>;

/// Lifts a checker that needs no shared context.
pub fn plain(f: fn() -> CheckResult) -> Checker {
    Box::new(move |_| f())
}

/// Every checker, from every claims module.
pub fn checkers() -> Vec<(String, Checker)> {
    let mut all: Vec<(String, Checker)> = Vec::new();
    all.extend(super::geometry::checkers());
    all.extend(super::error_analysis::checkers());
    all.extend(super::conclusions::checkers());
    all.extend(super::app1::checkers());
    all.extend(
        super::app2::checkers()
            .into_iter()
            .map(|(id, f)| (id.to_string(), plain(f))),
    );
    all.extend(
        super::rel::checkers()
            .into_iter()
            .map(|(id, f)| (id.to_string(), Box::new(f) as Checker)),
    );
    all
}

/// Decides every claim whose id starts with `only` (all when `None`), in the
/// ledger's order. A claim without a checker, or a checker that cannot
/// decide, is an internal inconsistency.
pub fn verify(only: Option<&str>) -> Result<Vec<ClaimResult>> {
    verify_in(&Ctx::new(), only)
}

/// [`verify`] with a cache the caller keeps (the derivation documents reuse
/// its arrays and accuracy reports).
pub fn verify_in(ctx: &Ctx, only: Option<&str>) -> Result<Vec<ClaimResult>> {
    let table = checkers();
    let mut out = Vec::new();
    let wanted: Vec<&str> = CLAIMS
        .iter()
        .map(|c| c.id)
        .filter(|id| only.is_none_or(|p| id.starts_with(p)))
        .collect();
    if wanted.is_empty() {
        return Err(Error::Usage(format!(
            "no claim id starts with {}",
            crate::error::quote(only.unwrap_or(""))
        )));
    }
    for id in wanted {
        let (_, check) = table
            .iter()
            .find(|(k, _)| k == id)
            .ok_or_else(|| Error::Inconsistency(format!("claim {id} has no checker")))?;
        let r = check(ctx).map_err(|e| Error::Inconsistency(e.to_string()))?;
        if r.id != id {
            return Err(Error::Inconsistency(format!(
                "the checker of {id} answered for {}",
                r.id
            )));
        }
        out.push(r);
    }
    Ok(out)
}
