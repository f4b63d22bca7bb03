//! The cost of the set analyses against what the work meter charges for them:
//! `docs/robustness.md`, "The set analyses".
//!
//! `cargo run --release --example set_work_grid -- FILE…` runs, for each array file,
//! the exact reliability, the exact detection/isolation (as `analyze` does it) and,
//! with failure groups, the exact analysis over failed parts, each on its own meter
//! that counts but never refuses, and prints the CPU time of each beside the units
//! charged. `-- --parity SYSTEM U…` does the same for `redimu parity SYSTEM --u U`.
//! CPU time is this thread's (`/proc/thread-self/schedstat`), so other load on the
//! machine changes it little.

use redimu::algebra::budget::{surd_op_cost, WorkMeter};
use redimu::algebra::{linear, Matrix, Surd};
use redimu::analyses::exact_sweep::ExactSweep;
use redimu::analyses::fdi_ranks::{fdi_by_ranks, rank_sets};
use redimu::array::failure_sets::binomial_u64;

/// CPU seconds of this thread so far.
fn cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").expect("schedstat");
    s.split_whitespace().next().unwrap().parse::<f64>().unwrap() / 1e9
}

fn row(file: &str, what: &str, secs: f64, meter: &WorkMeter) {
    let units = meter.set_work();
    println!(
        "| {file} | {what} | {secs:.3} | {units} | {:.2} |",
        units as f64 / (1000.0 * secs).max(1e-9)
    );
}

fn files(paths: &[String]) {
    for p in paths {
        let arr = redimu::array::file::read(std::path::Path::new(p)).expect("an array file");
        let Some(e) = &arr.exact else {
            println!("| {p} | not exact | | | |");
            continue;
        };
        let mut m = WorkMeter::unlimited();
        let t = cpu();
        redimu::analyses::reliability::report_for_array(&e.array, &mut m).expect("reliability");
        row(p, "reliability", cpu() - t, &m);
        let n = arr.n();
        if !arr.parametric && n > 3 {
            let kmax = (n - 3).min(if n <= 8 { 3 } else { 2 });
            let mut m = WorkMeter::unlimited();
            let t = cpu();
            let sweep = ExactSweep::new(&e.array, None);
            if let Some(sw) = &sweep {
                let _ = m.check_sweep(rank_sets(n, kmax), sw.basis().len(), sw.coordinate_bits());
            }
            let by_ranks = sweep.and_then(|sw| fdi_by_ranks(&sw, kmax));
            let how = if by_ranks.is_some() {
                "FDI (ranks)"
            } else {
                let h: Matrix<Surd> = e.array.h.map(|x| x.parts()[0].coeff(0));
                let v = linear::nullspace(&h.transpose());
                let cost = v.iter().flatten().map(surd_op_cost).fold(1.0, f64::max);
                let sizes: Vec<(usize, u64)> =
                    (1..=kmax).map(|k| (k, binomial_u64(n, k))).collect();
                let _ = m.check_fdi(n, v.len(), &sizes, cost);
                redimu::analyses::fdi::fdi(&v, n, kmax);
                "FDI (V)"
            };
            row(p, how, cpu() - t, &m);
        }
        if arr.has_groups() {
            let unit = arr.unit_axes_at(arr.alpha_deg.unwrap_or(45.0));
            let mut m = WorkMeter::unlimited();
            let t = cpu();
            redimu::analyses::part_failures::analyze_parts(&arr, &unit, arr.alpha_deg, &mut m)
                .expect("parts")
                .expect("at most 16 parts");
            row(p, "parts", cpu() - t, &m);
        }
    }
}

fn parity(system: &str, us: &[String]) {
    for u in us {
        let t = cpu();
        let mut m = WorkMeter::unlimited();
        let r = redimu::analyses::parity_report::report_metered(
            system,
            redimu::analyses::parity::At::U(u.clone()),
            &mut m,
        );
        let secs = cpu() - t;
        let ok = if r.is_ok() { "ok" } else { "error" };
        let units = m.set_work();
        let bits = redimu::algebra::budget::rational_bits(
            &redimu::algebra::parse_surd(u, &mut redimu::algebra::Tower::new())
                .ok()
                .and_then(|x| x.as_rational().cloned())
                .unwrap_or_default(),
        );
        println!(
            "| parity {system} --u ({bits}-bit u) | {ok} | {secs:.3} | {units} | {:.2} |",
            units as f64 / (1000.0 * secs).max(1e-9)
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    println!("| input | analysis | CPU time (s) | charged (work units) | charged / ms |");
    println!("|---|---|---|---|---|");
    match args.first().map(String::as_str) {
        Some("--parity") if args.len() > 2 => parity(&args[1], &args[2..]),
        _ => files(&args),
    }
}
