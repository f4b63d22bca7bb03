//! §6: E_T² of every failure set, their mean E_R(n,m)², its closed form,
//! the derivative's numerator, its roots in (0, 1), and the minimisers.

use super::cert;
use super::er_certs;
use super::latex::{real_alg, set_name, Tex};
use super::{m, Doc, Run};
use crate::algebra::{Alpha, Field, RatFunc, Ring, Surd, Q};
use crate::analyses::accuracy::{as_rational_function, GramRing};
use crate::analyses::minimize::Limit;
use crate::array::failure_sets::binomial;
use crate::array::systems::SKEWED_NAMES;
use crate::claims::ledger::CLAIMS;
use crate::claims::support::paper_function;
use crate::error::{Error, Result};
use crate::paper::formulas::{
    EQ57_ES_SQUARED, ER_FORMULAS, OPTIMAL_SOLIDS, SELECTIONS, TABLE3, TABLE3_6S_BOTH_U,
};
use serde_json::{json, Value};

/// The anchor of a system's section.
pub fn anchor(system: &str) -> String {
    format!("s6-error-analysis.md#system-{}", system.to_lowercase())
}

fn limit(l: &Limit) -> String {
    match l {
        Limit::Finite(x) => real_alg(x),
        Limit::Infinite => "+\\infty".into(),
    }
}

/// E_T² of one set as a rational function of u when it is one, else as an α-ring element.
fn et2_tex(x: &Alpha<Surd>) -> String {
    match as_rational_function(x, "E_T²") {
        Ok(f) => f.tex(),
        Err(_) => x.tex(),
    }
}

fn system_section(d: &mut Doc, run: &Run, name: &str) -> Result<()> {
    let arr = run.array(name)?;
    let rep = run.accuracy(name)?;
    let n = arr.n();
    d.h(2, &format!("System {name}"));
    d.p(&format!(
        "The array of the defining equations (see [§3](s3-geometry.md)), sensors {}:",
        arr.sensors.join(", ")
    ));
    d.math(&format!("H = {}", super::latex::matrix(&arr.h)));
    for b in &rep.by_failures {
        let mm = b.m;
        d.h(3, &format!("{name}: E_R({n},{mm})"));
        let mut rows = Vec::new();
        let mut sum: Alpha<Surd> = Alpha::zero();
        let Some(sets) = er_certs::er_sets(&arr, mm) else {
            return Err(Error::Inconsistency(format!(
                "{name}: a failure set of {mm} sensors never spans"
            )));
        };
        for set in &sets {
            let et2 = set.trace_adj.to_frac() * &set.det.to_frac().inv()?;
            sum = sum + &et2;
            rows.push(vec![
                set_name(&arr.sensors, &set.failed),
                m(&set.det.tex()),
                m(&set.trace_adj.tex()),
                m(&et2_tex(&et2)),
            ]);
        }
        let k = binomial(n, mm);
        let sets_text = if mm == 0 {
            "No sensor failed.".to_string()
        } else {
            format!("The $\\binom{{{n}}}{{{mm}}} = {k}$ sets of {mm} failed sensor(s).")
        };
        d.p(&format!(
            "{sets_text} For each, with $G$ the Gram matrix of the sensors left, $E_T^2 = \\operatorname{{tr}} G^{{-1}} = \\operatorname{{tr}}\\,\\operatorname{{adj}} G / \\det G$ (eqs 38–45):"
        ));
        d.table(
            &[
                "failed",
                "$\\det G$",
                "$\\operatorname{tr}\\,\\operatorname{adj} G$",
                "$E_T^2$",
            ],
            &rows,
        );
        let mean = sum.div(&Alpha::from_int(k as i64))?;
        let f = as_rational_function(&mean, "E_R²")?;
        if b.er2.as_ref() != Some(&f) {
            return Err(Error::Inconsistency(format!(
                "{name} m = {mm}: the sum differs from the accuracy report"
            )));
        }
        d.p(r"Their mean, reduced to lowest terms over $\mathbb{Q}(u)$ (every odd part in $s$, $c$ cancels):");
        d.math(&format!(
            "E_R({n},{mm})^2 = {}{}",
            if k == 1 {
                String::new()
            } else {
                format!("\\frac{{1}}{{{k}}}\\sum_S E_T(S)^2 = ")
            },
            f.tex()
        ));
        d.cert(&er_certs::er2(name, &arr, mm, &sets, &f));
        let (gc, g) = cert::gcd(name, mm, f.numer(), f.denom());
        if !g.is_constant() {
            return Err(Error::Inconsistency(format!(
                "{name}: E_R² not in lowest terms"
            )));
        }
        d.p("Numerator and denominator are coprime (Bézout cofactors):");
        d.cert(&gc);
        let Some(min) = &b.minimum else {
            if let Some(v) = &b.min_er {
                d.p(&format!(
                    "The array is fixed: $E_R({n},{mm}) = {}$.",
                    real_alg(v)
                ));
            }
            continue;
        };
        if let Some(c) = &min.constant {
            d.p(&format!(
                "$E_R({n},{mm})^2 = {}$ does not depend on $\\alpha$.",
                real_alg(c)
            ));
            continue;
        }
        let chain = er_certs::minimum_chain(name, mm, &f, min)?;
        let fp = &chain.f_prime;
        d.p(&format!(
            "The derivative in $u$ is $N(u)/D(u)$ with $D = {}$ and numerator",
            fp.denom().tex()
        ));
        d.math(&format!("N(u) = {}", fp.numer().tex()));
        d.cert(&chain.derivative);
        d.p(&format!(
            "Its roots in $0 < u < 1$, counted by Sturm's theorem ({} of them; sign changes of the Sturm chain at each end in the certificate) and isolated by Descartes' rule of signs:",
            chain.roots
        ));
        d.cert(&chain.sturm);
        let mut crit = Vec::new();
        for (u, v) in &min.critical {
            let iv = u.interval();
            let is_min = min.minimizers.iter().any(|x| x == u);
            crit.push(vec![
                m(&real_alg(u)),
                format!(
                    "$({}, {})$",
                    super::latex::rational(&iv.lo),
                    super::latex::rational(&iv.hi)
                ),
                format!("{}°", crate::outputs::accuracy::alpha_text(u)),
                m(&real_alg(v)),
                if is_min {
                    "**global minimum**".into()
                } else {
                    String::new()
                },
            ]);
        }
        for c in &chain.values {
            d.cert(c);
        }
        d.table(
            &["critical $u$", "interval", "$\\alpha$", "$E_R^2$", ""],
            &crit,
        );
        d.p(&format!(
            "Limits at the ends: $u \\to 0^+$: ${}$; $u \\to 1^-$: ${}$.{}",
            limit(&min.at_zero),
            limit(&min.at_one),
            if min.poles.is_empty() {
                String::new()
            } else {
                format!(
                    " Poles inside: {}.",
                    min.poles
                        .iter()
                        .map(|p| m(&real_alg(p)))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        ));
        if let Some(c) = &chain.minimum {
            d.cert(c);
        }
        match (&min.min_value, &b.min_er) {
            (Some(v), Some(e)) => d.p(&format!(
                "So the global minimum over $0° < \\alpha < 90°$ is $E_R({n},{mm})^2 = {}$, $E_R = {}$, at {}.",
                real_alg(v),
                real_alg(e),
                min.minimizers
                    .iter()
                    .map(|u| format!("$u = {}$ ($\\alpha = {}°$)", real_alg(u), crate::outputs::accuracy::alpha_text(u)))
                    .collect::<Vec<_>>()
                    .join(" and ")
            )),
            _ => d.p("The infimum is not attained inside $(0°, 90°)$."),
        }
        if !b.singular.is_empty() {
            d.p(&format!(
                "Angles where some failure set of this size loses rank: {}.",
                b.singular
                    .iter()
                    .map(|s| format!(
                        "$u = {}$ ({:.4}°: {})",
                        real_alg(&s.u),
                        s.alpha_deg,
                        s.sets
                            .iter()
                            .map(|f| set_name(&arr.sensors, f))
                            .collect::<Vec<_>>()
                            .join(", ")
                    ))
                    .collect::<Vec<_>>()
                    .join("; ")
            ));
        }
    }
    Ok(())
}

/// The root (the paper's text) and the verdict certificate of a claim whose
/// rule compares a derived fact with a printed one.
fn claim_certs(
    run: &Run,
    id: &str,
    rule: &str,
    on: &[String],
    printed: &[Value],
) -> Result<String> {
    let mut out: String = printed.iter().map(cert::block).collect();
    let mut rests: Vec<String> = on.to_vec();
    rests.extend(
        printed
            .iter()
            .filter_map(|p| p["id"].as_str().map(String::from)),
    );
    out.push_str(&cert::block(&cert::verdict(
        id,
        rule,
        run.result(id)?.verdict.as_str(),
        &rests,
    )));
    Ok(out)
}

fn claim_body(run: &Run, id: &str) -> Result<String> {
    if id == "err.eq57" {
        let certs = claim_certs(
            run,
            id,
            "er2-equals",
            &[cert::mid("er2", "3S", 0)],
            &[cert::printed(
                "eq57",
                "E_S² (eq 57)",
                EQ57_ES_SQUARED,
                "3S:0",
            )],
        )?;
        return Ok(format!("See [System 3S]({}): the conventional array is the identity, $G = I$, so $E_S^2 = \\operatorname{{tr}} I = 3$.\n\n{certs}", anchor("3S")));
    }
    for f in ER_FORMULAS {
        if id == format!("err.eq{}", f.equation) {
            let paper = paper_function(id, f.er_squared)
                .map_err(|e| Error::Inconsistency(e.to_string()))?;
            let derived = run
                .accuracy(f.system)?
                .by_failures
                .iter()
                .find(|b| b.m == f.m)
                .and_then(|b| b.er2.clone())
                .ok_or_else(|| Error::Inconsistency(format!("{id}: no E_R")))?;
            let diff: RatFunc<Q> = derived.clone() - &paper;
            let certs = claim_certs(
                run,
                id,
                "er2-equals",
                &[cert::mid("er2", f.system, f.m)],
                &[cert::printed(
                    &format!("eq{}", f.equation),
                    &format!("{}² (eq {})", f.q_name, f.equation),
                    f.er_squared,
                    &format!("{}:{}", f.system, f.m),
                )],
            )?;
            return Ok(format!(
                "The paper prints\n\n$$\n{}\n$$\n\nwhose square, read as a rational function of $u$ ($s^2 = u$, $c^2 = 1 - u$) and reduced, is\n\n$$\n{}^2 = {}\n$$\n\nThe derivation ([System {}]({})) gives $E_R({},{})^2 = {}$; the difference is ${}$.\n\n{certs}",
                f.latex,
                f.q_name,
                paper.tex(),
                f.system,
                anchor(f.system),
                f.n,
                f.m,
                derived.tex(),
                diff.tex()
            ));
        }
    }
    for t in TABLE3 {
        if id == format!("err.table3.{}", t.system) {
            let m = ER_FORMULAS
                .iter()
                .find(|f| f.q_name == t.q_name && f.system == t.system)
                .map(|f| f.m)
                .ok_or_else(|| Error::Inconsistency(format!("{id}: no formula")))?;
            let key = format!("table3.{}", t.system);
            let certs = claim_certs(
                run,
                id,
                "minimiser",
                &[cert::mid("minimum", t.system, m)],
                &[
                    cert::printed(
                        &format!("{key}.u"),
                        "sin²α (Table 3)",
                        t.u,
                        &format!("{}:{m}", t.system),
                    ),
                    cert::printed(
                        &format!("{key}.deg"),
                        "α in degrees (Table 3)",
                        t.alpha_deg,
                        &format!("{}:{m}", t.system),
                    ),
                ],
            )?;
            return Ok(format!(
                "The paper's Table 3 gives $\\sin^2\\alpha = {}$ ($\\alpha = {}°$) for {}. The critical points, their values and the global minimiser are computed in [System {}]({}).\n\n{certs}",
                t.u, t.alpha_deg, t.q_name, t.system, anchor(t.system)
            ));
        }
    }
    if id == "err.table3.6S-two" {
        let printed: Vec<Value> = TABLE3_6S_BOTH_U
            .iter()
            .enumerate()
            .map(|(k, u)| cert::printed(&format!("6S-two.u{}", k + 1), "sin²α (§6 p10)", u, "6S:3"))
            .collect();
        let certs = claim_certs(
            run,
            id,
            "two-minimisers",
            &[cert::mid("minimum", "6S", 3)],
            &printed,
        )?;
        return Ok(format!(
            "The minimisers of $E_R(6,3)$ are computed in [System 6S]({}); the claim compares them with the paper's two values and their sum with 1.\n\n{certs}",
            anchor("6S")
        ));
    }
    if let Some(sys) = id.strip_prefix("err.select.") {
        let sel = SELECTIONS
            .iter()
            .find(|x| x.system == sys)
            .ok_or_else(|| Error::Inconsistency(format!("{id}: no selection")))?;
        let mut rests = er_facts(run, sys, sel.criterion_m)?;
        for &mm in sel.also_minimises {
            rests.extend(er_facts(run, sys, mm)?);
        }
        let fields = json!({"criterion": format!("{sys}:{}", sel.criterion_m),
            "cases": sel.also_minimises.iter().map(|mm| format!("{sys}:{mm}")).collect::<Vec<_>>()});
        return Ok(format!(
            "The minimisers of every $E_R({{\\cdot}},m)$ of {sys} are computed in [System {sys}]({}); the claim compares them (where the criterion's minimiser is not another's, $E_R^2$ there exceeds that one's certified minimum).\n\n{}",
            anchor(sys),
            verdict_block(run, id, "select", &rests, fields)?
        ));
    }
    if let Some(text) = order_claim(run, id)? {
        return Ok(text);
    }
    Ok(format!(
        "From the derivations above ({}).",
        SKEWED_NAMES
            .iter()
            .map(|s| format!("[{s}]({})", anchor(s)))
            .collect::<Vec<_>>()
            .join(", ")
    ))
}

/// The m of the E_R(n,m) that Table 3 minimises for a system.
pub(super) fn table3_m(t: &crate::paper::formulas::OptimalAngle) -> Result<usize> {
    ER_FORMULAS
        .iter()
        .find(|f| f.q_name == t.q_name && f.system == t.system)
        .map(|f| f.m)
        .ok_or_else(|| Error::Inconsistency(format!("{}: no formula", t.system)))
}

/// The ids of the facts of E_R(n,m)² of a system: its `er2` and, when it
/// depends on α, its `minimum`.
pub(super) fn er_facts(run: &Run, sys: &str, mm: usize) -> Result<Vec<String>> {
    let rep = run.accuracy(sys)?;
    let b = rep
        .by_failures
        .iter()
        .find(|b| b.m == mm)
        .ok_or_else(|| Error::Inconsistency(format!("{sys}: no E_R with m = {mm}")))?;
    let mut v = vec![cert::mid("er2", sys, mm)];
    if b.minimum.as_ref().is_some_and(|x| x.constant.is_none()) {
        v.push(cert::mid("minimum", sys, mm));
    }
    Ok(v)
}

/// The verdict certificate of a claim with the fields its rule reads.
pub(super) fn verdict_block(
    run: &Run,
    id: &str,
    rule: &str,
    rests: &[String],
    fields: Value,
) -> Result<String> {
    Ok(cert::block(&cert::verdict_with(
        id,
        rule,
        run.result(id)?.verdict.as_str(),
        rests,
        fields,
    )))
}

/// The scopes `SYS:m` of E_R(n,m) for every skewed system and each m of `ms(n)`.
pub(super) fn skewed_cases(
    run: &Run,
    ms: impl Fn(usize) -> Vec<usize>,
) -> Result<(Vec<String>, Vec<String>)> {
    let (mut cases, mut rests) = (Vec::new(), Vec::new());
    for &sys in SKEWED_NAMES {
        for mm in ms(run.array(sys)?.n()) {
            cases.push(format!("{sys}:{mm}"));
            rests.extend(er_facts(run, sys, mm)?);
        }
    }
    Ok((cases, rests))
}

/// The comparisons of §6 against E_S² and between failure sets, and the
/// solids at the optimum; None for another claim.
fn order_claim(run: &Run, id: &str) -> Result<Option<String>> {
    let es = cert::mid("er2", "3S", 0);
    let (text, rule, (cases, mut rests), mut fields) = match id {
        "err.three-left" => (
            "$E_R^2 - E_S^2$ with three sensors left, as a rational function of $u$, has no root in $0 < u < 1$ and the sign of $E_R^2 > E_S^2$ there (Sturm).",
            "above-es",
            skewed_cases(run, |n| vec![n - 3])?,
            json!({"reference": "3S:0", "left": 3}),
        ),
        "err.below-es" => (
            "The certified least $E_R(n,0)^2$ of each system against $E_S^2$.",
            "below-es",
            skewed_cases(run, |_| vec![0])?,
            json!({"reference": "3S:0", "m": 0}),
        ),
        "err.fail-sets-differ" => (
            "The $E_T^2$ of the failure sets of each size, as listed in the `er2` certificates, compared as functions of $u$.",
            "sets-differ",
            skewed_cases(run, |n| (1..=n - 3).collect())?,
            json!({}),
        ),
        "err.table3.solids" => {
            let (mut printed, mut rests) = (Vec::new(), Vec::new());
            for (sys, solid) in OPTIMAL_SOLIDS {
                let t = TABLE3
                    .iter()
                    .find(|t| t.system == *sys)
                    .ok_or_else(|| Error::Inconsistency(format!("{id}: no Table 3")))?;
                let mm = table3_m(t)?;
                let mut p = cert::printed(
                    &format!("solids.{sys}"),
                    "sin²α (Table 3) at which the paper says the axes are a solid's face normals",
                    t.u,
                    &format!("{sys}:{mm}"),
                );
                p["solid"] = json!(solid);
                printed.push(p);
                rests.push(cert::mid("minimum", sys, mm));
            }
            rests.extend(OPTIMAL_SOLIDS.iter().map(|(s, _)| cert::axes_id(s)));
            rests.extend(printed.iter().filter_map(|p| p["id"].as_str().map(String::from)));
            let certs: String = printed.iter().map(cert::block).collect();
            return Ok(Some(format!(
                "The pairwise cosines of the axes at the Table 3 angle, against those of the face normals (tetrahedron $\\cos = -1/3$, octahedron $\\cos^2 = 1/9$, dodecahedron $\\cos^2 = 1/5$).\n\n{certs}{}",
                verdict_block(run, id, "solids", &rests, json!({}))?
            )));
        }
        _ => return Ok(None),
    };
    if rule != "sets-differ" {
        rests.push(es);
    }
    fields["cases"] = json!(cases);
    Ok(Some(format!(
        "{text}\n\n{}",
        verdict_block(run, id, rule, &rests, fields)?
    )))
}

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "§6 Error analysis and the optimal angle",
        "With unit sensor errors (eq 56) the least-squares estimate has covariance $(H^\\mathsf{T}H)^{-1}$, so the per-axis errors are $E_{x_i}^2 = [G^{-1}]_{ii}$, the total $E_T^2 = \\operatorname{tr} G^{-1}$ (eq 45), and $E_R(n,m)^2$ is the mean of $E_T^2$ over the $\\binom{n}{m}$ failure sets of size $m$ (eqs 47–55). Everything is a rational function of $u = \\sin^2\\alpha$; $\\alpha$ ranges over $(0°, 90°)$, i.e. $0 < u < 1$. For each system the derivation comes first, then the claims.",
    );
    for name in std::iter::once(&"3S").chain(SKEWED_NAMES.iter()) {
        system_section(&mut d, run, name)?;
    }
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("err.")) {
        let body = claim_body(run, c.id)?;
        d.claim(run, c.id, &body)?;
    }
    Ok(d.finish())
}
