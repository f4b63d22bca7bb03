//! `redimu optimize`: the search report as text and JSON, and the best array as an
//! input file of `analyze`.

use crate::analyses::design::baseline::Baseline;
use crate::analyses::design::report::{DesignReport, GivenRoute};
use crate::analyses::design::search::{evaluation_cap, SearchResult};
use crate::analyses::design::{Objective, SearchOptions};
use serde::Serialize;
use serde_json::{json, Value};
use std::fmt::Write;

/// Sensor names of a found array: s1 … sn.
pub fn sensor_name(j: usize) -> String {
    format!("s{}", j + 1)
}

fn set_text(set: &[usize]) -> String {
    if set.is_empty() {
        "none".into()
    } else {
        set.iter()
            .map(|&j| sensor_name(j))
            .collect::<Vec<_>>()
            .join(",")
    }
}

/// (name, axis) of each sensor, components as printed to 6 decimals ([`shown`]).
pub fn shown_axes(axes: &[[f64; 3]]) -> Vec<(String, [f64; 3])> {
    axes.iter()
        .enumerate()
        .map(|(j, a)| (sensor_name(j), a.map(|x| shown(x, 6))))
        .collect()
}

/// The smallest angle between two axes (as lines), in degrees.
pub fn smallest_angle_deg(axes: &[[f64; 3]]) -> Option<f64> {
    let mut best: Option<f64> = None;
    for (i, a) in axes.iter().enumerate() {
        for b in &axes[i + 1..] {
            let c = crate::algebra::sym3::dot(a, b).abs().min(1.0);
            let d = c.acos().to_degrees();
            best = Some(best.map_or(d, |x: f64| x.min(d)));
        }
    }
    best
}

/// A component as printed to `decimals` places: 0 when it would round to zero (no
/// "-0.000000").
pub fn shown(x: f64, decimals: i32) -> f64 {
    if x.abs() < 0.5 * 10f64.powi(-decimals) {
        0.0
    } else {
        x
    }
}

/// How a found value stands to a paper array's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Standing {
    /// Lower by more than a relative 10⁻⁹.
    Better,
    /// Equal to a relative 10⁻⁹.
    Equal,
    /// Higher by more than a relative 10⁻⁹.
    Worse,
}

impl Standing {
    /// "better than", "equal to", "worse than".
    pub fn as_str(self) -> &'static str {
        match self {
            Standing::Better => "better than",
            Standing::Equal => "equal to",
            Standing::Worse => "worse than",
        }
    }
}

/// How the best array compares with the paper's best of the same n: (system, relative
/// difference (paper − found)/paper, standing), from the certified values where they
/// exist (the found array at its written axes, the paper's exactly).
pub fn comparison(r: &DesignReport) -> Option<(String, f64, Standing)> {
    let (sys, rel, _) = comparison_bounded(r)?;
    let standing = if rel > 1e-9 {
        Standing::Better
    } else if rel >= -1e-9 {
        Standing::Equal
    } else {
        Standing::Worse
    };
    Some((sys, rel, standing))
}

/// [`comparison`]'s relative difference with a bound on it: with p ± e_p the paper's
/// value and f ± e_f the found one, r = (p − f)/p is within
/// (e_p + e_f)/(p − e_p) + (f/p)·e_p/(p − e_p) + 3u|r| + 2u (`None`: a value is not
/// certified, or p − e_p ≤ 0).
pub fn comparison_bounded(r: &DesignReport) -> Option<(String, f64, Option<f64>)> {
    let b = r.best_baseline()?;
    let v = b.best_value()?;
    let found = r.certified.value.map_or(r.result.value, |x| x.0);
    let rel = (v - found) / v;
    let bound = b
        .certified
        .zip(r.certified.value)
        .and_then(|((p, ep), (f, ef))| {
            let u = crate::numeric::certify::U;
            (p - ep > 0.0).then(|| {
                ((ep + ef) / (p - ep)
                    + (f.abs() / p) * ep / (p - ep)
                    + 3.0 * u * rel.abs()
                    + 2.0 * u)
                    * (1.0 + 1e-6)
            })
        });
    Some((b.system.clone(), rel, bound))
}

/// A relative difference in scientific notation to 3 decimals, with its bound where it
/// has one (the bound enlarged by the half unit of the printed last digit), marked
/// `(not certified)` where it has none.
pub fn relative_text(rel: f64, bound: Option<f64>) -> String {
    match bound {
        Some(e) if rel != 0.0 => {
            let half = 0.5 * 10f64.powi(rel.abs().log10().floor() as i32 - 3);
            format!("{rel:+.3e} ± {:.1e}", (e + half) * 1.05)
        }
        Some(e) => format!("0 ± {:.1e}", e * 1.05),
        None => format!("{rel:+.3e} (not certified)"),
    }
}

fn baseline_text(b: &Baseline) -> String {
    let at = match (b.alpha_deg, b.flat) {
        (None, _) => "fixed".to_string(),
        (Some(_), true) => "any α".to_string(),
        (Some(d), false) => format!("α ≈ {d:.5}°"),
    };
    let v = b.value.map_or(
        "undefined (a failure set it needs is singular, or a sensor lies in no parity relation)"
            .to_string(),
        |v| certified_or(b.certified, v, 9),
    );
    format!("{:<6} {:<18} {v}", b.system, at)
}

/// The text report.
pub fn human(r: &DesignReport) -> String {
    let mut s = String::new();
    let n = r.n;
    let res = &r.result;
    let given = r.given.len();
    let _ = writeln!(
        s,
        "optimize: n = {n} axes on the sphere, objective {}",
        r.objective
    );
    let _ = writeln!(
        s,
        "search: {}{} random starts (seed {}), L-BFGS with Moré–Thuente line search, \
         at most {} iterations a stage; {} evaluations{}",
        if given > 0 {
            format!("{given} given + ")
        } else {
            String::new()
        },
        r.options.starts,
        r.options.seed,
        r.options.max_iters,
        res.evaluations,
        capped_text(res, r.options.max_iters)
    );
    let _ = writeln!(
        s,
        "{} of {} reached the best value (within a relative 1e-6); the best is from start {}",
        res.hits(),
        crate::words::count(res.starts.len() as u64, "start", "starts"),
        res.start + 1
    );
    let c = &r.certified;
    let _ = writeln!(
        s,
        "best value {}   lower bound {}   ratio {}",
        certified_or(c.value, res.value, 9),
        certified_or(Some(c.lower_bound), r.lower_bound, 9),
        certified_or(c.ratio, r.ratio(), 9)
    );
    for g in &r.given {
        let _ = writeln!(
            s,
            "  start '{}' before the search: {}{}",
            g.name,
            g.value
                .map_or("undefined".into(), |v| certified_or(g.certified, v, 9)),
            match (g.certified, g.certified_at) {
                (None, _) => "",
                (Some(_), GivenRoute::StartDecimals) =>
                    "   (certified at the start's f64 unit axes)",
                (Some(_), GivenRoute::FileDecimals) => "   (certified at the file's decimals)",
                (Some(_), GivenRoute::Exact) => "   (exact: the array as written)",
            }
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "the best array by failures (E_R and E_T certified at the written decimals, checked against the SVD of each H_F):"
    );
    let _ = writeln!(
        s,
        "  {:>2}  {:>12}  {:>12}  {:>10}  {:>12}  worst set",
        "m", "E_R(n,m)", "3/√(n−m)", "efficiency", "worst E_T"
    );
    for row in &r.rows {
        let cert = crate::numeric::certify::fmt_certified;
        let er = row
            .er
            .map_or("singular".into(), |v| cert(v, row.er_bound, 9));
        let eff = row.er.map_or("—".into(), |v| {
            let r = row.bound / v;
            cert(r, r * (row.er_bound / (v - row.er_bound) + 1e-15), 6)
        });
        let (wt, ws) = row
            .worst
            .as_ref()
            .map_or(("—".into(), String::new()), |(set, v)| {
                (cert(*v, row.worst_bound, 9), set_text(set))
            });
        // 3/√(n − m): the correctly rounded square root and one division, within 2u.
        let bound = cert(row.bound, row.bound * 2.0 * f64::EPSILON, 9);
        let _ = writeln!(
            s,
            "  {:>2}  {:>12}  {:>12}  {:>10}  {:>12}  {ws}",
            row.m, er, bound, eff, wt
        );
    }
    if let (Some(p), Some(w)) = (r.parity_index, r.parity_bound) {
        let _ = writeln!(
            s,
            "parity-column index max |cos| = {}   (lower bound {})",
            certified_or(c.parity_index, p, 9),
            crate::numeric::certify::fmt_certified(w, parity_bound_error(w), 9)
        );
    }
    if !r.cross_checked.is_empty() {
        let ms: Vec<String> = r.cross_checked.iter().map(|m| m.to_string()).collect();
        let _ = writeln!(
            s,
            "E_R(n,m) of the objective, m = {}: Gram route and SVD route agree to 1e-9",
            ms.join(", ")
        );
    }
    if let Some(a) = smallest_angle_deg(&r.axes) {
        let _ = writeln!(
            s,
            "smallest angle between two axes: {}°",
            certified_or(c.smallest_angle_deg, a, 6)
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "one best array (minimisers are rarely unique: any rotation, and often whole families,\n \
         give the same value); unit axes to 6 decimals, s1 on +z, s2 in the xz-plane with\n \
         x > 0, each axis signed up:"
    );
    for (name, [x, y, z]) in shown_axes(&r.axes) {
        let _ = writeln!(s, "  {name:<4} {x:>10.6} {y:>10.6} {z:>10.6}");
    }
    let _ = writeln!(s);
    if r.baselines.is_empty() {
        let _ = writeln!(s, "the paper has no array with n = {n} sensors");
    } else {
        let _ = writeln!(
            s,
            "the paper's arrays with n = {n} (a skewed one at its best α for this objective; \
             values exact there, at the rational point of the circle\n with tan(α/2) the f64 \
             of the JSON's tan_half_alpha, rounded with their bounds):"
        );
        for b in &r.baselines {
            let _ = writeln!(s, "  {}", baseline_text(b));
        }
        if let (Some((sys, _, standing)), Some((_, rel, bound))) =
            (comparison(r), comparison_bounded(r))
        {
            let _ = writeln!(
                s,
                "the best array found is {} the paper's best ({sys}): relative difference {}",
                standing.as_str(),
                relative_text(rel, bound)
            );
        }
    }
    s
}

/// The certified digits of `c` (at most `decimals`), or the f64 `fallback` marked
/// "(not certified)" where no route certified it.
pub(super) fn certified_or(c: Option<(f64, f64)>, fallback: f64, decimals: usize) -> String {
    c.map_or_else(
        || format!("{fallback:.decimals$} (not certified)"),
        |(v, e)| crate::numeric::certify::fmt_certified(v, e, decimals),
    )
}

/// A bound on the f64 error of [`crate::analyses::design::objective::parity_bound`]
/// (1, cos(π/5) or a square root of a quotient of small integers: a few u).
fn parity_bound_error(w: f64) -> f64 {
    crate::numeric::certify::gamma(8.0) * w
}

/// What the search line adds when stages stopped at their evaluation cap (nothing
/// when none did).
pub(super) fn capped_text(res: &SearchResult, max_iters: u64) -> String {
    if res.capped_stages == 0 {
        return String::new();
    }
    format!(
        " ({} stopped at the cap of {} evaluations a stage, keeping their best point)",
        crate::words::count(res.capped_stages, "stage", "stages"),
        evaluation_cap(max_iters)
    )
}

/// The bound of a certified figure, or JSON null.
pub(super) fn bound_of(c: Option<(f64, f64)>) -> Value {
    f(c.map(|x| x.1))
}

/// A number, or JSON null where there is none.
pub(super) fn f(x: Option<f64>) -> Value {
    x.map_or(Value::Null, |v| json!(v))
}

/// The JSON document.
pub fn json(r: &DesignReport) -> Value {
    let res = &r.result;
    json!({
        "n": r.n,
        "objective": r.objective.to_string(),
        "seed": r.options.seed,
        "random_starts": r.options.starts,
        "max_iters": r.options.max_iters,
        "evaluations": res.evaluations,
        "capped_stages": res.capped_stages,
        "value": r.certified.value.map_or(res.value, |x| x.0),
        "value_bound": bound_of(r.certified.value),
        "value_search_f64": res.value,
        "lower_bound": r.lower_bound,
        "lower_bound_bound": r.certified.lower_bound.1,
        "ratio": r.certified.ratio.map_or(r.ratio(), |x| x.0),
        "ratio_bound": bound_of(r.certified.ratio),
        "smallest_angle_deg": f(r.certified.smallest_angle_deg.map(|x| x.0)),
        "smallest_angle_deg_bound": bound_of(r.certified.smallest_angle_deg),
        "hits": res.hits(),
        "starts": res.starts.iter().map(|s| json!({
            "kind": match s.kind {
                crate::analyses::design::search::StartKind::Given => "given",
                crate::analyses::design::search::StartKind::Random => "random",
            },
            "value": f(s.value),
        })).collect::<Vec<_>>(),
        "best_start": res.start,
        "axes": r.axes,
        "by_failures": r.rows.iter().map(|row| json!({
            "m": row.m,
            "er_f64": f(row.er),
            "er_bound": f(row.er.map(|_| row.er_bound)),
            "worst_et_bound": f(row.worst.as_ref().map(|_| row.worst_bound)),
            "bound_f64": row.bound,
            "efficiency": f(row.er.map(|v| row.bound / v)),
            "worst_et_f64": f(row.worst.as_ref().map(|w| w.1)),
            "worst_set": row.worst.as_ref().map(|w| w.0.iter().map(|&j| sensor_name(j)).collect::<Vec<_>>()),
        })).collect::<Vec<_>>(),
        "parity_index": f(r.certified.parity_index.map(|x| x.0).or(r.parity_index)),
        "parity_index_bound": bound_of(r.certified.parity_index),
        "parity_bound": f(r.parity_bound),
        "paper": r.baselines.iter().map(|b| json!({
            "system": b.system,
            "alpha_deg": f(b.alpha_deg),
            "tan_half_alpha": f(b.point.as_ref().map(|p| p.tan_half)),
            "flat_in_alpha": b.flat,
            "value": f(b.value.and(b.best_value())),
            "value_bound": bound_of(b.certified.filter(|_| b.value.is_some())),
            "value_f64": f(b.value),
        })).collect::<Vec<_>>(),
        "comparison": comparison(r).map(|(sys, rel, standing)| json!({
            "system": sys, "relative_difference": rel, "verdict": standing.as_str(),
            "relative_difference_bound": f(comparison_bounded(r).and_then(|c| c.2)),
        })),
        "cross_checked_m": r.cross_checked,
        "given": r.given.iter().map(|g| json!({
            "name": g.name,
            "value": f(g.value.and(g.certified.map(|x| x.0).or(g.value))),
            "value_bound": bound_of(g.certified.filter(|_| g.value.is_some())),
            "value_f64": f(g.value),
            "certified_at": g.certified.map(|_| g.certified_at.as_str()),
        })).collect::<Vec<_>>(),
    })
}

#[derive(Serialize)]
struct FileSensor {
    name: String,
    axis: [f64; 3],
}

#[derive(Serialize)]
struct File {
    name: String,
    sensor: Vec<FileSensor>,
}

/// The best array as an input file of `analyze` (plain numbers, so analysed in f64),
/// with the command that wrote it.
pub fn array_file(r: &DesignReport, command: &str) -> crate::error::Result<String> {
    let file = File {
        name: format!("optimize n = {} {}", r.n, r.objective),
        sensor: crate::analyses::design::certified::written_axes(&r.axes)
            .iter()
            .enumerate()
            .map(|(j, a)| FileSensor {
                name: sensor_name(j),
                axis: *a,
            })
            .collect(),
    };
    let body = toml::to_string(&file)
        .map_err(|e| crate::error::Error::Inconsistency(format!("writing the array file: {e}")))?;
    Ok(format!(
        "# Written by `{command}`.\n\
         # Objective {}: value {} (lower bound {}; certified at these axes).\n{body}",
        r.objective,
        certified_or(r.certified.value, r.result.value, 12),
        certified_or(Some(r.certified.lower_bound), r.lower_bound, 12)
    ))
}

/// The objective when none is given.
pub const DEFAULT_OBJECTIVE: &str = "er(1)";

/// The objective of `--rigid` when none is given.
pub const DEFAULT_RIGID_OBJECTIVE: &str = "parts(1)";

/// A progress bar on standard error unless `--quiet` or `--json`.
fn progress_bar(a: &Args) -> indicatif::ProgressBar {
    let bar = if !a.quiet && !a.json {
        indicatif::ProgressBar::new(0)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:32} {pos}/{len} starts {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    bar
}

/// `optimize FILE --rigid`: the search over one rotation per `[[triad]]`.
fn run_rigid(a: &Args, objective: &Objective) -> crate::error::Result<String> {
    use crate::analyses::design::target::Target;
    use crate::error::Error;
    let t = a.target.as_deref().ok_or_else(|| {
        Error::Usage("--rigid needs a TARGET: an array file of [[triad]]s".into())
    })?;
    let Target::File(arr) = Target::open(t)? else {
        return Err(Error::Usage(format!(
            "--rigid needs an array file of [[triad]]s; '{t}' is a paper system"
        )));
    };
    if let Some(path) = &a.write {
        super::files::check_file_in_folder(path)?;
        if let Some(t) = &a.target {
            super::files::check_not_input(&[path], &[std::path::Path::new(t)])?;
        }
    }
    let bar = progress_bar(a);
    let report = crate::analyses::design::rigid::run(&arr, objective, &a.options(), &mut |d, n| {
        bar.set_length(n as u64);
        bar.set_position(d as u64);
    });
    bar.finish_and_clear();
    let report = report?;
    let text = if a.json {
        super::cli::print_json(&super::rigid::json(&report))?
    } else {
        super::rigid::human(&report)
    };
    if let Some(path) = &a.write {
        super::files::write_file(
            path,
            &super::rigid::array_file(&report, &a.command(objective)),
        )?;
    }
    Ok(text)
}

/// The arguments of `redimu optimize`; `None` is "not given".
#[derive(clap::Args, Clone, Debug, Default)]
pub struct Args {
    /// A paper system or an array file. With the angle α (and without --sphere):
    /// the exact minimisers of E_R(n,m) for every m, as `accuracy` gives them.
    /// Otherwise the search over the sphere starts from it too and compares with it.
    pub target: Option<String>,
    /// Search over the sphere for this many axes.
    #[arg(long, value_name = "N")]
    pub n: Option<usize>,
    /// Search over the sphere even when TARGET is a one-parameter family.
    #[arg(long)]
    pub sphere: bool,
    /// TARGET is a file of `[[triad]]`s: turn each triad as a rigid body (one rotation
    /// each) and compare with the free-axis optimum of the same n [default objective
    /// with --rigid: parts(1)].
    #[arg(long, conflicts_with_all = ["n", "sphere"])]
    pub rigid: bool,
    /// er(M), parts(M) (M failed parts of a file's failure groups), worst, worst(K),
    /// parity, or a weighted sum such as "er(1) + 0.5*parity" [default: er(1)].
    #[arg(long, value_name = "EXPR")]
    pub objective: Option<String>,
    /// Random starts [default: 32; at most 1000000].
    #[arg(long, value_name = "K")]
    pub starts: Option<usize>,
    /// Seed of the random starts [default: 1].
    #[arg(long, value_name = "SEED")]
    pub seed: Option<u64>,
    /// L-BFGS iterations per start and smoothing stage [default: 300].
    #[arg(long, value_name = "K")]
    pub iters: Option<u64>,
    /// Write the best array as an input file of `analyze`.
    #[arg(long, value_name = "FILE")]
    pub write: Option<std::path::PathBuf>,
    /// Write the table of the best arrays for n = 4 … 10 under every objective
    /// (docs/optimal-arrays.md) to FILE, and nothing else.
    #[arg(
        long,
        value_name = "FILE",
        conflicts_with_all = [
        "target", "n", "sphere", "rigid", "objective", "starts", "seed", "iters", "write", "json"
        ]
    )]
    pub table: Option<std::path::PathBuf>,
    /// One JSON document on standard output.
    #[arg(long)]
    pub json: bool,
    /// No progress bar on standard error.
    #[arg(long)]
    pub quiet: bool,
}

impl Args {
    /// The search options, defaults filled in.
    pub fn options(&self) -> SearchOptions {
        let d = SearchOptions::default();
        SearchOptions {
            starts: self.starts.unwrap_or(d.starts),
            seed: self.seed.unwrap_or(d.seed),
            max_iters: self.iters.unwrap_or(d.max_iters),
        }
    }

    /// The command that repeats this search (for the header of a written file).
    pub fn command(&self, objective: &Objective) -> String {
        let o = self.options();
        let mut c = String::from("redimu optimize");
        if let Some(t) = &self.target {
            c += &format!(" {t}");
            if self.sphere {
                c += " --sphere";
            }
            if self.rigid {
                c += " --rigid";
            }
        }
        if let Some(n) = self.n {
            c += &format!(" --n {n}");
        }
        c += &format!(
            " --objective \"{objective}\" --starts {} --seed {} --iters {}",
            o.starts, o.seed, o.max_iters
        );
        c
    }
}

/// Runs `redimu optimize` and returns what it prints.
pub fn run(a: &Args) -> crate::error::Result<String> {
    use crate::analyses::design::report::{run_with_parts, Request};
    use crate::analyses::design::target::Target;
    use crate::error::Error;
    let default = if a.rigid {
        DEFAULT_RIGID_OBJECTIVE
    } else {
        DEFAULT_OBJECTIVE
    };
    let objective_text = a.objective.as_deref().unwrap_or(default);
    let objective = Objective::parse(objective_text).map_err(Error::Usage)?;
    let mut given: Vec<(String, Vec<[f64; 3]>)> = Vec::new();
    let mut parts: Vec<Vec<usize>> = Vec::new();
    let mut given_exact = None;
    if a.rigid {
        return run_rigid(a, &objective);
    }
    if let Some(t) = &a.target {
        let tg = Target::open(t)?;
        parts = tg.parts();
        if tg.is_family() && !a.sphere {
            let search_only = [
                (a.n.is_some(), "--n"),
                (a.objective.is_some(), "--objective"),
                (a.starts.is_some(), "--starts"),
                (a.seed.is_some(), "--seed"),
                (a.iters.is_some(), "--iters"),
                (a.write.is_some(), "--write"),
            ];
            if let Some((_, flag)) = search_only.iter().find(|(given, _)| *given) {
                return Err(Error::Usage(format!(
                    "'{t}' is a one-parameter family: optimize gives the exact minimisers of \
                     every E_R(n,m) over α; {flag} belongs to a search over the sphere \
                     (add --sphere)"
                )));
            }
            let r = tg.exact_accuracy()?;
            return if a.json {
                super::cli::print_json(&super::accuracy::json(&r))
            } else {
                Ok(super::accuracy::human(&r))
            };
        }
        if let Some(m) = a.n {
            if m != tg.n() {
                return Err(Error::Usage(format!(
                    "--n {m}, but '{t}' has {} sensors",
                    tg.n()
                )));
            }
        }
        let (axes, deg) = tg.start(&objective)?;
        given.push((tg.name(), axes));
        given_exact = Some((tg, deg));
    }
    let n = match (a.n, given.first()) {
        (_, Some((_, axes))) => axes.len(),
        (Some(n), None) => n,
        (None, None) => {
            return Err(Error::Usage(
                "give --n N (a search over the sphere) or a TARGET (a system or a file)".into(),
            ))
        }
    };
    if let Some(path) = &a.write {
        super::files::check_file_in_folder(path)?;
        if let Some(t) = &a.target {
            super::files::check_not_input(&[path], &[std::path::Path::new(t)])?;
        }
    }
    let req = Request {
        objective: objective.clone(),
        n,
        given,
        options: a.options(),
    };
    let bar = progress_bar(a);
    let report = run_with_parts(&req, &parts, &mut |done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    });
    bar.finish_and_clear();
    let mut report = report?;
    if let (Some((tg, deg)), Some(g)) = (given_exact, report.given.first_mut()) {
        if let Some((v, route)) = tg.certified_value(&objective, deg) {
            (g.certified, g.certified_at) = (Some(v), route);
        }
    }
    let text = if a.json {
        super::cli::print_json(&json(&report))?
    } else {
        human(&report)
    };
    if let Some(path) = &a.write {
        super::files::write_file(path, &array_file(&report, &a.command(&objective))?)?;
    }
    Ok(text)
}
