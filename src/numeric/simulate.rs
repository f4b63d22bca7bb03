//! Seeded Monte Carlo study of failure detection (χ² test on the parity vector) and
//! isolation (generalised likelihood test, optionally a relation pattern).

use super::{
    chi2_upper_quantile, parity_basis, relation_residual, wilson_interval, NumericError,
    DEFAULT_RANK_RTOL,
};
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64Mcg;
use std::fmt;

/// Which sensors carry the fault bias in a trial with b ≠ 0.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FaultSpec {
    /// k distinct sensors drawn uniformly at random in every trial.
    Random { k: usize },
    /// The same sensors in every trial.
    Fixed(Vec<usize>),
}

/// Configuration of [`simulate`]. Build with [`SimConfig::new`] and adjust fields.
#[derive(Debug, Clone, PartialEq)]
pub struct SimConfig<'a> {
    /// Sensor axes, one row per sensor (normalised internally).
    pub axes: &'a [[f64; 3]],
    /// Sensor noise standard deviation σ (same for all sensors), default 1 (deg/hr).
    pub sigma: f64,
    /// Fault biases in units of σ; a row of the report per entry. b = 0 measures the
    /// false-alarm rate.
    pub biases: Vec<f64>,
    /// Faulty sensors, default one at random.
    pub faults: FaultSpec,
    /// False-alarm probability of the χ² detection test, default 1e-3.
    pub p_fa: f64,
    /// Trials per bias, default 100 000.
    pub trials: u64,
    /// Seed of the generator (PCG-64 MCG); reported back in [`SimReport::seed`].
    pub seed: u64,
    /// Optional parity relations r_i (each of length n) for pattern isolation.
    pub relations: Option<Vec<Vec<f64>>>,
    /// Per-relation two-sided false-alarm probability of the pattern test; `None`
    /// means `p_fa`.
    pub relation_p_fa: Option<f64>,
    /// Confidence level of the reported Wilson intervals, default 0.999.
    pub ci_level: f64,
    /// Relative tolerance of the rank test of H.
    pub rank_rtol: f64,
}

impl<'a> SimConfig<'a> {
    /// Defaults: σ = 1, biases \[0], one random faulty sensor, P_fa = 1e-3,
    /// 10⁵ trials, no relations, 99.9 % intervals.
    pub fn new(axes: &'a [[f64; 3]], seed: u64) -> Self {
        SimConfig {
            axes,
            sigma: 1.0,
            biases: vec![0.0],
            faults: FaultSpec::Random { k: 1 },
            p_fa: 1e-3,
            trials: 100_000,
            seed,
            relations: None,
            relation_p_fa: None,
            ci_level: 0.999,
            rank_rtol: DEFAULT_RANK_RTOL,
        }
    }
}

/// Outcome rates of an isolation rule, as fractions of all trials of the row, so
/// that missed + correct + wrong + ambiguous = 1; each an estimate, with its Wilson
/// score interval at [`SimReport::ci_level`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IsolationRates {
    /// Detected and the declared sensor is the faulty one.
    pub correct: f64,
    /// Detected and another sensor is declared.
    pub wrong: f64,
    /// Detected but the rule ties between several sensors.
    pub ambiguous: f64,
    /// The interval of `correct`.
    pub correct_ci: (f64, f64),
    /// The interval of `wrong`.
    pub wrong_ci: (f64, f64),
    /// The interval of `ambiguous`.
    pub ambiguous_ci: (f64, f64),
}

/// One bias of the study.
#[derive(Debug, Clone, PartialEq)]
pub struct BiasRow {
    /// Fault bias in units of σ.
    pub b: f64,
    /// Number of trials where ‖p‖²/σ² exceeded the threshold.
    pub detections: u64,
    /// detections / trials.
    pub detection_rate: f64,
    /// Wilson score interval of the detection rate at [`SimReport::ci_level`].
    pub detection_ci: (f64, f64),
    /// The false-alarm rate (= detection rate), for b = 0 only.
    pub false_alarm_rate: Option<f64>,
    /// The Wilson interval of the false-alarm rate, for b = 0 only.
    pub false_alarm_ci: Option<(f64, f64)>,
    /// 1 − detection rate, for b ≠ 0 only.
    pub missed_detection_rate: Option<f64>,
    /// The Wilson interval of the missed-detection rate, for b ≠ 0 only.
    pub missed_detection_ci: Option<(f64, f64)>,
    /// Generalised likelihood test isolation, for b ≠ 0 and a single fault.
    pub isolation: Option<IsolationRates>,
    /// Relation-pattern isolation, when relations were given (b ≠ 0, single fault).
    pub pattern_isolation: Option<IsolationRates>,
}

/// The result of [`simulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct SimReport {
    /// The seed that was used (rerun with it to reproduce every figure).
    pub seed: u64,
    pub trials: u64,
    pub sigma: f64,
    /// Degrees of freedom of the χ² test: n − rank H.
    pub dof: usize,
    pub p_fa: f64,
    /// Detection threshold T on ‖p‖²/σ²: P(χ²_dof > T) = P_fa
    /// ([`chi2_upper_quantile`]); the test the trials ran.
    pub threshold: f64,
    /// [T_lo, T_hi] ∋ the true threshold for P_fa the decimal it prints as
    /// ([`super::chi2_bound::certify_threshold`]), `threshold` inside; `None` where not
    /// certified.
    pub threshold_bound: Option<(f64, f64)>,
    pub ci_level: f64,
    /// How the intervals were computed.
    pub ci_method: &'static str,
    pub rows: Vec<BiasRow>,
}

impl SimReport {
    /// The threshold to its certified digits (at most 6 decimals: those on which both
    /// ends of [`SimReport::threshold_bound`] agree), else the f64 marked.
    pub fn threshold_text(&self) -> String {
        match self.threshold_bound {
            Some((lo, hi)) => super::certify::fmt_between(lo, hi, 6),
            None => format!("{:.6} (not certified)", self.threshold),
        }
    }
}

/// A sampled rate and its interval as `rate ±h`, h the larger side of the interval
/// rounded up at the sixth decimal, so rate ± h holds the interval.
pub fn rate_cell(rate: f64, ci: (f64, f64)) -> String {
    let h = (rate - ci.0).max(ci.1 - rate).max(0.0);
    format!("{rate:.6} ±{:.6}", (h * 1e6).ceil() / 1e6)
}

impl fmt::Display for SimReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "seed {}  trials {}  sigma {}  dof {}  P_fa {}  threshold {}",
            self.seed,
            self.trials,
            self.sigma,
            self.dof,
            self.p_fa,
            self.threshold_text(),
        )?;
        writeln!(
            f,
            "sampled rates (estimates) ± the larger side of their {} interval at {} %",
            self.ci_method,
            self.ci_level * 100.0
        )?;
        writeln!(
            f,
            "{:>4} {:>17} {:>17} {:>17} {:>17} {:>17}",
            "b", "detect", "missed", "correct", "wrong", "pattern"
        )?;
        for r in &self.rows {
            let opt =
                |x: Option<(f64, (f64, f64))>| x.map_or("-".to_string(), |(v, c)| rate_cell(v, c));
            writeln!(
                f,
                "{:>4} {:>17} {:>17} {:>17} {:>17} {:>17}",
                r.b,
                rate_cell(r.detection_rate, r.detection_ci),
                opt(r.missed_detection_rate.zip(r.missed_detection_ci)),
                opt(r.isolation.map(|i| (i.correct, i.correct_ci))),
                opt(r.isolation.map(|i| (i.wrong, i.wrong_ci))),
                opt(r.pattern_isolation.map(|i| (i.correct, i.correct_ci))),
            )?;
        }
        Ok(())
    }
}

/// Monte Carlo study of χ² fault detection and single-fault isolation.
///
/// Model per trial: y = Ĥω + σ z + b σ Σ_(f∈F) e_f with z ~ N(0, I_n) and F the faulty
/// set. Since V Ĥ = 0 the parity vector p = V y does not depend on ω, which is taken 0.
/// V ((n − r) × n, r = rank Ĥ) comes from [`parity_basis`], once.
///
/// - detection: ‖p‖²/σ² > T, P(χ²_(n−r) > T) = P_fa ([`chi2_upper_quantile`], statrs),
///   T certified in [`SimReport::threshold_bound`];
/// - isolation (|F| = 1): the sensor j maximising |v_jᵀ p| / ‖v_j‖ over the columns
///   v_j of V (the generalised likelihood test);
/// - pattern isolation (if relations r_i are given): relation i exceeds when
///   |r_iᵀ y| > z σ ‖r_i‖, z = Φ⁻¹(1 − P_r/2) = √(the χ²₁ threshold of P_r); sensor j "involves" the relations with
///   r_ij ≠ 0; the sensor whose involvement set is nearest (Hamming) to the exceeded
///   set is declared, a tie being "ambiguous".
///
/// Rates are fractions of `trials`, estimates; each has its Wilson score interval. Row i uses
/// its own PCG-64 MCG stream seeded from `seed ^ (i · 0x9E3779B97F4A7C15)`, so a row is
/// reproducible by itself. The trial loop is plain arithmetic on precomputed arrays:
/// no allocation and no faer call per trial.
///
/// # Examples
/// ```
/// use redimu::numeric::{simulate, SimConfig};
/// let s = (0.5f64 - 0.1 * 5f64.sqrt()).sqrt(); // sin²α = (5 − √5)/10
/// let c = (1.0 - s * s).sqrt();
/// let h = [[s, 0.0, c], [-s, 0.0, c], [c, s, 0.0], [c, -s, 0.0], [0.0, c, s], [0.0, c, -s]];
/// let mut cfg = SimConfig::new(&h, 7);
/// cfg.trials = 20_000;
/// cfg.biases = vec![0.0, 8.0];
/// let r = simulate(&cfg).unwrap();
/// assert_eq!((r.seed, r.dof), (7, 3));
/// assert!(r.rows[1].isolation.unwrap().correct > 0.9);
/// ```
pub fn simulate(cfg: &SimConfig) -> Result<SimReport, NumericError> {
    let pb = parity_basis(cfg.axes, cfg.rank_rtol)?;
    let n = cfg.axes.len();
    if pb.rank < 3 {
        return Err(NumericError::RankDeficient {
            rank: pb.rank,
            rel_tol: cfg.rank_rtol,
            singular_values: pb.singular_values,
        });
    }
    let d = pb.v.len();
    if d == 0 {
        return Err(NumericError::InvalidArgument(
            "simulate: no parity space (n = rank H), nothing to detect".into(),
        ));
    }
    if !(cfg.sigma.is_finite() && cfg.sigma > 0.0) {
        return Err(NumericError::InvalidArgument(format!(
            "simulate: sigma must be finite and > 0, got {}",
            cfg.sigma
        )));
    }
    if cfg.trials == 0 {
        return Err(NumericError::InvalidArgument(
            "simulate: trials must be > 0".into(),
        ));
    }
    if let Some(b) = cfg.biases.iter().find(|b| !b.is_finite()) {
        return Err(NumericError::InvalidArgument(format!(
            "simulate: bias {b} is not finite"
        )));
    }
    let threshold = chi2_upper_quantile(d, cfg.p_fa)?;
    let threshold_bound = crate::array::file::decimal(cfg.p_fa)
        .and_then(|p| super::chi2_bound::certify_threshold(d, &p, threshold));
    let faults = Faults::new(&cfg.faults, n)?;
    let pattern = match &cfg.relations {
        Some(rel) => Some(Pattern::new(
            cfg.axes,
            rel,
            cfg.relation_p_fa.unwrap_or(cfg.p_fa),
            cfg.sigma,
        )?),
        None => None,
    };
    let k = faults.k();

    // V row-major (d × n) for p = V y, and column-major with 1/‖v_j‖² for the GLT.
    let v_rows: Vec<f64> = pb.v.iter().flatten().copied().collect();
    let v_cols: Vec<f64> = (0..n)
        .flat_map(|j| pb.v.iter().map(move |r| r[j]))
        .collect();
    let inv_col2: Vec<f64> = (0..n)
        .map(|j| {
            let s: f64 = v_cols[j * d..(j + 1) * d].iter().map(|x| x * x).sum();
            if s > 1e-24 {
                1.0 / s
            } else {
                0.0
            }
        })
        .collect();
    let sim = Kernel {
        n,
        d,
        sigma: cfg.sigma,
        limit: threshold * cfg.sigma * cfg.sigma,
        v_rows: &v_rows,
        v_cols: &v_cols,
        inv_col2: &inv_col2,
        pattern: pattern.as_ref(),
    };

    let mut rows = Vec::with_capacity(cfg.biases.len());
    for (i, &b) in cfg.biases.iter().enumerate() {
        let mut rng =
            Pcg64Mcg::seed_from_u64(cfg.seed ^ (i as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15));
        let counts = sim.run(&mut rng, b, &faults, cfg.trials);
        let t = cfg.trials as f64;
        let detection_rate = counts.detected as f64 / t;
        let detection_ci = wilson_interval(counts.detected, cfg.trials, cfg.ci_level)?;
        let isolating = b != 0.0 && k == 1;
        let ci = |k: u64| wilson_interval(k, cfg.trials, cfg.ci_level);
        let rates = |c: [u64; 3]| -> Result<IsolationRates, NumericError> {
            Ok(IsolationRates {
                correct: c[0] as f64 / t,
                wrong: c[1] as f64 / t,
                ambiguous: c[2] as f64 / t,
                correct_ci: ci(c[0])?,
                wrong_ci: ci(c[1])?,
                ambiguous_ci: ci(c[2])?,
            })
        };
        let missed = cfg.trials - counts.detected;
        rows.push(BiasRow {
            b,
            detections: counts.detected,
            detection_rate,
            detection_ci,
            false_alarm_rate: (b == 0.0).then_some(detection_rate),
            false_alarm_ci: (b == 0.0).then_some(detection_ci),
            missed_detection_rate: (b != 0.0).then_some(missed as f64 / t),
            missed_detection_ci: (b != 0.0).then(|| ci(missed)).transpose()?,
            isolation: isolating.then(|| rates(counts.glt)).transpose()?,
            pattern_isolation: (isolating && pattern.is_some())
                .then(|| rates(counts.pattern))
                .transpose()?,
        });
    }
    Ok(SimReport {
        seed: cfg.seed,
        trials: cfg.trials,
        sigma: cfg.sigma,
        dof: d,
        p_fa: cfg.p_fa,
        threshold,
        threshold_bound,
        ci_level: cfg.ci_level,
        ci_method: "Wilson score",
        rows,
    })
}

/// The faulty set, with scratch for drawing random subsets without allocation.
struct Faults {
    fixed: Option<Vec<usize>>,
    k: usize,
    n: usize,
}

impl Faults {
    fn new(spec: &FaultSpec, n: usize) -> Result<Self, NumericError> {
        match spec {
            FaultSpec::Random { k } => {
                if *k == 0 || *k > n {
                    return Err(NumericError::InvalidArgument(format!(
                        "simulate: {k} random faults among {n} sensors"
                    )));
                }
                Ok(Faults {
                    fixed: None,
                    k: *k,
                    n,
                })
            }
            FaultSpec::Fixed(set) => {
                let mut s = set.clone();
                s.sort_unstable();
                s.dedup();
                if s.is_empty() || s.len() != set.len() || s.iter().any(|&j| j >= n) {
                    return Err(NumericError::InvalidArgument(format!(
                        "simulate: fixed fault set {set:?} must be distinct indices < {n}"
                    )));
                }
                Ok(Faults {
                    k: s.len(),
                    fixed: Some(s),
                    n,
                })
            }
        }
    }

    fn k(&self) -> usize {
        self.k
    }
}

/// Precomputed relation-pattern test.
struct Pattern {
    /// Relations row-major, m × n.
    r: Vec<f64>,
    m: usize,
    /// Per-relation threshold on |r_iᵀ y|.
    limit: Vec<f64>,
    /// Bit i of mask[j] set when sensor j is involved in relation i.
    mask: Vec<u64>,
}

impl Pattern {
    fn new(axes: &[[f64; 3]], rel: &[Vec<f64>], p: f64, sigma: f64) -> Result<Self, NumericError> {
        let n = axes.len();
        if rel.is_empty() || rel.len() > 64 {
            return Err(NumericError::InvalidArgument(format!(
                "simulate: pattern isolation takes 1 to 64 relations, got {}",
                rel.len()
            )));
        }
        // P(|N(0,1)| > z) = p ⇔ P(χ²₁ > z²) = p: keeps the digits of a small p
        let z = chi2_upper_quantile(1, p)?.sqrt();
        let mut mask = vec![0u64; n];
        let mut limit = Vec::with_capacity(rel.len());
        for (i, r) in rel.iter().enumerate() {
            let res = relation_residual(axes, r)?;
            if res > 1e-9 {
                return Err(NumericError::InvalidArgument(format!(
                    "simulate: relation {i} is not a parity relation (|rᵀH|/|r| = {res:e})"
                )));
            }
            let big = r.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            for (j, x) in r.iter().enumerate() {
                if x.abs() > 1e-12 * big {
                    mask[j] |= 1 << i;
                }
            }
            limit.push(z * sigma * r.iter().map(|x| x * x).sum::<f64>().sqrt());
        }
        Ok(Pattern {
            r: rel.iter().flatten().copied().collect(),
            m: rel.len(),
            limit,
            mask,
        })
    }

    /// The declared sensor for measurement y, or None on a tie.
    #[inline]
    fn isolate(&self, y: &[f64]) -> Option<usize> {
        let n = y.len();
        let mut exceeded = 0u64;
        for i in 0..self.m {
            let row = &self.r[i * n..(i + 1) * n];
            let s: f64 = row.iter().zip(y).map(|(a, b)| a * b).sum();
            if s.abs() > self.limit[i] {
                exceeded |= 1 << i;
            }
        }
        let mut best = u32::MAX;
        let mut who = None;
        for (j, &mk) in self.mask.iter().enumerate() {
            let dist = (mk ^ exceeded).count_ones();
            if dist < best {
                best = dist;
                who = Some(j);
            } else if dist == best {
                who = None;
            }
        }
        who
    }
}

struct Kernel<'a> {
    n: usize,
    d: usize,
    sigma: f64,
    /// threshold · σ² on ‖p‖².
    limit: f64,
    v_rows: &'a [f64],
    v_cols: &'a [f64],
    inv_col2: &'a [f64],
    pattern: Option<&'a Pattern>,
}

struct Counts {
    detected: u64,
    /// correct, wrong, ambiguous
    glt: [u64; 3],
    pattern: [u64; 3],
}

impl Kernel<'_> {
    fn run(&self, rng: &mut Pcg64Mcg, b: f64, faults: &Faults, trials: u64) -> Counts {
        let (n, d) = (self.n, self.d);
        let mut y = vec![0.0; n];
        let mut p = vec![0.0; d];
        let mut perm: Vec<usize> = (0..n).collect();
        let single = faults.k == 1 && b != 0.0;
        let bias = b * self.sigma;
        let mut c = Counts {
            detected: 0,
            glt: [0; 3],
            pattern: [0; 3],
        };
        for _ in 0..trials {
            for yj in y.iter_mut() {
                let z: f64 = StandardNormal.sample(rng);
                *yj = self.sigma * z;
            }
            // the faulty set: perm[..k]
            let mut faulty = usize::MAX;
            if b != 0.0 {
                match &faults.fixed {
                    Some(set) => {
                        for &j in set {
                            y[j] += bias;
                        }
                        faulty = set[0];
                    }
                    None => {
                        for i in 0..faults.k {
                            let r = rng.random_range(i..faults.n);
                            perm.swap(i, r);
                            y[perm[i]] += bias;
                        }
                        faulty = perm[0];
                    }
                }
            }
            let mut norm2 = 0.0;
            for (i, pi) in p.iter_mut().enumerate() {
                let row = &self.v_rows[i * n..(i + 1) * n];
                let s: f64 = row.iter().zip(&y).map(|(a, b)| a * b).sum();
                *pi = s;
                norm2 += s * s;
            }
            if norm2 <= self.limit {
                continue;
            }
            c.detected += 1;
            if !single {
                continue;
            }
            // GLT: argmax_j (v_jᵀ p)² / ‖v_j‖²
            let mut best = -1.0;
            let mut who = usize::MAX;
            let mut tie = false;
            for j in 0..n {
                let col = &self.v_cols[j * d..(j + 1) * d];
                let s: f64 = col.iter().zip(&p).map(|(a, b)| a * b).sum();
                let score = s * s * self.inv_col2[j];
                if score > best {
                    best = score;
                    who = j;
                    tie = false;
                } else if score == best {
                    tie = true;
                }
            }
            c.glt[outcome(tie, who, faulty)] += 1;
            if let Some(pat) = self.pattern {
                let dec = pat.isolate(&y);
                c.pattern[outcome(dec.is_none(), dec.unwrap_or(usize::MAX), faulty)] += 1;
            }
        }
        c
    }
}

#[inline]
fn outcome(tie: bool, who: usize, faulty: usize) -> usize {
    if tie {
        2
    } else if who == faulty {
        0
    } else {
        1
    }
}
