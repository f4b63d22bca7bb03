//! Claims files and `redimu check`: every claim kind with a case that holds, one that
//! fails and, where the kind allows it, one that is conditional, each against a value
//! computed by hand (written beside the case); bad files refused with file, line and
//! column; the exit statuses; `proofs/tm296.toml` gives the ledger's verdicts.

use crate::mutation;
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

# e1, e1, e2, e3, e3.
[[array]]
id = "t5"
[array.inline]
sensor = [
  { name = "a", axis = ["1", "0", "0"] },
  { name = "b", axis = ["1", "0", "0"] },
  { name = "c", axis = ["0", "1", "0"] },
  { name = "d", axis = ["0", "0", "1"] },
  { name = "e", axis = ["0", "0", "1"] },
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

#[test]
fn relation_kinds() {
    // t4 = e1, e2, e3, e3: vᵀH = (v_a, v_b, v_c + v_d), so v = (0, 0, 1, −1) is a relation
    // and (1, 0, 0, 0) is not (vᵀH = (1, 0, 0)).
    case(
        r#"kind = "relation"
array = "t4"
relations = ["0", "0", "1", "-1"]"#,
        "holds",
    );
    case(
        r#"kind = "relation"
array = "t4"
relations = [["1", "0", "0", "0"]]"#,
        "fails",
    );
    case(
        r#"kind = "relation"
array = "t4"
valid = "never"
relations = [["1", "0", "0", "0"]]"#,
        "holds",
    );
    // Both at once: one holds, one does not.
    case(
        r#"kind = "relation"
array = "t4"
relations = [["0", "0", "1", "-1"], ["1", "0", "0", "0"]]"#,
        "conditional",
    );
    // fam: d = (cos 2α, √2sc, √2sc). v = (cos 2α, √2sc, √2sc, −1) gives vᵀH = 0 for every α;
    // v = (0, 1, 1, −√2) gives vᵀH = (−√2 cos 2α, 1 − 2sc, 1 − 2sc), zero only where
    // cos 2α = 0 and sin 2α = 1: α = 45°, u = 1/2.
    case(
        r#"kind = "relation"
array = "fam"
relations = ["c^2 - s^2", "sqrt(2)*s*c", "sqrt(2)*s*c", "-1"]"#,
        "holds",
    );
    let at45 = r#"kind = "relation"
array = "fam"
relations = ["0", "1", "1", "-sqrt(2)"]"#;
    case(at45, "conditional");
    case(&format!("{at45}\nvalid = \"at\"\nu = [\"1/2\"]"), "holds");
    case(&format!("{at45}\nvalid = \"at\"\nu = [\"1/3\"]"), "fails");
    case(&format!("{at45}\nvalid = \"never\""), "fails");
    // v = (1, 0, 0, −1): vᵀH = (1 − cos 2α, −√2sc, −√2sc) ≠ 0 since sc > 0.
    case(
        r#"kind = "relation"
array = "fam"
relations = ["1", "0", "0", "-1"]"#,
        "fails",
    );
    // The parity space of t4 is one-dimensional (n − rank H = 4 − 3), spanned by (0, 0, 1, −1).
    case(
        r#"kind = "parity_span"
array = "t4"
relations = [["0", "0", "2", "-2"]]"#,
        "holds",
    );
    case(
        r#"kind = "parity_span"
array = "fam"
relations = [["0", "1", "1", "-sqrt(2)"]]"#,
        "fails",
    );
    // A fault on a adds b·v_a = 0 to (0, 0, 1, −1): it moves nothing; a fault on c moves it.
    case(
        r#"kind = "moves"
array = "t4"
failed = ["a"]
moves = []
relations = [["0", "0", "1", "-1"]]"#,
        "holds",
    );
    case(
        r#"kind = "moves"
array = "t4"
failed = ["c"]
moves = []
relations = [["0", "0", "1", "-1"]]"#,
        "fails",
    );
}

#[test]
fn fdi_after_removal() {
    // t5 = e1, e1, e2, e3, e3 without a is t4 (b, c, d, e = e1, e2, e3, e3): its one
    // relation (0, 0, 1, −1) does not see a fault on b or c, so a further single fault
    // is not detected.
    let t5 = |detected: &str| {
        format!(
            r#"kind = "fdi"
array = "t5"
removed = ["a"]
k = 1
detected = "{detected}""#
        )
    };
    case(&t5("no"), "holds");
    case(&t5("yes"), "fails");
}

#[test]
fn bad_relation_claims_are_refused() {
    refused(
        r#"kind = "relation"
array = "t4"
relations = ["0", "1", "-1"]"#,
        &["3 coefficients", "4 sensors"],
    );
    refused(
        r#"kind = "relation"
array = "t4"
relations = ["s", "0", "0", "0"]"#,
        &["coefficient 's'"],
    );
    refused(
        r#"kind = "relation"
array = "t4"
relations = ["1/0", "0", "0", "0"]"#,
        &["coefficient '1/0'"],
    );
    // Values that parse but cannot be taken on the array: refused while reading.
    refused(
        r#"kind = "er2"
array = "t4"
m = 0
value = "s + 1""#,
        &["value 's + 1' on array 't4'", "t.toml:"],
    );
    refused(
        r#"kind = "er2"
array = "fam"
m = 0
value = "1/(s-s)""#,
        &["value '1/(s-s)' on array 'fam'"],
    );
    refused(
        r#"kind = "reliability"
array = "t4"
polynomial = "R^(1/2)""#,
        &["polynomial 'R^(1/2)'"],
    );
    refused(
        r#"kind = "relation"
array = "t4"
valid = "at"
relations = ["1", "0", "0", "0"]"#,
        &["needs an array that depends on α"],
    );
    refused(
        r#"kind = "moves"
array = "t4"
failed = ["a"]
moves = ["v9"]
relations = ["0", "0", "1", "-1"]"#,
        &["no relation named 'v9'"],
    );
}

/// The ids of §6 and the appendices that `proofs/tm296.toml` must state (docs/claims.md
/// says why the others are not stated).
const TM296_EXPRESSED: &[&str] = &[
    "err.eq57",
    "err.eq58",
    "err.eq59",
    "err.eq60",
    "err.eq61",
    "err.eq62",
    "err.table3.4S-1",
    "err.table3.4S-2",
    "err.table3.4S-3",
    "err.table3.5S",
    "err.table3.6S-two",
    "err.three-left",
    "app1.eq1-2",
    "app1.eq3",
    "app1.eq4-5",
    "app1.eq6-8",
    "app1.eq9-10",
];

#[test]
fn tm296_states_every_appendix_claim() {
    let c = redimu::claims::user::spec::parse_str(
        include_str!("../../proofs/tm296.toml"),
        "proofs/tm296.toml",
        Path::new("proofs"),
    )
    .unwrap();
    let ids: Vec<&str> = c.claims.iter().map(|c| c.id.as_str()).collect();
    let app2: Vec<String> = redimu::claims::ledger::CLAIMS
        .iter()
        .filter(|c| c.id.starts_with("app2."))
        .map(|c| c.id.to_string())
        .collect();
    assert!(app2.len() >= 30);
    for id in TM296_EXPRESSED.iter().map(|s| s.to_string()).chain(app2) {
        assert!(
            ids.contains(&id.as_str()),
            "{id} is not in proofs/tm296.toml"
        );
    }
}

/// `redimu check FILE --derive DIR`, then the independent checker on DIR: every
/// certificate accepted, the kinds beyond unit/gram present, every verdict it decides
/// equal to the file's.
fn derived_directory_checks(file: &str, stem: &str, kinds: &[&str]) -> usize {
    let dir = std::env::temp_dir().join(format!("redimu-derive-{stem}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = redimu(&["check", file, "--json", "--derive", dir.to_str().unwrap()]);
    assert!(
        matches!(out.status.code(), Some(0 | 3)),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let results: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let text = std::fs::read_to_string(dir.join(format!("{stem}.md"))).unwrap();
    for k in kinds {
        assert!(
            text.contains(&format!("\"kind\":\"{k}\"")),
            "{file}: no {k} certificate"
        );
    }
    let verdicts = redimu_check::check_dir(&dir).unwrap_or_else(|e| panic!("{file}: {e}"));
    for v in &verdicts {
        let id = v.id.strip_prefix(&format!("{stem}/")).expect("scoped id");
        let mine = results
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["id"] == id)
            .unwrap_or_else(|| panic!("{id} not in the file"));
        assert_eq!(mine["verdict"], v.verdict.as_str(), "{id}");
    }
    std::fs::remove_dir_all(&dir).ok();
    verdicts.len()
}

#[test]
fn the_checker_accepts_the_derived_directories() {
    let n = derived_directory_checks(
        "proofs/tm296.toml",
        "tm296",
        &["unit", "gram", "er2", "residual", "reliability", "verdict"],
    );
    assert!(n >= 30, "only {n} verdicts certified");
    derived_directory_checks(
        "proofs/literature.toml",
        "literature",
        &["unit", "gram", "er2"],
    );
}

/// A seeded xorshift, so that a failing mutation can be replayed from the seed printed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

/// One random edit of a claims file: a line deleted or doubled, a quoted value or a
/// number replaced by a hostile one, or a character replaced by TOML punctuation.
fn mutate(src: &str, rng: &mut Rng) -> String {
    const VALUES: &[&str] = &[
        "", "1 +", "7S", "nope", "(", "sqrt(-1)", "1/0", "s/0", "x", "9^99999", "u^-1", "at",
        "maybe", "er(99)", "0", "-1", "1e400",
    ];
    const NUMBERS: &[&str] = &[
        "-1",
        "0",
        "99",
        "4097",
        "18446744073709551615",
        "1.5",
        "\"3\"",
    ];
    const PUNCT: &[char] = &['[', ']', '{', '}', '"', '=', ',', '\n', '#', ' '];
    let lines: Vec<&str> = src.lines().collect();
    let i = rng.below(lines.len());
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    match rng.below(5) {
        0 => {
            out.remove(i);
        }
        1 => out.insert(i, lines[i].to_string()),
        2 => {
            let quoted: Vec<usize> = (0..out.len())
                .filter(|&k| mutation::is_quoted(&out[k]))
                .collect();
            let k = quoted[rng.below(quoted.len())];
            out[k] = mutation::with_quoted(&out[k], VALUES[rng.below(VALUES.len())]);
        }
        3 => {
            let numbered: Vec<usize> = (0..out.len())
                .filter(|&k| mutation::is_numbered(&out[k]))
                .collect();
            if let Some(&k) = numbered.get(rng.below(numbered.len().max(1))) {
                out[k] = mutation::with_number(&out[k], NUMBERS[rng.below(NUMBERS.len())]);
            }
        }
        _ => {
            let l: Vec<char> = out[i].chars().collect();
            if !l.is_empty() {
                let mut l = l;
                let j = rng.below(l.len());
                l[j] = PUNCT[rng.below(PUNCT.len())];
                out[i] = l.into_iter().collect();
            }
        }
    }
    out.join("\n") + "\n"
}

/// Seeded mutations of the committed claims files: never a panic, never an internal
/// error; a refused file is an input error that names the file and, for everything but
/// a file without claims, the line and column. The mutants of the small file of these
/// tests that are read are also decided (the committed files' mutants are only read: a
/// decision of them takes seconds).
#[test]
fn mutated_claims_files_are_refused_cleanly() {
    let seed = 0x5eed_c1a1_u64;
    eprintln!("mutation seed {seed:#x}");
    let mut rng = Rng(seed);
    let tm = include_str!("../../proofs/tm296.toml");
    let lit = include_str!("../../proofs/literature.toml");
    let mini = format!(
        "{ARRAYS}\n[[claim]]\nid = \"x\"\nstatement = \"s\"\nsource = \"t\"\nkind = \"relation\"\narray = \"fam\"\nvalid = \"at\"\nu = [\"1/2\"]\nrelations = [\"0\", \"1\", \"1\", \"-sqrt(2)\"]\n\n[[claim]]\nid = \"y\"\nstatement = \"s\"\nsource = \"t\"\nkind = \"fdi\"\narray = \"t4\"\nremoved = [\"d\"]\nk = 1\ndetected = \"no\"\n\n[[claim]]\nid = \"z\"\nstatement = \"s\"\nsource = \"t\"\nkind = \"er2\"\narray = \"t4\"\nm = 1\nop = \"<\"\nvalue = \"3\"\n"
    );
    let mut refused = 0;
    for round in 0..90 {
        let (name, src, decide) = match round % 3 {
            0 => ("proofs/tm296.toml", tm, false),
            1 => ("proofs/literature.toml", lit, false),
            _ => ("mini.toml", mini.as_str(), true),
        };
        let m = mutate(src, &mut rng);
        // The stage that refused: false while reading, true while deciding.
        let stage = std::cell::Cell::new(false);
        let got = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            let spec = redimu::claims::user::spec::parse_str(&m, name, Path::new("proofs"))?;
            stage.set(true);
            if decide {
                redimu::claims::user::check(spec).map(|_| ())
            } else {
                Ok(())
            }
        }));
        match got {
            Err(_) => panic!("round {round} (seed {seed:#x}): panic on\n{m}"),
            Ok(Ok(())) => {}
            Ok(Err(Error::Input(msg))) => {
                refused += 1;
                assert!(msg.starts_with(name), "round {round}: {msg}");
                let rest = &msg[name.len()..];
                let located = rest
                    .strip_prefix(':')
                    .and_then(|r| r.split_once(':'))
                    .is_some_and(|(l, r)| {
                        l.parse::<usize>().is_ok()
                            && r.split_once(':')
                                .is_some_and(|(c, _)| c.parse::<usize>().is_ok())
                    });
                assert!(
                    located || msg.contains("no [[claim]]"),
                    "round {round} (read: {}): no line and column in {msg}",
                    !stage.get()
                );
            }
            Ok(Err(e)) => panic!("round {round}: not an input error: {e}\n{m}"),
        }
    }
    assert!(refused >= 20, "only {refused} of 90 mutants refused");
}

#[test]
fn et2_fails_and_conditional_and_all_conditional() {
    // fam without a: E_T² = 2 + (1 + 4u(1 − u))/(1 − 2u)² (9 at u = 1/4 by hand), > 3 on
    // (0, 1) but the pole: "< 3" nowhere. E_T² − 4 = (−1 + 12u − 12u²)/(1 − 2u)², positive
    // only between the roots (1 ± √(2/3))/2 ≈ 0.092, 0.908: "> 4" on some pieces only.
    case(
        r#"kind = "et2"
array = "fam"
failed = ["a"]
op = "<"
value = "3""#,
        "fails",
    );
    case(
        r#"kind = "et2"
array = "fam"
failed = ["a"]
op = ">"
value = "4""#,
        "conditional",
    );
    // A part that holds (t4's parity dimension 1) and one that is conditional (fam loses
    // rank without a at α = 45°, cases above).
    case(
        r#"kind = "all"
parts = [
  { kind = "parity_dimension", array = "t4", value = "1" },
  { kind = "tolerates", array = "fam", k = 1 },
]"#,
        "conditional",
    );
}

/// A family whose E_R² has coefficients in Q(√2) (tests/data/tower_family.toml): an `er2`
/// claim about it is refused with the reason (exit 2), never decided as "undefined"
/// (before, it read as a set that never spans and failed).
#[test]
fn er2_claim_over_tower_coefficients_is_refused_not_failed() {
    let src = r#"
[[array]]
id = "pyr"
[array.inline]
sensor = [
  { name = "a", axis = ["s", "0", "c"] },
  { name = "b", axis = ["-s", "0", "c"] },
  { name = "c", axis = ["0", "s", "c"] },
  { name = "d", axis = ["0", "-s", "c"] },
  { name = "e", axis = ["1", "1+sqrt(2)", "1"] },
]

[[claim]]
id = "x"
statement = "s"
source = "test"
kind = "er2"
array = "pyr"
m = 0
value = "1"
"#;
    match check_str(src, "t.toml", Path::new(".")) {
        Err(Error::Input(m)) => {
            assert!(m.starts_with("t.toml: claim 'x'"), "{m}");
            assert!(m.contains("coefficients beyond Q"), "{m}");
        }
        Err(e) => panic!("not an input error: {e}"),
        Ok(c) => panic!("decided: {:?}", c.results[0].verdict),
    }
}
