//! The accuracy of one array for every number of failures m = 0 … n−3:
//! E_R(n,m)² as a reduced rational function of u, its global minimisers,
//! the angles at which a failure set loses rank, and the float cross-check.

use super::accuracy::gram_parts;
use super::exact_sweep::ExactSweep;
use super::minimize::{alpha_deg, minimize_unit_metered, Minimum};
use super::parity_float;
use crate::algebra::budget::{family_rows_size, family_set_gram_size, surd_size, WorkMeter};
use crate::algebra::entry_work::{quotient_sum_ops, Shape};
use crate::algebra::f64_interval::F64Interval;
use crate::algebra::interval::Interval;
use crate::algebra::rational::{ratfunc_at_rational, rational_to_f64};
use crate::algebra::tower_eval::{poly_at_rational, poly_enclosure_at_rational};
use crate::algebra::tower_int::IntElem;
use crate::algebra::tower_mod::TowerModP;
use crate::algebra::{
    alpha_zeros::quadrant_zeros, Alpha, AlphaPoly, Field, Poly, RatFunc, RealAlg, Ring, Surd,
    ToF64, Q,
};
use crate::array::failure_sets::{binomial, combinations, survivors};
use crate::array::SensorArray;
use crate::error::{Error, Result};
use crate::numeric;
use num_rational::BigRational;
use num_traits::Signed;
use std::cmp::Ordering;

/// An angle in (0°, 90°) where some failure sets lose rank.
#[derive(Clone, Debug)]
pub struct SingularAngle {
    /// u = sin²α, exactly.
    pub u: RealAlg,
    /// α in degrees.
    pub alpha_deg: f64,
    /// The failure sets (indices of failed sensors) that lose rank there.
    pub sets: Vec<Vec<usize>>,
}

/// The float cross-check of E_R(n,m) against faer's SVD route.
#[derive(Clone, Debug)]
pub struct FloatCheck {
    /// How many angles were compared.
    pub points: usize,
    /// The largest relative difference seen (where the closed form was enclosed in f64
    /// intervals rather than evaluated exactly, an upper bound of it: |mid − e| + radius).
    pub max_rel_diff: f64,
    /// The largest tolerance it had to meet (the κ-scaled bound of the SVD route and of
    /// the rows, at least [`FLOAT_TOLERANCE`]).
    pub tolerance: f64,
    /// Why some comparison was not made (values outside the f64 range).
    pub skipped: Option<String>,
}

/// The accuracy for one m.
#[derive(Clone, Debug)]
pub struct ByFailures {
    /// The number of failed sensors.
    pub m: usize,
    /// C(n, m).
    pub sets: u128,
    /// E_R(n,m)² with rational coefficients, or `None` when some failure set
    /// never spans three axes or when its coefficients are not rational
    /// (then [`Self::er2_tower`] holds it).
    pub er2: Option<RatFunc<Q>>,
    /// E_R(n,m)² when some coefficient lies in the tower beyond Q, or when it
    /// depends on the signs of s and c (every set spanning).
    pub er2_tower: Option<TowerEr2>,
    /// Failure sets that lose rank at every α.
    pub never_spanning: Vec<Vec<usize>>,
    /// Minimisers over α ∈ (0°, 90°) (for a parametric array).
    pub minimum: Option<Minimum>,
    /// Why [`Self::minimum`] was not sought for an E_R² with tower coefficients (past
    /// the work budget of exact analysis).
    pub minimum_skipped: Option<String>,
    /// min E_R = √(min E_R²), or the constant E_R.
    pub min_er: Option<RealAlg>,
    /// When min E_R is not exact (its minimiser past the work budget of exact values):
    /// a rigorous enclosure of it, with the f64 E_R at the minimiser beside it
    /// ([`MinimumEnclosure`]).
    pub min_er_enclosure: Option<MinimumEnclosure>,
    /// Angles where some failure set of this size loses rank.
    pub singular: Vec<SingularAngle>,
    /// The float cross-check.
    pub float: Option<FloatCheck>,
    /// Why the closed form of E_R(n,m)² was not formed (past the work budget of exact
    /// analysis, [`Er2Skipped`]): then every exact field above is empty and the float
    /// figures stand alone.
    pub er2_skipped: Option<Er2Skipped>,
}

/// Why the closed form of one E_R(n,m)² was not formed.
///
/// The sum E_R(n,m)² = (1/C(n,m)) Σ_S tr adj G_S / det G_S is charged to the work meter
/// before it is formed ([`WorkMeter::charge`], [`WorkMeter::charge_alpha`],
/// [`WorkMeter::check_alpha_sum`]); a charge past the budget skips that m, and its
/// charges are given back, so the other m are metered on what was really done. Every
/// larger m' with C(n,m') ≥ C(n,m) is then skipped without any work (`after` = m): its
/// sum has at least as many terms over the same tower, decided from the count alone
/// (a rule, not a proof that its sum is as large); the larger m' with fewer sets are
/// tried under the meter.
#[derive(Clone, Debug)]
pub struct Er2Skipped {
    /// The refusal of the meter (the skipped m's own), or the rule that skipped it.
    pub why: String,
    /// The m whose refusal this m followed, by the rule above; `None` for its own.
    pub after: Option<usize>,
}

impl ByFailures {
    /// The row of an m whose closed form is not formed.
    fn skipped(m: usize, sets: u128, why: Er2Skipped) -> ByFailures {
        ByFailures {
            m,
            sets,
            er2: None,
            er2_tower: None,
            never_spanning: Vec::new(),
            minimum: None,
            minimum_skipped: None,
            min_er: None,
            min_er_enclosure: None,
            singular: Vec::new(),
            float: None,
            er2_skipped: Some(why),
        }
    }
}

/// What kind of [`TowerForm`] an E_R² is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TowerKind {
    /// A number of the tower (a fixed array).
    Value,
    /// A function of u with tower coefficients.
    Even,
    /// An α-field element (depends on the signs of s and c).
    Alpha,
}

/// A [`TowerForm`] as the report keeps it (tower elements share their tower
/// by reference counting, and reports cross threads): its kind, its text in
/// the expression syntax and, for a value, its f64 rounding.
#[derive(Clone, Debug)]
pub struct TowerEr2 {
    /// The kind.
    pub kind: TowerKind,
    /// The closed form ([`TowerForm::fmt_u`]).
    pub text: String,
    /// The value rounded to f64 (a fixed array), `None` for a function of α.
    pub value_f64: Option<f64>,
}

/// E_R(n,m)² whose coefficients are not all rational.
#[derive(Clone, Debug)]
pub enum TowerForm {
    /// A fixed array: a number of the tower.
    Value(Surd),
    /// A function of u with coefficients in the tower.
    Even(RatFunc<Surd>),
    /// An element a₀ + a₁s + a₂c + a₃sc of the α-field: it depends on the
    /// signs of s = sin α and c = cos α, not on u alone.
    Alpha(Box<Alpha<Surd>>),
}

impl TowerForm {
    /// Classifies a mean E_R² of the α-field: rational coefficients give
    /// `Ok`, anything else the tower form.
    pub fn classify(x: Alpha<Surd>) -> std::result::Result<RatFunc<Q>, TowerForm> {
        match x.to_even() {
            None => Err(TowerForm::Alpha(Box::new(x))),
            Some(f) => match crate::algebra::expr::ratfunc_to_q(&f) {
                Ok(q) => Ok(q),
                Err(_) if f.numer().is_constant() && f.denom().is_constant() => {
                    let v = f.numer().coeff(0).div(&f.denom().coeff(0));
                    Err(TowerForm::Value(v.unwrap_or_else(|_| {
                        unreachable!("a reduced rational function has a nonzero denominator")
                    })))
                }
                Err(_) => Err(TowerForm::Even(f)),
            },
        }
    }

    /// What the report keeps.
    pub fn keep(&self) -> TowerEr2 {
        let (kind, value_f64) = match self {
            TowerForm::Value(v) => (TowerKind::Value, Some(v.to_f64())),
            TowerForm::Even(_) => (TowerKind::Even, None),
            TowerForm::Alpha(_) => (TowerKind::Alpha, None),
        };
        TowerEr2 {
            kind,
            text: self.fmt_u(),
            value_f64,
        }
    }

    /// The form printed in u (s, c where it depends on their signs).
    pub fn fmt_u(&self) -> String {
        match self {
            TowerForm::Value(v) => v.to_string(),
            TowerForm::Even(f) => f.fmt_var("u"),
            TowerForm::Alpha(a) => a.to_string(),
        }
    }

    /// A rigorous enclosure of the form at the rational point (s, c), u = s², without
    /// tower arithmetic: each numerator and denominator at u by
    /// [`poly_enclosure_at_rational`] (exact over Q, rounded once per coordinate), the
    /// quotients and a₀ + a₁s + a₂c + a₃sc in outward-rounded intervals. `None` for a number (exact: one rounding) or where a
    /// value lies outside the normal f64 range or a denominator's enclosure holds 0.
    pub fn enclose_at(&self, s: &Q, c: &Q) -> Option<F64Interval> {
        let u = (s.clone() * s).0;
        let at = |f: &RatFunc<Surd>| -> Option<F64Interval> {
            poly_enclosure_at_rational(f.numer(), &u)?
                .div(&poly_enclosure_at_rational(f.denom(), &u)?)
        };
        let (si, ci) = (F64Interval::enclose(s)?, F64Interval::enclose(c)?);
        let value = match self {
            TowerForm::Value(_) => return None,
            TowerForm::Even(f) => at(f)?,
            TowerForm::Alpha(a) => {
                let mut v = F64Interval::point(0.0);
                for (k, f) in a.parts().iter().enumerate() {
                    if f.is_zero() {
                        continue;
                    }
                    let mut p = at(f)?;
                    if k == 1 || k == 3 {
                        p = p.mul(&si);
                    }
                    if k == 2 || k == 3 {
                        p = p.mul(&ci);
                    }
                    v = v.add(&p);
                }
                v
            }
        };
        value.is_finite().then_some(value)
    }

    /// The exact value at a rational point (s, c) of the circle, for the
    /// float cross-check.
    pub fn eval_exact(&self, s: &Q, c: &Q) -> crate::algebra::Result<Surd> {
        // Each polynomial at the rational u with integers (tower_eval::poly_at_rational).
        let u = (s.clone() * s).0;
        let at = |f: &RatFunc<Surd>| -> crate::algebra::Result<Surd> {
            poly_at_rational(f.numer(), &u).div(&poly_at_rational(f.denom(), &u))
        };
        let (s, c) = (Surd::Rat(s.0.clone()), Surd::Rat(c.0.clone()));
        Ok(match self {
            TowerForm::Value(v) => v.clone(),
            TowerForm::Even(f) => at(f)?,
            TowerForm::Alpha(a) => {
                let p = a.parts();
                at(&p[0])? + &(at(&p[1])? * &s) + &(at(&p[2])? * &c) + &(at(&p[3])? * &s * &c)
            }
        })
    }
}

/// The accuracy report of an array.
#[derive(Clone, Debug)]
pub struct AccuracyReport {
    /// The array's name.
    pub system: String,
    /// Its sensors.
    pub sensors: Vec<String>,
    /// Whether it depends on α.
    pub parametric: bool,
    /// One entry per m = 0 … n−3.
    pub by_failures: Vec<ByFailures>,
}

impl AccuracyReport {
    /// How many m have no closed form ([`ByFailures::er2_skipped`]).
    pub fn er2_skipped_count(&self) -> usize {
        self.by_failures
            .iter()
            .filter(|b| b.er2_skipped.is_some())
            .count()
    }
}

/// Least relative tolerance of the float cross-check; where the float route's own bound
/// (κ-scaled: [`numeric::failures::svd_rel_error`] and, for a family's rows evaluated at
/// an angle, [`numeric::failures::row_error_rel_bound`]) is wider, that bound is the
/// tolerance.
pub const FLOAT_TOLERANCE: f64 = 1e-12;
/// Number of angles of the float cross-check.
pub const FLOAT_POINTS: usize = 60;

/// Per-sensor weights of a weighted least-squares analysis.
#[derive(Clone, Copy, Debug)]
pub struct Weights<'a> {
    /// wⱼ of G = Σ wⱼ hⱼhⱼᵀ (1/(σⱼ²|hⱼ|²) for rows hⱼ as written).
    pub gram: &'a [Surd],
    /// σⱼ for the float cross-check (which normalises the rows itself).
    pub sigma_f64: &'a [f64],
}

/// The accuracy of `arr` for m = 0 … n−3, with the float cross-check.
pub fn accuracy(arr: &SensorArray) -> Result<AccuracyReport> {
    report(arr, None, true)
}

/// [`accuracy`] without the float cross-check (`float` is `None`): the
/// exact part alone, for benchmarks and callers that check otherwise.
pub fn accuracy_exact(arr: &SensorArray) -> Result<AccuracyReport> {
    report(arr, None, false)
}

/// [`accuracy`] with G_S = Σ_{j∈S} wⱼ hⱼhⱼᵀ (rows of any length, weighted).
pub fn accuracy_weighted(arr: &SensorArray, w: Option<Weights>) -> Result<AccuracyReport> {
    report(arr, w, true)
}

fn report(arr: &SensorArray, w: Option<Weights>, with_float: bool) -> Result<AccuracyReport> {
    // One work budget for the whole report (docs/input.md).
    accuracy_metered(arr, w, with_float, &mut WorkMeter::default())
}

/// [`accuracy_weighted`] (with or without the float cross-check) charged to `meter`:
/// the documented budget is [`WorkMeter::default`]; measurements of inputs past it use
/// [`WorkMeter::unlimited`] and read [`WorkMeter::charged`].
pub fn accuracy_metered(
    arr: &SensorArray,
    w: Option<Weights>,
    with_float: bool,
    meter: &mut WorkMeter,
) -> Result<AccuracyReport> {
    let n = arr.n();
    let parametric = arr.is_parametric();
    let mut by_failures = Vec::new();
    // The outer products of the sweep, charged before they are formed.
    let fixed = ExactSweep::new_metered(arr, w.map(|w| w.gram), meter).map_err(|why| {
        let place = meter.place().map(|p| format!("{p}: ")).unwrap_or_default();
        Error::Input(format!(
            "{place}array '{}', its exact sweep: {why}; give one axis entry as a plain TOML \
             float (0.5, not \"1/2\") to analyse the array in f64, with certified bounds",
            arr.name
        ))
    })?;
    // The first m whose closed form was past the budget, and its number of sets.
    let mut refused: Option<(usize, u128)> = None;
    for m in 0..=n.saturating_sub(3) {
        let sets = binomial(n, m);
        if let Some((m0, sets0)) = refused.filter(|&(_, s0)| sets >= s0) {
            by_failures.push(ByFailures::skipped(
                m,
                sets,
                Er2Skipped {
                    why: format!(
                        "not attempted: its sum has {sets} failure sets, at least the {sets0} of \
                         m = {m0} over the same tower, whose closed form was past the budget"
                    ),
                    after: Some(m0),
                },
            ));
            continue;
        }
        // A skipped m gives its charges back (`before`): it did not form its sum.
        let before = meter.clone();
        let row = by_failures_of(arr, m, parametric, w, with_float, fixed.as_ref(), meter)?;
        if row.er2_skipped.is_some() {
            *meter = before;
            refused.get_or_insert((m, sets));
        }
        by_failures.push(row);
    }
    Ok(AccuracyReport {
        system: arr.name.clone(),
        sensors: arr.sensors.clone(),
        parametric,
        by_failures,
    })
}

/// det G and adj G of G = Σ_{j∈keep} wⱼ hⱼhⱼᵀ (wⱼ = 1 without weights).
pub fn weighted_gram_parts(
    arr: &SensorArray,
    keep: &[usize],
    w: Option<Weights>,
) -> (AlphaPoly<Surd>, crate::algebra::Matrix<AlphaPoly<Surd>>) {
    let Some(w) = w else {
        return gram_parts(&arr.h, keep);
    };
    let hs = arr.h.select_rows(keep);
    let mut wh = hs.clone();
    for (i, &j) in keep.iter().enumerate() {
        let k = AlphaPoly::new(
            Poly::constant(w.gram[j].clone()),
            Poly::zero(),
            Poly::zero(),
            Poly::zero(),
        );
        for c in 0..3 {
            let x = wh.get(i, c).clone() * &k;
            wh.set(i, c, x);
        }
    }
    let g = hs.transpose() * &wh;
    (g.det(), g.adjugate())
}

/// Σ trⱼ/detⱼ accumulated over common denominators: the numerators of equal
/// determinants are added first (a symmetric array has few distinct ones),
/// and each distinct determinant is inverted once, so the fractions of the
/// sum, whose exact size is what costs, are formed once per denominator.
///
/// The sweep's integer images are the keys (det Ĝ = D³ det G, tr adj Ĝ = D² tr adj G,
/// [`ExactSweep`]): equal determinants are equal integer vectors, found by hashing,
/// and the numerators of a group are added without a gcd.
pub(crate) struct SumsByDenominator<'a> {
    sweep: &'a ExactSweep,
    /// det Ĝ → (det G, Σ tr adj Ĝ).
    groups: std::collections::HashMap<IntElem, (Surd, IntElem)>,
}

impl<'a> SumsByDenominator<'a> {
    pub(crate) fn new(sweep: &'a ExactSweep) -> Self {
        SumsByDenominator {
            sweep,
            groups: Default::default(),
        }
    }

    /// Adds tr/det, charging `meter` with each new determinant (det G, the tower
    /// number); an error text when it passes the work budget.
    pub(crate) fn add(
        &mut self,
        det: IntElem,
        tr: IntElem,
        meter: &mut WorkMeter,
    ) -> std::result::Result<(), String> {
        let b = self.sweep.basis();
        match self.groups.get_mut(&det) {
            Some((_, t)) => *t = b.add(t, &tr),
            None => {
                let d = self.sweep.det_surd(&det);
                meter.charge(&d)?;
                self.groups.insert(det, (d, tr));
            }
        }
        Ok(())
    }

    /// Σ tr/det over the distinct determinants, charged to `meter` first
    /// ([`WorkMeter::check_quotient_sum`] of [`quotient_sum_ops`]: the inverses, the
    /// products and the pairwise sum); `Ok(Err(why))` past the budget.
    pub(crate) fn total(
        self,
        meter: &mut WorkMeter,
    ) -> crate::algebra::Result<std::result::Result<Surd, String>> {
        let sweep = self.sweep;
        let mut terms: Vec<(Surd, Surd)> = self
            .groups
            .into_values()
            .map(|(det, tr)| (det, sweep.adj_trace_surd(&tr)))
            .collect();
        // A fixed order, so that the result does not depend on the hash.
        terms.sort_by(|a, b| crate::algebra::OrderedField::cmp_exact(&a.0, &b.0));
        let shapes: Vec<(Shape, Shape)> = terms
            .iter()
            .map(|(det, tr)| (Shape::of_surd(tr), Shape::of_surd(det)))
            .collect();
        let widest = shapes.iter().map(|s| s.1.size.bits).max().unwrap_or(0);
        let depth = shapes.iter().map(|s| s.1.depth).max().unwrap_or(0);
        if let Err(why) = meter.check_quotient_sum(
            quotient_sum_ops(&shapes),
            format!(
                "the exact E_R² sum of {} fraction(s) tr adj G_S / det G_S over the tower \
                 (determinants of up to {widest}-bit coordinates over {} level(s) of square roots)",
                terms.len(),
                depth
            ),
        ) {
            return Ok(Err(why));
        }
        let mut level = Vec::with_capacity(terms.len());
        for (det, tr) in terms {
            level.push(tr * &det.inv()?);
        }
        let total = pairwise_sum(level).unwrap_or_else(Surd::zero);
        meter.step_done("quotient_sum");
        Ok(Ok(total))
    }
}

/// Σ_S tr adj G_S / det G_S over the C(n,m) failure sets S of a fixed array, by the
/// exact sweep `sw` and [`SumsByDenominator`], each distinct det G_S charged to `meter`
/// as it is met ([`WorkMeter::charge`]); the sets whose sensors left never span are
/// pushed to `never`, and once one is met no more terms are added (E_R is then
/// undefined; the total returned is not E_R²). `Ok(Err(stop))`: a charge past the budget.
fn fixed_sum(
    sw: &ExactSweep,
    m: usize,
    never: &mut Vec<Vec<usize>>,
    meter: &mut WorkMeter,
) -> Result<std::result::Result<Surd, Stop>> {
    let mut by_det = SumsByDenominator::new(sw);
    let swept = sw.for_each(m, &mut |failed, g| {
        let (det, tr) = sw.det_adj_trace(g);
        if sw.basis().is_zero(&det) {
            never.push(failed.to_vec());
            return Ok(());
        }
        // E_R is undefined once a set never spans: its sum is not needed.
        if !never.is_empty() {
            return Ok(());
        }
        by_det.add(det, tr, meter)
    });
    match swept {
        Ok(()) => Ok(by_det.total(meter)?.map_err(|why| Stop {
            why,
            set_work: true,
        })),
        Err(why) => Ok(Err(Stop {
            why,
            set_work: false,
        })),
    }
}

/// A charge of [`fixed_sum`] past the budget: of the bits of its sums (the row is
/// skipped, as a family's) or of the set work of its quotients (`set_work`: the run
/// stops with exit 2, as every charge past the set work budget does).
struct Stop {
    why: String,
    set_work: bool,
}

/// E_R(n,m)² of a fixed array computed as its accuracy report computes it
/// (`fixed_sum` over C(n,m)), for a claim about one m: the sweep charged to `meter`
/// first ([`WorkMeter::check_sweep`], its C(n,m) sets, as the reliability charges its
/// own), then each distinct det G_S as the report charges it ([`WorkMeter::charge`]).
/// `Ok(Ok(None))` when the array depends on α or its tower is past the sweep (2^16
/// coordinates); `Ok(Ok(Some(Err(sets))))`: the failure sets that never span;
/// `Ok(Err(why))`: a charge past the budget.
pub fn fixed_er2(
    arr: &SensorArray,
    m: usize,
    meter: &mut WorkMeter,
) -> Result<std::result::Result<Option<FixedEr2>, String>> {
    let sw = match ExactSweep::new_metered(arr, None, meter) {
        Ok(Some(sw)) => sw,
        Ok(None) => return Ok(Ok(None)),
        Err(why) => return Ok(Err(why)),
    };
    let k = crate::array::failure_sets::binomial_u64(arr.n(), m);
    if let Err(why) = meter.check_sweep(k, sw.basis().len(), sw.coordinate_bits()) {
        return Ok(Err(why));
    }
    let mut never = Vec::new();
    let total = match fixed_sum(&sw, m, &mut never, meter)? {
        Ok(t) => t,
        Err(stop) => return Ok(Err(stop.why)),
    };
    if !never.is_empty() {
        return Ok(Ok(Some(FixedEr2::NeverSpans(never))));
    }
    Ok(Ok(Some(FixedEr2::Value(total.div(&Surd::int(k as i64))?))))
}

/// E_R(n,m)² of a fixed array ([`fixed_er2`]).
#[derive(Clone, Debug)]
pub enum FixedEr2 {
    /// The exact value, a number of the tower.
    Value(Surd),
    /// The failure sets whose sensors left never span three axes (E_R² undefined).
    NeverSpans(Vec<Vec<usize>>),
}

/// The error of an exact analysis over the work budget: bad input (status 2),
/// with the way to an answer anyway.
fn over_budget(arr: &SensorArray, m: usize, why: &str, place: Option<&str>) -> Error {
    let place = place.map(|p| format!("{p}: ")).unwrap_or_default();
    Error::Input(format!(
        "{place}array '{}', E_R with m = {m} failed: {why}; give one axis entry as a plain TOML float \
         (0.5, not \"1/2\") to analyse the array in f64, with certified bounds",
        arr.name
    ))
}

fn by_failures_of(
    arr: &SensorArray,
    m: usize,
    parametric: bool,
    w: Option<Weights>,
    with_float: bool,
    fixed: Option<&ExactSweep>,
    meter: &mut WorkMeter,
) -> Result<ByFailures> {
    let n = arr.n();
    let mut never = Vec::new();
    let mut singular: Vec<SingularAngle> = Vec::new();
    let k = binomial(n, m);
    let sum: Alpha<Surd> = match fixed {
        // A fixed array: numbers of the tower, G_S downdated exactly.
        Some(sw) => match fixed_sum(sw, m, &mut never, meter)? {
            Err(Stop {
                why,
                set_work: true,
            }) => return Err(over_budget(arr, m, &why, meter.place())),
            Err(Stop { why, .. }) => {
                return Ok(ByFailures::skipped(m, k, Er2Skipped { why, after: None }));
            }
            Ok(total) if never.is_empty() => Alpha::scalar(RatFunc::constant(total)),
            Ok(_) => Alpha::zero(),
        },
        None => {
            // Equal determinants (a symmetric array has many) share their singular
            // angles and one fraction: their numerators are added first.
            let mut groups: Vec<(AlphaPoly<Surd>, AlphaPoly<Surd>, Vec<RealAlg>)> = Vec::new();
            let mut by_image: std::collections::HashMap<u64, Vec<usize>> = Default::default();
            let fixed_rows = rows_without_alpha(arr);
            // The sizes each set's det and adjugate are charged from before they are
            // formed (its rows over one denominator: `family_set_gram_size`); a weighted
            // Gram entry Σ hᵢ wᵢ hⱼ has the bits of w added, so half of them are added to
            // each entry.
            let (mut entries, mut depth, fixed_h, dense) = family_rows_size(&arr.h);
            let wbits = w
                .iter()
                .flat_map(|w| w.gram)
                .map(|x| surd_size(x).bits)
                .max();
            let half = wbits.unwrap_or(0).div_ceil(2);
            entries.bits = entries.bits.saturating_add(half);
            for x in w.iter().flat_map(|w| w.gram) {
                depth = depth.max(x.depth());
            }
            for failed in combinations(n, m) {
                let kept = survivors(n, &failed);
                let (z, d, _, common, dense) =
                    family_set_gram_size(&arr.h, &kept, (entries, depth, fixed_h, dense));
                let common = if common > 0 {
                    common.saturating_add(half)
                } else {
                    0
                };
                meter
                    .check_rows_gram_at(n - m, (z, d, false, common, dense))
                    .map_err(|why| over_budget(arr, m, &why, meter.place()))?;
                let (det, adj) = weighted_gram_parts(arr, &kept, w);
                if det.is_zero() {
                    never.push(failed);
                    continue;
                }
                if let Err(why) = meter.charge_alpha(&det) {
                    return Ok(ByFailures::skipped(m, k, Er2Skipped { why, after: None }));
                }
                // A hash key: equal elements have equal f64 images at one angle.
                let bucket = by_image
                    .entry(det.eval_alpha_f64(0.7).to_bits())
                    .or_default();
                let g = match bucket.iter().find(|&&g| groups[g].0 == det) {
                    Some(&g) => {
                        groups[g].1 = groups[g].1.clone() + &adj.trace();
                        g
                    }
                    None => {
                        // The singular angles of E_R: charged before they are sought;
                        // past the budget the closed form of this m is skipped.
                        let zeros = if parametric && !fixed_triple_spans(&fixed_rows, &failed) {
                            if let Err(why) = meter.check_angles(&det) {
                                return Ok(ByFailures::skipped(
                                    m,
                                    k,
                                    Er2Skipped { why, after: None },
                                ));
                            }
                            quadrant_zeros(&det)?
                        } else {
                            Vec::new()
                        };
                        groups.push((det, adj.trace(), zeros));
                        bucket.push(groups.len() - 1);
                        groups.len() - 1
                    }
                };
                add_singular(&mut singular, &groups[g].2, &failed);
            }
            // Each part of the α-field sum over the lcm of its denominators
            // (RatFunc::sum: one gcd per small denominator, one reduction).
            let mut parts: [Vec<RatFunc<Surd>>; 4] = Default::default();
            let modp = TowerModP::new(&arr.tower);
            // E_R is undefined once a set never spans: no sum to form.
            for (det, tr, _) in groups.into_iter().filter(|_| never.is_empty()) {
                for (k, p) in alpha_quotient(&tr, &det, modp.as_ref())?
                    .into_iter()
                    .enumerate()
                {
                    parts[k].push(p);
                }
            }
            // Denominators proved coprime modulo a prime are added without a gcd
            // (RatFunc::sum_coprime); the rest over the lcm of their denominators.
            let coprime =
                |f: &Poly<Surd>, g: &Poly<Surd>| modp.as_ref().is_some_and(|m| m.coprime(f, g));
            // Charged before it is formed: over a deep tower it is the slow step.
            for terms in &parts {
                if let Err(why) = meter.check_alpha_sum(terms) {
                    return Ok(ByFailures::skipped(m, k, Er2Skipped { why, after: None }));
                }
            }

            let [a0, a1, a2, a3] = parts.map(|terms| {
                RatFunc::sum_coprime_with(
                    terms,
                    |d| match &modp {
                        Some(mp) => mp.coprime_classes(d),
                        None => vec![0; d.len()],
                    },
                    &coprime,
                )
            });
            meter.step_done("alpha_sum");
            Alpha::new(a0?, a1?, a2?, a3?)
        }
    };
    singular.sort_by(|a, b| a.u.cmp(&b.u));
    let (er2, er2_tower) = if never.is_empty() {
        let mean = sum.div(&Alpha::from_int(k as i64))?;
        match TowerForm::classify(mean) {
            Ok(f) => (Some(f), None),
            Err(t) => (None, Some(t)),
        }
    } else {
        (None, None)
    };
    let mut minimum_skipped = None;
    let mut min_er_enclosure = None;
    let (minimum, min_er) = match (&er2, &er2_tower) {
        (Some(f), _) => {
            let mm = minimize_unit_metered(f, "u", meter)?
                .map_err(|why| over_budget(arr, m, &why, meter.place()))?;
            let min_er;
            (min_er, min_er_enclosure) = min_er_of(&mm, meter)?;
            (Some(mm), min_er)
        }
        // Depends on the signs of s and c: solved in t = tan(α/2); past the work budget
        // the report keeps E_R² and says why there is no minimiser, as for the tower.
        (None, Some(TowerForm::Alpha(x))) if parametric => {
            match super::minimize_alpha::minimize_alpha(x, &arr.tower, meter)? {
                Ok(mm) => {
                    let min_er;
                    (min_er, min_er_enclosure) = min_er_of(&mm, meter)?;
                    (Some(mm), min_er)
                }
                Err(why) => {
                    minimum_skipped = Some(why);
                    (None, None)
                }
            }
        }
        // Tower coefficients: minimised exactly within the work budget; past it the
        // report keeps E_R² and says why there is no minimiser (no exit: E_R² itself is
        // computed).
        (None, Some(TowerForm::Even(f))) if parametric => match meter.check_tower_minimizer(f) {
            Ok(()) => {
                let mm = super::minimize_tower::minimize_tower(f, &arr.tower)?;
                meter.step_done("tower_minimizer");
                let v = mm.constant.clone().or_else(|| mm.min_value.clone());
                let min_er = v.map(|v| v.sqrt()).transpose()?;
                (Some(mm), min_er)
            }
            Err(why) => {
                minimum_skipped = Some(why);
                (None, None)
            }
        },
        (None, Some(TowerForm::Value(v))) => {
            meter
                .check_tower_value(v)
                .map_err(|why| over_budget(arr, m, &why, meter.place()))?;
            let e = crate::algebra::expr::surd_to_real_alg(v, &arr.tower)?.sqrt()?;
            (None, Some(e))
        }
        _ => (None, None),
    };
    // The exact E_R² at (s, c) that the float route is compared with: the rational
    // function of u = s², or the α-ring form over the tower.
    type Exact<'a> = Box<dyn Fn(&Q, &Q) -> crate::algebra::Result<f64> + 'a>;
    let exact: Option<Exact> = match (&er2, &er2_tower) {
        // Integer Horner (no gcd per step), the same exact value as f.eval, rounded once.
        (Some(f), _) => Some(Box::new(|s: &Q, _: &Q| {
            let u = s.0.clone() * &s.0;
            ratfunc_at_rational(f.numer(), f.denom(), &u).map(|v| rational_to_f64(&v))
        })),
        (None, Some(t)) => Some(Box::new(|s: &Q, c: &Q| {
            t.eval_exact(s, c).map(|v| v.to_f64())
        })),
        _ => None,
    };
    // Over the tower the exact value at each angle costs a tower division: the form is
    // enclosed in outward-rounded f64 intervals instead (TowerForm::enclose_at), the
    // exact value computed only where the enclosure cannot decide the comparison.
    let enclosed = er2_tower.as_ref().filter(|_| with_float);
    let float = match exact.filter(|_| with_float) {
        Some(exact) => Some(float_check(
            arr,
            m,
            &*exact,
            enclosed,
            &singular,
            w.map(|w| w.sigma_f64),
        )?),
        None => None,
    };
    // A minimiser solved in t = tan(α/2): the float route's E_R there against the exact
    // minimum too (an enclosed one below, as for every kind).
    if let (Some(mm), Some(er), true) = (&minimum, &min_er, with_float) {
        if mm.half_tan.is_some() {
            let iv = value_enclosure(er);
            for u in &mm.minimizers {
                float_at_minimiser(arr, m, u, &iv, w.map(|w| w.sigma_f64))?;
            }
        }
    }
    let min_er_enclosure = match min_er_enclosure {
        Some(er) => {
            let at = minimum.as_ref().and_then(|mm| mm.minimizers.first());
            let float_er = match at.filter(|_| with_float) {
                Some(u) => float_at_minimiser(arr, m, u, &er, w.map(|w| w.sigma_f64))?,
                None => None,
            };
            Some(MinimumEnclosure { er, float_er })
        }
        None => None,
    };
    Ok(ByFailures {
        m,
        sets: k,
        er2,
        er2_tower: er2_tower.as_ref().map(TowerForm::keep),
        never_spanning: never,
        minimum: if parametric { minimum } else { None },
        minimum_skipped,
        min_er,
        min_er_enclosure,
        singular,
        float,
        er2_skipped: None,
    })
}

/// tr/det in the α-field, part by part in lowest terms, from polynomials: with
/// x̄ = det(c → −c), y = det·x̄ (free of c) and, when y depends on s, ȳ = y(s → −s),
/// 1/det = x̄/y or x̄ȳ/(yȳ), so tr/det = P/N with P = tr·x̄(·ȳ) in K\[u]\[s, c] and
/// N = y (or yȳ) in K\[u], no gcd on the way. Each part Pₖ/N is reduced by
/// [`RatFunc::new_coprime`]: no gcd where `modp` proves Pₖ and N coprime.
fn alpha_quotient(
    tr: &AlphaPoly<Surd>,
    det: &AlphaPoly<Surd>,
    modp: Option<&TowerModP>,
) -> crate::algebra::Result<[RatFunc<Surd>; 4]> {
    let xc = det.flip_c();
    let y = det.clone() * &xc;
    let (p, n) = if y.parts()[1].is_zero() {
        (tr.clone() * &xc, y.parts()[0].clone())
    } else {
        let ys = y.flip_s();
        let n = (y * &ys).parts()[0].clone();
        (tr.clone() * &xc * &ys, n)
    };
    let [a0, a1, a2, a3] = p.parts().clone();
    let q = |a: Poly<Surd>| {
        RatFunc::new_coprime(a, n.clone(), |f, g| modp.is_some_and(|m| m.coprime(f, g)))
    };
    Ok([q(a0)?, q(a1)?, q(a2)?, q(a3)?])
}

/// The rows of H that do not depend on α, by index, as tower numbers.
pub fn rows_without_alpha(arr: &SensorArray) -> Vec<(usize, [Surd; 3])> {
    (0..arr.n())
        .filter_map(|i| {
            let e = |j: usize| {
                arr.h
                    .get(i, j)
                    .to_even()
                    .filter(|p| p.is_constant())
                    .map(|p| p.coeff(0))
            };
            Some((i, [e(0)?, e(1)?, e(2)?]))
        })
        .collect()
}

/// Whether three kept rows that do not depend on α are independent: then
/// det G_S = Σ_T (∏_{j∈T} wⱼ) det(H_T)² over the triples T of kept rows (Cauchy–Binet,
/// every weight wⱼ > 0 and every term ≥ 0 for real α) is at least the term of that
/// triple, a positive constant, so G_S has rank 3 at every angle and its determinant
/// no zero in (0°, 90°) to seek.
pub fn fixed_triple_spans(rows: &[(usize, [Surd; 3])], failed: &[usize]) -> bool {
    let kept: Vec<&[Surd; 3]> = rows
        .iter()
        .filter(|(i, _)| !failed.contains(i))
        .map(|(_, r)| r)
        .collect();
    let det3 = |a: &[Surd; 3], b: &[Surd; 3], c: &[Surd; 3]| {
        let minor = |x: usize, y: usize| b[x].clone() * &c[y] - &(b[y].clone() * &c[x]);
        a[0].clone() * &minor(1, 2) - &(a[1].clone() * &minor(0, 2))
            + &(a[2].clone() * &minor(0, 1))
    };
    for i in 0..kept.len() {
        for j in i + 1..kept.len() {
            for k in j + 1..kept.len() {
                if !det3(kept[i], kept[j], kept[k]).is_zero() {
                    return true;
                }
            }
        }
    }
    false
}

/// min E_R enclosed (past the work budget of its exact value).
#[derive(Clone, Debug)]
pub struct MinimumEnclosure {
    /// [lo, hi] ∋ min E_R: √ of the enclosure of min E_R² ([`Minimum::min_enclosure`]),
    /// or of the exact minimum's isolating interval when its square root is past the budget.
    pub er: Interval,
    /// The float route's E_R at the minimiser (rounded to f64), checked to lie in
    /// [`Self::er`] within the float tolerance; `None` when the float route is off.
    pub float_er: Option<f64>,
}

/// min E_R = √(min E_R²) of `mm` exactly, or its enclosure: √ of the exact minimum's
/// enclosure past the budget of the square root ([`WorkMeter::check_sqrt`]), √ of
/// [`Minimum::min_enclosure`] when the minimum itself is enclosed.
fn min_er_of(mm: &Minimum, meter: &mut WorkMeter) -> Result<(Option<RealAlg>, Option<Interval>)> {
    Ok(match mm.constant.as_ref().or(mm.min_value.as_ref()) {
        Some(v) => match meter.check_sqrt(v) {
            Ok(()) => (Some(v.sqrt()?), None),
            Err(_) => (None, Some(sqrt_enclosure(&value_enclosure(v)))),
        },
        None => (None, mm.min_enclosure.as_ref().map(sqrt_enclosure)),
    })
}

/// The isolating interval of v narrowed to a relative width of 2⁻⁶⁴, as an enclosure.
fn value_enclosure(v: &RealAlg) -> Interval {
    let mut v = v.clone();
    let iv = v.interval().clone();
    let scale = iv.lo.abs().max(iv.hi.abs());
    let w = scale / BigRational::from_integer(num_bigint::BigInt::from(1) << 64usize);
    if w.is_positive() {
        v.refine(&w);
    }
    Interval::new(v.interval().lo.clone(), v.interval().hi.clone())
}

/// [√lo, √hi] widened outward to rationals (E_R ≥ 0).
fn sqrt_enclosure(e: &Interval) -> Interval {
    crate::algebra::algebraic_eval::enclose_sqrt(e)
}

/// The float route's E_R at the exact minimiser u* = sin²α*: it must lie in the
/// enclosure `er` of min E_R within the float tolerance, or the exact and float routes
/// disagree (exit 1). The rows are those of [`float_check`]: H enclosed at s = √u*,
/// c = √(1 − u*) ([`sin_cos_at`], [`rows_in`]), the float route on the midpoints, and
/// the tolerance the SVD route's bound plus the rows' own ([`route_tolerance`]). An
/// E_R² bound b gives |x − E_R| ≤ b·E_R, since |x² − E_R²| = |x − E_R|(x + E_R).
/// `None` when the float route cannot bound its error there.
fn float_at_minimiser(
    arr: &SensorArray,
    m: usize,
    u: &RealAlg,
    er: &Interval,
    sigma: Option<&[f64]>,
) -> Result<Option<f64>> {
    let opts = numeric::LstsqOptions {
        sigma,
        ..Default::default()
    };
    let alpha = alpha_deg(u);
    let h = super::parity::h_alpha(arr);
    let Some((rows, eps)) = sin_cos_at(u).and_then(|(s, c)| rows_in(&h, &s, &c)) else {
        return Ok(None);
    };
    let fl = numeric::failures(&rows, m, &opts)
        .map_err(|e| Error::Inconsistency(format!("float path failed at α = {alpha}°: {e}")))?;
    let (Some(x), Some(tol)) = (fl.e_r, route_tolerance(&fl, arr.n() - m, eps)) else {
        return Ok(None);
    };
    let (lo, hi) = (rational_to_f64(&er.lo), rational_to_f64(&er.hi));
    if !fl.singular.is_empty() || x < lo * (1.0 - tol) || x > hi * (1.0 + tol) {
        return Err(Error::Inconsistency(format!(
            "{}: E_R({},{m}) at its minimiser α = {alpha}°: float {x} outside the exact enclosure [{lo}, {hi}] (tolerance {tol:.1e})",
            arr.name,
            arr.n()
        )));
    }
    Ok(Some(x))
}

/// sin α and cos α at u = sin²α ∈ (0, 1) (α in (0°, 90°)), enclosed in f64: u narrowed
/// to a relative 2⁻⁶⁴ ([`value_enclosure`]), √u and √(1 − u) enclosed in rationals
/// ([`sqrt_enclosure`]), each end enclosed in f64 ([`F64Interval::enclose`]).
fn sin_cos_at(u: &RealAlg) -> Option<(F64Interval, F64Interval)> {
    let iv = value_enclosure(u);
    let one = BigRational::from_integer(1.into());
    let c2 = Interval::new(&one - &iv.hi, &one - &iv.lo);
    let hull = |e: &Interval| -> Option<F64Interval> {
        let a = F64Interval::enclose(&Q(e.lo.clone()))?;
        let b = F64Interval::enclose(&Q(e.hi.clone()))?;
        Some(F64Interval {
            lo: a.lo.min(b.lo),
            hi: a.hi.max(b.hi),
        })
    };
    Some((hull(&sqrt_enclosure(&iv))?, hull(&sqrt_enclosure(&c2))?))
}

/// Records that the set `failed` loses rank at the angles `zeros` (the
/// [`quadrant_zeros`] of its determinant).
fn add_singular(out: &mut Vec<SingularAngle>, zeros: &[RealAlg], failed: &[usize]) {
    for u in zeros {
        match out.iter_mut().find(|a| a.u.cmp(u) == Ordering::Equal) {
            Some(a) => a.sets.push(failed.to_vec()),
            None => out.push(SingularAngle {
                alpha_deg: alpha_deg(u),
                u: u.clone(),
                sets: vec![failed.to_vec()],
            }),
        }
    }
}

/// The sum of `terms` added pairwise, so that each addition joins fractions of
/// similar size: the gcds that reduce them cost the square of their length, and
/// a running sum would pay for the whole length at every term. `None` when empty.
fn pairwise_sum<T: for<'a> std::ops::Add<&'a T, Output = T>>(mut level: Vec<T>) -> Option<T> {
    while level.len() > 1 {
        let mut next = Vec::with_capacity(level.len().div_ceil(2));
        let mut it = level.into_iter();
        while let Some(a) = it.next() {
            next.push(match it.next() {
                Some(b) => a + &b,
                None => a,
            });
        }
        level = next;
    }
    level.pop()
}

/// Compares E_R(n,m)² with faer's least squares at [`FLOAT_POINTS`] angles
/// from 2° to 88°, kept 2° away from the singular ones (where the float route loses digits
/// as the condition number grows); a disagreement is an error.
///
/// Each angle is a rational point of the circle, s = 2t/(1 + t²),
/// c = (1 − t²)/(1 + t²) with t a rational near tan(α/2), so that the exact
/// form (`exact(s, c)`, in any tower, signs of s and c included) is evaluated
/// exactly and rounded once. A fixed array is compared once, its rows scaled
/// exactly into f64 range first ([`SensorArray::scaled_rows_f64`]); where the
/// exact value itself lies outside the normal f64 range the comparison is
/// skipped and the report says so.
fn float_check(
    arr: &SensorArray,
    m: usize,
    exact: &dyn Fn(&Q, &Q) -> crate::algebra::Result<f64>,
    enclosed: Option<&TowerForm>,
    singular: &[SingularAngle],
    sigma: Option<&[f64]>,
) -> Result<FloatCheck> {
    // Weights (σ_max/σⱼ)² past the normal f64 range cannot be formed: the
    // float route cannot weigh such an array, so the comparison is skipped.
    if let Some(sig) = sigma {
        let (lo, hi) = sig
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &x| (l.min(x), h.max(x)));
        let w = (hi / lo) * (hi / lo);
        if !(lo.is_normal() && w.is_normal()) {
            return Ok(FloatCheck {
                points: 0,
                max_rel_diff: 0.0,
                tolerance: FLOAT_TOLERANCE,
                skipped: Some(format!(
                    "σ from {lo:e} to {hi:e}: the weights (σ_max/σ)² lie outside the normal f64 range, so the float route cannot weigh this array"
                )),
            });
        }
    }
    let opts = numeric::LstsqOptions {
        sigma,
        ..Default::default()
    };
    let mut points = 0;
    let mut worst = 0.0f64;
    let mut tolerance = FLOAT_TOLERANCE;
    let mut skipped = None;
    let fixed = arr.scaled_rows_f64();
    let alpha_h = fixed.is_none().then(|| super::parity::h_alpha(arr));
    let count = if fixed.is_none() { FLOAT_POINTS } else { 1 };
    for k in 0..count {
        // 2° to 88°: α = 0° and 90° are singular too (s or c vanishes).
        let deg = if count == 1 {
            45.0
        } else {
            2.0 + 86.0 * k as f64 / (count - 1) as f64
        };
        if singular.iter().any(|s| (s.alpha_deg - deg).abs() < 2.0) {
            continue;
        }
        // t = tan(α/2) to 2⁻⁴⁰, and the exact angle it stands for.
        let t = Q(num_rational::BigRational::new(
            num_bigint::BigInt::from(
                ((deg.to_radians() / 2.0).tan() * 2f64.powi(40)).round() as i64
            ),
            (1i64 << 40).into(),
        ));
        let t2 = t.clone() * &t;
        let d = Q::one() + &t2;
        let s = (t.clone() * &Q::from_int(2)).div(&d)?;
        let c = (Q::one() - &t2).div(&d)?;
        // A fixed array's rows are its entries rounded once (in svd_rel_error's model);
        // a family's are enclosed at the exact (s, c) and the float route takes the
        // midpoints, whose distance ε from the exact rows adds its own term below.
        let (h, eps) = match (&fixed, &alpha_h) {
            (Some(h), _) => (h.clone(), 0.0),
            (None, Some(ha)) => match rows_at(ha, &s, &c) {
                Some(x) => x,
                None => {
                    skipped = Some(format!(
                        "E_R({},{m}) at α = {deg}°: an entry of H has no f64 enclosure",
                        arr.n()
                    ));
                    continue;
                }
            },
            (None, None) => unreachable!("alpha_h is formed for every family"),
        };
        let fl = numeric::failures(&h, m, &opts)
            .map_err(|e| Error::Inconsistency(format!("float path failed at α = {deg}°: {e}")))?;
        if !fl.singular.is_empty() {
            continue;
        }
        let Some(er) = fl.e_r else { continue };
        let e2 = er * er;
        // The enclosure first: it decides when it is narrower than the gap between
        // the float value and either side of the tolerance band.
        let mut decided = None;
        let x = match enclosed.and_then(|e| e.enclose_at(&s, &c)) {
            Some(iv) if iv.mid().is_normal() => {
                let (mid, rad) = (iv.mid(), iv.radius());
                decided = Some((mid, rad));
                mid
            }
            _ => exact(&s, &c).unwrap_or(f64::INFINITY),
        };
        if !x.is_normal() {
            skipped = Some(format!(
                "E_R({},{m})² = {x:e} in f64: the exact value lies outside the normal f64 range",
                arr.n()
            ));
            continue;
        }
        // The float route's own error: κ-scaled (numeric::failures::svd_rel_error), the
        // rows' (row_error_rel_bound), the mean of the sets and the rounding of the exact
        // value; never below FLOAT_TOLERANCE.
        let Some(tol) = route_tolerance(&fl, arr.n() - m, eps) else {
            skipped = Some(format!(
                "E_R({},{m}): a set has condition number {:.1e} (rows within {eps:.1e}), past what the SVD route can bound",
                arr.n(),
                fl.max_cond
            ));
            continue;
        };
        tolerance = tolerance.max(tol);
        let scale = e2.abs().max(f64::MIN_POSITIVE);
        let (x, rel) = match decided {
            // Every value of the enclosure within the band, or every one outside it:
            // the exact value is too (|x − e| ≤ |mid − e| + rad, ≥ |mid − e| − rad).
            Some((mid, rad)) if (mid - e2).abs() + rad <= tol * scale => {
                (mid, ((mid - e2).abs() + rad) / scale)
            }
            Some((mid, rad)) if (mid - e2).abs() - rad > tol * scale => {
                (mid, ((mid - e2).abs() - rad) / scale)
            }
            // Undecided: the exact value, rounded once.
            Some(_) => {
                let x = exact(&s, &c).unwrap_or(f64::INFINITY);
                if !x.is_normal() {
                    skipped = Some(format!(
                        "E_R({},{m})² = {x:e} in f64: the exact value lies outside the normal f64 range",
                        arr.n()
                    ));
                    continue;
                }
                (x, (x - e2).abs() / scale)
            }
            None => (x, (x - e2).abs() / scale),
        };
        worst = worst.max(rel);
        points += 1;
        if rel > tol {
            return Err(Error::Inconsistency(format!(
                "{}: E_R({},{})² exact {x} and float {} differ by {rel:e} (relative, tolerance {tol:.1e} for condition number {:.1e}) at α = {deg}°",
                arr.name,
                arr.n(),
                m,
                er * er,
                fl.max_cond
            )));
        }
    }
    Ok(FloatCheck {
        points,
        max_rel_diff: worst,
        tolerance,
        skipped,
    })
}

/// The float check's relative tolerance: the float route's bound `route` (SVD and
/// rows), plus the mean of `sets` values and the rounding of the exact value
/// ((sets + 4)·2u), b in all, a bound relative to the exact value x; the check divides by
/// the float value e instead, and |x − e| ≤ b·x gives |x − e| ≤ b/(1 − b)·e. Never below
/// [`FLOAT_TOLERANCE`]; infinite when b ≥ 1 (no bound).
fn float_tolerance(route: f64, sets: usize) -> f64 {
    let b = route + (sets as f64 + 4.0) * f64::EPSILON;
    if b < 1.0 {
        FLOAT_TOLERANCE.max(b / (1.0 - b) * (1.0 + f64::EPSILON))
    } else {
        f64::INFINITY
    }
}

/// The float check's tolerance on E_R² from the float route's result `fl` on k kept
/// rows, each within a relative ε of the exact row: the SVD route's bound
/// ([`numeric::failures::svd_rel_error`]) and the increment the rows' error adds to it
/// ([`numeric::failures::row_error_rel_bound`]), added, then [`float_tolerance`]. `None`
/// past what they can bound (κ too large for ε).
fn route_tolerance(fl: &numeric::Failures, k: usize, eps: f64) -> Option<f64> {
    let svd = numeric::failures::svd_rel_error(fl.max_cond, k)?;
    let rows = numeric::failures::row_error_rel_bound(fl.max_cond, k, eps)?;
    Some(float_tolerance(svd + rows, fl.sets.len()))
}

/// H of a family at the exact s = sin α, c = cos α (a rational point of the circle),
/// the rows the midpoints of the entries' enclosures and ε the largest
/// ‖radius‖₂/‖midpoint‖₂ of a row (so ‖x̂ⱼ − xⱼ‖₂ ≤ ε‖x̂ⱼ‖₂), rounded up
/// ([`rows_from`]). First by Horner's rule in intervals on the enclosures of s and c
/// ([`rows_in`]: cheap, and a few u wide at low degree); where that leaves ε above
/// [`ROWS_EXACT_ABOVE`] (high degree: the alternating coefficients of cos 32α, about
/// 2³¹, widen it to 10⁻⁵), each entry evaluated exactly at the rational point and
/// enclosed once ([`parity_float::alpha_enclosure_at_rational`]). `None` where an entry
/// has no enclosure or a row's midpoint is 0.
fn rows_at(h: &crate::algebra::Matrix<Alpha<Surd>>, s: &Q, c: &Q) -> Option<(Vec<[f64; 3]>, f64)> {
    let fast = rows_in(h, &F64Interval::enclose(s)?, &F64Interval::enclose(c)?);
    match fast {
        Some((rows, eps)) if eps <= ROWS_EXACT_ABOVE => Some((rows, eps)),
        _ => rows_from(h, |x| parity_float::alpha_enclosure_at_rational(x, s, c)),
    }
}

/// The ε (relative distance of the float rows from the exact ones) above which
/// [`rows_at`] evaluates the entries exactly: 2⁻⁴⁸, about 32u.
const ROWS_EXACT_ABOVE: f64 = 1.0 / (1u64 << 48) as f64;

/// H of a family over s ∈ `si`, c ∈ `ci` (enclosures of the exact s and c: a rational
/// point's, or a minimiser's, which is not rational), each entry enclosed by Horner's
/// rule in intervals ([`parity_float::alpha_enclosure`]; wide at high degree).
fn rows_in(
    h: &crate::algebra::Matrix<Alpha<Surd>>,
    si: &F64Interval,
    ci: &F64Interval,
) -> Option<(Vec<[f64; 3]>, f64)> {
    rows_from(h, |x| parity_float::alpha_enclosure(x, si, ci))
}

/// The rows of H as the midpoints of the entries' enclosures `enclose`, and ε the largest
/// ‖radius‖₂/‖midpoint‖₂ of a row, rounded up: ‖x̂ⱼ − xⱼ‖₂ ≤ ε‖x̂ⱼ‖₂ for the exact
/// rows xⱼ. `None` where an entry has no enclosure or a row's midpoint is 0.
fn rows_from(
    h: &crate::algebra::Matrix<Alpha<Surd>>,
    enclose: impl Fn(&Alpha<Surd>) -> Option<F64Interval>,
) -> Option<(Vec<[f64; 3]>, f64)> {
    let mut eps = 0.0f64;
    let mut rows = Vec::with_capacity(h.rows());
    for i in 0..h.rows() {
        let mut row = [0.0; 3];
        let (mut r2, mut m2) = (0.0f64, 0.0f64);
        for (k, x) in row.iter_mut().enumerate() {
            let iv = enclose(h.get(i, k))?;
            *x = iv.mid();
            // The radius from the midpoint to the farther end, rounded up.
            let r = (iv.hi - *x).max(*x - iv.lo).next_up();
            r2 += r * r;
            m2 += *x * *x;
        }
        if m2 <= 0.0 || !m2.is_finite() {
            return None;
        }
        // Each square and sum within a relative 2u·3 of itself: 2⁻⁴⁰ covers it.
        eps = eps.max((r2 / m2).sqrt() * (1.0 + 2f64.powi(-40)));
        rows.push(row);
    }
    Some((rows, eps))
}

/// The exact value used by tests: E_R² of a fixed array as a rational.
pub fn constant_value(f: &RatFunc<Q>) -> Option<Q> {
    (f.numer().is_constant() && f.denom().is_constant())
        .then(|| f.numer().coeff(0).div(&f.denom().coeff(0)).ok())
        .flatten()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 6S has G = 2I at every α, so E_R(6,0)² = 3/2: the check passes on it, with the
    /// rows' own term in its tolerance, and a value off by a relative 10⁻⁹ is caught.
    #[test]
    fn float_check_passes_the_right_value_and_catches_a_wrong_one() {
        let arr = crate::array::systems::system("6S").unwrap();
        let right = |_: &Q, _: &Q| Ok(1.5);
        let ok = float_check(&arr, 0, &right, None, &[], None).unwrap();
        assert!(ok.points > 0 && ok.max_rel_diff <= ok.tolerance, "{ok:?}");
        assert!(ok.tolerance < 1e-11, "{}", ok.tolerance);
        let wrong = |_: &Q, _: &Q| Ok(1.5 * (1.0 + 1e-9));
        let e = float_check(&arr, 0, &wrong, None, &[], None).unwrap_err();
        assert!(
            matches!(e, Error::Inconsistency(ref m) if m.contains("differ by")),
            "{e}"
        );
    }

    /// 6S's E_R(6,0) = √(3/2) at every α: the float route at a minimiser u* (any u* here)
    /// lies in the exact enclosure within its tolerance, and an enclosure off by a
    /// relative 10⁻⁹ is caught.
    #[test]
    fn float_at_minimiser_passes_the_right_value_and_catches_a_wrong_one() {
        let arr = crate::array::systems::system("6S").unwrap();
        let third = BigRational::new(1.into(), 3.into());
        let u = RealAlg::from_rational(&third);
        let three_halves = BigRational::new(3.into(), 2.into());
        let er = sqrt_enclosure(&Interval::new(three_halves.clone(), three_halves));
        let x = float_at_minimiser(&arr, 0, &u, &er, None).unwrap().unwrap();
        assert!((x - 1.5f64.sqrt()).abs() < 1e-15, "{x}");
        let off = BigRational::new(1_000_000_001.into(), 1_000_000_000.into());
        let wrong = Interval::new(&er.lo * &off, &er.hi * &off);
        let e = float_at_minimiser(&arr, 0, &u, &wrong, None).unwrap_err();
        assert!(
            matches!(e, Error::Inconsistency(ref m) if m.contains("outside the exact enclosure")),
            "{e}"
        );
    }

    /// The session-9 repro (tests/data/families/turned12_j5.toml: 12 rational unit axes
    /// turned by 2⁵α, whose rows h_f64 evaluated 1.4·10⁻¹² off E_R² and exited 1): E_R² is
    /// the same at every α (a turn about z), the exact value that of the axes at α = 0
    /// (`fixed_er2`); the float check at its 60 angles passes it (the worst point
    /// included), its rows evaluated exactly at each angle and its tolerance linear in κ
    /// (under 10⁻⁹ on every m here), and a value off by 10⁻⁹ is caught.
    #[test]
    fn float_check_holds_on_the_turned_12_axes() {
        // Read entry by entry (`parse_entry`): the file's whole det HᵀH is past the work
        // budget of `analyze`, which refuses it when read.
        let read = |text: &str, name: &str| {
            let doc: toml::Value = toml::from_str(text).unwrap();
            let mut tower = crate::algebra::Tower::new();
            let mut rows = Vec::new();
            for sensor in doc["sensor"].as_array().unwrap() {
                let axis = sensor["axis"].as_array().unwrap();
                let row = axis.iter().map(|x| {
                    crate::array::sensor_array::parse_entry(x.as_str().unwrap(), &mut tower)
                });
                rows.push(row.collect::<crate::algebra::Result<Vec<_>>>().unwrap());
            }
            SensorArray {
                name: name.to_string(),
                sensors: (0..rows.len()).map(|i| format!("s{i}")).collect(),
                h: crate::algebra::Matrix::from_rows(rows),
                tower,
            }
        };
        let arr = read(
            include_str!("../../tests/data/families/turned12_j5.toml"),
            "turned12_j5.toml",
        );
        let base = read(
            include_str!("../../tests/data/families/turned12_j5_base.toml"),
            "turned12_j5_base.toml",
        );
        // m = 9 (three kept axes) is skipped at every angle: some triple of the cone
        // is singular to the float rank rule. m = 8 has the largest κ.
        for m in [0, 1, 2, 3, 8] {
            // A test's reference value, past the budget of `analyze` from m = 4 on.
            let mut meter = WorkMeter::unlimited();
            let Ok(Some(FixedEr2::Value(v))) = fixed_er2(&base, m, &mut meter).unwrap() else {
                panic!("E_R(12,{m})² of the base axes");
            };
            let x = v.to_f64();
            let ok = float_check(&arr, m, &|_: &Q, _: &Q| Ok(x), None, &[], None).unwrap();
            println!(
                "m = {m}: {} angles, largest relative difference {:.2e}, tolerance {:.2e}",
                ok.points, ok.max_rel_diff, ok.tolerance
            );
            assert!(ok.points == FLOAT_POINTS && ok.skipped.is_none(), "{ok:?}");
            assert!(ok.max_rel_diff <= ok.tolerance, "{ok:?}");
            let wrong = x * (1.0 + 1e-9);
            let e = float_check(&arr, m, &|_: &Q, _: &Q| Ok(wrong), None, &[], None);
            assert!(
                matches!(e, Err(Error::Inconsistency(ref m)) if m.contains("differ by")),
                "m = {m}: {ok:?}"
            );
        }
    }

    /// The rows of 6S at a rational point of the circle: midpoints within ε of the
    /// exact rows, ε a few tens of u (entries of degree 1 in s and c).
    #[test]
    fn rows_at_encloses_the_exact_rows() {
        let arr = crate::array::systems::system("6S").unwrap();
        let h = super::super::parity::h_alpha(&arr);
        let (s, c) = (
            Q::from_int(3).div(&Q::from_int(5)).unwrap(),
            Q::from_int(4).div(&Q::from_int(5)).unwrap(),
        );
        let (rows, eps) = rows_at(&h, &s, &c).unwrap();
        assert_eq!(rows.len(), 6);
        assert!(eps > 0.0 && eps < 1e-14, "{eps}");
        for r in &rows {
            let n2: f64 = r.iter().map(|x| x * x).sum();
            assert!((n2 - 1.0).abs() < 1e-15, "{r:?}");
        }
    }
}
