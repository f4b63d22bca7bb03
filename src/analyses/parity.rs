//! Parity relations (Appendix 2): the parity space of an array, exactly,
//! and the paper's relations decided against it.
//!
//! With error-free outputs ω = H ω_x (eq 28), a vector v gives a relation
//! vᵀω = 0 for every body rate ω_x iff vᵀH = 0. The parity space
//! {v : vᵀH = 0} = ker Hᵀ has dimension n − rank H (n − 3 for the skewed
//! systems); its basis here is the null space of Hᵀ by Gauss–Jordan
//! elimination over the α-field K(u)(s, c) (generic α) or over the tower
//! (an exact α), with denominators cleared.
//!
//! A relation r holds at α iff the three components of rᵀH vanish there;
//! [`crate::algebra::alpha_zeros::common_zeros`] decides for which α in
//! (0°, 90°) exactly.

use crate::algebra::alpha_zeros::{common_zeros, AngleValue, Vanishing};
use crate::algebra::{
    linear, parse_surd, AlgebraError, Alpha, Field, Matrix, Poly, RatFunc, Result, Ring, Surd,
};
use crate::array::systems::{paper_env, system};
use crate::array::SensorArray;
use crate::paper::parity::{self as paper, ParityRelation};

/// Where the parity analysis is done.
#[derive(Clone, Debug, PartialEq)]
pub enum At {
    /// For α as a variable (the α-field).
    Generic,
    /// At sin²α = u, an exact expression in the syntax of the contract.
    U(String),
    /// At α in degrees, read at the precision typed (± half the last decimal): where an
    /// exact angle of a relation lies in that interval, everything is done exactly
    /// there; else relations by their f64 residual against its first-order size over
    /// the interval, basis and FDI at generic α.
    Degrees(f64),
}

/// H of an array over the α-field.
pub fn h_alpha(arr: &SensorArray) -> Matrix<Alpha<Surd>> {
    arr.h.map(|x| x.map(|p| RatFunc::poly(p.clone())))
}

/// H of an array at an exact angle (s = sin α, c = cos α in its tower).
pub fn h_at(arr: &SensorArray, s: &Surd, c: &Surd) -> Matrix<Surd> {
    arr.h.map(|x| x.eval_at(s, c))
}

/// The exact angle of `u_text` (0 < u < 1), with s, c adjoined to the array's tower.
pub fn angle(arr: &mut SensorArray, u_text: &str) -> Result<AngleValue> {
    let u = parse_surd(u_text, &mut arr.tower)?;
    AngleValue::from_u(&u, &mut arr.tower)
}

/// A basis of {v : vᵀH = 0}: the null space of Hᵀ (one vector per free
/// column, which is 1 there).
pub fn parity_basis<F: Field>(h: &Matrix<F>) -> Vec<Vec<F>> {
    linear::nullspace(&h.transpose())
}

/// The vector scaled by the least common multiple of the denominators of
/// its parts, so that every entry is a polynomial in u, s, c.
pub fn clear_denominators(v: &[Alpha<Surd>]) -> Vec<Alpha<Surd>> {
    let mut l = Poly::<Surd>::one();
    for x in v {
        for p in x.parts() {
            let d = p.denom();
            let g = l.gcd(d);
            l = (l * d).exact_div(&g).expect("the gcd divides");
        }
    }
    let k = Alpha::scalar(RatFunc::poly(l.monic()));
    v.iter().map(|x| x.clone() * &k).collect()
}

/// rᵀH, the three components that must vanish for the relation r to hold.
pub fn residual<F: Field>(h: &Matrix<F>, r: &[F]) -> Vec<F> {
    (0..h.cols())
        .map(|j| {
            (0..h.rows()).fold(F::zero(), |acc, i| {
                if r[i].is_zero() {
                    acc
                } else {
                    acc + &(r[i].clone() * h.get(i, j))
                }
            })
        })
        .collect()
}

/// A paper relation's coefficient vector over the α-field, in the array's
/// tower (5S: with β = 72°).
pub fn relation_vector(arr: &mut SensorArray, rel: &ParityRelation) -> Result<Vec<Alpha<Surd>>> {
    let mut env = paper_env(arr.tower.clone(), rel.system == "5S")?;
    let v = rel
        .coefficients
        .iter()
        .map(|t| env.eval_str(t))
        .collect::<Result<Vec<_>>>()?;
    arr.tower = env.tower;
    Ok(v)
}

/// Where a relation holds, for α in (0°, 90°).
#[derive(Clone, Debug)]
pub struct RelationCheck {
    /// Its name in the paper (`v`, `v1`, …).
    pub name: String,
    /// The coefficient vector, exactly (over the α-field).
    pub coefficients: Vec<Alpha<Surd>>,
    /// rᵀH.
    pub residual: Vec<Alpha<Surd>>,
    /// Identically, at finitely many α, or never.
    pub validity: Vanishing,
    /// Whether it holds at the report's exact α (`None` at generic α).
    pub holds_at_alpha: Option<bool>,
    /// At a typed angle with no exact angle of a relation in its interval: enclosures
    /// of the relative residual ‖rᵀĤ‖/‖r‖ at the typed decimal, and over the whole
    /// typed interval ([`super::parity_float::relation_residual_enclosure`]).
    pub residual_at_alpha: Option<ResidualAt>,
}

/// A relation's relative residual at a typed angle, enclosed.
#[derive(Clone, Copy, Debug)]
pub struct ResidualAt {
    /// ‖rᵀĤ‖/‖r‖ at α = the typed decimal (sin α, cos α enclosed from its π/180).
    pub at: crate::algebra::f64_interval::F64Interval,
    /// Its range over the typed interval α ± half a unit of the last decimal.
    pub over: crate::algebra::f64_interval::F64Interval,
}

/// Decides a paper relation against the array (which must be its system).
pub fn check_relation(arr: &mut SensorArray, rel: &ParityRelation) -> Result<RelationCheck> {
    let r = relation_vector(arr, rel)?;
    let res = residual(&h_alpha(arr), &r);
    let validity = common_zeros(&res, &mut arr.tower)?;
    Ok(RelationCheck {
        name: rel.name.to_string(),
        coefficients: r,
        residual: res,
        validity,
        holds_at_alpha: None,
        residual_at_alpha: None,
    })
}

/// The paper's relations of a system, decided (none for the systems the
/// appendix does not list).
pub fn check_relations(arr: &mut SensorArray) -> Result<Vec<RelationCheck>> {
    let name = arr.name.clone();
    paper::relations(&name)
        .map(|r| check_relation(arr, r))
        .collect()
}

/// Whether a relation holds at an exact angle.
pub fn holds_at(check: &RelationCheck, at: &AngleValue) -> Result<bool> {
    for x in &check.residual {
        if !x.eval_at(&at.s, &at.c)?.is_zero() {
            return Ok(false);
        }
    }
    Ok(true)
}

/// The rank of the relations valid at a place, against the dimension of the parity space.
#[derive(Clone, Debug)]
pub struct SpanCheck {
    /// Where: `generic α` or `sin²α = …`.
    pub place: String,
    /// The relations that hold there.
    pub relations: Vec<String>,
    /// Their rank.
    pub rank: usize,
    /// n − rank H there.
    pub dimension: usize,
}

impl SpanCheck {
    /// Whether the relations span the whole parity space.
    pub fn spans(&self) -> bool {
        self.rank == self.dimension
    }
}

/// Span of the relations valid identically (generic α) and, at each angle
/// where some relation holds only there, of all relations valid there.
pub fn span_checks(arr: &SensorArray, checks: &[RelationCheck]) -> Result<Vec<SpanCheck>> {
    let h = h_alpha(arr);
    let dim = arr.n() - linear::rank(&h);
    let generic: Vec<&RelationCheck> = checks
        .iter()
        .filter(|c| matches!(c.validity, Vanishing::Identically))
        .collect();
    let rows: Vec<Vec<Alpha<Surd>>> = generic.iter().map(|c| c.coefficients.clone()).collect();
    let rank = if rows.is_empty() {
        0
    } else {
        linear::rank(&Matrix::from_rows(rows))
    };
    let mut out = vec![SpanCheck {
        place: "generic α".into(),
        relations: generic.iter().map(|c| c.name.clone()).collect(),
        rank,
        dimension: dim,
    }];
    let mut points: Vec<AngleValue> = Vec::new();
    for c in checks {
        if let Vanishing::At(z) = &c.validity {
            for p in z {
                if !points.iter().any(|q| q.u == p.u) {
                    points.push(p.clone());
                }
            }
        }
    }
    for p in points {
        let hp = h_at(arr, &p.s, &p.c);
        let mut names = Vec::new();
        let mut rows = Vec::new();
        for c in checks {
            if holds_at(c, &p)? {
                names.push(c.name.clone());
                rows.push(
                    c.coefficients
                        .iter()
                        .map(|x| x.eval_at(&p.s, &p.c))
                        .collect::<Result<Vec<Surd>>>()?,
                );
            }
        }
        out.push(SpanCheck {
            place: format!(
                "sin²α = {} (α = {}°)",
                p.u,
                crate::numeric::certify::fmt_degrees(&p.degrees_enclosure, 6)
            ),
            relations: names,
            rank: linear::rank(&Matrix::from_rows(rows)),
            dimension: arr.n() - linear::rank(&hp),
        });
    }
    Ok(out)
}

/// Eq (3) re-derived from eq (1): the left null space of eq (1)'s matrix,
/// compared with the printed relation up to a nonzero factor.
#[derive(Clone, Debug)]
pub struct Eq3Check {
    /// Whether eq (1)'s matrix is H of 4S No1 (built from eqs (1)–(2) of §3).
    pub model_is_h: bool,
    /// The left null space of eq (1)'s matrix (denominators cleared).
    pub derived: Vec<Vec<Alpha<Surd>>>,
    /// The printed eq (3) coefficients.
    pub printed: Vec<Alpha<Surd>>,
    /// derived is one vector, proportional to printed.
    pub proportional: bool,
}

/// Eliminates ω_x1, ω_x2, ω_x3 from eq (1) and compares with eq (3).
pub fn eq3_check() -> Result<Eq3Check> {
    let mut arr = system("4S-1")?;
    let mut env = paper_env(arr.tower.clone(), false)?;
    let rows = paper::EQ1_MODEL_4S_1
        .iter()
        .map(|r| {
            r.iter()
                .map(|t| env.eval_str(t))
                .collect::<Result<Vec<_>>>()
        })
        .collect::<Result<Vec<_>>>()?;
    arr.tower = env.tower;
    let m = Matrix::from_rows(rows);
    let model_is_h = m == h_alpha(&arr);
    let derived: Vec<Vec<Alpha<Surd>>> = parity_basis(&m)
        .iter()
        .map(|v| clear_denominators(v))
        .collect();
    let printed = relation_vector(&mut arr, &paper::EQ3_4S_1)?;
    let proportional = derived.len() == 1 && linear::proportional(&derived[0], &printed);
    Ok(Eq3Check {
        model_is_h,
        derived,
        printed,
        proportional,
    })
}

/// The relations of a system each single failure moves: r_j ≠ 0 (for
/// relations valid identically or at `at`).
pub fn moved_relations(arr: &SensorArray, checks: &[RelationCheck]) -> Vec<(String, Vec<String>)> {
    arr.sensors
        .iter()
        .enumerate()
        .map(|(j, s)| {
            let names = checks
                .iter()
                .filter(|c| !matches!(c.validity, Vanishing::Never))
                .filter(|c| !c.coefficients[j].is_zero())
                .map(|c| c.name.clone())
                .collect();
            (s.clone(), names)
        })
        .collect()
}

/// An error of the toolkit itself (an exact result that disagrees with its
/// float cross-check): the message starts with "internal inconsistency".
pub fn internal(message: impl Into<String>) -> AlgebraError {
    AlgebraError::Domain {
        message: format!("internal inconsistency: {}", message.into()),
    }
}

/// Whether an error is an internal inconsistency (exit status 1), not bad input.
pub fn is_internal(e: &AlgebraError) -> bool {
    matches!(e, AlgebraError::Domain { message } if message.starts_with("internal inconsistency"))
}

pub use super::parity_report::{report, ColumnIndex, ParityReport};
