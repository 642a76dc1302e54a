//! A process's footing for low latency on Linux: memory locked in RAM
//! (`mlockall`), a CPU of its own (`sched_setaffinity`) and, when asked, the
//! real-time scheduling class (`SCHED_FIFO`), each where the machine permits it
//! (locking and the real-time class need privileges: `RLIMIT_MEMLOCK`,
//! `CAP_SYS_NICE`). What `semdyn emulate --low-latency` asks for before it serves
//! its interface.

use std::io;

/// What [`low_latency`] obtained; `None` where nothing was asked.
#[derive(Debug)]
pub struct Footing {
    /// All present and future memory locked, or why not.
    pub locked: io::Result<()>,
    /// The CPU the calling thread now runs on only, or why not.
    pub cpu: Option<io::Result<usize>>,
    /// `SCHED_FIFO` at the priority asked for, or why not.
    pub fifo: Option<io::Result<()>>,
}

/// The highest-numbered CPU the calling thread may run on (its affinity mask, which
/// a container's cpuset narrows), or `None` when the mask cannot be read.
#[must_use]
#[allow(unsafe_code)] // one libc call and the mask's accessors, with valid arguments
pub fn last_allowed_cpu() -> Option<usize> {
    // SAFETY: a zeroed cpu_set_t is the empty set; pid 0 is the calling thread and
    // the size passed is the set's own.
    let set = unsafe {
        let mut set: libc::cpu_set_t = std::mem::zeroed();
        if libc::sched_getaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &mut set) != 0 {
            return None;
        }
        set
    };
    // SAFETY: every index is below CPU_SETSIZE.
    (0..libc::CPU_SETSIZE as usize)
        .rev()
        .find(|&cpu| unsafe { libc::CPU_ISSET(cpu, &set) })
}

/// Locks all of the process's memory, and, given `cpu`, keeps the calling thread on
/// that CPU, and, given `fifo` (a priority, 1–99), moves the process into
/// `SCHED_FIFO`; each may be refused, which the [`Footing`] says.
///
/// ```no_run
/// let footing = semdyn::bus::realtime::low_latency(Some(1), None);
/// if let Some(Err(e)) = &footing.cpu {
///     eprintln!("not pinned: {e}");
/// }
/// ```
#[must_use]
#[allow(unsafe_code)] // three libc calls, each with valid arguments
pub fn low_latency(cpu: Option<usize>, fifo: Option<i32>) -> Footing {
    // SAFETY: flags only; no pointers.
    let locked = match unsafe { libc::mlockall(libc::MCL_CURRENT | libc::MCL_FUTURE) } {
        0 => Ok(()),
        _ => Err(io::Error::last_os_error()),
    };
    let cpu = cpu.map(|cpu| {
        if cpu >= libc::CPU_SETSIZE as usize {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!(
                    "CPU {cpu} is beyond the {} a CPU set holds",
                    libc::CPU_SETSIZE
                ),
            ));
        }
        // SAFETY: a zeroed cpu_set_t is the empty set, and CPU_SET is given an index
        // checked against CPU_SETSIZE above.
        let set = unsafe {
            let mut set: libc::cpu_set_t = std::mem::zeroed();
            libc::CPU_SET(cpu, &mut set);
            set
        };
        // SAFETY: pid 0 is the calling thread; the size passed is the set's own.
        match unsafe { libc::sched_setaffinity(0, std::mem::size_of::<libc::cpu_set_t>(), &set) } {
            0 => Ok(cpu),
            _ => Err(io::Error::last_os_error()),
        }
    });
    let fifo = fifo.map(|priority| {
        let param = libc::sched_param {
            sched_priority: priority.clamp(1, 99),
        };
        // SAFETY: a valid sched_param for the call; pid 0 is the calling process.
        match unsafe { libc::sched_setscheduler(0, libc::SCHED_FIFO, &param) } {
            0 => Ok(()),
            _ => Err(io::Error::last_os_error()),
        }
    });
    Footing { locked, cpu, fifo }
}
