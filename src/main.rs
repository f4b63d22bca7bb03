//! `redimu`: the command line. All the work is in the library; this only
//! parses, runs, prints, and maps errors to the exit status of the contract.

use clap::Parser;
use std::io::Write;

mod stdout_probe;

fn main() {
    if stdout_probe::was_closed() {
        // The Rust runtime reopens a closed fd 1 on /dev/null before `main`,
        // so the result would vanish with status 0: refuse it before any work.
        eprintln!(
            "redimu: standard output is closed (fd 1): the result would be lost; \
             redirect it instead (> FILE, or > /dev/null to discard it)"
        );
        std::process::exit(2);
    }
    let cli = match redimu::outputs::cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) if !e.use_stderr() => e.exit(), // --help, --version: on stdout, status 0
        Err(e) => {
            // clap quotes what the user typed ('…'): cut it as every message does.
            eprint!("{}", redimu::error::cut_quoted(&e.render().to_string()));
            std::process::exit(e.exit_code());
        }
    };
    // The work runs on a thread of a stated stack, not the OS's default for the main
    // thread: the nesting of an expression (docs/input.md) is bounded, and its
    // evaluation must not depend on `ulimit -s` (`redimu::STACK_BYTES`).
    let work = std::thread::Builder::new()
        .stack_size(redimu::STACK_BYTES)
        .spawn(move || redimu::outputs::cli::run_status(cli));
    let result = match work.map(|h| h.join()) {
        Ok(Ok(r)) => r,
        // A panic of the work (a defect) ends the process as a panic of main would.
        Ok(Err(panic)) => std::panic::resume_unwind(panic),
        Err(e) => {
            eprintln!("redimu: cannot start the work thread: {e}");
            std::process::exit(1);
        }
    };
    match result {
        Ok((text, status)) => {
            let mut out = std::io::stdout().lock();
            if let Err(e) = out.write_all(text.as_bytes()).and_then(|_| out.flush()) {
                // A closed or full standard output cannot take the result: the
                // user's environment, not a defect of redimu, so status 2.
                eprintln!("redimu: cannot write the result to standard output: {e}");
                std::process::exit(2);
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
