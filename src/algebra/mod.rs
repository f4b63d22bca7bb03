//! Exact algebra. Knows nothing about sensors.
//!
//! * [`field`]: the traits [`Ring`], [`Field`], [`OrderedField`], [`ToF64`];
//! * [`rational`]: [`Q`] (and f64 as an inexact ring);
//! * [`tower`]: real quadratic towers [`Tower`] and their elements [`Surd`];
//! * [`poly`], [`roots`]: polynomials, gcd, square-free parts, Sturm isolation;
//! * [`descartes`]: roots of integer polynomials by Descartes' rule and bisection;
//! * [`elementary`]: rational enclosures of e^x, π, sin and cos (bounded remainders);
//! * [`ratfunc`]: rational functions in lowest terms;
//! * [`alpha`]: the α-ring of s = sin α, c = cos α over K(u);
//! * [`alpha_zeros`]: where α-ring elements vanish for α in (0°, 90°), alone
//!   or together, and their exact sign at an algebraic angle;
//! * [`matrix`]: small dense matrices; [`linear`]: echelon form, rank, null space;
//! * [`algebraic`], [`algebraic_eval`]: real algebraic numbers, values of
//!   rational functions at them, their square roots;
//! * [`interval_sign`]: roots and sign of a polynomial on a closed interval;
//! * [`f64_interval`]: f64 intervals rounded outward, the certified cheap evaluation
//!   of closed forms for the float cross-check;
//! * [`interval`], [`resultant`]: rational interval arithmetic, resultants,
//!   interpolation;
//! * [`expr`]: the exact expression syntax, parsed and evaluated;
//! * [`tower_int`]: fraction-free tower arithmetic (integer coordinates, no gcd) for sweeps;
//! * [`tower_mod`]: a tower modulo a prime, proofs that polynomials over it are coprime;
//! * [`budget`]: the one budget on the size of exact values read from a user.

pub mod algebraic;
pub mod algebraic_eval;
pub mod alpha;
pub mod alpha_zeros;
pub mod budget;
pub mod descartes;
pub mod elementary;
pub mod entry_work;
pub mod error;
pub mod expr;
pub mod f64_interval;
pub mod field;
pub mod float_eval;
pub mod interval;
pub mod interval_sign;
pub mod linear;
pub mod matrix;
pub mod modular;
pub mod parity_work;
pub mod poly;
pub mod ratfunc;
pub mod rational;
pub mod relation_work;
pub mod resultant;
pub mod roots;
pub mod sym3;
pub mod tower;
pub mod tower_eval;
pub mod tower_int;
pub mod tower_mod;
pub mod tower_roots;
pub mod unit_sign;

pub use algebraic::RealAlg;
pub use alpha::{Alpha, AlphaOver, AlphaPoly, UVar};
pub use error::{AlgebraError, Result};
pub use expr::{parse, parse_alpha, parse_real_alg, parse_surd, Env, Expr, SurdAlgebra};
pub use field::{Field, OrderedField, Ring, ToF64};
pub use matrix::Matrix;
pub use poly::Poly;
pub use ratfunc::RatFunc;
pub use rational::Q;
pub use roots::RootInterval;
pub use tower::{Surd, Tower};
