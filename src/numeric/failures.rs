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
    /// The largest condition number κ = σ₁/σ₃ of the weighted H_F over the spanning
    /// sets (1 when there are none): what bounds the float error of E_T² (see
    /// [`svd_rel_error`]).
    pub max_cond: f64,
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
    let mut max_cond = 1.0f64;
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
            Ok(r) => {
                max_cond = max_cond.max(r.singular_values[0] / r.singular_values[2]);
                Some(r.e_t)
            }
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
        max_cond,
        rank_rtol,
    })
}

/// The backward-error constant of the SVD route: the computed E_T² is taken to be
/// exact for some H_F + E with ‖E‖₂ ≤ `SVD_BACKWARD`·k·u·‖H_F‖₂ (k rows; Householder
/// bidiagonalisation and the implicit QR/divide-and-conquer steps are backward stable
/// with a modest constant, and the formation of the rows, each within a few u, is
/// included). A model, stated (docs/numeric.md), not a proof about faer.
pub const SVD_BACKWARD: f64 = 16.0;

/// A bound on the relative error of E_T² = tr (H_FᵀH_F)⁻¹ = Σᵢ 1/σᵢ² computed by the SVD
/// of the k × 3 matrix H_F with condition number κ: with ε = ‖E‖₂ ≤ c·k·u·σ₁ (Weyl:
/// |σ̃ᵢ − σᵢ| ≤ ε) and r = ε/σ₃ = c·k·u·κ < 1,
/// |1/σ̃ᵢ² − 1/σᵢ²| ≤ (1/σᵢ²)·r(2 + r)/(1 − r)², so the relative error of the sum is at
/// most r(2 + r)/(1 − r)², plus (k + 8)·u for assembling it from U, Σ, V.
/// `None` when r ≥ 1 (no bound).
///
/// # Examples
/// ```
/// use redimu::numeric::failures::svd_rel_error;
/// let e = svd_rel_error(1.0, 6).unwrap();
/// assert!(e > 0.0 && e < 1e-13);
/// assert!(svd_rel_error(1e4, 7).unwrap() > 1e-12);
/// assert!(svd_rel_error(1e20, 7).is_none());
/// ```
pub fn svd_rel_error(kappa: f64, k: usize) -> Option<f64> {
    let u = f64::EPSILON / 2.0;
    let r = SVD_BACKWARD * k as f64 * u * kappa;
    (r < 1.0).then(|| r * (2.0 + r) / ((1.0 - r) * (1.0 - r)) + (k as f64 + 8.0) * u)
}

/// A bound on the relative change of E_T² = tr G⁻¹ when the rows the float route
/// normalises are x̂ⱼ with ‖x̂ⱼ − xⱼ‖₂ ≤ ε‖x̂ⱼ‖₂ (xⱼ the exact rows): the error of
/// *evaluating* H, beyond the few u per row that [`svd_rel_error`] models. It is the
/// increment that this error adds to [`svd_rel_error`]'s bound, so the two add.
///
/// Derivation. Let H be the exact weighted unit rows √wⱼaⱼ (aⱼ = xⱼ/‖xⱼ‖, G = HᵀH) and
/// Ĥ the rows √wⱼâⱼ the route forms (âⱼ = x̂ⱼ/‖x̂ⱼ‖). Then ‖âⱼ − aⱼ‖ ≤
/// ‖x̂ⱼ − xⱼ‖/‖x̂ⱼ‖ + |‖x̂ⱼ‖ − ‖xⱼ‖|/‖x̂ⱼ‖ ≤ 2ε, so E_r = Ĥ − H has
/// ‖E_r‖₂ ≤ ‖E_r‖_F ≤ 2ε√W with W = Σwⱼ = ‖H‖_F² ≤ 3σ₁², i.e. ‖E_r‖₂ ≤ 2√3·ε·σ₁(H).
/// The SVD returns the singular values σ̃ of Ĥ + E_s, ‖E_s‖₂ ≤ c·k·u·σ₁(Ĥ) (the model of
/// [`svd_rel_error`], c = [`SVD_BACKWARD`]), σ₁(Ĥ) ≤ (1 + 2√3ε)σ₁(H). So the whole
/// perturbation of H is at most ρ·σ₁(H), ρ = 2√3ε + c·k·u·(1 + 2√3ε), and Weyl's
/// |σ̃ᵢ − σᵢ| ≤ ρσ₁ gives, as in [`svd_rel_error`], a relative error of
/// Σ 1/σ̃ᵢ² of at most f(r) = r(2 + r)/(1 − r)² with r = ρκ, κ = σ₁/σ₃ of H. The
/// computed κ̂ is that of Ĥ + E_s: σ₁ ≤ σ̃₁/(1 − ρ), σ₃ ≥ σ̃₃ − ρσ₁, so
/// κ ≤ κ̂/(1 − ρ(1 + κ̂)). [`svd_rel_error`] gives f(r_s), r_s = c·k·u·κ̂ ≤ r; the rows
/// add f(r) − f(r_s) ≤ (r − r_s)·f′(r), f′(x) = (2 + 4x)/(1 − x)³ (increasing), times
/// 1 + 2⁻²⁰ for the rounding of the bound. To first order that is 4√3·εκ, and to second
/// order 4√3·εκ + 20√3·εκ·r + 2ρ²κ² (the last from κ̂ → κ).
///
/// Linear in κ, not in κ²: going through G instead, ‖Ĝ − G‖₂ ≤ (2δ + δ²)‖G‖ for rows
/// within a relative δ, and |tr G⁻¹ − tr Ĝ⁻¹| ≤ ‖Ĝ − G‖₂·‖G⁻¹‖₂·tr G⁻¹ to first order,
/// a relative 2δ·κ(G) = 2δκ² (κ(G) = κ²): true, but it does not use that Ĝ is a Gram
/// matrix of perturbed rows, which Weyl's bound on the singular values of H does (the
/// bound before this one was that, 12√3·εκ²).
/// `None` when ρ(1 + κ̂) ≥ 1 or r ≥ 1 (no bound), or ε is not a number.
///
/// # Examples
/// ```
/// use redimu::numeric::failures::row_error_rel_bound;
/// // Exact rows: only the passage from the computed κ̂ to κ, of the order of (c·k·u·κ)².
/// assert!(row_error_rel_bound(10.0, 6, 0.0).unwrap() < 1e-24);
/// let e = row_error_rel_bound(10.0, 6, 1e-15).unwrap();
/// assert!(e > 4.0 * 3f64.sqrt() * 1e-14 && e < 7e-14);
/// // κ = 10⁸: linear in κ (the κ² bound had none here).
/// assert!(row_error_rel_bound(1e8, 6, 1e-15).unwrap() < 1e-6);
/// assert!(row_error_rel_bound(1e8, 6, 1e-8).is_none());
/// ```
pub fn row_error_rel_bound(kappa: f64, k: usize, eps: f64) -> Option<f64> {
    let u = f64::EPSILON / 2.0;
    if eps.is_nan() || !kappa.is_finite() {
        return None;
    }
    let c = SVD_BACKWARD * k as f64 * u;
    let rows = 2.0 * 3f64.sqrt() * eps;
    let rho = rows + c * (1.0 + rows);
    let shrink = 1.0 - rho * (1.0 + kappa);
    if shrink <= 0.0 {
        return None;
    }
    let r = rho * kappa / shrink;
    if r >= 1.0 {
        return None;
    }
    // r − r_s = κ(ρ − c·shrink)/shrink, written without the cancellation.
    let dr = kappa * (rows * (1.0 + c) + c * rho * (1.0 + kappa)) / shrink;
    let d = 1.0 - r;
    Some(dr * (2.0 + 4.0 * r) / (d * d * d) * (1.0 + 2f64.powi(-20)))
}
