//! The KUKA youBot arm: joint-angle conventions as types, candle offsets, joint limits,
//! the arm as a chain typed link by link ([`chain`]), and the joint modules' protocol
//! data as pure Rust, with no bus and no I/O (see [below](#protocol-data)).
//!
//! Several joint-angle conventions are in circulation for the youBot arm, and mixing
//! them up is the most common source of error (docs/youbot.md §"Joint-angle conventions"). Here each
//! convention is a zero-sized marker, and a joint vector carries it in its type,
//! [`JointVector<C, Q>`](JointVector) (aliases [`RawAngles`], [`StoreAngles`],
//! [`RpgAngles`], [`AbcAngles`], [`LuhAngles`], [`JointVelocities<C>`],
//! [`JointTorques<C>`]). Assigning an angle of one convention to another does not
//! compile. Conversions are explicit, and every angle conversion takes the
//! [`CandleOffsets`] it uses.
//!
//! # The conventions
//!
//! `c` is the candle offset: the raw angles of the candle pose (arm straight up).
//! `s = −1` marks a joint whose positive direction is the reverse of raw's.
//!
//! | marker | convention | zero | angle from raw | reversed vs raw | sources |
//! |---|---|---|---|---|---|
//! | [`Raw`] | raw / driver | mechanical stops after calibration (folded, "home"); J1, J2, J4, J5 ≥ 0, J3 ≤ 0 | `q = q_raw` | none | youbot_driver API \[S8\], ROS `joint_states`, youbot_description URDF \[S1\] |
//! | [`Store`] | store / candle | candle | `q = q_raw − c` | none (J5's reversal is in the model axis, see [below](#the-j5-sign-rule)) | youBot-store KDL model \[S4, S5\], a2s URDF rendering \[S3b\] |
//! | [`Rpg`] | Keiser / rpg "torque" | candle | `q = q_raw − c`; `q3 = c3 − q_raw3` | J3 (torques negated too) | rpg_youbot_torque_control \[S6\], keiserb/youbot `grav_comp` \[S7\] |
//! | [`Abc`] | ABC driver | candle | `q = q_raw − c`; `q5 = c5 − q_raw5` | J5 | ABC-iRobotics/YoubotDriver \[S10\] |
//! | [`Luh`] | LUH | candle | `q = q_raw + JOINT_OFFSETS` (`JOINT_OFFSETS = −c`) | none | luh_youbot_os \[S11\] |
//!
//! The KU Leuven ubx driver \[S9\] sets its zero near the candle by writing the reference
//! at the stop, with no driver sign inversion. It has no fixed offset, so it has no
//! marker here.
//!
//! # Candle offsets
//!
//! The sources disagree on `c`, by up to 1° on J1 and 7° on J5 (docs/youbot.md §"Candle offsets"),
//! so the offset set is always an explicit argument:
//!
//! | constructor | c1 | c2 | c3 | c4 | c5 | source |
//! |---|---|---|---|---|---|---|
//! | [`CandleOffsets::quick_reference`] (the [`Default`]) | 169° | 65° | −146° | 102.5° | 167.5° | the quick reference (2.949606, 1.134464, −2.548181, 1.788962, 2.923426 rad); Schneider's IK \[S14\] |
//! | [`CandleOffsets::rpg`] | 2.9496 | 1.1344 | −2.5481 | 1.7889 | 2.9234 | rpg `joint_offsets` \[S6\], keiserb `Grav_comp.ods` \[S7\] |
//! | [`CandleOffsets::jeyaprakash`] | 2.949606436 | 1.134464014 | −2.548180708 | 1.788962483 | 2.879793266 (165°) | jeyaprakash `youbotOffset` \[S4\] |
//! | [`CandleOffsets::luh`] | 2.949606436 | 1.1344673702 | −2.5481772173 | 1.7889600251 | 3.0019466477 (172°) | LUH `JOINT_OFFSETS`, negated \[S11\] |
//! | [`CandleOffsets::urdf_implied`] | 170° | 65° | −146° | 102.5° | 167.5° | youbot_description joint `rpy` \[S1\] |
//!
//! To reproduce a project's numbers, use that project's set. To move between two
//! projects that use different sets, go through raw, for example
//! `luh.to_raw(&CandleOffsets::luh()).to_store(&CandleOffsets::default())`. Between two
//! candle conventions under one set the offsets cancel, and the conversion only flips
//! directions, which is exact.
//!
//! # The J5 sign rule
//!
//! **Decision:** `q_store5 = q_raw5 − c5`. The number is not negated, and the
//! positive direction is the same as raw's. The store model expresses J5's reversal
//! in its axis, not in the joint variable.
//!
//! Why:
//! - In the youbot_description URDF \[S1\], at the raw candle the rotations of J1–J4 cancel
//!   their `rpy` (up to the 1° J1 yaw: the URDF turns link 1 by 170°, the candle is at
//!   169°). So link 4's `z` points up, and the J5 axis `(0, 0, −1)` points *down*. A
//!   positive raw J5 therefore turns the gripper about the downward vertical.
//! - In the store chain (docs/youbot.md §"Store kinematic chain") the J5 frame's `+z`
//!   points *up* at the candle, so a positive raw J5 is a rotation about that frame's
//!   `−z`.
//! - The store sources model exactly that. The KDL chain puts J5 as `RotZ` with scale
//!   −1 \[S4\], and the a2s URDF gives J5 the axis `0 0 -1` \[S3b\]. Either way the model's
//!   joint variable grows with the raw angle, so it is `q_raw5 − c5`, and the store
//!   model's folded pose is `−c` on all five joints.
//!
//! [`StoreAngles`] is therefore the `q` of a store model whose J5 axis is `(0, 0, −1)`
//! (or whose KDL joint carries scale −1), as in \[S3b\]. semdyn's own store model,
//! `models/youbot/store.toml`, is such a model: it gives J5 `axis_sign = -1`. Any URDF
//! rendering of the store chain (`models/youbot/store.urdf`) must give J5 the axis
//! `0 0 -1` for its `q` to be [`StoreAngles`].
//!
//! The ABC driver's J5 (`c5 − q_raw5` \[S10\]) is the angle about the store frame's `+z`.
//! It is what a store model with axis `+z` and no −1 scale would use. Feed such a model
//! [`AbcAngles`], not [`StoreAngles`]. Sven Schneider's IK also negates j5 (and j1)
//! relative to raw \[S14\]. Its geometric model has no marker here.
//!
//! # Velocities, accelerations, torques
//!
//! The direction flips apply to every joint quantity. A torque is positive when it
//! drives its convention's angle positive, so `τ·q̇` is the same in every convention.
//! [`JointVelocities`], [`JointAccelerations`] and [`JointTorques`] convert with
//! [`convert`](JointVector::convert) and need no offsets. For example, the rpg model's
//! torques reach the driver as `JointTorques::<Rpg>::to_raw`, which negates J3. ABC
//! torques have J5 negated.
//!
//! # Limits
//!
//! [`JointLimits<C>`](JointLimits) holds inclusive angle limits in one convention:
//! - [`JointLimits::urdf`]: the raw URDF hard limits \[S1\];
//! - [`JointLimits::store`]: the store range in degrees, with J5 ±167.5°;
//! - [`JointLimits::store_j5_165`]: the ±165° J5 variant.
//!
//! [`JointAngles::within_limits`] names the joint out of range and says by how much.
//! Every constructor refuses NaN and infinities with an [`AngleError`] that names the
//! joint, so a joint vector is always finite.
//!
//! ```
//! use semdyn::youbot::{CandleOffsets, JointLimits, JointTorques, RawAngles, Rpg, StoreAngles};
//!
//! let c = CandleOffsets::default();
//! // A driver reading, in raw angles, checked against the URDF limits ...
//! let raw = RawAngles::try_new([2.9, 1.2, -2.5, 1.8, 2.9])?;
//! raw.within_limits(&JointLimits::urdf())?;
//! // ... is the store model's q after subtracting the candle offsets.
//! let q: StoreAngles = raw.to_store(&c);
//! assert!((q[semdyn::youbot::ArmJoint::J2] - (1.2 - c.as_array()[1])).abs() < 1e-15);
//! assert!((q.to_raw(&c).as_array()[2] - (-2.5)).abs() < 1e-15);
//!
//! // rpg gravity torques go to the driver with J3 negated.
//! let tau = JointTorques::<Rpg>::try_new([0.0, 3.0, 1.5, 0.5, 0.0])?;
//! assert_eq!(tau.to_raw().into_array(), [0.0, 3.0, -1.5, 0.5, 0.0]);
//! # Ok::<(), semdyn::youbot::AngleError>(())
//! ```
//!
//! # Protocol data
//!
//! The types the EtherCAT master and the emulated youBot segment share. Each encodes
//! and decodes both directions, checks lengths and values, and never panics:
//! - [`modes`]: the controller modes ([`ControllerMode`], docs/youbot.md §"Controller modes");
//! - [`flags`]: the 32-bit error / status word ([`ErrorFlags`], docs/youbot.md §"Status flags"), with
//!   faults told apart from status bits;
//! - [`pdo`]: the process-data layouts, 5 output bytes and 20 (firmware 1.48) or 32
//!   (firmware 2.00) input bytes, little-endian (docs/youbot.md §"Process data");
//! - [`tmcl`]: the 8-byte TMCL mailbox frames, big-endian value, no mailbox header,
//!   with the commands, status codes and axis parameter numbers (docs/youbot.md §"TMCL mailbox",
//!   docs/youbot.md §"TMCL axis parameters");
//! - [`units`]: ticks ↔ rad, rpm ↔ rad/s, mA ↔ A ↔ N·m per joint, with the gear
//!   ratios, torque constants and direction inversions of docs/youbot.md §"Joint configuration"
//!   and docs/youbot.md §"Unit conversions".
//!
//! Source tags `[Sx]` are keyed (repository, commit, file) in docs/youbot.md §"Sources".

pub mod angles;
pub mod chain;
pub mod flags;
pub mod friction;
pub mod gravity;
pub mod joints;
pub mod modes;
pub mod pdo;
pub mod reference;
pub mod tmcl;
pub mod units;

pub use angles::{
    Abc, AbcAngles, AngleError, Bound, CandleOffsets, CandleZero, Convention, JointAccelerations,
    JointAngles, JointLimits, JointTorques, JointVector, JointVelocities, LimitViolation, Luh,
    LuhAngles, OffsetSource, Raw, RawAngles, Rpg, RpgAngles, Store, StoreAngles,
};
pub use flags::ErrorFlags;
pub use joints::{ArmJoint, JOINT_COUNT};
pub use modes::{ControllerMode, ModeError};
pub use pdo::{JointFirmware, JointInputs, JointOutputs, PdoError};
pub use tmcl::{TmclCommand, TmclError, TmclReply, TmclRequest, TmclStatus};
pub use units::{JointDrive, UnitError};
