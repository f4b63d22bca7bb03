//! Reliability block models (§4.2, Fig. 11–12): sensors combined in series,
//! in parallel and k-out-of-n, each sensor working with probability R,
//! independently.
//!
//! For blocks on disjoint sets of sensors, with P_i the reliability of block i:
//!
//! * series (eq 25): P = Π P_i, so n sensors give Rⁿ;
//! * parallel (eq 26): P = 1 − Π (1 − P_i), so n sensors give 1 − (1 − R)ⁿ;
//! * k-out-of-n: P = Σ_{|W| ≥ k} Π_{i∈W} P_i Π_{i∉W} (1 − P_i); for n sensors
//!   and k = n − m this is eq (27), Σ_{j=0}^{m} C(n, n−j) R^{n−j} (1 − R)^j.
//!
//! The paper's models are read from its description of the failures each
//! system survives ([`crate::paper::systems::FailureTolerance`]): sensors that
//! share a body axis are in parallel and the axes in series (Fig. 12: O4, O5,
//! O6-1, and 3S with one sensor per axis); O6-2 is two conventional IMUs in
//! parallel, series(a, b, c) ∥ series(d, e, f); a skewed system that survives
//! any m of its n sensors failing is (n − m)-out-of-n (§4.3).
//!
//! # Examples
//! ```
//! use redimu::analyses::blocks::Block;
//! let o4 = Block::series(vec![
//!     Block::parallel(vec![Block::sensor("a"), Block::sensor("b")]),
//!     Block::sensor("c"),
//!     Block::sensor("d"),
//! ]);
//! // Table 1, P1 = R³(2 − R) = 2R³ − R⁴
//! assert_eq!(o4.reliability().unwrap().fmt_var("R"), "-R^4 + 2*R^3");
//! assert!(o4.works(&["b"]) && !o4.works(&["c"]));
//! ```

use crate::algebra::{AlgebraError, Poly, Result, Ring, Q};
use crate::paper::systems::{self as paper, FailureTolerance};
use std::fmt;

/// A reliability block diagram over named sensors.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Block {
    /// One sensor: works unless it failed.
    Sensor(String),
    /// Works when every part works (eq 25).
    Series(Vec<Block>),
    /// Works when some part works (eq 26).
    Parallel(Vec<Block>),
    /// Works when at least `k` of the parts work (eq 27).
    KofN {
        /// The number of parts that must work.
        k: usize,
        /// The parts.
        of: Vec<Block>,
    },
}

/// The polynomial R.
pub fn r() -> Poly<Q> {
    Poly::x()
}

/// 1 − p.
pub fn complement(p: &Poly<Q>) -> Poly<Q> {
    Poly::one() - p
}

impl Block {
    /// A sensor block.
    pub fn sensor(name: &str) -> Block {
        Block::Sensor(name.to_string())
    }
    /// Parts in series.
    pub fn series(parts: Vec<Block>) -> Block {
        Block::Series(parts)
    }
    /// Parts in parallel.
    pub fn parallel(parts: Vec<Block>) -> Block {
        Block::Parallel(parts)
    }
    /// At least k of the parts.
    pub fn k_of_n(k: usize, of: Vec<Block>) -> Block {
        Block::KofN { k, of }
    }

    /// The sensors named in the block, in order of appearance.
    pub fn sensors(&self) -> Vec<&str> {
        match self {
            Block::Sensor(s) => vec![s.as_str()],
            Block::Series(p) | Block::Parallel(p) | Block::KofN { of: p, .. } => {
                p.iter().flat_map(|b| b.sensors()).collect()
            }
        }
    }

    /// The structure function: whether the block works when the sensors
    /// `failed` have failed and all others work.
    pub fn works(&self, failed: &[&str]) -> bool {
        match self {
            Block::Sensor(s) => !failed.contains(&s.as_str()),
            Block::Series(p) => p.iter().all(|b| b.works(failed)),
            Block::Parallel(p) => p.iter().any(|b| b.works(failed)),
            Block::KofN { k, of } => of.iter().filter(|b| b.works(failed)).count() >= *k,
        }
    }

    /// P(R) by eqs (25)–(27) composed; an error when a sensor appears twice
    /// (the formulas need independent parts).
    pub fn reliability(&self) -> Result<Poly<Q>> {
        let names = self.sensors();
        for (i, s) in names.iter().enumerate() {
            if names[..i].contains(s) {
                return Err(AlgebraError::Domain {
                    message: format!(
                        "sensor {s} appears twice in {self}: the parts are not independent"
                    ),
                });
            }
        }
        Ok(self.p())
    }

    fn p(&self) -> Poly<Q> {
        match self {
            Block::Sensor(_) => r(),
            Block::Series(parts) => parts.iter().fold(Poly::one(), |acc, b| acc * &b.p()),
            Block::Parallel(parts) => complement(
                &parts
                    .iter()
                    .fold(Poly::one(), |acc, b| acc * &complement(&b.p())),
            ),
            Block::KofN { k, of } => {
                // dist[j] = P(exactly j parts work), part by part.
                let mut dist = vec![Poly::<Q>::one()];
                for b in of {
                    let (p, q) = (b.p(), complement(&b.p()));
                    let mut next = vec![Poly::zero(); dist.len() + 1];
                    for (j, d) in dist.iter().enumerate() {
                        next[j] = next[j].clone() + &(d.clone() * &q);
                        next[j + 1] = next[j + 1].clone() + &(d.clone() * &p);
                    }
                    dist = next;
                }
                dist.iter().skip(*k).fold(Poly::zero(), |acc, d| acc + d)
            }
        }
    }
}

impl fmt::Display for Block {
    /// `series(parallel(a, b), c, d)`, `2-of(a, b, c)`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let list = |f: &mut fmt::Formatter<'_>, head: &str, p: &[Block]| -> fmt::Result {
            write!(f, "{head}(")?;
            for (i, b) in p.iter().enumerate() {
                if i > 0 {
                    write!(f, ", ")?;
                }
                write!(f, "{b}")?;
            }
            write!(f, ")")
        };
        match self {
            Block::Sensor(s) => write!(f, "{s}"),
            Block::Series(p) => list(f, "series", p),
            Block::Parallel(p) => list(f, "parallel", p),
            Block::KofN { k, of } => list(f, &format!("{k}-of"), of),
        }
    }
}

fn group(names: &[&str], combine: fn(Vec<Block>) -> Block) -> Block {
    if names.len() == 1 {
        Block::sensor(names[0])
    } else {
        combine(names.iter().map(|s| Block::sensor(s)).collect())
    }
}

/// The paper's block model of a system (Fig. 12 and §4.3), from the failures
/// §3 says it survives; `None` for an unknown name.
pub fn paper_model(system: &str) -> Option<Block> {
    let info = paper::system(system)?;
    Some(match info.tolerance {
        FailureTolerance::AnyUpTo(m) => Block::k_of_n(
            info.sensors.len() - m,
            info.sensors.iter().map(|s| Block::sensor(s)).collect(),
        ),
        FailureTolerance::SharedAxes(axes) => {
            Block::series(axes.iter().map(|g| group(g, Block::parallel)).collect())
        }
        FailureTolerance::WholeUnits(units) => {
            Block::parallel(units.iter().map(|g| group(g, Block::series)).collect())
        }
    })
}

/// Eq (25): n sensors in series, Rⁿ.
pub fn eq25(n: usize) -> Poly<Q> {
    Poly::monomial(Q::one(), n)
}

/// Eq (26): n sensors in parallel, 1 − (1 − R)ⁿ.
pub fn eq26(n: usize) -> Poly<Q> {
    complement(&complement(&r()).pow(n as u32))
}

/// Eq (27) as printed: Rⁿ + C(n, n−1) Rⁿ⁻¹(1 − R) + … + C(n, n−m) Rⁿ⁻ᵐ(1 − R)ᵐ.
pub fn eq27(n: usize, m: usize) -> Poly<Q> {
    let one_minus = complement(&r());
    (0..=m.min(n)).fold(Poly::zero(), |acc, j| {
        let c = crate::array::failure_sets::binomial(n, n - j);
        let term = r().pow((n - j) as u32) * &one_minus.pow(j as u32);
        acc + &term.scale(&Q::int(c as i64))
    })
}
