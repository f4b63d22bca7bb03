//! Failure sets: the C(n, m) ways to lose m of n sensors (eq 37), in
//! lexicographic order of the failed indices.

/// The m-subsets of {0, …, n−1} in lexicographic order.
///
/// # Examples
/// ```
/// use redimu::array::failure_sets::combinations;
/// let sets: Vec<Vec<usize>> = combinations(4, 2).collect();
/// assert_eq!(sets.len(), 6);
/// assert_eq!(sets[0], vec![0, 1]);
/// assert_eq!(sets[5], vec![2, 3]);
/// ```
pub fn combinations(n: usize, m: usize) -> Combinations {
    Combinations {
        n,
        next: (m <= n).then(|| (0..m).collect()),
    }
}

/// Iterator of [`combinations`].
#[derive(Clone, Debug)]
pub struct Combinations {
    n: usize,
    next: Option<Vec<usize>>,
}

impl Iterator for Combinations {
    type Item = Vec<usize>;
    fn next(&mut self) -> Option<Vec<usize>> {
        let cur = self.next.take()?;
        let m = cur.len();
        let mut succ = cur.clone();
        let mut i = m;
        while i > 0 {
            i -= 1;
            if succ[i] < self.n - m + i {
                succ[i] += 1;
                for j in i + 1..m {
                    succ[j] = succ[j - 1] + 1;
                }
                self.next = Some(succ);
                return Some(cur);
            }
        }
        Some(cur)
    }
}

/// C(n, m), the number of failure sets of size m (eq 37), saturating at
/// `u128::MAX` (acc·(n − i)/(i + 1) is an integer at every step).
pub fn binomial(n: usize, m: usize) -> u128 {
    if m > n {
        return 0;
    }
    let m = m.min(n - m);
    let mut acc: u128 = 1;
    for i in 0..m {
        match acc.checked_mul((n - i) as u128) {
            Some(x) => acc = x / (i + 1) as u128,
            None => return u128::MAX,
        }
    }
    acc
}

/// C(n, m) exactly, however large (the number of failure sets of a big array, e.g.
/// C(100, 50) ≈ 1.01·10²⁹, past `u64`): the same product acc·(n − i)/(i + 1).
pub fn binomial_big(n: usize, m: usize) -> num_bigint::BigUint {
    if m > n {
        return num_bigint::BigUint::ZERO;
    }
    let m = m.min(n - m);
    let mut acc = num_bigint::BigUint::from(1u32);
    for i in 0..m {
        acc = acc * (n - i) / (i + 1);
    }
    acc
}

/// A count as text with every digit right: all its digits up to 30 of them, else its
/// first six digits cut (not rounded) and its power of ten.
///
/// ```
/// use redimu::array::failure_sets::{binomial_big, count_text};
/// assert_eq!(count_text(&binomial_big(100, 50)), "100891344545564193334812497256");
/// assert_eq!(count_text(&binomial_big(200, 100)), "9.05485…·10^58");
/// assert_eq!(count_text(&binomial_big(3, 5)), "0");
/// ```
pub fn count_text(k: &num_bigint::BigUint) -> String {
    let digits = k.to_string();
    if digits.len() <= 30 {
        return digits;
    }
    format!(
        "{}.{}…·10^{}",
        &digits[..1],
        &digits[1..6],
        digits.len() - 1
    )
}

/// [`binomial`] saturating at `u64::MAX`.
pub fn binomial_u64(n: usize, m: usize) -> u64 {
    u64::try_from(binomial(n, m)).unwrap_or(u64::MAX)
}

impl Combinations {
    /// The same as [`combinations`].
    pub fn new(n: usize, m: usize) -> Combinations {
        combinations(n, m)
    }
}

/// The indices kept when `failed` (sorted) are removed from 0..n.
pub fn survivors(n: usize, failed: &[usize]) -> Vec<usize> {
    (0..n).filter(|i| !failed.contains(i)).collect()
}
