//! The one integration-test binary.
mod accuracy;
mod algebra;
mod analyze;
mod bin;
mod certificates;
mod certified;
mod cli;
mod docs;
mod figures;
mod json_text;
mod numeric;
mod optimize;
mod parity;
mod proofs;
mod reliability;
mod verdicts;
