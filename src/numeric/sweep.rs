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
//! Rank test: the one rule of [`crate::algebra::sym3::spans`], on the *unweighted* Gram
//! matrix of the kept unit axes (downdated beside the weighted one): singular when
//! det ≤ [`SWEEP_DET_RTOL`] · (tr / 3)³. Where the f64 value lies within the rule's
//! error band the rule is decided exactly on the input's decimals ([`ExactRows`]).
//!
//! Certified values: every E_T² and E_xi² carries the rigorous bound of
//! [`super::certify::inv_bound`]. A set whose downdated bound exceeds
//! [`REL_TARGET`] times its value (E_T² or any E_xi²) is recomputed from its kept rows (no cancellation against the
//! failed ones), and, if still too wide, exactly in rationals on the input's decimals
//! (at most [`EXACT_BUDGET`] sets per m). The weights are (σ_ref/σⱼ)² with σ_ref the
//! largest σ, so that no E_T² in units of σ_ref² overflows.
//!
//! Past `limit` sets for one m, up to `limit` failure sets are drawn uniformly (with a
//! seeded PCG generator, Floyd's algorithm on the smaller of the failed and the kept
//! sides) and the mean and worst are those of the sample: estimates, with the
//! standard error of [`Sweep::er_standard_error`]. Sampling stops early, after at
//! least [`SAMPLE_MIN`] sets, once that standard error is at most
//! [`SAMPLE_SE_TARGET`]·E_R.
//!
//! # Examples
//! ```
//! use redimu::numeric::sweep::{sweep, SweepInput, SweepOptions};
//! // Doubled orthogonal triad: losing both x sensors is singular; E_R(6,0)² = 3/2.
//! let ax = [[1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0],
//!           [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0]];
//! let sigma = [1.0; 6];
//! let inp = SweepInput { unit: &ax, sigma: &sigma, exact: None };
//! let r0 = sweep(&inp, 0, &SweepOptions::default());
//! assert!((r0.mean_et2().unwrap() - 1.5).abs() < 1e-14);
//! let (er, bound) = r0.er().unwrap();
//! // certified to the target REL_TARGET = 1e-12 relative (here about 4e-13)
//! assert!((er * er - 1.5).abs() <= 2.0 * er * bound && bound < 1e-12);
//! let r2 = sweep(&inp, 2, &SweepOptions::default());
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

/// Most sets of one m recomputed exactly in rationals when their f64 bound is too wide.
pub const EXACT_BUDGET: u64 = 2_000;
/// The relative accuracy a set's E_T² must reach in f64 before the sweep recomputes it
/// (first from its kept rows, then exactly).
pub const REL_TARGET: f64 = 1e-12;

/// A sampled m stops early, after at least this many sets, once the standard error of
/// its E_R is at most [`SAMPLE_SE_TARGET`]·E_R.
pub const SAMPLE_MIN: u64 = 10_000;
/// The relative standard error of a sampled E_R at which sampling stops.
pub const SAMPLE_SE_TARGET: f64 = 1e-4;
/// How often (in sets) the stopping rule is looked at.
const SAMPLE_CHECK: u64 = 1_000;
/// From this many failed sensors drawn, the sampler lists them by a pass over all
/// sensors rather than by sorting the draws.
const SCAN_FROM: usize = 24;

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

/// What the sweep reads: unit axes, σ, and (for float arrays whose entries are
/// decimals) the exact rows for the fallback.
#[derive(Clone, Copy, Debug)]
pub struct SweepInput<'a> {
    /// Unit axes in f64.
    pub unit: &'a [[f64; 3]],
    /// σⱼ (positive, finite).
    pub sigma: &'a [f64],
    /// The exact rows of the input's decimals, when there are.
    pub exact: Option<&'a ExactRows>,
}

/// What one sweep found. E_T² figures are in units of `sigma_ref²`.
#[derive(Clone, Debug, PartialEq)]
pub struct Sweep {
    /// Number of failed sensors.
    pub m: usize,
    /// Sets examined.
    pub sets: u64,
    /// Whether every set was examined (else a seeded uniform sample).
    pub exhaustive: bool,
    /// Sets with rank 3 (the rank rule of [`crate::algebra::sym3::spans`], unweighted).
    pub spanning: u64,
    /// The unit of the E_T² figures: the largest σ (1 for unit σ).
    pub sigma_ref: f64,
    /// Σ E_T² over the spanning sets.
    pub sum_et2: f64,
    /// Σ E_xi² (i = 1, 2, 3) over the spanning sets.
    pub sum_ex2: [f64; 3],
    /// Σ of the certified absolute error bounds of those E_xi² (∞ if one is not
    /// certified).
    pub sum_ex2_err: [f64; 3],
    /// The largest E_xi² over the spanning sets, per axis (each from its own set).
    pub worst_ex2: [f64; 3],
    /// The certified bound of the set that gave [`Sweep::worst_ex2`].
    pub worst_ex2_err: [f64; 3],
    /// The largest E_xi² + its bound over the spanning sets: no exact E_xi² exceeds it.
    pub worst_ex2_hi: [f64; 3],
    /// Σ of the certified absolute error bounds of those E_T² (∞ if one is not certified).
    pub sum_err: f64,
    /// Σ (E_T²)², for the standard error of a sampled mean.
    pub sum_sq: f64,
    /// Σ 9 / tr G_F over the spanning sets (the Pejsa bound E_T² ≥ 9 / tr G_F).
    pub sum_bound2: f64,
    /// Σ of the absolute error bounds of those 9 / tr G_F.
    pub sum_bound2_err: f64,
    /// The largest E_T² and its failure set (first in enumeration order on ties).
    pub worst: Option<(Vec<usize>, f64)>,
    /// The certified error bound of the worst E_T².
    pub worst_err: f64,
    /// The bound 9 / tr G_F of the worst set.
    pub worst_bound2: f64,
    /// Number of singular sets.
    pub singular_count: u64,
    /// The first [`SINGULAR_LISTED`] singular sets.
    pub singular: Vec<Vec<usize>>,
    /// Sets whose downdated Gram matrix was too inaccurate and were recomputed from
    /// their kept rows.
    pub recomputed: u64,
    /// Sets recomputed exactly in rationals on the input's decimals.
    pub exact_sets: u64,
    /// Spanning sets whose E_T² no route certified to [`REL_TARGET`] (their bound is
    /// carried, possibly ∞).
    pub loose: u64,
    /// Sets whose rank the f64 test could not decide and no exact route was available
    /// (decided by the f64 value of the rule).
    pub rank_undecided: u64,
}

impl Sweep {
    /// E_R² = mean E_T² over all sets, `None` when some set is singular.
    pub fn mean_et2(&self) -> Option<f64> {
        (self.singular_count == 0 && self.sets > 0)
            .then(|| self.sigma_ref * self.sigma_ref * self.sum_et2 / self.sets as f64)
    }
    /// (RMS E_x1, E_x2, E_x3) = √(mean (G_F⁻¹)ᵢᵢ) over all sets, `None` when some set
    /// is singular.
    pub fn ex_rms(&self) -> Option<[f64; 3]> {
        self.ex_rms_certified().map(|x| x.map(|v| v.0))
    }
    /// [`Sweep::ex_rms`] with certified absolute error bounds, by the rule of
    /// [`Sweep::er`]: the mean of values each within its bound, plus the sum's rounding,
    /// then [`sqrt_bound`].
    pub fn ex_rms_certified(&self) -> Option<[Bounded; 3]> {
        (self.singular_count == 0 && self.sets > 0).then(|| {
            std::array::from_fn(|i| self.rms_of(self.sum_ex2[i], self.sum_ex2_err[i], self.sets))
        })
    }
    /// (worst E_x1, E_x2, E_x3) = √(max (G_F⁻¹)ᵢᵢ) over the spanning sets.
    pub fn ex_worst(&self) -> Option<[f64; 3]> {
        self.ex_worst_certified().map(|x| x.map(|v| v.0))
    }
    /// [`Sweep::ex_worst`] with certified absolute error bounds: with x̂ⱼ ± eⱼ per set,
    /// the exact max lies in [max x̂ⱼ − e_(argmax), max (x̂ⱼ + eⱼ)].
    pub fn ex_worst_certified(&self) -> Option<[Bounded; 3]> {
        (self.spanning > 0).then(|| {
            std::array::from_fn(|i| {
                let x = self.worst_ex2[i];
                let e = self.worst_ex2_err[i].max(self.worst_ex2_hi[i] - x);
                let (r, er) = sqrt_bound(x, e * (1.0 + 2.0 * U));
                (self.sigma_ref * r, self.sigma_ref * er * (1.0 + 4.0 * U))
            })
        })
    }
    /// σ_ref·√(sum/k) with its bound, from Σ of k values and Σ of their bounds.
    fn rms_of(&self, sum: f64, sum_err: f64, k: u64) -> Bounded {
        let k = k as f64;
        let mean = sum / k;
        // the sum's own rounding: (sets)·u·Σ.
        let e = sum_err / k + gamma(k + 2.0) * mean;
        let (r, er) = sqrt_bound(mean, e);
        (self.sigma_ref * r, self.sigma_ref * er * (1.0 + 4.0 * U))
    }
    /// Mean E_T² over the spanning sets only.
    pub fn mean_et2_spanning(&self) -> Option<f64> {
        (self.spanning > 0)
            .then(|| self.sigma_ref * self.sigma_ref * self.sum_et2 / self.spanning as f64)
    }
    /// Mean of the bound 9 / tr G_F over the spanning sets (9/(n − m) for unit weights).
    pub fn mean_bound2(&self) -> Option<f64> {
        (self.spanning > 0)
            .then(|| self.sigma_ref * self.sigma_ref * self.sum_bound2 / self.spanning as f64)
    }
    /// √(mean 9 / tr G_F) and its certified absolute error bound.
    pub fn bound(&self) -> Option<(f64, f64)> {
        (self.spanning > 0)
            .then(|| self.rms_of(self.sum_bound2, self.sum_bound2_err, self.spanning))
    }
    /// E_R = √(mean E_T²) and its certified absolute error bound (arithmetic only; a
    /// sampled E_R also has the statistical error of [`Sweep::er_standard_error`]).
    /// `None` when some set is singular.
    pub fn er(&self) -> Option<(f64, f64)> {
        if self.singular_count > 0 || self.sets == 0 {
            return None;
        }
        Some(self.rms_of(self.sum_et2, self.sum_err, self.sets))
    }
    /// The worst E_T and its certified bound.
    pub fn worst_et(&self) -> Option<(f64, f64)> {
        let (_, t) = self.worst.as_ref()?;
        let (r, e) = sqrt_bound(*t, self.worst_err);
        Some((self.sigma_ref * r, self.sigma_ref * e * (1.0 + 4.0 * U)))
    }
    /// The standard error of a sampled E_R, by the delta method:
    /// SE(E_R) ≈ SE(mean E_T²) / (2 E_R), SE(mean) = s/√N. `None` when exhaustive.
    pub fn er_standard_error(&self) -> Option<f64> {
        if self.exhaustive || self.sets < 2 || self.singular_count > 0 {
            return None;
        }
        let k = self.sets as f64;
        let mean = self.sum_et2 / k;
        let var = ((self.sum_sq - k * mean * mean) / (k - 1.0)).max(0.0);
        let se_mean = (var / k).sqrt();
        Some(self.sigma_ref * se_mean / (2.0 * mean.sqrt()))
    }
    /// Whether the sample so far estimates E_R (over its spanning sets) with relative
    /// standard error at most [`SAMPLE_SE_TARGET`]: s/(2·mean·√N) with s the sample
    /// standard deviation of E_T², mean its mean, N the spanning sets drawn.
    fn relative_se_reached(&self) -> bool {
        let k = self.spanning as f64;
        if self.spanning < 2 {
            return false;
        }
        let mean = self.sum_et2 / k;
        let var = ((self.sum_sq - k * mean * mean) / (k - 1.0)).max(0.0);
        (var / k).sqrt() / (2.0 * mean) <= SAMPLE_SE_TARGET
    }
    /// The 95 % confidence interval of a sampled E_R², [mean ± 1.96 SE], in E_R.
    pub fn er_interval95(&self) -> Option<(f64, f64)> {
        let se = self.er_standard_error()?;
        let (r, e) = self.er()?;
        let half = 1.96 * se + e;
        Some(((r - half).max(0.0), r + half))
    }
}

use super::certify::{
    gamma, gram_error, inv_bound, sqrt_bound, Bounded, ExactRows, InvBound, SetFigures, U,
};
use crate::algebra::sym3::{adj_det, outer, spans, sub, trace, Sym3 as G6, DET_RTOL};

/// C(n, m) saturating at u64::MAX.
pub use crate::array::failure_sets::binomial_u64 as binomial_sat;

/// The weights (σ_ref/σⱼ)² ≥ 1 with σ_ref the largest σ (so that E_T²/σ_ref² is at most
/// tr (Σ âⱼâⱼᵀ)⁻¹ and never overflows), and which of them had to be clamped to 1e150
/// (sets that keep such a sensor are not certified in f64 and go to the exact route).
pub fn scaled_weights(sigma: &[f64]) -> (f64, Vec<f64>, Vec<bool>) {
    let sref = sigma.iter().copied().fold(0.0, f64::max);
    let sref = if sref > 0.0 { sref } else { 1.0 };
    let mut clamped = vec![false; sigma.len()];
    let w = sigma
        .iter()
        .zip(clamped.iter_mut())
        .map(|(x, c)| {
            let r = sref / x;
            let w = r * r;
            if w.is_finite() && w <= 1e150 {
                w
            } else {
                *c = true;
                1e150
            }
        })
        .collect();
    (sref, w, clamped)
}

struct Acc<'a> {
    out: Sweep,
    unit: &'a [[f64; 3]],
    rows_w: Vec<G6>,
    w: Vec<f64>,
    w_sum: f64,
    clamped: Vec<bool>,
    any_clamped: bool,
    exact: Option<&'a ExactRows>,
    sref2_q: Option<num_rational::BigRational>,
    mark: Vec<bool>,
    kept: Vec<usize>,
    /// Whether each set's Gram matrices are formed from its kept rows ([`sweep_sets`]).
    from_kept: bool,
    /// Whether every weight is 1 (unit σ, none clamped): then the weighted rows are
    /// the unweighted ones bit for bit, so one Gram matrix serves both.
    unit_w: bool,
}

/// One failure set as a sweep holds it: its failed sensors (sorted), or, for a set
/// drawn by its kept side, the kept sensors (in the order drawn). The other side is
/// formed only where a route needs it ([`Acc::kept_of`], [`fill_failed`]).
#[derive(Clone, Copy, Debug)]
enum Members<'s> {
    /// The failed sensors, sorted.
    Failed(&'s [usize]),
    /// The failed sensors in the order a caller gave them ([`sweep_sets`]).
    Given(&'s [usize]),
    /// The kept sensors, in any order.
    Kept(&'s [usize]),
}

/// The failed sensors of `s` (of `n`), sorted, into `out`; `mark` is all false on
/// entry and on return.
fn fill_failed(s: Members, n: usize, mark: &mut [bool], out: &mut Vec<usize>) {
    out.clear();
    match s {
        Members::Failed(f) | Members::Given(f) => out.extend_from_slice(f),
        Members::Kept(k) => {
            for &j in k {
                mark[j] = true;
            }
            out.extend((0..n).filter(|&j| !mark[j]));
            for &j in k {
                mark[j] = false;
            }
        }
    }
}

impl Acc<'_> {
    /// The kept sensors of `s`, sorted, into `self.kept`.
    fn kept_of(&mut self, s: Members) {
        self.kept.clear();
        match s {
            Members::Failed(set) => {
                // the complement of a sorted list, by one walk
                let mut next = 0;
                for j in 0..self.unit.len() {
                    if set.get(next) == Some(&j) {
                        next += 1;
                    } else {
                        self.kept.push(j);
                    }
                }
            }
            Members::Given(set) => {
                for &j in set {
                    self.mark[j] = true;
                }
                self.kept
                    .extend((0..self.unit.len()).filter(|&j| !self.mark[j]));
                for &j in set {
                    self.mark[j] = false;
                }
            }
            Members::Kept(k) => {
                self.kept.extend_from_slice(k);
                self.kept.sort_unstable();
            }
        }
    }

    /// The rank rule on the unweighted Gram `gu` (formed with `adds` row operations):
    /// the f64 verdict when it is outside the rule's error band, else exact.
    fn rank(&mut self, gu: &G6, adds: usize, set: Members) -> bool {
        if let Some(v) = spans_outside_band(gu, adds, self.unit.len()) {
            return v;
        }
        self.kept_of(set);
        if let Some(x) = self.exact {
            return x.spans(&self.kept);
        }
        self.out.rank_undecided += 1;
        let g = crate::algebra::sym3::gram(self.kept.iter().map(|&j| &self.unit[j]));
        spans(&g, adj_det(&g).1)
    }

    /// The certified figures of one set (E_T², E_xi², 9/tr G): the downdate, else the
    /// kept rows, else exact. A route is taken when E_T² and every E_xi² are within
    /// [`REL_TARGET`] of their values.
    fn value(&mut self, gw: &G6, adds: usize, w_in: f64, set: Members) -> SetFigures {
        let pejsa = |g: &G6, delta: f64| {
            let t = trace(g);
            let b = 9.0 / t;
            let rel = 3.0 * delta / t;
            let e = if rel < 0.5 {
                b * (2.0 * rel + 2.0 * U)
            } else {
                f64::INFINITY
            };
            (b, e)
        };
        let keeps_clamped = self.any_clamped && {
            self.kept_of(set);
            self.kept.iter().any(|&j| self.clamped[j])
        };
        let tight = |(x, e): Bounded| e <= REL_TARGET * x;
        let good =
            // (the three written out: `iter().all` was an out-of-line call per entry)
            |r: Option<InvBound>| {
                r.filter(|b| {
                    let [d0, d1, d2] = b.diag;
                    tight(b.trace) && tight(d0) && tight(d1) && tight(d2)
                })
            };
        let mut best: Option<InvBound> = None;
        let mut direct_pejsa = (f64::NAN, f64::INFINITY);
        if !keeps_clamped {
            let d = gram_error(adds, w_in);
            best = inv_bound(gw, d);
            if let Some(x) = good(best) {
                let p = pejsa(gw, d);
                if tight(p) {
                    return SetFigures { inv: x, pejsa: p };
                }
            }
            if self.from_kept {
                // `gw` was formed from the kept rows: no second route in f64.
                direct_pejsa = pejsa(gw, d);
            } else {
                self.out.recomputed += 1;
                self.kept_of(set);
                let mut g = [0.0; 6];
                let mut ws = 0.0;
                for &j in &self.kept {
                    for (gk, r) in g.iter_mut().zip(&self.rows_w[j]) {
                        *gk += r;
                    }
                    ws += self.w[j];
                }
                let d = gram_error(self.kept.len(), ws);
                let direct = inv_bound(&g, d);
                direct_pejsa = pejsa(&g, d);
                if let Some(x) = good(direct) {
                    return SetFigures {
                        inv: x,
                        pejsa: direct_pejsa,
                    };
                }
                best = match (best, direct) {
                    (Some(a), Some(b)) => Some(if a.trace.1 <= b.trace.1 { a } else { b }),
                    (a, b) => a.or(b),
                };
            }
        }
        if let (Some(x), true) = (self.exact, self.out.exact_sets < EXACT_BUDGET) {
            self.kept_of(set);
            if let Some(r) = self
                .sref2_q
                .as_ref()
                .and_then(|s2| x.figures(&self.kept, s2))
            {
                self.out.exact_sets += 1;
                return r;
            }
        }
        self.out.loose += 1;
        let inv = best.unwrap_or_else(|| {
            let (adj, det) = adj_det(gw);
            let loose = |x: f64| (x / det, f64::INFINITY);
            InvBound {
                trace: loose(adj[0] + adj[3] + adj[5]),
                diag: [loose(adj[0]), loose(adj[3]), loose(adj[5])],
            }
        });
        SetFigures {
            inv,
            pejsa: direct_pejsa,
        }
    }

    /// One set: `gw`, `gu` formed by `adds` row operations from rows whose weights sum
    /// to `w_in`.
    fn add(&mut self, gw: &G6, gu: &G6, adds: usize, w_in: f64, set: Members) {
        self.out.sets += 1;
        if !self.rank(gu, adds, set) {
            self.out.singular_count += 1;
            if self.out.singular.len() < SINGULAR_LISTED {
                let mut f = Vec::new();
                fill_failed(set, self.unit.len(), &mut self.mark, &mut f);
                self.out.singular.push(f);
            }
            return;
        }
        let SetFigures {
            inv: InvBound {
                trace: (t, e),
                diag,
            },
            pejsa: (b, eb),
        } = self.value(gw, adds, w_in, set);
        // E_xi² = (G_F⁻¹)ᵢᵢ, certified with E_T² by the same route.
        for (i, (x, ex)) in diag.into_iter().enumerate() {
            let o = &mut self.out;
            o.sum_ex2[i] += x;
            o.sum_ex2_err[i] += ex;
            if x > o.worst_ex2[i] {
                o.worst_ex2[i] = x;
                o.worst_ex2_err[i] = ex;
            }
            o.worst_ex2_hi[i] = o.worst_ex2_hi[i].max(x + ex);
        }
        self.out.sum_bound2_err += eb;
        self.out.spanning += 1;
        self.out.sum_et2 += t;
        self.out.sum_err += e;
        self.out.sum_sq += t * t;
        self.out.sum_bound2 += b;
        let better = match &self.out.worst {
            None => true,
            Some((_, w)) => t > *w,
        };
        if better {
            let n = self.unit.len();
            match &mut self.out.worst {
                Some((s, w)) => {
                    fill_failed(set, n, &mut self.mark, s);
                    *w = t;
                }
                None => {
                    let mut s = Vec::new();
                    fill_failed(set, n, &mut self.mark, &mut s);
                    self.out.worst = Some((s, t));
                }
            }
            self.out.worst_err = e;
            self.out.worst_bound2 = b;
        }
    }
}

/// The rank rule of [`spans`] on an unweighted Gram matrix `gu` of unit rows, formed in
/// f64 by `adds` row operations from `n` rows: `Some(verdict)` when det − τ(tr/3)³ lies
/// outside its error band (4(3δ + γ₈ tr) tr², δ of [`gram_error`]), so the f64 verdict
/// is the exact one; `None` inside it (decide exactly, [`ExactRows::spans`]).
#[inline(always)]
pub fn spans_outside_band(gu: &G6, adds: usize, n: usize) -> Option<bool> {
    let (_, det) = adj_det(gu);
    let t = trace(gu);
    let thr = DET_RTOL * (t / 3.0).powi(3);
    let d = gram_error(adds, n as f64);
    let margin = 4.0 * (3.0 * d + gamma(8.0) * t) * t * t;
    ((det - thr).abs() > margin).then(|| spans(gu, det))
}

/// Whether the sensors `kept` span by the one rank rule, decided as the sweep decides
/// it: in f64 from their unit rows outside the rule's error band, exactly on the input's
/// decimals inside it (the f64 verdict where there are no exact rows). `(verdict,
/// decided exactly or outside the band)`.
pub fn kept_spans(unit: &[[f64; 3]], kept: &[usize], exact: Option<&ExactRows>) -> (bool, bool) {
    if kept.len() < 3 {
        return (false, true);
    }
    let gu = crate::algebra::sym3::gram(kept.iter().map(|&j| &unit[j]));
    if let Some(v) = spans_outside_band(&gu, kept.len(), unit.len()) {
        return (v, true);
    }
    match exact {
        Some(x) => (x.spans(kept), true),
        None => (spans(&gu, adj_det(&gu).1), false),
    }
}

/// E_T² over the m-failure sets, each with a certified bound (module docs).
/// `input.unit` must hold unit vectors and `input.sigma` positive finite σ of the same
/// length.
pub fn sweep(input: &SweepInput, m: usize, opts: &SweepOptions) -> Sweep {
    let n = input.unit.len();
    let total = binomial_sat(n, m);
    let (mut acc, rows_u, gw, gu) = Acc::new(input, m, total <= opts.limit);
    if m > n {
        return acc.out;
    }
    if total <= opts.limit {
        exhaustive(&rows_u, &gw, &gu, m, &mut acc);
    } else {
        sampled(&rows_u, &gw, &gu, m, opts, &mut acc);
    }
    acc.out
}

/// The same figures over a given list of failure sets (each a sorted list of failed
/// sensors), every one examined: for failures that are not every m-subset of the
/// sensors, such as the failures of whole parts ([`crate::array::parts`]). Each set's
/// Gram matrices are formed from its kept rows (no downdate), then certified by the
/// same routes as [`sweep`] (the rank rule decided exactly in its error band, the bound
/// of [`super::certify::inv_bound`], the exact rationals where that is too wide).
/// `m` labels the result.
pub fn sweep_sets<'s>(
    input: &SweepInput,
    m: usize,
    sets: impl IntoIterator<Item = &'s [usize]>,
) -> Sweep {
    let (mut acc, rows_u, _, _) = Acc::new(input, m, true);
    acc.from_kept = true;
    let n = rows_u.len();
    let mut failed = vec![false; n];
    for set in sets {
        failed.iter_mut().for_each(|x| *x = false);
        for &j in set {
            failed[j] = true;
        }
        let mut gw = [0.0; 6];
        let mut gu = [0.0; 6];
        let mut w_in = 0.0;
        let mut adds = 0;
        for j in (0..n).filter(|&j| !failed[j]) {
            for k in 0..6 {
                gw[k] += acc.rows_w[j][k];
                gu[k] += rows_u[j][k];
            }
            w_in += acc.w[j];
            adds += 1;
        }
        acc.add(&gw, &gu, adds, w_in, Members::Given(set));
    }
    acc.out
}

impl<'a> Acc<'a> {
    /// The accumulator of one sweep, with the unit rows and the full weighted and
    /// unweighted Gram matrices.
    fn new(input: &SweepInput<'a>, m: usize, exhaustive: bool) -> (Acc<'a>, Vec<G6>, G6, G6) {
        let unit = input.unit;
        let n = unit.len();
        let (sref, w, clamped) = scaled_weights(input.sigma);
        let rows_w: Vec<G6> = unit.iter().zip(&w).map(|(a, &x)| outer(a, x)).collect();
        let rows_u: Vec<G6> = unit.iter().map(|a| outer(a, 1.0)).collect();
        let sum = |rows: &[G6]| {
            let mut g = [0.0; 6];
            for r in rows {
                for k in 0..6 {
                    g[k] += r[k];
                }
            }
            g
        };
        let gw = sum(&rows_w);
        let gu = sum(&rows_u);
        let sref2_q = num_rational::BigRational::from_float(sref).map(|q| &q * &q);
        // outer(a, 1) = outer(a) bit for bit (1·x is exact), so the sums agree too
        let unit_w = w.iter().all(|&x| x == 1.0);
        debug_assert!(!unit_w || (rows_w == rows_u && gw == gu));
        let acc = Acc {
            out: Sweep {
                m,
                sets: 0,
                exhaustive,
                spanning: 0,
                sigma_ref: sref,
                sum_et2: 0.0,
                sum_ex2: [0.0; 3],
                sum_ex2_err: [0.0; 3],
                worst_ex2: [0.0; 3],
                worst_ex2_err: [0.0; 3],
                worst_ex2_hi: [0.0; 3],
                sum_err: 0.0,
                sum_sq: 0.0,
                sum_bound2: 0.0,
                sum_bound2_err: 0.0,
                worst: None,
                worst_err: 0.0,
                worst_bound2: 0.0,
                singular_count: 0,
                singular: Vec::new(),
                recomputed: 0,
                exact_sets: 0,
                loose: 0,
                rank_undecided: 0,
            },
            unit,
            w_sum: w.iter().sum(),
            any_clamped: clamped.iter().any(|&c| c),
            w,
            clamped,
            rows_w,
            exact: input.exact,
            sref2_q,
            mark: vec![false; n],
            kept: Vec::with_capacity(n),
            from_kept: false,
            unit_w,
        };
        (acc, rows_u, gw, gu)
    }
}

fn exhaustive(rows_u: &[G6], gw: &G6, gu: &G6, m: usize, acc: &mut Acc) {
    let n = rows_u.len();
    let adds = n + m;
    let w_all = acc.w_sum;
    if m == 0 {
        acc.add(gw, gu, n, w_all, Members::Failed(&[]));
        return;
    }
    let mut idx: Vec<usize> = (0..m).collect();
    let mut part: Vec<(G6, G6)> = vec![(*gw, *gu); m + 1];
    let step = |p: &(G6, G6), j: usize, acc: &Acc| {
        let a = sub(&p.0, &acc.rows_w[j]);
        // unit weights: the unweighted downdate is the weighted one, bit for bit
        (a, if acc.unit_w { a } else { sub(&p.1, &rows_u[j]) })
    };
    for k in 0..m {
        part[k + 1] = step(&part[k], idx[k], acc);
    }
    loop {
        let (a, b) = part[m];
        acc.add(&a, &b, adds, w_all, Members::Failed(&idx));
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
            part[k + 1] = step(&part[k], idx[k], acc);
        }
    }
}

/// A uniform integer in 0..=`high`, the draw `rng.random_range(0..=high)` of rand 0.10
/// makes for a usize range below 2³²: Canon's method on u32 (x·r for r = high + 1 and
/// x one 32-bit output; when the low half of the product exceeds 2³² − r, a second
/// output's high half carries into it), written out here so that Floyd's loop inlines
/// it; `tests::uniform_to_is_rands_draw` checks the two agree draw for draw.
#[inline(always)]
fn uniform_to(rng: &mut Pcg64Mcg, high: usize) -> usize {
    use rand::Rng;
    if high >= u32::MAX as usize {
        return rng.random_range(0..=high);
    }
    let range = high as u32 + 1;
    let wide = |x: u32| {
        let t = u64::from(x) * u64::from(range);
        ((t >> 32) as u32, t as u32)
    };
    let (mut result, lo) = wide(rng.next_u32());
    if lo > range.wrapping_neg() {
        let (carry, _) = wide(rng.next_u32());
        result += u32::from(lo.checked_add(carry).is_none());
    }
    result as usize
}

fn sampled(rows_u: &[G6], gw: &G6, gu: &G6, m: usize, opts: &SweepOptions, acc: &mut Acc) {
    let n = rows_u.len();
    let mut rng =
        Pcg64Mcg::seed_from_u64(opts.seed ^ (m as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
    let mut picks: Vec<usize> = Vec::with_capacity(n);
    let mut mark = vec![false; n];
    // Draw the smaller side: the m failed sensors, or the n − m kept ones.
    let draw_failed = 2 * m <= n;
    let k = if draw_failed { m } else { n - m };
    let least = SAMPLE_MIN.min(opts.limit);
    for i in 0..opts.limit {
        if i >= least && i % SAMPLE_CHECK == 0 && acc.out.relative_se_reached() {
            break;
        }
        // Floyd's algorithm: a uniform k-subset of 0..n.
        picks.clear();
        for j in n - k..n {
            let t = uniform_to(&mut rng, j);
            let pick = if mark[t] { j } else { t };
            mark[pick] = true;
            picks.push(pick);
        }
        if draw_failed && k >= SCAN_FROM {
            // the sorted set by one branch-free pass over the marks (cheaper than
            // sorting this many picks)
            picks.resize(n, 0);
            let mut len = 0;
            for (j, &drawn) in mark.iter().enumerate() {
                picks[len] = j;
                len += usize::from(drawn);
            }
            picks.truncate(len);
        } else if draw_failed {
            picks.sort_unstable();
        }
        for &j in &picks {
            mark[j] = false;
        }
        // With unit weights the unweighted Gram matrix is the weighted one, bit for bit.
        let unit_w = acc.unit_w;
        if draw_failed {
            let a = picks.iter().fold(*gw, |g, &j| sub(&g, &acc.rows_w[j]));
            let b = if unit_w {
                a
            } else {
                picks.iter().fold(*gu, |g, &j| sub(&g, &rows_u[j]))
            };
            acc.add(&a, &b, n + m, acc.w_sum, Members::Failed(&picks));
        } else {
            // the kept rows summed in the order drawn; the failed sensors are listed
            // only where a route needs them
            let mut s = [0.0; 6];
            let mut t = [0.0; 6];
            let mut w = 0.0;
            for &j in &picks {
                for (x, r) in s.iter_mut().zip(&acc.rows_w[j]) {
                    *x += r;
                }
                if !unit_w {
                    for (x, r) in t.iter_mut().zip(&rows_u[j]) {
                        *x += r;
                    }
                }
                w += acc.w[j];
            }
            if unit_w {
                t = s;
            }
            acc.add(&s, &t, n - m, w, Members::Kept(&picks));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The inlined draw is rand's, draw for draw, over ranges of every size the sweep
    /// uses and beyond (and the generator is left in the same state).
    #[test]
    fn uniform_to_is_rands_draw() {
        let mut a = Pcg64Mcg::seed_from_u64(7);
        let mut b = a.clone();
        let highs = (0..200usize).chain([1000, 65_535, 1 << 20, (1 << 31) + 12_345]);
        for (i, high) in highs.cycle().take(200_000).enumerate() {
            assert_eq!(
                uniform_to(&mut a, high),
                b.random_range(0..=high),
                "draw {i}"
            );
        }
        assert_eq!(a, b);
    }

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
        let inp = SweepInput {
            unit: &ax,
            sigma: &w,
            exact: None,
        };
        let e = sweep(&inp, 4, &SweepOptions::default());
        let s = sweep(
            &inp,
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
