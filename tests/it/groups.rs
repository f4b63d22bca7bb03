//! Failure groups (`group = "NAME"`): the paper's O6-2 from two grouped triads,
//! E_R over part failures against the SVD route, the detection/isolation rule,
//! one-sensor groups agreeing with the ungrouped analysis, and bad group input.

use redimu::algebra::{expr, Q};
use redimu::analyses::analyze::{analyze, Options};
use redimu::analyses::fdi::Ability;
use redimu::analyses::reliability::table1_poly;
use redimu::array::file;
use redimu::array::parts::kept_sensors;
use redimu::numeric::{lstsq, LstsqOptions};
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn data(name: &str) -> PathBuf {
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

fn analyze_cli(file: &str) -> (String, Value) {
    let p = data(file);
    let p = p.to_str().unwrap();
    let text = run(&["analyze", p]);
    assert_eq!(text.status.code(), Some(0), "{file}");
    let js = run(&["analyze", p, "--json"]);
    assert_eq!(js.status.code(), Some(0), "{file}");
    (
        String::from_utf8(text.stdout).unwrap(),
        serde_json::from_slice(&js.stdout).expect("one JSON document"),
    )
}

fn poly(s: &str) -> redimu::algebra::Poly<Q> {
    expr::eval_poly_q(&expr::parse(s).unwrap(), "R").unwrap()
}

/// O6-2 as two grouped triads (each IMU failing at 3λ) gives the paper's
/// P6 = R³(2 − R³) from the groups, and its MTTF 1/2; the two IMUs see the same
/// parity vectors, so a failed IMU is detected but not isolated.
#[test]
fn o6_2_from_two_grouped_triads_is_p6() {
    let (text, v) = analyze_cli("O6-2.toml");
    let p = &v["parts"];
    let got = poly(p["reliability"]["polynomial_t0"].as_str().unwrap());
    assert_eq!(got, table1_poly("P6").unwrap());
    // in R = exp(−3t/t0), the survival of one IMU: 1 − (1 − R)²
    assert_eq!(
        poly(p["reliability"]["polynomial"].as_str().unwrap()),
        poly("1-(1-R)^2")
    );
    assert_eq!(p["reliability"]["lambda"], "3");
    assert_eq!(p["reliability"]["mttf"], "1/2");
    assert_eq!(v["reliability"]["mttf"], "1/2");
    assert_eq!(p["fdi"]["detected"], "yes");
    assert_eq!(p["fdi"]["isolated"], "no");
    assert_eq!(p["fdi"]["confused"][0]["shared_dimension"], 3);
    // one IMU left: E_T² = 3, so E_R over one failed part is √3
    assert_eq!(p["by_failures"][1]["er2"], "3");
    assert_eq!(p["by_failures"].as_array().unwrap().len(), 2);
    for (j, e) in v["array"].as_array().unwrap().iter().enumerate() {
        assert_eq!(e["group"], if j < 3 { "imu1" } else { "imu2" });
    }
    assert!(text.contains("failure groups: 2 parts (imu1 = {Ax,Ay,Az}, imu2 = {Bx,By,Bz})"));
    assert!(text.contains("in R = exp(−t/t0) (the part rates are integers): P = -R^6 + 2*R^3"));
    assert!(text.contains("1 failed part: detected yes, isolated no"));
}

/// E_R over m failed IMUs of four grouped triads: the exact value, the f64 sweep
/// and the independent SVD route (numeric::lstsq on each kept set) agree.
#[test]
fn four_imus_er_over_part_failures_matches_svd_route() {
    let arr = file::read(&data("imu4_groups.toml")).unwrap();
    let r = analyze(&arr, &Options::default()).unwrap();
    let p = r.parts.as_ref().unwrap().as_ref().unwrap();
    assert_eq!(p.parts.len(), 4);
    let unit = arr.unit_axes.clone().unwrap();
    assert_eq!(p.rows.len(), 4, "m = 0 … 3 failed IMUs");
    for row in &p.rows {
        let sets: Vec<Vec<usize>> = redimu::array::failure_sets::combinations(4, row.m).collect();
        let mut sum = 0.0;
        for f in &sets {
            let keep = kept_sensors(&p.parts, 12, f);
            let axes: Vec<[f64; 3]> = keep.iter().map(|&j| unit[j]).collect();
            sum += lstsq(&axes, &LstsqOptions::default()).unwrap().e_t.powi(2);
        }
        let svd = (sum / sets.len() as f64).sqrt();
        let er = row.er_f64.unwrap();
        assert!((er - svd).abs() < 1e-12, "m = {}: {er} vs {svd}", row.m);
        let exact = expr::parse(row.er2.as_ref().unwrap()).unwrap();
        let x = expr::eval_poly_q(&exact, "R").unwrap().coeff(0);
        assert!((redimu::algebra::ToF64::to_f64(&x).sqrt() - svd).abs() < 1e-12);
    }
    // 4 IMUs, at least one needed: 1 − (1 − R)⁴, MTTF = 1 + 1/2 + 1/3 + 1/4
    assert_eq!(
        p.reliability.polynomial.as_ref().unwrap(),
        &poly("1-(1-R)^4")
    );
    assert_eq!(p.reliability.mttf, Q::frac(25, 12));
    let fdi = p.fdi.as_ref().unwrap();
    assert_eq!((fdi.detected, fdi.isolated), (Ability::Yes, Ability::Yes));
}

/// The rule: a part of two sensors with one parity relation has rank V_P = 1 < 2
/// (conditional detection); a part whose loss leaves two axes shows as singular.
#[test]
fn pair_group_detection_is_conditional() {
    let (text, v) = analyze_cli("pair_group.toml");
    let p = &v["parts"];
    assert_eq!(p["fdi"]["detected"], "conditional");
    assert_eq!(p["fdi"]["isolated"], "no");
    assert_eq!(p["fdi"]["ranks"], serde_json::json!([1, 1, 1]));
    assert_eq!(
        p["by_failures"][1]["singular_sets"],
        serde_json::json!([["board"]])
    );
    assert!(p["by_failures"][1]["er_f64"].is_null());
    // works while the board and at least one of Ay, Az survive: R³ + 2R²(1 − R)
    assert_eq!(
        poly(p["reliability"]["polynomial"].as_str().unwrap()),
        poly("2*R^2-R^3")
    );
    assert!(text.contains("board: detected conditional (rank of its parity columns 1 of 2)"));
}

/// Every sensor in a group of its own is the ungrouped analysis: the same E_R
/// for every m, the same MTTF, and detection/isolation equal to the sensor-level k = 1.
#[test]
fn one_sensor_groups_are_the_ungrouped_analysis() {
    for name in [
        "6S.toml",
        "5S.toml",
        "plain.toml",
        "tetra_triad.toml",
        "cone7.toml",
    ] {
        let mut arr = file::read(&data(name)).unwrap();
        let plain = analyze(&arr, &Options::default()).unwrap();
        arr.groups = (0..arr.n()).map(|j| Some(format!("g{j}"))).collect();
        let grouped = analyze(&arr, &Options::default()).unwrap();
        let p = grouped.parts.as_ref().unwrap().as_ref().unwrap();
        assert_eq!(p.rows.len(), plain.rows.len(), "{name}");
        for (a, b) in p.rows.iter().zip(&plain.rows) {
            match (a.er_f64, b.er_f64()) {
                (Some(x), Some(y)) => assert!((x - y).abs() < 1e-12 * y, "{name} m={}", a.m),
                (x, y) => assert_eq!(x.is_some(), y.is_some(), "{name} m={}", a.m),
            }
            assert_eq!(a.er2, b.er2, "{name} m={}", a.m);
        }
        let (gr, pr) = (
            grouped.reliability.as_ref().unwrap(),
            plain.reliability.as_ref().unwrap(),
        );
        assert_eq!(gr.mttf, pr.mttf, "{name}");
        assert_eq!(gr.polynomial, pr.polynomial, "{name}");
        let pf = &plain.parity.as_ref().unwrap().fdi[0];
        let gf = p.fdi.as_ref().unwrap();
        assert_eq!(gf.detected, pf.detected, "{name}");
        assert_eq!(gf.isolated, pf.isolated, "{name}");
    }
}

/// An ungrouped file has no `parts` and no `group` in `array`.
#[test]
fn ungrouped_files_have_no_parts() {
    let (text, v) = analyze_cli("imu4.toml");
    assert!(v["parts"].is_null());
    assert!(v["array"]
        .as_array()
        .unwrap()
        .iter()
        .all(|e| e.get("group").is_none()));
    assert!(!text.contains("failure groups"));
}

/// Bad group input: exit 2, nothing on stdout, file, line and reason.
#[test]
fn bad_groups_exit_2_and_name_the_place() {
    let cases = [
        ("group_empty.toml", "group_empty.toml:6:9: sensor 'Bx': group name is empty"),
        (
            "group_rates.toml",
            "group_rates.toml:12:16: group 'pair': sensor 'q' has failure_rate 2 but sensor 'p' has 1",
        ),
        (
            "group_intolerable.toml",
            "group_intolerable.toml: the failure groups leave no part failure tolerable",
        ),
        (
            "group_clash.toml",
            "group_clash.toml:4:9: group 'd' has the name of sensor 'd'",
        ),
    ];
    for (f, want) in cases {
        let p = data(&format!("bad/{f}"));
        for json in [false, true] {
            let mut args = vec!["analyze", p.to_str().unwrap()];
            if json {
                args.push("--json");
            }
            let out = run(&args);
            let err = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(2), "{f}: {err}");
            assert!(out.stdout.is_empty(), "{f}");
            assert!(err.contains(want), "{f}: '{err}' lacks '{want}'");
        }
    }
}
