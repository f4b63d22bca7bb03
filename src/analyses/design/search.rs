//! The seeded multi-start search over the sphere: n axes, each a point of S², chosen to
//! minimise an [`Objective`].
//!
//! Parametrisation: x ∈ ℝ³ⁿ, aⱼ = xⱼ/‖xⱼ‖ (every objective is invariant under the scale
//! and the sign of each axis), with ∂f/∂xⱼ = (I − aⱼaⱼᵀ) ∂f/∂aⱼ / ‖xⱼ‖; the
//! search minimises ln f, whose gradient is ∇f / f. Each start is a
//! set of n uniform random unit vectors (rejection from the cube, a seeded PCG stream
//! per start) or an array given by the caller; each is minimised by argmin's L-BFGS with
//! a Moré–Thuente line search. An objective with a maximum is minimised in stages
//! p = 10, 10², …, 10⁵ of its log-sum-exp smoothing, each warm-started from the best
//! point the last evaluated. A start ends at whichever of its start and its stage ends
//! has the lowest exact (unsmoothed) value, so a search is never worse than its starts.
//!
//! The same search runs over any [`Space`] whose points give the n axes: [`Sphere`] is
//! the one above; [`super::rigid`] moves rigid triads by one rotation each.

use super::failure_table::FailureTable;
use super::objective::Objective;
pub use super::search_work::evaluation_cap;
use argmin::core::{CostFunction, Executor, Gradient};
use argmin::solver::linesearch::MoreThuenteLineSearch;
use argmin::solver::quasinewton::LBFGS;
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use std::cell::{Cell, RefCell};

/// Most random starts a search takes.
pub const MAX_STARTS: usize = 1_000_000;

/// Options of [`search`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SearchOptions {
    /// Random starts (besides the given ones).
    pub starts: usize,
    /// Seed of the starts.
    pub seed: u64,
    /// L-BFGS iterations per start and smoothing stage.
    pub max_iters: u64,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            starts: 32,
            seed: 1,
            max_iters: 300,
        }
    }
}

/// How one start ended.
#[derive(Clone, Debug, PartialEq)]
pub struct StartResult {
    /// `given` for an array of the caller, else `random`.
    pub kind: StartKind,
    /// The exact objective at the end, `None` when it stayed singular.
    pub value: Option<f64>,
}

/// Where a start came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StartKind {
    /// An array given by the caller.
    Given,
    /// Random unit vectors.
    Random,
}

/// What the search found.
#[derive(Clone, Debug, PartialEq)]
pub struct SearchResult {
    /// The best unit axes found.
    pub axes: Vec<[f64; 3]>,
    /// Their exact objective value.
    pub value: f64,
    /// The point of the search space they are at (for [`Sphere`], the axes flat).
    pub point: Vec<f64>,
    /// The index of the start that found them (given starts first).
    pub start: usize,
    /// Every start, in order.
    pub starts: Vec<StartResult>,
    /// Objective evaluations (with gradient) in all.
    pub evaluations: u64,
    /// Smoothing stages (over all starts) stopped at their evaluation cap
    /// ([`evaluation_cap`]) before their iteration limit.
    pub capped_stages: u64,
}

impl SearchResult {
    /// How many starts ended within a relative 10⁻⁶ of the best value.
    pub fn hits(&self) -> usize {
        self.starts
            .iter()
            .filter(|s| {
                s.value
                    .is_some_and(|v| v - self.value <= 1e-6 * self.value.abs())
            })
            .count()
    }
}

/// n uniform random unit vectors from `rng`: rejection from the cube [−1, 1]³, so only
/// +, ×, √ are used and a seed gives the same vectors on every IEEE machine.
pub fn random_axes(rng: &mut Pcg64Mcg, n: usize) -> Vec<[f64; 3]> {
    (0..n)
        .map(|_| loop {
            let v: [f64; 3] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
            let r2 = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
            if r2 > 1e-6 && r2 <= 1.0 {
                let r = r2.sqrt();
                break [v[0] / r, v[1] / r, v[2] / r];
            }
        })
        .collect()
}

/// Unit vectors of x (3 entries an axis), or `None` if one is zero or not finite.
pub fn unit_of(x: &[f64]) -> Option<Vec<[f64; 3]>> {
    x.chunks_exact(3)
        .map(|c| crate::algebra::sym3::unit(&[c[0], c[1], c[2]], 0.0))
        .collect()
}

/// A search space: points x ∈ ℝ^d that give n unit axes a(x), the gradient pulled back
/// by the chain rule ∂f/∂x = (∂a/∂x)ᵀ ∂f/∂a, and seeded random points.
pub trait Space {
    /// The unit axes at x, `None` where x gives none (a zero axis, a non-finite entry).
    fn axes(&self, x: &[f64]) -> Option<Vec<[f64; 3]>>;
    /// ∂(ln f)/∂x = (∂f/∂x)/f at x from the unit axes `unit` of x, ∂f/∂a there and f.
    fn pull_back(&self, x: &[f64], unit: &[[f64; 3]], grad_axes: &[[f64; 3]], f: f64) -> Vec<f64>;
    /// A random point (the random starts).
    fn random(&self, rng: &mut Pcg64Mcg) -> Vec<f64>;
    /// The representative of x kept between stages (x scaled to unit length pieces).
    fn normalise(&self, x: &[f64]) -> Option<Vec<f64>>;
    /// The axes of a start point (by default [`Space::axes`]).
    fn start_axes(&self, x: &[f64]) -> Option<Vec<[f64; 3]>> {
        self.axes(x)
    }
}

/// n free axes: x ∈ ℝ³ⁿ, aⱼ = xⱼ/‖xⱼ‖, ∂f/∂xⱼ = (I − aⱼaⱼᵀ) ∂f/∂aⱼ / ‖xⱼ‖.
pub struct Sphere {
    /// n.
    pub n: usize,
}

impl Space for Sphere {
    fn axes(&self, x: &[f64]) -> Option<Vec<[f64; 3]>> {
        unit_of(x)
    }
    fn pull_back(&self, x: &[f64], unit: &[[f64; 3]], grad_axes: &[[f64; 3]], f: f64) -> Vec<f64> {
        let mut g = vec![0.0; x.len()];
        for (j, (a, ga)) in unit.iter().zip(grad_axes).enumerate() {
            let xj = &x[3 * j..3 * j + 3];
            let r = (xj[0] * xj[0] + xj[1] * xj[1] + xj[2] * xj[2]).sqrt();
            let d = a[0] * ga[0] + a[1] * ga[1] + a[2] * ga[2];
            for c in 0..3 {
                g[3 * j + c] = (ga[c] - d * a[c]) / (r * f);
            }
        }
        g
    }
    fn random(&self, rng: &mut Pcg64Mcg) -> Vec<f64> {
        random_axes(rng, self.n).into_iter().flatten().collect()
    }
    fn normalise(&self, x: &[f64]) -> Option<Vec<f64>> {
        unit_of(x).map(|u| u.into_iter().flatten().collect())
    }
    /// A start is unit axes already (given or [`random_axes`]): taken as it is.
    fn start_axes(&self, x: &[f64]) -> Option<Vec<[f64; 3]>> {
        Some(x.chunks_exact(3).map(|c| [c[0], c[1], c[2]]).collect())
    }
}

/// ln f returned at a singular trial point (f = e¹⁰⁰⁰: above any value the objectives
/// reach at a rank-3 point in f64).
const SINGULAR_WALL: f64 = 1e3;

/// (x, f, ∇f) of one evaluation.
type Evaluation = (Vec<f64>, f64, Vec<f64>);

/// The objective at one smoothing as an argmin problem, remembering the best point it
/// evaluated (line-search trials included) and its last evaluation; past `cap`
/// evaluations it refuses to evaluate, which ends the stage (its best point kept, as at
/// an iteration limit).
struct Problem<'a> {
    space: &'a dyn Space,
    objective: &'a Objective,
    table: &'a FailureTable,
    p: f64,
    last: RefCell<Option<Evaluation>>,
    best: RefCell<Option<(f64, Vec<f64>)>>,
    evaluations: Cell<u64>,
    cap: u64,
    capped: Cell<bool>,
}

impl Problem<'_> {
    fn eval(&self, x: &[f64]) -> Result<(f64, Vec<f64>), argmin::core::Error> {
        if let Some((lx, f, g)) = self.last.borrow().as_ref() {
            if lx.as_slice() == x {
                return Ok((*f, g.clone()));
            }
        }
        if self.evaluations.get() >= self.cap {
            self.capped.set(true);
            return Err(argmin::core::Error::msg("evaluation cap"));
        }
        self.evaluations.set(self.evaluations.get() + 1);
        let unit = self
            .space
            .axes(x)
            .ok_or_else(|| argmin::core::Error::msg("zero axis"))?;
        let mut ga = vec![[0.0; 3]; unit.len()];
        let Some(f) = self
            .objective
            .value_grad(self.table, &unit, self.p, Some(&mut ga))
        else {
            // A trial point on a singular set: a wall (ln f = SINGULAR_WALL, flat), so
            // the line search steps back instead of ending the stage.
            return Ok((SINGULAR_WALL, vec![0.0; x.len()]));
        };
        // The search minimises ln f (same minimisers; a barrier near a singular set
        // grows like ln instead of like 1/det, which keeps L-BFGS steps sane).
        if !(f.is_finite() && f > 0.0) {
            return Err(argmin::core::Error::msg("not finite"));
        }
        let g = self.space.pull_back(x, &unit, &ga, f);
        let f = f.ln();
        if !(f.is_finite() && g.iter().all(|v| v.is_finite())) {
            return Err(argmin::core::Error::msg("not finite"));
        }
        let better = self.best.borrow().as_ref().is_none_or(|(b, _)| f < *b);
        if better {
            *self.best.borrow_mut() = Some((f, x.to_vec()));
        }
        *self.last.borrow_mut() = Some((x.to_vec(), f, g.clone()));
        Ok((f, g))
    }
}

impl CostFunction for &Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Vec<f64>) -> Result<f64, argmin::core::Error> {
        self.eval(x).map(|(f, _)| f)
    }
}

impl Gradient for &Problem<'_> {
    type Param = Vec<f64>;
    type Gradient = Vec<f64>;
    fn gradient(&self, x: &Vec<f64>) -> Result<Vec<f64>, argmin::core::Error> {
        self.eval(x).map(|(_, g)| g)
    }
}

/// What one smoothing stage minimises: f at smoothing p over `space`.
struct StageContext<'a> {
    space: &'a dyn Space,
    objective: &'a Objective,
    table: &'a FailureTable,
    p: f64,
}

/// How one smoothing stage ended.
#[derive(Debug)]
struct StageEnd {
    /// Evaluations made (at most the cap).
    evaluations: u64,
    /// Whether it stopped at its evaluation cap.
    capped: bool,
    /// The lowest ln f it evaluated and where.
    best: Option<(f64, Vec<f64>)>,
}

/// One smoothing stage from x: L-BFGS of at most `max_iters` iterations and `cap`
/// evaluations; `None` if the solver cannot be built.
fn stage(c: &StageContext, x: &[f64], max_iters: u64, cap: u64) -> Option<StageEnd> {
    let problem = Problem {
        space: c.space,
        objective: c.objective,
        table: c.table,
        p: c.p,
        last: RefCell::new(None),
        best: RefCell::new(None),
        evaluations: Cell::new(0),
        cap,
        capped: Cell::new(false),
    };
    // The best point is tracked by the problem itself, so a run that stops on a
    // singular or non-finite trial point, or at the cap, still yields its best point.
    let solver = LBFGS::new(MoreThuenteLineSearch::new(), 8)
        .with_tolerance_grad(1e-12)
        .and_then(|s| s.with_tolerance_cost(1e-15))
        .ok()?;
    let _ = Executor::new(&problem, solver)
        .configure(|s| s.param(x.to_vec()).max_iters(max_iters))
        .run();
    Some(StageEnd {
        evaluations: problem.evaluations.get(),
        capped: problem.capped.get(),
        best: problem.best.into_inner(),
    })
}

/// The best start so far: value, point, axes, start index.
type Best = (f64, Vec<f64>, Vec<[f64; 3]>, usize);

/// One start's end: the point, its axes, its exact value, the evaluations, the stages
/// stopped at their evaluation cap.
type Descent = (Vec<f64>, Vec<[f64; 3]>, Option<f64>, u64, u64);

/// Minimises from one start; returns the point with the lowest exact value among the
/// start and the end of every smoothing stage (so never worse than the start). Each
/// stage makes at most [`evaluation_cap`]`(max_iters)` evaluations.
fn descend(
    space: &dyn Space,
    objective: &Objective,
    table: &FailureTable,
    start: &[f64],
    max_iters: u64,
) -> Descent {
    let stages: &[f64] = if objective.is_minimax() {
        &super::search_work::SMOOTHING_STAGES
    } else {
        &[f64::INFINITY]
    };
    let start_axes = space.start_axes(start).unwrap_or_default();
    let start_value = (!start_axes.is_empty())
        .then(|| objective.evaluate(table, &start_axes))
        .flatten();
    let mut kept = (start.to_vec(), start_axes, start_value);
    let mut x: Vec<f64> = start.to_vec();
    let mut evaluations = 0;
    let mut capped = 0;
    for &p in stages {
        let c = StageContext {
            space,
            objective,
            table,
            p,
        };
        let Some(end) = stage(&c, &x, max_iters, evaluation_cap(max_iters)) else {
            break;
        };
        evaluations += end.evaluations;
        capped += u64::from(end.capped);
        if let Some((_, bx)) = end.best {
            x = bx;
        }
        let Some(u) = space.axes(&x) else { break };
        let Some(nx) = space.normalise(&x) else { break };
        let v = objective.evaluate(table, &u);
        if v.is_some_and(|v| kept.2.is_none_or(|k| v < k)) {
            kept = (nx.clone(), u, v);
        }
        x = nx;
    }
    (kept.0, kept.1, kept.2, evaluations, capped)
}

/// The multi-start search for n = `table.n()` axes (the objective checked against n and
/// `table` built for it): first the `given` arrays (each of n unit axes), then
/// `opts.starts` random ones; `progress(done, total)` is called after each start.
pub fn search(
    objective: &Objective,
    table: &FailureTable,
    given: &[Vec<[f64; 3]>],
    opts: &SearchOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<SearchResult, String> {
    let given: Vec<Vec<f64>> = given
        .iter()
        .map(|a| a.iter().flatten().copied().collect())
        .collect();
    search_in(
        &Sphere { n: table.n() },
        objective,
        table,
        &given,
        opts,
        progress,
    )
}

/// The multi-start search over `space`: first the `given` points, then `opts.starts`
/// random ones (a seeded PCG stream per start); `progress(done, total)` after each.
pub fn search_in(
    space: &dyn Space,
    objective: &Objective,
    table: &FailureTable,
    given: &[Vec<f64>],
    opts: &SearchOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<SearchResult, String> {
    if opts.starts > MAX_STARTS {
        return Err(format!(
            "{} random starts: at most {MAX_STARTS}",
            opts.starts
        ));
    }
    let total = given.len() + opts.starts;
    if total == 0 {
        return Err("no start: give at least one start".into());
    }
    super::search_work::check(objective, table, total, opts.max_iters)?;
    // (value, point, axes, start index) of the best start so far.
    let mut best: Option<Best> = None;
    let mut starts = Vec::new();
    let mut evaluations = 0;
    let mut capped_stages = 0;
    for k in 0..total {
        let (kind, start) = if k < given.len() {
            (StartKind::Given, given[k].clone())
        } else {
            let r = (k - given.len()) as u64;
            let mut rng =
                Pcg64Mcg::seed_from_u64(opts.seed ^ r.wrapping_mul(0x9E37_79B9_7F4A_7C15));
            (StartKind::Random, space.random(&mut rng))
        };
        let (point, axes, value, e, c) = descend(space, objective, table, &start, opts.max_iters);
        evaluations += e;
        capped_stages += c;
        if let Some(v) = value {
            if best.as_ref().is_none_or(|(b, _, _, _)| v < *b) {
                best = Some((v, point, axes, k));
            }
        }
        starts.push(StartResult { kind, value });
        progress(k + 1, total);
    }
    let (value, point, axes, start) =
        best.ok_or_else(|| "every start stayed singular".to_string())?;
    Ok(SearchResult {
        axes,
        point,
        value,
        start,
        starts,
        evaluations,
        capped_stages,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stage stops at its evaluation cap, whatever its iteration limit, keeping the
    /// best point it evaluated; with the cap of its iterations it never passes it.
    #[test]
    fn a_stage_stops_at_its_evaluation_cap() {
        let objective = Objective::parse("worst(2)").unwrap();
        let table = objective.table(8, &[]).unwrap();
        let space = Sphere { n: 8 };
        let mut rng = Pcg64Mcg::seed_from_u64(7);
        let x = space.random(&mut rng);
        let c = StageContext {
            space: &space,
            objective: &objective,
            table: &table,
            p: 1e3,
        };
        let free = stage(&c, &x, 300, u64::MAX).unwrap();
        assert!(!free.capped);
        assert!(free.evaluations > 10, "{free:?}");
        let start = objective
            .value_grad(&table, &unit_of(&x).unwrap(), c.p, None)
            .unwrap()
            .ln();
        for cap in [1, 2, 5, 10] {
            let end = stage(&c, &x, 300, cap).unwrap();
            assert!(end.capped, "cap {cap}: {end:?}");
            assert_eq!(end.evaluations, cap);
            let (best, _) = end.best.unwrap();
            assert!(best <= start, "cap {cap}: {best} > {start}");
        }
        for iters in [0, 1, 2, 5, 20] {
            let end = stage(&c, &x, iters, evaluation_cap(iters)).unwrap();
            assert!(end.evaluations <= evaluation_cap(iters), "{iters}: {end:?}");
        }
        assert_eq!(evaluation_cap(300), 451);
    }
}
