//! Reading a claims file (format: `docs/claims.md`): its arrays resolved, its claims
//! typed and checked before anything is decided. Every problem is an
//! [`Error::Input`] naming the file, the line and the column.

use crate::algebra::{parse_real_alg, RealAlg};
use crate::array::file::{parse_doc, FileDoc};
use crate::array::{system, SensorArray};
use crate::error::{Error, Result};
use serde::Deserialize;
use std::ops::Range;
use std::path::{Path, PathBuf};
use toml::Spanned;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Doc {
    title: Option<String>,
    #[serde(default)]
    array: Vec<ArrayDoc>,
    #[serde(default)]
    claim: Vec<Spanned<ClaimDoc>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ArrayDoc {
    id: Spanned<String>,
    system: Option<Spanned<String>>,
    file: Option<Spanned<String>>,
    inline: Option<Spanned<FileDoc>>,
    u: Option<Spanned<String>>,
}

/// The fields a claim (or a part of an `all` claim) may have; which are needed
/// depends on `kind`.
#[derive(Deserialize, Clone)]
#[serde(deny_unknown_fields)]
struct ClaimDoc {
    id: Option<Spanned<String>>,
    statement: Option<String>,
    source: Option<String>,
    kind: Spanned<String>,
    array: Option<Spanned<String>>,
    arrays: Option<Vec<Spanned<String>>>,
    m: Option<Spanned<i64>>,
    k: Option<Spanned<i64>>,
    n: Option<Vec<Spanned<i64>>>,
    op: Option<Spanned<String>>,
    value: Option<Spanned<String>>,
    at: Option<Spanned<String>>,
    u: Option<Spanned<toml::Value>>,
    count: Option<Spanned<i64>>,
    failed: Option<Vec<Spanned<String>>>,
    polynomial: Option<Spanned<String>>,
    mttf: Option<Spanned<String>>,
    detected: Option<Spanned<String>>,
    isolated: Option<Spanned<String>>,
    objective: Option<Spanned<String>>,
    starts: Option<Spanned<i64>>,
    seed: Option<Spanned<i64>>,
    lemma: Option<Spanned<String>>,
    parts: Option<Vec<Spanned<ClaimDoc>>>,
    relations: Option<Spanned<toml::Value>>,
    names: Option<Vec<Spanned<String>>>,
    valid: Option<Spanned<String>>,
    removed: Option<Vec<Spanned<String>>>,
    moves: Option<Vec<Spanned<String>>>,
}

/// An array of the file: a family in α, or one instance at an exact u.
#[derive(Clone, Debug)]
pub struct ArraySpec {
    /// Its id in the file.
    pub id: String,
    /// Where it came from, in words.
    pub origin: String,
    /// The array (unit rows; parametric in α unless an instance).
    pub array: SensorArray,
    /// The exact u = sin²α of an instance.
    pub u: Option<RealAlg>,
}

/// A comparison.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    /// `=`
    Eq,
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `>`
    Gt,
    /// `>=`
    Ge,
}

impl Op {
    /// Whether `sign(lhs − rhs)` satisfies the comparison.
    pub fn holds(self, sign: i32) -> bool {
        match self {
            Op::Eq => sign == 0,
            Op::Lt => sign < 0,
            Op::Le => sign <= 0,
            Op::Gt => sign > 0,
            Op::Ge => sign >= 0,
        }
    }
    /// The symbol.
    pub fn as_str(self) -> &'static str {
        match self {
            Op::Eq => "=",
            Op::Lt => "<",
            Op::Le => "≤",
            Op::Gt => ">",
            Op::Ge => "≥",
        }
    }
}

/// What a value claim compares.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Quantity {
    /// E_R(n,m)².
    Er2(usize),
    /// E_T² of the array without the `failed` sensors.
    Et2(Vec<usize>),
    /// E_x(axis)² (axis 0, 1, 2) without the `failed` sensors.
    Ex2(usize, Vec<usize>),
}

/// Where a family's value is compared.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Place {
    /// For every α in (0°, 90°) (a fixed array: its one value).
    Identically,
    /// At the global minimisers of E_R(n,m)² over α.
    Minimiser(usize),
}

/// Detection/isolation words.
pub use crate::analyses::fdi::Ability;

/// An objective of `optimal`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Objective {
    /// E_R(n,m)².
    Er(usize),
    /// The parity-column index (max cos² between two columns of V).
    Parity,
}

/// A lemma of `docs/claims.md`, proved once, instantiated on arrays.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Lemma {
    /// tr G⁻¹ ≥ 9/tr G, equality iff G = (tr G/3)·I (AM–HM on the eigenvalues).
    TraceBound,
    /// A tight frame of n ≥ 4 unit axes has E_T² = 9(n−2)/(n(n−3)) after any one failure.
    ShermanMorrison,
    /// k faults are detected when every n−k axes span, isolated when every n−2k
    /// axes span; for n = 4, 5 (k = 1) and n = 7 (k = 2) the converse too.
    Spanning,
    /// No rank-3 array of six sensors isolates every double fault.
    SixDouble,
}

/// Where a parity relation is claimed to hold, for α in (0°, 90°) (a fixed array:
/// `Identically` is "rᵀH = 0", `Never` is "rᵀH ≠ 0").
#[derive(Clone, Debug)]
pub enum Validity {
    /// For every α.
    Identically,
    /// Only at some angles; at exactly these u = sin²α when they are given.
    At(Option<Vec<RealAlg>>),
    /// At no α.
    Never,
}

/// Parity relations of a claim: their names and coefficient expressions (one a sensor,
/// in the array's order; in s, c, u for a family or an array at one angle).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Relations {
    /// Their names (`r1`, `r2`, … unless given).
    pub names: Vec<String>,
    /// Their coefficients, as written.
    pub coefficients: Vec<Vec<String>>,
}

/// What a claim says, typed.
#[derive(Clone, Debug)]
pub enum Kind {
    /// A value compared with an exact expression.
    Compare {
        /// What.
        quantity: Quantity,
        /// How.
        op: Op,
        /// The right-hand side (an expression in u, s, c).
        value: String,
        /// Where.
        place: Place,
    },
    /// The global minimisers of E_R(n,m)² over α.
    Minimisers {
        /// m.
        m: usize,
        /// Their number, when claimed.
        count: Option<usize>,
        /// Their u = sin²α, when claimed.
        u: Option<Vec<RealAlg>>,
    },
    /// Every set of k failures leaves three spanning axes.
    Tolerates(usize),
    /// The reliability polynomial in R and/or the MTTF (units of t0).
    Reliability {
        /// The polynomial, when claimed.
        polynomial: Option<String>,
        /// The MTTF, when claimed.
        mttf: Option<String>,
    },
    /// n − rank H.
    ParityDimension(usize),
    /// Each relation vᵀω = 0 holds for error-free outputs (vᵀH = 0) as claimed.
    Relation {
        /// The relations.
        relations: Relations,
        /// Where they are claimed valid.
        valid: Validity,
    },
    /// The relations (each valid) span the whole parity space {v : vᵀH = 0}.
    ParitySpan(Relations),
    /// A fault on one sensor moves exactly the relations named (those with a nonzero
    /// coefficient of that sensor).
    Moves {
        /// The relations.
        relations: Relations,
        /// The failed sensor's name.
        failed: String,
        /// The names of the relations claimed to move.
        moves: Vec<String>,
    },
    /// Detection/isolation of k simultaneous failures.
    Fdi {
        /// Sensors failed and taken out first (the FDI of the rest: sequential).
        removed: Vec<usize>,
        /// k.
        k: usize,
        /// The claimed detection, if any.
        detected: Option<Ability>,
        /// The claimed isolation, if any.
        isolated: Option<Ability>,
    },
    /// The array is optimal among all arrays of its n for the objective.
    Optimal {
        /// The objective.
        objective: Objective,
        /// Random starts of the search.
        starts: usize,
        /// Its seed.
        seed: u64,
    },
    /// No array of n axes has a smaller E_R(n,m)² than `value`(n) (an expression in n),
    /// for each n listed: a seeded search for each.
    LowerBound {
        /// m.
        m: usize,
        /// The n decided.
        n: Vec<usize>,
        /// The bound, an expression in n.
        value: String,
        /// Random starts per search.
        starts: usize,
        /// Seed.
        seed: u64,
    },
    /// A lemma, instantiated on the arrays.
    Lemma(Lemma),
    /// Every part holds.
    All(Vec<ClaimSpec>),
}

/// A claim, read and checked.
#[derive(Clone, Debug)]
pub struct ClaimSpec {
    /// Its id (parts of an `all` get `<id>/<k>`).
    pub id: String,
    /// In words.
    pub statement: String,
    /// Where it comes from.
    pub source: String,
    /// The arrays it is about (indices into [`ClaimsFile::arrays`]); a claim about
    /// several holds when it holds for each.
    pub arrays: Vec<usize>,
    /// What it says.
    pub kind: Kind,
}

/// A claims file, read.
#[derive(Clone, Debug)]
pub struct ClaimsFile {
    /// The file.
    pub path: String,
    /// Its title.
    pub title: String,
    /// Its arrays.
    pub arrays: Vec<ArraySpec>,
    /// Its claims, in order.
    pub claims: Vec<ClaimSpec>,
}

/// Most random starts one search of a claims file may take.
pub const MAX_STARTS: i64 = 4096;
/// Most sensors in a search of a claims file.
pub const MAX_SEARCH_N: i64 = 16;

/// Most arrays a claims file may declare (each is read, made exact and made unit when
/// the file is read, whether a claim names it or not: 26000 arrays naming one file of
/// 16 axes ran past 60 s and 400 MB).
pub const MAX_ARRAYS: usize = 64;

struct Cx<'a> {
    path: String,
    src: &'a str,
    /// The work units of the searches of the file's `optimal` and `lower_bound`
    /// claims so far ([`search_units`]), held to
    /// [`MAX_FLOAT_WORK`](crate::algebra::budget::MAX_FLOAT_WORK) for the whole file.
    searches: std::cell::Cell<f64>,
    /// The file's meter of the normalisation of its arrays' axes ([`unit_rows`]: the
    /// square roots of their squared lengths, [`WorkMeter::check_tower_sqrt`]).
    ///
    /// [`WorkMeter::check_tower_sqrt`]: crate::algebra::budget::WorkMeter::check_tower_sqrt
    meter: std::cell::RefCell<crate::algebra::budget::WorkMeter>,
}

/// The work units of one search of a claim, as the search charges them
/// (`analyses::design::search_work::units`, at the default iterations): `starts`
/// random starts and `given` starts of the claim's array, over arrays of `n` axes.
fn search_units(o: Objective, n: usize, starts: usize, given: usize) -> Result<f64> {
    use crate::analyses::design::{search_work, FailureTable, Objective as Searched, Term};
    let term = match o {
        Objective::Er(m) => Term::Er(m),
        Objective::Parity => Term::Parity,
    };
    let obj = Searched {
        terms: vec![(1.0, term)],
    };
    let table = FailureTable::new(n, obj.max_failures(n)).map_err(Error::Inconsistency)?;
    let iters = crate::analyses::design::SearchOptions::default().max_iters;
    Ok(search_work::units(&obj, &table, starts + given, iters))
}

impl Cx<'_> {
    /// Adds a claim's searches (`units`, [`search_units`]) to the file's, refusing at
    /// `span` when the file's would pass
    /// [`MAX_FLOAT_WORK`](crate::algebra::budget::MAX_FLOAT_WORK): one budget for the
    /// searches of one command run, as for `optimize`'s one search (each search alone
    /// was held to it, past it exit 1, and their number was not).
    fn charge_searches(&self, span: Range<usize>, claim: &str, units: f64) -> Result<()> {
        use crate::algebra::budget::MAX_FLOAT_WORK;
        let total = self.searches.get() + units;
        if total <= MAX_FLOAT_WORK as f64 {
            self.searches.set(total);
            return Ok(());
        }
        Err(self.at(
            span,
            format!(
                "claim '{claim}': its search over the sphere (about {:.0} work units) brings \
                 the searches of this file to about {:.0}, over the work budget of a float \
                 computation ({MAX_FLOAT_WORK} units of about 1 ms, for the searches of one \
                 file; docs/input.md): give fewer starts, fewer sizes n or fewer search claims",
                units.ceil(),
                total.ceil()
            ),
        ))
    }

    fn at(&self, span: Range<usize>, msg: impl std::fmt::Display) -> Error {
        let upto = &self.src[..span.start.min(self.src.len())];
        let line = upto.matches('\n').count() + 1;
        let col = upto.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
        // Every text of the user's a message quotes ('…') is cut and escaped here.
        let msg = crate::error::cut_quoted(&msg.to_string());
        Error::Input(format!("{}:{line}:{col}: {msg}", self.path))
    }
}

/// Reads a claims file; arrays given by `file` are found relative to its folder. Both
/// are read as an array file is ([`crate::array::file::read_user_file`]: a regular file
/// of at most [`crate::algebra::budget::MAX_FILE_BYTES`], so a FIFO never blocks, a
/// device is never read and no file is read past the cap).
pub fn read(path: &Path) -> Result<ClaimsFile> {
    let src = crate::array::file::read_user_file(path, "a claims file")
        .map_err(|m| Error::Input(format!("{}: {m}", crate::error::show_path(path))))?;
    let base = path.parent().map(Path::to_path_buf).unwrap_or_default();
    parse_str(&src, &crate::error::show_path(path), &base)
}

/// [`read`] on a string; `path` names it in messages, `base` is the folder of
/// array files.
pub fn parse_str(src: &str, path: &str, base: &Path) -> Result<ClaimsFile> {
    let cx = Cx {
        path: path.to_string(),
        src,
        searches: std::cell::Cell::new(0.0),
        meter: Default::default(),
    };
    let doc: Doc = toml::from_str(src).map_err(|e| {
        let m = crate::error::cut_backticked(e.message().trim_end());
        match e.span() {
            Some(sp) => cx.at(sp, m),
            None => Error::Input(format!("{path}: {m}")),
        }
    })?;
    if doc.array.len() > MAX_ARRAYS {
        return Err(cx.at(
            doc.array[MAX_ARRAYS].id.span(),
            format!(
                "{} arrays: a claims file declares at most {MAX_ARRAYS}",
                doc.array.len()
            ),
        ));
    }
    let mut arrays: Vec<ArraySpec> = Vec::new();
    for a in doc.array {
        let id = a.id.get_ref().clone();
        crate::error::check_name(&id, "array id", crate::error::MAX_NAME_CHARS)
            .map_err(|m| cx.at(a.id.span(), m))?;
        if arrays.iter().any(|b| b.id == id) {
            return Err(cx.at(a.id.span(), format!("duplicate array id '{id}'")));
        }
        arrays.push(resolve_array(&cx, a, base)?);
    }
    let mut claims: Vec<ClaimSpec> = Vec::new();
    for c in &doc.claim {
        let spec = claim(&cx, c, &arrays, None)?;
        if claims.iter().any(|d| d.id == spec.id) {
            return Err(cx.at(c.span(), format!("duplicate claim id '{}'", spec.id)));
        }
        claims.push(spec);
    }
    if claims.is_empty() {
        return Err(Error::Input(format!(
            "{path}: no [[claim]]: a claims file states at least one claim"
        )));
    }
    Ok(ClaimsFile {
        path: path.to_string(),
        title: doc.title.unwrap_or_else(|| path.to_string()),
        arrays,
        claims,
    })
}

fn resolve_array(cx: &Cx, a: ArrayDoc, base: &Path) -> Result<ArraySpec> {
    let id = a.id.get_ref().clone();
    let given = a.system.is_some() as u8 + a.file.is_some() as u8 + a.inline.is_some() as u8;
    if given != 1 {
        return Err(cx.at(
            a.id.span(),
            format!("array '{id}': give exactly one of system, file or [array.inline]"),
        ));
    }
    let (array, origin) = if let Some(s) = &a.system {
        let arr = system(s.get_ref()).map_err(|_| {
            cx.at(
                s.span(),
                format!(
                    "array '{id}': unknown system '{}' (one of 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2)",
                    s.get_ref()
                ),
            )
        })?;
        (arr, format!("system {} of TM-296", s.get_ref()))
    } else if let Some(f) = &a.file {
        let p: PathBuf = base.join(f.get_ref());
        let text = crate::array::file::read_user_file(&p, "an array file").map_err(|m| {
            cx.at(
                f.span(),
                format!(
                    "array {}: {}: {m}",
                    crate::error::quote(&id),
                    crate::error::show_path(&p)
                ),
            )
        })?;
        let ua = crate::array::file::parse_str(&text, &crate::error::show_path(&p))?;
        (
            exact_part(cx, f.span(), &id, ua)?,
            format!("file {}", f.get_ref()),
        )
    } else {
        let inline = a.inline.expect("one of three");
        let span = inline.span();
        let ua = parse_doc(inline.into_inner(), cx.src, &cx.path)?;
        (exact_part(cx, span, &id, ua)?, "inline".to_string())
    };
    let mut array = unit_rows(cx, a.id.span(), &id, array)?;
    array.name = id.clone();
    let u = match &a.u {
        None => None,
        Some(t) => {
            if !array.is_parametric() {
                return Err(cx.at(
                    t.span(),
                    format!("array '{id}': u is given but the array does not depend on α"),
                ));
            }
            let u = parse_u(cx, t)?;
            array = instance(&array, &u).map_err(|e| cx.at(t.span(), e))?;
            Some(u)
        }
    };
    Ok(ArraySpec {
        id,
        origin,
        array,
        u,
    })
}

fn exact_part(
    cx: &Cx,
    span: Range<usize>,
    id: &str,
    ua: crate::array::file::UserArray,
) -> Result<SensorArray> {
    let Some(e) = ua.exact else {
        return Err(cx.at(
            span,
            format!("array '{id}': a claims file needs exact axes (a plain float makes the array inexact)"),
        ));
    };
    if e.sigma.iter().any(|s| s != &crate::algebra::Surd::int(1)) {
        return Err(cx.at(
            span,
            format!("array '{id}': claims assume equal unit sensor errors; remove sigma"),
        ));
    }
    Ok(e.array)
}

/// Divides every row by its length (a constant; √ taken in the array's tower), each
/// square root charged to the file's meter before it is taken.
fn unit_rows(cx: &Cx, span: Range<usize>, id: &str, mut a: SensorArray) -> Result<SensorArray> {
    use crate::algebra::{AlphaPoly, Field, Poly, Surd};
    let lens = a.squared_lengths();
    for (j, l2) in lens.iter().enumerate() {
        let c = l2.parts()[0].coeff(0);
        if c == Surd::int(1) {
            continue;
        }
        cx.meter
            .borrow_mut()
            .check_tower_sqrt(&c, &a.tower, || {
                format!(
                    "array '{id}': normalising axis {} (the square root of its squared length)",
                    j + 1
                )
            })
            .map_err(|m| cx.at(span.clone(), m))?;
        let l = a.tower.sqrt(&c).and_then(|l| l.inv()).map_err(|e| {
            cx.at(
                span.clone(),
                format!("array '{id}': normalising an axis: {e}"),
            )
        })?;
        let k = AlphaPoly::scalar(Poly::constant(l));
        for i in 0..3 {
            let x = a.h.get(j, i).clone() * &k;
            a.h.set(j, i, x);
        }
    }
    Ok(a)
}

/// The array at the exact angle u = sin²α (degree ≤ 2), as a fixed array.
pub fn instance(a: &SensorArray, u: &RealAlg) -> std::result::Result<SensorArray, String> {
    use crate::algebra::{AlphaPoly, Poly};
    let (tower, s, c) =
        crate::claims::support::angle_in(&a.name, u, &a.tower).map_err(|e| e.message)?;
    let h = crate::analyses::parity::h_at(a, &s, &c);
    Ok(SensorArray {
        name: a.name.clone(),
        sensors: a.sensors.clone(),
        h: h.map(|x| AlphaPoly::scalar(Poly::constant(x.clone()))),
        tower,
    })
}

fn parse_u(cx: &Cx, t: &Spanned<String>) -> Result<RealAlg> {
    let u = parse_real_alg(t.get_ref()).map_err(|e| {
        cx.at(
            t.span(),
            format!("u = '{}' does not parse: {e}", t.get_ref()),
        )
    })?;
    let zero = RealAlg::from_rational(&num_rational::BigRational::from_integer(0.into()));
    let one = RealAlg::from_rational(&num_rational::BigRational::from_integer(1.into()));
    if u.cmp(&zero).is_le() || u.cmp(&one).is_ge() {
        return Err(cx.at(t.span(), format!("u = {u} is not in (0, 1)")));
    }
    Ok(u)
}

const KINDS: &str =
    "er2, et2, ex2, minimisers, tolerates, reliability, parity_dimension, relation, parity_span, moves, fdi, bound, optimal, lower_bound, lemma, all";

fn claim(
    cx: &Cx,
    c: &Spanned<ClaimDoc>,
    arrays: &[ArraySpec],
    parent: Option<(&str, usize)>,
) -> Result<ClaimSpec> {
    let d = c.get_ref();
    let span = c.span();
    let id = match (&d.id, parent) {
        (Some(i), _) => i.get_ref().clone(),
        (None, Some((p, k))) => format!("{p}/{k}"),
        (None, None) => return Err(cx.at(span, "a claim needs an id")),
    };
    if let Some(i) = &d.id {
        crate::error::check_name(&id, "claim id", crate::error::MAX_NAME_CHARS)
            .map_err(|m| cx.at(i.span(), m))?;
    }
    if id.is_empty() || id.chars().any(char::is_whitespace) {
        return Err(cx.at(span, format!("claim id '{id}': empty or with spaces")));
    }
    let need_text = |v: &Option<String>, what: &str| -> Result<String> {
        match (v, parent) {
            (Some(s), _) => Ok(s.clone()),
            (None, Some(_)) => Ok(String::new()),
            (None, None) => Err(cx.at(span.clone(), format!("claim '{id}': {what} is missing"))),
        }
    };
    let statement = need_text(&d.statement, "statement")?;
    let source = need_text(&d.source, "source")?;
    let kind_name = d.kind.get_ref().as_str();
    let kspan = d.kind.span();
    let at = |sp: Range<usize>, msg: String| cx.at(sp, format!("claim '{id}': {msg}"));
    // The arrays.
    let lookup = |s: &Spanned<String>| -> Result<usize> {
        arrays
            .iter()
            .position(|a| &a.id == s.get_ref())
            .ok_or_else(|| {
                at(
                    s.span(),
                    format!(
                        "no array {} in this file (declare it in [[array]])",
                        crate::error::quote(s.get_ref())
                    ),
                )
            })
    };
    let mut idx: Vec<usize> = Vec::new();
    if let Some(a) = &d.array {
        idx.push(lookup(a)?);
    }
    for a in d.arrays.iter().flatten() {
        idx.push(lookup(a)?);
    }
    if !KINDS.split(", ").any(|k| k == kind_name) {
        return Err(at(
            kspan,
            format!("unknown kind '{kind_name}' (one of {KINDS})"),
        ));
    }
    let array_free = matches!(kind_name, "lower_bound" | "all");
    if idx.is_empty() && !array_free && kind_name != "lemma" {
        return Err(at(
            span.clone(),
            format!("kind '{kind_name}' needs array or arrays"),
        ));
    }
    let min_n = idx.iter().map(|&i| arrays[i].array.n()).min().unwrap_or(0);
    let uint = |v: &Option<Spanned<i64>>, what: &str| -> Result<Option<usize>> {
        match v {
            None => Ok(None),
            Some(x) if *x.get_ref() < 0 => Err(at(
                x.span(),
                format!("{what} = {} is negative", x.get_ref()),
            )),
            Some(x) => Ok(Some(*x.get_ref() as usize)),
        }
    };
    let need_uint = |v: &Option<Spanned<i64>>, what: &str| -> Result<usize> {
        uint(v, what)?.ok_or_else(|| at(kspan.clone(), format!("kind '{kind_name}' needs {what}")))
    };
    let m_checked =
        |v: &Option<Spanned<i64>>, what: &str, max_of: &dyn Fn(usize) -> usize| -> Result<usize> {
            let m = need_uint(v, what)?;
            if min_n > 0 && m > max_of(min_n) {
                let sp = v.as_ref().map_or(kspan.clone(), |x| x.span());
                return Err(at(
                    sp,
                    format!(
                        "{what} = {m} out of range: 0 … {} for an array of {min_n}",
                        max_of(min_n)
                    ),
                ));
            }
            Ok(m)
        };
    let text = |v: &Option<Spanned<String>>, what: &str| -> Result<String> {
        v.as_ref()
            .map(|x| x.get_ref().clone())
            .ok_or_else(|| at(kspan.clone(), format!("kind '{kind_name}' needs {what}")))
    };
    // An expression must parse (in u, s, c) before anything runs.
    let expr = |v: &Option<Spanned<String>>, what: &str| -> Result<String> {
        let t = text(v, what)?;
        crate::algebra::parse(&t).map_err(|e| {
            at(
                v.as_ref().expect("given").span(),
                format!("{what} '{t}' does not parse: {e}"),
            )
        })?;
        Ok(t)
    };
    let op = match &d.op {
        None => Op::Eq,
        Some(o) => match o.get_ref().as_str() {
            "=" | "==" => Op::Eq,
            "<" => Op::Lt,
            "<=" => Op::Le,
            ">" => Op::Gt,
            ">=" => Op::Ge,
            x => return Err(at(o.span(), format!("op '{x}': one of = < <= > >="))),
        },
    };
    let place = |m: usize| -> Result<Place> {
        match &d.at {
            None => Ok(Place::Identically),
            Some(a) => match a.get_ref().as_str() {
                "identically" => Ok(Place::Identically),
                "minimiser" => {
                    if idx.iter().any(|&i| !arrays[i].array.is_parametric()) {
                        return Err(at(a.span(), "at = \"minimiser\" needs an array that depends on α".into()));
                    }
                    Ok(Place::Minimiser(m))
                }
                x => Err(at(a.span(), format!("at '{x}': one of identically, minimiser (for one angle, declare an array with u)"))),
            },
        }
    };
    // The sensors a list names in array `a`, each once, in the order given.
    let sensors = |a: usize, list: &[Spanned<String>]| -> Result<Vec<usize>> {
        let mut out = Vec::new();
        for f in list {
            let j = arrays[a].array.index(f.get_ref()).ok_or_else(|| {
                at(
                    f.span(),
                    format!("array '{}' has no sensor '{}'", arrays[a].id, f.get_ref()),
                )
            })?;
            if out.contains(&j) {
                return Err(at(
                    f.span(),
                    format!("sensor '{}' named twice", f.get_ref()),
                ));
            }
            out.push(j);
        }
        Ok(out)
    };
    let failed = |a: usize| -> Result<Vec<usize>> {
        let mut out = sensors(a, d.failed.as_deref().unwrap_or(&[]))?;
        if arrays[a].array.n() < out.len() + 3 {
            return Err(at(
                kspan.clone(),
                format!(
                    "{} failed of {}: three must be left",
                    out.len(),
                    arrays[a].array.n()
                ),
            ));
        }
        out.sort_unstable();
        Ok(out)
    };
    let ability = |v: &Option<Spanned<String>>| -> Result<Option<Ability>> {
        match v {
            None => Ok(None),
            Some(x) => match x.get_ref().as_str() {
                "yes" => Ok(Some(Ability::Yes)),
                "no" => Ok(Some(Ability::No)),
                "conditional" => Ok(Some(Ability::Conditional)),
                w => Err(at(x.span(), format!("'{w}': one of yes, no, conditional"))),
            },
        }
    };
    let starts_seed = || -> Result<(usize, u64)> {
        let starts = match &d.starts {
            None => 24,
            Some(s) if *s.get_ref() < 1 || *s.get_ref() > MAX_STARTS => {
                return Err(at(
                    s.span(),
                    format!("starts = {}: 1 … {MAX_STARTS}", s.get_ref()),
                ))
            }
            Some(s) => *s.get_ref() as usize,
        };
        let seed = match &d.seed {
            None => 1,
            Some(s) if *s.get_ref() < 0 => return Err(at(s.span(), "seed is negative".into())),
            Some(s) => *s.get_ref() as u64,
        };
        Ok((starts, seed))
    };
    // Where a refusal of a claim's search points: its `starts`, else its kind.
    let search_span = || d.starts.as_ref().map_or(kspan.clone(), |s| s.span());
    let one_array = |what: &str| -> Result<usize> {
        if idx.len() != 1 {
            return Err(at(
                kspan.clone(),
                format!("kind '{what}' is about one array (give array, not arrays)"),
            ));
        }
        Ok(idx[0])
    };
    let u_list = || -> Result<Option<Vec<RealAlg>>> {
        let Some(v) = &d.u else { return Ok(None) };
        let list = v
            .get_ref()
            .as_array()
            .ok_or_else(|| at(v.span(), "u: a list of exact strings".into()))?;
        let mut out = Vec::new();
        for x in list {
            let t = x
                .as_str()
                .ok_or_else(|| at(v.span(), "u: a list of exact strings".into()))?;
            out.push(parse_u(cx, &Spanned::new(v.span(), t.to_string()))?);
        }
        Ok(Some(out))
    };
    // Parity relations: a list of coefficient lists (or one list), one expression a sensor.
    let relations = || -> Result<Relations> {
        let v = d.relations.as_ref().ok_or_else(|| {
            at(
                kspan.clone(),
                format!("kind '{kind_name}' needs relations = [[…], …]"),
            )
        })?;
        let shape = || {
            at(
                v.span(),
                "relations: a list of relations, each a list of exact strings (one a sensor)"
                    .into(),
            )
        };
        let outer = v.get_ref().as_array().ok_or_else(shape)?;
        let lists: Vec<&Vec<toml::Value>> = if outer.iter().all(|x| x.is_str()) {
            vec![outer]
        } else {
            outer
                .iter()
                .map(|x| x.as_array().ok_or_else(shape))
                .collect::<Result<_>>()?
        };
        if lists.is_empty() {
            return Err(at(v.span(), "relations is empty".into()));
        }
        let mut coefficients = Vec::new();
        for l in lists {
            let mut row = Vec::new();
            for x in l {
                let t = x.as_str().ok_or_else(shape)?;
                crate::algebra::parse(t).map_err(|e| {
                    at(
                        v.span(),
                        format!("relation coefficient '{t}' does not parse: {e}"),
                    )
                })?;
                row.push(t.to_string());
            }
            for &i in &idx {
                if row.len() != arrays[i].array.n() {
                    return Err(at(
                        v.span(),
                        format!(
                            "a relation of {} coefficients for array '{}' of {} sensors",
                            row.len(),
                            arrays[i].id,
                            arrays[i].array.n()
                        ),
                    ));
                }
            }
            coefficients.push(row);
        }
        let names: Vec<String> = match &d.names {
            None => (1..=coefficients.len()).map(|k| format!("r{k}")).collect(),
            Some(ns) => {
                if ns.len() != coefficients.len() {
                    return Err(at(
                        kspan.clone(),
                        format!("{} names for {} relations", ns.len(), coefficients.len()),
                    ));
                }
                let mut out: Vec<String> = Vec::new();
                for n in ns {
                    if out.contains(n.get_ref()) {
                        return Err(at(
                            n.span(),
                            format!("relation name '{}' twice", n.get_ref()),
                        ));
                    }
                    out.push(n.get_ref().clone());
                }
                out
            }
        };
        let rels = Relations {
            names,
            coefficients,
        };
        // Every coefficient must evaluate on every array before anything is decided.
        for &i in &idx {
            super::relations::coefficients(&arrays[i], &rels).map_err(|e| at(v.span(), e))?;
        }
        Ok(rels)
    };
    let kind = match kind_name {
        "er2" => {
            let m = m_checked(&d.m, "m", &|n| n - 3)?;
            Kind::Compare {
                quantity: Quantity::Er2(m),
                op,
                value: expr(&d.value, "value")?,
                place: place(m)?,
            }
        }
        "bound" => {
            let m = m_checked(&d.m, "m", &|n| n - 3)?;
            if d.value.is_some() {
                return Err(at(
                    kspan,
                    "kind 'bound' compares with 9/(n − m); give no value".into(),
                ));
            }
            let a = one_array("bound")?;
            let n = arrays[a].array.n();
            Kind::Compare {
                quantity: Quantity::Er2(m),
                op: if d.op.is_some() { op } else { Op::Ge },
                value: format!("9/{}", n - m),
                place: place(m)?,
            }
        }
        "et2" | "ex2" => {
            let a = one_array(kind_name)?;
            let f = failed(a)?;
            let quantity = if kind_name == "et2" {
                Quantity::Et2(f)
            } else {
                let axis = need_uint(&d.k, "k (the axis: 1, 2 or 3)")?;
                if !(1..=3).contains(&axis) {
                    return Err(at(
                        d.k.as_ref().expect("given").span(),
                        format!("axis k = {axis}: 1, 2 or 3"),
                    ));
                }
                Quantity::Ex2(axis - 1, f)
            };
            Kind::Compare {
                quantity,
                op,
                value: expr(&d.value, "value")?,
                place: place(0)?,
            }
        }
        "minimisers" => {
            let m = m_checked(&d.m, "m", &|n| n - 3)?;
            if idx.iter().any(|&i| !arrays[i].array.is_parametric()) {
                return Err(at(
                    kspan,
                    "kind 'minimisers' needs an array that depends on α".into(),
                ));
            }
            let u = u_list()?;
            let count = uint(&d.count, "count")?;
            if count.is_none() && u.is_none() {
                return Err(at(kspan, "kind 'minimisers' needs count or u".into()));
            }
            Kind::Minimisers { m, count, u }
        }
        "tolerates" => Kind::Tolerates(m_checked(&d.k, "k", &|n| n)?),
        "reliability" => {
            let polynomial = d
                .polynomial
                .as_ref()
                .map(|_| expr(&d.polynomial, "polynomial"))
                .transpose()?;
            let mttf = d.mttf.as_ref().map(|_| expr(&d.mttf, "mttf")).transpose()?;
            if polynomial.is_none() && mttf.is_none() {
                return Err(at(
                    kspan,
                    "kind 'reliability' needs polynomial or mttf".into(),
                ));
            }
            Kind::Reliability { polynomial, mttf }
        }
        "parity_dimension" => {
            let v = text(&d.value, "value")?;
            let dim = v.trim().parse::<usize>().map_err(|_| {
                at(
                    d.value.as_ref().expect("given").span(),
                    format!("value '{v}': a whole number"),
                )
            })?;
            Kind::ParityDimension(dim)
        }
        "relation" => {
            let relations = relations()?;
            let valid = match d.valid.as_ref().map(|v| (v.span(), v.get_ref().as_str())) {
                None | Some((_, "identically")) => Validity::Identically,
                Some((_, "never")) => Validity::Never,
                Some((sp, "at")) => {
                    if idx.iter().any(|&i| !arrays[i].array.is_parametric()) {
                        return Err(at(
                            sp,
                            "valid = \"at\" needs an array that depends on α (a fixed array: identically or never)".into(),
                        ));
                    }
                    Validity::At(u_list()?)
                }
                Some((sp, x)) => {
                    return Err(at(
                        sp,
                        format!("valid '{x}': one of identically, at, never"),
                    ))
                }
            };
            if d.u.is_some() && !matches!(valid, Validity::At(_)) {
                return Err(at(kspan, "u is given only with valid = \"at\"".into()));
            }
            Kind::Relation { relations, valid }
        }
        "parity_span" => Kind::ParitySpan(relations()?),
        "moves" => {
            let a = one_array("moves")?;
            let relations = relations()?;
            let failed = match d.failed.as_deref() {
                Some([f]) => {
                    if arrays[a].array.index(f.get_ref()).is_none() {
                        return Err(at(
                            f.span(),
                            format!("array '{}' has no sensor '{}'", arrays[a].id, f.get_ref()),
                        ));
                    }
                    f.get_ref().clone()
                }
                _ => {
                    return Err(at(
                        kspan,
                        "kind 'moves' needs failed = [\"one sensor\"]".into(),
                    ))
                }
            };
            let mut moves = Vec::new();
            for m in d.moves.iter().flatten() {
                if !relations.names.contains(m.get_ref()) {
                    return Err(at(m.span(), format!("no relation named '{}'", m.get_ref())));
                }
                moves.push(m.get_ref().clone());
            }
            if d.moves.is_none() {
                return Err(at(
                    kspan,
                    "kind 'moves' needs moves = [relation names]".into(),
                ));
            }
            Kind::Moves {
                relations,
                failed,
                moves,
            }
        }
        "fdi" => {
            let removed = match &d.removed {
                None => Vec::new(),
                Some(list) => {
                    let a = one_array("fdi with removed")?;
                    let mut out = sensors(a, list)?;
                    out.sort_unstable();
                    out
                }
            };
            let r = removed.len();
            let k = m_checked(&d.k, "k", &|n| n.saturating_sub(3 + r))?;
            if k == 0 {
                return Err(at(
                    d.k.as_ref().expect("given").span(),
                    "k = 0: at least one failure".into(),
                ));
            }
            let detected = ability(&d.detected)?;
            let isolated = ability(&d.isolated)?;
            if detected.is_none() && isolated.is_none() {
                return Err(at(kspan, "kind 'fdi' needs detected or isolated".into()));
            }
            Kind::Fdi {
                removed,
                k,
                detected,
                isolated,
            }
        }
        "optimal" => {
            let a = one_array("optimal")?;
            if arrays[a].array.is_parametric() {
                return Err(at(
                    kspan,
                    format!(
                        "kind 'optimal': array '{}' depends on α; declare it with u",
                        arrays[a].id
                    ),
                ));
            }
            let o = text(&d.objective, "objective")?;
            let objective = match o.as_str() {
                "parity" => Objective::Parity,
                x => match x
                    .strip_prefix("er(")
                    .and_then(|r| r.strip_suffix(')'))
                    .and_then(|m| m.parse::<usize>().ok())
                {
                    Some(m) if m + 3 <= arrays[a].array.n() => Objective::Er(m),
                    _ => {
                        return Err(at(
                            d.objective.as_ref().expect("given").span(),
                            format!("objective '{x}': er(m) with 0 ≤ m ≤ n − 3, or parity"),
                        ))
                    }
                },
            };
            if objective == Objective::Parity && arrays[a].array.n() < 4 {
                return Err(at(kspan, "objective parity needs n ≥ 4".into()));
            }
            if arrays[a].array.n() as i64 > MAX_SEARCH_N {
                return Err(at(
                    kspan,
                    format!("a search over at most {MAX_SEARCH_N} axes"),
                ));
            }
            let (starts, seed) = starts_seed()?;
            let units = search_units(objective, arrays[a].array.n(), starts, 1)?;
            cx.charge_searches(search_span(), &id, units)?;
            Kind::Optimal {
                objective,
                starts,
                seed,
            }
        }
        "lower_bound" => {
            let m = need_uint(&d.m, "m")?;
            let ns: Vec<usize> =
                d.n.iter()
                    .flatten()
                    .map(|x| {
                        let v = *x.get_ref();
                        if v < (m as i64 + 3).max(4) || v > MAX_SEARCH_N {
                            Err(at(
                                x.span(),
                                format!("n = {v}: {} … {MAX_SEARCH_N}", (m + 3).max(4)),
                            ))
                        } else {
                            Ok(v as usize)
                        }
                    })
                    .collect::<Result<_>>()?;
            if ns.is_empty() {
                return Err(at(kspan, "kind 'lower_bound' needs n = [ … ], the sizes to search (a quantifier over every n cannot be decided by search)".into()));
            }
            let value = expr(&d.value, "value")?;
            let (starts, seed) = starts_seed()?;
            let mut units = 0.0;
            for &k in &ns {
                units += search_units(Objective::Er(m), k, starts, 0)?;
            }
            cx.charge_searches(search_span(), &id, units)?;
            Kind::LowerBound {
                m,
                n: ns,
                value,
                starts,
                seed,
            }
        }
        "lemma" => {
            let l = text(&d.lemma, "lemma")?;
            let lemma = match l.as_str() {
                "trace-bound" => Lemma::TraceBound,
                "sherman-morrison" => Lemma::ShermanMorrison,
                "spanning" => Lemma::Spanning,
                "six-double" => Lemma::SixDouble,
                x => {
                    return Err(at(
                        d.lemma.as_ref().expect("given").span(),
                        format!(
                        "unknown lemma '{x}' (trace-bound, sherman-morrison, spanning, six-double)"
                    ),
                    ))
                }
            };
            if idx.is_empty() {
                return Err(at(
                    kspan,
                    "kind 'lemma' needs arrays to instantiate it on".into(),
                ));
            }
            let need = |ok: bool, msg: &str| {
                if ok {
                    Ok(())
                } else {
                    Err(at(kspan.clone(), msg.to_string()))
                }
            };
            match lemma {
                Lemma::ShermanMorrison => {
                    need(min_n >= 4, "lemma sherman-morrison: arrays of n ≥ 4")?
                }
                Lemma::SixDouble => need(
                    idx.iter().all(|&i| arrays[i].array.n() == 6),
                    "lemma six-double: arrays of six",
                )?,
                _ => {}
            }
            Kind::Lemma(lemma)
        }
        "all" => {
            let parts = d
                .parts
                .as_ref()
                .ok_or_else(|| at(kspan.clone(), "kind 'all' needs parts = [ … ]".into()))?;
            if parts.is_empty() {
                return Err(at(kspan, "kind 'all': parts is empty".into()));
            }
            let mut out = Vec::new();
            for (k, p) in parts.iter().enumerate() {
                let mut p = p.clone();
                if p.get_ref().array.is_none() && p.get_ref().arrays.is_none() {
                    let (sp, mut inner) = (p.span(), p.into_inner());
                    inner.array = d.array.clone();
                    inner.arrays = d.arrays.clone();
                    p = Spanned::new(sp, inner);
                }
                out.push(claim(cx, &p, arrays, Some((&id, k + 1)))?);
            }
            Kind::All(out)
        }
        other => {
            return Err(at(
                kspan,
                format!("unknown kind '{other}' (one of {KINDS})"),
            ));
        }
    };
    // Every value must evaluate where it is compared before anything is decided, so that
    // a refusal names its line and column.
    match &kind {
        Kind::Compare { value, .. } => {
            let sp = d.value.as_ref().map_or(kspan.clone(), |v| v.span());
            for &i in &idx {
                let a = &arrays[i].array;
                let r = if a.is_parametric() {
                    crate::claims::support::paper_function(&id, value)
                        .map(|_| ())
                        .map_err(|e| e.message)
                } else {
                    let mut t = a.tower.clone();
                    crate::algebra::parse_surd(value, &mut t)
                        .map(|_| ())
                        .map_err(|e| e.to_string())
                };
                r.map_err(|e| {
                    at(
                        sp.clone(),
                        format!("value '{value}' on array '{}': {e}", arrays[i].id),
                    )
                })?;
            }
        }
        Kind::LowerBound { n, value, .. } => {
            let sp = d.value.as_ref().map_or(kspan.clone(), |v| v.span());
            for &k in n {
                let mut env: crate::algebra::Env<crate::algebra::Surd> =
                    crate::algebra::Env::new(crate::algebra::Tower::new());
                env.bind("n", crate::algebra::Surd::int(k as i64));
                env.eval_str(value)
                    .map_err(|e| at(sp.clone(), format!("value '{value}' at n = {k}: {e}")))?;
            }
        }
        Kind::Lemma(Lemma::ShermanMorrison) => {
            if let Some(&i) = idx.iter().find(|&&i| arrays[i].array.is_parametric()) {
                return Err(at(
                    kspan,
                    format!(
                        "lemma sherman-morrison instantiates on fixed arrays; '{}' depends on α (declare it with u)",
                        arrays[i].id
                    ),
                ));
            }
        }
        Kind::Reliability { polynomial, mttf } => {
            if let (Some(p), Some(v)) = (polynomial, &d.polynomial) {
                crate::algebra::parse(p)
                    .and_then(|e| crate::algebra::expr::eval_poly_q(&e, "R"))
                    .map_err(|e| at(v.span(), format!("polynomial '{p}': {e}")))?;
            }
            if let (Some(t), Some(v)) = (mttf, &d.mttf) {
                parse_real_alg(t).map_err(|e| at(v.span(), format!("mttf '{t}': {e}")))?;
            }
        }
        _ => {}
    }
    Ok(ClaimSpec {
        id,
        statement,
        source,
        arrays: if array_free && matches!(kind, Kind::All(_)) {
            Vec::new()
        } else {
            idx
        },
        kind,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn lower_bound(id: &str, starts: usize) -> String {
        format!(
            "\n[[claim]]\nid = \"{id}\"\nstatement = \"s\"\nsource = \"t\"\nkind = \"lower_bound\"\nm = 3\nn = [16]\nvalue = \"0\"\nstarts = {starts}\n"
        )
    }

    /// The searches of `optimal` and `lower_bound` claims share one float budget for the
    /// file, refused when it is read, at the `starts` of the claim that passes it (a
    /// search over the budget was exit 1, "internal inconsistency", after the file was
    /// read; twelve searches each within it ran past 60 s).
    #[test]
    fn searches_of_a_file_share_one_float_budget() {
        let base = Path::new(".");
        let one = lower_bound("a", 2000);
        assert!(parse_str(&one, "f.toml", base).is_ok());
        let e = parse_str(&lower_bound("a", 4096), "f.toml", base)
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("f.toml:10:10: claim 'a': its search"), "{e}");
        assert!(e.contains("work budget of a float computation"), "{e}");
        assert!(matches!(
            parse_str(&lower_bound("a", 4096), "f.toml", base),
            Err(Error::Input(_))
        ));
        let two = format!("{one}{}", lower_bound("b", 2000));
        let e = parse_str(&two, "f.toml", base).unwrap_err().to_string();
        assert!(e.starts_with("f.toml:20:10: claim 'b': its search"), "{e}");
        assert!(e.contains("searches of this file"), "{e}");
    }

    /// A file declares at most [`MAX_ARRAYS`] arrays, refused at the first one past it
    /// before any is read.
    #[test]
    fn a_file_declares_at_most_max_arrays() {
        let arrays = |k: usize| -> String {
            (0..k)
                .map(|i| format!("[[array]]\nid = \"a{i}\"\nsystem = \"3S\"\n"))
                .collect::<String>()
                + "\n[[claim]]\nid = \"c\"\nstatement = \"s\"\nsource = \"t\"\nkind = \"parity_dimension\"\narray = \"a0\"\nvalue = \"0\"\n"
        };
        let base = Path::new(".");
        assert!(parse_str(&arrays(MAX_ARRAYS), "f.toml", base).is_ok());
        let e = parse_str(&arrays(MAX_ARRAYS + 1), "f.toml", base)
            .unwrap_err()
            .to_string();
        let line = 3 * MAX_ARRAYS + 2;
        assert!(
            e.starts_with(&format!(
                "f.toml:{line}:6: 65 arrays: a claims file declares at most 64"
            )),
            "{e}"
        );
    }
}
