//! The independent checker `redimu-check` (proofs/checker): it accepts every
//! certificate of the committed `proofs/` and of the documents `redimu derive`
//! writes now, its verdicts equal the ledger's, it shares no code with the
//! engine, and a seeded harness of tampered certificates is all rejected.

use redimu::claims::registry::verify;
use std::collections::HashMap;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn the_committed_proofs_check_and_agree_with_the_ledger() {
    let verdicts =
        redimu_check::check_dir(&root().join("proofs")).unwrap_or_else(|e| panic!("{e}"));
    let ledger: HashMap<String, String> = verify(None)
        .unwrap()
        .into_iter()
        .map(|r| (r.id.clone(), r.verdict.as_str().to_string()))
        .collect();
    assert!(
        verdicts.len() >= 13,
        "only {} claims covered",
        verdicts.len()
    );
    for v in &verdicts {
        assert!(v.certified);
        assert_eq!(
            ledger.get(&v.id).map(String::as_str),
            Some(v.verdict.as_str()),
            "the checker decides {} differently from the ledger",
            v.id
        );
    }
}

#[test]
fn the_documents_derived_now_check() {
    let mut certs = Vec::new();
    for (name, text) in redimu::outputs::derive::documents().unwrap() {
        certs.extend(redimu_check::parse_text(&name, &text).unwrap());
    }
    assert!(certs.len() > 250, "only {} certificates", certs.len());
    redimu_check::check_certs(&certs).unwrap_or_else(|f| panic!("{f}"));
}

#[test]
fn the_checker_uses_no_code_of_the_engine() {
    let dir = root().join("proofs/checker");
    let mut files = vec![dir.join("Cargo.toml")];
    for e in std::fs::read_dir(dir.join("src")).unwrap() {
        files.push(e.unwrap().path());
    }
    assert!(files.len() >= 7);
    for f in files {
        let text = std::fs::read_to_string(&f).unwrap();
        for bad in [
            "redimu::",
            "use redimu",
            "extern crate redimu",
            "path = \"../",
            "path = \"../..",
        ] {
            assert!(
                !text.contains(bad),
                "{} mentions the engine: {bad}",
                f.display()
            );
        }
    }
    let manifest = std::fs::read_to_string(root().join("proofs/checker/Cargo.toml")).unwrap();
    let deps = manifest.split("[dependencies]").nth(1).unwrap();
    for line in deps.lines().filter(|l| l.contains('=')) {
        let name = line.split('=').next().unwrap().trim();
        assert!(
            [
                "num-bigint",
                "num-rational",
                "num-integer",
                "num-traits",
                "serde_json"
            ]
            .contains(&name),
            "unexpected dependency {name}"
        );
    }
}

#[test]
fn a_first_failure_names_file_line_and_id() {
    let text = "x\n```certificate\n{\"kind\":\"axes\",\"id\":\"axes:T\",\"rests_on\":[],\"system\":\"T\",\"sensors\":[\"a\",\"b\",\"c\"],\"rows\":[[\"1\",\"0\",\"0\"],[\"0\",\"1\",\"0\"],[\"0\",\"0\",\"2\"]]}\n```\n\n```certificate\n{\"kind\":\"unit\",\"id\":\"unit:T\",\"rests_on\":[\"axes:T\"],\"system\":\"T\"}\n```\n";
    let certs = redimu_check::parse_text("t.md", text).unwrap();
    let f = redimu_check::check_certs(&certs).unwrap_err();
    assert_eq!(
        (f.file.as_str(), f.line, f.id.as_str()),
        ("t.md", 6, "unit:T")
    );
    assert!(f.what.contains("axis 3"), "{}", f.what);
    // a link to nothing is rejected
    let text2 = text.replace("\"rests_on\":[\"axes:T\"]", "\"rests_on\":[\"axes:U\"]");
    let f =
        redimu_check::check_certs(&redimu_check::parse_text("t.md", &text2).unwrap()).unwrap_err();
    assert!(f.what.contains("not certified"), "{}", f.what);
}

#[test]
fn every_tamper_of_the_seeded_harness_is_rejected() {
    let certs = redimu_check::read_dir(&root().join("proofs")).unwrap();
    let (n, rejected, survivors) = redimu_check::tamper::run(&certs, 400, 11);
    println!("{n} tampers, {rejected} rejected");
    assert_eq!(n, 400);
    assert!(survivors.is_empty(), "accepted: {survivors:?}");
}

#[test]
fn the_trusted_base_line_count_in_the_checker_readme_is_current() {
    // every source of the checker but the tamper harness
    let src = root().join("proofs/checker/src");
    // every source but the tamper harness
    let lines: usize = std::fs::read_dir(&src)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "rs"))
        .filter(|p| !p.ends_with("tamper.rs"))
        .map(|p| std::fs::read_to_string(p).unwrap().lines().count())
        .sum();
    let readme = std::fs::read_to_string(root().join("proofs/checker/README.md")).unwrap();
    assert!(
        readme.contains(&format!("{lines} lines in all")),
        "proofs/checker/README.md should state {lines} lines"
    );
}

#[test]
fn the_checker_decides_every_claim_of_the_ledger() {
    let verdicts = redimu_check::check_dir(&root().join("proofs")).unwrap();
    let decided: Vec<&str> = verdicts.iter().map(|v| v.id.as_str()).collect();
    let missing: Vec<String> = verify(None)
        .unwrap()
        .into_iter()
        .map(|r| r.id)
        .filter(|id| !decided.contains(&id.as_str()))
        .collect();
    assert!(missing.is_empty(), "claims not decided: {missing:?}");
    assert_eq!(decided.len(), 87);
}

/// The certificates of `proofs/` with one leaf of certificate `id` replaced.
fn with_leaf(
    id: &str,
    path: &[serde_json::Value],
    value: serde_json::Value,
) -> Vec<redimu_check::Cert> {
    let mut all = redimu_check::read_dir(&root().join("proofs")).unwrap();
    let i = all.iter().position(|c| c.v["id"] == id).unwrap();
    let leaf = path.iter().fold(&mut all[i].v, |v, p| match p {
        serde_json::Value::String(k) => &mut v[k.as_str()],
        p => &mut v[p.as_u64().unwrap() as usize],
    });
    *leaf = value;
    all
}

/// The roots of the paper's arrays are what §3 states; the checker builds H
/// from them. A changed stated expression, a constant of β = 72° changed, a
/// silent component that unit length cannot fix, a broken eq (12) and a
/// wrong list of solved components are each rejected, naming the certificate.
#[test]
fn a_changed_stated_root_is_rejected() {
    use serde_json::json;
    let stated = |i: u64, k: u64| [json!("stated"), i.into(), k.into()];
    let cases: Vec<(Vec<redimu_check::Cert>, &str, &str)> = vec![
        // 5S sensor a: x1 = s (eq 14) becomes s·cb: unit length fails downstream
        (
            with_leaf(
                "axes:5S",
                &[stated(0, 0).to_vec(), vec![json!("expr")]].concat(),
                json!("s*cb"),
            ),
            "",
            "",
        ),
        // sin β taken negative: not sin 72°
        (
            with_leaf(
                "axes:5S",
                &[json!("constants"), 1.into(), json!("value")],
                json!("-sqrt((5+sqrt(5))/8)"),
            ),
            "axes:5S",
            "sb is not sin β",
        ),
        // sensor a's x1 made silent: 1 − c² ≠ 0 cannot fix two components
        (
            with_leaf("axes:5S", &stated(0, 0), json!(null)),
            "axes:5S",
            "not fixed by unit length",
        ),
        // eq (12) with the pair (a, c): a·c ≠ a·b
        (
            with_leaf(
                "axes:5S",
                &[json!("equal_dots"), json!("pairs"), 0.into(), 1.into()],
                json!("c"),
            ),
            "axes:5S",
            "equal dot products",
        ),
        // the x2 component of a in 4S-2 is solved, not given
        (
            with_leaf("unit:4S-2", &[json!("solved")], json!([])),
            "unit:4S-2",
            "unit length solves",
        ),
    ];
    for (k, (certs, id, what)) in cases.into_iter().enumerate() {
        let f = redimu_check::check_certs(&certs).expect_err(&format!("case {k} accepted"));
        if !id.is_empty() {
            assert_eq!(f.id, id, "case {k}: {f}");
            assert!(f.what.contains(what), "case {k}: {f}");
        }
    }
}

/// `app2.5S-beta` is decided from the stated 5S components with β as a
/// parameter: the common zeros of each relation's conditions are exactly
/// sin²(β/2) = (5 − √5)/8; printed as β = 60°, the rule says `fails`.
#[test]
fn the_beta_rule_finds_72_degrees_and_no_other() {
    let certs = redimu_check::read_dir(&root().join("proofs")).unwrap();
    let beta = certs.iter().find(|c| c.v["id"] == "beta:5S").unwrap();
    for r in beta.v["relations"].as_array().unwrap() {
        assert_eq!(r["zeros"], serde_json::json!(["5/8 - 1/8*sqrt(5)"]), "{r}");
    }
    let mut all = with_leaf(
        "paper:app2.5S-beta",
        &[serde_json::json!("degrees")],
        "60".into(),
    );
    let f = redimu_check::check_certs(&all).unwrap_err();
    assert_eq!(f.id, "claim:app2.5S-beta", "{f}");
    assert!(f.what.contains("is 'fails' by the rule"), "{f}");
    let k = all
        .iter()
        .position(|c| c.v["id"] == "claim:app2.5S-beta")
        .unwrap();
    all[k].v["verdict"] = "fails".into();
    let v = redimu_check::check_certs(&all).unwrap();
    assert_eq!(
        v.iter().find(|v| v.id == "app2.5S-beta").unwrap().verdict,
        "fails"
    );
    // a listed zero moved to the conjugate (5 + √5)/8 (β = 144°) is rejected
    let moved = with_leaf(
        "beta:5S",
        &[
            serde_json::json!("relations"),
            0.into(),
            serde_json::json!("zeros"),
            0.into(),
        ],
        "5/8 + 1/8*sqrt(5)".into(),
    );
    assert_eq!(redimu_check::check_certs(&moved).unwrap_err().id, "beta:5S");
}

#[test]
fn the_coverage_in_proofs_readme_is_what_the_checker_decides() {
    let verdicts = redimu_check::check_dir(&root().join("proofs")).unwrap();
    let readme = std::fs::read_to_string(root().join("proofs/README.md")).unwrap();
    let marked: Vec<&str> = readme
        .lines()
        .filter(|l| l.contains("| yes |"))
        .filter_map(|l| l.split('`').nth(1))
        .collect();
    let mut decided: Vec<&str> = verdicts.iter().map(|v| v.id.as_str()).collect();
    decided.sort();
    let mut marked_sorted = marked.clone();
    marked_sorted.sort();
    assert_eq!(decided, marked_sorted);
}

/// 6S loses rank at u = 1/2 after a, c, e fail, not after a, c, f: their
/// det G = A ± D·s·c have the same norm A² − D²u(1 − u), and only the sign
/// of A·D at its root (a Sturm–Tarski query) tells them apart. A zero
/// dropped, or moved to the conjugate set, is rejected.
#[test]
fn a_rank_zero_dropped_or_moved_to_the_conjugate_set_is_rejected() {
    let certs = redimu_check::read_dir(&root().join("proofs")).unwrap();
    let i = certs.iter().position(|c| c.v["id"] == "rank:6S").unwrap();
    let set = |failed: &[&str]| {
        certs[i].v["sets"]
            .as_array()
            .unwrap()
            .iter()
            .position(|s| s["failed"] == serde_json::json!(failed))
            .unwrap()
    };
    let (ace, acf) = (set(&["a", "c", "e"]), set(&["a", "c", "f"]));
    assert_eq!(certs[i].v["sets"][ace]["zeros"], serde_json::json!(["1/2"]));
    assert_eq!(certs[i].v["sets"][acf]["zeros"], serde_json::json!([]));
    let mut dropped = certs.clone();
    dropped[i].v["sets"][ace]["zeros"] = serde_json::json!([]);
    let f = redimu_check::check_certs(&dropped).unwrap_err();
    assert_eq!(f.id, "rank:6S");
    assert!(f.what.contains("not every zero"), "{}", f.what);
    let mut moved = dropped.clone();
    moved[i].v["sets"][acf]["zeros"] = serde_json::json!(["1/2"]);
    assert_eq!(redimu_check::check_certs(&moved).unwrap_err().id, "rank:6S");
    let mut conjugate_only = certs.clone();
    conjugate_only[i].v["sets"][acf]["zeros"] = serde_json::json!(["1/2"]);
    let f = redimu_check::check_certs(&conjugate_only).unwrap_err();
    assert!(f.what.contains("det G ≠ 0 at a listed zero"), "{}", f.what);
}

/// The rules of §3–§5 and Appendix 1 can fail: a printed root changed to a
/// false statement gives `fails` by the checker's own rule (and the
/// certificate that still says `holds` is rejected).
#[test]
fn a_false_printed_root_makes_the_rule_say_fails() {
    let certs = redimu_check::read_dir(&root().join("proofs")).unwrap();
    let cases: &[(&str, &[serde_json::Value], &str, &str)] = &[
        (
            "paper:table1.P2",
            &[serde_json::json!("expr")],
            "R^3*(4-2*R)",
            "rel.table1.P2",
        ),
        (
            "paper:table2.4S-1",
            &[serde_json::json!("rows"), 3.into(), 2.into()],
            "s",
            "geom.table2.4S-1",
        ),
        (
            "paper:app1.eq3",
            &[
                serde_json::json!("values"),
                0.into(),
                serde_json::json!("squared"),
            ],
            "3",
            "app1.eq3",
        ),
        (
            "paper:eq37",
            &[
                serde_json::json!("counts"),
                0.into(),
                serde_json::json!("sets"),
                0.into(),
            ],
            "5",
            "tm.eq37",
        ),
        (
            "paper:eq27",
            &[
                serde_json::json!("cases"),
                4.into(),
                serde_json::json!("expr"),
            ],
            "R^3 + 2*R^2*(1-R)",
            "rel.eq27",
        ),
    ];
    for (id, path, value, claim) in cases {
        let mut all = certs.clone();
        let i = all.iter().position(|c| c.v["id"] == *id).unwrap();
        let leaf = path.iter().fold(&mut all[i].v, |v, p| match p {
            serde_json::Value::String(k) => &mut v[k.as_str()],
            p => &mut v[p.as_u64().unwrap() as usize],
        });
        assert!(leaf.is_string(), "{id}: {path:?}");
        *leaf = serde_json::json!(value);
        let f = redimu_check::check_certs(&all).unwrap_err();
        assert_eq!(f.id, format!("claim:{claim}"), "{}", f.what);
        assert!(f.what.contains("is 'fails' by the rule"), "{}", f.what);
        let k = all
            .iter()
            .position(|c| c.v["id"] == format!("claim:{claim}"))
            .unwrap();
        all[k].v["verdict"] = serde_json::json!("fails");
        let verdicts = redimu_check::check_certs(&all).unwrap();
        let v = verdicts.iter().find(|v| v.id == *claim).unwrap();
        assert_eq!(v.verdict, "fails", "{claim}");
    }
}
