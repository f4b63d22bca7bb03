//! The failure sets an objective visits, enumerated once per search (eq 37) and stored
//! flat, so that an evaluation allocates nothing per set: the sets of m failed sensors,
//! and the sets of m failed parts ([`crate::array::parts`]) as the sensors each loses.

use crate::array::failure_sets::{binomial, combinations};

/// Most failure sets one evaluation may visit (over every m it needs).
pub const MAX_SETS: u128 = 200_000;

/// The m-failure sets of n sensors for m = 0 … K, each set as m indices in a row.
#[derive(Clone, Debug)]
pub struct FailureTable {
    n: usize,
    by_m: Vec<Vec<u16>>,
    /// For m = 0 … the most part failures asked for: the sensors lost by each set of m
    /// failed parts, flat, and where each set starts (one more entry than sets).
    parts_by_m: Vec<(Vec<u16>, Vec<usize>)>,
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
        Ok(FailureTable {
            n,
            by_m,
            parts_by_m: Vec::new(),
        })
    }

    /// The table with the sets of m = 0 … `kmax` failed parts added, `parts` the sensors
    /// of each part (every sensor in exactly one). An error when some set of at most
    /// `kmax` failed parts leaves fewer than three sensors, or the sets exceed
    /// [`MAX_SETS`] with those already held.
    pub fn with_parts(mut self, parts: &[Vec<usize>], kmax: usize) -> Result<FailureTable, String> {
        let k = parts.len();
        let held: u128 = self
            .by_m
            .iter()
            .enumerate()
            .map(|(m, s)| s.len().checked_div(m).unwrap_or(1) as u128)
            .sum();
        let total: u128 = held + (0..=kmax).map(|m| binomial(k, m)).sum::<u128>();
        if total > MAX_SETS {
            return Err(format!(
                "{k} parts with up to {kmax} failed visit {total} failure sets per evaluation \
                 (at most {MAX_SETS}): choose terms with fewer failures"
            ));
        }
        self.parts_by_m = (0..=kmax)
            .map(|m| {
                let mut flat = Vec::new();
                let mut starts = vec![0];
                for failed in combinations(k, m) {
                    let lost: usize = failed.iter().map(|&p| parts[p].len()).sum();
                    if self.n - lost < 3 {
                        return Err(format!(
                            "parts({m}): losing {m} of the {k} parts can leave {} sensors, \
                             fewer than three",
                            self.n - lost
                        ));
                    }
                    flat.extend(
                        failed
                            .iter()
                            .flat_map(|&p| parts[p].iter().map(|&j| j as u16)),
                    );
                    starts.push(flat.len());
                }
                Ok((flat, starts))
            })
            .collect::<Result<_, String>>()?;
        Ok(self)
    }

    /// The sets of m failed parts, each as the sensors it loses (m = 0: one empty set),
    /// or `None` when the table holds no part sets for m.
    pub fn part_sets(&self, m: usize) -> Option<impl Iterator<Item = &[u16]> + Clone> {
        let (flat, starts) = self.parts_by_m.get(m)?;
        Some(starts.windows(2).map(move |w| &flat[w[0]..w[1]]))
    }

    /// n.
    pub fn n(&self) -> usize {
        self.n
    }

    /// The m-failure sets, flat (m entries a set; empty for m = 0, which has one set).
    pub fn sets(&self, m: usize) -> &[u16] {
        &self.by_m[m]
    }

    /// (sets, entries) held: every set of failed sensors (one for m = 0) and of failed
    /// parts, and the sensor indices they list, the work of one pass over the table.
    pub fn size(&self) -> (u64, u64) {
        let sensors = self.by_m.iter().enumerate().map(|(m, s)| {
            let sets = s.len().checked_div(m).unwrap_or(1);
            (sets as u64, s.len() as u64)
        });
        let parts = self
            .parts_by_m
            .iter()
            .map(|(flat, starts)| ((starts.len() - 1) as u64, flat.len() as u64));
        sensors
            .chain(parts)
            .fold((0, 0), |(a, b), (s, e)| (a + s, b + e))
    }
}
