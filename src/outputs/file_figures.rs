//! `redimu plot FILE [--out DIR] [--baseline SYSTEM]… [--simulate]`: the figures of
//! a user's array file, drawn as the paper's figures are ([`super::figures`]).
//!
//! | file | what | when |
//! |---|---|---|
//! | `STEM_er.svg` | E_R(n,m) against α for every m (the exact rational functions of u sampled in f64), E_S = √3, the exact minimisers marked | the axes are exact and depend on α |
//! | `STEM_reliability.svg` | P against t/t0 for the array, the orthogonal triad 3S (P = R³) and every `--baseline` system, R = exp(−t/t0) per sensor | P is a polynomial: equal failure rates, or integer part rates with failure groups |
//! | `STEM_fdi.svg` | detection and isolation rates of a seeded Monte Carlo study against the bias b of one failed sensor | `--simulate` |
//!
//! STEM is the file name without its extension. A figure that does not apply is
//! left out and said why; a file that gives no figure at all is an input error.

use super::figures::{er_chart, Figure, FDI_SEED, FDI_TRIALS};
use super::plot::{render, Legend, LineChart, Series};
use crate::algebra::{Poly, ToF64, Q};
use crate::analyses::analyze::{analyze, exact_accuracy, AnalyzeReport, Options};
use crate::analyses::parity_float::SimStudy;
use crate::analyses::reliability_poly::at_time;
use crate::array::file::UserArray;
use crate::error::{Error, Result};
use std::path::Path;

/// The figures of one file, and why any figure was left out.
#[derive(Clone, Debug)]
pub struct FileFigures {
    /// The figures built.
    pub figures: Vec<Figure>,
    /// One line for each figure left out.
    pub skipped: Vec<String>,
}

/// Points of the P(t) curves: τ = t/t0 in [0, 2] in steps of 0.01.
fn p_curve(p: impl Fn(f64) -> f64) -> Vec<(f64, f64)> {
    (0..=200)
        .map(|i| {
            let t = f64::from(i) / 100.0;
            (t, p(t))
        })
        .collect()
}

/// P(τ) of the array as a function of τ = t/t0, when it is a polynomial in an
/// exponential: (P, λ) with P(exp(−λτ)), and the words that say so.
fn array_reliability(r: &AnalyzeReport) -> std::result::Result<(Poly<Q>, Q, String), String> {
    if let Some(parts) = &r.parts {
        let p = parts.as_ref().map_err(|why| why.clone())?;
        let rel = &p.reliability;
        if let Some(q) = &rel.polynomial_t0 {
            return Ok((q.clone(), Q::int(1), "over part failures".into()));
        }
        if let (Some(q), Some(l)) = (&rel.polynomial, &rel.lambda) {
            return Ok((q.clone(), l.clone(), "over part failures".into()));
        }
        return Err("the part failure rates are neither equal nor integers".into());
    }
    let rel = r.reliability.as_ref().map_err(|why| why.clone())?;
    let rates = &r.array.failure_rates;
    match (&rel.polynomial, rates.iter().all(|x| x == &rates[0])) {
        (Some(q), true) => Ok((q.clone(), rates[0].clone(), String::new())),
        _ => Err("unequal failure rates give only the MTTF".into()),
    }
}

fn reliability_chart(r: &AnalyzeReport, baselines: &[String]) -> Result<Option<LineChart>> {
    let (p, lambda, how) = match array_reliability(r) {
        Ok(x) => x,
        Err(_) => return Ok(None),
    };
    let name = &r.array.name;
    let mut c = LineChart::new(
        format!("Reliability of {name}"),
        "t/t0 (time in units of the sensor MTTF t0)",
        "reliability P",
        (0.0, 2.0),
        (0.0, 1.0),
    );
    c.subtitle = Some(format!(
        "R = exp(-t/t0) for each sensor{}; dashed: the orthogonal triad 3S and the baselines",
        if how.is_empty() {
            String::new()
        } else {
            format!("; {name} {how}")
        }
    ));
    c.x_decimals = 1;
    c.y_decimals = 1;
    c.legend = Legend::UpperRight;
    let l = lambda.to_f64();
    c.series
        .push(Series::new(name.clone(), p_curve(|t| at_time(&p, l * t))).with_colour(0));
    let triad = Poly::monomial(Q::int(1), 3);
    c.series.push(
        Series::new(
            "3S (orthogonal triad), R^3",
            p_curve(|t| at_time(&triad, t)),
        )
        .with_colour(7)
        .dashed(),
    );
    for (i, b) in baselines.iter().enumerate() {
        let q = crate::analyses::reliability::report(b)?.polynomial;
        c.series.push(
            Series::new(b.clone(), p_curve(|t| at_time(&q, t)))
                .with_colour(1 + i)
                .dashed(),
        );
    }
    Ok(Some(c))
}

fn fdi_chart(r: &AnalyzeReport) -> Result<LineChart> {
    let arr = &r.array;
    let unit = arr.unit_axes_at(r.alpha_deg.unwrap_or(45.0));
    let mut cfg = crate::numeric::SimConfig::new(&unit, FDI_SEED);
    cfg.biases = (0..=40).map(|i| f64::from(i) / 4.0).collect();
    cfg.trials = FDI_TRIALS;
    let study = crate::analyses::parity_float::SimOptions {
        biases: cfg.biases.clone(),
        trials: cfg.trials,
        ..Default::default()
    };
    crate::analyses::parity_float::simulation_work(unit.len(), 0, &study)
        .map_err(|e| Error::Input(format!("{}: plot --simulate: {e}", arr.name)))?;
    let report = crate::numeric::simulate(&cfg)
        .map_err(|e| Error::Input(format!("{}: --simulate: {e}", arr.name)))?;
    let s = SimStudy {
        system: arr.name.clone(),
        alpha_deg: r.alpha_deg.unwrap_or(f64::NAN),
        relations: Vec::new(),
        report,
    };
    let at = r
        .alpha_deg
        .map_or(String::new(), |d| format!(" at α = {d:.4}°"));
    Ok(super::figures::fdi_chart(
        format!("{}{at}", arr.name),
        "one sensor drawn at random biased by b",
        &s,
    ))
}

/// Every figure of the array `arr` read from `path`, in memory.
pub fn figures(
    path: &Path,
    arr: &UserArray,
    baselines: &[String],
    simulate: bool,
) -> Result<FileFigures> {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "array".into());
    let mut out = FileFigures {
        figures: Vec::new(),
        skipped: Vec::new(),
    };
    match (&arr.exact, arr.parametric) {
        (Some(_), true) => {
            let acc = exact_accuracy(arr)?.ok_or_else(|| {
                Error::Inconsistency(format!("{}: exact array without accuracy", arr.name))
            })?;
            // A closed form not formed has no curve: the figure says which are missing.
            let missing = super::accuracy::er2_skipped_lines(
                arr.n(),
                acc.by_failures
                    .iter()
                    .filter_map(|b| Some((b.m, b.er2_skipped.as_ref()?))),
            );
            if acc.er2_skipped_count() < acc.by_failures.len() {
                let mut c = er_chart(&acc, 0, &arr.name)?;
                c.title = format!("E_R curves of {}", arr.name);
                out.figures.push(Figure {
                    file: format!("{stem}_er.svg"),
                    svg: render(&c)?,
                });
            }
            for (_, line) in missing {
                out.skipped
                    .push(format!("{stem}_er.svg: no curve for {line}"));
            }
        }
        (Some(_), false) => out
            .skipped
            .push(format!("{stem}_er.svg: the axes do not depend on α")),
        (None, _) => out.skipped.push(format!(
            "{stem}_er.svg: E_R against α needs exact axes that depend on α"
        )),
    }
    let r = analyze(arr, &Options::default())?;
    match reliability_chart(&r, baselines)? {
        Some(c) => out.figures.push(Figure {
            file: format!("{stem}_reliability.svg"),
            svg: render(&c)?,
        }),
        None => out.skipped.push(format!(
            "{stem}_reliability.svg: {}",
            array_reliability(&r).err().unwrap_or_default()
        )),
    }
    if simulate {
        out.figures.push(Figure {
            file: format!("{stem}_fdi.svg"),
            svg: render(&fdi_chart(&r)?)?,
        });
    }
    if out.figures.is_empty() {
        return Err(Error::Input(format!(
            "{}: no figure applies: {}",
            crate::error::show_path(path),
            out.skipped.join("; ")
        )));
    }
    Ok(out)
}
