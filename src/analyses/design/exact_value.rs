//! The objective of an exact array, exactly, rounded once with its bound: the paper's
//! arrays that `optimize` compares with (its baselines), a paper system or an exact file
//! given as a start (docs/numeric.md, "Certified figures of `optimize`").
//!
//! A skewed system is taken at a *rational point of the unit circle* near the angle α
//! the float search chose: t = tan(α/2) rounded to f64, taken as the rational it is,
//! s = 2t/(1 + t²), c = (1 − t²)/(1 + t²), so s² + c² = 1 exactly and every axis of the
//! system (unit for every s, c on the circle) is a number of its tower (√2, √3 and the
//! 5S constants of β = 72°); the angle 2·atan t is within a few u of α. There, for the
//! fixed exact array (H, Gram weights wⱼ, 1 for unit rows):
//!
//! * E_R(n,m)² = mean over the m-sets F of tr G_F⁻¹ = tr adj G_F / det G_F, G_F downdated
//!   exactly in the tower ([`crate::analyses::exact_sweep::ExactSweep`]), equal
//!   determinants sharing one fraction; a set of rank < 3 makes it undefined;
//! * E_R over m failed parts likewise over the part sets of the failure table;
//! * the parity-column index by [`super::certified::parity_cos2_in`] on the tower rows;
//! * the sum and `worst(K)` by [`super::certified::combine`].
//!
//! Each exact E_R² or cos² is rounded to f64 within its own relative bound
//! ([`crate::algebra::ToF64::f64_rel_error_bound`]) and its square root bounded by
//! [`certify::sqrt_bound`]. `None` where a set is singular or the exact work passes the
//! budget of [`WorkMeter::default`].

use super::certified::{combine, parity_cos2_in, EXACT_PARITY_MAX_N};
use super::failure_table::FailureTable;
use super::objective::{Objective, Term};
use crate::algebra::budget::WorkMeter;
use crate::algebra::{AlphaOver, Field, Matrix, Poly, Ring, Surd, ToF64, Q};
use crate::analyses::accuracy_report::SumsByDenominator;
use crate::analyses::exact_sweep::ExactSweep;
use crate::array::failure_sets::binomial;
use crate::array::SensorArray;
use crate::numeric::certify::{self, Bounded};
use num_rational::BigRational;

/// A rational point (s, c) of the unit circle near an angle α (module docs).
#[derive(Clone, Debug, PartialEq)]
pub struct CirclePoint {
    /// t = tan(α/2) in f64: the point is (2t/(1 + t²), (1 − t²)/(1 + t²)) for this t.
    pub tan_half: f64,
    /// s = sin of the point's angle.
    pub s: Q,
    /// c = cos of the point's angle.
    pub c: Q,
}

impl CirclePoint {
    /// The point of t = tan(α/2) rounded to f64, for α in degrees; `None` when t is
    /// not finite.
    pub fn near(alpha_deg: f64) -> Option<CirclePoint> {
        let t = (alpha_deg.to_radians() / 2.0).tan();
        let tq = Q(BigRational::from_float(t)?);
        let t2 = tq.clone() * &tq;
        let den = Q::one() + &t2;
        let s = (Q::from_int(2) * &tq).div(&den).ok()?;
        let c = (Q::one() - &t2).div(&den).ok()?;
        Some(CirclePoint { tan_half: t, s, c })
    }

    /// The point's angle in degrees, 2·atan t (in f64).
    pub fn alpha_deg(&self) -> f64 {
        (2.0 * self.tan_half.atan()).to_degrees()
    }
}

/// The array at the point: every entry of H evaluated at (s, c), a fixed array of the
/// same tower.
pub fn at_point(arr: &SensorArray, p: &CirclePoint) -> SensorArray {
    let (s, c) = (Surd::Rat(p.s.0.clone()), Surd::Rat(p.c.0.clone()));
    let rows: Vec<Vec<_>> = (0..arr.n())
        .map(|i| {
            (0..3)
                .map(|k| {
                    let v = arr.h.get(i, k).eval_at(&s, &c);
                    AlphaOver::scalar(Poly::constant(v))
                })
                .collect()
        })
        .collect();
    SensorArray {
        name: arr.name.clone(),
        sensors: arr.sensors.clone(),
        h: Matrix::from_rows(rows),
        tower: arr.tower.clone(),
    }
}

/// The rows of a fixed array as tower numbers.
fn rows(arr: &SensorArray) -> Vec<[Surd; 3]> {
    (0..arr.n())
        .map(|j| std::array::from_fn(|k| arr.h.get(j, k).parts()[0].coeff(0)))
        .collect()
}

/// The Gram weights 1/|hⱼ|² of a fixed array whose rows are not all unit, `None` when
/// they are (or a row is zero: then every set with it is of lower rank anyway).
pub fn unit_weights(arr: &SensorArray) -> Option<Vec<Surd>> {
    let l: Vec<Surd> = rows(arr)
        .iter()
        .map(|r| r[0].clone() * &r[0] + &(r[1].clone() * &r[1]) + &(r[2].clone() * &r[2]))
        .collect();
    if l.iter().all(|x| x.is_one()) {
        return None;
    }
    l.iter().map(|x| x.inv().ok()).collect()
}

/// √x of an exact x ≥ 0 in f64, with its bound.
fn sqrt_exact(x: &impl ToF64) -> Bounded {
    let v = x.to_f64();
    let b = x.f64_rel_error_bound();
    certify::sqrt_bound(v, v.abs() * b * (1.0 + b) * (1.0 + 1e-6))
}

/// The objective of the fixed exact array `arr` (Gram weights `weights`, `None`: 1),
/// with its failure sets in `table`, exactly and rounded with its bound (module docs).
pub fn value(
    objective: &Objective,
    table: &FailureTable,
    arr: &SensorArray,
    weights: Option<&[Surd]>,
) -> Option<Bounded> {
    let n = arr.n();
    let mut meter = WorkMeter::default();
    let sw = ExactSweep::new_metered(arr, weights, &mut meter).ok()??;
    // Σ E_T² over the sets `sets` visits, None where one of them is singular.
    let mut mean = |m: usize, count: u128, by_parts: Option<&[Vec<usize>]>| -> Option<Bounded> {
        let mut sums = SumsByDenominator::new(&sw);
        let mut singular = false;
        let mut visit = |_: &[usize], g: &crate::analyses::exact_sweep::Sym3Int| {
            let (det, tr) = sw.det_adj_trace(g);
            if sw.basis().is_zero(&det) {
                singular = true;
                return Ok(());
            }
            sums.add(det, tr, &mut meter)
        };
        match by_parts {
            None => sw.for_each(m, &mut visit).ok()?,
            Some(sets) => {
                for f in sets {
                    visit(f, &sw.gram_without(f)).ok()?;
                }
            }
        }
        if singular || count == 0 {
            return None;
        }
        let total = sums.total(&mut meter).ok()?.ok()?;
        Some(sqrt_exact(
            &total
                .div(&Surd::from_int(i64::try_from(count).ok()?))
                .ok()?,
        ))
    };
    combine(objective, n, &mut |t| match t {
        Term::Er(m) => mean(*m, binomial(n, *m), None),
        Term::Parts(m) => {
            let sets: Vec<Vec<usize>> = table
                .part_sets(*m)?
                .map(|s| s.iter().map(|&j| j as usize).collect())
                .collect();
            mean(*m, sets.len() as u128, Some(&sets))
        }
        Term::Parity => {
            if !(4..=EXACT_PARITY_MAX_N).contains(&n) {
                return None;
            }
            Some(sqrt_exact(&parity_cos2_in(&rows(arr))?))
        }
        Term::Worst(_) => None,
    })
}

/// The objective of a paper system (or an exact family) at the rational point near
/// `alpha_deg` (a fixed system as it is), exactly: (value with bound, the point).
pub fn system_value(
    objective: &Objective,
    table: &FailureTable,
    arr: &SensorArray,
    alpha_deg: Option<f64>,
) -> (Option<Bounded>, Option<CirclePoint>) {
    let point = alpha_deg
        .filter(|_| arr.is_parametric())
        .and_then(CirclePoint::near);
    let fixed = match &point {
        Some(p) => at_point(arr, p),
        None if arr.is_parametric() => return (None, None),
        None => arr.clone(),
    };
    let w = unit_weights(&fixed);
    (value(objective, table, &fixed, w.as_deref()), point)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The point is on the circle and near α.
    #[test]
    fn point_on_the_circle() {
        let p = CirclePoint::near(35.264389682754654).unwrap();
        assert!((p.s.clone() * &p.s + &(p.c.clone() * &p.c)).is_one());
        assert!((p.alpha_deg() - 35.264389682754654).abs() < 1e-12);
    }

    /// O6-2 (two orthogonal triads) exactly: G = 2I, E_R(6,0) = √(3/2); E_R(6,3) is
    /// undefined (the failure of both sensors of one axis is singular).
    #[test]
    fn orthogonal_six_exactly() {
        let arr = crate::array::system("O6-2").unwrap();
        let o = Objective::parse("er(0)").unwrap();
        let t = o.table(6, &[]).unwrap();
        let (v, p) = system_value(&o, &t, &arr, None);
        assert!(p.is_none());
        let (v, e) = v.unwrap();
        assert!((v - 1.5f64.sqrt()).abs() <= e && e < 1e-15, "{v} ± {e}");
        let o3 = Objective::parse("er(3)").unwrap();
        let t3 = o3.table(6, &[]).unwrap();
        assert_eq!(system_value(&o3, &t3, &arr, None).0, None);
    }
}
