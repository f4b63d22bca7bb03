//! Arrays read from a user's TOML file (the `analyze` command).
//!
//! # Format (see `docs/input.md` for examples)
//!
//! ```toml
//! name = "my array"          # optional
//! alpha_deg = 54.7356        # optional: where a parametric array is evaluated in f64
//!
//! `[[sensor]]`
//! name = "a"                 # unique over the whole file
//! axis = ["s", "0", "c"]     # exact strings (s = sin α, c = cos α, u = sin²α allowed),
//!                            # TOML integers (exact), or TOML floats (plain numbers)
//! sigma = "2"                # optional noise σ (default 1): weighted least squares
//! failure_rate = 1           # optional λ (default 1, units of 1/t0)
//!
//! `[[cone]]`                   # n axes at half-angle θ about x3
//! name = "k"                 # name prefix (sensors k1 … kn); default "cone<i>-"
//! n = 5
//! cos = "c"                  # cos θ and sin θ exactly (both), or:
//! sin = "s"
//! # half_angle_deg = 54.7356 # exact when an integer multiple of 18°, 30° or 45°
//! azimuth_deg = 0            # azimuth of the first axis (default 0)
//!
//! `[[triad]]`                  # three orthogonal axes
//! name = "t"                 # sensors tx, ty, tz
//! rotation = [["1","0","0"],["0","1","0"],["0","0","1"]]  # optional: axes = its rows
//!
//! `[[solid]]`
//! kind = "icosahedron"       # tetrahedron | cube | octahedron | icosahedron | dodecahedron
//! axes = "faces"             # faces | vertices (one axis per antipodal pair)
//! rotation = …               # optional, applied to every axis (R·a)
//! ```
//!
//! Generators take `sigma`, `failure_rate` and `group` too, for all their sensors.
//! `group = "NAME"` puts sensors into a part that fails as one
//! ([`super::parts`]): the rates within a group must agree, a group name is not
//! empty nor the name of a sensor outside any group, and some part's failure
//! must leave three independent axes.
//!
//! **Exactness.** The array is exact when every axis entry is exact (a string or
//! an integer); one plain float makes it a float array, analysed in f64. `sigma`
//! and `failure_rate` given as floats are read as the decimal they print as
//! (0.1 → 1/10), so they never make an array inexact.
//!
//! **Normalisation.** An exact axis is kept as written in H; the analysis uses
//! the weighted Gram matrix G = Σ wⱼ aⱼaⱼᵀ with wⱼ = 1/(σⱼ²|aⱼ|²), which needs only
//! |aⱼ|² in the base field (no square root is adjoined). An exact axis whose length
//! depends on α is refused. Rank, parity dimension and detection/isolation do not
//! depend on the row scaling. A float axis is divided by its length.

use super::generators::{self, Value};
use super::sensor_array::{parse_entry_metered, SensorArray};
use crate::algebra::budget;
use crate::algebra::entry_work::{self, Shape};
use crate::algebra::{
    parse_surd, AlphaPoly, Field, Matrix, OrderedField, Ring, Surd, ToF64, Tower, Q,
};
use crate::error::{check_name, cut_backticked, quote, Error, Result};
use crate::error::{MAX_NAME_CHARS, MAX_TITLE_CHARS};
use num_bigint::BigInt;
use num_rational::BigRational;
use serde::de::{self, Deserializer, Visitor};
use serde::Deserialize;
use std::cell::RefCell;
use std::fmt;
use std::path::Path;
use toml::Spanned;

/// Most sensors in an exact array (the exact analysis enumerates every subset).
pub const MAX_EXACT_SENSORS: usize = 16;
/// Most sensors in any array.
pub const MAX_SENSORS: usize = 4096;
/// Most axes one generator may produce.
pub const MAX_GENERATED: usize = 1024;

impl<'de> Deserialize<'de> for Value {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Value, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Value;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("an exact expression string or a number")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> std::result::Result<Value, E> {
                Ok(Value::Exact(v.to_string()))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> std::result::Result<Value, E> {
                Ok(Value::Exact(v.to_string()))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> std::result::Result<Value, E> {
                Ok(Value::Exact(v.to_string()))
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> std::result::Result<Value, E> {
                Ok(Value::Num(v))
            }
        }
        d.deserialize_any(V)
    }
}

/// The keys of an array file, as read (also embedded in a claims file's `[array.inline]`).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct FileDoc {
    name: Option<Spanned<String>>,
    alpha_deg: Option<Spanned<f64>>,
    #[serde(default)]
    sensor: Vec<SensorDoc>,
    #[serde(default)]
    cone: Vec<ConeDoc>,
    #[serde(default)]
    triad: Vec<TriadDoc>,
    #[serde(default)]
    solid: Vec<SolidDoc>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SensorDoc {
    name: Spanned<String>,
    axis: Spanned<Vec<Spanned<Value>>>,
    sigma: Option<Spanned<Value>>,
    failure_rate: Option<Spanned<Value>>,
    group: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ConeDoc {
    name: Option<Spanned<String>>,
    n: Spanned<i64>,
    half_angle_deg: Option<Spanned<f64>>,
    cos: Option<Spanned<Value>>,
    sin: Option<Spanned<Value>>,
    azimuth_deg: Option<f64>,
    sigma: Option<Spanned<Value>>,
    failure_rate: Option<Spanned<Value>>,
    group: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct TriadDoc {
    name: Option<Spanned<String>>,
    rotation: Option<Spanned<Vec<Vec<Spanned<Value>>>>>,
    sigma: Option<Spanned<Value>>,
    failure_rate: Option<Spanned<Value>>,
    group: Option<Spanned<String>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct SolidDoc {
    name: Option<Spanned<String>>,
    kind: Spanned<String>,
    axes: Option<String>,
    rotation: Option<Spanned<Vec<Vec<Spanned<Value>>>>>,
    sigma: Option<Spanned<Value>>,
    failure_rate: Option<Spanned<Value>>,
    group: Option<Spanned<String>>,
}

/// The exact part of a user array.
#[derive(Clone, Debug)]
pub struct ExactPart {
    /// H with the axes as written (rows not normalised).
    pub array: SensorArray,
    /// wⱼ = 1/(σⱼ²|aⱼ|²), the Gram weights.
    pub weights: Vec<Surd>,
    /// σⱼ exactly.
    pub sigma: Vec<Surd>,
    /// Where a refusal for work points (`work_place`): `FILE:LINE:COL: sensor 'c':
    /// sigma makes the work …` when one entry is the cause, else `FILE: the array as
    /// a whole makes the work`.
    pub work_place: String,
}

/// An entry is named as the cause of the work when its exact value has at least
/// this many times the bits of every other entry of the file.
pub const CAUSE_FACTOR: u64 = 4;

/// The place a refusal for work names: the work grows with the bits of the entries
/// (`docs/robustness.md`), so the entry (an axis entry or a σ) whose exact value has
/// the most bits, when it has at least [`CAUSE_FACTOR`] times the bits of every
/// other, at its line and column; otherwise the file and "the array as a whole".
fn work_place(cx: &Ctx, raws: &[Raw], h: &[Vec<AlphaPoly<Surd>>], sigma: &[Surd]) -> String {
    // (bits, span, what) of every entry the user wrote.
    let mut entries: Vec<(u64, std::ops::Range<usize>, String)> = Vec::new();
    for (j, r) in raws.iter().enumerate() {
        for (k, x) in h[j].iter().enumerate() {
            let bits = x
                .parts()
                .iter()
                .map(|p| budget::poly_size(p).bits)
                .max()
                .unwrap_or(0);
            let what = match r.generated {
                None => format!("sensor '{}': axis entry {}", r.name, k + 1),
                Some(g) => format!("sensor '{}' of the {g} here", r.name),
            };
            entries.push((bits, r.spans[k].clone(), what));
        }
        if let Some(v) = &r.sigma {
            let bits = budget::surd_size(&sigma[j]).bits;
            entries.push((bits, v.span(), format!("sensor '{}': sigma", r.name)));
        }
    }
    let Some(top) = (0..entries.len()).max_by_key(|&i| entries[i].0) else {
        return format!("{}: the array as a whole", cx.path);
    };
    let rest = (0..entries.len())
        .filter(|&i| i != top)
        .map(|i| entries[i].0)
        .max()
        .unwrap_or(0);
    let (bits, span, what) = &entries[top];
    if *bits >= CAUSE_FACTOR * rest.max(1) {
        let (l, c) = line_col(cx.src, span.start);
        format!(
            "{}:{l}:{c}: {what} makes the work ({bits} bits; other entries ≤ {rest})",
            cx.path
        )
    } else {
        format!(
            "{}: the array as a whole (no one entry makes the work)",
            cx.path
        )
    }
}

/// An array read from a file.
#[derive(Clone, Debug)]
pub struct UserArray {
    /// The file's `name`, or the file name.
    pub name: String,
    /// Sensor names, in file order (sensors, then cones, triads, solids).
    pub sensors: Vec<String>,
    /// `Some` when every axis entry is exact.
    pub exact: Option<ExactPart>,
    /// Whether some axis depends on α.
    pub parametric: bool,
    /// The file's `alpha_deg`.
    pub alpha_deg: Option<f64>,
    /// Unit axes in f64 for a non-parametric array (or one evaluated at `alpha_deg`).
    pub unit_axes: Option<Vec<[f64; 3]>>,
    /// σⱼ in f64.
    pub sigma_f64: Vec<f64>,
    /// Failure rates λⱼ (units of 1/t0), exact.
    pub failure_rates: Vec<Q>,
    /// The failure group of each sensor (`group`), `None` outside any.
    pub groups: Vec<Option<String>>,
    /// Each `[[triad]]` in file order: its name prefix and its three sensors (x, y, z).
    pub triads: Vec<(String, [usize; 3])>,
    /// A float array's entries as the exact decimals they are (`None` for an exact or
    /// parametric array, or when an entry or σ² is not rational): the reference of the
    /// certified float path.
    pub decimals: Option<Decimals>,
}

/// The exact rationals a float array's file gives: each axis entry as the decimal it
/// prints as ([`decimal`]), and σⱼ².
#[derive(Clone, Debug)]
pub struct Decimals {
    /// The axes as written (not normalised).
    pub axes: Vec<[BigRational; 3]>,
    /// σⱼ².
    pub sigma2: Vec<BigRational>,
}

impl UserArray {
    /// n.
    pub fn n(&self) -> usize {
        self.sensors.len()
    }
    /// Unit axes at α (degrees): the exact axes evaluated and normalised in f64.
    pub fn unit_axes_at(&self, alpha_deg: f64) -> Vec<[f64; 3]> {
        match (&self.exact, &self.unit_axes) {
            (Some(e), _) if self.parametric => {
                let h = e.array.h_f64(alpha_deg.to_radians());
                crate::algebra::sym3::unit_rows(&h)
            }
            (_, Some(u)) => u.clone(),
            (Some(e), None) => crate::algebra::sym3::unit_rows(&e.array.h_f64(0.0)),
            (None, None) => Vec::new(),
        }
    }
    /// The weights 1/σ² of the f64 path.
    pub fn weights_f64(&self) -> Vec<f64> {
        self.sigma_f64.iter().map(|s| 1.0 / (s * s)).collect()
    }
    /// Whether every failure rate is 1.
    pub fn unit_rates(&self) -> bool {
        self.failure_rates.iter().all(|r| r == &Q::one())
    }
    /// Whether some sensor belongs to a failure group.
    pub fn has_groups(&self) -> bool {
        self.groups.iter().any(Option::is_some)
    }
    /// The parts that fail as one ([`super::parts::parts`]).
    pub fn parts(&self) -> Vec<super::parts::Part> {
        super::parts::parts(&self.sensors, &self.groups, &self.failure_rates)
    }
    /// Whether the sensors `keep` span three axes: exactly (at generic α for a
    /// parametric array: det G_S is not the zero element of the α-ring) for an
    /// exact array, else by the f64 rank test of [`crate::algebra::sym3::inv_trace`]
    /// on the unit axes (at `alpha_deg` for a parametric float array).
    pub fn kept_spans(&self, keep: &[usize]) -> bool {
        if keep.len() < 3 {
            return false;
        }
        match (&self.exact, &self.unit_axes) {
            (Some(e), _) => !e.array.h.select_rows(keep).gram().det().is_zero(),
            (None, Some(u)) => {
                let g = crate::algebra::sym3::gram(keep.iter().map(|&j| &u[j]));
                crate::algebra::sym3::inv_trace(&g).is_some()
            }
            (None, None) => false,
        }
    }
}

/// Line and column (1-based) of a byte offset.
fn line_col(src: &str, byte: usize) -> (usize, usize) {
    let upto = &src[..byte.min(src.len())];
    let line = upto.matches('\n').count() + 1;
    let col = upto.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, col)
}

struct Ctx<'a> {
    path: String,
    src: &'a str,
}

impl Ctx<'_> {
    fn at(&self, span: std::ops::Range<usize>, msg: impl fmt::Display) -> Error {
        let (l, c) = line_col(self.src, span.start);
        Error::Input(format!("{}:{l}:{c}: {msg}", self.path))
    }
    fn file(&self, msg: impl fmt::Display) -> Error {
        Error::Input(format!("{}: {msg}", self.path))
    }
}

/// One sensor before evaluation.
struct Raw {
    name: String,
    axis: [Value; 3],
    /// Spans of the three entries (or of the generator).
    spans: [std::ops::Range<usize>; 3],
    sigma: Option<Spanned<Value>>,
    rate: Option<Spanned<Value>>,
    /// The part it fails with (`group`).
    group: Option<Spanned<String>>,
    /// The generator that wrote the axis (`[[cone]]`, …), whose text is not the
    /// user's and is never quoted.
    generated: Option<&'static str>,
    /// The `[[triad]]` it belongs to (index and name prefix), if any.
    triad: Option<(usize, String)>,
}

/// Reads and checks an array file. Every problem is an [`Error::Input`] naming
/// the file and the line and column (or the sensor). The text is read by
/// [`read_user_file`] (a regular file of at most [`budget::MAX_FILE_BYTES`]).
pub fn read(path: &Path) -> Result<UserArray> {
    let text = read_user_file(path, "an array file")
        .map_err(|m| Error::Input(format!("{}: {m}", crate::error::show_path(path))))?;
    parse_str(&text, &crate::error::show_path(path))
}

/// The UTF-8 text of a file a user gives (`kind`: "an array file", "a claims file"),
/// or why it is refused (the caller names the path): only a regular file (or a link to
/// one) of at most [`budget::MAX_FILE_BYTES`] is read. Its type is checked before it is
/// opened, so a FIFO never blocks and a device is never read, and no more than the cap
/// plus one byte is read, so a file that grows after the check is refused too.
pub fn read_user_file(path: &Path, kind: &str) -> std::result::Result<String, String> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| format!("cannot read: {e}"))?;
    if !meta.is_file() {
        let what = if meta.is_dir() {
            "a folder"
        } else {
            "not a regular file (a FIFO, a device or a socket)"
        };
        return Err(format!("is {what}; {kind} must be a regular file"));
    }
    let cap = budget::MAX_FILE_BYTES;
    if meta.len() > cap {
        return Err(format!(
            "{} bytes: {kind} may have at most {cap} bytes",
            meta.len()
        ));
    }
    let mut bytes = Vec::new();
    std::fs::File::open(path)
        .and_then(|f| f.take(cap + 1).read_to_end(&mut bytes))
        .map_err(|e| format!("cannot read: {e}"))?;
    if bytes.len() as u64 > cap {
        return Err(format!("{kind} may have at most {cap} bytes"));
    }
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "not UTF-8 text (byte {} is not valid UTF-8)",
            e.utf8_error().valid_up_to() + 1
        )
    })
}

/// [`read`] on a string; `path` names it in messages.
pub fn parse_str(src: &str, path: &str) -> Result<UserArray> {
    let cx = Ctx {
        path: path.to_string(),
        src,
    };
    let doc: FileDoc = toml::from_str(src).map_err(|e| match e.span() {
        Some(sp) => cx.at(sp, cut_backticked(e.message().trim_end())),
        None => cx.file(cut_backticked(e.message().trim_end())),
    })?;
    parse_doc(doc, src, path)
}

/// An array from keys already read out of `src` (their spans are offsets into `src`,
/// so messages name the line and column of `src`); `path` names it in messages.
pub(crate) fn parse_doc(doc: FileDoc, src: &str, path: &str) -> Result<UserArray> {
    let cx = Ctx {
        path: path.to_string(),
        src,
    };
    let alpha_deg = match &doc.alpha_deg {
        Some(a) => {
            let d = *a.get_ref();
            if !(d.is_finite() && d > 0.0 && d < 90.0) {
                return Err(cx.at(a.span(), format!("alpha_deg = {d}: must be in (0, 90)")));
            }
            Some(d)
        }
        None => None,
    };
    check_names(&cx, &doc)?;
    // The file's meter (one for the file): each operation of a generator's expressions,
    // as they are checked and converted here, then of every entry, the lengths of the
    // axes and det HᵀH in `build`, charged before it runs (WorkMeter::check_entry_ops).
    let meter = RefCell::new(budget::WorkMeter::default());
    // A constant exact entry in f64 (generators mixing exact and plain numbers).
    let to_f64 = |t: &str| -> std::result::Result<f64, String> {
        let mut tw = Tower::new();
        let x = parse_entry_metered(t, &mut tw, &mut meter.borrow_mut())
            .map_err(|e| format!("{}: {e}", quote(t)))?;
        if !x.is_constant() {
            match alpha_deg {
                Some(d) => return Ok(x.eval_alpha_f64(d.to_radians())),
                None => {
                    return Err(format!(
                        "{} depends on α and is mixed with plain numbers: give alpha_deg",
                        quote(t)
                    ))
                }
            }
        }
        Ok(x.eval_alpha_f64(0.0))
    };
    let mut raws: Vec<Raw> = Vec::new();
    for s in &doc.sensor {
        let ax = s.axis.get_ref();
        if ax.len() != 3 {
            return Err(cx.at(
                s.axis.span(),
                format!(
                    "sensor '{}': axis has {} entries, 3 needed",
                    s.name.get_ref(),
                    ax.len()
                ),
            ));
        }
        raws.push(Raw {
            name: s.name.get_ref().clone(),
            axis: [0, 1, 2].map(|k| ax[k].get_ref().clone()),
            spans: [0, 1, 2].map(|k| ax[k].span()),
            sigma: s.sigma.clone(),
            rate: s.failure_rate.clone(),
            group: s.group.clone(),
            generated: None,
            triad: None,
        });
    }
    // A generator's own expressions are checked where the user wrote them, so
    // that a bad one (or one over the work budget) is quoted as written, at its line.
    let check_written = |v: &Value, span: std::ops::Range<usize>, what: &str| -> Result<()> {
        if let Value::Exact(t) = v {
            parse_entry_metered(t, &mut Tower::new(), &mut meter.borrow_mut())
                .map_err(|e| cx.at(span, format!("{what} {}: {e}", quote(t))))?;
        }
        Ok(())
    };
    for (i, c) in doc.cone.iter().enumerate() {
        let n = *c.n.get_ref();
        if n < 1 || n as usize > MAX_GENERATED {
            return Err(cx.at(
                c.n.span(),
                format!("cone: n = {n} must be in 1 … {MAX_GENERATED}"),
            ));
        }
        let span = c.n.span();
        let (ct, st) = match (&c.half_angle_deg, &c.cos, &c.sin) {
            (Some(d), None, None) => {
                let deg = *d.get_ref();
                if !deg.is_finite() {
                    return Err(cx.at(d.span(), "half_angle_deg is not finite"));
                }
                match generators::exact_trig(deg) {
                    Some((c, s)) => (Value::Exact(c), Value::Exact(s)),
                    None => {
                        let r = deg.to_radians();
                        (Value::Num(r.cos()), Value::Num(r.sin()))
                    }
                }
            }
            (None, Some(co), Some(si)) => {
                check_written(co.get_ref(), co.span(), "cone: cos")?;
                check_written(si.get_ref(), si.span(), "cone: sin")?;
                (co.get_ref().clone(), si.get_ref().clone())
            }
            _ => {
                return Err(cx.at(
                    span,
                    "cone: give either half_angle_deg, or both cos and sin",
                ))
            }
        };
        let az = c.azimuth_deg.unwrap_or(0.0);
        if !az.is_finite() {
            return Err(cx.at(span, "cone: azimuth_deg is not finite"));
        }
        let axes = generators::cone(n as usize, &ct, &st, az, &to_f64)
            .map_err(|e| cx.at(span.clone(), e))?;
        let prefix = c
            .name
            .as_ref()
            .map(|t| t.get_ref().clone())
            .unwrap_or(format!("cone{}-", i + 1));
        for (k, a) in axes.into_iter().enumerate() {
            raws.push(Raw {
                name: format!("{prefix}{}", k + 1),
                axis: a,
                spans: [span.clone(), span.clone(), span.clone()],
                sigma: c.sigma.clone(),
                rate: c.failure_rate.clone(),
                group: c.group.clone(),
                generated: Some("[[cone]]"),
                triad: None,
            });
        }
    }
    let rotation =
        |r: &Option<Spanned<Vec<Vec<Spanned<Value>>>>>| -> Result<Option<[[Value; 3]; 3]>> {
            let Some(r) = r else { return Ok(None) };
            let m = r.get_ref();
            if m.len() != 3 || m.iter().any(|row| row.len() != 3) {
                return Err(cx.at(r.span(), "rotation must be a 3×3 array of rows"));
            }
            for (k, x) in m.iter().flatten().enumerate() {
                if let Value::Num(v) = x.get_ref() {
                    if !v.is_finite() {
                        return Err(cx.at(r.span(), "rotation has a non-finite entry"));
                    }
                }
                let what = format!("rotation row {} entry {}", k / 3 + 1, k % 3 + 1);
                check_written(x.get_ref(), x.span(), &what)?;
            }
            let rm = [0, 1, 2].map(|i| [0, 1, 2].map(|j| m[i][j].get_ref().clone()));
            // Orthogonality in f64 (exact parametric rotations are not checked).
            let f: std::result::Result<Vec<f64>, String> = m
                .iter()
                .flatten()
                .map(|v| match v.get_ref() {
                    Value::Num(x) => Ok(*x),
                    Value::Exact(t) => to_f64(t),
                })
                .collect();
            if let Ok(f) = f {
                for i in 0..3 {
                    for j in 0..3 {
                        let d: f64 = (0..3).map(|k| f[3 * i + k] * f[3 * j + k]).sum();
                        let want = if i == j { 1.0 } else { 0.0 };
                        if (d - want).abs() > 1e-9 {
                            return Err(cx.at(r.span(), "rotation is not orthogonal (R Rᵀ ≠ I)"));
                        }
                    }
                }
            }
            Ok(Some(rm))
        };
    for (i, t) in doc.triad.iter().enumerate() {
        let prefix = t
            .name
            .as_ref()
            .map(|t| t.get_ref().clone())
            .unwrap_or(format!("triad{}-", i + 1));
        let span = t.rotation.as_ref().map_or(0..0, |r| r.span());
        let axes: [[Value; 3]; 3] = match rotation(&t.rotation)? {
            Some(r) => r,
            None => {
                [0, 1, 2].map(|i| [0, 1, 2].map(|j| Value::Exact(((i == j) as i32).to_string())))
            }
        };
        for (a, suffix) in axes.into_iter().zip(["x", "y", "z"]) {
            raws.push(Raw {
                name: format!("{prefix}{suffix}"),
                axis: a,
                spans: [span.clone(), span.clone(), span.clone()],
                sigma: t.sigma.clone(),
                rate: t.failure_rate.clone(),
                group: t.group.clone(),
                generated: t.rotation.as_ref().map(|_| "[[triad]]"),
                triad: Some((i, prefix.clone())),
            });
        }
    }
    for (i, s) in doc.solid.iter().enumerate() {
        let kind = s.kind.get_ref();
        let span = s.kind.span();
        let axes = generators::solid(kind, s.axes.as_deref().unwrap_or("faces"))
            .map_err(|e| cx.at(span.clone(), format!("solid: {e}")))?;
        let r = rotation(&s.rotation)?;
        let prefix = s
            .name
            .as_ref()
            .map(|t| t.get_ref().clone())
            .unwrap_or(format!("{kind}{}-", i + 1));
        for (k, a) in axes.into_iter().enumerate() {
            let a = match &r {
                Some(r) => {
                    generators::rotate(r, &a, &to_f64).map_err(|e| cx.at(span.clone(), e))?
                }
                None => a,
            };
            raws.push(Raw {
                name: format!("{prefix}{}", k + 1),
                axis: a,
                spans: [span.clone(), span.clone(), span.clone()],
                sigma: s.sigma.clone(),
                rate: s.failure_rate.clone(),
                group: s.group.clone(),
                generated: Some("[[solid]]"),
                triad: None,
            });
        }
    }
    build(
        &cx,
        doc.name.map(Spanned::into_inner),
        alpha_deg,
        raws,
        meter.into_inner(),
    )
}

fn build(
    cx: &Ctx,
    name: Option<String>,
    alpha_deg: Option<f64>,
    raws: Vec<Raw>,
    mut meter: budget::WorkMeter,
) -> Result<UserArray> {
    let n = raws.len();
    if n < 3 {
        return Err(cx.file(format!(
            "{n} sensor(s): an array needs at least three (add [[sensor]], [[cone]], [[triad]] or [[solid]])"
        )));
    }
    if n > MAX_SENSORS {
        return Err(cx.file(format!("{n} sensors: at most {MAX_SENSORS}")));
    }
    for (i, r) in raws.iter().enumerate() {
        if r.name.is_empty() {
            return Err(cx.at(r.spans[0].clone(), "a sensor name is empty"));
        }
        if let Some(j) = raws[..i].iter().position(|q| q.name == r.name) {
            let (l, _) = line_col(cx.src, raws[j].spans[0].start);
            return Err(cx.at(
                r.spans[0].clone(),
                format!("duplicate sensor name '{}' (first at line {l})", r.name),
            ));
        }
        for (k, v) in r.axis.iter().enumerate() {
            if let Value::Num(x) = v {
                if !x.is_finite() {
                    return Err(cx.at(
                        r.spans[k].clone(),
                        format!("sensor '{}': axis entry {} is not finite", r.name, k + 1),
                    ));
                }
            }
        }
    }
    let sensors: Vec<String> = raws.iter().map(|r| r.name.clone()).collect();
    let groups = check_group_names(cx, &raws)?;
    let mut triads: Vec<(String, [usize; 3])> = Vec::new();
    for (j, r) in raws.iter().enumerate() {
        if let Some((i, name)) = &r.triad {
            match triads.get_mut(*i) {
                Some((_, s)) => s[j - s[0]] = j,
                None => triads.push((name.clone(), [j; 3])),
            }
        }
    }
    let exact = raws.iter().all(|r| r.axis.iter().all(Value::is_exact));
    let mut tower = Tower::new();
    // The file's meter (`meter`, which charged the generators' expressions first): each
    // operation of its entries, the lengths of its axes and det HᵀH, charged before it
    // runs (WorkMeter::check_entry_ops, check_rows_gram).
    // σ and λ, exactly.
    let mut sigma = Vec::with_capacity(n);
    let mut rates = Vec::with_capacity(n);
    for r in &raws {
        sigma.push(positive(cx, &r.sigma, &mut tower, &r.name, "sigma", false)?);
        let l = positive(cx, &r.rate, &mut tower, &r.name, "failure_rate", true)?;
        rates.push(Q(l.as_rational().cloned().unwrap_or_default()));
    }
    check_group_rates(cx, &raws, &rates)?;
    let sigma_f64: Vec<f64> = sigma.iter().map(|s| s.to_f64()).collect();
    check_sigma_ratio(cx, &raws, &sigma_f64)?;
    let file_name = Path::new(&cx.path)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let name = name.unwrap_or(file_name);
    if exact {
        let mut h = Vec::with_capacity(n);
        for r in &raws {
            let mut row = Vec::with_capacity(3);
            for (k, v) in r.axis.iter().enumerate() {
                let Value::Exact(t) = v else { unreachable!() };
                let x = parse_entry_metered(t, &mut tower, &mut meter)
                    .map_err(|e| entry_error(cx, r, k, t, &e.to_string()))?;
                row.push(x);
            }
            h.push(row);
        }
        let fixed = budget::is_fixed(&Matrix::from_rows(h.clone()));
        for (r, row) in raws.iter().zip(&h) {
            let shapes: Vec<Shape> = row.iter().map(Shape::of_alpha_poly).collect();
            let mut ops = entry_work::squared_length_ops(&shapes);
            if fixed {
                ops += entry_work::scaled_row_ops(&shapes);
            }
            meter
                .check_entry_ops(ops, || {
                    format!(
                        "the squared length of its axis{} (entries of degree {} with {}-bit \
                         coefficients, {} level(s) of square roots)",
                        if fixed {
                            " and the axis scaled by its largest entry"
                        } else {
                            ""
                        },
                        shapes.iter().map(|x| x.size.degree).max().unwrap_or(0),
                        shapes.iter().map(|x| x.size.bits).max().unwrap_or(0),
                        shapes.iter().map(|x| x.depth).max().unwrap_or(0)
                    )
                })
                .map_err(|why| cx.at(r.spans[0].clone(), format!("sensor '{}': {why}", r.name)))?;
        }
        let work_place = work_place(cx, &raws, &h, &sigma);
        let array = SensorArray {
            name: name.clone(),
            sensors: sensors.clone(),
            h: Matrix::from_rows(h),
            tower,
        };
        let mut weights = Vec::with_capacity(n);
        for (j, l2) in array.squared_lengths().iter().enumerate() {
            let r = &raws[j];
            if l2.is_zero() {
                return Err(cx.at(
                    r.spans[0].clone(),
                    format!("sensor '{}': the axis is zero", r.name),
                ));
            }
            if !l2.is_constant() {
                return Err(cx.at(
                    r.spans[0].clone(),
                    format!(
                        "sensor '{}': the axis length² {} depends on α; write an axis of constant length",
                        r.name,
                        // Computed, and as long as the entries make it (2.5 KB from the
                        // claims fuzz): shown cut as a quote is.
                        crate::error::quote(&l2.fmt_u())
                    ),
                ));
            }
            let c = l2.parts()[0].coeff(0);
            let (sc, ss) = (Shape::of_surd(&c), Shape::of_surd(&sigma[j]));
            let s2c = Shape {
                size: budget::Size {
                    bits: 2 * ss.size.bits + sc.size.bits,
                    degree: 0,
                },
                depth: ss.depth.max(sc.depth),
                parts: 1,
            };
            meter
                .check_entry_ops(
                    entry_work::product_ops(ss, ss)
                        + entry_work::product_ops(ss, sc)
                        + entry_work::inverse_ops(s2c),
                    || {
                        format!(
                            "the weight 1/(σ²·|h|²) of a number with {}-bit coordinates",
                            s2c.size.bits
                        )
                    },
                )
                .map_err(|why| cx.at(r.spans[0].clone(), format!("sensor '{}': {why}", r.name)))?;
            let w = (sigma[j].clone() * &sigma[j] * &c)
                .inv()
                .map_err(|e| cx.at(r.spans[0].clone(), e))?;
            weights.push(w);
        }
        let parametric = array.is_parametric();
        if n > MAX_EXACT_SENSORS {
            return Err(cx.file(format!(
                "{n} exact sensors: the exhaustive exact analysis takes at most {MAX_EXACT_SENSORS} \
                 (write one entry as a plain float to analyse in f64)"
            )));
        }
        // det HᵀH of the whole array, charged first (WorkMeter::check_rows_gram: a
        // family's as the reliability charges each set's), on a meter of its own.
        meter.check_rows_gram(n, &array.h).map_err(|why| {
            Error::Input(format!(
                "{work_place}: the rank of H (det HᵀH of every sensor): {why}"
            ))
        })?;
        if array.h.gram().det().is_zero() {
            return Err(cx.file("the axes span fewer than three dimensions (rank H < 3)"));
        }
        let unit_axes = if parametric {
            alpha_deg.map(|d| crate::algebra::sym3::unit_rows(&array.h_f64(d.to_radians())))
        } else {
            array
                .scaled_rows_f64()
                .map(|h| crate::algebra::sym3::unit_rows(&h))
        };
        if !parametric && alpha_deg.is_some() {
            // harmless: nothing depends on α
        }
        let arr = UserArray {
            name,
            sensors,
            exact: Some(ExactPart {
                array,
                weights,
                sigma,
                work_place,
            }),
            parametric,
            alpha_deg,
            unit_axes,
            sigma_f64,
            failure_rates: rates,
            groups,
            decimals: None,
            triads,
        };
        check_some_part_tolerable(cx, &arr)?;
        return Ok(arr);
    }
    // The float array.
    let mut axes = Vec::with_capacity(n);
    let mut parametric = false;
    for r in &raws {
        let mut a = [0.0; 3];
        for (k, v) in r.axis.iter().enumerate() {
            a[k] = match v {
                Value::Num(x) => *x,
                Value::Exact(t) => {
                    let mut tw = tower.clone();
                    let x = parse_entry_metered(t, &mut tw, &mut meter)
                        .map_err(|e| entry_error(cx, r, k, t, &e.to_string()))?;
                    if !x.is_constant() {
                        parametric = true;
                        let Some(d) = alpha_deg else {
                            return Err(cx.at(
                                r.spans[k].clone(),
                                format!(
                                    "sensor '{}': {} depends on α in a float array: give alpha_deg",
                                    r.name,
                                    quote(t)
                                ),
                            ));
                        };
                        x.eval_alpha_f64(d.to_radians())
                    } else {
                        x.eval_alpha_f64(0.0)
                    }
                }
            };
        }
        // Scaled by its largest entry first, so that a finite axis such as
        // [1e-170, 0, 0] or [1e200, 0, 0] is normalised, not lost to under-
        // or overflow of its squared length.
        let big = a.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        if big.is_finite() && big > 0.0 {
            a = a.map(|x| x / big);
        }
        let l2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        if !(l2.is_finite() && l2 > 0.0) || a.iter().any(|x| !x.is_finite()) {
            return Err(cx.at(
                r.spans[0].clone(),
                format!("sensor '{}': the axis is zero or not finite", r.name),
            ));
        }
        axes.push(a);
    }
    let unit = crate::algebra::sym3::unit_rows(&axes);
    let g = crate::algebra::sym3::gram(&unit);
    if crate::algebra::sym3::inv_trace(&g).is_none() {
        return Err(cx.file(format!(
            "the axes span fewer than three dimensions (rank H < 3 at relative det tolerance {:e})",
            crate::algebra::sym3::DET_RTOL
        )));
    }
    let decimals = (!parametric)
        .then(|| {
            let axes = raws
                .iter()
                .map(|r| {
                    let e: Option<Vec<BigRational>> = r
                        .axis
                        .iter()
                        .map(|v| match v {
                            Value::Num(x) => decimal(*x),
                            Value::Exact(t) => t.trim().parse::<BigRational>().ok(),
                        })
                        .collect();
                    e.map(|e| [e[0].clone(), e[1].clone(), e[2].clone()])
                })
                .collect::<Option<Vec<_>>>()?;
            let sigma2 = sigma
                .iter()
                .map(|x| x.as_rational().map(|q| q * q))
                .collect::<Option<Vec<_>>>()?;
            Some(Decimals { axes, sigma2 })
        })
        .flatten();
    let arr = UserArray {
        name,
        sensors,
        exact: None,
        parametric,
        alpha_deg,
        unit_axes: Some(unit),
        sigma_f64,
        failure_rates: rates,
        groups,
        decimals,
        triads,
    };
    check_some_part_tolerable(cx, &arr)?;
    Ok(arr)
}

/// Every name and the title of `doc` checked before anything else is read, so that
/// every message can quote a name in full ([`check_name`]: at most [`MAX_NAME_CHARS`]
/// characters, [`MAX_TITLE_CHARS`] for the title, no control character), at its line.
fn check_names(cx: &Ctx, doc: &FileDoc) -> Result<()> {
    let mut names: Vec<(&Spanned<String>, &str, usize)> = Vec::new();
    if let Some(t) = &doc.name {
        names.push((t, "array name", MAX_TITLE_CHARS));
    }
    let name = "sensor name";
    let prefix = "name prefix";
    for s in &doc.sensor {
        names.push((&s.name, name, MAX_NAME_CHARS));
        names.extend(s.group.iter().map(|g| (g, "group", MAX_NAME_CHARS)));
    }
    let generators = (doc.cone.iter().map(|c| (&c.name, &c.group)))
        .chain(doc.triad.iter().map(|t| (&t.name, &t.group)))
        .chain(doc.solid.iter().map(|s| (&s.name, &s.group)));
    for (n, g) in generators {
        names.extend(n.iter().map(|n| (n, prefix, MAX_NAME_CHARS)));
        names.extend(g.iter().map(|g| (g, "group", MAX_NAME_CHARS)));
    }
    for (t, what, max) in names {
        check_name(t.get_ref(), what, max).map_err(|m| cx.at(t.span(), m))?;
    }
    for s in &doc.solid {
        check_name(s.kind.get_ref(), "solid: kind", MAX_NAME_CHARS)
            .map_err(|m| cx.at(s.kind.span(), m))?;
    }
    Ok(())
}

/// The `group` of each sensor: a group name is not empty and is not the name of
/// a sensor outside any group (parts are named by their group or their sensor).
fn check_group_names(cx: &Ctx, raws: &[Raw]) -> Result<Vec<Option<String>>> {
    for r in raws {
        let Some(g) = &r.group else { continue };
        let name = g.get_ref();
        if name.trim().is_empty() {
            return Err(cx.at(
                g.span(),
                format!("sensor '{}': group name is empty", r.name),
            ));
        }
        if let Some(q) = raws.iter().find(|q| q.group.is_none() && &q.name == name) {
            return Err(cx.at(
                g.span(),
                format!(
                    "group '{name}' has the name of sensor '{}', which is outside any group: \
                     name the group differently",
                    q.name
                ),
            ));
        }
    }
    Ok(raws
        .iter()
        .map(|r| r.group.as_ref().map(|g| g.get_ref().clone()))
        .collect())
}

/// The sensors of one group fail as one part, so their failure rates must agree.
fn check_group_rates(cx: &Ctx, raws: &[Raw], rates: &[Q]) -> Result<()> {
    for (j, r) in raws.iter().enumerate() {
        let Some(g) = &r.group else { continue };
        let first = raws
            .iter()
            .position(|q| q.group.as_ref().map(|h| h.get_ref()) == Some(g.get_ref()))
            .unwrap_or(j);
        if rates[first] != rates[j] {
            let at = r.rate.as_ref().map_or(g.span(), |v| v.span());
            return Err(cx.at(
                at,
                format!(
                    "group '{}': sensor '{}' has failure_rate {} but sensor '{}' has {}; \
                     a group fails as one part, at one rate",
                    g.get_ref(),
                    r.name,
                    rates[j],
                    raws[first].name,
                    rates[first]
                ),
            ));
        }
    }
    Ok(())
}

/// With failure groups, at least one part's failure must leave three independent
/// axes; otherwise the groups make every failure fatal, which is a mistake in the file.
fn check_some_part_tolerable(cx: &Ctx, arr: &UserArray) -> Result<()> {
    if !arr.has_groups() {
        return Ok(());
    }
    let parts = arr.parts();
    let tolerable = (0..parts.len())
        .any(|p| arr.kept_spans(&super::parts::kept_sensors(&parts, arr.n(), &[p])));
    if tolerable {
        return Ok(());
    }
    let names: Vec<&str> = parts.iter().map(|p| p.name.as_str()).collect();
    Err(cx.file(format!(
        "the failure groups leave no part failure tolerable: losing any one of the parts {} \
         leaves fewer than three independent axes",
        names.join(", ")
    )))
}

/// The error of an axis entry: the user's text quoted, or for a generated axis
/// the generator named (its text is ours, not the user's).
fn entry_error(cx: &Ctx, r: &Raw, k: usize, t: &str, e: &str) -> Error {
    match r.generated {
        None => cx.at(
            r.spans[k].clone(),
            format!(
                "sensor '{}': axis entry {} {}: {e}",
                r.name,
                k + 1,
                quote(t)
            ),
        ),
        Some(g) => {
            let e =
                e.split_once(": ").map_or(
                    e,
                    |(head, rest)| {
                        if head.starts_with("column ") {
                            rest
                        } else {
                            e
                        }
                    },
                );
            cx.at(
                r.spans[k].clone(),
                format!(
                    "sensor '{}' of the {g} here: axis entry {}: {e}",
                    r.name,
                    k + 1
                ),
            )
        }
    }
}

/// A positive constant: σ (default 1) or λ (default 1, rational when `rational`).
/// The largest ratio σ_max/σⱼ the float path can weigh: its weights (σ_max/σⱼ)² stay
/// at most 10¹⁰⁰, so that det G_S, a product of three of them, stays inside the f64
/// range (docs/numeric.md, "Weights").
pub const SIGMA_RATIO_MAX: f64 = 1e50;

/// Exit 2, at the σ of the sensor concerned, when σ_max/σ_min > [`SIGMA_RATIO_MAX`]
/// (σ = 1e-320 beside σ = 1, or 1e300 beside 1).
fn check_sigma_ratio(cx: &Ctx, raws: &[Raw], sigma: &[f64]) -> Result<()> {
    let pick = |better: fn(f64, f64) -> bool| {
        (0..sigma.len()).fold(0, |b, j| if better(sigma[j], sigma[b]) { j } else { b })
    };
    let (lo, hi) = (pick(|x, y| x < y), pick(|x, y| x > y));
    let ratio = sigma[hi] / sigma[lo];
    if ratio <= SIGMA_RATIO_MAX {
        return Ok(());
    }
    let msg = format!(
        "σ = {:e} of sensor '{}' and σ = {:e} of sensor '{}' differ by a factor {}, \
         more than {SIGMA_RATIO_MAX:e}: the float path weighs by (σ_max/σ)², which must stay \
         at most 1e100 so that det G_S (a product of three weights) stays in the f64 range; \
         give the sensors σ closer together (beside a sensor this much better, the readings \
         of '{}' carry nothing: leave it out)",
        sigma[lo],
        raws[lo].name,
        sigma[hi],
        raws[hi].name,
        if ratio.is_finite() {
            format!("{ratio:.1e}")
        } else {
            "beyond 1e308".to_string()
        },
        raws[hi].name
    );
    let span = raws[lo]
        .sigma
        .as_ref()
        .or(raws[hi].sigma.as_ref())
        .map(|v| v.span());
    Err(match span {
        Some(sp) => cx.at(sp, msg),
        None => cx.file(msg),
    })
}

fn positive(
    cx: &Ctx,
    v: &Option<Spanned<Value>>,
    tower: &mut Tower,
    sensor: &str,
    what: &str,
    rational: bool,
) -> Result<Surd> {
    let Some(v) = v else { return Ok(Surd::one()) };
    let at = |m: String| cx.at(v.span(), format!("sensor '{sensor}': {what}: {m}"));
    let x = match v.get_ref() {
        Value::Num(x) => Surd::Rat(decimal(*x).ok_or_else(|| at(format!("{x} is not finite")))?),
        Value::Exact(t) => parse_surd(t, tower).map_err(|e| at(format!("{}: {e}", quote(t))))?,
    };
    budget::surd_size(&x).check(1).map_err(|e| match e {
        crate::algebra::AlgebraError::Parse { message, .. } => at(message),
        e => at(e.to_string()),
    })?;
    if x.signum() <= 0 {
        return Err(at(format!("{x} must be positive")));
    }
    if rational && x.as_rational().is_none() {
        return Err(at(format!("{x} must be rational")));
    }
    Ok(x)
}

/// The exact decimal that `x` prints as (0.1 → 1/10).
pub fn decimal(x: f64) -> Option<BigRational> {
    if !x.is_finite() {
        return None;
    }
    let s = format!("{x}");
    let (neg, s) = s
        .strip_prefix('-')
        .map_or((false, s.as_str()), |r| (true, r));
    let (int, frac) = s.split_once('.').unwrap_or((s, ""));
    let digits: BigInt = format!("{int}{frac}").parse().ok()?;
    let den = num_traits::pow(BigInt::from(10), frac.len());
    let q = BigRational::new(digits, den);
    Some(if neg { -q } else { q })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimals() {
        assert_eq!(decimal(0.1).unwrap(), BigRational::new(1.into(), 10.into()));
        assert_eq!(
            decimal(-2.5).unwrap(),
            BigRational::new((-5).into(), 2.into())
        );
        assert_eq!(decimal(3.0).unwrap(), BigRational::from_integer(3.into()));
    }

    #[test]
    fn line_columns() {
        assert_eq!(line_col("ab\ncd", 4), (2, 2));
    }

    /// An axis whose length² depends on α is refused at its line with that length²
    /// cut as a quote: it was printed whole (2.5 KB, from the claims fuzz of
    /// `tests/it/hostile.rs`), as long as the entries make it.
    #[test]
    fn a_length_that_depends_on_alpha_is_shown_cut() {
        let big = "1234567890123456789012345678901234567890";
        let src = format!(
            "[[sensor]]\nname = \"a\"\naxis = [\"{big}*s\", \"0\", \"{big}*c*s+1\"]\n[[sensor]]\nname = \"b\"\naxis = [0, 1, 0]\n[[sensor]]\nname = \"c\"\naxis = [0, 0, 1]\n"
        );
        let Err(e) = parse_str(&src, "a.toml") else {
            panic!("accepted");
        };
        let e = e.to_string();
        assert!(e.starts_with("a.toml:3:"), "{e}");
        assert!(
            e.contains("depends on α") && e.contains("characters)"),
            "{e}"
        );
        assert!(e.len() < 300, "{} bytes: {e}", e.len());
    }
}
