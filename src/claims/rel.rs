//! Checkers of §4 (reliability), of the failure tolerance of §3 and of
//! eq (37): each computes its verdict from [`crate::analyses::reliability`]
//! and [`crate::analyses::blocks`] when it runs.

use super::context::Ctx;
use super::verdict::{fail_check, CheckError, CheckResult, ClaimResult, Method, Verdict};
use crate::algebra::{Poly, Result, ToF64, Q};
use crate::analyses::blocks::{eq27, Block};
use crate::analyses::reliability::{table1_poly, ReliabilityReport};
use crate::analyses::reliability_poly::factored_text;
use crate::analyses::reliability_poly::{compare, from_working_sizes, Comparison};
use crate::array::failure_sets::{binomial, combinations};
use crate::paper::formulas::{EQ37_COUNTS, TABLE1, TABLE1_COMPARISONS};
use crate::paper::systems::{self as paper, FailureTolerance};
use serde_json::{json, Value};

/// A checker: decides one claim when called; the reliability reports of the systems
/// come from the run's cache ([`Ctx::reliability`]: several claims read the same one).
pub type Checker = fn(&Ctx) -> CheckResult;

/// Every checker of this module, by ledger id.
pub fn checkers() -> Vec<(&'static str, Checker)> {
    vec![
        ("rel.eq27", eq27_claim),
        ("rel.table1.P1", p1),
        ("rel.table1.P2", p2),
        ("rel.table1.P3", p3),
        ("rel.table1.P4", p4),
        ("rel.table1.P5", p5),
        ("rel.table1.P6", p6),
        ("rel.table1.P7", p7),
        ("rel.table1.cmp", table1_cmp),
        ("rel.abstract", abstract_claim),
        ("rel.fig13", fig13),
        ("geom.tolerance.4S-1", tol_4s1),
        ("geom.tolerance.4S-2", tol_4s2),
        ("geom.tolerance.4S-3", tol_4s3),
        ("geom.tolerance.5S", tol_5s),
        ("geom.tolerance.6S", tol_6s),
        ("geom.tolerance.orth", tol_orth),
        ("tm.eq37", eq37),
    ]
}

fn done(id: &str, v: Verdict, summary: String, evidence: Value) -> CheckResult {
    Ok(ClaimResult::new(id, v, Method::Exact, summary, evidence))
}

fn poly_json(p: &Poly<Q>) -> Value {
    json!({ "expanded": p.fmt_var("R"), "factored": factored_text(p) })
}

fn cmp_json(c: &Comparison) -> Value {
    json!({
        "difference": poly_json(&c.difference),
        "ge_on_0_1": c.ge(),
        "gt_on_open_0_1": c.gt_inside(),
        "equal_at": c.equal_at(),
        "negative_at": c.pattern.negative_at().map(|x| Q(x.clone()).to_string()),
    })
}

// ---- eq (27) ----

fn eq27_claim(_: &Ctx) -> CheckResult {
    let id = "rel.eq27";
    let mut checked = 0;
    let mut bad = Vec::new();
    for n in 1..=8usize {
        for m in 0..n {
            // The definition: every set of at most m failures, R^|kept| (1−R)^|failed|.
            let sizes = (0..=m).flat_map(|k| combinations(n, k).map(move |_| n - k));
            let truth = from_working_sizes(n, sizes);
            let names: Vec<String> = (0..n).map(|i| format!("s{i}")).collect();
            let kofn = Block::k_of_n(n - m, names.iter().map(|s| Block::sensor(s)).collect())
                .reliability()
                .map_err(fail_check(id))?;
            let printed = eq27(n, m);
            checked += 1;
            if printed != truth || kofn != truth {
                bad.push(json!({"n": n, "m": m, "eq27": poly_json(&printed),
                    "at_most_m_failures": poly_json(&truth)}));
            }
        }
    }
    let paper: Vec<Value> = [(4, 1), (5, 2), (6, 3)]
        .iter()
        .map(|&(n, m)| json!({"n": n, "m": m, "eq27": poly_json(&eq27(n, m))}))
        .collect();
    let v = Verdict::from_bool(bad.is_empty());
    done(
        id,
        v,
        format!(
            "eq (27) equals the sum over every set of at most m failures of R^(n-|F|)(1-R)^|F| \
             and the k-out-of-n block model, for all {checked} cases 1 <= n <= 8, 0 <= m < n"
        ),
        json!({"checked": "1 <= n <= 8, 0 <= m < n", "cases": checked, "mismatches": bad,
               "paper_cases": paper}),
    )
}

// ---- Table 1 ----

fn table1_claim(ctx: &Ctx, id: &str, name: &str) -> CheckResult {
    let entry = TABLE1
        .iter()
        .find(|e| e.name == name)
        .ok_or_else(|| fail_check(id)(format!("Table 1 has no {name}")))?;
    let printed = table1_poly(name).map_err(fail_check(id))?;
    let mut per_system = Vec::new();
    let (mut wrong, mut excluded, mut model_only) = (Vec::new(), Vec::new(), Vec::new());
    for sys in entry.systems {
        let r = ctx.reliability(id, sys)?;
        let design = r.polynomial == printed;
        let geo = r.geometric.polynomial == printed;
        if !design {
            wrong.push(sys.to_string());
        } else if !geo {
            model_only.push(sys.to_string());
        }
        let exc: Vec<Value> = r
            .geometric
            .exceptions
            .iter()
            .filter(|e| e.polynomial != printed)
            .map(|e| {
                let there = crate::analyses::reliability_poly::mttf(&e.polynomial)?;
                Ok(json!({"u": e.u.to_string(), "alpha_deg": e.alpha_deg,
                  "singular_sets": e.singular.iter().map(|k| r.names(k)).collect::<Vec<_>>(),
                  "reliability_there": poly_json(&e.polynomial),
                  "mttf_there": there.to_string(), "mttf_there_f64": there.to_f64(),
                  "mttf_generic": r.geometric_mttf.to_string(),
                  "mttf_change_percent": 100.0 * (there.to_f64() / r.geometric_mttf.to_f64() - 1.0)}))
            })
            .collect::<Result<Vec<Value>>>()
            .map_err(fail_check(id))?;
        if !exc.is_empty() {
            // the size of the finding: the MTTF at the exceptional angle against generic α
            let sizes: Vec<String> = exc
                .iter()
                .map(|e| {
                    format!(
                        "there the MTTF is {} t0 against {} t0 ({:+.1} %)",
                        e["mttf_there"].as_str().unwrap_or(""),
                        e["mttf_generic"].as_str().unwrap_or(""),
                        e["mttf_change_percent"].as_f64().unwrap_or(f64::NAN)
                    )
                })
                .collect();
            excluded.push(format!("{sys} at {}; {}", alpha_list(&r), sizes.join("; ")));
        }
        per_system.push(json!({
            "system": sys,
            "geometric": poly_json(&r.geometric.polynomial),
            "block_model": r.block.as_ref().map(|b| b.model.to_string()),
            "block_polynomial": r.block.as_ref().map(|b| poly_json(&b.polynomial)),
            "equals_geometric": geo,
            "equals_block_model": r.block.as_ref().map(|b| b.polynomial == printed),
            "rank_exceptions": exc,
            "tolerated_by_geometry_not_by_model": r.differences.iter()
                .filter(|d| d.geometry_works && !d.model_works)
                .map(|d| r.names(&d.failed)).collect::<Vec<_>>(),
            "geometric_minus_printed": cmp_json(&compare(&r.geometric.polynomial, &printed)
                .map_err(fail_check(id))?),
        }));
    }
    let evidence = json!({"printed": entry.polynomial, "parsed": poly_json(&printed),
                          "systems": per_system});
    let systems = entry.systems.join(", ");
    if !wrong.is_empty() {
        return done(
            id,
            Verdict::Fails,
            format!(
                "{name} = {} is not the reliability of {}",
                entry.polynomial,
                wrong.join(", ")
            ),
            evidence,
        );
    }
    if !excluded.is_empty() {
        return done(
            id,
            Verdict::Conditional,
            format!(
                "{name} is the reliability of {systems} by geometry and by eq (27), except at \
                 the angles where a tolerated failure set loses rank: {}",
                excluded.join("; ")
            ),
            evidence,
        );
    }
    let summary = if model_only.is_empty() {
        format!(
            "{name} = {} is the reliability of {systems}: the geometry (exact rank of every \
                 failure set) and the block model both give it",
            entry.polynomial
        )
    } else {
        format!(
            "{name} is exactly the reliability of {} as the paper models it, two IMUs used \
             separately (series(a,b,c) || series(d,e,f), §3.4.2); combining all six outputs \
             the geometry would give the larger R^3*(2 - R)^3 (e.g. losing a and e still spans)",
            model_only.join(", ")
        )
    };
    done(id, Verdict::Holds, summary, evidence)
}

fn alpha_list(r: &ReliabilityReport) -> String {
    r.geometric
        .exceptions
        .iter()
        .map(|e| format!("sin²α = {} (α = {:.4}°)", e.u, e.alpha_deg))
        .collect::<Vec<_>>()
        .join(", ")
}

fn p1(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P1", "P1")
}
fn p2(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P2", "P2")
}
fn p3(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P3", "P3")
}
fn p4(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P4", "P4")
}
fn p5(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P5", "P5")
}
fn p6(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P6", "P6")
}
fn p7(ctx: &Ctx) -> CheckResult {
    table1_claim(ctx, "rel.table1.P7", "P7")
}

fn table1_cmp(_: &Ctx) -> CheckResult {
    let id = "rel.table1.cmp";
    let mut ev = Vec::new();
    let mut all = true;
    for c in TABLE1_COMPARISONS {
        let (g, l) = (
            table1_poly(c.greater).map_err(fail_check(id))?,
            table1_poly(c.lesser).map_err(fail_check(id))?,
        );
        let cmp = compare(&g, &l).map_err(fail_check(id))?;
        all &= cmp.ge();
        ev.push(
            json!({"claim": format!("{} >= {}", c.greater, c.lesser), "holds": cmp.ge(),
                       "comparison": cmp_json(&cmp)}),
        );
    }
    done(
        id,
        Verdict::from_bool(all),
        if all {
            "each difference P2-P1, P4-P3, P7-P5, P7-P6 is >= 0 on [0,1] (exact roots and signs), \
             zero only at R = 0 and R = 1"
                .into()
        } else {
            "some difference of Table 1 is negative somewhere in [0,1]".into()
        },
        json!({"comparisons": ev}),
    )
}

// ---- abstract and Fig. 13 ----

/// Each system's polynomial as designed and at each of its rank exceptions.
fn variants(r: &ReliabilityReport) -> Vec<(String, Poly<Q>)> {
    let mut v = vec![("generic α".to_string(), r.polynomial.clone())];
    for e in &r.geometric.exceptions {
        v.push((format!("sin²α = {}", e.u), e.polynomial.clone()));
    }
    v
}

/// Compares every variant of `hi` with every variant of `lo`; `strict`
/// asks for > on (0, 1), else ≥ on [0, 1]. (generic ok, all ok, evidence)
fn dominates(
    ctx: &Ctx,
    id: &str,
    hi: &str,
    lo: &str,
    strict: bool,
) -> std::result::Result<(bool, bool, Value), CheckError> {
    let (rh, rl) = (ctx.reliability(id, hi)?, ctx.reliability(id, lo)?);
    let (mut generic, mut all, mut ev) = (true, true, Vec::new());
    for (i, (wh, ph)) in variants(&rh).iter().enumerate() {
        for (j, (wl, pl)) in variants(&rl).iter().enumerate() {
            let c = compare(ph, pl).map_err(fail_check(id))?;
            let ok = if strict { c.gt_inside() } else { c.ge() };
            all &= ok;
            if i == 0 && j == 0 {
                generic = ok;
            }
            ev.push(
                json!({"greater": format!("{hi} ({wh})"), "lesser": format!("{lo} ({wl})"),
                           "holds": ok, "comparison": cmp_json(&c)}),
            );
        }
    }
    Ok((generic, all, json!(ev)))
}

fn chain(
    ctx: &Ctx,
    id: &str,
    pairs: &[(&str, &str)],
    strict: bool,
) -> std::result::Result<(bool, bool, Value), CheckError> {
    let (mut generic, mut all, mut ev) = (true, true, Vec::new());
    for (hi, lo) in pairs {
        let (g, a, e) = dominates(ctx, id, hi, lo, strict)?;
        generic &= g;
        all &= a;
        ev.push(e);
    }
    Ok((generic, all, json!(ev)))
}

fn verdict_of(generic: bool, all: bool) -> Verdict {
    match (generic, all) {
        (true, true) => Verdict::Holds,
        (true, false) => Verdict::Conditional,
        _ => Verdict::Fails,
    }
}

fn abstract_claim(ctx: &Ctx) -> CheckResult {
    let id = "rel.abstract";
    let pairs = [
        ("4S-1", "O4"),
        ("4S-2", "O4"),
        ("4S-3", "O4"),
        ("5S", "O5"),
        ("6S", "O6-1"),
        ("6S", "O6-2"),
    ];
    let (g, a, ev) = chain(ctx, id, &pairs, true)?;
    done(
        id,
        verdict_of(g, a),
        match (g, a) {
            (true, true) => "every skewed array's P exceeds that of each orthogonal array with as many \
                             sensors on all of 0 < R < 1 (also at every angle where a skewed array loses a failure set)"
                .into(),
            (true, false) => "true at generic α, not at some angle where a skewed array loses rank".into(),
            _ => "some orthogonal array is at least as reliable somewhere in 0 < R < 1".into(),
        },
        json!({"meaning": "P_skewed > P_orthogonal for every R in (0,1); equal at R = 0 and 1",
               "comparisons": ev}),
    )
}

fn fig13(ctx: &Ctx) -> CheckResult {
    let id = "rel.fig13";
    let pairs = [
        ("6S", "5S"),
        ("5S", "4S-1"),
        ("5S", "4S-2"),
        ("5S", "4S-3"),
        ("4S-1", "3S"),
        ("4S-2", "3S"),
        ("4S-3", "3S"),
    ];
    let (g, a, ev) = chain(ctx, id, &pairs, false)?;
    done(
        id,
        verdict_of(g, a),
        match (g, a) {
            (true, true) => {
                "t > 0 is 0 < R < 1 (R = e^(-t/t0) decreases); there 6S >= 5S >= 4S >= 3S \
                             exactly, also at every angle where an array loses a failure set"
                    .into()
            }
            (true, false) => "ordered at generic α but not at some exceptional angle".into(),
            _ => "the ordering fails somewhere in 0 < R < 1".into(),
        },
        json!({"t_to_R": "R = e^(-t/t0): t in (0, inf) <-> R in (0, 1); R = 1 is t = 0, R = 0 is t = inf",
               "comparisons": ev}),
    )
}

// ---- tolerance of §3 ----

fn tolerance(ctx: &Ctx, id: &str, sys: &str) -> CheckResult {
    let info = paper::system(sys).ok_or_else(|| fail_check(id)(format!("no system {sys}")))?;
    let FailureTolerance::AnyUpTo(m) = info.tolerance else {
        return Err(fail_check(id)(format!("{sys} is not a skewed system")));
    };
    let r = ctx.reliability(id, sys)?;
    let sets: Vec<_> = r
        .geometric
        .sets
        .iter()
        .filter(|s| s.failed.len() <= m)
        .collect();
    let not_spanning: Vec<String> = sets
        .iter()
        .filter(|s| !s.spans)
        .map(|s| r.names(&s.failed))
        .collect();
    let mut singular = Vec::new();
    for s in &sets {
        for u in &s.singular_u {
            singular.push(
                json!({"failed": r.names(&s.failed), "kept": r.names(&s.kept),
                "u": u.to_string(), "u_f64": u.to_f64(),
                "alpha_deg": crate::analyses::reliability::alpha_deg(u),
                "gram_det": s.gram_det.fmt_u()}),
            );
        }
    }
    let per_set: Vec<Value> = sets
        .iter()
        .map(|s| {
            json!({"failed": r.names(&s.failed),
        "gram_det": s.gram_det.fmt_u(), "spans": s.spans})
        })
        .collect();
    let evidence = json!({"m": m, "failure_sets_checked": sets.len(),
        "not_spanning": not_spanning, "singular_at": singular,
        "unsupported": r.geometric.unsupported, "sets": per_set,
        "rule": "rank 3 iff det(H_S^T H_S) != 0; exceptional α are the roots in u = sin²α in (0,1) \
                 of its α-ring norm where the determinant itself vanishes (s, c > 0)"});
    if !not_spanning.is_empty() {
        return done(
            id,
            Verdict::Fails,
            format!(
                "{sys} loses rank for every α after losing {}",
                not_spanning.join(", ")
            ),
            evidence,
        );
    }
    if !r.geometric.unsupported.is_empty() {
        return Err(fail_check(id)(format!(
            "undecided: {}",
            r.geometric.unsupported.join("; ")
        )));
    }
    if let Some(skip) = &r.geometric.angles_skipped {
        return Err(fail_check(id)(format!("undecided: {}", skip.text())));
    }
    if !singular.is_empty() {
        let mut lost = Vec::new();
        for e in &r.geometric.exceptions {
            let f: Vec<String> = sets
                .iter()
                .filter(|s| s.singular_u.iter().any(|u| u == &e.u))
                .map(|s| r.names(&s.failed))
                .collect();
            lost.push(format!(
                "at sin²α = {} (α = {:.4}°) losing any of {} leaves a plane",
                e.u,
                e.alpha_deg,
                f.join(", ")
            ));
        }
        return done(
            id,
            Verdict::Conditional,
            format!(
                "{sys} survives any {m} failures for every α in (0°, 90°) except: {}",
                lost.join("; ")
            ),
            evidence,
        );
    }
    done(
        id,
        Verdict::Holds,
        format!(
            "all {} sets of at most {m} failed sensors keep rank 3 for every α in (0°, 90°) \
                 (no determinant has a root with 0 < sin²α < 1)",
            sets.len()
        ),
        evidence,
    )
}

fn tol_4s1(ctx: &Ctx) -> CheckResult {
    tolerance(ctx, "geom.tolerance.4S-1", "4S-1")
}
fn tol_4s2(ctx: &Ctx) -> CheckResult {
    tolerance(ctx, "geom.tolerance.4S-2", "4S-2")
}
fn tol_4s3(ctx: &Ctx) -> CheckResult {
    tolerance(ctx, "geom.tolerance.4S-3", "4S-3")
}
fn tol_5s(ctx: &Ctx) -> CheckResult {
    tolerance(ctx, "geom.tolerance.5S", "5S")
}
fn tol_6s(ctx: &Ctx) -> CheckResult {
    tolerance(ctx, "geom.tolerance.6S", "6S")
}

fn tol_orth(ctx: &Ctx) -> CheckResult {
    let id = "geom.tolerance.orth";
    let mut ev = Vec::new();
    let (mut stricter, mut looser) = (Vec::new(), Vec::new());
    for sys in ["3S", "O4", "O5", "O6-1", "O6-2"] {
        let r = ctx.reliability(id, sys)?;
        let model = r.block.as_ref().map(|b| b.model.to_string());
        let extra: Vec<String> = r
            .differences
            .iter()
            .filter(|d| d.geometry_works)
            .map(|d| r.names(&d.failed))
            .collect();
        let missing: Vec<String> = r
            .differences
            .iter()
            .filter(|d| d.model_works)
            .map(|d| r.names(&d.failed))
            .collect();
        if !extra.is_empty() {
            stricter.push(format!(
                "{sys}: geometrically its axes are O6-1's and it tolerates {} more failure sets \
                 (e.g. losing {})",
                extra.len(),
                extra[0]
            ));
        }
        if !missing.is_empty() {
            looser.push(sys);
        }
        let tolerated: Vec<String> = r
            .geometric
            .sets
            .iter()
            .filter(|s| s.spans)
            .map(|s| r.names(&s.failed))
            .collect();
        ev.push(json!({"system": sys, "described_as": model,
            "tolerated_by_geometry": tolerated,
            "tolerated_by_geometry_not_described": extra,
            "described_but_not_tolerated": missing}));
    }
    let evidence = json!({"systems": ev});
    if !looser.is_empty() {
        return done(
            id,
            Verdict::Fails,
            format!(
                "the description tolerates failures the geometry does not, in {}",
                looser.join(", ")
            ),
            evidence,
        );
    }
    if !stricter.is_empty() {
        return done(
            id,
            Verdict::Conditional,
            format!(
                "exact for 3S, O4, O5, O6-1; O6-2's description holds only if its two IMUs' \
                     outputs are never combined (§3.4.2 implies but does not state it) - {}",
                stricter.join("; ")
            ),
            evidence,
        );
    }
    done(
        id,
        Verdict::Holds,
        "every failure set the descriptions allow, and no other, leaves three spanning axes".into(),
        evidence,
    )
}

// ---- eq (37) ----

fn eq37(_: &Ctx) -> CheckResult {
    let id = "tm.eq37";
    let mut ev = Vec::new();
    let mut all = true;
    for c in EQ37_COUNTS {
        let enumerated = combinations(c.n, c.m).count();
        let formula = binomial(c.n, c.m);
        let ok = enumerated == c.count && formula == c.count as u128;
        all &= ok;
        ev.push(
            json!({"family": c.family, "n": c.n, "m": c.m, "stated": c.count,
                       "enumerated": enumerated, "eq37": formula.to_string(), "holds": ok}),
        );
    }
    done(
        id,
        Verdict::from_bool(all),
        if all {
            "the failure sets enumerated, C(n,m) of eq (37) and the counts stated agree: \
                  4; 5, 10; 6, 15, 20"
                .into()
        } else {
            "some stated count differs from C(n,m)".into()
        },
        json!({"counts": ev}),
    )
}
