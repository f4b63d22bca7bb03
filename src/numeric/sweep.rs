//! The fast float sweep over failure sets: E_T² of every m-failure set from a
//! 3×3 Gram downdate, with no allocation per set.
//!
//! With unit axes âⱼ and weights wⱼ = 1/σⱼ², G = Σⱼ wⱼ âⱼâⱼᵀ. For a failure set F,
//! G_F = G − Σ_{j∈F} wⱼ âⱼâⱼᵀ and
//!
//! E_T(F)² = tr G_F⁻¹ = tr adj G_F / det G_F,
//!
//! both in closed form for a symmetric 3×3 matrix; the error of body axis i alone is
//! E_xi(F)² = (G_F⁻¹)ᵢᵢ = (adj G_F)ᵢᵢ / det G_F, so E_T² = E_x1² + E_x2² + E_x3². Sets are enumerated in
//! lexicographic order with a stack of partial downdates, so moving to the
//! next set costs one 6-entry subtraction per changed position. This is the
//! normal-equations route; [`super::failures`](mod@super::failures) (thin SVD of H_F) is the
//! independent one and the tests compare the two.
//!
//! Rank test: G_F is singular when det G_F ≤ [`SWEEP_DET_RTOL`] · (tr G_F / 3)³ (the
//! ratio is described at [`crate::algebra::sym3::DET_RTOL`]).
//!
//! Past `limit` sets for one m, `limit` failure sets are drawn uniformly (with a
//! seeded PCG generator, Floyd's algorithm) and the mean and worst are those of the
//! sample.
//!
//! # Examples
//! ```
//! use redimu::numeric::sweep::{sweep, SweepOptions};
//! // Doubled orthogonal triad: losing both x sensors is singular; E_R(6,0)² = 3/2.
//! let ax = [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
//!           [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]];
//! let w = [1.0; 6];
//! let r0 = sweep(&ax, &w, 0, &SweepOptions::default());
//! assert!((r0.mean_et2().unwrap() - 1.5).abs() < 1e-14);
//! let r2 = sweep(&ax, &w, 2, &SweepOptions::default());
//! assert_eq!(r2.singular_count, 3);
//! assert_eq!(r2.singular[0], vec![0, 1]);
//! ```

use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;

/// Relative determinant tolerance of the rank test ([`crate::algebra::sym3::DET_RTOL`]).
pub const SWEEP_DET_RTOL: f64 = crate::algebra::sym3::DET_RTOL;
/// Default number of failure sets past which one m is sampled.
pub const EXHAUSTIVE_LIMIT: u64 = 200_000;
/// Default seed of the sampler (1592600928; printed in decimal).
pub const DEFAULT_SEED: u64 = 0x5eed_2960;

/// The largest `--limit` accepted: the most failure sets one m may sweep
/// (docs/robustness.md gives the time it takes at 40 sensors).
pub const MAX_LIMIT: u64 = 1_000_000;
/// How many singular sets are listed (all are counted).
pub const SINGULAR_LISTED: usize = 200;

/// Options of [`sweep`].
#[derive(Clone, Copy, Debug)]
pub struct SweepOptions {
    /// Enumerate every set when C(n, m) ≤ limit, else sample `limit` sets.
    pub limit: u64,
    /// Seed of the sampler.
    pub seed: u64,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            limit: EXHAUSTIVE_LIMIT,
            seed: DEFAULT_SEED,
        }
    }
}

/// What one sweep found.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// Number of failed sensors.
    pub m: usize,
    /// Sets examined.
    pub sets: u64,
    /// Whether every set was examined (else a seeded uniform sample).
    pub exhaustive: bool,
    /// Sets with rank 3.
    pub spanning: u64,
    /// Σ E_T² over the spanning sets.
    pub sum_et2: f64,
    /// Σ E_xi² (i = 1, 2, 3) over the spanning sets.
    pub sum_ex2: [f64; 3],
    /// The largest E_xi² over the spanning sets, per axis (each from its own set).
    pub worst_ex2: [f64; 3],
    /// Σ 9 / tr G_F over the spanning sets (the Pejsa bound E_T² ≥ 9 / tr G_F).
    pub sum_bound2: f64,
    /// The largest E_T² and its failure set (first in enumeration order on ties).
    pub worst: Option<(Vec<usize>, f64)>,
    /// The bound 9 / tr G_F of the worst set.
    pub worst_bound2: f64,
    /// Number of singular sets.
    pub singular_count: u64,
    /// The first [`SINGULAR_LISTED`] singular sets.
    pub singular: Vec<Vec<usize>>,
}

impl Sweep {
    /// E_R² = mean E_T² over all sets, `None` when some set is singular.
    pub fn mean_et2(&self) -> Option<f64> {
        (self.singular_count == 0 && self.sets > 0).then(|| self.sum_et2 / self.sets as f64)
    }
    /// (RMS E_x1, E_x2, E_x3) = √(mean (G_F⁻¹)ᵢᵢ) over all sets, `None` when some set
    /// is singular.
    pub fn ex_rms(&self) -> Option<[f64; 3]> {
        (self.singular_count == 0 && self.sets > 0)
            .then(|| self.sum_ex2.map(|x| (x / self.sets as f64).sqrt()))
    }
    /// (worst E_x1, E_x2, E_x3) = √(max (G_F⁻¹)ᵢᵢ) over the spanning sets.
    pub fn ex_worst(&self) -> Option<[f64; 3]> {
        (self.spanning > 0).then(|| self.worst_ex2.map(f64::sqrt))
    }
    /// Mean E_T² over the spanning sets only.
    pub fn mean_et2_spanning(&self) -> Option<f64> {
        (self.spanning > 0).then(|| self.sum_et2 / self.spanning as f64)
    }
    /// Mean of the bound 9 / tr G_F over the spanning sets (9/(n − m) for unit weights).
    pub fn mean_bound2(&self) -> Option<f64> {
        (self.spanning > 0).then(|| self.sum_bound2 / self.spanning as f64)
    }
}

use crate::algebra::sym3::{adj_det, outer, spans, sub, trace, Sym3 as G6};

/// C(n, m) saturating at u64::MAX.
pub use crate::array::failure_sets::binomial_u64 as binomial_sat;

struct Acc {
    out: Sweep,
}

impl Acc {
    #[inline(always)]
    fn add(&mut self, g: &G6, set: &[usize]) {
        self.out.sets += 1;
        let (adj, det) = adj_det(g);
        if spans(g, det) {
            // as sym3::inv_trace, with the diagonal of G⁻¹ kept
            let t = (adj[0] + adj[3] + adj[5]) / det;
            let b = 9.0 / trace(g);
            for (i, k) in [0, 3, 5].into_iter().enumerate() {
                let x = adj[k] / det;
                self.out.sum_ex2[i] += x;
                self.out.worst_ex2[i] = self.out.worst_ex2[i].max(x);
            }
            self.out.spanning += 1;
            self.out.sum_et2 += t;
            self.out.sum_bound2 += b;
            let better = match &self.out.worst {
                None => true,
                Some((_, w)) => t > *w,
            };
            if better {
                match &mut self.out.worst {
                    Some((s, w)) => {
                        s.clear();
                        s.extend_from_slice(set);
                        *w = t;
                    }
                    None => self.out.worst = Some((set.to_vec(), t)),
                }
                self.out.worst_bound2 = b;
            }
        } else {
            self.out.singular_count += 1;
            if self.out.singular.len() < SINGULAR_LISTED {
                self.out.singular.push(set.to_vec());
            }
        }
    }
}

/// E_T² over the m-failure sets of the unit axes `unit` with weights `w` (= 1/σ²).
/// `unit` must hold unit vectors and `w` positive finite weights of the same length.
pub fn sweep(unit: &[[f64; 3]], w: &[f64], m: usize, opts: &SweepOptions) -> Sweep {
    let n = unit.len();
    let rows: Vec<G6> = unit.iter().zip(w).map(|(a, &x)| outer(a, x)).collect();
    let mut g = [0.0; 6];
    for r in &rows {
        for k in 0..6 {
            g[k] += r[k];
        }
    }
    let total = binomial_sat(n, m);
    let mut acc = Acc {
        out: Sweep {
            m,
            sets: 0,
            exhaustive: total <= opts.limit,
            spanning: 0,
            sum_et2: 0.0,
            sum_ex2: [0.0; 3],
            worst_ex2: [0.0; 3],
            sum_bound2: 0.0,
            worst: None,
            worst_bound2: 0.0,
            singular_count: 0,
            singular: Vec::new(),
        },
    };
    if m > n {
        return acc.out;
    }
    if total <= opts.limit {
        exhaustive(&rows, &g, m, &mut acc);
    } else {
        sampled(&rows, &g, m, opts, &mut acc);
    }
    acc.out
}

fn exhaustive(rows: &[G6], g: &G6, m: usize, acc: &mut Acc) {
    let n = rows.len();
    if m == 0 {
        acc.add(g, &[]);
        return;
    }
    let mut idx: Vec<usize> = (0..m).collect();
    let mut part: Vec<G6> = vec![*g; m + 1];
    for k in 0..m {
        part[k + 1] = sub(&part[k], &rows[idx[k]]);
    }
    loop {
        acc.add(&part[m], &idx);
        let mut i = m;
        loop {
            if i == 0 {
                return;
            }
            i -= 1;
            if idx[i] < n - m + i {
                break;
            }
        }
        idx[i] += 1;
        for j in i + 1..m {
            idx[j] = idx[j - 1] + 1;
        }
        for k in i..m {
            part[k + 1] = sub(&part[k], &rows[idx[k]]);
        }
    }
}

fn sampled(rows: &[G6], g: &G6, m: usize, opts: &SweepOptions, acc: &mut Acc) {
    let n = rows.len();
    let mut rng =
        Pcg64Mcg::seed_from_u64(opts.seed ^ (m as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut set: Vec<usize> = Vec::with_capacity(m);
    let mut mark = vec![false; n];
    for _ in 0..opts.limit {
        // Floyd's algorithm: a uniform m-subset of 0..n.
        set.clear();
        for j in n - m..n {
            let t = rng.random_range(0..=j);
            let pick = if mark[t] { j } else { t };
            mark[pick] = true;
            set.push(pick);
        }
        set.sort_unstable();
        let gs = if 2 * m <= n {
            set.iter().fold(*g, |acc, &j| sub(&acc, &rows[j]))
        } else {
            let mut s = [0.0; 6];
            for (j, r) in rows.iter().enumerate() {
                if !mark[j] {
                    for k in 0..6 {
                        s[k] += r[k];
                    }
                }
            }
            s
        };
        for &j in &set {
            mark[j] = false;
        }
        acc.add(&gs, &set);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sampled_matches_exhaustive_mean_roughly() {
        let ax: Vec<[f64; 3]> = (0..12)
            .map(|k| {
                let p = k as f64 * 0.7;
                let z = (k as f64 * 0.31).cos();
                let r = (1.0 - z * z).sqrt();
                [r * p.cos(), r * p.sin(), z]
            })
            .collect();
        let w = vec![1.0; 12];
        let e = sweep(&ax, &w, 4, &SweepOptions::default());
        let s = sweep(
            &ax,
            &w,
            4,
            &SweepOptions {
                limit: 100,
                seed: 1,
            },
        );
        assert!(e.exhaustive && !s.exhaustive);
        assert_eq!(e.sets, 495);
        assert_eq!(s.sets, 100);
        let (a, b) = (e.mean_et2().unwrap(), s.mean_et2().unwrap());
        assert!((a - b).abs() / a < 0.2);
    }
}
