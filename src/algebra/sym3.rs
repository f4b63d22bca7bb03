//! Packed symmetric 3×3 matrices in f64: the Gram matrices G = Σⱼ wⱼ aⱼaⱼᵀ of unit
//! sensor axes, stored as (xx, xy, xz, yy, yz, zz), with their inverse in closed form.
//!
//! This is the one float helper below the float path: the fast sweep over failure
//! sets, the rank test of the file reader, the f64 reliability of `analyze` and the
//! objectives of the array search all use it. Nothing exact is decided with it.
//!
//! For G = [[a, b, c], [b, d, e], [c, e, f]] the adjugate is
//! adj G = [[df − e², ce − bf, be − cd], ·, [af − c², bc − ae], ·, ·, [ad − b²]]
//! and det G = a(df − e²) − b(bf − ce) + c(be − cd), so
//! tr G⁻¹ = (df − e² + af − c² + ad − b²)/det G.
//!
//! # Examples
//! ```
//! use redimu::algebra::sym3;
//! let g = sym3::gram(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]]);
//! assert_eq!(g, [1.0, 0.0, 0.0, 1.0, 0.0, 2.0]);
//! assert_eq!(sym3::inv_trace(&g), Some((2.5, 9.0 / 4.0)));
//! assert_eq!(sym3::inverse(&g).unwrap(), [1.0, 0.0, 0.0, 1.0, 0.0, 0.5]);
//! ```

/// (xx, xy, xz, yy, yz, zz) of a symmetric 3×3 matrix.
pub type Sym3 = [f64; 6];

/// Relative determinant tolerance of the rank test: G is singular when
/// det G ≤ `DET_RTOL` · (tr G / 3)³. The ratio det G/(tr G/3)³ = 27 λ₁λ₂λ₃/(λ₁+λ₂+λ₃)³
/// is 1 for an isotropic G, and about 27 λ_min/(8 λ_max) when one eigenvalue is small
/// and the other two equal λ_max.
pub const DET_RTOL: f64 = 1e-10;

/// w aaᵀ.
#[inline(always)]
pub fn outer(a: &[f64; 3], w: f64) -> Sym3 {
    [
        w * a[0] * a[0],
        w * a[0] * a[1],
        w * a[0] * a[2],
        w * a[1] * a[1],
        w * a[1] * a[2],
        w * a[2] * a[2],
    ]
}

/// a + b.
#[inline(always)]
pub fn add(a: &Sym3, b: &Sym3) -> Sym3 {
    std::array::from_fn(|k| a[k] + b[k])
}

/// a − b.
#[inline(always)]
pub fn sub(a: &Sym3, b: &Sym3) -> Sym3 {
    std::array::from_fn(|k| a[k] - b[k])
}

/// The Gram matrix Σ aaᵀ of a set of axes (unit weights).
pub fn gram<'a>(axes: impl IntoIterator<Item = &'a [f64; 3]>) -> Sym3 {
    axes.into_iter()
        .fold([0.0; 6], |g, a| add(&g, &outer(a, 1.0)))
}

/// (adj G, det G) over any ring (f64 here; the exact rows of the float path use it
/// over the integers): the closed form of the module docs, written once.
#[inline(always)]
pub fn adj_det<T>(g: &[T; 6]) -> ([T; 6], T)
where
    T: std::ops::Add<Output = T> + std::ops::Sub<Output = T>,
    for<'x> &'x T: std::ops::Mul<&'x T, Output = T>,
{
    let [a, b, c, d, e, f] = g;
    let adj = [
        d * f - e * e,
        c * e - b * f,
        b * e - c * d,
        a * f - c * c,
        b * c - a * e,
        a * d - b * b,
    ];
    let det = a * &adj[0] + b * &adj[1] + c * &adj[2];
    (adj, det)
}

/// Whether G has rank 3 by the relative test of [`DET_RTOL`].
///
/// **The rank rule of redimu** (one rule for every route): a set of kept sensors spans
/// when the *unweighted* Gram matrix of its unit axes, G = Σ âⱼâⱼᵀ, has
/// det G > [`DET_RTOL`] · (tr G / 3)³. σ never enters: it weights the estimate, not
/// whether three axes span. The SVD routes apply the same rule to the singular values
/// of the unit H ([`spans_singular_values`]: det G = Π σᵢ², tr G = Σ σᵢ²), and the
/// exact fallback of the float path decides it in rationals on the input's decimals.
#[inline(always)]
pub fn spans(g: &Sym3, det: f64) -> bool {
    let t3 = (g[0] + g[3] + g[5]) / 3.0;
    det.is_finite() && det > DET_RTOL * t3 * t3 * t3
}

/// The rank rule of [`spans`] on the singular values σ₁ ≥ σ₂ ≥ σ₃ of a unit-row H:
/// Π σᵢ² > [`DET_RTOL`] · (Σ σᵢ² / 3)³. Fewer than three values: does not span.
pub fn spans_singular_values(sv: &[f64]) -> bool {
    if sv.len() < 3 {
        return false;
    }
    let l: Vec<f64> = sv.iter().map(|s| s * s).collect();
    let det: f64 = l.iter().take(3).product();
    let t3 = l.iter().sum::<f64>() / 3.0;
    det.is_finite() && det > DET_RTOL * t3 * t3 * t3
}

/// (tr G⁻¹, 9 / tr G), or `None` when G is singular by the relative test.
/// 9 / tr G is the lower bound of tr G⁻¹ (equality iff G is a multiple of I).
#[inline(always)]
pub fn inv_trace(g: &Sym3) -> Option<(f64, f64)> {
    let (adj, det) = adj_det(g);
    spans(g, det).then(|| ((adj[0] + adj[3] + adj[5]) / det, 9.0 / (g[0] + g[3] + g[5])))
}

/// G⁻¹, or `None` when G is singular by the relative test.
#[inline(always)]
pub fn inverse(g: &Sym3) -> Option<Sym3> {
    let (adj, det) = adj_det(g);
    spans(g, det).then(|| adj.map(|x| x / det))
}

/// G v.
#[inline(always)]
pub fn mul_vec(g: &Sym3, v: &[f64; 3]) -> [f64; 3] {
    [
        g[0] * v[0] + g[1] * v[1] + g[2] * v[2],
        g[1] * v[0] + g[3] * v[1] + g[4] * v[2],
        g[2] * v[0] + g[4] * v[1] + g[5] * v[2],
    ]
}

/// G² (symmetric when G is).
#[inline(always)]
pub fn square(g: &Sym3) -> Sym3 {
    let [a, b, c, d, e, f] = *g;
    [
        a * a + b * b + c * c,
        a * b + b * d + c * e,
        a * c + b * e + c * f,
        b * b + d * d + e * e,
        b * c + d * e + e * f,
        c * c + e * e + f * f,
    ]
}

/// a · b.
#[inline(always)]
pub fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
#[inline(always)]
pub fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// a/|a|, or `None` when |a| ≤ `tiny` or a is not finite.
#[inline(always)]
pub fn unit(a: &[f64; 3], tiny: f64) -> Option<[f64; 3]> {
    let r = dot(a, a).sqrt();
    (r.is_finite() && r > tiny).then(|| [a[0] / r, a[1] / r, a[2] / r])
}

/// Each row divided by its Euclidean length (rows must be nonzero).
pub fn unit_rows(h: &[[f64; 3]]) -> Vec<[f64; 3]> {
    h.iter()
        .map(|a| {
            let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            [a[0] / l, a[1] / l, a[2] / l]
        })
        .collect()
}

/// tr G.
#[inline(always)]
pub fn trace(g: &Sym3) -> f64 {
    g[0] + g[3] + g[5]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_times_g_is_identity() {
        let g = gram(&[
            [1.0, 0.2, 0.1],
            [0.3, 1.0, -0.4],
            [0.0, 0.5, 1.0],
            [0.7, 0.7, 0.0],
        ]);
        let k = inverse(&g).unwrap();
        for (i, e) in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
            .iter()
            .enumerate()
        {
            let x = mul_vec(&g, &mul_vec(&k, e));
            for (j, v) in x.iter().enumerate() {
                assert!((v - (i == j) as i32 as f64).abs() < 1e-12);
            }
        }
        let (t, _) = inv_trace(&g).unwrap();
        assert!((t - trace(&k)).abs() < 1e-12);
        assert!(inverse(&gram(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])).is_none());
    }
}
