//! Small pieces the checkers share: the paper's formulas read into exact
//! values, minimiser sets, exact evaluation at an optimum.

use super::context::err;
use super::verdict::CheckError;
use crate::algebra::{
    expr::parse_real_alg, parse_alpha, Alpha, Field, RatFunc, RealAlg, Surd, Tower, Q,
};
use crate::analyses::accuracy::as_rational_function;
use crate::analyses::accuracy_report::ByFailures;
use crate::analyses::minimize::alpha_deg;
use serde_json::{json, Value};
use std::cmp::Ordering;

/// A formula of the paper in s, c, u as a rational function of u over Q.
pub fn paper_function(id: &str, text: &str) -> Result<RatFunc<Q>, CheckError> {
    let mut t = Tower::new();
    let x = parse_alpha(text, &mut t).map_err(|e| err(id, e))?;
    as_rational_function(&x, text).map_err(|e| err(id, e))
}

/// A formula of the paper in s, c, u in the tower of an array.
pub fn paper_alpha(id: &str, text: &str, tower: &Tower) -> Result<Alpha<Surd>, CheckError> {
    let mut t = tower.clone();
    parse_alpha(text, &mut t).map_err(|e| err(id, e))
}

/// An exact number of the paper.
pub fn paper_number(id: &str, text: &str) -> Result<RealAlg, CheckError> {
    parse_real_alg(text).map_err(|e| err(id, e))
}

/// The global minimisers of E_R(n,m), or `None` when E_R is constant.
pub fn minimizers(b: &ByFailures) -> Option<Vec<RealAlg>> {
    let m = b.minimum.as_ref()?;
    if m.constant.is_some() {
        None
    } else {
        Some(m.minimizers.clone())
    }
}

/// Whether `u` is among `set`.
pub fn contains(set: &[RealAlg], u: &RealAlg) -> bool {
    set.iter().any(|x| x.cmp(u) == Ordering::Equal)
}

/// JSON of a set of u values with their angles.
pub fn u_json(set: &[RealAlg]) -> Value {
    Value::Array(
        set.iter()
            .map(|u| json!({"u": u.to_string(), "alpha_deg": alpha_deg(u)}))
            .collect(),
    )
}

/// s = √u and c = √(1 − u) for an exact u of degree ≤ 2, in (a clone of) `tower`.
pub fn angle_in(id: &str, u: &RealAlg, tower: &Tower) -> Result<(Tower, Surd, Surd), CheckError> {
    let mut t = tower.clone();
    let us = u.to_surd(&mut t).map_err(|e| err(id, e))?;
    let s = t.sqrt(&us).map_err(|e| err(id, e))?;
    let c = t.sqrt(&(Surd::int(1) - &us)).map_err(|e| err(id, e))?;
    Ok((t, s, c))
}

/// x at (s, c), exactly.
pub fn at(id: &str, x: &Alpha<Surd>, s: &Surd, c: &Surd) -> Result<Surd, CheckError> {
    x.eval_at(s, c).map_err(|e| err(id, e))
}

/// a/b for tower elements, as a claim error on zero.
pub fn ratio(id: &str, a: &Surd, b: &Surd) -> Result<Surd, CheckError> {
    a.div(b).map_err(|e| err(id, e))
}
