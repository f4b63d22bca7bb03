//! Rational functions of one variable over a field K, always in lowest
//! terms with a monic denominator, so equality is structural and printing
//! is deterministic.

use super::error::{AlgebraError, Result};
use super::field::{Field, Ring};
use super::poly::Poly;
use num_rational::BigRational;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// `num/den` with gcd(num, den) = 1 and den monic (den = 1 for zero).
///
/// # Examples
/// ```
/// use redimu::algebra::{Poly, Q, RatFunc, Ring};
/// let u = RatFunc::<Q>::x();
/// let f = (u.clone() * &u - &RatFunc::one()).div_exact(&(u.clone() - &RatFunc::one())).unwrap();
/// assert_eq!(f.to_string(), "u + 1");
/// ```
#[derive(Clone, PartialEq, Eq, Debug, Hash)]
pub struct RatFunc<F> {
    num: Poly<F>,
    den: Poly<F>,
}

impl<F: Field> RatFunc<F> {
    /// `num/den` reduced; an error when `den` is zero.
    pub fn new(num: Poly<F>, den: Poly<F>) -> Result<Self> {
        if den.is_zero() {
            return Err(AlgebraError::DivisionByZero {
                what: "a rational function",
            });
        }
        if num.is_zero() {
            return Ok(RatFunc {
                num,
                den: Poly::constant(F::one()),
            });
        }
        let g = num.gcd(&den);
        let (mut n, mut d) = if g.is_constant() {
            (num, den)
        } else {
            (
                num.exact_div(&g).expect("gcd divides"),
                den.exact_div(&g).expect("gcd divides"),
            )
        };
        let l = d.lead().expect("nonzero").inv()?;
        if !l.is_one() {
            n = n.scale(&l);
            d = d.scale(&l);
        }
        Ok(RatFunc { num: n, den: d })
    }
    /// `num/den` in lowest terms, without a gcd where `coprime(num, d)` proves num prime
    /// to the monic d = den/lc(den) (for a tower, `tower_mod::TowerModP::coprime`);
    /// otherwise as [`Self::new`]. The same value and form as [`Self::new`].
    pub fn new_coprime(
        num: Poly<F>,
        den: Poly<F>,
        coprime: impl FnOnce(&Poly<F>, &Poly<F>) -> bool,
    ) -> Result<Self> {
        let Some(l) = den.lead() else {
            return RatFunc::new(num, den);
        };
        if num.is_zero() {
            return RatFunc::new(num, den);
        }
        let k = l.inv()?;
        let (n, d) = if k.is_one() {
            (num, den)
        } else {
            (num.scale(&k), den.scale(&k))
        };
        if coprime(&n, &d) {
            Ok(RatFunc { num: n, den: d })
        } else {
            RatFunc::new(n, d)
        }
    }

    /// Σ `terms` over the least common multiple L of their denominators, reduced
    /// once: the numerators of equal denominators are added first, then
    /// L = lcm(L, dᵢ) = L·dᵢ/gcd(L, dᵢ) denominator by denominator (a gcd against
    /// one small dᵢ, no gcd of two large fractions), N = Σ nᵢ·(L/dᵢ) by exact
    /// divisions, and N/L brought to lowest terms piece by piece (no gcd of N and
    /// L themselves). The same value as adding one by one.
    ///
    /// ```
    /// use redimu::algebra::{Q, RatFunc, Ring};
    /// let u = RatFunc::<Q>::x();
    /// let one = RatFunc::<Q>::one();
    /// // 1/u + 1/(u + 1) + 1/(u(u + 1)) = (2u + 2)/(u(u + 1)) = 2/u
    /// let terms = vec![
    ///     one.div_exact(&u).unwrap(),
    ///     one.div_exact(&(u.clone() + &one)).unwrap(),
    ///     one.div_exact(&(u.clone() * &(u.clone() + &one))).unwrap(),
    /// ];
    /// let by_one = terms.iter().fold(RatFunc::zero(), |a, t| a + t);
    /// assert_eq!(RatFunc::sum(terms).unwrap(), by_one);
    /// assert_eq!(by_one.to_string(), "2/(u)");
    /// ```
    pub fn sum(terms: Vec<RatFunc<F>>) -> Result<Self> {
        RatFunc::sum_with(terms, &|_, _| false)
    }

    /// [`Self::sum`], skipping each gcd whose value `coprime(f, g)` proves to be 1 (g
    /// monic; for a tower, `tower_mod::TowerModP::coprime`): a denominator proved prime
    /// to L joins it whole, and a piece proved prime to N cancels nothing. The same
    /// value and form as [`Self::sum`].
    pub fn sum_with(
        terms: Vec<RatFunc<F>>,
        coprime: &dyn Fn(&Poly<F>, &Poly<F>) -> bool,
    ) -> Result<Self> {
        let mut groups: Vec<(Poly<F>, Poly<F>)> = Vec::new();
        for t in terms {
            if t.num.is_zero() {
                continue;
            }
            match groups.iter_mut().find(|(d, _)| d == &t.den) {
                Some((_, n)) => *n = n.clone() + &t.num,
                None => groups.push((t.den, t.num)),
            }
        }
        // L = ∏ pieces, each piece dᵢ/gcd(L, dᵢ) of one small denominator.
        let mut l = Poly::constant(F::one());
        let mut pieces = Vec::new();
        for (d, _) in &groups {
            if !d.is_constant() && coprime(&l, d) {
                l = l * d;
                pieces.push(d.clone());
                continue;
            }
            let r = l.divrem(d)?.1;
            if !r.is_zero() {
                // gcd(L, d) = gcd(d, L mod d): two small polynomials.
                let piece = div_out(d.clone(), &d.gcd(&r));
                l = l * &piece;
                pieces.push(piece);
            }
        }
        let mut num = Poly::zero();
        for (d, n) in groups {
            num = num + &(n * &div_out(l.clone(), &d));
        }
        if num.is_zero() {
            return Ok(RatFunc::zero());
        }
        // Lowest terms without a gcd of N and L: a common irreducible factor
        // divides some piece, so cancel gcd(N mod p, p) piece by piece until a
        // whole pass cancels nothing.
        loop {
            let mut cancelled = false;
            for p in pieces.iter_mut().filter(|p| !p.is_constant()) {
                if coprime(&num, p) {
                    continue;
                }
                let r = num.divrem(p)?.1;
                let g = if r.is_zero() { p.clone() } else { r.gcd(p) };
                if !g.is_constant() {
                    num = div_out(num, &g);
                    l = div_out(l, &g);
                    *p = div_out(p.clone(), &g);
                    cancelled = true;
                }
            }
            if !cancelled {
                break;
            }
        }
        let k = l.lead().expect("nonzero").inv()?;
        Ok(RatFunc {
            num: num.scale(&k),
            den: l.scale(&k),
        })
    }

    /// Σ `terms` in lowest terms, with no gcd between terms whose denominators are proved
    /// coprime. `classes` labels the distinct monic denominators so that two with
    /// different labels are coprime (for a tower, `tower_mod::TowerModP::coprime_classes`);
    /// the terms of one class are summed by [`Self::sum`], and the class sums aₖ/bₖ are
    /// added over the product of their denominators, pairwise and without a gcd:
    /// a/b + c/d = (a·d + c·b)/(b·d).
    ///
    /// That is lowest terms: the class denominators bₖ are pairwise coprime and each
    /// aₖ/bₖ is reduced, so an irreducible f dividing the product divides exactly one
    /// bₖ, and the numerator Σ aⱼ ∏_{i≠j} bᵢ ≡ aₖ ∏_{i≠k} bᵢ ≢ 0 (mod f). The
    /// denominator is monic as a product of monic ones: the same value and form as
    /// [`Self::sum`].
    ///
    /// ```
    /// use redimu::algebra::{Q, RatFunc, Ring};
    /// let u = RatFunc::<Q>::x();
    /// let one = RatFunc::<Q>::one();
    /// let terms = vec![one.div_exact(&u).unwrap(), one.div_exact(&(u.clone() + &one)).unwrap()];
    /// // u and u + 1 are coprime: one label each.
    /// let s = RatFunc::sum_coprime(terms.clone(), |d| (0..d.len()).collect()).unwrap();
    /// assert_eq!(s, RatFunc::sum(terms).unwrap());
    /// ```
    pub fn sum_coprime(
        terms: Vec<RatFunc<F>>,
        classes: impl FnOnce(&[Poly<F>]) -> Vec<usize>,
    ) -> Result<Self> {
        RatFunc::sum_coprime_with(terms, classes, &|_, _| false)
    }

    /// [`Self::sum_coprime`] with each class summed by [`Self::sum_with`] and `coprime`.
    pub fn sum_coprime_with(
        terms: Vec<RatFunc<F>>,
        classes: impl FnOnce(&[Poly<F>]) -> Vec<usize>,
        coprime: &dyn Fn(&Poly<F>, &Poly<F>) -> bool,
    ) -> Result<Self> {
        // Equal denominators first (their sum may cancel: `+` reduces it).
        let mut groups: Vec<RatFunc<F>> = Vec::new();
        for t in terms {
            if t.num.is_zero() {
                continue;
            }
            match groups.iter_mut().find(|g| g.den == t.den) {
                Some(g) => *g = g.clone() + &t,
                None => groups.push(t),
            }
        }
        groups.retain(|g| !g.num.is_zero());
        let dens: Vec<Poly<F>> = groups.iter().map(|g| g.den.clone()).collect();
        let labels = classes(&dens);
        let mut by_class: Vec<(usize, Vec<RatFunc<F>>)> = Vec::new();
        for (g, l) in groups.into_iter().zip(labels) {
            match by_class.iter_mut().find(|(k, _)| *k == l) {
                Some((_, v)) => v.push(g),
                None => by_class.push((l, vec![g])),
            }
        }
        let mut level = Vec::with_capacity(by_class.len());
        for (_, v) in by_class {
            let f = if v.len() == 1 {
                v.into_iter().next().expect("one")
            } else {
                RatFunc::sum_with(v, coprime)?
            };
            if !f.num.is_zero() {
                level.push((f.num, f.den));
            }
        }
        // Pairwise, so that each product joins parts of similar size.
        while level.len() > 1 {
            let mut next = Vec::with_capacity(level.len().div_ceil(2));
            let mut it = level.into_iter();
            while let Some((a, b)) = it.next() {
                next.push(match it.next() {
                    Some((c, d)) => (a * &d + &(c * &b), b * &d),
                    None => (a, b),
                });
            }
            level = next;
        }
        Ok(match level.pop() {
            Some((num, den)) if !num.is_zero() => RatFunc { num, den },
            _ => RatFunc::zero(),
        })
    }

    /// A polynomial as a rational function.
    pub fn poly(p: Poly<F>) -> Self {
        RatFunc {
            num: p,
            den: Poly::constant(F::one()),
        }
    }
    /// A constant.
    pub fn constant(a: F) -> Self {
        RatFunc::poly(Poly::constant(a))
    }
    /// The variable.
    pub fn x() -> Self {
        RatFunc::poly(Poly::x())
    }
    /// The numerator.
    pub fn numer(&self) -> &Poly<F> {
        &self.num
    }
    /// The monic denominator.
    pub fn denom(&self) -> &Poly<F> {
        &self.den
    }
    /// Whether the denominator is 1.
    pub fn is_poly(&self) -> bool {
        self.den.is_constant()
    }
    /// The value at x, or an error at a pole.
    pub fn eval(&self, x: &F) -> Result<F> {
        self.num.eval(x).div(&self.den.eval(x))
    }
    /// d/dx (num/den) = (num′·den − num·den′)/den².
    pub fn derivative(&self) -> Self {
        let n = self.num.derivative() * &self.den - &(self.num.clone() * &self.den.derivative());
        RatFunc::new(n, self.den.clone() * &self.den).expect("den is nonzero")
    }
    /// `self/other`, an error when `other` is zero.
    pub fn div_exact(&self, other: &Self) -> Result<Self> {
        self.div(other)
    }
    /// The function with every coefficient mapped into another field.
    pub fn map<G: Field>(&self, f: impl Fn(&F) -> G) -> Result<RatFunc<G>> {
        RatFunc::new(self.num.map(&f), self.den.map(&f))
    }
    /// Prints with the given variable name: `p`, or `(p)/(q)`.
    pub fn fmt_var(&self, var: &str) -> String {
        let n = self.num.fmt_var(var);
        if self.den.is_constant() {
            return n;
        }
        let d = self.den.fmt_var(var);
        let wrap = |s: String, always: bool| {
            if always || s.contains(' ') || s.contains('/') {
                format!("({s})")
            } else {
                s
            }
        };
        format!("{}/{}", wrap(n, false), wrap(d, true))
    }
}

/// `p/g` for a monic divisor `g` of `p` (free when g = 1).
fn div_out<F: Field>(p: Poly<F>, g: &Poly<F>) -> Poly<F> {
    if g.is_one() {
        p
    } else {
        p.exact_div(g).expect("a gcd divides")
    }
}

impl<'a, F: Field> Add<&'a RatFunc<F>> for RatFunc<F> {
    type Output = RatFunc<F>;
    /// Henrici's sum: with g = gcd(b, d), b = g·b', d = g·d' and
    /// t = a·d' + c·b', t is prime to b' and d', so a/b + c/d =
    /// (t/h)/(b'·d'·(g/h)) in lowest terms for h = gcd(t, g): two small gcds
    /// instead of one of the full numerator and denominator.
    fn add(self, o: &'a RatFunc<F>) -> RatFunc<F> {
        if o.num.is_zero() {
            return self;
        }
        if self.num.is_zero() {
            return o.clone();
        }
        let g = self.den.gcd(&o.den);
        if g.is_one() {
            let num = self.num * &o.den + &(o.num.clone() * &self.den);
            return RatFunc {
                num,
                den: self.den * &o.den,
            };
        }
        let b1 = div_out(self.den, &g);
        let d1 = div_out(o.den.clone(), &g);
        let t = self.num * &d1 + &(o.num.clone() * &b1);
        if t.is_zero() {
            return RatFunc::zero();
        }
        let h = t.gcd(&g);
        RatFunc {
            num: div_out(t, &h),
            den: b1 * &d1 * &div_out(g, &h),
        }
    }
}
impl<'a, F: Field> Sub<&'a RatFunc<F>> for RatFunc<F> {
    type Output = RatFunc<F>;
    fn sub(self, o: &'a RatFunc<F>) -> RatFunc<F> {
        self + &(-o.clone())
    }
}
impl<'a, F: Field> Mul<&'a RatFunc<F>> for RatFunc<F> {
    type Output = RatFunc<F>;
    fn mul(self, o: &'a RatFunc<F>) -> RatFunc<F> {
        if self.num.is_zero() || o.num.is_zero() {
            return RatFunc::zero();
        }
        // Cross-cancel (Henrici): with g₁ = gcd(a, d), g₂ = gcd(c, b),
        // (a/g₁)(c/g₂) / ((b/g₂)(d/g₁)) is already in lowest terms, and the
        // denominators stay monic.
        let g1 = self.num.gcd(&o.den);
        let g2 = o.num.gcd(&self.den);
        RatFunc {
            num: div_out(self.num, &g1) * &div_out(o.num.clone(), &g2),
            den: div_out(self.den, &g2) * &div_out(o.den.clone(), &g1),
        }
    }
}
impl<F: Field> Neg for RatFunc<F> {
    type Output = RatFunc<F>;
    fn neg(self) -> RatFunc<F> {
        RatFunc {
            num: -self.num,
            den: self.den,
        }
    }
}

impl<F: Field> fmt::Display for RatFunc<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.fmt_var("u"))
    }
}

impl<F: Field> Ring for RatFunc<F> {
    fn zero() -> Self {
        RatFunc::poly(Poly::zero())
    }
    fn one() -> Self {
        RatFunc::constant(F::one())
    }
    fn is_zero(&self) -> bool {
        self.num.is_zero()
    }
    fn from_int(n: i64) -> Self {
        RatFunc::constant(F::from_int(n))
    }
    fn from_rational(q: &BigRational) -> Self {
        RatFunc::constant(F::from_rational(q))
    }
}

impl<F: Field> Field for RatFunc<F> {
    fn inv(&self) -> Result<Self> {
        if self.num.is_zero() {
            return Err(AlgebraError::DivisionByZero {
                what: "a rational function",
            });
        }
        RatFunc::new(self.den.clone(), self.num.clone())
    }
}
