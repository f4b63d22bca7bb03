//! The array-file reader and the analysis of what it accepts: any bytes must
//! give an array or an input error (exit status 2), never a panic or a defect.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(arr) = redimu::array::file::parse_str(text, "fuzz.toml") else {
        return;
    };
    let opts = redimu::analyses::analyze::Options {
        max_failures: None,
        sweep: redimu::numeric::sweep::SweepOptions { limit: 2000, seed: 1 },
        at: None,
        times: Vec::new(),
        simulate: None,
    };
    if let Err(e) = redimu::analyses::analyze::analyze(&arr, &opts) {
        assert_eq!(e.exit_code(), 2, "a defect on an accepted file: {e}");
    }
});
