//! A sensor array: named sensors and the matrix H whose rows are their
//! input axes (eq 28), over the α-ring so that one type serves the fixed
//! arrays and the one-parameter families alike.

use crate::algebra::budget::WorkMeter;
use crate::algebra::expr::parse_alpha_with;
use crate::algebra::{
    parse_alpha, AlgebraError, Alpha, AlphaPoly, Matrix, Poly, RatFunc, Result, Ring, Surd, Tower,
};

/// An exact array: row j of `h` is the unit input axis of sensor j in body
/// axes x1, x2, x3, as a polynomial in s = sin α, c = cos α.
#[derive(Clone, Debug)]
pub struct SensorArray {
    /// A name for reports (`4S-2`, or the file's).
    pub name: String,
    /// Sensor names in order.
    pub sensors: Vec<String>,
    /// H, n × 3.
    pub h: Matrix<AlphaPoly<Surd>>,
    /// The tower that holds every constant of `h`.
    pub tower: Tower,
}

impl SensorArray {
    /// The number of sensors n.
    pub fn n(&self) -> usize {
        self.h.rows()
    }
    /// Whether some entry depends on α.
    pub fn is_parametric(&self) -> bool {
        (0..self.n()).any(|i| (0..3).any(|j| !self.h.get(i, j).is_constant()))
    }
    /// The index of a sensor by name.
    pub fn index(&self, name: &str) -> Option<usize> {
        self.sensors.iter().position(|s| s == name)
    }
    /// H in f64 at α (radians), one row a sensor.
    pub fn h_f64(&self, alpha: f64) -> Vec<[f64; 3]> {
        (0..self.n())
            .map(|i| [0, 1, 2].map(|j| self.h.get(i, j).eval_alpha_f64(alpha)))
            .collect()
    }
    /// The rows of a fixed array in f64, each divided exactly by its entry of
    /// largest magnitude before it is rounded, so that f64 holds the direction
    /// whatever the size of the entries (a 400-digit entry overflows f64;
    /// its row scaled this way has entries in [−1, 1]). `None` for a
    /// parametric array.
    pub fn scaled_rows_f64(&self) -> Option<Vec<[f64; 3]>> {
        use crate::algebra::{Field, OrderedField, ToF64};
        if self.is_parametric() {
            return None;
        }
        let mut out = Vec::with_capacity(self.n());
        for i in 0..self.n() {
            let row: [Surd; 3] = std::array::from_fn(|k| self.h.get(i, k).parts()[0].coeff(0));
            let abs = |x: &Surd| {
                if x.signum() < 0 {
                    -x.clone()
                } else {
                    x.clone()
                }
            };
            let big = row.iter().map(abs).fold(Surd::zero(), |m, x| {
                if x.cmp_exact(&m) == std::cmp::Ordering::Greater {
                    x
                } else {
                    m
                }
            });
            let k = big.inv().ok()?;
            out.push(row.map(|x| (x * &k).to_f64()));
        }
        Some(out)
    }
    /// The squared length of each axis, hᵢ·hᵢ.
    pub fn squared_lengths(&self) -> Vec<AlphaPoly<Surd>> {
        (0..self.n())
            .map(|i| {
                let r = self.h.row(i);
                r.iter()
                    .fold(AlphaPoly::zero(), |acc, x| acc + &(x.clone() * x))
            })
            .collect()
    }
    /// The dot product of two axes.
    pub fn dot(&self, i: usize, j: usize) -> AlphaPoly<Surd> {
        let (a, b) = (self.h.row(i), self.h.row(j));
        a.iter()
            .zip(b)
            .fold(AlphaPoly::zero(), |acc, (x, y)| acc + &(x.clone() * y))
    }
}

/// An α-field value whose parts are polynomials in u, as an [`AlphaPoly`].
pub fn to_alpha_poly(x: &Alpha<Surd>) -> Option<AlphaPoly<Surd>> {
    let conv = |f: &RatFunc<Surd>| -> Option<Poly<Surd>> {
        if !f.is_poly() {
            return None;
        }
        use crate::algebra::Field;
        let k = f.denom().coeff(0).inv().ok()?;
        Some(f.numer().scale(&k))
    };
    let p = x.parts();
    Some(AlphaPoly::new(
        conv(&p[0])?,
        conv(&p[1])?,
        conv(&p[2])?,
        conv(&p[3])?,
    ))
}

/// Parses an axis entry in s, c, u into the α-ring over `tower`.
pub fn parse_entry(text: &str, tower: &mut Tower) -> Result<AlphaPoly<Surd>> {
    let x = parse_alpha(text, tower)?;
    as_entry(text, &x)
}

/// [`parse_entry`], each operation charged to `meter` before it runs
/// ([`WorkMeter::check_entry_ops`]): a refusal is an error at its column.
pub fn parse_entry_metered(
    text: &str,
    tower: &mut Tower,
    meter: &mut WorkMeter,
) -> Result<AlphaPoly<Surd>> {
    let x = parse_alpha_with(text, tower, Some(meter))?;
    as_entry(text, &x)
}

fn as_entry(text: &str, x: &Alpha<Surd>) -> Result<AlphaPoly<Surd>> {
    to_alpha_poly(x).ok_or_else(|| AlgebraError::Domain {
        message: format!("'{text}' is not a polynomial in sin α and cos α"),
    })
}
