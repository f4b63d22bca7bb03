//! The paper's ten systems, built from its defining equations.
//!
//! A skewed system's axes come from the dot products i_sensor·i_xk of
//! eqs (1)–(22) (transcribed in [`crate::paper::systems`]); a component the
//! equations leave out is fixed by unit length, which must then force it to
//! be 0 exactly (it does for every system of the paper). The orthogonal
//! systems are the body axes. Table 2 is *not* used here: it is checked
//! against these arrays by [`table2_differences`].

use super::sensor_array::{parse_entry, SensorArray};
use crate::algebra::{AlgebraError, Alpha, AlphaPoly, Env, Matrix, Result, Ring, Surd, Tower};
use crate::paper::systems::{self as paper, BETA_72};
use crate::paper::table2;

/// The names of the ten systems, in the paper's order.
pub const SYSTEM_NAMES: &[&str] = &[
    "3S", "4S-1", "4S-2", "4S-3", "5S", "6S", "O4", "O5", "O6-1", "O6-2",
];

/// The skewed systems (functions of α).
pub const SKEWED_NAMES: &[&str] = &["4S-1", "4S-2", "4S-3", "5S", "6S"];

/// An environment with s, c, u and, when `beta`, the 5S constants
/// cb, sb, ch, sh at β = 72°.
pub fn paper_env(tower: Tower, beta: bool) -> Result<Env<Alpha<Surd>>> {
    let mut env: Env<Alpha<Surd>> = Env::new(tower);
    env.bind("s", Alpha::s());
    env.bind("c", Alpha::c());
    env.bind("u", Alpha::u());
    if !beta {
        return Ok(env);
    }
    for (name, text) in [
        ("cb", BETA_72.cb),
        ("sb", BETA_72.sb),
        ("ch", BETA_72.ch),
        ("sh", BETA_72.sh),
    ] {
        let v = env.eval_str(text)?;
        env.bind(name, v);
    }
    Ok(env)
}

fn entry(env: &mut Env<Alpha<Surd>>, text: &str) -> Result<AlphaPoly<Surd>> {
    let x = env.eval_str(text)?;
    super::sensor_array::to_alpha_poly(&x).ok_or_else(|| AlgebraError::Domain {
        message: format!("'{text}' is not a polynomial in sin α and cos α"),
    })
}

/// The components of a system's axes as its equations give them: row i,
/// column k is `Some(h_ik)` where eqs (1)–(22) (or the prose) state
/// i_sensor·i_xk, `None` where they are silent.
pub struct GivenAxes {
    /// The sensors, in the paper's order.
    pub sensors: Vec<String>,
    /// The stated components.
    pub rows: Vec<Vec<Option<AlphaPoly<Surd>>>>,
    /// The tower of the constants.
    pub tower: Tower,
}

/// The stated components of a system's axes ([`GivenAxes`]), before unit
/// length fixes the rest.
pub fn given_axes(name: &str) -> Result<GivenAxes> {
    let info = paper::system(name).ok_or_else(|| AlgebraError::Domain {
        message: format!(
            "unknown system {}; the systems are {}",
            crate::error::quote(name),
            SYSTEM_NAMES.join(", ")
        ),
    })?;
    let sensors: Vec<String> = info.sensors.iter().map(|s| s.to_string()).collect();
    let mut env = paper_env(Tower::new(), name == "5S")?;
    let n = sensors.len();
    let mut rows: Vec<Vec<Option<AlphaPoly<Surd>>>> = vec![vec![None; 3]; n];
    let idx = |s: &str| {
        sensors
            .iter()
            .position(|x| x == s)
            .expect("sensor of the system")
    };
    let stated = paper::stated_components(name).expect("every system states its axes");
    for x in stated {
        rows[idx(x.sensor)][x.axis] = Some(entry(&mut env, x.expr)?);
    }
    Ok(GivenAxes {
        sensors,
        rows,
        tower: env.tower,
    })
}

/// The squared length of the stated components of one row, Σ h_ik² over the
/// k that are given.
pub fn given_squared_length(row: &[Option<AlphaPoly<Surd>>]) -> AlphaPoly<Surd> {
    row.iter()
        .flatten()
        .fold(AlphaPoly::zero(), |acc, x| acc + &(x.clone() * x))
}

/// One of the ten systems by name (`3S`, `4S-1`, …, `O6-2`): the stated
/// components of [`given_axes`], and every component the equations leave out
/// fixed by unit length, which must force it to 0.
pub fn system(name: &str) -> Result<SensorArray> {
    let GivenAxes {
        sensors,
        rows,
        tower,
    } = given_axes(name)?;
    let n = sensors.len();
    let mut h = Vec::with_capacity(n);
    for (i, row) in rows.into_iter().enumerate() {
        let rest = AlphaPoly::one() - &given_squared_length(&row);
        let mut full = Vec::with_capacity(3);
        for (k, x) in row.into_iter().enumerate() {
            match x {
                Some(x) => full.push(x),
                None if rest.is_zero() => full.push(AlphaPoly::zero()),
                None => {
                    return Err(AlgebraError::Domain {
                        message: format!(
                            "{name}: the x{} component of sensor {} is not fixed by the equations",
                            k + 1,
                            sensors[i]
                        ),
                    })
                }
            }
        }
        h.push(full);
    }
    Ok(SensorArray {
        name: name.to_string(),
        sensors,
        h: Matrix::from_rows(h),
        tower,
    })
}

/// Entries where Table 2 as printed differs from the array of the
/// defining equations: (row, column, printed, derived). Empty when they agree.
pub fn table2_differences(name: &str) -> Result<Vec<(usize, usize, String, String)>> {
    let arr = system(name)?;
    let col = table2::column(name).ok_or_else(|| AlgebraError::Domain {
        message: format!("Table 2 has no column for {name}"),
    })?;
    let mut env = paper_env(arr.tower.clone(), name == "5S")?;
    let mut out = Vec::new();
    if col.rows.len() != arr.n() {
        out.push((
            col.rows.len(),
            0,
            format!("{} rows", col.rows.len()),
            format!("{} rows", arr.n()),
        ));
        return Ok(out);
    }
    for (i, row) in col.rows.iter().enumerate() {
        for (j, text) in row.iter().enumerate() {
            let printed = entry(&mut env, text)?;
            let derived = arr.h.get(i, j);
            if &printed != derived {
                out.push((i, j, printed.to_string(), derived.to_string()));
            }
        }
    }
    Ok(out)
}

/// Parses an entry in the tower of an existing array (for data given in the
/// paper's variables).
pub fn parse_in(arr: &mut SensorArray, text: &str) -> Result<AlphaPoly<Surd>> {
    parse_entry(text, &mut arr.tower)
}

/// H of a system with a list of rows (for tests and examples).
pub fn from_rows(name: &str, rows: &[[&str; 3]]) -> Result<SensorArray> {
    let mut env = paper_env(Tower::new(), true)?;
    let mut h = Vec::new();
    for r in rows {
        h.push(
            r.iter()
                .map(|t| entry(&mut env, t))
                .collect::<Result<Vec<_>>>()?,
        );
    }
    let sensors = (0..rows.len())
        .map(|i| ((b'a' + i as u8) as char).to_string())
        .collect();
    Ok(SensorArray {
        name: name.to_string(),
        sensors,
        h: Matrix::from_rows(h),
        tower: env.tower,
    })
}
