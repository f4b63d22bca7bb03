//! Whether standard output was closed when the process started.
//!
//! Before `main`, the Rust runtime opens `/dev/null` on any of the fds 0, 1, 2
//! that is closed (so `redimu verify >&-` would print into `/dev/null` and exit
//! 0). A function in `.init_array` runs earlier, when the dynamic loader
//! initialises the binary, and records whether fd 1 was open then:
//! `fcntl(1, F_GETFD)` fails (with `EBADF`) exactly when it is not.

use std::sync::atomic::{AtomicBool, Ordering};

static CLOSED: AtomicBool = AtomicBool::new(false);

/// True when fd 1 was not open at process start (Linux; elsewhere false).
pub fn was_closed() -> bool {
    CLOSED.load(Ordering::Relaxed)
}

#[cfg(target_os = "linux")]
mod probe {
    extern "C" fn probe() {
        // SAFETY: fcntl with F_GETFD only reads the descriptor flags of fd 1.
        let flags = unsafe { libc::fcntl(1, libc::F_GETFD) };
        super::CLOSED.store(flags == -1, std::sync::atomic::Ordering::Relaxed);
    }

    /// Run by the loader before the Rust runtime starts (as std's own
    /// argument capture is).
    #[used]
    #[link_section = ".init_array"]
    static PROBE: extern "C" fn() = probe;
}
