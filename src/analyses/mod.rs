//! What is computed about an array: accuracy, minimisers and singular
//! angles, reliability, parity and failure detection. Each written once,
//! generic over the field where the mathematics is the same.

pub mod accuracy;
pub mod accuracy_report;
pub mod blocks;
pub mod minimize;
pub mod reliability;
pub mod reliability_poly;
