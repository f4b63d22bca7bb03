//! A canonical frame for showing an array: every objective is invariant under a
//! rotation of the whole array and under the sign of each axis, so a found array is
//! shown rotated so that axis 1 is +z and the first axis not parallel to it lies in the
//! xz-plane with x > 0, and each axis signed so that its first component of magnitude
//! above 10⁻⁹ (in z, x, y order) is positive.

use crate::algebra::sym3::{cross, dot};

/// Below this, a length or a component counts as zero.
const TINY: f64 = 1e-9;

fn unit(a: [f64; 3]) -> Option<[f64; 3]> {
    crate::algebra::sym3::unit(&a, TINY)
}

/// The axes in the canonical frame (unchanged when fewer than two axes are independent).
///
/// ```
/// use redimu::analyses::design::frame::canonical;
/// let a = canonical(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
/// assert_eq!(a[0], [0.0, 0.0, 1.0]);
/// assert!((a[1][0] - 1.0).abs() < 1e-15);
/// // the second axis below the xy-plane: signed up, then turned back to x > 0
/// let b = canonical(&[[0.0, 0.0, 1.0], [0.6, 0.0, -0.8], [0.0, 1.0, 0.0]]);
/// assert!(b[1][0] > 0.0 && b[1][2] > 0.0);
/// ```
pub fn canonical(axes: &[[f64; 3]]) -> Vec<[f64; 3]> {
    let Some(&first) = axes.first() else {
        return Vec::new();
    };
    let Some(ez) = unit(first) else {
        return axes.to_vec();
    };
    let second = axes.iter().find_map(|a| unit(cross(&ez, a)).map(|_| *a));
    let Some(b) = second else {
        return axes.to_vec();
    };
    let d = dot(&b, &ez);
    let Some(ex) = unit([b[0] - d * ez[0], b[1] - d * ez[1], b[2] - d * ez[2]]) else {
        return axes.to_vec();
    };
    let ey = cross(&ez, &ex);
    let signed = |v: [f64; 3]| {
        let lead = [v[2], v[0], v[1]]
            .into_iter()
            .find(|x| x.abs() > TINY)
            .unwrap_or(1.0);
        let s = if lead < 0.0 { -1.0 } else { 1.0 };
        // + 0.0 turns −0.0 into 0.0
        v.map(|x| s * x + 0.0)
    };
    let mut out: Vec<[f64; 3]> = axes
        .iter()
        .map(|a| signed([dot(a, &ex), dot(a, &ey), dot(a, &ez)]))
        .collect();
    // The sign rule may have turned the second axis to x < 0: a half-turn about z
    // brings it back, and keeps every z.
    let second = out
        .iter()
        .find(|v| v[0].abs() > 1e-9 || v[1].abs() > 1e-9)
        .copied();
    if second.is_some_and(|v| v[0] < 0.0) {
        out = out.iter().map(|v| signed([-v[0], -v[1], v[2]])).collect();
    }
    out
}
