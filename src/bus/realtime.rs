//! A process's footing for low latency on Linux: the real-time scheduling class
//! (`SCHED_FIFO`) and memory locked in RAM (`mlockall`), each where the machine
//! permits it (both need privileges: `CAP_SYS_NICE`, `RLIMIT_MEMLOCK`). What
//! `semdyn emulate --low-latency` asks for before it busy-polls its interface.

use std::io;

/// What [`low_latency`] obtained.
#[derive(Debug)]
pub struct Footing {
    /// `SCHED_FIFO` at the priority asked for, or why not.
    pub fifo: io::Result<()>,
    /// All present and future memory locked, or why not.
    pub locked: io::Result<()>,
}

/// Asks for `SCHED_FIFO` at `priority` (1–99) for the calling thread's process and
/// for all of its memory locked; each may be refused, which the [`Footing`] says.
#[must_use]
#[allow(unsafe_code)] // two libc calls, each with valid arguments
pub fn low_latency(priority: i32) -> Footing {
    let param = libc::sched_param {
        sched_priority: priority.clamp(1, 99),
    };
    // SAFETY: a valid sched_param for the call; pid 0 is the calling process.
    let fifo = match unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) } {
        0 => Ok(()),
        _ => Err(io::Error::last_os_error()),
    };
    // SAFETY: flags only; no pointers.
    let locked = match unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) } {
        0 => Ok(()),
        _ => Err(io::Error::last_os_error()),
    };
    Footing { fifo, locked }
}
