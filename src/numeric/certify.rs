//! Certified float figures: a rigorous forward-error bound on tr G⁻¹ of a 3×3 Gram
//! matrix computed in f64, the exact rational recomputation of the sets whose bound is
//! too wide, and the printing of only the digits a bound certifies.
//!
//! **The bound** (docs/numeric.md states the model). Let Ĝ be the f64 Gram matrix and
//! G the exact one of the input's decimals, with ‖G − Ĝ‖₂ ≤ δ (from [`gram_error`]).
//! The closed forms t̂ = fl(tr adj Ĝ / det Ĝ) and x̂ᵢ = fl((adj Ĝ)ᵢᵢ / det Ĝ) are
//! evaluated with running error bounds (each 2×2 minor and the determinant within γ₄
//! of the sum of the absolute values of their terms, γₖ = ku/(1 − ku), u = 2⁻⁵³). With
//! Fᵢ ≥ ‖Ĝ⁻¹eᵢ‖₂, F² = ΣFᵢ² and δF < 1 ([`inv_bound`]),
//!
//! |(G⁻¹)ᵢᵢ − (Ĝ⁻¹)ᵢᵢ| ≤ δFᵢ²/(1 − δF),   |tr G⁻¹ − tr Ĝ⁻¹| ≤ δF²/(1 − δF),
//!
//! so E_T² = tr G⁻¹ and each E_xi² = (G⁻¹)ᵢᵢ of a set are certified by one
//! computation; each bound is enlarged by 1 + 2⁻²⁰ for its own rounding. Where δF ≥ 1
//! the set is not certified in f64.
//!
//! # Examples
//! ```
//! use redimu::numeric::certify::{inv_trace_bound, fmt_certified};
//! let g = [2.0, 0.0, 0.0, 1.0, 0.0, 1.0];
//! let (t, e) = inv_trace_bound(&g, 0.0).unwrap();
//! assert_eq!(t, 2.5);
//! assert!(e < 1e-14);
//! assert_eq!(fmt_certified(2.5, e, 9), "2.500000000");
//! assert_eq!(fmt_certified(719.382717053, 3e-5, 9), "719.3827");
//! ```

use crate::algebra::sym3::{self, Sym3};
use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// The unit roundoff of f64, u = 2⁻⁵³.
pub const U: f64 = f64::EPSILON / 2.0;

/// Per-entry error of a unit axis read and normalised in f64, in units of u: the
/// decimal's rounding (u), the squares, the sum, the square root and the division
/// (about 5u), with room for exact entries evaluated in f64 (a few u each).
pub const AXIS_ERR_U: f64 = 16.0;

/// γₖ = ku/(1 − ku).
#[inline(always)]
pub fn gamma(k: f64) -> f64 {
    k * U / (1.0 - k * U)
}

/// A bound on ‖Ĝ − G‖₂ for a Gram matrix Σ wⱼ âⱼâⱼᵀ formed in f64 by `adds` additions
/// and subtractions of rows whose weights sum to `w_sum` (every row that entered, kept
/// or downdated), the weights wⱼ each within 4u and the axes within [`AXIS_ERR_U`]·u per
/// entry: each entry of a row is within (2·16 + 4 + 2)u·wⱼ (plus second order) and each
/// addition adds u·(partial sum) ≤ u·w_sum; ‖·‖₂ ≤ ‖·‖_F ≤ 3 · max entry.
#[inline(always)]
pub fn gram_error(adds: usize, w_sum: f64) -> f64 {
    3.0 * gamma(adds as f64 + 2.0 * AXIS_ERR_U + 8.0) * w_sum
}

/// A value with its absolute error bound: |value − exact| ≤ bound.
pub type Bounded = (f64, f64);

/// tr Ĝ⁻¹ and the diagonal (Ĝ⁻¹)ᵢᵢ of a 3×3 Gram matrix, each with a bound against
/// the exact G (from [`inv_bound`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct InvBound {
    /// tr G⁻¹ (E_T² of a set).
    pub trace: Bounded,
    /// (G⁻¹)ᵢᵢ, i = 1, 2, 3 (E_xi² of a set).
    pub diag: [Bounded; 3],
}

/// The packed indices of column i of a symmetric 3×3 matrix.
const COLUMNS: [[usize; 3]; 3] = [[0, 1, 2], [1, 3, 4], [2, 4, 5]];
/// The packed indices of the diagonal.
const DIAG: [usize; 3] = [0, 3, 5];

/// (t̂, bound) with t̂ the f64 value of tr Ĝ⁻¹ by the closed form and |t̂ − tr G⁻¹| ≤
/// bound for every G with ‖G − Ĝ‖₂ ≤ `delta`; `None` when that cannot be certified
/// (the trace of [`inv_bound`]).
#[inline(always)]
pub fn inv_trace_bound(g: &Sym3, delta: f64) -> Option<(f64, f64)> {
    inv_bound(g, delta).map(|b| b.trace)
}

/// tr Ĝ⁻¹ and (Ĝ⁻¹)ᵢᵢ by the closed forms tr adj Ĝ/det Ĝ and (adj Ĝ)ᵢᵢ/det Ĝ, each with
/// a bound against every G with ‖G − Ĝ‖₂ ≤ `delta`; `None` when that cannot be
/// certified (Ĝ not certainly positive definite, or δ·F ≥ 1 below).
///
/// Evaluation: each entry of adj Ĝ and det Ĝ within γ₄ of the sum of the absolute
/// values of its terms, so a quotient x̂ = a/det is within (e_a + |x̂| e_det)/(det − e_det)
/// + u|x̂| of the quotient of the exact-in-Ĝ values.
///
/// Perturbation: with Fᵢ ≥ ‖Ĝ⁻¹eᵢ‖₂ (column i of adj Ĝ/det Ĝ, its entries enlarged by
/// their running errors), F² = ΣFᵢ² ≥ ‖Ĝ⁻¹‖_F ≥ ‖Ĝ⁻¹‖₂ and δF < 1: ‖G⁻¹‖₂ ≤ F/(1 − δF)
/// (Neumann series), ‖G⁻¹eᵢ‖₂ ≤ Fᵢ/(1 − δF), and since G⁻¹ − Ĝ⁻¹ = G⁻¹(Ĝ − G)Ĝ⁻¹,
///
/// |(G⁻¹)ᵢᵢ − (Ĝ⁻¹)ᵢᵢ| = |eᵢᵀG⁻¹(Ĝ − G)Ĝ⁻¹eᵢ| ≤ δFᵢ²/(1 − δF),
///
/// and for the trace, the sum over i: δF²/(1 − δF). Positive definiteness of Ĝ by
/// Sylvester's criterion, each leading minor above its own error bound; then G is
/// positive definite too (δ < 1/F ≤ λ_min(Ĝ)). Every bound is enlarged by 1 + 2⁻²⁰ for
/// its own rounding.
#[inline(always)]
pub fn inv_bound(g: &Sym3, delta: f64) -> Option<InvBound> {
    let p = inv_parts(g, delta)?;
    let round = 1.0 + 1.0 / 1048576.0;
    let tr_adj = p.adj[0] + p.adj[3] + p.adj[5];
    let e_tr = p.g4 * (p.abs[0] + p.abs[3] + p.abs[5]);
    let (t, e_eval) = p.quotient(tr_adj, e_tr);
    let e_pert = delta * p.big_f * p.big_f / (1.0 - p.df);
    let trace = (t, (e_eval + e_pert) * round);
    let entry = |i: usize| {
        let k = DIAG[i];
        let (x, e_x) = p.quotient(p.adj[k], p.g4 * p.abs[k]);
        (x, (e_x + delta * p.col2[i] / (1.0 - p.df)) * round)
    };
    // written out, as below: `array::map` and `from_fn` were out-of-line calls per entry
    let diag = [entry(0), entry(1), entry(2)];
    let pos = |(x, e): Bounded| e.is_finite() && x > 0.0;
    let ok = trace.1.is_finite() && t > 0.0 && pos(diag[0]) && pos(diag[1]) && pos(diag[2]);
    ok.then_some(InvBound { trace, diag })
}

/// What [`inv_bound`] and [`m_matrix_bound`] share: adj Ĝ and det Ĝ with the sums of
/// the absolute values of the terms of each minor (`abs`), the determinant's running
/// error `e_det`, Fᵢ² (`col2`), F and δF (< 1); `None` where Ĝ is not certainly
/// positive definite or δF ≥ 1.
struct InvParts {
    adj: Sym3,
    det: f64,
    abs: [f64; 6],
    e_det: f64,
    g4: f64,
    col2: [f64; 3],
    big_f: f64,
    df: f64,
}

impl InvParts {
    /// x/det Ĝ with its bound against the quotient of the exact-in-Ĝ values, from the
    /// running error `e_x` of x.
    #[inline(always)]
    fn quotient(&self, x: f64, e_x: f64) -> Bounded {
        let q = x / self.det;
        (
            q,
            (e_x + q.abs() * self.e_det) / (self.det - self.e_det) + U * q.abs(),
        )
    }
}

#[inline(always)]
fn inv_parts(g: &Sym3, delta: f64) -> Option<InvParts> {
    let [a, b, c, d, e, f] = *g;
    let (adj, det) = sym3::adj_det(g);
    // |terms| of each minor.
    let abs = [
        (d * f).abs() + (e * e).abs(),
        (c * e).abs() + (b * f).abs(),
        (b * e).abs() + (c * d).abs(),
        (a * f).abs() + (c * c).abs(),
        (b * c).abs() + (a * e).abs(),
        (a * d).abs() + (b * b).abs(),
    ];
    let g4 = gamma(4.0);
    let e_det = g4 * (a.abs() * abs[0] + b.abs() * abs[1] + c.abs() * abs[2]);
    let tr_adj = adj[0] + adj[3] + adj[5];
    // Sylvester: a > 0, ad − b² > its error, det > its error.
    if !(det.is_finite() && tr_adj.is_finite()) || a <= 0.0 || adj[5] <= g4 * abs[5] {
        return None;
    }
    if det <= e_det {
        return None;
    }
    // Fᵢ² ≥ ‖Ĝ⁻¹eᵢ‖²: every |adj entry| enlarged by its error.
    let sq = |k: usize| {
        let x = adj[k].abs() + g4 * abs[k];
        x * x
    };
    let scale = ((1.0 + 16.0 * U) / (det - e_det)).powi(2);
    let col = |[i, j, k]: [usize; 3]| (sq(i) + sq(j) + sq(k)) * scale;
    let col2 = [col(COLUMNS[0]), col(COLUMNS[1]), col(COLUMNS[2])];
    let big_f = (col2[0] + col2[1] + col2[2]).sqrt();
    let df = delta * big_f;
    // NaN counts as not below: no bound.
    if df.partial_cmp(&1.0) != Some(std::cmp::Ordering::Less) {
        return None;
    }
    Some(InvParts {
        adj,
        det,
        abs,
        e_det,
        g4,
        col2,
        big_f,
        df,
    })
}

/// M = (ĤᵀWĤ)⁻¹ĤᵀW of unit axes in f64, entrywise with a bound against the exact M of
/// the exact unit axes aⱼ and weights wⱼ when each computed axis âⱼ is within
/// [`AXIS_ERR_U`]·u per entry of aⱼ and each weight ŵⱼ within 8u of wⱼ; column j is
/// wⱼ G⁻¹aⱼ, G = Σ wⱼaⱼaⱼᵀ. `None` where [`inv_bound`]'s conditions fail.
///
/// With Ĝ formed by n additions (‖Ĝ − G‖₂ ≤ δ = [`gram_error`]`(n, Σŵ)`), the shared Fᵢ
/// and F of [`inv_bound`] (‖G⁻¹eᵢ‖₂ ≤ Fᵢ/(1 − δF), ‖Ĝ⁻¹‖₂ ≤ F) and ‖aⱼ‖ = 1:
///
/// |eᵢᵀ(wG⁻¹a − ŵĜ⁻¹â)| ≤ |w − ŵ|·Fᵢ/(1 − δF) + ŵ(δFᵢF/(1 − δF) + Fᵢ‖a − â‖₂ + e_q) + u|M̂ᵢⱼ|,
///
/// the three terms from w − ŵ, from G⁻¹ − Ĝ⁻¹ = G⁻¹(Ĝ − G)Ĝ⁻¹ and from a − â; e_q is
/// the running error of fl(Σₖ(adj Ĝ)ᵢₖâₖ / det Ĝ): each adjugate entry within γ₄ of the
/// sum of its terms' absolute values, the dot product within γ₃ of Σ|(adj Ĝ)ᵢₖâₖ|, the
/// quotient as in [`inv_bound`]. ‖a − â‖₂ ≤ √3·16u, |w − ŵ| ≤ 8u·ŵ(1 + 16u) (the weight's
/// 4u of the sweep's model, doubled for an f64 σ read from a decimal); every bound
/// times 1 + 2⁻²⁰.
pub fn m_matrix_bound(unit: &[[f64; 3]], w: &[f64]) -> Option<Vec<[Bounded; 3]>> {
    let g = unit
        .iter()
        .zip(w)
        .fold([0.0; 6], |g, (a, &x)| sym3::add(&g, &sym3::outer(a, x)));
    let w_sum: f64 = w.iter().sum();
    let delta = gram_error(unit.len(), w_sum * (1.0 + 4.0 * U * unit.len() as f64));
    let p = inv_parts(&g, delta)?;
    let round = 1.0 + 1.0 / 1048576.0;
    let da = 3f64.sqrt() * AXIS_ERR_U * U * (1.0 + 4.0 * U);
    let g3 = gamma(3.0);
    let cols = unit
        .iter()
        .zip(w)
        .map(|(a, &wj)| {
            std::array::from_fn(|i| {
                let row = COLUMNS[i];
                let dot = row.iter().zip(a).map(|(&k, x)| p.adj[k] * x).sum::<f64>();
                let e_dot = row
                    .iter()
                    .zip(a)
                    .map(|(&k, x)| p.g4 * p.abs[k] * x.abs() + g3 * (p.adj[k] * x).abs())
                    .sum::<f64>()
                    * (1.0 + 4.0 * U);
                let (q, e_q) = p.quotient(dot, e_dot);
                let m = wj * q;
                let fi = p.col2[i].sqrt() * (1.0 + 2.0 * U);
                let e_w = 8.0 * U * wj * (1.0 + 16.0 * U) * fi / (1.0 - p.df);
                let e_g = delta * fi * p.big_f / (1.0 - p.df);
                let e = e_w + wj * (e_g + fi * da + e_q) * (1.0 + 2.0 * U) + U * m.abs();
                (m, e * round)
            })
        })
        .collect::<Vec<[Bounded; 3]>>();
    cols.iter()
        .all(|c| c.iter().all(|(m, e)| m.is_finite() && e.is_finite()))
        .then_some(cols)
}

/// The exact Gram rows of a float array, over the decimals the input gives, in
/// integers: row j is xⱼxⱼᵀ/|xⱼ|² = (aᵢaₖ)/Σa² with a = xⱼ·lcm of its denominators,
/// and its weight 1/σⱼ² = wnumⱼ/wdenⱼ. Sums are kept over one common denominator
/// without reduction (no gcd: the cost of a sum of k rows grows like k², not with the
/// gcds of numbers thousands of digits long), and the values are rounded once.
#[derive(Clone, Debug)]
pub struct ExactRows {
    /// a of each row (xⱼ times the lcm of its denominators).
    a: Vec<[BigInt; 3]>,
    /// aᵢaₖ of each row, packed like [`Sym3`].
    num: Vec<[BigInt; 6]>,
    /// Σa² of each row.
    den: Vec<BigInt>,
    /// 1/σⱼ² as wnum/wden.
    wnum: Vec<BigInt>,
    wden: Vec<BigInt>,
    /// The weighted rows, formed once: num·wnum and den·wden of each row.
    wrow_num: Vec<[BigInt; 6]>,
    wrow_den: Vec<BigInt>,
}

impl ExactRows {
    /// From exact axes and exact σ² (each nonzero axis, each positive σ²).
    pub fn new(axes: &[[BigRational; 3]], sigma2: &[BigRational]) -> Option<ExactRows> {
        use num_integer::Integer;
        let mut num = Vec::with_capacity(axes.len());
        let mut den = Vec::with_capacity(axes.len());
        let mut rows = Vec::with_capacity(axes.len());
        for x in axes {
            let l = x.iter().fold(BigInt::one(), |l, q| l.lcm(q.denom()));
            let a: Vec<BigInt> = x.iter().map(|q| q.numer() * (&l / q.denom())).collect();
            let l2 = &a[0] * &a[0] + &a[1] * &a[1] + &a[2] * &a[2];
            if l2.is_zero() {
                return None;
            }
            let o = |i: usize, k: usize| &a[i] * &a[k];
            num.push([o(0, 0), o(0, 1), o(0, 2), o(1, 1), o(1, 2), o(2, 2)]);
            den.push(l2);
            rows.push([a[0].clone(), a[1].clone(), a[2].clone()]);
        }
        if sigma2.iter().any(|s| !s.is_positive()) {
            return None;
        }
        let wnum: Vec<BigInt> = sigma2.iter().map(|s| s.denom().clone()).collect();
        let wden: Vec<BigInt> = sigma2.iter().map(|s| s.numer().clone()).collect();
        let wrow_num = num
            .iter()
            .zip(&wnum)
            .map(|(r, w)| r.clone().map(|x| x * w))
            .collect();
        let wrow_den = den.iter().zip(&wden).map(|(l, w)| l * w).collect();
        Some(ExactRows {
            a: rows,
            num,
            den,
            wnum,
            wden,
            wrow_num,
            wrow_den,
        })
    }

    /// (N, D) with G = N/D the (weighted or unit) Gram matrix of the kept sensors.
    fn gram(&self, kept: &[usize], weighted: bool) -> ([BigInt; 6], BigInt) {
        let mut n: [BigInt; 6] = std::array::from_fn(|_| BigInt::zero());
        let mut d = BigInt::one();
        let (nums, dens) = if weighted {
            (&self.wrow_num, &self.wrow_den)
        } else {
            (&self.num, &self.den)
        };
        for &j in kept {
            let (rn, rd) = (&nums[j], &dens[j]);
            if *rd == d {
                for (x, y) in n.iter_mut().zip(rn) {
                    *x += y;
                }
            } else {
                for (x, y) in n.iter_mut().zip(rn) {
                    *x = &*x * rd + y * &d;
                }
                d *= rd;
            }
        }
        (n, d)
    }

    /// The rank rule of [`sym3::spans`], decided exactly on the decimals:
    /// det G > τ (tr G/3)³ with G = N/D ⇔ 27 det N · τ_den > τ_num (tr N)³.
    pub fn spans(&self, kept: &[usize]) -> bool {
        let (g, _) = self.gram(kept, false);
        let (_, det) = sym3::adj_det(&g);
        let t = &g[0] + &g[3] + &g[5];
        let tol = BigRational::from_float(sym3::DET_RTOL).unwrap_or_default();
        det * BigInt::from(27) * tol.denom() > tol.numer() * &t * &t * &t
    }

    /// The figures of the weighted Gram matrix G of the kept sensors, in units of s²:
    /// tr G⁻¹, (G⁻¹)ᵢᵢ and 9/tr G, each the correct rounding of the exact value (error
    /// u·|x|, or infinite outside the normal f64 range); `None` when det G = 0. With
    /// G = N/D: tr G⁻¹ = D · tr adj N / det N, (G⁻¹)ᵢᵢ = D · (adj N)ᵢᵢ / det N and
    /// 9/tr G = 9D/tr N.
    pub fn figures(&self, kept: &[usize], s2: &BigRational) -> Option<SetFigures> {
        let (g, d) = self.gram(kept, true);
        let (adj, det) = sym3::adj_det(&g);
        if det.is_zero() {
            return None;
        }
        let tr_adj = &adj[0] + &adj[3] + &adj[5];
        let tr = &g[0] + &g[3] + &g[5];
        let ds = &d * s2.denom();
        let den = det * s2.numer();
        let diag = DIAG.map(|k| ratio_f64(&ds * &adj[k], den.clone()));
        let trace = ratio_f64(&ds * tr_adj, den);
        let pejsa = ratio_f64(ds * BigInt::from(9), tr * s2.numer());
        Some(SetFigures {
            inv: InvBound { trace, diag },
            pejsa,
        })
    }
}

impl ExactRows {
    /// M = (HᵀWH)⁻¹HᵀW of the whole array on the decimals, entrywise: column j is
    /// wⱼG⁻¹aⱼ/|aⱼ| (G = N/D the weighted Gram matrix, aⱼ the integer row, wⱼ =
    /// wnumⱼ/wdenⱼ), so Mᵢⱼ = sᵢⱼ/√lⱼ with sᵢⱼ = wnumⱼ·D·(adj N aⱼ)ᵢ/(wdenⱼ·det N)
    /// rational and lⱼ = |aⱼ|² an integer. sᵢⱼ and lⱼ are each rounded once (2u), then
    /// √ and the quotient (u each): |M̂ᵢⱼ − Mᵢⱼ| ≤ 6u|M̂ᵢⱼ| (first order 5u), or an
    /// infinite bound outside the normal f64 range. `None` when det G = 0.
    pub fn m_matrix(&self) -> Option<Vec<[Bounded; 3]>> {
        let all: Vec<usize> = (0..self.a.len()).collect();
        let (g, d) = self.gram(&all, true);
        let (adj, det) = sym3::adj_det(&g);
        if det.is_zero() {
            return None;
        }
        let cols = (0..self.a.len())
            .map(|j| {
                let a = &self.a[j];
                let (l, el) = ratio_f64(self.den[j].clone(), BigInt::one());
                let scale = &self.wnum[j] * &d;
                let den = &self.wden[j] * &det;
                std::array::from_fn(|i| {
                    let c = COLUMNS[i];
                    let v = &adj[c[0]] * &a[0] + &adj[c[1]] * &a[1] + &adj[c[2]] * &a[2];
                    let (s, es) = ratio_f64(&scale * v, den.clone());
                    let m = s / l.sqrt();
                    let ok = es.is_finite() && el.is_finite() && m.is_finite();
                    let e = if s == 0.0 && es == 0.0 {
                        0.0
                    } else if ok {
                        6.0 * U * m.abs()
                    } else {
                        f64::INFINITY
                    };
                    (m, e)
                })
            })
            .collect();
        Some(cols)
    }
}

/// The certified figures of one failure set: E_T² = tr G⁻¹ and E_xi² = (G⁻¹)ᵢᵢ with
/// their bounds, and the Pejsa bound 9/tr G with its bound.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetFigures {
    /// tr G⁻¹ and (G⁻¹)ᵢᵢ.
    pub inv: InvBound,
    /// 9/tr G.
    pub pejsa: Bounded,
}

/// num/den (den ≠ 0, not necessarily reduced) rounded to f64, with its error bound.
fn ratio_f64(num: BigInt, den: BigInt) -> (f64, f64) {
    let x = num_traits::ToPrimitive::to_f64(&BigRational::new_raw(num.clone(), den))
        .unwrap_or(f64::NAN);
    if x == 0.0 {
        return (
            0.0,
            if num.is_zero() {
                0.0
            } else {
                f64::MIN_POSITIVE
            },
        );
    }
    if x.is_finite() && x.abs() >= f64::MIN_POSITIVE {
        // correctly rounded (num-rational's ratio_to_f64): u|x|, 2u allowed.
        (x, 2.0 * U * x.abs())
    } else {
        (x, f64::INFINITY)
    }
}

/// A rational to f64 with its error bound (u·|x| for a normal result; the f64 range
/// otherwise gives ∞ with an infinite bound).
pub fn rational_f64(q: &BigRational) -> (f64, f64) {
    let x = num_traits::ToPrimitive::to_f64(q).unwrap_or(f64::NAN);
    if x == 0.0 {
        return (0.0, if q.is_zero() { 0.0 } else { f64::MIN_POSITIVE });
    }
    if x.is_finite() && x.abs() >= f64::MIN_POSITIVE {
        // num-rational rounds its quotient; allow 2u for the conversion.
        (x, 2.0 * U * x.abs())
    } else {
        (x, f64::INFINITY)
    }
}

/// √x with a bound from |x̂ − x| ≤ e: |√x̂ − √x| ≤ e/√x̂ (for x̂ > e), plus the rounding
/// of the square root.
pub fn sqrt_bound(x: f64, e: f64) -> (f64, f64) {
    let r = x.sqrt();
    if x <= 0.0 || e >= x {
        return (r, e.sqrt().max(r));
    }
    (r, (e / (x - e).sqrt() + U * r) * (1.0 + 1.0 / 1048576.0))
}

/// `v` with at most `max_decimals` decimals, keeping only digits that the absolute
/// error bound `err` certifies: d decimals are printed when the whole interval
/// [v − err, v + err] rounds to the same d-decimal number, so that number is also the
/// correct rounding of the exact value. Past that, `v ± err` in scientific notation.
pub fn fmt_certified(v: f64, err: f64, max_decimals: usize) -> String {
    if !v.is_finite() || !err.is_finite() {
        return format!("{v:e} (not certified)");
    }
    common_digits(v - err, v + err, v.abs() >= 1e15, max_decimals)
        .unwrap_or_else(|| format!("{v:.6e} ± {err:.1e}"))
}

/// The digits common to every number of [lo, hi]: the most decimals d ≤
/// `max_decimals` at which both ends round to the same d-decimal number (so that number
/// is the correct rounding of any value inside; −0 and 0 count as one), in scientific
/// notation from 10¹⁵ on;
/// `None` when not even 0 decimals agree or an end is not finite.
pub fn fmt_enclosed(lo: f64, hi: f64, max_decimals: usize) -> Option<String> {
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    common_digits(lo, hi, lo.abs().max(hi.abs()) >= 1e15, max_decimals)
}

/// An angle in degrees known to lie in `e` (an enclosure such as
/// [`crate::algebra::f64_interval::F64Interval::sin2_to_degrees`]), to at most `decimals`
/// decimals, each certified ([`fmt_enclosed`]: the digits both ends share), or the
/// midpoint marked "(not certified)" where not even the units agree.
pub fn fmt_degrees(e: &crate::algebra::f64_interval::F64Interval, decimals: usize) -> String {
    fmt_enclosed(e.lo, e.hi, decimals)
        .unwrap_or_else(|| format!("{:.decimals$} (not certified)", e.mid()))
}

/// A nonnegative value known to lie in [lo, hi], in scientific notation to the most
/// significant digits (at most `max_decimals` after the point) on which both ends
/// round alike; where not even one digit agrees, `≤ hi` with hi rounded up to three
/// digits ([`fmt_sci_outward`]).
pub fn fmt_enclosed_sci(lo: f64, hi: f64, max_decimals: usize) -> String {
    if !(lo.is_finite() && hi.is_finite()) {
        return format!("[{lo:e}, {hi:e}] (not certified)");
    }
    if lo > 0.0 {
        if let Some(t) = common_digits(lo, hi, true, max_decimals) {
            return t;
        }
    }
    format!("≤ {}", fmt_sci_outward(hi, true))
}

/// `x` to three significant digits in scientific notation, rounded up (`up`) or down,
/// so that the decimal printed is ≥ x (or ≤ x): the end of an enclosure printed
/// outward. The mantissa is moved a further relative 10⁻¹² outward before rounding, to
/// cover the rounding of the scaling.
pub fn fmt_sci_outward(x: f64, up: bool) -> String {
    if !x.is_finite() {
        return format!("{x:e}");
    }
    if x.abs() < 1e-300 {
        // 0 itself, or too small for the scaling below: 0 is below it, 1e-300 above.
        return if (up && x <= 0.0) || (!up && x >= 0.0) {
            "0".into()
        } else if up {
            "1e-300".into()
        } else {
            "-1e-300".into()
        };
    }
    let e = x.abs().log10().floor() as i32;
    let m = x / 10f64.powi(e - 2);
    let m = if up {
        (m + m.abs() * 1e-12).ceil()
    } else {
        (m - m.abs() * 1e-12).floor()
    };
    // m has at most four digits (999.9… rounds up to 1000): print m·10^(e − 2) exactly.
    let (digits, e) = if m.abs() >= 1000.0 {
        ((m / 10.0).round() as i64, e + 1)
    } else {
        (m as i64, e)
    };
    let sign = if digits < 0 { "-" } else { "" };
    let a = digits.unsigned_abs();
    format!("{sign}{}.{:02}e{e}", a / 100, a % 100)
}

fn common_digits(lo: f64, hi: f64, big: bool, max_decimals: usize) -> Option<String> {
    (0..=max_decimals).rev().find_map(|d| {
        let (a, b) = if big {
            (format!("{:.*e}", d, lo), format!("{:.*e}", d, hi))
        } else {
            (format!("{:.*}", d, lo), format!("{:.*}", d, hi))
        };
        // −0.000 and 0.000 are one number: an interval about 0 prints as 0.
        let zero = |x: &str| !x.contains(|c: char| c.is_ascii_digit() && c != '0');
        let unsigned = |x: String| x.strip_prefix('-').map_or(x.clone(), str::to_string);
        if zero(&a) && zero(&b) {
            return Some(unsigned(a));
        }
        (a == b).then_some(a)
    })
}

/// A value known to lie in [lo, hi] to the most decimals (at most `max_decimals`) on
/// which both ends round alike: rounding is monotone, so every value between them,
/// the exact one too, rounds to the same decimal. Past that, `[lo, hi]`.
pub fn fmt_between(lo: f64, hi: f64, max_decimals: usize) -> String {
    if lo.is_finite() && hi.is_finite() {
        for d in (0..=max_decimals).rev() {
            let a = format!("{lo:.d$}");
            if a == format!("{hi:.d$}") {
                return a;
            }
        }
    }
    format!("[{lo:e}, {hi:e}]")
}

/// `digits` significant digits of √q, each certified (the decimal is the exact
/// truncation of √q), for values that f64 cannot hold.
pub fn sqrt_decimal(q: &BigRational, digits: u32) -> String {
    if !q.is_positive() {
        return "0".into();
    }
    // √q = √(p/d) = √(p·d)/d; choose 10^(2k) so that the integer part has `digits` digits.
    let (p, d) = (q.numer().clone(), q.denom().clone());
    let mut k: i64 = 0;
    let ten = BigInt::from(10);
    let target = num_traits::pow(ten.clone(), digits as usize);
    loop {
        let scale = |k: i64| -> (BigInt, BigInt) {
            if k >= 0 {
                (&p * num_traits::pow(ten.clone(), 2 * k as usize), d.clone())
            } else {
                (
                    p.clone(),
                    &d * num_traits::pow(ten.clone(), (-2 * k) as usize),
                )
            }
        };
        let (pn, dn) = scale(k);
        let r = (&pn * &dn).sqrt() / &dn;
        if r >= target {
            k -= 1;
            continue;
        }
        if r * &ten < target {
            k += 1;
            continue;
        }
        let (pn, dn) = scale(k);
        let r = (&pn * &dn).sqrt() / &dn;
        // √q ≈ r · 10^(−k)
        let s = r.to_string();
        let exp = s.len() as i64 - 1 - k;
        return format!("{}.{}e{}", &s[..1], &s[1..], exp);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats() {
        assert_eq!(fmt_certified(1.0, 0.0, 3), "1.000");
        assert_eq!(fmt_certified(0.9999999, 1e-6, 3), "1.000");
        assert_eq!(fmt_certified(0.0, 1e-15, 9), "0.000000000");
        assert_eq!(fmt_certified(-1e-12, 1e-15, 9), "0.000000000");
        assert_eq!(fmt_enclosed(1.23444, 1.23446, 4).as_deref(), Some("1.234"));
        assert_eq!(
            fmt_enclosed(54.73561031724534, 54.73561031724536, 4).as_deref(),
            Some("54.7356")
        );
        let s = sqrt_decimal(&BigRational::from_integer(2.into()), 6);
        assert_eq!(s, "1.41421e0");
        let big = BigRational::from_integer(num_traits::pow(BigInt::from(10), 600));
        assert_eq!(sqrt_decimal(&big, 4), "1.000e300");
    }
}
