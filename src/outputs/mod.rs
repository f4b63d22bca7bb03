//! What users see: the command line, text reports, JSON, documents, figures.

pub mod accuracy;
pub mod analyze;
pub mod cli;
pub mod derive;
pub mod exact_text;
pub mod figures;
pub mod file_figures;
pub mod json_text;
pub mod optimal_arrays;
pub mod optimize;
pub mod parity;
pub mod plot;
pub mod reliability;
pub mod rigid;
pub mod verify;

/// Writes `text` to `path` through a temporary file beside it and a rename, so that an
/// error leaves nothing half-written.
pub fn write_atomically(path: &std::path::Path, text: &str) -> crate::error::Result<()> {
    let name = path.file_name().ok_or_else(|| {
        crate::error::Error::Usage(format!("{}: not a file name", path.display()))
    })?;
    let tmp = path.with_file_name(format!(
        ".{}.{}.tmp",
        name.to_string_lossy(),
        std::process::id()
    ));
    std::fs::write(&tmp, text)
        .and_then(|_| std::fs::rename(&tmp, path))
        .map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            crate::error::Error::Usage(format!("cannot write {}: {e}", path.display()))
        })
}
