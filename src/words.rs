//! Counted nouns in reports: `count(1, "set", "sets")` is "1 set", `count(4, …)` "4 sets".

/// `n` and the noun in the number `n` asks for.
///
/// ```
/// use redimu::words::count;
/// assert_eq!(count(1u32, "failure set", "failure sets"), "1 failure set");
/// assert_eq!(count(0u64, "axis", "axes"), "0 axes");
/// ```
pub fn count(n: impl Into<u128>, one: &str, many: &str) -> String {
    let n = n.into();
    format!("{n} {}", if n == 1 { one } else { many })
}
