//! E_T for every set of m failed sensors, and their RMS E_R(n, m) (eqs 47–55).

use super::lstsq::{check_rtol, check_sigma, solve_rows};
use super::{normalise_axes, Combinations, LstsqOptions, NumericError};

/// One failure event: the failed sensors and the E_T of the remaining array.
#[derive(Debug, Clone, PartialEq)]
pub struct FailureSet {
    /// Indices of the failed sensors, increasing.
    pub failed: Vec<usize>,
    /// E_T of H with those rows removed; `None` when that H has rank < 3.
    pub e_t: Option<f64>,
}

/// A failure set that leaves H with rank < 3 (the array cannot measure ω).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SingularSet {
    pub failed: Vec<usize>,
    /// Numerical rank of the remaining H at the stated tolerance.
    pub rank: usize,
}

/// The result of [`failures`] for one m.
#[derive(Debug, Clone, PartialEq)]
pub struct Failures {
    /// Number of sensors.
    pub n: usize,
    /// Number of failed sensors.
    pub m: usize,
    /// All C(n, m) failure sets, in lexicographic order of the failed indices.
    pub sets: Vec<FailureSet>,
    /// E_R(n, m) = sqrt(mean of E_T² over the non-singular sets); `None` if all are
    /// singular.
    pub e_r: Option<f64>,
    /// The largest E_T and its failure set (first in lexicographic order on ties).
    pub worst: Option<(Vec<usize>, f64)>,
    /// The singular sets (rank < 3), excluded from the mean.
    pub singular: Vec<SingularSet>,
    /// The relative tolerance of the rank test that was used.
    pub rank_rtol: f64,
}

/// E_T of every m-failure set and E_R(n, m), each by the thin SVD of the reduced H.
///
/// For each m-subset F of the sensors (in lexicographic order, see [`Combinations`]),
/// H_F is H with the rows in F removed (eqs 31–36) and E_T(F) is computed from
/// M_F = H_F⁺ exactly as in [`lstsq`](super::lstsq()) (eqs 42–46, σ_j as given). Then
///
/// E_R(n, m) = sqrt( Σ_F E_T(F)² / N ),  N = number of non-singular F
///
/// which is eqs (47)–(55) when no set is singular (N = C(n, m)). Sets with
/// rank H_F < 3 at `opts.rank_rtol` are listed in [`Failures::singular`] and excluded.
///
/// # Examples
/// ```
/// use redimu::numeric::{failures, LstsqOptions};
/// // Doubled orthogonal triad (orthogonal 6-sensor No1): failing both x-sensors is singular.
/// let ax = [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
///           [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]];
/// let f = failures(&ax, 2, &LstsqOptions::default()).unwrap();
/// assert_eq!(f.singular.len(), 3);
/// assert_eq!(f.singular[0].failed, vec![0, 1]);
/// ```
pub fn failures(
    axes: &[[f64; 3]],
    m: usize,
    opts: &LstsqOptions,
) -> Result<Failures, NumericError> {
    let unit = normalise_axes(axes)?;
    let sigma = check_sigma(opts.sigma, unit.len())?;
    check_rtol(opts.rank_rtol)?;
    failures_unit(&unit, m, &sigma, opts.rank_rtol)
}

/// [`failures`] for every m = 0, 1, …, n − 3, in order.
pub fn failures_all(axes: &[[f64; 3]], opts: &LstsqOptions) -> Result<Vec<Failures>, NumericError> {
    let unit = normalise_axes(axes)?;
    let n = unit.len();
    if n < 3 {
        return Err(NumericError::TooFewSensors { got: n, need: 3 });
    }
    let sigma = check_sigma(opts.sigma, n)?;
    check_rtol(opts.rank_rtol)?;
    (0..=n - 3)
        .map(|m| failures_unit(&unit, m, &sigma, opts.rank_rtol))
        .collect()
}

fn failures_unit(
    unit: &[[f64; 3]],
    m: usize,
    sigma: &[f64],
    rank_rtol: f64,
) -> Result<Failures, NumericError> {
    let n = unit.len();
    if n < m + 3 {
        return Err(NumericError::TooFewSensors {
            got: n.saturating_sub(m),
            need: 3,
        });
    }
    let mut sets = Vec::new();
    let mut singular = Vec::new();
    let mut sum2 = 0.0;
    let mut count = 0usize;
    let mut worst: Option<(Vec<usize>, f64)> = None;
    let mut rows = Vec::with_capacity(n);
    for failed in Combinations::new(n, m) {
        rows.clear();
        let mut f = failed.iter().peekable();
        for j in 0..n {
            if f.peek() == Some(&&j) {
                f.next();
            } else {
                rows.push(j);
            }
        }
        let e_t = match solve_rows(unit, &rows, sigma, rank_rtol) {
            Ok(r) => Some(r.e_t),
            Err(NumericError::RankDeficient { rank, .. }) => {
                singular.push(SingularSet {
                    failed: failed.clone(),
                    rank,
                });
                None
            }
            Err(e) => return Err(e),
        };
        if let Some(e) = e_t {
            sum2 += e * e;
            count += 1;
            if worst.as_ref().is_none_or(|(_, w)| e > *w) {
                worst = Some((failed.clone(), e));
            }
        }
        sets.push(FailureSet { failed, e_t });
    }
    let e_r = (count > 0).then(|| (sum2 / count as f64).sqrt());
    Ok(Failures {
        n,
        m,
        sets,
        e_r,
        worst,
        singular,
        rank_rtol,
    })
}
