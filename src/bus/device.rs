//! The arm's devices on the bus: the power board and the five joint modules, the
//! names they answer with, and the identity they must have.

use core::fmt;

use crate::youbot::{ArmJoint, JOINT_COUNT};

/// The names a joint module answers with (docs/youbot.md §"EtherCAT devices and timing"): newer, older.
pub const JOINT_MODULE_NAMES: [&str; 2] = ["TMCM-1610", "TMCM-KR-841"];

/// The names the arm's power board answers with (the KR-845 seen on some arms).
pub const POWER_BOARD_NAMES: [&str; 2] = ["KR-843", "KR-845"];

/// One kind of device's SII identity: its product code and, when pinned, its
/// revision.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProductIdentity {
    /// The product code.
    pub product: u32,
    /// The revision number; `None`: any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub revision: Option<u32>,
}

/// The SII identity an arm's devices must have: one vendor, the power board's
/// product, the joint modules' product.
///
/// No public source gives the youBot's vendor ID, product codes or revisions
/// (docs/ethercat.md §"youBot joint modules on the bus"): [`ArmIdentity::emulated`]
/// is the emulator's placeholder, which a real arm will not have. A first contact
/// with a real arm reads them (`semdyn probe --write-identity FILE`, which brings the
/// bus no further than SAFE-OP) and pins them for every later run (`--identity
/// FILE`). As a file:
///
/// ```
/// use semdyn::bus::ArmIdentity;
/// let id = ArmIdentity::from_toml(
///     "vendor = 0x59420000\n[power_board]\nproduct = 843\nrevision = 1\n[joint]\nproduct = 1610\n",
/// )?;
/// assert_eq!(id.joint.product, 1610);
/// assert_eq!(id.joint.revision, None);
/// assert_eq!(ArmIdentity::from_toml(&id.to_toml())?, id);
/// assert!(ArmIdentity::from_toml("vendor = 1\n").is_err());
/// # Ok::<(), semdyn::bus::device::IdentityFileError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ArmIdentity {
    /// The vendor ID of every device.
    pub vendor: u32,
    /// The power board's.
    pub power_board: ProductIdentity,
    /// Every joint module's.
    pub joint: ProductIdentity,
}

/// Why an identity file cannot be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("not an arm identity file: {0}")]
pub struct IdentityFileError(pub String);

/// The emulator's placeholder vendor ID ("YB" in the high half): **an assumption**.
pub const EMULATED_VENDOR: u32 = 0x5942_0000;
/// The emulator's placeholder product code of the power board (its model number).
pub const EMULATED_POWER_BOARD_PRODUCT: u32 = 843;
/// The emulator's placeholder product code of a joint module (its model number).
pub const EMULATED_JOINT_PRODUCT: u32 = 1610;

impl ArmIdentity {
    /// The identity of the emulated arm (`sim`), placeholders all: vendor
    /// [`EMULATED_VENDOR`], the power board's product [`EMULATED_POWER_BOARD_PRODUCT`]
    /// revision 1, the joints' [`EMULATED_JOINT_PRODUCT`] of any revision (148 and 200
    /// for the two firmware generations).
    #[must_use]
    pub const fn emulated() -> ArmIdentity {
        ArmIdentity {
            vendor: EMULATED_VENDOR,
            power_board: ProductIdentity {
                product: EMULATED_POWER_BOARD_PRODUCT,
                revision: Some(1),
            },
            joint: ProductIdentity {
                product: EMULATED_JOINT_PRODUCT,
                revision: None,
            },
        }
    }

    /// The identity `device` must have.
    #[must_use]
    pub const fn of(&self, device: Device) -> ProductIdentity {
        match device {
            Device::PowerBoard => self.power_board,
            Device::Joint(_) => self.joint,
        }
    }

    /// Reads an identity file (TOML: `vendor`, `[power_board]` and `[joint]` with
    /// `product` and an optional `revision`).
    ///
    /// # Errors
    /// [`IdentityFileError`] with the parser's message (unknown keys are refused).
    pub fn from_toml(text: &str) -> Result<ArmIdentity, IdentityFileError> {
        toml::from_str(text).map_err(|e| IdentityFileError(e.to_string()))
    }

    /// The identity as a file [`from_toml`](Self::from_toml) reads.
    #[must_use]
    pub fn to_toml(&self) -> String {
        let part = |p: ProductIdentity| match p.revision {
            Some(r) => format!("product = {}\nrevision = {r}\n", p.product),
            None => format!("product = {}\n", p.product),
        };
        format!(
            "# The youBot arm's EtherCAT identities (SII vendor, product, revision).\n\
             vendor = {:#010x}\n\n[power_board]\n{}\n[joint]\n{}",
            self.vendor,
            part(self.power_board),
            part(self.joint)
        )
    }
}

/// One of the arm's devices on the bus, in chain order: the power board, then the five
/// joint modules. Displayed as errors name it: "the power board", "joint 3".
///
/// ```
/// use semdyn::bus::Device;
/// use semdyn::youbot::ArmJoint;
///
/// assert_eq!(Device::ALL[3], Device::Joint(ArmJoint::J3));
/// assert_eq!(Device::Joint(ArmJoint::J3).to_string(), "joint 3");
/// assert_eq!(Device::PowerBoard.to_string(), "the power board");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Device {
    /// The power board (KR-843 or KR-845), first in the chain.
    PowerBoard,
    /// A joint module (TMCM-1610 or TMCM-KR-841).
    Joint(ArmJoint),
}

impl Device {
    /// Every device, in chain order.
    pub const ALL: [Device; 1 + JOINT_COUNT] = [
        Device::PowerBoard,
        Device::Joint(ArmJoint::J1),
        Device::Joint(ArmJoint::J2),
        Device::Joint(ArmJoint::J3),
        Device::Joint(ArmJoint::J4),
        Device::Joint(ArmJoint::J5),
    ];
}

impl fmt::Display for Device {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Device::PowerBoard => f.write_str("the power board"),
            Device::Joint(joint) => write!(f, "joint {}", joint.number()),
        }
    }
}
