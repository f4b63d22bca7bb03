//! Certificates, modulo small primes, that an integer polynomial has no factor
//! of degree 1 or 2 over Q: what lets [`super::RealAlg`]'s reduction skip its
//! exact search for rational roots and quadratic factors, which refines every
//! root to about 2·bits(lc) bits.
//!
//! If f = g·h over Z with deg g = k and p ∤ lc(f), then f mod p has the factor
//! g mod p of degree k, whose irreducible factors over F_p have degree ≤ k.
//! Every monic irreducible of degree dividing j divides x^(p^j) − x, so
//! gcd(f mod p, x^p − x) = 1 proves that f has no rational root, and
//! gcd(f mod p, x^(p²) − x) = 1 that it has no factor of degree 1 or 2.
//! One prime with the gcd 1 is a proof; primes that do not give one prove
//! nothing (the search then runs as before).

use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{ToPrimitive, Zero};

/// What the primes proved about an integer polynomial of degree ≥ 1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct NoSmallFactors {
    /// No factor of degree 1 over Q: no rational root.
    pub linear: bool,
    /// No factor of degree 1 or 2 over Q.
    pub quadratic: bool,
}

/// The primes tried: 40 primes from 1009 up (products of residues fit in u64).
const PRIMES: usize = 40;
const FIRST_PRIME: u64 = 1009;

pub(crate) fn is_prime(n: u64) -> bool {
    n >= 2
        && (2..)
            .take_while(|d| d * d <= n)
            .all(|d| !n.is_multiple_of(d))
}

/// Tries 40 primes p ∤ lc on the integer coefficients `c` (lowest degree
/// first, nonzero leading coefficient).
pub fn no_small_factors(c: &[BigInt]) -> NoSmallFactors {
    let mut out = NoSmallFactors::default();
    if c.len() < 2 {
        return out;
    }
    let mut tried = 0;
    let mut p = FIRST_PRIME;
    while tried < PRIMES && !out.quadratic {
        if is_prime(p) {
            let f: Vec<u64> = c.iter().map(|x| residue(x, p)).collect();
            if f[f.len() - 1] != 0 {
                tried += 1;
                let f = monic(f, p);
                let xp = pow_x(&f, p, p);
                if !out.linear && gcd_with_power_minus_x(&f, &xp, p) {
                    out.linear = true;
                }
                // x^(p²) = (x^p)^p mod f.
                let xp2 = pow_mod(&xp, p, &f, p);
                if gcd_with_power_minus_x(&f, &xp2, p) {
                    out.linear = true;
                    out.quadratic = true;
                }
            }
        }
        p += 2;
    }
    out
}

/// Whether primes prove the integer polynomial `c` (lowest degree first, nonzero
/// leading coefficient, degree ≥ 1) square-free over Q: if g² divides f over Z and
/// p ∤ lc(f), then (g mod p)² divides f mod p, of degree ≥ 1, so gcd(f, f′) ≠ 1 over
/// F_p; one prime with gcd(f mod p, f′ mod p) = 1 is a proof. Tries 8 primes; `false`
/// proves nothing.
pub fn squarefree_mod_p(c: &[BigInt]) -> bool {
    if c.len() < 2 {
        return false;
    }
    let mut tried = 0;
    let mut p = FIRST_PRIME;
    while tried < 8 {
        if is_prime(p) {
            let f: Vec<u64> = c.iter().map(|x| residue(x, p)).collect();
            if f[f.len() - 1] != 0 && !(c.len() as u64 - 1).is_multiple_of(p) {
                tried += 1;
                let df: Vec<u64> = f
                    .iter()
                    .enumerate()
                    .skip(1)
                    .map(|(i, &a)| (i as u64 % p) * a % p)
                    .collect();
                let (mut a, mut b) = (monic(f, p), trim(df));
                while !b.is_empty() {
                    let r = rem(a, &monic(b.clone(), p), p);
                    a = b;
                    b = r;
                }
                if a.len() == 1 {
                    return true;
                }
            }
        }
        p += 2;
    }
    false
}

fn residue(x: &BigInt, p: u64) -> u64 {
    let r = x.mod_floor(&BigInt::from(p));
    r.to_u64().unwrap_or(0)
}

pub(crate) fn inv(a: u64, p: u64) -> u64 {
    pow_u(a, p - 2, p)
}

pub(crate) fn pow_u(mut a: u64, mut e: u64, p: u64) -> u64 {
    let mut r = 1;
    a %= p;
    while e > 0 {
        if e & 1 == 1 {
            r = r * a % p;
        }
        a = a * a % p;
        e >>= 1;
    }
    r
}

pub(crate) fn trim(mut a: Vec<u64>) -> Vec<u64> {
    while a.last() == Some(&0) {
        a.pop();
    }
    a
}

pub(crate) fn monic(f: Vec<u64>, p: u64) -> Vec<u64> {
    let f = trim(f);
    let l = inv(f[f.len() - 1], p);
    f.into_iter().map(|x| x * l % p).collect()
}

/// a mod the monic f.
pub(crate) fn rem(mut a: Vec<u64>, f: &[u64], p: u64) -> Vec<u64> {
    let d = f.len() - 1;
    while a.len() > d {
        let top = a.pop().unwrap_or(0);
        if top != 0 {
            let k = a.len() - d;
            for (i, &fi) in f[..d].iter().enumerate() {
                a[k + i] = (a[k + i] + (p - top) * fi % p) % p;
            }
        }
    }
    trim(a)
}

fn mul_mod(a: &[u64], b: &[u64], f: &[u64], p: u64) -> Vec<u64> {
    if a.is_empty() || b.is_empty() {
        return Vec::new();
    }
    let mut r = vec![0u64; a.len() + b.len() - 1];
    for (i, &x) in a.iter().enumerate() {
        if x == 0 {
            continue;
        }
        for (j, &y) in b.iter().enumerate() {
            r[i + j] = (r[i + j] + x * y) % p;
        }
    }
    rem(r, f, p)
}

fn pow_mod(a: &[u64], mut e: u64, f: &[u64], p: u64) -> Vec<u64> {
    let mut base = a.to_vec();
    let mut r = rem(vec![1], f, p);
    while e > 0 {
        if e & 1 == 1 {
            r = mul_mod(&r, &base, f, p);
        }
        base = mul_mod(&base, &base, f, p);
        e >>= 1;
    }
    r
}

/// x^e mod f.
fn pow_x(f: &[u64], e: u64, p: u64) -> Vec<u64> {
    pow_mod(&rem(vec![0, 1], f, p), e, f, p)
}

/// Whether gcd(f, xq − x) = 1 over F_p, for xq = x^q mod f.
fn gcd_with_power_minus_x(f: &[u64], xq: &[u64], p: u64) -> bool {
    let mut g = xq.to_vec();
    g.resize(g.len().max(2), 0);
    g[1] = (g[1] + p - 1) % p;
    let (mut a, mut b) = (f.to_vec(), trim(g));
    while !b.is_empty() {
        let r = rem(a, &monic(b.clone(), p), p);
        a = b;
        b = r;
    }
    a.len() == 1 && !a[0].is_zero()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ints(c: &[i64]) -> Vec<BigInt> {
        c.iter().map(|&x| BigInt::from(x)).collect()
    }

    #[test]
    fn proves_only_what_holds() {
        // x³ − 2: no rational root; degree 3, so no quadratic factor either.
        let a = no_small_factors(&ints(&[-2, 0, 0, 1]));
        assert!(a.linear && a.quadratic);
        // (x² − 2)(x² − 3): no rational root, but quadratic factors.
        let b = no_small_factors(&ints(&[6, 0, -5, 0, 1]));
        assert!(b.linear && !b.quadratic);
        // (2x − 1)(x³ − 2): a rational root.
        let c = no_small_factors(&ints(&[2, -4, 0, -1, 2]));
        assert!(!c.linear && !c.quadratic);
    }

    #[test]
    fn square_free_only_when_proved() {
        // x³ − 2 is square-free; (x − 1)²(x + 2) = x³ − 3x + 2 is not.
        assert!(squarefree_mod_p(&ints(&[-2, 0, 0, 1])));
        assert!(!squarefree_mod_p(&ints(&[2, -3, 0, 1])));
    }
}
