//! redimu: exact verification of the redundant skewed inertial-sensor arrays of
//! NAL TM-296 (Shingu & Otsuki, 1976), and the same analysis for any array.
//!
//! The layers, bottom to top (see `docs/architecture.md`):
//! [`algebra`] (exact fields, polynomials, rational functions, the α-ring,
//! matrices, real algebraic numbers) → `array` → `analyses` → `numeric`
//! (the float cross-check, the only user of faer) → `claims` → `outputs`.

pub mod algebra;
pub mod analyses;
pub mod array;
pub mod claims;
pub mod numeric;
pub mod outputs;
pub mod paper;
