//! The designer's workbench (issue 14): the array as built, M and E_x1…E_x3 in
//! `analyze` (text, JSON, CSV), a family at one angle, P(t) at mission times, the
//! simulation's options, and the words of every command's text.

use crate::bin::{json, ok, usage_error};
use redimu::algebra::{parse_surd, Surd, Tower};
use redimu::array::systems::SYSTEM_NAMES;
use serde_json::Value;
use std::path::PathBuf;

fn data(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
        .display()
        .to_string()
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("{v} is not a number"))
}

fn triple(v: &Value) -> [f64; 3] {
    let a = v
        .as_array()
        .unwrap_or_else(|| panic!("{v} is not an array"));
    assert_eq!(a.len(), 3, "{v}");
    [f(&a[0]), f(&a[1]), f(&a[2])]
}

/// M H = I₃ (M is a left inverse of H), and each E_x row adds up to E_T:
/// Σᵢ RMS(E_xi)² = E_R² since the mean of a sum is the sum of the means.
#[test]
fn analyze_shows_h_m_and_the_axis_errors() {
    for file in [
        "6S_exact.toml",
        "tetra_triad.toml",
        "plain.toml",
        "cone7.toml",
        "5S.toml",
    ] {
        let v = json(&["analyze", &data(file), "--json"]);
        let arr = v["array"].as_array().unwrap();
        let n = f(&v["n"]) as usize;
        assert_eq!(arr.len(), n);
        let h: Vec<[f64; 3]> = arr.iter().map(|s| triple(&s["axis"])).collect();
        for (s, a) in arr.iter().zip(&h) {
            assert!(
                s["name"].is_string() && s["sigma"].is_number() && s["failure_rate"].is_number()
            );
            let len: f64 = a.iter().map(|x| x * x).sum();
            assert!((len - 1.0).abs() < 1e-12, "{file}: axis not unit: {s}");
        }
        let m = v["m_matrix"].as_array().unwrap();
        assert_eq!(m.len(), 3);
        for (i, row) in m.iter().enumerate() {
            let row: Vec<f64> = row.as_array().unwrap().iter().map(f).collect();
            assert_eq!(row.len(), n);
            let mh = h.iter().zip(&row).fold([0.0; 3], |acc, (a, x)| {
                [acc[0] + x * a[0], acc[1] + x * a[1], acc[2] + x * a[2]]
            });
            for (k, x) in mh.iter().enumerate() {
                let want = if i == k { 1.0 } else { 0.0 };
                assert!((x - want).abs() < 1e-12, "{file}: (MH)_{i}{k} = {x}");
            }
        }
        for r in v["by_failures"].as_array().unwrap() {
            let worst = triple(&r["ex_worst_f64"]);
            let wet = f(&r["worst_et_f64"]);
            // each axis's worst is at most the worst E_T, and their squares at least it
            assert!(
                worst.iter().all(|&x| x <= wet * (1.0 + 1e-12)),
                "{file}: {r}"
            );
            assert!(worst.iter().map(|x| x * x).sum::<f64>() >= wet * wet * (1.0 - 1e-12));
            if r["er_f64"].is_number() {
                let rms = triple(&r["ex_rms_f64"]);
                let er = f(&r["er_f64"]);
                let sum: f64 = rms.iter().map(|x| x * x).sum();
                assert!(
                    (sum - er * er).abs() <= 1e-12 * er * er,
                    "{file}: {sum} vs {er}²"
                );
            }
        }
    }
    let text = ok(&["analyze", &data("6S_exact.toml")]);
    assert!(
        text.contains("H as built (unit axes)") && text.contains("M 1j"),
        "{text}"
    );
    assert!(text.contains("E_x1, E_x2, E_x3: RMS"), "{text}");
}

fn read_csv(text: &str) -> Vec<Vec<String>> {
    // RFC 4180: quoted fields may hold commas, doubled quotes and line breaks
    let mut rows = vec![];
    let (mut row, mut field, mut quoted) = (vec![], String::new(), false);
    let mut it = text.chars().peekable();
    while let Some(c) = it.next() {
        match (c, quoted) {
            ('"', true) if it.peek() == Some(&'"') => {
                field.push('"');
                it.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => row.push(std::mem::take(&mut field)),
            ('\n', false) => {
                row.push(std::mem::take(&mut field));
                rows.push(std::mem::take(&mut row));
            }
            (c, _) => field.push(c),
        }
    }
    assert!(
        field.is_empty() && row.is_empty() && !quoted,
        "CSV not ended by a line break"
    );
    rows
}

fn cell(x: &str) -> Option<f64> {
    (!x.is_empty()).then(|| {
        x.parse()
            .unwrap_or_else(|_| panic!("'{x}' is not a number"))
    })
}

/// The CSV tables hold the same numbers as the JSON, bit for bit.
#[test]
fn analyze_csv_round_trips_against_the_json() {
    let dir = std::env::temp_dir().join(format!("redimu-csv-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for file in ["tetra_triad.toml", "plain.toml"] {
        let d = dir.join(file);
        let args = ["analyze", &data(file), "--t", "0.5,2"];
        let v = json(&[&args[..], &["--json"]].concat());
        let text = ok(&[&args[..], &["--csv", d.to_str().unwrap()]].concat());
        assert!(text.contains("wrote "), "{text}");
        let read = |name: &str| read_csv(&std::fs::read_to_string(d.join(name)).unwrap());
        let array = read("array.csv");
        assert_eq!(
            array[0],
            [
                "name",
                "h1",
                "h2",
                "h3",
                "sigma",
                "failure_rate",
                "m1",
                "m2",
                "m3",
                "m1_bound",
                "m2_bound",
                "m3_bound"
            ]
        );
        for (j, row) in array[1..].iter().enumerate() {
            let s = &v["array"][j];
            assert_eq!(row[0], s["name"].as_str().unwrap());
            for k in 0..3 {
                assert_eq!(cell(&row[1 + k]), s["axis"][k].as_f64());
                assert_eq!(cell(&row[6 + k]), v["m_matrix"][k][j].as_f64());
                assert_eq!(cell(&row[9 + k]), v["m_matrix_bound"][k][j].as_f64());
            }
            assert_eq!(cell(&row[4]), s["sigma"].as_f64());
            assert_eq!(cell(&row[5]), s["failure_rate"].as_f64());
        }
        let m = read("m_matrix.csv");
        assert_eq!(m.len(), 4);
        for (i, row) in m[1..].iter().enumerate() {
            for (j, x) in row[1..].iter().enumerate() {
                assert_eq!(cell(x), v["m_matrix"][i][j].as_f64());
            }
        }
        let rows = read("by_failures.csv");
        let want = v["by_failures"].as_array().unwrap();
        assert_eq!(rows.len(), want.len() + 1);
        let col = |name: &str| rows[0].iter().position(|h| h == name).unwrap();
        for (row, w) in rows[1..].iter().zip(want) {
            assert_eq!(row[col("m")], w["m"].to_string());
            assert_eq!(cell(&row[col("er")]), w["er_f64"].as_f64());
            assert_eq!(cell(&row[col("worst_et")]), w["worst_et_f64"].as_f64());
            for i in 0..3 {
                assert_eq!(
                    cell(&row[col(&format!("ex{}_rms", i + 1))]),
                    w["ex_rms_f64"][i].as_f64()
                );
                assert_eq!(
                    cell(&row[col(&format!("ex{}_worst", i + 1))]),
                    w["ex_worst_f64"][i].as_f64()
                );
            }
            assert_eq!(row[col("er2")], w["er2"].as_str().unwrap_or(""));
        }
        let p = read("p_at.csv");
        for (row, w) in p[1..].iter().zip(v["p_at"].as_array().unwrap()) {
            assert_eq!(cell(&row[0]), w["t"].as_f64());
            assert_eq!(cell(&row[1]), w["p_f64"].as_f64());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--u` evaluates E_R² exactly (checked against the exact function in the test),
/// `--alpha` at the f64 angle; fixed arrays refuse both.
#[test]
fn a_family_at_one_angle() {
    let v = json(&["accuracy", "5S", "--u", "1/3", "--json"]);
    assert_eq!(v["u"], "1/3");
    assert_eq!(v["u_exact"], true);
    // E_R(5,0)² = (4 − 3u)/(5u(1 − u)) = 3/(10/9) = 27/10 at u = 1/3
    assert_eq!(v["by_failures"][0]["at_angle"]["er2"], "27/10");
    let mut t = Tower::new();
    for row in v["by_failures"].as_array().unwrap() {
        let e = redimu::algebra::parse(row["er2"].as_str().unwrap()).unwrap();
        let f = redimu::algebra::expr::eval_ratfunc_q(&e, "u").unwrap();
        let third = redimu::algebra::Q::frac(1, 3);
        let want =
            redimu::algebra::Field::div(&f.numer().eval(&third), &f.denom().eval(&third)).unwrap();
        let got = parse_surd(row["at_angle"]["er2"].as_str().unwrap(), &mut t).unwrap();
        assert_eq!(got, Surd::Rat(want.0.clone()));
    }
    let d = json(&["accuracy", "5S", "--alpha", "30", "--json"]);
    assert_eq!(d["alpha_deg"], 30.0);
    let e = f(&d["by_failures"][0]["at_angle"]["er2_f64"]);
    assert!((e - 52.0 / 15.0).abs() < 1e-12, "{e}"); // u = 1/4: (13/4)/(15/16)
    let text = ok(&["accuracy", "6S", "--u", "(5 - sqrt(5))/10"]);
    assert!(text.contains("at α = 31.717474°"), "{text}");
    usage_error(&["accuracy", "O4", "--alpha", "30"]);
    usage_error(&["accuracy", "5S", "--alpha", "90"]);
    usage_error(&["accuracy", "5S", "--u", "3/2"]);
    // analyze and reliability take the same options
    let a = json(&["analyze", &data("5S.toml"), "--u", "1/3", "--json"]);
    assert_eq!(a["u"], "1/3");
    assert_eq!(a["by_failures"][0]["er2_at"], "27/10");
    assert!((f(&a["alpha_deg"]) - (1f64 / 3.0).sqrt().asin().to_degrees()).abs() < 1e-12);
    usage_error(&["analyze", &data("6S_exact.toml"), "--alpha", "30"]);
    let r = json(&["reliability", "5S", "--u", "1/3", "--json"]);
    assert_eq!(r["at_angle"]["polynomial"], r["polynomial"]);
    assert_eq!(r["at_angle"]["rank_exception"], false);
}

/// P(t) at mission times: P(0) = 1, the exact expression evaluated independently, the
/// bound honest; unequal rates count the working sets, not all 2ⁿ subsets.
#[test]
fn mission_reliability_at_given_times() {
    let v = json(&["reliability", "5S", "--t", "0,1,2.5", "--json"]);
    let p = v["p_at"].as_array().unwrap();
    assert_eq!(p.len(), 3);
    assert_eq!(f(&p[0]["p_f64"]), 1.0);
    for w in p {
        let t = f(&w["t"]);
        let r = (-t).exp();
        let want = 6.0 * r.powi(5) - 15.0 * r.powi(4) + 10.0 * r.powi(3);
        assert!(
            (f(&w["p_f64"]) - want).abs() <= f(&w["p_error_bound"]) + 1e-15,
            "{w}"
        );
    }
    assert_eq!(v["p_t"], "10*exp(-3*t) - 15*exp(-4*t) + 6*exp(-5*t)");
    let a = json(&["analyze", &data("plain.toml"), "--t", "0,1", "--json"]);
    assert_eq!(f(&a["p_at"][0]["p_f64"]), 1.0);
    let rel = &a["reliability"];
    let method = rel["method"].as_str().unwrap();
    let k = rel["working_sets"].as_u64().unwrap();
    assert!(
        k < 16 && method.contains(&format!("the {k} sets of kept sensors that span")),
        "{method}"
    );
    // MTTF = ∫ P: the trapezoid rule on the printed P(t) would be loose; the exact
    // expression's terms give the exact MTTF back
    let text = ok(&["analyze", &data("plain.toml"), "--t", "1"]);
    assert!(
        text.contains("P(t) = ") && text.contains("P(1) = "),
        "{text}"
    );
    usage_error(&["reliability", "5S", "--t", "-1"]);
    usage_error(&["reliability", "5S", "--t", "inf"]);
}

#[test]
fn simulation_options_legend_and_intervals() {
    let args = [
        "parity",
        "5S",
        "--simulate",
        "--trials",
        "3000",
        "--bias",
        "0,6",
        "--pfa",
        "0.01",
        "--seed",
        "7",
        "--sigma",
        "2",
    ];
    let v = json(&[&args[..], &["--json"]].concat());
    let s = &v["simulation"];
    assert_eq!(
        (s["seed"].as_u64(), s["trials"].as_u64()),
        (Some(7), Some(3000))
    );
    assert_eq!((f(&s["p_fa"]), f(&s["sigma"])), (0.01, 2.0));
    assert_eq!(s["rows"].as_array().unwrap().len(), 2);
    let text = ok(&args);
    assert!(
        text.contains("legend: b = fault size") && text.contains("seed 7 "),
        "{text}"
    );
    assert!(text.contains(" ±"), "no intervals: {text}");
    assert!(text.contains("Monte Carlo estimate"), "{text}");
    for row in s["rows"].as_array().unwrap() {
        assert!(row["detection_ci"].is_array(), "{row}");
    }
    // the same seed, the same table
    assert_eq!(text, ok(&args));
    let help = ok(&["parity", "--help"]);
    assert!(
        help.contains("[default: 296]") && help.contains("[default: 100000]"),
        "{help}"
    );
    assert!(ok(&["parity", "5S", "--simulate", "--trials", "1000"]).contains("seed 296 "));
    usage_error(&["parity", "5S", "--trials", "10"]); // needs --simulate
    usage_error(&["parity", "5S", "--simulate", "--pfa", "1.5"]);
    usage_error(&["parity", "5S", "--simulate", "--trials", "0"]);
    let a = ok(&[
        "analyze",
        &data("cone7.toml"),
        "--simulate",
        "--trials",
        "2000",
        "--bias",
        "0,8",
    ]);
    assert!(
        a.contains("simulation at the α evaluated") && a.contains("legend"),
        "{a}"
    );
}

/// The words: plurals, case, seeds, labels (issue 14, item 9).
#[test]
fn the_words_of_the_reports() {
    assert_eq!(ok(&["accuracy", "4s-1"]), ok(&["accuracy", "4S-1"]));
    assert_eq!(ok(&["reliability", "o6-2"]), ok(&["reliability", "O6-2"]));
    let help = ok(&["analyze", "--help"]);
    assert!(help.contains("[default: 1592600928]"), "{help}");
    let text = ok(&["analyze", &data("cone7.toml")]);
    assert!(
        text.contains("(seed 1592600928)") && !text.contains("0x"),
        "{text}"
    );
    assert!(
        !text.contains("3/√k-type") && text.contains("bound 3/√(n−m):"),
        "{text}"
    );
    let p5 = ok(&["parity", "5S"]);
    for v in ["v1", "v2", "v3", "v4", "v5"] {
        let lines = p5
            .lines()
            .filter(|l| l.trim_start().starts_with(&format!("{v} ")))
            .count();
        assert_eq!(lines, 1, "{v} listed {lines} times:\n{p5}");
    }
    let o4 = ok(&["parity", "O4"]);
    assert!(
        !o4.contains("rank 0 of 1") && !o4.contains("{c} vs {d}"),
        "{o4}"
    );
    assert!(o4.contains("undetected: every fault on {c}"), "{o4}");
    let plot = ok(&["plot", "--help"]);
    assert_eq!(plot.matches("docs/figures").count(), 1, "{plot}");
    assert!(!ok(&["accuracy", "O4"]).contains("u = sin²α (fixed array)"));
    let tetra = ok(&["analyze", &data("plain.toml")]);
    assert!(!tetra.contains("over the 16"), "{tetra}");
}

/// No "1 <noun>s" and no "(s)" in the text of any command.
#[test]
fn no_wrong_plurals_in_any_text_output() {
    let mut texts = vec![("verify".to_string(), ok(&["verify"]))];
    for s in SYSTEM_NAMES {
        for cmd in ["accuracy", "reliability", "parity"] {
            texts.push((format!("{cmd} {s}"), ok(&[cmd, s])));
        }
    }
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/data");
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_some_and(|x| x == "toml") {
            let p = p.display().to_string();
            texts.push((format!("analyze {p}"), ok(&["analyze", &p, "--t", "1"])));
        }
    }
    texts.push((
        "optimize".into(),
        ok(&["optimize", "--n", "4", "--starts", "1"]),
    ));
    for (what, text) in &texts {
        let words: Vec<&str> = text
            .split_whitespace()
            // "(1" is a count, "(spans)" after a count is not its noun
            .map(|w| {
                if w.starts_with('(') && w.ends_with(')') {
                    "(…)"
                } else {
                    w.trim_matches(|c: char| !c.is_alphanumeric())
                }
            })
            .collect();
        for w in words.windows(2) {
            let noun = w[1];
            let plural = noun.len() > 3
                && noun.ends_with('s')
                && !noun.ends_with("ss")
                && noun.chars().all(|c| c.is_ascii_lowercase());
            assert!(!(w[0] == "1" && plural), "{what}: '1 {noun}' in\n{text}");
        }
        assert!(!text.contains("(s)"), "{what}: '(s)' in\n{text}");
    }
}
