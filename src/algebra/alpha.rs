//! The α-ring: expressions in s = sin α and c = cos α over a ring C of
//! functions of u = sin²α, with s² = u and c² = 1 − u.
//!
//! An element is a₀ + a₁·s + a₂·c + a₃·s·c with aᵢ ∈ C. With C = K\[u]
//! ([`AlphaPoly`]) it is a ring, enough for H, HᵀH and its adjugate; with
//! C = K(u) ([`Alpha`]) it is a field, K(u)(√u, √(1−u)), since neither u nor
//! 1 − u nor u(1 − u) is a square in K(u). The product table, written once:
//!
//! s·s = u, c·c = 1 − u, s·c = sc, s·sc = u·c, c·sc = (1 − u)·s, sc·sc = u(1 − u).
//!
//! # Examples
//! ```
//! use redimu::algebra::{Alpha, Q, Ring, Field};
//! let (s, c) = (Alpha::<Q>::s(), Alpha::<Q>::c());
//! // sin²α + cos²α = 1
//! assert!((s.square() + &c.square()).is_one());
//! // 1/(s + c) = (s − c)/(2u − 1) · … is exact:
//! let x = s.clone() + &c;
//! assert!((x.clone() * &x.inv().unwrap()).is_one());
//! ```

use super::error::{AlgebraError, Result};
use super::field::{Field, Ring};
use super::poly::Poly;
use super::ratfunc::RatFunc;
use num_rational::BigRational;
use std::fmt;
use std::ops::{Add, Mul, Neg, Sub};

/// A ring of functions of u that knows its variable u.
pub trait UVar: Ring {
    /// The variable u = sin²α.
    fn u() -> Self;
    /// 1 − u = cos²α.
    fn one_minus_u() -> Self {
        Self::one() - &Self::u()
    }
}

impl<F: Ring> UVar for Poly<F> {
    fn u() -> Self {
        Poly::x()
    }
}

impl<F: Field> UVar for RatFunc<F> {
    fn u() -> Self {
        RatFunc::x()
    }
}

/// a₀ + a₁ s + a₂ c + a₃ sc over C.
#[derive(Clone, PartialEq, Eq, Debug, Hash)]
pub struct AlphaOver<C> {
    a: [C; 4],
}

/// The α-ring with polynomial coefficients K\[u].
pub type AlphaPoly<F> = AlphaOver<Poly<F>>;
/// The α-field with rational-function coefficients K(u).
pub type Alpha<F> = AlphaOver<RatFunc<F>>;

impl<C: UVar> AlphaOver<C> {
    /// From the four coefficients of 1, s, c, sc.
    pub fn new(a0: C, a1: C, a2: C, a3: C) -> Self {
        AlphaOver {
            a: [a0, a1, a2, a3],
        }
    }
    /// An element of C.
    pub fn scalar(a: C) -> Self {
        AlphaOver::new(a, C::zero(), C::zero(), C::zero())
    }
    /// s = sin α.
    pub fn s() -> Self {
        AlphaOver::new(C::zero(), C::one(), C::zero(), C::zero())
    }
    /// c = cos α.
    pub fn c() -> Self {
        AlphaOver::new(C::zero(), C::zero(), C::one(), C::zero())
    }
    /// u = sin²α.
    pub fn u() -> Self {
        AlphaOver::scalar(C::u())
    }
    /// The coefficients of 1, s, c, sc.
    pub fn parts(&self) -> &[C; 4] {
        &self.a
    }
    /// Whether the element is free of odd powers of s and of c, that is,
    /// a function of u alone.
    pub fn is_even(&self) -> bool {
        self.a[1..].iter().all(|x| x.is_zero())
    }
    /// The element as a function of u, when it is one.
    pub fn to_even(&self) -> Option<C> {
        self.is_even().then(|| self.a[0].clone())
    }
    /// α → −α: s → −s.
    pub fn flip_s(&self) -> Self {
        let [a0, a1, a2, a3] = self.a.clone();
        AlphaOver::new(a0, -a1, a2, -a3)
    }
    /// α → π − α: c → −c.
    pub fn flip_c(&self) -> Self {
        let [a0, a1, a2, a3] = self.a.clone();
        AlphaOver::new(a0, a1, -a2, -a3)
    }
    /// Every coefficient mapped (for instance K\[u] → K(u)).
    pub fn map<D: UVar>(&self, f: impl Fn(&C) -> D) -> AlphaOver<D> {
        AlphaOver {
            a: [f(&self.a[0]), f(&self.a[1]), f(&self.a[2]), f(&self.a[3])],
        }
    }
    /// The norm ∏ over s → ±s, c → ±c: an element of C that vanishes
    /// wherever `self` does.
    pub fn norm(&self) -> C {
        let y = self.clone() * &self.flip_c();
        (y.clone() * &y.flip_s()).a[0].clone()
    }
}

impl<F: Field> AlphaPoly<F> {
    /// The value at an angle given by s and c in K (u = s²).
    pub fn eval_at(&self, s: &F, c: &F) -> F {
        let u = s.clone() * s;
        let v = |p: &Poly<F>| p.eval(&u);
        v(&self.a[0]) + &(v(&self.a[1]) * s) + &(v(&self.a[2]) * c) + &(v(&self.a[3]) * s * c)
    }
}

impl<F: Field> Alpha<F> {
    /// The value at an angle given by s and c in K (u = s²); an error at a pole.
    pub fn eval_at(&self, s: &F, c: &F) -> Result<F> {
        let u = s.clone() * s;
        let v = |p: &RatFunc<F>| p.eval(&u);
        Ok(v(&self.a[0])?
            + &(v(&self.a[1])? * s)
            + &(v(&self.a[2])? * c)
            + &(v(&self.a[3])? * s * c))
    }
}

/// p(u) at u = 4t²/w², w = 1 + t², times w^{2d} (d = deg p): the polynomial
/// P(t) = Σⱼ pⱼ (4t²)ʲ (w²)^{d−j}, of degree 2d with P(±i) = 4ᵈ(−1)ᵈ p_d ≠ 0.
fn half_tan_poly<F: Field>(p: &Poly<F>) -> Poly<F> {
    let Some(d) = p.degree() else {
        return Poly::zero();
    };
    let a = Poly::monomial(F::from_int(4), 2);
    let b = Poly::from_ints(&[1, 0, 2, 0, 1]);
    // Homogeneous Horner: acc ← acc·A + pⱼ·B^{d−j}, from j = d down to 0.
    let mut acc = Poly::constant(p.coeff(d));
    let mut bk = Poly::constant(F::one());
    for j in (0..d).rev() {
        bk = bk * &b;
        acc = acc * &a + &(bk.clone() * &Poly::constant(p.coeff(j)));
    }
    acc
}

impl<F: Field> Alpha<F> {
    /// The element as a rational function of t = tan(α/2), the rational parametrisation
    /// of the circle: s = 2t/w, c = (1 − t²)/w, sc = 2t(1 − t²)/w², u = s² = 4t²/w² with
    /// w = 1 + t². Each part aₖ = N/D (lowest terms, degrees n and d) becomes
    /// P_N·w^{2(d−n)}/P_D with P the homogenised polynomial (`half_tan_poly`); P_N and P_D
    /// are coprime (a common root t₀ ≠ ±i would give the common root u(t₀) of N and D,
    /// and P(±i) ≠ 0); the four terms are added over their least common denominator
    /// ([`RatFunc::sum`]). It maps t ∈ (0, 1) to α = 2·atan t ∈ (0°, 90°), increasing, so
    /// the result has there the values of the element at α(t), signs of s and c included.
    ///
    /// ```
    /// use redimu::algebra::{Alpha, Field, Poly, Q, RatFunc};
    /// // s + c = (1 + 2t − t²)/(1 + t²)
    /// let x = Alpha::<Q>::s() + &Alpha::c();
    /// let f = RatFunc::new(Poly::from_ints(&[1, 2, -1]), Poly::from_ints(&[1, 0, 1])).unwrap();
    /// assert_eq!(x.in_half_tan().unwrap(), f);
    /// // u = 4t²/(1 + t²)²: at t = 1/2, s = 4/5 and u = 16/25
    /// let half = Q::int(1).div(&Q::int(2)).unwrap();
    /// let u = Alpha::<Q>::u().in_half_tan().unwrap();
    /// assert_eq!(u.eval(&half).unwrap(), Q::int(16).div(&Q::int(25)).unwrap());
    /// ```
    pub fn in_half_tan(&self) -> Result<RatFunc<F>> {
        let w = Poly::from_ints(&[1, 0, 1]);
        let w2 = w.clone() * &w;
        let pow = |k: usize| (0..k).fold(Poly::constant(F::one()), |acc, _| acc * &w2);
        // 1, s, c, sc as (numerator, power of w in the denominator).
        let factors = [
            (Poly::constant(F::one()), 0usize),
            (Poly::from_ints(&[0, 2]), 1),
            (Poly::from_ints(&[1, 0, -1]), 1),
            (Poly::from_ints(&[0, 2, 0, -2]), 2),
        ];
        let mut terms = Vec::with_capacity(4);
        for (a, (f, k)) in self.a.iter().zip(factors) {
            if a.is_zero() {
                continue;
            }
            let (n, d) = (a.numer(), a.denom());
            let (dn, dd) = (n.degree().unwrap_or(0), d.degree().unwrap_or(0));
            let mut num = half_tan_poly(n) * &f;
            let mut den = half_tan_poly(d);
            if dd >= dn {
                num = num * &pow(dd - dn);
            } else {
                den = den * &pow(dn - dd);
            }
            for _ in 0..k {
                den = den * &w;
            }
            terms.push(RatFunc::new(num, den)?);
        }
        RatFunc::sum(terms)
    }
}

impl<'a, C: UVar> Add<&'a AlphaOver<C>> for AlphaOver<C> {
    type Output = AlphaOver<C>;
    fn add(self, o: &'a AlphaOver<C>) -> AlphaOver<C> {
        let [a0, a1, a2, a3] = self.a;
        AlphaOver::new(a0 + &o.a[0], a1 + &o.a[1], a2 + &o.a[2], a3 + &o.a[3])
    }
}
impl<'a, C: UVar> Sub<&'a AlphaOver<C>> for AlphaOver<C> {
    type Output = AlphaOver<C>;
    fn sub(self, o: &'a AlphaOver<C>) -> AlphaOver<C> {
        let [a0, a1, a2, a3] = self.a;
        AlphaOver::new(a0 - &o.a[0], a1 - &o.a[1], a2 - &o.a[2], a3 - &o.a[3])
    }
}
impl<'a, C: UVar> Mul<&'a AlphaOver<C>> for AlphaOver<C> {
    type Output = AlphaOver<C>;
    fn mul(self, o: &'a AlphaOver<C>) -> AlphaOver<C> {
        let [a0, a1, a2, a3] = &self.a;
        let [b0, b1, b2, b3] = &o.a;
        let nz = |x: &C, y: &C| -> Option<C> {
            if x.is_zero() || y.is_zero() {
                None
            } else {
                Some(x.clone() * y)
            }
        };
        let sum = |terms: [Option<C>; 2]| -> C {
            let mut acc = C::zero();
            for t in terms.into_iter().flatten() {
                acc = acc + &t;
            }
            acc
        };
        let (u, w) = (C::u(), C::one_minus_u());
        let scaled = |x: C, k: &C| if x.is_zero() { x } else { x * k };
        let e0 = sum([nz(a0, b0), None])
            + &scaled(sum([nz(a1, b1), None]), &u)
            + &scaled(sum([nz(a2, b2), None]), &w)
            + &scaled(scaled(sum([nz(a3, b3), None]), &u), &w);
        let e1 = sum([nz(a0, b1), nz(a1, b0)]) + &scaled(sum([nz(a2, b3), nz(a3, b2)]), &w);
        let e2 = sum([nz(a0, b2), nz(a2, b0)]) + &scaled(sum([nz(a1, b3), nz(a3, b1)]), &u);
        let e3 = sum([nz(a0, b3), nz(a3, b0)]) + &sum([nz(a1, b2), nz(a2, b1)]);
        AlphaOver::new(e0, e1, e2, e3)
    }
}
impl<C: UVar> Neg for AlphaOver<C> {
    type Output = AlphaOver<C>;
    fn neg(self) -> AlphaOver<C> {
        let [a0, a1, a2, a3] = self.a;
        AlphaOver::new(-a0, -a1, -a2, -a3)
    }
}

/// `a0 + (a1)*s + (a2)*c + (a3)*s*c` from the printed parts, zero parts
/// (printed `0`) left out.
fn render(parts: [String; 4]) -> String {
    let names = ["", "s", "c", "s*c"];
    let mut out = String::new();
    for (t, name) in parts.into_iter().zip(names) {
        if t == "0" {
            continue;
        }
        let simple = !t[1..].contains(' ') && !t.contains('/');
        let wrapped = t.starts_with('(') && t.ends_with(')') && !t[1..t.len() - 1].contains(')');
        let term = if name.is_empty() {
            t
        } else if t == "1" {
            name.to_string()
        } else if t == "-1" {
            format!("-{name}")
        } else if simple || wrapped {
            format!("{t}*{name}")
        } else {
            format!("({t})*{name}")
        };
        if out.is_empty() {
            out.push_str(&term);
        } else if let Some(rest) = term.strip_prefix('-') {
            out.push_str(" - ");
            out.push_str(rest);
        } else {
            out.push_str(" + ");
            out.push_str(&term);
        }
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}

impl<C: UVar> fmt::Display for AlphaOver<C> {
    /// `a0 + (a1)*s + (a2)*c + (a3)*s*c`, zero parts left out.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [a0, a1, a2, a3] = &self.a;
        let p = |x: &C| {
            if x.is_zero() {
                "0".to_string()
            } else {
                x.to_string()
            }
        };
        f.write_str(&render([p(a0), p(a1), p(a2), p(a3)]))
    }
}

impl<F: Ring> AlphaPoly<F> {
    /// Whether the element is a constant of K: free of s and c, and of degree 0 in u.
    ///
    /// ```
    /// use redimu::algebra::{AlphaPoly, Q, Ring};
    /// assert!(AlphaPoly::<Q>::from_int(3).is_constant());
    /// assert!(!AlphaPoly::<Q>::u().is_constant());
    /// ```
    pub fn is_constant(&self) -> bool {
        self.is_even() && self.a[0].is_constant()
    }
    /// Like `Display`, with the coefficients' variable printed as `u`
    /// (`Display` of a [`Poly`] says `x`): the expression syntax in s, c, u.
    ///
    /// ```
    /// use redimu::algebra::{AlphaPoly, Q, Ring};
    /// let (s, c) = (AlphaPoly::<Q>::s(), AlphaPoly::<Q>::c());
    /// assert_eq!((s.clone() * &s + &(s * &c)).fmt_u(), "u + s*c");
    /// ```
    pub fn fmt_u(&self) -> String {
        let [a0, a1, a2, a3] = &self.a;
        render([a0, a1, a2, a3].map(|x| x.fmt_var("u")))
    }
}

impl<C: UVar> Ring for AlphaOver<C> {
    fn zero() -> Self {
        AlphaOver::scalar(C::zero())
    }
    fn one() -> Self {
        AlphaOver::scalar(C::one())
    }
    fn is_zero(&self) -> bool {
        self.a.iter().all(|x| x.is_zero())
    }
    fn from_int(n: i64) -> Self {
        AlphaOver::scalar(C::from_int(n))
    }
    fn from_rational(q: &BigRational) -> Self {
        AlphaOver::scalar(C::from_rational(q))
    }
}

impl<F: Field> Field for Alpha<F> {
    /// x⁻¹ = x̄ᶜ · ȳˢ / N with x̄ᶜ = x(c → −c), y = x·x̄ᶜ ∈ K(u)(s),
    /// N = y·ȳˢ ∈ K(u), nonzero for nonzero x.
    fn inv(&self) -> Result<Self> {
        if self.is_zero() {
            return Err(AlgebraError::DivisionByZero {
                what: "the α-ring"
            });
        }
        let xc = self.flip_c();
        let y = self.clone() * &xc;
        let ys = y.flip_s();
        let n = (y * &ys).a[0].inv()?;
        Ok((xc * &ys) * &AlphaOver::scalar(n))
    }
}
