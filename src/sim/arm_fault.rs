//! [`ArmFault`]: every fault the emulated arm can show, by name, so a test can go
//! through all of them (the fault matrix, `reports/faults.md`) and `semdyn gravcomp
//! --inject` can ask for one. Each maps to
//! a joint-module fault ([`JointFault`]) or a segment fault ([`Fault`]) with the
//! magnitude that makes it a fault for a master with the default
//! [`BringUpOptions`](crate::bus::ethercat::BringUpOptions).
//!
//! ```
//! use semdyn::sim::ArmFault;
//!
//! let f: ArmFault = "encoder-jump".parse()?;
//! assert_eq!(f, ArmFault::EncoderJump);
//! assert_eq!(f.to_string(), "encoder-jump");
//! assert!("sparks".parse::<ArmFault>().is_err());
//! # Ok::<(), semdyn::sim::UnknownFault>(())
//! ```

use std::fmt;
use std::str::FromStr;
use std::time::Duration;

use thiserror::Error;

use crate::bus::AlState;
use crate::sim::esc::{AlStatusCode, Fault};
use crate::youbot::ArmJoint;

use super::joint::JointFault;
use super::youbot_segment::{SimError, YoubotArm};

/// A fault of the emulated arm, on one joint's module or on the wire to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ArmFault {
    /// The module reports over-current (a 5 ms spike).
    OverCurrent,
    /// The module's EtherCAT-timeout flag (motor stopped), as after a silent bus.
    EthercatTimeout,
    /// The module's I²t limit exceeded (motor stopped).
    I2t,
    /// The encoder count jumps by [`ENCODER_JUMP_TICKS`] in one cycle.
    EncoderJump,
    /// One frame's working counter 2 short: a device did not take part.
    WorkingCounter,
    /// The joint's device falls back to SAFE-OP (sync-manager watchdog).
    SafeOp,
    /// One reply lost.
    LostReply,
    /// One reply [`LATE_REPLY`] late: past the master's PDU timeout, then arriving
    /// while the master has moved on.
    LateReply,
    /// The joint's inputs freeze (the firmware runs, the master reads old data).
    FrozenInputs,
    /// The power board's supply sags: every joint module reports under-voltage and
    /// leaves its motor unpowered for [`UNDER_VOLTAGE`].
    UnderVoltage,
    /// The joint's device drops to INIT (a reset of its ESC).
    DropToInit,
    /// The link goes down for [`LINK_DOWN`], then up again: longer than the
    /// modules' EtherCAT timeout and the devices' watchdog.
    LinkDownUp,
    /// One reply arrives twice.
    DuplicatedFrame,
    /// One reply arrives cut to [`TRUNCATED_LEN`] bytes.
    TruncatedFrame,
    /// One reply's process data has a bit flipped: the top byte of joint 5's
    /// encoder count (a bit error the frame check did not catch).
    CorruptedFrame,
    /// One reply arrives after the one that follows it.
    OutOfOrder,
}

/// How long [`ArmFault::UnderVoltage`] lasts (assumption: a supply dip as a motor
/// starts on a weak battery).
pub const UNDER_VOLTAGE: Duration = Duration::from_millis(50);

/// How long the link is down in [`ArmFault::LinkDownUp`] (virtual time).
pub const LINK_DOWN: Duration = Duration::from_millis(150);

/// The bytes of a reply that arrive in [`ArmFault::TruncatedFrame`]: the Ethernet and
/// EtherCAT headers and the first datagram's header, no data.
pub const TRUNCATED_LEN: usize = 26;

/// The encoder jump of [`ArmFault::EncoderJump`] \[ticks\]: about 0.8 rad on the
/// joint (J3), far beyond what one cycle allows.
pub const ENCODER_JUMP_TICKS: i32 = 50_000;

/// The delay of [`ArmFault::LateReply`]: beyond the default 30 ms PDU timeout.
pub const LATE_REPLY: Duration = Duration::from_millis(100);

/// A fault name [`ArmFault::from_str`] does not know.
#[derive(Clone, Debug, Error, PartialEq, Eq)]
#[error(
    "no emulated fault named {name:?}; the faults are: {}",
    ArmFault::names()
)]
pub struct UnknownFault {
    /// The name given.
    pub name: String,
}

impl ArmFault {
    /// Every fault, in the order of the list above.
    pub const ALL: [ArmFault; 16] = [
        ArmFault::OverCurrent,
        ArmFault::EthercatTimeout,
        ArmFault::I2t,
        ArmFault::EncoderJump,
        ArmFault::WorkingCounter,
        ArmFault::SafeOp,
        ArmFault::LostReply,
        ArmFault::LateReply,
        ArmFault::FrozenInputs,
        ArmFault::UnderVoltage,
        ArmFault::DropToInit,
        ArmFault::LinkDownUp,
        ArmFault::DuplicatedFrame,
        ArmFault::TruncatedFrame,
        ArmFault::CorruptedFrame,
        ArmFault::OutOfOrder,
    ];

    /// The fault's name on the command line (kebab case).
    #[must_use]
    pub const fn name(self) -> &'static str {
        match self {
            ArmFault::OverCurrent => "over-current",
            ArmFault::EthercatTimeout => "ethercat-timeout",
            ArmFault::I2t => "i2t",
            ArmFault::EncoderJump => "encoder-jump",
            ArmFault::WorkingCounter => "working-counter",
            ArmFault::SafeOp => "safe-op",
            ArmFault::LostReply => "lost-reply",
            ArmFault::LateReply => "late-reply",
            ArmFault::FrozenInputs => "frozen-inputs",
            ArmFault::UnderVoltage => "under-voltage",
            ArmFault::DropToInit => "drop-to-init",
            ArmFault::LinkDownUp => "link-down-up",
            ArmFault::DuplicatedFrame => "duplicated-frame",
            ArmFault::TruncatedFrame => "truncated-frame",
            ArmFault::CorruptedFrame => "corrupted-frame",
            ArmFault::OutOfOrder => "out-of-order",
        }
    }

    /// All names, comma separated (for help texts and errors).
    #[must_use]
    pub fn names() -> String {
        ArmFault::ALL.map(ArmFault::name).join(", ")
    }

    /// Whether the fault belongs to one joint (its module or its device); the others
    /// are faults of the wire.
    #[must_use]
    pub const fn is_on_a_joint(self) -> bool {
        matches!(
            self,
            ArmFault::OverCurrent
                | ArmFault::EthercatTimeout
                | ArmFault::I2t
                | ArmFault::EncoderJump
                | ArmFault::SafeOp
                | ArmFault::FrozenInputs
                | ArmFault::DropToInit
        )
    }

    /// What is injected, in words: "over-current on joint 3", "one reply lost".
    #[must_use]
    pub fn describe(self, joint: ArmJoint) -> String {
        let j = joint.index() + 1;
        match self {
            ArmFault::OverCurrent => format!("over-current on joint {j} (5 ms)"),
            ArmFault::EthercatTimeout => format!("EtherCAT-timeout flag on joint {j}"),
            ArmFault::I2t => format!("I²t exceeded on joint {j}"),
            ArmFault::EncoderJump => {
                format!("encoder jump of {ENCODER_JUMP_TICKS} ticks on joint {j}")
            }
            ArmFault::WorkingCounter => "one frame's working counter 2 short".to_string(),
            ArmFault::SafeOp => format!("joint {j}'s device falls to SAFE-OP"),
            ArmFault::LostReply => "one reply lost".to_string(),
            ArmFault::LateReply => format!("one reply {LATE_REPLY:?} late"),
            ArmFault::FrozenInputs => format!("joint {j}'s inputs frozen"),
            ArmFault::UnderVoltage => {
                format!("under-voltage on every joint for {UNDER_VOLTAGE:?}")
            }
            ArmFault::DropToInit => format!("joint {j}'s device drops to INIT"),
            ArmFault::LinkDownUp => {
                format!("the link down for {LINK_DOWN:?}, then up")
            }
            ArmFault::DuplicatedFrame => "one reply arrives twice".to_string(),
            ArmFault::TruncatedFrame => format!("one reply cut to {TRUNCATED_LEN} bytes"),
            ArmFault::CorruptedFrame => {
                "one reply with joint 5's encoder count corrupted".to_string()
            }
            ArmFault::OutOfOrder => "two replies out of order".to_string(),
        }
    }

    /// Injects the fault into `arm` (on `joint` where it belongs to one); it shows
    /// from the next frame on.
    ///
    /// # Errors
    /// [`SimError`] if the joint has no joint module or the segment has no such
    /// device.
    pub fn inject(self, arm: &mut YoubotArm, joint: ArmJoint) -> Result<(), SimError> {
        // Chain position 0 is the power board; joint k is device k.
        let device = joint.index() + 1;
        let on_joint = |arm: &mut YoubotArm, f| arm.inject_joint(joint, f);
        let on_segment =
            |arm: &mut YoubotArm, f| arm.segment_mut().inject(f).map_err(SimError::from);
        match self {
            ArmFault::OverCurrent => {
                on_joint(arm, JointFault::OverCurrent(Duration::from_millis(5)))
            }
            ArmFault::EthercatTimeout => on_joint(arm, JointFault::EthercatTimeout),
            ArmFault::I2t => on_joint(arm, JointFault::I2tExceeded),
            ArmFault::EncoderJump => on_joint(arm, JointFault::EncoderJump(ENCODER_JUMP_TICKS)),
            ArmFault::WorkingCounter => on_segment(
                arm,
                Fault::WkcOffset {
                    frames: 1,
                    delta: -2,
                },
            ),
            ArmFault::SafeOp => on_segment(
                arm,
                Fault::ForceState {
                    device,
                    state: AlState::SafeOp,
                    code: AlStatusCode::SM_WATCHDOG,
                },
            ),
            ArmFault::LostReply => on_segment(arm, Fault::DropReplies { frames: 1 }),
            ArmFault::LateReply => on_segment(
                arm,
                Fault::DelayReplies {
                    frames: 1,
                    by: LATE_REPLY,
                },
            ),
            ArmFault::FrozenInputs => on_segment(
                arm,
                Fault::FreezeInputs {
                    device,
                    frozen: true,
                },
            ),
            ArmFault::UnderVoltage => ArmJoint::ALL
                .into_iter()
                .try_for_each(|j| arm.inject_joint(j, JointFault::UnderVoltage(UNDER_VOLTAGE))),
            ArmFault::DropToInit => on_segment(
                arm,
                Fault::ForceState {
                    device,
                    state: AlState::Init,
                    code: AlStatusCode(0),
                },
            ),
            ArmFault::LinkDownUp => on_segment(
                arm,
                Fault::LinkDown {
                    duration: LINK_DOWN,
                },
            ),
            ArmFault::DuplicatedFrame => on_segment(arm, Fault::DuplicateReplies { frames: 1 }),
            ArmFault::TruncatedFrame => on_segment(
                arm,
                Fault::TruncateReplies {
                    frames: 1,
                    len: TRUNCATED_LEN,
                },
            ),
            ArmFault::CorruptedFrame => on_segment(
                arm,
                Fault::CorruptInputs {
                    frames: 1,
                    device: ArmJoint::J5.index() + 1,
                    // The top byte of the encoder count, the inputs' first field.
                    offset: 3,
                    xor: 0x40,
                },
            ),
            ArmFault::OutOfOrder => on_segment(arm, Fault::SwapReplies),
        }
    }
}

impl fmt::Display for ArmFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for ArmFault {
    type Err = UnknownFault;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        ArmFault::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| UnknownFault {
                name: s.to_string(),
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_are_distinct() {
        for f in ArmFault::ALL {
            assert_eq!(f.name().parse::<ArmFault>(), Ok(f));
        }
        let mut names = ArmFault::ALL.map(ArmFault::name).to_vec();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), ArmFault::ALL.len());
        let e = "x".parse::<ArmFault>().unwrap_err().to_string();
        assert!(e.contains("\"x\"") && e.contains("late-reply"), "{e}");
    }
}
