//! SIGINT and SIGTERM stop the node cleanly (services end, a `--record` bag is
//! finished); a second signal acts as the default (ends the process at once).

use std::sync::atomic::{AtomicBool, Ordering};

/// Set by the first SIGINT/SIGTERM or by `--exit-after-secs`.
pub static STOP: AtomicBool = AtomicBool::new(false);

extern "C" fn on_signal(signal: libc::c_int) {
    STOP.store(true, Ordering::Relaxed);
    // SAFETY: `signal` is async-signal-safe (POSIX.1-2008 §2.4.3), as is the store.
    #[allow(unsafe_code)]
    unsafe {
        libc::signal(signal, libc::SIG_DFL);
    }
}

/// Installs the handlers.
pub fn install() {
    let handler = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: the handler only stores to an atomic and resets itself, both
    // async-signal-safe; nothing else in the process handles these signals.
    #[allow(unsafe_code)]
    unsafe {
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}
