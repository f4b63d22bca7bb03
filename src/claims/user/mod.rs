//! Claims files: anyone's claims about arrays, in a typed vocabulary, decided by the
//! engine (`redimu check FILE`; the format is `docs/claims.md`).
//!
//! The data flow is one way: [`spec`] reads and checks the file (every problem an
//! input error with file, line and column), [`decide`] turns each claim into a verdict
//! by calling the analyses that exist (accuracy, minimize, reliability, parity, fdi),
//! [`search`] decides claims about all arrays of n axes against the seeded search of
//! `redimu optimize`, [`lemmas`] holds the statements proved once and instantiated, and
//! [`relations`] decides the parity-relation kinds.
//! The verdicts are the ledger's type ([`crate::claims::verdict`]).

pub mod decide;
pub mod lemmas;
pub mod relations;
pub mod search;
pub mod spec;

use crate::claims::verdict::{ClaimResult, Verdict};
use crate::error::Result;
use std::path::Path;

/// The exit status of `redimu check` when some claim did not hold (`fails` or
/// `conditional`); 0 when every claim holds, 2 for a bad file, 1 for a defect.
pub const EXIT_NOT_ALL_HOLD: i32 = 3;

/// A claims file decided.
#[derive(Clone, Debug)]
pub struct Checked {
    /// The file as read.
    pub file: spec::ClaimsFile,
    /// One result a claim, in the file's order.
    pub results: Vec<ClaimResult>,
}

impl Checked {
    /// Whether every claim holds.
    pub fn all_hold(&self) -> bool {
        self.results.iter().all(|r| r.verdict == Verdict::Holds)
    }
}

/// Decides every claim of a parsed file.
pub fn check(file: spec::ClaimsFile) -> Result<Checked> {
    let d = decide::Decider::new(&file);
    let mut results = Vec::with_capacity(file.claims.len());
    for c in &file.claims {
        results.push(d.decide(c)?);
    }
    drop(d);
    Ok(Checked { file, results })
}

/// Reads and decides a claims file.
pub fn check_path(path: &Path) -> Result<Checked> {
    check(spec::read(path)?)
}

/// Decides a claims file given as text (`base`: the folder of its array files).
pub fn check_str(src: &str, path: &str, base: &Path) -> Result<Checked> {
    check(spec::parse_str(src, path, base)?)
}
