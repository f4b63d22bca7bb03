//! The one integration-test binary.
mod accuracy;
mod algebra;
mod analyze;
mod certificates;
mod cli;
mod docs;
mod figures;
mod numeric;
mod parity;
mod proofs;
mod reliability;
mod verdicts;
