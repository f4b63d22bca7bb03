//! Reading the certificates: every ```` ```certificate ```` block of the
//! Markdown files of a directory, in file-name order, with its line.

use serde_json::Value;
use std::path::Path;

/// One certificate: where it is and its JSON.
#[derive(Clone, Debug)]
pub struct Cert {
    /// The file name.
    pub file: String,
    /// The line of the opening fence (1-based).
    pub line: usize,
    /// The certificate.
    pub v: Value,
}

/// The certificates of one Markdown text.
pub fn parse_text(file: &str, text: &str) -> Result<Vec<Cert>, String> {
    let mut out = Vec::new();
    let lines: Vec<&str> = text.lines().collect();
    let mut i = 0;
    while i < lines.len() {
        if lines[i].trim() == "```certificate" {
            let start = i + 1;
            let mut j = start;
            while j < lines.len() && lines[j].trim() != "```" {
                j += 1;
            }
            if j == lines.len() {
                return Err(format!("{file}:{}: unclosed certificate block", i + 1));
            }
            let body = lines[start..j].join("\n");
            let v: Value = serde_json::from_str(&body)
                .map_err(|e| format!("{file}:{}: bad certificate JSON: {e}", i + 1))?;
            out.push(Cert {
                file: file.to_string(),
                line: i + 1,
                v,
            });
            i = j;
        }
        i += 1;
    }
    Ok(out)
}

/// The certificates of every `*.md` file of a directory.
pub fn read_dir(dir: &Path) -> Result<Vec<Cert>, String> {
    let entries =
        std::fs::read_dir(dir).map_err(|e| format!("{}: cannot read: {e}", dir.display()))?;
    let mut names: Vec<_> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "md"))
        .collect();
    names.sort();
    let mut out = Vec::new();
    for p in names {
        let text = std::fs::read_to_string(&p)
            .map_err(|e| format!("{}: cannot read: {e}", p.display()))?;
        let name = p
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        out.extend(parse_text(&name, &text)?);
    }
    Ok(out)
}
