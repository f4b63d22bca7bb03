//! Everything the `parity` command reports about one system, in one struct.

use super::fdi::{column_cos2, fdi, parity_projector, FdiRow};
use super::parity::{
    angle, check_relations, clear_denominators, eq3_check, h_alpha, h_at, holds_at,
    moved_relations, parity_basis, span_checks, At, Eq3Check, RelationCheck, SpanCheck,
};
use super::parity_beta::{check_beta, BetaCheck};
use super::parity_float::{alpha_f64, float_check, FloatCheck};
use crate::algebra::alpha_zeros::AngleValue;
use crate::algebra::budget::{parity_at_op_cost, TowerUse, WorkMeter};
use crate::algebra::f64_interval::F64Interval;
use crate::algebra::{linear, OrderedField, Result, SurdAlgebra, ToF64};
use crate::array::systems::system;
use crate::array::SensorArray;
use crate::paper::parity as paper;

/// The largest |cos| between columns of an orthonormal parity matrix.
#[derive(Clone, Debug, Default)]
pub struct ColumnIndex {
    /// (i, j, cos² exactly, cos² in f64 where it is a number).
    pub pairs: Vec<(usize, usize, String, Option<f64>)>,
    /// The pair with the largest cos², its cos² exactly and |cos| in f64,
    /// when it can be named (constant, or at an exact or float α).
    pub max: Option<(usize, usize, String, f64)>,
    /// An enclosure [lo, hi] of the largest |cos| itself: √ of the exact cos² with its
    /// bound ([`crate::numeric::certify::sqrt_bound`]), or at a float α (the decimal
    /// typed) [√(max lo), √(max hi)] over the enclosures of every pair's cos²
    /// ([`super::parity_float::alpha_enclosure`]); `None` where not enclosed.
    pub max_enclosure: Option<(f64, f64)>,
    /// Whether the cos² depend on α and `max` is the largest at a float α.
    pub at_float_alpha: bool,
}

/// [√x − e, √x + e] for an exact cos² x ([`ToF64`] bound, then
/// [`crate::numeric::certify::sqrt_bound`]).
fn sqrt_enclosure<T: ToF64>(x: &T) -> (f64, f64) {
    let v = x.to_f64();
    let b = x.f64_rel_error_bound();
    let (r, e) = crate::numeric::certify::sqrt_bound(v, v.abs() * b * (1.0 + b) * (1.0 + 1e-6));
    (r - e, r + e)
}

/// The parity analysis of one system.
#[derive(Clone, Debug)]
pub struct ParityReport {
    /// System name.
    pub system: String,
    /// Sensor names.
    pub sensors: Vec<String>,
    /// Where: `generic α`, `sin²α = …`, or `α = …° (float)`.
    pub place: String,
    /// The exact angle, when given by u.
    pub point: Option<AngleValue>,
    /// α in degrees, when given (or implied by u).
    pub alpha_deg: Option<f64>,
    /// n − rank H.
    pub dimension: usize,
    /// A basis of the parity space at `place` (generic α when given in degrees).
    pub basis: Vec<Vec<String>>,
    /// The paper's relations, decided.
    pub relations: Vec<RelationCheck>,
    /// 5S: what each relation needs of β.
    pub beta: Vec<BetaCheck>,
    /// Whether the relations span the parity space.
    pub span: Vec<SpanCheck>,
    /// 4S No1: eq (3) re-derived from eq (1).
    pub eq3: Option<Eq3Check>,
    /// Where detection and isolation were decided.
    pub fdi_place: String,
    /// Detection and isolation for k = 1 … n − 3.
    pub fdi: Vec<FdiRow>,
    /// The relations each single failure moves.
    pub moved: Vec<(String, Vec<String>)>,
    /// The column index.
    pub column_index: ColumnIndex,
    /// The float cross-check.
    pub float_check: FloatCheck,
}

/// The parity analysis of `name` at `at`. A float cross-check that
/// disagrees is an error for which [`super::parity::is_internal`] is true.
pub fn report(name: &str, at: At) -> Result<ParityReport> {
    report_metered(name, at, &mut WorkMeter::default())
}

/// [`report`], the analysis at an exact angle charged to `meter` first.
pub fn report_metered(name: &str, at: At, meter: &mut WorkMeter) -> Result<ParityReport> {
    let mut arr = system(name)?;
    let mut relations = check_relations(&mut arr)?;
    let beta = if name == "5S" {
        paper::relations("5S")
            .map(|r| check_beta(&mut arr, r))
            .collect::<Result<Vec<_>>>()?
    } else {
        Vec::new()
    };
    let h = h_alpha(&arr);
    let generic: Vec<Vec<_>> = parity_basis(&h)
        .iter()
        .map(|v| clear_denominators(v))
        .collect();
    let float = float_check(&arr, &generic, &relations)?;
    // A system the paper gives no relations for (the orthogonal ones) has no span to check.
    let span = if relations.is_empty() {
        Vec::new()
    } else {
        span_checks(&arr, &relations)?
    };
    let eq3 = (name == "4S-1").then(eq3_check).transpose()?;
    let moved = moved_relations(&arr, &relations);
    let kmax = generic.len();
    let strings = |b: &[Vec<crate::algebra::Alpha<crate::algebra::Surd>>]| -> Vec<Vec<String>> {
        b.iter()
            .map(|v| v.iter().map(|x| x.to_string()).collect())
            .collect()
    };
    // A typed angle stands for the interval of its last digit; an exact angle where a
    // relation holds inside that interval is the angle meant.
    let typed = match &at {
        At::Degrees(d) => Some((*d, typed_half_width(*d))),
        _ => None,
    };
    let special = typed.and_then(|(d, h)| special_within(&relations, d, h));
    let exact_point = match &at {
        At::U(text) => Some(angle(&mut arr, text)?),
        At::Degrees(_) => special,
        At::Generic => None,
    };
    let (place, point, alpha_deg, dimension, basis, fdi_place, fdi_rows, column_index) = match (
        exact_point,
        &at,
    ) {
        (Some(p), _) => {
            let hp = h_at(&arr, &p.s, &p.c);
            charge_at_point(&arr, &hp, &p, kmax, meter)?;
            for r in relations.iter_mut() {
                r.holds_at_alpha = Some(holds_at(r, &p)?);
            }
            let b = parity_basis(&hp);
            let exact_place = format!(
                "sin²α = {} (α = {}°)",
                p.u,
                crate::numeric::certify::fmt_degrees(&p.degrees_enclosure, 6)
            );
            let place = match typed {
                Some((d, h)) => format!(
                    "α = {d}° ± {h:e}° (the typed precision), which holds the exact angle {exact_place}: relations, basis and FDI there"
                ),
                None => exact_place.clone(),
            };
            let dim = arr.n() - linear::rank(&hp);
            let rows = fdi(&b, arr.n(), dim);
            let ci = column_index_surd(&hp)?;
            let bs = b
                .iter()
                .map(|v| v.iter().map(|x| x.to_string()).collect())
                .collect();
            let deg = typed.map_or(p.degrees, |t| t.0);
            (place, Some(p), Some(deg), dim, bs, exact_place, rows, ci)
        }
        (None, At::Degrees(deg)) => {
            let h = typed_half_width(*deg);
            // No exact angle of a relation lies in the typed interval (`special_within`),
            // so only a relation that holds identically holds there. The residuals are
            // enclosed at the typed decimal and over the interval, which confirms it
            // where the range excludes 0.
            let at_deg = super::parity_float::sin_cos_at_deg(*deg);
            let over = super::parity_float::sin_cos_over_deg(
                (deg - h).next_down().next_down(),
                (deg + h).next_up().next_up(),
            );
            let h_a = super::parity::h_alpha(&arr);
            for r in relations.iter_mut() {
                let enclose = |b: Option<(F64Interval, F64Interval)>| {
                    b.and_then(|(s, c)| {
                        super::parity_float::relation_residual_enclosure(
                            &h_a,
                            &r.coefficients,
                            &s,
                            &c,
                        )
                    })
                };
                let identically = matches!(
                    r.validity,
                    crate::algebra::alpha_zeros::Vanishing::Identically
                );
                r.holds_at_alpha = Some(identically);
                r.residual_at_alpha = enclose(at_deg)
                    .zip(enclose(over))
                    .map(|(at, over)| super::parity::ResidualAt { at, over });
            }
            let (s, c) = deg.to_radians().sin_cos();
            let ci = column_index_alpha(&arr, Some((s, c)), Some(*deg))?;
            (
                format!(
                    "α = {deg}° ± {h:e}° (the typed precision; no angle where a relation holds lies in it: only relations that hold identically hold there, basis and FDI at generic α)"
                ),
                None,
                Some(*deg),
                kmax,
                strings(&generic),
                "generic α".to_string(),
                fdi(&generic, arr.n(), kmax),
                ci,
            )
        }
        _ => (
            "generic α".to_string(),
            None,
            None,
            kmax,
            strings(&generic),
            "generic α".to_string(),
            fdi(&generic, arr.n(), kmax),
            column_index_alpha(&arr, None, None)?,
        ),
    };
    Ok(ParityReport {
        system: name.to_string(),
        sensors: arr.sensors.clone(),
        place,
        point,
        alpha_deg,
        dimension,
        basis,
        relations,
        beta,
        span,
        eq3,
        fdi_place,
        fdi: fdi_rows,
        moved,
        column_index,
        float_check: float,
    })
}

/// Charges the analysis at the exact angle `p` (relations, basis, FDI and column index
/// over the tower with s and c adjoined) to `meter` before it starts: the
/// model of [`WorkMeter::check_parity_at`] (k = 1 … `kmax` over the n sensors) with the cost
/// of one operation at the angle ([`parity_at_op_cost`]: the levels of the tower and the
/// bits that the entries of `hp`, H at the angle, use, and the levels of u, s and c
/// over radicands that are not rational); fitted to the whole analysis at the angle (`docs/robustness.md`). Past
/// the budget, an error that names the angle (`--u` for the command).
fn charge_at_point(
    arr: &SensorArray,
    hp: &crate::algebra::Matrix<crate::algebra::Surd>,
    p: &AngleValue,
    kmax: usize,
    meter: &mut WorkMeter,
) -> Result<()> {
    let n = arr.n();
    let (mut h, mut angle) = (TowerUse::default(), TowerUse::default());
    for x in (0..hp.rows()).flat_map(|i| hp.row(i)) {
        h.add(x);
    }
    for x in [&p.u, &p.s, &p.c] {
        angle.add(x);
    }
    let cost = parity_at_op_cost(&h, &angle);
    let sizes: Vec<(usize, u64)> = (1..=kmax)
        .map(|k| (k, crate::array::failure_sets::binomial_u64(n, k)))
        .collect();
    meter.check_parity_at(n, kmax, &sizes, cost).map_err(|why| {
        crate::algebra::AlgebraError::Domain {
            message: format!(
                "the parity analysis of {} at sin²α = {}: {why}",
                arr.name,
                crate::error::quote(&p.u.to_string())
            ),
        }
    })
}

/// Half the unit of the last decimal of `deg` as it prints (the shortest decimal that
/// reads back as the same f64): 31.717474 → 5e-7.
pub fn typed_half_width(deg: f64) -> f64 {
    let t = format!("{deg}");
    let decimals = t.split_once('.').map_or(0, |(_, f)| f.len());
    0.5 * 10f64.powi(-(decimals as i32))
}

/// The exact angle nearest to `deg` within `h` degrees at which some relation holds.
fn special_within(
    relations: &[super::parity::RelationCheck],
    deg: f64,
    h: f64,
) -> Option<crate::algebra::alpha_zeros::AngleValue> {
    relations
        .iter()
        .filter_map(|r| match &r.validity {
            crate::algebra::alpha_zeros::Vanishing::At(z) => Some(z.iter()),
            _ => None,
        })
        .flatten()
        .filter(|p| (p.degrees - deg).abs() <= h)
        .min_by(|a, b| (a.degrees - deg).abs().total_cmp(&(b.degrees - deg).abs()))
        .cloned()
}

fn column_index_surd(h: &crate::algebra::Matrix<crate::algebra::Surd>) -> Result<ColumnIndex> {
    if h.rows() <= linear::rank(h) {
        return Ok(ColumnIndex::default());
    }
    let p = parity_projector(h)?;
    let cos2 = column_cos2(&p);
    let mut out = ColumnIndex::default();
    let mut best: Option<usize> = None;
    for (k, (i, j, x)) in cos2.iter().enumerate() {
        out.pairs.push((*i, *j, x.to_string(), Some(x.to_f64())));
        if best.is_none_or(|b| x.cmp_exact(&cos2[b].2).is_gt()) {
            best = Some(k);
        }
    }
    out.max = best.map(|b| {
        let (i, j, x) = &cos2[b];
        (*i, *j, x.to_string(), x.to_f64().sqrt())
    });
    out.max_enclosure = best.map(|b| sqrt_enclosure(&cos2[b].2));
    Ok(out)
}

fn column_index_alpha(
    arr: &SensorArray,
    at: Option<(f64, f64)>,
    deg: Option<f64>,
) -> Result<ColumnIndex> {
    let h = h_alpha(arr);
    if h.rows() <= linear::rank(&h) {
        return Ok(ColumnIndex::default());
    }
    let p = parity_projector(&h)?;
    let cos2 = column_cos2(&p);
    let mut out = ColumnIndex::default();
    let consts: Option<Vec<_>> = cos2.iter().map(|(_, _, x)| x.as_constant()).collect();
    for (i, j, x) in &cos2 {
        let f = match (x.as_constant(), at) {
            (Some(k), _) => Some(k.to_f64()),
            (None, Some((s, c))) => Some(alpha_f64(x, s, c)),
            _ => None,
        };
        out.pairs.push((*i, *j, x.to_string(), f));
    }
    if let Some(cs) = consts {
        let mut best: Option<usize> = None;
        for (k, x) in cs.iter().enumerate() {
            if best.is_none_or(|b| x.cmp_exact(&cs[b]).is_gt()) {
                best = Some(k);
            }
        }
        out.max = best.map(|b| {
            (
                cos2[b].0,
                cos2[b].1,
                cs[b].to_string(),
                cs[b].to_f64().sqrt(),
            )
        });
        out.max_enclosure = best.map(|b| sqrt_enclosure(&cs[b]));
    } else if at.is_some() {
        let mut best: Option<usize> = None;
        for (k, p) in out.pairs.iter().enumerate() {
            if best.is_none_or(|b| p.3 > out.pairs[b].3) {
                best = Some(k);
            }
        }
        out.max = best.map(|b| {
            let p = &out.pairs[b];
            (p.0, p.1, p.2.clone(), p.3.unwrap_or(f64::NAN).sqrt())
        });
        out.at_float_alpha = true;
        out.max_enclosure =
            deg.and_then(super::parity_float::sin_cos_at_deg)
                .and_then(|(si, ci)| {
                    let mut m = (0.0f64, 0.0f64);
                    for (_, _, x) in &cos2 {
                        let e = super::parity_float::alpha_enclosure(x, &si, &ci)?;
                        m = (m.0.max(e.lo), m.1.max(e.hi));
                    }
                    Some((m.0.sqrt().next_down().max(0.0), m.1.sqrt().next_up()))
                });
    }
    Ok(out)
}
