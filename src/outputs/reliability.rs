//! `redimu reliability SYSTEM [--json]`: the reliability report for people
//! and as JSON, and the data of Fig. 13 (P against t/t0 with R = e^(−t/t0)).

use crate::algebra::ToF64;
use crate::analyses::minimize::{alpha_deg_bounded, alpha_deg_enclosure};
use crate::analyses::reliability::{report, Derivation, ReliabilityReport};
use crate::analyses::reliability_poly::{at_time, factored_text};
use serde_json::{json, Value};
use std::fmt::Write;

fn sets(r: &ReliabilityReport, working: bool) -> Vec<Value> {
    r.geometric
        .sets
        .iter()
        .filter(|s| s.spans == working)
        .map(|s| json!({ "kept": r.names(&s.kept), "failed": r.names(&s.failed) }))
        .collect()
}

fn derivation_text(r: &ReliabilityReport) -> String {
    let geo = "the sum of R^|S|(1 - R)^(n - |S|) over the sets S of sensors whose axes \
               span three dimensions (exact rank of the Gram matrix)";
    match (&r.block, r.derivation) {
        (None, _) => format!("from the geometry: {geo}"),
        (Some(b), Derivation::Geometry) => format!(
            "from the geometry: {geo}; the block model {} (eqs 25-27) gives the same polynomial",
            b.model
        ),
        (Some(b), Derivation::BlockModel) => format!(
            "from the block model {} (eqs 25-27), as the paper designs the system: it does not \
             combine every sensor's output; the geometry ({geo}) gives {} instead",
            b.model, r.geometric_factored
        ),
    }
}

/// The readable report.
pub fn human(r: &ReliabilityReport) -> String {
    let mut o = String::new();
    let n = r.sensors.len();
    let _ = writeln!(
        o,
        "Reliability of {} ({n} sensors {})",
        r.system,
        r.sensors.join(", ")
    );
    let _ = writeln!(o, "  P(R) = {}", r.factored);
    let _ = writeln!(o, "       = {}", r.polynomial.fmt_var("R"));
    let _ = writeln!(o, "  derived {}", derivation_text(r));
    if let Some(b) = &r.block {
        let verdict = if r.routes_agree { "agree" } else { "differ" };
        let _ = writeln!(o, "  geometry and block model {verdict}:");
        let _ = writeln!(o, "    geometry:    {}", r.geometric_factored);
        let _ = writeln!(o, "    block model: {}", factored_text(&b.polynomial));
        for d in &r.differences {
            let _ = writeln!(
                o,
                "    losing {}: geometry {}, block model {}",
                r.names(&d.failed),
                if d.geometry_works {
                    "still spans"
                } else {
                    "fails"
                },
                if d.model_works { "works" } else { "fails" }
            );
        }
    }
    if let Some(p) = &r.paper {
        let same = p.polynomial == r.polynomial;
        let _ = writeln!(
            o,
            "  Table 1: {} = {} ({})",
            p.name,
            p.printed,
            if same { "equal" } else { "different" }
        );
    }
    let _ = writeln!(
        o,
        "  MTTF = {} t0 ≈ {} t0",
        r.mttf,
        super::exact_text::exact_dec(&r.mttf, 6)
    );
    if r.derivation == Derivation::BlockModel {
        let _ = writeln!(
            o,
            "  MTTF with every output combined (geometry) = {} t0 ≈ {} t0",
            r.geometric_mttf,
            super::exact_text::exact_dec(&r.geometric_mttf, 6)
        );
    }
    let list = |working: bool| -> String {
        r.geometric
            .sets
            .iter()
            .filter(|s| s.spans == working)
            .map(|s| r.names(&s.kept))
            .collect::<Vec<_>>()
            .join(" ")
    };
    let _ = writeln!(o, "  sensor sets that span (generic α): {}", list(true));
    let failing = list(false);
    let _ = writeln!(
        o,
        "  sets of 3 or more that do not span: {}",
        if failing.is_empty() {
            "none".into()
        } else {
            failing
        }
    );
    for e in &r.geometric.exceptions {
        let lost: Vec<String> = e.singular.iter().map(|k| r.names(k)).collect();
        let _ = writeln!(
            o,
            "  at sin²α = {} (α = {}°) also {} lose rank: P = {}",
            e.u,
            super::accuracy::alpha_text(&e.u),
            lost.join(" "),
            factored_text(&e.polynomial)
        );
    }
    for u in &r.geometric.unsupported {
        let _ = writeln!(o, "  not decided (unsupported): {u}");
    }
    if let Some(skip) = &r.geometric.angles_skipped {
        let _ = writeln!(o, "  not decided (work budget): {}", skip.text());
    }
    o
}

/// The JSON document of `reliability --json`: the contract's `system`,
/// `polynomial` (expanded, in R), `mttf` (exact, units of t0) and `mttf_f64`,
/// and the derivation: both routes, Table 1, `working_sets` (kept/failed
/// sensors of every set that spans at generic α), `failing_sets` (the sets of
/// three or more that do not; smaller sets never span), `rank_exceptions`
/// (the α where more sets lose rank, with P there).
pub fn json(r: &ReliabilityReport) -> Value {
    let exceptions: Vec<Value> = r
        .geometric
        .exceptions
        .iter()
        .map(|e| {
            json!({
                "u": e.u.to_string(),
                "u_f64": e.u.to_f64(),
                "alpha_deg": e.alpha_deg,
                "alpha_deg_bound": alpha_deg_bounded(&e.u).1,
                "singular_sets": e.singular.iter().map(|k| r.names(k)).collect::<Vec<_>>(),
                "polynomial": e.polynomial.fmt_var("R"),
                "factored": factored_text(&e.polynomial),
            })
        })
        .collect();
    let differences: Vec<Value> = r
        .differences
        .iter()
        .map(|d| {
            json!({
                "failed": r.names(&d.failed),
                "geometry_works": d.geometry_works,
                "model_works": d.model_works,
            })
        })
        .collect();
    json!({
        "system": r.system,
        "n": r.sensors.len(),
        "sensors": r.sensors,
        "polynomial": r.polynomial.fmt_var("R"),
        "factored": r.factored.to_string(),
        "derivation": derivation_text(r),
        "derived_by": match r.derivation {
            Derivation::Geometry => "geometry",
            Derivation::BlockModel => "block_model",
        },
        "mttf": r.mttf.to_string(),
        "mttf_f64": r.mttf.to_f64(),
        "geometric_polynomial": r.geometric.polynomial.fmt_var("R"),
        "geometric_factored": r.geometric_factored.to_string(),
        "geometric_mttf": r.geometric_mttf.to_string(),
        "block_model": r.block.as_ref().map(|b| b.model.to_string()),
        "block_polynomial": r.block.as_ref().map(|b| b.polynomial.fmt_var("R")),
        "routes_agree": r.routes_agree,
        "route_differences": differences,
        "table1": r.paper.as_ref().map(|p| json!({
            "name": p.name,
            "printed": p.printed,
            "polynomial": p.polynomial.fmt_var("R"),
            "equals_polynomial": p.polynomial == r.polynomial,
            "equals_geometric": p.polynomial == r.geometric.polynomial,
        })),
        "working_sets": sets(r, true),
        "failing_sets": sets(r, false),
        "rank_exceptions": exceptions,
        "unsupported": r.geometric.unsupported,
        "angles_skipped": r.geometric.angles_skipped.as_ref().map(|s| json!({"why": s.why, "sets": s.sets})),
    })
}

/// The systems of Fig. 13 and the orthogonal ones, with the label used.
pub const FIG13_CURVES: &[(&str, &str)] = &[
    ("3S", "3S"),
    ("4S", "4S-1"),
    ("5S", "5S"),
    ("6S", "6S"),
    ("O4", "O4"),
    ("O5", "O5"),
    ("O6-1", "O6-1"),
    ("O6-2", "O6-2"),
];

/// P against t/t0 ∈ [0, 2] (201 points, step 0.01) for 3S, 4S (the three 4S
/// systems share P2), 5S, 6S, O4, O5, O6-1 and O6-2, each system's
/// polynomial as designed (O6-2: two IMUs used separately, Table 1's P6).
pub fn fig13_series() -> Vec<(String, Vec<(f64, f64)>)> {
    FIG13_CURVES
        .iter()
        .map(|(label, sys)| {
            let r = report(sys).expect("the paper's systems have reliability reports");
            let pts = (0..=200)
                .map(|i| {
                    let tau = i as f64 / 100.0;
                    (tau, at_time(&r.polynomial, tau))
                })
                .collect();
            (label.to_string(), pts)
        })
        .collect()
}

/// What `reliability --alpha/--u` and `--t` add: the polynomial and MTTF at one angle,
/// and P(t) at mission times.
pub struct Extra<'a> {
    at: Option<(
        &'a crate::analyses::at_angle::At,
        &'a crate::algebra::Poly<crate::algebra::Q>,
        bool,
    )>,
    mission: crate::analyses::mission::Mission,
    mttf_at: Option<crate::algebra::Q>,
    p_at: Vec<(f64, f64, f64)>,
    near: Option<(String, crate::algebra::f64_interval::F64Interval)>,
}

impl<'a> Extra<'a> {
    /// Computes them: P(R) at the angle (a rank exception's where u is its u exactly),
    /// then P(t) = P(e^(−t)) (unit failure rates) by [`crate::analyses::mission`].
    pub fn new(
        r: &'a ReliabilityReport,
        at: Option<&'a crate::analyses::at_angle::At>,
        times: &[f64],
    ) -> crate::error::Result<Extra<'a>> {
        use crate::analyses::at_angle::{near_exception, reliability_at};
        let (poly, at) = match at {
            Some(_) if r.geometric.angles_skipped.is_some() => {
                let skip = r.geometric.angles_skipped.as_ref().expect("checked");
                return Err(crate::error::Error::Input(format!(
                    "the reliability at the angle given is not decided: {}",
                    skip.text()
                )));
            }
            Some(a) => {
                let (p, exc) = reliability_at(r, a)?;
                (p, Some((a, p, exc.is_some())))
            }
            None => (&r.polynomial, None),
        };
        let mission =
            crate::analyses::mission::Mission::from_polynomial(poly, &crate::algebra::Q::int(1));
        let near = at.filter(|a| !a.0.exact).and_then(|a| {
            let exc: Vec<(String, crate::algebra::f64_interval::F64Interval)> = r
                .geometric
                .exceptions
                .iter()
                .map(|e| (e.u.to_string(), alpha_deg_enclosure(&e.u)))
                .collect();
            near_exception(a.0.alpha_deg, &exc)
        });
        Ok(Extra {
            mttf_at: at
                .map(|_| crate::analyses::reliability_poly::mttf(poly))
                .transpose()?,
            p_at: times
                .iter()
                .map(|&t| {
                    let (p, e) = mission.at(t);
                    (t, p, e)
                })
                .collect(),
            at,
            mission,
            near,
        })
    }

    /// The lines added to the text report.
    pub fn human(&self) -> String {
        let mut o = String::new();
        if let (Some((a, p, exc)), Some(m)) = (&self.at, &self.mttf_at) {
            let _ = writeln!(
                o,
                "at α = {} (u = sin²α = {}{}): P(R) = {}{}",
                a.alpha_text(),
                if a.exact {
                    a.u.to_string()
                } else {
                    a.u_f64().to_string()
                },
                if a.exact {
                    ""
                } else {
                    " in f64, taken exactly"
                },
                factored_text(p),
                if *exc {
                    " (a rank exception: more sets lose rank here)"
                } else {
                    " (as at generic α)"
                }
            );
            let _ = writeln!(
                o,
                "  MTTF there = {m} t0 ≈ {} t0",
                super::exact_text::exact_dec(m, 6)
            );
            if let Some((u, d)) = &self.near {
                let _ = writeln!(
                    o,
                    "  note: α is within 1e-9° of the exceptional angle {}° (u = {u}); --u gives it exactly",
                    crate::numeric::certify::fmt_degrees(d, 9)
                );
            }
        }
        if !self.p_at.is_empty() {
            let _ = writeln!(
                o,
                "  P(t) = {}   (each sensor works with probability e^(-t), t in units of t0)",
                self.mission
            );
            for &(t, p, e) in &self.p_at {
                let _ = writeln!(o, "    P({t}) = {p:.12} (± {e:.1e})");
            }
        }
        o
    }

    /// Adds `alpha_deg`, `u`, `at_angle`, `p_t` and `p_at` to the JSON document.
    pub fn add_json(&self, v: &mut Value) {
        if let (Some((a, p, exc)), Some(m)) = (&self.at, &self.mttf_at) {
            v["alpha_deg"] = json!(a.alpha_deg);
            v["alpha_deg_bound"] = json!(a.alpha_deg_bound());
            v["u"] = json!(a.u.to_string());
            v["u_exact"] = json!(a.exact);
            v["at_angle"] = json!({
                "polynomial": p.fmt_var("R"),
                "factored": factored_text(p),
                "rank_exception": exc,
                "mttf": m.to_string(),
                "mttf_f64": m.to_f64(),
            });
        }
        if !self.p_at.is_empty() {
            v["p_t"] = json!(self.mission.to_string());
            v["p_at"] = json!(self
                .p_at
                .iter()
                .map(|&(t, p, e)| json!({"t": t, "p_f64": p, "p_error_bound": e}))
                .collect::<Vec<_>>());
        }
    }
}
