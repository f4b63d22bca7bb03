//! The one integration-test binary.
mod accuracy;
mod algebra;
mod analyze;
mod cli;
mod docs;
mod figures;
mod numeric;
mod parity;
mod reliability;
mod verdicts;
