//! Floats as reports print them (exact values are printed by the algebra
//! layer: `algebra::algebraic::sqrt_text`, `algebra::expr::surd_text`).

/// A float for reports: 6 significant digits after the point where useful.
pub fn dec(x: f64) -> String {
    if x.is_infinite() {
        "∞".into()
    } else {
        format!("{x:.6}")
    }
}

/// An exact value in at most `decimals` decimals, each certified: its f64 value with the
/// bound |x̂ − x| ≤ b·|x̂|·(1 + b) from [`crate::algebra::ToF64::f64_rel_error_bound`],
/// printed by [`crate::numeric::certify::fmt_certified`] (fewer digits where the
/// rounding of x̂ and of x could differ).
pub fn exact_dec(x: &impl crate::algebra::ToF64, decimals: usize) -> String {
    let v = x.to_f64();
    let b = x.f64_rel_error_bound();
    crate::numeric::certify::fmt_certified(v, v.abs() * b * (1.0 + b) * (1.0 + 1e-6), decimals)
}
