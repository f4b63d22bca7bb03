//! What the 5S relations need of β, with β a second parameter.
//!
//! Eqs (13)–(18) give every component of a 5S axis as sin α · f(β) or
//! cos α · f(β), with f built from cb = cos β, sb = sin β, ch = cos(β/2),
//! sh = sin(β/2). Write σ = sin(β/2), γ = cos(β/2), w = σ²: then
//! ch = γ, sh = σ, cb = γ² − σ² = 1 − 2w, sb = 2σγ, so every f lives in the
//! α-field of the half angle β/2 (the same ring as for α, in other letters).
//! Each entry is split as E = sin α · A(β) + cos α · B(β) by evaluating it at
//! (sin α, cos α) = (1, 0) and (0, 1); the split is checked at (2, 3) and
//! (5, 7). Since sin α and cos α are linearly independent functions, rᵀH = 0
//! for every α iff Σᵢ rᵢ Aᵢₖ = Σᵢ rᵢ Bᵢₖ = 0 for k = 1, 2, 3: six elements of
//! the half-angle field, whose common zeros with β/2 ∈ (0°, 90°) (β in
//! (0°, 180°)) are found exactly. The x2 component of sensor a, which the
//! equations leave out, is 0 by unit length for every β.

use crate::algebra::alpha_zeros::{common_zeros, Vanishing};
use crate::algebra::{AlgebraError, Alpha, Env, Result, Ring, Surd, SurdAlgebra};
use crate::array::SensorArray;
use crate::paper::parity::ParityRelation;
use crate::paper::systems::DEF_5S;

/// The relation's conditions on β and where they hold.
#[derive(Clone, Debug)]
pub struct BetaCheck {
    /// The relation's name.
    pub name: String,
    /// The six conditions Σ rᵢAᵢₖ, Σ rᵢBᵢₖ in the half-angle field
    /// (s = sin(β/2), c = cos(β/2), u = sin²(β/2)).
    pub conditions: Vec<Alpha<Surd>>,
    /// Where they vanish, as half angles β/2 (β = 2 × `degrees`).
    pub validity: Vanishing,
}

fn beta_env(arr: &SensorArray, s_alpha: i64, c_alpha: i64) -> Env<Alpha<Surd>> {
    let mut env: Env<Alpha<Surd>> = Env::new(arr.tower.clone());
    let (s, c, w) = (Alpha::s(), Alpha::c(), Alpha::u());
    env.bind("s", Alpha::from_int(s_alpha));
    env.bind("c", Alpha::from_int(c_alpha));
    env.bind("u", Alpha::from_int(s_alpha * s_alpha));
    env.bind("ch", c.clone());
    env.bind("sh", s.clone());
    env.bind("cb", Alpha::one() - &(Alpha::from_int(2) * &w));
    env.bind("sb", Alpha::from_int(2) * &s * &c);
    env
}

/// (A, B) per sensor and axis: the entries of the 5S H as sin α·A + cos α·B.
/// (A, B) of one entry: E = sin α·A + cos α·B.
type Split = (Alpha<Surd>, Alpha<Surd>);

fn split_entries(arr: &mut SensorArray) -> Result<Vec<[Split; 3]>> {
    let n = arr.n();
    let zero = (Alpha::zero(), Alpha::zero());
    let mut rows = vec![[zero.clone(), zero.clone(), zero]; n];
    for d in DEF_5S.equations {
        let i = arr.index(d.sensor).ok_or_else(|| AlgebraError::Domain {
            message: format!("5S has no sensor {}", d.sensor),
        })?;
        let mut val = |sa: i64, ca: i64| -> Result<Alpha<Surd>> {
            let mut env = beta_env(arr, sa, ca);
            let v = env.eval_str(d.expr)?;
            arr.tower = env.tower;
            Ok(v)
        };
        let (a, b) = (val(1, 0)?, val(0, 1)?);
        for (p, q) in [(2, 3), (5, 7)] {
            let lin = Alpha::from_int(p) * &a + &(Alpha::from_int(q) * &b);
            if val(p, q)? != lin {
                return Err(AlgebraError::Domain {
                    message: format!(
                        "eq ({}): '{}' is not of the form sin α·A(β) + cos α·B(β)",
                        d.equation, d.expr
                    ),
                });
            }
        }
        rows[i][d.axis as usize - 1] = (a, b);
    }
    Ok(rows)
}

/// Decides what a 5S relation needs of β (module doc).
pub fn check_beta(arr: &mut SensorArray, rel: &ParityRelation) -> Result<BetaCheck> {
    let rows = split_entries(arr)?;
    let mut env = beta_env(arr, 0, 0);
    let mut r = Vec::new();
    for t in rel.coefficients {
        let v = env.eval_str(t)?;
        if v.as_constant().is_none() {
            return Err(AlgebraError::Domain {
                message: format!("the 5S coefficient '{t}' is not a constant"),
            });
        }
        r.push(v);
    }
    arr.tower = env.tower;
    let mut conditions = Vec::new();
    for k in 0..3 {
        for part in 0..2 {
            let x = rows.iter().zip(&r).fold(Alpha::zero(), |acc, (row, ri)| {
                let e = if part == 0 { &row[k].0 } else { &row[k].1 };
                acc + &(ri.clone() * e)
            });
            conditions.push(x);
        }
    }
    let validity = common_zeros(&conditions, &mut arr.tower)?;
    Ok(BetaCheck {
        name: rel.name.to_string(),
        conditions,
        validity,
    })
}
