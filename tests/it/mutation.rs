//! Line edits shared by the seeded mutators of claims files (`claims_files.rs`, in
//! process, and `hostile.rs`, through the binary): each picks its lines and values with
//! its own random source and edits them here.

/// Whether `line` is a `key = NUMBER` line (ends in a digit).
pub fn is_numbered(line: &str) -> bool {
    line.contains("= ") && line.trim_end().ends_with(|c: char| c.is_ascii_digit())
}

/// Whether `line` holds a quoted value (`key = "…"`).
pub fn is_quoted(line: &str) -> bool {
    line.contains("= \"")
}

/// `line` with the text inside its first `= "…"` replaced by `v` (to the end of the
/// line where the closing quote is missing).
pub fn with_quoted(line: &str, v: &str) -> String {
    let at = line.find("= \"").expect("a quoted line") + 3;
    let end = line[at..].find('"').map_or(line.len(), |e| at + e);
    format!("{}{v}{}", &line[..at], &line[end..])
}

/// `line` with what follows its last `= ` replaced by `n`.
pub fn with_number(line: &str, n: &str) -> String {
    let at = line.rfind("= ").expect("a key = value line") + 2;
    format!("{}{n}", &line[..at])
}

#[test]
fn edits_keep_the_key_and_replace_the_value() {
    assert_eq!(with_quoted("id = \"a.b\"", "x"), "id = \"x\"");
    assert_eq!(with_quoted("id = \"a.b", "x"), "id = \"x");
    assert_eq!(with_number("m = 3", "-1"), "m = -1");
    assert!(is_numbered("starts = 4096") && !is_numbered("id = \"a\""));
    assert!(is_quoted("id = \"a\"") && !is_quoted("m = 3"));
}
