//! The failure sets an objective visits, enumerated once per search (eq 37) and stored
//! flat, so that an evaluation allocates nothing per set.

use crate::array::failure_sets::{binomial, combinations};

/// Most failure sets one evaluation may visit (over every m it needs).
pub const MAX_SETS: u128 = 200_000;

/// The m-failure sets of n sensors for m = 0 … K, each set as m indices in a row.
#[derive(Clone, Debug)]
pub struct FailureTable {
    n: usize,
    by_m: Vec<Vec<u16>>,
}

impl FailureTable {
    /// Every m-subset of 0..n for m ≤ `kmax`, or an error when there are more than
    /// [`MAX_SETS`] in all.
    pub fn new(n: usize, kmax: usize) -> Result<FailureTable, String> {
        let total: u128 = (0..=kmax).map(|m| binomial(n, m)).sum();
        if total > MAX_SETS || n > u16::MAX as usize {
            return Err(format!(
                "n = {n} with up to {kmax} failures visits {total} failure sets per evaluation \
                 (at most {MAX_SETS}): choose terms with fewer failures"
            ));
        }
        let by_m = (0..=kmax)
            .map(|m| {
                combinations(n, m)
                    .flat_map(|s| s.into_iter().map(|j| j as u16))
                    .collect()
            })
            .collect();
        Ok(FailureTable { n, by_m })
    }

    /// n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// The m-failure sets, flat (m entries a set; empty for m = 0, which has one set).
    pub fn sets(&self, m: usize) -> &[u16] {
        &self.by_m[m]
    }
}
