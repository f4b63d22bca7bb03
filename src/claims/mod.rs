//! The claims of TM-296 and, later, their checkers.

pub mod ledger;
