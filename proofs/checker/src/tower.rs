//! Real numbers of a tower of square roots over Q, written plainly.
//!
//! A number is a sum `Σ q_S · Π_{i∈S} g_i` over sets S of generators, with
//! rational q_S. Generator g_i is `√r_i`, r_i > 0 a number built from the
//! generators before it, so a product of two monomials folds back with
//! `g_i · g_i = r_i`. Generators live in a per-thread list ([`sqrt`] adds them).
//!
//! Nothing relies on the generators being independent: a number whose
//! coefficients are all zero is zero; any other number is called non-zero only
//! when a rational interval that encloses it (from enclosures of every √)
//! excludes 0 ([`Num::sign`]). A number that cannot be separated from 0 is an
//! error, never a guess.

use num_bigint::{BigInt, Sign};
use num_rational::BigRational as Q;
use num_traits::{One, Signed, Zero};
use std::cell::RefCell;
use std::collections::BTreeMap;

/// A number of the tower: coefficient by set of generators (bit i = g_i).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Num {
    terms: BTreeMap<u32, Q>,
}

thread_local! {
    /// The radicands r_i of the generators g_i = √r_i.
    static GENS: RefCell<Vec<Num>> = const { RefCell::new(Vec::new()) };
}

fn radicand(i: u32) -> Num {
    GENS.with(|g| g.borrow()[i as usize].clone())
}

/// A closed rational interval [lo, hi].
#[derive(Clone, Debug)]
pub struct Iv {
    /// Lower end.
    pub lo: Q,
    /// Upper end.
    pub hi: Q,
}

impl Iv {
    fn point(q: Q) -> Iv {
        Iv {
            lo: q.clone(),
            hi: q,
        }
    }
    fn add(&self, o: &Iv) -> Iv {
        Iv {
            lo: &self.lo + &o.lo,
            hi: &self.hi + &o.hi,
        }
    }
    fn mul(&self, o: &Iv) -> Iv {
        let p = [
            &self.lo * &o.lo,
            &self.lo * &o.hi,
            &self.hi * &o.lo,
            &self.hi * &o.hi,
        ];
        let lo = p.iter().min().expect("four").clone();
        let hi = p.iter().max().expect("four").clone();
        Iv { lo, hi }
    }
}

/// ⌊√n⌋ of a non-negative integer.
fn isqrt(n: &BigInt) -> BigInt {
    if n.sign() != Sign::Plus {
        BigInt::zero()
    } else {
        n.sqrt()
    }
}

/// An enclosure of √x for x in `iv`, with 2^-bits resolution.
fn sqrt_iv(iv: &Iv, bits: u32) -> Result<Iv, String> {
    if iv.hi.is_negative() {
        return Err("square root of a negative number".into());
    }
    let scale = BigInt::one() << (2 * bits);
    let den = Q::from_integer(BigInt::one() << bits);
    let lo_n = (&iv.lo * Q::from_integer(scale.clone()))
        .floor()
        .to_integer();
    let hi_n = (&iv.hi * Q::from_integer(scale)).ceil().to_integer();
    Ok(Iv {
        lo: Q::from_integer(isqrt(&lo_n)) / &den,
        hi: Q::from_integer(isqrt(&hi_n) + 1) / &den,
    })
}

fn bits_of(mut m: u32) -> impl Iterator<Item = u32> {
    std::iter::from_fn(move || {
        if m == 0 {
            None
        } else {
            let i = m.trailing_zeros();
            m &= m - 1;
            Some(i)
        }
    })
}

impl Num {
    /// A rational.
    pub fn rat(q: Q) -> Num {
        let mut terms = BTreeMap::new();
        if !q.is_zero() {
            terms.insert(0, q);
        }
        Num { terms }
    }
    /// An integer.
    pub fn int(k: i64) -> Num {
        Num::rat(Q::from_integer(k.into()))
    }
    /// Whether every coefficient is zero (then the number is 0).
    pub fn is_structurally_zero(&self) -> bool {
        self.terms.is_empty()
    }
    /// The rational, when no generator occurs.
    pub fn as_rat(&self) -> Option<Q> {
        match self.terms.len() {
            0 => Some(Q::zero()),
            1 => self.terms.get(&0).cloned(),
            _ => None,
        }
    }
    fn mono(mask: u32, q: Q) -> Num {
        let mut terms = BTreeMap::new();
        if !q.is_zero() {
            terms.insert(mask, q);
        }
        Num { terms }
    }
    fn add_term(&mut self, mask: u32, q: Q) {
        let e = self.terms.entry(mask).or_insert_with(Q::zero);
        *e += q;
        if e.is_zero() {
            self.terms.remove(&mask);
        }
    }
    /// Sum.
    pub fn add(&self, o: &Num) -> Num {
        let mut r = self.clone();
        for (m, q) in &o.terms {
            r.add_term(*m, q.clone());
        }
        r
    }
    /// Negation.
    pub fn neg(&self) -> Num {
        Num {
            terms: self.terms.iter().map(|(m, q)| (*m, -q)).collect(),
        }
    }
    /// Difference.
    pub fn sub(&self, o: &Num) -> Num {
        self.add(&o.neg())
    }
    /// Product by a rational.
    pub fn scale(&self, q: &Q) -> Num {
        if q.is_zero() {
            return Num::default();
        }
        Num {
            terms: self.terms.iter().map(|(m, c)| (*m, c * q)).collect(),
        }
    }
    /// Product: monomials multiply, g_i·g_i = r_i.
    pub fn mul(&self, o: &Num) -> Num {
        let mut r = Num::default();
        for (ma, qa) in &self.terms {
            for (mb, qb) in &o.terms {
                let mut p = Num::mono(ma ^ mb, qa * qb);
                for i in bits_of(ma & mb) {
                    p = p.mul(&radicand(i));
                }
                r = r.add(&p);
            }
        }
        r
    }
    /// The inverse, by conjugation on the highest generator:
    /// (a + b·g)⁻¹ = (a − b·g)/(a² − b²·r).
    pub fn inv(&self) -> Result<Num, String> {
        let Some(top) = self.terms.keys().map(|m| 32 - m.leading_zeros()).max() else {
            return Err("division by zero".into());
        };
        if top == 0 {
            let q = self.as_rat().expect("rational");
            return Ok(Num::rat(Q::one() / q));
        }
        let k = top - 1;
        let bit = 1u32 << k;
        let mut a = Num::default();
        let mut b = Num::default();
        for (m, q) in &self.terms {
            if m & bit != 0 {
                b.add_term(m & !bit, q.clone());
            } else {
                a.add_term(*m, q.clone());
            }
        }
        let norm = a.mul(&a).sub(&b.mul(&b).mul(&radicand(k)));
        if norm.is_zero()? {
            return Err("division by zero".into());
        }
        let conj = a.sub(&b.mul(&Num::mono(bit, Q::one())));
        Ok(conj.mul(&norm.inv()?))
    }
    /// An enclosure of the number, every √ to 2^-bits.
    pub fn enclose(&self, bits: u32) -> Result<Iv, String> {
        let n = GENS.with(|g| g.borrow().len());
        let mut gens: Vec<Iv> = Vec::with_capacity(n);
        for i in 0..n {
            let r = radicand(i as u32).enclose_with(&gens)?;
            gens.push(sqrt_iv(&r, bits)?);
        }
        self.enclose_with(&gens)
    }
    fn enclose_with(&self, gens: &[Iv]) -> Result<Iv, String> {
        let mut acc = Iv::point(Q::zero());
        for (m, q) in &self.terms {
            let mut t = Iv::point(q.clone());
            for i in bits_of(*m) {
                t = t.mul(gens.get(i as usize).ok_or("generator out of order")?);
            }
            acc = acc.add(&t);
        }
        Ok(acc)
    }
    /// The exact sign: 0 when every coefficient is zero, else the sign of an
    /// enclosure that excludes 0 (refined up to 2^-2048).
    pub fn sign(&self) -> Result<i32, String> {
        if let Some(q) = self.as_rat() {
            return Ok(if q.is_zero() {
                0
            } else if q.is_positive() {
                1
            } else {
                -1
            });
        }
        let mut bits = 32;
        while bits <= 2048 {
            let iv = self.enclose(bits)?;
            if iv.lo.is_positive() {
                return Ok(1);
            }
            if iv.hi.is_negative() {
                return Ok(-1);
            }
            bits *= 2;
        }
        Err("cannot separate a number from 0".into())
    }
    /// Whether the number is 0 (see [`Num::sign`]).
    pub fn is_zero(&self) -> Result<bool, String> {
        Ok(self.sign()? == 0)
    }
    /// The last generator the number uses, if any.
    pub fn top(&self) -> Option<u32> {
        self.terms
            .keys()
            .filter(|m| **m != 0)
            .map(|m| 31 - m.leading_zeros())
            .max()
    }
    /// The image under g_k → −g_k. For numbers that use no generator after
    /// g_k this is a field automorphism of Q(g_0, …, g_k) fixing
    /// Q(g_0, …, g_(k−1)), since g_k² lies there and g_k does not ([`sqrt`]
    /// denests first): so x·x̄ lies in the smaller field.
    pub fn flip(&self, k: u32) -> Num {
        Num {
            terms: self
                .terms
                .iter()
                .map(|(m, q)| (*m, if m & (1 << k) != 0 { -q } else { q.clone() }))
                .collect(),
        }
    }
    /// A float near the number (for the printed-degree rules only).
    pub fn to_f64(&self) -> Result<f64, String> {
        let iv = self.enclose(64)?;
        let mid = (iv.lo + iv.hi) / Q::from_integer(2.into());
        Ok(q_to_f64(&mid))
    }
}

/// A float near a rational.
pub fn q_to_f64(q: &Q) -> f64 {
    let scale = BigInt::one() << 64u32;
    let n = (q * Q::from_integer(scale)).round().to_integer();
    n.to_string().parse::<f64>().unwrap_or(f64::NAN) / 2f64.powi(64)
}

/// √x, x ≥ 0: the element of the tower whose square is x when there is one
/// (`sqrt_in`), else a new generator. So no generator lies in the field of
/// those before it: the tower stays a genuine one, every non-zero number has a
/// non-zero coefficient, and [`Num::sign`] always separates it from 0.
pub fn sqrt(x: &Num) -> Result<Num, String> {
    match x.sign()? {
        0 => return Ok(Num::default()),
        -1 => return Err("square root of a negative number".into()),
        _ => {}
    }
    let k = GENS.with(|g| g.borrow().len()) as u32;
    if let Some(y) = sqrt_in(x, k)? {
        return Ok(if y.sign()? < 0 { y.neg() } else { y });
    }
    if k >= 31 {
        return Err("too many square roots".into());
    }
    GENS.with(|g| g.borrow_mut().push(x.clone()));
    Ok(Num::mono(1 << k, Q::one()))
}

/// A y of the field of the first k generators with y² = x (x in that field),
/// if there is one. With x = x0 + x1·g, g = √r the last generator and x0, x1,
/// a, b below it: (a + b·g)² = x ⇔ a² + b²r = x0 and 2ab = x1, so
/// a² = (x0 ± √(x0² − x1²r))/2 when x1 ≠ 0; when x1 = 0, y = √x0 or y = √(x0/r)·g.
fn sqrt_in(x: &Num, k: u32) -> Result<Option<Num>, String> {
    if k == 0 {
        return Ok(x.as_rat().and_then(|q| rat_sqrt(&q)).map(Num::rat));
    }
    let bit = 1u32 << (k - 1);
    let g = Num::mono(bit, Q::one());
    let r = radicand(k - 1);
    let (mut x0, mut x1) = (Num::default(), Num::default());
    for (m, q) in &x.terms {
        if m & bit != 0 {
            x1.add_term(m & !bit, q.clone());
        } else {
            x0.add_term(*m, q.clone());
        }
    }
    if x1.is_structurally_zero() {
        if let Some(a) = sqrt_in(&x0, k - 1)? {
            return Ok(Some(a));
        }
        return Ok(sqrt_in(&x0.mul(&r.inv()?), k - 1)?.map(|b| b.mul(&g)));
    }
    let disc = x0.mul(&x0).sub(&x1.mul(&x1).mul(&r));
    let Some(d) = sqrt_in(&disc, k - 1)? else {
        return Ok(None);
    };
    let half = Q::new(1.into(), 2.into());
    for a2 in [x0.add(&d).scale(&half), x0.sub(&d).scale(&half)] {
        if a2.is_structurally_zero() {
            continue;
        }
        if let Some(a) = sqrt_in(&a2, k - 1)? {
            let b = x1.mul(&a.scale(&Q::from_integer(2.into())).inv()?);
            let y = a.add(&b.mul(&g));
            if y.mul(&y) == *x {
                return Ok(Some(y));
            }
        }
    }
    Ok(None)
}

/// √q when it is rational.
fn rat_sqrt(q: &Q) -> Option<Q> {
    if q.is_negative() {
        return None;
    }
    let (n, d) = (q.numer().sqrt(), q.denom().sqrt());
    (&n * &n == *q.numer() && &d * &d == *q.denom()).then(|| Q::new(n, d))
}
