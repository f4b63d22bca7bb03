//! A real quadratic tower modulo a prime: certificates that two monic polynomials
//! over the tower are coprime, without Euclid over the tower (whose monic
//! normalisations invert tower elements of ever larger height).
//!
//! Let K = Q(r₁)…(r_D), r_k = √d_k, and p an odd prime such that, level by level,
//! every d_k has a P-integral image that is a nonzero square ρ_k² in F_p (p ∤ the
//! denominators of its rational coordinates). Then x² − d_k splits into distinct factors
//! modulo the prime below, so there is a prime P of K with O_K/P = F_p and r_k ↦ ρ_k:
//! the map φ: a + b·r_k ↦ φ(a) + φ(b)·ρ_k (rationals n/d ↦ n·d⁻¹ mod p) is a ring
//! homomorphism on the P-integral elements ([`TowerModP::image`], `None` where a
//! denominator is divisible by p).
//!
//! **Coprimality.** For monic f, g ∈ K\[u\] with P-integral coefficients, a monic common
//! factor h of positive degree has P-integral coefficients (symmetric functions of
//! roots of f, integral over the integrally closed local ring O_P), so φ(h), monic of
//! the same degree, divides φ(f) and φ(g). Hence gcd(φ(f), φ(g)) = 1 over F_p proves
//! gcd(f, g) = 1 over K ([`TowerModP::coprime_classes`]). A prime for which the gcd is
//! not 1 proves nothing; the caller then keeps the two together.
//!
//! # Examples
//! ```
//! use redimu::algebra::{tower_mod::TowerModP, Poly, Surd, Tower, Ring};
//! let mut t = Tower::new();
//! let r2 = t.sqrt(&Surd::int(2)).unwrap();
//! let m = TowerModP::new(&t).unwrap();
//! // u − √2, u + √2 and (u − √2)(u + 1): the first and the third share a factor.
//! let f = Poly::new(vec![-r2.clone(), Surd::one()]);
//! let g = Poly::new(vec![r2.clone(), Surd::one()]);
//! let h = f.clone() * &Poly::new(vec![Surd::one(), Surd::one()]);
//! let classes = m.coprime_classes(&[f, g, h]);
//! assert_eq!(classes[0], classes[2]);
//! assert_ne!(classes[0], classes[1]);
//! ```

use super::modular::{inv, is_prime, monic, pow_u, rem, trim};
use super::poly::Poly;
use super::tower::{Surd, Tower};
use num_bigint::BigInt;
use num_integer::Integer;
use num_rational::BigRational;
use num_traits::ToPrimitive;

/// The first candidate prime: primes below 2³² keep every product of two residues
/// within u64.
const FIRST: u64 = (1 << 31) + 11;
/// How many candidates (numbers ≡ 3 mod 4) are tried before giving up.
const CANDIDATES: usize = 20_000;

/// The image of a tower in F_p: the prime and ρ_k, the image of r_k, from the bottom up.
#[derive(Clone, Debug)]
pub struct TowerModP {
    p: u64,
    roots: Vec<u64>,
    /// d_k, to check that an element lies in this tower (not another of the same depth).
    radicands: Vec<Surd>,
}

fn rational_image(q: &BigRational, p: u64) -> Option<u64> {
    let pb = BigInt::from(p);
    let d = q.denom().mod_floor(&pb).to_u64()?;
    if d == 0 {
        return None;
    }
    let n = q.numer().mod_floor(&pb).to_u64()?;
    Some(n * inv(d, p) % p)
}

impl TowerModP {
    /// The first prime p ≡ 3 (mod 4) above 2³¹ at which every radicand of `tower` has a
    /// nonzero square image (√a = a^((p+1)/4) for such p); `None` if none among the
    /// candidates tried.
    pub fn new(tower: &Tower) -> Option<TowerModP> {
        let radicands = tower.radicands();
        let mut p = FIRST; // ≡ 3 (mod 4)
        for _ in 0..CANDIDATES {
            if is_prime(p) {
                let mut m = TowerModP {
                    p,
                    roots: Vec::new(),
                    radicands: Vec::new(),
                };
                let ok = radicands.iter().all(|d| match m.image(d) {
                    Some(a) if a != 0 && pow_u(a, (p - 1) / 2, p) == 1 => {
                        m.roots.push(pow_u(a, (p + 1) / 4, p));
                        m.radicands.push(d.clone());
                        true
                    }
                    _ => false,
                });
                if ok {
                    return Some(m);
                }
            }
            p += 4;
        }
        None
    }

    /// The prime.
    pub fn prime(&self) -> u64 {
        self.p
    }

    /// φ(x), `None` where x is not P-integral in its coordinates (a denominator
    /// divisible by p) or lies above the levels known.
    pub fn image(&self, x: &Surd) -> Option<u64> {
        match x {
            Surd::Rat(q) => rational_image(q, self.p),
            Surd::Ext(_) => {
                let k = x.depth();
                let rho = *self.roots.get(k - 1)?;
                let (a, b, d) = x.top_parts()?;
                if d != self.radicands[k - 1] {
                    return None;
                }
                Some((self.image(&a)? + self.image(&b)? * rho % self.p) % self.p)
            }
        }
    }

    /// φ of every coefficient, lowest degree first, trailing zeros dropped.
    pub fn poly_image(&self, f: &Poly<Surd>) -> Option<Vec<u64>> {
        let c: Option<Vec<u64>> = f.coeffs().iter().map(|x| self.image(x)).collect();
        Some(trim(c?))
    }

    /// Classes of the monic polynomials `dens`: two in different classes are proved
    /// coprime (module doc: gcd 1 of their images, both monic with P-integral
    /// coefficients); those not proved coprime, and any whose image is not defined or not
    /// monic, are joined (union–find), so a class may hold coprime ones too.
    pub fn coprime_classes(&self, dens: &[Poly<Surd>]) -> Vec<usize> {
        let n = dens.len();
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(parent: &mut [usize], mut i: usize) -> usize {
            while parent[i] != i {
                parent[i] = parent[parent[i]];
                i = parent[i];
            }
            i
        }
        let images: Vec<Option<Vec<u64>>> = dens
            .iter()
            .map(|f| {
                self.poly_image(f)
                    .filter(|g| g.len() == f.coeffs().len() && g.last() == Some(&1))
            })
            .collect();
        for i in 0..n {
            for j in i + 1..n {
                let proved = match (&images[i], &images[j]) {
                    (Some(a), Some(b)) => self.gcd_is_one(a, b),
                    _ => false,
                };
                if !proved {
                    let (a, b) = (find(&mut parent, i), find(&mut parent, j));
                    parent[a] = b;
                }
            }
        }
        (0..n).map(|i| find(&mut parent, i)).collect()
    }

    /// Whether f and the monic g are proved coprime over the tower: gcd(φ(f), φ(g)) = 1
    /// with every coefficient P-integral (module doc; a common monic factor h of g is
    /// P-integral, and so is f/h by Gauss's lemma over the valuation ring O_P).
    pub fn coprime(&self, f: &Poly<Surd>, g: &Poly<Surd>) -> bool {
        let (Some(a), Some(b)) = (self.poly_image(f), self.poly_image(g)) else {
            return false;
        };
        if b.len() != g.coeffs().len() || b.last() != Some(&1) || a.is_empty() {
            return false;
        }
        self.gcd_is_one(&monic(a, self.p), &b)
    }

    /// Whether gcd(a, b) = 1 over F_p (a, b monic images, or constants).
    fn gcd_is_one(&self, a: &[u64], b: &[u64]) -> bool {
        let p = self.p;
        if a.len() <= 1 || b.len() <= 1 {
            // A nonzero constant is prime to everything.
            return (a.len() == 1 && a[0] != 0) || (b.len() == 1 && b[0] != 0);
        }
        let (mut x, mut y) = (a.to_vec(), b.to_vec());
        while !y.is_empty() {
            let r = rem(x, &monic(y.clone(), p), p);
            x = y;
            y = r;
        }
        x.len() == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::Ring;

    #[test]
    fn the_image_is_a_ring_homomorphism_on_a_nested_tower() {
        let mut t = Tower::new();
        let r5 = t.sqrt(&Surd::int(5)).unwrap();
        let s72 = t.sqrt(&((Surd::int(5) + &r5) * &Surd::frac(1, 8))).unwrap();
        let r3 = t.sqrt(&Surd::int(3)).unwrap();
        let m = TowerModP::new(&t).unwrap();
        let p = m.prime();
        let xs = [
            Surd::frac(3, 7) + &(Surd::frac(-2, 5) * &r5),
            s72.clone() * &Surd::frac(5, 3) + &r3,
            s72.clone() * &r5 * &r3 + &Surd::int(-4),
        ];
        for x in &xs {
            for y in &xs {
                let (a, b) = (m.image(x).unwrap(), m.image(y).unwrap());
                assert_eq!(m.image(&(x.clone() * y)).unwrap(), a * b % p);
                assert_eq!(m.image(&(x.clone() + y)).unwrap(), (a + b) % p);
            }
        }
        // r² ↦ d.
        assert_eq!(
            m.image(&s72.square()).unwrap(),
            m.image(&((Surd::int(5) + &r5) * &Surd::frac(1, 8)))
                .unwrap()
        );
    }
}
