//! The paper's arrays as baselines of the search: for n sensors, every system of TM-296
//! with n sensors, a skewed one at the angle α that minimises the objective over its
//! family, an orthogonal one as it is.
//!
//! The angle is found in f64: the objective at α = 0.1°, 0.2°, …, 89.9°, then a golden
//! section search on the bracket around the best grid point (to 10⁻¹⁰ degrees). The
//! angle is a float choice; the value printed is the objective of the system *at* the
//! rational point of the circle near it, exactly and rounded with its bound
//! ([`super::exact_value`]), and the f64 value must agree with it (to its bound and a
//! relative 10⁻⁹, else an inconsistency). The exact minimisers of E_R(n,m) over each
//! family are those of `redimu accuracy` (and of `redimu optimize SYSTEM`).

use super::exact_value::{system_value, CirclePoint};
use super::failure_table::FailureTable;
use super::objective::Objective;
use crate::array::systems::SYSTEM_NAMES;
use crate::error::{Error, Result};
use crate::numeric::certify::Bounded;

/// One paper system evaluated under an objective.
#[derive(Clone, Debug, PartialEq)]
pub struct Baseline {
    /// The system's name.
    pub system: String,
    /// The angle used, for a skewed system.
    pub alpha_deg: Option<f64>,
    /// Whether the objective is the same (to a relative 10⁻⁹) at every grid angle.
    pub flat: bool,
    /// The objective there in f64, `None` when a set it needs is singular at every angle
    /// tried.
    pub value: Option<f64>,
    /// Its unit axes at that angle.
    pub axes: Vec<[f64; 3]>,
    /// The rational point of the circle near the angle, where `certified` holds (a
    /// skewed system).
    pub point: Option<CirclePoint>,
    /// The objective of the exact system there (at the fixed system as it is), with its
    /// bound; `None` where no exact route certified it.
    pub certified: Option<Bounded>,
}

impl Baseline {
    /// The value to print and compare: the certified one, else the f64 one.
    pub fn best_value(&self) -> Option<f64> {
        self.certified.map(|c| c.0).or(self.value)
    }
}

/// Every paper system with n sensors, at its best angle for `objective`.
/// `table` is the failure table of the objective for n = `table.n()`.
///
/// An inconsistency (exit 1) where the f64 value and the exact one disagree by more than
/// the exact one's bound and a relative 10⁻⁹ (the f64 route's own rounding).
pub fn baselines(objective: &Objective, table: &FailureTable) -> Result<Vec<Baseline>> {
    let n = table.n();
    let all: Vec<Baseline> = SYSTEM_NAMES
        .iter()
        .filter_map(|name| crate::array::system(name).ok())
        .filter(|s| s.n() == n)
        .map(|s| {
            let at = |deg: f64| crate::algebra::sym3::unit_rows(&s.h_f64(deg.to_radians()));
            let f = |deg: f64| objective.evaluate(table, &at(deg));
            if !s.is_parametric() {
                let (certified, point) = system_value(objective, table, &s, None);
                return Baseline {
                    system: s.name.clone(),
                    alpha_deg: None,
                    flat: false,
                    value: f(45.0),
                    axes: at(45.0),
                    point,
                    certified,
                };
            }
            let (deg, value, flat) = best_angle(&f);
            let (certified, point) = system_value(objective, table, &s, Some(deg));
            Baseline {
                system: s.name.clone(),
                alpha_deg: Some(deg),
                flat,
                value: value.is_finite().then_some(value),
                axes: at(deg),
                point,
                certified,
            }
        })
        .collect();
    for b in &all {
        if let (Some(v), Some((x, e))) = (b.value, b.certified) {
            if (v - x).abs() > e + 1e-9 * x.abs() {
                return Err(Error::Inconsistency(format!(
                    "{} under {objective}: {v} in f64, {x} ± {e:e} exactly at the same angle",
                    b.system
                )));
            }
        }
    }
    Ok(all)
}

/// The angle in (0°, 90°) that minimises `f`: the grid 0.1°, …, 89.9°, then a golden
/// section search around the best grid point. Returns (α, value or NaN, whether f is
/// flat on the grid to a relative 10⁻⁹).
pub fn best_angle(f: &dyn Fn(f64) -> Option<f64>) -> (f64, f64, bool) {
    let grid: Vec<(f64, f64)> = (1..900)
        .map(|k| k as f64 / 10.0)
        .filter_map(|d| f(d).map(|v| (d, v)))
        .collect();
    let (lo, hi) = grid
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
            (l.min(p.1), h.max(p.1))
        });
    let flat = grid.len() == 899 && hi - lo <= 1e-9 * lo.abs();
    let best = grid
        .into_iter()
        .fold(None, |b: Option<(f64, f64)>, (d, v)| match b {
            Some((_, bv)) if bv <= v => b,
            _ => Some((d, v)),
        });
    let (deg, value) = match best {
        Some((d, v)) => golden(f, (d - 0.1).max(1e-6), (d + 0.1).min(90.0 - 1e-6), d, v),
        None => (45.0, f64::NAN),
    };
    (deg, value, flat)
}

/// Golden-section search of f on [lo, hi]; returns the best point seen (starting from
/// (x0, f0)).
fn golden(f: &dyn Fn(f64) -> Option<f64>, lo: f64, hi: f64, x0: f64, f0: f64) -> (f64, f64) {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let (mut a, mut b) = (lo, hi);
    let mut best = (x0, f0);
    let val = |x: f64| f(x).unwrap_or(f64::INFINITY);
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut fc, mut fd) = (val(c), val(d));
    while b - a > 1e-10 {
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - r * (b - a);
            fc = val(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + r * (b - a);
            fd = val(d);
        }
        for (x, v) in [(c, fc), (d, fd)] {
            if v < best.1 {
                best = (x, v);
            }
        }
    }
    best
}
