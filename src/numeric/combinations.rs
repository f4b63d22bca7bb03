//! The m-subsets of {0, …, n−1} in lexicographic order, and C(n, m).

/// Iterator over the C(n, m) subsets {i_1 < … < i_m} of {0, …, n−1}, in lexicographic
/// order of the index tuples. m = 0 yields the empty set once; m > n yields nothing.
///
/// # Examples
/// ```
/// use redimu::numeric::Combinations;
/// let all: Vec<Vec<usize>> = Combinations::new(4, 2).collect();
/// assert_eq!(all, vec![vec![0, 1], vec![0, 2], vec![0, 3],
///                      vec![1, 2], vec![1, 3], vec![2, 3]]);
/// ```
#[derive(Debug, Clone)]
pub struct Combinations {
    n: usize,
    idx: Vec<usize>,
    done: bool,
}

impl Combinations {
    /// All m-subsets of 0..n.
    pub fn new(n: usize, m: usize) -> Self {
        Combinations {
            n,
            idx: (0..m).collect(),
            done: m > n,
        }
    }

    /// Advance `idx` to the next subset in lexicographic order; false at the end.
    fn advance(&mut self) -> bool {
        let m = self.idx.len();
        let n = self.n;
        // rightmost position that can still grow: idx[i] < n − m + i
        let Some(i) = (0..m).rev().find(|&i| self.idx[i] < n - m + i) else {
            return false;
        };
        self.idx[i] += 1;
        for j in i + 1..m {
            self.idx[j] = self.idx[j - 1] + 1;
        }
        true
    }
}

impl Iterator for Combinations {
    type Item = Vec<usize>;

    fn next(&mut self) -> Option<Vec<usize>> {
        if self.done {
            return None;
        }
        let out = self.idx.clone();
        if !self.advance() {
            self.done = true;
        }
        Some(out)
    }
}

/// The binomial coefficient C(n, m) = n! / (m! (n−m)!) of eq (37); 0 when m > n.
/// Returns `None` on u64 overflow.
///
/// ```
/// assert_eq!(redimu::numeric::binomial(6, 3), Some(20));
/// ```
pub fn binomial(n: u64, m: u64) -> Option<u64> {
    if m > n {
        return Some(0);
    }
    let m = m.min(n - m);
    let mut acc: u64 = 1;
    for i in 0..m {
        // acc · (n − i) / (i + 1) stays an integer at every step
        acc = acc.checked_mul(n - i)? / (i + 1);
    }
    Some(acc)
}
