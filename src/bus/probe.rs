//! A first contact with an arm ([`probe`]): the bus brought no further than
//! SAFE-OP, where a device applies no output, so nothing can move; every device's
//! name, SII identity and state reported, each joint's process-data layout and
//! firmware version (TMCL command 136) read, and every device taken back to INIT.
//! What `semdyn probe` prints, and what it pins as the arm's identity file.

use std::time::{Duration, Instant};

use ethercrab::Command;

use super::al_state::AlState;
use super::device::JOINT_MODULE_NAMES;
use super::device::{ArmIdentity, ProductIdentity};
use super::error::BusError;
use super::ethercat::{
    AL_ACK, AL_CONTROL, AL_STATUS, BringUpOptions, Found, Mailbox, check_segment, discover,
    guarded, mailbox, mailboxes,
};
use super::io_loop::Wire;
use super::master::Master;
use super::spin;
use crate::youbot::pdo::{JointFirmware, PdoError};
use crate::youbot::tmcl::{FirmwareVersion, MODULE_DRIVE, TmclCommand, TmclRequest};

/// One device as the probe found it.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProbedDevice {
    /// Its position in the chain (0 first).
    pub position: usize,
    /// Its name and identity.
    pub found: Found,
    /// The station address the master gave it.
    pub address: u16,
    /// Its state when the probe was done with it (SAFE-OP when all went well).
    pub state: AlState,
    /// Its process-data sizes in SAFE-OP: inputs, outputs \[bytes\].
    pub sizes: (usize, usize),
    /// Its firmware version by TMCL (a joint module's), or why it could not be read.
    pub firmware: Option<Result<String, String>>,
}

/// What [`probe`] found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Probe {
    /// Every device, in chain order.
    pub devices: Vec<ProbedDevice>,
    /// Every device's state after the probe took the bus back down.
    pub final_states: Vec<AlState>,
    /// How long discovery to SAFE-OP took.
    pub time: Duration,
}

impl Probe {
    /// Whether the segment is a youBot arm by names and, with `identity`, by SII
    /// identity (see [`check_segment`]).
    ///
    /// # Errors
    /// The [`BusError`] bring-up would refuse the segment with.
    pub fn check(&self, identity: Option<ArmIdentity>) -> Result<(), BusError> {
        let found: Vec<Found> = self.devices.iter().map(|d| d.found.clone()).collect();
        check_segment(&found, identity)
    }

    /// The identity this segment has, to pin for later runs: `None` unless it is a
    /// youBot arm by names whose joint modules all have one vendor, product and
    /// revision.
    #[must_use]
    pub fn identity(&self) -> Option<ArmIdentity> {
        self.check(None).ok()?;
        let board = &self.devices.first()?.found;
        let joint = &self.devices.get(1)?.found;
        let same = self.devices.iter().all(|d| d.found.vendor == board.vendor)
            && self.devices[1..]
                .iter()
                .all(|d| d.found.product == joint.product && d.found.revision == joint.revision);
        same.then_some(ArmIdentity {
            vendor: board.vendor,
            power_board: ProductIdentity {
                product: board.product,
                revision: Some(board.revision),
            },
            joint: ProductIdentity {
                product: joint.product,
                revision: Some(joint.revision),
            },
        })
    }

    /// Each joint module's process-data layout, from its input size in SAFE-OP.
    #[must_use]
    pub fn layouts(&self) -> Vec<Result<JointFirmware, PdoError>> {
        self.devices
            .iter()
            .skip(1)
            .map(|d| JointFirmware::from_input_len(d.sizes.0))
            .collect()
    }
}

/// Probes the segment on `wire`: see the [module docs](self). The identity in
/// `options` is not enforced: the probe reports what is there.
///
/// # Errors
/// A [`BusError`] when discovery or the way to SAFE-OP fails (the devices found up
/// to then are not reported).
pub fn probe<W: Wire + 'static>(wire: W, options: BringUpOptions) -> Result<Probe, BusError> {
    let md = Master::start(wire, options.timeouts(), options.idle, options.spin)?;
    let begun = Instant::now();
    let group = discover(&md, options.spin)?;
    let mut devices = Vec::new();
    for (position, sd) in group.iter(&md).enumerate() {
        let found = Found::of(&sd);
        let address = sd.configured_address();
        // TMCL needs the mailbox, which PRE-OP has: a joint module's version now.
        let firmware = JOINT_MODULE_NAMES.contains(&found.name.as_str()).then(|| {
            let (out, into) = mailboxes(&md, address, options.spin).map_err(|e| e.to_string())?;
            let window = Mailbox { address, out, into };
            let request = TmclRequest::new(MODULE_DRIVE, TmclCommand::FirmwareVersion, 0, 0, 0);
            let reply = mailbox(&md, window, position, &request, options.spin)
                .map_err(|e| e.to_string())?;
            FirmwareVersion::parse(&reply)
                .map(|v| format!("{}V{}", v.controller_type(), v.version()))
                .map_err(|e| e.to_string())
        });
        devices.push(ProbedDevice {
            position,
            found,
            address,
            state: AlState::PreOp,
            sizes: (0, 0),
            firmware,
        });
    }
    let group = guarded(&md, options.spin, "the way to SAFE-OP", || {
        spin::block_on(group.into_safe_op(&md), options.spin)
    })?;
    let time = begun.elapsed();
    for (d, sd) in devices.iter_mut().zip(group.iter(&md)) {
        let io = sd.io_raw();
        d.sizes = (io.inputs().len(), io.outputs().len());
        d.state = state(&md, d.address, options.spin)?;
    }
    // Down to INIT: one broadcast write (allowed from any state), then each device
    // read until it is there or a second has passed.
    spin::block_on(
        Command::bwr(AL_CONTROL).send(&md, AlState::Init.code() | AL_ACK),
        options.spin,
    )?;
    drop(group);
    let deadline = Instant::now() + Duration::from_secs(1);
    let mut final_states = Vec::with_capacity(devices.len());
    for d in &devices {
        let mut s = state(&md, d.address, options.spin)?;
        while s != AlState::Init && Instant::now() < deadline {
            std::thread::sleep(Duration::from_millis(1));
            s = state(&md, d.address, options.spin)?;
        }
        final_states.push(s);
    }
    Ok(Probe {
        devices,
        final_states,
        time,
    })
}

fn state(
    md: &ethercrab::MainDevice<'static>,
    address: u16,
    spin: Duration,
) -> Result<AlState, BusError> {
    let status: u16 = spin::block_on(Command::fprd(address, AL_STATUS).receive(md), spin)?;
    Ok(AlState::from_code(status & 0x0F))
}
