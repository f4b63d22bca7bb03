//! A small LaTeX printer for the engine's objects, for GitHub's math
//! rendering: rationals, tower constants with `\sqrt{}`, polynomials and
//! rational functions of u, α-ring elements in s = sin α, c = cos α,
//! matrices as `pmatrix`.

use crate::algebra::{AlphaOver, Matrix, Poly, RatFunc, RealAlg, Ring, Surd, Tower, Q};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// An object with a LaTeX form, as a list of signed summands.
pub trait Tex {
    /// The summands: (negative, magnitude in LaTeX); "1" is the unit.
    fn terms(&self) -> Vec<(bool, String)>;
    /// The whole LaTeX form.
    fn tex(&self) -> String {
        join(&self.terms())
    }
}

/// Summands joined with their signs.
pub fn join(terms: &[(bool, String)]) -> String {
    if terms.is_empty() {
        return "0".into();
    }
    let mut out = String::new();
    for (i, (neg, mag)) in terms.iter().enumerate() {
        match (i, neg) {
            (0, true) => out.push('-'),
            (0, false) => {}
            (_, true) => out.push_str(" - "),
            (_, false) => out.push_str(" + "),
        }
        out.push_str(mag);
    }
    out
}

/// |q| in LaTeX.
pub fn rational_mag(q: &BigRational) -> String {
    let q = q.abs();
    if q.is_integer() {
        q.numer().to_string()
    } else {
        format!("\\frac{{{}}}{{{}}}", q.numer(), q.denom())
    }
}

/// A rational in LaTeX.
pub fn rational(q: &BigRational) -> String {
    if q.is_zero() {
        "0".into()
    } else {
        join(&[(q.is_negative(), rational_mag(q))])
    }
}

impl Tex for Q {
    fn terms(&self) -> Vec<(bool, String)> {
        if self.0.is_zero() {
            vec![]
        } else {
            vec![(self.0.is_negative(), rational_mag(&self.0))]
        }
    }
}

fn surd_monomials(x: &Surd, factor: &str, out: &mut Vec<(BigRational, String)>) {
    match x.top_parts() {
        None => {
            let q = x.as_rational().cloned().unwrap_or_default();
            if !q.is_zero() {
                out.push((q, factor.to_string()));
            }
        }
        Some((a, b, d)) => {
            surd_monomials(&a, factor, out);
            let f = format!("\\sqrt{{{}}}{factor}", d.tex());
            surd_monomials(&b, &f, out);
        }
    }
}

impl Tex for Surd {
    fn terms(&self) -> Vec<(bool, String)> {
        let mut m = Vec::new();
        surd_monomials(self, "", &mut m);
        m.into_iter()
            .map(|(q, f)| {
                let mag = if f.is_empty() {
                    rational_mag(&q)
                } else if q.abs().is_one() {
                    f
                } else {
                    format!("{}{f}", rational_mag(&q))
                };
                (q.is_negative(), mag)
            })
            .collect()
    }
}

/// A factor times a coefficient's summands: one signed summand when the
/// coefficient is a single term, else the parenthesised sum.
fn times(c: &[(bool, String)], factor: &str) -> Option<(bool, String)> {
    match c {
        [] => None,
        [(neg, mag)] if factor.is_empty() => Some((*neg, mag.clone())),
        [(neg, mag)] if mag == "1" => Some((*neg, factor.to_string())),
        [(neg, mag)] => Some((*neg, format!("{mag}{factor}"))),
        many if factor.is_empty() => Some((false, format!("\\left({}\\right)", join(many)))),
        many => Some((false, format!("\\left({}\\right){factor}", join(many)))),
    }
}

/// A polynomial in `var`, highest degree first.
pub fn poly_terms<F: Ring + Tex>(p: &Poly<F>, var: &str) -> Vec<(bool, String)> {
    let mut out = Vec::new();
    for (k, a) in p.coeffs().iter().enumerate().rev() {
        let power = match k {
            0 => String::new(),
            1 => var.to_string(),
            _ => format!("{var}^{{{k}}}"),
        };
        out.extend(times(&a.terms(), &power));
    }
    out
}

/// A polynomial in `var`.
pub fn poly_in<F: Ring + Tex>(p: &Poly<F>, var: &str) -> String {
    join(&poly_terms(p, var))
}

impl<F: Ring + Tex> Tex for Poly<F> {
    fn terms(&self) -> Vec<(bool, String)> {
        poly_terms(self, "u")
    }
}

/// Coefficients that may be rational.
pub trait AsRational {
    /// The rational value, if any.
    fn rational(&self) -> Option<BigRational>;
}
impl AsRational for Q {
    fn rational(&self) -> Option<BigRational> {
        Some(self.0.clone())
    }
}
impl AsRational for Surd {
    fn rational(&self) -> Option<BigRational> {
        self.as_rational().cloned()
    }
}

/// N/D over Q scaled to coprime integer coefficients, D's leading one positive.
pub fn integer_form(num: &[BigRational], den: &[BigRational]) -> (Poly<Q>, Poly<Q>) {
    let mut l = BigInt::one();
    for c in num.iter().chain(den) {
        l = l.lcm(c.denom());
    }
    let ln = BigRational::from_integer(l);
    let scaled =
        |v: &[BigRational]| -> Vec<BigInt> { v.iter().map(|c| (c * &ln).to_integer()).collect() };
    let (mut n, mut d) = (scaled(num), scaled(den));
    let mut g = BigInt::zero();
    for c in n.iter().chain(&d) {
        g = g.gcd(c);
    }
    if g.is_zero() {
        g = BigInt::one();
    }
    if d.iter()
        .rev()
        .find(|c| !c.is_zero())
        .is_some_and(|c| c.is_negative())
    {
        g = -g;
    }
    for c in n.iter_mut().chain(d.iter_mut()) {
        *c = &*c / &g;
    }
    let to = |v: Vec<BigInt>| {
        Poly::new(
            v.into_iter()
                .map(|c| Q(BigRational::from_integer(c)))
                .collect(),
        )
    };
    (to(n), to(d))
}

impl<F: crate::algebra::Field + Tex + AsRational> Tex for RatFunc<F> {
    fn terms(&self) -> Vec<(bool, String)> {
        let num: Option<Vec<BigRational>> =
            self.numer().coeffs().iter().map(|c| c.rational()).collect();
        let den: Option<Vec<BigRational>> =
            self.denom().coeffs().iter().map(|c| c.rational()).collect();
        match (num, den) {
            (Some(n), Some(d)) => {
                let (n, d) = integer_form(&n, &d);
                if d.is_constant() && d.coeff(0).0.is_one() {
                    return n.terms();
                }
                let nt = n.terms();
                if nt.len() == 1 {
                    let (neg, mag) = &nt[0];
                    return vec![(*neg, format!("\\frac{{{mag}}}{{{}}}", d.tex()))];
                }
                vec![(false, format!("\\frac{{{}}}{{{}}}", join(&nt), d.tex()))]
            }
            _ => {
                if self.is_poly() {
                    return self.numer().terms();
                }
                vec![(
                    false,
                    format!("\\frac{{{}}}{{{}}}", self.numer().tex(), self.denom().tex()),
                )]
            }
        }
    }
}

impl<C: crate::algebra::alpha::UVar + Tex> Tex for AlphaOver<C> {
    fn terms(&self) -> Vec<(bool, String)> {
        let mut out = Vec::new();
        for (part, mono) in self.parts().iter().zip(["", "s", "c", "sc"]) {
            if part.is_zero() {
                continue;
            }
            out.extend(times(&part.terms(), mono));
        }
        out
    }
}

/// A matrix as `pmatrix`.
pub fn matrix<T: Ring + Tex>(m: &Matrix<T>) -> String {
    let rows: Vec<String> = (0..m.rows())
        .map(|i| {
            (0..m.cols())
                .map(|j| m.get(i, j).tex())
                .collect::<Vec<_>>()
                .join(" & ")
        })
        .collect();
    format!(
        "\\begin{{pmatrix}} {} \\end{{pmatrix}}",
        rows.join(" \\\\ ")
    )
}

/// A row or column vector as `pmatrix`.
pub fn vector<T: Tex>(v: &[T], row: bool) -> String {
    let sep = if row { " & " } else { " \\\\ " };
    let parts: Vec<String> = v.iter().map(|x| x.tex()).collect();
    format!("\\begin{{pmatrix}} {} \\end{{pmatrix}}", parts.join(sep))
}

/// A real algebraic number: rational, in radicals when it is quadratic,
/// else the root of its polynomial in its isolating interval.
pub fn real_alg(x: &RealAlg) -> String {
    if let Some(q) = x.as_rational() {
        return rational(&q);
    }
    if x.degree() <= 2 {
        let mut t = Tower::new();
        if let Ok(s) = x.to_surd(&mut t) {
            return s.tex();
        }
    }
    let iv = x.interval();
    format!(
        "\\text{{the root of }} {} \\text{{ in }} \\left({}, {}\\right)",
        poly_in(x.poly(), "x"),
        rational(&iv.lo),
        rational(&iv.hi)
    )
}

/// Sensor names of indices, concatenated, or ∅.
pub fn set_name(sensors: &[String], idx: &[usize]) -> String {
    if idx.is_empty() {
        "∅".into()
    } else {
        idx.iter().map(|&i| sensors[i].as_str()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{parse_alpha, Tower};

    #[test]
    fn prints() {
        let mut t = Tower::new();
        let r5 = t.sqrt(&Surd::int(5)).unwrap();
        let x = (Surd::int(5) - &r5) * &Surd::frac(1, 10);
        assert_eq!(x.tex(), "\\frac{1}{2} - \\frac{1}{10}\\sqrt{5}");
        let f = parse_alpha("(3/2*u^2 - 2)/(u^2 - u)", &mut t).unwrap();
        assert_eq!(f.tex(), "\\frac{3u^{2} - 4}{2u^{2} - 2u}");
        let g = parse_alpha("s*c - u/2", &mut t).unwrap();
        assert_eq!(g.tex(), "-\\frac{u}{2} + sc");
    }
}
