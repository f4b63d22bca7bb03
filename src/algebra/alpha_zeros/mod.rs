//! Where α-ring elements vanish, and their sign, for α ∈ (0°, 90°), exactly.
//!
//! An element x = A + B·s + C·c + D·sc (A…D ∈ K\[u] or K(u) over a tower K,
//! s = sin α, c = cos α, u = sin²α) has the conjugates x(±s, ±c), and its
//! norm ([`AlphaOver::norm`](crate::algebra::AlphaOver::norm))
//!
//! N(x) = x(s, c)·x(s, −c)·x(−s, c)·x(−s, −c) ∈ K\[u] (or K(u))
//!
//! vanishes wherever x does. So every zero of x with s, c > 0 is a root
//! u₀ ∈ (0, 1) of N(x), and such a root is a zero of x unless only other
//! conjugates y ≠ x vanish there. Three procedures decide this:
//!
//! * [`quadrant_zeros`] (x ∈ K[u][s, c]): the roots θ ∈ (0, 1) of N(x) are
//!   isolated over Q ([`real_roots_between`](crate::algebra::tower_roots::real_roots_between)); x and its distinct conjugates
//!   y ≠ x are enclosed rigorously on ever finer intervals around θ
//!   ([`enclose_alpha`]). θ is a zero of x when every y is bounded away from
//!   0 there (N(θ) = 0 is a product of x and the y), and is not when x itself
//!   is.
//! * [`common_zeros`] (x₁, …, x_m ∈ K(u)[s, c]): the candidates are the roots
//!   u₀ ∈ (0, 1) of g = gcd of the numerators of the N(xᵢ), made square-free
//!   and freed of the factors u and 1 − u, written in the tower (g of degree
//!   ≤ 2: u₀ = (−b ± √(b² − 4ac))/2a). Then s₀ = √u₀ and c₀ = √(1 − u₀) are
//!   adjoined and every xᵢ(s₀, c₀) is tested for 0: an exact zero test.
//! * [`sign_at_u`] (x ∈ Q[u][s, c] at an algebraic u): with r = c and
//!   x = a + b·r (a, b ∈ Q\[u]\[s]), or r = s and a, b ∈ Q\[u] when x has no
//!   c, the sign rule for r = √d > 0 (`d` = 1 − u or u)
//!
//!   sign(a + b·r) = sign a when sign a = sign b or b = 0, sign b when a = 0,
//!   and otherwise sign a · sign(a² − b²d),
//!
//!   where a² − b²d = x·x(r → −r) has no r; down to polynomials in u, whose
//!   signs at u are exact ([`RealAlg::sign_of`](crate::algebra::RealAlg::sign_of)).
//!
//! # Examples
//! ```
//! use redimu::algebra::{alpha_zeros::{common_zeros, Vanishing}, parse_alpha, Tower};
//! let mut t = Tower::new();
//! // 1 − 2u − sc vanishes only at sin²α = (5 − √5)/10 in (0°, 90°)
//! let x = parse_alpha("1 - 2*u - s*c", &mut t).unwrap();
//! let Vanishing::At(z) = common_zeros(&[x], &mut t).unwrap() else { panic!() };
//! assert_eq!(z.len(), 1);
//! assert_eq!(z[0].u.to_string(), "1/2 - 1/10*sqrt(5)");
//! assert!((z[0].degrees - 31.717474411461).abs() < 1e-9);
//! ```
//! ```
//! use redimu::algebra::{alpha_zeros::sign_at_u, AlphaPoly, Q, RealAlg, Ring};
//! // c³ − s³ vanishes at α = 45° (u = 1/2) and is positive below it.
//! let (s, c) = (AlphaPoly::<Q>::s(), AlphaPoly::<Q>::c());
//! let x = c.pow(3) - &s.pow(3);
//! let half = RealAlg::from_rational(&Q::frac(1, 2).0);
//! assert_eq!(sign_at_u(&x, &half).unwrap(), 0);
//! let third = RealAlg::from_rational(&Q::frac(1, 3).0);
//! assert_eq!(sign_at_u(&x, &third).unwrap(), 1);
//! ```

mod common;
mod quadrant;
mod sign;

pub use common::{common_zeros, AngleValue, Vanishing};
pub use quadrant::{enclose_alpha, enclose_surd, quadrant_zeros};
pub use sign::{rational_multiple, sign_at_u};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{parse_alpha, RealAlg, Tower, Q};

    /// The three procedures agree on 1 − 2u − sc, fixed by (s, c) → (−s, −c):
    /// one zero at u = (5 − √5)/10, where the sign changes from + to −.
    #[test]
    fn quadrant_zeros_and_sign_agree_with_common_zeros() {
        let mut t = Tower::new();
        let x = parse_alpha("1 - 2*u - s*c", &mut t).unwrap();
        let xp = x.map(|f| f.numer().clone());
        let z = quadrant_zeros(&xp).unwrap();
        assert_eq!(z.len(), 1);
        assert_eq!(z[0].to_string(), "(5 - sqrt(5))/10");
        let (_, xq) = rational_multiple(&xp).unwrap();
        assert_eq!(sign_at_u(&xq, &z[0]).unwrap(), 0);
        let at = |p, q| RealAlg::from_rational(&Q::frac(p, q).0);
        assert_eq!(sign_at_u(&xq, &at(1, 10)).unwrap(), 1);
        assert_eq!(sign_at_u(&xq, &at(1, 2)).unwrap(), -1);
        assert!(sign_at_u(&xq, &at(1, 1)).is_err());
    }
}
