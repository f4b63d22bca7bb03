//! The certificates of one E_R(n,m)², built once for `proofs/` (§6, the paper's systems)
//! and for a claims file's document (`claims_certs`): the `er2` certificate (every
//! failure set with det G and tr adj G of the sensors left, and the closed form) and the
//! `minimum` chain (`derivative`, `sturm`, a `value` per critical point, `minimum`).
//! Each caller writes them, with its own prose between them where it has some.

use super::cert;
use crate::algebra::{AlphaPoly, RatFunc, Ring, Surd, Q};
use crate::analyses::accuracy::gram_parts;
use crate::analyses::minimize::Minimum;
use crate::array::failure_sets::{binomial, combinations, survivors};
use crate::array::SensorArray;
use crate::error::{Error, Result};
use num_rational::BigRational;
use num_traits::{One, Zero};
use serde_json::{json, Value};

/// One failure set of E_R(n,m)²: the failed sensors, and det G and tr adj G of the
/// Gram matrix G of the sensors left (E_T² = tr adj G / det G).
pub struct ErSet {
    /// The failed sensors, increasing.
    pub failed: Vec<usize>,
    /// det G.
    pub det: AlphaPoly<Surd>,
    /// tr adj G.
    pub trace_adj: AlphaPoly<Surd>,
}

/// The C(n, m) failure sets of an array in lexicographic order with their det G and
/// tr adj G; `None` when the sensors left after some set never span (det G = 0
/// identically).
pub fn er_sets(arr: &SensorArray, m: usize) -> Option<Vec<ErSet>> {
    let n = arr.n();
    combinations(n, m)
        .map(|failed| {
            let (det, adj) = gram_parts(&arr.h, &survivors(n, &failed));
            (!det.is_zero()).then(|| ErSet {
                trace_adj: adj.trace(),
                failed,
                det,
            })
        })
        .collect()
}

/// The `er2` certificate of E_R(n,m)² = `f` for the array named `name`: every set of
/// [`er_sets`] (failed sensors by name, det, tr adj) and the closed form; the checker
/// re-sums Σ tr adj/det = C(n,m)·f.
pub fn er2(name: &str, arr: &SensorArray, m: usize, sets: &[ErSet], f: &RatFunc<Q>) -> Value {
    let n = arr.n();
    let sets: Vec<Value> = sets
        .iter()
        .map(|s| {
            let names: Vec<&str> = s.failed.iter().map(|&i| arr.sensors[i].as_str()).collect();
            json!({"failed": names, "det": s.det.fmt_u(), "trace_adj": s.trace_adj.fmt_u()})
        })
        .collect();
    json!({"kind": "er2", "id": cert::mid("er2", name, m), "rests_on": [cert::axes_id(name)],
        "system": name, "n": n, "m": m, "count": binomial(n, m), "sets": sets,
        "closed_form": f.to_string()})
}

/// The `minimum` chain of a non-constant E_R(n,m)² = `f` over 0 < u < 1, from its
/// minimiser `min` (whose derivative numerator it checks against f′).
pub struct MinimumChain {
    /// `derivative`: f′ = N/D.
    pub derivative: Value,
    /// f′ itself.
    pub f_prime: RatFunc<Q>,
    /// `sturm`: the roots of N in (0, 1) with their isolating intervals.
    pub sturm: Value,
    /// How many roots `sturm` isolates.
    pub roots: usize,
    /// One `value` per critical point whose u and value are of degree ≤ 2 (the
    /// checker's numbers), in order.
    pub values: Vec<Value>,
    /// `minimum`, when every critical point has its `value` and the minimum is attained.
    pub minimum: Option<Value>,
}

/// Builds the [`MinimumChain`] of `f` (an error when `min` was found from another f).
pub fn minimum_chain(name: &str, m: usize, f: &RatFunc<Q>, min: &Minimum) -> Result<MinimumChain> {
    let (derivative, f_prime) = cert::derivative(name, m, f);
    if f_prime.numer() != &min.derivative_numerator {
        return Err(Error::Inconsistency(format!(
            "{name}: the derivative numerator differs from the minimiser's"
        )));
    }
    let (zero, one) = (BigRational::zero(), BigRational::one());
    let (sturm, roots) = cert::sturm(name, m, f_prime.numer(), &zero, &one)?;
    let mut values = Vec::new();
    for (u, v) in &min.critical {
        if u.degree() <= 2 && v.degree() <= 2 {
            values.push(cert::value(
                name,
                m,
                values.len(),
                &u.to_string(),
                &v.to_string(),
            ));
        }
    }
    let minimum = match &min.min_value {
        Some(v) if values.len() == min.critical.len() => {
            let ids: Vec<String> = values
                .iter()
                .map(|c| c["id"].as_str().unwrap_or_default().to_string())
                .collect();
            let mins: Vec<String> = min.minimizers.iter().map(|u| u.to_string()).collect();
            Some(cert::minimum(name, m, &ids, &mins, &v.to_string()))
        }
        _ => None,
    };
    Ok(MinimumChain {
        derivative,
        f_prime,
        sturm,
        roots: roots.len(),
        values,
        minimum,
    })
}
