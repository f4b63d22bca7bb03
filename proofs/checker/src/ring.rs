//! The ring of the mounting angle: `A(u) + B(u)·s + C(u)·c + D(u)·s·c` with
//! s = sin α, c = cos α, u = s² (so c² = 1 − u) and A … D polynomials in u
//! over the tower ([`Num`]). Since s, c, s·c are independent over the
//! functions of u, an element is 0 exactly when all four parts are.
//! [`Frac`] is a quotient of two elements; 3-column matrices of elements give
//! G = HᵀH, det and adj.

use crate::poly::QPoly;
use crate::tower::Num;
use num_rational::BigRational as Q;

/// A polynomial in u over the tower.
type UPoly = Vec<Num>;

fn trim(mut p: UPoly) -> UPoly {
    while p.last().is_some_and(|c| c.is_structurally_zero()) {
        p.pop();
    }
    p
}

fn uadd(a: &UPoly, b: &UPoly) -> UPoly {
    let n = a.len().max(b.len());
    let z = Num::default();
    trim(
        (0..n)
            .map(|i| a.get(i).unwrap_or(&z).add(b.get(i).unwrap_or(&z)))
            .collect(),
    )
}

fn umul(a: &UPoly, b: &UPoly) -> UPoly {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut r = vec![Num::default(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            r[i + j] = r[i + j].add(&x.mul(y));
        }
    }
    trim(r)
}

/// An element of the α-ring: `parts[k]` multiplies s^(k&1)·c^(k>>1).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Alpha {
    parts: [UPoly; 4],
}

impl Alpha {
    /// A constant of the tower.
    pub fn num(x: Num) -> Alpha {
        let mut a = Alpha::default();
        a.parts[0] = trim(vec![x]);
        a
    }
    /// An integer.
    pub fn int(k: i64) -> Alpha {
        Alpha::num(Num::int(k))
    }
    /// The variable u, s or c.
    pub fn var(name: &str) -> Option<Alpha> {
        let mut a = Alpha::default();
        match name {
            "u" | "R" => a.parts[0] = vec![Num::default(), Num::int(1)],
            "s" => a.parts[1] = vec![Num::int(1)],
            "c" => a.parts[2] = vec![Num::int(1)],
            _ => return None,
        }
        Some(a)
    }
    /// Sum.
    pub fn add(&self, o: &Alpha) -> Alpha {
        let mut r = Alpha::default();
        for k in 0..4 {
            r.parts[k] = uadd(&self.parts[k], &o.parts[k]);
        }
        r
    }
    /// Negation.
    pub fn neg(&self) -> Alpha {
        let mut r = self.clone();
        for p in r.parts.iter_mut() {
            for c in p.iter_mut() {
                *c = c.neg();
            }
        }
        r
    }
    /// Difference.
    pub fn sub(&self, o: &Alpha) -> Alpha {
        self.add(&o.neg())
    }
    /// Product, with s·s = u and c·c = 1 − u.
    pub fn mul(&self, o: &Alpha) -> Alpha {
        let u: UPoly = vec![Num::default(), Num::int(1)];
        let one_minus_u: UPoly = vec![Num::int(1), Num::int(-1)];
        let mut r = Alpha::default();
        for i in 0..4 {
            if self.parts[i].is_empty() {
                continue;
            }
            for j in 0..4 {
                if o.parts[j].is_empty() {
                    continue;
                }
                let mut p = umul(&self.parts[i], &o.parts[j]);
                if i & j & 1 != 0 {
                    p = umul(&p, &u);
                }
                if i & j & 2 != 0 {
                    p = umul(&p, &one_minus_u);
                }
                r.parts[i ^ j] = uadd(&r.parts[i ^ j], &p);
            }
        }
        r
    }
    /// Whether it is 0 (every coefficient of every part is 0, see [`Num::sign`]).
    pub fn is_zero(&self) -> Result<bool, String> {
        for p in &self.parts {
            for c in p {
                if !c.is_zero()? {
                    return Ok(false);
                }
            }
        }
        Ok(true)
    }
    /// Part k (the coefficient of s^(k&1)·c^(k>>1)) as a polynomial in u.
    pub fn part(&self, k: usize) -> &[Num] {
        &self.parts[k]
    }
    /// The constant, when it is one.
    pub fn as_num(&self) -> Option<Num> {
        if self.parts[1..].iter().any(|p| !p.is_empty()) || self.parts[0].len() > 1 {
            return None;
        }
        Some(self.parts[0].first().cloned().unwrap_or_default())
    }
    /// The polynomial in u over Q, when it is one.
    pub fn as_qpoly(&self) -> Option<QPoly> {
        if self.parts[1..].iter().any(|p| !p.is_empty()) {
            return None;
        }
        let c: Option<Vec<Q>> = self.parts[0].iter().map(|x| x.as_rat()).collect();
        Some(QPoly(c?).trim())
    }
    /// The conjugate under s → −s (when `s`) and c → −c (when `c`).
    pub fn conj(&self, s: bool, c: bool) -> Alpha {
        let mut r = self.clone();
        for (k, p) in r.parts.iter_mut().enumerate() {
            if (s && k & 1 != 0) != (c && k & 2 != 0) {
                for x in p.iter_mut() {
                    *x = x.neg();
                }
            }
        }
        r
    }
    /// The norm down to Q: N = x·x̄ₛ·x̄_c·x̄ₛ_c (a polynomial in u over the
    /// tower), then N·N̄ under g_k → −g_k for the last generator k its
    /// coefficients use, until they are rational. Every zero of x in
    /// 0 < u < 1 is a root of it; None when the parts s, c, s·c of N are not 0.
    pub fn norm_q(&self) -> Option<QPoly> {
        let n = self
            .mul(&self.conj(true, false))
            .mul(&self.conj(false, true))
            .mul(&self.conj(true, true));
        if n.parts[1..].iter().any(|p| !p.is_empty()) {
            return None;
        }
        let mut p = n.parts[0].clone();
        while let Some(k) = p.iter().filter_map(|c| c.top()).max() {
            let q: UPoly = p.iter().map(|c| c.flip(k)).collect();
            p = umul(&p, &q);
        }
        let c: Option<Vec<Q>> = p.iter().map(|x| x.as_rat()).collect();
        Some(QPoly(c?).trim())
    }
    /// Product by a tower constant.
    pub fn scale(&self, x: &Num) -> Alpha {
        self.mul(&Alpha::num(x.clone()))
    }
    /// The value at an angle: u, s = √u, c = √(1 − u) given as tower numbers.
    pub fn at(&self, u: &Num, s: &Num, c: &Num) -> Num {
        let basis = [Num::int(1), s.clone(), c.clone(), s.mul(c)];
        let mut acc = Num::default();
        for (p, b) in self.parts.iter().zip(basis.iter()) {
            let v = p
                .iter()
                .rev()
                .fold(Num::default(), |acc, x| acc.mul(u).add(x));
            acc = acc.add(&v.mul(b));
        }
        acc
    }
}

/// A quotient n/d of α-ring elements, d ≠ 0.
#[derive(Clone, Debug)]
pub struct Frac {
    /// Numerator.
    pub n: Alpha,
    /// Denominator.
    pub d: Alpha,
}

impl Frac {
    /// n/1.
    pub fn of(n: Alpha) -> Frac {
        Frac {
            n,
            d: Alpha::int(1),
        }
    }
    /// A constant denominator is folded into the numerator.
    fn norm(self) -> Result<Frac, String> {
        match self.d.as_num() {
            Some(k) => Ok(Frac::of(self.n.scale(&k.inv()?))),
            None => Ok(self),
        }
    }
    /// Sum.
    pub fn add(&self, o: &Frac) -> Result<Frac, String> {
        Frac {
            n: self.n.mul(&o.d).add(&o.n.mul(&self.d)),
            d: self.d.mul(&o.d),
        }
        .norm()
    }
    /// Negation.
    pub fn neg(&self) -> Frac {
        Frac {
            n: self.n.neg(),
            d: self.d.clone(),
        }
    }
    /// Product.
    pub fn mul(&self, o: &Frac) -> Result<Frac, String> {
        Frac {
            n: self.n.mul(&o.n),
            d: self.d.mul(&o.d),
        }
        .norm()
    }
    /// Quotient; the divisor must be non-zero.
    pub fn div(&self, o: &Frac) -> Result<Frac, String> {
        if o.n.is_zero()? {
            return Err("division by zero".into());
        }
        Frac {
            n: self.n.mul(&o.d),
            d: self.d.mul(&o.n),
        }
        .norm()
    }
    /// Whether a/b = c/d, i.e. a·d − c·b = 0.
    pub fn same(&self, o: &Frac) -> Result<bool, String> {
        self.n.mul(&o.d).sub(&o.n.mul(&self.d)).is_zero()
    }
    /// The element, when the denominator is 1.
    pub fn whole(&self) -> Option<Alpha> {
        (self.d == Alpha::int(1)).then(|| self.n.clone())
    }
}

/// A matrix of α-ring elements, by rows.
pub type Mat = Vec<Vec<Alpha>>;

/// G = HᵀH of a matrix with 3 columns.
pub fn gram(h: &Mat) -> Mat {
    (0..3)
        .map(|i| {
            (0..3)
                .map(|j| {
                    h.iter()
                        .fold(Alpha::default(), |acc, r| acc.add(&r[i].mul(&r[j])))
                })
                .collect()
        })
        .collect()
}

/// The 2×2 minor of a 3×3 matrix without row i and column j.
fn minor(g: &Mat, i: usize, j: usize) -> Alpha {
    let r: Vec<usize> = (0..3).filter(|&k| k != i).collect();
    let c: Vec<usize> = (0..3).filter(|&k| k != j).collect();
    g[r[0]][c[0]]
        .mul(&g[r[1]][c[1]])
        .sub(&g[r[0]][c[1]].mul(&g[r[1]][c[0]]))
}

/// adj G: entry (i, j) is (−1)^(i+j) times the minor without row j, column i.
pub fn adjugate(g: &Mat) -> Mat {
    (0..3)
        .map(|i| {
            (0..3)
                .map(|j| {
                    let m = minor(g, j, i);
                    if (i + j) % 2 == 0 {
                        m
                    } else {
                        m.neg()
                    }
                })
                .collect()
        })
        .collect()
}

/// det G by the first row.
pub fn det(g: &Mat) -> Alpha {
    (0..3).fold(Alpha::default(), |acc, j| {
        let t = g[0][j].mul(&minor(g, 0, j));
        if j % 2 == 0 {
            acc.add(&t)
        } else {
            acc.sub(&t)
        }
    })
}

/// The trace.
pub fn trace(g: &Mat) -> Alpha {
    (0..3).fold(Alpha::default(), |acc, i| acc.add(&g[i][i]))
}
