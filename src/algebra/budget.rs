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

/// Magnitude of the integer exponent of `^` (`2^1000`, `u^-3`); sizes past it are
/// refused by the bits and degree caps besides.
pub const MAX_EXPONENT: i64 = 1000;

/// Bytes of a file a user gives: an array file, a claims file and the array files it names
/// (`array::file::read_user_file`).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Work budget of one exact accuracy report: the bits of its exact E_R(n,m)²
/// sums before they are reduced, over every m (see [`WorkMeter`]).
pub const MAX_SUM_BITS: u64 = 1 << 17;

/// Work budget of the values of one report made real algebraic numbers, over every
/// m, in work units of about 1 ms each on the machine of `docs/robustness.md`: the
/// cost models of [`WorkMeter`], fitted to a grid of measured inputs there.
pub const MAX_ALGEBRAIC_WORK: u64 = 20_000;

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
/// **Algebraic numbers**, in work units (about 1 ms each, measured on a grid of
/// (bits, degree) in `docs/robustness.md`), charged before each step of the
/// minimiser and of a square root, from the sizes it is about to work on, and
/// refused past [`MAX_ALGEBRAIC_WORK`]:
/// * the roots of the numerator of f′ (degree D ≤ 2d − 1 and B ≤ 2b + 2·log₂(d + 1)
///   bits for f of degree d with b-bit coefficients; their isolation by Descartes' rule and
///   the search for factors of degree 1 and 2, which refines to about 2B bits):
///   B²·D³ / 6·10⁶ ([`Self::check_minimizer`], [`MINIMIZER_DIVISOR`]);
/// * f(θ) at each critical point θ of degree k, for f with b-bit coefficients (k + 1
///   resultants and the roots of a polynomial of degree k with about k·b-bit
///   coefficients): b^1.75·k⁵ / 1.25·10⁵ ([`Self::check_value_at`]);
/// * √v for v of degree k with β-bit coefficients (the roots of p(x²), degree 2k):
///   β²·(2k)³ / 7.7·10⁵ ([`Self::check_sqrt`]); a tower number of tower degree D with
///   b-bit coordinates is charged so, with k = D and β = D·b, before its minimal
///   polynomial and root ([`Self::check_tower_value`]).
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
#[derive(Clone, Debug)]
pub struct WorkMeter {
    sum_bits: u64,
    algebraic: u64,
    max_sum_bits: u64,
    max_algebraic: u64,
    sets: f64,
    max_sets: u64,
    place: Option<String>,
    refusal: Option<String>,
    clock: Option<fn() -> f64>,
    trace: Vec<TracedCharge>,
}

/// One charge of a traced meter ([`WorkMeter::traced`]): the model that made it, the
/// units it charged, and the caller's clock when it was charged and when its step ended
/// ([`WorkMeter::step_done`]); for measuring the models against the time of their step
/// (`examples/set_work_grid.rs`), never read by an analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct TracedCharge {
    /// The model: `"alpha_sum"`, `"tower_minimizer"` or `"quotient_sum"`.
    pub model: &'static str,
    /// The units charged (before rounding up).
    pub units: f64,
    /// The sizes the charge was computed from, as a refusal would name them.
    pub what: String,
    /// The clock at the charge.
    pub start: f64,
    /// The clock at the end of the step it charged, once [`WorkMeter::step_done`] ran.
    pub end: Option<f64>,
}

impl Default for WorkMeter {
    /// The meter of the documented budget.
    fn default() -> Self {
        WorkMeter {
            sum_bits: 0,
            algebraic: 0,
            max_sum_bits: MAX_SUM_BITS,
            max_algebraic: MAX_ALGEBRAIC_WORK,
            sets: 0.0,
            max_sets: MAX_SET_WORK,
            place: None,
            refusal: None,
            clock: None,
            trace: Vec::new(),
        }
    }
}

impl WorkMeter {
    /// A meter that counts but never refuses: for measuring the cost of inputs past
    /// the budget (benches, `docs/robustness.md`), never for a user's input.
    pub fn unlimited() -> Self {
        WorkMeter {
            max_sum_bits: u64::MAX,
            max_algebraic: u64::MAX,
            max_sets: u64::MAX,
            ..WorkMeter::default()
        }
    }
    /// This meter, recording each charge of the α-field sum, of the tower minimiser and
    /// of a fixed array's quotients ([`Self::check_quotient_sum`]) with the time of `clock` (seconds) at the charge and at the end of its step
    /// ([`Self::trace`]): for measurement only.
    pub fn traced(self, clock: fn() -> f64) -> Self {
        WorkMeter {
            clock: Some(clock),
            ..self
        }
    }
    /// The charges recorded by a meter of [`Self::traced`], in order.
    pub fn trace(&self) -> &[TracedCharge] {
        &self.trace
    }
    fn record(&mut self, model: &'static str, units: f64, what: &str) {
        if let Some(clock) = self.clock {
            self.trace.push(TracedCharge {
                model,
                units,
                what: what.to_string(),
                start: clock(),
                end: None,
            });
        }
    }
    /// Marks the end of the step of every open charge of `model` (a traced meter only).
    pub fn step_done(&mut self, model: &'static str) {
        if let Some(clock) = self.clock {
            let now = clock();
            for c in self.trace.iter_mut().filter(|c| c.model == model) {
                c.end.get_or_insert(now);
            }
        }
    }
    /// This meter with an algebraic budget of `units` instead of
    /// [`MAX_ALGEBRAIC_WORK`]: for measuring inputs a little past the budget in bounded
    /// time (`examples/set_work_grid.rs`), never for a user's input.
    pub fn with_algebraic_limit(self, units: u64) -> Self {
        WorkMeter {
            max_algebraic: units,
            ..self
        }
    }
    /// The meter of an input at `place` (a file's line, or the file as a whole),
    /// which a refusal names first.
    pub fn at(self, place: String) -> Self {
        WorkMeter {
            place: Some(place),
            ..self
        }
    }
    /// The place of [`Self::at`].
    pub fn place(&self) -> Option<&str> {
        self.place.as_deref()
    }
    /// The work charged so far: (bits of sums, algebraic units).
    pub fn charged(&self) -> (u64, u64) {
        (self.sum_bits, self.algebraic)
    }
    /// Sets the bits of sums charged so far to `bits` and returns what they were: a sum
    /// of its own (the exact E_R² of an array a search made, which has the budget of one
    /// report's sums) is charged from 0 and the run's are put back after it, while its
    /// set work stays on the run's counter.
    pub fn swap_sum_bits(&mut self, bits: u64) -> u64 {
        std::mem::replace(&mut self.sum_bits, bits)
    }
    /// Charges one distinct determinant `det` of a fixed array.
    pub fn charge(&mut self, det: &Surd) -> std::result::Result<(), String> {
        let d = 1u64 << det.depth().min(32);
        self.add(surd_size(det).bits.saturating_mul(d))
    }
    /// Charges one determinant of a family (an α-ring element, every set:
    /// equal ones are not sought): bits · (degree + 1) · D over its four parts.
    pub fn charge_alpha(&mut self, det: &AlphaPoly<Surd>) -> std::result::Result<(), String> {
        self.add(alpha_poly_bits(det))
    }
    fn add(&mut self, units: u64) -> std::result::Result<(), String> {
        self.sum_bits = self.sum_bits.saturating_add(units);
        if self.sum_bits > self.max_sum_bits {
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
    fn add_algebraic(&mut self, work: f64, what: String) -> std::result::Result<(), String> {
        // Saturating: a model value past u64 is past every budget.
        let work = if work.is_finite() && work < u64::MAX as f64 {
            work.ceil() as u64
        } else {
            u64::MAX
        };
        self.algebraic = self.algebraic.saturating_add(work);
        if self.algebraic > self.max_algebraic {
            let why = work_over(
                format!("{what}: {} units so far", self.algebraic),
                self.max_algebraic,
                "units of about 1 ms",
            );
            self.refusal = Some(why.clone());
            return Err(why);
        }
        Ok(())
    }
    /// The refusal of the last charge past the budget, if one was refused: for a
    /// caller whose charge ran inside a computation that reports only that it stopped.
    pub fn refusal(&self) -> Option<&str> {
        self.refusal.as_deref()
    }
    /// Charges a tower number `v` of depth ≥ 1 before it is made a real algebraic
    /// number and its square root is taken: [`Self::check_sqrt`]'s model with k = D,
    /// β = D·bits(v).
    pub fn check_tower_value(&mut self, v: &Surd) -> std::result::Result<(), String> {
        if v.depth() == 0 {
            return Ok(());
        }
        let d = 1u64 << v.depth().min(32);
        let bits = surd_size(v).bits;
        self.add_algebraic(
            sqrt_model(d as f64 * bits as f64, d as f64),
            format!("the exact E_R² is a number of degree {d} with {bits}-bit coordinates"),
        )
    }
    /// Charges the roots of the numerator of f′, before the critical points of
    /// E_R² = `f`(u) are sought: B²·D³ / [`MINIMIZER_DIVISOR`], with the sizes of N′D − ND′ for
    /// f = N/D of degree d and b-bit coefficients bounded without computing it
    /// (D = 2d − 1, B = 2b + 2·log₂(d + 1)).
    pub fn check_minimizer(&mut self, f: &RatFunc<super::Q>) -> std::result::Result<(), String> {
        let z = ratfunc_q_size(f);
        if z.degree == 0 {
            return Ok(());
        }
        self.add_algebraic(
            minimizer_work(z.degree, z.bits),
            format!(
                "the exact E_R²(u) has degree {} and {}-bit coefficients",
                z.degree, z.bits
            ),
        )
    }
    /// Charges f(θ) at a critical point θ of degree k: b^1.75·k⁵ / 1.25·10⁵ for `f`
    /// with b-bit coefficients. A refusal charges nothing: the minimiser then encloses
    /// f(θ) instead ([`crate::analyses::minimize`]).
    pub fn check_value_at(
        &mut self,
        f: &RatFunc<super::Q>,
        theta: &super::RealAlg,
    ) -> std::result::Result<(), String> {
        let b = ratfunc_q_size(f).bits as f64;
        let k = theta.degree();
        if k <= 1 {
            return Ok(());
        }
        self.try_algebraic(
            b.powf(1.75) * (k as f64).powi(5) / 1.25e5,
            format!("E_R²(u) with {b}-bit coefficients at a critical point of degree {k}"),
        )
    }
    /// Charges √v: β²·(2k)³ / 7.7·10⁵ for v of degree k with β-bit coefficients. A
    /// refusal charges nothing: the report then encloses √v instead.
    pub fn check_sqrt(&mut self, v: &super::RealAlg) -> std::result::Result<(), String> {
        let k = v.degree();
        if k <= 1 {
            return Ok(());
        }
        let beta = q_poly_size(v.poly()).bits;
        self.try_algebraic(
            sqrt_model(beta as f64, k as f64),
            format!("the square root of a number of degree {k} with {beta}-bit coefficients"),
        )
    }
    /// [`Self::add_algebraic`] when it stays within the budget; otherwise nothing is
    /// charged and no refusal is recorded (the caller takes a cheaper route).
    fn try_algebraic(&mut self, work: f64, what: String) -> std::result::Result<(), String> {
        let mut trial = self.clone();
        trial.add_algebraic(work, what)?;
        *self = trial;
        Ok(())
    }
}

impl WorkMeter {
    /// Charges one part of the α-field sum of a family's E_R² before it is formed
    /// (`RatFunc::sum_coprime_with` over the tower): for its terms with distinct
    /// denominators, T = Σ degree and B = Σ bits (numerator or denominator, the larger),
    /// the product of the pairwise sum is of degree about T with B-bit coordinates, each
    /// of its about T² coefficient products in a tower of degree D = 2^L:
    /// T²·B·3^L / [`ALPHA_SUM_DIVISOR`] work units (the exponent of B fitted: the sums
    /// measured grew with it far more slowly than B², `docs/robustness.md`).
    pub fn check_alpha_sum(&mut self, terms: &[RatFunc<Surd>]) -> std::result::Result<(), String> {
        let (t, b, l) = alpha_sum_size(terms);
        let work = alpha_sum_model(t, b, l);
        let what = format!(
            "the exact E_R² sum over the common denominator would have degree {t} in u, \
             {b}-bit coordinates and {l} level(s) of square roots"
        );
        self.record("alpha_sum", work, &what);
        self.add_algebraic(work, what)
    }
}

/// (T, B, L) of [`WorkMeter::check_alpha_sum`]: total degree and bits over the
/// distinct denominators, and the depth of the tower.
pub fn alpha_sum_size(terms: &[RatFunc<Surd>]) -> (u64, u64, usize) {
    let mut seen: Vec<&Poly<Surd>> = Vec::new();
    let (mut t, mut b, mut l) = (0u64, 0u64, 0usize);
    for f in terms.iter().filter(|f| !f.numer().is_zero()) {
        l = f
            .numer()
            .coeffs()
            .iter()
            .chain(f.denom().coeffs())
            .map(Surd::depth)
            .fold(l, usize::max);
        if seen.contains(&f.denom()) {
            continue;
        }
        seen.push(f.denom());
        let z = ratfunc_size(f);
        t = t.saturating_add(z.degree as u64);
        b = b.saturating_add(z.bits);
    }
    (t, b, l)
}

/// The model of [`WorkMeter::check_alpha_sum`].
pub fn alpha_sum_model(t: u64, b: u64, l: usize) -> f64 {
    (t as f64).powi(2) * b as f64 * 3f64.powi(l.min(64) as i32) / ALPHA_SUM_DIVISOR
}

/// The divisor of [`WorkMeter::check_alpha_sum`]'s model T²·B·3^L: the smallest ratio
/// of model to measured milliseconds of CPU was 5750 on nine sums (0.2–3.4 s) of
/// `tests/data/budget/input_md_15.toml` and of six variants of it (`docs/robustness.md`),
/// so the charge is at or over the measured time on all nine (by 1.0 to 29); it was
/// T²·B²·3^L / 8·10⁶, under the time on five of the nine, by up to 17 times.
pub const ALPHA_SUM_DIVISOR: f64 = 5500.0;

/// The divisor of [`WorkMeter::check_minimizer`]'s model B²·D³: fitted to the
/// Descartes isolation and the reduction of the critical points of
/// `tests/data/families/6S_tetra.toml` (m = 3 … 6; `docs/robustness.md`); it was
/// 1.2·10⁶ for the Sturm isolation.
pub const MINIMIZER_DIVISOR: f64 = 6e6;

/// The model of √v: β²·(2k)³ / 7.7·10⁵ work units.
fn sqrt_model(beta: f64, k: f64) -> f64 {
    beta * beta * (2.0 * k).powi(3) / 7.7e5
}

/// The size of a polynomial over Q.
pub fn q_poly_size(p: &Poly<super::Q>) -> Size {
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
}

impl WorkMeter {
    /// Charges E_R² = `f`(u) with tower coefficients (depth L) before its minimisers are
    /// sought ([`crate::analyses::minimize_tower`]), or refuses without charging. The
    /// norm down to Q multiplies degree and bits by 2^L, so [`Self::check_minimizer`]'s
    /// model B²·D³ / 1.2·10⁶ is taken with D = 2·2^L·d − 1 and B = 2·2^L·b +
    /// 2·log₂(2^L(d + 1)), times [`TOWER_MINIMIZER_FACTOR`] for the resultants over the
    /// tower (fitted on the grid of `docs/robustness.md`).
    pub fn check_tower_minimizer(&mut self, f: &RatFunc<Surd>) -> std::result::Result<(), String> {
        let z = ratfunc_size(f);
        if z.degree == 0 {
            return Ok(());
        }
        let depth = f
            .numer()
            .coeffs()
            .iter()
            .chain(f.denom().coeffs())
            .map(Surd::depth)
            .max()
            .unwrap_or(0);
        // Charged only when within the budget: a refused minimiser is skipped, and the
        // work after it is still metered from what was really done.
        let work = tower_minimizer_work(z.degree, z.bits, depth);
        let what = format!(
            "the exact E_R²(u) has degree {}, {}-bit coefficients and {} level(s) of square roots",
            z.degree, z.bits, depth
        );
        let mut trial = self.clone();
        trial.record("tower_minimizer", work, &what);
        trial.add_algebraic(work, what)?;
        *self = trial;
        Ok(())
    }

    /// Refuses, before E_R² = `x` (an α-field element) is put in t = tan(α/2)
    /// ([`crate::algebra::Alpha::in_half_tan`], whose gcds over the tower are themselves
    /// costly), a minimiser whose function of t would be past the budget, charging
    /// nothing: each part a(u) of degree d becomes a function of t of degree at most
    /// 2d + 4, and their sum at most the sum of those degrees with the sum of the bits,
    /// so the minimiser's own model ([`Self::check_minimizer`],
    /// [`Self::check_tower_minimizer`]) is taken at that size (an estimate of the size of
    /// the function of t, not a bound of it; the real charge comes after, on the
    /// function itself).
    pub fn check_half_tan(
        &mut self,
        x: &crate::algebra::Alpha<Surd>,
    ) -> std::result::Result<(), String> {
        let (mut degree, mut bits, mut depth) = (0usize, 0u64, 0usize);
        for p in x.parts().iter().filter(|p| !super::Ring::is_zero(*p)) {
            let z = ratfunc_size(p);
            degree += 2 * z.degree + 4;
            bits += z.bits;
            depth = depth.max(
                p.numer()
                    .coeffs()
                    .iter()
                    .chain(p.denom().coeffs())
                    .map(Surd::depth)
                    .max()
                    .unwrap_or(0),
            );
        }
        let work = if depth == 0 {
            minimizer_work(degree, bits)
        } else {
            tower_minimizer_work(degree, bits, depth)
        };
        let mut trial = self.clone();
        trial.add_algebraic(
            work,
            format!(
                "the exact E_R² in t = tan(α/2) would have degree about {degree}, \
                 {bits}-bit coefficients and {depth} level(s) of square roots"
            ),
        )
    }
}

/// The minimiser's model on E_R² of `degree` in its variable with `bits`-bit
/// coefficients over Q: B²·D³ / [`MINIMIZER_DIVISOR`] with D = 2d − 1 (the numerator of
/// f′) and B = 2b + 2⌈log₂(d + 1)⌉.
pub fn minimizer_work(degree: usize, bits: u64) -> f64 {
    let d = (2 * degree).saturating_sub(1) as f64;
    let b = 2.0 * bits as f64 + 2.0 * ((degree + 1) as f64).log2().ceil();
    b * b * d * d * d / MINIMIZER_DIVISOR
}

/// The tower minimiser's model ([`WorkMeter::check_tower_minimizer`]) at `depth` levels
/// of square roots: the rational model with degree and bits times 2^L, times
/// [`TOWER_MINIMIZER_FACTOR`].
pub fn tower_minimizer_work(degree: usize, bits: u64, depth: usize) -> f64 {
    let l = f64::from(1u32 << depth.min(16));
    let d = 2.0 * l * degree as f64 - 1.0;
    let b = 2.0 * l * bits as f64 + 2.0 * (l * (degree + 1) as f64).log2().ceil();
    TOWER_MINIMIZER_FACTOR * b * b * d * d * d / 1.2e6
}

/// How much dearer the minimiser over a tower is than the rational one on the norm
/// of its E_R² (one resultant over the tower, interpolated, then its norm): refitted
/// on the four minimisers of the grid of `docs/robustness.md` (`tests/data/tower_family.toml`
/// at m = 0, 1, 2 and a pyramid with a fixed axis over Q(√2, √3)), where the charge is 1.9
/// to 11 times the CPU time; 150 before the Descartes isolation.
pub const TOWER_MINIMIZER_FACTOR: f64 = 40.0;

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
    q_poly_size(f.numer()).max(q_poly_size(f.denom()))
}

/// Work budget of the set analyses of one command run (the exact reliability, the
/// exact detection/isolation, the exact E_R over failed parts, the parity analysis at
/// an exact angle), in work units of about 1 ms each on the machine of
/// `docs/robustness.md`: the cost models of [`WorkMeter::check_sweep`] and the
/// charges after it, fitted to measured inputs there. One counter for all of them,
/// beside the two of the accuracy report, on the one meter of the run.
pub const MAX_SET_WORK: u64 = 10_000;

/// Work budget of one float computation of a command run, a search over the sphere
/// (`optimize`) or a Monte Carlo study (`--simulate`), in work units of about 1 ms each
/// on the machine of `docs/robustness.md`: estimated from the options and the array
/// before the work starts, by the cost models of
/// [`crate::analyses::design::search_work`] and
/// [`crate::analyses::parity_float::simulation_work`], fitted to measured inputs there.
pub const MAX_FLOAT_WORK: u64 = 30_000;

/// Sets of the exact sweep per work unit at tower degree 1 and coordinates of one
/// 64-bit word ([`WorkMeter::check_sweep`]; measured in `docs/robustness.md`).
pub const SWEEP_SET_WORDS_PER_UNIT: f64 = 300.0;

/// Coordinate operations of the exact elimination per work unit
/// ([`WorkMeter::check_fdi`]): the most time per operation on the grid of
/// `docs/robustness.md` (k = 1 … 4 failures of 8, 12 and 16 sensors, rational and
/// surd entries) was 3.2 µs (k ≤ 3 of 8 sensors over Q(√2, √3)), so 300 operations a
/// unit of 1 ms charge at or above it.
pub const FDI_OPS_PER_UNIT: f64 = 300.0;

/// The power of D and the divisor of [`WorkMeter::check_angles`]'s model
/// ([`angles_model`]) for k = 1, 2 and 4 conjugates: fitted in `docs/robustness.md` ("The
/// angles where a set loses rank"), the least divisor over the sets measured, so that the
/// charge is at or above the CPU time of every one (the time grew about as D² for k = 1,
/// D⁴ for k = 2 and D⁶ or more for k = 4, D = 2^depth).
pub const ANGLES_FIT: [(u32, i32, f64); 3] = [(1, 2, 1.2e4), (2, 4, 1.9e6), (4, 6, 5.5e5)];

/// The polynomial whose roots in (0, 1) [`crate::algebra::alpha_zeros::quadrant_zeros`]
/// seeks for a nonzero α-ring element `det` whose parts have degree d and b-bit
/// coefficients, by its size, without forming it: (k, its degree and bits, the tower
/// depth), k the number of distinct conjugates x(±s, ±c): k = 1 for a function of u alone
/// (det itself: degree d, b bits); k = 2 when det is fixed by (s, c) → (−s, −c) (parts in
/// 1 and sc only, as every Gram determinant of rows that change sign with (s, c)): the
/// norm is the square of x·x(c → −c), whose square-free part has degree 2(d + 1) and about
/// 2b + 8 bits; otherwise k = 4, the norm of degree 4(d + 1) and about 4b + 8 bits.
pub fn angles_size(det: &AlphaPoly<Surd>) -> (u32, Size, usize) {
    let (z, depth) = alpha_poly_size(det);
    let p = det.parts();
    let k: u32 = if det.is_even() {
        1
    } else if p[1].is_zero() && p[2].is_zero() {
        2
    } else {
        4
    };
    let size = if k == 1 {
        z
    } else {
        Size {
            degree: (k as usize).saturating_mul(z.degree.saturating_add(1)),
            bits: u64::from(k).saturating_mul(z.bits).saturating_add(8),
        }
    };
    (k, size, depth)
}

/// [`WorkMeter::check_angles`]'s units for the polynomial of [`angles_size`]:
/// 0.2 + D^e·B²·D_N³ / c for degree D_N and B bits over a tower of degree D = 2^depth,
/// (e, c) of [`ANGLES_FIT`] for its k.
pub fn angles_model(k: u32, z: Size, depth: usize) -> f64 {
    let (_, e, c) = ANGLES_FIT
        .iter()
        .copied()
        .find(|f| f.0 == k)
        .unwrap_or(ANGLES_FIT[2]);
    let d = f64::from(1u32 << depth.min(16));
    let (dn, b) = (z.degree as f64, z.bits as f64);
    0.2 + d.powi(e) * b * b * dn * dn * dn / c
}

/// Coordinate operations per work unit of the parity analysis at an exact angle
/// ([`WorkMeter::check_parity_at`], of [`parity_at_op_cost`] each; fitted on the grid
/// of `docs/robustness.md`, every row of 5S and 6S charged above its CPU time).
pub const PARITY_OPS_PER_UNIT: f64 = 500.0;

/// The units [`WorkMeter::check_parity_at`] adds to every charge: the analysis at
/// generic α that precedes the one at the angle (relations, generic basis, float
/// check), whose work is fixed for the paper's systems and took at most 12 ms of CPU
/// time on the grid of `docs/robustness.md` (5S, 6S).
pub const PARITY_AT_BASE_UNITS: f64 = 20.0;

/// What the tower numbers of a computation use, for [`parity_at_op_cost`]: the levels
/// (bit i − 1 for the level of depth i), those of them whose radicand is not rational,
/// and the largest bits of a rational coordinate ([`Self::add`]).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TowerUse {
    /// The levels used.
    pub levels: u64,
    /// The levels used whose radicand is itself a tower number, not a rational.
    pub irrational: u64,
    /// The largest bits of a rational coordinate.
    pub bits: u64,
}

impl TowerUse {
    /// Adds the levels of `x`, with those of the radicands of its levels, and the bits
    /// of its rational coordinates and of those radicands.
    pub fn add(&mut self, x: &Surd) {
        match x.top_parts() {
            None => self.bits = self.bits.max(x.as_rational().map_or(0, rational_bits)),
            Some((a, b, d)) => {
                let bit = 1u64 << (x.depth() - 1).min(63);
                if self.levels & bit == 0 {
                    self.levels |= bit;
                    if d.as_rational().is_none() {
                        self.irrational |= bit;
                    }
                    self.add(&d);
                }
                self.add(&a);
                self.add(&b);
            }
        }
    }
}

/// The cost of one coordinate operation of the parity analysis at an exact angle,
/// for the L levels of the tower used by the entries of H at the angle (`h`, with
/// their radicands; [`TowerUse`]) and b the bits of their largest rational coordinate,
/// R the levels used by u, s and c (`angle`) over a radicand that is not rational:
/// D^(5/4)·w·(1 + w/16) for D = 2^L coordinates and w = 1 + 2^R·b/64 words.
/// The entries of H at the angle lie in T_H·{1, s, c, sc}, D coordinates used (not
/// the 2^depth of the whole tower, whose other levels the elements skip); a product
/// costs between D and D² coordinate operations as the elements are sparse, and
/// D^(5/4) is what the grid fitted; an inverse goes through the norm of each level,
/// which over a radicand of the angle that is not rational (u ∈ Q(√5), say) doubles
/// the bits of the level below (2^R·b), over a rational one reduces to rationals of
/// the bits already counted (the array's own levels carry small constants, not the
/// bits of u); and w + w²/16 is a linear part (copies, sums) and products of w-word
/// numbers. Measured on the grid of `docs/robustness.md` (1-bit to 2029-bit u, one to
/// four levels).
pub fn parity_at_op_cost(h: &TowerUse, angle: &TowerUse) -> f64 {
    let d = 2f64.powi(h.levels.count_ones() as i32);
    let w = 1.0 + 2f64.powi(angle.irrational.count_ones() as i32) * h.bits as f64 / 64.0;
    d.powf(1.25) * w * (1.0 + w / 16.0)
}

/// The null-space operations of the exact detection and isolation for each
/// (k, C(n, k)) of `sizes`: (C(n, k) + C(n, k)(C(n, k) − 1)/2) · (2k)².
pub fn fdi_null_space_ops(sizes: &[(usize, u64)]) -> f64 {
    sizes
        .iter()
        .map(|&(k, c)| {
            let (c, k2) = (c as f64, (2 * k) as f64);
            (c + c * (c - 1.0) / 2.0) * k2 * k2
        })
        .sum()
}

/// The cost of one arithmetic operation on the tower number `x`, in coordinate
/// operations: D²·(1 + b/64)² for D = 2^depth rational coordinates of b bits (a
/// product multiplies every pair of coordinates, each a product of b-bit numbers).
pub fn surd_op_cost(x: &Surd) -> f64 {
    let d = f64::from(1u32 << x.depth().min(16));
    let words = 1.0 + surd_size(x).bits as f64 / 64.0;
    d * d * words * words
}

/// The cost of one operation on the α-field element `x` (four parts, each a
/// rational function of u over the tower): 16·(d + 1)²·D²·(1 + b/64)² for parts of
/// degree d with b-bit coefficients at tower degree D.
pub fn alpha_op_cost(x: &crate::algebra::Alpha<Surd>) -> f64 {
    let (z, depth) = alpha_size(x);
    alpha_size_op_cost(z, depth)
}

/// [`alpha_op_cost`] of an element of size `z` over a tower of depth `depth`.
pub fn alpha_size_op_cost(z: Size, depth: usize) -> f64 {
    let d = f64::from(1u32 << depth.min(16));
    let words = 1.0 + z.bits as f64 / 64.0;
    let deg = z.degree as f64 + 1.0;
    16.0 * deg * deg * d * d * words * words
}

/// The size of an α-field element over its four parts (numerators and denominators)
/// and the depth of the tower its coefficients live in.
pub fn alpha_size(x: &crate::algebra::Alpha<Surd>) -> (Size, usize) {
    let (mut z, mut depth) = (Size::default(), 0usize);
    for p in x.parts() {
        z = z.max(ratfunc_size(p));
        depth = depth.max(poly_depth(p.numer())).max(poly_depth(p.denom()));
    }
    (z, depth)
}

/// The size of an α-ring element over its four parts, and the depth of its tower.
pub fn alpha_poly_size(x: &AlphaPoly<Surd>) -> (Size, usize) {
    x.parts().iter().fold((Size::default(), 0), |(z, l), p| {
        (z.max(poly_size(p)), l.max(poly_depth(p)))
    })
}

/// The depth of the tower the coefficients of `p` live in.
pub fn poly_depth(p: &Poly<Surd>) -> usize {
    p.coeffs().iter().map(Surd::depth).max().unwrap_or(0)
}

/// The bits a sum of fractions gains from one denominator of a family or of parts
/// (every set charged, equal ones not sought): bits · (degree + 1) · D over the four
/// parts of `det`, for parts of that degree and bits at tower degree D.
pub fn alpha_poly_bits(det: &AlphaPoly<Surd>) -> u64 {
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
    units
}

impl WorkMeter {
    /// The set work charged so far (units of about 1 ms, rounded up).
    pub fn set_work(&self) -> u64 {
        if self.sets < u64::MAX as f64 {
            self.sets.ceil() as u64
        } else {
            u64::MAX
        }
    }

    /// The set work charged so far, unrounded (for the grids of `docs/robustness.md`).
    pub fn set_work_units(&self) -> f64 {
        self.sets
    }

    /// Adds `work` units (a fraction of one kept: many small charges add up) and
    /// refuses past the budget, naming `what`.
    fn add_sets(&mut self, work: f64, what: String) -> std::result::Result<(), String> {
        // A model value that is not a finite number is past every budget.
        self.sets += if work.is_finite() {
            work
        } else {
            f64::INFINITY
        };
        if self.set_work() > self.max_sets {
            let why = work_over(
                format!("{what}: {} units so far", self.set_work()),
                MAX_SET_WORK,
                "units of about 1 ms",
            );
            self.refusal = Some(why.clone());
            return Err(why);
        }
        Ok(())
    }

    /// Charges `sets` sets of an exact sweep over integer tower coordinates
    /// ([`crate::analyses::exact_sweep`]: a few packed additions, det and tr adj of
    /// a 3×3 matrix, a tower number made of the result), before it runs:
    /// sets · D² · (1 + b/64) / [`SWEEP_SET_WORDS_PER_UNIT`] for D coordinates of b bits
    /// (the products of the closed-form det multiply every pair of coordinates; the
    /// time per set grew as the words of b on the grid of `docs/robustness.md`).
    pub fn check_sweep(
        &mut self,
        sets: u64,
        degree: usize,
        bits: u64,
    ) -> std::result::Result<(), String> {
        let d = degree as f64;
        let words = 1.0 + bits as f64 / 64.0;
        self.add_sets(
            sets as f64 * d * d * words / SWEEP_SET_WORDS_PER_UNIT,
            format!("{sets} sets of {degree} coordinate(s) of {bits} bits (exact sweep)"),
        )
    }

    /// Charges the exact angles at which one set of a family loses rank
    /// ([`crate::algebra::alpha_zeros::quadrant_zeros`]: the real roots in (0, 1) of the
    /// polynomial of [`angles_size`], degree D_N with B-bit coefficients over a tower of
    /// degree D = 2^L, with k distinct conjugates), before they are sought:
    /// 0.2 + D^e·B²·D_N³ / c units, e and c fitted for each k ([`ANGLES_FIT`]: D², D⁴, D⁶;
    /// the root search is the square-free part over the tower, its norm down to Q of
    /// degree D·D_N and the roots of both, and grew with D far faster than the old D²).
    pub fn check_angles(&mut self, det: &AlphaPoly<Surd>) -> std::result::Result<(), String> {
        let (k, z, depth) = angles_size(det);
        self.add_sets(
            angles_model(k, z, depth),
            format!(
                "the angles where a set of kept sensors loses rank (a polynomial of degree {} \
                 with {}-bit coefficients over {depth} level(s) of square roots)",
                z.degree, z.bits
            ),
        )
    }

    /// Charges the exact detection and isolation of n sensors from a parity matrix
    /// ([`crate::analyses::fdi`]), before it runs: for each (k, C(n, k)) of `sizes`,
    /// C(n, k) null spaces of k columns and C(n, k)(C(n, k) − 1)/2 of 2k columns, each
    /// (2k)² operations, and 3n² for the null space of Hᵀ (3 × n) that gave the parity
    /// matrix, of `op_cost` coordinate operations each ([`surd_op_cost`],
    /// [`alpha_op_cost`]), over [`FDI_OPS_PER_UNIT`]. The rows of the parity matrix do
    /// not enter: the time per null space did not grow with them (8, 12 and 16 sensors,
    /// 5 to 13 rows, on the grid of `docs/robustness.md`).
    pub fn check_fdi(
        &mut self,
        n: usize,
        sizes: &[(usize, u64)],
        op_cost: f64,
    ) -> std::result::Result<(), String> {
        let ops = 3.0 * (n as f64).powi(2) + fdi_null_space_ops(sizes);
        let kmax = sizes.iter().map(|s| s.0).max().unwrap_or(0);
        self.add_sets(
            ops * op_cost / FDI_OPS_PER_UNIT,
            format!("the exact detection and isolation of up to {kmax} failure(s) of {n} sensors"),
        )
    }

    /// Charges the parity analysis of n sensors at an exact angle (relations, basis,
    /// FDI of k = 1 … `kmax`, column index over the tower with s and c adjoined), before
    /// it runs: [`PARITY_AT_BASE_UNITS`] plus [`fdi_null_space_ops`] of `sizes` times
    /// `kmax`, of `op_cost` coordinate operations each ([`parity_at_op_cost`]), over
    /// [`PARITY_OPS_PER_UNIT`] (fitted to the whole analysis of 5S and 6S, the costliest
    /// of the paper's systems, at u of 1 to 2029 bits, rational and with square roots).
    pub fn check_parity_at(
        &mut self,
        n: usize,
        kmax: usize,
        sizes: &[(usize, u64)],
        op_cost: f64,
    ) -> std::result::Result<(), String> {
        let ops = fdi_null_space_ops(sizes) * kmax.max(1) as f64;
        self.add_sets(
            PARITY_AT_BASE_UNITS + ops * op_cost / PARITY_OPS_PER_UNIT,
            format!("the exact detection and isolation of up to {kmax} failure(s) of {n} sensors"),
        )
    }

    /// Refuses, before a sum over `sets` failure sets starts, when its estimate is past
    /// the budget, without charging it (the sum is charged as it runs, by
    /// [`Self::check_fraction_sum`]): with `bits` per denominator the i-th addition
    /// works on about i·bits bits, so Σ_{i ≤ sets} (1 + i·bits/64)² / 1.5·10⁴ ≥
    /// sets·(sets·bits/64)²/3 / 1.5·10⁴ units.
    pub fn check_fraction_sum_ahead(
        &self,
        what: &str,
        sets: u64,
        bits: u64,
    ) -> std::result::Result<(), String> {
        let c = sets as f64;
        let w = c * bits as f64 / 64.0;
        self.clone().add_sets(
            c * w * w / 3.0 / 1.5e4,
            format!("{what}: {sets} fractions of about {bits} bits each (estimated)"),
        )
    }

    /// Charges one fraction added to a sum over failure sets whose denominator has
    /// grown to `sum_bits` bits ([`alpha_poly_bits`] of each det so far; the E_R over
    /// failed parts, every set, equal ones not sought), before it is added: a product
    /// and a gcd of that size over the α-field, (1 + sum_bits/64)² word operations, 1.5·10⁴
    /// of them a unit (fitted on the grid of `docs/robustness.md`).
    pub fn check_fraction_sum(
        &mut self,
        what: &str,
        sum_bits: u64,
    ) -> std::result::Result<(), String> {
        let words = 1.0 + sum_bits as f64 / 64.0;
        self.add_sets(
            words * words / 1.5e4,
            format!("{what}: a sum of fractions with {sum_bits}-bit denominators so far"),
        )
    }
}

impl WorkMeter {
    /// Charges one relation v of a claims file before vᵀH is formed:
    /// [`super::relation_work::residual_model`] of the residual's size bounded from v and
    /// H ([`super::relation_work::residual_size`]).
    pub fn check_relation(
        &mut self,
        v: &[super::Alpha<Surd>],
        h: &super::Matrix<super::Alpha<Surd>>,
    ) -> std::result::Result<(), String> {
        let r = super::relation_work::residual_size(v, h);
        self.add_sets(
            super::relation_work::residual_model(&r),
            format!(
                "vᵀH (components of degree up to {} in u with up to {}-bit coefficients, \
                 {} level(s) of square roots)",
                r.degree, r.bits, r.depth
            ),
        )
    }

    /// Charges the common zeros of `xs` (a relation's vᵀH) before they are sought:
    /// [`super::relation_work::zeros_model`] of their sizes.
    pub fn check_zeros(&mut self, xs: &[super::Alpha<Surd>]) -> std::result::Result<(), String> {
        let (z, depth) = xs
            .iter()
            .map(alpha_size)
            .fold((Size::default(), 0), |(a, l), (b, m)| (a.max(b), l.max(m)));
        self.add_sets(
            super::relation_work::zeros_model(xs),
            format!(
                "where vᵀH vanishes (components of degree {} in u with {}-bit coefficients, \
                 {depth} level(s) of square roots)",
                z.degree, z.bits
            ),
        )
    }

    /// Charges the rank of `m` over the α-field before it is computed:
    /// [`super::relation_work::rank_model`].
    pub fn check_rank(
        &mut self,
        what: &str,
        m: &super::Matrix<super::Alpha<Surd>>,
    ) -> std::result::Result<(), String> {
        self.charge_row_reduction(
            "the rank of",
            what,
            m,
            super::relation_work::RANK_OPS_PER_UNIT,
        )
    }

    /// Charges a row reduction of an array's H (`m` = H or Hᵀ over the α-field: its
    /// rank, or its null space) before it runs: [`super::relation_work::row_reduction_ops`]
    /// over [`super::relation_work::H_RANK_OPS_PER_UNIT`].
    pub fn check_h_rank(
        &mut self,
        what: &str,
        m: &super::Matrix<super::Alpha<Surd>>,
    ) -> std::result::Result<(), String> {
        self.charge_row_reduction(
            "the row reduction of",
            what,
            m,
            super::relation_work::H_RANK_OPS_PER_UNIT,
        )
    }

    /// [`super::relation_work::row_reduction_ops`] of `m` over `ops_per_unit`, named
    /// "`step` `what` (rows × cols, entries of …)".
    fn charge_row_reduction(
        &mut self,
        step: &str,
        what: &str,
        m: &super::Matrix<super::Alpha<Surd>>,
        ops_per_unit: f64,
    ) -> std::result::Result<(), String> {
        let (z, depth) = super::relation_work::matrix_size(m);
        self.add_sets(
            super::relation_work::row_reduction_ops(m.rows(), m.cols(), z, depth) / ops_per_unit,
            format!(
                "{step} {what} ({} × {}, entries of degree {} with {}-bit coefficients)",
                m.rows(),
                m.cols(),
                z.degree,
                z.bits
            ),
        )
    }
}

/// The size of the entries of a family's H (α-ring elements) and the depth of their
/// tower: what [`WorkMeter::check_gram_det`] prices a set's determinant from.
pub fn alpha_poly_matrix_size(h: &super::Matrix<AlphaPoly<Surd>>) -> (Size, usize) {
    largest_entry(h, alpha_poly_size)
}

/// The largest [`Size`] and tower depth over the entries of `m`, each measured by `size`.
pub fn largest_entry<T: super::Ring>(
    m: &super::Matrix<T>,
    size: impl Fn(&T) -> (Size, usize),
) -> (Size, usize) {
    let (mut z, mut depth) = (Size::default(), 0usize);
    for i in 0..m.rows() {
        for j in 0..m.cols() {
            let (s, l) = size(m.get(i, j));
            z = z.max(s);
            depth = depth.max(l);
        }
    }
    (z, depth)
}

/// Coordinate operations of one product of α-ring elements of sizes `x` and `y` over a
/// tower of degree D = 2^`depth` whose coefficients have at most `dense` non-zero rational
/// coordinates on average ([`rows_density`]): 16·(d_x + 1)(d_y + 1)·[`tower_factor`]·[`product_words`]
/// (four parts by four, every pair of coefficients). Linear in the words: on the grid of
/// `docs/robustness.md` (families over Q of 3 to 16 rows, degree 1 to 32, 18 to 980 bits)
/// the time per product grew as the words, not their square.
pub fn alpha_poly_product_cost(x: Size, y: Size, depth: usize, dense: f64) -> f64 {
    let g = |z: Size| z.degree as f64 + 1.0;
    16.0 * g(x) * g(y) * tower_factor(depth, dense) * product_words(x.bits, y.bits)
}

/// The tower's factor of one product in [`alpha_poly_product_cost`]: the larger of √D and
/// D²/2·ρ₂⁶ for D = 2^`depth`, ρ = n̄/D, n̄ = `dense` the mean non-zero rational
/// coordinates of a coefficient ([`rows_density`]), and ρ₂ = min(1, ρ²·D) the share a
/// product of two such numbers can fill (n̄² of D coordinates: the Gram entries are such
/// products). √D where the rows are sparse tower numbers (`angles_deep.toml` over
/// Q(√2, √3), and depth 4 for `tests/data/budget/input_md_15.toml`, n̄ = 1.35 of 16,
/// took 3 to 75 times less than the charge at √D); D²/2 where every coordinate is non-zero
/// (a product of dense numbers is D² products of rationals): families of dense tower
/// numbers (`docs/robustness.md`, "A family's sets over distinct denominators") were
/// charged 0.62, 0.21 and 0.07 units a ms at √D for depth 2, 3, 4, their time growing as
/// D^1.3 to D^1.8. ρ₂, not ρ: rows with a quarter to three quarters of their coordinates
/// non-zero took 0.6 to 1 times the time of dense ones at depth 4, and ρ⁶ charged them
/// 0.14 to 0.86 units a ms (`docs/robustness.md`, "Intermediate densities").
pub fn tower_factor(depth: usize, dense: f64) -> f64 {
    let d = f64::from(1u32 << depth.min(16));
    let rho = (dense / d).clamp(0.0, 1.0);
    let filled = (rho * rho * d).min(1.0);
    d.sqrt().max(d * d / 2.0 * filled.powi(6))
}

/// The mean number of non-zero rational coordinates of a non-zero coefficient (of every
/// part and power of u) of the entries of the rows `set` of `h`: 1 for rationals, D =
/// 2^depth for dense tower numbers ([`tower_factor`]).
pub fn rows_density(h: &super::Matrix<AlphaPoly<Surd>>, set: &[usize]) -> f64 {
    fn count(x: &Surd) -> usize {
        match x.top_parts() {
            None => usize::from(!super::Ring::is_zero(x)),
            Some((a, b, _)) => count(&a) + count(&b),
        }
    }
    let (mut sum, mut coefficients) = (0usize, 0usize);
    for &i in set.iter().filter(|&&i| i < h.rows()) {
        for j in 0..h.cols() {
            for p in h.get(i, j).parts() {
                for c in p.coeffs().iter().filter(|c| !super::Ring::is_zero(*c)) {
                    sum += count(c);
                    coefficients += 1;
                }
            }
        }
    }
    if coefficients == 0 {
        1.0
    } else {
        sum as f64 / coefficients as f64
    }
}

/// The words of one product of rationals of `x` and `y` bits, as the Gram models count
/// them: 1 + (x + y)/128 (linear in the words of the factors).
pub fn product_words(x: u64, y: u64) -> f64 {
    1.0 + (x as f64 + y as f64) / 128.0
}

/// The model of [`WorkMeter::check_gram_det`], in coordinate operations: G = H_Sᵀ H_S
/// (9k products of entries of size z, k = `rows`), its adjugate (18 products of Gram
/// entries, of size g = (2d + 2, 2b + log₂ k + 1)) and its determinant (3 products of a
/// Gram entry by a minor, of size 2g).
pub fn gram_det_ops(rows: usize, z: Size, depth: usize, dense: f64) -> f64 {
    let log = (rows.max(1) as f64).log2().ceil() as u64;
    let g = Size {
        bits: z.bits.saturating_mul(2).saturating_add(log + 1),
        degree: z.degree.saturating_mul(2).saturating_add(2),
    };
    let g2 = Size {
        bits: g.bits.saturating_mul(2),
        degree: g.degree.saturating_mul(2),
    };
    9.0 * rows as f64 * alpha_poly_product_cost(z, z, depth, dense)
        + 18.0 * alpha_poly_product_cost(g, g, depth, dense)
        + 3.0 * alpha_poly_product_cost(g, g2, depth, dense)
}

/// Coordinate operations of a family's Gram determinant per work unit
/// ([`WorkMeter::check_gram_det`]): on the grid of `docs/robustness.md` (rational unit
/// axes, each over its own 16- or 64-bit denominator, turning with 2α … 2^5·α), the fewest
/// per ms of CPU at the bits of the rows over one denominator was 960 at load 7 (1238 at
/// load 3.5), so 1600 with [`COMMON_DENOMINATOR_FACTOR`] (800 a unit) charge at least 1.2
/// times the time measured: 1.38 to 5.3 times on the grid at load 5.5 (2.5·10⁴ with
/// squared words and D² before, under the time by up to 2.2 times at 16 bits).
pub const GRAM_DET_OPS_PER_UNIT: f64 = 1600.0;

impl WorkMeter {
    /// Charges the Gram determinant (and adjugate) of `rows` kept rows of a family's H,
    /// entries of size `z` over a tower of depth `depth` ([`alpha_poly_matrix_size`]) with
    /// at most `dense` non-zero coordinates a coefficient ([`rows_density`]), before it is
    /// formed: [`gram_det_ops`] / [`GRAM_DET_OPS_PER_UNIT`] units.
    pub fn check_gram_det(
        &mut self,
        rows: usize,
        z: Size,
        (depth, dense): (usize, f64),
    ) -> std::result::Result<(), String> {
        self.gram_det_times(rows, z, (depth, dense), 1.0)
    }

    fn gram_det_times(
        &mut self,
        rows: usize,
        z: Size,
        (depth, dense): (usize, f64),
        factor: f64,
    ) -> std::result::Result<(), String> {
        self.add_sets(
            factor * gram_det_ops(rows, z, depth, dense) / GRAM_DET_OPS_PER_UNIT,
            format!(
                "the determinant of a set of {rows} kept sensors (entries of degree {} with \
                 {}-bit coefficients, {depth} level(s) of square roots)",
                z.degree, z.bits
            ),
        )
    }
}

/// Coordinate-word operations of evaluating a file's entries and the lengths of its
/// axes per work unit ([`WorkMeter::check_entry_ops`], the models of
/// [`super::entry_work`]; measured in `docs/robustness.md`, "The entries of a file").
pub const ENTRY_OPS_PER_UNIT: f64 = 500.0;

/// Coordinate-word operations of the quotients and sum of a fixed array's exact E_R²
/// per work unit ([`WorkMeter::check_quotient_sum`]; fitted in `docs/robustness.md`,
/// "The outer products of the sweep": the fewest per ms on its grid were 495, so the
/// charge is 1.1 to 15 times the CPU time of each of its 59 sums of over 1 ms).
pub const QUOTIENT_OPS_PER_UNIT: f64 = 450.0;

impl WorkMeter {
    /// Charges Σᵢ trᵢ/detᵢ of a fixed array's exact E_R² over its distinct determinants
    /// (`accuracy_report::SumsByDenominator::total`), `ops` coordinate-word operations of
    /// [`super::entry_work::quotient_sum_ops`], before it runs: `ops` /
    /// [`QUOTIENT_OPS_PER_UNIT`] units of the set work (recorded as `"quotient_sum"` by a
    /// traced meter).
    pub fn check_quotient_sum(
        &mut self,
        ops: f64,
        what: String,
    ) -> std::result::Result<(), String> {
        let work = ops / QUOTIENT_OPS_PER_UNIT;
        self.record("quotient_sum", work, &what);
        self.add_sets(work, what)
    }

    /// Charges one step of evaluating a file's entries or the lengths of its axes,
    /// `ops` coordinate-word operations ([`super::entry_work`]), before it runs:
    /// `ops` / [`ENTRY_OPS_PER_UNIT`] units of the set work; `what` names the step in a
    /// refusal.
    pub fn check_entry_ops(
        &mut self,
        ops: f64,
        what: impl FnOnce() -> String,
    ) -> std::result::Result<(), String> {
        let work = ops / ENTRY_OPS_PER_UNIT;
        if (self.sets + work).ceil() <= self.max_sets as f64 {
            self.sets += work;
            return Ok(());
        }
        self.add_sets(work, what())
    }

    /// Charges the parity-column index of a fixed array of n sensors (P = I − H G⁻¹ Hᵀ
    /// and the cosines between its columns: `ops` of
    /// [`super::parity_work::parity_index_ops`]) before it is formed, over
    /// [`PARITY_INDEX_OPS_PER_UNIT`]; `what` names it in a refusal.
    pub fn check_parity_index(
        &mut self,
        ops: f64,
        what: impl FnOnce() -> String,
    ) -> std::result::Result<(), String> {
        self.add_sets(ops / PARITY_INDEX_OPS_PER_UNIT, what())
    }
}

/// Coordinate-word operations of one square root √d in a tower ([`sqrt_ops`]) per
/// work unit ([`WorkMeter::check_tower_sqrt`]): the most time per operation on the
/// grid of `docs/robustness.md` ("The square roots of a tower") was 8.7 µs, so 100
/// operations a unit of about 1 ms charge at or above it.
pub const SQRT_OPS_PER_UNIT: f64 = 100.0;

/// The model of one `Tower::sqrt` of a radicand of `d_bits` bits in a tower of `depth`
/// L square roots whose largest radicand has `radicand_bits` bits, in coordinate-word
/// operations: `Surd::sqrt_in` splits d = a + b√r at each level and recurses on a,
/// a/r or a² − b²r and (a ± √(a² − b²r))/2, each step products of tower numbers of D =
/// 2^L coordinates (D² pairs) by the radicands: 6^L·w_d·w_r = D²·(3/2)^L·w_d·w_r with
/// w = 1 + bits/64 words (the factor (3/2)^L for the branches, fitted on the grid of
/// `docs/robustness.md`: a square found grew about 7× a level, a non-square adjoined
/// 3–4×).
pub fn sqrt_ops(depth: usize, d_bits: u64, radicand_bits: u64) -> f64 {
    let words = |b: u64| 1.0 + b as f64 / 64.0;
    6f64.powi(depth.min(64) as i32) * words(d_bits) * words(radicand_bits)
}

impl WorkMeter {
    /// Charges the square root √d in `tower` ([`sqrt_ops`] of its depth, the bits of d
    /// and of the tower's largest radicand, over [`SQRT_OPS_PER_UNIT`]) to the set work
    /// before it is searched for or adjoined; `what` names it in a refusal.
    pub fn check_tower_sqrt(
        &mut self,
        d: &Surd,
        tower: &super::Tower,
        what: impl FnOnce() -> String,
    ) -> std::result::Result<(), String> {
        let r_bits = tower
            .radicands()
            .iter()
            .map(|r| surd_size(r).bits)
            .max()
            .unwrap_or(0);
        let ops = sqrt_ops(tower.depth(), surd_size(d).bits, r_bits);
        self.add_sets(ops / SQRT_OPS_PER_UNIT, what())
    }
}

/// Coordinate-word products of the parity-column index per work unit
/// ([`WorkMeter::check_parity_index`]; measured in `docs/robustness.md`, "The
/// parity-column index").
pub const PARITY_INDEX_OPS_PER_UNIT: f64 = 200.0;

/// The model of [`WorkMeter::check_fixed_gram_det`], in coordinate-word operations: the
/// products of [`gram_det_ops`] (9k for G = H_Sᵀ H_S, k = `rows`, 18 for adj G, 3 for
/// det G) between numbers of a tower of degree D = 2^`depth`, for entries of b bits,
/// Gram entries of g = 2b + ⌈log₂ k⌉ + 1 bits and minors of 2g; one product of numbers
/// of b_x and b_y bits costs D²·(1 + (b_x + b_y)/128) (every pair of rational
/// coordinates; linear in the words: on the grid of `docs/robustness.md`, 64 to 1000
/// bits at depth 1 to 4, the time per D² grew as the words, not their square).
pub fn fixed_gram_det_ops(rows: usize, bits: u64, depth: usize) -> f64 {
    let d = f64::from(1u32 << depth.min(16));
    let w = product_words;
    let log = (rows.max(1) as f64).log2().ceil() as u64;
    let g = bits.saturating_mul(2).saturating_add(log + 1);
    d * d * (9.0 * rows as f64 * w(bits, bits) + 18.0 * w(g, g) + 3.0 * w(g, 2 * g))
}

/// Coordinate-word operations of a fixed array's Gram determinant per work unit
/// ([`WorkMeter::check_fixed_gram_det`]): the fewest per ms of CPU on the grid of
/// `docs/robustness.md` (16 rows of dense tower numbers, 64 to 1000 bits, depth 1 to
/// 4) was 180, so 100 a unit charge at least 1.8 times the time measured.
pub const FIXED_GRAM_DET_OPS_PER_UNIT: f64 = 100.0;

/// Whether every entry of `h` is a number (no u, no s, no c): the rows of a fixed array.
pub fn is_fixed(h: &super::Matrix<AlphaPoly<Surd>>) -> bool {
    (0..h.rows()).all(|i| (0..h.cols()).all(|j| h.get(i, j).is_constant()))
}

impl WorkMeter {
    /// Charges the Gram determinant (and adjugate) of `rows` kept rows of a fixed array's
    /// H, entries of `bits` bits over a tower of depth `depth`, before they are formed:
    /// [`fixed_gram_det_ops`] / [`FIXED_GRAM_DET_OPS_PER_UNIT`] units.
    pub fn check_fixed_gram_det(
        &mut self,
        rows: usize,
        bits: u64,
        depth: usize,
    ) -> std::result::Result<(), String> {
        self.fixed_gram_det_times(rows, bits, depth, 1.0)
    }

    fn fixed_gram_det_times(
        &mut self,
        rows: usize,
        bits: u64,
        depth: usize,
        factor: f64,
    ) -> std::result::Result<(), String> {
        self.add_sets(
            factor * fixed_gram_det_ops(rows, bits, depth) / FIXED_GRAM_DET_OPS_PER_UNIT,
            format!(
                "the determinant of a set of {rows} kept sensors (numbers with {bits}-bit \
                 coordinates, {depth} level(s) of square roots)"
            ),
        )
    }

    /// Charges det G and adj G of `rows` kept rows of `h` (any array) before they are
    /// formed: a fixed array's by [`Self::check_fixed_gram_det`], a family's by
    /// [`Self::check_gram_det`], each at [`rows_gram_size`] of `h`.
    pub fn check_rows_gram(
        &mut self,
        rows: usize,
        h: &super::Matrix<AlphaPoly<Surd>>,
    ) -> std::result::Result<(), String> {
        self.check_rows_gram_at(rows, rows_gram_size(h))
    }

    /// Charges det G and adj G of the rows `set` of `h` before they are formed, as
    /// [`Self::check_rows_gram`] does, each entry priced at the bits of those rows
    /// written over one denominator ([`rows_common_bits`]), if more than the bits of
    /// the largest coordinate of `h`: the sums and products of det G carry (and reduce,
    /// gcd by gcd) numbers of that size, so rows with k distinct 64-bit denominators
    /// (`tests/data/budget/claims_lemma_big.toml`) make Gram entries of about k·128
    /// bits, not the 2·64 + log₂ k of rows over one denominator.
    pub fn check_set_gram(
        &mut self,
        set: &[usize],
        h: &super::Matrix<AlphaPoly<Surd>>,
    ) -> std::result::Result<(), String> {
        let (z, depth) = alpha_poly_matrix_size(h);
        let common = rows_common_bits(h, set);
        let dense = rows_density(h, set);
        self.check_rows_gram_at(set.len(), (z, depth, is_fixed(h), common, dense))
    }

    /// [`Self::check_rows_gram`] at a size `(z, depth, fixed, common, dense)` of
    /// [`rows_gram_size`], measured once for many sets: at the `common` bits of the rows
    /// over one denominator, times [`COMMON_DENOMINATOR_FACTOR`], when they exceed those
    /// of the largest coordinate; a family's at `dense` coordinates ([`rows_density`]).
    pub fn check_rows_gram_at(
        &mut self,
        rows: usize,
        (mut z, depth, fixed, common, dense): RowsSize,
    ) -> std::result::Result<(), String> {
        let factor = if common > z.bits {
            z.bits = common;
            COMMON_DENOMINATOR_FACTOR
        } else {
            1.0
        };
        if fixed {
            self.fixed_gram_det_times(rows, z.bits, depth, factor)
        } else {
            self.gram_det_times(rows, z, (depth, dense), factor)
        }
    }
}

/// The size a set of rows is priced at by [`WorkMeter::check_rows_gram_at`]: its entries'
/// [`Size`] and tower depth, whether the array is fixed ([`is_fixed`]), the bits of the
/// rows over one denominator ([`rows_common_bits`]) and their density ([`rows_density`]).
pub type RowsSize = (Size, usize, bool, u64, f64);

/// The size every set of rows of `h` is priced at by [`WorkMeter::check_rows_gram`]:
/// [`alpha_poly_matrix_size`], whether `h` is fixed ([`is_fixed`]), the bits of all
/// its rows over one denominator ([`rows_common_bits`], a bound for every subset) and
/// their density ([`rows_density`], likewise).
pub fn rows_gram_size(h: &super::Matrix<AlphaPoly<Surd>>) -> RowsSize {
    let (z, depth) = alpha_poly_matrix_size(h);
    let all: Vec<usize> = (0..h.rows()).collect();
    let dense = rows_density(h, &all);
    (z, depth, is_fixed(h), rows_common_bits(h, &all), dense)
}

/// The factor of a Gram determinant priced at its rows over one denominator
/// ([`WorkMeter::check_rows_gram_at`]): every product of rationals with distinct
/// denominators is reduced by gcds the product model does not count. On
/// `tests/data/budget/claims_lemma_big.toml` (sets of 3 to 16 of its rows, 187 to 980
/// bits over one denominator) the charge without it was 1.13 to 4.2 times the CPU time
/// measured (`docs/robustness.md`), so 2 charges at least 2.2 times it.
pub const COMMON_DENOMINATOR_FACTOR: f64 = 2.0;

/// Bits of the rows `set` of `h` written over one denominator: L is the least common
/// denominator of every rational coordinate p/q (at every level of the tower) of their
/// coefficients (of every part and power of u of a family's entries), and the result the
/// larger of the bits of L and of the largest numerator p·(L/q) over L. Rows over one
/// denominator keep the bits of their largest coordinate; rows with k distinct
/// b-bit denominators reach about k·b.
pub fn rows_common_bits(h: &super::Matrix<AlphaPoly<Surd>>, set: &[usize]) -> u64 {
    use num_integer::Integer;
    fn each(x: &Surd, f: &mut impl FnMut(&num_rational::BigRational)) {
        match x.top_parts() {
            None => {
                if let Some(q) = x.as_rational() {
                    f(q);
                }
            }
            Some((a, b, d)) => {
                each(&a, f);
                each(&b, f);
                each(&d, f);
            }
        }
    }
    let coords = |f: &mut dyn FnMut(&num_rational::BigRational)| {
        for &i in set.iter().filter(|&&i| i < h.rows()) {
            for j in 0..h.cols() {
                for p in h.get(i, j).parts() {
                    for c in p.coeffs() {
                        each(c, &mut |q| f(q));
                    }
                }
            }
        }
    };
    let mut l = num_bigint::BigInt::from(1);
    coords(&mut |q| l = l.lcm(q.denom()));
    let lb = l.bits();
    let mut bits = lb;
    coords(&mut |q| bits = bits.max((q.numer() * (&l / q.denom())).bits()));
    bits
}

/// The size a family's sets of rows are priced at, measured once for many sets: the size
/// and tower depth of `h`'s entries ([`alpha_poly_matrix_size`]) and whether `h` is fixed
/// ([`is_fixed`]), and the density of all its rows ([`rows_density`], a bound for every
/// subset); with [`family_set_gram_size`] for each set.
pub fn family_rows_size(h: &super::Matrix<AlphaPoly<Surd>>) -> (Size, usize, bool, f64) {
    let (z, depth) = alpha_poly_matrix_size(h);
    let all: Vec<usize> = (0..h.rows()).collect();
    (z, depth, is_fixed(h), rows_density(h, &all))
}

/// The size [`WorkMeter::check_rows_gram_at`] prices det G and adj G of the rows `set`
/// of `h` at in the exact reliability and the accuracy report of a family: `whole`
/// ([`family_rows_size`]) with the bits of those rows over one denominator
/// ([`rows_common_bits`]: a family's rows with k distinct b-bit denominators make Gram
/// entries of about k·2b bits), always by the family model ([`WorkMeter::check_gram_det`]).
/// A fixed array on these paths (one the exact sweep does not take) keeps the price of
/// its largest coordinate: `tests/data/budget/input_md_15.toml`, 4-bit coordinates over
/// 8 bits, took 0.37 ms a set, far under the charge of one (`docs/robustness.md`).
pub fn family_set_gram_size(
    h: &super::Matrix<AlphaPoly<Surd>>,
    set: &[usize],
    (z, depth, fixed, dense): (Size, usize, bool, f64),
) -> RowsSize {
    let common = if fixed { 0 } else { rows_common_bits(h, set) };
    (z, depth, false, common, dense)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{parse_surd, Tower};

    /// [`TowerUse`] counts the levels an element uses, not the depth of the tower: √3/2¹⁰⁰
    /// adjoined after √5 uses one level (of depth 2) over a rational radicand; a root of
    /// an element of Q(√5) uses two, one over an irrational radicand; and the bits are
    /// those of the largest coordinate or radicand.
    #[test]
    fn tower_use_counts_the_levels_used() {
        let mut t = Tower::new();
        let five = parse_surd("sqrt(5)", &mut t).unwrap();
        let x = parse_surd("sqrt(3)/2^100", &mut t).unwrap();
        assert_eq!((five.depth(), x.depth()), (1, 2));
        let mut u = TowerUse::default();
        u.add(&x);
        assert_eq!((u.levels.count_ones(), u.irrational), (1, 0));
        assert!((100..110).contains(&u.bits), "{}", u.bits);
        let y = parse_surd("sqrt((5-sqrt(5))/10)", &mut t).unwrap();
        let mut v = TowerUse::default();
        v.add(&y);
        assert_eq!((v.levels.count_ones(), v.irrational.count_ones()), (2, 1));
        // No level, 0 bits: one word, D = 1.
        assert_eq!(
            parity_at_op_cost(&TowerUse::default(), &TowerUse::default()),
            1.0 + 1.0 / 16.0
        );
        // Doubling the levels multiplies by 2^(5/4); an irrational level of the angle
        // doubles the bits.
        let one = TowerUse {
            levels: 1,
            irrational: 1,
            bits: 64,
        };
        let w: f64 = 1.0 + 2.0;
        assert!(
            (parity_at_op_cost(&one, &one) - 2f64.powf(1.25) * w * (1.0 + w / 16.0)).abs() < 1e-12
        );
    }
}
