//! Detection and isolation of k simultaneous failures from a parity matrix V
//! (rows a basis of the parity space), over the field of fractions of the
//! α-ring: Gaussian elimination, null spaces and ranks, exact zero tests.
//!
//! A fault is a bias f on the outputs of a set S of k sensors, all entries
//! non-zero; it moves the parity vector by V_S·f. S is *detected* unless
//! ker V_S holds such an f: `no` when ker V_S is everything, `conditional`
//! when it is a proper subspace that still has one (a subspace has a vector
//! with all entries non-zero iff no coordinate vanishes on all of it). S and
//! T are *confused* when V_S·f = V_T·g for such f, g beyond what the two
//! kernels give: `no` when every fault on S (or T) has a partner, else
//! `conditional`. Each ability is the worst over the sets.

use super::ensure;
use crate::ring::{Alpha, Frac};

type R<T> = Result<T, String>;

/// A matrix over the fractions of the α-ring, by rows.
pub type FMat = Vec<Vec<Frac>>;

fn zero() -> Frac {
    Frac::of(Alpha::default())
}

fn is_zero(x: &Frac) -> R<bool> {
    x.n.is_zero()
}

/// The reduced row echelon form of m and its pivot columns.
fn rref(m: &FMat) -> R<(FMat, Vec<usize>)> {
    let mut a = m.clone();
    let cols = a.first().map_or(0, |r| r.len());
    let mut pivots = Vec::new();
    let mut row = 0;
    for col in 0..cols {
        let mut p = None;
        for (i, r) in a.iter().enumerate().skip(row) {
            if !is_zero(&r[col])? {
                p = Some(i);
                break;
            }
        }
        let Some(p) = p else { continue };
        a.swap(row, p);
        let lead = a[row][col].clone();
        a[row] = a[row].iter().map(|x| x.div(&lead)).collect::<R<_>>()?;
        for i in 0..a.len() {
            if i != row && !is_zero(&a[i][col])? {
                let f = a[i][col].clone();
                let pr = a[row].clone();
                for (x, y) in a[i].iter_mut().zip(&pr) {
                    *x = x.add(&y.mul(&f)?.neg())?;
                }
            }
        }
        pivots.push(col);
        row += 1;
    }
    a.truncate(row);
    Ok((a, pivots))
}

/// A basis of the row space of m.
pub fn row_basis(m: &FMat) -> R<FMat> {
    Ok(rref(m)?.0)
}

/// A basis of {x : m·x = 0}, x of length `cols`.
pub fn nullspace(m: &FMat, cols: usize) -> R<FMat> {
    let (a, pivots) = if m.is_empty() {
        (Vec::new(), Vec::new())
    } else {
        rref(m)?
    };
    let mut out = Vec::new();
    for f in (0..cols).filter(|c| !pivots.contains(c)) {
        let mut x = vec![zero(); cols];
        x[f] = Frac::of(Alpha::int(1));
        for (r, &p) in pivots.iter().enumerate() {
            x[p] = a[r][f].neg();
        }
        out.push(x);
    }
    Ok(out)
}

/// Whether the span of `basis` (vectors of length `len`) has a vector with
/// every entry non-zero.
fn full_support(basis: &FMat, len: usize) -> R<bool> {
    if basis.is_empty() {
        return Ok(false);
    }
    for i in 0..len {
        let mut any = false;
        for v in basis {
            any |= !is_zero(&v[i])?;
        }
        if !any {
            return Ok(false);
        }
    }
    Ok(true)
}

/// `yes`, `conditional` or `no`, ordered from best to worst.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Ability {
    /// Always.
    Yes,
    /// Except on a lower-dimensional set of fault values.
    Conditional,
    /// Not for some (or every) fault.
    No,
}

/// The columns `set` of v, each times `sign`, as a matrix with v's rows.
fn columns(v: &FMat, set: &[usize], sign: bool) -> FMat {
    v.iter()
        .map(|r| {
            set.iter()
                .map(|&j| if sign { r[j].neg() } else { r[j].clone() })
                .collect()
        })
        .collect()
}

/// The k-subsets of 0..n.
pub fn subsets(n: usize, k: usize) -> Vec<Vec<usize>> {
    (0u32..1 << n)
        .filter(|m| m.count_ones() as usize == k)
        .map(|m| (0..n).filter(|i| m & (1 << i) != 0).collect())
        .collect()
}

/// (detected, isolated) of k simultaneous failures among the n columns of v.
pub fn fdi_k(v: &FMat, n: usize, k: usize) -> R<(Ability, Ability)> {
    ensure(n <= 12, "too many sensors")?;
    let sets = subsets(n, k);
    let mut detected = Ability::Yes;
    let mut kdim = Vec::new();
    for s in &sets {
        let ker = nullspace(&columns(v, s, false), k)?;
        kdim.push(ker.len());
        if full_support(&ker, k)? {
            let a = if ker.len() == k {
                Ability::No
            } else {
                Ability::Conditional
            };
            detected = detected.max(a);
        }
    }
    let mut isolated = Ability::Yes;
    for (a, s) in sets.iter().enumerate() {
        for (b, t) in sets.iter().enumerate().skip(a + 1) {
            if isolated == Ability::No {
                break; // the worst already: no pair can change it
            }
            let mut m = columns(v, s, false);
            for (row, extra) in m.iter_mut().zip(columns(v, t, true)) {
                row.extend(extra);
            }
            let kern = nullspace(&m, 2 * k)?;
            if kern.len() == kdim[a] + kdim[b] || !full_support(&kern, 2 * k)? {
                continue;
            }
            let proj = |lo: usize| -> R<usize> {
                let rows: FMat = kern.iter().map(|x| x[lo..lo + k].to_vec()).collect();
                Ok(row_basis(&rows)?.len())
            };
            let all = (proj(0)? == k && kdim[a] < k) || (proj(k)? == k && kdim[b] < k);
            isolated = isolated.max(if all {
                Ability::No
            } else {
                Ability::Conditional
            });
        }
    }
    Ok((detected, isolated))
}

/// The parity matrix left after sensor i is removed: a basis of the vectors
/// of the row space of v with entry i zero, without that entry; None when
/// no redundancy is left.
pub fn after_removal(v: &FMat, i: usize) -> R<Option<FMat>> {
    let col: FMat = vec![v.iter().map(|r| r[i].clone()).collect()];
    let xs = nullspace(&col, v.len())?;
    let mut rows = Vec::new();
    for x in xs {
        let mut p = vec![zero(); v[0].len()];
        for (c, r) in x.iter().zip(v) {
            for (a, b) in p.iter_mut().zip(r) {
                *a = a.add(&b.mul(c)?)?;
            }
        }
        p.remove(i);
        rows.push(p);
    }
    let basis = row_basis(&rows)?;
    Ok((!basis.is_empty()).then_some(basis))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: &[&[i64]]) -> FMat {
        rows.iter()
            .map(|r| r.iter().map(|&x| Frac::of(Alpha::int(x))).collect())
            .collect()
    }

    #[test]
    fn one_relation_detects_but_cannot_isolate() {
        let v = m(&[&[1, 1, 1, -1]]);
        assert_eq!(fdi_k(&v, 4, 1).unwrap(), (Ability::Yes, Ability::No));
    }

    #[test]
    fn a_zero_column_is_not_detected() {
        let v = m(&[&[1, 0, 1, 2], &[0, 0, 1, 1]]);
        assert_eq!(fdi_k(&v, 4, 1).unwrap().0, Ability::No);
        assert_eq!(nullspace(&v, 4).unwrap().len(), 2);
    }
}
