//! The data flow is one way (docs/architecture.md): a layer never names a
//! layer above it. Read from the sources, so a new `use` that reaches up fails.

use std::path::Path;

/// The layers, bottom to top, with the folders of `src/` that hold them.
const LAYERS: &[(&str, &[&str])] = &[
    ("algebra", &["algebra"]),
    ("array", &["array", "paper"]),
    ("analyses", &["analyses", "numeric"]),
    ("claims", &["claims"]),
    ("outputs", &["outputs"]),
];

fn rust_files(dir: &Path, out: &mut Vec<std::path::PathBuf>) {
    for e in std::fs::read_dir(dir).expect("a source folder") {
        let p = e.expect("an entry").path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

#[test]
fn no_layer_reaches_up() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut offences = Vec::new();
    for (level, (_, folders)) in LAYERS.iter().enumerate() {
        let above: Vec<&str> = LAYERS[level + 1..]
            .iter()
            .flat_map(|(_, f)| f.iter().copied())
            .collect();
        for folder in *folders {
            let mut files = Vec::new();
            rust_files(&src.join(folder), &mut files);
            for f in files {
                let text = std::fs::read_to_string(&f).expect("a source file");
                for (n, line) in text.lines().enumerate() {
                    let code = line.split("//").next().unwrap_or("");
                    for up in &above {
                        if code.contains(&format!("crate::{up}::")) {
                            offences.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()));
                        }
                    }
                }
            }
        }
    }
    assert!(
        offences.is_empty(),
        "reaches up a layer:\n{}",
        offences.join("\n")
    );
}
