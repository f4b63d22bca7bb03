//! What users see: the command line, text reports, JSON, documents, figures.

pub mod accuracy;
pub mod analyze;
pub mod check;
pub mod cli;
pub mod csv;
pub mod derive;
pub mod exact_text;
pub mod figures;
pub mod file_figures;
pub mod files;
pub mod json_text;
pub mod optimal_arrays;
pub mod optimize;
pub mod options;
pub mod parity;
pub mod plot;
pub mod progress;
pub mod reliability;
pub mod rigid;
pub mod verify;
