//! The float cross-check of the exact parity analysis, and the glue that
//! runs the Monte Carlo study of [`crate::numeric::simulate()`] for a system.
//!
//! Cross-check: at α = 3°, 7°, …, 87° (22 angles) the exact basis,
//! evaluated in f64, and [`crate::numeric::parity_basis`] (SVD of H) must
//! span the same space (largest principal angle < 1e-12), and every paper
//! relation must have ‖rᵀĤ‖/‖r‖ < 1e-12 wherever it was found to hold.

use super::parity::{h_alpha, internal, RelationCheck};
use crate::algebra::alpha_zeros::Vanishing;
use crate::algebra::f64_interval::F64Interval;
use crate::algebra::{AlgebraError, Alpha, Poly, RatFunc, Result, Ring, Surd, ToF64, Q};
use crate::array::SensorArray;
use crate::numeric::{self, SimConfig, SimReport, DEFAULT_RANK_RTOL};

/// Tolerance of every comparison of the cross-check.
pub const FLOAT_TOL: f64 = 1e-12;

fn poly_f64(p: &Poly<Surd>, u: f64) -> f64 {
    p.coeffs()
        .iter()
        .rev()
        .fold(0.0, |acc, a| acc * u + a.to_f64())
}

fn ratfunc_f64(f: &RatFunc<Surd>, u: f64) -> f64 {
    poly_f64(f.numer(), u) / poly_f64(f.denom(), u)
}

/// An α-field element at sin α = s, cos α = c, in f64.
pub fn alpha_f64(x: &Alpha<Surd>, s: f64, c: f64) -> f64 {
    let u = s * s;
    let p = x.parts();
    ratfunc_f64(&p[0], u)
        + ratfunc_f64(&p[1], u) * s
        + ratfunc_f64(&p[2], u) * c
        + ratfunc_f64(&p[3], u) * s * c
}

/// sin α and cos α at α = `deg` degrees, `deg` taken as the decimal it prints as (the
/// typed angle), each enclosed: α = deg·π/180 ∈ [deg·π_lo/180, deg·π_hi/180] (π and the
/// series by [`crate::algebra::elementary`]), sin rising and cos falling on (0°, 90°).
/// `None` outside (0°, 90°).
pub fn sin_cos_at_deg(deg: f64) -> Option<(F64Interval, F64Interval)> {
    use crate::algebra::elementary::{pi_enclosure, sin_cos_enclosure};
    use crate::algebra::interval::Interval;
    use num_rational::BigRational;
    if !(deg > 0.0 && deg < 90.0) {
        return None;
    }
    let d = crate::array::file::decimal(deg)? / BigRational::from_integer(180.into());
    let r = Interval::point(d).mul(&pi_enclosure(80));
    let (s_lo, c_hi) = sin_cos_enclosure(&r.lo, 80)?;
    let (s_hi, c_lo) = sin_cos_enclosure(&r.hi, 80)?;
    let end = |q: BigRational| F64Interval::enclose(&crate::algebra::Q(q));
    let hull = |a: F64Interval, b: F64Interval| F64Interval {
        lo: a.lo.min(b.lo),
        hi: a.hi.max(b.hi),
    };
    Some((
        hull(end(s_lo.lo)?, end(s_hi.hi)?),
        hull(end(c_lo.lo)?, end(c_hi.hi)?),
    ))
}

/// An α-field element enclosed over sin α ∈ `s`, cos α ∈ `c`: each coefficient by its
/// f64 rounding and bound ([`F64Interval::enclose`]), numerators and denominators by
/// Horner in u = s² and a₀ + a₁s + a₂c + a₃sc, all outward-rounded. `None` where a
/// denominator's enclosure holds 0 or an end is not finite.
pub fn alpha_enclosure(x: &Alpha<Surd>, s: &F64Interval, c: &F64Interval) -> Option<F64Interval> {
    let u = s.mul(s);
    let poly = |p: &Poly<Surd>| -> Option<F64Interval> {
        let cs: Option<Vec<F64Interval>> = p.coeffs().iter().map(F64Interval::enclose).collect();
        Some(u.horner(&cs?))
    };
    let mut v = F64Interval::point(0.0);
    for (k, f) in x.parts().iter().enumerate() {
        if f.is_zero() {
            continue;
        }
        let mut p = poly(f.numer())?.div(&poly(f.denom())?)?;
        if k == 1 || k == 3 {
            p = p.mul(s);
        }
        if k == 2 || k == 3 {
            p = p.mul(c);
        }
        v = v.add(&p);
    }
    v.is_finite().then_some(v)
}

/// An α-field element at a rational point (s, c) of the circle, enclosed: each part's
/// numerator and denominator evaluated exactly at u = s² and enclosed once
/// ([`poly_enclosure_at_rational`]: integers, the tower's roots enclosed), then divided,
/// multiplied by the enclosures of s and c and added, outward-rounded. Unlike
/// [`alpha_enclosure`] on boxes of s and c, no Horner step runs in intervals, so the
/// width stays a few u of the parts at any degree (Horner in intervals on the
/// alternating coefficients of cos 32α, about 2³¹, widens it to 10⁻⁵). `None` where a
/// value lies outside the normal f64 range or a denominator's enclosure holds 0.
///
/// [`poly_enclosure_at_rational`]: crate::algebra::tower_eval::poly_enclosure_at_rational
pub fn alpha_enclosure_at_rational(x: &Alpha<Surd>, s: &Q, c: &Q) -> Option<F64Interval> {
    use crate::algebra::tower_eval::poly_enclosure_at_rational;
    let u = s.0.clone() * &s.0;
    let (si, ci) = (F64Interval::enclose(s)?, F64Interval::enclose(c)?);
    let mut v = F64Interval::point(0.0);
    for (k, f) in x.parts().iter().enumerate() {
        if f.is_zero() {
            continue;
        }
        let mut p = poly_enclosure_at_rational(f.numer(), &u)?
            .div(&poly_enclosure_at_rational(f.denom(), &u)?)?;
        if k == 1 || k == 3 {
            p = p.mul(&si);
        }
        if k == 2 || k == 3 {
            p = p.mul(&ci);
        }
        v = v.add(&p);
    }
    v.is_finite().then_some(v)
}

/// x² over x ∈ `x` (0 at the bottom where `x` holds 0).
fn square(x: &F64Interval) -> F64Interval {
    if x.lo >= 0.0 || x.hi <= 0.0 {
        x.mul(x)
    } else {
        F64Interval {
            lo: 0.0,
            hi: (x.lo * x.lo).max(x.hi * x.hi).next_up(),
        }
    }
}

/// √(Σ xᵢ²) over the boxes `xs`.
fn norm(xs: &[F64Interval]) -> Option<F64Interval> {
    xs.iter()
        .fold(F64Interval::point(0.0), |a, x| a.add(&square(x)))
        .sqrt()
}

/// The relative residual ‖rᵀĤ‖₂/‖r‖₂ of a relation r (`coeffs`, elements of the α
/// field) against H (`h`, from `h_alpha`) at sin α ∈ `s`, cos α ∈ `c`, enclosed: the quantity of
/// [`numeric::relation_residual`] (Ĥ the rows of H over their lengths), each entry of H
/// and of r by [`alpha_enclosure`], every sum, product, quotient and square root
/// rounded outward. Any (s, c) of the boxes is covered, so boxes of a whole interval of
/// angles give the residual's range over it. `None` where an enclosure fails (a row or
/// r whose length's enclosure holds 0).
pub fn relation_residual_enclosure(
    h: &crate::algebra::Matrix<Alpha<Surd>>,
    coeffs: &[Alpha<Surd>],
    s: &F64Interval,
    c: &F64Interval,
) -> Option<F64Interval> {
    let r: Vec<F64Interval> = coeffs
        .iter()
        .map(|x| alpha_enclosure(x, s, c))
        .collect::<Option<_>>()?;
    if r.len() != h.rows() {
        return None;
    }
    let mut res = [F64Interval::point(0.0); 3];
    for (i, rj) in r.iter().enumerate() {
        let row: Vec<F64Interval> = (0..3)
            .map(|k| alpha_enclosure(h.get(i, k), s, c))
            .collect::<Option<_>>()?;
        let len = norm(&row)?;
        for (k, x) in row.iter().enumerate() {
            res[k] = res[k].add(&rj.mul(&x.div(&len)?));
        }
    }
    let v = norm(&res)?.div(&norm(&r)?)?;
    // A quotient of lengths: never below 0.
    v.is_finite().then_some(F64Interval {
        lo: v.lo.max(0.0),
        hi: v.hi,
    })
}

/// The boxes of sin α and cos α over α ∈ [lo°, hi°] ⊂ (0°, 90°) (sin rising, cos
/// falling there), from [`sin_cos_at_deg`] at the two ends.
pub fn sin_cos_over_deg(lo: f64, hi: f64) -> Option<(F64Interval, F64Interval)> {
    let (s0, c0) = sin_cos_at_deg(lo)?;
    let (s1, c1) = sin_cos_at_deg(hi)?;
    Some((
        F64Interval {
            lo: s0.lo,
            hi: s1.hi,
        },
        F64Interval {
            lo: c1.lo,
            hi: c0.hi,
        },
    ))
}

/// H at sin α = s, cos α = c, in f64.
pub fn h_f64(arr: &SensorArray, s: f64, c: f64) -> Vec<[f64; 3]> {
    let h = h_alpha(arr);
    (0..h.rows())
        .map(|i| {
            let mut r = [0.0; 3];
            for (k, x) in r.iter_mut().enumerate() {
                *x = alpha_f64(h.get(i, k), s, c);
            }
            r
        })
        .collect()
}

/// What the cross-check compared.
#[derive(Clone, Debug, Default)]
pub struct FloatCheck {
    /// Angles (degrees) at which the bases were compared.
    pub angles_deg: Vec<f64>,
    /// Angles skipped because the exact basis degenerates there.
    pub skipped_deg: Vec<f64>,
    /// The largest principal angle seen (radians).
    pub max_principal_angle: f64,
    /// The number of relation residuals evaluated.
    pub residuals: usize,
    /// The largest relative relation residual seen.
    pub max_residual: f64,
}

fn to_numeric(e: numeric::NumericError) -> AlgebraError {
    internal(format!("float path: {e}"))
}

/// Compares the exact generic basis and relations with the float path
/// (module doc); a disagreement is an internal inconsistency.
pub fn float_check(
    arr: &SensorArray,
    basis: &[Vec<Alpha<Surd>>],
    relations: &[RelationCheck],
) -> Result<FloatCheck> {
    let mut out = FloatCheck::default();
    let dim = basis.len();
    for k in 0..22 {
        let deg = 3.0 + 4.0 * k as f64;
        let (s, c) = deg.to_radians().sin_cos();
        let h = h_f64(arr, s, c);
        let fl = numeric::parity_basis(&h, DEFAULT_RANK_RTOL).map_err(to_numeric)?;
        let ex: Vec<Vec<f64>> = basis
            .iter()
            .map(|v| v.iter().map(|x| alpha_f64(x, s, c)).collect())
            .collect();
        if fl.v.len() != dim {
            return Err(internal(format!(
                "{} at α = {deg}°: exact parity dimension {dim}, float {}",
                arr.name,
                fl.v.len()
            )));
        }
        if dim == 0 {
            out.angles_deg.push(deg);
            continue;
        }
        let th = numeric::principal_angles(&ex, &fl.v).map_err(to_numeric)?;
        if th.len() < dim {
            out.skipped_deg.push(deg);
            continue;
        }
        let m = th.iter().copied().fold(0.0, f64::max);
        if m >= FLOAT_TOL {
            return Err(internal(format!(
                "{} at α = {deg}°: exact and float parity spaces differ (principal angle {m:e})",
                arr.name
            )));
        }
        out.max_principal_angle = out.max_principal_angle.max(m);
        out.angles_deg.push(deg);
        for r in relations {
            if matches!(r.validity, Vanishing::Identically) {
                residual_ok(arr, r, s, c, &h, &mut out)?;
            }
        }
    }
    for r in relations {
        if let Vanishing::At(z) = &r.validity {
            for p in z {
                let (s, c) = (p.s.to_f64(), p.c.to_f64());
                residual_ok(arr, r, s, c, &h_f64(arr, s, c), &mut out)?;
            }
        }
    }
    Ok(out)
}

fn residual_ok(
    arr: &SensorArray,
    r: &RelationCheck,
    s: f64,
    c: f64,
    h: &[[f64; 3]],
    out: &mut FloatCheck,
) -> Result<()> {
    let v: Vec<f64> = r.coefficients.iter().map(|x| alpha_f64(x, s, c)).collect();
    let res = numeric::relation_residual(h, &v).map_err(to_numeric)?;
    if res >= FLOAT_TOL {
        return Err(internal(format!(
            "{} {}: exact says it holds at sin α = {s}, float residual {res:e}",
            arr.name, r.name
        )));
    }
    out.residuals += 1;
    out.max_residual = out.max_residual.max(res);
    Ok(())
}

/// The relations holding at sin α = s, as f64 vectors with their names.
pub fn relations_f64(
    arr: &SensorArray,
    relations: &[RelationCheck],
    s: f64,
    c: f64,
) -> Vec<(String, Vec<f64>)> {
    let h = h_f64(arr, s, c);
    relations
        .iter()
        .map(|r| {
            let v: Vec<f64> = r.coefficients.iter().map(|x| alpha_f64(x, s, c)).collect();
            (r.name.clone(), v)
        })
        .filter(|(_, v)| numeric::relation_residual(&h, v).is_ok_and(|x| x < 1e-9))
        .collect()
}

/// Options of a simulation study.
#[derive(Clone, Debug)]
pub struct SimOptions {
    /// Fault biases in units of σ (b = 0 gives the false-alarm rate).
    pub biases: Vec<f64>,
    /// Trials per bias.
    pub trials: u64,
    /// Seed of the generator.
    pub seed: u64,
    /// False-alarm probability of the χ² test.
    pub p_fa: f64,
    /// Number of faulty sensors, drawn at random in each trial.
    pub k: usize,
    /// Noise σ of every sensor (the bias b is in units of it).
    pub sigma: f64,
}

/// The defaults of [`SimOptions`], as `--help` shows them.
pub const DEFAULT_TRIALS: u64 = 100_000;
/// The seed of `parity --simulate`.
pub const DEFAULT_SEED: u64 = 296;
/// The false-alarm probability of the χ² test.
pub const DEFAULT_P_FA: f64 = 1e-3;

impl Default for SimOptions {
    /// b = 0, 1, …, 10; 10⁵ trials; seed 296; P_fa = 10⁻³; one fault; σ = 1.
    fn default() -> Self {
        SimOptions {
            biases: (0..=10).map(f64::from).collect(),
            trials: DEFAULT_TRIALS,
            seed: DEFAULT_SEED,
            p_fa: DEFAULT_P_FA,
            k: 1,
            sigma: 1.0,
        }
    }
}

/// A simulation study of a system at one angle, with the paper's
/// relations that hold there as the isolation pattern.
#[derive(Clone, Debug)]
pub struct SimStudy {
    /// The system.
    pub system: String,
    /// α in degrees.
    pub alpha_deg: f64,
    /// The relations used as the pattern.
    pub relations: Vec<String>,
    /// The table.
    pub report: SimReport,
}

/// Nanoseconds of one trial of a simulation of n sensors with r pattern relations, by
/// the cost model [`simulation_work`] (`docs/robustness.md`): a constant for the draws
/// and the counts, and 2 ns for each of the n·(n + r) products of p = V y (V has
/// d ≤ n rows), the likelihood test over the n columns of V and the r relations.
pub fn trial_nanoseconds(n: usize, relations: usize) -> f64 {
    100.0 + 2.0 * n as f64 * (n + relations) as f64
}

/// The work, in units of about 1 ms ([`crate::algebra::budget::MAX_FLOAT_WORK`]), of
/// a simulation of n sensors with r relations: trials · fault sizes ·
/// [`trial_nanoseconds`]`(n, r)` / 10⁶; an error naming the options over the budget.
/// Checked before the study starts (`parity`, `analyze`, `plot --simulate`).
///
/// ```
/// use redimu::analyses::parity_float::{simulation_work, SimOptions};
/// let mut o = SimOptions::default();
/// assert!(simulation_work(6, 4, &o).is_ok());
/// o.trials = 100_000_000;
/// assert!(simulation_work(6, 4, &o).unwrap_err().contains("--trials"));
/// ```
pub fn simulation_work(
    n: usize,
    relations: usize,
    opts: &SimOptions,
) -> std::result::Result<f64, String> {
    use crate::algebra::budget::MAX_FLOAT_WORK;
    let per_trial = trial_nanoseconds(n, relations);
    let units = opts.trials as f64 * opts.biases.len() as f64 * per_trial / 1e6;
    if units > MAX_FLOAT_WORK as f64 {
        let most = (MAX_FLOAT_WORK as f64 * 1e6 / (per_trial * opts.biases.len() as f64))
            .floor()
            .max(0.0);
        return Err(format!(
            "--simulate --trials {} with {} fault sizes (--bias) on {n} sensors: about {:.0} \
             work units, over the work budget of a float computation ({MAX_FLOAT_WORK} \
             units of about 1 ms; docs/input.md); give fewer --trials (at most {most:.0} \
             with these fault sizes) or fewer --bias values",
            opts.trials,
            opts.biases.len(),
            units.ceil()
        ));
    }
    Ok(units)
}

/// Runs [`numeric::simulate()`] for `arr` at sin α = s (degrees `deg`).
pub fn simulate_at(
    arr: &SensorArray,
    relations: &[RelationCheck],
    deg: f64,
    opts: &SimOptions,
) -> Result<SimStudy> {
    let (s, c) = deg.to_radians().sin_cos();
    let h = h_f64(arr, s, c);
    let rel = relations_f64(arr, relations, s, c);
    let vectors: Vec<Vec<f64>> = rel.iter().map(|(_, v)| v.clone()).collect();
    let report = simulate_axes(&h, &vectors, opts).map_err(|e| AlgebraError::Domain {
        message: format!("simulation of {}: {e}", arr.name),
    })?;
    Ok(SimStudy {
        system: arr.name.clone(),
        alpha_deg: deg,
        relations: rel.into_iter().map(|(n, _)| n).collect(),
        report,
    })
}

/// Runs [`numeric::simulate()`] on f64 axes with the options of a study, and with the
/// relations (each of length n) as the isolation pattern when there are any.
pub fn simulate_axes(
    axes: &[[f64; 3]],
    relations: &[Vec<f64>],
    opts: &SimOptions,
) -> std::result::Result<SimReport, numeric::NumericError> {
    let mut cfg = SimConfig::new(axes, opts.seed);
    cfg.biases = opts.biases.clone();
    cfg.trials = opts.trials;
    cfg.p_fa = opts.p_fa;
    cfg.sigma = opts.sigma;
    cfg.faults = numeric::FaultSpec::Random { k: opts.k };
    if !relations.is_empty() {
        cfg.relations = Some(relations.to_vec());
    }
    numeric::simulate(&cfg)
}
