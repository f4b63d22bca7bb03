//! The command-line contract (`cli-contract.md`), checked on the built
//! binary: the commands, their JSON, read-back of every exact string, and
//! the exit status of bad usage.

use crate::bin::{json, ok, usage_error};
use redimu::algebra::expr::eval_ratfunc_q;
use redimu::algebra::{parse, parse_real_alg, RealAlg};
use redimu::analyses::accuracy_report::accuracy;
use redimu::array::system;
use redimu::array::systems::SYSTEM_NAMES;
use redimu::claims::ledger::CLAIMS;
use serde_json::Value;
use std::cmp::Ordering;

fn s<'a>(v: &'a Value, key: &str) -> &'a str {
    v[key]
        .as_str()
        .unwrap_or_else(|| panic!("{key} is not a string in {v}"))
}

fn real(text: &str) -> RealAlg {
    parse_real_alg(text).unwrap_or_else(|e| panic!("'{text}' does not parse back: {e}"))
}

#[test]
fn no_arguments_is_verify_and_verify_json_has_every_claim() {
    let bare = ok(&[]);
    assert_eq!(bare, ok(&["verify"]));
    let v = json(&["verify", "--json"]);
    let rows = v.as_array().expect("an array");
    let ids: Vec<&str> = rows.iter().map(|r| s(r, "id")).collect();
    let want: Vec<&str> = CLAIMS.iter().map(|c| c.id).collect();
    assert_eq!(want.len(), 87);
    assert_eq!(ids, want);
    for r in rows {
        assert!(
            matches!(s(r, "verdict"), "holds" | "fails" | "conditional"),
            "{r}"
        );
        assert!(
            matches!(s(r, "method"), "exact" | "exact+float" | "sampled"),
            "{r}"
        );
        assert!(!s(r, "summary").is_empty());
        assert!(r["evidence"].is_object(), "{}", r["id"]);
        // the text lists the same verdict
        let line = bare
            .lines()
            .find(|l| l.split_whitespace().next() == Some(s(r, "id")))
            .unwrap_or_else(|| panic!("{} is not in the text", r["id"]));
        assert_eq!(line.split_whitespace().nth(1), Some(s(r, "verdict")));
    }
}

#[test]
fn verify_only_gives_exactly_the_prefix() {
    let v = json(&["verify", "--json", "--only", "err.table3"]);
    let ids: Vec<&str> = v.as_array().unwrap().iter().map(|r| s(r, "id")).collect();
    let want: Vec<&str> = CLAIMS
        .iter()
        .map(|c| c.id)
        .filter(|id| id.starts_with("err.table3"))
        .collect();
    assert_eq!(want.len(), 7);
    assert_eq!(ids, want);
    let text = ok(&["verify", "--only", "err.table3"]);
    for id in want {
        assert!(text.contains(id), "{id}");
    }
    assert!(!text.contains("err.eq58"));
}

#[test]
fn accuracy_json_of_6s() {
    let v = json(&["accuracy", "6S", "--json"]);
    assert_eq!(s(&v, "system"), "6S");
    assert_eq!(v["n"], 6);
    let rows = v["by_failures"].as_array().unwrap();
    assert_eq!(rows.len(), 4);
    for (m, r) in rows.iter().enumerate() {
        assert_eq!(r["m"], m);
        for key in [
            "er2",
            "minimizers",
            "min_er",
            "min_er_f64",
            "singular_alpha_deg",
        ] {
            assert!(r.get(key).is_some(), "m={m} has no {key}");
        }
        for x in r["minimizers"].as_array().unwrap() {
            let u = real(s(x, "u"));
            let uf = x["u_f64"].as_f64().unwrap();
            assert!((u.to_f64() - uf).abs() < 1e-15);
            let deg = x["alpha_deg"].as_f64().unwrap();
            assert!((deg.to_radians().sin().powi(2) - uf).abs() < 1e-12);
        }
    }
    // constant for m = 0, 1
    for r in &rows[..2] {
        assert_eq!(r["constant"], true);
        assert_eq!(r["minimizers"], Value::Array(vec![]));
    }
    let alphas: Vec<f64> = rows[2]["minimizers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["alpha_deg"].as_f64().unwrap())
        .collect();
    assert_eq!(alphas.len(), 2);
    assert!((alphas[0] - 31.7175).abs() < 1e-4 && (alphas[1] - 58.2825).abs() < 1e-4);
    assert_eq!(rows[3]["singular_alpha_deg"].as_array().unwrap().len(), 1);
    assert!((rows[3]["singular_alpha_deg"][0].as_f64().unwrap() - 45.0).abs() < 1e-12);
    assert_eq!(s(&rows[3], "min_er"), "sqrt(30)/2");
}

/// Every exact string `accuracy --json` prints parses back to the value
/// the library computed, for all ten systems.
#[test]
fn accuracy_exact_strings_parse_back() {
    for &name in SYSTEM_NAMES {
        let v = json(&["accuracy", name, "--json"]);
        let r = accuracy(&system(name).unwrap()).unwrap();
        assert_eq!(s(&v, "system"), name);
        assert_eq!(v["n"], r.sensors.len());
        let rows = v["by_failures"].as_array().unwrap();
        assert_eq!(rows.len(), r.by_failures.len());
        for (row, b) in rows.iter().zip(&r.by_failures) {
            let ctx = format!("{name} m={}", b.m);
            match &b.er2 {
                None => assert!(row["er2"].is_null(), "{ctx}"),
                Some(f) => {
                    let text = s(row, "er2");
                    let back = eval_ratfunc_q(&parse(text).unwrap(), "u")
                        .unwrap_or_else(|e| panic!("{ctx}: '{text}': {e}"));
                    assert_eq!(&back, f, "{ctx}: '{text}'");
                }
            }
            if let Some(x) = &b.min_er {
                let text = s(row, "min_er");
                assert_eq!(real(text).cmp(x), Ordering::Equal, "{ctx}: '{text}'");
                let f = row["min_er_f64"].as_f64().unwrap();
                assert!((f - x.to_f64()).abs() <= 1e-15 * f, "{ctx}");
            } else {
                assert!(row["min_er"].is_null(), "{ctx}");
            }
            let want: Vec<RealAlg> = b
                .minimum
                .as_ref()
                .map(|m| m.minimizers.clone())
                .unwrap_or_default();
            let got = row["minimizers"].as_array().unwrap();
            assert_eq!(got.len(), want.len(), "{ctx}");
            for (g, w) in got.iter().zip(&want) {
                assert_eq!(real(s(g, "u")).cmp(w), Ordering::Equal, "{ctx}");
            }
            let constant = b
                .er2
                .as_ref()
                .is_some_and(|f| f.numer().is_constant() && f.denom().is_constant());
            assert_eq!(row["constant"], constant, "{ctx}");
            if constant {
                assert_eq!(row["minimizers"], Value::Array(vec![]), "{ctx}");
            }
        }
    }
}

#[test]
fn reliability_json_of_5s() {
    let v = json(&["reliability", "5S", "--json"]);
    assert_eq!(s(&v, "system"), "5S");
    let p = eval_ratfunc_q(&parse(s(&v, "polynomial")).unwrap(), "R").unwrap();
    // P4 = R³(10 − 15R + 6R²), expanded
    let p4 = eval_ratfunc_q(&parse("R^3*(10 - 15*R + 6*R^2)").unwrap(), "R").unwrap();
    assert_eq!(p, p4);
    let mttf = real(s(&v, "mttf"));
    assert_eq!(mttf.cmp(&real("47/60")), Ordering::Equal);
    assert!((v["mttf_f64"].as_f64().unwrap() - 47.0 / 60.0).abs() < 1e-15);
}

#[test]
fn parity_json_of_6s() {
    let check = |v: &Value, at: bool| {
        assert_eq!(s(v, "system"), "6S");
        assert_eq!(v["dimension"], 3);
        let rel = v["relations"].as_array().unwrap();
        assert_eq!(rel.len(), 15);
        for r in rel {
            assert!(s(r, "name").starts_with('v'));
            assert!(
                matches!(s(r, "valid"), "identically" | "at" | "never"),
                "{r}"
            );
            assert!(r["valid_alpha_deg"].is_array());
            assert_eq!(
                r.get("holds_at_alpha").is_some_and(Value::is_boolean),
                at,
                "{r}"
            );
        }
        let fdi = v["fdi"].as_array().unwrap();
        assert!(!fdi.is_empty());
        for f in fdi {
            assert!(f["k"].is_u64());
            for key in ["detected", "isolated"] {
                assert!(matches!(s(f, key), "yes" | "no" | "conditional"), "{f}");
            }
        }
    };
    check(&json(&["parity", "6S", "--json"]), false);
    let at = json(&["parity", "6S", "--u", "(5-sqrt(5))/10", "--json"]);
    check(&at, true);
    // at the paper's angle every relation holds
    for r in at["relations"].as_array().unwrap() {
        assert_eq!(r["holds_at_alpha"], true, "{r}");
    }
    check(&json(&["parity", "6S", "--alpha", "20", "--json"]), true);
}

#[test]
fn bad_usage_exits_2_with_a_message_and_no_output() {
    usage_error(&["accuracy", "7S"]);
    usage_error(&["accuracy", "7S", "--json"]);
    usage_error(&["reliability", "nope", "--json"]);
    usage_error(&["parity", "X"]);
    usage_error(&["accuracy", "6S", "--bogus"]);
    usage_error(&["verify", "--frobnicate"]);
    usage_error(&["frobnicate"]);
    usage_error(&["parity", "6S", "--u", "sqrt(2"]);
    usage_error(&["parity", "6S", "--u", "sqrt(2", "--json"]);
    usage_error(&["parity", "6S", "--alpha", "95"]);
    usage_error(&["parity", "6S", "--alpha", "95", "--json"]);
    usage_error(&["parity", "6S", "--alpha", "0"]);
    // one parser of --alpha for every command: a negative angle is read, then refused
    usage_error(&["parity", "6S", "--alpha", "-5"]);
    usage_error(&["accuracy", "6S", "--alpha", "-5"]);
    usage_error(&["parity", "6S", "--u", "2"]);
    usage_error(&["parity", "6S", "--u", "1/2", "--alpha", "30"]);
    usage_error(&["verify", "--only", "no.such.claim"]);
}

#[test]
fn human_outputs_run() {
    for args in [
        &["accuracy", "5S"][..],
        &["reliability", "6S"],
        &["parity", "5S"],
        &["verify", "--only", "app1"],
    ] {
        assert!(!ok(args).trim().is_empty(), "{args:?}");
    }
}
