//! The committed `proofs/` and `docs/errata.md` are exactly what
//! `redimu derive` writes now; `UPDATE_PROOFS=1` rewrites them.

use std::path::Path;

#[test]
fn committed_proofs_are_current() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let files =
        redimu::outputs::derive::outputs(&root.join("proofs"), &root.join("docs/errata.md"))
            .unwrap();
    let update = std::env::var("UPDATE_PROOFS").is_ok_and(|v| v == "1");
    let mut stale = Vec::new();
    for (path, text) in files {
        let old = std::fs::read_to_string(&path).unwrap_or_default();
        if old != text {
            if update {
                std::fs::create_dir_all(path.parent().unwrap()).unwrap();
                std::fs::write(&path, &text).unwrap();
            } else {
                stale.push(path.display().to_string());
            }
        }
    }
    assert!(
        stale.is_empty(),
        "out of date (run UPDATE_PROOFS=1 cargo test --release --test it proofs): {stale:?}"
    );
}
