//! Reproducible property testing on top of quickcheck.
//!
//! A property reads its inputs from a [`Recipe`]: a vector of `i64` draws
//! that quickcheck generates from a `Gen` seeded with a FIXED seed (printed
//! by every property, overridable with `REDIMU_QC_SEED`) and shrinks with
//! its own `Vec` shrinker. Element generators read the recipe through a
//! [`Draws`] cursor that yields 0 once the recipe is exhausted, and map 0 to
//! the simplest choice, so a shrunk recipe gives simpler elements (the idea
//! of Hypothesis' byte streams). Properties are closures, so the generic
//! helpers of `props.rs` are written once and run for every structure.

use num_bigint::BigInt;
use num_rational::BigRational;
use quickcheck::{Arbitrary, Gen, QuickCheck, TestResult, Testable};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The fixed seed of every property (each property mixes in its name).
pub const SEED: u64 = 0x007A_1296_5EED_u64;

/// The seed in force: `REDIMU_QC_SEED` (decimal or 0x-hex) or [`SEED`].
pub fn base_seed() -> u64 {
    match std::env::var("REDIMU_QC_SEED") {
        Ok(s) => {
            let s = s.trim();
            let parsed = match s.strip_prefix("0x") {
                Some(h) => u64::from_str_radix(h, 16),
                None => s.parse(),
            };
            parsed.expect("REDIMU_QC_SEED must be a u64")
        }
        Err(_) => SEED,
    }
}

fn fnv1a(s: &str) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in s.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// The raw draws of one test case.
#[derive(Clone, Debug)]
pub struct Recipe(pub Vec<i64>);

impl Arbitrary for Recipe {
    fn arbitrary(g: &mut Gen) -> Recipe {
        Recipe((0..g.size()).map(|_| i64::arbitrary(g)).collect())
    }
    fn shrink(&self) -> Box<dyn Iterator<Item = Recipe>> {
        Box::new(self.0.shrink().map(Recipe))
    }
}

/// A cursor over a recipe; 0 past its end.
pub struct Draws<'a> {
    v: &'a [i64],
    i: usize,
}

impl<'a> Draws<'a> {
    pub fn new(v: &'a [i64]) -> Self {
        Draws { v, i: 0 }
    }
    fn next(&mut self) -> i64 {
        let x = self.v.get(self.i).copied().unwrap_or(0);
        self.i += 1;
        x
    }
    /// An integer in [−k, k] (0 for a 0 draw).
    pub fn small(&mut self, k: i64) -> i64 {
        self.next() % (k + 1)
    }
    /// An integer in [0, n) (0 for a 0 draw).
    pub fn below(&mut self, n: u64) -> u64 {
        self.next().unsigned_abs() % n
    }
    /// True with probability about 1/n (false for a 0 draw).
    pub fn one_in(&mut self, n: u64) -> bool {
        self.below(n) == n - 1
    }
    /// A rational n/d with |n| ≤ k, 1 ≤ d ≤ dmax (0 for 0 draws).
    pub fn rational(&mut self, k: i64, dmax: u64) -> BigRational {
        let n = self.small(k);
        let d = 1 + self.below(dmax);
        BigRational::new(BigInt::from(n), BigInt::from(d))
    }
    /// Like [`Self::rational`] but zero about a third of the time.
    pub fn sparse_rational(&mut self, k: i64, dmax: u64) -> BigRational {
        if self.below(3) == 0 {
            BigRational::from_integer(BigInt::from(0))
        } else {
            self.rational(k, dmax)
        }
    }
}

/// What a property returns: `Err` with a message that names the failed law.
pub type PropResult = Result<(), String>;

/// `Err(msg)` unless `cond`.
pub fn ensure(cond: bool, msg: impl FnOnce() -> String) -> PropResult {
    if cond {
        Ok(())
    } else {
        Err(msg())
    }
}

struct Prop<P> {
    name: String,
    seed: u64,
    f: P,
}

fn run<P: Fn(&mut Draws) -> PropResult>(f: &P, r: &Recipe) -> PropResult {
    match catch_unwind(AssertUnwindSafe(|| f(&mut Draws::new(&r.0)))) {
        Ok(x) => x,
        Err(p) => Err(format!(
            "PANIC: {}",
            p.downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "(no message)".into())
        )),
    }
}

impl<P: Fn(&mut Draws) -> PropResult + 'static> Testable for Prop<P> {
    fn result(&self, g: &mut Gen) -> TestResult {
        let r = Recipe::arbitrary(g);
        let Err(e) = run(&self.f, &r) else {
            return TestResult::passed();
        };
        // Shrink greedily, as quickcheck does for `fn` properties.
        let (mut best, mut msg) = (r, e);
        let mut cands = best.shrink();
        let mut steps = 0;
        while let Some(t) = cands.next() {
            steps += 1;
            if steps > 3000 {
                break;
            }
            if let Err(e) = run(&self.f, &t) {
                best = t;
                msg = e;
                cands = best.shrink();
            }
        }
        TestResult::error(format!(
            "property `{}` failed (seed {:#x}, REDIMU_QC_SEED={:#x}); shrunk recipe {:?}:\n{}",
            self.name,
            self.seed,
            base_seed(),
            best.0,
            msg
        ))
    }
}

/// Runs a property on `tests` recipes of `size` draws, reproducibly.
pub fn check<P>(name: &str, tests: u64, size: usize, prop: P)
where
    P: Fn(&mut Draws) -> PropResult + 'static,
{
    let seed = base_seed() ^ fnv1a(name);
    println!(
        "property `{name}`: {tests} cases, seed {seed:#x} (REDIMU_QC_SEED={:#x})",
        base_seed()
    );
    QuickCheck::new()
        .tests(tests)
        .max_tests(tests * 10)
        .rng(Gen::from_size_and_seed(size, seed))
        .quickcheck(Prop {
            name: name.to_string(),
            seed,
            f: prop,
        });
}
