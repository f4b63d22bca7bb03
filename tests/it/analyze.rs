//! `redimu analyze FILE`: example files, every bad-input case, agreement with
//! `accuracy`/`reliability` for the paper's systems written as files, and a
//! seeded fuzz of mutated files (never a panic, always exit 0 or 2).

use quickcheck::{Gen, QuickCheck, TestResult};
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

pub(crate) fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .output()
        .expect("run redimu")
}

fn analyze_json(file: &str) -> Value {
    let p = data(file);
    let out = run(&["analyze", p.to_str().unwrap(), "--json"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{file}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

fn json_of(args: &[&str]) -> Value {
    let out = run(args);
    assert_eq!(out.status.code(), Some(0));
    serde_json::from_slice(&out.stdout).unwrap()
}

fn row(v: &Value, m: usize) -> &Value {
    &v["by_failures"][m]
}

fn close(a: &Value, b: f64) {
    let a = a.as_f64().unwrap_or(f64::NAN);
    assert!((a - b).abs() < 1e-9 * b.abs().max(1.0), "{a} vs {b}");
}

/// The paper's systems written as files give what `accuracy` and `reliability` give.
#[test]
fn paper_systems_as_files_agree() {
    for (file, sys) in [("6S.toml", "6S"), ("5S.toml", "5S"), ("O4.toml", "O4")] {
        let v = analyze_json(file);
        let mut acc = json_of(&["accuracy", sys, "--json"]);
        let mut mine = v["accuracy"].clone();
        // the names: 5S.toml writes the pentagon as a cone (sensors 1 … 5)
        for x in [&mut acc, &mut mine] {
            x["system"] = Value::Null;
            x["sensors"] = Value::Null;
        }
        assert_eq!(mine, acc, "{file}: accuracy");
        let rel = json_of(&["reliability", sys, "--json"]);
        assert_eq!(v["reliability"]["polynomial"], rel["polynomial"], "{file}");
        assert_eq!(v["reliability"]["mttf"], rel["mttf"], "{file}");
        let k = v["n"].as_u64().unwrap() as usize - 3;
        for m in 0..=k {
            assert_eq!(
                row(&v, m)["er2"],
                acc["by_failures"][m]["er2"],
                "{file} m={m}"
            );
        }
        assert_eq!(v["exact"], Value::Bool(true));
    }
}

#[test]
fn six_s_exact_at_the_optimum() {
    let v = analyze_json("6S_exact.toml");
    assert_eq!(v["n"], 6);
    assert_eq!(v["exact"], true);
    let er2 = ["3/2", "2", "3", "15/2"];
    for (m, e) in er2.iter().enumerate() {
        assert_eq!(row(&v, m)["er2"], *e, "m = {m}");
    }
    close(&row(&v, 3)["er_f64"], 7.5f64.sqrt());
    assert_eq!(row(&v, 3)["worst_et2"], "15/2 + 3/2*sqrt(5)");
    close(&row(&v, 1)["bound_f64"], 3.0 / 5f64.sqrt());
    assert_eq!(v["reliability"]["mttf"], "19/20");
    assert_eq!(v["parity"]["dimension"], 3);
}

#[test]
fn o4_parallel_axes_are_analysed() {
    let v = analyze_json("O4.toml");
    // losing c or d leaves no x2 or x3 sensor
    assert_eq!(row(&v, 1)["singular_count"], 2);
    assert_eq!(row(&v, 1)["er_f64"], Value::Null);
    assert_eq!(row(&v, 0)["er2"], "5/2");
}

#[test]
fn float_and_generated_arrays() {
    let v = analyze_json("cone7.toml");
    assert_eq!(v["exact"], false);
    assert_eq!(v["n"], 7);
    close(&row(&v, 0)["er_f64"], 3.0 / 7f64.sqrt());
    assert_eq!(v["by_failures"].as_array().unwrap().len(), 5);
    assert_eq!(
        v["reliability"]["polynomial"],
        "15*R^7 - 70*R^6 + 126*R^5 - 105*R^4 + 35*R^3"
    );

    let v = analyze_json("imu4.toml");
    assert_eq!(v["n"], 12);
    assert_eq!(row(&v, 0)["er2"], "3/4");
    assert_eq!(row(&v, 1)["er2"], "5/6");

    let v = analyze_json("tetra_triad.toml");
    assert_eq!(v["n"], 7);
    assert_eq!(v["exact"], true);
    // G = 4/3 I (tetrahedron) + 1/4 I (triad, σ = 2): E_T² = 3 / (19/12) = 36/19.
    assert_eq!(row(&v, 0)["er2"], "36/19");

    let v = analyze_json("plain.toml");
    assert_eq!(v["exact"], false);
    assert!(v["reliability"]["method"]
        .as_str()
        .unwrap()
        .contains("unequal"));

    let v = analyze_json("icosa.toml");
    assert_eq!(row(&v, 0)["er2"], "3/2");
}

#[test]
fn max_failures_limits_the_rows() {
    let p = data("imu4.toml");
    let out = run(&[
        "analyze",
        p.to_str().unwrap(),
        "--json",
        "--max-failures",
        "2",
    ]);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["by_failures"].as_array().unwrap().len(), 3);
}

#[test]
fn sampling_past_the_limit_says_so() {
    let p = data("cone7.toml");
    let out = run(&["analyze", p.to_str().unwrap(), "--json", "--limit", "10"]);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(row(&v, 2)["exhaustive"], false);
    assert_eq!(row(&v, 2)["examined"], 10);
    assert!(v["reliability"]["not_computed"].is_string());
    let out = run(&["analyze", p.to_str().unwrap(), "--limit", "10"]);
    assert!(String::from_utf8_lossy(&out.stdout).contains("sampled"));
}

/// Every bad file: exit 2, nothing on stdout, a message naming the place.
#[test]
fn bad_inputs_exit_2_and_name_the_place() {
    let cases = [
        ("malformed.toml", "malformed.toml:2:"),
        (
            "unknown_key.toml",
            "unknown_key.toml:4:1: unknown field `colour`",
        ),
        ("missing_axis.toml", "missing field `axis`"),
        (
            "zero_axis.toml",
            "zero_axis.toml:9:9: sensor 'c': the axis is zero",
        ),
        ("zero_axis_float.toml", "sensor 'c': the axis is zero"),
        (
            "nonfinite.toml",
            "nonfinite.toml:9:14: sensor 'c': axis entry 2 is not finite",
        ),
        ("infinite.toml", "axis entry 2 is not finite"),
        (
            "duplicate.toml",
            "duplicate.toml:9:9: duplicate sensor name 'a'",
        ),
        ("two_sensors.toml", "at least three"),
        ("rank2.toml", "rank H < 3"),
        (
            "bad_expr.toml",
            "bad_expr.toml:9:19: sensor 'c': axis entry 3",
        ),
        ("bad_radicand.toml", "cannot adjoin sqrt(-2)"),
        (
            "two_entries.toml",
            "two_entries.toml:3:8: sensor 'a': axis has 2 entries",
        ),
        ("too_many_exact.toml", "at most 16"),
        ("zero_sigma.toml", "sigma: 0 must be positive"),
        (
            "bad_solid.toml",
            "bad_solid.toml:2:8: solid: kind = 'sphere'",
        ),
        ("alpha_length.toml", "depends on α"),
    ];
    for (file, want) in cases {
        let p = data(&format!("bad/{file}"));
        for json in [false, true] {
            let mut args = vec!["analyze", p.to_str().unwrap()];
            if json {
                args.push("--json");
            }
            let out = run(&args);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{file}: {err}");
            assert!(out.stdout.is_empty(), "{file}: stdout not empty");
            assert!(err.contains(want), "{file}: '{err}' lacks '{want}'");
        }
    }
    let out = run(&["analyze", "/nonexistent/array.toml"]);
    assert_eq!(out.status.code(), Some(2));
}

pub(crate) const SEEDS: &[&str] = &[
    "6S.toml",
    "5S.toml",
    "cone7.toml",
    "imu4.toml",
    "tetra_triad.toml",
    "plain.toml",
    "O4.toml",
];

const PIECES: &[&str] = &[
    "",
    "0",
    "1",
    "-1",
    "0.0",
    "1e308",
    "nan",
    "inf",
    "\"",
    "\"s\"",
    "\"c\"",
    "\"sqrt(\"",
    "\"sqrt(-1)\"",
    "\"root(x^2-2, 1, 2)\"",
    "\"1/0\"",
    "[",
    "]",
    "[[sensor]]",
    "[[cone]]",
    "[[solid]]",
    "[[triad]]",
    "n = 100000",
    "n = -3",
    "kind = \"cube\"",
    "axis = [1,2]",
    "name = \"a\"",
    "sigma = -1",
    "failure_rate = 0",
    "=",
    "\n",
    "#",
    "axes = \"vertices\"",
    "half_angle_deg = 1e400",
    "alpha_deg = 95",
    "rotation = [[1,0],[0,1]]",
    "\"u^40\"",
    // past the budget of exact values (docs/input.md)
    "\"((2^1000)^1000)^1000\"",
    "\"sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(2))))))\"",
    "\"sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11)+sqrt(13)\"",
    "\"root((x^1000)^1000-2,1,2)\"",
    "\"0.0000000000000000000000000000000000000000000000000000000000000000001\"",
    "\"123456789012345678901234567890123456789012345678901234567890\"",
    "\"(1/3)^170\"",
    "\"− 1\"",
    "\"é\"",
    "1e-170",
    "1e200",
    "sigma = 1e-300",
];

pub(crate) fn mutate(g: &mut Gen, src: &str) -> String {
    let mut s: Vec<char> = src.chars().collect();
    let k = 1 + usize::arbitrary_in(g, 4);
    for _ in 0..k {
        let pos = if s.is_empty() {
            0
        } else {
            usize::arbitrary_in(g, s.len())
        };
        match usize::arbitrary_in(g, 4) {
            0 => {
                let end = (pos + usize::arbitrary_in(g, 12)).min(s.len());
                s.drain(pos..end);
            }
            1 => {
                let p = PIECES[usize::arbitrary_in(g, PIECES.len())];
                for (i, c) in p.chars().enumerate() {
                    s.insert(pos + i, c);
                }
            }
            2 => {
                if pos < s.len() {
                    s[pos] = *g
                        .choose(&['0', '9', '"', '[', ']', '=', '\n', '-', '.', 's'])
                        .unwrap();
                }
            }
            _ => {
                let p = "\n[[sensor]]\nname = \"z\"\naxis = [\"s\", 0.5, 2]\n";
                for (i, c) in p.chars().enumerate() {
                    s.insert(pos.min(s.len()) + i, c);
                }
            }
        }
    }
    s.into_iter().collect()
}

pub(crate) trait Below {
    fn arbitrary_in(g: &mut Gen, n: usize) -> usize;
}
impl Below for usize {
    fn arbitrary_in(g: &mut Gen, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            <usize as quickcheck::Arbitrary>::arbitrary(g) % n
        }
    }
}

static CASES_RUN: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

fn fuzz_dir() -> PathBuf {
    std::env::temp_dir().join(format!("redimu-fuzz-{}", std::process::id()))
}

fn prop_mutated(case_seed: u64) -> TestResult {
    let mut g = Gen::from_size_and_seed(64, case_seed);
    let src =
        std::fs::read_to_string(data(SEEDS[usize::arbitrary_in(&mut g, SEEDS.len())])).unwrap();
    let text = mutate(&mut g, &src);
    let k = CASES_RUN.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
    let parsed = std::panic::catch_unwind(|| redimu::array::file::parse_str(&text, "fuzz.toml"));
    if parsed.is_err() {
        eprintln!("parser panicked (case seed {case_seed}) on:\n{text}");
        return TestResult::failed();
    }
    let p = fuzz_dir().join(format!("case{k}.toml"));
    std::fs::write(&p, &text).unwrap();
    let out = run(&["analyze", p.to_str().unwrap(), "--json", "--limit", "2000"]);
    let code = out.status.code();
    if code != Some(0) && code != Some(2) {
        eprintln!(
            "exit {code:?} (case seed {case_seed}) on:\n{text}\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        return TestResult::failed();
    }
    if code == Some(2) && !out.stdout.is_empty() {
        eprintln!("stdout written on error (case seed {case_seed})");
        return TestResult::failed();
    }
    TestResult::passed()
}

/// Mutated files through the parser (in process) and the whole binary:
/// never a panic, always exit 0 or 2, nothing on stdout on error.
/// REDIMU_FUZZ_SEED and REDIMU_FUZZ_CASES override the seed and the count.
#[test]
fn fuzz_mutated_files() {
    let seed: u64 = std::env::var("REDIMU_FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(296);
    let cases: u64 = std::env::var("REDIMU_FUZZ_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(150);
    eprintln!("fuzz_mutated_files: seed {seed}, {cases} cases");
    std::fs::create_dir_all(fuzz_dir()).unwrap();
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, seed))
        .tests(cases)
        .max_tests(cases * 2)
        .quickcheck(prop_mutated as fn(u64) -> TestResult);
    eprintln!(
        "fuzz_mutated_files: {} inputs run, seed {seed}: no panic, every exit 0 or 2",
        CASES_RUN.load(std::sync::atomic::Ordering::SeqCst)
    );
    let _ = std::fs::remove_dir_all(fuzz_dir());
}

/// "float figures at α = …": the f64 angle the float parts use, printed as it reads
/// back, and where it stands for an exact angle (the minimiser u = 2/3 of 5S's
/// E_R(5,0), mpmath: arctan √2 = 54.73561031724534568…°; `--u (5 - sqrt(5))/10`, an
/// irrational u, 31.71747441146100532…°) within its JSON `alpha_deg_bound` of it, with
/// that angle's certified digits; a typed `--alpha` is echoed as typed, bound null.
#[test]
fn the_angle_of_the_float_figures_is_certified_or_typed() {
    let p = data("5S.toml");
    let f = p.to_str().unwrap();
    for (args, want) in [
        (vec![], 54.735_610_317_245_346),
        (vec!["--u", "(5 - sqrt(5))/10"], 31.717_474_411_461_005),
    ] {
        let mut a = vec!["analyze", f, "--max-failures", "1"];
        a.extend(&args);
        let text = String::from_utf8(run(&a).stdout).unwrap();
        a.push("--json");
        let out = run(&a);
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: Value = serde_json::from_slice(&out.stdout).unwrap();
        let (d, b) = (
            v["alpha_deg"].as_f64().unwrap(),
            v["alpha_deg_bound"].as_f64().unwrap(),
        );
        assert!(
            b > 0.0 && b < 1e-12 && (d - want).abs() <= b + 1e-14,
            "{d} ± {b} against {want}"
        );
        let line = text
            .lines()
            .find(|l| l.starts_with("float figures at α = "))
            .unwrap();
        assert!(line.contains(&format!("α = {d}°")), "{line}");
        assert!(
            line.contains(&format!("the exact angle is {want:.6}°")),
            "{line}"
        );
    }
    let out = run(&[
        "analyze",
        f,
        "--max-failures",
        "1",
        "--alpha",
        "50",
        "--json",
    ]);
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["alpha_deg"], 50.0);
    assert!(v["alpha_deg_bound"].is_null());
    let text =
        String::from_utf8(run(&["analyze", f, "--max-failures", "1", "--alpha", "50"]).stdout)
            .unwrap();
    assert!(
        text.contains("float figures at α = 50° (--alpha, as typed)"),
        "{text}"
    );
}

/// C(70, 35) = 112186277816662845432 is past u64: the count of failure sets is printed
/// with all its digits (it once saturated to 18446744073709551615), in the text, the
/// JSON (a string of digits where a number would not hold it) and the CSV.
#[test]
fn failure_set_counts_past_u64_are_exact() {
    let dir = std::env::temp_dir().join(format!("redimu-count-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("cone70.toml");
    std::fs::write(&file, "[[cone]]\nn = 70\nhalf_angle_deg = 54.7356\n").unwrap();
    let f = file.to_str().unwrap();
    let args = ["analyze", f, "--max-failures", "35", "--limit", "10"];
    let out = run(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("m = 35: 112186277816662845432 sets"),
        "{text}"
    );
    assert!(!text.contains("18446744073709551615"), "{text}");
    let v = json_of(&[&args[..], &["--json"]].concat());
    assert_eq!(row(&v, 35)["sets"], "112186277816662845432");
    assert_eq!(row(&v, 2)["sets"], 2415);
    let csv = dir.join("csv");
    let out = run(&[&args[..], &["--csv", csv.to_str().unwrap()]].concat());
    assert_eq!(out.status.code(), Some(0));
    let table = std::fs::read_to_string(csv.join("by_failures.csv")).unwrap();
    assert!(
        table
            .lines()
            .any(|l| l.starts_with("35,112186277816662845432,")),
        "{table}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// Four rational unit axes turned about z by 2α, one triple nearly coplanar
/// (`tests/data/families/turned4_j1.toml`): at m = 1 the float E_R² lies about 1.4·10⁻¹²
/// from the exact one, past the fixed 1.1·10⁻¹² the float check once had; `analyze` exits
/// 0 (never 1), and every float value printed with its bound lies within that bound of the
/// exact value printed beside it: the float check's largest relative difference within its
/// tolerance at its 60 angles, and E_R at α = 45° (`er_f64` ± `er_bound`) about √`er2`.
#[test]
fn turned_family_float_values_lie_within_their_bounds() {
    use num_traits::ToPrimitive;
    let v = analyze_json("families/turned4_j1.toml");
    let exact = |x: &Value| -> f64 {
        let q: num_rational::BigRational = x.as_str().unwrap().parse().unwrap();
        q.to_f64().unwrap()
    };
    let rows = v["accuracy"]["by_failures"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    for r in rows {
        let fc = &r["float_check"];
        let (diff, tol) = (
            fc["max_rel_diff"].as_f64().unwrap(),
            fc["tolerance"].as_f64().unwrap(),
        );
        println!(
            "m = {}: float check at {} angles, largest relative difference {diff:.3e}, tolerance {tol:.3e}",
            r["m"], fc["points"]
        );
        assert_eq!(fc["points"], 60, "{r}");
        assert!(fc.get("skipped").is_none(), "{r}");
        assert!(diff <= tol, "{r}");
    }
    for r in v["by_failures"].as_array().unwrap() {
        // √ of the exact E_R² rounded twice: within 2u of it, beside a bound of 10⁻¹⁰ or more.
        let e = exact(&r["er2"]).sqrt();
        let (x, b) = (
            r["er_f64"].as_f64().unwrap(),
            r["er_bound"].as_f64().unwrap(),
        );
        println!(
            "m = {}: E_R at 45° {x} ± {b:.2e}, exact {e}: |difference| {:.2e}",
            r["m"],
            (x - e).abs()
        );
        assert!((x - e).abs() <= b + 2.0 * f64::EPSILON * e, "{r}");
    }
}
