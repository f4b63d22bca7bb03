//! The ledger: one small checker per claim id, each returning a verdict
//! with evidence, computed when it runs. No verdict is stored.

pub mod app2;
pub mod ledger;
pub mod verdict;
