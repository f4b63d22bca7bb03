//! The committed figures of `docs/figures/` are what `redimu plot` writes:
//! every figure is rebuilt in memory and compared byte for byte with its
//! file. `UPDATE_FIGURES=1 cargo test --release --test it figures` rewrites
//! the files instead (expect-test habit); review the diff as pictures.

use redimu::outputs::figures::{all, file_names, write_all};
use std::path::{Path, PathBuf};

fn committed_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/figures")
}

fn first_difference(a: &str, b: &str) -> String {
    let line = a
        .lines()
        .zip(b.lines())
        .position(|(x, y)| x != y)
        .unwrap_or_else(|| a.lines().count().min(b.lines().count()));
    let show = |s: &str| s.lines().nth(line).unwrap_or("<end of file>").to_string();
    format!(
        "first difference at line {}:\n  committed: {}\n  generated: {}",
        line + 1,
        show(a),
        show(b)
    )
}

#[test]
fn committed_figures_are_up_to_date() {
    let dir = committed_dir();
    if std::env::var("UPDATE_FIGURES").is_ok_and(|v| v == "1") {
        let written = write_all(&dir).expect("writing the figures");
        assert_eq!(written.len(), file_names().len());
        return;
    }
    let figures = all().expect("building the figures");
    let names: Vec<String> = figures.iter().map(|f| f.file.clone()).collect();
    assert_eq!(names, file_names());
    let mut stale = Vec::new();
    for f in &figures {
        let path = dir.join(&f.file);
        match std::fs::read_to_string(&path) {
            Ok(old) if old == f.svg => {}
            Ok(old) => stale.push(format!("{}: {}", f.file, first_difference(&old, &f.svg))),
            Err(e) => stale.push(format!("{}: cannot read ({e})", path.display())),
        }
    }
    assert!(
        stale.is_empty(),
        "docs/figures/ is out of date; rerun with UPDATE_FIGURES=1 to rewrite it:\n{}",
        stale.join("\n")
    );
}

#[test]
fn figures_are_deterministic() {
    let a = all().expect("building the figures");
    let b = all().expect("building the figures");
    assert_eq!(a, b);
}

#[test]
fn write_all_writes_every_figure_and_no_temporary() {
    let dir = std::env::temp_dir().join(format!("redimu-figures-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let written = write_all(&dir).expect("writing the figures");
    let expected: Vec<PathBuf> = file_names().iter().map(|n| dir.join(n)).collect();
    assert_eq!(written, expected);
    let mut present: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    present.sort();
    let mut names = file_names();
    names.sort();
    assert_eq!(present, names);
    for p in &written {
        let s = std::fs::read_to_string(p).unwrap();
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn er_curves_have_gaps_at_poles_and_marks_at_the_minimisers() {
    use redimu::analyses::accuracy_report::accuracy;
    use redimu::outputs::figures::{er_chart, er_curve, ER_Y_RANGE};
    let r = accuracy(&redimu::array::system("6S").unwrap()).unwrap();
    let c = er_chart(&r, 18, "6S").unwrap();
    assert_eq!(c.series.len(), 4);
    // E_R(6,3) has a pole at 45°: no finite value there.
    let f = r.by_failures[3].er2.as_ref().unwrap();
    let pts = er_curve(f, &[45.0]);
    let at45: Vec<_> = pts.iter().filter(|p| (p.0 - 45.0).abs() < 1e-9).collect();
    assert!(at45.iter().all(|p| !p.1.is_finite() || p.1 > ER_Y_RANGE.1));
    // Minimisers of E_R(6,2) and E_R(6,3): 31.72° and 58.28°, each twice.
    let labels: Vec<&str> = c.markers.iter().map(|m| m.label.as_str()).collect();
    assert_eq!(labels, ["31.72°", "58.28°", "31.72°", "58.28°"]);
}

/// The figures of a user's file (`redimu plot tests/data/5S.toml --baseline 6S`),
/// committed in `docs/figures/files/`, are what the command builds now.
#[test]
fn committed_file_figures_are_up_to_date() {
    use redimu::outputs::figures::write_figures;
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/5S.toml");
    let arr = redimu::array::file::read(&path).unwrap();
    let figs = redimu::outputs::file_figures::figures(&path, &arr, &["6S".to_string()], false)
        .expect("building the figures of 5S.toml");
    let names: Vec<&str> = figs.figures.iter().map(|f| f.file.as_str()).collect();
    assert_eq!(names, ["5S_er.svg", "5S_reliability.svg"]);
    let dir = committed_dir().join("files");
    if std::env::var("UPDATE_FIGURES").is_ok_and(|v| v == "1") {
        write_figures(&dir, &figs.figures).expect("writing the figures");
        return;
    }
    for f in &figs.figures {
        let old = std::fs::read_to_string(dir.join(&f.file)).unwrap_or_default();
        assert!(
            old == f.svg,
            "docs/figures/files/{} is out of date; rerun with UPDATE_FIGURES=1: {}",
            f.file,
            first_difference(&old, &f.svg)
        );
    }
}

fn redimu(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .output()
        .unwrap()
}

/// `plot FILE`: the E_R figure with the exact minimisers of the family marked, the
/// reliability figure beside 3S and the baselines, the simulation on request; a fixed
/// array says why it has no E_R figure; bad usage is exit 2 with nothing written.
#[test]
fn plot_file_writes_the_figures_of_the_array() {
    let dir = std::env::temp_dir().join(format!("redimu-plot-file-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let data = |f: &str| format!("{}/tests/data/{f}", env!("CARGO_MANIFEST_DIR"));
    let out = redimu(&[
        "plot",
        &data("5S.toml"),
        "--out",
        d,
        "--simulate",
        "--baseline",
        "O5",
    ]);
    assert_eq!(out.status.code(), Some(0));
    for f in ["5S_er.svg", "5S_reliability.svg", "5S_fdi.svg"] {
        let s = std::fs::read_to_string(dir.join(f)).unwrap();
        assert!(
            s.starts_with("<svg") && s.trim_end().ends_with("</svg>"),
            "{f}"
        );
    }
    let rel = std::fs::read_to_string(dir.join("5S_reliability.svg")).unwrap();
    assert!(rel.contains("3S (orthogonal triad), R^3") && rel.contains("\nO5\n"));
    // the minimiser of E_R(5,0) and E_R(5,1), 54.74° (u = 2/3), is marked
    let er = std::fs::read_to_string(dir.join("5S_er.svg")).unwrap();
    assert!(er.contains("54.74°"));
    let out = redimu(&["plot", &data("O6-2.toml"), "--out", d]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("O6-2_er.svg: the axes do not depend on α")
    );
    assert!(dir.join("O6-2_reliability.svg").exists());
    for bad in [
        vec!["plot", "--simulate", "--out", d],
        vec!["plot", &data("5S.toml"), "--baseline", "7S", "--out", d],
        vec!["plot", &data("bad/duplicate.toml"), "--out", d],
    ] {
        let before = std::fs::read_dir(&dir).unwrap().count();
        let out = redimu(&bad);
        assert_eq!(out.status.code(), Some(2), "{bad:?}");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), before, "{bad:?}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
