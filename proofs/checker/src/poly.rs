//! Polynomials in one variable over Q as dense coefficient vectors (index =
//! power, no trailing zeros), with the few operations the checks need:
//! ring operations, division with remainder, the derivative, Horner
//! evaluation, Sturm chains and their sign changes.

use crate::tower::Num;
use num_rational::BigRational as Q;
use num_traits::{One, Signed, Zero};

/// A polynomial over Q.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct QPoly(pub Vec<Q>);

impl QPoly {
    /// Drops trailing zeros.
    pub fn trim(mut self) -> QPoly {
        while self.0.last().is_some_and(|c| c.is_zero()) {
            self.0.pop();
        }
        self
    }
    /// A constant.
    pub fn constant(q: Q) -> QPoly {
        QPoly(vec![q]).trim()
    }
    /// Whether it is 0.
    pub fn is_zero(&self) -> bool {
        self.0.is_empty()
    }
    /// The degree (0 for constants and 0).
    pub fn degree(&self) -> usize {
        self.0.len().saturating_sub(1)
    }
    /// Sum.
    pub fn add(&self, o: &QPoly) -> QPoly {
        let n = self.0.len().max(o.0.len());
        QPoly(
            (0..n)
                .map(|i| {
                    self.0.get(i).cloned().unwrap_or_else(Q::zero)
                        + o.0.get(i).cloned().unwrap_or_else(Q::zero)
                })
                .collect(),
        )
        .trim()
    }
    /// Product by a rational.
    pub fn scale(&self, q: &Q) -> QPoly {
        QPoly(self.0.iter().map(|c| c * q).collect()).trim()
    }
    /// Difference.
    pub fn sub(&self, o: &QPoly) -> QPoly {
        self.add(&o.scale(&-Q::one()))
    }
    /// Product.
    pub fn mul(&self, o: &QPoly) -> QPoly {
        if self.is_zero() || o.is_zero() {
            return QPoly::default();
        }
        let mut r = vec![Q::zero(); self.0.len() + o.0.len() - 1];
        for (i, a) in self.0.iter().enumerate() {
            for (j, b) in o.0.iter().enumerate() {
                r[i + j] += a * b;
            }
        }
        QPoly(r).trim()
    }
    /// Quotient and remainder by a non-zero divisor.
    pub fn divrem(&self, d: &QPoly) -> (QPoly, QPoly) {
        let mut r = self.0.clone();
        let db = d.0.len() - 1;
        let lead = d.0.last().expect("non-zero divisor");
        let mut q = vec![Q::zero(); r.len().saturating_sub(db)];
        while r.len() > db {
            let k = r.len() - 1 - db;
            let c = r.last().expect("non-empty") / lead;
            for (i, x) in d.0.iter().enumerate() {
                r[k + i] -= &c * x;
            }
            q[k] = c;
            r.pop();
        }
        (QPoly(q).trim(), QPoly(r).trim())
    }
    /// The derivative.
    pub fn derivative(&self) -> QPoly {
        QPoly(
            self.0
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| c * Q::from_integer((k as i64).into()))
                .collect(),
        )
        .trim()
    }
    /// p(x) at a rational.
    pub fn eval(&self, x: &Q) -> Q {
        self.0.iter().rev().fold(Q::zero(), |acc, c| acc * x + c)
    }
    /// p(x) at a number of the tower.
    pub fn eval_num(&self, x: &Num) -> Num {
        self.0.iter().rev().fold(Num::default(), |acc, c| {
            acc.mul(x).add(&Num::rat(c.clone()))
        })
    }
    /// The sign of p(x) at a rational.
    pub fn sign_at(&self, x: &Q) -> i32 {
        let v = self.eval(x);
        if v.is_zero() {
            0
        } else if v.is_positive() {
            1
        } else {
            -1
        }
    }
}

/// The Sturm chain p, p′, −rem(p, p′), …, down to the last non-zero remainder.
pub fn sturm_chain(p: &QPoly) -> Vec<QPoly> {
    let mut seq = vec![p.clone(), p.derivative()];
    while !seq.last().expect("two").is_zero() {
        let n = seq.len();
        let r = seq[n - 2].divrem(&seq[n - 1]).1.scale(&-Q::one());
        seq.push(r);
    }
    seq.pop();
    seq
}

/// Sign changes of a chain at x, zeros skipped.
pub fn sign_changes(chain: &[QPoly], x: &Q) -> usize {
    let s: Vec<i32> = chain
        .iter()
        .map(|p| p.sign_at(x))
        .filter(|&v| v != 0)
        .collect();
    s.windows(2).filter(|w| w[0] != w[1]).count()
}

/// The monic greatest common divisor (Euclid).
pub fn gcd(a: &QPoly, b: &QPoly) -> QPoly {
    let (mut a, mut b) = (a.clone(), b.clone());
    while !b.is_zero() {
        let r = a.divrem(&b).1;
        a = b;
        b = r;
    }
    match a.0.last() {
        Some(l) => a.scale(&(Q::one() / l)),
        None => a,
    }
}

/// Distinct roots in the open interval (0, 1), by Sturm's theorem: V(0) − V(1)
/// counts those in (0, 1], less one when 1 is a root.
pub fn roots_in_unit(p: &QPoly) -> usize {
    if p.is_zero() {
        return usize::MAX;
    }
    let ch = sturm_chain(p);
    let n = sign_changes(&ch, &Q::zero()) - sign_changes(&ch, &Q::one());
    n - usize::from(p.eval(&Q::one()).is_zero())
}

/// The constant sign of p on (0, 1) away from its roots, or None when p
/// changes sign there. Yun's square-free factorisation p = c·Π f_i^i: p changes
/// sign exactly at the roots of the f_i of odd i.
pub fn sign_on_unit(p: &QPoly) -> Option<i32> {
    if p.is_zero() {
        return None;
    }
    let a0 = gcd(p, &p.derivative());
    let mut b = p.divrem(&a0).0;
    let mut d = p.derivative().divrem(&a0).0.sub(&b.derivative());
    let mut i = 1;
    while b.degree() > 0 {
        let a = gcd(&b, &d);
        if i % 2 == 1 && roots_in_unit(&a) > 0 {
            return None;
        }
        let nb = b.divrem(&a).0;
        d = d.divrem(&a).0.sub(&nb.derivative());
        b = nb;
        i += 1;
    }
    (2..).find_map(|k: i64| {
        let x = Q::new(1.into(), k.into());
        let v = p.sign_at(&x);
        (v != 0).then_some(v)
    })
}
