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
