//! Appendix 1: per-axis errors E_xi² = adj(G)_ii / det G.

use super::latex::{set_name, Tex};
use super::{cert, m, Doc, Run};
use crate::algebra::{Alpha, Surd};
use crate::analyses::accuracy::{all_set_errors, as_rational_function};
use crate::claims::ledger::CLAIMS;
use crate::error::Result;
use crate::paper::formulas::{APP1_6S_SINGLE_FAILURE, APP1_VALUES};
use serde_json::{json, Value};

/// The `printed` root of an Appendix 1 claim (each value squared, with the
/// system, failed sensors and quantity it is about) and the facts its
/// verdict rests on: the `gram` of each failure set, the `er2` of each m.
fn values_root(run: &Run, id: &str) -> Result<(Value, Vec<String>)> {
    let eqs: &[u32] = match id {
        "app1.eq1-2" => &[1, 2],
        "app1.eq3" => &[3],
        "app1.eq4-5" => &[4, 5],
        "app1.eq6-8" => &[6, 7, 8],
        _ => &[9, 10],
    };
    let mut values = Vec::new();
    let mut on = vec![format!("paper:{id}")];
    let mut fact = |sys: &str, failed: &[&str], quantity: &str| -> Result<()> {
        let f = if let Some(m) = quantity
            .strip_prefix("E_R(")
            .and_then(|q| q.trim_end_matches(')').split(',').nth(1))
        {
            format!("er2:{sys}:{m}")
        } else {
            let arr = run.array(sys)?;
            let idx: Vec<usize> = failed.iter().filter_map(|x| arr.index(x)).collect();
            let names: Vec<&str> = idx.iter().map(|&i| arr.sensors[i].as_str()).collect();
            format!("gram:{sys}:{}", cert::set_key(&names))
        };
        if !on.contains(&f) {
            on.push(f);
        }
        Ok(())
    };
    for v in APP1_VALUES.iter().filter(|v| eqs.contains(&v.equation)) {
        let failed: Vec<&str> = v.failed.into_iter().collect();
        fact(v.system, &failed, v.quantity)?;
        values.push(
            json!({"equation": v.equation, "system": v.system, "quantity": v.quantity,
                           "failed": failed, "squared": v.squared}),
        );
    }
    for e in APP1_6S_SINGLE_FAILURE
        .iter()
        .filter(|e| eqs.contains(&e.equation))
    {
        let q = format!("E_x{}", e.axis);
        fact("6S", &[e.failed], &q)?;
        values.push(
            json!({"equation": e.equation, "system": "6S", "quantity": q,
                           "failed": [e.failed], "squared": e.ex_squared}),
        );
    }
    let root = cert::printed_fields(
        id,
        "Appendix 1, the values as printed, squared",
        json!({"values": values}),
    );
    Ok((root, on))
}

fn t(x: &Alpha<Surd>) -> String {
    match as_rational_function(x, "E²") {
        Ok(f) => f.tex(),
        Err(_) => x.tex(),
    }
}

fn table(d: &mut Doc, run: &Run, name: &str, k: usize) -> Result<()> {
    let arr = run.array(name)?;
    let sets = all_set_errors(&arr.h, k)?;
    let rows: Vec<Vec<String>> = sets
        .iter()
        .map(|s| {
            vec![
                set_name(&arr.sensors, &s.failed),
                m(&t(&s.ex2[0])),
                m(&t(&s.ex2[1])),
                m(&t(&s.ex2[2])),
                m(&t(&s.et2)),
            ]
        })
        .collect();
    d.p(&format!("{name} with {k} failed sensor(s):"));
    d.table(
        &[
            "failed",
            "$E_{x_1}^2$",
            "$E_{x_2}^2$",
            "$E_{x_3}^2$",
            "$E_T^2$",
        ],
        &rows,
    );
    Ok(())
}

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "Appendix 1",
        "The per-axis errors are the diagonal of $G^{-1}$: $E_{x_i}^2 = [\\operatorname{adj} G]_{ii}/\\det G$, with $G$ and its adjugate as in [§5](s5-transformation.md). The claims are compared as squares, identically in $\\alpha$.",
    );
    d.h(2, "Per-axis errors");
    table(&mut d, run, "4S-1", 0)?;
    table(&mut d, run, "6S", 0)?;
    table(&mut d, run, "6S", 1)?;
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("app1.")) {
        d.claim_head(c.id)?;
        d.p("From the tables above.");
        let (root, on) = values_root(run, c.id)?;
        d.cert(&root);
        d.cert(&cert::verdict(
            c.id,
            "errors",
            run.result(c.id)?.verdict.as_str(),
            &on,
        ));
        d.verdict(run.result(c.id)?);
    }
    Ok(d.finish())
}
