//! Exact values as strings of the expression syntax, chosen for reading.

use crate::algebra::RealAlg;

/// √v as a string: the square root's own form when it is rational or
/// quadratic, else `sqrt(v)` when v is, else the root's `root(...)` form.
pub fn sqrt_text(v: &RealAlg, root: &RealAlg) -> String {
    if root.degree() <= 2 {
        root.to_string()
    } else if v.degree() <= 2 {
        format!("sqrt({v})")
    } else {
        root.to_string()
    }
}

/// A float for reports: 6 significant digits after the point where useful.
pub fn dec(x: f64) -> String {
    if x.is_infinite() {
        "∞".into()
    } else {
        format!("{x:.6}")
    }
}
