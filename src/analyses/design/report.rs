//! One search over the sphere and everything said about its result: the value against
//! the objective's lower bound, E_R(n,m) and the worst E_T for each m against
//! 3/√(n − m), the parity-column index against the Welch bound, the paper's arrays of
//! the same n, and the arrays the caller gave as starts.
//!
//! Checks, each an inconsistency (exit 1) when it fails:
//! * every E_R(n,m) the objective uses, by its Gram matrices, agrees with the float
//!   path's independent route (thin SVD of H_F, [`crate::numeric::failures`](mod@crate::numeric::failures)) to a
//!   relative 10⁻⁹ — for every such m with at most [`ROW_SET_LIMIT`] sets; the report
//!   lists the m it checked;
//! * the parity-column index agrees with the one of the SVD parity basis
//!   ([`crate::numeric::column_separation`]) to 10⁻⁹;
//! * the best value is not below its exact lower bound (by more than a relative 10⁻¹²).

use super::baseline::{baselines, Baseline};
use super::failure_table::FailureTable;
use super::frame::canonical;
use super::objective::{parity_bound, parity_index, Objective, Term};
use super::search::{search, SearchOptions, SearchResult};
use crate::array::failure_sets::binomial;
use crate::error::{Error, Result};
use crate::numeric::{failures, LstsqOptions};

/// Past this many failure sets an m is left out of the per-m table.
pub const ROW_SET_LIMIT: u128 = 20_000;

/// What to search for.
#[derive(Clone, Debug)]
pub struct Request {
    /// The objective.
    pub objective: Objective,
    /// The number of axes.
    pub n: usize,
    /// Arrays to start from as well (name, unit axes).
    pub given: Vec<(String, Vec<[f64; 3]>)>,
    /// Starts, seed, iterations.
    pub options: SearchOptions,
}

/// The best array at one m.
#[derive(Clone, Debug, PartialEq)]
pub struct Row {
    /// Failed sensors.
    pub m: usize,
    /// E_R(n,m) (f64, the certified sweep), `None` when some m-set is singular.
    pub er: Option<f64>,
    /// The certified absolute error bound of `er`.
    pub er_bound: f64,
    /// 3/√(n − m).
    pub bound: f64,
    /// The worst E_T and its failure set.
    pub worst: Option<(Vec<usize>, f64)>,
    /// The certified absolute error bound of the worst E_T.
    pub worst_bound: f64,
}

/// A given start before the search.
#[derive(Clone, Debug, PartialEq)]
pub struct Given {
    /// Its name.
    pub name: String,
    /// The objective there (f64, at the unit axes the search starts from).
    pub value: Option<f64>,
    /// The objective certified with its bound: at the decimals of those f64 axes, or
    /// (set by the caller, who knows the target) exactly at the array the user wrote;
    /// `None` where no route certified it.
    pub certified: Option<crate::numeric::certify::Bounded>,
    /// Where `certified` holds, in words.
    pub certified_at: GivenRoute,
}

/// Where the certified value of a given start holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GivenRoute {
    /// The decimals of the f64 unit axes the search starts from.
    StartDecimals,
    /// The decimals the file writes.
    FileDecimals,
    /// The exact axes (a paper system, or a file of exact entries), at the rational
    /// point of the circle near the angle for a family.
    Exact,
}

impl GivenRoute {
    /// For reports and JSON.
    pub fn as_str(self) -> &'static str {
        match self {
            GivenRoute::StartDecimals => "start_decimals",
            GivenRoute::FileDecimals => "file_decimals",
            GivenRoute::Exact => "exact",
        }
    }
}

/// The report of one search.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignReport {
    /// The objective.
    pub objective: Objective,
    /// n.
    pub n: usize,
    /// The options.
    pub options: SearchOptions,
    /// The search result (axes as found).
    pub result: SearchResult,
    /// The best axes in the canonical frame of [`super::frame::canonical`].
    pub axes: Vec<[f64; 3]>,
    /// Σ wₖ · (bound of term k): 3/√(n − m) for er(m), 1 for worst, Welch for parity.
    pub lower_bound: f64,
    /// The best array for m = 0 … (up to n − 3, within [`ROW_SET_LIMIT`] sets).
    pub rows: Vec<Row>,
    /// Its parity-column index (n ≥ 4).
    pub parity_index: Option<f64>,
    /// Its lower bound [`parity_bound`] (n ≥ 4).
    pub parity_bound: Option<f64>,
    /// The m whose E_R(n,m) was recomputed by SVD and agreed.
    pub cross_checked: Vec<usize>,
    /// The paper's arrays with n sensors.
    pub baselines: Vec<Baseline>,
    /// The caller's arrays, valued before the search.
    pub given: Vec<Given>,
    /// The printed figures certified at the written axes ([`super::certified`]).
    pub certified: super::certified::Certified,
}

impl DesignReport {
    /// value / lower bound (≥ 1).
    pub fn ratio(&self) -> f64 {
        self.result.value / self.lower_bound
    }
    /// The best paper array (lowest value), if any.
    pub fn best_baseline(&self) -> Option<&Baseline> {
        self.baselines
            .iter()
            .filter(|b| b.best_value().is_some())
            .min_by(|a, b| {
                a.best_value()
                    .partial_cmp(&b.best_value())
                    .unwrap_or(std::cmp::Ordering::Equal)
            })
    }
}

/// The lower bound of an objective for the n = `table.n()` axes of `table`.
pub fn lower_bound(objective: &Objective, table: &FailureTable) -> f64 {
    let n = table.n();
    objective
        .terms
        .iter()
        .map(|(w, t)| {
            w * match t {
                Term::Er(m) => 3.0 / ((n - m) as f64).sqrt(),
                Term::Parts(m) => {
                    let (count, sum) = table.part_sets(*m).map_or((1, f64::NAN), |sets| {
                        sets.fold((0, 0.0), |(c, s), f| {
                            (c + 1, s + 9.0 / (n - f.len()) as f64)
                        })
                    });
                    (sum / count as f64).sqrt()
                }
                Term::Worst(_) => 1.0,
                Term::Parity => parity_bound(n),
            }
        })
        .sum()
}

/// Runs the search and builds the report; `progress(done, total)` after each start.
pub fn run(req: &Request, progress: &mut dyn FnMut(usize, usize)) -> Result<DesignReport> {
    run_with_parts(req, &[], progress)
}

/// [`run`] for sensors that fail in `parts` (the sensors of each; empty: each alone),
/// which the `parts(m)` terms follow. With a part of several sensors the paper's
/// arrays are not compared (their sensors form no such parts).
pub fn run_with_parts(
    req: &Request,
    parts: &[Vec<usize>],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<DesignReport> {
    let n = req.n;
    let obj = &req.objective;
    let table = obj.table(n, parts).map_err(Error::Usage)?;
    let grouped = obj.max_part_failures().is_some() && parts.iter().any(|p| p.len() > 1);
    let given: Vec<Vec<[f64; 3]>> = req.given.iter().map(|(_, a)| a.clone()).collect();
    if let Some((name, a)) = req.given.iter().find(|(_, a)| a.len() != n) {
        return Err(Error::Usage(format!(
            "start '{name}' has {} axes, the search {n}",
            a.len()
        )));
    }
    let result = search(obj, &table, &given, &req.options, progress).map_err(Error::Usage)?;
    let axes = canonical(&result.axes);
    let written = super::certified::decimals(&super::certified::written_axes(&axes))
        .ok_or_else(|| Error::Inconsistency("a found axis is not finite".into()))?;
    let rows = rows(&written)?;
    let cross_checked = cross_check(obj, &table, &result.axes, &rows)?;
    let bound = lower_bound(obj, &table);
    let certified = super::certified::certify(obj, &table, &written, bound);
    check_not_below_bound("the best value", obj, result.value, &certified)?;
    let parity = (n >= 4)
        .then(|| parity_index(&result.axes, f64::INFINITY, None))
        .flatten();
    if let Some(p) = parity {
        let svd = crate::numeric::parity_basis(&result.axes, crate::numeric::DEFAULT_RANK_RTOL)
            .and_then(|b| crate::numeric::column_separation(&b.v))
            .map_err(|e| Error::Inconsistency(e.to_string()))?;
        if (svd.max_abs_cos - p).abs() > 1e-9 {
            return Err(Error::Inconsistency(format!(
                "parity-column index of the best array: {p} from P = I − H G⁻¹ Hᵀ, {} from \
                 the SVD parity basis",
                svd.max_abs_cos
            )));
        }
    }
    Ok(DesignReport {
        certified,
        objective: obj.clone(),
        n,
        options: req.options,
        axes,
        lower_bound: bound,
        parity_index: parity,
        cross_checked,
        parity_bound: (n >= 4).then(|| parity_bound(n)),
        baselines: if grouped {
            Vec::new()
        } else {
            baselines(obj, &table)?
        },
        given: req
            .given
            .iter()
            .map(|(name, a)| Given {
                name: name.clone(),
                value: obj.evaluate(&table, a),
                certified: super::certified::decimals(a)
                    .and_then(|d| super::certified::value_at(obj, &table, &d)),
                certified_at: GivenRoute::StartDecimals,
            })
            .collect(),
        rows,
        result,
    })
}

/// Tolerance of the search's f64 value against the lower bound where the value is not
/// certified: the float routes' tolerance elsewhere in the report ([`cross_check`]).
const UNCERTIFIED_REL_TOL: f64 = 1e-9;

/// Decides that a found value is not below the objective's lower bound, as no array's
/// can be: by the certified value (v, e) at the written decimals where there is one
/// (v + e < lb − e_lb is a defect, whatever the search's f64 value), else by the
/// search's f64 value within [`UNCERTIFIED_REL_TOL`]. On n = 4 the parity index is 1
/// for every array, and the search's f64 value of a near-degenerate start can round
/// 10⁻¹¹ below it: the certified route decides that case exactly.
pub(super) fn check_not_below_bound(
    what: &str,
    obj: &Objective,
    search_value: f64,
    c: &super::certified::Certified,
) -> Result<()> {
    let (lb, e_lb) = c.lower_bound;
    let below = match c.value {
        Some((v, e)) => v + e < lb - e_lb,
        None => search_value < lb * (1.0 - UNCERTIFIED_REL_TOL),
    };
    if below {
        let shown = c.value.map_or(search_value, |x| x.0);
        return Err(Error::Inconsistency(format!(
            "{what} {shown} of {obj} is below its lower bound {lb}"
        )));
    }
    Ok(())
}

/// E_R and the worst E_T for every m with at most [`ROW_SET_LIMIT`] sets, certified at
/// the decimal axes `written` (those `--write` writes, in the canonical frame): the
/// certified sweep ([`crate::numeric::sweep`], the rank rule of `sym3::spans`) on their
/// f64 values with their exact rows (exact rationals where the f64 bound is too wide),
/// as [`super::certified::value_at`] values the objective, and against the SVD of each
/// H_F: the same singular sets, and E_R within the certified bound or 1e-9 relative
/// (the SVD's own rounding).
fn rows(written: &[[num_rational::BigRational; 3]]) -> Result<Vec<Row>> {
    let n = written.len();
    let opts = LstsqOptions::default();
    let axes: Vec<[f64; 3]> = written
        .iter()
        .map(|a| {
            a.clone()
                .map(|q| crate::numeric::certify::rational_f64(&q).0)
        })
        .collect();
    let axes = &axes;
    let exact = crate::numeric::certify::ExactRows::new(
        written,
        &vec![num_rational::BigRational::from_integer(1.into()); n],
    );
    let unit = crate::algebra::sym3::unit_rows(axes);
    let sigma = vec![1.0; n];
    let input = crate::numeric::sweep::SweepInput {
        unit: &unit,
        sigma: &sigma,
        exact: exact.as_ref(),
    };
    (0..=n - 3)
        .take_while(|&m| binomial(n, m) <= ROW_SET_LIMIT)
        .map(|m| {
            let f = failures(axes, m, &opts).map_err(|e| Error::Inconsistency(e.to_string()))?;
            let sw = crate::numeric::sweep::sweep(&input, m, &Default::default());
            let er = sw.er();
            let singular_svd = f.singular.len() as u64;
            let agree = match (er, f.e_r) {
                (Some((a, e)), Some(b)) => (a - b).abs() <= e.max(1e-9 * b.abs().max(1.0)),
                (None, _) => sw.singular_count == singular_svd,
                _ => false,
            };
            if !agree || sw.singular_count != singular_svd {
                return Err(Error::Inconsistency(format!(
                    "E_R({n},{m}) of the best array: {er:?} ({} singular) by the sweep, {:?} ({singular_svd} singular) by SVD",
                    sw.singular_count, f.e_r
                )));
            }
            let worst = sw.worst_et();
            Ok(Row {
                m,
                er: er.map(|x| x.0),
                er_bound: er.map_or(0.0, |x| x.1),
                bound: 3.0 / ((n - m) as f64).sqrt(),
                worst: sw.worst.as_ref().zip(worst).map(|((s, _), w)| (s.clone(), w.0)),
                worst_bound: worst.map_or(0.0, |x| x.1),
            })
        })
        .collect()
}

/// Every er(m) the objective uses, by its Gram route, against the SVD route.
fn cross_check(
    obj: &Objective,
    table: &FailureTable,
    axes: &[[f64; 3]],
    rows: &[Row],
) -> Result<Vec<usize>> {
    let n = axes.len();
    let mut ms: Vec<usize> = obj
        .terms
        .iter()
        .flat_map(|(_, t)| match t {
            Term::Er(m) => vec![*m],
            Term::Worst(k) => (0..=k.unwrap_or(n - 3)).collect(),
            Term::Parity | Term::Parts(_) => vec![],
        })
        .collect();
    ms.sort_unstable();
    ms.dedup();
    let mut checked = Vec::new();
    for m in ms {
        let Some(row) = rows.get(m) else { continue };
        checked.push(m);
        let gram = super::objective::er(table, axes, m, None);
        match (gram, row.er) {
            (Some(a), Some(b)) if (a - b).abs() <= 1e-9 * b.abs().max(1.0) => {}
            (a, b) => {
                return Err(Error::Inconsistency(format!(
                    "E_R({n},{m}) of the best array: {a:?} by the Gram matrices, {b:?} by SVD"
                )))
            }
        }
    }
    Ok(checked)
}
