//! Small dense matrices over any [`Ring`] (n×3 sensor matrices, 3×3 Gram
//! matrices), with product, transpose, determinant, adjugate and, over a
//! [`Field`], inverse.

use super::error::{AlgebraError, Result};
use super::field::{Field, Ring};
use std::fmt;

/// A `rows × cols` matrix stored row by row.
///
/// # Examples
/// ```
/// use redimu::algebra::{Matrix, Q, Ring};
/// let m = Matrix::from_rows(vec![
///     vec![Q::int(2), Q::int(1)],
///     vec![Q::int(1), Q::int(1)],
/// ]);
/// assert_eq!(m.det(), Q::int(1));
/// assert_eq!(m.clone() * &m.inverse().unwrap(), Matrix::identity(2));
/// ```
#[derive(Clone, PartialEq, Eq, Debug, Hash)]
pub struct Matrix<T> {
    rows: usize,
    cols: usize,
    data: Vec<T>,
}

impl<T: Ring> Matrix<T> {
    /// From rows of equal length (panics on ragged rows: a programming error).
    pub fn from_rows(rows: Vec<Vec<T>>) -> Self {
        let r = rows.len();
        let c = rows.first().map_or(0, |x| x.len());
        assert!(rows.iter().all(|x| x.len() == c), "ragged matrix rows");
        Matrix {
            rows: r,
            cols: c,
            data: rows.into_iter().flatten().collect(),
        }
    }
    /// The zero matrix.
    pub fn zeros(rows: usize, cols: usize) -> Self {
        Matrix {
            rows,
            cols,
            data: vec![T::zero(); rows * cols],
        }
    }
    /// The identity.
    pub fn identity(n: usize) -> Self {
        let mut m = Matrix::zeros(n, n);
        for i in 0..n {
            m.data[i * n + i] = T::one();
        }
        m
    }
    /// Number of rows.
    pub fn rows(&self) -> usize {
        self.rows
    }
    /// Number of columns.
    pub fn cols(&self) -> usize {
        self.cols
    }
    /// Entry (i, j).
    pub fn get(&self, i: usize, j: usize) -> &T {
        &self.data[i * self.cols + j]
    }
    /// Sets entry (i, j).
    pub fn set(&mut self, i: usize, j: usize, v: T) {
        self.data[i * self.cols + j] = v;
    }
    /// Row i.
    pub fn row(&self, i: usize) -> &[T] {
        &self.data[i * self.cols..(i + 1) * self.cols]
    }
    /// Every entry mapped.
    pub fn map<U: Ring>(&self, f: impl Fn(&T) -> U) -> Matrix<U> {
        Matrix {
            rows: self.rows,
            cols: self.cols,
            data: self.data.iter().map(f).collect(),
        }
    }
    /// Every entry mapped by a fallible function.
    pub fn try_map<U: Ring, E>(
        &self,
        f: impl Fn(&T) -> std::result::Result<U, E>,
    ) -> std::result::Result<Matrix<U>, E> {
        Ok(Matrix {
            rows: self.rows,
            cols: self.cols,
            data: self
                .data
                .iter()
                .map(f)
                .collect::<std::result::Result<_, E>>()?,
        })
    }
    /// Aᵀ.
    pub fn transpose(&self) -> Self {
        let mut data = Vec::with_capacity(self.data.len());
        for j in 0..self.cols {
            for i in 0..self.rows {
                data.push(self.get(i, j).clone());
            }
        }
        Matrix {
            rows: self.cols,
            cols: self.rows,
            data,
        }
    }
    /// The rows whose indices `keep` lists, in that order.
    pub fn select_rows(&self, keep: &[usize]) -> Self {
        Matrix::from_rows(keep.iter().map(|&i| self.row(i).to_vec()).collect())
    }
    /// AᵀA, the Gram matrix of the rows: Σᵢ hᵢ hᵢᵀ.
    pub fn gram(&self) -> Self {
        let n = self.cols;
        let mut g = Matrix::zeros(n, n);
        for i in 0..n {
            for j in i..n {
                let mut acc = T::zero();
                for r in 0..self.rows {
                    let (a, b) = (self.get(r, i), self.get(r, j));
                    if !a.is_zero() && !b.is_zero() {
                        acc = acc + &(a.clone() * b);
                    }
                }
                g.set(i, j, acc.clone());
                g.set(j, i, acc);
            }
        }
        g
    }
    /// The trace.
    pub fn trace(&self) -> T {
        let mut acc = T::zero();
        for i in 0..self.rows.min(self.cols) {
            acc = acc + self.get(i, i);
        }
        acc
    }
    /// The minor with row i and column j removed.
    fn minor(&self, i: usize, j: usize) -> Self {
        let mut data = Vec::with_capacity((self.rows - 1) * (self.cols - 1));
        for r in 0..self.rows {
            for c in 0..self.cols {
                if r != i && c != j {
                    data.push(self.get(r, c).clone());
                }
            }
        }
        Matrix {
            rows: self.rows - 1,
            cols: self.cols - 1,
            data,
        }
    }
    /// The determinant, division-free (Laplace expansion along the first
    /// row; explicit for n ≤ 3). Panics if the matrix is not square.
    pub fn det(&self) -> T {
        assert_eq!(self.rows, self.cols, "det of a non-square matrix");
        let g = |i, j| self.get(i, j).clone();
        match self.rows {
            0 => T::one(),
            1 => g(0, 0),
            2 => g(0, 0) * &g(1, 1) - &(g(0, 1) * &g(1, 0)),
            3 => {
                let c0 = g(1, 1) * &g(2, 2) - &(g(1, 2) * &g(2, 1));
                let c1 = g(1, 0) * &g(2, 2) - &(g(1, 2) * &g(2, 0));
                let c2 = g(1, 0) * &g(2, 1) - &(g(1, 1) * &g(2, 0));
                g(0, 0) * &c0 - &(g(0, 1) * &c1) + &(g(0, 2) * &c2)
            }
            n => {
                let mut acc = T::zero();
                for j in 0..n {
                    if self.get(0, j).is_zero() {
                        continue;
                    }
                    let t = g(0, j) * &self.minor(0, j).det();
                    acc = if j % 2 == 0 { acc + &t } else { acc - &t };
                }
                acc
            }
        }
    }
    /// The adjugate adj(A), with A·adj(A) = det(A)·I; division-free.
    pub fn adjugate(&self) -> Self {
        assert_eq!(self.rows, self.cols, "adjugate of a non-square matrix");
        let n = self.rows;
        if n == 1 {
            return Matrix::identity(1);
        }
        let mut adj = Matrix::zeros(n, n);
        for i in 0..n {
            for j in 0..n {
                let m = self.minor(j, i).det();
                adj.set(i, j, if (i + j) % 2 == 0 { m } else { -m });
            }
        }
        adj
    }
    /// Whether every entry is zero.
    pub fn is_zero(&self) -> bool {
        self.data.iter().all(|x| x.is_zero())
    }
}

impl<T: Field> Matrix<T> {
    /// A⁻¹ = adj(A)/det(A); an error when A is singular.
    pub fn inverse(&self) -> Result<Self> {
        let d = self.det();
        if d.is_zero() {
            return Err(AlgebraError::DivisionByZero {
                what: "the inverse of a singular matrix",
            });
        }
        let di = d.inv()?;
        Ok(self.adjugate().map(|x| x.clone() * &di))
    }
}

impl<'a, T: Ring> std::ops::Mul<&'a Matrix<T>> for Matrix<T> {
    type Output = Matrix<T>;
    /// The product; panics when the shapes do not agree (a programming error).
    fn mul(self, o: &'a Matrix<T>) -> Matrix<T> {
        assert_eq!(self.cols, o.rows, "matrix shapes do not agree");
        let mut out = Matrix::zeros(self.rows, o.cols);
        for i in 0..self.rows {
            for j in 0..o.cols {
                let mut acc = T::zero();
                for k in 0..self.cols {
                    let (a, b) = (self.get(i, k), o.get(k, j));
                    if !a.is_zero() && !b.is_zero() {
                        acc = acc + &(a.clone() * b);
                    }
                }
                out.set(i, j, acc);
            }
        }
        out
    }
}

impl<T: Ring> fmt::Display for Matrix<T> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[")?;
        for i in 0..self.rows {
            if i > 0 {
                write!(f, ", ")?;
            }
            write!(f, "[")?;
            for (j, x) in self.row(i).iter().enumerate() {
                if j > 0 {
                    write!(f, ", ")?;
                }
                write!(f, "{x}")?;
            }
            write!(f, "]")?;
        }
        write!(f, "]")
    }
}
