//! The work of one search over the sphere, charged from its options before it starts
//! and refused past [`MAX_FLOAT_WORK`] (units of about 1 ms on the machine of
//! `docs/robustness.md`, where the constants are fitted to measured searches):
//!
//! units = (S · (stages · (C + 1) + 1) · t_eval + t_report) / 10³
//!
//! with S the starts (given and random), stages 1, or the [`SMOOTHING_STAGES`] of an
//! objective with a maximum, C = [`evaluation_cap`]`(I)` = ⌊(I + 1) ·
//! [`EVALUATIONS_PER_ITERATION`]⌋ the most evaluations a stage of at most I L-BFGS
//! iterations makes (the search stops a stage there: a bound, not an estimate), one
//! exact evaluation at each stage's end and one at the start; t_eval =
//! [`EVAL_US`] + [`EVAL_US_PER_AXIS`] · n + [`EVAL_NS_PER_WORD`]/10³ · W microseconds
//! one evaluation with its gradient and its L-BFGS step (vectors of 3n entries), for
//! W = n + k · (entries + 4 · sets) of the failure table (k terms that visit it:
//! each set costs its m entries and a 3 × 3 inverse) + 8 n² for each parity term
//! (the projector I − H G⁻¹ Hᵀ), and t_report = [`REPORT_US`] +
//! [`REPORT_US_PER_AXIS2`] · n² microseconds for what the report does once (canonical
//! frame, certification at the written decimals, the SVD cross-check). Every search
//! evaluates at most what it is charged; most starts converge in far fewer iterations
//! than I, so a search of many starts of a small array takes a fraction of its charge.

use super::failure_table::FailureTable;
use super::objective::{Objective, Term};
use crate::algebra::budget::MAX_FLOAT_WORK;

/// The log-sum-exp smoothing parameters p of the stages of an objective with a
/// maximum ([`search`](mod@super::search)).
pub const SMOOTHING_STAGES: [f64; 5] = [1e1, 1e2, 1e3, 1e4, 1e5];

/// Objective evaluations a smoothing stage may make per L-BFGS iteration allowed: the
/// search stops a stage at [`evaluation_cap`] (the Moré–Thuente line search evaluates
/// once an iteration but for a few; at most 1.04 measured per stage).
pub const EVALUATIONS_PER_ITERATION: f64 = 1.5;

/// Microseconds one evaluation costs whatever its size (module doc).
pub const EVAL_US: f64 = 2.0;

/// Microseconds one evaluation costs per axis (the L-BFGS step on 3n entries and the
/// pull-back of the gradient).
pub const EVAL_US_PER_AXIS: f64 = 0.15;

/// Nanoseconds one evaluation costs per word W of its work.
pub const EVAL_NS_PER_WORD: f64 = 5.0;

/// Microseconds the report of a search costs whatever n.
pub const REPORT_US: f64 = 1.5e5;

/// Microseconds the report of a search costs per n².
pub const REPORT_US_PER_AXIS2: f64 = 62.5;

/// The most objective evaluations (line-search trials included) one smoothing stage of
/// at most `max_iters` L-BFGS iterations makes: ⌊(I + 1) ·
/// [`EVALUATIONS_PER_ITERATION`]⌋; the search stops a stage there, as at its
/// iteration limit, so [`units`] bounds the evaluations whatever the line search does.
pub fn evaluation_cap(max_iters: u64) -> u64 {
    ((max_iters as f64 + 1.0) * EVALUATIONS_PER_ITERATION).floor() as u64
}

/// The smoothing stages a start of `objective` runs: 1, or 5 for a maximum.
pub fn stages(objective: &Objective) -> usize {
    if objective.is_minimax() {
        SMOOTHING_STAGES.len()
    } else {
        1
    }
}

/// W, the words of work of one evaluation of `objective` over `table` (module doc).
pub fn evaluation_words(objective: &Objective, table: &FailureTable) -> f64 {
    let n = table.n() as f64;
    let (sets, entries) = table.size();
    let visiting = objective
        .terms
        .iter()
        .filter(|(_, t)| !matches!(t, Term::Parity))
        .count() as f64;
    let parity = objective
        .terms
        .iter()
        .filter(|(_, t)| matches!(t, Term::Parity))
        .count() as f64;
    n + visiting * (entries as f64 + 4.0 * sets as f64) + parity * 8.0 * n * n
}

/// The work units of a search of `starts` starts of at most `iters` iterations a
/// stage (module doc).
pub fn units(objective: &Objective, table: &FailureTable, starts: usize, iters: u64) -> f64 {
    let n = table.n() as f64;
    let eval_us = EVAL_US
        + EVAL_US_PER_AXIS * n
        + EVAL_NS_PER_WORD / 1e3 * evaluation_words(objective, table);
    let per_start = stages(objective) as f64 * (evaluation_cap(iters) as f64 + 1.0) + 1.0;
    (starts as f64 * per_start * eval_us + REPORT_US + REPORT_US_PER_AXIS2 * n * n) / 1e3
}

/// The search's units, or the error naming the options over [`MAX_FLOAT_WORK`] and
/// how far to reduce them.
///
/// ```
/// use redimu::analyses::design::{search_work, FailureTable, Objective};
/// let er1 = Objective::parse("er(1)").unwrap();
/// let t = er1.table(4, &[]).unwrap();
/// assert!(search_work::check(&er1, &t, 32, 300).is_ok());
/// assert!(search_work::check(&er1, &t, 1_000_000, 300).unwrap_err().contains("--starts"));
/// ```
pub fn check(
    objective: &Objective,
    table: &FailureTable,
    starts: usize,
    iters: u64,
) -> Result<f64, String> {
    let u = units(objective, table, starts, iters);
    if u <= MAX_FLOAT_WORK as f64 {
        return Ok(u);
    }
    let one = units(objective, table, 1, iters) - units(objective, table, 0, iters);
    let fixed = units(objective, table, 0, iters);
    let most = ((MAX_FLOAT_WORK as f64 - fixed) / one).floor().max(0.0);
    Err(format!(
        "n = {}, objective {objective}: {starts} starts × {} smoothing stage(s) × {iters} \
         iterations (--starts, --iters) at {:.0} words an evaluation: about {:.0} work units, \
         over the work budget of a float computation ({MAX_FLOAT_WORK} units of about 1 ms; \
         docs/input.md); give fewer --starts (at most {most:.0} at these --iters) or \
         --iters, a smaller --n, or an objective with fewer failures",
        table.n(),
        stages(objective),
        evaluation_words(objective, table),
        u.ceil()
    ))
}
