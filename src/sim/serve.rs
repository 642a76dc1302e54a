//! The emulated segment served on a [`Wire`]: the device end of a veth pair or a real
//! interface, so that a master in another process (or namespace) meets the emulated
//! arm through the kernel (`semdyn emulate --iface IF`).

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use crate::bus::io_loop::Wire;
use crate::sim::Emulated;
use crate::sim::esc::Reply;

/// Counters of a serving loop.
#[derive(Debug, Default)]
pub struct ServeStats {
    /// Frames answered.
    pub answered: AtomicU64,
    /// Frames the segment refused as malformed (not answered).
    pub malformed: AtomicU64,
    /// Replies dropped by an injected fault.
    pub dropped: AtomicU64,
}

/// What moves the served segment's virtual time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Clock {
    /// The wall clock: between frames the segment advances by the time that passed,
    /// so a master that falls silent meets the watchdogs and the joints' EtherCAT
    /// timeout as on the real arm.
    Wall,
    /// Only the frames (the emulation's own rule, e.g.
    /// [`ArmConfig::time_per_cycle`](crate::sim::ArmConfig::time_per_cycle)):
    /// deterministic, independent of the machine's speed.
    Frames,
}

/// How a serving loop waits for the next frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Waiting {
    /// Block in the wire's wait (`ppoll` on a socket) for up to this long at a time:
    /// no CPU used while idle, a wake-up's latency on every frame.
    Block(Duration),
    /// Poll the wire without blocking, one core busy; after `spin` of polling with no
    /// frame, block for up to `rest`. A task in the real-time class that never
    /// blocks loses the CPU to the kernel's throttling (by default 50 ms of every
    /// second), so there `rest` must be non-zero; elsewhere it may be zero.
    Spin {
        /// How long to poll before resting (`Duration::MAX`: never rest).
        spin: Duration,
        /// How long to rest (block) after `spin`.
        rest: Duration,
    },
}

/// Answers every EtherCAT frame arriving on `wire` with the segment's reply until
/// `stop` is set; `waiting` says how it waits for a frame. With
/// [`Clock::Wall`] the segment is advanced after each reply and while idle (the
/// reply is not delayed by the simulation). A wire error, or an emulation that
/// cannot go on, ends the loop with it.
pub fn serve<W: Wire, E: Emulated>(
    wire: &mut W,
    segment: &Arc<Mutex<E>>,
    stop: &AtomicBool,
    waiting: Waiting,
    clock: Clock,
    stats: &ServeStats,
) -> std::io::Result<()> {
    let mut buf = vec![0u8; 1600];
    let lock = || {
        segment
            .lock()
            .map_err(|_| std::io::Error::other("the emulated segment's lock is poisoned"))
    };
    let mut last = Instant::now();
    // Replies held back by an injected delay, with when they leave.
    let mut delayed: Vec<(Instant, Vec<u8>)> = Vec::new();
    // A reply held back until the next one has left (replies out of order).
    let mut held_back: Option<Vec<u8>> = None;
    let mut follow_wall = |segment: &mut E| -> std::io::Result<()> {
        if clock == Clock::Wall {
            let now = Instant::now();
            segment
                .advance(now - last)
                .map_err(|e| std::io::Error::other(format!("the emulation stopped: {e}")))?;
            last = now;
        }
        Ok(())
    };
    // When the last frame came, or the last rest ended (for `Waiting::Spin`).
    let mut busy_since = Instant::now();
    while !stop.load(Ordering::Relaxed) {
        let now = Instant::now();
        let (due, held): (Vec<_>, Vec<_>) = delayed.drain(..).partition(|(at, _)| *at <= now);
        delayed = held;
        for (_, frame) in due {
            wire.send(&frame)?;
            let _ = stats.answered.fetch_add(1, Ordering::Relaxed);
        }
        let Some(n) = wire.receive(&mut buf)? else {
            match waiting {
                Waiting::Block(timeout) => wire.idle(timeout),
                Waiting::Spin { spin, rest } => {
                    if now.duration_since(busy_since) >= spin {
                        if !rest.is_zero() {
                            wire.idle(rest);
                        }
                        busy_since = Instant::now();
                    }
                }
            }
            follow_wall(&mut *lock()?)?;
            continue;
        };
        busy_since = Instant::now();
        let frame = &mut buf[..n];
        // The master's own frames carry the 10:10:.. source; replies get the U/L
        // bit, so a reply seen again (a tap, a loop) is not answered twice.
        if frame.len() > 6 && frame[6] & 0x02 != 0 {
            continue;
        }
        let mut emulated = lock()?;
        let reply = emulated.process_frame(frame);
        let earlier = held_back.take();
        match reply {
            Ok(Reply::Returned) => {
                wire.send(frame)?;
                let _ = stats.answered.fetch_add(1, Ordering::Relaxed);
            }
            Ok(Reply::Delayed(by)) => delayed.push((Instant::now() + by, frame.to_vec())),
            Ok(Reply::Dropped) => {
                let _ = stats.dropped.fetch_add(1, Ordering::Relaxed);
            }
            Ok(Reply::Duplicated) => {
                wire.send(frame)?;
                wire.send(frame)?;
                let _ = stats.answered.fetch_add(1, Ordering::Relaxed);
            }
            Ok(Reply::Truncated(len)) => {
                wire.send(&frame[..len.min(frame.len())])?;
                let _ = stats.answered.fetch_add(1, Ordering::Relaxed);
            }
            Ok(Reply::HeldBack) => held_back = Some(frame.to_vec()),
            Err(_) => {
                let _ = stats.malformed.fetch_add(1, Ordering::Relaxed);
            }
        }
        if let Some(h) = earlier {
            wire.send(&h)?;
            let _ = stats.answered.fetch_add(1, Ordering::Relaxed);
        }
        follow_wall(&mut emulated)?;
    }
    Ok(())
}
