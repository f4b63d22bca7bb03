//! Global minimisers over α ∈ (0°, 90°) of an E_R² that depends on the signs of
//! s = sin α and c = cos α (an element x = a₀ + a₁s + a₂c + a₃sc of the α-field,
//! aₖ ∈ K(u), [`crate::algebra::Alpha`]), exactly, by the half-angle substitution.
//!
//! **Route.** t = tan(α/2) maps (0, 1) onto (0°, 90°), increasing (dα/dt = 2/(1 + t²),
//! positive), with s = 2t/(1 + t²), c = (1 − t²)/(1 + t²) exactly, so
//! F(t) = x(s(t), c(t)) is a rational function of t over K ([`Alpha::in_half_tan`])
//! with F(t) = E_R²(α(t)) ≥ 0 on (0, 1). Its global minimisers on (0, 1), the critical
//! points, the limits at t → 0⁺ and 1⁻ (those at α → 0° and 90°) and the poles (the angles
//! where a failure set loses rank) are those of E_R² in α, found by the minimisers of a
//! function of u unchanged, the variable named t: [`minimize_unit_metered`] over Q
//! (roots by Descartes' rule, exact values or their enclosures within the work budget),
//! [`minimize_tower`] over a tower (charged by [`WorkMeter::check_tower_minimizer`]).
//! Each point t* found is exact (algebraic) and lies in (0, 1) by construction (the
//! root isolation is on (0, 1)); it is given in u as u* = s(t*)² = 4t*²/(1 + t*²)²
//! ([`RealAlg::eval_ratfunc`], each charged by [`WorkMeter::check_value_at`]), the
//! order kept (u increases with t on (0, 1)), and [`Minimum::half_tan`] keeps t*
//! (α* = 2·atan t*).
//!
//! **Why t and not u.** x is not a function of u alone, so eliminating s and c would
//! leave a system in (u, s, c); in t the element is one rational function and the whole
//! machinery of one variable applies. The price is degree: a part of degree d in u has
//! degree 2d in t, plus the powers of 1 + t² of s, c and sc. An E_R² that is even (a
//! function of u) gives by this route the minimum of the u-route (the test
//! `t_route_of_an_even_er2_agrees_with_the_u_route`).
//!
//! Past the work budget (the roots of F′, a value, or the change to u) the minimiser is
//! not sought and the reason is returned, as for a tower E_R².

use super::minimize::{minimize_unit_metered, Minimum};
use super::minimize_tower::minimize_tower;
use crate::algebra::budget::WorkMeter;
use crate::algebra::expr::ratfunc_to_q;
use crate::algebra::{Alpha, RatFunc, RealAlg, Result, Surd, Tower, Q};

/// u = sin²α as a function of t = tan(α/2): 4t²/(1 + t²)².
pub fn u_of_half_tan() -> Result<RatFunc<Q>> {
    Alpha::<Q>::u().in_half_tan()
}

/// The global minimisers of x ≥ 0 over α ∈ (0°, 90°), solved in t = tan(α/2) (module
/// doc), charged to `meter`: `Ok(Err(why))` past the work budget.
///
/// ```
/// use redimu::algebra::{budget::WorkMeter, parse_alpha, parse_real_alg, Tower};
/// use redimu::analyses::minimize_alpha::minimize_alpha;
/// use std::cmp::Ordering;
/// let mut t = Tower::new();
/// // 2 − s − c: its minimum 2 − √2 at α = 45°, u = 1/2, t = √2 − 1
/// let x = parse_alpha("2 - s - c", &mut t).unwrap();
/// let m = minimize_alpha(&x, &t, &mut WorkMeter::default()).unwrap().unwrap();
/// assert_eq!(m.minimizers[0].to_string(), "1/2");
/// let is = |a: &redimu::algebra::RealAlg, b: &str| a.cmp(&parse_real_alg(b).unwrap()) == Ordering::Equal;
/// assert!(is(&m.half_tan.unwrap()[0], "sqrt(2) - 1"));
/// assert!(is(&m.min_value.unwrap(), "2 - sqrt(2)"));
/// ```
pub fn minimize_alpha(
    x: &Alpha<Surd>,
    tower: &Tower,
    meter: &mut WorkMeter,
) -> Result<std::result::Result<Minimum, String>> {
    // The substitution's own gcds over the tower cost about what the minimiser does:
    // refuse before forming it when the function of t would be past the budget.
    if let Err(why) = meter.check_half_tan(x) {
        return Ok(Err(why));
    }
    let rational: std::result::Result<Vec<RatFunc<Q>>, _> =
        x.parts().iter().map(ratfunc_to_q).collect();
    let found = match rational {
        Ok(p) => {
            let xq = Alpha::new(p[0].clone(), p[1].clone(), p[2].clone(), p[3].clone());
            minimize_unit_metered(&xq.in_half_tan()?, "t", meter)?
        }
        Err(_) => {
            let f = x.in_half_tan()?;
            match meter.check_tower_minimizer(&f) {
                Ok(()) => Ok(minimize_tower(&f, tower)?),
                Err(why) => Err(why),
            }
        }
    };
    match found {
        Ok(mm) => to_u(mm, meter),
        Err(why) => Ok(Err(why)),
    }
}

/// The points of a minimum found in t given in u = 4t²/(1 + t²)² (module doc).
fn to_u(mut mm: Minimum, meter: &mut WorkMeter) -> Result<std::result::Result<Minimum, String>> {
    let u = u_of_half_tan()?;
    let mut at = |t: &RealAlg| -> Result<std::result::Result<RealAlg, String>> {
        match meter.check_value_at(&u, t) {
            Ok(()) => Ok(Ok(t.eval_ratfunc(&u)?)),
            Err(why) => Ok(Err(format!("u = sin²α at t = tan(α/2): {why}"))),
        }
    };
    macro_rules! conv {
        ($t:expr) => {
            match at($t)? {
                Ok(v) => v,
                Err(why) => return Ok(Err(why)),
            }
        };
    }
    let half_tan = std::mem::take(&mut mm.minimizers);
    for t in &half_tan {
        let v = conv!(t);
        mm.minimizers.push(v);
    }
    for (t, _) in mm.critical.iter_mut() {
        *t = conv!(t);
    }
    for (t, _) in mm.enclosed.iter_mut() {
        *t = conv!(t);
    }
    for t in mm.poles.iter_mut() {
        *t = conv!(t);
    }
    mm.half_tan = Some(half_tan);
    Ok(Ok(mm))
}
