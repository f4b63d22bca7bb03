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
mod layers;
mod numeric;
mod optimize;
mod parity;
mod proofs;
mod reliability;
mod verdicts;
