//! What is computed about an array: accuracy, minimisers and singular
//! angles, reliability, parity and failure detection. Each written once,
//! generic over the field where the mathematics is the same.
//!
//! Parity (Appendix 2): [`parity`] (basis, relations, span, eq 3, and
//! [`parity::report`]), [`parity_beta`] (5S with β a parameter), [`fdi`]
//! (detection, isolation, column index), [`fdi_ranks`] (the same decisions
//! of a fixed exact array from ranks of rows of H), [`parity_float`] (float
//! cross-check and Monte Carlo glue), [`parity_report`] (the report).

pub mod accuracy;
pub mod accuracy_report;
pub mod analyze;
pub mod at_angle;
pub mod blocks;
pub mod design;
pub mod exact_sweep;
pub mod fdi;
pub mod fdi_ranks;
pub mod minimize;
pub mod minimize_alpha;
pub mod minimize_tower;
pub mod mission;
pub mod parity;
pub mod parity_beta;
pub mod parity_float;
pub mod parity_report;
pub mod part_failures;
pub mod reliability;
pub mod reliability_poly;
pub mod work;
