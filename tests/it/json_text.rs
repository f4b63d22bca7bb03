//! The evidence printer (`redimu::outputs::json_text`): its text parses back to the value.

use quickcheck::{Gen, QuickCheck, TestResult};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use redimu::outputs::json_text::{to_string_fitted, WIDTH};
use serde_json::{Map, Value};

/// Seed of the property run; change it to explore, it is printed on failure.
const QC_SEED: u64 = 0x7A6_296;

/// Characters that exercise escaping and the character count of the width.
const CHARS: &[char] = &[
    'a', 'z', '0', ' ', '"', '\\', '/', '\n', '\t', '\r', '\u{0}', '\u{1f}', '\u{7f}', 'é', '√',
    'α', '∞', '😀', '\u{2028}',
];

fn random_string(rng: &mut Pcg64Mcg) -> String {
    let len = match rng.random_range(0..4u32) {
        0 => 0,
        1 => rng.random_range(1..4usize),
        2 => rng.random_range(4..20usize),
        _ => rng.random_range(20..WIDTH + 10),
    };
    (0..len)
        .map(|_| CHARS[rng.random_range(0..CHARS.len())])
        .collect()
}

fn random_value(rng: &mut Pcg64Mcg, depth: u32) -> Value {
    let kinds = if depth == 0 { 6 } else { 8 };
    match rng.random_range(0..kinds) {
        0 => Value::Null,
        1 => Value::Bool(rng.random_range(0..2u32) == 1),
        2 => Value::from(rng.random::<i64>()),
        3 => Value::from(rng.random::<u64>()),
        // Any f64 (non-finite ones become null); exact parsing is the dev feature
        // `float_roundtrip` of serde_json.
        4 => Value::from(f64::from_bits(rng.random::<u64>())),
        5 => Value::String(random_string(rng)),
        6 => {
            let n = rng.random_range(0..8usize);
            Value::Array((0..n).map(|_| random_value(rng, depth - 1)).collect())
        }
        _ => {
            let n = rng.random_range(0..8usize);
            let mut m = Map::new();
            for _ in 0..n {
                m.insert(random_string(rng), random_value(rng, depth - 1));
            }
            Value::Object(m)
        }
    }
}

/// Parses back to `v`, and no line is wider than WIDTH unless it holds a lone scalar
/// or an opening bracket (nothing narrower could be printed there).
fn check(v: &Value) -> Result<(), String> {
    let text = to_string_fitted(v);
    let back: Value =
        serde_json::from_str(&text).map_err(|e| format!("does not parse ({e}):\n{text}"))?;
    if &back != v {
        return Err(format!("parses to another value:\n{text}"));
    }
    // Whitespace outside strings aside, the text is serde_json's own compact text.
    let squeezed = serde_json::to_string(&back).unwrap();
    if squeezed != serde_json::to_string(v).unwrap() {
        return Err(format!("tokens differ:\n{text}"));
    }
    for line in text.lines() {
        let body = line.trim_start().trim_end_matches(',');
        let wide = line.chars().count() > WIDTH;
        let container_on_one_line = (body.ends_with(']') || body.ends_with('}'))
            && !(body == "]" || body == "}")
            && !body.ends_with("[]")
            && !body.ends_with("{}");
        if wide && container_on_one_line {
            return Err(format!("a container over {WIDTH} columns:\n{line}"));
        }
    }
    Ok(())
}

fn prop_round_trip(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let v = random_value(&mut rng, 4);
    match check(&v) {
        Ok(()) => TestResult::passed(),
        Err(e) => TestResult::error(format!("seed {seed}: {e}")),
    }
}

#[test]
fn property_fitted_json_round_trips() {
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, QC_SEED))
        .tests(500)
        .quickcheck(prop_round_trip as fn(u64) -> TestResult);
}

#[test]
fn the_evidence_of_every_claim_round_trips() {
    let results = redimu::claims::registry::verify(None).expect("verify runs");
    assert!(!results.is_empty());
    for r in &results {
        if let Err(e) = check(&r.evidence) {
            panic!("{}: {e}", r.id);
        }
    }
}
