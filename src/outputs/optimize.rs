//! `redimu optimize`: the search report as text and JSON, and the best array as an
//! input file of `analyze`.

use crate::analyses::design::baseline::Baseline;
use crate::analyses::design::report::DesignReport;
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

/// The smallest angle between two axes (as lines), in degrees.
pub fn smallest_angle_deg(axes: &[[f64; 3]]) -> Option<f64> {
    let mut best: Option<f64> = None;
    for (i, a) in axes.iter().enumerate() {
        for b in &axes[i + 1..] {
            let c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]).abs().min(1.0);
            let d = c.acos().to_degrees();
            best = Some(best.map_or(d, |x: f64| x.min(d)));
        }
    }
    best
}

/// A component as printed: below 10⁻¹² in magnitude it is 0 (no "-0.000000000").
pub fn shown(x: f64) -> f64 {
    if x.abs() < 1e-12 {
        0.0
    } else {
        x
    }
}

/// How the best array compares with the paper's best of the same n.
pub fn comparison(r: &DesignReport) -> Option<(String, f64, &'static str)> {
    let b = r.best_baseline()?;
    let v = b.value?;
    let rel = (v - r.result.value) / v;
    let word = if rel > 1e-9 {
        "better than"
    } else if rel >= -1e-9 {
        "equal to"
    } else {
        "worse than"
    };
    Some((b.system.clone(), rel, word))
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
        |v| format!("{v:.9}"),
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
         at most {} iterations a stage; {} evaluations",
        if given > 0 {
            format!("{given} given + ")
        } else {
            String::new()
        },
        r.options.starts,
        r.options.seed,
        r.options.max_iters,
        res.evaluations
    );
    let _ = writeln!(
        s,
        "{} of {} starts reached the best value (first: start {})",
        res.hits(),
        res.starts.len(),
        res.start + 1
    );
    let _ = writeln!(
        s,
        "best value {:.9}   lower bound {:.9}   ratio {:.9}",
        res.value,
        r.lower_bound,
        r.ratio()
    );
    for g in &r.given {
        let _ = writeln!(
            s,
            "  start '{}' before the search: {}",
            g.name,
            g.value.map_or("undefined".into(), |v| format!("{v:.9}"))
        );
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "the best array by failures (E_R and E_T by SVD of each H_F):"
    );
    let _ = writeln!(
        s,
        "  {:>2}  {:>12}  {:>12}  {:>10}  {:>12}  worst set",
        "m", "E_R(n,m)", "3/√(n−m)", "efficiency", "worst E_T"
    );
    for row in &r.rows {
        let er = row.er.map_or("singular".into(), |v| format!("{v:.9}"));
        let eff = row
            .er
            .map_or("—".into(), |v| format!("{:.6}", row.bound / v));
        let (wt, ws) = row
            .worst
            .as_ref()
            .map_or(("—".into(), String::new()), |(set, v)| {
                (format!("{v:.9}"), set_text(set))
            });
        let _ = writeln!(
            s,
            "  {:>2}  {:>12}  {:>12.9}  {:>10}  {:>12}  {ws}",
            row.m, er, row.bound, eff, wt
        );
    }
    if let (Some(p), Some(w)) = (r.parity_index, r.welch) {
        let _ = writeln!(
            s,
            "parity-column index max |cos| = {p:.9}   (Welch bound {w:.9})"
        );
    }
    if let Some(a) = smallest_angle_deg(&r.axes) {
        let _ = writeln!(s, "smallest angle between two axes: {a:.6}°");
    }
    let _ = writeln!(s);
    let _ = writeln!(
        s,
        "axes (unit, to 6 decimals: at a smooth minimum f64 fixes them to about √ε ≈ 1e-8;\n shown with s1 on +z, s2 in the xz-plane with x > 0, each axis signed up):"
    );
    for (j, a) in r.axes.iter().enumerate() {
        let _ = writeln!(
            s,
            "  {:<4} {:>10.6} {:>10.6} {:>10.6}",
            sensor_name(j),
            shown(a[0]),
            shown(a[1]),
            shown(a[2])
        );
    }
    let _ = writeln!(s);
    if r.baselines.is_empty() {
        let _ = writeln!(s, "the paper has no array with n = {n} sensors");
    } else {
        let _ = writeln!(
            s,
            "the paper's arrays with n = {n} (a skewed one at its best α for this objective):"
        );
        for b in &r.baselines {
            let _ = writeln!(s, "  {}", baseline_text(b));
        }
        if let Some((sys, rel, word)) = comparison(r) {
            let _ = writeln!(
                s,
                "the best array found is {word} the paper's best ({sys}): relative difference {:+.3e}",
                rel
            );
        }
    }
    s
}

fn f(x: Option<f64>) -> Value {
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
        "value": res.value,
        "lower_bound": r.lower_bound,
        "ratio": r.ratio(),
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
            "bound_f64": row.bound,
            "efficiency": f(row.er.map(|v| row.bound / v)),
            "worst_et_f64": f(row.worst.as_ref().map(|w| w.1)),
            "worst_set": row.worst.as_ref().map(|w| w.0.iter().map(|&j| sensor_name(j)).collect::<Vec<_>>()),
        })).collect::<Vec<_>>(),
        "parity_index": f(r.parity_index),
        "welch_bound": f(r.welch),
        "paper": r.baselines.iter().map(|b| json!({
            "system": b.system,
            "alpha_deg": f(b.alpha_deg),
            "flat_in_alpha": b.flat,
            "value": f(b.value),
        })).collect::<Vec<_>>(),
        "comparison": comparison(r).map(|(sys, rel, word)| json!({
            "system": sys, "relative_difference": rel, "verdict": word,
        })),
        "given": r.given.iter().map(|g| json!({"name": g.name, "value": f(g.value)})).collect::<Vec<_>>(),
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

/// The best array as an input file of `analyze` (plain numbers, so analysed in f64).
pub fn array_file(r: &DesignReport) -> crate::error::Result<String> {
    let file = File {
        name: format!("optimize n = {} {}", r.n, r.objective),
        sensor: r
            .axes
            .iter()
            .enumerate()
            .map(|(j, a)| FileSensor {
                name: sensor_name(j),
                axis: a.map(shown),
            })
            .collect(),
    };
    let body = toml::to_string(&file)
        .map_err(|e| crate::error::Error::Inconsistency(format!("writing the array file: {e}")))?;
    Ok(format!(
        "# Written by `redimu optimize --n {} --objective \"{}\" --starts {} --seed {}`.\n\
         # Objective value {:.12} (lower bound {:.12}).\n{body}",
        r.n, r.objective, r.options.starts, r.options.seed, r.result.value, r.lower_bound
    ))
}

/// The arguments of `redimu optimize` (without `--table`).
#[derive(Clone, Debug)]
pub struct Args {
    /// A paper system or an array file.
    pub target: Option<String>,
    /// `--n`.
    pub n: Option<usize>,
    /// `--sphere`.
    pub sphere: bool,
    /// `--objective`.
    pub objective: String,
    /// Starts, seed, iterations.
    pub options: crate::analyses::design::SearchOptions,
    /// `--write`.
    pub write: Option<std::path::PathBuf>,
    /// `--json`.
    pub json: bool,
    /// Whether to draw a progress bar on standard error (only where it is a terminal).
    pub progress: bool,
}

/// Unit axes at an angle α in degrees.
type AxesAt = Box<dyn Fn(f64) -> Vec<[f64; 3]>>;

/// What TARGET names.
enum Target {
    System(crate::array::SensorArray),
    File(crate::array::file::UserArray),
}

fn target(t: &str) -> crate::error::Result<Target> {
    if crate::array::systems::SYSTEM_NAMES.contains(&t) {
        return Ok(Target::System(
            crate::array::system(t).map_err(|e| crate::error::Error::Usage(e.to_string()))?,
        ));
    }
    let path = std::path::Path::new(t);
    if !path.exists() {
        return Err(crate::error::Error::Usage(format!(
            "'{t}' is neither a system ({}) nor a file",
            crate::array::systems::SYSTEM_NAMES.join(" ")
        )));
    }
    Ok(Target::File(crate::array::file::read(path)?))
}

/// Runs `redimu optimize` and returns what it prints.
pub fn run(a: &Args) -> crate::error::Result<String> {
    use crate::analyses::design::baseline::best_angle;
    use crate::analyses::design::report::{run as search, Request};
    use crate::analyses::design::{FailureTable, Objective};
    use crate::error::Error;
    let objective = Objective::parse(&a.objective).map_err(Error::Usage)?;
    let mut given: Vec<(String, Vec<[f64; 3]>)> = Vec::new();
    if let Some(t) = &a.target {
        let tg = target(t)?;
        let parametric = match &tg {
            Target::System(s) => s.is_parametric(),
            Target::File(f) => f.parametric,
        };
        if parametric && !a.sphere {
            if a.n.is_some() || a.write.is_some() {
                return Err(Error::Usage(format!(
                    "'{t}' is a one-parameter family: its minimisers are exact; \
                     add --sphere to search over the sphere (with --n or --write)"
                )));
            }
            let r = match &tg {
                Target::System(s) => crate::analyses::accuracy_report::accuracy(s)?,
                Target::File(f) => {
                    crate::analyses::analyze::exact_accuracy(f)?.ok_or_else(|| {
                        Error::Usage(format!("'{t}': a family with α needs exact axes"))
                    })?
                }
            };
            return if a.json {
                super::cli::print_json(&super::accuracy::json(&r))
            } else {
                Ok(super::accuracy::human(&r))
            };
        }
        let (name, n, at): (String, usize, AxesAt) = match tg {
            Target::System(s) => {
                let name = s.name.clone();
                let n = s.n();
                (
                    name,
                    n,
                    Box::new(move |d: f64| {
                        crate::algebra::sym3::unit_rows(&s.h_f64(d.to_radians()))
                    }),
                )
            }
            Target::File(f) => {
                if f.sigma_f64.iter().any(|&x| x != f.sigma_f64[0]) {
                    return Err(Error::Usage(format!(
                        "'{t}': the search assumes sensors of equal noise; the file gives \
                         different sigma"
                    )));
                }
                (
                    f.name.clone(),
                    f.n(),
                    Box::new(move |d: f64| f.unit_axes_at(d)),
                )
            }
        };
        if let Some(m) = a.n {
            if m != n {
                return Err(Error::Usage(format!("--n {m}, but '{t}' has {n} sensors")));
            }
        }
        objective.check(n).map_err(Error::Usage)?;
        let table = FailureTable::new(n, objective.max_failures(n)).map_err(Error::Usage)?;
        let axes = if parametric {
            let (deg, _, _) = best_angle(&|d| objective.evaluate(&table, &at(d)));
            at(deg)
        } else {
            at(45.0)
        };
        given.push((name, axes));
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
    let req = Request {
        objective,
        n,
        given,
        options: a.options,
    };
    let bar = if a.progress {
        indicatif::ProgressBar::new(0)
    } else {
        indicatif::ProgressBar::hidden()
    };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:32} {pos}/{len} starts {elapsed}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    let report = search(&req, &mut |done, total| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
    });
    bar.finish_and_clear();
    let report = report?;
    let text = if a.json {
        super::cli::print_json(&json(&report))?
    } else {
        human(&report)
    };
    if let Some(path) = &a.write {
        super::write_atomically(path, &array_file(&report)?)?;
    }
    Ok(text)
}
