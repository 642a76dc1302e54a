//! semdyn's EtherCAT I/O loop: ethercrab's frames out through a [`Wire`], the replies
//! back into ethercrab, on a thread of its own.
//!
//! Why our own loop: ethercrab's stock `tx_rx_task` ends, taking the `PduTx`/`PduRx`
//! with it, on the first reply `PduRx::receive_frame` rejects (a late or duplicate
//! reply, docs/ethercat.md §"The custom transport"), and the `MainDevice` cannot be rebuilt. This loop
//! counts such replies in [`IoStats`], keeps the last error's text, and carries on:
//! the PDU whose reply came late times out in ethercrab and the next cycle works.
//!
//! The order per frame is the one ethercrab requires: the frame is handed to the
//! wire inside `send_blocking`, and replies are fed to `receive_frame` only after it
//! returned (the slot becomes `Sent` then).

use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::task::{Wake, Waker};
use std::thread::{self, JoinHandle, Thread};
use std::time::Duration;

use ethercrab::{PduRx, PduTx, ReceiveAction};

/// What carries EtherCAT frames to the devices and back: a raw socket on an
/// interface, or the emulated segment in process.
pub trait Wire: Send {
    /// Sends one complete Ethernet frame.
    fn send(&mut self, frame: &[u8]) -> std::io::Result<()>;
    /// The next frame that came back, copied into `buf` (its length), or `None` when
    /// nothing is waiting. Must not block for long: the loop polls it.
    fn receive(&mut self, buf: &mut [u8]) -> std::io::Result<Option<usize>>;
    /// Waits up to `timeout` for traffic when the loop is idle (default: sleeps; a
    /// socket waits for readability).
    fn idle(&mut self, timeout: Duration) {
        thread::park_timeout(timeout);
    }
}

/// Counters of the I/O loop, readable while it runs.
#[derive(Debug, Default)]
pub struct IoStats {
    /// Frames sent.
    pub sent: AtomicU64,
    /// Replies ethercrab matched to a waiting frame.
    pub received: AtomicU64,
    /// Frames ethercrab ignored (not EtherCAT, or the master's own).
    pub ignored: AtomicU64,
    /// Replies ethercrab rejected (late, duplicate, corrupt): counted, not fatal.
    pub rejected: AtomicU64,
    /// Frames the wire failed to send.
    pub send_errors: AtomicU64,
    /// Receive errors of the wire.
    pub receive_errors: AtomicU64,
    last_error: Mutex<Option<String>>,
}

impl IoStats {
    /// The last error seen (a rejected reply or a wire error), as text.
    pub fn last_error(&self) -> Option<String> {
        self.last_error.lock().map(|e| e.clone()).unwrap_or(None)
    }

    fn note(&self, counter: &AtomicU64, error: String) {
        let _ = counter.fetch_add(1, Ordering::Relaxed);
        if let Ok(mut last) = self.last_error.lock() {
            *last = Some(error);
        }
    }
}

/// Wakes the I/O thread when ethercrab has a frame to send.
struct Unpark(Thread);

impl Wake for Unpark {
    fn wake(self: Arc<Self>) {
        self.0.unpark();
    }
    fn wake_by_ref(self: &Arc<Self>) {
        self.0.unpark();
    }
}

/// The running loop: its counters, and the thread that gives back the halves of the
/// frame storage when it is stopped ([`IoLoop::stop`], or ethercrab's
/// `MainDevice::release_all`). Dropped, it stops the thread and waits for it.
pub struct IoLoop<W: Wire> {
    /// The counters.
    pub stats: Arc<IoStats>,
    stop: Arc<AtomicBool>,
    thread: Option<JoinHandle<(PduTx<'static>, PduRx<'static>, W)>>,
}

impl<W: Wire> std::fmt::Debug for IoLoop<W> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("IoLoop")
            .field("stats", &self.stats)
            .finish()
    }
}

impl<W: Wire + 'static> IoLoop<W> {
    /// Starts the loop on its own thread. With nothing to send or receive it keeps
    /// polling for `spin` after the last work (a parked thread takes tens of
    /// microseconds to wake), then waits `idle` at a time (it is woken early when
    /// ethercrab queues a frame).
    pub fn spawn(
        tx: PduTx<'static>,
        rx: PduRx<'static>,
        wire: W,
        idle: Duration,
        spin: Duration,
    ) -> std::io::Result<IoLoop<W>> {
        let stats = Arc::new(IoStats::default());
        let stop = Arc::new(AtomicBool::new(false));
        let (s, halt) = (Arc::clone(&stats), Arc::clone(&stop));
        let thread = thread::Builder::new()
            .name("semdyn-ethercat-io".into())
            .spawn(move || run(tx, rx, wire, &s, &halt, idle, spin))?;
        Ok(IoLoop {
            stats,
            stop,
            thread: Some(thread),
        })
    }
}

impl<W: Wire> IoLoop<W> {
    /// Stops the loop and returns its halves of the frame storage; the wire is
    /// dropped. `None` when it was stopped before or its thread panicked.
    pub fn stop(&mut self) -> Option<(PduTx<'static>, PduRx<'static>)> {
        let t = self.thread.take()?;
        self.stop.store(true, Ordering::Release);
        t.thread().unpark();
        t.join().ok().map(|(tx, rx, _)| (tx, rx))
    }
}

impl<W: Wire> Drop for IoLoop<W> {
    fn drop(&mut self) {
        let _ = self.stop();
    }
}

fn run<W: Wire>(
    mut tx: PduTx<'static>,
    mut rx: PduRx<'static>,
    mut wire: W,
    stats: &IoStats,
    stop: &AtomicBool,
    idle: Duration,
    spin: Duration,
) -> (PduTx<'static>, PduRx<'static>, W) {
    let mut last_work = std::time::Instant::now();
    let waker = Waker::from(Arc::new(Unpark(thread::current())));
    let mut buf = vec![0u8; 1600];
    loop {
        // Register before draining, so a frame queued meanwhile wakes us.
        tx.replace_waker(&waker);
        let mut worked = false;
        while let Some(frame) = tx.next_sendable_frame() {
            worked = true;
            let sent = frame.send_blocking(|bytes| {
                wire.send(bytes)
                    .map(|()| bytes.len())
                    .map_err(|_| ethercrab::error::Error::SendFrame)
            });
            match sent {
                Ok(_) => {
                    let _ = stats.sent.fetch_add(1, Ordering::Relaxed);
                }
                Err(e) => stats.note(&stats.send_errors, format!("send: {e}")),
            }
        }
        loop {
            match wire.receive(&mut buf) {
                Ok(Some(n)) => {
                    worked = true;
                    match rx.receive_frame(&buf[..n]) {
                        Ok(ReceiveAction::Processed) => {
                            let _ = stats.received.fetch_add(1, Ordering::Relaxed);
                        }
                        Ok(ReceiveAction::Ignored) => {
                            let _ = stats.ignored.fetch_add(1, Ordering::Relaxed);
                        }
                        Err(e) => stats.note(&stats.rejected, format!("reply rejected: {e}")),
                    }
                }
                Ok(None) => break,
                Err(e) => {
                    stats.note(&stats.receive_errors, format!("receive: {e}"));
                    break;
                }
            }
        }
        if tx.should_exit() || stop.load(Ordering::Acquire) {
            break;
        }
        if worked {
            last_work = std::time::Instant::now();
        } else if last_work.elapsed() < spin {
            std::thread::yield_now();
        } else {
            wire.idle(idle);
        }
    }
    (tx.release(), rx.release(), wire)
}
