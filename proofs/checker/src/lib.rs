//! `redimu-check`: an independent checker of the certificates in redimu's
//! `proofs/`. It shares no code with the engine that wrote them: its
//! arithmetic ([`tower`], [`poly`], [`ring`]), its parser ([`expr`]) and its
//! reading of every certificate kind ([`check`]) are its own, deliberately
//! plain. See README.md for the trusted base.

mod axes;
pub mod check;
pub mod expr;
pub mod inverse;
pub mod poly;
pub mod rank;
pub mod read;
pub mod reliability;
pub mod ring;
pub mod rules;
pub mod tamper;
pub mod tower;

pub use check::{Checker, ClaimVerdict, Failure};
pub use read::{parse_text, read_dir, Cert};

/// Checks a list of certificates: the claims decided, or the first failure.
pub fn check_certs(certs: &[Cert]) -> Result<Vec<ClaimVerdict>, Failure> {
    let mut c = Checker::new(certs)?;
    c.run()?;
    Ok(c.verdicts)
}

/// Checks every certificate of a directory.
pub fn check_dir(dir: &std::path::Path) -> Result<Vec<ClaimVerdict>, String> {
    let certs = read_dir(dir)?;
    check_certs(&certs).map_err(|f| f.to_string())
}
