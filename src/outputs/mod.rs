//! What the toolkit prints: human-readable reports, the JSON of the
//! command-line contract, and the data of the figures.

pub mod reliability;
