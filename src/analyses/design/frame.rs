//! A canonical frame for showing an array: every objective is invariant under a
//! rotation of the whole array and under the sign of each axis, so a found array is
//! shown rotated so that axis 1 is +z and axis 2 lies in the xz-plane with x ≥ 0, and
//! each axis signed so that its first component of magnitude above 10⁻⁹ (in z, x, y
//! order) is positive.

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn unit(a: [f64; 3]) -> Option<[f64; 3]> {
    let r = dot(&a, &a).sqrt();
    (r > 1e-12).then(|| [a[0] / r, a[1] / r, a[2] / r])
}

/// The axes in the canonical frame (unchanged when fewer than two axes are independent).
///
/// ```
/// use redimu::analyses::design::frame::canonical;
/// let a = canonical(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]]);
/// assert_eq!(a[0], [0.0, 0.0, 1.0]);
/// assert!((a[1][0] - 1.0).abs() < 1e-15);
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
    axes.iter()
        .map(|a| {
            let v = [dot(a, &ex), dot(a, &ey), dot(a, &ez)];
            let lead = [v[2], v[0], v[1]]
                .into_iter()
                .find(|x| x.abs() > 1e-9)
                .unwrap_or(1.0);
            let s = if lead < 0.0 { -1.0 } else { 1.0 };
            // + 0.0 turns −0.0 into 0.0
            v.map(|x| s * x + 0.0)
        })
        .collect()
}
