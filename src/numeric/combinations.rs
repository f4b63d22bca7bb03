//! The m-subsets of {0, …, n−1} in lexicographic order, and C(n, m): the
//! failure sets of [`crate::array::failure_sets`], re-exported for the
//! float path.

pub use crate::array::failure_sets::Combinations;

/// C(n, m), or `None` when it does not fit in a u64.
///
/// ```
/// use redimu::numeric::binomial;
/// assert_eq!(binomial(6, 3), Some(20));
/// assert_eq!(binomial(200, 100), None);
/// ```
pub fn binomial(n: u64, m: u64) -> Option<u64> {
    let c = crate::array::failure_sets::binomial(n as usize, m as usize);
    (c != u128::MAX)
        .then_some(c)
        .and_then(|c| u64::try_from(c).ok())
}
