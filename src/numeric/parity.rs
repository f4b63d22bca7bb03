//! The parity space {v : vᵀH = 0} from the SVD of H, and ways to compare subspaces.

use super::{axes_rank, normalise_axes, numeric_rank, NumericError, SvdFailure, DEFAULT_RANK_RTOL};
use faer::Mat;

/// An orthonormal basis of the parity space of H.
#[derive(Debug, Clone, PartialEq)]
pub struct ParityBasis {
    /// V, (n − r) × n, one basis vector per row: V Ĥ = 0 and V Vᵀ = I.
    pub v: Vec<Vec<f64>>,
    /// Numerical rank r of Ĥ.
    pub rank: usize,
    /// The singular values of Ĥ, non-increasing.
    pub singular_values: Vec<f64>,
}

/// Orthonormal basis of the parity space {v ∈ ℝⁿ : vᵀĤ = 0}, from faer's full SVD.
///
/// Ĥ (n × 3, rows the unit axes) = U Σ Wᵀ with U n × n orthogonal; with
/// r = #{σ_i > `rank_rtol` · σ_max}, the rows of V are the left singular vectors
/// u_(r+1), …, u_n, so V Ĥ = 0 (to rounding), V Vᵀ = I, and V has n − r rows.
///
/// # Examples
/// ```
/// use redimu::numeric::{parity_basis, DEFAULT_RANK_RTOL};
/// let s = (2f64 / 3.0).sqrt(); // any α works for 4S No1
/// let c = (1.0 - s * s).sqrt();
/// let h = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0],
///          [s / 2f64.sqrt(), s / 2f64.sqrt(), c]];
/// let p = parity_basis(&h, DEFAULT_RANK_RTOL).unwrap();
/// assert_eq!(p.v.len(), 1);
/// // the paper's relation (ω_a + ω_b) sin α + √2 (ω_c cos α − ω_d) is parallel to V
/// let r = [s, s, 2f64.sqrt() * c, -2f64.sqrt()];
/// let dot: f64 = r.iter().zip(&p.v[0]).map(|(x, y)| x * y).sum();
/// let nr: f64 = r.iter().map(|x| x * x).sum::<f64>().sqrt();
/// assert!((dot.abs() - nr).abs() < 1e-12);
/// ```
pub fn parity_basis(axes: &[[f64; 3]], rank_rtol: f64) -> Result<ParityBasis, NumericError> {
    let unit = normalise_axes(axes)?;
    super::lstsq::check_rtol(rank_rtol)?;
    let n = unit.len();
    if n == 0 {
        return Err(NumericError::TooFewSensors { got: 0, need: 1 });
    }
    let h = Mat::from_fn(n, 3, |i, c| unit[i][c]);
    let svd = h.svd().map_err(|e| SvdFailure::new("H (parity)", e))?;
    let s = svd.S().column_vector();
    let sv: Vec<f64> = (0..n.min(3)).map(|i| s[i]).collect();
    let rank = axes_rank(&sv, rank_rtol);
    let u = svd.U();
    let v = (rank..n)
        .map(|col| (0..n).map(|row| u[(row, col)]).collect())
        .collect();
    Ok(ParityBasis {
        v,
        rank,
        singular_values: sv,
    })
}

/// The principal angles 0 ≤ θ_1 ≤ … ≤ θ_q ≤ π/2 between span(rows of `a`) and
/// span(rows of `b`), q = min of the two dimensions.
///
/// Each span is orthonormalised by a thin SVD (Q_A, Q_B, rank at
/// [`DEFAULT_RANK_RTOL`]); with Q_B the smaller, cos θ_i are the singular values of
/// Q_Aᵀ Q_B and sin θ_i those of Q_B − Q_A Q_Aᵀ Q_B. θ_i is taken from the sine when
/// cos² θ_i ≥ 1/2 and from the cosine otherwise, so small angles keep full relative
/// accuracy (Björck–Golub; Knyazev–Argentati).
///
/// ```
/// use redimu::numeric::principal_angles;
/// let th = principal_angles(&[vec![1.0, 0.0, 0.0]], &[vec![1.0, 1.0, 0.0]]).unwrap();
/// assert!((th[0] - std::f64::consts::FRAC_PI_4).abs() < 1e-15);
/// ```
pub fn principal_angles<A: AsRef<[f64]>, B: AsRef<[f64]>>(
    a: &[A],
    b: &[B],
) -> Result<Vec<f64>, NumericError> {
    let n = a
        .first()
        .map(|r| r.as_ref().len())
        .or_else(|| b.first().map(|r| r.as_ref().len()))
        .ok_or_else(|| NumericError::InvalidArgument("principal_angles: empty bases".into()))?;
    let qa = orthonormal_columns(a, n, "principal_angles: basis a")?;
    let qb = orthonormal_columns(b, n, "principal_angles: basis b")?;
    let (qa, qb) = if qb.ncols() <= qa.ncols() {
        (qa, qb)
    } else {
        (qb, qa)
    };
    let (p, q) = (qa.ncols(), qb.ncols());
    if q == 0 {
        return Ok(Vec::new());
    }
    // C = Q_Aᵀ Q_B (p × q); S = Q_B − Q_A C (n × q)
    let c = Mat::from_fn(p, q, |i, j| (0..n).map(|t| qa[(t, i)] * qb[(t, j)]).sum());
    let s = Mat::from_fn(n, q, |t, j| {
        qb[(t, j)] - (0..p).map(|i| qa[(t, i)] * c[(i, j)]).sum::<f64>()
    });
    let cos = singular_values(&c, "Q_A^T Q_B")?;
    let sin = singular_values(&s, "Q_B - Q_A Q_A^T Q_B")?;
    let mut cos_q = vec![0.0; q];
    cos_q[..cos.len().min(q)].copy_from_slice(&cos[..cos.len().min(q)]);
    let mut sin_q = vec![0.0; q];
    sin_q[..sin.len().min(q)].copy_from_slice(&sin[..sin.len().min(q)]);
    Ok((0..q)
        .map(|i| {
            let co = cos_q[i].min(1.0);
            let si = sin_q[q - 1 - i].min(1.0);
            if co * co >= 0.5 {
                si.asin()
            } else {
                co.acos()
            }
        })
        .collect())
}

/// Relative residual of a relation vector: ‖rᵀĤ‖₂ / ‖r‖₂ (0 exactly when r is in the
/// parity space; Ĥ has the unit axes as rows).
///
/// ```
/// use redimu::numeric::relation_residual;
/// let h = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 1.0, 1.0]];
/// let r = [1.0, 1.0, 1.0, -3f64.sqrt()];
/// assert!(relation_residual(&h, &r).unwrap() < 1e-15);
/// ```
pub fn relation_residual(axes: &[[f64; 3]], r: &[f64]) -> Result<f64, NumericError> {
    let unit = normalise_axes(axes)?;
    if r.len() != unit.len() {
        return Err(NumericError::LengthMismatch {
            what: "relation vector",
            expected: unit.len(),
            got: r.len(),
        });
    }
    let nr = r.iter().map(|x| x * x).sum::<f64>().sqrt();
    if !(nr.is_finite() && nr > 0.0) {
        return Err(NumericError::InvalidArgument(
            "relation vector is zero or not finite".into(),
        ));
    }
    let mut res = [0.0f64; 3];
    for (rj, aj) in r.iter().zip(&unit) {
        for c in 0..3 {
            res[c] += rj * aj[c];
        }
    }
    Ok((res[0] * res[0] + res[1] * res[1] + res[2] * res[2]).sqrt() / nr)
}

/// The column-separation index of a parity matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct ColumnSeparation {
    /// max over j ≠ k of |v_jᵀ v_k| / (‖v_j‖ ‖v_k‖) over the non-zero columns v_j of V.
    pub max_abs_cos: f64,
    /// The pair (j, k), j < k, attaining it (first in lexicographic order).
    pub pair: Option<(usize, usize)>,
    /// Columns of V that vanish (‖v_j‖ ≤ 1e-12 · max ‖v‖): sensors no parity relation
    /// sees, so their faults can be neither detected nor isolated.
    pub zero_columns: Vec<usize>,
}

/// Largest |cos| between two distinct columns of V (rows of `v` are the basis vectors):
/// max_(j<k) |v_jᵀ v_k| / (‖v_j‖ ‖v_k‖). A value of 1 means two sensors cannot be told
/// apart by the single-fault likelihood test.
///
/// ```
/// use redimu::numeric::column_separation;
/// // one relation a − b: columns (1) and (−1) are parallel
/// let s = column_separation(&[vec![1.0, -1.0]]).unwrap();
/// assert_eq!(s.max_abs_cos, 1.0);
/// ```
pub fn column_separation<R: AsRef<[f64]>>(v: &[R]) -> Result<ColumnSeparation, NumericError> {
    let n = v
        .first()
        .map(|r| r.as_ref().len())
        .ok_or_else(|| NumericError::InvalidArgument("column_separation: V has no rows".into()))?;
    check_rows(v, n, "column_separation: V")?;
    let col = |j: usize| v.iter().map(move |r| r.as_ref()[j]);
    let norms: Vec<f64> = (0..n)
        .map(|j| col(j).map(|x| x * x).sum::<f64>().sqrt())
        .collect();
    let big = norms.iter().copied().fold(0.0, f64::max);
    let zero_columns: Vec<usize> = (0..n).filter(|&j| norms[j] <= 1e-12 * big).collect();
    let mut best = 0.0;
    let mut pair = None;
    for j in 0..n {
        for k in j + 1..n {
            if zero_columns.contains(&j) || zero_columns.contains(&k) {
                continue;
            }
            let d: f64 = col(j).zip(col(k)).map(|(x, y)| x * y).sum();
            let c = (d.abs() / (norms[j] * norms[k])).min(1.0);
            if pair.is_none() || c > best {
                best = c;
                pair = Some((j, k));
            }
        }
    }
    Ok(ColumnSeparation {
        max_abs_cos: best,
        pair,
        zero_columns,
    })
}

fn check_rows<R: AsRef<[f64]>>(
    rows: &[R],
    n: usize,
    what: &'static str,
) -> Result<(), NumericError> {
    for r in rows {
        let r = r.as_ref();
        if r.len() != n {
            return Err(NumericError::LengthMismatch {
                what,
                expected: n,
                got: r.len(),
            });
        }
        if r.iter().any(|x| !x.is_finite()) {
            return Err(NumericError::InvalidArgument(format!(
                "{what}: non-finite entry"
            )));
        }
    }
    Ok(())
}

/// Orthonormal basis (as columns, n × rank) of the span of `rows`, by thin SVD.
fn orthonormal_columns<R: AsRef<[f64]>>(
    rows: &[R],
    n: usize,
    what: &'static str,
) -> Result<Mat<f64>, NumericError> {
    check_rows(rows, n, what)?;
    if rows.is_empty() || n == 0 {
        return Ok(Mat::zeros(n, 0));
    }
    let at = Mat::from_fn(n, rows.len(), |t, i| rows[i].as_ref()[t]);
    let svd = at.thin_svd().map_err(|e| SvdFailure::new(what, e))?;
    let s = svd.S().column_vector();
    let sv: Vec<f64> = (0..n.min(rows.len())).map(|i| s[i]).collect();
    let r = numeric_rank(&sv, DEFAULT_RANK_RTOL);
    let u = svd.U();
    Ok(Mat::from_fn(n, r, |t, j| u[(t, j)]))
}

fn singular_values(m: &Mat<f64>, what: &'static str) -> Result<Vec<f64>, NumericError> {
    if m.nrows() == 0 || m.ncols() == 0 {
        return Ok(Vec::new());
    }
    m.singular_values()
        .map_err(|e| NumericError::Svd(SvdFailure::new(what, e)))
}

/// Absolute singular-value tolerance of [`column_rank`]: the columns of an
/// orthonormal parity matrix V have entries of size at most 1.
pub const COLUMN_RANK_TOL: f64 = 1e-9;

/// The rank of the columns `cols` of V (rows of `v` are the basis vectors of an
/// orthonormal parity matrix): the number of singular values of V_cols above
/// [`COLUMN_RANK_TOL`], from faer's SVD. 0 when V has no rows or `cols` is empty.
///
/// ```
/// use redimu::numeric::parity::column_rank;
/// let v = [vec![1.0, -1.0, 0.0], vec![0.0, 0.0, 0.0]];
/// assert_eq!(column_rank(&v, &[0, 1]).unwrap(), 1);
/// assert_eq!(column_rank(&v, &[2]).unwrap(), 0);
/// ```
pub fn column_rank<R: AsRef<[f64]>>(v: &[R], cols: &[usize]) -> Result<usize, NumericError> {
    if v.is_empty() || cols.is_empty() {
        return Ok(0);
    }
    let a = Mat::from_fn(v.len(), cols.len(), |i, k| v[i].as_ref()[cols[k]]);
    let svd = a.svd().map_err(|e| SvdFailure::new("V (column rank)", e))?;
    let s = svd.S().column_vector();
    Ok((0..v.len().min(cols.len()))
        .filter(|&i| s[i] > COLUMN_RANK_TOL)
        .count())
}
