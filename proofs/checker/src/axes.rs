//! The `axes` roots: the matrix H of an array, which the checker builds
//! itself.
//!
//! - A user's array (a claims file, the later literature) gives its `rows`:
//!   H is those rows, every component given.
//! - A system of the paper gives what the paper states (`stated`): per
//!   sensor and body axis either the printed expression with its source
//!   (`eq (13)`, the prose of §3.2.2, a figure) or `null` where the
//!   equations are silent; the constants the expressions use (`constants`,
//!   each with what it means, `cos β` …, and its value) and the angle they
//!   are of (`angle`: `degrees`); and the equal-dot-product constraint the
//!   paper states (`equal_dots`: eq (8) or (12) and its pairs).
//!
//! From a stated root the checker (1) checks each constant's value: with
//! β = 360°/k (k = 5, 6, 7) cos β is the x of (0, 1) with T_k(x) = 1 (then
//! 0° < β < 90° and 0° < kβ < 630°, so kβ = 360°), sin β = √(1 − x²),
//! cos(β/2) = √((1 + x)/2), sin(β/2) = √((1 − x)/2); (2) parses every
//! stated expression with those constants; (3) fixes each silent component
//! of a row by unit length: 1 − Σ given² must be 0 identically in α, and
//! then the silent components are 0; (4) checks that the dot products of
//! the equal-dots pairs are one function of α. Anything else is refused.

use crate::check::{ensure, matrix, names, s, same_alpha, strs, R};
use crate::expr;
use crate::ring::{Alpha, Frac, Mat};
use crate::tower::{sqrt, Num};
use num_rational::BigRational as Q;
use num_traits::{ToPrimitive, Zero};
use serde_json::Value;

/// H and which of its components the root gives (the others are solved).
pub(crate) struct Built {
    pub sensors: Vec<String>,
    pub h: Mat,
    pub given: Vec<[bool; 3]>,
}

/// Builds H from an `axes` root (module doc).
pub(crate) fn build(v: &Value) -> R<Built> {
    let sensors = names(&v["sensors"])?;
    if v.get("stated").is_none() {
        let h = matrix(&v["rows"])?;
        ensure(h.len() == sensors.len(), "one row per sensor expected")?;
        ensure(h.iter().all(|r| r.len() == 3), "three columns expected")?;
        let given = vec![[true; 3]; h.len()];
        return Ok(Built { sensors, h, given });
    }
    ensure(
        v.get("rows").is_none(),
        "a root gives rows or stated, not both",
    )?;
    let consts = constants(v)?;
    let stated = v["stated"].as_array().ok_or("stated: a list expected")?;
    ensure(
        stated.len() == sensors.len(),
        "one stated row per sensor expected",
    )?;
    let (mut h, mut given) = (Vec::new(), Vec::new());
    for (row, name) in stated.iter().zip(&sensors) {
        let row = row.as_array().ok_or("a stated row: a list expected")?;
        ensure(row.len() == 3, "three components per sensor expected")?;
        let (mut out, mut g) = (Vec::new(), [false; 3]);
        let mut rest = Alpha::int(1);
        for (k, x) in row.iter().enumerate() {
            if x.is_null() {
                out.push(Alpha::default());
                continue;
            }
            ensure(
                !s(x, "source")?.is_empty(),
                "a stated component without its source",
            )?;
            let e = expr::frac_with(s(x, "expr")?, &consts)?
                .whole()
                .ok_or_else(|| format!("{name}: x{} is not a polynomial in s, c", k + 1))?;
            rest = rest.sub(&e.mul(&e));
            out.push(e);
            g[k] = true;
        }
        if g.contains(&false) {
            ensure(
                rest.is_zero()?,
                format!("sensor {name}: a silent component is not fixed by unit length (1 − Σ given² ≠ 0)"),
            )?;
        }
        h.push(out);
        given.push(g);
    }
    if let Some(eq) = v.get("equal_dots").filter(|e| !e.is_null()) {
        let idx = |x: &str| {
            sensors
                .iter()
                .position(|y| y == x)
                .ok_or(format!("no sensor '{x}'"))
        };
        let mut dots: Vec<Alpha> = Vec::new();
        for pair in eq["pairs"].as_array().ok_or("equal_dots: pairs expected")? {
            let ab = strs(pair)?;
            ensure(ab.len() == 2, "a pair expected")?;
            let (i, j) = (idx(&ab[0])?, idx(&ab[1])?);
            dots.push((0..3).fold(Alpha::default(), |a, k| a.add(&h[i][k].mul(&h[j][k]))));
        }
        ensure(dots.len() >= 2, "equal_dots: two pairs or more expected")?;
        for d in &dots[1..] {
            ensure(
                same_alpha(d, &dots[0])?,
                "the stated components do not satisfy the equal dot products",
            )?;
        }
    }
    Ok(Built { sensors, h, given })
}

/// T_k(x) by T₀ = 1, T₁ = x, T_(j+1) = 2x·T_j − T_(j−1): cos kβ for x = cos β.
fn chebyshev(k: usize, x: &Num) -> Num {
    let (mut a, mut b) = (Num::int(1), x.clone());
    for _ in 1..k {
        let c = x.scale(&Q::from_integer(2.into())).mul(&b).sub(&a);
        a = b;
        b = c;
    }
    if k == 0 {
        a
    } else {
        b
    }
}

/// Whether x = cos β for β = `degrees` (module doc); an error when β is not
/// 360°/k with k = 5, 6, 7.
pub(crate) fn is_cos_of(x: &Num, degrees: &str) -> R<bool> {
    let d = expr::rat(degrees)?;
    ensure(d > Q::zero(), "β ≤ 0°")?;
    let k = Q::from_integer(360.into()) / d;
    let k = k
        .is_integer()
        .then(|| k.to_integer().to_usize())
        .flatten()
        .filter(|k| (5..=7).contains(k))
        .ok_or("β is not 360°/k with k = 5, 6, 7: not decided here")?;
    Ok(x.sign()? > 0
        && x.sub(&Num::int(1)).sign()? < 0
        && chebyshev(k, x).sub(&Num::int(1)).is_zero()?)
}

/// The constants of a stated root, each value checked against its meaning.
fn constants(v: &Value) -> R<Vec<(String, Frac)>> {
    let Some(list) = v.get("constants").and_then(|c| c.as_array()) else {
        return Ok(Vec::new());
    };
    let degrees = s(&v["angle"], "degrees")?;
    let value = |c: &Value| expr::num(s(c, "value")?);
    let cos = list
        .iter()
        .find(|c| c["means"] == "cos β")
        .ok_or("no constant means cos β")?;
    let x = value(cos)?;
    ensure(
        is_cos_of(&x, degrees)?,
        format!("cos β is not cos {degrees}°"),
    )?;
    let one = Num::int(1);
    let half = Q::new(1.into(), 2.into());
    let mut out: Vec<(String, Frac)> = Vec::new();
    for c in list {
        let (name, means) = (s(c, "name")?, s(c, "means")?);
        ensure(
            !out.iter().any(|(n, _)| n == name) && !["u", "R", "s", "c", "sqrt"].contains(&name),
            format!("constant {name} twice, or a name of the syntax"),
        )?;
        let want = match means {
            "cos β" => x.clone(),
            "sin β" => sqrt(&one.sub(&x.mul(&x)))?,
            "cos(β/2)" => sqrt(&one.add(&x).scale(&half))?,
            "sin(β/2)" => sqrt(&one.sub(&x).scale(&half))?,
            m => return Err(format!("unknown meaning '{m}'")),
        };
        let got = value(c)?;
        ensure(
            got.sub(&want).is_zero()?,
            format!("{name} is not {means} at β = {degrees}°"),
        )?;
        out.push((name.to_string(), Frac::of(Alpha::num(got))));
    }
    Ok(out)
}

/// The components of a built H as `SENSOR:xK`, given ones first, then solved.
pub(crate) fn components(b: &Built) -> (Vec<String>, Vec<String>) {
    let (mut given, mut solved) = (Vec::new(), Vec::new());
    for (name, g) in b.sensors.iter().zip(&b.given) {
        for (k, x) in g.iter().enumerate() {
            let c = format!("{name}:x{}", k + 1);
            if *x {
                given.push(c);
            } else {
                solved.push(c);
            }
        }
    }
    (given, solved)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn num(t: &str) -> Num {
        expr::num(t).expect("parses")
    }

    #[test]
    fn cos_72_is_told_from_cos_144_and_cos_60() {
        assert!(is_cos_of(&num("(sqrt(5)-1)/4"), "72").expect("decided"));
        // cos 144° also has T_5 = 1, but is negative
        assert!(!is_cos_of(&num("(-1-sqrt(5))/4"), "72").expect("decided"));
        assert!(!is_cos_of(&num("1/2"), "72").expect("decided"));
        assert!(is_cos_of(&num("1/2"), "60").expect("decided"));
        assert!(is_cos_of(&num("1/2"), "45").is_err());
    }

    #[test]
    fn a_silent_component_is_solved_only_when_unit_length_forces_zero() {
        let root = |x3: &str| {
            serde_json::json!({"sensors": ["a"], "stated": [[{"expr": "s", "source": "t"}, null,
                {"expr": x3, "source": "t"}]]})
        };
        let b = build(&root("c")).expect("s² + c² = 1");
        assert_eq!(components(&b).1, vec!["a:x2".to_string()]);
        assert!(b.h[0][1].is_zero().expect("decided"));
        let e = build(&root("c/2")).err().expect("refused");
        assert!(e.contains("not fixed by unit length"), "{e}");
    }
}
