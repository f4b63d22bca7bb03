//! The accuracy of one array for every number of failures m = 0 … n−3:
//! E_R(n,m)² as a reduced rational function of u, its global minimisers,
//! the angles at which a failure set loses rank, and the float cross-check.

use super::accuracy::{as_rational_function, gram_parts, GramRing};
use super::minimize::{alpha_deg, minimize_unit, Minimum};
use crate::algebra::{
    alpha_zeros::quadrant_zeros, Alpha, AlphaPoly, Field, Poly, RatFunc, RealAlg, Ring, Surd,
    ToF64, Q,
};
use crate::array::failure_sets::{binomial, combinations, survivors};
use crate::array::SensorArray;
use crate::error::{Error, Result};
use crate::numeric;
use std::cmp::Ordering;

/// An angle in (0°, 90°) where some failure sets lose rank.
#[derive(Clone, Debug)]
pub struct SingularAngle {
    /// u = sin²α, exactly.
    pub u: RealAlg,
    /// α in degrees.
    pub alpha_deg: f64,
    /// The failure sets (indices of failed sensors) that lose rank there.
    pub sets: Vec<Vec<usize>>,
}

/// The float cross-check of E_R(n,m) against faer's SVD route.
#[derive(Clone, Debug)]
pub struct FloatCheck {
    /// How many angles were compared.
    pub points: usize,
    /// The largest relative difference seen.
    pub max_rel_diff: f64,
    /// The tolerance it had to meet.
    pub tolerance: f64,
}

/// The accuracy for one m.
#[derive(Clone, Debug)]
pub struct ByFailures {
    /// The number of failed sensors.
    pub m: usize,
    /// C(n, m).
    pub sets: u128,
    /// E_R(n,m)², or `None` when some failure set never spans three axes.
    pub er2: Option<RatFunc<Q>>,
    /// Failure sets that lose rank at every α.
    pub never_spanning: Vec<Vec<usize>>,
    /// Minimisers over α ∈ (0°, 90°) (for a parametric array).
    pub minimum: Option<Minimum>,
    /// min E_R = √(min E_R²), or the constant E_R.
    pub min_er: Option<RealAlg>,
    /// Angles where some failure set of this size loses rank.
    pub singular: Vec<SingularAngle>,
    /// The float cross-check.
    pub float: Option<FloatCheck>,
}

/// The accuracy report of an array.
#[derive(Clone, Debug)]
pub struct AccuracyReport {
    /// The array's name.
    pub system: String,
    /// Its sensors.
    pub sensors: Vec<String>,
    /// Whether it depends on α.
    pub parametric: bool,
    /// One entry per m = 0 … n−3.
    pub by_failures: Vec<ByFailures>,
}

/// Relative tolerance of the float cross-check.
pub const FLOAT_TOLERANCE: f64 = 1e-12;
/// Number of angles of the float cross-check.
pub const FLOAT_POINTS: usize = 60;

/// Per-sensor weights of a weighted least-squares analysis.
#[derive(Clone, Copy, Debug)]
pub struct Weights<'a> {
    /// wⱼ of G = Σ wⱼ hⱼhⱼᵀ (1/(σⱼ²|hⱼ|²) for rows hⱼ as written).
    pub gram: &'a [Surd],
    /// σⱼ for the float cross-check (which normalises the rows itself).
    pub sigma_f64: &'a [f64],
}

/// The accuracy of `arr` for m = 0 … n−3, with the float cross-check.
pub fn accuracy(arr: &SensorArray) -> Result<AccuracyReport> {
    report(arr, None, true)
}

/// [`accuracy`] without the float cross-check (`float` is `None`): the
/// exact part alone, for benchmarks and callers that check otherwise.
pub fn accuracy_exact(arr: &SensorArray) -> Result<AccuracyReport> {
    report(arr, None, false)
}

/// [`accuracy`] with G_S = Σ_{j∈S} wⱼ hⱼhⱼᵀ (rows of any length, weighted).
pub fn accuracy_weighted(arr: &SensorArray, w: Option<Weights>) -> Result<AccuracyReport> {
    report(arr, w, true)
}

fn report(arr: &SensorArray, w: Option<Weights>, with_float: bool) -> Result<AccuracyReport> {
    let n = arr.n();
    let parametric = arr.is_parametric();
    let mut by_failures = Vec::new();
    for m in 0..=n.saturating_sub(3) {
        by_failures.push(by_failures_of(arr, m, parametric, w, with_float)?);
    }
    Ok(AccuracyReport {
        system: arr.name.clone(),
        sensors: arr.sensors.clone(),
        parametric,
        by_failures,
    })
}

/// det G and adj G of G = Σ_{j∈keep} wⱼ hⱼhⱼᵀ (wⱼ = 1 without weights).
pub fn weighted_gram_parts(
    arr: &SensorArray,
    keep: &[usize],
    w: Option<Weights>,
) -> (AlphaPoly<Surd>, crate::algebra::Matrix<AlphaPoly<Surd>>) {
    let Some(w) = w else {
        return gram_parts(&arr.h, keep);
    };
    let hs = arr.h.select_rows(keep);
    let mut wh = hs.clone();
    for (i, &j) in keep.iter().enumerate() {
        let k = AlphaPoly::new(
            Poly::constant(w.gram[j].clone()),
            Poly::zero(),
            Poly::zero(),
            Poly::zero(),
        );
        for c in 0..3 {
            let x = wh.get(i, c).clone() * &k;
            wh.set(i, c, x);
        }
    }
    let g = hs.transpose() * &wh;
    (g.det(), g.adjugate())
}

fn by_failures_of(
    arr: &SensorArray,
    m: usize,
    parametric: bool,
    w: Option<Weights>,
    with_float: bool,
) -> Result<ByFailures> {
    let n = arr.n();
    let mut sum: Alpha<Surd> = Alpha::zero();
    let mut never = Vec::new();
    let mut singular: Vec<SingularAngle> = Vec::new();
    for failed in combinations(n, m) {
        let (det, adj) = weighted_gram_parts(arr, &survivors(n, &failed), w);
        if det.is_zero() {
            never.push(failed);
            continue;
        }
        if parametric {
            add_singular(&mut singular, &det, &failed)?;
        }
        sum = sum + &(adj.trace().to_frac() * &det.to_frac().inv()?);
    }
    singular.sort_by(|a, b| a.u.cmp(&b.u));
    let k = binomial(n, m);
    let er2 = if never.is_empty() {
        let mean = sum.div(&Alpha::from_int(k as i64))?;
        Some(as_rational_function(&mean, &format!("E_R({n},{m})²"))?)
    } else {
        None
    };
    let (minimum, min_er) = match &er2 {
        None => (None, None),
        Some(f) => {
            let mm = minimize_unit(f)?;
            let v = mm.constant.clone().or_else(|| mm.min_value.clone());
            let min_er = v.map(|v| v.sqrt()).transpose()?;
            (Some(mm), min_er)
        }
    };
    let float = match &er2 {
        Some(f) if with_float => Some(float_check(arr, m, f, &singular, w.map(|w| w.sigma_f64))?),
        _ => None,
    };
    Ok(ByFailures {
        m,
        sets: k,
        er2,
        never_spanning: never,
        minimum: if parametric { minimum } else { None },
        min_er,
        singular,
        float,
    })
}

fn add_singular(
    out: &mut Vec<SingularAngle>,
    det: &crate::algebra::AlphaPoly<Surd>,
    failed: &[usize],
) -> Result<()> {
    for u in quadrant_zeros(det)? {
        match out.iter_mut().find(|a| a.u.cmp(&u) == Ordering::Equal) {
            Some(a) => a.sets.push(failed.to_vec()),
            None => out.push(SingularAngle {
                alpha_deg: alpha_deg(&u),
                u,
                sets: vec![failed.to_vec()],
            }),
        }
    }
    Ok(())
}

/// Compares E_R(n,m)² with faer's least squares at [`FLOAT_POINTS`] angles
/// from 2° to 88°, kept 2° away from the singular ones (where the float route loses digits
/// as the condition number grows); a disagreement is an error.
fn float_check(
    arr: &SensorArray,
    m: usize,
    f: &RatFunc<Q>,
    singular: &[SingularAngle],
    sigma: Option<&[f64]>,
) -> Result<FloatCheck> {
    let opts = numeric::LstsqOptions {
        sigma,
        ..Default::default()
    };
    let mut points = 0;
    let mut worst = 0.0f64;
    let count = if arr.is_parametric() { FLOAT_POINTS } else { 1 };
    for k in 0..count {
        // 2° to 88°: α = 0° and 90° are singular too (s or c vanishes).
        let deg = if count == 1 {
            45.0
        } else {
            2.0 + 86.0 * k as f64 / (count - 1) as f64
        };
        if singular.iter().any(|s| (s.alpha_deg - deg).abs() < 2.0) {
            continue;
        }
        let alpha = deg.to_radians();
        let fl = numeric::failures(&arr.h_f64(alpha), m, &opts)
            .map_err(|e| Error::Inconsistency(format!("float path failed at α = {deg}°: {e}")))?;
        if !fl.singular.is_empty() {
            continue;
        }
        let Some(er) = fl.e_r else { continue };
        // The exact function at the float point, evaluated exactly and rounded
        // once (its expanded form is ill-conditioned near its poles in f64).
        let u = alpha.sin().powi(2);
        let exact = match num_rational::BigRational::from_float(u) {
            Some(q) => f.eval(&Q(q)).map(|v| v.to_f64()).unwrap_or(f64::INFINITY),
            None => f64::NAN,
        };
        let rel = (exact - er * er).abs() / (er * er).abs().max(f64::MIN_POSITIVE);
        worst = worst.max(rel);
        points += 1;
        if rel > FLOAT_TOLERANCE {
            return Err(Error::Inconsistency(format!(
                "{}: E_R({},{})² exact {exact} and float {} differ by {rel:e} (relative) at α = {deg}°",
                arr.name,
                arr.n(),
                m,
                er * er
            )));
        }
    }
    Ok(FloatCheck {
        points,
        max_rel_diff: worst,
        tolerance: FLOAT_TOLERANCE,
    })
}

/// The exact value used by tests: E_R² of a fixed array as a rational.
pub fn constant_value(f: &RatFunc<Q>) -> Option<Q> {
    (f.numer().is_constant() && f.denom().is_constant())
        .then(|| f.numer().coeff(0).div(&f.denom().coeff(0)).ok())
        .flatten()
}
