//! The command line of the contract (`../docs/guide.md` shows every command).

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
        /// 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2
        system: String,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
    },
    /// The reliability polynomial, how it was derived, and the MTTF.
    Reliability {
        /// 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2
        system: String,
        /// One JSON document on standard output.
        #[arg(long)]
        json: bool,
    },
    /// The parity space, the paper's relations and failure detection/isolation.
    Parity {
        /// 3S 4S-1 4S-2 4S-3 5S 6S O4 O5 O6-1 O6-2
        system: String,
        /// At one angle in degrees (checked in f64).
        #[arg(long, value_name = "DEG", conflicts_with = "u")]
        alpha: Option<f64>,
        /// At one angle given exactly by u = sin²α.
        #[arg(long, value_name = "EXPR")]
        u: Option<String>,
        /// Also run the Monte Carlo study of detection and isolation.
        #[arg(long)]
        simulate: bool,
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
        /// Seed of the failure-set sampler.
        #[arg(long, value_name = "SEED", default_value_t = 0x5eed_2960)]
        seed: u64,
    },
    /// Arrays that minimise an objective: exactly over a one-parameter family, or by a
    /// seeded multi-start search over the sphere.
    Optimize(super::optimize::Args),
    /// Write the derivation documents (and the errata).
    Derive {
        /// Where the derivation documents go [default: proofs].
        #[arg(long, value_name = "DIR")]
        out: Option<PathBuf>,
        /// Where the errata go [default: docs/errata.md; required with --out].
        #[arg(long, value_name = "FILE")]
        errata: Option<PathBuf>,
    },
    /// Write the figures.
    Plot {
        /// Where (default `docs/figures/`).
        #[arg(long, value_name = "DIR", default_value = "docs/figures")]
        out: PathBuf,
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
        Command::Accuracy { system: s, json } => {
            let r = crate::analyses::accuracy_report::accuracy(&system(&s)?)?;
            if json {
                print_json(&super::accuracy::json(&r))
            } else {
                Ok(super::accuracy::human(&r))
            }
        }
        Command::Reliability { system: s, json } => {
            system(&s)?;
            let r = crate::analyses::reliability::report(&s)?;
            if json {
                print_json(&super::reliability::json(&r))
            } else {
                Ok(super::reliability::human(&r))
            }
        }
        Command::Parity {
            system: s,
            alpha,
            u,
            simulate,
            json,
        } => parity(&s, alpha, u, simulate, json),
        Command::Analyze {
            file,
            json,
            max_failures,
            limit,
            seed,
        } => {
            let max = crate::numeric::sweep::MAX_LIMIT;
            if !(1..=max).contains(&limit) {
                return Err(Error::Usage(format!(
                    "--limit {limit}: must be between 1 and {max}"
                )));
            }
            let arr = crate::array::file::read(&file)?;
            let opts = crate::analyses::analyze::Options {
                max_failures,
                sweep: crate::numeric::sweep::SweepOptions { limit, seed },
            };
            let r = crate::analyses::analyze::analyze(&arr, &opts)?;
            if json {
                print_json(&super::analyze::json(&r))
            } else {
                Ok(super::analyze::human(&r))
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
        Command::Derive { out, errata } => {
            let (out, errata) = match (out, errata) {
                (Some(o), None) => {
                    return Err(Error::Usage(format!(
                        "derive --out {} needs --errata FILE: the errata are written only where \
                         you say",
                        o.display()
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
        Command::Plot { out } => {
            let paths = super::figures::write_all(&out)?;
            Ok(paths
                .iter()
                .map(|p| format!("wrote {}\n", p.display()))
                .collect())
        }
    }
}

fn parity(
    s: &str,
    alpha: Option<f64>,
    u: Option<String>,
    simulate: bool,
    json: bool,
) -> Result<String> {
    use crate::analyses::parity::{is_internal, At};
    use crate::analyses::parity_float::{simulate_at, SimOptions};
    let arr = system(s)?;
    if let Some(d) = alpha {
        if !(d.is_finite() && d > 0.0 && d < 90.0) {
            return Err(Error::Usage(format!(
                "--alpha {d}: the angle must be in (0, 90) degrees"
            )));
        }
    }
    let given_u = u.is_some();
    let at = match (alpha, u) {
        (Some(d), _) => At::Degrees(d),
        (None, Some(e)) => At::U(e),
        _ => At::Generic,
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
    if simulate && r.dimension == 0 {
        return Err(Error::Usage(format!(
            "parity {s} --simulate: {s} has no parity space (n = rank H), so there is no \
             detection or isolation to simulate"
        )));
    }
    let sim = if simulate {
        let deg = alpha.or(r.alpha_deg).unwrap_or_else(|| optimum_deg(s));
        Some(simulate_at(
            &arr,
            &r.relations,
            deg,
            &SimOptions::default(),
        )?)
    } else {
        None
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
