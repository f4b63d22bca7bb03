//! The deciders of the claim kinds: each a thin layer over an existing analysis
//! (accuracy, minimize, reliability, parity, fdi), returning a verdict with
//! exact evidence. The searches are in [`super::search`], the lemmas in
//! [`super::lemmas`].

use super::spec::{Ability, ArraySpec, ClaimSpec, ClaimsFile, Kind, Op, Place, Quantity};
use crate::algebra::budget::{alpha_op_cost, surd_op_cost, WorkMeter};
use crate::algebra::unit_sign::{pieces, Piece};
use crate::algebra::{
    expr::eval_poly_q, linear, parse, parse_real_alg, parse_surd, Alpha, Matrix, OrderedField,
    RatFunc, RealAlg, Ring, Surd, Q,
};
use crate::analyses::accuracy::{as_rational_function, er2, set_errors};
use crate::analyses::accuracy_report::{accuracy, fixed_er2, AccuracyReport, FixedEr2};
use crate::analyses::fdi::fdi;
use crate::analyses::minimize::alpha_deg;
use crate::analyses::parity::h_alpha;
use crate::analyses::reliability::{geometric_metered, names, report_for_array};
use crate::array::SensorArray;
use crate::claims::verdict::{ClaimResult, Method, Verdict};
use crate::error::{Error, Result};
use serde_json::{json, Value};
use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::HashMap;
use std::rc::Rc;

/// What deciding one claim about one array gives.
#[derive(Clone, Debug)]
pub struct Outcome {
    /// The verdict.
    pub verdict: Verdict,
    /// How.
    pub method: Method,
    /// One line.
    pub summary: String,
    /// Exact evidence.
    pub evidence: Value,
}

impl Outcome {
    /// An outcome.
    pub fn new(
        verdict: Verdict,
        method: Method,
        summary: impl Into<String>,
        evidence: Value,
    ) -> Outcome {
        Outcome {
            verdict,
            method,
            summary: summary.into(),
            evidence,
        }
    }
}

/// `holds` when every verdict holds, `fails` when every one fails, else `conditional`.
pub fn combine(vs: &[Verdict]) -> Verdict {
    let h = vs.iter().filter(|v| **v == Verdict::Holds).count();
    let f = vs.iter().filter(|v| **v == Verdict::Fails).count();
    if h == vs.len() {
        Verdict::Holds
    } else if f == vs.len() {
        Verdict::Fails
    } else {
        Verdict::Conditional
    }
}

/// A conjunction (`all`): `fails` when some part fails, else `conditional` when some
/// part is conditional, else `holds`.
pub fn conjunction(vs: &[Verdict]) -> Verdict {
    if vs.contains(&Verdict::Fails) {
        Verdict::Fails
    } else if vs.contains(&Verdict::Conditional) {
        Verdict::Conditional
    } else {
        Verdict::Holds
    }
}

/// Decides the claims of one file, with a cache of accuracy reports.
pub struct Decider<'a> {
    /// The file.
    pub file: &'a ClaimsFile,
    reports: RefCell<HashMap<usize, Rc<AccuracyReport>>>,
    /// The work meter of the set analyses of the run (reliability, tolerance, FDI, the
    /// parity-relation kinds),
    /// one for the whole file, naming it in a refusal.
    meter: RefCell<WorkMeter>,
    /// E_R(n,m)² of a fixed array by (array, m), computed once ([`Self::fixed_er2`]).
    fixed_er2s: RefCell<HashMap<(usize, usize), std::result::Result<Surd, String>>>,
}

/// H of a fixed array, over its tower.
pub fn fixed_h(a: &SensorArray) -> Matrix<Surd> {
    a.h.map(|x| x.parts()[0].coeff(0))
}

/// An exact value as a string with its angle-free f64 (for readers).
fn val(x: &RealAlg) -> Value {
    json!({"exact": x.to_string(), "f64": x.to_f64()})
}

fn u_point(u: &RealAlg) -> Value {
    json!({"u": u.to_string(), "alpha_deg": alpha_deg(u)})
}

impl<'a> Decider<'a> {
    /// A decider for `file`.
    pub fn new(file: &'a ClaimsFile) -> Decider<'a> {
        Decider {
            file,
            reports: RefCell::new(HashMap::new()),
            meter: RefCell::new(WorkMeter::default().at(file.path.clone())),
            fixed_er2s: RefCell::new(HashMap::new()),
        }
    }

    /// Charges `count` Gram determinants (and adjugates) of `rows` kept sensors of
    /// array `i` to the run's meter before they are formed ([`WorkMeter::check_rows_gram`]:
    /// a family's as the reliability and the report charge each set's, at the size of the
    /// array's entries, its rows over one denominator: `rows_gram_size`); a refusal names the file, claim `id`, the array and `what`.
    pub fn charge_sets(
        &self,
        id: &str,
        i: usize,
        what: &str,
        rows: usize,
        count: u64,
    ) -> Result<()> {
        let spec = &self.file.arrays[i];
        let mut m = self.meter();
        let size = crate::algebra::budget::rows_gram_size(&spec.array.h);
        for _ in 0..count {
            m.check_rows_gram_at(rows, size)
                .map_err(|why| super::relations::refused(&m, id, &spec.id, what, &why))?;
        }
        Ok(())
    }

    /// Charges det G and adj G of the rows `set` of array `i` to the run's meter before
    /// they are formed, priced at the rows' common denominator
    /// ([`WorkMeter::check_set_gram`]); a refusal names the file, claim `id`, the array
    /// and `what`.
    pub fn charge_set(&self, id: &str, i: usize, what: &str, set: &[usize]) -> Result<()> {
        let spec = &self.file.arrays[i];
        let mut m = self.meter();
        m.check_set_gram(set, &spec.array.h)
            .map_err(|why| super::relations::refused(&m, id, &spec.id, what, &why))
    }

    /// E_R(n,m)² of the fixed array `i`, computed as its accuracy report computes it and
    /// charged to the run's meter as the report charges it
    /// ([`crate::analyses::accuracy_report::fixed_er2`]), once per (array, m); a refusal
    /// names the file, claim `id` and the array. `Ok(Err(why))`: E_R² is undefined.
    pub fn fixed_er2(
        &self,
        id: &str,
        i: usize,
        m: usize,
    ) -> Result<std::result::Result<Surd, String>> {
        if let Some(v) = self.fixed_er2s.borrow().get(&(i, m)) {
            return Ok(v.clone());
        }
        let spec = &self.file.arrays[i];
        let a = &spec.array;
        let what = format!("E_R({},{m})²", a.n());
        let got = fixed_er2(a, m, &mut self.meter())?;
        let v = match got {
            Ok(Some(FixedEr2::Value(v))) => Ok(v),
            Ok(Some(FixedEr2::NeverSpans(sets))) => Err(format!(
                "E_R({},{m}) is undefined: the failure sets {} never span three axes",
                a.n(),
                sets_text(a, &sets)
            )),
            Ok(None) => {
                // Past the sweep (a tower of over 2^16 coordinates): every set by the
                // α-ring route, each det charged first.
                let k = crate::array::failure_sets::binomial_u64(a.n(), m);
                self.charge_sets(id, i, &what, a.n() - m, k)?;
                er2(&fixed_h(a), m).map_err(|e| e.to_string())
            }
            Err(why) => {
                let m = self.meter();
                return Err(super::relations::refused(&m, id, &spec.id, &what, &why));
            }
        };
        self.fixed_er2s.borrow_mut().insert((i, m), v.clone());
        Ok(v)
    }

    /// The work meter of the run's set analyses.
    pub fn meter(&self) -> std::cell::RefMut<'_, WorkMeter> {
        self.meter.borrow_mut()
    }

    /// The input error of claim `id`.
    pub fn bad(&self, id: &str, msg: impl std::fmt::Display) -> Error {
        // Every text of the user's a message quotes ('…') is cut and escaped here.
        let msg = crate::error::cut_quoted(&msg.to_string());
        Error::Input(format!("{}: claim '{id}': {msg}", self.file.path))
    }

    /// The accuracy report of array `i` (exact, with its float cross-check).
    pub fn report(&self, i: usize) -> Result<Rc<AccuracyReport>> {
        if let Some(r) = self.reports.borrow().get(&i) {
            return Ok(r.clone());
        }
        let r = Rc::new(accuracy(&self.file.arrays[i].array)?);
        self.reports.borrow_mut().insert(i, r.clone());
        Ok(r)
    }

    /// Refuses claim `id` (exit 2, with the reason) when it needs the closed form of
    /// E_R(n,m)² of array `i` and that was not formed (past the work budget of exact
    /// analysis): a claim is never decided without it.
    pub fn need_er2(&self, id: &str, i: usize, m: usize) -> Result<()> {
        let r = self.report(i)?;
        match r.by_failures.get(m).and_then(|b| b.er2_skipped.as_ref()) {
            Some(s) => Err(self.bad(
                id,
                format!(
                    "array '{}': E_R({},{m})²: closed form not formed, so the claim cannot be decided: {}",
                    self.file.arrays[i].id,
                    r.sensors.len(),
                    s.why
                ),
            )),
            None => Ok(()),
        }
    }

    /// Decides a claim: one outcome per array, combined.
    pub fn decide(&self, c: &ClaimSpec) -> Result<ClaimResult> {
        let o = self.outcome(c)?;
        Ok(ClaimResult::new(
            &c.id, o.verdict, o.method, o.summary, o.evidence,
        ))
    }

    fn outcome(&self, c: &ClaimSpec) -> Result<Outcome> {
        match &c.kind {
            Kind::All(parts) => {
                let mut outs = Vec::new();
                for p in parts {
                    outs.push((p.id.clone(), self.outcome(p)?));
                }
                let verdict = conjunction(&outs.iter().map(|(_, o)| o.verdict).collect::<Vec<_>>());
                let method = outs
                    .iter()
                    .map(|(_, o)| o.method)
                    .find(|m| *m == Method::Sampled)
                    .unwrap_or(Method::Exact);
                let summary = outs
                    .iter()
                    .map(|(id, o)| {
                        format!(
                            "[{}] {}: {}",
                            id.rsplit('/').next().unwrap_or(id),
                            o.verdict,
                            o.summary
                        )
                    })
                    .collect::<Vec<_>>()
                    .join("; ");
                let evidence = Value::Array(
                    outs.iter()
                        .map(|(id, o)| json!({"part": id, "verdict": o.verdict.as_str(), "summary": o.summary, "evidence": o.evidence}))
                        .collect(),
                );
                Ok(Outcome::new(verdict, method, summary, evidence))
            }
            Kind::LowerBound { .. } => super::search::lower_bound(self, c),
            Kind::Lemma(l) => super::lemmas::decide(self, c, *l),
            _ => {
                let mut outs = Vec::new();
                for &i in &c.arrays {
                    outs.push((i, self.one(c, i)?));
                }
                if outs.len() == 1 {
                    let (i, mut o) = outs.pop().expect("one");
                    if let Value::Object(m) = &mut o.evidence {
                        m.insert(
                            "array".into(),
                            Value::String(self.file.arrays[i].id.clone()),
                        );
                    }
                    return Ok(o);
                }
                let verdict = combine(&outs.iter().map(|(_, o)| o.verdict).collect::<Vec<_>>());
                let method = outs
                    .iter()
                    .map(|(_, o)| o.method)
                    .next()
                    .unwrap_or(Method::Exact);
                let summary = outs
                    .iter()
                    .map(|(i, o)| format!("{}: {}", self.file.arrays[*i].id, o.summary))
                    .collect::<Vec<_>>()
                    .join("; ");
                let evidence = Value::Array(
                    outs.iter()
                        .map(|(i, o)| json!({"array": self.file.arrays[*i].id, "verdict": o.verdict.as_str(), "evidence": o.evidence}))
                        .collect(),
                );
                Ok(Outcome::new(verdict, method, summary, evidence))
            }
        }
    }

    fn one(&self, c: &ClaimSpec, i: usize) -> Result<Outcome> {
        let a = &self.file.arrays[i];
        match &c.kind {
            Kind::Compare {
                quantity,
                op,
                value,
                place,
            } => self.compare(c, i, quantity, *op, value, place),
            Kind::Minimisers { m, count, u } => self.minimisers(c, i, *m, *count, u.as_deref()),
            Kind::Tolerates(k) => tolerates(a, *k, &mut self.meter.borrow_mut(), |why| {
                self.bad(&c.id, why)
            }),
            Kind::Reliability { polynomial, mttf } => {
                self.reliability(c, a, polynomial.as_deref(), mttf.as_deref())
            }
            Kind::ParityDimension(d) => {
                parity_dimension(&c.id, a, *d, &mut self.meter.borrow_mut())
            }
            Kind::Relation { relations, valid } => {
                super::relations::relation(&c.id, a, relations, valid, &mut self.meter.borrow_mut())
            }
            Kind::ParitySpan(relations) => {
                super::relations::parity_span(&c.id, a, relations, &mut self.meter.borrow_mut())
            }
            Kind::Moves {
                relations,
                failed,
                moves,
            } => super::relations::moves(
                &c.id,
                a,
                relations,
                failed,
                moves,
                &mut self.meter.borrow_mut(),
            ),
            Kind::Fdi {
                removed,
                k,
                detected,
                isolated,
            } => fdi_claim(
                &c.id,
                a,
                removed,
                *k,
                (*detected, *isolated),
                &mut self.meter.borrow_mut(),
            ),
            Kind::Optimal {
                objective,
                starts,
                seed,
            } => super::search::optimal(self, c, i, *objective, *starts, *seed),
            Kind::LowerBound { .. } | Kind::Lemma(_) | Kind::All(_) => {
                unreachable!("decided above")
            }
        }
    }

    /// The quantity of a family as a rational function of u (`Err` text: why undefined).
    fn family_value(
        &self,
        id: &str,
        i: usize,
        q: &Quantity,
    ) -> Result<std::result::Result<RatFunc<Q>, String>> {
        let a = &self.file.arrays[i].array;
        match q {
            Quantity::Er2(m) => {
                let r = self.report(i)?;
                let b = &r.by_failures[*m];
                if b.er2.is_none() && b.er2_tower.is_some() {
                    // Not undefined: E_R² exists, with coefficients beyond Q (the tower or
                    // the α-field); a claim about it is not decided here (exit 2).
                    return Err(self.bad(
                        id,
                        format!(
                            "E_R({},{m})² of this array has coefficients beyond Q (in the tower or \
                             depending on the signs of sin α and cos α): claims about it are \
                             decided only where E_R² is a rational function of u",
                            a.n()
                        ),
                    ));
                }
                Ok(b.er2.clone().ok_or_else(|| {
                    format!(
                        "E_R({},{m}) is undefined: the failure sets {} never span three axes",
                        a.n(),
                        sets_text(a, &b.never_spanning)
                    )
                }))
            }
            Quantity::Et2(f) | Quantity::Ex2(_, f) => match self
                .charge_sets(id, i, &quantity_text(a, q), a.n() - f.len(), 1)
                .map(|()| set_errors(&a.h, f))?
            {
                Err(e) => Ok(Err(e.to_string())),
                Ok(s) => {
                    let x = match q {
                        Quantity::Ex2(k, _) => &s.ex2[*k],
                        _ => &s.et2,
                    };
                    // Beyond Q (the tower, or the signs of s and c): not decided here,
                    // as for E_R² (exit 2, not a defect).
                    let f = as_rational_function(x, &quantity_text(a, q))
                        .map_err(|e| self.bad(id, format!("{e}: claims about it are decided only where it is a rational function of u")))?;
                    Ok(Ok(f))
                }
            },
        }
    }

    /// The quantity of a fixed array (`Err` text: why undefined), each exact step
    /// charged to the run's meter before it runs ([`Self::fixed_er2`],
    /// [`Self::charge_sets`]).
    fn fixed_value(
        &self,
        id: &str,
        i: usize,
        q: &Quantity,
    ) -> Result<std::result::Result<Surd, String>> {
        let a = &self.file.arrays[i].array;
        let set = |f: &[usize]| -> Result<_> {
            self.charge_sets(id, i, &quantity_text(a, q), a.n() - f.len(), 1)?;
            Ok(set_errors(&fixed_h(a), f).map_err(|e| e.to_string()))
        };
        Ok(match q {
            Quantity::Er2(m) => return self.fixed_er2(id, i, *m),
            Quantity::Et2(f) => set(f)?.map(|s| s.et2),
            Quantity::Ex2(k, f) => set(f)?.map(|s| s.ex2[*k].clone()),
        })
    }

    fn compare(
        &self,
        c: &ClaimSpec,
        i: usize,
        q: &Quantity,
        op: Op,
        value: &str,
        place: &Place,
    ) -> Result<Outcome> {
        let spec = &self.file.arrays[i];
        let a = &spec.array;
        let what = quantity_text(a, q);
        let undefined = |why: String| {
            Outcome::new(
                Verdict::Fails,
                Method::Exact,
                why.clone(),
                json!({"quantity": what, "undefined": why}),
            )
        };
        if !a.is_parametric() {
            let lhs = match self.fixed_value(&c.id, i, q)? {
                Ok(x) => x,
                Err(e) => return Ok(undefined(e)),
            };
            let mut t = a.tower.clone();
            let rhs = parse_surd(value, &mut t).map_err(|e| {
                self.bad(
                    &c.id,
                    format!("value '{value}' for a fixed array (a number): {e}"),
                )
            })?;
            let sign = (lhs.clone() - &rhs).signum();
            let ok = op.holds(sign);
            return Ok(Outcome::new(
                Verdict::from_bool(ok),
                Method::Exact,
                format!(
                    "{what} = {lhs} {} {value}: {}",
                    rel_word(sign),
                    if ok { "as claimed" } else { "not as claimed" }
                ),
                json!({"quantity": what, "value": lhs.to_string(), "value_f64": crate::algebra::ToF64::to_f64(&lhs), "claimed": format!("{} {value}", op.as_str()), "sign_of_difference": sign, "at": at_text(spec)}),
            ));
        }
        if let Quantity::Er2(m) = q {
            self.need_er2(&c.id, i, *m)?;
        }
        if let Place::Minimiser(m) = place {
            self.need_er2(&c.id, i, *m)?;
        }
        let lhs = match self.family_value(&c.id, i, q)? {
            Ok(f) => f,
            Err(e) => return Ok(undefined(e)),
        };
        let rhs = crate::claims::support::paper_function(&c.id, value)
            .map_err(|e| self.bad(&c.id, format!("value '{value}': {}", e.message)))?;
        let d = lhs.clone() - &rhs;
        match place {
            Place::Minimiser(m) => {
                let r = self.report(i)?;
                let Some(min) = r.by_failures[*m]
                    .minimum
                    .as_ref()
                    .filter(|x| x.constant.is_none() && !x.minimizers.is_empty())
                else {
                    return Ok(undefined(format!(
                        "E_R({},{m}) has no interior minimiser over α",
                        a.n()
                    )));
                };
                let mut rows = Vec::new();
                let mut vs = Vec::new();
                for u in &min.minimizers {
                    let x = u.eval_ratfunc(&lhs)?;
                    let y = u.eval_ratfunc(&rhs)?;
                    let sign = ord_sign(x.cmp(&y));
                    vs.push(Verdict::from_bool(op.holds(sign)));
                    rows.push(json!({"u": u.to_string(), "alpha_deg": alpha_deg(u), "value": val(&x), "claimed": format!("{} {}", op.as_str(), y), "sign_of_difference": sign}));
                }
                let v = combine(&vs);
                Ok(Outcome::new(
                    v,
                    Method::ExactFloat,
                    format!(
                        "at the {} minimiser(s) of E_R({},{m})², {what} {}",
                        rows.len(),
                        a.n(),
                        verdict_word(v, op, value)
                    ),
                    json!({"quantity": what, "function": lhs.fmt_var("u"), "at_minimisers": rows}),
                ))
            }
            Place::Identically if op == Op::Eq => {
                if d.is_zero() {
                    return Ok(Outcome::new(
                        Verdict::Holds,
                        Method::ExactFloat,
                        format!("{what} = {} identically in α", lhs.fmt_var("u")),
                        json!({"quantity": what, "function": lhs.fmt_var("u"), "claimed": rhs.fmt_var("u"), "difference": "0"}),
                    ));
                }
                let eq_at: Vec<Value> = pieces(&d)?
                    .iter()
                    .filter_map(|p| match p {
                        Piece::Zero(u) => Some(u_point(u)),
                        _ => None,
                    })
                    .collect();
                Ok(Outcome::new(
                    Verdict::Fails,
                    Method::ExactFloat,
                    format!(
                        "{what} = {}, not {} (equal at {} angle(s) only)",
                        lhs.fmt_var("u"),
                        rhs.fmt_var("u"),
                        eq_at.len()
                    ),
                    json!({"quantity": what, "function": lhs.fmt_var("u"), "claimed": rhs.fmt_var("u"), "difference": d.fmt_var("u"), "equal_only_at": eq_at}),
                ))
            }
            Place::Identically => {
                let ps = pieces(&d)?;
                let mut truth = Vec::new();
                let mut failing = Vec::new();
                let mut undefined_at = Vec::new();
                for p in &ps {
                    match p {
                        Piece::Open { lo, hi, sign } => {
                            let ok = op.holds(*sign);
                            truth.push(ok);
                            if !ok {
                                failing.push(json!({"u_from": lo.as_ref().map_or("0".to_string(), |x| x.to_string()), "u_to": hi.as_ref().map_or("1".to_string(), |x| x.to_string()), "sign_of_difference": sign}));
                            }
                        }
                        Piece::Zero(u) => {
                            let ok = op.holds(0);
                            truth.push(ok);
                            if !ok {
                                failing.push(json!({"at": u_point(u), "sign_of_difference": 0}));
                            }
                        }
                        Piece::Pole(u) => undefined_at.push(u_point(u)),
                    }
                }
                let t = truth.iter().filter(|x| **x).count();
                let v = Verdict::from_cases(t, truth.len() - t);
                let summary = match v {
                    Verdict::Holds => format!("{what} {} {value} for every α in (0°, 90°){}", op.as_str(), if undefined_at.is_empty() { String::new() } else { format!(" where it is defined ({} singular angle(s))", undefined_at.len()) }),
                    Verdict::Fails => format!("{what} {} {value} for no α", op.as_str()),
                    Verdict::Conditional => format!("{what} {} {value} except on {} piece(s) of (0°, 90°), named in the evidence", op.as_str(), failing.len()),
                };
                Ok(Outcome::new(
                    v,
                    Method::ExactFloat,
                    summary,
                    json!({"quantity": what, "function": lhs.fmt_var("u"), "claimed": format!("{} {}", op.as_str(), rhs.fmt_var("u")), "difference": d.fmt_var("u"), "exceptions": failing, "undefined_at": undefined_at}),
                ))
            }
        }
    }

    fn minimisers(
        &self,
        c: &ClaimSpec,
        i: usize,
        m: usize,
        count: Option<usize>,
        u: Option<&[RealAlg]>,
    ) -> Result<Outcome> {
        self.need_er2(&c.id, i, m)?;
        let a = &self.file.arrays[i].array;
        let r = self.report(i)?;
        let b = &r.by_failures[m];
        let found: Vec<RealAlg> = crate::claims::support::minimizers(b).unwrap_or_default();
        let mut ok = true;
        if let Some(k) = count {
            ok &= found.len() == k;
        }
        if let Some(us) = u {
            ok &= us.len() == found.len()
                && us
                    .iter()
                    .all(|x| crate::claims::support::contains(&found, x));
        }
        let shown: Vec<String> = found.iter().map(|x| x.to_string()).collect();
        Ok(Outcome::new(
            Verdict::from_bool(ok),
            Method::ExactFloat,
            format!(
                "E_R({},{m})² has {} global minimiser(s) in (0°, 90°): u = {}",
                a.n(),
                found.len(),
                if shown.is_empty() {
                    "none".into()
                } else {
                    shown.join(", ")
                }
            ),
            json!({"m": m, "er2": b.er2.as_ref().map(|f| f.fmt_var("u")), "minimisers": crate::claims::support::u_json(&found), "claimed_count": count, "claimed_u": u.map(|x| x.iter().map(|y| y.to_string()).collect::<Vec<_>>())}),
        ))
    }

    fn reliability(
        &self,
        c: &ClaimSpec,
        a: &ArraySpec,
        polynomial: Option<&str>,
        mttf: Option<&str>,
    ) -> Result<Outcome> {
        let r = report_for_array(&a.array, &mut self.meter.borrow_mut())?;
        if let Some(skip) = &r.geometric.angles_skipped {
            return Err(self.bad(&c.id, format!("array '{}': {}", a.id, skip.text())));
        }
        let mut ok = true;
        let mut ev = serde_json::Map::new();
        ev.insert(
            "polynomial".into(),
            Value::String(r.polynomial.fmt_var("R")),
        );
        ev.insert("mttf".into(), Value::String(r.mttf.to_string()));
        ev.insert("rank_exceptions".into(), Value::Array(r.geometric.exceptions.iter().map(|e| json!({"u": e.u.to_string(), "alpha_deg": e.alpha_deg, "polynomial": e.polynomial.fmt_var("R")})).collect()));
        if let Some(p) = polynomial {
            let e = parse(p).map_err(|e| self.bad(&c.id, e))?;
            let claimed = eval_poly_q(&e, "R")
                .map_err(|e| self.bad(&c.id, format!("polynomial '{p}': {e}")))?;
            let same = claimed == r.polynomial;
            ok &= same;
            ev.insert(
                "claimed_polynomial".into(),
                Value::String(claimed.fmt_var("R")),
            );
            ev.insert("polynomial_equal".into(), Value::Bool(same));
        }
        if let Some(t) = mttf {
            let claimed =
                parse_real_alg(t).map_err(|e| self.bad(&c.id, format!("mttf '{t}': {e}")))?;
            let same = claimed.cmp(&RealAlg::from_rational(&r.mttf.0)) == Ordering::Equal;
            ok &= same;
            ev.insert("claimed_mttf".into(), Value::String(claimed.to_string()));
            ev.insert("mttf_equal".into(), Value::Bool(same));
        }
        // A family's polynomial is that of generic α; at a rank exception it is another.
        let v = match (ok, r.geometric.exceptions.is_empty()) {
            (false, _) => Verdict::Fails,
            (true, true) => Verdict::Holds,
            (true, false) => Verdict::Conditional,
        };
        Ok(Outcome::new(
            v,
            Method::Exact,
            format!(
                "P(R) = {}, MTTF = {} t0 (exact rank of every set of kept sensors){}",
                r.polynomial.fmt_var("R"),
                r.mttf,
                if r.geometric.exceptions.is_empty() {
                    String::new()
                } else {
                    format!(
                        "; not at {} angle(s) where a tolerated set loses rank",
                        r.geometric.exceptions.len()
                    )
                }
            ),
            Value::Object(ev),
        ))
    }
}

fn ord_sign(o: Ordering) -> i32 {
    match o {
        Ordering::Less => -1,
        Ordering::Equal => 0,
        Ordering::Greater => 1,
    }
}

fn rel_word(sign: i32) -> &'static str {
    match sign {
        s if s < 0 => "<",
        0 => "=",
        _ => ">",
    }
}

fn verdict_word(v: Verdict, op: Op, value: &str) -> String {
    match v {
        Verdict::Holds => format!("{} {value} at every one", op.as_str()),
        Verdict::Fails => format!("{} {value} at none", op.as_str()),
        Verdict::Conditional => format!("{} {value} at some only", op.as_str()),
    }
}

fn at_text(a: &ArraySpec) -> String {
    match &a.u {
        Some(u) => format!(
            "u = {u} (α = {}°)",
            crate::numeric::certify::fmt_degrees(
                &crate::analyses::minimize::alpha_deg_enclosure(u),
                4
            )
        ),
        None => "fixed array".into(),
    }
}

/// Sets of sensors by name.
fn sets_text(a: &SensorArray, sets: &[Vec<usize>]) -> String {
    sets.iter()
        .map(|s| format!("{{{}}}", names(a, s)))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The quantity in words.
pub fn quantity_text(a: &SensorArray, q: &Quantity) -> String {
    let without = |f: &[usize]| {
        if f.is_empty() {
            String::new()
        } else {
            format!(" without {}", names(a, f))
        }
    };
    match q {
        Quantity::Er2(m) => format!("E_R({},{m})²", a.n()),
        Quantity::Et2(f) => format!("E_T²{}", without(f)),
        Quantity::Ex2(k, f) => format!("E_x{}²{}", k + 1, without(f)),
    }
}

/// Every set of k failures leaves three spanning axes: for every α, except at the
/// exceptional angles, or not (the exact rank of every set of kept sensors); refused
/// (`bad`, exit 2) when the angles were not sought (past the work budget).
pub fn tolerates(
    a: &ArraySpec,
    k: usize,
    meter: &mut WorkMeter,
    bad: impl Fn(String) -> Error,
) -> Result<Outcome> {
    let g = geometric_metered(&a.array, meter)?;
    if let Some(skip) = &g.angles_skipped {
        return Err(bad(format!("array '{}': {}", a.id, skip.text())));
    }
    let sets: Vec<_> = g.sets.iter().filter(|s| s.failed.len() == k).collect();
    let never: Vec<String> = sets
        .iter()
        .filter(|s| !s.spans)
        .map(|s| names(&a.array, &s.failed))
        .collect();
    let mut at: Vec<(RealAlg, String)> = Vec::new();
    for s in sets.iter().filter(|s| s.spans) {
        for u in &s.singular_u {
            at.push((u.clone(), names(&a.array, &s.failed)));
        }
    }
    at.sort_by(|x, y| x.0.cmp(&y.0));
    let exceptions: Vec<Value> = at
        .iter()
        .map(|(u, f)| json!({"u": u.to_string(), "alpha_deg": alpha_deg(u), "failed": f}))
        .collect();
    let (v, summary) = if !never.is_empty() {
        (
            Verdict::Fails,
            format!(
                "{} set(s) of {k} failures never leave three spanning axes, e.g. {{{}}}",
                never.len(),
                never[0]
            ),
        )
    } else if !at.is_empty() {
        (Verdict::Conditional, format!("every set of {k} failures leaves three spanning axes except at {} exceptional angle(s)", at.len()))
    } else {
        (
            Verdict::Holds,
            format!(
                "every one of the {} sets of {k} failures leaves three spanning axes{}",
                sets.len(),
                if a.array.is_parametric() {
                    ", for every α"
                } else {
                    ""
                }
            ),
        )
    };
    Ok(Outcome::new(
        v,
        Method::Exact,
        summary,
        json!({"k": k, "sets": sets.len(), "never_spanning": never, "exceptions": exceptions}),
    ))
}

/// n − rank H, at generic α for a family; the rank charged to `meter` before it is
/// computed, as a row reduction of H ([`WorkMeter::check_h_rank`]: a fixed
/// array's H priced as constant α-field entries).
pub fn parity_dimension(
    claim: &str,
    a: &ArraySpec,
    claimed: usize,
    meter: &mut WorkMeter,
) -> Result<Outcome> {
    let n = a.array.n();
    let h = h_alpha(&a.array);
    super::relations::charge_h_rank(claim, &a.id, "H", &h, meter)?;
    let rank = if a.array.is_parametric() {
        linear::rank(&h)
    } else {
        linear::rank(&fixed_h(&a.array))
    };
    let d = n - rank;
    Ok(Outcome::new(
        Verdict::from_bool(d == claimed),
        Method::Exact,
        format!("n − rank H = {n} − {rank} = {d}"),
        json!({"n": n, "rank": rank, "dimension": d, "claimed": claimed}),
    ))
}

/// The rows of an exact parity matrix V (V H = 0), over α-functions for a family, and
/// the detection and isolation of k = 1 … `k` from them: the null space of Hᵀ charged
/// to `meter` before it is formed, as a row reduction of H
/// ([`super::relations::charge_h_rank`]; a
/// fixed array's H priced as constant α-field entries), then the detection and
/// isolation from V's entries ([`WorkMeter::check_fdi`]); a refusal names the file,
/// claim `claim` and the array.
fn fdi_rows(
    claim: &str,
    a: &SensorArray,
    k: usize,
    meter: &mut WorkMeter,
) -> Result<Vec<crate::analyses::fdi::FdiRow>> {
    const WHAT: &str = "the exact detection and isolation";
    let sizes: Vec<(usize, u64)> = (1..=k)
        .map(|j| (j, crate::array::failure_sets::binomial_u64(a.n(), j)))
        .collect();
    let refuse =
        |m: &WorkMeter, why: String| super::relations::refused(m, claim, &a.name, WHAT, &why);
    let ht: Matrix<Alpha<Surd>> = h_alpha(a).transpose();
    super::relations::charge_h_rank(
        claim,
        &a.name,
        "Hᵀ (its null space, the parity matrix)",
        &ht,
        meter,
    )?;
    if a.is_parametric() {
        let v = linear::nullspace(&ht);
        let cost = v.iter().flatten().map(alpha_op_cost).fold(1.0, f64::max);
        meter
            .check_fdi(a.n(), &sizes, cost)
            .map_err(|why| refuse(meter, why))?;
        Ok(fdi(&v, a.n(), k))
    } else {
        let h = fixed_h(a);
        let v = linear::nullspace(&h.transpose());
        let cost = v.iter().flatten().map(surd_op_cost).fold(1.0, f64::max);
        meter
            .check_fdi(a.n(), &sizes, cost)
            .map_err(|why| refuse(meter, why))?;
        Ok(fdi(&v, a.n(), k))
    }
}

/// Detection and isolation of k failures decided exactly (`analyses::fdi`), at generic α
/// for a family, charged to `meter` (the null space of Hᵀ by
/// [`WorkMeter::check_h_rank`], then [`WorkMeter::check_fdi`]) for claim `claim`.
pub fn fdi_ability(
    claim: &str,
    a: &SensorArray,
    k: usize,
    meter: &mut WorkMeter,
) -> Result<crate::analyses::fdi::FdiRow> {
    Ok(fdi_rows(claim, a, k, meter)?.pop().expect("k ≥ 1 rows"))
}

/// The array left when the sensors `removed` have failed and been taken out.
fn without(a: &SensorArray, removed: &[usize]) -> SensorArray {
    let keep = crate::array::failure_sets::survivors(a.n(), removed);
    SensorArray {
        name: a.name.clone(),
        sensors: keep.iter().map(|&i| a.sensors[i].clone()).collect(),
        h: a.h.select_rows(&keep),
        tower: a.tower.clone(),
    }
}

fn fdi_claim(
    claim: &str,
    spec: &ArraySpec,
    removed: &[usize],
    k: usize,
    (detected, isolated): (Option<Ability>, Option<Ability>),
    meter: &mut WorkMeter,
) -> Result<Outcome> {
    let owned;
    let a = if removed.is_empty() {
        spec
    } else {
        owned = ArraySpec {
            array: without(&spec.array, removed),
            ..spec.clone()
        };
        &owned
    };
    let row = fdi_ability(claim, &a.array, k, meter)?;
    let judge = |claimed: Option<Ability>, got: Ability| -> Option<Verdict> {
        claimed.map(|c| {
            if c == got {
                Verdict::Holds
            } else if c == Ability::Yes && got == Ability::Conditional {
                Verdict::Conditional
            } else {
                Verdict::Fails
            }
        })
    };
    let vs: Vec<Verdict> = [judge(detected, row.detected), judge(isolated, row.isolated)]
        .into_iter()
        .flatten()
        .collect();
    let v = if vs.contains(&Verdict::Fails) {
        Verdict::Fails
    } else {
        combine(&vs)
    };
    let unseen: Vec<Value> = row.unseen.iter().take(6).map(|u| json!({"sensors": names(&a.array, &u.sensors), "all": u.all, "directions": u.directions})).collect();
    let confused: Vec<Value> = row.confused.iter().take(6).map(|c| json!({"sensors": names(&a.array, &c.set), "other": names(&a.array, &c.other), "all": c.all, "kernel_basis": c.pairs.iter().map(|(f, g)| json!({"fault": f, "other_fault": g})).collect::<Vec<_>>()})).collect();
    let mut out = Outcome::new(
        v,
        Method::Exact,
        format!(
            "{}k = {k}: detected {}, isolated {}{} ({} set(s) with unseen faults, {} confused pair(s) of sets)",
            if removed.is_empty() { String::new() } else { format!("after removing {}: ", names(&spec.array, removed)) },
            row.detected.as_str(),
            row.isolated.as_str(),
            if a.array.is_parametric() { " at generic α" } else { "" },
            row.unseen.len(),
            row.confused.len()
        ),
        json!({"k": k, "detected": row.detected.as_str(), "isolated": row.isolated.as_str(), "claimed_detected": detected.map(|x| x.as_str()), "claimed_isolated": isolated.map(|x| x.as_str()), "unseen_faults": unseen, "confused_faults": confused, "confused_count": row.confused.len()}),
    );
    if let (false, Value::Object(m)) = (removed.is_empty(), &mut out.evidence) {
        m.insert(
            "removed_first".into(),
            Value::String(names(&spec.array, removed)),
        );
    }
    Ok(out)
}

/// E_T² of every single-failure set of a fixed array, exactly.
pub fn one_failure_values(h: &Matrix<Surd>) -> crate::algebra::Result<Vec<Surd>> {
    (0..h.rows())
        .map(|j| set_errors(h, &[j]).map(|s| s.et2))
        .collect()
}

/// Whether G = HᵀH equals (n/3)·I exactly (a tight frame), for a fixed array.
pub fn is_tight(h: &Matrix<Surd>) -> bool {
    let g = h.gram();
    let c = Surd::frac(h.rows() as i64, 3);
    (0..3).all(|i| (0..3).all(|j| g.get(i, j) == &if i == j { c.clone() } else { Surd::zero() }))
}

/// A Field helper: q as a Surd.
pub fn surd_q(q: &Q) -> Surd {
    Surd::Rat(q.0.clone())
}
