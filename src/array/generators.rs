//! Generators of axes for array files: cones, triads and the Platonic solids.
//!
//! Each produces axis entries as [`Value`]s: exact expression strings where the
//! geometry is exact (cone azimuths that are multiples of 18°, 30° or 45°; every
//! solid), plain numbers otherwise. Axes need not be unit: the reader normalises.

/// One axis component: an exact expression (in the syntax of
/// [`crate::algebra::expr`], possibly in s, c, u) or a plain f64.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// Exact text.
    Exact(String),
    /// A plain number (makes the array a float array when it is an axis entry).
    Num(f64),
}

impl Value {
    /// Whether exact.
    pub fn is_exact(&self) -> bool {
        matches!(self, Value::Exact(_))
    }
}

/// Exact (cos, sin) of an angle in degrees, when it is an integer and its
/// reduction to the first quadrant is one of 0, 18, 30, 36, 45, 54, 60, 72, 90.
///
/// ```
/// use redimu::array::generators::exact_trig;
/// assert_eq!(exact_trig(120.0).unwrap(), ("-(1/2)".to_string(), "(sqrt(3)/2)".to_string()));
/// assert!(exact_trig(10.0).is_none());
/// ```
pub fn exact_trig(deg: f64) -> Option<(String, String)> {
    if !deg.is_finite() || deg.fract() != 0.0 || deg.abs() > 1e9 {
        return None;
    }
    let d = (deg as i64).rem_euclid(360);
    let (t, sc, ss) = match d {
        0..=90 => (d, 1, 1),
        91..=180 => (180 - d, -1, 1),
        181..=270 => (d - 180, -1, -1),
        _ => (360 - d, 1, -1),
    };
    let (c, s) = match t {
        0 => ("1", "0"),
        18 => ("sqrt(10+2*sqrt(5))/4", "(sqrt(5)-1)/4"),
        30 => ("sqrt(3)/2", "1/2"),
        36 => ("(1+sqrt(5))/4", "sqrt(10-2*sqrt(5))/4"),
        45 => ("sqrt(2)/2", "sqrt(2)/2"),
        54 => ("sqrt(10-2*sqrt(5))/4", "(1+sqrt(5))/4"),
        60 => ("1/2", "sqrt(3)/2"),
        72 => ("(sqrt(5)-1)/4", "sqrt(10+2*sqrt(5))/4"),
        90 => ("0", "1"),
        _ => return None,
    };
    let sign = |k: i32, x: &str| {
        if k < 0 {
            format!("-({x})")
        } else {
            format!("({x})")
        }
    };
    Some((sign(sc, c), sign(ss, s)))
}

/// a·b as a value (exact when both are; `to_f64` converts exact text otherwise).
pub fn mul(
    a: &Value,
    b: &Value,
    to_f64: &dyn Fn(&str) -> Result<f64, String>,
) -> Result<Value, String> {
    Ok(match (a, b) {
        (Value::Exact(x), Value::Exact(y)) => Value::Exact(format!("({x})*({y})")),
        _ => Value::Num(f(a, to_f64)? * f(b, to_f64)?),
    })
}

fn f(v: &Value, to_f64: &dyn Fn(&str) -> Result<f64, String>) -> Result<f64, String> {
    match v {
        Value::Num(x) => Ok(*x),
        Value::Exact(t) => to_f64(t),
    }
}

/// R·a for a 3×3 matrix of values.
pub fn rotate(
    r: &[[Value; 3]; 3],
    a: &[Value; 3],
    to_f64: &dyn Fn(&str) -> Result<f64, String>,
) -> Result<[Value; 3], String> {
    let mut out: Vec<Value> = Vec::with_capacity(3);
    for row in r {
        if row.iter().chain(a.iter()).all(Value::is_exact) {
            let terms: Vec<String> = row
                .iter()
                .zip(a)
                .map(|(x, y)| match (x, y) {
                    (Value::Exact(x), Value::Exact(y)) => format!("({x})*({y})"),
                    _ => unreachable!("all exact"),
                })
                .collect();
            out.push(Value::Exact(terms.join("+")));
        } else {
            let mut s = 0.0;
            for (x, y) in row.iter().zip(a) {
                s += f(x, to_f64)? * f(y, to_f64)?;
            }
            out.push(Value::Num(s));
        }
    }
    Ok([out[0].clone(), out[1].clone(), out[2].clone()])
}

/// The n axes of a cone of half-angle θ (given by cos θ, sin θ) about x3, at
/// azimuths φ_k = offset + 360°·k/n: (sin θ cos φ_k, sin θ sin φ_k, cos θ).
pub fn cone(
    n: usize,
    cos_t: &Value,
    sin_t: &Value,
    azimuth_deg: f64,
    to_f64: &dyn Fn(&str) -> Result<f64, String>,
) -> Result<Vec<[Value; 3]>, String> {
    let mut out = Vec::with_capacity(n);
    for k in 0..n {
        let step = 360.0 * k as f64 / n as f64;
        let exact_step = (360 * k) % n == 0;
        let phi = azimuth_deg + step;
        let (cp, sp) = match exact_trig(phi).filter(|_| exact_step) {
            Some((c, s)) => (Value::Exact(c), Value::Exact(s)),
            None => {
                let r = phi.to_radians();
                (Value::Num(r.cos()), Value::Num(r.sin()))
            }
        };
        out.push([
            mul(sin_t, &cp, to_f64)?,
            mul(sin_t, &sp, to_f64)?,
            cos_t.clone(),
        ]);
    }
    Ok(out)
}

fn ex(v: [&str; 3]) -> [Value; 3] {
    v.map(|x| Value::Exact(x.to_string()))
}

/// The axes of a Platonic solid through its face centres (`faces`) or its
/// vertices (`vertices`), one axis for each antipodal pair (not of unit length).
/// `kind`: tetrahedron, cube, octahedron, icosahedron, dodecahedron.
pub fn solid(kind: &str, through: &str) -> Result<Vec<[Value; 3]>, String> {
    let phi = "(1+sqrt(5))/2";
    let iphi = "(sqrt(5)-1)/2";
    let cube_vertices = vec![
        ex(["1", "1", "1"]),
        ex(["1", "1", "-1"]),
        ex(["1", "-1", "1"]),
        ex(["-1", "1", "1"]),
    ];
    let body = vec![
        ex(["1", "0", "0"]),
        ex(["0", "1", "0"]),
        ex(["0", "0", "1"]),
    ];
    let ico_vertices = vec![
        ex(["0", "1", phi]),
        ex(["0", "-1", phi]),
        ex(["1", phi, "0"]),
        ex(["-1", phi, "0"]),
        ex([phi, "0", "1"]),
        ex([phi, "0", "-1"]),
    ];
    let mut dodeca_vertices = cube_vertices.clone();
    dodeca_vertices.extend([
        ex(["0", iphi, phi]),
        ex(["0", &format!("-{iphi}"), phi]),
        ex([iphi, phi, "0"]),
        ex([&format!("-{iphi}"), phi, "0"]),
        ex([phi, "0", iphi]),
        ex([phi, "0", &format!("-{iphi}")]),
    ]);
    let tetra = vec![
        ex(["1", "1", "1"]),
        ex(["1", "-1", "-1"]),
        ex(["-1", "1", "-1"]),
        ex(["-1", "-1", "1"]),
    ];
    Ok(match (kind, through) {
        ("tetrahedron", "faces" | "vertices") => tetra,
        ("cube", "faces") | ("octahedron", "vertices") => body,
        ("cube", "vertices") | ("octahedron", "faces") => cube_vertices,
        ("icosahedron", "vertices") | ("dodecahedron", "faces") => ico_vertices,
        ("icosahedron", "faces") | ("dodecahedron", "vertices") => dodeca_vertices,
        ("tetrahedron" | "cube" | "octahedron" | "icosahedron" | "dodecahedron", _) => {
            return Err(format!(
                "axes = '{through}': expected 'faces' or 'vertices'"
            ))
        }
        _ => {
            return Err(format!(
            "kind = '{kind}': expected tetrahedron, cube, octahedron, icosahedron or dodecahedron"
        ))
        }
    })
}
