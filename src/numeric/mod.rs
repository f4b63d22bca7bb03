//! The float path: the independent floating-point cross-check of the exact engine.
//!
//! This is the only module of the crate that uses faer. It deliberately computes by a
//! different route from the exact path: least squares by the singular value
//! decomposition of H itself (never forming or inverting HᵀH), parity spaces from the
//! left singular vectors of H, and Monte Carlo simulation of failure detection and
//! isolation on a precomputed parity matrix.
//!
//! Plain data in, plain structs out: sensor axes are `&[[f64; 3]]`, one row per sensor,
//! normalised here to unit length (a zero or non-finite axis is an error), so that the
//! rows of H are the unit sensor axes of eq (28) of TM-296.
//!
//! | file | holds |
//! | --- | --- |
//! | [`lstsq`](mod@lstsq) | M = H⁺ by thin SVD, E_x (eqs 38–40), E_T (eq 45) |
//! | [`failures`](mod@failures) | E_T of every m-failure set, E_R(n, m) (eqs 47–55) |
//! | [`combinations`](mod@combinations) | lexicographic m-subsets of 0..n |
//! | [`parity`](mod@parity) | parity basis V (V H = 0, V Vᵀ = I), principal angles |
//! | [`simulate`](mod@simulate) | seeded Monte Carlo of χ² detection and isolation |
//! | [`stats`](mod@stats) | χ² and normal quantiles, the χ² threshold, Wilson interval |
//! | [`chi2_bound`](mod@chi2_bound) | the χ² threshold certified: exact enclosures of P(χ²_k > T) |

pub mod certify;
pub mod chi2_bound;
pub mod combinations;
pub mod failures;
pub mod lstsq;
pub mod parity;
pub mod simulate;
pub mod stats;
pub mod sweep;

pub use combinations::{binomial, Combinations};
pub use failures::{failures, failures_all, FailureSet, Failures, SingularSet};
pub use lstsq::{lstsq, Lstsq, LstsqOptions, DEFAULT_RANK_RTOL};
pub use parity::{
    column_separation, parity_basis, principal_angles, relation_residual, ColumnSeparation,
    ParityBasis,
};
pub use simulate::{simulate, BiasRow, FaultSpec, IsolationRates, SimConfig, SimReport};
pub use stats::{chi2_quantile, chi2_upper_quantile, normal_quantile, wilson_interval};

use faer::Mat;
use std::fmt;

/// faer's SVD failed to converge. Wraps `faer::linalg::svd::SvdError`, which does not
/// implement [`std::error::Error`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SvdFailure {
    /// What was being decomposed.
    pub context: &'static str,
    /// faer's own description (its `Debug` text).
    pub detail: String,
}

impl SvdFailure {
    fn new(context: &'static str, e: faer::linalg::svd::SvdError) -> Self {
        SvdFailure {
            context,
            detail: format!("{e:?}"),
        }
    }
}

impl fmt::Display for SvdFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "SVD of {} failed: {}", self.context, self.detail)
    }
}

impl std::error::Error for SvdFailure {}

/// Every error of the float path. Nothing in [`crate::numeric`] panics on bad input.
#[derive(Debug, Clone, PartialEq)]
pub enum NumericError {
    /// Fewer sensors than the computation needs.
    TooFewSensors { got: usize, need: usize },
    /// A sensor axis is zero or has a non-finite component, so it cannot be normalised.
    BadAxis { sensor: usize },
    /// A noise standard deviation is not finite and positive.
    BadSigma { sensor: usize, sigma: f64 },
    /// Two inputs that must agree in length do not.
    LengthMismatch {
        what: &'static str,
        expected: usize,
        got: usize,
    },
    /// H has rank below 3: `rank` singular values exceed `rel_tol · σ_max`.
    RankDeficient {
        rank: usize,
        rel_tol: f64,
        singular_values: Vec<f64>,
    },
    /// faer's SVD did not converge.
    Svd(SvdFailure),
    /// Any other argument out of its domain, with the reason.
    InvalidArgument(String),
}

impl fmt::Display for NumericError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NumericError::TooFewSensors { got, need } => {
                write!(f, "{got} sensors given, at least {need} needed")
            }
            NumericError::BadAxis { sensor } => {
                write!(f, "axis of sensor {sensor} is zero or not finite")
            }
            NumericError::BadSigma { sensor, sigma } => {
                write!(
                    f,
                    "sigma of sensor {sensor} is {sigma}, must be finite and > 0"
                )
            }
            NumericError::LengthMismatch {
                what,
                expected,
                got,
            } => write!(f, "{what}: expected length {expected}, got {got}"),
            NumericError::RankDeficient {
                rank,
                rel_tol,
                singular_values,
            } => write!(
                f,
                "H is rank deficient: rank {rank} < 3 at relative tolerance {rel_tol:e} \
                 (singular values {singular_values:?})"
            ),
            NumericError::Svd(e) => e.fmt(f),
            NumericError::InvalidArgument(s) => f.write_str(s),
        }
    }
}

impl std::error::Error for NumericError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            NumericError::Svd(e) => Some(e),
            _ => None,
        }
    }
}

impl From<SvdFailure> for NumericError {
    fn from(e: SvdFailure) -> Self {
        NumericError::Svd(e)
    }
}

/// The unit axes â_j = a_j / |a_j|; an error names the first zero or non-finite axis.
pub fn normalise_axes(axes: &[[f64; 3]]) -> Result<Vec<[f64; 3]>, NumericError> {
    axes.iter()
        .enumerate()
        .map(|(j, a)| {
            let norm = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            if !norm.is_finite() || norm == 0.0 || a.iter().any(|x| !x.is_finite()) {
                Err(NumericError::BadAxis { sensor: j })
            } else {
                Ok([a[0] / norm, a[1] / norm, a[2] / norm])
            }
        })
        .collect()
}

/// H as a faer matrix, row j = unit axis j (already normalised), scaled by `row_scale[j]`.
fn h_matrix(unit: &[[f64; 3]], rows: impl Fn(usize) -> (usize, f64), k: usize) -> Mat<f64> {
    Mat::from_fn(k, 3, |i, c| {
        let (j, w) = rows(i);
        unit[j][c] * w
    })
}

/// Rank of the unit-row H (n × 3) of a set of axes from its singular values
/// σ₁ ≥ σ₂ ≥ σ₃: full rank 3 is decided by the one rank rule of redimu
/// ([`crate::algebra::sym3::spans_singular_values`]); below 3, by `rel_tol`.
fn axes_rank(singular_values: &[f64], rel_tol: f64) -> usize {
    if singular_values.len() == 3 {
        if crate::algebra::sym3::spans_singular_values(singular_values) {
            return 3;
        }
        return numeric_rank(singular_values, rel_tol).min(2);
    }
    numeric_rank(singular_values, rel_tol)
}

/// Rank of any list of non-increasing singular values at relative tolerance
/// `rel_tol`: the number of σ_i > rel_tol · σ_max.
fn numeric_rank(singular_values: &[f64], rel_tol: f64) -> usize {
    let smax = singular_values.first().copied().unwrap_or(0.0);
    if smax <= 0.0 {
        return 0;
    }
    singular_values
        .iter()
        .filter(|&&s| s > rel_tol * smax)
        .count()
}
