//! docs/guide.md, docs/paper-map.md and docs/optimal-arrays.md are generated here from the real
//! binary and the real source; the test fails when the committed files
//! drift. `UPDATE_DOCS=1 cargo test --release --test it docs` rewrites them.

use std::path::Path;
use std::process::Command;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Runs the binary; returns (status, stdout, stderr).
fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .current_dir(root())
        .output()
        .expect("the binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn check_or_update(rel: &str, text: &str) {
    let path = root().join(rel);
    if std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(&path, text).expect("write");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == text,
        "{rel} is out of date: run `UPDATE_DOCS=1 cargo test --release --test it docs` and commit"
    );
}

struct Step {
    heading: &'static str,
    prose: &'static str,
    args: &'static [&'static str],
}

const STEPS: &[Step] = &[
    Step {
        heading: "Decide every claim: `redimu` (or `redimu verify`)",
        prose: "The main job. One row a claim, grouped by section of the paper: its id, the verdict \
                (`holds` — true exactly under the paper's conditions; `fails` — false, the evidence \
                gives the exact counter-result; `conditional` — true only under a further condition \
                the paper does not state, which the evidence names), and a one-line summary. Every \
                verdict is computed when the command runs.",
        args: &["verify"],
    },
    Step {
        heading: "Evidence as JSON: `redimu verify --only PREFIX --json`",
        prose: "`--only` keeps the claims whose id starts with PREFIX; `--json` prints one JSON \
                array, each element with `id`, `verdict`, `summary`, `method` and `evidence` (exact \
                values as strings of the expression syntax).",
        args: &["verify", "--only", "err.select.5S", "--json"],
    },
    Step {
        heading: "Accuracy of a system: `redimu accuracy SYSTEM`",
        prose: "For every number of failures m: E_R(n,m)² as a reduced rational function of \
                u = sin²α, every global minimiser over α ∈ (0°, 90°) exactly and in degrees, the \
                minimum, the angles where a failure set loses rank, and the float cross-check.",
        args: &["accuracy", "6S"],
    },
    Step {
        heading: "The same as JSON",
        prose: "Keys of the contract: `system`, `n`, `by_failures` with `m`, `er2`, `minimizers` \
                (`u`, `u_f64`, `alpha_deg`), `min_er`, `min_er_f64`, `singular_alpha_deg`; a \
                constant E_R has `\"minimizers\": []` and `\"constant\": true`.",
        args: &["accuracy", "4S-1", "--json"],
    },
    Step {
        heading: "A family at one angle: `redimu accuracy SYSTEM --u EXPR` (or `--alpha DEG`)",
        prose: "E_R(n,m) for every m at one angle: with `--u` exactly (u = sin²α in the \
                expression syntax), with `--alpha` at the f64 sin²α taken as the rational it is, \
                then rounded with its error bound. `reliability` and `analyze` take the same \
                options; the JSON gains `alpha_deg` and `u` at its top level. System names may be \
                given in any case.",
        args: &["accuracy", "5s", "--alpha", "45"],
    },
    Step {
        heading: "Reliability: `redimu reliability SYSTEM`",
        prose: "The reliability polynomial from the geometry (the exact rank of every set of \
                surviving sensors) and from the block models of §4, compared with Table 1; the \
                exact MTTF in units of t0.",
        args: &["reliability", "6S"],
    },
    Step {
        heading: "Mission reliability: `redimu reliability SYSTEM --t T[,T…]`",
        prose: "P(t), the probability that the array still determines the three body axes at \
                time t (units of t0, each sensor working with probability e^(−t)): the exact sum \
                of exponentials and its value with an error bound at each time. `analyze FILE \
                --t …` does the same for any failure rates; the JSON has `p_at`: [{t, p_f64}].",
        args: &["reliability", "5S", "--t", "0.1,0.5,1"],
    },
    Step {
        heading: "Parity relations and failure detection: `redimu parity SYSTEM`",
        prose: "An exact basis of the parity space, each of the paper's relations decided \
                (identically, at an exact set of angles, or never), and which failures are \
                detected and isolated. `--u EXPR` works at one exact angle, `--alpha DEG` at one \
                angle in degrees, `--simulate` adds a seeded Monte Carlo study.",
        args: &["parity", "6S", "--u", "(5-sqrt(5))/10"],
    },
    Step {
        heading: "Your own array: `redimu analyze FILE`",
        prose: "A TOML file of sensors (exact strings or plain numbers), or generators: cones, \
                triads, the Platonic solids' face or vertex axes, and unions of these \
                (`docs/input.md`). Exact axes are analysed exactly, any plain number makes the \
                analysis f64. For every m: E_R, the worst failure set, the bound 3/√(n−m) and the \
                efficiency against it; the reliability polynomial and MTTF; the parity space and \
                the detection/isolation table.",
        args: &["analyze", "tests/data/tetra_triad.toml"],
    },
    Step {
        heading: "Sensors that fail together: `group = \"NAME\"`",
        prose: "A `group` on a sensor or a generator makes its sensors one part that fails as one \
                (a whole IMU, a chip), at the failure rate its sensors give. The report adds the \
                analysis over failures of whole parts: E_R over m failed parts, the reliability \
                over part failures (which replaces the sensor one), and whether one failed part is \
                detected (rank of its parity columns = its size) and isolated (no two parts share \
                a parity direction). The paper's O6-2, two IMUs failing at 3λ each, gives P6 = \
                R³(2 − R³).",
        args: &["analyze", "tests/data/O6-2.toml"],
    },
    Step {
        heading: "Simulation: `redimu parity SYSTEM --simulate [--trials N] [--pfa P] [--bias B,…] [--sigma S] [--seed S]`",
        prose: "A seeded Monte Carlo study of detection (χ² test on the parity vector) and \
                isolation (generalised likelihood test, and the pattern of the paper's relations) \
                at the angle given or the paper's optimum; defaults 100000 trials, P_FA = 0.001, \
                b = 0, 1, …, 10, σ = 1, seed 296 (`--help` shows them). Each rate is an estimate, \
                printed with ± the larger side of its Wilson score interval (the JSON gives \
                the intervals); the χ² threshold is printed to its certified digits; the same \
                seed gives the same table. `analyze FILE --simulate` \
                runs the same study on a user's array.",
        args: &["parity", "5S", "--simulate", "--trials", "20000", "--bias", "0,4,8", "--seed", "7"],
    },
    Step {
        heading: "Your array at one angle, P(t), CSV: `redimu analyze FILE --alpha DEG --t T --csv DIR`",
        prose: "The table of sensors shows H as built (unit axes at the α evaluated), σ, λ and \
                the column of M = (HᵀWH)⁻¹HᵀW of the full set; each m adds the RMS and worst \
                E_x1, E_x2, E_x3. `--csv DIR` writes array.csv, m_matrix.csv, by_failures.csv \
                and (with `--t`) p_at.csv, plain CSV with a header row.",
        args: &["analyze", "tests/data/5S.toml", "--alpha", "50", "--t", "0.5", "--csv", "target/guide/csv"],
    },
    Step {
        heading: "Better arrays: `redimu optimize --n N --objective EXPR`",
        prose: "A seeded multi-start search over the sphere (L-BFGS from random unit axes) for the \
                n axes that minimise an objective: `er(m)` (E_R(n,m)), `worst(K)` (the worst \
                E_R(n,m)·√(n − m)/3 over m ≤ K), `parity` (the parity-column index) or a weighted \
                sum such as `er(1) + 0.5*parity`. It reports the best array with its value \
                against the exact lower bound, E_R and the worst E_T for every m (recomputed by \
                SVD), and the paper's arrays of the same n at their best α. `--write FILE` writes \
                the array as an input file of `analyze`; a progress bar appears on a terminal.",
        args: &["optimize", "--n", "6", "--objective", "parity"],
    },
    Step {
        heading: "Exact minimisers of a family: `redimu optimize SYSTEM`",
        prose: "For a one-parameter family (a paper system, or a file whose axes depend on α) \
                `optimize` gives the exact minimisers of E_R(n,m) for every m, as `accuracy` \
                does; `--sphere` searches the whole sphere instead, starting from the family at \
                its best α.",
        args: &["optimize", "5S"],
    },
    Step {
        heading: "Improving your own array: `redimu optimize FILE`",
        prose: "A file without α is the first start of the search and its baseline: the report \
                gives its value before the search.",
        args: &["optimize", "tests/data/oct8.toml", "--objective", "er(2)", "--starts", "8"],
    },
    Step {
        heading: "Rigid IMUs: `redimu optimize FILE --rigid`",
        prose: "For a file of `[[triad]]`s (three-axis units that can only be turned as a whole), \
                the search is over one rotation per triad (a unit quaternion each; the first \
                triad stays fixed, since no objective changes when the whole array turns), with \
                the gradient by the chain rule through the rotation, and it is compared with the \
                free-axis search of the same n, objective and parts. `parts(M)` is E_R over M \
                failed parts of the file's groups (the default objective with `--rigid`). Each \
                orthonormal triad adds I to G, so E_R over whole-triad failures is √(3/(k − m)) \
                for any orientations, as the table below shows for four IMUs; what the \
                orientations decide are single-axis failures (`er(2)`) and how well one faulty \
                axis is told apart (`parity`), here at a measured cost over free axes. \
                `--write FILE` writes the triads, their groups kept, as an array file.",
        args: &[
            "optimize",
            "tests/data/imu4_groups.toml",
            "--rigid",
            "--objective",
            "parity",
            "--starts",
            "16",
        ],
    },
    Step {
        heading: "The derivations: `redimu derive [--out DIR] [--errata FILE]`",
        prose: "Writes one Markdown document per section of the paper, every step exact, with \
                chained certificates that the independent checker `redimu-check` (proofs/checker) re-checks; by default into `proofs/`, \
                with the errata in `docs/errata.md` (`--errata FILE` puts them elsewhere, and is \
                required with `--out`; DIR holds exactly what `proofs/` holds).",
        args: &["derive", "--out", "target/guide/proofs", "--errata", "target/guide/errata.md"],
    },
    Step {
        heading: "Your own claims: `redimu check FILE [--json] [--derive DIR]`",
        prose: "Decides every claim of a claims file (`docs/claims.md`): here the claims of \
                TM-296 that the vocabulary states, with the ledger's ids. The rows are those of \
                `verify`; the exit status is 3 when some claim is not `holds` (0 when all are), \
                for another project's CI. `--derive DIR` also writes the derivation document.",
        args: &["check", "proofs/tm296.toml"],
    },
    Step {
        heading: "The figures: `redimu plot [--out DIR]`",
        prose: "Figs. 13–18 of the paper recomputed, and the 6S detection study, as SVG; by \
                default into `docs/figures/`.",
        args: &["plot", "--out", "target/guide/figures"],
    },
    Step {
        heading: "The figures of your array: `redimu plot FILE [--out DIR] [--baseline SYSTEM] [--simulate]`",
        prose: "For a file whose exact axes depend on α, E_R(n,m) against α with the exact \
                minimisers marked; P against t/t0 beside the orthogonal triad and every \
                `--baseline` system; with `--simulate`, the seeded detection/isolation study. \
                `docs/figures/files/` holds these for `tests/data/5S.toml --baseline 6S`.",
        args: &["plot", "tests/data/5S.toml", "--baseline", "6S", "--out", "target/guide/files"],
    },
    Step {
        heading: "Bad input",
        prose: "A clear message on standard error, exit status 2, nothing on standard output.",
        args: &["accuracy", "7S"],
    },
    Step {
        heading: "A bad file",
        prose: "The message names the file, line and column, or the sensor.",
        args: &["analyze", "tests/data/bad/duplicate.toml"],
    },
];

fn guide() -> String {
    let mut out = String::from(
        "# Guide\n\n<!-- Generated by tests/it/docs.rs from the real binary: do not edit. -->\n\n\
         Every command of redimu with its real output. Systems are named as in the paper: \
         `3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2`. Exact numbers are printed in one syntax — \
         integers, `/`, `+`, `-`, `*`, `^`, parentheses, `sqrt(...)`, `root(POLY, LO, HI)` (the \
         only root of POLY in x between LO and HI) and the variable `u` = sin²α (or `R` for \
         reliability) — and whatever is printed parses back to the same value.\n\n\
         Exit status: 0 the command did its work (a claim that fails is a finding); 1 an internal \
         inconsistency, such as an exact result that disagrees with its float cross-check; 2 bad \
         usage or bad input.\n",
    );
    for s in STEPS {
        let (code, stdout, stderr) = run(s.args);
        out.push_str(&format!(
            "\n## {}\n\n{}\n\n```console\n$ redimu {}\n",
            s.heading,
            s.prose,
            shell(s.args)
        ));
        out.push_str(&stdout);
        if !stderr.is_empty() {
            out.push_str(&stderr);
        }
        if code != 0 {
            out.push_str(&format!("$ echo $?\n{code}\n"));
        }
        out.push_str("```\n");
    }
    out
}

fn shell(args: &[&str]) -> String {
    args.iter()
        .map(|a| {
            if a.chars()
                .all(|c| c.is_ascii_alphanumeric() || "-._".contains(c))
            {
                a.to_string()
            } else {
                format!("\"{a}\"")
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

#[test]
fn optimal_arrays_is_current() {
    let text = redimu::outputs::optimal_arrays::document().expect("the searches run");
    check_or_update("docs/optimal-arrays.md", &text);
}

#[test]
fn guide_is_current() {
    check_or_update("docs/guide.md", &guide());
}

/// One numbered item of the paper: what computes it, what checks it, which
/// claims it serves. Every path and name is checked to exist.
struct MapRow {
    item: &'static str,
    computed_by: &'static str,
    checked_by: &'static str,
    claims: &'static str,
}

const MAP: &[MapRow] = &[
    MapRow { item: "eqs (1)–(22): the arrays", computed_by: "src/array/systems.rs::system", checked_by: "tests/it/accuracy.rs", claims: "geom.table2.4S-1 geom.table2.4S-2 geom.table2.4S-3 geom.table2.5S geom.table2.6S geom.unit" },
    MapRow { item: "eqs (8), (12): equal dot products", computed_by: "src/claims/geometry.rs::table2", checked_by: "src/claims/geometry.rs", claims: "geom.table2.4S-3 geom.table2.5S" },
    MapRow { item: "Table 2", computed_by: "src/array/systems.rs::table2_differences", checked_by: "src/claims/geometry.rs", claims: "geom.table2.4S-1 geom.table2.6S" },
    MapRow { item: "§3 tolerated failures", computed_by: "src/analyses/reliability.rs::geometric", checked_by: "tests/it/reliability.rs::six_s_at_45_degrees_loses_four_triples", claims: "geom.tolerance.4S-1 geom.tolerance.5S geom.tolerance.6S geom.tolerance.orth" },
    MapRow { item: "eqs (23)–(27), Fig. 11", computed_by: "src/analyses/blocks.rs::eq27", checked_by: "tests/it/reliability.rs::block_formulas_of_section_4_2", claims: "rel.eq27" },
    MapRow { item: "Fig. 12, Table 1", computed_by: "src/analyses/reliability.rs::report", checked_by: "tests/it/reliability.rs::the_ten_systems", claims: "rel.table1.P1 rel.table1.P2 rel.table1.P3 rel.table1.P4 rel.table1.P5 rel.table1.P6 rel.table1.P7 rel.table1.cmp rel.abstract" },
    MapRow { item: "Fig. 13", computed_by: "src/outputs/reliability.rs::fig13_series", checked_by: "tests/it/reliability.rs::fig13_data", claims: "rel.fig13" },
    MapRow { item: "eqs (28)–(36): M = (HᵀH)⁻¹Hᵀ", computed_by: "src/analyses/accuracy.rs::gram_parts", checked_by: "src/claims/geometry.rs::left_inverse", claims: "tm.left-inverse" },
    MapRow { item: "eq (37): C(n, m)", computed_by: "src/array/failure_sets.rs::binomial", checked_by: "src/claims/rel.rs", claims: "tm.eq37" },
    MapRow { item: "eqs (38)–(55): E_x, E_T, E_R", computed_by: "src/analyses/accuracy.rs::er2", checked_by: "tests/it/accuracy.rs", claims: "err.fail-sets-differ app1.eq1-2" },
    MapRow { item: "eqs (56)–(57): E_S", computed_by: "src/analyses/accuracy_report.rs::accuracy", checked_by: "src/claims/error_analysis.rs::eq57", claims: "err.eq57" },
    MapRow { item: "eqs (58)–(63)", computed_by: "src/analyses/accuracy_report.rs::accuracy", checked_by: "src/claims/error_analysis.rs::formula", claims: "err.eq58 err.eq59 err.eq60 err.eq61 err.eq62" },
    MapRow { item: "Figs. 14–18", computed_by: "src/analyses/accuracy_report.rs::accuracy", checked_by: "tests/it/accuracy.rs", claims: "err.three-left err.below-es err.select.4S-1 err.select.5S err.select.6S" },
    MapRow { item: "Table 3", computed_by: "src/analyses/minimize.rs::minimize_unit", checked_by: "src/claims/error_analysis.rs::table3", claims: "err.table3.4S-1 err.table3.4S-2 err.table3.4S-3 err.table3.5S err.table3.6S err.table3.6S-two err.table3.solids" },
    MapRow { item: "§7 improvements, abstract", computed_by: "src/claims/conclusions.rs::improvement", checked_by: "src/claims/conclusions.rs", claims: "concl.improvement.4S concl.improvement.5S concl.improvement.6S concl.alpha-independent concl.axes-differ" },
    MapRow { item: "Appendix 1 eqs (1)–(10)", computed_by: "src/analyses/accuracy.rs::set_errors", checked_by: "src/claims/app1.rs", claims: "app1.eq1-2 app1.eq3 app1.eq4-5 app1.eq6-8 app1.eq9-10" },
    MapRow { item: "Appendix 2 eqs (1)–(3)", computed_by: "src/analyses/parity.rs::eq3_check", checked_by: "tests/it/parity.rs::every_paper_relation", claims: "app2.eq3 app2.rel.4S-1" },
    MapRow { item: "Appendix 2 table", computed_by: "src/analyses/parity.rs::check_relations", checked_by: "tests/it/parity.rs::every_paper_relation", claims: "app2.rel.4S-2 app2.rel.5S.v1 app2.rel.6S.v1 app2.any-alpha app2.5S-beta app2.6S-alpha app2.span" },
    MapRow { item: "Appendix 2, detection and isolation", computed_by: "src/analyses/fdi.rs::fdi", checked_by: "tests/it/parity.rs::detection_and_isolation_tables", claims: "app2.fdi.4S app2.fdi.5S app2.fdi.6S" },
];

/// `path::name` must name a file that exists and, when a name is given, a
/// `fn name` in it.
fn exists(reference: &str) -> bool {
    let (path, name) = match reference.split_once("::") {
        Some((p, n)) => (p, Some(n)),
        None => (reference, None),
    };
    let Ok(text) = std::fs::read_to_string(root().join(path)) else {
        return false;
    };
    name.is_none_or(|n| text.contains(&format!("fn {n}(")) || text.contains(&format!("fn {n}<")))
}

fn paper_map() -> String {
    let mut out = String::from(
        "# Paper map\n\n<!-- Generated by tests/it/docs.rs, which checks every path and name: do not edit. -->\n\n\
         Every numbered equation, table and figure of TM-296 → the function that computes it → \
         what checks it → the claim ids it serves (decided by `redimu verify`).\n\n\
         | paper | computed by | checked by | claims |\n|---|---|---|---|\n",
    );
    for r in MAP {
        out.push_str(&format!(
            "| {} | `{}` | `{}` | {} |\n",
            r.item,
            r.computed_by,
            r.checked_by,
            r.claims
                .split(' ')
                .map(|c| format!("`{c}`"))
                .collect::<Vec<_>>()
                .join(" ")
        ));
    }
    out
}

#[test]
fn paper_map_is_current_and_every_reference_exists() {
    for r in MAP {
        assert!(exists(r.computed_by), "{} does not exist", r.computed_by);
        assert!(exists(r.checked_by), "{} does not exist", r.checked_by);
        for c in r.claims.split(' ') {
            assert!(
                redimu::claims::ledger::claim_info(c).is_some(),
                "unknown claim {c}"
            );
        }
    }
    check_or_update("docs/paper-map.md", &paper_map());
}

/// `tests/data/budget/input_md_15.toml` is the example of docs/input.md without its last
/// triad (the 15-sensor case docs/performance.md measures).
#[test]
fn the_15_sensor_example_is_the_one_of_input_md() {
    let root = env!("CARGO_MANIFEST_DIR");
    let doc = std::fs::read_to_string(format!("{root}/docs/input.md")).unwrap();
    let start = doc.find("```toml\n").expect("the example") + "```toml\n".len();
    let block = &doc[start..start + doc[start..].find("```").unwrap()];
    let cut = block.rfind("\n[[triad]]").expect("a last triad") + 1;
    let file =
        std::fs::read_to_string(format!("{root}/tests/data/budget/input_md_15.toml")).unwrap();
    let body: String = file
        .lines()
        .skip_while(|l| l.starts_with('#'))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(body.trim_end(), block[..cut].trim_end());
}
