//! §3: the arrays from their defining equations, Table 2, unit length, and
//! the failure sets each array survives.

use super::cert;
use super::latex::{matrix, real_alg, set_name, Tex};
use super::{m, Doc, Run};
use crate::algebra::alpha_zeros::quadrant_zeros;
use crate::algebra::Ring;
use crate::array::failure_sets::{combinations, survivors};
use crate::array::systems::{table2_differences, SKEWED_NAMES, SYSTEM_NAMES};
use crate::claims::ledger::CLAIMS;
use crate::error::Result;

fn tolerance_table(d: &mut Doc, run: &Run, name: &str, max_m: usize) -> Result<()> {
    let arr = run.array(name)?;
    let n = arr.n();
    let mut rows = Vec::new();
    for k in 0..=max_m {
        for failed in combinations(n, k) {
            let det = arr.h.select_rows(&survivors(n, &failed)).gram().det();
            let zeros = if det.is_zero() {
                "identically zero".to_string()
            } else if arr.is_parametric() {
                let z = quadrant_zeros(&det)?;
                if z.is_empty() {
                    "none".into()
                } else {
                    z.iter()
                        .map(|u| m(&format!("u = {}", real_alg(u))))
                        .collect::<Vec<_>>()
                        .join(", ")
                }
            } else {
                "none".into()
            };
            rows.push(vec![set_name(&arr.sensors, &failed), m(&det.tex()), zeros]);
        }
    }
    d.p(&format!(
        "The sensors left after a failure set determine the three body axes exactly when $\\det G \\ne 0$, $G = H_S^\\mathsf{{T}} H_S$. Every failure set of at most {max_m} sensors of {name}, with the zeros of $\\det G$ for $0 < u < 1$ (exact roots of its $\\alpha$-ring norm where the determinant itself vanishes):"
    ));
    d.table(
        &["failed", "$\\det G$", "zeros in $0° < \\alpha < 90°$"],
        &rows,
    );
    Ok(())
}

/// The document.
pub fn document(run: &Run) -> Result<String> {
    let mut d = Doc::new(
        "§3 Geometry of the arrays",
        "Each skewed array is built from the dot products of its defining equations (eqs 1–22), each missing component fixed by unit length; the orthogonal arrays are the body axes. Entries are polynomials in $s = \\sin\\alpha$, $c = \\cos\\alpha$ (5S also uses the constants of $\\beta = 72°$). Each array is followed by its `axes` certificate (the root of every chain of certificates about it) and a `unit` certificate (every row has squared length 1).",
    );
    d.h(2, "The ten arrays");
    for name in SYSTEM_NAMES {
        let arr = run.array(name)?;
        d.h(3, &format!("Array {name}"));
        let lens = arr.squared_lengths();
        d.math(&format!(
            "H_{{\\mathrm{{{name}}}}} = {}, \\qquad |h_i|^2 = {}",
            matrix(&arr.h),
            lens.iter().map(|x| x.tex()).collect::<Vec<_>>().join(", ")
        ));
        d.cert(&cert::axes(name, &arr.sensors, &arr.h));
        d.cert(&cert::unit(name));
    }
    d.h(2, "The claims");
    for c in CLAIMS.iter().filter(|c| c.id.starts_with("geom.")) {
        d.claim_head(c.id)?;
        if let Some(name) = c.id.strip_prefix("geom.table2.") {
            let diffs = table2_differences(name)?;
            if diffs.is_empty() {
                d.p(&format!("Every entry of Table 2's {name} column, read in the expression syntax, equals the entry of [Array {name}](#array-{}) derived above.", name.to_lowercase()));
            } else {
                let rows: Vec<Vec<String>> = diffs
                    .iter()
                    .map(|(i, j, p, q)| {
                        vec![
                            format!("{}", i + 1),
                            format!("{}", j + 1),
                            format!("`{p}`"),
                            format!("`{q}`"),
                        ]
                    })
                    .collect();
                d.p("Entries where Table 2 differs from the derived array:");
                d.table(&["row", "column", "printed", "derived"], &rows);
            }
        } else if c.id == "geom.unit" {
            d.p("The squared lengths are listed beside each array above and checked by its `unit` certificate.");
            let on: Vec<String> = SYSTEM_NAMES.iter().map(|s| format!("unit:{s}")).collect();
            d.cert(&cert::verdict(
                c.id,
                "all-unit",
                run.result(c.id)?.verdict.as_str(),
                &on,
            ));
        } else if let Some(name) = c.id.strip_prefix("geom.tolerance.") {
            if SKEWED_NAMES.contains(&name) {
                let arr = run.array(name)?;
                tolerance_table(&mut d, run, name, arr.n() - 3)?;
            } else {
                for o in ["O4", "O5", "O6-1", "O6-2"] {
                    let arr = run.array(o)?;
                    tolerance_table(&mut d, run, o, arr.n() - 3)?;
                }
            }
        }
        d.verdict(run.result(c.id)?);
    }
    Ok(d.finish())
}
