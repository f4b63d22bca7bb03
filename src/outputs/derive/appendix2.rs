//! Appendix 2: the paper's relation vectors r, rᵀH, and where it vanishes.

use super::cert;
use super::latex::{vector, Tex};
use super::{m, Doc, Run};
use crate::algebra::alpha_zeros::Vanishing;
use crate::analyses::parity::check_relations;
use crate::claims::ledger::CLAIMS;
use crate::error::Error;
use crate::error::Result;
use crate::paper::parity::{
    FdiAbility, FdiStatement, EQ1_MODEL_4S_1, EXAMPLE_5S_A, FDI_STATEMENTS, RELATIONS,
    RELATION_CONDITIONS,
};
use serde_json::json;

/// The paper's relation (and the angle it is stated for) as roots, and the
/// verdict of its claim by the rule `relation`, when the claim is this relation's.
fn relation_verdict(d: &mut Doc, run: &Run, system: &str, rel: &str, valid: &str) -> Result<()> {
    let id = if system.starts_with("4S") {
        format!("app2.rel.{system}")
    } else {
        format!("app2.rel.{system}.{rel}")
    };
    let Some(printed) = RELATIONS
        .iter()
        .find(|r| r.system == system && r.name == rel)
    else {
        return Ok(());
    };
    let stated = RELATION_CONDITIONS
        .iter()
        .find(|c| c.system == system)
        .and_then(|c| c.required_u);
    if valid == "never" && stated.is_none() {
        return Ok(());
    }
    let key = format!("app2.{system}.{rel}");
    let root = cert::printed_list(
        &key,
        "relation coefficients (Appendix 2 table)",
        printed.coefficients,
        &format!("{system}:{rel}"),
    );
    d.cert(&root);
    let mut on = vec![format!("residual:{system}:{rel}"), format!("paper:{key}")];
    if let Some(u) = stated {
        let ukey = format!("app2.{system}.u");
        if rel == "v1" {
            d.cert(&cert::printed(
                &ukey,
                "sin²α the relations are stated for",
                u,
                system,
            ));
        }
        on.push(format!("paper:{ukey}"));
    }
    d.cert(&cert::verdict(
        &id,
        "relation",
        run.result(&id)?.verdict.as_str(),
        &on,
    ));
    Ok(())
}

/// The systems of the appendix table.
const SYSTEMS: [&str; 5] = ["4S-1", "4S-2", "4S-3", "5S", "6S"];

/// The roots and verdict certificate of a claim about the relations as a
/// whole (the checker's rules `eliminates`, `identically`, `need-angle`,
/// `span`); empty for the claims it does not decide.
fn claim_certs(run: &Run, id: &str, residuals: &[(&str, String)]) -> Result<String> {
    let of = |systems: &[&str]| -> Vec<String> {
        residuals
            .iter()
            .filter(|(s, _)| systems.contains(s))
            .map(|(_, r)| r.clone())
            .collect()
    };
    let six_u = "paper:app2.6S.u".to_string();
    let (rule, systems, mut rests, mut out): (&str, Vec<&str>, Vec<String>, String) = match id {
        "app2.eq3" => {
            let eq1 = json!({"kind": "printed", "id": "paper:app2.eq1", "rests_on": [],
                "what": "the measurement model of 4S No1 (Appendix 2, eq 1)", "rows": EQ1_MODEL_4S_1,
                "about": "4S-1"});
            (
                "eliminates",
                vec!["4S-1"],
                vec![
                    cert::axes_id("4S-1"),
                    "paper:app2.eq1".into(),
                    "paper:app2.4S-1.v".into(),
                ],
                cert::block(&eq1),
            )
        }
        "app2.any-alpha" => {
            let sys = vec!["4S-1", "4S-2", "4S-3", "5S"];
            ("identically", sys.clone(), of(&sys), String::new())
        }
        "app2.5S-beta" => (
            "beta",
            vec!["5S"],
            vec!["beta:5S".into(), "paper:app2.5S-beta".into()],
            beta_certs(&of(&["5S"]))?,
        ),
        "app2.6S-alpha" => {
            let mut r = of(&["6S"]);
            r.push(six_u.clone());
            ("need-angle", vec!["6S"], r, String::new())
        }
        "app2.span" => {
            let mut r = of(&SYSTEMS);
            r.extend(SYSTEMS.iter().map(|s| cert::axes_id(s)));
            r.push(six_u);
            ("span", SYSTEMS.to_vec(), r, String::new())
        }
        _ => match id.strip_prefix("app2.fdi.") {
            Some(family) => {
                let (systems, root) = fdi_root(family)?;
                let mut r = of(&systems);
                r.extend(systems.iter().map(|s| cert::axes_id(s)));
                r.push(root["id"].as_str().unwrap_or_default().to_string());
                if systems.contains(&"6S") {
                    r.push(six_u);
                }
                ("fdi", systems, r, cert::block(&root))
            }
            None => return Ok(String::new()),
        },
    };
    rests.dedup();
    let fields = if rule == "need-angle" || rule == "beta" {
        json!({"system": systems[0]})
    } else {
        json!({"systems": systems})
    };
    out.push_str(&cert::block(&cert::verdict_with(
        id,
        rule,
        run.result(id)?.verdict.as_str(),
        &rests,
        fields,
    )));
    Ok(out)
}

/// `beta:5S` (the conditions of each 5S relation on β, with β a parameter
/// of the stated axes, and their zeros w = sin²(β/2)) and the printed root
/// of the claim: β = 72° (eq 19).
fn beta_certs(residuals: &[String]) -> Result<String> {
    let mut arr = crate::array::systems::system("5S")?;
    let mut rows = Vec::new();
    for r in crate::paper::parity::relations("5S") {
        let b = crate::analyses::parity_beta::check_beta(&mut arr, r)?;
        let (valid, zeros): (&str, Vec<String>) = match &b.validity {
            Vanishing::Identically => ("every β", Vec::new()),
            Vanishing::Never => ("never", Vec::new()),
            Vanishing::At(z) => ("at", z.iter().map(|a| a.u.to_string()).collect()),
        };
        rows.push(json!({"relation": b.name, "valid": valid, "zeros": zeros,
            "conditions": b.conditions.iter().map(|x| x.to_string()).collect::<Vec<_>>()}));
    }
    let mut on = vec![cert::axes_id("5S")];
    on.extend(residuals.iter().cloned());
    let beta = json!({"kind": "beta", "id": "beta:5S", "rests_on": on, "system": "5S",
        "half_angle": "s = sin(β/2), c = cos(β/2), u = sin²(β/2)", "relations": rows});
    let root = cert::printed_fields(
        "app2.5S-beta",
        "β the 5S relations are stated for (eq 19)",
        json!({"degrees": crate::paper::systems::BETA_72.degrees, "about": "5S"}),
    );
    Ok(cert::block(&beta) + &cert::block(&root))
}

/// The paper's FDI statements of a family (`4S`, `5S`, `6S`) as a root:
/// each k with its ability, the relations a failure of one sensor moves, and
/// what a second failure allows once the first sensor is removed (5S).
fn fdi_root(family: &str) -> Result<(Vec<&'static str>, serde_json::Value)> {
    let sts: Vec<&FdiStatement> = FDI_STATEMENTS
        .iter()
        .filter(|s| s.system == family)
        .collect();
    let systems = sts
        .first()
        .map(|s| s.systems.to_vec())
        .ok_or_else(|| Error::Inconsistency(format!("no FDI statement of {family}")))?;
    let word = |a: FdiAbility| match a {
        FdiAbility::DetectedAndIsolated => "detected and isolated",
        FdiAbility::DetectedOnly => "detected only",
    };
    // 5S: the second failure is read both ways, simultaneous and after removal
    let simultaneous: Vec<_> = sts
        .iter()
        .map(|s| json!({"failures": s.failures, "ability": word(s.ability)}))
        .collect();
    let mut root = json!({"kind": "printed", "id": format!("paper:app2.fdi.{family}"), "rests_on": [],
        "what": "failure detection and isolation (Appendix 2)", "statements": simultaneous,
        "about": family});
    if EXAMPLE_5S_A.system == family {
        root["moves"] = json!({"failed": EXAMPLE_5S_A.failed, "relations": EXAMPLE_5S_A.moves});
        if let Some(second) = sts.iter().find(|s| s.failures == 2) {
            root["after_removal"] = json!(word(second.ability));
        }
    }
    Ok((systems, root))
}

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "Appendix 2: parity relations",
        "With error-free outputs $\\omega = H\\omega_x$ (eq 28), a vector $r$ gives a relation $r^\\mathsf{T}\\omega = 0$ for every body rate exactly when $r^\\mathsf{T}H = 0$. For each tabulated relation: $r$, the product $r^\\mathsf{T}H$ computed now, and the angles $0° < \\alpha < 90°$ where all three components vanish. The `residual` certificates give $H$, $r$ and $r^\\mathsf{T}H$ (and the angle where it must vanish, when it is not identically zero).",
    );
    let mut residuals: Vec<(&str, String)> = Vec::new();
    for name in SYSTEMS {
        let mut arr = (*run.array(name)?).clone();
        let checks = check_relations(&mut arr)?;
        d.h(2, &format!("System {name}"));
        for c in &checks {
            let (where_, at) = match &c.validity {
                Vanishing::Identically => ("identically in $\\alpha$".to_string(), None),
                Vanishing::Never => ("at no $\\alpha$".to_string(), None),
                Vanishing::At(z) => (
                    z.iter()
                        .map(|a| {
                            format!(
                                "at $u = {}$ ({}°)",
                                a.u.tex(),
                                crate::numeric::certify::fmt_degrees(&a.degrees_enclosure, 4)
                            )
                        })
                        .collect::<Vec<_>>()
                        .join(", "),
                    z.first().map(|a| a.u.to_string()),
                ),
            };
            d.p(&format!(
                "**{}**: {} and {}; zero {}.",
                c.name,
                m(&format!(
                    "r^\\mathsf{{T}} = {}",
                    vector(&c.coefficients, true)
                )),
                m(&format!("r^\\mathsf{{T}}H = {}", vector(&c.residual, true))),
                where_
            ));
            let valid = match &c.validity {
                Vanishing::Identically => "identically",
                Vanishing::Never => "never",
                Vanishing::At(_) => "at",
            };
            d.cert(&cert::residual(
                name,
                &c.name,
                &c.coefficients,
                &c.residual,
                valid,
                at.as_deref(),
            ));
            residuals.push((name, format!("residual:{name}:{}", c.name)));
            relation_verdict(&mut d, run, name, &c.name, valid)?;
        }
    }
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("app2.")) {
        let body = format!(
            "From the relations above and the parity space of each array (`redimu parity`).\n\n{}",
            claim_certs(run, c.id, &residuals)?
        );
        d.claim(run, c.id, &body)?;
    }
    Ok(d.finish())
}
