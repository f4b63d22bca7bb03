//! `redimu-check DIR [--json]`: checks every certificate of DIR's Markdown
//! files. Exit 0 when all hold (prints each claim's verdict), 1 naming the
//! first failing certificate (file, line, id, what did not hold), 2 on bad
//! usage or an unreadable directory. `--tamper N [--seed S]` runs the tamper
//! harness instead (exit 1 when a mutant is accepted).

use std::process::ExitCode;

fn usage() -> ExitCode {
    eprintln!("usage: redimu-check DIR [--json] | redimu-check DIR --tamper N [--seed S]");
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let (mut dir, mut json, mut tamper, mut seed) = (None, false, None, 1u64);
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--json" => json = true,
            "--tamper" => match it.next().and_then(|x| x.parse::<usize>().ok()) {
                Some(n) => tamper = Some(n),
                None => return usage(),
            },
            "--seed" => match it.next().and_then(|x| x.parse::<u64>().ok()) {
                Some(s) => seed = s,
                None => return usage(),
            },
            _ if a.starts_with("--") || dir.is_some() => return usage(),
            _ => dir = Some(a.clone()),
        }
    }
    let Some(dir) = dir else {
        return usage();
    };
    let certs = match redimu_check::read_dir(std::path::Path::new(&dir)) {
        Ok(c) => c,
        Err(e) => {
            eprintln!("redimu-check: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(n) = tamper {
        let (t, r, survivors) = redimu_check::tamper::run(&certs, n, seed);
        println!("{t} tampers, {r} rejected (seed {seed})");
        for s in &survivors {
            println!("accepted: {s}");
        }
        return if survivors.is_empty() {
            ExitCode::SUCCESS
        } else {
            ExitCode::from(1)
        };
    }
    match redimu_check::check_certs(&certs) {
        Ok(verdicts) => {
            if json {
                let list: Vec<serde_json::Value> = verdicts
                    .iter()
                    .map(|v| serde_json::json!({"id": v.id, "verdict": v.verdict, "certified": v.certified}))
                    .collect();
                println!("{}", serde_json::Value::Array(list));
            } else {
                for v in &verdicts {
                    println!("{:<28} {}", v.id, v.verdict);
                }
                println!(
                    "{} certificates checked, {} claims decided from them",
                    certs.len(),
                    verdicts.len()
                );
            }
            ExitCode::SUCCESS
        }
        Err(f) => {
            eprintln!("redimu-check: certificate failed: {f}");
            ExitCode::from(1)
        }
    }
}
