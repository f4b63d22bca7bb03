//! The one budget on the size of exact values that a user's text may ask
//! for (an array file, `--u`, a `root(...)`), so that every input is
//! refused, or analysed in bounded time and memory. `docs/input.md` states it;
//! `docs/robustness.md` gives the worst case it allows, measured.
//!
//! | what | limit |
//! |---|---|
//! | digits of one number literal | [`MAX_LITERAL_DIGITS`] |
//! | bits of any numerator or denominator of a value being evaluated | [`MAX_BITS`] |
//! | square roots adjoined to the tower (its degree is 2^depth) | [`MAX_TOWER_DEPTH`] |
//! | degree in u (or x) of a polynomial or rational function | [`MAX_DEGREE`] |
//! | nesting of an expression (parentheses, signs, calls, operators) | [`MAX_NESTING`] |
//! | bytes of one expression | [`MAX_EXPR_BYTES`] |
//!
//! The parser refuses long literals, deep nesting and long texts
//! ([`crate::algebra::expr::parse`]); the evaluator ([`crate::algebra::Env`])
//! estimates a power before computing it, and measures every other result
//! ([`Size`]), refusing one over the budget. Either way the error is
//! [`AlgebraError::Parse`] at the column of the operation, so a file's message
//! names its line and column.

use super::error::{AlgebraError, Result};
use super::poly::Poly;
use super::ratfunc::RatFunc;
use super::tower::Surd;
use num_rational::BigRational;

/// Digits of one number literal (before and after the decimal point).
pub const MAX_LITERAL_DIGITS: usize = 310;

/// Bits of any numerator or denominator in a value being evaluated.
pub const MAX_BITS: u64 = 2048;

/// Square roots adjoined to one tower.
pub const MAX_TOWER_DEPTH: usize = 4;

/// Degree in u (or x) of a polynomial or rational function being evaluated.
pub const MAX_DEGREE: usize = 32;

/// Nesting of an expression: parsing, evaluating and dropping recurse on it.
pub const MAX_NESTING: usize = 1000;

/// Bytes of one expression text.
pub const MAX_EXPR_BYTES: usize = 4096;

/// Bytes of an array file read by `analyze`.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The size of an exact value: the largest numerator or denominator in bits,
/// and the degree in the variable (0 for a constant).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Size {
    /// Bits of the largest numerator or denominator.
    pub bits: u64,
    /// Degree of the numerator or denominator, the larger.
    pub degree: usize,
}

impl Size {
    /// The larger of two sizes, component by component.
    pub fn max(self, o: Size) -> Size {
        Size {
            bits: self.bits.max(o.bits),
            degree: self.degree.max(o.degree),
        }
    }
    /// Refuses a size over the budget, at `column`.
    pub fn check(self, column: usize) -> Result<()> {
        if self.bits > MAX_BITS {
            return over(
                column,
                &format!("a value with {}-bit numbers", self.bits),
                &format!("{MAX_BITS} bits"),
            );
        }
        if self.degree > MAX_DEGREE {
            return over(
                column,
                &format!("a polynomial of degree {}", self.degree),
                &format!("degree {MAX_DEGREE}"),
            );
        }
        Ok(())
    }
    /// A lower bound on the size of x^k, from the size of x, without computing
    /// it: a b-bit integer to the k has at least k(b − 1) + 1 bits; the degree
    /// multiplies by k.
    pub fn pow(self, k: u64) -> Size {
        Size {
            bits: self
                .bits
                .saturating_sub(1)
                .saturating_mul(k)
                .saturating_add(1),
            degree: self.degree.saturating_mul(k as usize),
        }
    }
}

/// The error for a value over the budget.
pub fn over<T>(column: usize, what: &str, limit: &str) -> Result<T> {
    Err(AlgebraError::Parse {
        column,
        message: format!("{what} is over the budget of exact values ({limit}; docs/input.md)"),
    })
}

/// Bits of a rational: of its numerator or denominator, the larger.
pub fn rational_bits(q: &BigRational) -> u64 {
    q.numer().bits().max(q.denom().bits())
}

/// The size of a tower element: its rationals, down every level.
pub fn surd_size(x: &Surd) -> Size {
    match x.top_parts() {
        None => Size {
            bits: x.as_rational().map_or(0, rational_bits),
            degree: 0,
        },
        Some((a, b, _)) => surd_size(&a).max(surd_size(&b)),
    }
}

/// The size of a polynomial over the tower.
pub fn poly_size(p: &Poly<Surd>) -> Size {
    p.coeffs().iter().fold(
        Size {
            bits: 0,
            degree: p.degree().unwrap_or(0),
        },
        |s, c| s.max(surd_size(c)),
    )
}

/// The size of a rational function over the tower.
pub fn ratfunc_size(f: &RatFunc<Surd>) -> Size {
    poly_size(f.numer()).max(poly_size(f.denom()))
}
