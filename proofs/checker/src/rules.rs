//! The verdict rules of §3–§5 and Appendix 1 beyond those of [`crate::check`]:
//! each rule decides its claim from the facts of the certificates the
//! verdict rests on ([`crate::rank`], [`crate::reliability`], [`crate::inverse`]).

use crate::check::{Checker, R};
use serde_json::Value;

/// The verdict by `rule`, or an error for an unknown rule.
pub(crate) fn decide(c: &Checker, rule: &str, deps: &[String]) -> R<&'static str> {
    match rule {
        "tolerance" => crate::rank::tolerance(c, deps),
        "described" => crate::rank::described(c, deps),
        "reliability-equals" => crate::reliability::equals(c, deps),
        "printed-ge" => crate::reliability::printed_ge(c, deps),
        "dominates" => crate::reliability::dominates(c, deps),
        "eq27" => crate::reliability::eq27(c, deps),
        "all-unit" => crate::inverse::all_unit(c, deps),
        "table2" => crate::inverse::table2(c, deps),
        "left-inverse" => crate::inverse::left_inverse(c, deps),
        "counts" => crate::inverse::counts(c, deps),
        "errors" => crate::inverse::errors(c, deps),
        r => Err(format!("unknown rule '{r}'")),
    }
}

/// The printed root among `deps` with field `key`: exactly one.
pub(crate) fn root<'a>(c: &Checker<'a>, deps: &[String], key: &str) -> R<&'a Value> {
    let r: Vec<&Value> = c
        .deps_of(deps, "printed")
        .into_iter()
        .map(|(v, _)| v)
        .filter(|v| v.get(key).is_some())
        .collect();
    crate::check::ensure(
        r.len() == 1,
        format!("one printed root with '{key}' expected"),
    )?;
    Ok(r[0])
}

/// A non-negative integer written as an expression.
pub(crate) fn int(text: &str) -> R<usize> {
    let q = crate::expr::rat(text)?;
    crate::check::ensure(
        q.is_integer() && q >= num_rational::BigRational::from_integer(0.into()),
        format!("'{text}' is not a non-negative integer"),
    )?;
    q.to_integer()
        .try_into()
        .map_err(|_| format!("'{text}' too large"))
}

/// `holds` or `fails`.
pub(crate) fn word(b: bool) -> &'static str {
    if b {
        "holds"
    } else {
        "fails"
    }
}
