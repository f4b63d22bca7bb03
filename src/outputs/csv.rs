//! Plain CSV (RFC 4180): a header row, comma-separated fields, a field quoted when it
//! holds a comma, a quote or a line break (quotes doubled). Floats are printed in
//! Rust's shortest form that reads back to the same f64; a missing value is empty.

use std::path::{Path, PathBuf};

/// One field, quoted where needed.
pub fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// An f64 (shortest round-trip form), or empty.
pub fn num(x: Option<f64>) -> String {
    x.map_or(String::new(), |v| format!("{v}"))
}

/// The table: the header row, then the rows, each line ended by `\n`.
pub fn table(header: &[&str], rows: &[Vec<String>]) -> String {
    let mut out = header
        .iter()
        .map(|h| field(h))
        .collect::<Vec<_>>()
        .join(",");
    out.push('\n');
    for r in rows {
        out.push_str(&r.join(","));
        out.push('\n');
    }
    out
}

/// Writes each `(file name, text)` into `dir` (created if missing) as one set
/// through [`super::files::write_files`]: only regular files are replaced, and
/// a failure leaves the old tables whole.
pub fn write_tables(dir: &Path, tables: &[(&str, String)]) -> crate::error::Result<Vec<PathBuf>> {
    let files: Vec<(PathBuf, String)> = tables
        .iter()
        .map(|(name, text)| (dir.join(name), text.clone()))
        .collect();
    super::files::write_files(&files)
}
