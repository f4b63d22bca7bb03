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

use super::alpha::AlphaPoly;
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

/// Work budget of one exact accuracy report: the bits of its exact E_R(n,m)²
/// sums before they are reduced, over every m (see [`WorkMeter`]).
pub const MAX_SUM_BITS: u64 = 1 << 17;

/// Work budget of the values of one report made real algebraic numbers:
/// bits × degree², over every m, for tower numbers (degree D of the tower:
/// the minimal polynomial, then the square root) and the minimisers of
/// rational functions of u (degree + 1). See [`WorkMeter`].
pub const MAX_ALGEBRAIC_WORK: u64 = 1 << 12;

fn work_over(what: String, limit: u64, unit: &str) -> String {
    format!("{what}: over the work budget of exact analysis ({limit} {unit}; docs/input.md)")
}

/// The work of one exact accuracy report, charged while it runs, before the
/// step each charge bounds.
///
/// **Sums.** E_R(n,m)² = (1/C(n,m)) Σ_S tr adj G_S / det G_S has, over a
/// common denominator, the denominator ∏ det over the distinct determinants,
/// so its numerator and denominator have at most B = Σ_distinct D · bits(det)
/// bits, where a determinant in a tower of degree D = 2^depth has D rational
/// coordinates and bits(det) is the largest of them ([`surd_size`]). The sum,
/// its reduction and the minimum of a constant cost a polynomial in B; the
/// meter adds B over every m and refuses past [`MAX_SUM_BITS`], at the set
/// that passes it (a family charges every set: bits · (degree + 1) · D).
///
/// **Algebraic numbers.** A tower number v of degree D has a minimal
/// polynomial of degree D with coefficients of about D · bits(v) bits;
/// isolating and refining its roots (and those of p(x²) for √v) costs about
/// the cube of that. The minimisers of a rational function f of u are roots
/// of the numerator of f′. The meter adds bits × D² (or bits(f) ·
/// (degree + 1)²) before each, and refuses past [`MAX_ALGEBRAIC_WORK`].
///
/// ```
/// use redimu::algebra::{budget::WorkMeter, Surd};
/// use num_rational::BigRational;
/// let mut m = WorkMeter::default();
/// // 2^70000: a 70001-bit rational determinant, charged twice.
/// let big = Surd::Rat(BigRational::from_integer(num_bigint::BigInt::from(1) << 70000usize));
/// assert!(m.charge(&big).is_ok());
/// assert!(m.charge(&big).unwrap_err().contains("work budget"));
/// ```
#[derive(Clone, Debug, Default)]
pub struct WorkMeter {
    sum_bits: u64,
    algebraic: u64,
}

impl WorkMeter {
    /// Charges one distinct determinant `det` of a fixed array.
    pub fn charge(&mut self, det: &Surd) -> std::result::Result<(), String> {
        let d = 1u64 << det.depth().min(32);
        self.add(surd_size(det).bits.saturating_mul(d))
    }
    /// Charges one determinant of a family (an α-ring element, every set:
    /// equal ones are not sought): bits · (degree + 1) · D over its four parts.
    pub fn charge_alpha(&mut self, det: &AlphaPoly<Surd>) -> std::result::Result<(), String> {
        let mut units = 0u64;
        for p in det.parts() {
            let z = poly_size(p);
            let d = p.coeffs().iter().map(Surd::depth).max().unwrap_or(0);
            units = units.saturating_add(
                z.bits
                    .saturating_mul(z.degree as u64 + 1)
                    .saturating_mul(1 << d.min(32)),
            );
        }
        self.add(units)
    }
    fn add(&mut self, units: u64) -> std::result::Result<(), String> {
        self.sum_bits = self.sum_bits.saturating_add(units);
        if self.sum_bits > MAX_SUM_BITS {
            return Err(work_over(
                format!(
                    "the exact E_R² sums would hold over {} bits (distinct det G_S)",
                    self.sum_bits
                ),
                MAX_SUM_BITS,
                "bits",
            ));
        }
        Ok(())
    }
    fn add_algebraic(&mut self, work: u64, what: String) -> std::result::Result<(), String> {
        self.algebraic = self.algebraic.saturating_add(work);
        if self.algebraic > MAX_ALGEBRAIC_WORK {
            return Err(work_over(
                format!("{what}, {} bits × degree² so far", self.algebraic),
                MAX_ALGEBRAIC_WORK,
                "bits × degree²",
            ));
        }
        Ok(())
    }
    /// Charges a tower number `v` of depth ≥ 1 before it is made a real
    /// algebraic number: bits(v) · D².
    pub fn check_tower_value(&mut self, v: &Surd) -> std::result::Result<(), String> {
        if v.depth() == 0 {
            return Ok(());
        }
        let d = 1u64 << v.depth().min(32);
        let bits = surd_size(v).bits;
        self.add_algebraic(
            bits.saturating_mul(d * d),
            format!("the exact E_R² is a number of degree {d} with {bits}-bit coordinates"),
        )
    }
    /// Charges E_R² = `f`(u) before its minimisers are sought:
    /// bits(f) · (degree + 1)².
    pub fn check_minimizer(&mut self, f: &RatFunc<super::Q>) -> std::result::Result<(), String> {
        let z = ratfunc_q_size(f);
        if z.degree == 0 {
            return Ok(());
        }
        let k = z.degree as u64 + 1;
        self.add_algebraic(
            z.bits.saturating_mul(k * k),
            format!(
                "the exact E_R²(u) has degree {} and {}-bit coefficients",
                z.degree, z.bits
            ),
        )
    }
}

impl WorkMeter {
    /// Charges E_R² = `f`(u) with tower coefficients (depth L) before its minimisers are
    /// sought ([`crate::analyses::minimize_tower`]), or refuses without charging: the norm down to Q multiplies degree and bits by 2^L, so bits(f) · 2^L ·
    /// (2^L (degree + 1))², the rule of [`WorkMeter::check_minimizer`] on the norm.
    pub fn check_tower_minimizer(&mut self, f: &RatFunc<Surd>) -> std::result::Result<(), String> {
        let z = ratfunc_size(f);
        let depth = f
            .numer()
            .coeffs()
            .iter()
            .chain(f.denom().coeffs())
            .map(Surd::depth)
            .max()
            .unwrap_or(0);
        let l = 1u64 << depth.min(16);
        let k = l.saturating_mul(z.degree as u64 + 1);
        // Charged only when within the budget: a refused minimiser is skipped, and the
        // work after it is still metered from what was really done.
        let mut trial = self.clone();
        trial.add_algebraic(
            z.bits.saturating_mul(l).saturating_mul(k.saturating_mul(k)),
            format!(
                "the exact E_R²(u) has degree {}, {}-bit coefficients and {} level(s) of square roots",
                z.degree, z.bits, depth
            ),
        )?;
        *self = trial;
        Ok(())
    }
}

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

/// The size of a rational function over Q.
pub fn ratfunc_q_size(f: &RatFunc<super::Q>) -> Size {
    let p = |p: &Poly<super::Q>| {
        p.coeffs().iter().fold(
            Size {
                bits: 0,
                degree: p.degree().unwrap_or(0),
            },
            |s, c| {
                s.max(Size {
                    bits: rational_bits(&c.0),
                    degree: 0,
                })
            },
        )
    };
    p(f.numer()).max(p(f.denom()))
}
