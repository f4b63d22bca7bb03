//! Dense polynomials in one variable over any [`Ring`], canonical: no
//! trailing zero coefficients, so the zero polynomial is the empty vector
//! and equality is structural.

use super::error::{AlgebraError, Result};
use super::field::{Field, Ring};
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// `c[0] + c[1]·x + … + c[d]·x^d` with `c[d] ≠ 0`.
///
/// # Examples
/// ```
/// use redimu::algebra::{Poly, Q};
/// let p = Poly::from_ints(&[-1, 0, 1]); // x² − 1
/// let q = Poly::from_ints(&[1, 1]);     // x + 1
/// assert_eq!(p.gcd(&q).to_string(), "x + 1");
/// assert_eq!(p.eval(&Q::int(3)), Q::int(8));
/// ```
#[derive(Clone, PartialEq, Eq, Debug, Hash)]
pub struct Poly<F> {
    c: Vec<F>,
}

impl<F: Ring> Poly<F> {
    /// From coefficients, lowest degree first; trailing zeros are dropped.
    pub fn new(mut c: Vec<F>) -> Self {
        while c.last().is_some_and(|x| x.is_zero()) {
            c.pop();
        }
        Poly { c }
    }
    /// From integer coefficients, lowest degree first.
    pub fn from_ints(c: &[i64]) -> Self {
        Poly::new(c.iter().map(|&n| F::from_int(n)).collect())
    }
    /// The zero polynomial.
    pub fn zero() -> Self {
        Poly { c: Vec::new() }
    }
    /// The constant `a`.
    pub fn constant(a: F) -> Self {
        Poly::new(vec![a])
    }
    /// The variable x.
    pub fn x() -> Self {
        Poly::new(vec![F::zero(), F::one()])
    }
    /// `a·x^k`.
    pub fn monomial(a: F, k: usize) -> Self {
        let mut c = vec![F::zero(); k];
        c.push(a);
        Poly::new(c)
    }
    /// The coefficients, lowest degree first.
    pub fn coeffs(&self) -> &[F] {
        &self.c
    }
    /// The coefficient of x^k (zero past the degree).
    pub fn coeff(&self, k: usize) -> F {
        self.c.get(k).cloned().unwrap_or_else(F::zero)
    }
    /// The degree; `None` for the zero polynomial.
    pub fn degree(&self) -> Option<usize> {
        self.c.len().checked_sub(1)
    }
    /// Exact zero test.
    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }
    /// The leading coefficient; `None` for zero.
    pub fn lead(&self) -> Option<&F> {
        self.c.last()
    }
    /// Whether the polynomial is a constant (zero included).
    pub fn is_constant(&self) -> bool {
        self.c.len() <= 1
    }
    /// `a·p`.
    pub fn scale(&self, a: &F) -> Self {
        Poly::new(self.c.iter().map(|x| x.clone() * a).collect())
    }
    /// p(x) by Horner's rule.
    pub fn eval(&self, x: &F) -> F {
        let mut acc = F::zero();
        for a in self.c.iter().rev() {
            acc = acc * x + a;
        }
        acc
    }
    /// p(x) for `x` in a ring `R` that the coefficients map into.
    pub fn eval_in<R: Ring>(&self, x: &R, embed: impl Fn(&F) -> R) -> R {
        let mut acc = R::zero();
        for a in self.c.iter().rev() {
            acc = acc * x + &embed(a);
        }
        acc
    }
    /// The polynomial with every coefficient mapped.
    pub fn map<G: Ring>(&self, f: impl Fn(&F) -> G) -> Poly<G> {
        Poly::new(self.c.iter().map(f).collect())
    }
    /// p(q(x)).
    pub fn compose(&self, q: &Poly<F>) -> Poly<F> {
        let mut acc = Poly::zero();
        for a in self.c.iter().rev() {
            acc = acc * q + &Poly::constant(a.clone());
        }
        acc
    }
    /// dp/dx.
    pub fn derivative(&self) -> Poly<F> {
        Poly::new(
            self.c
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, a)| a.clone() * &F::from_int(k as i64))
                .collect(),
        )
    }
    /// Prints with the given variable name, highest degree first.
    pub fn fmt_var(&self, var: &str) -> String {
        if self.c.is_empty() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (k, a) in self.c.iter().enumerate().rev() {
            if a.is_zero() {
                continue;
            }
            let s = a.to_string();
            let compound = s[1..].contains(" + ") || s[1..].contains(" - ");
            let (neg, mag) = if !compound && s.starts_with('-') {
                (true, s[1..].to_string())
            } else if compound {
                (false, format!("({s})"))
            } else {
                (false, s)
            };
            if out.is_empty() {
                if neg {
                    out.push('-');
                }
            } else {
                out.push_str(if neg { " - " } else { " + " });
            }
            let power = match k {
                0 => String::new(),
                1 => var.to_string(),
                _ => format!("{var}^{k}"),
            };
            if k == 0 {
                out.push_str(&mag);
            } else if mag == "1" {
                out.push_str(&power);
            } else {
                out.push_str(&mag);
                out.push('*');
                out.push_str(&power);
            }
        }
        out
    }
}

impl<F: Field> Poly<F> {
    /// `(q, r)` with `self = q·d + r` and `deg r < deg d`.
    pub fn divrem(&self, d: &Poly<F>) -> Result<(Poly<F>, Poly<F>)> {
        let Some(dd) = d.degree() else {
            return Err(AlgebraError::DivisionByZero {
                what: "polynomial division",
            });
        };
        let lead_inv = d.c[dd].inv()?;
        let mut r = self.c.clone();
        let n = self.c.len();
        if n <= dd {
            return Ok((Poly::zero(), self.clone()));
        }
        let mut q = vec![F::zero(); n - dd];
        for k in (dd..n).rev() {
            if r[k].is_zero() {
                continue;
            }
            let t = r[k].clone() * &lead_inv;
            for (j, dj) in d.c.iter().enumerate() {
                r[k - dd + j] = r[k - dd + j].clone() - &(t.clone() * dj);
            }
            q[k - dd] = t;
        }
        r.truncate(dd);
        Ok((Poly::new(q), Poly::new(r)))
    }
    /// The quotient of an exact division (an error if it is not exact).
    pub fn exact_div(&self, d: &Poly<F>) -> Result<Poly<F>> {
        let (q, r) = self.divrem(d)?;
        if r.is_zero() {
            Ok(q)
        } else {
            Err(AlgebraError::Domain {
                message: "polynomial division is not exact".into(),
            })
        }
    }
    /// The monic associate; zero stays zero.
    pub fn monic(&self) -> Poly<F> {
        match self.lead() {
            None => Poly::zero(),
            Some(l) => match l.inv() {
                Ok(li) => self.scale(&li),
                Err(_) => self.clone(),
            },
        }
    }
    /// The monic greatest common divisor (zero only when both are zero).
    pub fn gcd(&self, other: &Poly<F>) -> Poly<F> {
        let (mut a, mut b) = (self.clone(), other.clone());
        while !b.is_zero() {
            let r = match F::chain_rem(a.coeffs(), b.coeffs()) {
                Some(c) => Poly::new(c),
                None => a.divrem(&b).expect("b is nonzero").1.monic(),
            };
            a = b;
            b = r;
        }
        a.monic()
    }
    /// `(g, s, t)` with `g = s·self + t·other` monic: the cofactors are a
    /// certificate that `g` is a common combination.
    pub fn xgcd(&self, other: &Poly<F>) -> (Poly<F>, Poly<F>, Poly<F>) {
        let (mut r0, mut r1) = (self.clone(), other.clone());
        let (mut s0, mut s1) = (Poly::constant(F::one()), Poly::zero());
        let (mut t0, mut t1) = (Poly::zero(), Poly::constant(F::one()));
        while !r1.is_zero() {
            let (q, r) = r0.divrem(&r1).expect("r1 is nonzero");
            let s = s0 - &(q.clone() * &s1);
            let t = t0 - &(q * &t1);
            (r0, r1) = (r1, r);
            (s0, s1) = (s1, s);
            (t0, t1) = (t1, t);
        }
        match r0.lead().map(|l| l.inv()) {
            Some(Ok(li)) => (r0.scale(&li), s0.scale(&li), t0.scale(&li)),
            _ => (r0, s0, t0),
        }
    }
    /// Yun's square-free decomposition: `[(a₁,1), (a₂,2), …]` with
    /// `self = lc · Π aᵢ^i`, each aᵢ monic, square-free and coprime to the
    /// others; factors equal to 1 are left out.
    pub fn squarefree_decomposition(&self) -> Vec<(Poly<F>, u32)> {
        let mut out = Vec::new();
        if self.is_constant() {
            return out;
        }
        let f = self.monic();
        let fp = f.derivative();
        let a = f.gcd(&fp);
        let mut b = f.exact_div(&a).expect("gcd divides");
        let mut c = fp.exact_div(&a).expect("gcd divides");
        let mut d = c - &b.derivative();
        let mut i = 1;
        loop {
            let ai = b.gcd(&d);
            b = b.exact_div(&ai).expect("gcd divides");
            if !ai.is_constant() {
                out.push((ai.clone(), i));
            }
            if b.is_constant() {
                break;
            }
            c = d.exact_div(&ai).expect("gcd divides");
            d = c - &b.derivative();
            i += 1;
        }
        out
    }
    /// The square-free part: the product of the distinct monic irreducible factors.
    pub fn squarefree_part(&self) -> Poly<F> {
        if self.is_constant() {
            return Poly::constant(F::one());
        }
        self.exact_div(&self.gcd(&self.derivative()))
            .expect("gcd divides")
            .monic()
    }
}

impl<'a, F: Ring> Add<&'a Poly<F>> for Poly<F> {
    type Output = Poly<F>;
    fn add(self, o: &'a Poly<F>) -> Poly<F> {
        let mut c = self.c;
        if c.len() < o.c.len() {
            c.resize(o.c.len(), F::zero());
        }
        for (x, y) in c.iter_mut().zip(&o.c) {
            *x = x.clone() + y;
        }
        Poly::new(c)
    }
}
impl<'a, F: Ring> Sub<&'a Poly<F>> for Poly<F> {
    type Output = Poly<F>;
    fn sub(self, o: &'a Poly<F>) -> Poly<F> {
        let mut c = self.c;
        if c.len() < o.c.len() {
            c.resize(o.c.len(), F::zero());
        }
        for (x, y) in c.iter_mut().zip(&o.c) {
            *x = x.clone() - y;
        }
        Poly::new(c)
    }
}
impl<'a, F: Ring> Mul<&'a Poly<F>> for Poly<F> {
    type Output = Poly<F>;
    fn mul(self, o: &'a Poly<F>) -> Poly<F> {
        if self.c.is_empty() || o.c.is_empty() {
            return Poly::zero();
        }
        let mut c = vec![F::zero(); self.c.len() + o.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in o.c.iter().enumerate() {
                if !b.is_zero() {
                    c[i + j] = c[i + j].clone() + &(a.clone() * b);
                }
            }
        }
        Poly::new(c)
    }
}
impl<F: Ring> Neg for Poly<F> {
    type Output = Poly<F>;
    fn neg(self) -> Poly<F> {
        Poly {
            c: self.c.into_iter().map(|a| -a).collect(),
        }
    }
}

impl<F: Ring> fmt::Display for Poly<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.fmt_var("x"))
    }
}

/// Polynomials form a ring; their Display uses the variable x.
impl<F: Ring> Ring for Poly<F> {
    fn zero() -> Self {
        Poly::zero()
    }
    fn one() -> Self {
        Poly::constant(F::one())
    }
    fn is_zero(&self) -> bool {
        self.c.is_empty()
    }
    fn from_int(n: i64) -> Self {
        Poly::constant(F::from_int(n))
    }
    fn from_rational(q: &num_rational::BigRational) -> Self {
        Poly::constant(F::from_rational(q))
    }
}
