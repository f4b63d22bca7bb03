//! The chained certificates of a claims file's derivation document (`redimu check FILE
//! --derive DIR`), in the kinds the independent checker knows (table in [`super::cert`]):
//!
//! - `er2:SCOPE/ARRAY:m` for every E_R(n,m)² a claim is about (`er2`, `bound`,
//!   `minimisers`, `optimal` with `er(m)`, the trace-bound and Sherman–Morrison lemmas):
//!   every failure set with det G and tr adj G, and the closed form, where E_R² is a
//!   rational function of u (or a rational number) — the checker re-enumerates the sets
//!   and re-sums Σ tr adj/det = C(n,m)·closed form;
//! - `residual:SCOPE/ARRAY:CLAIM/NAME` for every parity relation of `relation`,
//!   `parity_span` and `moves` claims: v, vᵀH and where it vanishes;
//! - `reliability:SCOPE/ARRAY` for `reliability` claims: the spanning sets and P(R);
//! - `verdict` (id `claim:SCOPE/CLAIM`) where the checker has the claim's rule and the rule
//!   states what the claim states: rule `er2-equals` for `er2` with `=` identically on one
//!   array, rule `relation` for one relation claimed valid identically on one array (when
//!   it is not `never`), rule `minimiser` for `minimisers` claiming one u (count 1 or none)
//!   where one is found, after the `minimum` chain. The file's verdict is written; the
//!   checker recomputes it.
//!
//! `SCOPE` is the claims file's stem, so that no id collides with those of `proofs/`.

use super::cert;
use super::er_certs;
use super::Doc;
use crate::algebra::alpha_zeros::Vanishing;
use crate::algebra::budget::WorkMeter;
use crate::analyses::accuracy_report::{accuracy, AccuracyReport};
use crate::analyses::reliability::report_for_array;
use crate::array::failure_sets::binomial_u64;
use crate::array::SensorArray;
use crate::claims::user::relations::evaluate;
use crate::claims::user::spec::{
    ClaimSpec, ClaimsFile, Kind, Lemma, Objective, Op, Place, Quantity, Relations, Validity,
};
use crate::claims::verdict::ClaimResult;
use crate::error::Result;
use serde_json::json;
use std::collections::{HashMap, HashSet};
use std::rc::Rc;

/// Charges `count` Gram determinants and adjugates of `rows` kept sensors of `arr` to
/// `meter` before they are formed, as `check` charges each set's
/// ([`WorkMeter::check_rows_gram`], at the size of the array's entries); a refusal is an
/// input error naming the file, the array and `what`.
pub fn charge_grams(
    meter: &mut WorkMeter,
    arr: &SensorArray,
    what: &str,
    rows: usize,
    count: u64,
) -> Result<()> {
    for _ in 0..count {
        meter
            .check_rows_gram(rows, &arr.h)
            .map_err(|why| crate::analyses::work::refused(meter, &arr.name, what, &why))?;
    }
    Ok(())
}

/// Writes the certificates of the claims of a file, each after its claim's verdict.
pub struct ClaimCerts<'a> {
    file: &'a ClaimsFile,
    scope: String,
    written: HashSet<String>,
    /// The work meter of the certificates written (the file's, as `check` charges): the
    /// residuals, each failure set of an `er2`, the `gram` of each array.
    meter: WorkMeter,
    /// The accuracy report of each array, computed once.
    reports: HashMap<usize, Rc<AccuracyReport>>,
}

impl<'a> ClaimCerts<'a> {
    /// The writer for `file`, ids scoped by `scope` (the file's stem).
    pub fn new(file: &'a ClaimsFile, scope: &str) -> ClaimCerts<'a> {
        ClaimCerts {
            file,
            scope: scope.to_string(),
            written: HashSet::new(),
            meter: WorkMeter::default().at(file.path.clone()),
            reports: HashMap::new(),
        }
    }

    /// The work meter of the certificates (for the arrays' `gram` certificates, written
    /// before the claims').
    pub fn meter(&mut self) -> &mut WorkMeter {
        &mut self.meter
    }

    fn report(&mut self, a: usize) -> Result<Rc<AccuracyReport>> {
        if let Some(r) = self.reports.get(&a) {
            return Ok(r.clone());
        }
        let r = Rc::new(accuracy(&self.file.arrays[a].array)?);
        self.reports.insert(a, r.clone());
        Ok(r)
    }

    fn name(&self, array: usize) -> String {
        format!("{}/{}", self.scope, self.file.arrays[array].id)
    }

    /// The certificates of one claim (its parts included) and its verdict certificate
    /// where the checker has the rule.
    pub fn claim(&mut self, d: &mut Doc, c: &ClaimSpec, r: &ClaimResult) -> Result<()> {
        self.facts(d, c)?;
        self.verdict(d, c, r)
    }

    fn facts(&mut self, d: &mut Doc, c: &ClaimSpec) -> Result<()> {
        let er_m: Option<usize> = match &c.kind {
            Kind::Compare {
                quantity: Quantity::Er2(m),
                ..
            }
            | Kind::Minimisers { m, .. } => Some(*m),
            Kind::Optimal {
                objective: Objective::Er(m),
                ..
            } => Some(*m),
            Kind::Lemma(Lemma::TraceBound) => Some(0),
            Kind::Lemma(Lemma::ShermanMorrison) => Some(1),
            _ => None,
        };
        if let Some(m) = er_m {
            for &a in &c.arrays {
                self.er2(d, a, m)?;
                if matches!(c.kind, Kind::Minimisers { .. }) {
                    self.minimum(d, a, m)?;
                }
            }
        }
        match &c.kind {
            Kind::Relation { relations, .. }
            | Kind::ParitySpan(relations)
            | Kind::Moves { relations, .. } => {
                for &a in &c.arrays {
                    self.residuals(d, &c.id, a, relations)?;
                }
            }
            Kind::Reliability { .. } => {
                for &a in &c.arrays {
                    self.reliability(d, a)?;
                }
            }
            Kind::All(parts) => {
                for p in parts {
                    self.facts(d, p)?;
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// `er2`, once per (array, m), when E_R(n,m)² is a rational function of u.
    fn er2(&mut self, d: &mut Doc, a: usize, m: usize) -> Result<Option<String>> {
        let name = self.name(a);
        let id = cert::mid("er2", &name, m);
        if self.written.contains(&id) {
            return Ok(Some(id));
        }
        let rep = self.report(a)?;
        let Some(f) = rep.by_failures.get(m).and_then(|b| b.er2.clone()) else {
            return Ok(None);
        };
        let arr = &self.file.arrays[a].array;
        // Every set's det G and adj G, each charged before it is formed.
        let sets = binomial_u64(arr.n(), m);
        let what = format!("the er2 certificate of E_R({},{m})²", arr.n());
        charge_grams(&mut self.meter, arr, &what, arr.n() - m, sets)?;
        let Some(sets) = er_certs::er_sets(arr, m) else {
            return Ok(None);
        };
        d.cert(&er_certs::er2(&name, arr, m, &sets, &f));
        self.written.insert(id.clone());
        Ok(Some(id))
    }

    /// The `minimum` chain of E_R(n,m)² over 0 < u < 1 (`derivative`, `sturm`, a `value`
    /// per critical point, `minimum`), once per (array, m), as `proofs/` writes it for the
    /// paper's systems: when E_R² is not constant and every critical point and value is of
    /// degree ≤ 2 (the checker's numbers). Its id, or `None`.
    fn minimum(&mut self, d: &mut Doc, a: usize, m: usize) -> Result<Option<String>> {
        let name = self.name(a);
        let id = cert::mid("minimum", &name, m);
        if self.written.contains(&id) {
            return Ok(Some(id));
        }
        if self.er2(d, a, m)?.is_none() {
            return Ok(None);
        }
        let rep = self.report(a)?;
        let b = &rep.by_failures[m];
        let (Some(f), Some(min)) = (&b.er2, &b.minimum) else {
            return Ok(None);
        };
        if min.constant.is_some() {
            return Ok(None);
        }
        let chain = er_certs::minimum_chain(&name, m, f, min)?;
        let Some(minimum) = &chain.minimum else {
            return Ok(None);
        };
        d.cert(&chain.derivative);
        d.cert(&chain.sturm);
        for c in &chain.values {
            d.cert(c);
        }
        d.cert(minimum);
        self.written.insert(id.clone());
        Ok(Some(id))
    }

    fn residual_id(&self, claim: &str, a: usize, rel: &str) -> String {
        format!("residual:{}:{claim}/{rel}", self.name(a))
    }

    fn residuals(&mut self, d: &mut Doc, claim: &str, a: usize, rels: &Relations) -> Result<()> {
        let spec = &self.file.arrays[a];
        let name = self.name(a);
        for e in evaluate(claim, spec, rels, &mut self.meter)? {
            let id = self.residual_id(claim, a, &e.name);
            if !self.written.insert(id) {
                continue;
            }
            let at_u = match &e.validity {
                Vanishing::At(z) => z.first().map(|p| p.u.to_string()),
                _ => None,
            };
            d.cert(&cert::residual(
                &name,
                &format!("{claim}/{}", e.name),
                &e.v,
                &e.residual,
                e.validity.word(),
                at_u.as_deref(),
            ));
        }
        Ok(())
    }

    fn reliability(&mut self, d: &mut Doc, a: usize) -> Result<()> {
        let name = self.name(a);
        let id = format!("reliability:{name}");
        if self.written.contains(&id) {
            return Ok(());
        }
        let arr = &self.file.arrays[a].array;
        // Decided before (and charged then), so the document's work is within the budget.
        let r = report_for_array(arr, &mut crate::algebra::budget::WorkMeter::unlimited())?;
        let working: Vec<Vec<&str>> = r
            .geometric
            .sets
            .iter()
            .filter(|s| s.spans)
            .map(|s| s.failed.iter().map(|&i| arr.sensors[i].as_str()).collect())
            .collect();
        d.cert(&json!({
            "kind": "reliability", "id": id, "rests_on": [cert::axes_id(&name)],
            "system": name, "n": arr.n(), "var": "R", "working": working,
            "polynomial": r.geometric.polynomial.fmt_var("R"),
        }));
        self.written.insert(id);
        Ok(())
    }

    fn verdict(&mut self, d: &mut Doc, c: &ClaimSpec, r: &ClaimResult) -> Result<()> {
        let [a] = c.arrays[..] else { return Ok(()) };
        let claim = format!("{}/{}", self.scope, c.id);
        match &c.kind {
            Kind::Compare {
                quantity: Quantity::Er2(m),
                op: Op::Eq,
                value,
                place: Place::Identically,
            } => {
                let Some(er2) = self.er2(d, a, *m)? else {
                    return Ok(());
                };
                let key = claim.clone();
                let about = format!("{}:{m}", self.name(a));
                d.cert(&cert::printed(
                    &key,
                    "E_R(n,m)² as the claim states it",
                    value,
                    &about,
                ));
                d.cert(&cert::verdict(
                    &claim,
                    "er2-equals",
                    r.verdict.as_str(),
                    &[er2, format!("paper:{key}")],
                ));
            }
            // One minimiser claimed, one found (the certified `minimum` lists them all):
            // the rule "u is a minimiser" is then the claim.
            Kind::Minimisers {
                m,
                count,
                u: Some(us),
            } if us.len() == 1 && us[0].degree() <= 2 && count.is_none_or(|k| k == 1) => {
                let Some(min) = self.minimum(d, a, *m)? else {
                    return Ok(());
                };
                let rep = accuracy(&self.file.arrays[a].array)?;
                if rep.by_failures[*m]
                    .minimum
                    .as_ref()
                    .is_none_or(|x| x.minimizers.len() != 1)
                {
                    return Ok(());
                }
                let about = format!("{}:{m}", self.name(a));
                let (ku, ka) = (format!("{claim}.u"), format!("{claim}.alpha"));
                d.cert(&cert::printed(
                    &ku,
                    "sin²α as the claim states it",
                    &us[0].to_string(),
                    &about,
                ));
                d.cert(&cert::printed(
                    &ka,
                    "α in degrees",
                    &crate::numeric::certify::fmt_degrees(
                        &crate::analyses::minimize::alpha_deg_enclosure(&us[0]),
                        6,
                    ),
                    &about,
                ));
                d.cert(&cert::verdict(
                    &claim,
                    "minimiser",
                    r.verdict.as_str(),
                    &[min, format!("paper:{ku}"), format!("paper:{ka}")],
                ));
            }
            Kind::Relation {
                relations,
                valid: Validity::Identically,
            } if relations.names.len() == 1 => {
                let spec = &self.file.arrays[a];
                let e = evaluate(&c.id, spec, relations, &mut self.meter)?.remove(0);
                if matches!(e.validity, Vanishing::Never) {
                    return Ok(());
                }
                let res = self.residual_id(&c.id, a, &e.name);
                let key = claim.clone();
                let about = format!("{}:{}/{}", self.name(a), c.id, e.name);
                // A family's relation as the file writes it; at one angle, its value there.
                let list: Vec<String> = if spec.array.is_parametric() {
                    relations.coefficients[0].clone()
                } else {
                    e.v.iter().map(|x| x.to_string()).collect()
                };
                let refs: Vec<&str> = list.iter().map(String::as_str).collect();
                d.cert(&cert::printed_list(
                    &key,
                    "the relation as the claim states it",
                    &refs,
                    &about,
                ));
                d.cert(&cert::verdict(
                    &claim,
                    "relation",
                    r.verdict.as_str(),
                    &[res, format!("paper:{key}")],
                ));
            }
            _ => {}
        }
        Ok(())
    }
}
