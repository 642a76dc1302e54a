//! Joint-angle conventions as types: [`JointVector<C, Q>`] with a convention marker `C`
//! and a quantity marker `Q`, conversions through an explicit [`CandleOffsets`], and
//! joint limits per convention.
//!
//! The module docs of [`youbot`](crate::youbot) carry the table of conventions, the
//! offset sets and the J5 sign rule; this file is the implementation.

use core::fmt;
use core::hash::Hash;
use core::marker::PhantomData;
use core::ops::Index;

use thiserror::Error;

use crate::dynamics::joint_space::{
    Directional, JointAcceleration, JointConvention, JointPosition, JointQuantity, JointSlice,
    JointTorque, JointVelocity,
};

use super::joints::{ArmJoint, JOINT_COUNT};

mod sealed {
    pub trait Sealed {}
}

/// Degrees to radians, in a `const` context.
const fn deg(d: f64) -> f64 {
    d * (core::f64::consts::PI / 180.0)
}

// ---------------------------------------------------------------------------------------
// Conventions
// ---------------------------------------------------------------------------------------

/// A joint-angle convention: where zero is and which way each joint turns, relative to
/// the [`Raw`] (driver) convention. Sealed: the five conventions of the
/// [module table](crate::youbot#the-conventions) are the only ones.
///
/// A convention's direction flips apply to angles, velocities, accelerations and
/// torques alike (a torque is positive when it drives the joint's angle positive, so
/// the power `τ·q̇` is the same number in every convention).
pub trait Convention: sealed::Sealed + JointConvention {
    /// `true` when zero is the candle pose (`q = s·(q_raw − c)`), `false` when zero is
    /// at the mechanical stops (only [`Raw`]).
    const ZERO_AT_CANDLE: bool;
    /// Per joint, `true` when the positive direction is the reverse of raw's (`s = −1`).
    const REVERSED: [bool; JOINT_COUNT];
}

/// A convention whose zero is the candle pose (arm straight up). Sealed.
pub trait CandleZero: Convention {}

/// The joint-angle convention a model of the arm is written in: which `q` its joint
/// variables are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ModelAngles {
    /// Store angles, zero at the candle (the store model, docs/youbot.md §"Joint-angle conventions").
    Store,
    /// Raw (driver) angles, zero at the stops (youbot_description's `q`).
    Raw,
}

/// **Raw / driver** angles: zero at the mechanical stops after calibration (the folded
/// "home" pose); J1, J2, J4, J5 ≥ 0 and J3 ≤ 0 inside the range. Used by the
/// youbot_driver API, ROS `joint_states` and the youbot_description URDF `q`
/// \[S8, S1\].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Raw;

/// **Store / candle** angles: the joint variables `q` of the youBot-store model (the
/// store KDL chain \[S4, S5\], its URDF rendering \[S3b\], and semdyn's
/// `models/youbot/store.toml`). Zero at the candle; `q = q_raw − c` on all five joints.
///
/// J5 is *not* negated numerically: the store frames have the J5 frame's `+z` pointing
/// up at the candle while raw J5 turns about the downward vertical, and the model
/// carries that reversal in its axis (KDL `RotZ` with scale −1 \[S4\], URDF axis
/// `0 0 -1` \[S3b\]). See [the J5 sign rule](crate::youbot#the-j5-sign-rule).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Store;

/// **Keiser / rpg "torque"** angles: zero at the candle, `q = q_raw − c` for J1, J2, J4,
/// J5 and **`q3 = c3 − q_raw3`** (J3 reversed); J3 torques are negated before they
/// are sent to the driver. rpg_youbot_torque_control \[S6\], keiserb/youbot
/// `grav_comp` \[S7\].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Rpg;

/// **ABC driver** angles: zero at the candle, J1–J4 as [`Store`], **`q5 = c5 − q_raw5`**
/// (J5 reversed). ABC-iRobotics/YoubotDriver \[S10\]. Numerically this is the angle
/// about the `+z` axis of the store J5 frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Abc;

/// **LUH** angles: zero at the candle, `q = q_raw + JOINT_OFFSETS` with LUH's
/// `JOINT_OFFSETS = −c` (no direction flips). luh_youbot_os \[S11\]; use
/// [`CandleOffsets::luh`] to reproduce its numbers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Luh;

impl sealed::Sealed for Raw {}
impl sealed::Sealed for Store {}
impl sealed::Sealed for Rpg {}
impl sealed::Sealed for Abc {}
impl sealed::Sealed for Luh {}

impl JointConvention for Raw {
    const NAME: &'static str = "raw";
}
impl Convention for Raw {
    const ZERO_AT_CANDLE: bool = false;
    const REVERSED: [bool; JOINT_COUNT] = [false; JOINT_COUNT];
}
impl JointConvention for Store {
    const NAME: &'static str = "store";
}
impl Convention for Store {
    const ZERO_AT_CANDLE: bool = true;
    const REVERSED: [bool; JOINT_COUNT] = [false; JOINT_COUNT];
}
impl JointConvention for Rpg {
    const NAME: &'static str = "rpg";
}
impl Convention for Rpg {
    const ZERO_AT_CANDLE: bool = true;
    const REVERSED: [bool; JOINT_COUNT] = [false, false, true, false, false];
}
impl JointConvention for Abc {
    const NAME: &'static str = "abc";
}
impl Convention for Abc {
    const ZERO_AT_CANDLE: bool = true;
    const REVERSED: [bool; JOINT_COUNT] = [false, false, false, false, true];
}
impl JointConvention for Luh {
    const NAME: &'static str = "luh";
}
impl Convention for Luh {
    const ZERO_AT_CANDLE: bool = true;
    const REVERSED: [bool; JOINT_COUNT] = [false; JOINT_COUNT];
}
impl CandleZero for Store {}
impl CandleZero for Rpg {}
impl CandleZero for Abc {}
impl CandleZero for Luh {}

/// `x` in `C`'s direction for joint `j`, given `x` in raw's direction (its own inverse).
#[inline]
fn directed<C: Convention>(j: usize, x: f64) -> f64 {
    if C::REVERSED[j] { -x } else { x }
}

/// A raw angle of joint `j` as an angle in `C`.
#[inline]
fn angle_from_raw<C: Convention>(j: usize, raw: f64, c: &[f64; JOINT_COUNT]) -> f64 {
    if C::ZERO_AT_CANDLE {
        directed::<C>(j, raw - c[j])
    } else {
        raw
    }
}

/// An angle of joint `j` in `C` as a raw angle.
#[inline]
fn angle_to_raw<C: Convention>(j: usize, q: f64, c: &[f64; JOINT_COUNT]) -> f64 {
    if C::ZERO_AT_CANDLE {
        c[j] + directed::<C>(j, q)
    } else {
        q
    }
}

/// An angle of joint `j` in `C` as an angle in `D`. Between two candle conventions the
/// offsets cancel and only the direction changes, which is exact.
#[inline]
fn convert_angle<C: Convention, D: Convention>(j: usize, q: f64, c: &[f64; JOINT_COUNT]) -> f64 {
    if C::ZERO_AT_CANDLE && D::ZERO_AT_CANDLE {
        directed::<D>(j, directed::<C>(j, q))
    } else {
        angle_from_raw::<D>(j, angle_to_raw::<C>(j, q, c), c)
    }
}

// ---------------------------------------------------------------------------------------
// Quantities
// ---------------------------------------------------------------------------------------

// The quantity markers are the engines' (`dynamics::joint_space`): one set for every
// joint vector of the crate.

// ---------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------

/// Which limit a joint value crossed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Bound {
    /// Below the lower limit.
    Lower,
    /// Above the upper limit.
    Upper,
}

impl fmt::Display for Bound {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Bound::Lower => "below the lower limit",
            Bound::Upper => "above the upper limit",
        })
    }
}

/// One joint outside its limits: which joint, where it is, which limit and by how much.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LimitViolation {
    /// The joint.
    pub joint: ArmJoint,
    /// The convention the value and the limits are in ([`JointConvention::NAME`]).
    pub convention: &'static str,
    /// The joint's angle (rad).
    pub value: f64,
    /// The lower limit (rad).
    pub lower: f64,
    /// The upper limit (rad).
    pub upper: f64,
    /// The limit it crossed.
    pub bound: Bound,
    /// How far past the limit it is (rad, > 0).
    pub by: f64,
}

impl fmt::Display for LimitViolation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} {} angle {:.6} rad is {} by {:.6} rad (range {:.6} … {:.6} rad)",
            self.joint, self.convention, self.value, self.bound, self.by, self.lower, self.upper
        )
    }
}

/// Why a joint vector, an offset set or a limit set was refused. Every variant names
/// the joint.
#[derive(Clone, Copy, Debug, PartialEq, Error)]
#[non_exhaustive]
pub enum AngleError {
    /// A value is NaN or infinite.
    #[error("{joint} {convention} {quantity} is {value}: joint values must be finite")]
    NotFinite {
        /// The first joint (in J1…J5 order) whose value is not finite.
        joint: ArmJoint,
        /// What the value is (`angle`, `velocity`, `torque`, `candle offset`, `limit`).
        quantity: &'static str,
        /// The convention ([`JointConvention::NAME`]), or `raw` for candle offsets.
        convention: &'static str,
        /// The value.
        value: f64,
    },
    /// A lower limit above its upper limit.
    #[error("{joint} {convention} limits are inverted: lower {lower} > upper {upper}")]
    InvertedLimits {
        /// The joint.
        joint: ArmJoint,
        /// The convention ([`JointConvention::NAME`]).
        convention: &'static str,
        /// The lower limit.
        lower: f64,
        /// The upper limit.
        upper: f64,
    },
    /// A joint outside its limits.
    #[error("{0}")]
    OutOfRange(LimitViolation),
    /// Values for another number of joints than the arm's five.
    #[error("{got} joint values for the arm's 5 joints")]
    Count {
        /// How many were given.
        got: usize,
    },
}

/// The first non-finite entry of `values`, as an error.
fn check_finite(
    values: &[f64; JOINT_COUNT],
    quantity: &'static str,
    convention: &'static str,
) -> Result<(), AngleError> {
    match ArmJoint::ALL
        .iter()
        .find(|j| !values[j.index()].is_finite())
    {
        Some(&joint) => Err(AngleError::NotFinite {
            joint,
            quantity,
            convention,
            value: values[joint.index()],
        }),
        None => Ok(()),
    }
}

// ---------------------------------------------------------------------------------------
// Candle offsets
// ---------------------------------------------------------------------------------------

/// Where a [`CandleOffsets`] value comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum OffsetSource {
    /// The quick reference (docs/youbot.md §"Quick reference"), (169, 65, −146, 102.5, 167.5)°; the same as
    /// Sven Schneider's IK offsets \[S14\]. The default.
    QuickReference,
    /// rpg/Keiser `joint_offsets` \[S6\] and keiserb `Grav_comp.ods` \[S7\].
    Rpg,
    /// jeyaprakash `youbotOffset` \[S4\] (J5 = 165°).
    Jeyaprakash,
    /// LUH `JOINT_OFFSETS`, negated \[S11\] (J5 = 172°).
    Luh,
    /// Implied by the youbot_description joint `rpy` values \[S1\] (J1 = 170°).
    UrdfImplied,
    /// Given by the caller ([`CandleOffsets::try_new`]).
    Custom,
}

impl fmt::Display for OffsetSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            OffsetSource::QuickReference => "quick reference (S14)",
            OffsetSource::Rpg => "rpg/Keiser joint_offsets (S6, S7)",
            OffsetSource::Jeyaprakash => "jeyaprakash youbotOffset (S4)",
            OffsetSource::Luh => "LUH JOINT_OFFSETS (S11)",
            OffsetSource::UrdfImplied => "URDF-implied (S1)",
            OffsetSource::Custom => "custom",
        })
    }
}

/// The candle offsets `c`: the **raw** angles of the candle pose (arm straight up), one
/// per joint. Every conversion between [`Raw`] and a candle convention goes through one
/// of these; the choice of set is explicit (the sources disagree by up to 1° on J1 and
/// 7° on J5, docs/youbot.md §"Candle offsets").
///
/// ```
/// use semdyn::youbot::{CandleOffsets, OffsetSource, RawAngles};
///
/// let c = CandleOffsets::default();
/// assert_eq!(c.source(), OffsetSource::QuickReference);
/// assert_eq!(c, CandleOffsets::quick_reference());
/// // 169° in rad, rounded to 6 decimals.
/// assert!((c.as_array()[0] - 2.949606).abs() < 5e-7);
///
/// // The raw candle pose is the offsets themselves; in store angles it is zero.
/// let candle: RawAngles = c.raw_candle();
/// assert_eq!(candle.to_store(&c).into_array(), [0.0; 5]);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CandleOffsets {
    raw: [f64; JOINT_COUNT],
    source: OffsetSource,
}

impl CandleOffsets {
    /// The quick reference (docs/youbot.md §"Quick reference"): (169, 65, −146, 102.5, 167.5)°
    /// converted exactly, printed there as (2.949606, 1.134464, −2.548181, 1.788962, 2.923426) rad. These
    /// are also Sven Schneider's IK offsets \[S14\]. The [`Default`].
    pub const fn quick_reference() -> Self {
        Self {
            raw: [deg(169.0), deg(65.0), deg(-146.0), deg(102.5), deg(167.5)],
            source: OffsetSource::QuickReference,
        }
    }

    /// rpg/Keiser `joint_offsets` \[S6\], the same numbers as keiserb's `Grav_comp.ods`
    /// \[S7\]: (2.9496, 1.1344, −2.5481, 1.7889, 2.9234) rad (four decimals, truncated).
    pub const fn rpg() -> Self {
        Self {
            raw: [2.9496, 1.1344, -2.5481, 1.7889, 2.9234],
            source: OffsetSource::Rpg,
        }
    }

    /// jeyaprakash `youbotOffset` \[S4\]: (2.949606436, 1.134464014, −2.548180708,
    /// 1.788962483, 2.879793266) rad, i.e. the quick reference except **J5 = 165°**.
    pub const fn jeyaprakash() -> Self {
        Self {
            raw: [
                2.949606436,
                1.134464014,
                -2.548180708,
                1.788962483,
                2.879793266,
            ],
            source: OffsetSource::Jeyaprakash,
        }
    }

    /// LUH `JOINT_OFFSETS` negated \[S11\]: (2.949606436, 1.1344673702, −2.5481772173,
    /// 1.7889600251, 3.0019466477) rad (**J5 = 172°**). LUH's own `JOINT_OFFSETS` are the
    /// negatives of these.
    pub const fn luh() -> Self {
        Self {
            raw: [
                2.949606436,
                1.1344673702,
                -2.5481772173,
                1.7889600251,
                3.0019466477,
            ],
            source: OffsetSource::Luh,
        }
    }

    /// Implied by the youbot_description joint `rpy` values \[S1\]:
    /// (**170**, 65, −146, 102.5, 167.5)°. J1 differs from every driver's 169°
    /// (docs/youbot.md §"Differences between the URDF and the store chain"); this set makes the
    /// URDF and store frames rigidly related.
    pub const fn urdf_implied() -> Self {
        Self {
            raw: [deg(170.0), deg(65.0), deg(-146.0), deg(102.5), deg(167.5)],
            source: OffsetSource::UrdfImplied,
        }
    }

    /// A caller's own set: the raw angles (rad) of the candle pose, J1…J5. Refuses NaN
    /// and infinities, naming the joint.
    ///
    /// ```
    /// use semdyn::youbot::{AngleError, CandleOffsets, ArmJoint};
    ///
    /// let c = CandleOffsets::try_new([2.95, 1.13, -2.55, 1.79, 2.92])?;
    /// assert_eq!(c.get(ArmJoint::J5), 2.92);
    /// let bad = CandleOffsets::try_new([2.95, 1.13, f64::NAN, 1.79, 2.92]);
    /// assert!(matches!(bad, Err(AngleError::NotFinite { joint: ArmJoint::J3, .. })));
    /// # Ok::<(), AngleError>(())
    /// ```
    pub fn try_new(raw: [f64; JOINT_COUNT]) -> Result<Self, AngleError> {
        check_finite(&raw, "candle offset", Raw::NAME)?;
        Ok(Self {
            raw,
            source: OffsetSource::Custom,
        })
    }

    /// Where this set comes from.
    pub const fn source(&self) -> OffsetSource {
        self.source
    }

    /// The offsets (raw candle angles, rad), J1…J5.
    pub const fn as_array(&self) -> &[f64; JOINT_COUNT] {
        &self.raw
    }

    /// The offset of one joint (rad).
    pub const fn get(&self, joint: ArmJoint) -> f64 {
        self.raw[joint.index()]
    }

    /// The candle pose in raw angles: the offsets themselves.
    pub const fn raw_candle(&self) -> RawAngles {
        JointVector::from_finite(self.raw)
    }
}

impl Default for CandleOffsets {
    /// The quick reference ([`CandleOffsets::quick_reference`]).
    fn default() -> Self {
        Self::quick_reference()
    }
}

// ---------------------------------------------------------------------------------------
// Joint vectors
// ---------------------------------------------------------------------------------------

/// Five joint values (J1…J5) of quantity `Q` in convention `C`; always finite.
///
/// The convention is part of the type, so an angle in one convention cannot be used
/// where another is expected; conversions are explicit and angle conversions take the
/// [`CandleOffsets`] they use. Use the aliases: [`RawAngles`], [`StoreAngles`],
/// [`RpgAngles`], [`AbcAngles`], [`LuhAngles`], and [`JointAngles<C>`],
/// [`JointVelocities<C>`], [`JointAccelerations<C>`], [`JointTorques<C>`].
///
/// ```
/// use semdyn::youbot::{AngleError, CandleOffsets, RawAngles, StoreAngles};
///
/// let c = CandleOffsets::default();
/// let raw = RawAngles::try_new([1.0, 0.5, -1.0, 0.2, 3.0])?;
/// let q: StoreAngles = raw.to_store(&c);
/// assert!((q.as_array()[0] - (1.0 - c.as_array()[0])).abs() < 1e-15);
/// assert!((q.to_raw(&c).as_array()[4] - 3.0).abs() < 1e-15);
/// # Ok::<(), AngleError>(())
/// ```
///
/// A raw angle is not a store angle:
///
/// ```compile_fail
/// use semdyn::youbot::{RawAngles, StoreAngles};
///
/// let q: StoreAngles = RawAngles::folded(); // mismatched types
/// ```
///
/// nor an angle a torque:
///
/// ```compile_fail
/// use semdyn::youbot::{JointTorques, RawAngles, Raw};
///
/// let tau: JointTorques<Raw> = RawAngles::folded(); // mismatched types
/// ```
pub struct JointVector<C: Convention, Q: JointQuantity> {
    values: [f64; JOINT_COUNT],
    tags: PhantomData<(C, Q)>,
}

/// Joint angles (rad) in convention `C`.
pub type JointAngles<C> = JointVector<C, JointPosition>;
/// Joint velocities (rad/s) in convention `C`.
pub type JointVelocities<C> = JointVector<C, JointVelocity>;
/// Joint accelerations (rad/s²) in convention `C`.
pub type JointAccelerations<C> = JointVector<C, JointAcceleration>;
/// Joint torques (N·m) in convention `C`.
pub type JointTorques<C> = JointVector<C, JointTorque>;

/// Raw / driver angles ([`Raw`]).
pub type RawAngles = JointAngles<Raw>;
/// Store / candle angles ([`Store`]): the `q` of the youBot-store model.
pub type StoreAngles = JointAngles<Store>;
/// Keiser / rpg "torque" angles ([`Rpg`]).
pub type RpgAngles = JointAngles<Rpg>;
/// ABC driver angles ([`Abc`]).
pub type AbcAngles = JointAngles<Abc>;
/// LUH angles ([`Luh`]).
pub type LuhAngles = JointAngles<Luh>;

impl<C: Convention, Q: JointQuantity> Clone for JointVector<C, Q> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C: Convention, Q: JointQuantity> Copy for JointVector<C, Q> {}
impl<C: Convention, Q: JointQuantity> PartialEq for JointVector<C, Q> {
    fn eq(&self, other: &Self) -> bool {
        self.values == other.values
    }
}

impl<C: Convention, Q: JointQuantity> fmt::Debug for JointVector<C, Q> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "JointVector<{}, {}>{:?}", C::NAME, Q::NAME, self.values)
    }
}

impl<C: Convention, Q: JointQuantity> Index<ArmJoint> for JointVector<C, Q> {
    type Output = f64;
    fn index(&self, joint: ArmJoint) -> &f64 {
        &self.values[joint.index()]
    }
}

impl<C: Convention, Q: JointQuantity> From<JointVector<C, Q>> for [f64; JOINT_COUNT] {
    fn from(v: JointVector<C, Q>) -> Self {
        v.values
    }
}

impl<C: Convention, Q: JointQuantity> TryFrom<[f64; JOINT_COUNT]> for JointVector<C, Q> {
    type Error = AngleError;
    fn try_from(values: [f64; JOINT_COUNT]) -> Result<Self, AngleError> {
        Self::try_new(values)
    }
}

impl<C: Convention, Q: JointQuantity> JointVector<C, Q> {
    /// Wraps values known to be finite (internal).
    pub(crate) const fn from_finite(values: [f64; JOINT_COUNT]) -> Self {
        Self {
            values,
            tags: PhantomData,
        }
    }

    /// Five values (J1…J5, in [`Q::UNIT`](JointQuantity::UNIT)) in convention `C`. Refuses
    /// NaN and infinities with [`AngleError::NotFinite`] naming the first such joint.
    ///
    /// ```
    /// use semdyn::youbot::{AngleError, ArmJoint, RawAngles};
    ///
    /// let err = RawAngles::try_new([0.0, 0.0, 0.0, f64::INFINITY, 0.0]).unwrap_err();
    /// assert!(matches!(err, AngleError::NotFinite { joint: ArmJoint::J4, .. }));
    /// assert_eq!(err.to_string(), "J4 raw angle is inf: joint values must be finite");
    /// ```
    pub fn try_new(values: [f64; JOINT_COUNT]) -> Result<Self, AngleError> {
        check_finite(&values, Q::NAME, C::NAME)?;
        Ok(Self::from_finite(values))
    }

    /// The values, J1…J5.
    pub const fn as_array(&self) -> &[f64; JOINT_COUNT] {
        &self.values
    }

    /// The values, J1…J5, by value.
    pub const fn into_array(self) -> [f64; JOINT_COUNT] {
        self.values
    }

    /// The values as the engines take them, with the same convention and quantity.
    ///
    /// ```
    /// use semdyn::dynamics::{DynamicsEngine, JointSlice, TypedEngine};
    /// use semdyn::youbot::{JointTorques, Store, StoreAngles};
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store.toml");
    /// let engine = TypedEngine::new(&semdyn::formats::read(std::path::Path::new(path), None)?);
    /// let mut ws = engine.workspace();
    /// let q = StoreAngles::try_new([0.0, 0.3, -0.5, 0.2, 0.0])?;
    /// // Store angles in, store torques out: the convention goes through the engine.
    /// let g = JointTorques::<Store>::try_from_slice(engine.gravity_in(&mut ws, q.as_slice())?)?;
    /// // The trait takes the model's own angles, which for this model are the store's.
    /// let untyped = engine.gravity(JointSlice::positions(q.as_array()))?;
    /// assert!(g.as_array().iter().zip(untyped.iter()).all(|(a, b)| a == b));
    /// // The same physical torque in the driver's direction.
    /// assert_eq!(g.to_raw().as_array()[2], g.as_array()[2]);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn as_slice(&self) -> JointSlice<'_, C, Q> {
        JointSlice::assume(&self.values)
    }

    /// Five values from an engine's result (or any [`JointSlice`]) of the same
    /// convention and quantity. Refuses another length with [`AngleError::Count`] and a
    /// value that is not finite like [`try_new`](Self::try_new).
    pub fn try_from_slice(values: JointSlice<'_, C, Q>) -> Result<Self, AngleError> {
        let values: [f64; JOINT_COUNT] = values
            .as_slice()
            .try_into()
            .map_err(|_| AngleError::Count { got: values.len() })?;
        Self::try_new(values)
    }

    /// The value of one joint.
    pub const fn get(&self, joint: ArmJoint) -> f64 {
        self.values[joint.index()]
    }
}

impl<C: Convention, Q: Directional> JointVector<C, Q> {
    /// All zero (zero is the same in every convention for a directional quantity).
    pub const fn zero() -> Self {
        Self::from_finite([0.0; JOINT_COUNT])
    }

    /// The same physical velocity, acceleration or torque in convention `D`: each
    /// joint's value is negated where exactly one of `C`, `D` reverses that joint. No
    /// offsets are involved, and the result is exact.
    ///
    /// ```
    /// use semdyn::youbot::{JointTorques, Raw, Rpg, Abc, AngleError};
    ///
    /// // rpg computes J3 torques in its own (reversed) direction ...
    /// let tau = JointTorques::<Rpg>::try_new([1.0, 2.0, 3.0, 4.0, 5.0])?;
    /// // ... and negates them before sending them to the driver.
    /// assert_eq!(tau.convert::<Raw>().into_array(), [1.0, 2.0, -3.0, 4.0, 5.0]);
    /// // rpg → ABC: J3 back, J5 over.
    /// assert_eq!(tau.convert::<Abc>().into_array(), [1.0, 2.0, -3.0, 4.0, -5.0]);
    /// # Ok::<(), AngleError>(())
    /// ```
    pub fn convert<D: Convention>(&self) -> JointVector<D, Q> {
        JointVector::from_finite(core::array::from_fn(|j| {
            directed::<D>(j, directed::<C>(j, self.values[j]))
        }))
    }

    /// In the [`Raw`] direction ([`convert`](Self::convert)).
    pub fn to_raw(&self) -> JointVector<Raw, Q> {
        self.convert()
    }

    /// In the [`Store`] direction ([`convert`](Self::convert)).
    pub fn to_store(&self) -> JointVector<Store, Q> {
        self.convert()
    }

    /// In the [`Rpg`] direction (J3 reversed from raw; [`convert`](Self::convert)).
    pub fn to_rpg(&self) -> JointVector<Rpg, Q> {
        self.convert()
    }

    /// In the [`Abc`] direction (J5 reversed from raw; [`convert`](Self::convert)).
    pub fn to_abc(&self) -> JointVector<Abc, Q> {
        self.convert()
    }

    /// In the [`Luh`] direction ([`convert`](Self::convert)).
    pub fn to_luh(&self) -> JointVector<Luh, Q> {
        self.convert()
    }
}

impl<C: Convention> JointAngles<C> {
    /// Angles given in degrees (J1…J5); refuses NaN and infinities like
    /// [`try_new`](Self::try_new).
    ///
    /// ```
    /// use semdyn::youbot::{AngleError, StoreAngles};
    ///
    /// let q = StoreAngles::try_from_degrees([90.0, 0.0, 0.0, 0.0, -45.0])?;
    /// assert!((q.as_array()[0] - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
    /// # Ok::<(), AngleError>(())
    /// ```
    pub fn try_from_degrees(degrees: [f64; JOINT_COUNT]) -> Result<Self, AngleError> {
        Self::try_new(degrees.map(f64::to_radians))
    }

    /// The angles in degrees, J1…J5.
    pub fn to_degrees(&self) -> [f64; JOINT_COUNT] {
        self.values.map(f64::to_degrees)
    }

    /// The same pose in convention `D`, using the candle offsets `offsets`:
    /// `q_D = s_D·(q_raw − c)` for a candle convention, `q_raw = c + s_C·q_C` back
    /// (`s = ±1` per joint, [`Convention::REVERSED`]).
    ///
    /// Between two candle conventions the offsets cancel: only the directions change,
    /// exactly. To move between sources that use *different* offset sets, go through raw
    /// explicitly: `q.to_raw(&theirs).to_store(&ours)`.
    ///
    /// ```
    /// use semdyn::youbot::{Abc, CandleOffsets, RawAngles, Rpg};
    ///
    /// let c = CandleOffsets::rpg();
    /// let q = RawAngles::folded().convert::<Rpg>(&c);
    /// // q_t3 = c3 − q_raw3 = c3: J3 is flipped; the others are q_raw − c = −c.
    /// assert_eq!(q.as_array()[2], -2.5481);
    /// assert_eq!(q.as_array()[0], -2.9496);
    /// // ABC flips J5 instead.
    /// let a = q.convert::<Abc>(&c);
    /// assert_eq!(a.as_array()[2], 2.5481);
    /// assert_eq!(a.as_array()[4], 2.9234);
    /// ```
    pub fn convert<D: Convention>(&self, offsets: &CandleOffsets) -> JointAngles<D> {
        JointVector::from_finite(core::array::from_fn(|j| {
            convert_angle::<C, D>(j, self.values[j], &offsets.raw)
        }))
    }

    /// As [`Raw`] angles ([`convert`](Self::convert)).
    pub fn to_raw(&self, offsets: &CandleOffsets) -> RawAngles {
        self.convert(offsets)
    }

    /// As [`Store`] angles, the store model's `q` ([`convert`](Self::convert)).
    ///
    /// ```
    /// use semdyn::youbot::{CandleOffsets, RawAngles};
    ///
    /// let c = CandleOffsets::default();
    /// // The folded pose in store angles is −c on every joint (J5 included, see the
    /// // J5 sign rule in the module docs).
    /// let q = RawAngles::folded().to_store(&c);
    /// assert_eq!(q.into_array(), c.as_array().map(|x| -x));
    /// ```
    pub fn to_store(&self, offsets: &CandleOffsets) -> StoreAngles {
        self.convert(offsets)
    }

    /// As [`Rpg`] angles ([`convert`](Self::convert)).
    pub fn to_rpg(&self, offsets: &CandleOffsets) -> RpgAngles {
        self.convert(offsets)
    }

    /// As [`Abc`] angles ([`convert`](Self::convert)).
    pub fn to_abc(&self, offsets: &CandleOffsets) -> AbcAngles {
        self.convert(offsets)
    }

    /// As [`Luh`] angles ([`convert`](Self::convert)); pass [`CandleOffsets::luh`] to
    /// reproduce luh_youbot_os numbers.
    pub fn to_luh(&self, offsets: &CandleOffsets) -> LuhAngles {
        self.convert(offsets)
    }

    /// `Ok` if every joint is within `limits` (inclusive); otherwise
    /// [`AngleError::OutOfRange`] for the first joint (J1…J5 order) that is not, with
    /// the limit it crossed and by how much. [`JointLimits::violations`] lists all.
    ///
    /// ```
    /// use semdyn::youbot::{AngleError, Bound, ArmJoint, JointLimits, RawAngles};
    ///
    /// let limits = JointLimits::urdf();
    /// assert!(RawAngles::folded().within_limits(&limits).is_ok());
    ///
    /// let q = RawAngles::try_new([1.0, 1.0, 0.25, 1.0, 1.0])?; // J3 must be ≤ 0
    /// match q.within_limits(&limits) {
    ///     Err(AngleError::OutOfRange(v)) => {
    ///         assert_eq!(v.joint, ArmJoint::J3);
    ///         assert_eq!(v.bound, Bound::Upper);
    ///         assert_eq!(v.by, 0.25);
    ///     }
    ///     other => panic!("{other:?}"),
    /// }
    /// # Ok::<(), AngleError>(())
    /// ```
    pub fn within_limits(&self, limits: &JointLimits<C>) -> Result<(), AngleError> {
        match limits.violations(self).next() {
            Some(v) => Err(AngleError::OutOfRange(v)),
            None => Ok(()),
        }
    }
}

impl RawAngles {
    /// The folded / home pose: every joint at its calibration stop, raw angle 0.
    pub const fn folded() -> Self {
        Self::from_finite([0.0; JOINT_COUNT])
    }

    /// The candle pose (arm straight up) in raw angles: the offsets themselves
    /// ([`CandleOffsets::raw_candle`]).
    pub const fn candle(offsets: &CandleOffsets) -> Self {
        offsets.raw_candle()
    }
}

impl<C: CandleZero> JointAngles<C> {
    /// The candle pose (arm straight up): zero on every joint.
    ///
    /// ```
    /// use semdyn::youbot::{CandleOffsets, RawAngles, StoreAngles};
    ///
    /// let c = CandleOffsets::jeyaprakash();
    /// assert_eq!(StoreAngles::candle().to_raw(&c), RawAngles::candle(&c));
    /// ```
    pub const fn candle() -> Self {
        Self::from_finite([0.0; JOINT_COUNT])
    }
}

// ---------------------------------------------------------------------------------------
// Limits
// ---------------------------------------------------------------------------------------

/// Angle limits (rad, inclusive) per joint in convention `C`.
///
/// ```
/// use semdyn::youbot::{CandleOffsets, JointLimits, Store};
///
/// // The URDF raw range, moved to store angles with the default offsets, is the store range.
/// let store = JointLimits::urdf().convert::<Store>(&CandleOffsets::default());
/// let table = JointLimits::store();
/// for j in 0..5 {
///     assert!((store.lower()[j] - table.lower()[j]).abs() < 1e-6);
///     assert!((store.upper()[j] - table.upper()[j]).abs() < 1e-6);
/// }
/// ```
pub struct JointLimits<C: Convention> {
    lower: [f64; JOINT_COUNT],
    upper: [f64; JOINT_COUNT],
    convention: PhantomData<C>,
}

impl<C: Convention> Clone for JointLimits<C> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<C: Convention> Copy for JointLimits<C> {}
impl<C: Convention> PartialEq for JointLimits<C> {
    fn eq(&self, other: &Self) -> bool {
        self.lower == other.lower && self.upper == other.upper
    }
}
impl<C: Convention> fmt::Debug for JointLimits<C> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("JointLimits")
            .field("convention", &C::NAME)
            .field("lower", &self.lower)
            .field("upper", &self.upper)
            .finish()
    }
}

impl<C: Convention> JointLimits<C> {
    const fn from_finite(lower: [f64; JOINT_COUNT], upper: [f64; JOINT_COUNT]) -> Self {
        Self {
            lower,
            upper,
            convention: PhantomData,
        }
    }

    /// Limits from lower and upper bounds (rad). Refuses NaN and infinities
    /// ([`AngleError::NotFinite`]) and a lower bound above its upper bound
    /// ([`AngleError::InvertedLimits`]), naming the joint.
    ///
    /// ```
    /// use semdyn::youbot::{AngleError, ArmJoint, JointLimits, Store};
    ///
    /// let err = JointLimits::<Store>::try_new([-1.0; 5], [1.0, 1.0, 1.0, -2.0, 1.0]);
    /// assert!(matches!(err, Err(AngleError::InvertedLimits { joint: ArmJoint::J4, .. })));
    /// ```
    pub fn try_new(
        lower: [f64; JOINT_COUNT],
        upper: [f64; JOINT_COUNT],
    ) -> Result<Self, AngleError> {
        check_finite(&lower, "limit", C::NAME)?;
        check_finite(&upper, "limit", C::NAME)?;
        if let Some(&joint) = ArmJoint::ALL
            .iter()
            .find(|j| lower[j.index()] > upper[j.index()])
        {
            return Err(AngleError::InvertedLimits {
                joint,
                convention: C::NAME,
                lower: lower[joint.index()],
                upper: upper[joint.index()],
            });
        }
        Ok(Self::from_finite(lower, upper))
    }

    /// The lower limits, J1…J5 (rad).
    pub const fn lower(&self) -> &[f64; JOINT_COUNT] {
        &self.lower
    }

    /// The upper limits, J1…J5 (rad).
    pub const fn upper(&self) -> &[f64; JOINT_COUNT] {
        &self.upper
    }

    /// `true` when every joint of `angles` is within the limits.
    pub fn contains(&self, angles: &JointAngles<C>) -> bool {
        self.violations(angles).next().is_none()
    }

    /// Every joint of `angles` outside the limits, J1…J5 order.
    pub fn violations<'a>(
        &'a self,
        angles: &'a JointAngles<C>,
    ) -> impl Iterator<Item = LimitViolation> + 'a {
        ArmJoint::ALL.into_iter().filter_map(move |joint| {
            let j = joint.index();
            let (value, lower, upper) = (angles.values[j], self.lower[j], self.upper[j]);
            let (bound, by) = if value < lower {
                (Bound::Lower, lower - value)
            } else if value > upper {
                (Bound::Upper, value - upper)
            } else {
                return None;
            };
            Some(LimitViolation {
                joint,
                convention: C::NAME,
                value,
                lower,
                upper,
                bound,
                by,
            })
        })
    }

    /// The same limits in convention `D`: both bounds are converted as angles with
    /// `offsets`, and swapped on the joints whose direction `D` reverses relative to `C`.
    ///
    /// ```
    /// use semdyn::youbot::{Abc, CandleOffsets, JointLimits};
    ///
    /// let abc = JointLimits::store().convert::<Abc>(&CandleOffsets::default());
    /// // Symmetric J5 range: the ABC flip leaves it as it is.
    /// assert_eq!(abc.lower()[4], -abc.upper()[4]);
    /// ```
    pub fn convert<D: Convention>(&self, offsets: &CandleOffsets) -> JointLimits<D> {
        let c = &offsets.raw;
        let a: [f64; JOINT_COUNT] =
            core::array::from_fn(|j| convert_angle::<C, D>(j, self.lower[j], c));
        let b: [f64; JOINT_COUNT] =
            core::array::from_fn(|j| convert_angle::<C, D>(j, self.upper[j], c));
        JointLimits::from_finite(
            core::array::from_fn(|j| a[j].min(b[j])),
            core::array::from_fn(|j| a[j].max(b[j])),
        )
    }
}

impl JointLimits<Raw> {
    /// The youbot_description hard limits in raw angles \[S1\] (docs/youbot.md §"Joint limits"): J1 0…5.899213,
    /// J2 0…2.705260, J3 −5.183628…0, J4 0…3.577925, J5 0…5.846853 rad. (The URDF soft
    /// limits are these shrunk by 0.01 rad; youbot_driver's software limits sit 1000
    /// ticks inside, 5000 on J5.)
    pub const fn urdf() -> Self {
        Self::from_finite(
            [0.0, 0.0, -5.183628, 0.0, 0.0],
            [5.899213, 2.705260, 0.0, 3.577925, 5.846853],
        )
    }
}

impl JointLimits<Store> {
    /// The store range in store angles (docs/youbot.md §"Joint limits"): −169…169, −65…90, −151…146,
    /// −102.5…102.5, −167.5…167.5 degrees. J5 ±167.5° matches the URDF and rpg \[S1, S6\].
    pub const fn store() -> Self {
        Self::from_finite(
            [
                deg(-169.0),
                deg(-65.0),
                deg(-151.0),
                deg(-102.5),
                deg(-167.5),
            ],
            [deg(169.0), deg(90.0), deg(146.0), deg(102.5), deg(167.5)],
        )
    }

    /// As [`store`](Self::store) with the narrower **J5 ±165°** of the a2s 2023 URDF
    /// \[S3b\], jeyaprakash \[S4\] and the Arn-O spec \[S13\]
    /// (docs/youbot.md §"Differences between the URDF and the store chain", item 5).
    pub const fn store_j5_165() -> Self {
        Self::from_finite(
            [
                deg(-169.0),
                deg(-65.0),
                deg(-151.0),
                deg(-102.5),
                deg(-165.0),
            ],
            [deg(169.0), deg(90.0), deg(146.0), deg(102.5), deg(165.0)],
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ALL_OFFSETS: [CandleOffsets; 5] = [
        CandleOffsets::quick_reference(),
        CandleOffsets::rpg(),
        CandleOffsets::jeyaprakash(),
        CandleOffsets::luh(),
        CandleOffsets::urdf_implied(),
    ];

    #[test]
    fn quick_reference_matches_the_printed_radians() {
        let printed = [2.949606, 1.134464, -2.548181, 1.788962, 2.923426];
        let c = CandleOffsets::default();
        for (j, (x, p)) in c.raw.iter().zip(printed).enumerate() {
            assert!((x - p).abs() < 5e-7, "J{}", j + 1);
        }
        // jeyaprakash's nine digits are the same degrees, except J5 = 165°.
        let jey = CandleOffsets::jeyaprakash();
        for (j, (x, y)) in jey.raw.iter().zip(c.raw).take(4).enumerate() {
            assert!((x - y).abs() < 1e-9, "J{}", j + 1);
        }
        assert!((jey.raw[4] - deg(165.0)).abs() < 1e-9);
        assert!((CandleOffsets::luh().raw[4] - deg(172.0)).abs() < 1e-3);
        assert!((CandleOffsets::urdf_implied().raw[0] - 2.96706).abs() < 1e-5);
    }

    #[test]
    fn raw_candle_is_zero_in_every_candle_convention() {
        for c in ALL_OFFSETS {
            let raw = c.raw_candle();
            assert_eq!(raw.to_store(&c).values, [0.0; 5], "{}", c.source());
            assert_eq!(raw.to_rpg(&c).values, [0.0; 5]);
            assert_eq!(raw.to_abc(&c).values, [0.0; 5]);
            assert_eq!(raw.to_luh(&c).values, [0.0; 5]);
        }
    }

    #[test]
    fn sign_table() {
        assert_eq!(Raw::REVERSED, [false; 5]);
        assert_eq!(Store::REVERSED, [false; 5]);
        assert_eq!(Luh::REVERSED, [false; 5]);
        assert_eq!(Rpg::REVERSED, [false, false, true, false, false]);
        assert_eq!(Abc::REVERSED, [false, false, false, false, true]);
        assert_eq!(
            [
                Raw::ZERO_AT_CANDLE,
                Store::ZERO_AT_CANDLE,
                Rpg::ZERO_AT_CANDLE
            ],
            [false, true, true]
        );
    }

    #[test]
    fn candle_to_candle_is_exact() {
        let q = StoreAngles::try_new([0.1, 0.2, 0.3, 0.4, 0.5]).unwrap();
        // Offsets do not matter between candle conventions.
        let a = q.to_abc(&CandleOffsets::rpg());
        let b = q.to_abc(&CandleOffsets::luh());
        assert_eq!(a, b);
        assert_eq!(a.values, [0.1, 0.2, 0.3, 0.4, -0.5]);
        assert_eq!(
            q.to_rpg(&CandleOffsets::rpg()).values,
            [0.1, 0.2, -0.3, 0.4, 0.5]
        );
        assert_eq!(a.to_store(&CandleOffsets::rpg()), q);
    }

    #[test]
    fn limit_conversion_swaps_reversed_joints() {
        let c = CandleOffsets::default();
        let rpg = JointLimits::urdf().convert::<Rpg>(&c);
        // raw J3 −297°…0 → store −151°…146° → rpg −146°…151°.
        assert!((rpg.lower[2] - deg(-146.0)).abs() < 1e-6);
        assert!((rpg.upper[2] - deg(151.0)).abs() < 1e-6);
        let back = rpg.convert::<Raw>(&c);
        for j in 0..5 {
            assert!((back.lower[j] - JointLimits::urdf().lower[j]).abs() < 1e-15);
            assert!((back.upper[j] - JointLimits::urdf().upper[j]).abs() < 1e-15);
        }
    }

    #[test]
    fn violation_message_names_the_joint() {
        let q = StoreAngles::try_from_degrees([0.0, 0.0, 0.0, 0.0, 166.0]).unwrap();
        assert!(q.within_limits(&JointLimits::store()).is_ok());
        let err = q.within_limits(&JointLimits::store_j5_165()).unwrap_err();
        let msg = err.to_string();
        assert!(msg.starts_with("J5 store angle"), "{msg}");
        assert!(msg.contains("above the upper limit by 0.017453"), "{msg}");
    }

    #[test]
    fn debug_names_convention_and_quantity() {
        let v = JointVelocities::<Abc>::zero();
        assert_eq!(
            format!("{v:?}"),
            "JointVector<abc, velocity>[0.0, 0.0, 0.0, 0.0, 0.0]"
        );
    }
}
