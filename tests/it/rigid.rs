//! `optimize FILE --rigid`: one rotation per [[triad]]. The rigid optimum against the
//! free one, orthonormal triads in what is printed and written, a seed giving one JSON,
//! E_R over whole-triad failures (independent of the orientations), bad usage.

use redimu::analyses::design::rigid::{rotate, Triads};
use redimu::analyses::design::search::Space;
use redimu::analyses::design::Objective;
use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

fn data(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
        .to_string_lossy()
        .into_owned()
}

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .output()
        .expect("run redimu")
}

fn rigid_json(objective: &str, seed: u64, starts: usize) -> (Vec<u8>, Value) {
    let (seed, starts) = (seed.to_string(), starts.to_string());
    let o = run(&[
        "optimize",
        &data("imu4_groups.toml"),
        "--rigid",
        "--objective",
        objective,
        "--seed",
        &seed,
        "--starts",
        &starts,
        "--json",
    ]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v = serde_json::from_slice(&o.stdout).expect("one JSON document");
    (o.stdout, v)
}

fn axes_of(t: &Value) -> Vec<[f64; 3]> {
    t["axes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|a| std::array::from_fn(|c| a[c].as_f64().unwrap()))
        .collect()
}

fn orthonormal_to(axes: &[[f64; 3]]) -> f64 {
    let mut e: f64 = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let d: f64 = (0..3).map(|c| axes[i][c] * axes[j][c]).sum();
            e = e.max((d - (i == j) as u8 as f64).abs());
        }
    }
    e
}

#[test]
fn rigid_optimum_is_never_better_than_the_free_one() {
    for objective in ["er(2)", "parity", "er(1) + 0.5*parity"] {
        for seed in 1..=3 {
            let (_, v) = rigid_json(objective, seed, 3);
            let rigid = v["value"].as_f64().unwrap();
            let free = v["free"]["value"].as_f64().unwrap();
            assert!(
                rigid >= free * (1.0 - 1e-9),
                "{objective}, seed {seed}: rigid {rigid} below free {free}"
            );
            assert!(rigid >= v["lower_bound"].as_f64().unwrap() * (1.0 - 1e-12));
        }
    }
}

#[test]
fn triads_stay_orthonormal_in_json_and_written_file() {
    let (_, v) = rigid_json("parity", 2, 3);
    let triads = v["triads"].as_array().unwrap();
    assert_eq!(triads.len(), 4);
    for t in triads {
        let axes = axes_of(t);
        assert!(orthonormal_to(&axes) < 1e-12, "{t}");
        // The axes are those of the printed quaternion.
        let q: Vec<f64> = t["quaternion"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert!(q[0] >= 0.0 && (q.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
        for (i, a) in axes.iter().enumerate() {
            let e: [f64; 3] = std::array::from_fn(|c| (c == i) as u8 as f64);
            let r = rotate(&q, &e);
            assert!((0..3).all(|c| (r[c] - a[c]).abs() < 1e-12), "{t}");
        }
    }
    // The written file: triads as read back, orthonormal as written, same value.
    let dir = std::env::temp_dir().join(format!("redimu-rigid-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("best.toml");
    let o = run(&[
        "optimize",
        &data("imu4_groups.toml"),
        "--rigid",
        "--objective",
        "parity",
        "--seed",
        "2",
        "--starts",
        "3",
        "--quiet",
        "--write",
        out.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(0));
    let arr = redimu::array::file::read(&out).expect("the written file reads back");
    assert_eq!(arr.triads.len(), 4);
    assert_eq!(arr.parts().len(), 4, "groups kept");
    let unit = arr.unit_axes.clone().unwrap();
    for (_, s) in &arr.triads {
        assert!(orthonormal_to(&s.map(|j| unit[j])) < 1e-14);
    }
    let o = Objective::parse("parity").unwrap();
    let table = o.table(12, &[]).unwrap();
    let back = o.evaluate(&table, &unit).unwrap();
    let value = v["value"].as_f64().unwrap();
    assert!((back - value).abs() < 1e-12, "{back} vs {value}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn same_seed_same_json() {
    let (a, _) = rigid_json("er(2)", 7, 2);
    let (b, _) = rigid_json("er(2)", 7, 2);
    assert_eq!(a, b);
    let (c, _) = rigid_json("er(2)", 8, 2);
    assert_ne!(a, c, "another seed, other starts");
}

/// Each orthonormal triad adds I to G, so m failed triads of k leave G = (k − m) I and
/// E_R over part failures is √(3/(k − m)) whatever the orientations: checked at seeded
/// random orientations, against the search's parts(m) term.
#[test]
fn whole_triad_failures_do_not_depend_on_orientation() {
    use rand::SeedableRng;
    for k in 2..=5 {
        let space = Triads { k };
        let parts: Vec<Vec<usize>> = (0..k).map(|t| vec![3 * t, 3 * t + 1, 3 * t + 2]).collect();
        for seed in 0..5u64 {
            let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(seed);
            let axes = space.axes(&space.random(&mut rng)).unwrap();
            for m in 0..k {
                let o = Objective::parse(&format!("parts({m})")).unwrap();
                let Ok(table) = o.table(3 * k, &parts) else {
                    continue; // n − 3m < 4 axes for an objective on n = 3
                };
                let v = o.evaluate(&table, &axes).unwrap();
                let want = (3.0 / (k - m) as f64).sqrt();
                assert!((v - want).abs() < 1e-12, "k {k}, m {m}: {v} vs {want}");
            }
        }
    }
}

#[test]
fn bad_rigid_usage_exits_2() {
    let cases: Vec<Vec<String>> = vec![
        vec!["optimize".into(), data("plain.toml"), "--rigid".into()],
        vec![
            "optimize".into(),
            data("tetra_triad.toml"),
            "--rigid".into(),
        ],
        vec!["optimize".into(), "O6-2".into(), "--rigid".into()],
        vec!["optimize".into(), "--rigid".into()],
        vec![
            "optimize".into(),
            data("imu4_groups.toml"),
            "--rigid".into(),
            "--n".into(),
            "12".into(),
        ],
        vec![
            "optimize".into(),
            data("imu4_groups.toml"),
            "--rigid".into(),
            "--objective".into(),
            "parts(4)".into(),
        ],
    ];
    for args in cases {
        let a: Vec<&str> = args.iter().map(String::as_str).collect();
        let o = run(&a);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert!(
            !err.trim().is_empty() && !err.contains("panicked"),
            "{args:?}: {err}"
        );
        assert!(o.stdout.is_empty(), "{args:?}");
    }
}
