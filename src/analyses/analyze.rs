//! Everything `redimu analyze` reports about a user's array.
//!
//! For every m = 0 … n−3 (or up to `--max-failures`): E_R(n,m) and the worst
//! E_T with its failure set from the float sweep ([`crate::numeric::sweep`]),
//! the exact E_R(n,m)² for an exact array ([`super::accuracy_report`]), the
//! Pejsa bound E_T ≥ 3/√k (k unit-weight axes; 9/tr G in general) and the
//! efficiency bound/E; the reliability polynomial and MTTF; the parity
//! dimension, detection and isolation, and the column index.

use super::accuracy_report::{accuracy_metered, weighted_gram_parts, AccuracyReport, Weights};
use super::at_angle::{eval, At};
use super::design::certified::{parity_cos2_pair, EXACT_PARITY_MAX_N};
use super::exact_sweep::ExactSweep;
use super::fdi::{fdi, Ability};
use super::fdi_ranks::fdi_by_ranks;
use super::minimize::alpha_deg_enclosure;
use super::mission::Mission;
use super::parity_float::{simulate_axes, SimOptions};
use super::reliability::{report_for_array, ReliabilityReport};
use super::reliability_poly::{from_working_sizes, mttf};
use crate::algebra::budget::{surd_op_cost, WorkMeter};
use crate::algebra::{linear, Field, Matrix, Poly, Ring, Surd, ToF64, Q};
use crate::array::failure_sets::survivors;
use crate::array::file::UserArray;
use crate::error::{Error, Result};
use crate::numeric::certify::{Bounded, ExactRows};
use crate::numeric::sweep::{binomial_sat, sweep, Sweep, SweepInput, SweepOptions};
use crate::numeric::SimReport;
use crate::numeric::{column_separation, parity_basis, ColumnSeparation, DEFAULT_RANK_RTOL};
use num_rational::BigRational;

/// Options of [`analyze`].
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Only m ≤ this.
    pub max_failures: Option<usize>,
    /// The float sweep's exhaustive limit and seed.
    pub sweep: SweepOptions,
    /// `--alpha`/`--u`: a parametric array at this angle (instead of the file's).
    pub at: Option<At>,
    /// `--t`: P(t) at these times (units of t0).
    pub times: Vec<f64>,
    /// `--simulate`: the Monte Carlo study of detection and isolation.
    pub simulate: Option<SimOptions>,
}

/// Most sensors for the parity/FDI part (a full n × n SVD).
pub const MAX_PARITY_SENSORS: usize = 512;
/// Most sensors for unequal failure rates (2ⁿ subsets).
pub const MAX_RATE_SENSORS: usize = 16;

/// One m.
#[derive(Clone, Debug)]
pub struct Row {
    /// Failed sensors.
    pub m: usize,
    /// C(n, m) (saturating).
    pub total: u64,
    /// C(n, m) exactly (printed; [`Self::total`] saturates past `u64`).
    pub total_exact: num_bigint::BigUint,
    /// The float sweep.
    pub sweep: Sweep,
    /// E_R(n,m)² exactly, as a function of u (exact arrays without singular sets).
    pub er2: Option<String>,
    /// E_T² of the worst set exactly (exact non-parametric arrays).
    pub worst_et2: Option<String>,
    /// E_R(n,m)² exactly at the angle of `--u`/`--alpha` (exact parametric arrays; `None`
    /// where E_R is undefined there).
    pub er2_at: Option<Surd>,
    /// A sampled E_R against the exact one: the distance |E_R(sampled) − E_R(exact)|
    /// beyond its arithmetic bound, over the standard error (0 within the bound).
    pub exact_z: Option<f64>,
    /// Why the exact E_R(n,m)² was not formed (past the work budget of exact analysis;
    /// [`super::accuracy_report::ByFailures::er2_skipped`]): the row's figures are the
    /// certified floats alone.
    pub er2_skipped: Option<super::accuracy_report::Er2Skipped>,
}

impl Row {
    /// E_R in f64 (None when a set is singular).
    pub fn er_f64(&self) -> Option<f64> {
        self.sweep.er().map(|x| x.0)
    }
    /// The certified absolute error bound of [`Row::er_f64`] (arithmetic; a sampled row
    /// also has its standard error).
    pub fn er_bound(&self) -> Option<f64> {
        self.sweep.er().map(|x| x.1)
    }
    /// The worst E_T in f64.
    pub fn worst_et_f64(&self) -> Option<f64> {
        self.sweep.worst_et().map(|x| x.0)
    }
    /// The certified absolute error bound of [`Row::worst_et_f64`].
    pub fn worst_et_bound(&self) -> Option<f64> {
        self.sweep.worst_et().map(|x| x.1)
    }
    /// The bound √(mean 9/tr G_S) (= 3/√(n−m) for unit weights).
    pub fn bound(&self) -> Option<f64> {
        self.sweep.mean_bound2().map(f64::sqrt)
    }
    /// bound / E_R.
    pub fn efficiency(&self) -> Option<f64> {
        Some(self.bound()? / self.er_f64()?)
    }
    /// The worst set's own bound over its E_T.
    pub fn worst_efficiency(&self) -> Option<f64> {
        Some(self.sweep.worst_bound2.sqrt() / self.worst_et_f64()?)
    }
}

/// The reliability part.
#[derive(Clone, Debug)]
pub struct Reliability {
    /// P(R) (equal failure rates).
    pub polynomial: Option<Poly<Q>>,
    /// MTTF in units of t0.
    pub mttf: Q,
    /// How the working sets were found.
    pub method: String,
    /// P(t) = Σ c_k e^(−r_k t), exactly.
    pub mission: Mission,
    /// The number of sets of kept sensors that span.
    pub working_sets: u64,
}

pub use super::fdi::FdiSummary;

/// The parity part.
#[derive(Clone, Debug)]
pub struct Parity {
    /// n − rank H.
    pub dimension: usize,
    /// Detection and isolation.
    pub fdi: Vec<FdiSummary>,
    /// How `fdi` was decided.
    pub fdi_method: String,
    /// The column index (f64, unit axes).
    pub columns: Option<ColumnSeparation>,
    /// The column index exactly on the rational axes ([`rational_axes`], 4 ≤ n ≤
    /// [`EXACT_PARITY_MAX_N`]): √(max cos²) with its bound and the first pair attaining
    /// it; `None` where not certified (the f64 `columns` are then printed as such).
    pub index_certified: Option<(Bounded, Option<(usize, usize)>)>,
}

/// The report.
#[derive(Clone, Debug)]
pub struct AnalyzeReport {
    /// The array.
    pub array: UserArray,
    /// α (degrees) at which the float parts were evaluated (parametric arrays).
    pub alpha_deg: Option<f64>,
    /// Where that α came from.
    pub alpha_source: String,
    /// Where `alpha_deg` stands for an exact angle (a minimiser, `--u`): an enclosure of
    /// that angle in degrees, which holds the f64 `alpha_deg` too (its midpoint);
    /// `None` where `alpha_deg` is the input itself (`--alpha`, the file's `alpha_deg`)
    /// or 45°.
    pub alpha_enclosure: Option<crate::algebra::f64_interval::F64Interval>,
    /// One row per m.
    pub rows: Vec<Row>,
    /// The exact accuracy report (exact arrays).
    pub accuracy: Option<AccuracyReport>,
    /// The exact reliability report (exact arrays, equal rates).
    pub reliability_report: Option<ReliabilityReport>,
    /// Reliability, or why not.
    pub reliability: std::result::Result<Reliability, String>,
    /// Parity, or why not.
    pub parity: std::result::Result<Parity, String>,
    /// The analysis over failures of whole parts, when the file has failure groups.
    pub parts: Option<std::result::Result<super::part_failures::PartReport, String>>,
    /// The options used.
    pub options: Options,
    /// The unit axes âⱼ at the α evaluated (rows of H as the float parts use them).
    pub unit_axes: Vec<[f64; 3]>,
    /// The columns of M = (HᵀWH)⁻¹HᵀW of the full set (one per sensor, each entry with
    /// its absolute error bound, [`m_matrix`]), `None` when H has rank < 3 at the α
    /// evaluated.
    pub m_columns: Option<Vec<[Bounded; 3]>>,
    /// (t, P(t), a bound on its absolute error) at the times of `--t`.
    pub p_at: Vec<(f64, f64, f64)>,
    /// The Monte Carlo study of `--simulate`.
    pub simulation: Option<SimReport>,
}

/// M = (HᵀWH)⁻¹HᵀW of unit axes âⱼ with weights wⱼ = 1/σⱼ² (W = diag wⱼ), the weighted
/// least-squares estimator x̂ = M y; its column j is wⱼ G⁻¹âⱼ with G = Σⱼ wⱼ âⱼâⱼᵀ, each
/// entry with an absolute error bound against the exact M: exact rationals on `exact`
/// the f64 closed form with its bound ([`crate::numeric::certify::m_matrix_bound`])
/// where that certifies every printed decimal ([`M_DECIMALS`]), else exact rationals on
/// `exact` where given ([`ExactRows::m_matrix`], each entry rounded once), else the f64
/// bound as it is (entries with an infinite bound where neither certifies). `None` when the axes do not span by the one
/// rank rule ([`crate::algebra::sym3::spans`] on the *unweighted* Gram matrix: σ never
/// decides rank, so σ = 1e-50 beside σ = 1 still has an M).
pub fn m_matrix(
    unit: &[[f64; 3]],
    w: &[f64],
    exact: Option<&ExactRows>,
) -> Option<Vec<[Bounded; 3]>> {
    use crate::algebra::sym3::{adj_det, gram, spans};
    let gu = gram(unit.iter());
    if !spans(&gu, adj_det(&gu).1) {
        return None;
    }
    let f64_route = crate::numeric::certify::m_matrix_bound(unit, w);
    if let Some(m) = f64_route.as_ref().filter(|m| certifies_all_digits(m)) {
        return Some(m.clone());
    }
    if let Some(m) = exact.and_then(ExactRows::m_matrix) {
        return Some(m);
    }
    f64_route.or_else(|| {
        m_columns(unit, w).map(|c| {
            c.into_iter()
                .map(|col| col.map(|x| (x, f64::INFINITY)))
                .collect()
        })
    })
}

/// Whether every entry's bound certifies all [`M_DECIMALS`] decimals the sensor table
/// prints (the text of the enclosure is that of the value itself): then the exact
/// rationals of [`m_matrix`] could print nothing more.
fn certifies_all_digits(m: &[[Bounded; 3]]) -> bool {
    use crate::numeric::certify::fmt_certified;
    m.iter().flatten().all(|&(v, e)| {
        e.is_finite() && fmt_certified(v, e, M_DECIMALS) == fmt_certified(v, 0.0, M_DECIMALS)
    })
}

/// The decimals the sensor table prints of M (at most; fewer where not certified).
pub const M_DECIMALS: usize = 9;

/// M of [`m_matrix`] in plain f64 (no bound): `None` when det G is not positive.
fn m_columns(unit: &[[f64; 3]], w: &[f64]) -> Option<Vec<[f64; 3]>> {
    use crate::algebra::sym3::{add, adj_det, mul_vec, outer};
    let g = unit
        .iter()
        .zip(w)
        .fold([0.0; 6], |g, (a, &x)| add(&g, &outer(a, x)));
    let (adj, det) = adj_det(&g);
    if !(det.is_finite() && det > 0.0) {
        return None;
    }
    let gi = adj.map(|x| x / det);
    Some(
        unit.iter()
            .zip(w)
            .map(|(a, &x)| mul_vec(&gi, a).map(|v| v * x))
            .collect(),
    )
}

/// The axes and σ² of an array as exact rationals, where they are: a float array's
/// decimals ([`crate::array::file::Decimals`]), or an exact array that does not depend
/// on α whose entries and σ are all rational. The reference of [`m_matrix`] and of the
/// exact column index.
pub fn rational_axes(arr: &UserArray) -> Option<(Vec<[BigRational; 3]>, Vec<BigRational>)> {
    if let Some(d) = &arr.decimals {
        return Some((d.axes.clone(), d.sigma2.clone()));
    }
    let e = arr.exact.as_ref().filter(|_| !arr.parametric)?;
    let h = &e.array.h;
    let entry = |i: usize, k: usize| -> Option<BigRational> {
        let p = h.get(i, k).parts();
        if p[1..].iter().any(|c| !c.is_zero()) || p[0].degree().unwrap_or(0) > 0 {
            return None;
        }
        p[0].coeff(0).as_rational().cloned()
    };
    let axes = (0..h.rows())
        .map(|i| Some([entry(i, 0)?, entry(i, 1)?, entry(i, 2)?]))
        .collect::<Option<Vec<_>>>()?;
    let sigma2 = e
        .sigma
        .iter()
        .map(|s| s.as_rational().map(|q| q * q))
        .collect::<Option<Vec<_>>>()?;
    Some((axes, sigma2))
}

/// The exact accuracy report of an array with exact axes (weighted when σ differ),
/// `None` for an f64 array.
pub fn exact_accuracy(arr: &UserArray) -> Result<Option<AccuracyReport>> {
    let Some(e) = &arr.exact else { return Ok(None) };
    exact_accuracy_metered(arr, &mut WorkMeter::default().at(e.work_place.clone()))
}

/// [`exact_accuracy`] charged to `meter` ([`accuracy_metered`]).
pub fn exact_accuracy_metered(
    arr: &UserArray,
    meter: &mut WorkMeter,
) -> Result<Option<AccuracyReport>> {
    let Some(e) = &arr.exact else { return Ok(None) };
    let unit = e.weights.iter().all(|w| w == &Surd::one());
    let w = Weights {
        gram: &e.weights,
        sigma_f64: &arr.sigma_f64,
    };
    Ok(Some(accuracy_metered(
        &e.array,
        (!unit).then_some(w),
        true,
        meter,
    )?))
}

/// Analyses an array read by [`crate::array::file::read`].
pub fn analyze(arr: &UserArray, opts: &Options) -> Result<AnalyzeReport> {
    analyze_with(arr, opts, &mut |_, _| {})
}

/// [`analyze`], calling `progress(done, total)` after each failure count m of the
/// float sweep (for a progress bar).
pub fn analyze_with(
    arr: &UserArray,
    opts: &Options,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<AnalyzeReport> {
    let n = arr.n();
    if let Some(o) = &opts.simulate {
        super::parity_float::simulation_work(n, 0, o)
            .map_err(|e| Error::Usage(format!("analyze '{}': {e}", arr.name)))?;
    }
    let mmax = opts.max_failures.unwrap_or(n - 3).min(n - 3);
    let mut accuracy = None;
    let mut reliability_report = None;
    // One meter for the run: the accuracy report, the reliability, the FDI, the parts.
    let mut meter = match &arr.exact {
        Some(e) => WorkMeter::default().at(e.work_place.clone()),
        None => WorkMeter::default(),
    };
    // Why the exact reliability was not run: its input errors are the refusals of the
    // work budget (`reliability::geometric_metered`); the float route then stands.
    let mut exact_refused = None;
    if let Some(e) = &arr.exact {
        accuracy = exact_accuracy_metered(arr, &mut meter)?;
        match report_for_array(&e.array, &mut meter) {
            Ok(r) => reliability_report = Some(r),
            Err(Error::Input(why)) => exact_refused = Some(why),
            Err(e) => return Err(e),
        }
    }
    if opts.at.is_some() && !arr.parametric {
        return Err(Error::Usage(format!(
            "--alpha/--u: the array '{}' does not depend on α",
            arr.name
        )));
    }
    let mut alpha_enclosure = None;
    let (alpha, alpha_source) = if let Some(at) = &opts.at {
        let src = if at.exact {
            format!("--u {}", at.u)
        } else {
            "--alpha, as typed".to_string()
        };
        alpha_enclosure = at.alpha_enclosure;
        (Some(at.alpha_deg), src)
    } else if arr.parametric {
        match (arr.alpha_deg, &accuracy) {
            (Some(d), _) => (Some(d), "alpha_deg of the file, as written".to_string()),
            (None, Some(acc)) => match acc.by_failures.iter().find_map(|b| {
                b.minimum
                    .as_ref()
                    .and_then(|m| m.minimizers.first())
                    .map(|u| (b.m, u))
            }) {
                Some((m, u)) => (
                    {
                        let e = alpha_deg_enclosure(u);
                        alpha_enclosure = Some(e);
                        Some(e.mid())
                    },
                    format!("the minimiser of E_R(n,{m}), the first m whose E_R depends on α"),
                ),
                None => (
                    Some(45.0),
                    "45° (no E_R(n,m) has an interior minimiser)".to_string(),
                ),
            },
            (None, None) => (Some(45.0), "45°".to_string()),
        }
    } else {
        (None, String::new())
    };
    let unit = arr.unit_axes_at(alpha.unwrap_or(45.0));
    let exact_rows = arr
        .decimals
        .as_ref()
        .and_then(|d| ExactRows::new(&d.axes, &d.sigma2));
    let rational = rational_axes(arr);
    let input = SweepInput {
        unit: &unit,
        sigma: &arr.sigma_f64,
        exact: exact_rows.as_ref(),
    };
    let mut rows = Vec::with_capacity(mmax + 1);
    for m in 0..=mmax {
        progress(m, mmax + 1);
        let sw = sweep(&input, m, &opts.sweep);
        let mut row = Row {
            m,
            total: binomial_sat(n, m),
            total_exact: crate::array::failure_sets::binomial_big(n, m),
            sweep: sw,
            er2: None,
            worst_et2: None,
            er2_at: None,
            exact_z: None,
            er2_skipped: None,
        };
        if let (Some(acc), Some(e)) = (&accuracy, &arr.exact) {
            let b = &acc.by_failures[m];
            row.er2_skipped = b.er2_skipped.clone();
            row.er2 = match (&b.er2, &b.er2_tower) {
                (Some(f), _) => Some(f.fmt_var("u")),
                (None, Some(t)) => Some(t.text.clone()),
                _ => None,
            };
            if let (Some(f), Some(at)) = (&b.er2, &opts.at) {
                row.er2_at = eval(f, &at.u);
            }
            if !arr.parametric {
                let exact = match (&b.er2, &b.er2_tower) {
                    (Some(f), _) => super::accuracy_report::constant_value(f).map(|q| q.to_f64()),
                    (None, Some(t)) => t.value_f64,
                    _ => None,
                };
                // Outside the normal f64 range the sweep cannot hold the value.
                let exact = exact.filter(|x| x.is_normal());
                compare_exact(&mut row, exact, n)?;
            }
            // The worst set's exact E_T² only where the row's exact E_R² was not skipped:
            // its sets' dets and quotients, charged before they ran, include this set's, so
            // this one set is bounded by them; where they were skipped over the budget (the
            // reason printed), so is the set's, which alone once ran 89 s unmetered
            // (dense8_25, docs/robustness.md).
            if !arr.parametric && b.er2_skipped.is_none() {
                if let Some((set, _)) = &row.sweep.worst {
                    let uw = e.weights.iter().all(|w| w == &Surd::one());
                    let wt = Weights {
                        gram: &e.weights,
                        sigma_f64: &arr.sigma_f64,
                    };
                    let (det, adj) =
                        weighted_gram_parts(&e.array, &survivors(n, set), (!uw).then_some(wt));
                    let c = |x: &crate::algebra::AlphaPoly<Surd>| x.parts()[0].coeff(0);
                    if !det.is_zero() {
                        if let Ok(v) = c(&adj.trace()).div(&c(&det)) {
                            row.worst_et2 = Some(v.to_string());
                        }
                    }
                }
            }
        }
        rows.push(row);
    }
    progress(mmax + 1, mmax + 1);
    let parts = if arr.has_groups() {
        Some(super::part_failures::analyze_parts(
            arr, &unit, alpha, &mut meter,
        )?)
    } else {
        None
    };
    let reliability = match &parts {
        // With failure groups, reliability follows the parts.
        Some(Ok(p)) => Ok(Reliability {
            polynomial: p.reliability.polynomial.clone(),
            mttf: p.reliability.mttf.clone(),
            method: match &p.reliability.lambda {
                Some(l) => format!(
                    "over part failures, R = exp(−{l}·t/t0) the survival of one part: {}",
                    p.reliability.method
                ),
                None => format!("over part failures: {}", p.reliability.method),
            },
            mission: p.reliability.mission.clone(),
            working_sets: p.reliability.working as u64,
        }),
        Some(Err(why)) => Err(why.clone()),
        None => {
            // What the exact route left out: all of it (refused), or the angles where a
            // set loses rank (P(R) then holds at generic α only).
            let note = match (&exact_refused, &reliability_report) {
                (Some(w), _) => Some(format!("the exact route was not run: {w}")),
                (None, Some(r)) => r
                    .geometric
                    .angles_skipped
                    .as_ref()
                    .map(|s| format!("at generic α only: {}", s.text())),
                (None, None) => None,
            };
            match (
                reliability_part(arr, &rows, &reliability_report, mmax, &unit),
                note,
            ) {
                (Ok(mut r), Some(w)) => {
                    r.method = format!("{}; {w}", r.method);
                    Ok(r)
                }
                (Err(e), Some(w)) => Err(format!("{e}; {w}")),
                (r, None) => r,
            }
        }
    };
    let parity = parity_part(
        arr,
        &unit,
        rational.as_ref().map(|r| r.0.as_slice()),
        &mut meter,
    )?;
    let p_at = match &reliability {
        Ok(rel) => opts
            .times
            .iter()
            .map(|&t| {
                let (p, e) = rel.mission.at(t);
                (t, p, e)
            })
            .collect(),
        Err(_) => Vec::new(),
    };
    // An exact array's rational axes give M exactly too (its sweep is exact already).
    let exact_m_rows = match (&exact_rows, &rational) {
        (None, Some((a, s2))) => ExactRows::new(a, s2),
        _ => None,
    };
    let simulation = match &opts.simulate {
        Some(o) => Some(
            simulate_axes(&unit, &[], o)
                .map_err(|e| Error::Usage(format!("--simulate on '{}': {e}", arr.name)))?,
        ),
        None => None,
    };
    Ok(AnalyzeReport {
        m_columns: m_matrix(
            &unit,
            &crate::numeric::sweep::scaled_weights(&arr.sigma_f64).1,
            exact_rows.as_ref().or(exact_m_rows.as_ref()),
        ),
        unit_axes: unit,
        p_at,
        simulation,
        array: arr.clone(),
        alpha_deg: alpha,
        alpha_source,
        alpha_enclosure,
        rows,
        accuracy,
        reliability_report,
        reliability,
        parity,
        parts,
        options: opts.clone(),
    })
}

/// The float sweep's E_R against the exact E_R² `exact` (f64, within 2u): an
/// exhaustive row must agree within its certified bound (else a defect, exit 1); a
/// sampled row is an estimate and records its distance in standard errors.
fn compare_exact(row: &mut Row, exact: Option<f64>, n: usize) -> Result<()> {
    let (Some(x), Some((y, e))) = (exact, row.sweep.er()) else {
        return Ok(());
    };
    let m = row.m;
    let x = x.sqrt();
    if !row.sweep.exhaustive {
        // The distance past the arithmetic bound, in standard errors: 0 when within it
        // (so a sample of equal E_T, standard error 0, is at distance 0, not 0/0).
        let d = ((x - y).abs() - e - 4.0 * crate::numeric::certify::U * x).max(0.0);
        row.exact_z = row
            .sweep
            .er_standard_error()
            .map(|se| if d == 0.0 { 0.0 } else { d / se });
        return Ok(());
    }
    if (x - y).abs() > e + 4.0 * crate::numeric::certify::U * x {
        return Err(Error::Inconsistency(format!(
            "E_R({n},{m}): exact {x} and the float sweep {y} ± {e:e} differ"
        )));
    }
    Ok(())
}

fn reliability_part(
    arr: &UserArray,
    rows: &[Row],
    exact: &Option<ReliabilityReport>,
    mmax: usize,
    unit: &[[f64; 3]],
) -> std::result::Result<Reliability, String> {
    let n = arr.n();
    let rates = &arr.failure_rates;
    let equal = rates.iter().all(|r| r == &rates[0]);
    if equal {
        let lambda = rates[0].clone();
        let scale = |q: Q| q.div(&lambda).map_err(|e| e.to_string());
        if let Some(r) = exact {
            return Ok(Reliability {
                polynomial: Some(r.polynomial.clone()),
                mttf: scale(r.mttf.clone())?,
                method: "exact rank of every set of kept sensors (geometric route)".into(),
                mission: Mission::from_polynomial(&r.polynomial, &lambda),
                working_sets: r.geometric.sets.iter().filter(|s| s.spans).count() as u64,
            });
        }
        if mmax < n - 3 {
            return Err("not computed: --max-failures leaves out some failure sets".into());
        }
        if rows.iter().any(|r| !r.sweep.exhaustive) {
            return Err(format!(
                "not computed: some m has more than {} failure sets (sampled)",
                rows[0]
                    .sweep
                    .sets
                    .max(1)
                    .max(crate::numeric::sweep::EXHAUSTIVE_LIMIT)
            ));
        }
        let sizes = rows
            .iter()
            .flat_map(|r| std::iter::repeat_n(n - r.m, r.sweep.spanning as usize));
        let p = from_working_sizes(n, sizes);
        let t = mttf(&p).map_err(|e| e.to_string())?;
        return Ok(Reliability {
            mission: Mission::from_polynomial(&p, &lambda),
            working_sets: rows.iter().map(|r| r.sweep.spanning).sum(),
            polynomial: Some(p),
            mttf: scale(t)?,
            method: format!(
                "float rank of every set of kept sensors (det G_S > {:e}·(tr G_S/3)³)",
                crate::algebra::sym3::DET_RTOL
            ),
        });
    }
    if n > MAX_RATE_SENSORS {
        return Err(format!(
            "not computed: unequal failure rates need all 2ⁿ sets, n ≤ {MAX_RATE_SENSORS}"
        ));
    }
    // working[mask of kept sensors]
    let full = 1usize << n;
    let mut f: Vec<i64> = vec![0; full];
    match exact {
        Some(r) => {
            for s in r.geometric.sets.iter().filter(|s| s.spans) {
                f[s.kept.iter().fold(0, |a, &j| a | (1 << j))] = 1;
            }
        }
        None => {
            for (mask, x) in f.iter_mut().enumerate() {
                let g = crate::algebra::sym3::gram(
                    unit.iter()
                        .enumerate()
                        .filter(|(j, _)| mask >> j & 1 == 1)
                        .map(|(_, a)| a),
                );
                *x = crate::algebra::sym3::inv_trace(&g).is_some() as i64;
            }
        }
    }
    let working_sets = f.iter().filter(|&&x| x == 1).count() as u64;
    // Möbius transform: c_T = Σ_{S⊆T} (−1)^{|T∖S|} f(S).
    for j in 0..n {
        for mask in 0..full {
            if mask >> j & 1 == 1 {
                f[mask] -= f[mask ^ (1 << j)];
            }
        }
    }
    // P(t) = Σ_T c_T e^{−λ(T) t}; MTTF = Σ_{T≠∅} c_T / λ(T) (super::mission).
    let terms = f
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0)
        .map(|(mask, &c)| {
            let l = rates
                .iter()
                .enumerate()
                .filter(|(j, _)| mask >> j & 1 == 1)
                .fold(Q::zero(), |l, (_, r)| l + r);
            (Q::from_int(c), l)
        });
    let mission = Mission::from_terms(terms);
    Ok(Reliability {
        polynomial: None,
        mttf: mission.mttf().map_err(|e| e.to_string())?,
        method: format!(
            "unequal failure rates: P(t) = Σ_T c_T exp(−λ_T t) from the {} sets of kept sensors that span ({} rank)",
            working_sets,
            if exact.is_some() { "exact" } else { "float" }
        ),
        mission,
        working_sets,
    })
}

/// The parity part: `Ok(Err(why))` when it is not computed, `Err` when the exact FDI
/// is over the work budget of `meter`.
fn parity_part(
    arr: &UserArray,
    unit: &[[f64; 3]],
    rational: Option<&[[BigRational; 3]]>,
    meter: &mut WorkMeter,
) -> Result<std::result::Result<Parity, String>> {
    let n = arr.n();
    let dimension = n - 3;
    if n > MAX_PARITY_SENSORS {
        return Ok(Err(format!("not computed: n > {MAX_PARITY_SENSORS}")));
    }
    let columns = if dimension == 0 {
        None
    } else {
        let pb = match parity_basis(unit, DEFAULT_RANK_RTOL) {
            Ok(pb) => pb,
            Err(e) => return Ok(Err(e.to_string())),
        };
        match column_separation(&pb.v) {
            Ok(c) => Some(c),
            Err(e) => return Ok(Err(e.to_string())),
        }
    };
    // The exact index (as optimize certifies it): cos²ⱼₖ rational on the axes.
    let index_certified = rational
        .filter(|a| (4..=EXACT_PARITY_MAX_N).contains(&a.len()))
        .and_then(parity_cos2_pair)
        .map(|(c2, pair)| {
            let (x, e) = crate::numeric::certify::rational_f64(&c2);
            (crate::numeric::certify::sqrt_bound(x, e), pair)
        });
    if let (Some(e), false) = (&arr.exact, arr.parametric) {
        let kmax = dimension.min(if n <= 8 { 3 } else { 2 });
        const WHAT: &str = "the exact detection and isolation";
        let refuse = |m: &WorkMeter, why: String| super::work::refused(m, &arr.name, WHAT, &why);
        // Exact: from the ranks of sets of rows of H (the sweep's exact invariants), or
        // from V = ker Hᵀ over the tower where that route does not apply.
        let sweep =
            ExactSweep::new_metered(&e.array, None, meter).map_err(|why| refuse(meter, why))?;
        if let Some(sw) = &sweep {
            let sets = super::fdi_ranks::rank_sets(n, kmax);
            meter
                .check_sweep(sets, sw.basis().len(), sw.coordinate_bits())
                .map_err(|why| refuse(meter, why))?;
        }
        let by_ranks = sweep.and_then(|sw| fdi_by_ranks(&sw, kmax));
        let fdi = match by_ranks {
            Some(rows) => rows,
            None if n <= 10 => {
                let h: Matrix<Surd> = e.array.h.map(|x| x.parts()[0].coeff(0));
                let v = linear::nullspace(&h.transpose());
                let cost = v.iter().flatten().map(surd_op_cost).fold(1.0, f64::max);
                let sizes: Vec<(usize, u64)> = (1..=kmax)
                    .map(|k| (k, crate::array::failure_sets::binomial_u64(n, k)))
                    .collect();
                meter
                    .check_fdi(n, &sizes, cost)
                    .map_err(|why| refuse(meter, why))?;
                fdi(&v, n, kmax).iter().map(FdiSummary::from).collect()
            }
            None => return Ok(float_fdi(dimension, columns, index_certified)),
        };
        return Ok(Ok(Parity {
            dimension,
            fdi,
            fdi_method: format!("exact, k ≤ {kmax}"),
            columns,
            index_certified,
        }));
    }
    Ok(float_fdi(dimension, columns, index_certified))
}

/// The f64 rule for k = 1 from the column index.
fn float_fdi(
    dimension: usize,
    columns: Option<ColumnSeparation>,
    index_certified: Option<(Bounded, Option<(usize, usize)>)>,
) -> std::result::Result<Parity, String> {
    let fdi = match &columns {
        None => vec![],
        Some(c) => {
            let detected = if c.zero_columns.is_empty() {
                Ability::Yes
            } else {
                Ability::No
            };
            let isolated =
                if detected == Ability::Yes && c.max_abs_cos < 1.0 - 1e-9 && dimension >= 2 {
                    Ability::Yes
                } else {
                    Ability::No
                };
            vec![FdiSummary {
                k: 1,
                detected,
                isolated,
            }]
        }
    };
    Ok(Parity {
        dimension,
        fdi,
        fdi_method: "f64, k = 1: detected iff no zero column of V, isolated iff no two columns parallel (|cos| < 1 − 1e-9)".into(),
        columns,
        index_certified,
    })
}
