//! The one error type of the exact layer.

use std::fmt;

/// What can go wrong in exact arithmetic. Every fallible operation of
/// [`crate::algebra`] returns this instead of panicking.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AlgebraError {
    /// Division by an exact zero (`what` names the operation).
    DivisionByZero { what: &'static str },
    /// A radicand that is zero or negative in the real embedding.
    NonPositiveRadicand { radicand: String },
    /// A radicand whose square root already lies in the field.
    AlreadySquare { radicand: String, root: String },
    /// Root isolation or an algebraic number asked of a constant polynomial.
    ConstantPolynomial,
    /// A malformed expression string: what is wrong and at which column (1-based).
    Parse { column: usize, message: String },
    /// A value outside what an operation accepts (an unknown variable, a
    /// negative exponent of zero, a `root(...)` whose interval holds no single root).
    Domain { message: String },
}

impl fmt::Display for AlgebraError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            AlgebraError::DivisionByZero { what } => write!(f, "division by zero in {what}"),
            AlgebraError::NonPositiveRadicand { radicand } => {
                write!(
                    f,
                    "cannot adjoin sqrt({radicand}): the radicand is not positive"
                )
            }
            AlgebraError::AlreadySquare { radicand, root } => write!(
                f,
                "cannot adjoin sqrt({radicand}): it is already in the field, as {root}"
            ),
            AlgebraError::ConstantPolynomial => {
                write!(f, "a constant polynomial has no roots to isolate")
            }
            AlgebraError::Parse { column, message } => {
                write!(f, "column {column}: {message}")
            }
            AlgebraError::Domain { message } => write!(f, "{message}"),
        }
    }
}

impl std::error::Error for AlgebraError {}

/// Shorthand for results of the exact layer.
pub type Result<T> = std::result::Result<T, AlgebraError>;
