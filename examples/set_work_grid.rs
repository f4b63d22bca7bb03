//! The cost of the set analyses against what the work meter charges for them:
//! `docs/robustness.md`, "The set analyses".
//!
//! `cargo run --release --example set_work_grid -- FILE…` runs, for each array file,
//! the exact reliability, the exact detection/isolation (as `analyze` does it) and,
//! with failure groups, the exact analysis over failed parts, each on its own meter
//! that counts but never refuses, and prints the CPU time of each beside the units
//! charged. `-- --parity SYSTEM U…` does the same for `redimu parity SYSTEM --u U`,
//! and `-- --claims FILE…` for each relation of the `relation`, `parity_span` and
//! `moves` claims of claims files (vᵀH and its common zeros, one relation at a time,
//! then the rank of the relations of a `parity_span`).
//! CPU time is this thread's (`/proc/thread-self/schedstat`), so other load on the
//! machine changes it little.

use redimu::algebra::budget::{surd_op_cost, WorkMeter};
use redimu::algebra::{linear, Matrix, Surd};
use redimu::analyses::exact_sweep::ExactSweep;
use redimu::analyses::fdi_ranks::{fdi_by_ranks, rank_sets};
use redimu::array::failure_sets::binomial_u64;
use redimu::claims::user::spec::{ClaimSpec, Kind, Relations};

/// CPU seconds of this thread so far.
fn cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").expect("schedstat");
    s.split_whitespace().next().unwrap().parse::<f64>().unwrap() / 1e9
}

fn row(file: &str, what: &str, secs: f64, meter: &WorkMeter) {
    let units = meter.set_work_units();
    println!(
        "| {file} | {what} | {secs:.3} | {units:.1} | {:.2} |",
        units / (1000.0 * secs).max(1e-9)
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
        if arr.parametric {
            // The Gram determinants alone, as the reliability forms them.
            let n = arr.n();
            let (z, depth) = redimu::algebra::budget::alpha_poly_matrix_size(&e.array.h);
            let mut m = WorkMeter::unlimited();
            let t = cpu();
            for k in 0..=n.saturating_sub(3) {
                for failed in redimu::array::failure_sets::combinations(n, k) {
                    let _ = m.check_gram_det(n - k, z, depth);
                    let keep = redimu::array::failure_sets::survivors(n, &failed);
                    std::hint::black_box(e.array.h.select_rows(&keep).gram().det());
                }
            }
            row(
                p,
                &format!("dets (entries of degree {}, {} bits)", z.degree, z.bits),
                cpu() - t,
                &m,
            );
        }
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

/// The relations of the parity-relation claims of a claims file (parts of `all` too).
fn relation_claims(c: &ClaimSpec, out: &mut Vec<(String, usize, Relations, bool)>) {
    match &c.kind {
        Kind::Relation { relations, .. } | Kind::Moves { relations, .. } => {
            for &a in &c.arrays {
                out.push((c.id.clone(), a, relations.clone(), false));
            }
        }
        Kind::ParitySpan(relations) => {
            for &a in &c.arrays {
                out.push((c.id.clone(), a, relations.clone(), true));
            }
        }
        Kind::All(parts) => parts.iter().for_each(|p| relation_claims(p, out)),
        _ => {}
    }
}

fn claims(paths: &[String]) {
    use redimu::algebra::relation_work::residual_size;
    use redimu::analyses::parity::residual;
    use redimu::claims::user::relations::{coefficients, evaluate};
    for p in paths {
        let file =
            redimu::claims::user::spec::read(std::path::Path::new(p)).expect("a claims file");
        let mut found = Vec::new();
        file.claims
            .iter()
            .for_each(|c| relation_claims(c, &mut found));
        for (id, a, rels, span) in found {
            let spec = &file.arrays[a];
            let h = redimu::analyses::parity::h_alpha(&spec.array);
            let (vs, _) = coefficients(spec, &rels).expect("coefficients");
            for (k, (name, v)) in rels.names.iter().zip(&vs).enumerate() {
                let one = Relations {
                    names: vec![name.clone()],
                    coefficients: vec![rels.coefficients[k].clone()],
                };
                let z = residual_size(v, &h);
                let mut m = WorkMeter::unlimited();
                let _ = m.check_relation(v, &h);
                let t = cpu();
                let res = residual(&h, v);
                let form = cpu() - t;
                row(
                    &format!("{p} {id}"),
                    &format!(
                        "vᵀH of {name} (bound: degree {}, {} bits, depth {})",
                        z.degree, z.bits, z.depth
                    ),
                    form,
                    &m,
                );
                let mut m = WorkMeter::unlimited();
                let _ = m.check_zeros(&res);
                let (rz, _) = res.iter().map(redimu::algebra::budget::alpha_size).fold(
                    Default::default(),
                    |(a, l): (redimu::algebra::budget::Size, usize), (b, k)| (a.max(b), l.max(k)),
                );
                let t = cpu();
                let r = evaluate(&id, spec, &one, &mut WorkMeter::unlimited());
                let whole = cpu() - t;
                row(
                    &format!("{p} {id}"),
                    &format!(
                        "zeros of {name} (degree {}, {} bits){}",
                        rz.degree,
                        rz.bits,
                        if r.is_ok() { "" } else { ", an error" }
                    ),
                    (whole - form).max(0.0),
                    &m,
                );
            }
            if span {
                let vm = Matrix::from_rows(vs.clone());
                let mut m = WorkMeter::unlimited();
                let _ = m.check_rank("the relations", &vm);
                let t = cpu();
                let rank = linear::rank(&vm);
                row(
                    &format!("{p} {id}"),
                    &format!("rank {rank} of {} relations", vs.len()),
                    cpu() - t,
                    &m,
                );
            }
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    println!("| input | analysis | CPU time (s) | charged (work units) | charged / ms |");
    println!("|---|---|---|---|---|");
    match args.first().map(String::as_str) {
        Some("--parity") if args.len() > 2 => parity(&args[1], &args[2..]),
        Some("--claims") => claims(&args[1..]),
        _ => files(&args),
    }
}
