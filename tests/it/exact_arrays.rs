//! Exact arrays of every kind the file allows (issue #12, item 4): axes and σ
//! in a tower beyond Q, cones at multiples of 18°, entries past the f64 range.
//! Each is analysed exactly (exit 0) and checked against an independent route:
//! a derivation by hand, the f64 sweep, or the generic α-ring route.

use redimu::algebra::{parse_real_alg, parse_surd, Matrix, Surd};
use redimu::analyses::accuracy::er2;
use redimu::analyses::analyze::exact_accuracy;
use redimu::array::file::read;
use serde_json::Value;
use std::path::PathBuf;
use std::process::Command;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn analyze_json(file: &str) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(["analyze", data(file).to_str().unwrap(), "--json"])
        .output()
        .expect("run redimu");
    assert_eq!(
        out.status.code(),
        Some(0),
        "{file}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("one JSON document")
}

/// Every row's exact E_R² (where every set spans), read back as a real algebraic number, against the
/// f64 sweep's E_R (an independent route: unit axes in f64, Gram downdates).
fn rows_agree_with_the_sweep(file: &str, v: &Value) {
    assert_eq!(v["exact"], Value::Bool(true), "{file}");
    for r in v["by_failures"].as_array().unwrap() {
        let Some(text) = r["er2"].as_str() else {
            // No E_R² only where some set loses rank (the sweep names them).
            assert!(
                r["singular_count"].as_u64() > Some(0),
                "{file}: no E_R² in {r}"
            );
            continue;
        };
        let exact = parse_real_alg(text).unwrap().to_f64();
        let float = r["er_f64"].as_f64().unwrap().powi(2);
        assert!(
            (exact - float).abs() <= 1e-12 * exact,
            "{file} m={}: {text} = {exact} against the sweep's {float}",
            r["m"]
        );
    }
}

/// Data-driven: the file, the closed form at m = 0 where it was derived by
/// hand, and whether it lies beyond Q.
#[test]
fn tower_coefficients_are_closed_forms() {
    // cone36: three axes at θ = 36° and z. G = diag(3/2 sin²θ, 3/2 sin²θ, 3cos²θ + 1), so
    // E_T² = 4/(3 sin²θ) + 1/(3 cos²θ + 1) with sin²36° = (5 − √5)/8, cos²36° = (3 + √5)/8:
    // 8/3 + 8√5/15 + 34/61 − 6√5/61 = 590/183 + 398/915·√5.
    for (file, m0, irrational) in [
        ("cone36.toml", Some("590/183 + 398/915*sqrt(5)"), true),
        ("surd_axis.toml", None, true),
        ("sigma_surd.toml", None, true),
        // √(2 + √3) in an axis: E_R² is rational here, the tower is Q(√3)(√(2 + √3)).
        ("nested_surd.toml", None, false),
    ] {
        let v = analyze_json(file);
        rows_agree_with_the_sweep(file, &v);
        if let Some(m0) = m0 {
            assert_eq!(v["by_failures"][0]["er2"], m0, "{file}");
        }
        let tower = v["accuracy"]["by_failures"][0]["er2_coefficients"].is_string();
        assert_eq!(
            tower, irrational,
            "{file}: {}",
            v["accuracy"]["by_failures"][0]
        );
    }
}

/// Every multiple of 18° for n = 3 … 6 (docs/input.md calls them exact) is analysed exactly.
#[test]
fn cones_at_multiples_of_18_degrees() {
    let dir = std::env::temp_dir().join(format!("redimu-cones-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    for n in 3..=6 {
        for k in 1..5 {
            let deg = 18 * k;
            let f = dir.join(format!("cone{n}_{deg}.toml"));
            std::fs::write(
                &f,
                format!("[[cone]]\nn = {n}\nhalf_angle_deg = {deg}\n[[sensor]]\nname = \"z\"\naxis = [0, 0, 1]\n"),
            )
            .unwrap();
            let v = analyze_json(f.to_str().unwrap());
            rows_agree_with_the_sweep(&format!("n = {n}, {deg}°"), &v);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A 201-digit entry: the same directions as the file with that entry 1, so
/// the same exact results, and no float failure.
#[test]
fn entries_past_the_f64_range() {
    let big = analyze_json("big_entry.toml");
    let small = analyze_json("big_entry_small.toml");
    for key in ["er2", "worst_et2", "er_f64", "worst_et_f64"] {
        for m in 0..=1 {
            assert_eq!(
                big["by_failures"][m][key], small["by_failures"][m][key],
                "{key} m={m}"
            );
        }
    }
    assert_eq!(big["reliability"], small["reliability"]);
}

/// The fixed-array route (exact downdates in the tower) against the generic
/// route over the tower (`accuracy::er2` on H as written, G = HᵀH) for arrays
/// of unit axes.
#[test]
fn fixed_route_matches_the_generic_route() {
    for file in ["cone36.toml", "ico_dodeca16.toml"] {
        let arr = read(&data(file)).unwrap();
        let e = arr.exact.as_ref().unwrap();
        let unit = e.weights.iter().all(|w| w == &Surd::int(1));
        let h: Matrix<Surd> = e.array.h.map(|x| x.parts()[0].coeff(0));
        let rep = exact_accuracy(&arr).unwrap().unwrap();
        for b in rep.by_failures.iter().take(if unit { 2 } else { 0 }) {
            let g = er2(&h, b.m).unwrap();
            let mine = match (&b.er2, &b.er2_tower) {
                (Some(f), _) => {
                    Surd::Rat(f.numer().coeff(0).0.clone() / f.denom().coeff(0).0.clone())
                }
                (None, Some(t)) => parse_surd(&t.text, &mut e.array.tower.clone()).unwrap(),
                _ => panic!("{file} m={}: no value", b.m),
            };
            assert_eq!(mine, g, "{file} m={}", b.m);
        }
    }
}

/// A family whose E_R² has coefficients in Q(√2) (tests/data/tower_family.toml): the
/// minimiser of E_R(5,0) over the tower, exact (a root of a degree-8 polynomial over Q),
/// against the f64 sweep at that angle and on a grid of angles (an independent route);
/// m = 1 is past the work budget of the tower minimiser and says so, exit 0.
#[test]
fn tower_coefficient_family_has_exact_minimisers() {
    let v = analyze_json("tower_family.toml");
    let acc = &v["accuracy"]["by_failures"];
    let row = &acc[0];
    assert!(row["er2_coefficients"].is_string(), "{row}");
    let mins = row["minimizers"].as_array().unwrap();
    assert_eq!(mins.len(), 1, "{row}");
    let u = parse_real_alg(mins[0]["u"].as_str().unwrap()).unwrap();
    let alpha = mins[0]["alpha_deg"].as_f64().unwrap();
    assert!((u.to_f64() - mins[0]["u_f64"].as_f64().unwrap()).abs() < 1e-15);
    let min_er = parse_real_alg(row["min_er"].as_str().unwrap())
        .unwrap()
        .to_f64();
    assert!((min_er - row["min_er_f64"].as_f64().unwrap()).abs() < 1e-14);
    // The analysis at no --alpha takes this minimiser's angle.
    assert!((v["alpha_deg"].as_f64().unwrap() - alpha).abs() < 1e-12);
    let er_at = |deg: f64| -> f64 {
        let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
            .args([
                "analyze",
                data("tower_family.toml").to_str().unwrap(),
                "--alpha",
                &deg.to_string(),
                "--max-failures",
                "0",
                "--json",
            ])
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(0));
        let w: Value = serde_json::from_slice(&out.stdout).unwrap();
        w["by_failures"][0]["er_f64"].as_f64().unwrap()
    };
    assert!((er_at(alpha) - min_er).abs() < 1e-12 * min_er);
    for k in 1..30 {
        let deg = 3.0 * k as f64;
        assert!(
            er_at(deg) >= min_er,
            "E_R at {deg}° below the exact minimum {min_er}"
        );
    }
    // m = 1 (degree 10, 27 bits over Q(√2)) is past the tower minimiser's budget and
    // says so; m = 2 (degree 6) is within it, and its minimum is the f64 sweep's there.
    let r1 = &acc[1];
    assert!(
        r1["minimizers_not_computed"]
            .as_str()
            .is_some_and(|w| w.contains("work budget")),
        "{r1}"
    );
    let r2 = &acc[2];
    let m2 = r2["minimizers"].as_array().unwrap();
    assert!(!m2.is_empty(), "{r2}");
    let min2 = parse_real_alg(r2["min_er"].as_str().unwrap())
        .unwrap()
        .to_f64();
    let out = Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args([
            "analyze",
            data("tower_family.toml").to_str().unwrap(),
            "--alpha",
            &m2[0]["alpha_deg"].as_f64().unwrap().to_string(),
            "--json",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let w: Value = serde_json::from_slice(&out.stdout).unwrap();
    let f2 = w["by_failures"][2]["er_f64"].as_f64().unwrap();
    assert!((f2 - min2).abs() < 1e-12 * min2, "{f2} against {min2}");
}

/// The 10-sensor family 6S + tetrahedron (tests/data/families/6S_tetra.toml, issue #12):
/// exit 0 with a closed form E_R(10,m)² for every m and exact minimisers for every m whose
/// E_R² depends on α (u ↔ 1 − u symmetric pairs, equal exact minima), each against the
/// f64 sweep: E_R at the minimiser's angle is the minimum, and no angle of a grid is
/// below it.
#[test]
fn six_s_tetrahedron_family_has_closed_forms_and_minimisers() {
    let v = analyze_json("families/6S_tetra.toml");
    let acc = v["accuracy"]["by_failures"].as_array().unwrap();
    assert_eq!(acc.len(), 8, "m = 0 … 7");
    let file = data("families/6S_tetra.toml");
    let arr = read(&file).unwrap();
    for row in acc {
        let m = row["m"].as_u64().unwrap() as usize;
        assert!(row["er2"].is_string(), "{row}");
        if row["constant"].as_bool().unwrap() {
            continue;
        }
        let mins = row["minimizers"].as_array().unwrap();
        assert_eq!(mins.len(), 2, "m = {m}: {row}");
        let (a0, a1) = (
            mins[0]["u_f64"].as_f64().unwrap(),
            mins[1]["u_f64"].as_f64().unwrap(),
        );
        assert!((a0 + a1 - 1.0).abs() < 1e-15, "u ↔ 1 − u: {a0}, {a1}");
        // Exact or enclosed, the minimum is the f64 sweep's at the minimiser's angle.
        let min_er = match row["min_er"].as_str() {
            Some(t) => parse_real_alg(t).unwrap().to_f64(),
            None => {
                let e = row["min_er_enclosure"].as_array().unwrap();
                e[0].as_str().unwrap().parse::<f64>().unwrap()
            }
        };
        let er_at = |deg: f64| {
            let h = arr.exact.as_ref().unwrap().array.h_f64(deg.to_radians());
            redimu::numeric::failures(&h, m, &Default::default())
                .unwrap()
                .e_r
                .unwrap()
        };
        let alpha = mins[0]["alpha_deg"].as_f64().unwrap();
        assert!(
            (er_at(alpha) - min_er).abs() < 1e-9 * min_er,
            "m = {m}: f64 E_R at α* = {alpha}° is {}, exact {min_er}",
            er_at(alpha)
        );
        for k in 1..45 {
            let deg = 2.0 * k as f64;
            assert!(
                er_at(deg) >= min_er * (1.0 - 1e-12),
                "m = {m}: {deg}° below the minimum"
            );
        }
    }
}

/// The family of tests/data/families/cone3_fixed.toml (a cone of three axes in α beside a
/// fixed axis): E_R(4,1)² depends on the signs of s and c and is minimised exactly in
/// t = tan(α/2). The exact minimum is checked against a dense scan of E_R(α) by the float
/// route (`numeric::failures`, unit axes in f64, SVD): no scanned angle lies below it
/// (beyond the float tolerance), and the least scanned value, refined near its angle,
/// comes within the tolerance of it; the float E_R at the reported α* is the minimum;
/// u* = 4t*²/(1 + t*²)² and α* = 2·atan t*.
#[test]
fn alpha_field_family_has_exact_minimisers() {
    let file = data("families/cone3_fixed.toml");
    let v = analyze_json("families/cone3_fixed.toml");
    let arr = read(&file).unwrap();
    let arr = &arr.exact.as_ref().unwrap().array;
    let acc = v["accuracy"]["by_failures"].as_array().unwrap();
    let mut alpha_rows = 0;
    for row in acc {
        let m = row["m"].as_u64().unwrap() as usize;
        let is_alpha = row["er2_coefficients"]
            .as_str()
            .is_some_and(|t| t.contains("signs of s = sin α and c = cos α"));
        if !is_alpha {
            continue;
        }
        alpha_rows += 1;
        let mins = row["minimizers"].as_array().unwrap();
        assert!(!mins.is_empty(), "m = {m}: {row}");
        let min_er = parse_real_alg(row["min_er"].as_str().unwrap())
            .unwrap()
            .to_f64();
        // None where a set loses rank (E_R² has a pole there: 45° at m = 1).
        let er_at = |deg: f64| -> Option<f64> {
            let h = arr.h_f64(deg.to_radians());
            let fl = redimu::numeric::failures(&h, m, &Default::default()).unwrap();
            fl.e_r.filter(|_| fl.singular.is_empty())
        };
        let tol = 1e-10 * min_er;
        for x in mins {
            let (u, t) = (
                parse_real_alg(x["u"].as_str().unwrap()).unwrap().to_f64(),
                parse_real_alg(x["t"].as_str().unwrap()).unwrap().to_f64(),
            );
            let alpha = x["alpha_deg"].as_f64().unwrap();
            assert!(((2.0 * t.atan()).to_degrees() - alpha).abs() < 1e-9, "{x}");
            let s = 2.0 * t / (1.0 + t * t);
            assert!((s * s - u).abs() < 1e-14, "{x}");
            let e = er_at(alpha).unwrap();
            assert!(
                (e - min_er).abs() < tol,
                "m = {m}: {e} at α* against {min_er}"
            );
        }
        // Every 0.05° of (0°, 90°), then every 10⁻⁵° about the best.
        let mut best = (f64::INFINITY, 0.0);
        for k in 1..1800 {
            let deg = 0.05 * k as f64;
            let Some(e) = er_at(deg) else { continue };
            assert!(
                e >= min_er - tol,
                "m = {m}: E_R({deg}°) = {e} below {min_er}"
            );
            if e < best.0 {
                best = (e, deg);
            }
        }
        for k in -5000..=5000 {
            let deg = best.1 + 1e-5 * k as f64;
            if let Some(e) = er_at(deg) {
                assert!(
                    e >= min_er - tol,
                    "m = {m}: E_R({deg}°) = {e} below {min_er}"
                );
                best.0 = best.0.min(e);
            }
        }
        assert!(
            best.0 - min_er < tol,
            "m = {m}: scanned {} against {min_er}",
            best.0
        );
    }
    assert!(alpha_rows > 0, "no E_R² of the α-field in {v}");
}

/// The t = tan(α/2) route on the paper's 6S, whose E_R(6,m)² are functions of u: for every
/// m whose E_R² depends on α, the t-route (`minimize_alpha` on E_R² as an element of the
/// α-field) finds the u-route's minimisers and minimum, compared exactly.
#[test]
fn t_route_of_an_even_er2_agrees_with_the_u_route() {
    use redimu::algebra::{budget::WorkMeter, Alpha, RatFunc, Tower};
    use redimu::analyses::{accuracy_report::accuracy, minimize_alpha::minimize_alpha};
    use std::cmp::Ordering;
    let arr = read(&data("6S.toml")).unwrap();
    let rep = accuracy(&arr.exact.as_ref().unwrap().array).unwrap();
    let mut compared = 0;
    for b in &rep.by_failures {
        let (Some(f), Some(mu)) = (&b.er2, &b.minimum) else {
            continue;
        };
        if mu.constant.is_some() {
            continue;
        }
        let fs: RatFunc<Surd> = f.map(|q| Surd::Rat(q.0.clone())).unwrap();
        let x = Alpha::scalar(fs);
        // In t the degrees double: where the budget refuses, it says so.
        let mt = match minimize_alpha(&x, &Tower::new(), &mut WorkMeter::default()).unwrap() {
            Ok(mt) => mt,
            Err(why) => {
                assert!(why.contains("work budget"), "m = {}: {why}", b.m);
                continue;
            }
        };
        assert_eq!(mt.minimizers.len(), mu.minimizers.len(), "m = {}", b.m);
        for (a, c) in mt.minimizers.iter().zip(&mu.minimizers) {
            assert_eq!(a.cmp(c), Ordering::Equal, "m = {}: {a} against {c}", b.m);
        }
        let (vt, vu) = (mt.min_value.unwrap(), mu.min_value.clone().unwrap());
        assert_eq!(
            vt.cmp(&vu),
            Ordering::Equal,
            "m = {}: {vt} against {vu}",
            b.m
        );
        assert_eq!(mt.half_tan.as_ref().unwrap().len(), mt.minimizers.len());
        compared += 1;
    }
    assert!(compared >= 1, "6S: no m within the budget of the t-route");
}

/// The t-route on small closed forms: u(t) = 4t²/(1 + t²)² (at t = 1/2, u = 16/25), and
/// s + c, whose infimum 1 is approached at both ends of (0°, 90°) and not attained (its
/// one critical point, α = 45°, is its maximum √2).
#[test]
fn t_route_on_closed_forms() {
    use redimu::algebra::{budget::WorkMeter, parse_alpha, Field, Tower, Q};
    use redimu::analyses::minimize::Limit;
    use redimu::analyses::minimize_alpha::{minimize_alpha, u_of_half_tan};
    use std::cmp::Ordering;
    let u = u_of_half_tan().unwrap();
    let half = Q::int(1).div(&Q::int(2)).unwrap();
    assert_eq!(u.eval(&half).unwrap(), Q::int(16).div(&Q::int(25)).unwrap());
    let mut t = Tower::new();
    let x = parse_alpha("s + c", &mut t).unwrap();
    let m = minimize_alpha(&x, &t, &mut WorkMeter::default())
        .unwrap()
        .unwrap();
    assert!(m.minimizers.is_empty() && m.min_value.is_none());
    assert!(m.half_tan.as_ref().is_some_and(|h| h.is_empty()));
    assert_eq!(m.critical.len(), 1);
    let (uc, vc) = &m.critical[0];
    assert_eq!(uc.cmp(&parse_real_alg("1/2").unwrap()), Ordering::Equal);
    assert_eq!(vc.cmp(&parse_real_alg("sqrt(2)").unwrap()), Ordering::Equal);
    for l in [&m.at_zero, &m.at_one] {
        assert!(
            matches!(l, Limit::Finite(v) if v.to_string() == "1"),
            "{l:?}"
        );
    }
}
