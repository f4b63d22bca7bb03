//! `redimu plot [--out DIR]`: the paper's figures 13–18 recomputed, and a
//! figure of the Monte Carlo detection/isolation study of 6S.
//!
//! | file | what |
//! |---|---|
//! | `fig13.svg` | reliability P against t/t0 with R = e^(−t/t0), every system |
//! | `fig14_4S-1.svg` … `fig18_6S.svg` | E_R(n,m) against α for every m, the exact rational functions sampled in f64, with E_S = √3 and the exact minimisers |
//! | `fdi_6S.svg` | detection and isolation rates of 6S at its optimum against the bias b (seeded) |
//!
//! Every figure is built in memory ([`all`]) before any file is written
//! ([`write_all`]), and the SVG depends only on the data, so the committed
//! files can be compared byte for byte (`tests/it/figures.rs`).

use super::plot::{render, Legend, LineChart, Marker, RefLine, Series};
use crate::algebra::{RatFunc, ToF64, Q};
use crate::analyses::accuracy_report::{accuracy, AccuracyReport};
use crate::analyses::minimize::alpha_deg;
use crate::analyses::parity::check_relations;
use crate::analyses::parity_float::{simulate_at, SimOptions};
use crate::error::{Error, Result};
use num_rational::BigRational;
use std::path::{Path, PathBuf};

/// One figure: its file name and its SVG text.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Figure {
    /// The file name, e.g. `fig14_4S-1.svg`.
    pub file: String,
    /// The SVG document.
    pub svg: String,
}

/// The E_R figures: (figure number, system, the paper's name of it).
pub const ER_FIGURES: &[(u32, &str, &str)] = &[
    (14, "4S-1", "4S No. 1"),
    (15, "4S-2", "4S No. 2"),
    (16, "4S-3", "4S No. 3"),
    (17, "5S", "5S"),
    (18, "6S", "6S"),
];

/// E_S = √3: E_R of the orthogonal triad 3S (eq. 57).
pub const E_S: f64 = 1.732_050_807_568_877_2;

/// The y range of the E_R figures (deg/hr for unit sensor errors).
pub const ER_Y_RANGE: (f64, f64) = (0.0, 4.0);

/// The α step of the E_R curves, in degrees.
pub const ALPHA_STEP_DEG: f64 = 0.2;

/// Trials per bias of the 6S detection/isolation figure.
pub const FDI_TRIALS: u64 = 10_000;

/// The seed of the 6S detection/isolation figure.
pub const FDI_SEED: u64 = 296;

/// The file names, in the order [`all`] builds them.
pub fn file_names() -> Vec<String> {
    let mut v = vec!["fig13.svg".to_string()];
    v.extend(
        ER_FIGURES
            .iter()
            .map(|(no, sys, _)| format!("fig{no}_{sys}.svg")),
    );
    v.push("fdi_6S.svg".to_string());
    v
}

/// Every figure, in memory.
pub fn all() -> Result<Vec<Figure>> {
    let mut out = vec![Figure {
        file: "fig13.svg".into(),
        svg: render(&fig13_chart())?,
    }];
    for &(no, sys, paper) in ER_FIGURES {
        let arr = crate::array::system(sys)?;
        let r = accuracy(&arr)?;
        out.push(Figure {
            file: format!("fig{no}_{sys}.svg"),
            svg: render(&er_chart(&r, no, paper)?)?,
        });
    }
    out.push(Figure {
        file: "fdi_6S.svg".into(),
        svg: render(&fdi_6s_chart()?)?,
    });
    Ok(out)
}

/// Checks the targets, builds every figure, then swaps them into `dir` (created
/// if missing) as one set ([`super::files::write_files`]): an error leaves every
/// old figure as it was. Returns the paths written.
pub fn write_all(dir: &Path) -> Result<Vec<PathBuf>> {
    super::files::check_set(dir, &file_names())?;
    write_figures(dir, &all()?)
}

/// Writes `figures` into `dir` as one set, as [`write_all`] does: the targets
/// checked, then every file staged and swapped in whole
/// ([`super::files::write_files`]).
pub fn write_figures(dir: &Path, figures: &[Figure]) -> Result<Vec<PathBuf>> {
    let names: Vec<String> = figures.iter().map(|f| f.file.clone()).collect();
    super::files::check_set(dir, &names)?;
    let files: Vec<(PathBuf, String)> = figures
        .iter()
        .map(|f| (dir.join(&f.file), f.svg.clone()))
        .collect();
    super::files::write_files(&files)
}

/// Fig. 13: P against t/t0 for every system of
/// [`super::reliability::fig13_series`]; the orthogonal systems dashed.
pub fn fig13_chart() -> LineChart {
    let mut c = LineChart::new(
        "Fig. 13  Reliability of each sensor system",
        "t/t0 (time in units of the sensor MTTF t0)",
        "reliability P",
        (0.0, 2.0),
        (0.0, 1.0),
    );
    c.subtitle = Some("R = exp(-t/t0) for each sensor; dashed: orthogonal systems".into());
    c.x_decimals = 1;
    c.y_decimals = 1;
    c.legend = Legend::UpperRight;
    // 3S black; 4S, 5S, 6S solid; O4, O5, O6-1, O6-2 dashed.
    let colours = |label: &str| match label {
        "3S" => 7,
        "4S" => 0,
        "5S" => 1,
        "6S" => 2,
        "O4" => 4,
        "O5" => 5,
        "O6-1" => 3,
        _ => 6,
    };
    for (label, pts) in super::reliability::fig13_series() {
        let shown = if label == "4S" {
            "4S (No. 1, 2, 3)".to_string()
        } else {
            label.clone()
        };
        let s = Series::new(shown, pts).with_colour(colours(&label));
        c.series.push(if label.starts_with('O') {
            s.dashed()
        } else {
            s
        });
    }
    c
}

/// E_R = √f(sin²α) at α in degrees, the rational function evaluated
/// exactly at the f64 value of u and rounded once; NaN at a pole.
pub fn er_at(f: &RatFunc<Q>, deg: f64) -> f64 {
    let u = deg.to_radians().sin().powi(2);
    BigRational::from_float(u)
        .and_then(|q| f.eval(&Q(q)).ok())
        .map(|v| v.to_f64())
        .filter(|v| v.is_finite() && *v >= 0.0)
        .map_or(f64::NAN, f64::sqrt)
}

/// E_R(n,m) against α ∈ [0°, 90°] in steps of [`ALPHA_STEP_DEG`], with a
/// gap at every singular angle.
pub fn er_curve(f: &RatFunc<Q>, singular_deg: &[f64]) -> Vec<(f64, f64)> {
    let steps = (90.0 / ALPHA_STEP_DEG).round() as usize;
    let mut pts: Vec<(f64, f64)> = (0..=steps)
        .map(|k| {
            let deg = k as f64 * ALPHA_STEP_DEG;
            (deg, er_at(f, deg))
        })
        .collect();
    for &s in singular_deg {
        let i = pts.partition_point(|p| p.0 < s);
        match pts.get_mut(i) {
            Some(p) if (p.0 - s).abs() < 1e-9 => p.1 = f64::NAN,
            _ => pts.insert(i, (s, f64::NAN)),
        }
    }
    pts
}

fn failed_text(m: usize) -> String {
    match m {
        0 => "no failure".into(),
        1 => "1 failed".into(),
        _ => format!("{m} failed"),
    }
}

/// Figures 14–18: E_R(n,m) against α for every m, E_S and the minimisers.
pub fn er_chart(r: &AccuracyReport, fig_no: u32, paper_name: &str) -> Result<LineChart> {
    let n = r.sensors.len();
    let title = if paper_name == r.system {
        format!("Fig. {fig_no}  E_R curves of {paper_name}")
    } else {
        format!("Fig. {fig_no}  E_R curves of {paper_name} ({})", r.system)
    };
    let mut c = LineChart::new(
        title,
        "α (degrees)",
        "E_R (deg/hr, unit sensor errors)",
        (0.0, 90.0),
        ER_Y_RANGE,
    );
    c.subtitle = Some(format!(
        "E_R(n,m): RMS error of the three axes with m of the {n} sensors failed; dots: exact minimisers"
    ));
    c.x_ticks = 10;
    c.y_ticks = 8;
    c.x_decimals = 0;
    c.y_decimals = 1;
    c.legend = Legend::Right;
    c.size = (900, 540);
    c.ref_lines.push(RefLine {
        y: E_S,
        label: "E_S = √3 (3S, orthogonal)".into(),
        tag: Some("E_S".into()),
    });
    for b in &r.by_failures {
        let Some(f) = &b.er2 else { continue };
        let idx = c.series.len();
        let singular: Vec<f64> = b.singular.iter().map(|s| s.alpha_deg).collect();
        c.series.push(Series::new(
            format!("E_R({n},{}), {}", b.m, failed_text(b.m)),
            er_curve(f, &singular),
        ));
        let Some(min) = &b.minimum else { continue };
        let Some(value) = &min.min_value else {
            continue;
        };
        let y = value.to_f64().sqrt();
        for u in &min.minimizers {
            let deg = alpha_deg(u);
            c.markers.push(Marker {
                x: deg,
                y,
                label: format!("{deg:.2}°"),
                series: idx,
            });
        }
    }
    if c.series.is_empty() {
        return Err(Error::Inconsistency(format!(
            "{}: no E_R curve to draw",
            r.system
        )));
    }
    Ok(c)
}

/// The 6S detection/isolation study behind `fdi_6S.svg`: at the Table 3
/// optimum, one sensor (drawn at random) biased by b σ, b = 0, 0.25, …, 10,
/// [`FDI_TRIALS`] trials a bias, seed [`FDI_SEED`], P_fa = 10⁻³.
pub fn fdi_6s_study() -> Result<crate::analyses::parity_float::SimStudy> {
    let mut arr = crate::array::system("6S")?;
    let relations = check_relations(&mut arr)?;
    let deg = super::cli::optimum_deg("6S");
    let opts = SimOptions {
        biases: (0..=40).map(|i| f64::from(i) / 4.0).collect(),
        trials: FDI_TRIALS,
        seed: FDI_SEED,
        p_fa: 1e-3,
        k: 1,
        sigma: 1.0,
    };
    Ok(simulate_at(&arr, &relations, deg, &opts)?)
}

/// `fdi_6S.svg`: detection and isolation rates against b.
pub fn fdi_6s_chart() -> Result<LineChart> {
    let s = fdi_6s_study()?;
    Ok(fdi_chart(
        format!("6S at α = {:.4}°", s.alpha_deg),
        "optimum sin²α = (5 - √5)/10; one sensor biased by b",
        &s,
    ))
}

/// The detection/isolation rates of a simulation study against the bias b:
/// `TITLE: fault detection and isolation`, the subtitle `WHAT; chi-square test, …`.
pub fn fdi_chart(
    title: String,
    what: &str,
    s: &crate::analyses::parity_float::SimStudy,
) -> LineChart {
    let mut c = LineChart::new(
        format!("{title}: fault detection and isolation"),
        "bias b of the failed sensor (units of the noise σ)",
        "rate (fraction of the trials)",
        (0.0, 10.0),
        (0.0, 1.0),
    );
    c.subtitle = Some(format!(
        "{what}; chi-square test, P_fa = {}; {} trials per b, seed {}",
        s.report.p_fa, s.report.trials, s.report.seed
    ));
    c.x_decimals = 0;
    c.y_decimals = 1;
    c.legend = Legend::UpperLeft;
    for (label, pts) in super::parity::simulation_series(s) {
        c.series.push(Series::new(label, pts));
    }
    c
}
