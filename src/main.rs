//! `redimu`: the command line. All the work is in the library; this only
//! parses, runs, prints, and maps errors to the exit status of the contract.

use clap::Parser;
use std::io::Write;

fn main() {
    let cli = redimu::outputs::cli::Cli::parse();
    match redimu::outputs::cli::run_status(cli) {
        Ok((text, status)) => {
            let mut out = std::io::stdout().lock();
            if out
                .write_all(text.as_bytes())
                .and_then(|_| out.flush())
                .is_err()
            {
                std::process::exit(1);
            }
            if status != 0 {
                std::process::exit(status);
            }
        }
        Err(e) => {
            eprintln!("redimu: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
