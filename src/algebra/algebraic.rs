//! Real algebraic numbers: a real root of a polynomial over Q, held as a
//! square-free integer polynomial (its minimal polynomial whenever that can
//! be certified) and an isolating interval with rational ends.
//!
//! Reduction to the minimal polynomial, all exact:
//! 1. θ is rational iff the simplest fraction in an isolating interval of
//!    width < 1/lc² is a root (two fractions with denominators ≤ |lc| differ
//!    by at least 1/lc², and a rational root's denominator divides lc);
//! 2. a quadratic factor through θ has a real second root z (complex roots
//!    pair up), so it is lc·x² − round(lc(θ+z))·x + round(lc·θz), tested by
//!    exact division for every other real root z;
//! 3. otherwise every rational root and every such quadratic is divided out;
//!    what remains is certified irreducible when its degree is at most 4
//!    (a factor through θ of degree 1 or 2 was excluded, and the cofactor of
//!    one of degree 3 in a quartic would be a rational root).

use super::error::{AlgebraError, Result};
use super::field::Ring;
use super::modular::NoSmallFactors;
use super::poly::Poly;
use super::rational::{fmt_rational, Q};
use super::roots::RootInterval;
use super::tower::{Surd, Tower};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::fmt;

/// A real algebraic number.
///
/// # Examples
/// ```
/// use redimu::algebra::{Poly, Q, RealAlg};
/// // 5u² − 5u + 1 = 0: u = (5 ± √5)/10
/// let p: Poly<Q> = Poly::from_ints(&[1, -5, 5]);
/// let r = RealAlg::roots_of(&p).unwrap();
/// assert_eq!(r[0].to_string(), "(5 - sqrt(5))/10");
/// assert!((r[0].to_f64() - 0.276393202250021).abs() < 1e-15);
/// ```
#[derive(Clone, Debug)]
pub struct RealAlg {
    poly: Poly<Q>,
    iv: RootInterval,
    minimal: bool,
}

fn rat(n: BigInt) -> BigRational {
    BigRational::from_integer(n)
}

/// The integer primitive associate of a nonzero polynomial over Q, with a
/// positive leading coefficient.
pub fn primitive_integer(p: &Poly<Q>) -> Vec<BigInt> {
    let mut l = BigInt::one();
    for c in p.coeffs() {
        l = l.lcm(c.denom());
    }
    let ints: Vec<BigInt> = p
        .coeffs()
        .iter()
        .map(|c| (c.0.clone() * rat(l.clone())).to_integer())
        .collect();
    let mut g = BigInt::zero();
    for c in &ints {
        g = g.gcd(c);
    }
    let sign = if ints.last().is_some_and(|c| c.is_negative()) {
        -BigInt::one()
    } else {
        BigInt::one()
    };
    ints.into_iter().map(|c| c / &g * &sign).collect()
}

fn int_poly(c: &[BigInt]) -> Poly<Q> {
    Poly::new(c.iter().map(|x| Q(rat(x.clone()))).collect())
}

/// The fraction with the smallest denominator in [lo, hi] (lo ≤ hi).
///
/// For 0 < lo: the integer ⌈lo⌉ when it is ≤ hi, else f + 1/x with f = ⌊lo⌋
/// and x the simplest fraction in [1/(hi − f), 1/(lo − f)]: the continued
/// fraction f₀ + 1/(f₁ + 1/(… + 1/n)), built on integer numerators and
/// denominators (no gcd until the end).
pub fn simplest_between(lo: &BigRational, hi: &BigRational) -> BigRational {
    if lo.is_positive() {
        simplest_positive(lo, hi)
    } else if hi.is_negative() {
        -simplest_positive(&-hi.clone(), &-lo.clone())
    } else {
        BigRational::zero()
    }
}

fn simplest_positive(lo: &BigRational, hi: &BigRational) -> BigRational {
    // [a/b, c/d] with every part positive.
    let (mut a, mut b) = (lo.numer().clone(), lo.denom().clone());
    let (mut c, mut d) = (hi.numer().clone(), hi.denom().clone());
    let mut terms = Vec::new();
    let last = loop {
        let (f, r) = a.div_rem(&b);
        let n = if r.is_zero() { f.clone() } else { &f + 1 };
        if &n * &d <= c {
            break n;
        }
        terms.push(f.clone());
        // [1/(c/d − f), 1/(a/b − f)] = [d/(c − f·d), b/(a − f·b)].
        let (na, nb) = (d.clone(), &c - &f * &d);
        let (nc, nd) = (b.clone(), r);
        (a, b, c, d) = (na, nb, nc, nd);
    };
    let (mut num, mut den) = (last, BigInt::one());
    for f in terms.into_iter().rev() {
        (num, den) = (&f * &num + &den, num);
    }
    BigRational::new(num, den)
}

/// Narrows the isolating interval `iv` of the root of the square-free `sf` (integer
/// coefficients `ints`) to width ≤ `w`, for the approximations of [`RealAlg::reduce`]:
/// Newton steps on dyadic points, y = x − p(x)/p′(x) rounded to 2^−K with K doubling,
/// each kept only when p changes sign across [y − 2⁸/2^K, y + 2⁸/2^K] inside the
/// current interval (then that interval isolates the same root); otherwise four steps
/// of bisection ([`Poly::refine`]). Quadratic convergence near a simple root replaces
/// about one exact evaluation per bit by one per doubling.
fn refine_newton(
    sf: &Poly<Q>,
    ints: &[BigInt],
    iv: &RootInterval,
    w: &BigRational,
) -> RootInterval {
    use super::descartes::scaled_at_dyadic;
    let dints: Vec<BigInt> = ints
        .iter()
        .enumerate()
        .skip(1)
        .map(|(i, c)| c * BigInt::from(i))
        .collect();
    let mut iv = iv.clone();
    let slack = 8usize;
    while !iv.is_exact() && iv.width() > *w {
        // k: the precision of the current width, 2^−k ≤ width.
        let width = iv.width();
        let k = (width.denom().bits() as i64 - width.numer().bits() as i64 + 2).max(1) as usize;
        let big_k = 2 * k + slack;
        let mid = (&iv.lo + &iv.hi) / rat(BigInt::from(2));
        let a = (&mid * rat(BigInt::one() << k)).floor().to_integer();
        let pv = scaled_at_dyadic(ints, &a, k);
        let dv = scaled_at_dyadic(&dints, &a, k);
        let mut done = false;
        if !dv.is_zero() {
            // x = a/2^k; p(x) = pv/2^(kn), p′(x) = dv/2^(k(n−1)): p/p′ = pv/(dv·2^k), and
            // y·2^K = a·2^(K−k) − pv·2^(K−k)/dv.
            let y = (&a << (big_k - k)) - ((&pv << (big_k - k)).div_floor(&dv));
            let s = BigInt::one() << slack;
            let (ylo, yhi) = (&y - &s, &y + &s);
            let lo = BigRational::new(ylo.clone(), BigInt::one() << big_k);
            let hi = BigRational::new(yhi.clone(), BigInt::one() << big_k);
            if lo > iv.lo && hi < iv.hi {
                let (sl, sh) = (
                    scaled_at_dyadic(ints, &ylo, big_k).signum(),
                    scaled_at_dyadic(ints, &yhi, big_k).signum(),
                );
                if sl.is_zero() {
                    return RootInterval {
                        lo: lo.clone(),
                        hi: lo,
                    };
                }
                if sh.is_zero() {
                    return RootInterval { lo: hi.clone(), hi };
                }
                if sl != sh {
                    iv = RootInterval { lo, hi };
                    done = true;
                }
            }
        }
        if !done {
            let w16 = iv.width() / rat(BigInt::from(16));
            let target = if w16 > *w { w16 } else { w.clone() };
            iv = sf.refine(&iv, &target);
        }
    }
    iv
}

/// What [`RealAlg::reduce`] learns about each root of one square-free
/// polynomial, computed once for all its roots.
pub(crate) struct RootCache {
    rational: Vec<std::cell::OnceCell<Option<BigRational>>>,
    approx: Vec<std::cell::OnceCell<BigRational>>,
    small_factors: std::cell::OnceCell<NoSmallFactors>,
}

impl RootCache {
    pub(crate) fn new(n: usize) -> Self {
        RootCache {
            rational: (0..n).map(|_| std::cell::OnceCell::new()).collect(),
            approx: (0..n).map(|_| std::cell::OnceCell::new()).collect(),
            small_factors: std::cell::OnceCell::new(),
        }
    }
}

/// The square-free part of a nonconstant `p` and isolating intervals of its real
/// roots, increasing; [`RealAlg::reduce_root`] makes one of them a [`RealAlg`].
pub(crate) fn isolated_roots(p: &Poly<Q>) -> Result<(Poly<Q>, Vec<RootInterval>)> {
    if p.is_constant() {
        return Err(AlgebraError::ConstantPolynomial);
    }
    let sf = p.squarefree_part();
    let ivs = sf.isolate_squarefree_roots();
    Ok((sf, ivs))
}

impl RealAlg {
    /// A rational, as an algebraic number of degree 1.
    pub fn from_rational(q: &BigRational) -> RealAlg {
        RealAlg {
            poly: Poly::new(vec![Q(-q.clone()), Q::one()]),
            iv: RootInterval {
                lo: q.clone(),
                hi: q.clone(),
            },
            minimal: true,
        }
    }

    /// The root of an irreducible `poly` in (lo, hi), which must isolate it;
    /// for callers that know both (as √q for a rational non-square q, whose
    /// x² − q is irreducible over Q), so that no factor search is needed.
    pub(crate) fn from_minimal_isolated(
        poly: Poly<Q>,
        lo: BigRational,
        hi: BigRational,
    ) -> RealAlg {
        RealAlg {
            poly,
            iv: RootInterval { lo, hi },
            minimal: true,
        }
    }

    /// Every distinct real root of `p` strictly between `lo` and `hi`, in
    /// increasing order (only those are reduced to minimal polynomials).
    pub fn roots_between(p: &Poly<Q>, lo: &BigRational, hi: &BigRational) -> Result<Vec<RealAlg>> {
        if p.is_constant() {
            return Err(AlgebraError::ConstantPolynomial);
        }
        let sf = p.squarefree_part();
        let mut ivs = sf.isolate_squarefree_roots();
        let mut keep = Vec::new();
        let (root_at_lo, root_at_hi) = (sf.sign_at(lo) == 0, sf.sign_at(hi) == 0);
        for (i, iv) in ivs.iter_mut().enumerate() {
            loop {
                // An interval holding an end that is itself a root holds that root only.
                let holds = |x: &BigRational| !iv.is_exact() && &iv.lo < x && x < &iv.hi;
                if (root_at_lo && holds(lo)) || (root_at_hi && holds(hi)) {
                    break;
                }
                if (iv.hi <= *lo || iv.lo >= *hi) && !(iv.is_exact() && &iv.lo > lo && &iv.lo < hi)
                {
                    break;
                }
                if iv.lo >= *lo && iv.hi <= *hi {
                    let inside = if iv.is_exact() {
                        &iv.lo > lo && &iv.lo < hi
                    } else {
                        true
                    };
                    if inside {
                        keep.push(i);
                    }
                    break;
                }
                let w = iv.width() / rat(BigInt::from(4));
                *iv = sf.refine(iv, &w);
            }
        }
        let cache = RootCache::new(ivs.len());
        Ok(keep
            .into_iter()
            .map(|i| RealAlg::reduce(&sf, &ivs, i, &cache))
            .collect())
    }

    /// Every distinct real root of `p` in the open interval (0, 1), increasing: the
    /// minimiser's critical points. Isolated by Descartes' rule of signs
    /// ([`super::descartes`]) on the primitive integer square-free part (`p` itself when
    /// a prime proves it square-free, [`super::modular::squarefree_mod_p`], else Yun's
    /// part), every real root isolated so, and the roots inside reduced as
    /// [`Self::roots_between`] reduces them.
    ///
    /// ```
    /// use redimu::algebra::{Poly, Q, RealAlg};
    /// // (3u − 1)(5u² − 5u + 1)(u − 2): 1/3 and (5 ± √5)/10 in (0, 1)
    /// let p = Poly::<Q>::from_ints(&[-1, 3]) * &Poly::from_ints(&[1, -5, 5]) * &Poly::from_ints(&[-2, 1]);
    /// let r = RealAlg::unit_roots(&p).unwrap();
    /// let s: Vec<String> = r.iter().map(|x| x.to_string()).collect();
    /// assert_eq!(s, ["(5 - sqrt(5))/10", "1/3", "(5 + sqrt(5))/10"]);
    /// ```
    pub fn unit_roots(p: &Poly<Q>) -> Result<Vec<RealAlg>> {
        if p.is_constant() {
            return Err(AlgebraError::ConstantPolynomial);
        }
        let whole = primitive_integer(p);
        let ints = if super::modular::squarefree_mod_p(&whole) {
            whole
        } else {
            primitive_integer(&p.squarefree_part())
        };
        let sf = int_poly(&ints);
        let ivs = super::descartes::real_roots(&ints);
        let (zero, one) = (BigRational::zero(), BigRational::one());
        let inside = |iv: &RootInterval| {
            iv.lo >= zero && iv.hi <= one && !(iv.is_exact() && (iv.lo == zero || iv.lo == one))
        };
        let cache = RootCache::new(ivs.len());
        Ok((0..ivs.len())
            .filter(|&i| inside(&ivs[i]))
            .map(|i| RealAlg::reduce(&sf, &ivs, i, &cache))
            .collect())
    }

    /// Every distinct real root of `p`, in increasing order.
    pub fn roots_of(p: &Poly<Q>) -> Result<Vec<RealAlg>> {
        let (sf, ivs) = isolated_roots(p)?;
        let cache = RootCache::new(ivs.len());
        Ok((0..ivs.len())
            .map(|i| RealAlg::reduce(&sf, &ivs, i, &cache))
            .collect())
    }

    /// The isolating intervals of the square-free `sf`, and the indices of
    /// those whose root lies in the open interval (lo, hi) (or is lo = hi).
    pub fn roots_inside(
        sf: &Poly<Q>,
        lo: &BigRational,
        hi: &BigRational,
    ) -> Result<(Vec<RootInterval>, Vec<usize>)> {
        let ivs = sf.isolate_real_roots()?;
        let inside: Vec<usize> = (0..ivs.len())
            .filter(|&i| {
                let x = RealAlg::reduce_no(sf, &ivs[i]);
                x.strictly_between(lo, hi) || (lo == hi && ivs[i].is_exact() && &ivs[i].lo == lo)
            })
            .collect();
        Ok((ivs, inside))
    }

    /// The only root of `p` in the open interval (lo, hi) (or lo itself when
    /// lo = hi): an error when there is not exactly one.
    pub fn from_interval(p: &Poly<Q>, lo: &BigRational, hi: &BigRational) -> Result<RealAlg> {
        if p.is_constant() {
            return Err(AlgebraError::ConstantPolynomial);
        }
        let sf = p.squarefree_part();
        if lo == hi && sf.sign_at(lo) == 0 {
            // Isolation need not land on a rational root exactly.
            return Ok(RealAlg::from_rational(lo));
        }
        let (ivs, inside) = Self::roots_inside(&sf, lo, hi)?;
        if inside.len() != 1 {
            return Err(AlgebraError::Domain {
                message: format!(
                    "root({}, {}, {}) names {} roots, not exactly one",
                    sf.fmt_var("x"),
                    lo,
                    hi,
                    inside.len()
                ),
            });
        }
        Ok(RealAlg::reduce(
            &sf,
            &ivs,
            inside[0],
            &RootCache::new(ivs.len()),
        ))
    }

    /// Root `i` of the square-free `sf` (isolated by `ivs`, [`isolated_roots`]) as
    /// [`Self::roots_of`] gives it, reduced alone (`cache` serves the other roots of
    /// the same `sf`).
    pub(crate) fn reduce_root(
        sf: &Poly<Q>,
        ivs: &[RootInterval],
        i: usize,
        cache: &RootCache,
    ) -> RealAlg {
        RealAlg::reduce(sf, ivs, i, cache)
    }

    /// The root of the square-free `sf` in `iv`, not reduced (its polynomial is
    /// `sf`, not certified minimal): for comparisons and refinement before the
    /// reduction of the one root that is kept.
    pub(crate) fn reduce_no(sf: &Poly<Q>, iv: &RootInterval) -> RealAlg {
        RealAlg {
            poly: sf.clone(),
            iv: iv.clone(),
            minimal: false,
        }
    }

    fn strictly_between(&self, lo: &BigRational, hi: &BigRational) -> bool {
        let l = RealAlg::from_rational(lo);
        let h = RealAlg::from_rational(hi);
        self.cmp(&l) == Ordering::Greater && self.cmp(&h) == Ordering::Less
    }

    /// Reduces root `i` of the square-free `sf` (isolated by `ivs`) to its
    /// minimal polynomial where that can be certified (module doc).
    fn reduce(sf: &Poly<Q>, ivs: &[RootInterval], i: usize, cache: &RootCache) -> RealAlg {
        let iv = &ivs[i];
        if iv.is_exact() {
            return RealAlg::from_rational(&iv.lo);
        }
        let ints = primitive_integer(sf);
        // The same roots with integer coefficients: exact signs without gcds.
        let sf = &int_poly(&ints);
        let lc = ints.last().expect("nonconstant").abs();
        let degree = sf.degree().expect("nonconstant");
        if degree <= 2 {
            return Self::reduce_small(&ints, iv);
        }
        // Primes that prove there is no factor of degree 1 (or 2) spare the search.
        let none = *cache
            .small_factors
            .get_or_init(|| super::modular::no_small_factors(&ints));
        if none.quadratic {
            return RealAlg {
                poly: int_poly(&ints),
                iv: iv.clone(),
                minimal: degree <= 4,
            };
        }
        let fine = BigRational::new(BigInt::one(), &lc * &lc * BigInt::from(2));
        let rational_root = |j: usize| -> Option<BigRational> {
            if none.linear {
                return None;
            }
            cache.rational[j]
                .get_or_init(|| {
                    let r = refine_newton(sf, &ints, &ivs[j], &fine);
                    if r.is_exact() {
                        return Some(r.lo);
                    }
                    let cand = simplest_between(&r.lo, &r.hi);
                    sf.eval(&Q(cand.clone())).is_zero().then_some(cand)
                })
                .clone()
        };
        if let Some(r) = rational_root(i) {
            return RealAlg::from_rational(&r);
        }
        // Approximations of every real root close enough that lc(θ + z) and
        // lc·θz round to the right integers: |error| ≤ ε/2 with
        // ε = 1/(8·lc·(B + 1)), B a bound on the roots.
        let bound = sf.root_bound();
        let eps = (BigRational::from_integer(BigInt::from(8))
            * rat(lc.clone())
            * (bound + BigRational::one()))
        .recip();
        let approx = |j: usize| {
            cache.approx[j]
                .get_or_init(|| {
                    let r = refine_newton(sf, &ints, &ivs[j], &eps);
                    (&r.lo + &r.hi) / rat(BigInt::from(2))
                })
                .clone()
        };
        let theta = approx(i);
        let lcq = rat(lc.clone());
        let sf_at: Vec<BigInt> = [2i64, 3]
            .iter()
            .map(|&t| {
                let t = BigInt::from(t);
                ints.iter()
                    .rev()
                    .fold(BigInt::zero(), |acc, c| acc * &t + c)
            })
            .collect();
        let mut rest = sf.clone();
        for j in 0..ivs.len() {
            if j == i {
                continue;
            }
            if let Some(r) = rational_root(j) {
                let lin = Poly::new(vec![Q(-r), Q::one()]);
                if let Ok(q) = rest.exact_div(&lin) {
                    rest = q;
                }
                continue;
            }
            let z = approx(j);
            let b = ((&theta + &z) * &lcq).round().to_integer();
            let c = (&theta * &z * &lcq).round().to_integer();
            // A primitive integer factor q of the integer sf has q(t) | sf(t) at every
            // integer t (Gauss): two integer tests spare most exact divisions.
            let g = c.gcd(&b).gcd(&lc);
            let prim = [&c / &g, -&b / &g, &lc / &g];
            let at = |t: i64| {
                let t = BigInt::from(t);
                (&prim[2] * &t + &prim[1]) * &t + &prim[0]
            };
            let passes = [(2i64, &sf_at[0]), (3, &sf_at[1])].iter().all(|(t, v)| {
                let q = at(*t);
                q.is_zero() || (*v % &q).is_zero()
            });
            let cand = int_poly(&[c, -b, lc.clone()]);
            if passes && sf.divrem(&cand).map(|(_, r)| r.is_zero()).unwrap_or(false) {
                let quad = cand.monic();
                if quad.sign_at(&iv.lo) * quad.sign_at(&iv.hi) < 0 {
                    return RealAlg {
                        poly: int_poly(&primitive_integer(&quad)),
                        iv: iv.clone(),
                        minimal: true,
                    };
                }
                if let Ok(q) = rest.exact_div(&quad) {
                    rest = q;
                }
            }
        }
        let d = rest.degree().unwrap_or(0);
        RealAlg {
            poly: int_poly(&primitive_integer(&rest)),
            iv: iv.clone(),
            minimal: d <= 4,
        }
    }

    /// [`Self::reduce`] of the root in the isolating `iv` (not a point) of a square-free
    /// `c₀ + c₁x (+ c₂x²)` with primitive integer `ints`: −c₀/c₁; for degree 2 a
    /// rational root exactly when the discriminant c₁² − 4c₂c₀ is a square k²,
    /// (−c₁ ± k)/(2c₂), the one inside `iv`; else the quadratic, minimal.
    fn reduce_small(ints: &[BigInt], iv: &RootInterval) -> RealAlg {
        if ints.len() == 2 {
            return RealAlg::from_rational(&BigRational::new(-ints[0].clone(), ints[1].clone()));
        }
        let (c0, c1, c2) = (&ints[0], &ints[1], &ints[2]);
        let disc = c1 * c1 - BigInt::from(4) * c2 * c0;
        let k = disc.sqrt();
        if &k * &k == disc {
            let den = BigInt::from(2) * c2;
            let r = BigRational::new(-c1 - &k, den.clone());
            let r = if iv.lo < r && r < iv.hi {
                r
            } else {
                BigRational::new(-c1 + k, den)
            };
            return RealAlg::from_rational(&r);
        }
        RealAlg {
            poly: int_poly(ints),
            iv: iv.clone(),
            minimal: true,
        }
    }

    /// The defining polynomial (integer, primitive, positive leading coefficient).
    pub fn poly(&self) -> &Poly<Q> {
        &self.poly
    }
    /// Whether [`Self::poly`] is certified to be the minimal polynomial.
    pub fn is_minimal(&self) -> bool {
        self.minimal
    }
    /// The degree of the defining polynomial.
    pub fn degree(&self) -> usize {
        self.poly.degree().unwrap_or(0)
    }
    /// The current isolating interval.
    pub fn interval(&self) -> &RootInterval {
        &self.iv
    }
    /// The value when it is rational.
    pub fn as_rational(&self) -> Option<BigRational> {
        if self.iv.is_exact() {
            Some(self.iv.lo.clone())
        } else if self.degree() == 1 {
            let c = self.poly.coeffs();
            Some(-(c[0].0.clone() / &c[1].0))
        } else {
            None
        }
    }
    /// Narrows the isolating interval to width ≤ `w`.
    pub fn refine(&mut self, w: &BigRational) {
        self.iv = self.poly.refine(&self.iv, w);
    }
    /// An f64 interval holding the value: the isolating interval narrowed to a width of
    /// 2⁻⁶⁰ of its larger end (2⁻¹²⁰ at least), each end rounded to f64 and moved one ulp
    /// outward (a rational is enclosed by its rounding and the ulps either side).
    pub fn f64_enclosure(&self) -> super::f64_interval::F64Interval {
        let r = |q: &BigRational| super::rational::rational_to_f64(q);
        let iv = if let Some(q) = self.as_rational() {
            RootInterval {
                lo: q.clone(),
                hi: q,
            }
        } else {
            let scale = self.iv.lo.abs().max(self.iv.hi.abs());
            let tiny = BigRational::new(BigInt::one(), BigInt::one() << 60usize);
            let w = (scale * &tiny).max(&tiny * &tiny);
            self.poly.refine(&self.iv, &w)
        };
        super::f64_interval::F64Interval {
            lo: r(&iv.lo).next_down(),
            hi: r(&iv.hi).next_up(),
        }
    }

    /// The value as an f64 (refined to a relative 2⁻⁶⁰ first).
    pub fn to_f64(&self) -> f64 {
        if let Some(q) = self.as_rational() {
            return super::rational::rational_to_f64(&q);
        }
        self.poly.root_to_f64(&self.iv)
    }

    /// The exact sign of q(θ) for a polynomial q over Q.
    pub fn sign_of(&self, q: &Poly<Q>) -> i32 {
        if q.is_zero() {
            return 0;
        }
        if let Some(r) = self.as_rational() {
            return q.sign_at(&r);
        }
        let g = q.gcd(&self.poly);
        if !g.is_constant() && g.sign_at(&self.iv.lo) * g.sign_at(&self.iv.hi) < 0 {
            return 0;
        }
        // θ is not a root of q: narrow until q has no root in the interval.
        let mut iv = self.iv.clone();
        loop {
            if (q.is_constant() || q.count_roots(&iv.lo, &iv.hi).unwrap_or(1) == 0)
                && q.sign_at(&iv.hi) != 0
            {
                return q.sign_at(&iv.hi);
            }
            let w = iv.width() / rat(BigInt::from(4));
            iv = self.poly.refine(&iv, &w);
            if iv.is_exact() {
                return q.sign_at(&iv.lo);
            }
        }
    }

    /// The value as an element of `tower` when the degree is at most 2
    /// (adjoining the square root of the discriminant if needed).
    pub fn to_surd(&self, tower: &mut Tower) -> Result<Surd> {
        if let Some(q) = self.as_rational() {
            return Ok(Surd::Rat(q));
        }
        let (p0, p1, sgn, disc, den) = self.radical_parts().ok_or(AlgebraError::Domain {
            message: format!("{self} has degree {}: no square-root form", self.degree()),
        })?;
        let r = tower.sqrt(&Surd::Rat(rat(disc)))?;
        let s = Surd::Rat(BigRational::new(p0, den.clone()))
            + &(Surd::Rat(BigRational::new(p1 * sgn, den)) * &r);
        Ok(s)
    }

    /// For degree 2: (A, B, ±1, m, D) with θ = (A ± B√m)/D, m square-free
    /// after trial division, D > 0, gcd(A, B, D) = 1.
    fn radical_parts(&self) -> Option<(BigInt, BigInt, BigInt, BigInt, BigInt)> {
        if self.degree() != 2 {
            return None;
        }
        let c = primitive_integer(&self.poly);
        let (c0, b, a) = (&c[0], &c[1], &c[2]);
        let disc = b * b - BigInt::from(4) * a * c0;
        let (k, m) = split_square(&disc);
        // θ = (−b ± k√m)/(2a); the + root is the larger one (a > 0).
        let plus = {
            let t = RealAlg::from_rational(&BigRational::new(-b.clone(), BigInt::from(2) * a));
            self.cmp(&t) == Ordering::Greater
        };
        let (mut p0, mut p1, mut den) = (-b.clone(), k, BigInt::from(2) * a);
        let g = p0.gcd(&p1).gcd(&den);
        p0 /= &g;
        p1 /= &g;
        den /= &g;
        let sgn = if plus { BigInt::one() } else { -BigInt::one() };
        Some((p0, p1, sgn, m, den))
    }

    /// Exact comparison.
    ///
    /// ```
    /// use redimu::algebra::{Poly, Q, RealAlg};
    /// use std::cmp::Ordering;
    /// // x² + x − 1: roots (−1 ∓ √5)/2, isolated in (−2, 0) and (0, 2)
    /// let r = RealAlg::roots_of(&Poly::<Q>::from_ints(&[-1, 1, 1])).unwrap();
    /// let one = RealAlg::from_rational(&Q::int(1).0);
    /// let half = RealAlg::from_rational(&Q::frac(-1, 2).0);
    /// assert_eq!(r[1].cmp(&one), Ordering::Less);
    /// assert_eq!(r[0].cmp(&half), Ordering::Less);
    /// assert_eq!(r[0].to_string(), "(-1 - sqrt(5))/2");
    /// ```
    #[allow(clippy::should_implement_trait)]
    pub fn cmp(&self, other: &RealAlg) -> Ordering {
        match (self.as_rational(), other.as_rational()) {
            (Some(a), Some(b)) => return a.cmp(&b),
            (Some(a), None) => return other.cmp_rational(&a).reverse(),
            (None, Some(b)) => return self.cmp_rational(&b),
            _ => {}
        }
        let (mut a, mut b) = (self.iv.clone(), other.iv.clone());
        let g = self.poly.gcd(&other.poly);
        loop {
            if a.hi < b.lo {
                return Ordering::Less;
            }
            if b.hi < a.lo {
                return Ordering::Greater;
            }
            let lo = a.lo.clone().max(b.lo.clone());
            let hi = a.hi.clone().min(b.hi.clone());
            if !g.is_constant()
                && lo < hi
                && g.count_roots(&lo, &hi).unwrap_or(0) > 0
                && g.sign_at(&hi) != 0
            {
                return Ordering::Equal;
            }
            a = self.poly.refine(&a, &(a.width() / rat(BigInt::from(4))));
            b = other.poly.refine(&b, &(b.width() / rat(BigInt::from(4))));
            if a.is_exact() || b.is_exact() {
                let (x, y) = (
                    RealAlg::from_exactish(self, a.clone()),
                    RealAlg::from_exactish(other, b.clone()),
                );
                return x.cmp(&y);
            }
        }
    }

    fn from_exactish(orig: &RealAlg, iv: RootInterval) -> RealAlg {
        if iv.is_exact() {
            RealAlg::from_rational(&iv.lo)
        } else {
            RealAlg {
                poly: orig.poly.clone(),
                iv,
                minimal: orig.minimal,
            }
        }
    }

    fn cmp_rational(&self, q: &BigRational) -> Ordering {
        if q <= &self.iv.lo {
            return Ordering::Greater;
        }
        if q >= &self.iv.hi {
            return Ordering::Less;
        }
        if self.poly.sign_at(q) == 0 {
            return Ordering::Equal;
        }
        // Same sign as at lo: no sign change in (lo, q], so the root is above q.
        let s = self.poly.sign_at(q);
        if s == self.poly.sign_at(&self.iv.lo) {
            Ordering::Greater
        } else {
            Ordering::Less
        }
    }
}

/// (k, m) with n = k²·m, m free of square factors below 10⁴ (trial division).
fn split_square(n: &BigInt) -> (BigInt, BigInt) {
    let mut m = n.clone();
    let mut k = BigInt::one();
    let mut p = BigInt::from(2);
    let limit = BigInt::from(10_000);
    while p <= limit && &p * &p <= m {
        let pp = &p * &p;
        while (&m % &pp).is_zero() {
            m /= &pp;
            k *= &p;
        }
        p += 1;
    }
    let r = m.sqrt();
    if &r * &r == m {
        k *= &r;
        m = BigInt::one();
    }
    (k, m)
}

impl PartialEq for RealAlg {
    fn eq(&self, other: &RealAlg) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl fmt::Display for RealAlg {
    /// A rational, `(A ± B*sqrt(m))/D` for degree 2, else `root(POLY, LO, HI)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(q) = self.as_rational() {
            return fmt_rational(&q, f);
        }
        if let Some((p0, p1, sgn, m, den)) = self.radical_parts() {
            let root = if p1.is_one() {
                format!("sqrt({m})")
            } else {
                format!("{p1}*sqrt({m})")
            };
            let op = if sgn.is_positive() { "+" } else { "-" };
            let body = if p0.is_zero() {
                if sgn.is_positive() {
                    root
                } else {
                    format!("-{root}")
                }
            } else {
                format!("{p0} {op} {root}")
            };
            return if den.is_one() {
                write!(f, "{body}")
            } else if p0.is_zero() {
                write!(f, "{body}/{den}")
            } else {
                write!(f, "({body})/{den}")
            };
        }
        write!(f, "root({}, ", self.poly.fmt_var("x"))?;
        fmt_rational(&self.iv.lo, f)?;
        write!(f, ", ")?;
        fmt_rational(&self.iv.hi, f)?;
        write!(f, ")")
    }
}

/// √v as a string: the square root's own form when it is rational or
/// quadratic, else `sqrt(v)` when v is, else the root's `root(...)` form.
pub fn sqrt_text(v: &RealAlg, root: &RealAlg) -> String {
    if root.degree() <= 2 {
        root.to_string()
    } else if v.degree() <= 2 {
        format!("sqrt({v})")
    } else {
        root.to_string()
    }
}
