//! The cost of the exact minimiser on a grid of (bits, degree): `docs/robustness.md`.
//!
//! f = N/(u(1 − u)·D) with N of degree d and D of degree d − 2, their coefficients
//! seeded random b-bit positive integers, so that f > 0 on (0, 1), f → ∞ at both ends,
//! and f has an interior minimum, like an E_R²(u). Each point times `minimize_unit`
//! and the square root of the minimum (what the accuracy report does with E_R²), and
//! prints the work the meter charges for it.
//!
//! Run with `cargo run --release --example budget_grid` (a row stops after a point
//! over 15 s); `cargo run --release --example budget_grid -- FILE…` times the whole
//! exact accuracy report of each array file instead.

use num_bigint::BigInt;
use rand::{RngExt, SeedableRng};
use redimu::algebra::budget::{ratfunc_q_size, WorkMeter};
use redimu::algebra::{Poly, RatFunc, Q};
use redimu::analyses::minimize::minimize_unit_with;
use std::time::Instant;

/// A b-bit positive integer: the top bit set, the others random.
fn random_int(rng: &mut rand_pcg::Pcg64Mcg, bits: u64) -> BigInt {
    let mut x = BigInt::from(1);
    for _ in 1..bits {
        x = (x << 1usize) + BigInt::from(rng.random_range(0..2u8));
    }
    x
}

fn random_poly(rng: &mut rand_pcg::Pcg64Mcg, degree: usize, bits: u64) -> Poly<Q> {
    Poly::new(
        (0..=degree)
            .map(|_| Q(random_int(rng, bits).into()))
            .collect(),
    )
}

/// The whole exact accuracy report of each array file named, with a meter that does
/// not refuse: its time and what it charged; then, per m, the time of the minimiser
/// alone by the exact route (every value exact) and by the enclosure route (every
/// value enclosed), and the critical points.
fn files(paths: &[String]) {
    println!("| file | time (s) | bits of sums | charged (work units) |");
    println!("|---|---|---|---|");
    let mut per_m = Vec::new();
    for p in paths {
        let arr = redimu::array::file::read(std::path::Path::new(p)).expect("an array file");
        let mut meter = WorkMeter::unlimited();
        let t = Instant::now();
        let report =
            redimu::analyses::analyze::exact_accuracy_metered(&arr, &mut meter).expect("a report");
        let (sums, work) = meter.charged();
        println!(
            "| {p} | {:.3} | {sums} | {work} |",
            t.elapsed().as_secs_f64()
        );
        for b in report.iter().flat_map(|r| r.by_failures.iter()) {
            if let Some(f) = &b.er2 {
                per_m.push((p.clone(), b.m, f.clone()));
            }
        }
    }
    println!();
    println!("| file | m | degree | bits of f | critical points | exact route (s) | enclosure route (s) |");
    println!("|---|---|---|---|---|---|---|");
    for (p, m, f) in per_m {
        let z = ratfunc_q_size(&f);
        if z.degree == 0 {
            continue;
        }
        let skip = std::env::var("BUDGET_GRID_EXACT_UP_TO")
            .ok()
            .and_then(|s| s.parse::<usize>().ok())
            .is_some_and(|d| z.degree > d);
        let t = Instant::now();
        let exact = if skip {
            None
        } else {
            let mm = minimize_unit_with(&f, &mut |_| Ok(())).expect("a minimum");
            if let Some(v) = &mm.min_value {
                v.sqrt().expect("a square root");
            }
            Some(mm.critical.len())
        };
        let te = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let enc = minimize_unit_with(&f, &mut |_| {
            Err(redimu::algebra::AlgebraError::Domain {
                message: "enclose".into(),
            })
        });
        let tc = t.elapsed().as_secs_f64();
        let enc = match enc {
            Ok(_) => format!("{tc:.3}"),
            Err(_) => format!("{tc:.3} (not separated)"),
        };
        println!(
            "| {p} | {m} | {} | {} | {} | {} | {enc} |",
            z.degree,
            z.bits,
            exact.map_or("–".to_string(), |c| c.to_string()),
            exact.map_or("not run".to_string(), |_| format!("{te:.3}"))
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if !args.is_empty() {
        return files(&args);
    }
    let degrees = [2usize, 4, 6, 8, 12];
    let bits = [8u64, 32, 128, 512, 2048];
    println!(
        "| degree | bits of f | critical points | time (s) | charged (work units) | charged / ms |"
    );
    println!("|---|---|---|---|---|---|");
    for &d in &degrees {
        for &b in &bits {
            let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(296 + d as u64 * 1000 + b);
            let n = random_poly(&mut rng, d, b);
            let ends = Poly::from_ints(&[0, 1, -1]);
            let den = random_poly(&mut rng, d - 2, b) * &ends;
            let f = RatFunc::new(n, den).expect("a nonzero denominator");
            let z = ratfunc_q_size(&f);
            let mut meter = WorkMeter::unlimited();
            let t = Instant::now();
            let _ = meter.check_minimizer(&f);
            let m = minimize_unit_with(&f, &mut |r| {
                let _ = meter.check_value_at(&f, r);
                Ok(())
            })
            .expect("a minimum");
            if let Some(v) = &m.min_value {
                let _ = meter.check_sqrt(v);
                v.sqrt().expect("a square root");
            }
            let s = t.elapsed().as_secs_f64();
            println!(
                "| {} | {} | {} | {s:.3} | {} | {:.2} |",
                z.degree,
                z.bits,
                m.critical.len(),
                meter.charged().1,
                meter.charged().1 as f64 / (1000.0 * s)
            );
            if s > 15.0 {
                break;
            }
        }
    }
}
