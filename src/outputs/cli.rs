//! The command line of the contract (`../docs/guide.md` shows every command).

use super::options::{AngleArgs, SimArgs, TimeArgs};
use crate::error::{Error, Result};
use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// Exact verification of the redundant inertial-sensor arrays of NAL TM-296.
#[derive(Parser, Debug)]
#[command(name = "redimu", version, about)]
pub struct Cli {
    /// What to do; without a command, `verify`.
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The commands.
#[derive(Subcommand, Debug)]
pub enum Command {
    /// Decide every claim of the paper (or those whose id starts with PREFIX).
    Verify {
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
        /// Only the claims whose id starts with this.
        #[arg(long, value_name = "PREFIX")]
        only: Option<String>,
    },
    /// E_R(n,m)² exactly for every m, its minimisers and singular angles.
    Accuracy {
        /// 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2 (any case)
        system: String,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        angle: AngleArgs,
    },
    /// The reliability polynomial, how it was derived, and the MTTF.
    Reliability {
        /// 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2 (any case)
        system: String,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        angle: AngleArgs,
        #[command(flatten)]
        times: TimeArgs,
    },
    /// The parity space, the paper's relations and failure detection/isolation.
    Parity {
        /// 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2 (any case)
        system: String,
        #[command(flatten)]
        angle: AngleArgs,
        /// Also run the Monte Carlo study of detection and isolation (at --alpha, else at
        /// the paper's optimum α).
        #[arg(long)]
        simulate: bool,
        /// Simulation: seed of the generator (decimal, as the output prints it).
        #[arg(long, value_name = "SEED", default_value_t = crate::analyses::parity_float::DEFAULT_SEED, requires = "simulate")]
        seed: u64,
        #[command(flatten)]
        sim: SimArgs,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
    },
    /// All of the above for an array described in a TOML file.
    Analyze {
        /// The array file.
        file: PathBuf,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
        /// Only m = 0 … K failures.
        #[arg(long, value_name = "K")]
        max_failures: Option<usize>,
        /// Past this many failure sets for one m, sample this many instead.
        #[arg(long, value_name = "N", default_value_t = crate::numeric::sweep::EXHAUSTIVE_LIMIT)]
        limit: u64,
        /// Seed of the failure-set sampler and of --simulate (decimal, as the output prints it).
        #[arg(long, value_name = "SEED", default_value_t = crate::numeric::sweep::DEFAULT_SEED)]
        seed: u64,
        #[command(flatten)]
        angle: AngleArgs,
        #[command(flatten)]
        times: TimeArgs,
        /// Also write the tables as CSV files (array.csv, m_matrix.csv, by_failures.csv,
        /// p_at.csv with --t) into DIR.
        #[arg(long, value_name = "DIR")]
        csv: Option<PathBuf>,
        /// Also run the Monte Carlo study of detection and isolation at the α evaluated.
        #[arg(long)]
        simulate: bool,
        #[command(flatten)]
        sim: SimArgs,
    },
    /// Arrays that minimise an objective: exactly over a one-parameter family, or by a
    /// seeded multi-start search over the sphere.
    Optimize(super::optimize::Args),
    /// Decide every claim of a claims file (`docs/claims.md`); exit status 3 when some
    /// claim does not hold.
    Check {
        /// The claims file.
        file: PathBuf,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
        /// Also write the derivation document DIR/STEM.md (STEM: the claims file's name without `.toml`).
        #[arg(long, value_name = "DIR")]
        derive: Option<PathBuf>,
    },
    /// Write the derivation documents (and the errata).
    Derive {
        /// Where the derivation documents go [default: proofs].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Where the errata go [default: docs/errata.md; required with --out].
        #[arg(long, value_name = "FILE")]
        errata: Option<PathBuf>,
    },
    /// Write the figures: the paper's, or with FILE those of your array.
    Plot {
        /// An array file (`docs/input.md`): its E_R against α, P against t/t0 and,
        /// with --simulate, its detection/isolation curves.
        file: Option<PathBuf>,
        /// Where (default `docs/figures/`; with FILE, the current directory).
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// With FILE: a system drawn beside the array in the reliability figure
        /// (repeatable; the orthogonal triad 3S is always drawn).
        #[arg(long, value_name = "SYSTEM")]
        baseline: Vec<String>,
        /// With FILE: also the seeded detection/isolation study.
        #[arg(long)]
        simulate: bool,
    },
}

pub fn print_json(v: &serde_json::Value) -> Result<String> {
    serde_json::to_string_pretty(v)
        .map(|s| s + "\n")
        .map_err(|e| Error::Inconsistency(e.to_string()))
}

fn system(name: &str) -> Result<crate::array::SensorArray> {
    crate::array::system(name).map_err(|e| Error::Usage(e.to_string()))
}

/// Runs a parsed command: what it prints on standard output and its exit status
/// (0, or 3 from `check` when some claim does not hold).
pub fn run_status(cli: Cli) -> Result<(String, i32)> {
    if let Some(Command::Check { file, json, derive }) = &cli.command {
        // The document's target, checked before the claims are decided: a regular file
        // or absent, in a folder that takes files, and not the claims file itself
        // (`check c.md --derive .` replaced its own input).
        if let Some(dir) = derive {
            let name = super::check::document_file_name(file);
            let path = dir.join(&name);
            super::files::check_set(dir, &[name])?;
            super::files::check_not_input(&[path.as_path()], &[file.as_path()])?;
        }
        let c = crate::claims::user::check_path(file)?;
        let mut text = if *json {
            print_json(&super::check::json(&c))?
        } else {
            super::check::human(&c)
        };
        if let Some(dir) = derive {
            let path = dir.join(super::check::document_file_name(file));
            super::files::write_file(&path, &super::check::document(&c)?)?;
            if !*json {
                text.push_str(&format!("wrote {}\n", path.display()));
            }
        }
        let status = if c.all_hold() {
            0
        } else {
            crate::claims::user::EXIT_NOT_ALL_HOLD
        };
        return Ok((text, status));
    }
    Ok((run(cli)?, 0))
}

/// The paper's spelling of a system name given in any case (`4s-1` → `4S-1`); an
/// unknown name is left as given, for `system` to refuse.
pub fn system_name(name: &str) -> String {
    crate::array::systems::SYSTEM_NAMES
        .iter()
        .find(|s| s.eq_ignore_ascii_case(name))
        .map_or_else(|| name.to_string(), |s| s.to_string())
}

/// Resolves `--alpha`/`--u` for a system, refusing a fixed array.
fn angle_for(
    arr: &crate::array::SensorArray,
    angle: &AngleArgs,
) -> Result<Option<crate::analyses::at_angle::At>> {
    let Some(arg) = angle.arg() else {
        return Ok(None);
    };
    if !arr.is_parametric() {
        return Err(Error::Usage(format!(
            "--alpha/--u: {} is a fixed array (no angle α)",
            arr.name
        )));
    }
    let mut tower = crate::algebra::Tower::new();
    Ok(Some(crate::analyses::at_angle::resolve(&arg, &mut tower)?))
}

/// Runs a parsed command and returns what it prints on standard output.
pub fn run(cli: Cli) -> Result<String> {
    let cmd = cli.command.unwrap_or(Command::Verify {
        json: false,
        only: None,
    });
    match cmd {
        Command::Verify { json, only } => {
            let results = crate::claims::registry::verify(only.as_deref())?;
            if json {
                print_json(&serde_json::Value::Array(
                    results.iter().map(|r| r.to_json()).collect(),
                ))
            } else {
                Ok(super::verify::human(&results))
            }
        }
        Command::Accuracy {
            system: s,
            json,
            angle,
        } => {
            let arr = system(&system_name(&s))?;
            let at = angle_for(&arr, &angle)?;
            let r = crate::analyses::accuracy_report::accuracy(&arr)?;
            if json {
                let mut v = super::accuracy::json(&r);
                if let Some(at) = &at {
                    super::accuracy::add_at_angle_json(&r, at, &mut v);
                }
                print_json(&v)
            } else {
                let mut text = super::accuracy::human(&r);
                if let Some(at) = &at {
                    text.push_str(&super::accuracy::at_angle_human(&r, at));
                }
                Ok(text)
            }
        }
        Command::Reliability {
            system: s,
            json,
            angle,
            times,
        } => {
            let s = system_name(&s);
            let arr = system(&s)?;
            let at = angle_for(&arr, &angle)?;
            let times = times.checked()?;
            let r = crate::analyses::reliability::report(&s)?;
            let extra = super::reliability::Extra::new(&r, at.as_ref(), &times)?;
            if json {
                let mut v = super::reliability::json(&r);
                extra.add_json(&mut v);
                print_json(&v)
            } else {
                Ok(super::reliability::human(&r) + &extra.human())
            }
        }
        Command::Parity {
            system: s,
            angle,
            simulate,
            seed,
            sim,
            json,
        } => {
            let opts = if simulate {
                Some(sim.options(seed)?)
            } else {
                None
            };
            parity(&system_name(&s), angle.parity_at()?, opts, json)
        }
        Command::Analyze {
            file,
            json,
            max_failures,
            limit,
            seed,
            angle,
            times,
            csv,
            simulate,
            sim,
        } => {
            let max = crate::numeric::sweep::MAX_LIMIT;
            if !(1..=max).contains(&limit) {
                return Err(Error::Usage(format!(
                    "--limit {limit}: must be between 1 and {max}"
                )));
            }
            if let Some(dir) = &csv {
                super::files::check_not_dash("--csv", dir)?;
                let names = super::analyze::CSV_NAMES;
                let targets: Vec<PathBuf> = names.iter().map(|n| dir.join(n)).collect();
                let refs: Vec<&std::path::Path> = targets.iter().map(PathBuf::as_path).collect();
                super::files::check_not_input(&refs, &[file.as_path()])?;
                // Each table absent or regular, the folder absent or a folder that takes
                // files, before the analysis (`--csv FILE` failed after it).
                super::files::check_set(dir, &names.map(String::from))?;
            }
            let times = times.checked()?;
            let simulate = if simulate {
                Some(sim.options(seed)?)
            } else {
                None
            };
            let mut tower = crate::algebra::Tower::new();
            let at = match angle.arg() {
                Some(a) => Some(crate::analyses::at_angle::resolve(&a, &mut tower)?),
                None => None,
            };
            let arr = crate::array::file::read(&file)?;
            let opts = crate::analyses::analyze::Options {
                max_failures,
                sweep: crate::numeric::sweep::SweepOptions { limit, seed },
                at,
                times,
                simulate,
            };
            let mut bar = super::progress::Progress::new(0, "failure counts m");
            let r = crate::analyses::analyze::analyze_with(&arr, &opts, &mut |done, total| {
                bar.set_len(total as u64);
                bar.set(done as u64)
            })
            .map_err(|e| in_file(&file, e))?;
            drop(bar);
            let written = match &csv {
                Some(dir) => super::csv::write_tables(dir, &super::analyze::csv_tables(&r))?,
                None => Vec::new(),
            };
            if json {
                print_json(&super::analyze::json(&r))
            } else {
                let mut text = super::analyze::human(&r);
                for p in written {
                    text.push_str(&format!("wrote {}\n", p.display()));
                }
                Ok(text)
            }
        }
        Command::Optimize(args) => {
            if let Some(path) = &args.table {
                super::files::check_file_in_folder(path)?;
                let doc = super::optimal_arrays::document()?;
                super::files::write_file(path, &doc)?;
                return Ok(format!("wrote {}\n", path.display()));
            }
            super::optimize::run(&args)
        }
        Command::Check { .. } => run_status(Cli { command: Some(cmd) }).map(|(t, _)| t),
        Command::Derive { out, errata } => {
            let (out, errata) = match (out, errata) {
                (Some(o), None) => {
                    return Err(Error::Usage(format!(
                        "derive --out {} needs --errata FILE: the errata are written only where \
                         you say",
                        crate::error::show_path(&o)
                    )))
                }
                (o, e) => (
                    o.unwrap_or_else(|| PathBuf::from("proofs")),
                    e.unwrap_or_else(|| PathBuf::from("docs/errata.md")),
                ),
            };
            let written = super::derive::write(&out, &errata)?;
            Ok(written
                .iter()
                .map(|p| format!("{}\n", p.display()))
                .collect())
        }
        Command::Plot {
            file,
            out,
            baseline,
            simulate,
        } => {
            let paths = match file {
                None => {
                    if !baseline.is_empty() || simulate {
                        return Err(Error::Usage(
                            "--baseline and --simulate draw the figures of a FILE".into(),
                        ));
                    }
                    super::figures::write_all(&out.unwrap_or_else(|| "docs/figures".into()))?
                }
                Some(f) => {
                    for b in &baseline {
                        system(b)?;
                    }
                    let arr = crate::array::file::read(&f)?;
                    let figs = super::file_figures::figures(&f, &arr, &baseline, simulate)
                        .map_err(|e| in_file(&f, e))?;
                    for why in &figs.skipped {
                        eprintln!("redimu: not drawn: {why}");
                    }
                    super::figures::write_figures(
                        &out.unwrap_or_else(|| ".".into()),
                        &figs.figures,
                    )?
                }
            };
            Ok(paths
                .iter()
                .map(|p| format!("wrote {}\n", p.display()))
                .collect())
        }
    }
}

fn parity(
    s: &str,
    at: crate::analyses::parity::At,
    simulate: Option<crate::analyses::parity_float::SimOptions>,
    json: bool,
) -> Result<String> {
    use crate::analyses::parity::{is_internal, At};
    use crate::analyses::parity_float::simulate_at;
    let arr = system(s)?;
    let given_u = matches!(at, At::U(_));
    let alpha = match at {
        At::Degrees(d) => Some(d),
        _ => None,
    };
    let r = crate::analyses::parity::report(s, at).map_err(|e| {
        if is_internal(&e) {
            Error::Inconsistency(e.to_string())
        } else if given_u {
            Error::Input(format!("--u: {e}"))
        } else {
            Error::Algebra(e)
        }
    })?;
    if simulate.is_some() && r.dimension == 0 {
        return Err(Error::Usage(format!(
            "parity {s} --simulate: {s} has no parity space (n = rank H), so there is no \
             detection or isolation to simulate"
        )));
    }
    let sim = match &simulate {
        Some(opts) => {
            crate::analyses::parity_float::simulation_work(arr.n(), r.relations.len(), opts)
                .map_err(|e| Error::Usage(format!("parity {s}: {e}")))?;
            let deg = alpha.or(r.alpha_deg).unwrap_or_else(|| optimum_deg(s));
            Some(simulate_at(&arr, &r.relations, deg, opts)?)
        }
        None => None,
    };
    if json {
        let mut v = super::parity::json(&r);
        if let (Some(sim), Some(obj)) = (&sim, v.as_object_mut()) {
            obj.insert("simulation".into(), super::parity::simulation_json(sim));
        }
        print_json(&v)
    } else {
        let mut text = super::parity::human(&r);
        if let Some(sim) = &sim {
            text.push('\n');
            text.push_str(&super::parity::simulation_human(sim));
        }
        Ok(text)
    }
}

/// The Table 3 optimum of a skewed system in degrees (54.7356° otherwise).
pub fn optimum_deg(s: &str) -> f64 {
    crate::paper::formulas::TABLE3
        .iter()
        .find(|t| t.system == s)
        .and_then(|t| crate::algebra::parse_real_alg(t.u).ok())
        .map(|u| crate::analyses::minimize::alpha_deg(&u))
        .unwrap_or(54.735_610_317_245_35)
}

/// An input error of the analysis of an array file (over the work budget,
/// say) names the file, as the reader's errors do.
fn in_file(path: &std::path::Path, e: Error) -> Error {
    let p = crate::error::show_path(path);
    match e {
        Error::Input(m) if !m.starts_with(&p) => Error::Input(format!("{p}: {m}")),
        e => e,
    }
}
