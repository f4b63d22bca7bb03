//! Failure detection and isolation from a parity matrix V ((n − r) × n,
//! V H = 0), exactly, under the definitions of the claim ledger.
//!
//! A fault on a set S of k sensors adds f (all entries nonzero) to their
//! outputs and moves the parity vector by V_S f (V_S: the columns of S).
//!
//! * S is *detected* iff ker V_S holds no vector with every entry nonzero;
//!   `no` when V_S = 0 (every fault unseen), `conditional` when ker V_S is a
//!   nonzero proper subspace with such a vector: the unseen faults are
//!   exactly those in ker V_S, a lower-dimensional set.
//! * S and S' ≠ S are *confused* by the faults (f, f') in
//!   K = ker [V_S | −V_S'] with all 2k entries nonzero and a parity vector
//!   V_S f = V_S' f' ≠ 0. A subspace holds a vector with every coordinate
//!   nonzero iff no coordinate vanishes on all of it. K always holds
//!   ker V_S × ker V_S', the pairs of faults that neither set shows (those are
//!   undetected, not confused); there is a confusion iff K has full support and
//!   is larger (dim K > dim ker V_S + dim ker V_S'), since the full-support
//!   vectors of K are then not all in that proper subspace. The faults on S so
//!   confused are dense in A = π_S(K): `no` when dim A = k and V_S ≠ 0 (almost
//!   every fault on S is confused), else `conditional` with the exceptional set A.
//!
//! A size k is `yes` when every k-set is, `no` when some k-set is `no`,
//! else `conditional`.
//!
//! The column index: with P = I − H(HᵀH)⁻¹Hᵀ = VᵀV for an orthonormal V,
//! the cosine between columns i, j of V is P_ij/√(P_ii P_jj), so
//! cos² = P_ij²/(P_ii P_jj) needs no square root.

use crate::algebra::{linear, Field, Matrix};
use crate::array::failure_sets::combinations;
use std::fmt::Display;

/// yes, no or conditional.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ability {
    /// For every fault with all entries nonzero.
    Yes,
    /// Fails for almost every fault of some failure set.
    No,
    /// Fails only on a lower-dimensional set of fault values.
    Conditional,
}

impl Ability {
    /// The word of the contract.
    pub fn as_str(self) -> &'static str {
        match self {
            Ability::Yes => "yes",
            Ability::No => "no",
            Ability::Conditional => "conditional",
        }
    }
    /// The ability of a set with failing faults: `No` when almost all of its faults
    /// fail (`all`), else `Conditional` (a lower-dimensional set of them).
    pub(crate) fn failing(all: bool) -> Ability {
        if all {
            Ability::No
        } else {
            Ability::Conditional
        }
    }

    /// The worse of two: `No` over `Conditional` over `Yes`.
    pub fn worst(self, o: Ability) -> Ability {
        match (self, o) {
            (Ability::No, _) | (_, Ability::No) => Ability::No,
            (Ability::Conditional, _) | (_, Ability::Conditional) => Ability::Conditional,
            _ => Ability::Yes,
        }
    }
}

/// Faults on `sensors` that the parity vector does not see: the span of `directions`.
#[derive(Clone, Debug)]
pub struct Unseen {
    /// The failed sensors (indices).
    pub sensors: Vec<usize>,
    /// A basis of ker V_S (exact strings).
    pub directions: Vec<Vec<String>>,
    /// Every fault on the set is unseen (V_S = 0).
    pub all: bool,
}

/// Faults on `set` that give the parity vector of faults on `other`.
#[derive(Clone, Debug)]
pub struct Confusion {
    /// The failed sensors.
    pub set: Vec<usize>,
    /// The other set.
    pub other: Vec<usize>,
    /// A basis of K = ker [V_S | −V_S']: (f on set, f' on other).
    pub pairs: Vec<(Vec<String>, Vec<String>)>,
    /// dim π_S(K) = k: almost every fault on `set` is confused.
    pub all: bool,
}

/// Detection and isolation of k simultaneous failures.
#[derive(Clone, Debug)]
pub struct FdiRow {
    /// The number of failures.
    pub k: usize,
    /// Whether every k-set is detected.
    pub detected: Ability,
    /// Whether every k-set is isolated.
    pub isolated: Ability,
    /// The sets with unseen faults.
    pub unseen: Vec<Unseen>,
    /// The confused pairs of sets.
    pub confused: Vec<Confusion>,
}

/// The verdicts of an [`FdiRow`] without its evidence.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FdiSummary {
    /// k.
    pub k: usize,
    /// Detected.
    pub detected: Ability,
    /// Isolated.
    pub isolated: Ability,
}

impl From<&FdiRow> for FdiSummary {
    fn from(r: &FdiRow) -> FdiSummary {
        FdiSummary {
            k: r.k,
            detected: r.detected,
            isolated: r.isolated,
        }
    }
}

fn columns<F: Field>(v: &[Vec<F>], set: &[usize], sign: i64) -> Vec<Vec<F>> {
    let k = F::from_int(sign);
    v.iter()
        .map(|row| set.iter().map(|&j| row[j].clone() * &k).collect())
        .collect()
}

fn strings<F: Display>(x: &[F]) -> Vec<String> {
    x.iter().map(|a| a.to_string()).collect()
}

/// Detection and isolation for k = 1 … `kmax` from the rows `v` of V.
pub fn fdi<F: Field>(v: &[Vec<F>], n: usize, kmax: usize) -> Vec<FdiRow> {
    (1..=kmax.min(n)).map(|k| fdi_k(v, n, k)).collect()
}

fn fdi_k<F: Field>(v: &[Vec<F>], n: usize, k: usize) -> FdiRow {
    let sets: Vec<Vec<usize>> = combinations(n, k).collect();
    let mut detected = Ability::Yes;
    let mut unseen = Vec::new();
    // dim ker V_S per set
    let mut kernel_dim = Vec::with_capacity(sets.len());
    for s in &sets {
        let vs = columns(v, s, 1);
        let ker = if vs.is_empty() {
            (0..k)
                .map(|i| (0..k).map(|j| F::from_int((i == j) as i64)).collect())
                .collect()
        } else {
            linear::nullspace(&Matrix::from_rows(vs))
        };
        kernel_dim.push(ker.len());
        if linear::span_has_full_support(&ker, k) {
            let all = ker.len() == k;
            detected = detected.worst(Ability::failing(all));
            unseen.push(Unseen {
                sensors: s.clone(),
                directions: ker.iter().map(|x| strings(x)).collect(),
                all,
            });
        }
    }
    let mut isolated = Ability::Yes;
    let mut confused = Vec::new();
    for (a, s) in sets.iter().enumerate() {
        for (b, t) in sets.iter().enumerate().skip(a + 1) {
            let mut m = columns(v, s, 1);
            for (row, extra) in m.iter_mut().zip(columns(v, t, -1)) {
                row.extend(extra);
            }
            let kern = if m.is_empty() {
                Vec::new()
            } else {
                linear::nullspace(&Matrix::from_rows(m))
            };
            if kern.len() == kernel_dim[a] + kernel_dim[b]
                || !linear::span_has_full_support(&kern, 2 * k)
            {
                continue;
            }
            let proj = |lo: usize| -> usize {
                let rows: Vec<Vec<F>> = kern.iter().map(|x| x[lo..lo + k].to_vec()).collect();
                linear::rank(&Matrix::from_rows(rows))
            };
            let all = (proj(0) == k && kernel_dim[a] < k) || (proj(k) == k && kernel_dim[b] < k);
            isolated = isolated.worst(Ability::failing(all));
            confused.push(Confusion {
                set: s.clone(),
                other: t.clone(),
                pairs: kern
                    .iter()
                    .map(|x| (strings(&x[..k]), strings(&x[k..])))
                    .collect(),
                all,
            });
        }
    }
    FdiRow {
        k,
        detected,
        isolated,
        unseen,
        confused,
    }
}

/// P = I − H(HᵀH)⁻¹Hᵀ, the orthogonal projector onto the parity space.
pub fn parity_projector<F: Field>(h: &Matrix<F>) -> crate::algebra::Result<Matrix<F>> {
    let g = h.gram().inverse()?;
    let q = h.clone() * &g * &h.transpose();
    let n = h.rows();
    let mut p: Matrix<F> = Matrix::identity(n);
    for i in 0..n {
        for j in 0..n {
            let x = p.get(i, j).clone() - q.get(i, j);
            p.set(i, j, x);
        }
    }
    Ok(p)
}

/// cos² between columns i < j of an orthonormal parity matrix,
/// P_ij²/(P_ii P_jj), for every pair of nonzero columns.
pub fn column_cos2<F: Field>(p: &Matrix<F>) -> Vec<(usize, usize, F)> {
    let n = p.rows();
    let mut out = Vec::new();
    for i in 0..n {
        for j in i + 1..n {
            let d = p.get(i, i).clone() * p.get(j, j);
            if let Ok(di) = d.inv() {
                out.push((i, j, p.get(i, j).square() * &di));
            }
        }
    }
    out
}

/// Detection and isolation of one further failure after the sensors
/// `removed` have failed and been taken out: the FDI (k = 1) of the array
/// of the remaining rows of H, whose parity space is recomputed.
pub fn fdi_after_removal<F: Field>(h: &Matrix<F>, removed: &[usize]) -> Option<FdiRow> {
    let keep = crate::array::failure_sets::survivors(h.rows(), removed);
    let sub = h.select_rows(&keep);
    let v = linear::nullspace(&sub.transpose());
    fdi(&v, keep.len(), 1).into_iter().next()
}
