//! The exact sweep over the failure sets of a fixed exact array (no α).
//!
//! The Gram matrix of the kept sensors S is a sum of fixed outer products,
//!
//! G_S = Σ_{j∈S} Pⱼ,  Pⱼ = wⱼ hⱼhⱼᵀ  (wⱼ = 1 without weights),
//!
//! packed as (xx, xy, xz, yy, yz, zz) in the tower the axes live in. Each Pⱼ is
//! formed once; a set costs min(|S|, n − |S|) packed additions, since
//! G_S = G − Σ_{j∉S} Pⱼ (an exact downdate: nothing is lost in a tower), and
//! then, for G = [[a, b, c], [b, d, e], [c, e, f]] (the closed form of
//! [`crate::algebra::sym3`], here over the tower),
//!
//! tr adj G = (df − e²) + (af − c²) + (ad − b²),
//! det G = a(df − e²) − b(bf − ce) + c(be − cd).
//!
//! Over the α-ring the same quantities cost polynomial arithmetic in u for
//! every set ([`super::accuracy::gram_parts`]); for a fixed array they are
//! numbers, and this is the route the accuracy report and the geometric
//! reliability take for them.

use crate::algebra::{Ring, Surd};
use crate::array::SensorArray;

/// A packed symmetric 3×3 matrix over the tower: (xx, xy, xz, yy, yz, zz).
pub type Sym3Exact = [Surd; 6];

/// The outer products of a fixed exact array and their sum.
#[derive(Clone, Debug)]
pub struct ExactSweep {
    outer: Vec<Sym3Exact>,
    full: Sym3Exact,
}

fn add(a: &Sym3Exact, b: &Sym3Exact) -> Sym3Exact {
    std::array::from_fn(|k| a[k].clone() + &b[k])
}

fn sub(a: &Sym3Exact, b: &Sym3Exact) -> Sym3Exact {
    std::array::from_fn(|k| a[k].clone() - &b[k])
}

/// (det G, tr adj G) of a packed symmetric G, in closed form.
pub fn det_adj_trace(g: &Sym3Exact) -> (Surd, Surd) {
    let [a, b, c, d, e, f] = g;
    let a0 = d.clone() * f - &(e.clone() * e);
    let a1 = c.clone() * e - &(b.clone() * f);
    let a2 = b.clone() * e - &(c.clone() * d);
    let a3 = a.clone() * f - &(c.clone() * c);
    let a5 = a.clone() * d - &(b.clone() * b);
    let det = a.clone() * &a0 + &(b.clone() * &a1) + &(c.clone() * &a2);
    (det, a0 + &a3 + &a5)
}

impl ExactSweep {
    /// The sweep of `arr` with Gram weights `w` (`None`: unit weights), or
    /// `None` when some entry of H depends on α.
    pub fn new(arr: &SensorArray, w: Option<&[Surd]>) -> Option<ExactSweep> {
        if arr.is_parametric() {
            return None;
        }
        let outer: Vec<Sym3Exact> = (0..arr.n())
            .map(|j| {
                let h: [Surd; 3] = std::array::from_fn(|k| arr.h.get(j, k).parts()[0].coeff(0));
                let wj = w.map_or(Surd::one(), |w| w[j].clone());
                let wh: [Surd; 3] = std::array::from_fn(|k| h[k].clone() * &wj);
                [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)].map(|(r, c)| wh[r].clone() * &h[c])
            })
            .collect();
        let zero: Sym3Exact = std::array::from_fn(|_| Surd::zero());
        let full = outer.iter().fold(zero, |g, p| add(&g, p));
        Some(ExactSweep { outer, full })
    }

    /// The number of sensors.
    pub fn n(&self) -> usize {
        self.outer.len()
    }

    /// G_S for the sensors left after `failed` (sorted indices) fail.
    pub fn gram_without(&self, failed: &[usize]) -> Sym3Exact {
        let n = self.n();
        if 2 * failed.len() <= n {
            failed
                .iter()
                .fold(self.full.clone(), |g, &j| sub(&g, &self.outer[j]))
        } else {
            let zero: Sym3Exact = std::array::from_fn(|_| Surd::zero());
            crate::array::failure_sets::survivors(n, failed)
                .iter()
                .fold(zero, |g, &j| add(&g, &self.outer[j]))
        }
    }

    /// (det G_S, tr adj G_S) after `failed` fail.
    pub fn parts_without(&self, failed: &[usize]) -> (Surd, Surd) {
        det_adj_trace(&self.gram_without(failed))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::array::system;

    #[test]
    fn matches_the_alpha_ring_route_on_a_fixed_array() {
        // O6-1 is fixed; compare det and tr adj with the generic α-ring route.
        let arr = system("O6-1").unwrap();
        let sw = ExactSweep::new(&arr, None).unwrap();
        for failed in crate::array::failure_sets::combinations(arr.n(), 2) {
            let keep = crate::array::failure_sets::survivors(arr.n(), &failed);
            let (det, adj) = super::super::accuracy::gram_parts(&arr.h, &keep);
            let (d, t) = sw.parts_without(&failed);
            assert_eq!(det.parts()[0].coeff(0), d, "{failed:?}");
            assert_eq!(adj.trace().parts()[0].coeff(0), t, "{failed:?}");
        }
    }
}
