//! Linear algebra over any exact [`Field`]: reduced row echelon form, rank,
//! null space, and proportionality of vectors.
//!
//! Gauss–Jordan elimination with the first nonzero entry of a column as
//! pivot (exact zero tests, so no pivoting strategy is needed). The null
//! space of an r × n matrix A of rank ρ has the basis {x_f : f free}, one
//! vector per non-pivot column f: x_f\[f] = 1, x_f\[p_i] = −R\[i]\[f] for the
//! pivot column p_i of row i of the reduced form R, and 0 elsewhere.
//!
//! # Examples
//! ```
//! use redimu::algebra::{linear, Matrix, Q};
//! // x + y + z = 0 has a two-dimensional solution space.
//! let a = Matrix::from_rows(vec![vec![Q::int(1), Q::int(1), Q::int(1)]]);
//! let ns = linear::nullspace(&a);
//! assert_eq!(ns.len(), 2);
//! assert_eq!(linear::rank(&a), 1);
//! ```

use super::field::Field;
use super::matrix::Matrix;

/// The reduced row echelon form of `a` and its pivot columns.
pub fn rref<F: Field>(a: &Matrix<F>) -> (Matrix<F>, Vec<usize>) {
    let (rows, cols) = (a.rows(), a.cols());
    let mut m = a.clone();
    let mut pivots = Vec::new();
    let mut r = 0;
    for col in 0..cols {
        if r == rows {
            break;
        }
        let Some(p) = (r..rows).find(|&i| !m.get(i, col).is_zero()) else {
            continue;
        };
        if p != r {
            for j in 0..cols {
                let (x, y) = (m.get(r, j).clone(), m.get(p, j).clone());
                m.set(r, j, y);
                m.set(p, j, x);
            }
        }
        let inv = m.get(r, col).inv().expect("the pivot is nonzero");
        for j in 0..cols {
            let v = m.get(r, j).clone() * &inv;
            m.set(r, j, v);
        }
        for i in 0..rows {
            if i == r || m.get(i, col).is_zero() {
                continue;
            }
            let f = m.get(i, col).clone();
            for j in 0..cols {
                if m.get(r, j).is_zero() {
                    continue;
                }
                let v = m.get(i, j).clone() - &(f.clone() * m.get(r, j));
                m.set(i, j, v);
            }
        }
        pivots.push(col);
        r += 1;
    }
    (m, pivots)
}

/// The rank of `a`.
pub fn rank<F: Field>(a: &Matrix<F>) -> usize {
    rref(a).1.len()
}

/// A basis of {x : A x = 0}, one vector per free column (module doc).
pub fn nullspace<F: Field>(a: &Matrix<F>) -> Vec<Vec<F>> {
    let (r, pivots) = rref(a);
    let n = a.cols();
    (0..n)
        .filter(|f| !pivots.contains(f))
        .map(|f| {
            let mut x = vec![F::zero(); n];
            x[f] = F::one();
            for (i, &p) in pivots.iter().enumerate() {
                x[p] = -r.get(i, f).clone();
            }
            x
        })
        .collect()
}

/// Whether x and y are both nonzero and x = λ y for some λ ≠ 0: every 2 × 2
/// minor x_i y_j − x_j y_i vanishes.
pub fn proportional<F: Field>(x: &[F], y: &[F]) -> bool {
    if x.len() != y.len() || x.iter().all(|a| a.is_zero()) || y.iter().all(|a| a.is_zero()) {
        return false;
    }
    for i in 0..x.len() {
        for j in i + 1..x.len() {
            if !(x[i].clone() * &y[j] - &(x[j].clone() * &y[i])).is_zero() {
                return false;
            }
        }
    }
    true
}

/// Whether some vector of span(`basis`) has every coordinate nonzero. Over
/// an infinite field this holds iff no coordinate vanishes on every basis
/// vector (a vector space is not a finite union of proper subspaces).
pub fn span_has_full_support<F: Field>(basis: &[Vec<F>], len: usize) -> bool {
    !basis.is_empty() && (0..len).all(|i| basis.iter().any(|v| !v[i].is_zero()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::{Ring, Q};

    fn m(rows: &[&[i64]]) -> Matrix<Q> {
        Matrix::from_rows(
            rows.iter()
                .map(|r| r.iter().map(|&x| Q::int(x)).collect())
                .collect(),
        )
    }

    #[test]
    fn nullspace_is_annihilated_and_has_the_right_size() {
        let a = m(&[&[1, 2, 3, 4], &[2, 4, 6, 8], &[0, 1, 1, 0]]);
        let ns = nullspace(&a);
        assert_eq!(rank(&a), 2);
        assert_eq!(ns.len(), 2);
        for x in &ns {
            for i in 0..3 {
                let s = (0..4).fold(Q::zero(), |acc, j| acc + &(a.get(i, j).clone() * &x[j]));
                assert!(s.is_zero());
            }
        }
    }

    #[test]
    fn proportionality_and_support() {
        let x = [Q::int(1), Q::int(-2)];
        let y = [Q::int(-3), Q::int(6)];
        assert!(proportional(&x, &y));
        assert!(!proportional(&x, &[Q::int(1), Q::int(2)]));
        assert!(!proportional(&x, &[Q::zero(), Q::zero()]));
        let b = vec![vec![Q::int(1), Q::zero()], vec![Q::zero(), Q::int(1)]];
        assert!(span_has_full_support(&b, 2));
        assert!(!span_has_full_support(&b[..1], 2));
    }
}
