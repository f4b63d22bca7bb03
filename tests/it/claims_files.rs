//! Claims files and `redimu check`: every claim kind with a case that holds, one that
//! fails and, where the kind allows it, one that is conditional, each against a value
//! computed by hand (written beside the case); bad files refused with file, line and
//! column; the exit statuses; `proofs/tm296.toml` gives the ledger's verdicts.

use redimu::claims::user::check_str;
use redimu::error::Error;
use std::path::Path;
use std::process::Command;

/// The arrays the cases use.
const ARRAYS: &str = r#"
# e1, e2, e3, e3: G = diag(1, 1, 2).
[[array]]
id = "t4"
[array.inline]
sensor = [
  { name = "a", axis = ["1", "0", "0"] },
  { name = "b", axis = ["0", "1", "0"] },
  { name = "c", axis = ["0", "0", "1"] },
  { name = "d", axis = ["0", "0", "1"] },
]

# e1, e2, e3 and d = (cos 2α, √2 sc, √2 sc), a unit axis for every α.
[[array]]
id = "fam"
[array.inline]
sensor = [
  { name = "a", axis = ["1", "0", "0"] },
  { name = "b", axis = ["0", "1", "0"] },
  { name = "c", axis = ["0", "0", "1"] },
  { name = "d", axis = ["c^2 - s^2", "sqrt(2)*s*c", "sqrt(2)*s*c"] },
]

[[array]]
id = "tetra"
[array.inline]
[[array.inline.solid]]
kind = "tetrahedron"

[[array]]
id = "dodeca"
[array.inline]
[[array.inline.solid]]
kind = "dodecahedron"

[[array]]
id = "4S-1"
system = "4S-1"

[[array]]
id = "6S"
system = "6S"
"#;

/// The verdict of one claim (TOML fields after `kind`), with the arrays above.
fn verdict(fields: &str) -> String {
    let src = format!(
        "{ARRAYS}\n[[claim]]\nid = \"x\"\nstatement = \"s\"\nsource = \"test\"\n{fields}\n"
    );
    let c = check_str(&src, "t.toml", Path::new(".")).unwrap_or_else(|e| panic!("{fields}: {e}"));
    c.results[0].verdict.as_str().to_string()
}

fn case(fields: &str, want: &str) {
    assert_eq!(verdict(fields), want, "{fields}");
}

#[test]
fn er2_fixed_and_family() {
    // t4: E_R(4,0)² = tr diag(1, 1, 1/2) = 5/2.
    case(
        r#"kind = "er2"
array = "t4"
m = 0
value = "5/2""#,
        "holds",
    );
    case(
        r#"kind = "er2"
array = "t4"
m = 0
value = "3""#,
        "fails",
    );
    case(
        r#"kind = "er2"
array = "t4"
m = 0
op = "<"
value = "3""#,
        "holds",
    );
    // 4S-1: E_R(4,1)² = (3 + 4/u + 1/(1−u))/2 (eq 58), and E_R² − 6 = (3u − 2)²/(2u(1 − u)):
    // ≥ 6 everywhere, > 6 except at u = 2/3, < 6 nowhere.
    case(
        r#"kind = "er2"
array = "4S-1"
m = 1
value = "(3 + 4/u + 1/(1-u))/2""#,
        "holds",
    );
    case(
        r#"kind = "er2"
array = "4S-1"
m = 1
op = ">="
value = "6""#,
        "holds",
    );
    case(
        r#"kind = "er2"
array = "4S-1"
m = 1
op = ">"
value = "6""#,
        "conditional",
    );
    case(
        r#"kind = "er2"
array = "4S-1"
m = 1
op = "<"
value = "6""#,
        "fails",
    );
    // ... and its minimum is 6 (at u = 2/3).
    case(
        r#"kind = "er2"
array = "4S-1"
m = 1
at = "minimiser"
value = "6""#,
        "holds",
    );
    case(
        r#"kind = "er2"
array = "4S-1"
m = 1
at = "minimiser"
value = "5""#,
        "fails",
    );
}

#[test]
fn et2_and_ex2() {
    // t4 without d: e1, e2, e3, E_T² = 3; with d, E_x3² = 1/2.
    case(
        r#"kind = "et2"
array = "t4"
failed = ["d"]
value = "3""#,
        "holds",
    );
    case(
        r#"kind = "ex2"
array = "t4"
k = 3
value = "1/2""#,
        "holds",
    );
    case(
        r#"kind = "ex2"
array = "t4"
k = 3
value = "1""#,
        "fails",
    );
    // fam without a: b, c, d; det = cos 2α, E_T² = 1 + 1 + (1 + 4s²c²)/cos²2α ≥ 3, = 3 only at u = 0, 1:
    // E_T² = 2 + (1 + 4u(1−u))/(1 − 2u)², which is > 3 for every u in (0, 1) but 1/2 (a pole).
    case(
        r#"kind = "et2"
array = "fam"
failed = ["a"]
op = ">"
value = "3""#,
        "holds",
    );
}

#[test]
fn minimisers() {
    // E_R(4,1)² of 4S-1 (eq 58): 4/u + 1/(1−u) is least at √4/√1 = 2, u = 2/3 (Table 3).
    case(
        r#"kind = "minimisers"
array = "4S-1"
m = 1
count = 1
u = ["2/3"]"#,
        "holds",
    );
    case(
        r#"kind = "minimisers"
array = "4S-1"
m = 1
u = ["1/2"]"#,
        "fails",
    );
}

#[test]
fn tolerates() {
    // t4 without a: e2, e3, e3 span a plane only.
    case(
        r#"kind = "tolerates"
array = "t4"
k = 1"#,
        "fails",
    );
    // tetrahedron: any three face normals are independent.
    case(
        r#"kind = "tolerates"
array = "tetra"
k = 1"#,
        "holds",
    );
    // fam without a: det [b; c; d] = cos 2α = 0 at α = 45°.
    case(
        r#"kind = "tolerates"
array = "fam"
k = 1"#,
        "conditional",
    );
}

#[test]
fn reliability() {
    // t4 works with all four, or without c, or without d: R⁴ + 2R³(1 − R) = 2R³ − R⁴;
    // MTTF = ∫ 2e^{−3t} − e^{−4t} dt = 2/3 − 1/4 = 5/12.
    case(
        r#"kind = "reliability"
array = "t4"
polynomial = "2*R^3 - R^4"
mttf = "5/12""#,
        "holds",
    );
    case(
        r#"kind = "reliability"
array = "t4"
polynomial = "R^3""#,
        "fails",
    );
    // fam tolerates any one failure but at α = 45°: 4R³ − 3R⁴ except there.
    case(
        r#"kind = "reliability"
array = "fam"
polynomial = "4*R^3 - 3*R^4""#,
        "conditional",
    );
}

#[test]
fn parity_dimension_and_fdi() {
    case(
        r#"kind = "parity_dimension"
array = "t4"
value = "1""#,
        "holds",
    );
    case(
        r#"kind = "parity_dimension"
array = "t4"
value = "2""#,
        "fails",
    );
    // t4: V = (0, 0, 1, −1)/√2: a fault on a or b moves nothing.
    case(
        r#"kind = "fdi"
array = "t4"
k = 1
detected = "no""#,
        "holds",
    );
    case(
        r#"kind = "fdi"
array = "t4"
k = 1
detected = "yes""#,
        "fails",
    );
    // 6S, two faults: the disjoint pairs confuse faults on an exact line (the ledger's
    // app2.fdi.6S evidence), so "isolated yes" is conditional.
    case(
        r#"kind = "fdi"
array = "6S"
k = 2
isolated = "yes""#,
        "conditional",
    );
}

#[test]
fn bound() {
    // 5/2 ≥ 9/4 for t4; the tetrahedron is tight: E_R(4,0)² = 3/(4/3) = 9/4.
    case(
        r#"kind = "bound"
array = "t4"
m = 0"#,
        "holds",
    );
    case(
        r#"kind = "bound"
array = "t4"
m = 0
op = "=""#,
        "fails",
    );
    case(
        r#"kind = "bound"
array = "tetra"
m = 0
op = "=""#,
        "holds",
    );
}

#[test]
fn optimal_and_lower_bound() {
    // The tetrahedron attains 9/4 = 9/n: proved optimal.
    case(
        r#"kind = "optimal"
array = "tetra"
objective = "er(0)"
starts = 4"#,
        "holds",
    );
    // t4 (5/2) is beaten by any tight frame (9/4): the search finds one, checked exactly.
    case(
        r#"kind = "optimal"
array = "t4"
objective = "er(0)"
starts = 4"#,
        "fails",
    );
    // The dodecahedron's E_R(6,1)² = 9·4/(6·3) = 2: no bound proves it least.
    case(
        r#"kind = "optimal"
array = "dodeca"
objective = "er(1)"
starts = 4"#,
        "conditional",
    );
    // For n = 4 the tetrahedron has E_R(4,1)² = 9·2/(4·1) = 9/2 < 5.
    case(
        r#"kind = "lower_bound"
m = 1
n = [4]
value = "5"
starts = 4"#,
        "fails",
    );
    case(
        r#"kind = "lower_bound"
m = 1
n = [4]
value = "9*(n-2)/(n*(n-3))"
starts = 4"#,
        "conditional",
    );
}

#[test]
fn lemmas_and_all() {
    case(
        r#"kind = "lemma"
lemma = "trace-bound"
arrays = ["t4", "tetra", "4S-1"]"#,
        "holds",
    );
    case(
        r#"kind = "lemma"
lemma = "six-double"
arrays = ["6S", "dodeca"]"#,
        "holds",
    );
    case(
        r#"kind = "all"
array = "t4"
parts = [
  { kind = "parity_dimension", value = "1" },
  { kind = "er2", m = 0, value = "3" },
]"#,
        "fails",
    );
    case(
        r#"kind = "all"
array = "t4"
parts = [
  { kind = "parity_dimension", value = "1" },
  { kind = "er2", m = 0, value = "5/2" },
]"#,
        "holds",
    );
}

fn refused(fields: &str, want: &[&str]) {
    let src = format!(
        "{ARRAYS}\n[[claim]]\nid = \"x\"\nstatement = \"s\"\nsource = \"test\"\n{fields}\n"
    );
    match check_str(&src, "t.toml", Path::new(".")) {
        Err(Error::Input(m)) => {
            assert!(m.starts_with("t.toml:"), "{m}");
            for w in want {
                assert!(m.contains(w), "{m} lacks {w}");
            }
        }
        Err(e) => panic!("{fields}: not an input error: {e}"),
        Ok(_) => panic!("{fields}: accepted"),
    }
}

#[test]
fn bad_files_are_refused_with_line_and_column() {
    // The kind's line: ARRAYS, then [[claim]], id, statement, source.
    let line = format!("{ARRAYS}\n").matches('\n').count() + 5;
    refused(
        r#"kind = "wobble""#,
        &["unknown kind 'wobble'", &format!("t.toml:{line}:8:")],
    );
    refused(
        r#"kind = "er2"
array = "nope"
m = 0
value = "1""#,
        &["no array 'nope'"],
    );
    refused(
        r#"kind = "er2"
array = "t4"
m = 2
value = "1""#,
        &["m = 2 out of range"],
    );
    refused(
        r#"kind = "er2"
array = "t4"
m = 0
value = "1 +""#,
        &["does not parse"],
    );
    refused(
        r#"kind = "lower_bound"
m = 1
value = "1""#,
        &["cannot be decided by search"],
    );
    refused(
        r#"kind = "fdi"
array = "t4"
k = 1
detected = "maybe""#,
        &["one of yes, no, conditional"],
    );
    refused(
        r#"kind = "optimal"
array = "4S-1"
objective = "er(0)""#,
        &["depends on α"],
    );
    let sys = "[[array]]\nid = \"z\"\nsystem = \"7S\"\n[[claim]]\nid = \"x\"\nstatement = \"s\"\nsource = \"s\"\nkind = \"tolerates\"\narray = \"z\"\nk = 1\n";
    match check_str(sys, "t.toml", Path::new(".")) {
        Err(Error::Input(m)) => assert!(
            m.contains("t.toml:3:") && m.contains("unknown system '7S'"),
            "{m}"
        ),
        other => panic!("{other:?}"),
    }
}

fn redimu(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run redimu")
}

#[test]
fn exit_statuses_and_json() {
    let dir = std::env::temp_dir().join(format!("redimu-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let write = |name: &str, claim: &str| {
        let p = dir.join(name);
        std::fs::write(
            &p,
            format!(
                "{ARRAYS}\n[[claim]]\nid = \"x\"\nstatement = \"s\"\nsource = \"s\"\n{claim}\n"
            ),
        )
        .unwrap();
        p
    };
    let good = write(
        "good.toml",
        "kind = \"parity_dimension\"\narray = \"t4\"\nvalue = \"1\"",
    );
    let out = redimu(&[
        "check",
        good.to_str().unwrap(),
        "--json",
        "--derive",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for k in ["id", "verdict", "summary", "evidence"] {
        assert!(v[0].get(k).is_some(), "no {k}");
    }
    let doc = std::fs::read_to_string(dir.join("good.md")).unwrap();
    assert!(doc.contains("```certificate") && doc.contains("### `x`"));
    let failing = write(
        "failing.toml",
        "kind = \"parity_dimension\"\narray = \"t4\"\nvalue = \"2\"",
    );
    assert_eq!(
        redimu(&["check", failing.to_str().unwrap()]).status.code(),
        Some(3)
    );
    let bad = write("bad.toml", "kind = \"nope\"");
    let out = redimu(&["check", bad.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("unknown kind"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn tm296_file_gives_the_ledgers_verdicts() {
    let c = check_str(
        include_str!("../../proofs/tm296.toml"),
        "proofs/tm296.toml",
        Path::new("proofs"),
    )
    .unwrap();
    let ledger = redimu::claims::registry::verify(None).unwrap();
    assert!(c.results.len() >= 25);
    for r in &c.results {
        let l = ledger
            .iter()
            .find(|x| x.id == r.id)
            .unwrap_or_else(|| panic!("{} is not a ledger id", r.id));
        assert_eq!(
            r.verdict, l.verdict,
            "{}: file {} ledger {}",
            r.id, r.summary, l.summary
        );
    }
}

#[test]
fn literature_states_all_nine() {
    let c = redimu::outputs::derive::literature().unwrap();
    let ids: Vec<&str> = c.results.iter().map(|r| r.id.as_str()).collect();
    for id in [
        "lit.pejsa.bound",
        "lit.shim-yang.thm1",
        "lit.shim-yang.platonic6",
        "lit.shim-yang.platonic10",
        "lit.yang-shim.six-double",
        "lit.yang-shim.seven-double",
        "lit.jafari.detect4",
        "lit.jafari.isolate5",
        "lit.tight-frame.one-failure",
    ] {
        assert!(ids.contains(&id), "{id} missing");
    }
    // A verdict that is not proved must say so.
    for r in &c.results {
        if r.method.as_str() == "sampled" {
            assert!(r.evidence.to_string().contains("not proved"), "{}", r.id);
        }
    }
}
