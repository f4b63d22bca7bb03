//! The claims-file reader and the decision of what it accepts (`redimu check`): any
//! bytes must give verdicts or an input error (exit status 2), never a panic or a
//! defect (exit status 1). Array files a claim names are found relative to the
//! working folder (run from `fuzz/`: the corpus's claims use systems and inline
//! arrays). `cd fuzz && cargo +nightly fuzz run claims_file corpus/claims_file`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let spec = match redimu::claims::user::spec::parse_str(text, "fuzz.toml", std::path::Path::new(".")) {
        Ok(spec) => spec,
        Err(e) => {
            assert_eq!(e.exit_code(), 2, "a defect while reading: {e}");
            return;
        }
    };
    if let Err(e) = redimu::claims::user::check(spec) {
        assert_eq!(e.exit_code(), 2, "a defect on an accepted file: {e}");
    }
});
