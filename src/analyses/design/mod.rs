//! Array design: n axes on the sphere chosen to minimise a stated objective.
//!
//! | file | holds |
//! | --- | --- |
//! | [`objective`] | the objectives (E_R(n,m), the worst efficiency over m, the parity-column index, weighted sums), their syntax, values and gradients |
//! | [`certified`] | the figures printed for a found array, certified at the decimals written |
//! | [`exact_value`] | the objective of an exact array (a paper system at a rational point of the circle, an exact file), exactly |
//! | [`failure_table`] | the failure sets an objective visits, enumerated once |
//! | [`search`](mod@search) | the seeded multi-start L-BFGS search |
//! | [`search_work`] | the work of a search, bounded from its options (each stage stops at its evaluation cap) and refused over the budget before it starts |
//! | [`baseline`] | the paper's arrays of the same n at their best angle for the objective |
//! | [`frame`] | the canonical frame an array is shown in |
//! | [`report`] | one search and what is said of its result, cross-checked by SVD |
//! | [`rigid`] | the search over one rotation per `[[triad]]`, against the free search |
//! | [`target`] | a paper system or a file as a family (exact) or as a start |
//!
//! The one-parameter families (a paper system, a file with α) are minimised exactly by
//! [`crate::analyses::accuracy_report`]; this module is the float search over the whole
//! sphere; a result below its exact lower bound (3/√(n − m), 1, the parity bound) is an
//! inconsistency.

pub mod baseline;
pub mod certified;
pub mod exact_value;
pub mod failure_table;
pub mod frame;
pub mod objective;
pub mod report;
pub mod rigid;
pub mod search;
pub mod search_work;
pub mod target;

pub use failure_table::FailureTable;
pub use objective::{Objective, Term};
pub use search::{search, SearchOptions, SearchResult};
