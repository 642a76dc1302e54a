//! Segment-level fault injection: what a wire or a device can do wrong, independent of
//! the firmware (joint-level faults belong to the joint model).

use super::al::AlStatusCode;
use crate::bus::AlState;

/// A fault to inject with [`Segment::inject`](super::Segment::inject).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum Fault {
    /// The next `frames` frames are processed by the devices but their replies are
    /// lost (a late or missing reply, docs/ethercat.md §"The custom transport").
    DropReplies {
        /// How many replies to drop.
        frames: u32,
    },
    /// The next `frames` replies leave `by` later (wall time; the transport holds
    /// them): a master whose PDU timeout is shorter sees a late reply arrive after
    /// it gave up, the case that kills ethercrab's stock task (docs/ethercat.md §"Risks", 1).
    DelayReplies {
        /// How many replies to delay.
        frames: u32,
        /// By how much.
        by: std::time::Duration,
    },
    /// Adds `delta` (wrapping) to the WKC of every datagram of the next `frames`
    /// frames.
    WkcOffset {
        /// How many frames.
        frames: u32,
        /// The offset.
        delta: i16,
    },
    /// Puts a device into `state` with the error indication and `code`, now (as a
    /// device that falls back to SAFE-OP on its own would).
    ForceState {
        /// Chain position.
        device: usize,
        /// The state.
        state: AlState,
        /// The AL status code.
        code: AlStatusCode,
    },
    /// Freezes (or releases) a device's inputs: the firmware still runs, but the
    /// master keeps reading the inputs as they were.
    FreezeInputs {
        /// Chain position.
        device: usize,
        /// Frozen or released.
        frozen: bool,
    },
    /// The link is down for this long of virtual time from now: frames reach no
    /// device and nothing comes back (a cable pulled and plugged in again). The
    /// devices see a silent bus, so their watchdogs run out as on the real arm.
    LinkDown {
        /// How long.
        duration: std::time::Duration,
    },
    /// The next `frames` replies arrive twice (a duplicating switch or tap).
    DuplicateReplies {
        /// How many replies.
        frames: u32,
    },
    /// The next `frames` replies are cut to their first `len` bytes.
    TruncateReplies {
        /// How many replies.
        frames: u32,
        /// The bytes that arrive.
        len: usize,
    },
    /// The next `frames` replies have one byte of a device's inputs changed (XOR
    /// `xor`) after the devices wrote them, wherever the master mapped those inputs
    /// in its logical image (a bit error the frame check did not catch).
    CorruptInputs {
        /// How many replies.
        frames: u32,
        /// Chain position of the device.
        device: usize,
        /// The byte within the device's inputs.
        offset: u32,
        /// The bits flipped.
        xor: u8,
    },
    /// The next reply is held back and arrives after the one that follows it
    /// (replies out of order).
    SwapReplies,
}

/// The pending frame-level faults.
#[derive(Debug, Clone, Default)]
pub(crate) struct Faults {
    drop_replies: u32,
    wkc: Option<(u32, i16)>,
    delay: Option<(u32, std::time::Duration)>,
    /// The virtual time until which the link is down.
    pub(crate) link_down_until: Option<std::time::Duration>,
    duplicate: u32,
    truncate: Option<(u32, usize)>,
    corrupt: Option<(u32, usize, u32, u8)>,
    swap: bool,
}

/// Counts one use of a fault lasting `left` more frames down.
fn count_down<T: Copy>(slot: &mut Option<(u32, T)>) -> Option<T> {
    let (left, v) = (*slot)?;
    *slot = (left > 1).then_some((left - 1, v));
    Some(v)
}

fn take_count(n: &mut u32) -> bool {
    if *n == 0 {
        return false;
    }
    *n -= 1;
    true
}

impl Faults {
    pub(crate) fn add(&mut self, fault: Fault) {
        match fault {
            Fault::DropReplies { frames } => {
                self.drop_replies = self.drop_replies.saturating_add(frames)
            }
            Fault::WkcOffset { frames, delta } if frames > 0 => self.wkc = Some((frames, delta)),
            Fault::DelayReplies { frames, by } if frames > 0 => self.delay = Some((frames, by)),
            Fault::DuplicateReplies { frames } => {
                self.duplicate = self.duplicate.saturating_add(frames)
            }
            Fault::TruncateReplies { frames, len } if frames > 0 => {
                self.truncate = Some((frames, len))
            }
            Fault::CorruptInputs {
                frames,
                device,
                offset,
                xor,
            } if frames > 0 => self.corrupt = Some((frames, device, offset, xor)),
            Fault::SwapReplies => self.swap = true,
            _ => {}
        }
    }

    /// The WKC offset for this frame, counting it down.
    pub(crate) fn take_wkc_offset(&mut self) -> Option<i16> {
        count_down(&mut self.wkc)
    }

    /// How long to delay this frame's reply, counting it down.
    pub(crate) fn take_delay(&mut self) -> Option<std::time::Duration> {
        count_down(&mut self.delay)
    }

    /// Whether to drop this frame's reply, counting it down.
    pub(crate) fn take_drop(&mut self) -> bool {
        take_count(&mut self.drop_replies)
    }

    /// Whether a frame at virtual time `now` is lost before any device.
    pub(crate) fn link_down(&mut self, now: std::time::Duration) -> bool {
        match self.link_down_until {
            Some(until) if now < until => true,
            Some(_) => {
                self.link_down_until = None;
                false
            }
            None => false,
        }
    }

    /// Whether this frame's reply arrives twice, counting it down.
    pub(crate) fn take_duplicate(&mut self) -> bool {
        take_count(&mut self.duplicate)
    }

    /// The length this frame's reply is cut to, counting it down.
    pub(crate) fn take_truncate(&mut self) -> Option<usize> {
        count_down(&mut self.truncate)
    }

    /// Which device's input byte this frame's reply has corrupted, and how,
    /// counting it down.
    pub(crate) fn take_corrupt(&mut self) -> Option<(usize, u32, u8)> {
        let (left, device, offset, xor) = self.corrupt?;
        self.corrupt = (left > 1).then_some((left - 1, device, offset, xor));
        Some((device, offset, xor))
    }

    /// Whether this frame's reply is held back behind the next, once.
    pub(crate) fn take_swap(&mut self) -> bool {
        std::mem::take(&mut self.swap)
    }
}
