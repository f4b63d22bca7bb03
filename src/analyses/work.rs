//! The refusal of a set analysis over the work budget: the exact reliability, the
//! exact detection/isolation, the exact E_R over failed parts and the parity analysis
//! at an exact angle charge one [`WorkMeter`] per command run
//! ([`WorkMeter::check_sweep`] and the charges after it) before their work, and a
//! charge past [`crate::algebra::budget::MAX_SET_WORK`] stops the run with exit 2:
//!
//! `FILE: the array as a whole (…): array 'NAME', the exact reliability: …: over the
//! work budget of exact analysis (10000 units of about 1 ms; docs/input.md)`.

use crate::algebra::budget::WorkMeter;
use crate::error::Error;

/// The input error of a charge refused by `meter` for `analysis` of the array `array`,
/// naming the meter's place (the entry that makes the work, or the file) first.
pub fn refused(meter: &WorkMeter, array: &str, analysis: &str, why: &str) -> Error {
    let place = meter.place().map(|p| format!("{p}: ")).unwrap_or_default();
    Error::Input(format!("{place}array '{array}', {analysis}: {why}"))
}
