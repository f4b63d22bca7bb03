//! `redimu check FILE`: the report of a claims file (the rows of `verify`), its JSON,
//! and its derivation document (`--derive DIR`, written through [`super::derive`]).

use super::derive::claims_certs::{charge_grams, ClaimCerts};
use super::derive::{cert, Doc};
use crate::claims::user::spec::ArraySpec;
use crate::claims::user::Checked;
use crate::claims::verdict::Verdict;
use crate::error::Result;
use serde_json::Value;
use std::fmt::Write;

/// The human report: the file's title, then one row a claim as `verify` prints them.
pub fn human(c: &Checked) -> String {
    let mut out = format!("{} ({})\n", c.file.title, c.file.path);
    out.push_str(&super::verify::human(&c.results));
    if !c.all_hold() {
        let _ = writeln!(
            out,
            "not every claim holds: exit status {}",
            crate::claims::user::EXIT_NOT_ALL_HOLD
        );
    }
    out
}

/// `--json`: a list of {id, verdict, summary, method, evidence}, as `verify --json`.
pub fn json(c: &Checked) -> Value {
    Value::Array(c.results.iter().map(|r| r.to_json()).collect())
}

/// The file name of the derivation document of a claims file: its stem + `.md`.
pub fn document_name(c: &Checked) -> String {
    format!("{}.md", stem(c))
}

/// [`document_name`] from the claims file's path as given (before it is read, so that
/// the target is checked before the claims are decided; the name a message shows may
/// be cut, this one is not).
pub fn document_file_name(path: &std::path::Path) -> String {
    format!(
        "{}.md",
        path.file_stem()
            .map_or("claims".into(), |s| s.to_string_lossy().into_owned())
    )
}

fn stem(c: &Checked) -> String {
    std::path::Path::new(&c.file.path)
        .file_stem()
        .map_or("claims".into(), |s| s.to_string_lossy().into_owned())
}

/// An array's section. Its certificates are named `STEM/ID` (the claims file's stem and
/// the array's id), so that they never take the ids of `proofs/`'s systems when the
/// documents share a folder.
fn array_section(d: &mut Doc, scope: &str, a: &ArraySpec, certs: &mut ClaimCerts) -> Result<()> {
    d.h(3, &format!("Array `{}`", a.id));
    let at =
        a.u.as_ref()
            .map(|u| {
                format!(
                    ", at $u = \\sin^2\\alpha = {u}$ ($\\alpha \\approx {}°$)",
                    super::accuracy::alpha_text(u)
                )
            })
            .unwrap_or_default();
    d.p(&format!(
        "{} sensors ({}), from {}{at}; rows normalised to unit length. Certificates: `unit` (every row has squared length 1) and `gram` (G = HᵀH with its adjugate and determinant).",
        a.array.n(),
        a.array.sensors.join(", "),
        a.origin
    ));
    let name = format!("{scope}/{}", a.id);
    d.cert(&cert::axes(&name, &a.array.sensors, &a.array.h));
    d.cert(&cert::unit(
        &name,
        &a.array.sensors,
        &vec![[true; 3]; a.array.sensors.len()],
    ));
    // G, adj G and det G of every sensor, charged first.
    charge_grams(
        certs.meter(),
        &a.array,
        "the gram certificate",
        a.array.n(),
        1,
    )?;
    let (g, _, _, _) = cert::gram(&name, &a.array.sensors, &[], &a.array.h);
    d.cert(&g);
    Ok(())
}

/// The derivation document: the arrays with their certificates, then each claim with
/// its statement, source, verdict and exact evidence, and the chained certificates of
/// what it is about (`derive::claims_certs`).
pub fn document(c: &Checked) -> Result<String> {
    let count = |v: Verdict| c.results.iter().filter(|r| r.verdict == v).count();
    let mut d = Doc::new(
        &c.file.title,
        &format!(
            "Written by `redimu check {} --derive DIR` (and `redimu derive`); do not edit. {} claims: {} holds, {} fails, {} conditional. The vocabulary, the lemmas and the reading of each verdict are in `docs/claims.md`.",
            c.file.path,
            c.results.len(),
            count(Verdict::Holds),
            count(Verdict::Fails),
            count(Verdict::Conditional)
        ),
    );
    let scope = stem(c);
    let mut certs = ClaimCerts::new(&c.file, &scope);
    d.h(2, "Arrays");
    for a in &c.file.arrays {
        array_section(&mut d, &scope, a, &mut certs)?;
    }
    d.h(2, "Claims");
    for (spec, r) in c.file.claims.iter().zip(&c.results) {
        d.h(3, &format!("`{}`", spec.id));
        d.p(&format!("> {}\n>\n> — {}", spec.statement, spec.source));
        d.verdict(r);
        certs.claim(&mut d, spec, r)?;
    }
    Ok(d.finish())
}
