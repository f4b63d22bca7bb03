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

/// Writes each `(file name, text)` into `dir` (created if missing) through
/// [`super::write_atomically`]; every text is built before the first is written.
pub fn write_tables(dir: &Path, tables: &[(&str, String)]) -> crate::error::Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir).map_err(|e| {
        crate::error::Error::Usage(format!(
            "--csv {}: cannot create the directory: {e}",
            dir.display()
        ))
    })?;
    let mut written = Vec::new();
    for (name, text) in tables {
        let p = dir.join(name);
        super::write_atomically(&p, text)?;
        written.push(p);
    }
    Ok(written)
}
