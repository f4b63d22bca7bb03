//! Detection and isolation of a fixed exact array from the ranks of sets of
//! rows of H: the decisions of [`super::fdi`] (same definitions, same
//! verdicts) without the parity matrix V, so that they scale past n = 10.
//!
//! With rank H = 3, a parity matrix V ((n − 3) × n, V H = 0) has ker V = col H:
//! a fault vector e ∈ Rⁿ is unseen iff e = Hx for some x ∈ R³. Write r(X) for
//! the rank of the rows of H outside the set X of sensors (r(∅) = 3).
//!
//! * **Detection of S** (|S| = k). ker V_S = {H_S x : H_{S̄} x = 0} ≅ ker H_{S̄},
//!   so dim ker V_S = 3 − r(S); the coordinate i ∈ S vanishes on all of it iff
//!   hᵢ lies in the row space of H_{S̄}, i.e. r(S ∖ {i}) = r(S). An unseen fault
//!   with every entry nonzero exists iff 3 − r(S) > 0 and r(S ∖ {i}) > r(S) for
//!   every i ∈ S; every fault is unseen (V_S = 0) iff 3 − r(S) = k.
//! * **Confusion of S and T.** With U = S ∪ T and C = S ∩ T, the pairs (f, f')
//!   with E_S f − E_T f' ∈ col H are K ≅ ker H_Ū × R^C: x ↦ fᵢ = hᵢ·x on S ∖ T,
//!   f'ᵢ = −hᵢ·x on T ∖ S, and on C, f'_c = t_c free, f_c = t_c + h_c·x. So
//!   dim K = 3 − r(U) + |C|; a coordinate on C never vanishes on K, one on
//!   S △ T does iff r(U ∖ {i}) = r(U); and the projection onto the faults on S
//!   has dimension |C| + (r(T) − r(U)) (the rows outside T are those outside U
//!   and S ∖ T), onto T |C| + r(S) − r(U).
//!
//! The rule of [`super::fdi`] on these numbers: a confusion iff K has full
//! support and dim K > dim ker V_S + dim ker V_T; `no` when a projection has
//! dimension k on a set with V_S ≠ 0, else `conditional`.
//!
//! The ranks come from the exact sweep ([`ExactSweep::rank`]: det, tr adj and
//! tr of G over the tower, exact), one per distinct set of removed rows.

use super::exact_sweep::ExactSweep;
use super::fdi::{Ability, FdiSummary};
use crate::array::failure_sets::combinations;
use std::collections::HashMap;

/// r(X): the rank of the rows outside X, memoised by bit mask.
struct Ranks<'a> {
    sweep: &'a ExactSweep,
    seen: HashMap<u64, usize>,
}

impl Ranks<'_> {
    fn of(&mut self, removed: u64) -> usize {
        if let Some(&r) = self.seen.get(&removed) {
            return r;
        }
        let set: Vec<usize> = (0..self.sweep.n())
            .filter(|&j| removed >> j & 1 == 1)
            .collect();
        let r = self.sweep.rank(&self.sweep.gram_without(&set));
        self.seen.insert(removed, r);
        r
    }
}

fn mask(set: &[usize]) -> u64 {
    set.iter().fold(0, |m, &j| m | 1 << j)
}

/// The most sets of removed rows whose rank [`fdi_by_ranks`] computes for k ≤ `kmax`:
/// a set, a pair's union and each of them less one sensor have at most 2·kmax
/// sensors, so Σ_{j ≤ 2·kmax} C(n, j) (each computed once); what the work meter is
/// charged before it runs.
pub fn rank_sets(n: usize, kmax: usize) -> u64 {
    (0..=(2 * kmax).min(n))
        .map(|j| crate::array::failure_sets::binomial_u64(n, j))
        .fold(0u64, u64::saturating_add)
}

/// Detection and isolation for k = 1 … `kmax` of the array swept by `sweep`;
/// `None` when H has rank < 3 or more than 64 rows (then V must be used).
pub fn fdi_by_ranks(sweep: &ExactSweep, kmax: usize) -> Option<Vec<FdiSummary>> {
    let n = sweep.n();
    if n > 64 {
        return None;
    }
    let mut r = Ranks {
        sweep,
        seen: HashMap::new(),
    };
    if r.of(0) != 3 {
        return None;
    }
    Some((1..=kmax.min(n)).map(|k| fdi_k(&mut r, n, k)).collect())
}

fn fdi_k(r: &mut Ranks, n: usize, k: usize) -> FdiSummary {
    let sets: Vec<u64> = combinations(n, k).map(|s| mask(&s)).collect();
    let bits = |m: u64| (0..n).filter(move |&i| m >> i & 1 == 1);
    let mut detected = Ability::Yes;
    let mut kernel_dim = Vec::with_capacity(sets.len());
    for &s in &sets {
        let rs = r.of(s);
        let dk = 3 - rs;
        kernel_dim.push(dk);
        if dk > 0 && bits(s).all(|i| r.of(s & !(1 << i)) > rs) {
            detected = detected.worst(Ability::failing(dk == k));
        }
    }
    let mut isolated = Ability::Yes;
    for (a, &s) in sets.iter().enumerate() {
        for (b, &t) in sets.iter().enumerate().skip(a + 1) {
            let (u, c) = (s | t, (s & t).count_ones() as usize);
            let ru = r.of(u);
            let dim = 3 - ru + c;
            if dim == kernel_dim[a] + kernel_dim[b] {
                continue;
            }
            if !bits(s ^ t).all(|i| r.of(u & !(1 << i)) > ru) {
                continue;
            }
            let on_s = c + r.of(t) - ru;
            let on_t = c + r.of(s) - ru;
            let all = (on_s == k && kernel_dim[a] < k) || (on_t == k && kernel_dim[b] < k);
            isolated = isolated.worst(Ability::failing(all));
        }
    }
    FdiSummary {
        k,
        detected,
        isolated,
    }
}
