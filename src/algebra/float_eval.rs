//! Float evaluation of exact objects: for cross-checks and figures only,
//! never for a verdict.

use super::alpha::AlphaPoly;
use super::field::{Field, ToF64};
use super::poly::Poly;
use super::ratfunc::RatFunc;

impl<F: ToF64 + super::field::Ring> Poly<F> {
    /// p(x) in f64 (Horner on the f64 coefficients).
    pub fn eval_f64(&self, x: f64) -> f64 {
        self.coeffs()
            .iter()
            .rev()
            .fold(0.0, |acc, c| acc * x + c.to_f64())
    }
}

impl<F: ToF64 + Field> RatFunc<F> {
    /// f(x) in f64.
    pub fn eval_f64(&self, x: f64) -> f64 {
        self.numer().eval_f64(x) / self.denom().eval_f64(x)
    }
}

impl<F: ToF64 + Field> AlphaPoly<F> {
    /// The value at α (radians) in f64.
    pub fn eval_alpha_f64(&self, alpha: f64) -> f64 {
        let (s, c) = alpha.sin_cos();
        let u = s * s;
        let p = self.parts();
        p[0].eval_f64(u) + p[1].eval_f64(u) * s + p[2].eval_f64(u) * c + p[3].eval_f64(u) * s * c
    }
}
