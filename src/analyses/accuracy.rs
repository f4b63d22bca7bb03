//! The error of an array with and without failures (§6, eqs 38–55).
//!
//! With unit sensor errors (eq 56), the covariance of the least-squares
//! estimate is M Mᵀ = (HᵀH)⁻¹, so
//!
//! E_xi² = Σⱼ M_ij² = [(HᵀH)⁻¹]_ii = adj(G)_ii / det G,  G = HᵀH (eqs 38–40),
//! E_T² = tr (HᵀH)⁻¹ = tr adj(G) / det G (eq 45),
//! E_R(n,m)² = mean over the C(n,m) failure sets S of E_T(S)² (eqs 47–55).
//!
//! The adjugate and determinant are division-free, so over the α-ring the
//! work stays in K[u][s, c] until one division per failure set. With
//! per-sensor error variances σⱼ², G = Σ hⱼhⱼᵀ/σⱼ² (weighted least squares).

use crate::algebra::{
    expr::ratfunc_to_q, AlgebraError, Alpha, AlphaPoly, Field, Matrix, RatFunc, Result, Ring, Surd,
    Q,
};
use crate::array::failure_sets::{binomial, combinations, survivors};

/// A ring in which H is written, with the field its errors live in.
pub trait GramRing: Ring {
    /// Where E_x², E_T² live (fractions of the ring).
    type Frac: Field;
    /// The embedding into the fraction field.
    fn to_frac(&self) -> Self::Frac;
}

impl GramRing for AlphaPoly<Surd> {
    type Frac = Alpha<Surd>;
    fn to_frac(&self) -> Alpha<Surd> {
        self.map(|p| RatFunc::poly(p.clone()))
    }
}
impl GramRing for Surd {
    type Frac = Surd;
    fn to_frac(&self) -> Surd {
        self.clone()
    }
}
impl GramRing for Q {
    type Frac = Q;
    fn to_frac(&self) -> Q {
        self.clone()
    }
}
impl GramRing for f64 {
    type Frac = f64;
    fn to_frac(&self) -> f64 {
        *self
    }
}

/// The errors of one set of working sensors.
#[derive(Clone, Debug)]
pub struct SetErrors<F> {
    /// The failed sensors (indices into the array).
    pub failed: Vec<usize>,
    /// E_x1², E_x2², E_x3².
    pub ex2: [F; 3],
    /// E_T² = E_x1² + E_x2² + E_x3².
    pub et2: F,
}

/// det G and adj G for G = H_Sᵀ H_S, S the rows `keep`.
pub fn gram_parts<T: GramRing>(h: &Matrix<T>, keep: &[usize]) -> (T, Matrix<T>) {
    let g = h.select_rows(keep).gram();
    (g.det(), g.adjugate())
}

/// E_x² and E_T² of the array with the sensors `failed` removed; an error
/// when the rest do not span three axes (identically, over the α-ring).
pub fn set_errors<T: GramRing>(h: &Matrix<T>, failed: &[usize]) -> Result<SetErrors<T::Frac>> {
    let keep = survivors(h.rows(), failed);
    let (det, adj) = gram_parts(h, &keep);
    if det.is_zero() {
        return Err(AlgebraError::Domain {
            message: format!("the sensors left after losing {failed:?} do not span three axes"),
        });
    }
    let di = det.to_frac().inv()?;
    let ex2 = [0, 1, 2].map(|i| adj.get(i, i).to_frac() * &di);
    let et2 = ex2[0].clone() + &ex2[1] + &ex2[2];
    Ok(SetErrors {
        failed: failed.to_vec(),
        ex2,
        et2,
    })
}

/// Every failure set of size m with its errors, in lexicographic order.
pub fn all_set_errors<T: GramRing>(h: &Matrix<T>, m: usize) -> Result<Vec<SetErrors<T::Frac>>> {
    combinations(h.rows(), m)
        .map(|f| set_errors(h, &f))
        .collect()
}

/// E_R(n,m)² = (1/C(n,m)) Σ_S E_T(S)² (eqs 47–55).
pub fn er2<T: GramRing>(h: &Matrix<T>, m: usize) -> Result<T::Frac> {
    let sets = all_set_errors(h, m)?;
    let mut acc = <T::Frac as Ring>::zero();
    for s in &sets {
        acc = acc + &s.et2;
    }
    let k = binomial(h.rows(), m);
    acc.div(&<T::Frac as Ring>::from_int(k as i64))
}

/// An α-ring value that must be a function of u with rational
/// coefficients, as such (an error naming `what` otherwise).
pub fn as_rational_function(x: &Alpha<Surd>, what: &str) -> Result<RatFunc<Q>> {
    let f = x.to_even().ok_or_else(|| AlgebraError::Domain {
        message: format!("{what} depends on the signs of sin α and cos α: {x}"),
    })?;
    ratfunc_to_q(&f).map_err(|e| AlgebraError::Domain {
        message: format!("{what} has irrational coefficients: {e}"),
    })
}
