//! redimu: exact verification of the redundant skewed inertial-sensor arrays of
//! NAL TM-296 (Shingu & Otsuki, 1976), and the same analysis for any array.
//!
//! The layers, bottom to top (see `docs/architecture.md`):
//! [`algebra`] (exact fields, polynomials, rational functions, the α-ring,
//! matrices, real algebraic numbers) → `array` → `analyses` → `numeric`
//! (the float cross-check, the only user of faer) → `claims` → `outputs`.
//!
//! # Example
//!
//! Build the paper's five-sensor cone 5S from its defining equations and get
//! E_R(5,0)², the mean square error with no sensor failed, as an exact rational
//! function of u = sin²α; it equals the closed form (4 − 3u)/(5u(1 − u)) exactly
//! (rational functions are kept in lowest terms with a monic denominator, so equal
//! functions are equal structurally).
//!
//! ```
//! use redimu::algebra::{Poly, RatFunc, Q};
//! use redimu::analyses::accuracy_report::accuracy;
//!
//! let five = redimu::array::system("5S")?;
//! let report = accuracy(&five)?;
//! let er2 = report.by_failures[0].er2.as_ref().expect("no set is singular");
//! let closed = RatFunc::new(
//!     Poly::new(vec![Q::int(4), Q::int(-3)]),             // 4 − 3u
//!     Poly::new(vec![Q::int(0), Q::int(5), Q::int(-5)]),  // 5u − 5u²
//! )?;
//! assert_eq!(er2, &closed);
//! assert_eq!(er2.fmt_var("u"), "(3/5*u - 4/5)/(u^2 - u)");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

/// The stack of the thread the command line runs its work on (64 MiB). Parsing and
/// evaluating an expression recurse once a level of nesting, up to
/// [`algebra::budget::MAX_NESTING`]; a caller of the library that parses user text at
/// that depth needs a stack of this order too (a test thread's 2 MiB is not enough for
/// the α-field at the limit).
pub const STACK_BYTES: usize = 64 << 20;

pub mod algebra;
pub mod analyses;
pub mod array;
pub mod claims;
pub mod error;
pub mod numeric;
pub mod outputs;
pub mod paper;
pub mod words;
