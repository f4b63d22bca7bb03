//! Appendix 1: per-axis errors E_xi² = adj(G)_ii / det G.

use super::latex::{set_name, Tex};
use super::{m, Doc, Run};
use crate::algebra::{Alpha, Surd};
use crate::analyses::accuracy::{all_set_errors, as_rational_function};
use crate::claims::ledger::CLAIMS;
use crate::error::Result;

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
        d.claim(run, c.id, "From the tables above.")?;
    }
    Ok(d.finish())
}
