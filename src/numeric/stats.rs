//! Quantiles (computed by statrs, not tabled) and the Wilson score interval.

use super::NumericError;
use statrs::distribution::{ChiSquared, Continuous, ContinuousCDF, Normal};

/// The χ² quantile x with P(χ²_dof ≤ x) = p, for dof ≥ 1 and 0 < p < 1.
///
/// ```
/// let x = redimu::numeric::chi2_quantile(3, 0.99).unwrap();
/// assert!((x - 11.344_866_730_144_37).abs() < 1e-8);
/// ```
pub fn chi2_quantile(dof: usize, p: f64) -> Result<f64, NumericError> {
    check_p(p, "chi2_quantile: p")?;
    if dof == 0 {
        return Err(NumericError::InvalidArgument(
            "chi2_quantile: dof must be >= 1".into(),
        ));
    }
    let d = ChiSquared::new(dof as f64)
        .map_err(|e| NumericError::InvalidArgument(format!("chi2_quantile: {e}")))?;
    Ok(d.inverse_cdf(p))
}

/// The detection threshold T with P(χ²_dof > T) = p, for dof ≥ 1 and 0 < p < 1: statrs's
/// quantile at 1 − p (where 1 − p rounds below 1; else the start dof + 2|ln p|), then
/// Newton's method on ln Q(T) − ln p with statrs's survival function Q and density f,
/// T ← T + (ln Q(T) − ln p)·Q(T)/f(T), so a small p keeps its digits (1 − p in f64 loses
/// them: p = 10⁻¹² there is known to 10⁻⁴). The threshold is certified by
/// [`super::chi2_bound::certify_threshold`].
///
/// ```
/// let t = redimu::numeric::chi2_upper_quantile(3, 1e-3).unwrap();
/// assert!((t - 16.266_236).abs() < 1e-6);
/// assert!(redimu::numeric::chi2_upper_quantile(3, 1e-20).unwrap() > 90.0);
/// ```
pub fn chi2_upper_quantile(dof: usize, p: f64) -> Result<f64, NumericError> {
    check_p(p, "chi2_upper_quantile: p")?;
    if dof == 0 {
        return Err(NumericError::InvalidArgument(
            "chi2_upper_quantile: dof must be >= 1".into(),
        ));
    }
    let d = ChiSquared::new(dof as f64)
        .map_err(|e| NumericError::InvalidArgument(format!("chi2_upper_quantile: {e}")))?;
    let mut t = if 1.0 - p < 1.0 {
        d.inverse_cdf(1.0 - p)
    } else {
        f64::NAN
    };
    if !(t.is_finite() && t > 0.0) {
        t = dof as f64 + 2.0 * p.ln().abs();
    }
    for _ in 0..100 {
        let (q, f) = (d.sf(t), d.pdf(t));
        if !(q > 0.0 && f > 0.0) {
            break;
        }
        let next = (t + (q.ln() - p.ln()) * q / f).max(0.5 * t);
        let done = (next - t).abs() <= 4.0 * f64::EPSILON * t;
        t = next;
        if done {
            break;
        }
    }
    if t.is_finite() && t > 0.0 {
        Ok(t)
    } else {
        Err(NumericError::InvalidArgument(format!(
            "chi2_upper_quantile: no threshold for dof {dof}, p {p}"
        )))
    }
}

/// The standard normal quantile z with Φ(z) = p, 0 < p < 1.
///
/// ```
/// let z = redimu::numeric::normal_quantile(0.975).unwrap();
/// assert!((z - 1.959_963_984_540_054).abs() < 1e-9);
/// ```
pub fn normal_quantile(p: f64) -> Result<f64, NumericError> {
    check_p(p, "normal_quantile: p")?;
    let d = Normal::new(0.0, 1.0)
        .map_err(|e| NumericError::InvalidArgument(format!("normal_quantile: {e}")))?;
    Ok(d.inverse_cdf(p))
}

/// Wilson score interval at confidence `level` for `successes` out of `trials`:
///
/// (p̂ + z²/2N ± z sqrt(p̂(1−p̂)/N + z²/4N²)) / (1 + z²/N),  z = Φ⁻¹(1 − (1−level)/2).
///
/// ```
/// let (lo, hi) = redimu::numeric::wilson_interval(50, 100, 0.95).unwrap();
/// assert!(lo < 0.5 && 0.5 < hi && (lo + hi - 1.0).abs() < 1e-12);
/// ```
pub fn wilson_interval(
    successes: u64,
    trials: u64,
    level: f64,
) -> Result<(f64, f64), NumericError> {
    check_p(level, "wilson_interval: level")?;
    if trials == 0 || successes > trials {
        return Err(NumericError::InvalidArgument(format!(
            "wilson_interval: {successes} successes out of {trials} trials"
        )));
    }
    let z = normal_quantile(1.0 - (1.0 - level) / 2.0)?;
    let n = trials as f64;
    let p = successes as f64 / n;
    let z2 = z * z;
    let denom = 1.0 + z2 / n;
    let centre = (p + z2 / (2.0 * n)) / denom;
    let half = z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt() / denom;
    Ok(((centre - half).max(0.0), (centre + half).min(1.0)))
}

fn check_p(p: f64, what: &str) -> Result<(), NumericError> {
    if p > 0.0 && p < 1.0 {
        Ok(())
    } else {
        Err(NumericError::InvalidArgument(format!(
            "{what} must lie in (0, 1), got {p}"
        )))
    }
}
