//! What a checker returns: a verdict computed when it runs, with evidence.

use serde_json::Value;
use std::fmt;

/// The three verdicts of the ledger.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// True exactly, under the conditions the paper states.
    Holds,
    /// False; the evidence gives the exact counter-result.
    Fails,
    /// True only under a further condition the paper does not state; the
    /// evidence names it.
    Conditional,
}

impl Verdict {
    /// The word used in output and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Holds => "holds",
            Verdict::Fails => "fails",
            Verdict::Conditional => "conditional",
        }
    }
    /// `holds` when every case is true, `fails` when none is, `conditional`
    /// when only some are (the evidence then names which).
    pub fn from_cases(true_cases: usize, false_cases: usize) -> Verdict {
        match (true_cases, false_cases) {
            (_, 0) => Verdict::Holds,
            (0, _) => Verdict::Fails,
            _ => Verdict::Conditional,
        }
    }
    /// `holds` when `b`, else `fails`.
    pub fn from_bool(b: bool) -> Verdict {
        if b {
            Verdict::Holds
        } else {
            Verdict::Fails
        }
    }
}

impl fmt::Display for Verdict {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// How a verdict was reached.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// By exact computation alone.
    Exact,
    /// Exactly, and cross-checked in floating point.
    ExactFloat,
    /// By sampling (the evidence says how).
    Sampled,
}

impl Method {
    /// The word used in JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            Method::Exact => "exact",
            Method::ExactFloat => "exact+float",
            Method::Sampled => "sampled",
        }
    }
}

/// One claim decided.
#[derive(Clone, Debug)]
pub struct ClaimResult {
    /// The ledger id.
    pub id: String,
    /// The verdict.
    pub verdict: Verdict,
    /// One line for humans.
    pub summary: String,
    /// How it was decided.
    pub method: Method,
    /// Exact evidence (values as strings in the expression syntax).
    pub evidence: Value,
}

impl ClaimResult {
    /// A result.
    pub fn new(
        id: &str,
        verdict: Verdict,
        method: Method,
        summary: impl Into<String>,
        evidence: Value,
    ) -> ClaimResult {
        ClaimResult {
            id: id.to_string(),
            verdict,
            summary: summary.into(),
            method,
            evidence,
        }
    }
    /// The JSON object of the contract: id, verdict, summary, method, evidence.
    pub fn to_json(&self) -> Value {
        serde_json::json!({
            "id": self.id,
            "verdict": self.verdict.as_str(),
            "summary": self.summary,
            "method": self.method.as_str(),
            "evidence": self.evidence,
        })
    }
}

/// A checker that could not decide its claim: a defect of the toolkit
/// (exit status 1), never a verdict.
#[derive(Clone, Debug)]
pub struct CheckError {
    /// The claim.
    pub id: String,
    /// What went wrong.
    pub message: String,
}

impl fmt::Display for CheckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.id, self.message)
    }
}

impl std::error::Error for CheckError {}

/// The result type of checkers.
pub type CheckResult = std::result::Result<ClaimResult, CheckError>;

/// Wraps any error as a [`CheckError`] of claim `id`.
pub fn fail_check<E: fmt::Display>(id: &str) -> impl Fn(E) -> CheckError + '_ {
    move |e| CheckError {
        id: id.to_string(),
        message: e.to_string(),
    }
}
