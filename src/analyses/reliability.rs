//! The reliability of an array (§4, Table 1, Figs 12–13), by two routes.
//!
//! **From the geometry.** The array works while the sensors left span three
//! dimensions, that is while det(H_Sᵀ H_S) ≠ 0 for the kept rows S. Over the
//! α-ring that determinant is an element of K[u][s, c]; not identically zero
//! means rank 3 at all but finitely many α. Each sensor works with
//! probability R, independently, so
//!
//! P(R) = Σ_{S working} R^|S| (1 − R)^(n − |S|).
//!
//! The α ∈ (0°, 90°) where a working S loses rank are roots u = sin²α ∈ (0, 1)
//! of the α-ring norm of its determinant, kept only where the determinant
//! itself vanishes at s, c > 0 ([`quadrant_zeros`], exact).
//!
//! **From the block models** of §4.2 ([`super::blocks`]): series, parallel
//! and k-out-of-n (eqs 25–27) over the paper's description of each system.
//! Where a design does not combine every sensor's output (O6-2: two separate
//! IMUs) the routes differ, and both are reported with the failure sets on
//! which they disagree.

use super::accuracy_report::{fixed_triple_spans, rows_without_alpha};
use super::blocks::{paper_model, Block};
use super::exact_sweep::ExactSweep;
use super::reliability_poly::{factor, from_working_sizes, mttf, Factored};
use super::work::refused;
use crate::algebra::alpha_zeros::quadrant_zeros;
use crate::algebra::budget::{family_rows_size, family_set_gram_size, WorkMeter};
use crate::algebra::{expr, AlgebraError, AlphaPoly, Poly, RealAlg, Result, Ring, Surd, Q};
use crate::array::failure_sets::{binomial_u64, combinations, survivors};
use crate::array::{system, SensorArray};
use crate::error::Error;
use crate::paper::formulas::{ReliabilityEntry, TABLE1};

/// One set of kept sensors (at least three) and its rank.
#[derive(Clone, Debug)]
pub struct SetRank {
    /// The kept sensors (indices).
    pub kept: Vec<usize>,
    /// The failed sensors (indices).
    pub failed: Vec<usize>,
    /// det(H_Sᵀ H_S) over the α-ring.
    pub gram_det: AlphaPoly<Surd>,
    /// Rank 3 at generic α (the determinant is not identically zero).
    pub spans: bool,
    /// The u = sin²α ∈ (0, 1) at which a spanning set loses rank.
    pub singular_u: Vec<RealAlg>,
}

/// An angle at which the rank pattern differs from the generic one.
#[derive(Clone, Debug)]
pub struct RankException {
    /// u = sin²α, exact.
    pub u: RealAlg,
    /// α in degrees.
    pub alpha_deg: f64,
    /// The kept sets that span at generic α but not at this one.
    pub singular: Vec<Vec<usize>>,
    /// P(R) at this α.
    pub polynomial: Poly<Q>,
}

/// The geometric route.
#[derive(Clone, Debug)]
pub struct Geometric {
    /// Every set of at least three kept sensors, by number of failures, then
    /// lexicographically (smaller sets never span).
    pub sets: Vec<SetRank>,
    /// P(R) at generic α.
    pub polynomial: Poly<Q>,
    /// The α ∈ (0°, 90°) where the rank pattern differs, increasing.
    pub exceptions: Vec<RankException>,
    /// Sets whose exceptional α could not be decided, and why.
    pub unsupported: Vec<String>,
    /// Why the angles where a set loses rank were not sought (past the work budget,
    /// [`WorkMeter::check_angles`]): from the set whose charge passed it on, no set's;
    /// then [`Self::exceptions`] is incomplete and P(R) holds at generic α only.
    pub angles_skipped: Option<AnglesSkipped>,
}

/// The angles where sets of kept sensors lose rank, not sought past the work budget.
#[derive(Clone, Debug)]
pub struct AnglesSkipped {
    /// The meter's refusal at the first set not sought.
    pub why: String,
    /// How many spanning sets' angles were not sought.
    pub sets: usize,
}

impl AnglesSkipped {
    /// One line: how many sets, and why.
    pub fn text(&self) -> String {
        format!(
            "the angles where {} set(s) of kept sensors lose rank were not sought, so the \
             rank exceptions are not known: {}",
            self.sets, self.why
        )
    }
}

impl Geometric {
    /// Whether the sensors left after `failed` (sorted) span at generic α.
    pub fn works(&self, failed: &[usize]) -> bool {
        self.sets.iter().any(|s| s.failed == failed && s.spans)
    }
}

pub use super::minimize::alpha_deg;

/// The u ∈ (0, 1) where the nonzero `det` vanishes at s, c > 0
/// ([`quadrant_zeros`], exact); `Err` with a reason when that cannot be decided.
fn singular_angles(det: &AlphaPoly<Surd>) -> std::result::Result<Vec<RealAlg>, String> {
    quadrant_zeros(det).map_err(|e| e.to_string())
}

/// The geometric route for any exact array (a paper's system: its work is fixed, so
/// unmetered; a user's array: [`geometric_metered`]).
pub fn geometric(arr: &SensorArray) -> Result<Geometric> {
    geometric_metered(arr, &mut WorkMeter::unlimited()).map_err(|e| match e {
        Error::Algebra(a) => a,
        other => AlgebraError::Domain {
            message: other.to_string(),
        },
    })
}

/// What a refusal of the geometric route names.
const ANALYSIS: &str = "the exact reliability (rank of every set of kept sensors)";

/// One charge of the geometric route to `meter`; refused, the meter is as it was
/// before it (the work done stays charged, the step refused does not) and the error
/// names the array and the analysis.
fn charge(
    meter: &mut WorkMeter,
    array: &str,
    f: impl FnOnce(&mut WorkMeter) -> std::result::Result<(), String>,
) -> crate::error::Result<()> {
    let before = meter.clone();
    f(meter).map_err(|why| {
        let e = refused(meter, array, ANALYSIS, &why);
        *meter = before;
        e
    })
}

/// The geometric route, charged to `meter` before its work: a fixed array's sweep
/// over Σ_{m ≤ n−3} C(n, m) sets ([`WorkMeter::check_sweep`]); otherwise (a family)
/// each set's det G_S before it is formed ([`WorkMeter::check_gram_det`]) and the angles
/// of each spanning set ([`WorkMeter::check_angles`]) but one holding three independent
/// α-free rows, which spans at every angle ([`fixed_triple_spans`]); past the budget,
/// exit 2, but for the angles: past it they are not sought from that set on
/// ([`Geometric::angles_skipped`], the charge given back), P(R) at generic α still exact.
pub fn geometric_metered(
    arr: &SensorArray,
    meter: &mut WorkMeter,
) -> crate::error::Result<Geometric> {
    let n = arr.n();
    let mut sets = Vec::new();
    let mut unsupported = Vec::new();
    let mut angles_skipped: Option<AnglesSkipped> = None;
    // A fixed array: det G_S in the tower by the exact sweep's stack of downdates.
    let mut fixed = None;
    charge(meter, &arr.name, |m| {
        fixed = ExactSweep::new_metered(arr, None, m)?;
        Ok(())
    })?;
    if let Some(sw) = &fixed {
        let count = (0..=n.saturating_sub(3))
            .map(|m| binomial_u64(n, m))
            .fold(0u64, u64::saturating_add);
        charge(meter, &arr.name, |m| {
            m.check_sweep(count, sw.basis().len(), sw.coordinate_bits())
        })?;
    }
    // The sizes a family's (or an unswept array's) det G_S is charged from, before it
    // is formed (`WorkMeter::check_gram_det`, at the rows over one denominator:
    // `family_set_gram_size`).
    let entries = family_rows_size(&arr.h);
    // The rows free of α: a kept set holding three independent ones spans at every angle.
    let fixed_rows = rows_without_alpha(arr);
    for m in 0..=n.saturating_sub(3) {
        let mut dets = Vec::new();
        match &fixed {
            Some(sw) => {
                let Ok(()) = sw.for_each(m, &mut |failed, g| {
                    let d = sw.det(g);
                    let det = if sw.basis().is_zero(&d) {
                        Surd::zero()
                    } else {
                        sw.det_surd(&d)
                    };
                    dets.push((failed.to_vec(), AlphaPoly::scalar(Poly::constant(det))));
                    Ok::<(), std::convert::Infallible>(())
                });
            }
            None => {
                for failed in combinations(n, m) {
                    let kept = survivors(n, &failed);
                    let size = family_set_gram_size(&arr.h, &kept, entries);
                    charge(meter, &arr.name, |w| w.check_rows_gram_at(n - m, size))?;
                    let det = arr.h.select_rows(&kept).gram().det();
                    dets.push((failed, det));
                }
            }
        }
        for (failed, gram_det) in dets {
            let kept = survivors(n, &failed);
            let spans = !gram_det.is_zero();
            let seek = spans && arr.is_parametric() && !fixed_triple_spans(&fixed_rows, &failed);
            let singular_u = match (&mut angles_skipped, seek) {
                (_, false) => vec![],
                (Some(skip), true) => {
                    skip.sets += 1;
                    vec![]
                }
                (None, true) => {
                    // A refused charge is given back: the other analyses keep the budget.
                    let before = meter.clone();
                    match meter.check_angles(&gram_det) {
                        Ok(()) => singular_angles(&gram_det).unwrap_or_else(|why| {
                            unsupported.push(format!("kept {}: {why}", names(arr, &kept)));
                            vec![]
                        }),
                        Err(why) => {
                            *meter = before;
                            angles_skipped = Some(AnglesSkipped { why, sets: 1 });
                            vec![]
                        }
                    }
                }
            };
            sets.push(SetRank {
                kept,
                failed,
                gram_det,
                spans,
                singular_u,
            });
        }
    }
    let polynomial = from_working_sizes(n, sets.iter().filter(|s| s.spans).map(|s| s.kept.len()));
    let mut us: Vec<RealAlg> = Vec::new();
    for u in sets.iter().flat_map(|s| s.singular_u.iter()) {
        if !us.iter().any(|v| v == u) {
            us.push(u.clone());
        }
    }
    us.sort_by(|a, b| a.cmp(b));
    let exceptions = us
        .into_iter()
        .map(|u| {
            let lost = |s: &SetRank| s.singular_u.iter().any(|v| v == &u);
            let singular = sets
                .iter()
                .filter(|s| lost(s))
                .map(|s| s.kept.clone())
                .collect();
            let polynomial = from_working_sizes(
                n,
                sets.iter()
                    .filter(|s| s.spans && !lost(s))
                    .map(|s| s.kept.len()),
            );
            RankException {
                alpha_deg: super::minimize::alpha_deg_bounded(&u).0,
                u,
                singular,
                polynomial,
            }
        })
        .collect();
    Ok(Geometric {
        sets,
        polynomial,
        exceptions,
        unsupported,
        angles_skipped,
    })
}

/// The sensor names of `idx`, concatenated (`abd`), or `none`.
pub fn names(arr: &SensorArray, idx: &[usize]) -> String {
    if idx.is_empty() {
        return "none".into();
    }
    idx.iter().map(|&i| arr.sensors[i].as_str()).collect()
}

/// The block-model route.
#[derive(Clone, Debug)]
pub struct BlockRoute {
    /// The model (Fig. 12, §4.3).
    pub model: Block,
    /// Its reliability by eqs (25)–(27).
    pub polynomial: Poly<Q>,
}

/// A failure set on which the two routes disagree.
#[derive(Clone, Debug)]
pub struct RouteDifference {
    /// The failed sensors (indices).
    pub failed: Vec<usize>,
    /// Whether the geometry still spans (generic α).
    pub geometry_works: bool,
    /// Whether the block model still works.
    pub model_works: bool,
}

/// Table 1's formula for a system.
#[derive(Clone, Debug)]
pub struct PaperEntry {
    /// P1 … P7.
    pub name: &'static str,
    /// As printed.
    pub printed: &'static str,
    /// Parsed.
    pub polynomial: Poly<Q>,
}

/// Table 1's entry for a system, if it has one.
pub fn table1_entry(system: &str) -> Option<&'static ReliabilityEntry> {
    TABLE1.iter().find(|e| e.systems.contains(&system))
}

/// A Table 1 formula by name (`P1` … `P7`), parsed.
pub fn table1_poly(name: &str) -> Result<Poly<Q>> {
    let e = TABLE1
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| AlgebraError::Domain {
            message: format!("Table 1 has no {name}"),
        })?;
    expr::eval_poly_q(&expr::parse(e.polynomial)?, "R")
}

/// Which route gives a report's `polynomial`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Derivation {
    /// The geometry (no block model, or the model agrees with it).
    Geometry,
    /// The paper's block model, which does not combine every sensor's output.
    BlockModel,
}

/// Everything about one system's reliability.
#[derive(Clone, Debug)]
pub struct ReliabilityReport {
    /// The system (or array) name.
    pub system: String,
    /// Sensor names.
    pub sensors: Vec<String>,
    /// Whether the axes depend on α.
    pub parametric: bool,
    /// The geometric route.
    pub geometric: Geometric,
    /// The block route, for the paper's systems.
    pub block: Option<BlockRoute>,
    /// Table 1's formula, for the systems it covers.
    pub paper: Option<PaperEntry>,
    /// Whether the two routes give the same polynomial (true without a model).
    pub routes_agree: bool,
    /// Failure sets on which they disagree.
    pub differences: Vec<RouteDifference>,
    /// The system's reliability as designed: the block model's when there is
    /// one (it equals the geometric one unless outputs are not combined).
    pub polynomial: Poly<Q>,
    /// Which route gives `polynomial`.
    pub derivation: Derivation,
    /// `polynomial` factored.
    pub factored: Factored,
    /// MTTF/t0 of `polynomial`.
    pub mttf: Q,
    /// The geometric polynomial factored.
    pub geometric_factored: Factored,
    /// MTTF/t0 of the geometric polynomial.
    pub geometric_mttf: Q,
}

impl ReliabilityReport {
    /// Sensor names of indices, concatenated.
    pub fn names(&self, idx: &[usize]) -> String {
        if idx.is_empty() {
            return "none".into();
        }
        idx.iter().map(|&i| self.sensors[i].as_str()).collect()
    }
}

fn differences(arr: &SensorArray, geo: &Geometric, model: &Block) -> Vec<RouteDifference> {
    let n = arr.n();
    let mut out = Vec::new();
    for m in 0..=n {
        for failed in combinations(n, m) {
            let names: Vec<&str> = failed.iter().map(|&i| arr.sensors[i].as_str()).collect();
            let (g, b) = (geo.works(&failed), model.works(&names));
            if g != b {
                out.push(RouteDifference {
                    failed,
                    geometry_works: g,
                    model_works: b,
                });
            }
        }
    }
    out
}

fn build(
    arr: &SensorArray,
    model: Option<Block>,
    paper: Option<PaperEntry>,
) -> Result<ReliabilityReport> {
    let geo = geometric(arr)?;
    build_from(arr, geo, model, paper)
}

fn build_from(
    arr: &SensorArray,
    geo: Geometric,
    model: Option<Block>,
    paper: Option<PaperEntry>,
) -> Result<ReliabilityReport> {
    let block = match model {
        Some(model) => Some(BlockRoute {
            polynomial: model.reliability()?,
            model,
        }),
        None => None,
    };
    let routes_agree = block
        .as_ref()
        .is_none_or(|b| b.polynomial == geo.polynomial);
    let differences = block
        .as_ref()
        .map(|b| differences(arr, &geo, &b.model))
        .unwrap_or_default();
    let (polynomial, derivation) = match &block {
        Some(b) if !routes_agree => (b.polynomial.clone(), Derivation::BlockModel),
        _ => (geo.polynomial.clone(), Derivation::Geometry),
    };
    Ok(ReliabilityReport {
        system: arr.name.clone(),
        sensors: arr.sensors.clone(),
        parametric: arr.is_parametric(),
        factored: factor(&polynomial)?,
        mttf: mttf(&polynomial)?,
        geometric_factored: factor(&geo.polynomial)?,
        geometric_mttf: mttf(&geo.polynomial)?,
        polynomial,
        derivation,
        geometric: geo,
        block,
        paper,
        routes_agree,
        differences,
    })
}

/// The report of one of the paper's ten systems: both routes and Table 1.
pub fn report(system_name: &str) -> Result<ReliabilityReport> {
    let arr = system(system_name)?;
    let paper = match table1_entry(system_name) {
        Some(e) => Some(PaperEntry {
            name: e.name,
            printed: e.polynomial,
            polynomial: table1_poly(e.name)?,
        }),
        None => None,
    };
    build(&arr, paper_model(system_name), paper)
}

/// The report of any exact array, by the geometric route only, charged to `meter`
/// ([`geometric_metered`]).
pub fn report_for_array(
    arr: &SensorArray,
    meter: &mut WorkMeter,
) -> crate::error::Result<ReliabilityReport> {
    let geo = geometric_metered(arr, meter)?;
    Ok(build_from(arr, geo, None, None)?)
}
