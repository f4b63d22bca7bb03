//! A progress bar on standard error that appears only once a job has run for a second,
//! and never when standard error is not a terminal (pipes, files, tests).

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::time::{Duration, Instant};

/// How long a job runs before its bar is drawn.
pub const DELAY: Duration = Duration::from_secs(1);

/// A bar of `len` steps, hidden for its first [`DELAY`].
pub struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: bool,
    terminal: bool,
}

impl Progress {
    /// A hidden bar of `len` steps labelled `what`.
    pub fn new(len: u64, what: &str) -> Progress {
        let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template(&format!("{{bar:32}} {{pos}}/{{len}} {what} {{elapsed}}"))
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        Progress {
            bar,
            start: Instant::now(),
            shown: false,
            terminal: std::io::stderr().is_terminal(),
        }
    }

    /// The number of steps.
    pub fn set_len(&mut self, len: u64) {
        self.bar.set_length(len);
    }

    /// `done` of the steps are done.
    pub fn set(&mut self, done: u64) {
        if !self.shown && self.terminal && self.start.elapsed() >= DELAY {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
        self.bar.set_position(done);
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.bar.finish_and_clear();
    }
}
