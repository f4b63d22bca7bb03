//! The expression parser and evaluator: any text parses and evaluates (into
//! the α-field, every name of an array file bound) or is refused with an
//! error, within the budget of exact values; never a panic.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let _ = redimu::algebra::parse_alpha(text, &mut redimu::algebra::Tower::new());
    let _ = redimu::algebra::parse_real_alg(text);
});
