//! Least squares M = H⁺ by the thin SVD of H, and the error measures of §6 of TM-296.

use super::{axes_rank, h_matrix, normalise_axes, NumericError, SvdFailure};

/// Default relative tolerance of the rank test: σ_i counts when σ_i > 1e-10 · σ_max,
/// i.e. H is declared singular when its condition number exceeds 10¹⁰.
pub const DEFAULT_RANK_RTOL: f64 = 1e-10;

/// Options of [`lstsq`] and [`failures`](super::failures()).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LstsqOptions<'a> {
    /// Per-sensor noise standard deviations σ_j (one per axis); `None` means all 1,
    /// as in eq (56) (e_j = ±1 deg/hr).
    pub sigma: Option<&'a [f64]>,
    /// Relative tolerance of the rank test (see [`DEFAULT_RANK_RTOL`]).
    pub rank_rtol: f64,
}

impl Default for LstsqOptions<'_> {
    fn default() -> Self {
        LstsqOptions {
            sigma: None,
            rank_rtol: DEFAULT_RANK_RTOL,
        }
    }
}

/// The result of [`lstsq`].
#[derive(Debug, Clone, PartialEq)]
pub struct Lstsq {
    /// M, 3 × k: `m[i][j]` = M_ij, the gain of sensor j on body axis x_(i+1).
    pub m: [Vec<f64>; 3],
    /// E_x1, E_x2, E_x3 of eqs (38)–(40): E_xi = sqrt(Σ_j M_ij² σ_j²).
    pub e_x: [f64; 3],
    /// E_T of eq (45): sqrt(E_x1² + E_x2² + E_x3²).
    pub e_t: f64,
    /// Singular values of the (weighted) H = diag(1/σ) Ĥ, non-increasing.
    pub singular_values: [f64; 3],
}

/// Weighted least-squares estimator M and its error measures, by the thin SVD of H.
///
/// Rows of Ĥ are the unit axes â_j; with weights w_j = 1/σ_j and H_w = diag(w) Ĥ,
/// faer's thin SVD H_w = U Σ Vᵀ gives
///
/// M = H_w⁺ diag(w) = V Σ⁻¹ Uᵀ diag(w),  i.e.  M_ij = w_j Σ_l V_il U_jl / σ_l,
///
/// which for all σ_j = 1 is the paper's M = (HᵀH)⁻¹Hᵀ of eq (30), computed without
/// forming HᵀH. Then E_xi = sqrt(Σ_j M_ij² σ_j²) (eqs 38–40) and
/// E_T = sqrt(E_x1² + E_x2² + E_x3²) (eq 45). (For unequal σ_j this is the
/// minimum-variance estimator, not the unweighted M with weighted errors.)
///
/// Rank test: rank = #{σ_l > `rank_rtol` · σ_max}; rank < 3 gives
/// [`NumericError::RankDeficient`] with the rank and the tolerance.
///
/// # Examples
/// ```
/// use redimu::numeric::{lstsq, LstsqOptions};
/// // The conventional orthogonal triad (3S): M = I and E_T = √3 (eq 57).
/// let r = lstsq(&[[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 1.0]],
///               &LstsqOptions::default()).unwrap();
/// assert!((r.e_t - 3f64.sqrt()).abs() < 1e-14);
/// assert!((r.m[1][1] - 1.0).abs() < 1e-14);
/// ```
pub fn lstsq(axes: &[[f64; 3]], opts: &LstsqOptions) -> Result<Lstsq, NumericError> {
    let unit = normalise_axes(axes)?;
    let sigma = check_sigma(opts.sigma, unit.len())?;
    check_rtol(opts.rank_rtol)?;
    let rows: Vec<usize> = (0..unit.len()).collect();
    solve_rows(&unit, &rows, &sigma, opts.rank_rtol)
}

/// σ as a vector of length k (all 1 when `None`), each finite and positive.
pub(super) fn check_sigma(sigma: Option<&[f64]>, k: usize) -> Result<Vec<f64>, NumericError> {
    match sigma {
        None => Ok(vec![1.0; k]),
        Some(s) => {
            if s.len() != k {
                return Err(NumericError::LengthMismatch {
                    what: "sigma",
                    expected: k,
                    got: s.len(),
                });
            }
            for (j, &x) in s.iter().enumerate() {
                if !(x.is_finite() && x > 0.0) {
                    return Err(NumericError::BadSigma {
                        sensor: j,
                        sigma: x,
                    });
                }
            }
            Ok(s.to_vec())
        }
    }
}

pub(super) fn check_rtol(rtol: f64) -> Result<(), NumericError> {
    if rtol.is_finite() && (0.0..1.0).contains(&rtol) {
        Ok(())
    } else {
        Err(NumericError::InvalidArgument(format!(
            "rank_rtol must lie in [0, 1), got {rtol}"
        )))
    }
}

/// [`lstsq`] on the sub-array of unit axes `unit[rows[..]]` with `sigma` indexed like
/// `unit` (the full array). Shared with [`failures`](super::failures()).
pub(super) fn solve_rows(
    unit: &[[f64; 3]],
    rows: &[usize],
    sigma: &[f64],
    rank_rtol: f64,
) -> Result<Lstsq, NumericError> {
    let k = rows.len();
    if k < 3 {
        return Err(NumericError::TooFewSensors { got: k, need: 3 });
    }
    // The rank rule of redimu (`sym3::spans`) on the unweighted unit rows: σ weights
    // the estimate, never whether the kept axes span.
    let g = crate::algebra::sym3::gram(rows.iter().map(|&j| &unit[j]));
    let (_, det) = crate::algebra::sym3::adj_det(&g);
    // σ relative to the largest kept σ (the estimate does not change, E_x scales by it),
    // so that neither 1/σ nor 1/σ² leaves the f64 range for any positive finite σ.
    let scale = rows.iter().map(|&j| sigma[j]).fold(0.0, f64::max);
    let hw = h_matrix(unit, |i| (rows[i], scale / sigma[rows[i]]), k);
    let svd = hw.thin_svd().map_err(|e| SvdFailure::new("H (lstsq)", e))?;
    let s = svd.S().column_vector();
    let sv = [s[0], s[1], s[2]];
    let spans = crate::algebra::sym3::spans(&g, det);
    let rank = if spans && sv[2] > 0.0 {
        3
    } else {
        axes_rank(&sv, rank_rtol).min(2)
    };
    if rank < 3 {
        return Err(NumericError::RankDeficient {
            rank,
            rel_tol: rank_rtol,
            singular_values: sv.to_vec(),
        });
    }
    let u = svd.U();
    let v = svd.V();
    let mut m = [vec![0.0; k], vec![0.0; k], vec![0.0; k]];
    let mut e2 = [0.0f64; 3];
    for (i, (mi, e2i)) in m.iter_mut().zip(e2.iter_mut()).enumerate() {
        for (jj, mij) in mi.iter_mut().enumerate() {
            let sig = sigma[rows[jj]] / scale;
            let mut acc = 0.0;
            for (l, &sl) in sv.iter().enumerate() {
                acc += v[(i, l)] * u[(jj, l)] / sl;
            }
            *mij = acc / sig;
            *e2i += *mij * *mij * sig * sig;
        }
    }
    let e_x = [
        scale * e2[0].sqrt(),
        scale * e2[1].sqrt(),
        scale * e2[2].sqrt(),
    ];
    let e_t = scale * (e2[0] + e2[1] + e2[2]).sqrt();
    Ok(Lstsq {
        m,
        e_x,
        e_t,
        singular_values: sv,
    })
}
