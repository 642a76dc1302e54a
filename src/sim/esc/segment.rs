//! A chain of ESCs on one wire: frames in, the same frames out, processed in place in
//! chain order (device 0 first), on an explicit virtual clock, with segment-level
//! fault injection.

use std::time::Duration;

use super::al::AlStatusCode;
use super::esc::{Access, Esc, EscError};
use super::fault::{Fault, Faults};
use super::firmware::{Firmware, NoFirmware};
use super::frame::{self, EthercatCommand, FrameError};
use super::sii::{SiiError, youbot};
use crate::bus::AlState;

/// What became of a processed frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[must_use]
pub enum Reply {
    /// The buffer now holds the returning frame: hand it to the master.
    Returned,
    /// The devices processed the frame but the reply is lost (an injected fault): the
    /// master sees nothing.
    Dropped,
    /// The buffer holds the returning frame, to be handed to the master this much
    /// later (an injected fault; the transport keeps it meanwhile).
    Delayed(std::time::Duration),
    /// The buffer holds the returning frame, to be handed to the master twice (an
    /// injected fault).
    Duplicated,
    /// Only the buffer's first this many bytes reach the master (an injected
    /// fault).
    Truncated(usize),
    /// The buffer holds the returning frame, to be handed to the master after the
    /// next reply (an injected fault: replies out of order).
    HeldBack,
}

/// A segment of emulated ESCs. See the [module docs](self).
///
/// ```
/// use semdyn::sim::esc::{Segment, Reply, frame::{EthercatFrame, FrameBuilder, Pdu}};
/// use semdyn::sim::esc::sii::youbot::JointFirmware;
/// use semdyn::sim::esc::Loopback;
/// let mut seg = Segment::youbot_arm(JointFirmware::V1_48, |_| Box::new(Loopback::new()))?;
/// let mut buf = FrameBuilder::new().pdu(Pdu::brd(0x0000, 1)).build();
/// assert_eq!(seg.process_frame(&mut buf)?, Reply::Returned);
/// assert_eq!(EthercatFrame::parse(&buf)?.datagrams[0].wkc, 6); // the counting BRD
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Default)]
pub struct Segment {
    devices: Vec<Esc>,
    now: Duration,
    faults: Faults,
    frames: u64,
}

impl Segment {
    /// An empty segment.
    #[must_use]
    pub fn new() -> Self {
        Segment::default()
    }

    /// Appends a device at the end of the chain.
    pub fn push(&mut self, esc: Esc) {
        let n = self.devices.len();
        if let Some(prev) = self.devices.last_mut() {
            prev.set_position(n as u16 - 1, false);
        }
        let mut esc = esc;
        esc.set_position(n as u16, true);
        self.devices.push(esc);
    }

    /// The youBot arm as ethercrab meets it: the KR-843 power board (no firmware) and
    /// five joints with the given firmware generation's SII, each joint's firmware
    /// made by `joint(i)` for i in 1..=5. The SIIs are the authored
    /// [`youbot`] images (assumptions, see there).
    ///
    /// # Errors
    /// [`SiiError`] from the image builder, [`EscError`] from the ESC (neither happens
    /// with the authored images).
    pub fn youbot_arm(
        firmware: youbot::JointFirmware,
        mut joint: impl FnMut(usize) -> Box<dyn Firmware>,
    ) -> Result<Self, SegmentBuildError> {
        let mut seg = Segment::new();
        seg.push(Esc::new(youbot::power_board(1)?, Box::new(NoFirmware))?);
        for i in 1..=5 {
            seg.push(Esc::new(youbot::joint(firmware, i as u32 + 1)?, joint(i))?);
        }
        Ok(seg)
    }

    /// Number of devices.
    #[must_use]
    pub fn len(&self) -> usize {
        self.devices.len()
    }

    /// Whether the segment has no device.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.devices.is_empty()
    }

    /// The device at chain position `i`.
    #[must_use]
    pub fn device(&self, i: usize) -> Option<&Esc> {
        self.devices.get(i)
    }

    /// The device at chain position `i`, mutably.
    pub fn device_mut(&mut self, i: usize) -> Option<&mut Esc> {
        self.devices.get_mut(i)
    }

    /// The devices in chain order.
    #[must_use]
    pub fn devices(&self) -> &[Esc] {
        &self.devices
    }

    /// The virtual time.
    #[must_use]
    pub fn now(&self) -> Duration {
        self.now
    }

    /// Frames processed so far (dropped replies included, malformed frames not).
    #[must_use]
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// Moves the virtual clock (there is no wall clock): watchdogs are evaluated and
    /// every firmware is told.
    pub fn advance(&mut self, dt: Duration) {
        self.now += dt;
        for d in &mut self.devices {
            d.advance(self.now, dt);
        }
    }

    /// Injects a fault (see [`Fault`]).
    ///
    /// # Errors
    /// [`EscError::NoDevice`] if the fault names a position past the end.
    pub fn inject(&mut self, fault: Fault) -> Result<(), EscError> {
        let count = self.devices.len();
        let check = |position: usize| {
            if position < count {
                Ok(position)
            } else {
                Err(EscError::NoDevice { position, count })
            }
        };
        match fault {
            Fault::ForceState {
                device,
                state,
                code,
            } => {
                let i = check(device)?;
                let now = self.now;
                self.devices[i].force_state(state, code, now);
            }
            Fault::FreezeInputs { device, frozen } => {
                let i = check(device)?;
                self.devices[i].freeze_inputs(frozen);
            }
            Fault::LinkDown { duration } => {
                self.faults.link_down_until = Some(self.now + duration);
            }
            other => self.faults.add(other),
        }
        Ok(())
    }

    /// Removes every pending frame-level fault and unfreezes all inputs.
    pub fn clear_faults(&mut self) {
        self.faults = Faults::default();
        for d in &mut self.devices {
            d.freeze_inputs(false);
        }
    }

    /// Convenience for [`Fault::ForceState`] (SAFE-OP with a code, say).
    ///
    /// # Errors
    /// [`EscError::NoDevice`] past the end.
    pub fn force_state(
        &mut self,
        device: usize,
        state: AlState,
        code: AlStatusCode,
    ) -> Result<(), EscError> {
        self.inject(Fault::ForceState {
            device,
            state,
            code,
        })
    }

    /// Processes one Ethernet frame in place: every datagram passes every device in
    /// chain order; data, WKC and ADP are updated, cmd/idx/IRQ/length are kept
    /// (docs/ethercat.md §"Minimum ESC behaviour", F2), and the source MAC gets the U/L bit (F3). Then each device whose
    /// process data moved runs one firmware cycle.
    ///
    /// # Errors
    /// A [`FrameError`] for a malformed frame, which is left untouched and reaches no
    /// device.
    pub fn process_frame(&mut self, frame: &mut [u8]) -> Result<Reply, FrameError> {
        let _count = frame::validate(frame)?;
        if self.faults.link_down(self.now) {
            return Ok(Reply::Dropped);
        }
        let spans: Vec<_> = frame::spans(frame).collect();
        // The logical address of the input byte to corrupt, from the device's
        // reading FMMU.
        let corrupt = self
            .faults
            .take_corrupt()
            .and_then(|(device, offset, xor)| {
                let d = self.devices.get(device)?;
                (0..16u8)
                    .filter_map(|i| d.fmmu(i))
                    .find(|f| f.enabled() && f.kind == 1 && offset < u32::from(f.len))
                    .map(|f| (f.logical_start + offset, xor))
            });
        let wkc_fault = self.faults.take_wkc_offset();
        for span in spans {
            let h = span.header;
            let (data_part, rest) = frame.split_at_mut(span.wkc);
            let data = &mut data_part[span.data..];
            let mut wkc = u16::from_le_bytes([rest[0], rest[1]]);
            let mut adp = h.adp();
            let ado = u32::from(h.ado());
            for dev in &mut self.devices {
                wkc = wkc.wrapping_add(step(
                    dev, h.command, &mut adp, ado, h.address, data, self.now,
                ));
            }
            if let Some(delta) = wkc_fault {
                wkc = wkc.wrapping_add_signed(delta);
            }
            if let (Some((address, xor)), true) = (corrupt, h.command.is_logical())
                && let Some(at) = address.checked_sub(h.address)
                && let Some(byte) = data.get_mut(at as usize)
            {
                *byte ^= xor;
            }
            rest[..2].copy_from_slice(&wkc.to_le_bytes());
            if !h.command.is_logical() {
                let at = span.adp_offset();
                frame[at..at + 2].copy_from_slice(&adp.to_le_bytes());
            }
        }
        for d in &mut self.devices {
            d.end_of_frame(self.now);
        }
        // The returning frame's source MAC gets the locally-administered bit, so the
        // master's own-frame filter (source 10:10:..) does not drop it.
        frame[6] |= 0x02;
        self.frames += 1;
        if self.faults.take_drop() {
            return Ok(Reply::Dropped);
        }
        if let Some(by) = self.faults.take_delay() {
            return Ok(Reply::Delayed(by));
        }
        if let Some(len) = self.faults.take_truncate() {
            return Ok(Reply::Truncated(len.min(frame.len())));
        }
        if self.faults.take_duplicate() {
            return Ok(Reply::Duplicated);
        }
        if self.faults.take_swap() {
            return Ok(Reply::HeldBack);
        }
        Ok(Reply::Returned)
    }

    /// Processes a copy of `frame`; `None` when the reply was dropped (a delayed,
    /// duplicated or held-back reply is returned at once, once: those are the
    /// transport's part; a truncated one is cut).
    ///
    /// # Errors
    /// As [`Segment::process_frame`].
    pub fn exchange(&mut self, frame: &[u8]) -> Result<Option<Vec<u8>>, FrameError> {
        let mut buf = frame.to_vec();
        Ok(match self.process_frame(&mut buf)? {
            Reply::Returned | Reply::Delayed(_) | Reply::Duplicated | Reply::HeldBack => Some(buf),
            Reply::Truncated(len) => {
                buf.truncate(len);
                Some(buf)
            }
            Reply::Dropped => None,
        })
    }
}

/// Why [`Segment::youbot_arm`] failed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SegmentBuildError {
    /// An SII image.
    #[error(transparent)]
    Sii(#[from] SiiError),
    /// An ESC.
    #[error(transparent)]
    Esc(#[from] EscError),
}

/// One datagram passing one device; returns the WKC increment and updates ADP.
fn step(
    dev: &mut Esc,
    command: EthercatCommand,
    adp: &mut u16,
    ado: u32,
    logical: u32,
    data: &mut [u8],
    now: Duration,
) -> u16 {
    use EthercatCommand::*;
    let count = |b: bool| u16::from(b);
    match command {
        Nop | Brw => 0,
        Aprd | Apwr | Aprw | Armw | Fprd | Fpwr | Fprw | Frmw => {
            // Auto-increment: the device where ADP is 0 is addressed, every device
            // increments ADP; configured address: ADP is the station address (alias
            // addressing, DL control bit 24, is not modelled: ethercrab never enables it).
            let here = if matches!(command, Aprd | Apwr | Aprw | Armw) {
                let here = *adp == 0;
                *adp = adp.wrapping_add(1);
                here
            } else {
                *adp == dev.station_address()
            };
            match (command, here) {
                (Aprd | Fprd | Armw | Frmw, true) => {
                    count(dev.ecat_access(ado, data, Access::Read, now))
                }
                (Apwr | Fpwr, true) | (Armw | Frmw, false) => {
                    count(dev.ecat_access(ado, data, Access::Write, now))
                }
                (Aprw | Fprw, true) => read_write(dev, ado, data, now),
                _ => 0,
            }
        }
        Brd => {
            *adp = adp.wrapping_add(1);
            count(dev.ecat_access(ado, data, Access::ReadOr, now))
        }
        Bwr => {
            *adp = adp.wrapping_add(1);
            count(dev.ecat_access(ado, data, Access::Write, now))
        }
        Lrd | Lwr | Lrw => dev.logical(command, logical, data, now),
    }
}

/// APRW/FPRW at the addressed device: it writes the data as it arrived and returns
/// what it held (+1 read, +2 write).
fn read_write(dev: &mut Esc, ado: u32, data: &mut [u8], now: Duration) -> u16 {
    let original = data.to_vec();
    let read = dev.ecat_access(ado, data, Access::Read, now);
    let mut incoming = original;
    let written = dev.ecat_access(ado, &mut incoming, Access::Write, now);
    u16::from(read) + 2 * u16::from(written)
}
