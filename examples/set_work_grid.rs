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
//! then the rank of the relations of a `parity_span`), for each `er2` claim on a fixed
//! array (its sum, as `check` computes it), each `et2` or `ex2` claim (one set), and
//! the rank of H of each `parity_dimension` claim and the null space of Hᵀ of each `fdi`
//! claim and spanning or six-double lemma ([`WorkMeter::check_h_rank`]).
//! The first row of each array file is the Gram determinant of the whole array, as the
//! reader forms it ([`WorkMeter::check_rows_gram`]); with `GRID_GRAM_ONLY` set, the
//! only one.
//! `-- --fdi K FILE…` times the exact detection and isolation of k = 1 … K failures
//! from the parity matrix of each fixed array (what `check` does for an `fdi` claim,
//! the null space of Hᵀ included) beside [`WorkMeter::check_fdi`]'s charge.
//! `-- --report FILE…` runs the exact accuracy report of each array file on a traced
//! meter ([`WorkMeter::traced`]) and prints, per m, each α-field sum
//! ([`WorkMeter::check_alpha_sum`], its four parts together) and each minimiser over
//! the tower ([`WorkMeter::check_tower_minimizer`]): the units charged and the CPU
//! time of the step.
//! `-- --angles SECS FILE…` seeks, for each set of kept sensors of each family file that
//! spans and holds no three independent α-free rows (as the exact reliability does), the
//! angles where it loses rank ([`quadrant_zeros`]) and prints one row per set: the sizes
//! of its det (degree, bits, tower depth), the CPU time of the search and
//! [`WorkMeter::check_angles`]'s charge (the smallest sets first); a file stops after SECS of CPU time (a set that
//! runs longer is stopped from outside: its charge is printed before it starts).
//! `-- --entries FILE…` evaluates the entries of each file of `[[sensor]]` axes, then the
//! squared lengths of its axes (and, for a fixed array, the weights' inverses and its rows
//! scaled by their largest entry), each beside [`WorkMeter::check_entry_ops`]'s charge.
//! `-- --dets PER FILE…` forms det G and adj G of the first PER sets of each size of each
//! array file (as the accuracy report does) and prints one row per set: its rows, the
//! size of H's entries, the bits of its rows over one denominator, the CPU time and the
//! charge of the family paths ([`family_set_gram_size`]).
//! `-- --sweep FILE…` forms the outer products wⱼhⱼhⱼᵀ of the exact sweep of each fixed
//! array file (with the file's weights) beside `exact_sweep::outer_product_ops`' charge.
//! `-- --parity-index FILE…` forms the parity-column index (P = I − H G⁻¹ Hᵀ and the
//! cosines of its columns) of the array of each `optimal` claim with objective `parity`
//! of claims files beside [`WorkMeter::check_parity_index`]'s charge.
//! `-- --quotients SECS FILE…` forms Σ tr adj G_S / det G_S of each fixed array file's exact
//! E_R(n,m)², m = 0 … n − 3, beside `WorkMeter::check_quotient_sum`'s charge.
//! CPU time is this thread's (`/proc/thread-self/schedstat`), so other load on the
//! machine changes it little.

use redimu::algebra::alpha_zeros::quadrant_zeros;
use redimu::algebra::budget::{
    alpha_poly_size, angles_size, family_rows_size, family_set_gram_size, surd_op_cost, WorkMeter,
};
use redimu::algebra::{linear, Matrix, Ring, Surd};
use redimu::analyses::exact_sweep::ExactSweep;
use redimu::analyses::fdi_ranks::{fdi_by_ranks, rank_sets};
use redimu::array::failure_sets::binomial_u64;
use redimu::claims::user::spec::{ClaimSpec, Kind, Quantity, Relations};

/// CPU seconds of this thread so far.
fn cpu() -> f64 {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").expect("schedstat");
    s.split_whitespace().next().unwrap().parse::<f64>().unwrap() / 1e9
}

/// Units per ms of CPU time, to two decimals; blank under 1 ms (the clock's resolution
/// makes a ratio there meaningless).
fn per_ms(units: f64, secs: f64) -> String {
    if secs < 1e-3 {
        String::new()
    } else {
        format!("{:.2}", units / (1000.0 * secs))
    }
}

fn row(file: &str, what: &str, secs: f64, meter: &WorkMeter) {
    let units = meter.set_work_units();
    println!(
        "| {file} | {what} | {secs:.3} | {units:.1} | {} |",
        per_ms(units, secs)
    );
}

/// The array files of `paths` read, each exact one with its path; a row saying so for
/// each that is not.
fn exact_files(paths: &[String]) -> impl Iterator<Item = (&str, redimu::array::file::UserArray)> {
    paths.iter().filter_map(|p| {
        let arr = redimu::array::file::read(std::path::Path::new(p)).expect("an array file");
        if arr.exact.is_none() {
            println!("| {p} | not exact | | | |");
            return None;
        }
        Some((p.as_str(), arr))
    })
}

fn files(paths: &[String]) {
    for (p, arr) in exact_files(paths) {
        let e = arr.exact.as_ref().expect("an exact file");
        // The Gram determinant of the whole array, as the reader forms it.
        let mut m = WorkMeter::unlimited();
        let _ = m.check_rows_gram(arr.n(), &e.array.h);
        let (z, depth) = redimu::algebra::budget::alpha_poly_matrix_size(&e.array.h);
        let t = cpu();
        std::hint::black_box(e.array.h.gram().det());
        row(
            p,
            &format!(
                "det HᵀH ({} rows, degree {}, {} bits, depth {depth})",
                arr.n(),
                z.degree,
                z.bits
            ),
            cpu() - t,
            &m,
        );
        if std::env::var_os("GRID_GRAM_ONLY").is_some() {
            continue;
        }
        let mut m = WorkMeter::unlimited();
        let t = cpu();
        redimu::analyses::reliability::report_for_array(&e.array, &mut m).expect("reliability");
        row(p, "reliability", cpu() - t, &m);
        if arr.parametric {
            // The Gram determinants alone, as the reliability forms them.
            let n = arr.n();
            let whole = family_rows_size(&e.array.h);
            let z = whole.0;
            let mut m = WorkMeter::unlimited();
            let t = cpu();
            for k in 0..=n.saturating_sub(3) {
                for failed in redimu::array::failure_sets::combinations(n, k) {
                    let keep = redimu::array::failure_sets::survivors(n, &failed);
                    let _ =
                        m.check_rows_gram_at(n - k, family_set_gram_size(&e.array.h, &keep, whole));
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
            let sweep = ExactSweep::new_metered(&e.array, None, &mut m).unwrap_or(None);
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
                let _ = m.check_fdi(n, &sizes, cost);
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
            "| parity {system} --u ({bits}-bit u) | {ok} | {secs:.3} | {units} | {} |",
            per_ms(units as f64, secs)
        );
    }
}

/// The exact FDI of k = 1 … `k` of each fixed array of `paths`, as `check` runs it.
fn fdi_grid(k: usize, paths: &[String]) {
    for p in paths {
        let arr = redimu::array::file::read(std::path::Path::new(p)).expect("an array file");
        let Some(e) = arr.exact.as_ref().filter(|_| !arr.parametric) else {
            println!("| {p} | not a fixed exact array | | | |");
            continue;
        };
        let n = arr.n();
        let mut m = WorkMeter::unlimited();
        let t = cpu();
        let h: Matrix<Surd> = e.array.h.map(|x| x.parts()[0].coeff(0));
        let v = linear::nullspace(&h.transpose());
        let cost = v.iter().flatten().map(surd_op_cost).fold(1.0, f64::max);
        let sizes: Vec<(usize, u64)> = (1..=k).map(|j| (j, binomial_u64(n, j))).collect();
        let _ = m.check_fdi(n, &sizes, cost);
        let rows = redimu::analyses::fdi::fdi(&v, n, k);
        assert_eq!(rows.len(), k.min(n));
        row(
            p,
            &format!("FDI k ≤ {k} (op cost {cost:.1})"),
            cpu() - t,
            &m,
        );
    }
}

/// One step of a traced report: its model, units, start and end clock, and the sizes
/// of each charge.
type Step<'a> = (&'a str, f64, f64, Option<f64>, Vec<&'a str>);

/// The traced charges of the exact accuracy report of each file of `paths`.
fn report_grid(paths: &[String]) {
    for p in paths {
        let arr = redimu::array::file::read(std::path::Path::new(p)).expect("an array file");
        // Past 10⁶ units (the model's) a step is refused rather than run: the grid stays
        // within minutes.
        let mut m = WorkMeter::unlimited()
            .with_algebraic_limit(1_000_000)
            .traced(cpu);
        let t = cpu();
        let r = redimu::analyses::analyze::exact_accuracy_metered(&arr, &mut m);
        let whole = cpu() - t;
        let ok = if r.is_ok() { "ok" } else { "error" };
        // The charges of one step: consecutive ones of a model with one end.
        let mut steps: Vec<Step> = Vec::new();
        for c in m.trace() {
            match steps.last_mut() {
                Some(s) if s.0 == c.model && s.3 == c.end => {
                    s.1 += c.units;
                    s.4.push(&c.what);
                }
                _ => steps.push((c.model, c.units, c.start, c.end, vec![&c.what])),
            }
        }
        for (i, (model, units, start, end, what)) in steps.iter().enumerate() {
            let secs = end.map_or(f64::NAN, |e| e - start);
            // The sizes only: the numbers of each charge's message.
            let sizes: Vec<String> = what
                .iter()
                .map(|w| {
                    let v: Vec<&str> = w
                        .split(|c: char| !c.is_ascii_digit())
                        .filter(|x| !x.is_empty())
                        .collect();
                    format!("({})", v.join(", "))
                })
                .collect();
            println!(
                "| {p} | {model} #{i} {} | {secs:.3} | {units:.1} | {} |",
                sizes.join(" "),
                per_ms(*units, secs)
            );
        }
        println!(
            "| {p} | whole report ({ok}) | {whole:.3} | {} | |",
            m.charged().1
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

/// The `er2`, `et2` and `ex2` claims of a file: (claim, array, quantity).
fn quantity_claims(c: &ClaimSpec, out: &mut Vec<(String, usize, Quantity)>) {
    match &c.kind {
        Kind::Compare { quantity, .. } => {
            for &a in &c.arrays {
                out.push((c.id.clone(), a, quantity.clone()));
            }
        }
        Kind::All(parts) => parts.iter().for_each(|p| quantity_claims(p, out)),
        _ => {}
    }
}

/// Each `er2` claim on a fixed array (the report's sum for one m: the sweep and the
/// distinct determinants charged) and each `et2` or `ex2` claim (one set's det, adj and
/// E_T²), timed beside its charge.
fn quantities(p: &str, file: &redimu::claims::user::spec::ClaimsFile) {
    use redimu::analyses::accuracy::set_errors;
    let mut found = Vec::new();
    file.claims
        .iter()
        .for_each(|c| quantity_claims(c, &mut found));
    for (id, a, q) in found {
        let arr = &file.arrays[a].array;
        let mut m = WorkMeter::unlimited();
        match &q {
            Quantity::Er2(k) if !arr.is_parametric() => {
                let t = cpu();
                let r = redimu::analyses::accuracy_report::fixed_er2(arr, *k, &mut m);
                let secs = cpu() - t;
                let (bits, _) = m.charged();
                row(
                    &format!("{p} {id}"),
                    &format!(
                        "E_R({},{k})² (sweep; {bits} bits of sums){}",
                        arr.n(),
                        if matches!(r, Ok(Ok(Some(_)))) {
                            ""
                        } else {
                            ", not summed"
                        }
                    ),
                    secs,
                    &m,
                );
            }
            Quantity::Et2(f) | Quantity::Ex2(_, f) => {
                let _ = m.check_rows_gram(arr.n() - f.len(), &arr.h);
                let t = cpu();
                let r = if arr.is_parametric() {
                    set_errors(&arr.h, f).map(|_| ())
                } else {
                    set_errors(&redimu::claims::user::decide::fixed_h(arr), f).map(|_| ())
                };
                row(
                    &format!("{p} {id}"),
                    &format!(
                        "E_T² of {} sensors{}",
                        arr.n() - f.len(),
                        if r.is_ok() { "" } else { ", not spanning" }
                    ),
                    cpu() - t,
                    &m,
                );
            }
            _ => {}
        }
    }
}

/// The row reductions of H that `check` charges ([`WorkMeter::check_h_rank`]):
/// rank H of each `parity_dimension` claim and the null space of Hᵀ of each `fdi` claim
/// and spanning or six-double lemma, over the α-field for a family, over the tower for a
/// fixed array (as `check` computes them), each beside its charge.
fn ranks(p: &str, file: &redimu::claims::user::spec::ClaimsFile) {
    use redimu::claims::user::spec::Lemma;
    for c in &file.claims {
        let null_space = match &c.kind {
            Kind::ParityDimension(_) => false,
            Kind::Fdi { .. } | Kind::Lemma(Lemma::Spanning | Lemma::SixDouble) => true,
            _ => continue,
        };
        for &i in &c.arrays {
            let arr = &file.arrays[i].array;
            let h = redimu::analyses::parity::h_alpha(arr);
            let h = if null_space { h.transpose() } else { h };
            let mut m = WorkMeter::unlimited();
            let _ = m.check_h_rank("H", &h);
            let fixed = arr.h.map(|x| x.parts()[0].coeff(0));
            let fixed = if null_space { fixed.transpose() } else { fixed };
            let t = cpu();
            let got = match (null_space, arr.is_parametric()) {
                (false, true) => linear::rank(&h),
                (false, false) => linear::rank(&fixed),
                (true, true) => linear::nullspace(&h).len(),
                (true, false) => linear::nullspace(&fixed).len(),
            };
            let what = if null_space {
                format!("null space of Hᵀ ({got} rows; 3 × {})", arr.n())
            } else {
                format!("rank H = {got} ({} × 3)", arr.n())
            };
            row(&format!("{p} {}", c.id), &what, cpu() - t, &m);
        }
    }
}

fn claims(paths: &[String]) {
    use redimu::algebra::relation_work::residual_size;
    use redimu::analyses::parity::residual;
    use redimu::claims::user::relations::{coefficients, evaluate};
    for p in paths {
        let file =
            redimu::claims::user::spec::read(std::path::Path::new(p)).expect("a claims file");
        quantities(p, &file);
        ranks(p, &file);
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

/// The angles of every spanning set of each family of `paths` that needs them, one row
/// per set, each file stopped after `secs` of CPU time.
fn angles_grid(secs: f64, paths: &[String]) {
    use redimu::analyses::accuracy_report::{fixed_triple_spans, rows_without_alpha};
    use redimu::array::failure_sets::{combinations, survivors};
    use std::io::Write;
    for p in paths {
        let arr = redimu::array::file::read(std::path::Path::new(p)).expect("an array file");
        let Some(e) = arr.exact.as_ref().filter(|_| arr.parametric) else {
            println!("| {p} | not an exact family | | | |");
            continue;
        };
        let (a, n) = (&e.array, arr.n());
        let fixed_rows = rows_without_alpha(a);
        let started = cpu();
        // The smallest sets first: the cheapest searches.
        'file: for k in (0..=n.saturating_sub(3)).rev() {
            for failed in combinations(n, k) {
                if cpu() - started > secs {
                    println!("| {p} | (stopped after {secs} s) | | | |");
                    break 'file;
                }
                let det = a.h.select_rows(&survivors(n, &failed)).gram().det();
                if det.is_zero() || fixed_triple_spans(&fixed_rows, &failed) {
                    continue;
                }
                let (z, depth) = alpha_poly_size(&det);
                let (conj, zn, _) = angles_size(&det);
                let mut m = WorkMeter::unlimited();
                let _ = m.check_angles(&det);
                let what = format!(
                    "angles, failed {failed:?} (det degree {}, {} bits, depth {depth}; k = {conj}, \
                     D_N = {}, B = {})",
                    z.degree, z.bits, zn.degree, zn.bits
                );
                // Seen before the search starts, should it be stopped from outside.
                eprintln!("{p}: {what}: {:.1} units charged", m.set_work_units());
                let _ = std::io::stderr().flush();
                let t = cpu();
                let found = quadrant_zeros(&det).map(|z| z.len());
                let spent = cpu() - t;
                let how = match found {
                    Ok(z) => format!("{what}, {z} zero(s)"),
                    Err(_) => format!("{what}, undecided"),
                };
                row(p, &how, spent, &m);
                let _ = std::io::stdout().flush();
            }
        }
    }
}

/// `-- --entries FILE…`: for each array file of `[[sensor]]` axes, its entries evaluated
/// (each operation charged, [`WorkMeter::check_entry_ops`]), then the squared lengths
/// of its axes and, for a fixed array, its rows scaled by their largest entry, each
/// charged as the reader charges it (`array::file`), on a meter that never refuses.
fn entries_grid(paths: &[String]) {
    use redimu::algebra::entry_work::{scaled_row_ops, squared_length_ops, Shape};
    for p in paths {
        let doc: toml::Table =
            toml::from_str(&std::fs::read_to_string(p).expect("read")).expect("toml");
        let mut tower = redimu::algebra::Tower::new();
        let mut m = WorkMeter::unlimited();
        let t = cpu();
        let mut h = Vec::new();
        for s in doc["sensor"].as_array().expect("[[sensor]]") {
            let row: Vec<_> = s["axis"]
                .as_array()
                .expect("axis")
                .iter()
                .map(|x| {
                    redimu::array::sensor_array::parse_entry_metered(
                        x.as_str().expect("an exact entry"),
                        &mut tower,
                        &mut m,
                    )
                    .expect("entry")
                })
                .collect();
            h.push(row);
        }
        row(p, "entries", cpu() - t, &m);
        let array = redimu::array::sensor_array::SensorArray {
            name: String::new(),
            sensors: (0..h.len()).map(|i| i.to_string()).collect(),
            h: Matrix::from_rows(h.clone()),
            tower,
        };
        let fixed = !array.is_parametric();
        let mut m = WorkMeter::unlimited();
        for r in &h {
            let shapes: Vec<Shape> = r.iter().map(Shape::of_alpha_poly).collect();
            let _ = m.check_entry_ops(squared_length_ops(&shapes), String::new);
        }
        let t = cpu();
        let l2 = array.squared_lengths();
        row(p, "squared lengths", cpu() - t, &m);
        if fixed {
            use redimu::algebra::Field;
            let mut m = WorkMeter::unlimited();
            let c: Vec<Surd> = l2.iter().map(|x| x.parts()[0].coeff(0)).collect();
            for x in &c {
                let _ = m.check_entry_ops(
                    redimu::algebra::entry_work::inverse_ops(Shape::of_surd(x)),
                    String::new,
                );
            }
            let t = cpu();
            for x in &c {
                std::hint::black_box(x.inv().expect("nonzero"));
            }
            row(p, "weights (inverses)", cpu() - t, &m);
        }
        if fixed {
            let mut m = WorkMeter::unlimited();
            for r in &h {
                let shapes: Vec<Shape> = r.iter().map(Shape::of_alpha_poly).collect();
                let _ = m.check_entry_ops(scaled_row_ops(&shapes), String::new);
            }
            let t = cpu();
            std::hint::black_box(array.scaled_rows_f64());
            row(p, "scaled rows", cpu() - t, &m);
        }
    }
}

/// The Gram determinant and adjugate of the first `per` sets of each size of each family
/// of `paths` (as the accuracy report forms them, `gram_parts`), one row per set: its
/// rows, the size of H's entries, the bits of its rows over one denominator
/// ([`rows_common_bits`]), the CPU time and the charge of the exact reliability
/// ([`family_set_gram_size`]).
fn dets_grid(per: usize, paths: &[String]) {
    use redimu::algebra::budget::rows_common_bits;
    use redimu::array::failure_sets::{combinations, survivors};
    use std::io::Write;
    for (p, arr) in exact_files(paths) {
        let e = arr.exact.as_ref().expect("an exact file");
        let (h, n) = (&e.array.h, arr.n());
        let whole = family_rows_size(h);
        let (z, depth) = (whole.0, whole.1);
        for k in 0..=n.saturating_sub(3) {
            for failed in combinations(n, k).take(per) {
                let keep = survivors(n, &failed);
                let common = rows_common_bits(h, &keep);
                let mut m = WorkMeter::unlimited();
                let _ = m.check_rows_gram_at(keep.len(), family_set_gram_size(h, &keep, whole));
                let t = cpu();
                std::hint::black_box(redimu::analyses::accuracy::gram_parts(h, &keep));
                row(
                    p,
                    &format!(
                        "det, adj of {} rows (degree {}, {} bits, {common} bits over one \
                         denominator, depth {depth}, {:.2} coordinates)",
                        keep.len(),
                        z.degree,
                        z.bits,
                        whole.3
                    ),
                    cpu() - t,
                    &m,
                );
                let _ = std::io::stdout().flush();
            }
        }
    }
}

/// `-- --sweep FILE…`: for each fixed exact array file, the outer products of its exact
/// sweep with the file's weights ([`ExactSweep::new_metered`], as the accuracy report
/// forms them) beside [`outer_product_ops`]' charge.
///
/// [`ExactSweep::new_metered`]: redimu::analyses::exact_sweep::ExactSweep::new_metered
/// [`outer_product_ops`]: redimu::analyses::exact_sweep::outer_product_ops
fn sweep_grid(paths: &[String]) {
    use redimu::analyses::exact_sweep::{outer_product_ops, ExactSweep};
    for (p, arr) in exact_files(paths) {
        let e = arr.exact.as_ref().expect("an exact file");
        let mut m = WorkMeter::unlimited();
        let (_, bits) = outer_product_ops(&e.array, Some(&e.weights));
        let t = cpu();
        let sw = ExactSweep::new_metered(&e.array, Some(&e.weights), &mut m).unwrap_or(None);
        let what = format!(
            "outer products ({bits} bits modelled, {} formed)",
            sw.as_ref().map_or(0, |s| s.coordinate_bits())
        );
        row(p, &what, cpu() - t, &m);
    }
}

/// `-- --parity-index FILE…`: the parity-column index of the array of each `optimal`
/// claim with objective `parity` of each claims file, beside
/// [`WorkMeter::check_parity_index`]'s charge ([`parity_index_ops`]).
///
/// [`parity_index_ops`]: redimu::algebra::parity_work::parity_index_ops
fn parity_index_grid(paths: &[String]) {
    use redimu::algebra::parity_work::parity_index_ops;
    use redimu::claims::user::decide::fixed_h;
    use redimu::claims::user::search::parity_index2;
    use redimu::claims::user::spec::Objective;
    for p in paths {
        let file =
            redimu::claims::user::spec::read(std::path::Path::new(p)).expect("a claims file");
        for c in &file.claims {
            let Kind::Optimal {
                objective: Objective::Parity,
                ..
            } = &c.kind
            else {
                continue;
            };
            for &i in &c.arrays {
                let a = &file.arrays[i].array;
                let (ops, bits, depth) = parity_index_ops(&a.h);
                let mut m = WorkMeter::unlimited();
                let _ = m.check_parity_index(ops, String::new);
                let t = cpu();
                std::hint::black_box(parity_index2(&fixed_h(a)));
                row(
                    &format!("{p} {}", c.id),
                    &format!(
                    "{} rows, {bits} bits over one denominator, depth {depth}, {:.2} coordinates",
                    a.n(),
                    redimu::algebra::budget::rows_density(
                        &a.h,
                        &(0..a.n()).collect::<Vec<_>>()
                    )
                ),
                    cpu() - t,
                    &m,
                );
            }
        }
    }
}

/// `-- --quotients SECS FILE…`: for each fixed exact array file and m = 0 … n − 3, the
/// quotients and sum Σ tr adj G_S / det G_S of its exact E_R(n,m)² as `fixed_er2` forms
/// them (unit weights), beside [`WorkMeter::check_quotient_sum`]'s charge (a traced
/// meter, never refusing); a file's larger m are not run once one step took SECS.
///
/// [`WorkMeter::check_quotient_sum`]: redimu::algebra::budget::WorkMeter::check_quotient_sum
fn quotients_grid(secs: f64, paths: &[String]) {
    use redimu::analyses::accuracy_report::fixed_er2;
    for (p, arr) in exact_files(paths) {
        let e = arr.exact.as_ref().expect("an exact file");
        for m in 0..=e.array.n().saturating_sub(3) {
            let mut meter = WorkMeter::unlimited().traced(cpu);
            let _ = fixed_er2(&e.array, m, &mut meter);
            let mut slow = false;
            for c in meter.trace().iter().filter(|c| c.model == "quotient_sum") {
                let t = c.end.unwrap_or(c.start) - c.start;
                slow |= t > secs;
                println!(
                    "| {p} | m = {m}: {} | {t:.3} | {:.1} | {} |",
                    c.what,
                    c.units,
                    per_ms(c.units, t)
                );
            }
            if slow {
                break;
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
        Some("--fdi") if args.len() > 2 => fdi_grid(args[1].parse().expect("K"), &args[2..]),
        Some("--report") => report_grid(&args[1..]),
        Some("--entries") => entries_grid(&args[1..]),
        Some("--dets") if args.len() > 2 => dets_grid(args[1].parse().expect("PER"), &args[2..]),
        Some("--sweep") => sweep_grid(&args[1..]),
        Some("--parity-index") => parity_index_grid(&args[1..]),
        Some("--quotients") if args.len() > 2 => {
            quotients_grid(args[1].parse().expect("SECS"), &args[2..])
        }
        Some("--angles") if args.len() > 2 => {
            angles_grid(args[1].parse().expect("SECS"), &args[2..])
        }
        _ => files(&args),
    }
}
