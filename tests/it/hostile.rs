//! Hostile input and the file system (issue 13): every input of the issue with
//! its right outcome (one table: arguments, files, status, words of the
//! message), the file-safety cases of the writing commands, and the seeded
//! in-process fuzz of mutated array files and of mutated claims files under a time and memory bound.

use super::analyze::{data, mutate, Below, SEEDS};
use crate::mutation;
use quickcheck::Gen;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("redimu-hostile-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs the binary in `dir` with a time bound; (output, seconds).
fn run_in(dir: &Path, args: &[&str], bound: Duration) -> (Output, f64) {
    let t = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .current_dir(dir)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("the binary runs");
    loop {
        if child.try_wait().unwrap().is_some() {
            break;
        }
        if t.elapsed() > bound {
            let _ = child.kill();
            panic!("redimu {args:?} ran over {bound:?}");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    (child.wait_with_output().unwrap(), t.elapsed().as_secs_f64())
}

/// One case: the files to create, the arguments, the status, the words.
struct Case {
    files: &'static [(&'static str, &'static str)],
    args: &'static [&'static str],
    status: i32,
    words: &'static [&'static str],
}

macro_rules! arr {
    ($first:expr) => {
        concat!("[[sensor]]\nname = \"a\"\naxis = [", $first, ", 0, 0]\n", "[[sensor]]\nname = \"b\"\naxis = [0, 1, 0]\n[[sensor]]\nname = \"c\"\naxis = [0, 0, 1]\n")
    };
}

const CASES: &[Case] = &[
    // Resources: values past the budget are refused, quickly, naming what.
    Case { files: &[("a.toml", arr!("\"((2^1000)^1000)^1000\""))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:3:", "over the budget", "bits"] },
    Case { files: &[("a.toml", arr!("\"sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(2))))))))))\""))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:3:", "over the budget", "square roots"] },
    Case { files: &[("a.toml", arr!("\"sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11)+sqrt(13)+sqrt(17)+sqrt(19)\""))], args: &["analyze", "a.toml"], status: 2, words: &["over the budget", "square roots"] },
    Case { files: &[("a.toml", arr!("\"12345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890123456789012345678901234567890\""))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:3:", "320 digits", "over the budget"] },
    Case { files: &[("a.toml", arr!("\"root((x^1000)^1000-2,1,2)\""))], args: &["analyze", "a.toml"], status: 2, words: &["over the budget"] },
    Case { files: &[], args: &["parity", "6S", "--u", "(((1/2)^1000)^1000)^1000"], status: 2, words: &["--u", "over the budget"] },
    Case { files: &[], args: &["parity", "6S", "--u", "1/9999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999"], status: 2, words: &["--u", "digits"] },
    Case { files: &[], args: &["analyze", "/dev/zero"], status: 2, words: &["/dev/zero", "not a regular file"] },
    Case { files: &[], args: &["analyze", "."], status: 2, words: &["a folder"] },
    Case { files: &[("a.toml", "[[cone]]\nn = 40\nhalf_angle_deg = 50.3\n")], args: &["analyze", "a.toml", "--limit", "18446744073709551615"], status: 2, words: &["--limit", "between 1 and"] },
    Case { files: &[("a.toml", "[[sensor]]\nname = \"a\"\naxis = [1, 0, 0]\nsigma = \"((2^1000)^1000)^1000\"\n[[sensor]]\nname = \"b\"\naxis = [0, 1, 0]\n[[sensor]]\nname = \"c\"\naxis = [0, 0, 1]\n")], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:4:", "over the budget", "bits"] },
    // Work: accepted values whose exact analysis is over the work budget.
    // budget/exact16_120digits.toml: its closed forms of m ≥ 1 are past the sums' bits and
    // skipped with the reason, exit 0 in 6.1 s of CPU (43.7 s wall at load average 12):
    // too slow for this table's 60 s wall bound under load (docs/robustness.md).
    Case { files: &[("a.toml", include_str!("../data/budget/tower4_6.toml"))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml: the array as a whole", "degree 16", "work budget", "units of about 1 ms", "plain TOML float"] },
    Case { files: &[("a.toml", include_str!("../data/budget/6S_sigma_tiny.toml"))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:12:9: sensor 'c': sigma makes the work", "E_R²(u)", "work budget", "units of about 1 ms"] },
    Case { files: &[("a.toml", include_str!("../data/budget/tower4_6.toml"))], args: &["plot", "a.toml", "--out", "."], status: 2, words: &["a.toml: the array as a whole", "work budget"] },
    // Within the budget since the minimiser was made cheaper (27 s, then refused, before).
    Case { files: &[("a.toml", include_str!("../data/budget/family6.toml"))], args: &["analyze", "a.toml"], status: 0, words: &[] },
    // Exit statuses.
    Case { files: &[], args: &["parity", "3S", "--simulate"], status: 2, words: &["no parity space"] },
    // Messages: the user's text, their line, Unicode named or accepted.
    Case { files: &[("a.toml", arr!("\"\u{2212}1\""))], args: &["analyze", "a.toml"], status: 0, words: &[] },
    Case { files: &[("a.toml", arr!("\"1\u{e9}\""))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:3:", "U+00E9"] },
    // A negative power of zero at its column (it had no column, in the words of the α-ring).
    Case { files: &[("a.toml", arr!("\"1+0^-1\""))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:3:", "'1+0^-1': column 4: division by zero"] },
    Case { files: &[], args: &["accuracy", "6S", "--u", "2^99999999999999999999"], status: 2, words: &["column 3: exponent larger than 1000"] },
    Case { files: &[], args: &["parity", "6S", "--u", "root(x^2-1/2, 0.25, 0.5)"], status: 2, words: &["root(x^2-1/2, 0.25, 0.5)", "between 0.25 and 0.5"] },
    Case { files: &[("a.toml", "[[cone]]\nn = 5\ncos = \"c\"\nsin = \"sin(30)\"\n")], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:4:", "'sin(30)'"] },
    Case { files: &[("a.toml", "[[triad]]\nrotation = [[\"cos(1)\", 0, 0], [0, 1, 0], [0, 0, 1]]\n")], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:2:", "'cos(1)'", "row 1 entry 1"] },
    Case { files: &[("a.toml", arr!("\"1+(((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((((\""))], args: &["analyze", "a.toml"], status: 2, words: &["a.toml:3:", "characters)"] },
    // Finite float axes are normalised; weights have a lower bound.
    Case { files: &[("a.toml", arr!("1e-170"))], args: &["analyze", "a.toml"], status: 0, words: &[] },
    Case { files: &[("a.toml", arr!("1e200"))], args: &["analyze", "a.toml"], status: 0, words: &[] },
    Case { files: &[], args: &["optimize", "--n", "4", "--objective", "5e-324*er(1)", "--quiet"], status: 2, words: &["weight", "between"] },
    // File safety: only regular files are replaced; set checks before work.
    Case { files: &[("folder/x", "")], args: &["optimize", "--n", "4", "--starts", "2", "--quiet", "--write", "folder"], status: 2, words: &["folder", "a folder"] },
    Case { files: &[], args: &["optimize", "--n", "4", "--starts", "2", "--quiet", "--write", "/dev/null"], status: 2, words: &["/dev/null", "a device"] },
    Case { files: &[], args: &["optimize", "--table", "/dev/null"], status: 2, words: &["/dev/null", "a device"] },
    Case { files: &[], args: &["derive", "--out", "x"], status: 2, words: &["--errata"] },
    Case { files: &[], args: &["derive", "--out", "p", "--errata", "p/README.md"], status: 2, words: &["inside the folder"] },
    Case { files: &[("p/s3-geometry.md/x", "")], args: &["derive", "--out", "p", "--errata", "e.md"], status: 2, words: &["p/s3-geometry.md", "a folder"] },
    Case { files: &[("f/fig13.svg/x", "")], args: &["plot", "--out", "f"], status: 2, words: &["f/fig13.svg", "a folder"] },
    Case { files: &[("r", "")], args: &["plot", "--out", "r"], status: 2, words: &["r: is", "not a folder"] },
    // Red-team pass 2: a target written with a final '/' names a folder (it was refused
    // only at the write, after the search or the derivation, leaving the new folder).
    Case { files: &[], args: &["optimize", "--n", "4", "--starts", "2", "--quiet", "--write", "new/"], status: 2, words: &["new/: ends with '/'"] },
    Case { files: &[], args: &["derive", "--out", "d", "--errata", "e.md/"], status: 2, words: &["e.md/: ends with '/'"] },
    // `check --derive` onto its own claims file replaced it with the document; onto a
    // regular file it was refused after the claims were decided.
    Case { files: &[("c.md", CLAIMS_3S)], args: &["check", "c.md", "--derive", "."], status: 2, words: &["c.md: is the input file c.md"] },
    Case { files: &[("c.toml", CLAIMS_3S), ("r", "")], args: &["check", "c.toml", "--derive", "r"], status: 2, words: &["r: is a regular file, not a folder"] },
    // `analyze --csv FILE` was refused after the analysis.
    Case { files: &[("a.toml", arr!("1")), ("r", "")], args: &["analyze", "a.toml", "--csv", "r"], status: 2, words: &["r: is a regular file, not a folder"] },
];

/// A claims file of one claim about 3S (for the cases of `check`).
const CLAIMS_3S: &str = "[[array]]\nid = \"t\"\nsystem = \"3S\"\n\n[[claim]]\nid = \"c\"\nstatement = \"s\"\nsource = \"t\"\nkind = \"parity_dimension\"\narray = \"t\"\nvalue = \"0\"\n";

/// Runs one case in a fresh folder and checks its outcome: no panic, the
/// status, the words; a refusal within 10 s, under 400 bytes, nothing on stdout.
fn check_case(
    name: &str,
    files: &[(&str, &str)],
    args: &[&str],
    status: i32,
    words: &[&str],
) -> f64 {
    let dir = scratch(name);
    for (name, text) in files {
        let p = dir.join(name);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, text).unwrap();
    }
    let (out, secs) = run_in(&dir, args, Duration::from_secs(60));
    let err = String::from_utf8_lossy(&out.stderr);
    let shown: Vec<String> = args.iter().map(|a| cut(a)).collect();
    assert!(!err.contains("panicked"), "{shown:?} panicked: {err}");
    assert_eq!(out.status.code(), Some(status), "{shown:?}: {err}");
    for w in words {
        assert!(err.contains(w), "{shown:?}: '{w}' not in: {err}");
    }
    if status == 2 {
        assert!(out.stdout.is_empty(), "{shown:?} wrote to stdout");
        assert!(secs < 10.0, "{shown:?} took {secs:.1} s to refuse");
        assert!(
            err.len() < 400,
            "{shown:?}: a message of {} bytes",
            err.len()
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
    secs
}

/// An argument as a failure message shows it: cut to 80 characters.
fn cut(a: &str) -> String {
    if a.chars().count() <= 80 {
        a.to_string()
    } else {
        format!(
            "{}… ({} characters)",
            a.chars().take(80).collect::<String>(),
            a.chars().count()
        )
    }
}

#[test]
fn every_hostile_input_has_its_outcome() {
    for (i, c) in CASES.iter().enumerate() {
        check_case(&format!("case{i}"), c.files, c.args, c.status, c.words);
    }
    // The refused `check --derive .` left its claims file as it was; a refused target
    // leaves no folder behind.
    let dir = scratch("kept-input");
    std::fs::write(dir.join("c.md"), CLAIMS_3S).unwrap();
    let (out, _) = run_in(
        &dir,
        &["check", "c.md", "--derive", "."],
        Duration::from_secs(60),
    );
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(dir.join("c.md")).unwrap(),
        CLAIMS_3S
    );
    let (out, _) = run_in(
        &dir,
        &["derive", "--out", "d", "--errata", "e.md/"],
        Duration::from_secs(60),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(!dir.join("d").exists(), "derive left its folder");
    let _ = std::fs::remove_dir_all(&dir);
}

/// The set analyses (issue 13, part 2): each accepted within its own work charge on
/// one input and refused by it on another (not by the accuracy report's, which these
/// commands do not run), the refusal within 5 s, naming the file (or `--u`), the
/// array and the analysis.
const SET_CASES: &[Case] = &[
    // The exact reliability (rank of every set of kept sensors) of `check`'s `tolerates`.
    Case {
        files: &[(
            "c.toml",
            include_str!("../data/budget/claims_tolerates16.toml"),
        )],
        args: &["check", "c.toml"],
        status: 0,
        words: &[],
    },
    Case {
        files: &[(
            "c.toml",
            include_str!("../data/budget/claims_tolerates_big16.toml"),
        )],
        args: &["check", "c.toml"],
        status: 2,
        words: &[
            "c.toml: array 'a', the exact reliability",
            "65399 sets",
            "work budget",
            "10000 units of about 1 ms",
        ],
    },
    // The exact detection and isolation of `check`'s `fdi`.
    Case {
        files: &[(
            "c.toml",
            include_str!("../data/budget/claims_fdi16_k1.toml"),
        )],
        args: &["check", "c.toml"],
        status: 0,
        words: &[],
    },
    Case {
        files: &[(
            "c.toml",
            include_str!("../data/budget/claims_fdi16_k6.toml"),
        )],
        args: &["check", "c.toml"],
        status: 2,
        words: &[
            "c.toml: claim 'a.claim': array 'a', the exact detection and isolation",
            "6 failure(s) of 16 sensors",
            "work budget",
        ],
    },
    // The parity analysis at an exact angle: 159-bit u, 2029-bit u (about 15 s unmetered).
    Case {
        files: &[],
        args: &["parity", "6S", "--u", "1/3^100"],
        status: 0,
        words: &[],
    },
    Case {
        files: &[],
        args: &["parity", "6S", "--u", "2/3+1/(3^1000*3^280)"],
        status: 2,
        words: &[
            "--u: the parity analysis of 6S at",
            "work budget",
            "10000 units",
        ],
    },
];

#[test]
fn set_analyses_are_metered() {
    for (i, c) in SET_CASES.iter().enumerate() {
        let secs = check_case(&format!("set{i}"), c.files, c.args, c.status, c.words);
        if c.status == 2 {
            assert!(secs < 5.0, "{:?}: refused after {secs:.1} s", c.args);
        }
    }
}

/// The exact analysis over failed parts charges its own work: ten exact sensors, each
/// its own part, whose part sums (about 6 s unmetered) are over the budget by
/// themselves, refused before that work; a file of `tests/data` is within it.
#[test]
fn part_failures_are_metered() {
    use redimu::algebra::budget::WorkMeter;
    use redimu::analyses::part_failures::analyze_parts;
    let run = |file: &str| {
        let arr = redimu::array::file::read(&super::analyze::data(file)).unwrap();
        let unit = arr.unit_axes_at(45.0);
        let t = thread_cpu_seconds();
        let place = arr.exact.as_ref().unwrap().work_place.clone();
        let r = analyze_parts(&arr, &unit, None, &mut WorkMeter::default().at(place));
        (r, thread_cpu_seconds() - t)
    };
    let (ok, _) = run("imu4_groups.toml");
    assert!(matches!(ok, Ok(Ok(_))), "{ok:?}");
    let (refused, secs) = run("budget/parts10.toml");
    let why = refused.expect_err("over the budget").to_string();
    for w in [
        "parts10.toml: the array as a whole",
        "the exact analysis over failed parts",
        "the E_R² sums over failed parts",
        "work budget",
    ] {
        assert!(why.contains(w), "'{w}' not in: {why}");
    }
    // CPU time of this thread, not wall time: the bound holds whatever else the
    // machine runs (unmetered, this file takes about 6 s of CPU).
    assert!(secs < 3.0, "refused after {secs:.1} s of CPU");
}

/// The CPU time this thread has used, in seconds (`CLOCK_THREAD_CPUTIME_ID`).
fn thread_cpu_seconds() -> f64 {
    let mut ts = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid timespec for clock_gettime to write.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime");
    ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
}

/// The long texts of issue 13, built here: literals of 1000 and 2000 digits,
/// `0.<1000 zeros>1`, `sqrt` nested 50 times, `--u 1/<1000 nines>`, a 100 KB
/// entry (quoted cut), and `derive --out` onto a regular file.
#[test]
fn long_hostile_texts_are_refused_quickly() {
    let entry = |e: &str| {
        format!(
            "[[sensor]]\nname = \"a\"\naxis = [\"{e}\", 0, 0]\n[[sensor]]\nname = \"b\"\naxis = [0, 1, 0]\n[[sensor]]\nname = \"c\"\naxis = [0, 0, 1]\n"
        )
    };
    let cases: Vec<(String, Vec<&str>)> = vec![
        (
            entry(&"7".repeat(1000)),
            vec!["a.toml:3:", "1000 digits", "over the budget"],
        ),
        (
            entry(&"7".repeat(2000)),
            vec!["a.toml:3:", "2000 digits", "over the budget"],
        ),
        (
            entry(&format!("0.{}1", "0".repeat(1000))),
            vec!["a.toml:3:", "digits", "over the budget"],
        ),
        (
            entry(&format!("{}2{}", "sqrt(".repeat(50), ")".repeat(50))),
            vec!["a.toml:3:", "over the budget", "square roots"],
        ),
        (
            entry(&format!("1+{}", "1".repeat(100_000))),
            vec!["a.toml:3:", "characters)"],
        ),
    ];
    for (i, (text, words)) in cases.iter().enumerate() {
        check_case(
            &format!("long{i}"),
            &[("a.toml", text)],
            &["analyze", "a.toml"],
            2,
            words,
        );
    }
    let nines = format!("1/{}", "9".repeat(1000));
    check_case(
        "nines",
        &[],
        &["parity", "6S", "--u", &nines],
        2,
        &["--u", "digits"],
    );
    check_case(
        "derive-onto-file",
        &[("r", "kept")],
        &["derive", "--out", "r", "--errata", "e.md"],
        2,
        &["r: is", "not a folder"],
    );
}

/// Names, keys and command-line texts of 100 KB (the red-team pass of issue 13): each
/// refused at its own line, quoted cut to 60 characters, so the message stays under
/// 400 bytes (`check_case`), where it echoed the whole text before (100 to 200 KB).
#[test]
fn long_names_and_texts_are_quoted_cut() {
    let long = "N".repeat(100_000);
    let three = |extra: &str| {
        format!(
            "{extra}[[sensor]]\nname = \"b\"\naxis = [0, 1, 0]\n[[sensor]]\nname = \"c\"\naxis = [0, 0, 1]\n[[sensor]]\nname = \"d\"\naxis = [1, 1, 1]\n"
        )
    };
    let files: Vec<(String, Vec<String>)> = vec![
        // A sensor name, before the bad entry of its sensor is read.
        (
            three(&format!("[[sensor]]\nname = \"{long}\"\naxis = [\"1x\", 0, 0]\n")),
            vec!["a.toml:2:".into(), "sensor name".into(), "at most 60 characters".into()],
        ),
        // The same name twice.
        (
            three(&format!("[[sensor]]\nname = \"{long}\"\naxis = [1, 0, 0]\n[[sensor]]\nname = \"{long}\"\naxis = [0, 1, 0]\n")),
            vec!["a.toml:2:".into(), "sensor name".into()],
        ),
        // A group, and a group named as a sensor.
        (
            three(&format!("[[sensor]]\nname = \"a\"\ngroup = \"{long}\"\naxis = [1, 0, 0]\n")),
            vec!["a.toml:3:".into(), "group".into(), "(100000 characters)".into()],
        ),
        // A generator's prefix, a solid's kind, an array title.
        (
            format!("[[triad]]\nname = \"{long}\"\nrotation = [[1, 0, 0], [0, 1, 0], [0, 0, \"1x\"]]\n"),
            vec!["a.toml:2:".into(), "name prefix".into()],
        ),
        (
            format!("[[solid]]\nkind = \"{long}\"\n"),
            vec!["a.toml:2:".into(), "solid: kind".into()],
        ),
        (
            three(&format!("name = \"{long}\"\n")),
            vec!["a.toml:1:".into(), "array name".into(), "200 characters".into()],
        ),
        // An unknown key, as the TOML reader names it.
        (
            three(&format!("{long} = 1\n")),
            vec!["a.toml:1:".into(), "unknown field".into(), "(100000 characters)".into()],
        ),
    ];
    for (i, (text, words)) in files.iter().enumerate() {
        let words: Vec<&str> = words.iter().map(String::as_str).collect();
        check_case(
            &format!("name{i}"),
            &[("a.toml", text)],
            &["analyze", "a.toml"],
            2,
            &words,
        );
    }
    let claims = format!(
        "[[array]]\nid = \"a\"\nsystem = \"6S\"\n[[claim]]\nid = \"{long}\"\nstatement = \"x\"\nsource = \"y\"\nkind = \"er2\"\narray = \"a\"\nm = 0\nvalue = \"3/2\"\n"
    );
    check_case(
        "claim-id",
        &[("c.toml", &claims)],
        &["check", "c.toml"],
        2,
        &["c.toml:5:", "claim id", "characters)"],
    );
    let args: Vec<(Vec<&str>, &str)> = vec![
        (vec!["accuracy", "6S", "--u", &long], "--u"),
        (vec!["verify", "--only", &long], "no claim id"),
        (
            vec!["optimize", "--n", "4", "--quiet", "--objective", &long],
            "unknown term",
        ),
        (vec!["parity", &long], "unknown system"),
    ];
    for (i, (args, word)) in args.iter().enumerate() {
        check_case(&format!("arg{i}"), &[], args, 2, &[word, "characters)"]);
    }
}

/// Control characters of the user's text (ESC, BEL, NUL, a newline) are named or
/// escaped in a message, never printed raw (they would move the cursor or recolour
/// the terminal): a name holding one is refused at its line.
#[test]
fn control_characters_are_never_echoed_raw() {
    let cases: &[(&str, &[&str])] = &[
        (
            "[[sensor]]\nname = \"a\\u001b[2J\"\naxis = [1, 0, 0]\n",
            &["a.toml:2:", "control character (U+001B)", "\\u{1b}"],
        ),
        (
            "[[sensor]]\nname = \"a\"\naxis = [\"1+\\u001b[31m\\u0007\", 0, 0]\n[[sensor]]\nname = \"b\"\naxis = [0, 1, 0]\n[[sensor]]\nname = \"c\"\naxis = [0, 0, 1]\n",
            &["a.toml:3:", "U+001B", "\\u{1b}"],
        ),
        (
            "[[sensor]]\nname = \"a\\nb\"\naxis = [1, 0, 0]\n",
            &["a.toml:2:", "(U+000A)", "\\n"],
        ),
    ];
    for (i, (text, words)) in cases.iter().enumerate() {
        let dir = scratch(&format!("ctrl{i}"));
        std::fs::write(dir.join("a.toml"), text).unwrap();
        let (out, _) = run_in(&dir, &["analyze", "a.toml"], Duration::from_secs(60));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{err}");
        for w in *words {
            assert!(err.contains(w), "'{w}' not in: {err:?}");
        }
        let raw = err.trim_end().chars().find(|c| c.is_control());
        assert_eq!(raw, None, "a raw control character in: {err:?}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// `--alpha` whose sin²α rounds to 0 or 1 in f64 (accuracy, analyze) is refused as
/// `--u 0` is, where it was evaluated at u = 0 (exit 0) before; an α that rounds to
/// 90 is refused quoting the decimal typed, not its rounding.
#[test]
fn alpha_at_the_ends_is_refused_in_the_users_words() {
    let six = include_str!("../data/6S.toml");
    let cases: &[(&[&str], &[&str])] = &[
        (
            &["accuracy", "6S", "--alpha", "1e-300"],
            &["--alpha 1e-300", "rounds to 0"],
        ),
        (
            &["analyze", "6S.toml", "--alpha", "1e-300"],
            &["--alpha 1e-300", "rounds to 0"],
        ),
        (
            &["accuracy", "6S", "--alpha", "89.99999999999"],
            &["--alpha 89.99999999999", "rounds to 1"],
        ),
        (
            &["accuracy", "6S", "--alpha", "89.99999999999999999999"],
            &["'89.99999999999999999999'", "rounds to 90"],
        ),
        (
            &["parity", "6S", "--alpha", "89.99999999999999999999"],
            &["'89.99999999999999999999'", "rounds to 90"],
        ),
    ];
    for (i, (args, words)) in cases.iter().enumerate() {
        check_case(&format!("alpha{i}"), &[("6S.toml", six)], args, 2, words);
    }
    // Parity reads α at the precision typed: a tiny α is an angle of the family there.
    check_case(
        "alpha-parity",
        &[],
        &["parity", "6S", "--alpha", "1e-300"],
        0,
        &[],
    );
}

/// The simulation's σ and fault sizes at the ends of their ranges: the rates do not
/// depend on σ (the χ² test and the likelihood test are scale free), so the table at
/// σ = 1e-100 and 1e100 is the table at σ = 1; past the ranges (σ = 1e160, b = 1e160)
/// the squares left the f64 range and the rates printed were wrong (exit 0): refused.
#[test]
fn simulation_sigma_and_bias_stay_in_range() {
    let rows = |sigma: &str| {
        let dir = scratch(&format!("sim{sigma}"));
        let args = [
            "parity",
            "6S",
            "--simulate",
            "--trials",
            "2000",
            "--bias",
            "0,5,1e50",
            "--sigma",
            sigma,
        ];
        let (out, _) = run_in(&dir, &args, Duration::from_secs(120));
        let text = String::from_utf8_lossy(&out.stdout).to_string();
        assert_eq!(
            out.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let _ = std::fs::remove_dir_all(&dir);
        let table: Vec<String> = text
            .lines()
            .skip_while(|l| !l.trim_start().starts_with("b  detect"))
            .skip(1)
            .map(String::from)
            .collect();
        assert_eq!(table.len(), 3, "{text}");
        table
    };
    let unit = rows("1");
    // b = 1e50: every fault detected and isolated.
    assert!(unit[2].contains(" 1.000000 "), "{}", unit[2]);
    assert_eq!(rows("1e-100"), unit);
    assert_eq!(rows("1e100"), unit);
    let refused: &[(&[&str], &[&str])] = &[
        (
            &["parity", "6S", "--simulate", "--sigma", "1e160"],
            &["--sigma 1e160", "f64 range"],
        ),
        (
            &["parity", "6S", "--simulate", "--sigma", "1e-200"],
            &["--sigma 1e-200", "f64 range"],
        ),
        (
            &["parity", "6S", "--simulate", "--bias", "0,1e160"],
            &["--bias 1e160", "at most 1e50"],
        ),
    ];
    for (i, (args, words)) in refused.iter().enumerate() {
        check_case(&format!("simrange{i}"), &[], args, 2, words);
    }
}

/// `derive --out p --errata p/../e.md` puts the errata beside `p`, not inside it: the
/// `..` of a target is resolved as the system resolves it (it was refused as "inside
/// the folder of the derivations" before, whether or not `p` existed).
#[test]
fn a_target_through_dotdot_is_where_the_system_puts_it() {
    use redimu::outputs::files::resolved;
    let dir = scratch("dotdot");
    std::fs::create_dir_all(dir.join("p")).unwrap();
    for out in ["p", "q"] {
        let errata = dir.join(out).join("..").join("e.md");
        assert_eq!(resolved(&errata), resolved(&dir.join("e.md")), "{out}");
        assert!(
            !resolved(&errata).starts_with(resolved(&dir.join(out))),
            "{out}"
        );
    }
    let (out, _) = run_in(
        &dir,
        &["derive", "--out", "p", "--errata", "p/../p/e.md"],
        Duration::from_secs(60),
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("inside the folder"));
    let _ = std::fs::remove_dir_all(&dir);
}

/// A closed standard output (`redimu verify >&-`) is refused before any work,
/// status 2 with a message; a standard output on /dev/null is not closed.
#[test]
fn closed_stdout_is_refused() {
    let sh = |script: &str| {
        let t = Instant::now();
        let out = Command::new("sh")
            .args(["-c", script, "sh", env!("CARGO_BIN_EXE_redimu")])
            .output()
            .expect("sh runs");
        (out, t.elapsed().as_secs_f64())
    };
    let (out, secs) = sh("exec \"$1\" verify >&-");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("standard output is closed"), "{err}");
    assert!(secs < 5.0, "refused after {secs:.1} s: after the work");
    let (out, _) = sh("exec \"$1\" accuracy 3S > /dev/null");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

/// A standard output that cannot take the result (a full device) is exit 2 with a
/// message, not exit 1 or silence.
#[test]
fn full_stdout_is_exit_2_with_a_message() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // no /dev/full on this system: nothing to test
    };
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .arg("verify")
        .stdout(full)
        .output()
        .expect("redimu runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("standard output"), "no message: {err}");
}

/// A target folder that cannot be created (below /proc, which no user, root
/// included, can write) is exit 2 naming the path, before any work, nothing written.
#[test]
fn an_unwritable_target_folder_is_exit_2_naming_it() {
    if !Path::new("/proc/self").exists() {
        return; // no procfs: nothing to test
    }
    for args in [
        &["plot", "--out", "/proc/redimu-figures"][..],
        &[
            "derive",
            "--out",
            "/proc/redimu-proofs",
            "--errata",
            "/proc/redimu-errata.md",
        ][..],
    ] {
        let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
            .args(args)
            .output()
            .expect("redimu runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            err.contains("/proc"),
            "{args:?}: the folder is not named: {err}"
        );
        assert!(out.stdout.is_empty(), "{args:?}: output on a refusal");
    }
}

/// A FIFO as input is refused without blocking; as a target it is left alone;
/// a symbolic link is not followed over.
#[test]
fn fifos_and_links_are_refused() {
    let dir = scratch("fifo");
    let ok = Command::new("mkfifo").arg(dir.join("ff")).status();
    if ok.is_ok_and(|s| s.success()) {
        let (out, _) = run_in(&dir, &["analyze", "ff"], Duration::from_secs(10));
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("not a regular file"));
        let (out, _) = run_in(
            &dir,
            &["optimize", "--table", "ff"],
            Duration::from_secs(10),
        );
        assert_eq!(out.status.code(), Some(2));
        assert!(String::from_utf8_lossy(&out.stderr).contains("a FIFO"));
    }
    std::fs::write(dir.join("kept"), "old").unwrap();
    std::os::unix::fs::symlink(dir.join("kept"), dir.join("link")).unwrap();
    let args = [
        "optimize", "--n", "4", "--starts", "2", "--quiet", "--write", "link",
    ];
    let (out, _) = run_in(&dir, &args, Duration::from_secs(30));
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("a symbolic link"));
    assert_eq!(std::fs::read_to_string(dir.join("kept")).unwrap(), "old");
    assert!(std::fs::symlink_metadata(dir.join("link"))
        .unwrap()
        .file_type()
        .is_symlink());
    let _ = std::fs::remove_dir_all(&dir);
}

/// A claims file, and an array file it names, are read as an array file is
/// (`array::file::read_user_file`): a FIFO is refused without blocking, a file over
/// 1 MiB is refused without being read, each with exit 2 naming the path.
#[test]
fn claims_files_are_capped_and_fifos_refused() {
    let dir = scratch("claims-cap");
    let claim = "[[claim]]\nid = \"c\"\nstatement = \"s\"\nsource = \"t\"\narray = \"a\"\n\
                 kind = \"parity_dimension\"\nvalue = \"1\"\n";
    // Over the cap: a comment line long enough, then a valid file.
    let big = format!(
        "# {}\n[[array]]\nid = \"a\"\nsystem = \"4S-1\"\n{claim}",
        "x".repeat(1 << 20)
    );
    std::fs::write(dir.join("big.toml"), big).unwrap();
    let named = format!("[[array]]\nid = \"a\"\nfile = \"ff\"\n{claim}");
    std::fs::write(dir.join("named.toml"), named).unwrap();
    let mut cases = vec![(
        "big.toml",
        "big.toml: 1048",
        "a claims file may have at most 1048576 bytes",
    )];
    let fifo = Command::new("mkfifo").arg(dir.join("ff")).status();
    if fifo.is_ok_and(|s| s.success()) {
        cases.push((
            "ff",
            "ff: is not a regular file",
            "a claims file must be a regular file",
        ));
        cases.push((
            "named.toml",
            "array 'a':",
            "ff: is not a regular file (a FIFO",
        ));
    }
    for (file, place, what) in cases {
        // A read that blocked would be killed (and fail) at the bound.
        let (out, _) = run_in(&dir, &["check", file], Duration::from_secs(10));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{file}: {err}");
        assert!(err.contains(place) && err.contains(what), "{file}: {err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `derive` replaces only the files it writes, leaves hand-written files and
/// other folders of `--out` alone, and leaves no staging folder behind; a
/// refused run changes nothing.
#[test]
fn derive_swaps_in_only_its_files() {
    let dir = scratch("derive");
    std::fs::create_dir_all(dir.join("p/checker/src")).unwrap();
    std::fs::write(dir.join("p/checker/src/main.rs"), "fn main() {}\n").unwrap();
    std::fs::write(dir.join("p/claims.toml"), "# mine\n").unwrap();
    std::fs::write(dir.join("p/README.md"), "old\n").unwrap();
    let (out, _) = run_in(
        &dir,
        &["derive", "--out", "p", "--errata", "p/e.md"],
        Duration::from_secs(300),
    );
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        std::fs::read_to_string(dir.join("p/README.md")).unwrap(),
        "old\n"
    );
    let (out, _) = run_in(
        &dir,
        &["derive", "--out", "p", "--errata", "docs/e.md"],
        Duration::from_secs(300),
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("p/claims.toml")).unwrap(),
        "# mine\n"
    );
    assert!(dir.join("p/checker/src/main.rs").is_file());
    assert!(std::fs::read_to_string(dir.join("p/README.md"))
        .unwrap()
        .starts_with("# "));
    assert!(dir.join("docs/e.md").is_file());
    let mut names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["docs", "p"], "a staging folder was left behind");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A set of files is written whole or not at all.
#[test]
fn a_set_is_written_whole_or_not_at_all() {
    use redimu::outputs::files::write_files;
    let dir = scratch("set");
    std::fs::write(dir.join("a"), "old a").unwrap();
    std::fs::create_dir(dir.join("b")).unwrap();
    let set = |names: &[&str]| -> Vec<(PathBuf, String)> {
        names
            .iter()
            .map(|n| (dir.join(n), format!("new {n}")))
            .collect()
    };
    assert!(write_files(&set(&["a", "b"])).is_err());
    assert_eq!(std::fs::read_to_string(dir.join("a")).unwrap(), "old a");
    assert!(dir.join("b").is_dir());
    write_files(&set(&["a", "c"])).unwrap();
    assert_eq!(std::fs::read_to_string(dir.join("a")).unwrap(), "new a");
    assert_eq!(std::fs::read_to_string(dir.join("c")).unwrap(), "new c");
    let n = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(n, 3, "a, b, c and no staging folder");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A child's end: its exit status (`None`: killed by a signal), wall time, CPU time
/// (user + system) and peak resident memory, from `wait4` (its own `ru_maxrss`, in KiB).
struct Ended {
    status: Option<i32>,
    secs: f64,
    cpu_secs: f64,
    max_rss_kib: u64,
}

/// `struct rusage` of 64-bit Linux: two `timeval`s, then 14 `long`s, the
/// first of which is `ru_maxrss` (KiB).
#[repr(C)]
struct Rusage {
    utime: [i64; 2],
    stime: [i64; 2],
    maxrss: i64,
    _rest: [i64; 13],
}

extern "C" {
    fn wait4(pid: i32, status: *mut i32, options: i32, rusage: *mut Rusage) -> i32;
}

/// Waits for `child` by `wait4` (polling, `WNOHANG`), killing it past `bound`
/// (then the status is `None` and the time over the bound).
fn wait_measured(mut child: std::process::Child, started: Instant, bound: Duration) -> Ended {
    const WNOHANG: i32 = 1;
    let pid = child.id() as i32;
    let mut status = 0i32;
    let mut ru = Rusage {
        utime: [0; 2],
        stime: [0; 2],
        maxrss: 0,
        _rest: [0; 13],
    };
    let mut killed = false;
    loop {
        // SAFETY: pid is our own unreaped child; status and ru are valid for writes.
        let r = unsafe { wait4(pid, &mut status, if killed { 0 } else { WNOHANG }, &mut ru) };
        if r == pid {
            break;
        }
        assert!(r == 0, "wait4 failed: {}", std::io::Error::last_os_error());
        if started.elapsed() > bound {
            let _ = child.kill();
            killed = true;
        } else {
            std::thread::sleep(Duration::from_millis(2));
        }
    }
    let exited = status & 0x7f == 0;
    Ended {
        status: (exited && !killed).then_some((status >> 8) & 0xff),
        secs: started.elapsed().as_secs_f64(),
        cpu_secs: (ru.utime[0] + ru.stime[0]) as f64 + (ru.utime[1] + ru.stime[1]) as f64 * 1e-6,
        max_rss_kib: ru.maxrss.max(0) as u64,
    }
}

/// The 15-sensor example of docs/input.md (`tests/data/budget/input_md_15.toml`: a cone in α
/// over a tower of depth 4): its exact accuracy report forms the closed forms of m = 0 and
/// m = 1 and skips that of m = 2 (its α-field sum past the work budget,
/// `WorkMeter::check_alpha_sum`) with the reason, and every larger m (at least as many
/// failure sets) without work, in bounded CPU time of this thread (it was refused with
/// exit 2 at m = 2 before). The binary's `analyze` of it is not timed here: its exact
/// reliability (the angles of every set) is the slow part now (docs/robustness.md).
#[test]
fn the_15_sensor_example_skips_its_large_closed_forms_in_bounded_time() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/budget/input_md_15.toml"
    );
    let arr = redimu::array::file::read(Path::new(file)).unwrap();
    let before = thread_cpu_seconds();
    let acc = redimu::analyses::analyze::exact_accuracy(&arr)
        .unwrap()
        .expect("an exact array");
    let cpu = thread_cpu_seconds() - before;
    assert!(cpu < 20.0, "{cpu} s CPU");
    let rows = &acc.by_failures;
    assert_eq!(rows.len(), 13);
    for b in &rows[..2] {
        assert!(b.er2_skipped.is_none(), "m = {}", b.m);
        assert!(b.er2.is_some() || b.er2_tower.is_some(), "m = {}", b.m);
    }
    let own = rows[2].er2_skipped.as_ref().expect("m = 2 skipped");
    assert_eq!(own.after, None);
    for part in [
        "the exact E_R² sum over the common denominator",
        "work budget",
    ] {
        assert!(own.why.contains(part), "{part:?} not in {}", own.why);
    }
    for b in &rows[3..] {
        let s = b.er2_skipped.as_ref().expect("skipped after m = 2");
        assert_eq!(s.after, Some(2), "m = {}", b.m);
        assert!(b.er2.is_none() && b.er2_tower.is_none() && b.minimum.is_none());
    }
    assert_eq!(acc.er2_skipped_count(), 11);
    let text = redimu::outputs::accuracy::human(&acc);
    assert_eq!(text.matches("closed form not formed").count(), 1, "{text}");
    assert!(text.contains("nor those of m = 3 … 12"), "{text}");
}

/// Runs the binary with `args` as a child measured by `wait4` (killed past `bound` of
/// wall time): its end, its standard error and its standard output.
fn run_measured_out(args: &[&str], bound: Duration) -> (Ended, String, String) {
    let mut child = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let started = Instant::now();
    let read = |mut r: Box<dyn std::io::Read + Send>| {
        std::thread::spawn(move || {
            let mut s = String::new();
            r.read_to_string(&mut s).unwrap();
            s
        })
    };
    let err = read(Box::new(child.stderr.take().unwrap()));
    let out = read(Box::new(child.stdout.take().unwrap()));
    let ended = wait_measured(child, started, bound);
    (ended, err.join().unwrap(), out.join().unwrap())
}

/// [`run_measured_out`] without the standard output.
fn run_measured(args: &[&str], bound: Duration) -> (Ended, String) {
    let (ended, err, _) = run_measured_out(args, bound);
    (ended, err)
}

/// The whole `analyze` of the 15-sensor example (`tests/data/budget/input_md_15.toml`)
/// ends with status 0 in bounded CPU time of the child (`wait4`; about 2 s measured, it
/// ran past 600 s in the angles before they were charged as measured): the closed forms
/// of m = 0 and 1, the skip of m ≥ 2 with its reason, and the exact reliability refused
/// by the work budget and said so, the float route's P(R) in its place.
#[test]
fn the_15_sensor_example_is_analysed_in_bounded_time() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/budget/input_md_15.toml"
    );
    let (ended, err, out) = run_measured_out(&["analyze", file], Duration::from_secs(300));
    assert_eq!(ended.status, Some(0), "{err}");
    assert!(ended.cpu_secs < 20.0, "{} s CPU", ended.cpu_secs);
    for part in [
        "E_R(15,2)²: closed form not formed",
        "nor those of m = 3 … 12",
        "(float rank)",
        "the exact route was not run",
        "the exact reliability",
        "work budget",
    ] {
        assert!(out.contains(part), "{part:?} not in {out}");
    }
}

/// A family whose dets have parts in s and c over Q(√2, √3)
/// (`tests/data/budget/angles_deep.toml`; its first set's angles ran past 240 s of CPU
/// unmetered): `WorkMeter::check_angles` refuses the angles before they are sought.
/// `analyze` of it ends with status 0, every closed form whose singular angles are past
/// the budget skipped with that reason and the reliability said to hold at generic α
/// only, its rank exceptions not known; a `tolerates` claim on a family of unit axes over
/// the same tower (`claims_angles_deep.toml`, which needs the angles) is refused with
/// status 2, by its exact reliability's dense dets before the angles. Each within 10 s
/// of the child's CPU time.
#[test]
fn deep_tower_angles_are_refused_before_the_work() {
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/budget/angles_deep.toml"
    );
    let (ended, err, out) = run_measured_out(&["analyze", file], Duration::from_secs(300));
    assert_eq!(ended.status, Some(0), "{err}");
    assert!(ended.cpu_secs < 10.0, "analyze: {} s CPU", ended.cpu_secs);
    for part in [
        "closed form not formed: the angles where a set of kept sensors loses rank",
        "at generic α only",
        "rank exceptions are not known",
        "work budget",
    ] {
        assert!(out.contains(part), "{part:?} not in {out}");
    }
    let claims = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/budget/claims_angles_deep.toml"
    );
    let (ended, err) = run_measured(&["check", claims], Duration::from_secs(300));
    assert_eq!(ended.status, Some(2), "{err}");
    assert!(ended.cpu_secs < 10.0, "check: {} s CPU", ended.cpu_secs);
    // Its normalised rows are dense over Q(√2, √3) (every coordinate non-zero), so the
    // exact reliability's dets are charged at D²/2 (`budget::tower_factor`) and refused
    // before the claim's angles are reached.
    for part in [
        "claims_angles_deep.toml: array 'deep', the exact reliability",
        "the determinant of a set of 3 kept sensors",
        "2 level(s) of square roots",
        "work budget",
    ] {
        assert!(err.contains(part), "{part:?} not in {err}");
    }
}

/// The parity-relation kinds of a claims file and a family's determinants (issue 13):
/// (file of `tests/data/budget/`, command, status, words of the message). Each hostile
/// file is refused by its own charge with exit 2 naming the file, the claim (or the
/// array) and what would be over the budget; each modest one is decided with exit 0.
const METERED_FILES: &[(&str, &str, i32, &[&str])] = &[
    ("claims_relation_modest.toml", "check", 0, &[]),
    (
        "claims_relation_big.toml",
        "check",
        2,
        &[
            "claims_relation_big.toml: claim 'big.never': array 'fam', relation 'r1'",
            "work budget",
            "10000 units",
        ],
    ),
    ("claims_span_modest.toml", "check", 0, &[]),
    (
        "claims_span_big.toml",
        "check",
        2,
        &[
            "claims_span_big.toml: claim 'big.span': array 'fam'",
            "work budget",
            "10000 units",
        ],
    ),
    ("claims_moves_modest.toml", "check", 0, &[]),
    (
        "claims_moves_big.toml",
        "check",
        2,
        &[
            "claims_moves_big.toml: claim 'big.moves': array 'fam', relation 'r1'",
            "work budget",
        ],
    ),
    ("claims_family_det_modest.toml", "check", 0, &[]),
    (
        "claims_family_det_big.toml",
        "check",
        2,
        &[
            "claims_family_det_big.toml: the array as a whole",
            "the rank of H (det HᵀH of every sensor)",
            "the determinant of a set of 8 kept sensors",
            "work budget",
        ],
    ),
    ("family_denoms_modest.toml", "check", 0, &[]),
    // Six axes of dense tower numbers over Q(√2, √3, √5, √7), 16-bit coefficients, turning
    // with 4α: refused when read (a set took 14.8 s, charged 1085 units at √D).
    (
        "family_dense_big.toml",
        "analyze",
        2,
        &[
            "family_dense_big.toml: the array as a whole",
            "the determinant of a set of 6 kept sensors",
            "4 level(s) of square roots",
            "work budget",
        ],
    ),
    (
        "family_denoms_big.toml",
        "check",
        2,
        &[
            "family_denoms_big.toml: array 'fam', the exact reliability",
            "the determinant of a set of 15 kept sensors",
            "work budget",
            "10000 units",
        ],
    ),
];

/// [`METERED_FILES`], each run as a child: its status and words, a refusal within 5 s
/// of the child's CPU time (`wait4`; 20 s for the family's dets, refused when their sum
/// passes the budget of about 10 s, at m = 1; the family over distinct denominators
/// within 5 s, where it ran 23 s when its sets were priced at one coordinate's bits), a
/// decided file within 60 s.
#[test]
fn relation_kinds_and_family_dets_are_metered() {
    run_budget_files(METERED_FILES, |file, status| {
        match (status, file.contains("family_det")) {
            (2, false) => 5.0,
            (2, true) => 20.0,
            _ => 60.0,
        }
    });
}

/// Runs each file of `tests/data/budget/` of `table` (file, command, status, words of the
/// message) as a child: no panic, its status, its words on stderr, and at most
/// `bound(file, status)` seconds of the child's CPU time (`wait4`).
fn run_budget_files(table: &[(&str, &str, i32, &[&str])], bound: impl Fn(&str, i32) -> f64) {
    for (file, cmd, status, words) in table {
        let path = format!("{}/tests/data/budget/{file}", env!("CARGO_MANIFEST_DIR"));
        let (ended, err) = run_measured(&[cmd, &path], Duration::from_secs(300));
        assert!(!err.contains("panicked"), "{file} panicked: {err}");
        assert_eq!(ended.status, Some(*status), "{file}: {err}");
        for w in *words {
            assert!(err.contains(w), "{file}: '{w}' not in: {err}");
        }
        let bound = bound(file, *status);
        assert!(
            ended.cpu_secs < bound,
            "{file}: {:.1} s of CPU (bound {bound} s)",
            ended.cpu_secs
        );
    }
}

/// The last unmetered paths of issue 13 (file of `tests/data/budget/`, command, status,
/// words of the message): the Gram determinant of the whole array when a file is read,
/// an `er2` claim on a fixed array, `et2` and `ex2` (one set), the lemmas' rank of each
/// set. Each hostile file is refused by its own charge, with exit 2 naming the file and
/// what would be over the budget; each modest one is decided with exit 0.
const UNMETERED_FILES: &[(&str, &str, i32, &[&str])] = &[
    ("claims_whole_gram_modest.toml", "check", 0, &[]),
    (
        "array_gram_big.toml",
        "analyze",
        2,
        &[
            "array_gram_big.toml: the array as a whole",
            "the rank of H (det HᵀH of every sensor)",
            "the determinant of a set of 3 kept sensors",
            "work budget",
        ],
    ),
    ("claims_er2_fixed_modest.toml", "check", 0, &[]),
    (
        "claims_er2_fixed_big.toml",
        "check",
        2,
        &[
            "claims_er2_fixed_big.toml: claim 'er2.pos': array 'a', E_R(16,8)²",
            "the exact E_R² sums would hold over",
            "work budget",
        ],
    ),
    ("claims_et2_modest.toml", "check", 0, &[]),
    // Decided since the family model is linear in √D, not D² (a tower of depth 8, its
    // rows sparse: 0.01 s of CPU, charged 107723 units before; docs/robustness.md).
    ("claims_et2_big.toml", "check", 0, &[]),
    // Sixteen E_T² of 15 rational rows of about 800-bit coordinates, each charged before
    // its det G and adj G (about 0.7 s each): the 13th is refused.
    (
        "claims_et2_many.toml",
        "check",
        2,
        &[
            "claims_et2_many.toml: claim 'et2.s13': array 'a', E_T² without s13",
            "the determinant of a set of 15 kept sensors",
            "work budget",
        ],
    ),
    ("claims_lemma_modest.toml", "check", 0, &[]),
    (
        "claims_lemma_big.toml",
        "check",
        2,
        &[
            "claims_lemma_big.toml: claim 'lem': array 'a', the rank of a set of sensors",
            "the determinant of a set of 3 kept sensors",
            "work budget",
        ],
    ),
];

/// [`UNMETERED_FILES`], each run as a child: its status and words, a refusal within 5 s
/// of the child's CPU time (`wait4`; 20 s for the sixteen E_T², refused when their sum
/// passes the budget of about 10 s), a decided file within 30 s; then `check --derive`
/// on the modest `er2` file (its certificates charged before they are formed), exit 0.
#[test]
fn whole_gram_fixed_er2_set_errors_and_lemmas_are_metered() {
    run_budget_files(UNMETERED_FILES, |file, status| {
        match (status, file.contains("et2_many")) {
            (2, false) => 5.0,
            (2, true) => 20.0,
            _ => 30.0,
        }
    });
    let dir = scratch("unmetered-derive");
    let path = format!(
        "{}/tests/data/budget/claims_er2_fixed_modest.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let out = dir.display().to_string();
    let (ended, err) = run_measured(
        &["check", &path, "--derive", &out],
        Duration::from_secs(300),
    );
    assert_eq!(ended.status, Some(0), "--derive: {err}");
    let doc = std::fs::read_to_string(dir.join("claims_er2_fixed_modest.md")).unwrap();
    assert!(
        doc.contains("\"kind\":\"er2\""),
        "no er2 certificate written"
    );
    assert!(
        ended.cpu_secs < 30.0,
        "--derive: {:.1} s of CPU",
        ended.cpu_secs
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The claim steps once bounded only by the value budget (issue 13, the last of them;
/// file of `tests/data/budget/`, command, status, words of the message): the rank of H
/// of `parity_dimension` and the null space of Hᵀ of `fdi`, each charged as a row
/// reduction of H (twelve claims on one family, refused before the last), and the exact
/// E_R² of the rational array a search found in `optimal` and `lower_bound`, charged as
/// an `er2` claim's (refused at its bits of sums). Each modest file is decided: exit 0,
/// or 3 for the `lower_bound` supported by search only.
const SEARCH_AND_H_RANK_FILES: &[(&str, &str, i32, &[&str])] = &[
    ("claims_parity_dimension_modest.toml", "check", 0, &[]),
    (
        "claims_parity_dimension_big.toml",
        "check",
        2,
        &[
            "claims_parity_dimension_big.toml: claim 'pd.",
            "array 'a', the parity space: the row reduction of H (6 × 3",
            "work budget",
        ],
    ),
    ("claims_fdi_null_modest.toml", "check", 0, &[]),
    (
        "claims_fdi_null_big.toml",
        "check",
        2,
        &[
            "claims_fdi_null_big.toml: claim 'fdi.",
            "array 'a', the parity space: the row reduction of Hᵀ (its null space",
            "work budget",
        ],
    ),
    ("claims_optimal_modest.toml", "check", 0, &[]),
    (
        "claims_optimal_big.toml",
        "check",
        2,
        &[
            "claims_optimal_big.toml: claim 'opt.er2': array 'the search's rational array of 16 axes', E_R(16,2)²",
            "the exact E_R² sums would hold over",
            "work budget",
        ],
    ),
    ("claims_lower_bound_modest.toml", "check", 3, &[]),
    (
        "claims_lower_bound_big.toml",
        "check",
        2,
        &[
            "claims_lower_bound_big.toml: claim 'lb.16': array 'the search's rational array of 16 axes', E_R(16,2)²",
            "the exact E_R² sums would hold over",
            "work budget",
        ],
    ),
];

/// Hostile entries of issue 13 (file of `tests/data/budget/`, command, status, words of
/// the message): the squared lengths of the axes (and a fixed array's rows scaled by
/// their largest entry) are charged before they are formed, after each operation of the
/// entries themselves, on the file's meter (`array::file`, [`WorkMeter::check_entry_ops`]),
/// and the outer products of a fixed array's exact sweep before the accuracy report forms
/// them (`exact_sweep::outer_product_ops`).
///
/// [`WorkMeter::check_entry_ops`]: redimu::algebra::budget::WorkMeter::check_entry_ops
const ENTRY_FILES: &[(&str, &str, i32, &[&str])] = &[
    (
        "entries_turn16.toml",
        "analyze",
        2,
        &[
            "entries_turn16.toml:8:9: sensor 's1': the squared length of its axis",
            "entries of degree 32",
            "work budget",
        ],
    ),
    (
        "entries_dense16.toml",
        "analyze",
        2,
        &[
            "entries_dense16.toml:5:9: sensor 's0': the squared length of its axis and the axis scaled",
            "4 level(s) of square roots",
            "work budget",
        ],
    ),
    (
        "sweep_dense16.toml",
        "analyze",
        2,
        &[
            "sweep_dense16.toml: the array as a whole",
            "its exact sweep: the 16 outer products",
            "4 level(s) of square roots",
            "work budget",
        ],
    ),
    (
        "quotients_dense8.toml",
        "analyze",
        2,
        &[
            "quotients_dense8.toml: the array as a whole",
            "E_R with m = 0 failed: the exact E_R² sum of 1 fraction(s) tr adj G_S / det G_S",
            "4 level(s) of square roots",
            "work budget",
        ],
    ),
];

/// [`SEARCH_AND_H_RANK_FILES`], each run as a child: its status and words, a refusal
/// within 8 s of the child's CPU time (`wait4`; the H files read a family of degree 16
/// in u and reduce H five times first, about 3 s), a decided file within 30 s.
#[test]
fn searches_and_row_reductions_of_h_are_metered() {
    run_budget_files(SEARCH_AND_H_RANK_FILES, |_, status| {
        if status == 2 {
            8.0
        } else {
            30.0
        }
    });
}

/// [`ENTRY_FILES`], each run as a child: its status and words, the refusal within 5 s of
/// the child's CPU time (`wait4`); unmetered, the first ran about 35 s and the second
/// over 60 s before any charge, the third 48 s user (stopped at 120 s wall) in the sweep,
/// the fourth 3.9 s, 1.7 s of it in the quotients of its E_R(8,0)² before the value was
/// refused (`docs/robustness.md`, "The entries of a file").
#[test]
fn entries_and_axis_lengths_are_metered() {
    run_budget_files(ENTRY_FILES, |_, _| 5.0);
}

/// The last unmetered inputs of issue 13 (file of `tests/data/budget/`, command, status,
/// words of the message): a generator's own expressions (`[[cone]]` cos and sin, a
/// `[[triad]]` or `[[solid]]` rotation), each operation charged on the file's meter as it
/// is checked, a refusal at the line and column where the expression was written; and the
/// parity-column index of an `optimal` claim with objective `parity`
/// ([`WorkMeter::check_parity_index`], charged before P = I − H G⁻¹ Hᵀ is formed).
///
/// [`WorkMeter::check_parity_index`]: redimu::algebra::budget::WorkMeter::check_parity_index
const GENERATOR_AND_PARITY_INDEX_FILES: &[(&str, &str, i32, &[&str])] = &[
    (
        "genmeter_cone_big.toml",
        "analyze",
        2,
        &[
            "genmeter_cone_big.toml:5:7: cone: cos",
            "evaluating the expression",
            "work budget",
        ],
    ),
    (
        "genmeter_rotation_big.toml",
        "analyze",
        2,
        &[
            "genmeter_rotation_big.toml:8:4: rotation row 3 entry 3",
            "evaluating the expression",
            "work budget",
        ],
    ),
    ("genmeter_modest.toml", "analyze", 0, &[]),
    (
        "claims_parity_index_big.toml",
        "check",
        2,
        &[
            "claims_parity_index_big.toml: claim 'opt.par': array 'a', the parity-column index",
            "P = I − H G⁻¹ Hᵀ of 16 sensors",
            "work budget",
        ],
    ),
    ("claims_parity_index_modest.toml", "check", 0, &[]),
];

/// [`GENERATOR_AND_PARITY_INDEX_FILES`], each run as a child: its status and words, a
/// refusal within 3 s of the child's CPU time (`wait4`; unmetered, the two generator
/// files took 12.9 s user each before the value budget refused the inverse's result, the
/// parity file over 30 s user, stopped at 120 s wall), a decided file within 10 s.
#[test]
fn generator_expressions_and_the_parity_index_are_metered() {
    run_budget_files(GENERATOR_AND_PARITY_INDEX_FILES, |_, status| {
        if status == 2 {
            3.0
        } else {
            10.0
        }
    });
}

/// The square roots of a tower (file of `tests/data/budget/`, command, status, words of
/// the message): an array file's `sqrt(...)` of a dense square over four levels, and the
/// normalisation of a claims file's dense axes, each √ adjoined to the array's tower.
/// Each is charged before it is searched for (`WorkMeter::check_tower_sqrt`): a hostile
/// file is refused with exit 2 at the expression or naming the file, the array and the
/// axis; a modest one is decided with exit 0.
const SQRT_FILES: &[(&str, &str, i32, &[&str])] = &[
    (
        "sqrt_array_big.toml",
        "analyze",
        2,
        &[
            "sqrt_array_big.toml:22:14: sensor 's6': axis entry 2",
            "column 70: a square root",
            "work budget",
        ],
    ),
    ("sqrt_array_modest.toml", "analyze", 0, &[]),
    (
        "sqrt_claims_big.toml",
        "check",
        2,
        &[
            "sqrt_claims_big.toml:4:6: array 'dense': normalising axis 4",
            "the square root of its squared length",
            "work budget",
        ],
    ),
    ("sqrt_claims_modest.toml", "check", 0, &[]),
];

/// [`SQRT_FILES`], each run as a child: its status and words, a refusal within 6 s of
/// the child's CPU time (`wait4`; unmetered, the array file took 3.2 s user before
/// another charge refused it, the claims file ran past 120 s), a decided file within
/// 5 s.
#[test]
fn square_roots_of_a_tower_are_metered() {
    run_budget_files(SQRT_FILES, |_, status| if status == 2 { 6.0 } else { 5.0 });
}

/// The wall-time bound of one fuzz input (a child is killed past it).
const CASE_BOUND: Duration = Duration::from_secs(10);

/// The memory bound of one fuzz input: the child's peak resident set.
const RSS_BOUND_KIB: u64 = 1024 * 1024;

/// The number in the environment variable `name`, or `default` when it is unset or
/// not a number (the fuzz harnesses' seed and case counts).
fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// Seeded mutated files (seed 296; REDIMU_FUZZ_SEED, REDIMU_FUZZ_CASES
/// override), each run through the binary (`analyze FILE --json --limit 2000`)
/// as a child measured by `wait4`: it fails on any panic (status 101), any exit
/// 1, a status 2 without a message or with something on standard output, a
/// child over [`CASE_BOUND`] of wall time or [`RSS_BOUND_KIB`] of peak memory.
/// Prints the figures of docs/robustness.md.
#[test]
fn fuzz_children_within_bounds() {
    let seed = env_u64("REDIMU_FUZZ_SEED", 296);
    let cases = env_u64("REDIMU_FUZZ_CASES", 1000);
    let sources: Vec<String> = SEEDS
        .iter()
        .map(|f| std::fs::read_to_string(data(f)).unwrap())
        .collect();
    let dir = scratch("fuzz");
    let (input, out_path, err_path) = (dir.join("fuzz.toml"), dir.join("out"), dir.join("err"));
    let mut g = Gen::from_size_and_seed(64, seed);
    let (mut refused, mut analysed) = (0u64, 0u64);
    let (mut max_secs, mut max_kib) = (0.0f64, 0u64);
    let whole = Instant::now();
    for i in 0..cases {
        let src = &sources[usize::arbitrary_in(&mut g, sources.len())];
        let text = mutate(&mut g, src);
        std::fs::write(&input, &text).unwrap();
        let started = Instant::now();
        let child = Command::new(env!("CARGO_BIN_EXE_redimu"))
            .args(["analyze", "fuzz.toml", "--json", "--limit", "2000"])
            .current_dir(&dir)
            .stdin(std::process::Stdio::null())
            .stdout(std::fs::File::create(&out_path).unwrap())
            .stderr(std::fs::File::create(&err_path).unwrap())
            .spawn()
            .expect("the binary runs");
        let end = wait_measured(child, started, CASE_BOUND);
        let err = std::fs::read_to_string(&err_path).unwrap_or_default();
        let out = std::fs::metadata(&out_path).map_or(0, |m| m.len());
        let what = format!("case {i} (seed {seed})");
        assert!(
            end.secs < CASE_BOUND.as_secs_f64(),
            "{what}: over {CASE_BOUND:?} on:\n{text}"
        );
        assert!(
            end.max_rss_kib < RSS_BOUND_KIB,
            "{what}: peak memory {} KiB on:\n{text}",
            end.max_rss_kib
        );
        match end.status {
            Some(0) => analysed += 1,
            Some(2) => {
                assert!(
                    !err.trim().is_empty() && out == 0,
                    "{what}: a silent status 2 or stdout on:\n{text}"
                );
                refused += 1;
            }
            s => panic!("{what}: status {s:?}: {err}\non:\n{text}"),
        }
        max_secs = max_secs.max(end.secs);
        max_kib = max_kib.max(end.max_rss_kib);
    }
    eprintln!(
        "fuzz_children_within_bounds: seed {seed}: {cases} inputs ({analysed} analysed, {refused} refused with status 2), 0 panics, 0 exit 1, max time {max_secs:.3} s, max memory {:.1} MiB (wait4 ru_maxrss), whole run {:.1} s",
        max_kib as f64 / 1024.0,
        whole.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The claims files the claims fuzz mutates: the paper and the literature as data and
/// the claims files of `tests/data/budget` that are decided within 1 s (the slower ones
/// have their own tests), with the array file one of them names.
const CLAIMS_SEEDS: &[&str] = &[
    "../../proofs/tm296.toml",
    "../../proofs/literature.toml",
    "budget/claims_er2_fixed_big.toml",
    "budget/claims_er2_fixed_modest.toml",
    "budget/claims_et2_big.toml",
    "budget/claims_et2_modest.toml",
    "budget/claims_family_det_big.toml",
    "budget/claims_family_det_modest.toml",
    "budget/claims_fdi16_k1.toml",
    "budget/claims_fdi16_k6.toml",
    "budget/claims_fdi_null_modest.toml",
    "budget/claims_lemma_modest.toml",
    "budget/claims_lower_bound_big.toml",
    "budget/claims_lower_bound_modest.toml",
    "budget/claims_moves_big.toml",
    "budget/claims_moves_modest.toml",
    "budget/claims_optimal_big.toml",
    "budget/claims_optimal_modest.toml",
    "budget/claims_parity_dimension_modest.toml",
    "budget/claims_relation_big.toml",
    "budget/claims_relation_modest.toml",
    "budget/claims_span_big.toml",
    "budget/claims_span_modest.toml",
    "budget/claims_tolerates16.toml",
    "budget/claims_tolerates_big16.toml",
    "budget/claims_whole_gram_modest.toml",
    "budget/claims_angles_deep.toml",
];

/// Hostile lines the claims mutator inserts: every key of `docs/claims.md` at its ends,
/// huge and duplicate ids, arrays that are not regular files or not exact, nested and
/// empty parts, searches at their caps.
const CLAIMS_LINES: &[&str] = &[
    "starts = 4096",
    "starts = 18446744073709551615",
    "seed = -1",
    "n = [16, 16, 16, 16, 16, 16, 16, 16]",
    "n = []",
    "m = 13",
    "m = 99999999999999999999",
    "k = 0",
    "k = 16",
    "objective = \"parity\"",
    "objective = \"er(13)\"",
    "objective = \"worst(99)\"",
    "kind = \"optimal\"",
    "kind = \"lower_bound\"",
    "kind = \"all\"",
    "kind = \"lemma\"",
    "kind = \"nope\"",
    "lemma = \"six-double\"",
    "array = \"nope\"",
    "arrays = []",
    "arrays = [\"6S\", \"6S\", \"6S\", \"6S\", \"6S\", \"6S\", \"6S\", \"6S\"]",
    "failed = [\"a\", \"a\", \"a\"]",
    "removed = [\"a\", \"b\", \"c\", \"d\"]",
    "valid = \"at\"",
    "u = [\"0\", \"1\", \"2/3\", \"(5-sqrt(5))/10\"]",
    "u = \"sqrt(sqrt(sqrt(sqrt(sqrt(2)))))/2\"",
    "value = \"((2^1000)^1000)^1000\"",
    "value = \"sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11)+sqrt(13)\"",
    "value = \"1/(u-u)\"",
    "relations = [[\"1\", \"-1\"], [\"s\", \"c\", \"u\", \"1e400\"]]",
    "parts = [{ kind = \"all\", parts = [{ kind = \"all\", parts = [] }] }]",
    "parts = [{ kind = \"parity_dimension\", value = \"-1\" }, { kind = \"tolerates\", k = 13 }]",
    "id = \"NNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNNN\"",
    "id = \"a\\u001b[31m\"",
    "[[claim]]",
    "[[array]]",
    "[array.inline]",
    "file = \"/dev/zero\"",
    "file = \".\"",
    "file = \"../../../../../../etc/passwd\"",
    "system = \"6S\"",
    "system = \"7S\"",
    "[[array.inline.solid]]\nkind = \"icosahedron\"",
    "[[array.inline.cone]]\nn = 16\ncos = \"c\"",
    "sensor = [{ name = \"a\", axis = [\"((2^1000)^1000)^1000\", \"0\", \"0\"] }]",
    "sensor = [{ name = \"a\", axis = [\"1e-170\", \"0\", \"sqrt(sqrt(sqrt(sqrt(sqrt(sqrt(2))))))\"] }]",
];

/// One mutation of a claims file: one or two edits, each a line deleted or doubled, a
/// quoted value or a number replaced by a hostile one (the pieces of
/// `tests/it/claims_files.rs`'s mutator), a hostile line of [`CLAIMS_LINES`] inserted,
/// or the array files' character-level mutation (`analyze::mutate`).
fn mutate_claims(g: &mut Gen, src: &str) -> String {
    const VALUES: &[&str] = &[
        "",
        "1 +",
        "7S",
        "(",
        "sqrt(-1)",
        "1/0",
        "s/0",
        "x",
        "9^99999",
        "u^-1",
        "er(99)",
        "0",
        "-1",
        "1e400",
        "((2^1000)^1000)^1000",
        "root((x^1000)^1000-2,1,2)",
    ];
    const NUMBERS: &[&str] = &[
        "-1",
        "0",
        "99",
        "4097",
        "18446744073709551615",
        "1.5",
        "\"3\"",
        "16",
    ];
    let mut text = src.to_string();
    for _ in 0..1 + usize::arbitrary_in(g, 2) {
        let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
        if lines.is_empty() {
            lines.push(String::new());
        }
        let i = usize::arbitrary_in(g, lines.len());
        match usize::arbitrary_in(g, 7) {
            0 => {
                lines.remove(i);
            }
            1 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            2 => {
                let quoted: Vec<usize> = (0..lines.len())
                    .filter(|&k| mutation::is_quoted(&lines[k]))
                    .collect();
                if let Some(&k) = quoted.get(usize::arbitrary_in(g, quoted.len())) {
                    let v = VALUES[usize::arbitrary_in(g, VALUES.len())];
                    lines[k] = mutation::with_quoted(&lines[k], v);
                }
            }
            3 => {
                let numbered: Vec<usize> = (0..lines.len())
                    .filter(|&k| mutation::is_numbered(&lines[k]))
                    .collect();
                if let Some(&k) = numbered.get(usize::arbitrary_in(g, numbered.len())) {
                    let n = NUMBERS[usize::arbitrary_in(g, NUMBERS.len())];
                    lines[k] = mutation::with_number(&lines[k], n);
                }
            }
            4 | 5 => {
                let l = CLAIMS_LINES[usize::arbitrary_in(g, CLAIMS_LINES.len())];
                lines.insert(i + 1, l.to_string());
            }
            _ => {
                text = mutate(g, &text);
                continue;
            }
        }
        text = lines.join("\n") + "\n";
    }
    text
}

/// Seeded mutated claims files (seed 296, REDIMU_FUZZ_SEED; 300 inputs,
/// REDIMU_FUZZ_CLAIMS_CASES), each decided by the binary (`check FILE --json`) as a child
/// measured by `wait4`, with the bounds of [`fuzz_children_within_bounds`] (its CPU
/// time, not the wall time of a loaded machine; a child is killed past 60 s of wall
/// time): it fails on any panic, any exit 1, a status other than 0, 2 or 3, a status 2
/// without a message that names a file or with something on standard output, a message
/// over 1000 bytes (every quote is cut), a child over 10 s of CPU or 1 GiB of peak
/// memory. Prints the figures of docs/robustness.md.
#[test]
fn fuzz_claims_children_within_bounds() {
    let seed = env_u64("REDIMU_FUZZ_SEED", 296);
    let cases = env_u64("REDIMU_FUZZ_CLAIMS_CASES", 300);
    let sources: Vec<String> = CLAIMS_SEEDS
        .iter()
        .map(|f| std::fs::read_to_string(data(f)).unwrap())
        .collect();
    let dir = scratch("fuzz-claims");
    std::fs::copy(
        data("budget/angles_unit_deep.toml"),
        dir.join("angles_unit_deep.toml"),
    )
    .unwrap();
    let (input, out_path, err_path) = (dir.join("fuzz.toml"), dir.join("out"), dir.join("err"));
    let mut g = Gen::from_size_and_seed(64, seed ^ 0xc1a1_5f11);
    let (mut decided, mut refused, mut no_line) = (0u64, 0u64, 0u64);
    let (mut max_cpu, mut max_kib, mut max_msg, mut total_cpu) = (0.0f64, 0u64, 0usize, 0.0f64);
    let whole = Instant::now();
    for i in 0..cases {
        let src = &sources[usize::arbitrary_in(&mut g, sources.len())];
        let text = mutate_claims(&mut g, src);
        std::fs::write(&input, &text).unwrap();
        let started = Instant::now();
        let child = Command::new(env!("CARGO_BIN_EXE_redimu"))
            .args(["check", "fuzz.toml", "--json"])
            .current_dir(&dir)
            .stdin(std::process::Stdio::null())
            .stdout(std::fs::File::create(&out_path).unwrap())
            .stderr(std::fs::File::create(&err_path).unwrap())
            .spawn()
            .expect("the binary runs");
        let end = wait_measured(child, started, Duration::from_secs(60));
        let err = std::fs::read_to_string(&err_path).unwrap_or_default();
        let out = std::fs::metadata(&out_path).map_or(0, |m| m.len());
        let what = format!("claims case {i} (seed {seed})");
        let shown = cut(&text);
        assert!(
            end.cpu_secs < CASE_BOUND.as_secs_f64(),
            "{what}: {:.1} s of CPU on:\n{text}",
            end.cpu_secs
        );
        assert!(
            end.max_rss_kib < RSS_BOUND_KIB,
            "{what}: peak memory {} KiB on:\n{text}",
            end.max_rss_kib
        );
        assert!(
            err.len() < 1000,
            "{what}: a message of {} bytes: {err}\non:\n{text}",
            err.len(),
        );
        match end.status {
            Some(0 | 3) => decided += 1,
            Some(2) => {
                assert!(
                    err.contains(".toml") && out == 0,
                    "{what}: a status 2 naming no file, or with stdout: {err} on:\n{shown}"
                );
                let at_line = err
                    .match_indices(".toml:")
                    .any(|(k, _)| err[k + 6..].starts_with(|c: char| c.is_ascii_digit()));
                if !at_line {
                    no_line += 1;
                }
                refused += 1;
            }
            s => panic!("{what}: status {s:?}: {err}\non:\n{text}"),
        }
        max_cpu = max_cpu.max(end.cpu_secs);
        total_cpu += end.cpu_secs;
        max_kib = max_kib.max(end.max_rss_kib);
        max_msg = max_msg.max(err.len());
    }
    eprintln!(
        "fuzz_claims_children_within_bounds: seed {seed}: {cases} inputs ({decided} decided, {refused} refused with status 2, {no_line} of them without a line), 0 panics, 0 exit 1, max CPU {max_cpu:.3} s a child, {total_cpu:.1} s in all, max memory {:.1} MiB (wait4 ru_maxrss), longest message {max_msg} bytes, whole run {:.1} s wall",
        max_kib as f64 / 1024.0,
        whole.elapsed().as_secs_f64()
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The budget table of docs/input.md is the budget the code enforces.
#[test]
fn budget_table_in_input_md_is_the_code() {
    use redimu::algebra::budget::*;
    let doc = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/input.md"))
        .expect("docs/input.md");
    for row in [
        format!("| digits of one number literal | {MAX_LITERAL_DIGITS} |"),
        format!("| bits of any numerator or denominator of a value being evaluated | {MAX_BITS} |"),
        format!(
            "| square roots adjoined to the tower (its degree is 2^depth) | {MAX_TOWER_DEPTH} |"
        ),
        format!("| degree in u (or x) of a polynomial or rational function | {MAX_DEGREE} |"),
        format!(
            "| nesting of an expression (parentheses, signs, calls, operators) | {MAX_NESTING} |"
        ),
        format!("| bytes of one expression | {MAX_EXPR_BYTES} |"),
        format!("| magnitude of the integer exponent of `^` | {MAX_EXPONENT} |"),
        format!(
            "| noise σ of a simulation (`--simulate --sigma`; the rates do not depend on it) | {:e} … {:e} |",
            1.0 / redimu::outputs::options::SIGMA_RANGE,
            redimu::outputs::options::SIGMA_RANGE
        ),
        format!(
            "| fault size of a simulation (`--bias`, units of σ) | 0 … {:e} |",
            redimu::outputs::options::MAX_BIAS
        ),
        format!("| characters of a name (a sensor, a generator's `name` prefix, a `group`, a solid's `kind`; in a claims file an array or claim `id`), with no control character | {} |", redimu::error::MAX_NAME_CHARS),
        format!("| characters of an array file's `name` (its title), with no control character | {} |", redimu::error::MAX_TITLE_CHARS),
        format!("| bytes of an array file, a claims file or an array file it names (a regular file: a FIFO, a device or a folder is refused) | 1 MiB ({MAX_FILE_BYTES}) |"),
        format!("| bits of the exact E_R(n,m)² of one report before they are reduced, over every m (Σ over the distinct det G_S of a fixed array, over every set of a family, of bits · tower degree) | {MAX_SUM_BITS} |"),
        format!("| work units (about 1 ms each) of the values of one report made real algebraic numbers, over every m (the roots of the numerator of E_R²(u)′, E_R² at each critical point, the square root of the minimum; a tower number of E_R² and its square root), by the cost models of `docs/robustness.md` | {MAX_ALGEBRAIC_WORK} |"),
        format!("| work units (about 1 ms each) of the set analyses of one command run (the exact reliability, the exact detection and isolation, the exact E_R over failed parts, the parity analysis at an exact angle, the parity-relation kinds of `check`, the square roots of an array's tower: a file's `sqrt(...)` and the normalisation of a claims file's axes), by the cost models of `docs/robustness.md` | {MAX_SET_WORK} |"),
        format!("| work units (about 1 ms each) of one float computation of a command run (a search over the sphere of `optimize`, a Monte Carlo study of `--simulate`, the searches of every `optimal` and `lower_bound` claim of a claims file together), estimated from the options before it starts, by the cost models of `docs/robustness.md` | {MAX_FLOAT_WORK} |"),
        format!("| arrays a claims file declares (each is read and made exact when the file is read) | {} |", redimu::claims::user::spec::MAX_ARRAYS),
        format!("sets · D² · (1 + b/64) / {SWEEP_SET_WORDS_PER_UNIT}"),
        format!("operations over {FDI_OPS_PER_UNIT}"),
        format!("({MAX_SUM_BITS} bits;"),
        format!("times {TOWER_MINIMIZER_FACTOR} for the"),
    ] {
        assert!(doc.contains(&row), "docs/input.md lacks the row {row}");
    }
}

/// The float work budget (`MAX_FLOAT_WORK`, docs/input.md): searches whose options
/// multiply past it in time as well as in charge (`optimize --n 30 --objective
/// "worst(4)" --starts 100`, about 63 s by the 20 s of user CPU measured for 32 starts,
/// charged about 285000 units; `optimize --n 4 --starts 1000000`, about 46 s by the
/// 0.46 s of 10⁴ starts, charged about 1.2·10⁶; docs/robustness.md) and a simulation of 10⁸ trials are
/// refused with exit 2 before the work, within 2 s of the child's CPU time (`wait4`),
/// naming the options to reduce; a modest search and simulation still run (exit 0).
#[test]
fn float_work_past_the_budget_is_refused_before_it_starts() {
    for (args, words) in [
        (
            &[
                "optimize",
                "--n",
                "30",
                "--objective",
                "worst(4)",
                "--starts",
                "100",
                "--quiet",
            ][..],
            &[
                "--starts",
                "--iters",
                "work budget",
                "docs/input.md",
                "worst(4)",
            ][..],
        ),
        (
            &["optimize", "--n", "4", "--starts", "1000000", "--quiet"][..],
            &["1000000 starts", "--starts", "work budget"][..],
        ),
        (
            &["parity", "6S", "--simulate", "--trials", "100000000"][..],
            &[
                "--trials 100000000",
                "--bias",
                "work budget",
                "docs/input.md",
            ][..],
        ),
    ] {
        let (ended, err) = run_measured(args, Duration::from_secs(60));
        assert_eq!(ended.status, Some(2), "{args:?}: {err}");
        assert!(ended.cpu_secs < 2.0, "{args:?}: {} s CPU", ended.cpu_secs);
        for w in words {
            assert!(err.contains(w), "{args:?}: {w:?} not in {err}");
        }
    }
    for args in [
        &[
            "optimize",
            "--n",
            "6",
            "--objective",
            "worst(2)",
            "--starts",
            "4",
            "--quiet",
        ][..],
        &["parity", "6S", "--simulate", "--trials", "2000"][..],
    ] {
        let (ended, err) = run_measured(args, Duration::from_secs(60));
        assert_eq!(ended.status, Some(0), "{args:?}: {err}");
        assert!(ended.cpu_secs < 10.0, "{args:?}: {} s CPU", ended.cpu_secs);
    }
}

/// Values the argument parser (clap) refuses, of 100 KB, are quoted cut as every
/// message quotes (`'…' (N characters)`), where clap echoed them whole (100 KB).
#[test]
fn clap_refusals_quote_cut() {
    let nines = "9".repeat(100_000);
    let long = "z".repeat(100_000);
    let with_nl = "9\n\u{7}9";
    let cases: Vec<(Vec<&str>, &[&str])> = vec![
        (
            vec!["analyze", "6S", "--seed", &nines],
            &["--seed", "(100000 characters)"],
        ),
        (vec![&long], &["(100000 characters)"]),
        (vec!["accuracy", "6S", &long], &["(100000 characters)"]),
        (
            vec!["analyze", "6S", "--seed", with_nl],
            &["--seed", "'9\\n9'"],
        ),
    ];
    for (i, (args, words)) in cases.iter().enumerate() {
        check_case(&format!("clap{i}"), &[], args, 2, words);
    }
    // No control character of the value reaches the terminal raw (clap drops BEL,
    // the line break is escaped).
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(["analyze", "6S", "--seed", with_nl])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    let raw = err.lines().flat_map(str::chars).find(|c| c.is_control());
    assert_eq!(raw, None, "a raw control character in: {err:?}");
    // Help is still clap's, on standard output, status 0.
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(["analyze", "--help"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("--csv"));
}

/// A path of 100 KB on the command line (`analyze FILE`, `plot --out DIR`) is shown by
/// its start and its end with its length, never whole.
#[test]
fn long_paths_are_shown_cut_by_start_and_end() {
    let long = format!("start-{}-end.toml", "p".repeat(100_000));
    let words: &[&str] = &["start-ppp", "ppp-end.toml", "characters)"];
    check_case("path0", &[], &["analyze", &long], 2, words);
    let dir = format!("start-{}-end.toml", "q".repeat(100_000));
    check_case(
        "path1",
        &[],
        &["plot", "--out", &dir],
        2,
        &["start-qqq", "qqq-end.toml", "characters)"],
    );
}

/// A claims file's kind name and values of 100 KB are quoted cut, an apostrophe in
/// them included (it cannot put the quotes out of step into a whole echo).
#[test]
fn claims_file_texts_are_quoted_cut() {
    let long = "K".repeat(100_000);
    let claim = |kind: &str, value: &str| {
        format!(
            "[[array]]\nid = \"a\"\nsystem = \"6S\"\n[[claim]]\nid = \"c\"\nstatement = \"x\"\nsource = \"y\"\nkind = \"{kind}\"\narray = \"a\"\nm = 0\nvalue = \"{value}\"\n"
        )
    };
    let cases = [
        (claim(&long, "3/2"), "unknown kind"),
        (claim("er2", &format!("x{long}")), "value"),
        (claim("er2", &format!("x'{long}")), "value"),
        (claim("er2", &format!("x\\u001b[2J{long}")), "\\u{1b}"),
    ];
    for (i, (text, word)) in cases.iter().enumerate() {
        check_case(
            &format!("claims-cut{i}"),
            &[("c.toml", text)],
            &["check", "c.toml"],
            2,
            &["c.toml", word, "characters"],
        );
    }
}

/// `optimize FILE --write FILE` (any spelling of the same file) and `analyze --csv`
/// onto the array file itself are refused before any work, exit 2 naming the file,
/// the input left as it was.
#[test]
fn a_target_that_is_an_input_is_refused() {
    let array = std::fs::read_to_string(data("5S.toml")).unwrap();
    for (i, (file, args)) in [
        (
            "a.toml",
            &["optimize", "a.toml", "--sphere", "--write", "./a.toml"][..],
        ),
        (
            "a.toml",
            &["optimize", "a.toml", "--rigid", "--write", "a.toml"][..],
        ),
        ("array.csv", &["analyze", "array.csv", "--csv", "."][..]),
    ]
    .iter()
    .enumerate()
    {
        let dir = scratch(&format!("self{i}"));
        std::fs::write(dir.join(file), &array).unwrap();
        let (out, _) = run_in(&dir, args, Duration::from_secs(60));
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("is the input file"), "{args:?}: {err}");
        assert!(err.contains(file), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?}: output on a refusal");
        assert_eq!(std::fs::read_to_string(dir.join(file)).unwrap(), array);
        let _ = std::fs::remove_dir_all(&dir);
    }
}

/// `--csv -` is refused (several files cannot go to standard output), exit 2, where
/// it created a folder named `-`; `./-` still names such a folder.
#[test]
fn csv_dash_is_refused() {
    let dir = scratch("csv-dash");
    let array = std::fs::read_to_string(data("plain.toml")).unwrap();
    std::fs::write(dir.join("a.toml"), &array).unwrap();
    let (out, _) = run_in(
        &dir,
        &["analyze", "a.toml", "--csv", "-"],
        Duration::from_secs(60),
    );
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("--csv -") && err.contains("./-"), "{err}");
    assert!(!dir.join("-").exists(), "a folder '-' was created");
    let (out, _) = run_in(
        &dir,
        &["analyze", "a.toml", "--csv", "./-"],
        Duration::from_secs(60),
    );
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.join("-").join("array.csv").is_file());
    let _ = std::fs::remove_dir_all(&dir);
}

/// A target the file system refuses is named in words of its own ("file system:"),
/// not as bad usage, and is still exit 2.
#[test]
fn file_system_refusals_are_not_usage_errors() {
    let dir = scratch("fs-words");
    std::fs::write(dir.join("r"), "").unwrap();
    let (out, _) = run_in(&dir, &["plot", "--out", "r"], Duration::from_secs(60));
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.starts_with("redimu: file system: r: is"), "{err}");
    assert!(!err.contains("usage:"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}
