//! ethercrab's master (`MainDevice`) on semdyn's I/O loop, over the frame storage
//! under it. A storage must outlive its `MainDevice` and splits only once, so each
//! is made once for the process; when its master is dropped it is kept and the
//! next bring-up takes it again, so that bring-up after bring-up (a recovery, a
//! probe, a test suite) uses no more memory than the most masters alive at once.

use std::mem::ManuallyDrop;
use std::ops::Deref;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Duration;

use ethercrab::{MainDevice, MainDeviceConfig, PduLoop, PduRx, PduStorage, PduTx, Timeouts};

use super::error::BusError;
use super::io_loop::{IoLoop, IoStats, Wire};

/// Frame slots of a storage.
const FRAMES: usize = 16;
/// Bytes per frame slot (room for the whole process image and a mailbox).
const FRAME_BYTES: usize = PduStorage::element_size(1100);

/// A storage's three parts, split and ready for a master.
struct Parts {
    tx: PduTx<'static>,
    rx: PduRx<'static>,
    pdu_loop: PduLoop<'static>,
}

/// The storages of masters dropped, for the next ones.
static KEPT: Mutex<Vec<Parts>> = Mutex::new(Vec::new());

/// How many storages this process has made (each lives as long as the process).
#[must_use]
pub fn storages_made() -> usize {
    MADE.load(Ordering::Relaxed)
}

static MADE: AtomicUsize = AtomicUsize::new(0);

/// A kept storage, or a new one.
fn take() -> Result<Parts, BusError> {
    let kept = KEPT.lock().ok().and_then(|mut k| k.pop());
    if let Some(parts) = kept {
        return Ok(parts);
    }
    let storage: &'static PduStorage<FRAMES, FRAME_BYTES> = Box::leak(Box::new(PduStorage::new()));
    let (tx, rx, pdu_loop) = storage
        .try_split()
        .map_err(|()| BusError::FrameStorageTaken)?;
    let _ = MADE.fetch_add(1, Ordering::Relaxed);
    Ok(Parts { tx, rx, pdu_loop })
}

/// ethercrab's master on its own I/O loop over a wire; it dereferences to the
/// `MainDevice`. Dropping it stops the loop, drops the wire and keeps the storage.
pub(super) struct Master<W: Wire + 'static> {
    md: ManuallyDrop<MainDevice<'static>>,
    io: IoLoop<W>,
}

impl<W: Wire + 'static> Master<W> {
    /// The master over `wire` with ethercrab's `timeouts`; its I/O loop polls for
    /// `spin` after the last work, then waits `idle` at a time.
    pub(super) fn start(
        wire: W,
        timeouts: Timeouts,
        idle: Duration,
        spin: Duration,
    ) -> Result<Master<W>, BusError> {
        let Parts { tx, rx, pdu_loop } = take()?;
        // On failure the halves went with the thread that never started: that
        // storage is lost.
        let io = IoLoop::spawn(tx, rx, wire, idle, spin).map_err(BusError::IoThread)?;
        let md = MainDevice::new(pdu_loop, timeouts, MainDeviceConfig::default());
        Ok(Master {
            md: ManuallyDrop::new(md),
            io,
        })
    }

    /// The I/O loop's counters.
    pub(super) fn io_stats(&self) -> &IoStats {
        &self.io.stats
    }
}

impl<W: Wire + 'static> Deref for Master<W> {
    type Target = MainDevice<'static>;

    fn deref(&self) -> &MainDevice<'static> {
        &self.md
    }
}

impl<W: Wire + 'static> Drop for Master<W> {
    #[allow(unsafe_code)] // ethercrab's release: see the SAFETY notes
    fn drop(&mut self) {
        let halves = self.io.stop();
        // SAFETY: `md` is taken once, here, and not touched again: `self` is being
        // dropped and `Deref` cannot run any more.
        let md = unsafe { ManuallyDrop::take(&mut self.md) };
        // SAFETY: ethercrab asks that no group configured with this `MainDevice` be
        // used with one made from the released `PduLoop`. Groups live only inside
        // semdyn's bring-up, probe and `EthercatArm`, next to their `Master`, and are
        // dropped with it (the arm declares its group first); none escapes.
        let pdu_loop = unsafe { md.release() };
        // Lost instead when the loop's thread panicked or the list is poisoned.
        if let (Some((tx, rx)), Ok(mut kept)) = (halves, KEPT.lock()) {
            kept.push(Parts {
                tx: tx.release(),
                rx: rx.release(),
                pdu_loop,
            });
        }
    }
}
