//! What the command line prints: readable text and the JSON of the contract.

pub mod parity;
