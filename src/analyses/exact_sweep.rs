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
//! numbers, and this is the route the accuracy report, the geometric
//! reliability and the detection/isolation by ranks ([`super::fdi_ranks`]) take.
//!
//! **Fraction-free.** The entries are integers: every Pⱼ = P̂ⱼ/D with one
//! common denominator D and P̂ⱼ of integer coordinates on the scaled basis of
//! [`IntBasis`], so sums and products never take a gcd, and
//!
//! det G_S = det Ĝ_S / D³,  tr adj G_S = tr adj Ĝ_S / D²,  E_T² = D·tr adj Ĝ_S / det Ĝ_S.
//!
//! **A stack of partial downdates.** [`ExactSweep::for_each`] visits the sets of
//! one size depth first in lexicographic order of the failed sensors, each
//! node one packed subtraction from its parent (G − Σ_{j∈prefix} Pⱼ), so a set
//! costs about one packed addition; past m > n/2 it builds the kept sets up
//! from 0 instead (the shorter side), in the order that keeps the failed sets
//! lexicographic.
//!
//! **Rank.** G_S is positive semidefinite with rank G_S = rank H_S (wⱼ > 0), and
//! its invariants are e₃ = det G_S, e₂ = tr adj G_S (the sum of the principal
//! 2×2 minors) and e₁ = tr G_S of its eigenvalues, all ≥ 0: rank 3 iff det ≠ 0,
//! else 2 iff tr adj ≠ 0, else 1 iff tr ≠ 0, else 0 ([`ExactSweep::rank`]).

use crate::algebra::budget::{Size, WorkMeter};
use crate::algebra::entry_work::{product_ops, Shape};
use crate::algebra::tower_int::{IntBasis, IntElem};
use crate::algebra::{Ring, Surd};
use crate::array::failure_sets::survivors;
use crate::array::SensorArray;
use num_bigint::BigInt;

/// A packed symmetric 3×3 matrix of integer tower coordinates: (xx, xy, xz, yy, yz, zz).
pub type Sym3Int = [IntElem; 6];

/// What [`ExactSweep::for_each`] calls for each set: (failed sensors, Ĝ_S).
pub type Visit<'a, E> = dyn FnMut(&[usize], &Sym3Int) -> Result<(), E> + 'a;

/// The outer products of a fixed exact array, scaled to integers, and their sum.
#[derive(Clone, Debug)]
pub struct ExactSweep {
    basis: IntBasis,
    /// D, with Pⱼ = P̂ⱼ/D.
    den: BigInt,
    outer: Vec<Sym3Int>,
    full: Sym3Int,
}

impl ExactSweep {
    /// The sweep of `arr` with Gram weights `w` (`None`: unit weights), or
    /// `None` when some entry of H depends on α (or lies outside the array's tower),
    /// unmetered: every caller goes through [`ExactSweep::new_metered`].
    fn unmetered(arr: &SensorArray, w: Option<&[Surd]>) -> Option<ExactSweep> {
        if arr.is_parametric() {
            return None;
        }
        let basis = IntBasis::new(&arr.tower)?;
        let mut rational = Vec::with_capacity(arr.n());
        for j in 0..arr.n() {
            let h: [Surd; 3] = std::array::from_fn(|k| arr.h.get(j, k).parts()[0].coeff(0));
            let wj = w.map_or(Surd::one(), |w| w[j].clone());
            let wh: [Surd; 3] = std::array::from_fn(|k| h[k].clone() * &wj);
            let p = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]
                .map(|(r, c)| basis.coords(&(wh[r].clone() * &h[c])));
            let p: Option<Vec<_>> = p.into_iter().collect();
            rational.push(p?);
        }
        let den = basis.common_denominator(rational.iter().flatten());
        let outer: Vec<Sym3Int> = rational
            .iter()
            .map(|p| std::array::from_fn(|k| basis.scale(&p[k], &den)))
            .collect();
        let zero: Sym3Int = std::array::from_fn(|_| basis.zero());
        let full = outer.iter().fold(zero, |g, p| add(&basis, &g, p));
        Some(ExactSweep {
            basis,
            den,
            outer,
            full,
        })
    }

    /// The sweep of `arr` with Gram weights `w` (`None`: unit weights), charged to
    /// `meter` first ([`outer_product_ops`], on [`WorkMeter::check_entry_ops`]):
    /// `Ok(None)` when some entry of H depends on α (or lies outside the array's tower),
    /// `Err(why)` past the budget.
    pub fn new_metered(
        arr: &SensorArray,
        w: Option<&[Surd]>,
        meter: &mut WorkMeter,
    ) -> std::result::Result<Option<ExactSweep>, String> {
        if arr.is_parametric() {
            return Ok(None);
        }
        let (ops, bits) = outer_product_ops(arr, w);
        meter.check_entry_ops(ops, || {
            format!(
                "the {} outer products wⱼhⱼhⱼᵀ of the exact sweep over one denominator \
                 (coordinates of up to {bits} bits over {} level(s) of square roots)",
                arr.n(),
                arr.tower.depth()
            )
        })?;
        Ok(ExactSweep::unmetered(arr, w))
    }

    /// The number of sensors.
    pub fn n(&self) -> usize {
        self.outer.len()
    }

    /// The basis the integer coordinates are on.
    pub fn basis(&self) -> &IntBasis {
        &self.basis
    }

    /// Bits of the largest integer coordinate of any Ĝ_S: of the P̂ⱼ, plus ⌈log₂ n⌉
    /// for a sum of n of them (what the work meter charges a set for:
    /// [`crate::algebra::budget::WorkMeter::check_sweep`]).
    pub fn coordinate_bits(&self) -> u64 {
        let widest = self
            .outer
            .iter()
            .flatten()
            .map(|x| self.basis.bits(x))
            .max()
            .unwrap_or(0);
        widest + u64::from(usize::BITS - self.n().leading_zeros())
    }

    /// Ĝ_S = D·G_S for the sensors left after `failed` (sorted indices) fail:
    /// G − Σ_{j∉S} Pⱼ or Σ_{j∈S} Pⱼ, the shorter.
    pub fn gram_without(&self, failed: &[usize]) -> Sym3Int {
        let n = self.n();
        let b = &self.basis;
        if 2 * failed.len() <= n {
            failed
                .iter()
                .fold(self.full.clone(), |g, &j| sub(b, &g, &self.outer[j]))
        } else {
            let zero: Sym3Int = std::array::from_fn(|_| b.zero());
            survivors(n, failed)
                .iter()
                .fold(zero, |g, &j| add(b, &g, &self.outer[j]))
        }
    }

    /// (det Ĝ, tr adj Ĝ) of a packed Ĝ, in closed form:
    /// for G = [[a, b, c], [b, d, e], [c, e, f]],
    /// tr adj G = (df − e²) + (af − c²) + (ad − b²),
    /// det G = a(df − e²) − b(bf − ce) + c(be − cd).
    pub fn det_adj_trace(&self, g: &Sym3Int) -> (IntElem, IntElem) {
        let bs = &self.basis;
        let [a, b, c, d, _, f] = g;
        let (a0, a1, a2) = self.cofactors(g);
        let a3 = bs.sub(&bs.mul(a, f), &bs.mul(c, c));
        let a5 = bs.sub(&bs.mul(a, d), &bs.mul(b, b));
        let det = bs.add(&bs.add(&bs.mul(a, &a0), &bs.mul(b, &a1)), &bs.mul(c, &a2));
        (det, bs.add(&bs.add(&a0, &a3), &a5))
    }

    /// The first row of adj Ĝ: (df − e², ce − bf, be − cd).
    fn cofactors(&self, g: &Sym3Int) -> (IntElem, IntElem, IntElem) {
        let bs = &self.basis;
        let [_, b, c, d, e, f] = g;
        (
            bs.sub(&bs.mul(d, f), &bs.mul(e, e)),
            bs.sub(&bs.mul(c, e), &bs.mul(b, f)),
            bs.sub(&bs.mul(b, e), &bs.mul(c, d)),
        )
    }

    /// det Ĝ alone (the reliability needs no trace).
    pub fn det(&self, g: &Sym3Int) -> IntElem {
        let bs = &self.basis;
        let (a0, a1, a2) = self.cofactors(g);
        bs.add(
            &bs.add(&bs.mul(&g[0], &a0), &bs.mul(&g[1], &a1)),
            &bs.mul(&g[2], &a2),
        )
    }

    /// rank G_S = rank H_S from the invariants of Ĝ (module comment).
    pub fn rank(&self, g: &Sym3Int) -> usize {
        let bs = &self.basis;
        let (det, tr_adj) = self.det_adj_trace(g);
        if !bs.is_zero(&det) {
            3
        } else if !bs.is_zero(&tr_adj) {
            2
        } else if !bs.is_zero(&bs.add(&bs.add(&g[0], &g[3]), &g[5])) {
            1
        } else {
            0
        }
    }

    /// det G_S = det Ĝ/D³ as a tower number.
    pub fn det_surd(&self, det: &IntElem) -> Surd {
        let d3 = &self.den * &self.den * &self.den;
        self.basis.to_surd(det, &d3)
    }

    /// tr adj G_S = tr adj Ĝ/D² as a tower number.
    pub fn adj_trace_surd(&self, tr: &IntElem) -> Surd {
        self.basis.to_surd(tr, &(&self.den * &self.den))
    }

    /// (det G_S, tr adj G_S) after `failed` fail, as tower numbers.
    pub fn parts_without(&self, failed: &[usize]) -> (Surd, Surd) {
        let (d, t) = self.det_adj_trace(&self.gram_without(failed));
        (self.det_surd(&d), self.adj_trace_surd(&t))
    }

    /// Calls `visit(failed, Ĝ_S)` for every set of `m` failed sensors, in
    /// lexicographic order, by the stack of partial downdates (module comment);
    /// the first error stops the sweep and is returned.
    pub fn for_each<E>(&self, m: usize, visit: &mut Visit<'_, E>) -> Result<(), E> {
        let n = self.n();
        if m > n {
            return Ok(());
        }
        let mut chosen = Vec::with_capacity(n);
        if 2 * m <= n {
            if m == 0 {
                return visit(&[], &self.full);
            }
            self.downdates(0, m, &self.full, &mut chosen, visit)
        } else {
            let zero: Sym3Int = std::array::from_fn(|_| self.basis.zero());
            if m == n {
                return visit(&(0..n).collect::<Vec<_>>(), &zero);
            }
            self.updates(0, n - m, &zero, &mut chosen, visit)
        }
    }

    /// Failed sets in lexicographic order: each level subtracts one Pⱼ.
    fn downdates<E>(
        &self,
        start: usize,
        left: usize,
        g: &Sym3Int,
        chosen: &mut Vec<usize>,
        visit: &mut Visit<'_, E>,
    ) -> Result<(), E> {
        for j in start..=self.n() - left {
            let g2 = sub(&self.basis, g, &self.outer[j]);
            chosen.push(j);
            let r = if left == 1 {
                visit(chosen, &g2)
            } else {
                self.downdates(j + 1, left - 1, &g2, chosen, visit)
            };
            chosen.pop();
            r?;
        }
        Ok(())
    }

    /// Kept sets in decreasing lexicographic order, which is increasing
    /// lexicographic order of their complements, the failed sets.
    fn updates<E>(
        &self,
        start: usize,
        left: usize,
        g: &Sym3Int,
        chosen: &mut Vec<usize>,
        visit: &mut Visit<'_, E>,
    ) -> Result<(), E> {
        for j in (start..=self.n() - left).rev() {
            let g2 = add(&self.basis, g, &self.outer[j]);
            chosen.push(j);
            let r = if left == 1 {
                let failed = survivors(self.n(), chosen);
                visit(&failed, &g2)
            } else {
                self.updates(j + 1, left - 1, &g2, chosen, visit)
            };
            chosen.pop();
            r?;
        }
        Ok(())
    }
}

fn add(b: &IntBasis, x: &Sym3Int, y: &Sym3Int) -> Sym3Int {
    std::array::from_fn(|k| b.add(&x[k], &y[k]))
}

fn sub(b: &IntBasis, x: &Sym3Int, y: &Sym3Int) -> Sym3Int {
    std::array::from_fn(|k| b.sub(&x[k], &y[k]))
}

/// The model of [`ExactSweep::new_metered`]'s work in coordinate-word operations (the models of
/// [`crate::algebra::entry_work`]), with the largest bits b_P of a coordinate of a Pⱼ:
/// for each sensor, the products wⱼhₖ (three) and (wⱼhᵣ)h꜀ (six, [`product_ops`]:
/// b_P = b_w + 2b_h bits), then over the 6n·D coordinates the lcm D of their
/// denominators and the scaling by it, each coordinate a gcd with a number of at most
/// n·b_P bits: 2·6n·D·(1 + n·b_P/64)·(1 + b_P/64).
pub fn outer_product_ops(arr: &SensorArray, w: Option<&[Surd]>) -> (f64, u64) {
    let n = arr.n();
    let mut ops = 0.0;
    let mut widest = 0u64;
    let mut depth = 0usize;
    for j in 0..n {
        let h: Vec<Shape> = (0..3)
            .map(|k| Shape::of_surd(&arr.h.get(j, k).parts()[0].coeff(0)))
            .collect();
        let sw = w.map(|w| Shape::of_surd(&w[j]));
        let wh: Vec<Shape> = h
            .iter()
            .map(|&x| match sw {
                Some(s) => {
                    ops += product_ops(x, s);
                    widen(x, s)
                }
                None => x,
            })
            .collect();
        for (r, c) in [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)] {
            ops += product_ops(wh[r], h[c]);
            let p = widen(wh[r], h[c]);
            widest = widest.max(p.size.bits);
            depth = depth.max(p.depth);
        }
    }
    let coords = 6.0 * n as f64 * f64::from(1u32 << depth.min(16));
    let lcm_words = 1.0 + n as f64 * widest as f64 / 64.0;
    ops += 2.0 * coords * lcm_words * (1.0 + widest as f64 / 64.0);
    (ops, widest)
}

/// The shape of x·y: bits add, the deeper tower.
fn widen(x: Shape, y: Shape) -> Shape {
    Shape {
        size: Size {
            degree: 0,
            bits: x.size.bits + y.size.bits,
        },
        depth: x.depth.max(y.depth),
        parts: 1,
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
        let sw = ExactSweep::unmetered(&arr, None).unwrap();
        for failed in crate::array::failure_sets::combinations(arr.n(), 2) {
            let keep = crate::array::failure_sets::survivors(arr.n(), &failed);
            let (det, adj) = super::super::accuracy::gram_parts(&arr.h, &keep);
            let (d, t) = sw.parts_without(&failed);
            assert_eq!(det.parts()[0].coeff(0), d, "{failed:?}");
            assert_eq!(adj.trace().parts()[0].coeff(0), t, "{failed:?}");
        }
    }

    #[test]
    fn the_stack_visits_every_set_in_order_with_its_gram_matrix() {
        // 5S at a fixed angle is not fixed; O6-1 is, and 4 + 6 sensors of
        // a file cover both sides of m = n/2.
        for arr in [system("O6-1").unwrap(), system("O4").unwrap()] {
            let sw = ExactSweep::unmetered(&arr, None).unwrap();
            let n = arr.n();
            for m in 0..=n {
                let mut seen = Vec::new();
                sw.for_each(m, &mut |failed, g| {
                    assert_eq!(g, &sw.gram_without(failed), "{failed:?}");
                    seen.push(failed.to_vec());
                    Ok::<(), ()>(())
                })
                .unwrap();
                let all: Vec<_> = crate::array::failure_sets::combinations(n, m).collect();
                assert_eq!(seen, all, "m = {m}");
            }
        }
    }

    #[test]
    fn ranks_from_the_invariants() {
        // O6-1: two orthogonal triads; a single axis has rank 1, two distinct
        // ones rank 2, and the rank of the kept axes is what linear::rank says.
        let arr = system("O6-1").unwrap();
        let sw = ExactSweep::unmetered(&arr, None).unwrap();
        let h = arr.h.map(|x| x.parts()[0].coeff(0));
        for m in 0..arr.n() {
            for failed in crate::array::failure_sets::combinations(arr.n(), m) {
                let keep = crate::array::failure_sets::survivors(arr.n(), &failed);
                let expect = crate::algebra::linear::rank(&h.select_rows(&keep));
                assert_eq!(sw.rank(&sw.gram_without(&failed)), expect, "{failed:?}");
            }
        }
    }
}
