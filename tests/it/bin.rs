//! Running the built binary: the helpers the command-line tests share.

use serde_json::Value;
use std::process::{Command, Output};

/// Runs the binary (it must not panic); its output.
pub fn run(args: &[&str]) -> Output {
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .output()
        .expect("the binary runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !err.contains("panicked"),
        "redimu {args:?} panicked:\n{err}"
    );
    out
}

/// Runs a command that must succeed; its standard output.
pub fn ok(args: &[&str]) -> String {
    let out = run(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "redimu {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("UTF-8 output")
}

/// Runs a `--json` command: exactly one JSON document on standard output.
pub fn json(args: &[&str]) -> Value {
    let text = ok(args);
    serde_json::from_str(&text)
        .unwrap_or_else(|e| panic!("redimu {args:?}: not one JSON document: {e}"))
}

/// Bad usage: exit status 2, a message on standard error, nothing on
/// standard output.
pub fn usage_error(args: &[&str]) {
    let out = run(args);
    assert_eq!(out.status.code(), Some(2), "redimu {args:?}");
    assert!(
        out.stdout.is_empty(),
        "redimu {args:?} wrote to stdout: {:?}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(
        !String::from_utf8_lossy(&out.stderr).trim().is_empty(),
        "redimu {args:?}: no message"
    );
}
