//! Quantiles (computed by statrs, not tabled) and the Wilson score interval.

use super::NumericError;
use statrs::distribution::{ChiSquared, ContinuousCDF, Normal};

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
