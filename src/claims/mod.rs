//! The ledger: one small checker per claim id, each returning a verdict
//! with evidence, computed when it runs. No verdict is stored.

pub mod app1;
pub mod app2;
pub mod conclusions;
pub mod context;
pub mod error_analysis;
pub mod geometry;
pub mod ledger;
pub mod registry;
pub mod rel;
pub mod support;
pub mod user;
pub mod verdict;
