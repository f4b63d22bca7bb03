//! The analysis of an array whose sensors fail in parts (failure groups,
//! [`crate::array::parts`]): accuracy, reliability and detection/isolation over
//! the failures of whole parts.
//!
//! With K parts, a failure set is a set F of failed parts; the sensors lost are
//! the union of their sensors, and S(F) the sensors kept.
//!
//! * **Accuracy**: E_T(F)² = tr G_S(F)⁻¹ (weighted, as for sensors) and
//!   E_R(K,m)² = (1/C(K,m)) Σ_{|F|=m} E_T(F)², for m = 0 … the largest m at which
//!   some set of m failed parts still leaves three independent axes. Exact (a
//!   rational function of u) for an exact array. The f64 E_R and worst E_T carry
//!   the certified bounds of the sensor sweep, by the same routes
//!   ([`crate::numeric::sweep::sweep_sets`]: the bound of
//!   [`crate::numeric::certify::inv_bound`] on each set's kept rows, and exact
//!   rationals on a float array's decimals where it is too wide); singular sets by
//!   the one rank rule ([`crate::numeric::sweep::kept_spans`]). For an exact array
//!   the certified f64 E_R must hold the exact one (exit 1 otherwise).
//! * **Reliability**: part p survives to t with probability e^{−λ_p t}. With
//!   w(T) = 1 when the sensors of the surviving parts T span three axes,
//!   P(t) = Σ_T c_T e^{−λ_T t}, λ_T = Σ_{p∈T} λ_p, with the Möbius coefficients
//!   c_T = Σ_{U⊆T} (−1)^{|T∖U|} w(U), and MTTF = Σ_{T≠∅} c_T/λ_T. When every part
//!   has the rate λ, P = Σ_T w(T) R^{|T|}(1 − R)^{K−|T|} in R = e^{−λt}, and the
//!   MTTF is computed a second time from it; when every λ_p is an integer,
//!   P = Σ_T c_T R^{λ_T} in R = e^{−t/t0}.
//! * **Detection and isolation of one failed part** (a failed part adds an
//!   arbitrary bias vector b to its sensors' outputs; the parity vector moves by
//!   V_P b, V_P the columns of the parity matrix V for the part's sensors):
//!   - P is *detected* `yes` when every nonzero b moves the parity vector,
//!     i.e. rank V_P = |P|; `no` when V_P = 0 (no bias is seen); else
//!     `conditional` (the biases in ker V_P, a lower-dimensional set, are unseen).
//!   - P and Q are *confused* through the parity vectors both can produce,
//!     col V_P ∩ col V_Q, of dimension d = rank V_P + rank V_Q − rank [V_P V_Q]:
//!     `yes` (isolated) when d = 0, `no` when one column space holds the other
//!     (every seen bias of that part looks like a bias of the other), else
//!     `conditional`. A part that is not detected is not isolated either: the
//!     isolation of the array is the worst of its detection and of every pair.
//!
//!   Exact (over the tower) for an exact array that does not depend on α, else in
//!   f64 (V by SVD, ranks with the absolute tolerance
//!   [`crate::numeric::parity::COLUMN_RANK_TOL`]).

use super::accuracy::{as_rational_function, GramRing};
use super::accuracy_report::{constant_value, weighted_gram_parts, Weights};
use super::exact_sweep::ExactSweep;
use super::fdi::Ability;
use super::mission::Mission;
use super::reliability_poly::{from_working_sizes, mttf};
use super::work::refused;
use crate::algebra::budget::{alpha_poly_bits, surd_op_cost, WorkMeter};
use crate::algebra::{linear, sym3, Alpha, Field, Matrix, Poly, Ring, Surd, ToF64, Q};
use crate::array::failure_sets::combinations;
use crate::array::file::UserArray;
use crate::array::parts::{kept_sensors, Part};
use crate::error::{Error, Result};
use crate::numeric::certify::{Bounded, ExactRows, U};
use crate::numeric::parity::column_rank;
use crate::numeric::sweep::{kept_spans, sweep_sets, Sweep, SweepInput};
use crate::numeric::{parity_basis, DEFAULT_RANK_RTOL};

/// Most parts (reliability enumerates all 2^K sets of surviving parts).
pub const MAX_PARTS: usize = 16;

/// What a refusal of the exact route names.
const PARTS: &str = "the exact analysis over failed parts";

/// What a refusal of its sums names.
const SUMS: &str = "the E_R² sums over failed parts";

/// Highest degree of P in R = e^{−t/t0} written out (the sum of the part rates).
pub const MAX_T0_DEGREE: usize = 1000;

/// One m: the sets of m failed parts.
#[derive(Clone, Debug)]
pub struct PartRow {
    /// Failed parts.
    pub m: usize,
    /// C(K, m).
    pub sets: usize,
    /// E_R² exactly (a function of u for a parametric array), when no set is singular.
    pub er2: Option<String>,
    /// E_R in f64, when no set is singular (the value of [`PartRow::er`]).
    pub er_f64: Option<f64>,
    /// E_R with its certified absolute error bound ([`Sweep::er`]), when no set is
    /// singular.
    pub er: Option<Bounded>,
    /// The worst E_T² (f64) and its failed parts.
    pub worst: Option<(Vec<usize>, f64)>,
    /// The worst E_T with its certified absolute error bound ([`Sweep::worst_et`]).
    pub worst_et: Option<Bounded>,
    /// Its E_T² exactly (exact arrays that do not depend on α).
    pub worst_et2: Option<String>,
    /// The sets of failed parts after which three axes are not spanned (the first
    /// [`crate::numeric::sweep::SINGULAR_LISTED`]).
    pub singular: Vec<Vec<usize>>,
    /// The certified sweep over the sets of failed parts (its sets in sensors): the
    /// counts of sets recomputed exactly, left uncertified or ranked in f64 only.
    pub sweep: Sweep,
}

/// Reliability over part failures.
#[derive(Clone, Debug)]
pub struct PartReliability {
    /// P in R = e^{−λt} when every part has the rate λ (`lambda`).
    pub polynomial: Option<Poly<Q>>,
    /// That common λ.
    pub lambda: Option<Q>,
    /// P in R = e^{−t/t0} when every rate is an integer.
    pub polynomial_t0: Option<Poly<Q>>,
    /// The MTTF in units of t0.
    pub mttf: Q,
    /// P(t) = Σ_T c_T e^{−λ(T) t}, exactly.
    pub mission: Mission,
    /// Sets of surviving parts that span three axes, of 2^K.
    pub working: usize,
    /// How the rank was decided.
    pub method: String,
}

/// Detection and isolation of one failed part.
#[derive(Clone, Debug)]
pub struct PartFdi {
    /// Whether every part's failure is detected.
    pub detected: Ability,
    /// Whether every part's failure is isolated.
    pub isolated: Ability,
    /// rank V_P of each part, beside |P|.
    pub ranks: Vec<usize>,
    /// Parts not detected for every bias: (part, `no` or `conditional`).
    pub unseen: Vec<(usize, Ability)>,
    /// Pairs of parts that share parity vectors: (p, q, d = dim of the meet, ability).
    pub confused: Vec<(usize, usize, usize, Ability)>,
    /// How it was decided.
    pub method: String,
}

/// The part-failure report.
#[derive(Clone, Debug)]
pub struct PartReport {
    /// The parts.
    pub parts: Vec<Part>,
    /// One row per m = 0 … the last tolerable m.
    pub rows: Vec<PartRow>,
    /// Reliability.
    pub reliability: PartReliability,
    /// Detection and isolation of one failed part, or why not computed.
    pub fdi: std::result::Result<PartFdi, String>,
}

/// The part-failure analysis of `arr`, with its float figures at `unit` (the unit
/// axes at the α of the report, `alpha_deg`); `Ok(Err(why))` when there are more
/// than [`MAX_PARTS`] parts.
///
/// The exact route is charged to `meter` before its work (`docs/robustness.md`): the
/// 2^K sets of surviving parts by [`WorkMeter::check_sweep`] (a fixed array), each
/// exact E_T² added to its row's sum by [`WorkMeter::check_fraction_sum`], the ranks of
/// the parity columns by [`WorkMeter::check_fdi`]; past the budget, exit 2.
pub fn analyze_parts(
    arr: &UserArray,
    unit: &[[f64; 3]],
    alpha_deg: Option<f64>,
    meter: &mut WorkMeter,
) -> Result<std::result::Result<PartReport, String>> {
    let parts = arr.parts();
    let k = parts.len();
    if k > MAX_PARTS {
        return Ok(Err(format!(
            "not computed: {k} parts (groups and sensors outside any group), at most {MAX_PARTS}"
        )));
    }
    let n = arr.n();
    // The exact rows of a float array's decimals: the rank rule inside its error band
    // and the sets whose f64 bound is too wide are decided on them.
    let exact_rows = arr
        .decimals
        .as_ref()
        .and_then(|d| ExactRows::new(&d.axes, &d.sigma2));
    let float = FloatInput {
        unit,
        sigma: &arr.sigma_f64,
        exact: exact_rows.as_ref(),
    };
    // w(T) for every mask T of surviving parts: exact for an exact array, else the
    // one rank rule as the sweep decides it.
    let full = 1usize << k;
    let sweep = match &arr.exact {
        Some(e) => ExactSweep::new_metered(&e.array, None, meter)
            .map_err(|why| refused(meter, &arr.name, PARTS, &why))?,
        None => None,
    };
    if let Some(sw) = sweep {
        meter
            .check_sweep(full as u64, sw.basis().len(), sw.coordinate_bits())
            .map_err(|why| refused(meter, &arr.name, PARTS, &why))?;
    }
    let works: Vec<bool> = (0..full)
        .map(|mask| {
            let failed: Vec<usize> = (0..k).filter(|p| mask >> p & 1 == 0).collect();
            let keep = kept_sensors(&parts, n, &failed);
            match (&arr.exact, &arr.unit_axes) {
                (None, Some(u)) => kept_spans(u, &keep, float.exact).0,
                _ => arr.kept_spans(&keep),
            }
        })
        .collect();
    let mmax = (0..=k)
        .rev()
        .find(|&m| (0..full).any(|t| works[t] && (k - t.count_ones() as usize) == m))
        .unwrap_or(0);
    let mut rows = Vec::with_capacity(mmax + 1);
    for m in 0..=mmax {
        rows.push(row(arr, &parts, &float, alpha_deg, m, meter)?);
    }
    let reliability = reliability(arr, &parts, &works)?;
    let fdi = fdi(arr, &parts, unit, meter)?;
    Ok(Ok(PartReport {
        parts,
        rows,
        reliability,
        fdi,
    }))
}

/// The f64 figures' input: unit axes at the α of the report, σ, and a float array's
/// exact rows.
struct FloatInput<'a> {
    unit: &'a [[f64; 3]],
    sigma: &'a [f64],
    exact: Option<&'a ExactRows>,
}

fn row(
    arr: &UserArray,
    parts: &[Part],
    float: &FloatInput,
    alpha_deg: Option<f64>,
    m: usize,
    meter: &mut WorkMeter,
) -> Result<PartRow> {
    let n = arr.n();
    let mut sets = 0;
    let mut exact_sum: Alpha<Surd> = Alpha::zero();
    let exact_weights = arr.exact.as_ref().map(|e| {
        let unit_w = e.weights.iter().all(|x| x == &Surd::one());
        (!unit_w).then_some(Weights {
            gram: &e.weights,
            sigma_f64: &arr.sigma_f64,
        })
    });
    let mut exact_singular = false;
    // The failed sensors of each set of failed parts, for the certified sweep.
    let mut failed_sensors: Vec<Vec<usize>> = Vec::new();
    let mut sum_bits = 0u64;
    if let (Some(e), Some(wt)) = (&arr.exact, exact_weights) {
        // The full set's det stands for the size of every set's.
        let (det, _) = weighted_gram_parts(&e.array, &(0..n).collect::<Vec<_>>(), wt);
        let sets = crate::array::failure_sets::binomial_u64(parts.len(), m);
        meter
            .check_fraction_sum_ahead(SUMS, sets, alpha_poly_bits(&det))
            .map_err(|why| refused(meter, &arr.name, PARTS, &why))?;
    }
    for failed in combinations(parts.len(), m) {
        sets += 1;
        let keep = kept_sensors(parts, n, &failed);
        if let (Some(e), Some(wt)) = (&arr.exact, exact_weights) {
            let (det, adj) = weighted_gram_parts(&e.array, &keep, wt);
            if det.is_zero() {
                exact_singular = true;
            } else {
                sum_bits = sum_bits.saturating_add(alpha_poly_bits(&det));
                meter
                    .check_fraction_sum(SUMS, sum_bits)
                    .map_err(|why| refused(meter, &arr.name, PARTS, &why))?;
                exact_sum = exact_sum + &(adj.trace().to_frac() * &det.to_frac().inv()?);
            }
        }
        let mut lost = Vec::with_capacity(n - keep.len());
        let mut kept = keep.iter().peekable();
        for j in 0..n {
            if kept.peek() == Some(&&j) {
                kept.next();
            } else {
                lost.push(j);
            }
        }
        failed_sensors.push(lost);
    }
    // The f64 figures, each certified: the sweep's routes over these sets.
    let input = SweepInput {
        unit: float.unit,
        sigma: float.sigma,
        exact: float.exact,
    };
    let sw = sweep_sets(&input, m, failed_sensors.iter().map(Vec::as_slice));
    let part_of = |lost: &[usize]| -> Vec<usize> {
        let mut ps: Vec<usize> = parts
            .iter()
            .enumerate()
            .filter(|(_, p)| p.sensors.iter().any(|j| lost.binary_search(j).is_ok()))
            .map(|(i, _)| i)
            .collect();
        ps.dedup();
        ps
    };
    let singular: Vec<Vec<usize>> = sw.singular.iter().map(|s| part_of(s)).collect();
    let worst = sw
        .worst
        .as_ref()
        .map(|(s, t)| (part_of(s), sw.sigma_ref * sw.sigma_ref * t));
    let er = sw.er();
    let mut er2 = None;
    if arr.exact.is_some() && !exact_singular {
        let mean = exact_sum.div(&Alpha::from_int(sets as i64))?;
        let f = as_rational_function(&mean, &format!("E_R over {m} failed part(s)"))?;
        // The exact value in f64: within 2u for a constant; evaluated in f64 at α else.
        let x = match (constant_value(&f), alpha_deg) {
            (Some(q), _) => Some((q.to_f64(), 0.0)),
            (None, Some(d)) => Some((f.eval_f64(d.to_radians().sin().powi(2)), 1e-8)),
            (None, None) => None,
        };
        if let (Some((x, rel)), Some((y, e))) = (x, er) {
            // The certified f64 E_R must hold the exact one (as the sensor rows).
            let r = x.sqrt();
            if (r - y).abs() > e + 4.0 * U * r + rel * r.max(1.0) {
                return Err(Error::Inconsistency(format!(
                    "E_R over {m} failed part(s): exact {r} and the certified f64 {y} ± {e:e} differ"
                )));
            }
        }
        er2 = Some(f.fmt_var("u"));
    }
    let worst_et2 = match (&arr.exact, &worst, arr.parametric) {
        (Some(e), Some((failed, _)), false) => {
            let keep = kept_sensors(parts, n, failed);
            let (det, adj) = weighted_gram_parts(&e.array, &keep, exact_weights.flatten());
            let c = |x: &crate::algebra::AlphaPoly<Surd>| x.parts()[0].coeff(0);
            c(&adj.trace()).div(&c(&det)).ok().map(|v| v.to_string())
        }
        _ => None,
    };
    Ok(PartRow {
        m,
        sets,
        er2,
        er_f64: er.map(|x| x.0),
        er,
        worst,
        worst_et: sw.worst_et(),
        worst_et2,
        singular,
        sweep: sw,
    })
}

fn reliability(arr: &UserArray, parts: &[Part], works: &[bool]) -> Result<PartReliability> {
    let k = parts.len();
    let mut c: Vec<i64> = works.iter().map(|&w| w as i64).collect();
    for p in 0..k {
        for mask in 0..c.len() {
            if mask >> p & 1 == 1 {
                c[mask] -= c[mask ^ (1 << p)];
            }
        }
    }
    let rate_of = |mask: usize| -> Q {
        (0..k)
            .filter(|p| mask >> p & 1 == 1)
            .fold(Q::zero(), |a, p| a + &parts[p].rate)
    };
    // P(t) = Σ_T c_T e^{−λ(T) t} over the sets T of surviving parts, MTTF = Σ c_T/λ(T).
    let mission = Mission::from_terms(
        c.iter()
            .enumerate()
            .filter(|(_, &ct)| ct != 0)
            .map(|(mask, &ct)| (Q::from_int(ct), rate_of(mask))),
    );
    let total = mission.mttf()?;
    let equal = parts.iter().all(|p| p.rate == parts[0].rate);
    let (polynomial, lambda) = if equal {
        let lambda = parts[0].rate.clone();
        let sizes = (0..works.len())
            .filter(|&t| works[t])
            .map(|t| t.count_ones() as usize);
        let p = from_working_sizes(k, sizes);
        let second = mttf(&p)?.div(&lambda)?;
        if second != total {
            return Err(Error::Inconsistency(format!(
                "MTTF over part failures: {total} from the Möbius sum, {second} from P(R)"
            )));
        }
        (Some(p), Some(lambda))
    } else {
        (None, None)
    };
    // Degrees λ_T up to the sum of all rates; a polynomial of modest degree only.
    let integer = parts.iter().all(|p| p.rate.denom() == &1.into())
        && rate_of(c.len() - 1) <= Q::int(MAX_T0_DEGREE as i64);
    let polynomial_t0 = integer.then(|| {
        c.iter()
            .enumerate()
            .filter(|(_, &ct)| ct != 0)
            .fold(Poly::zero(), |acc, (mask, &ct)| {
                let d = u32::try_from(rate_of(mask).numer()).unwrap_or(0) as usize;
                acc + &Poly::monomial(Q::int(ct), d)
            })
    });
    Ok(PartReliability {
        polynomial,
        lambda,
        polynomial_t0,
        mttf: total,
        mission,
        working: works.iter().filter(|&&w| w).count(),
        method: if arr.exact.is_some() {
            format!(
                "exact rank of the sensors of every set of surviving parts{}",
                if arr.parametric {
                    " (at generic α)"
                } else {
                    ""
                }
            )
        } else {
            format!(
                "float rank of the sensors of every set of surviving parts (det G_S > {:e}·(tr G_S/3)³)",
                sym3::DET_RTOL
            )
        },
    })
}

/// Ranks of column sets of V, exact or f64.
enum ParityColumns {
    Exact(Vec<Vec<Surd>>),
    Float(Vec<Vec<f64>>),
}

impl ParityColumns {
    fn rank(&self, cols: &[usize]) -> std::result::Result<usize, String> {
        match self {
            ParityColumns::Exact(v) => {
                if v.is_empty() || cols.is_empty() {
                    return Ok(0);
                }
                let rows: Vec<Vec<Surd>> = v
                    .iter()
                    .map(|r| cols.iter().map(|&j| r[j].clone()).collect())
                    .collect();
                Ok(linear::rank(&Matrix::from_rows(rows)))
            }
            ParityColumns::Float(v) => column_rank(v, cols).map_err(|e| e.to_string()),
        }
    }
}

/// `Ok(Err(why))` when not computed; `Err` when the exact route is over the budget.
fn fdi(
    arr: &UserArray,
    parts: &[Part],
    unit: &[[f64; 3]],
    meter: &mut WorkMeter,
) -> Result<std::result::Result<PartFdi, String>> {
    Ok(fdi_charged(arr, parts, unit, meter)?.and_then(|(v, method)| fdi_of(parts, v, method)))
}

/// The parity columns of the FDI of parts, the exact ones charged to `meter`.
fn fdi_charged(
    arr: &UserArray,
    parts: &[Part],
    unit: &[[f64; 3]],
    meter: &mut WorkMeter,
) -> Result<std::result::Result<(ParityColumns, String), String>> {
    Ok(Ok(match (&arr.exact, arr.parametric) {
        (Some(e), false) => {
            let h: Matrix<Surd> = e.array.h.map(|x| x.parts()[0].coeff(0));
            let v = linear::nullspace(&h.transpose());
            let cost = v.iter().flatten().map(surd_op_cost).fold(1.0, f64::max);
            let widest = parts.iter().map(|p| p.sensors.len()).max().unwrap_or(1);
            meter
                .check_fdi(arr.n(), &[(widest, parts.len() as u64)], cost)
                .map_err(|why| refused(meter, &arr.name, PARTS, &why))?;
            (
                ParityColumns::Exact(v),
                "exact ranks of the parity columns".to_string(),
            )
        }
        _ => {
            if arr.n() > super::analyze::MAX_PARITY_SENSORS {
                return Ok(Err(format!(
                    "not computed: n > {}",
                    super::analyze::MAX_PARITY_SENSORS
                )));
            }
            let pb = match parity_basis(unit, DEFAULT_RANK_RTOL) {
                Ok(pb) => pb,
                Err(e) => return Ok(Err(e.to_string())),
            };
            (
                ParityColumns::Float(pb.v),
                format!(
                    "f64 ranks of the parity columns (V by SVD, singular values > {:e})",
                    crate::numeric::parity::COLUMN_RANK_TOL
                ),
            )
        }
    }))
}

fn fdi_of(
    parts: &[Part],
    v: ParityColumns,
    method: String,
) -> std::result::Result<PartFdi, String> {
    let mut detected = Ability::Yes;
    let mut ranks = Vec::with_capacity(parts.len());
    let mut unseen = Vec::new();
    for (i, p) in parts.iter().enumerate() {
        let r = v.rank(&p.sensors)?;
        ranks.push(r);
        let a = if r == p.sensors.len() {
            Ability::Yes
        } else if r == 0 {
            Ability::No
        } else {
            Ability::Conditional
        };
        if a != Ability::Yes {
            unseen.push((i, a));
        }
        detected = detected.worst(a);
    }
    let mut isolated = detected;
    let mut confused = Vec::new();
    for a in 0..parts.len() {
        for b in a + 1..parts.len() {
            let mut both = parts[a].sensors.clone();
            both.extend(&parts[b].sensors);
            let d = ranks[a] + ranks[b] - v.rank(&both)?;
            if d == 0 {
                continue;
            }
            let ab = if d == ranks[a] || d == ranks[b] {
                Ability::No
            } else {
                Ability::Conditional
            };
            isolated = isolated.worst(ab);
            confused.push((a, b, d, ab));
        }
    }
    Ok(PartFdi {
        detected,
        isolated,
        ranks,
        unseen,
        confused,
        method,
    })
}
