//! The one integration-test binary.
mod accuracy;
mod algebra;
mod analyze;
mod bin;
mod certificates;
mod cli;
mod docs;
mod figures;
mod groups;
mod json_text;
mod numeric;
mod optimize;
mod parity;
mod proofs;
mod reliability;
mod rigid;
mod verdicts;
