//! What stops the control layer, each naming the joint and the values: limits that
//! cannot be enforced, a trip of the safety layer, the end of a controller's run.

use std::sync::Arc;

use crate::bus::BusError;
use crate::youbot::gravity::GravityError;

/// Limits that cannot be enforced.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum LimitsError {
    /// An empty or non-finite safe range.
    #[error("joint {joint}: the safe range [{lower}, {upper}] rad is empty or not finite")]
    Range {
        /// The joint.
        joint: usize,
        /// Its lower end.
        lower: f64,
        /// Its upper end.
        upper: f64,
    },
    /// A margin that is negative or not a number.
    #[error("the margin {margin} rad is not a non-negative number")]
    Margin {
        /// The margin.
        margin: f64,
    },
    /// A velocity or torque limit that is not a positive number.
    #[error("joint {joint}: the {what} limit {value} is not positive")]
    NotPositive {
        /// The joint.
        joint: usize,
        /// "velocity" or "torque".
        what: &'static str,
        /// The value.
        value: f64,
    },
}

/// Gains or limits a controller cannot run with.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum GainsError {
    /// A gain that is negative or not a number.
    #[error("joint {joint}: the gain {which} = {value} is not a finite number ≥ 0")]
    Gain {
        /// The joint (index among the controlled joints).
        joint: usize,
        /// Which gain (`position kp`, `velocity ki`, …).
        which: &'static str,
        /// The value.
        value: f64,
    },
    /// A limit or period that is not a positive number.
    #[error("joint {joint}: the {which} {value} is not a positive finite number")]
    Limit {
        /// The joint (0 for the period).
        joint: usize,
        /// Which (`velocity limit`, `torque limit`, `period`, `window`, `cut-off`).
        which: &'static str,
        /// The value.
        value: f64,
    },
    /// Slices of another length than the controlled joints.
    #[error("{found} values for {expected} controlled joints")]
    Length {
        /// The controlled joints.
        expected: usize,
        /// Given.
        found: usize,
    },
}

/// Why the layer tripped: which check, which joint, the values.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Trip {
    /// The controller stopped the arm ([`SafetyLayer::halt`](super::safety::SafetyLayer::halt)): it could not compute a
    /// command, and says why itself.
    #[error("the controller halted the arm")]
    Halted,
    /// The bus read a position or velocity that is not a number.
    #[error("joint {joint}: the {quantity} read is {value} (not finite)")]
    NonFiniteState {
        /// The joint.
        joint: usize,
        /// "position" or "velocity".
        quantity: &'static str,
        /// The value.
        value: f64,
    },
    /// A joint left its safe range.
    #[error(
        "joint {joint}: position {value:.4} rad outside the safe range [{lower:.4}, {upper:.4}] rad"
    )]
    Position {
        /// The joint.
        joint: usize,
        /// Its position.
        value: f64,
        /// The safe range's lower end.
        lower: f64,
        /// The safe range's upper end.
        upper: f64,
    },
    /// A joint turned faster than its limit.
    #[error("joint {joint}: velocity {value:.4} rad/s beyond the limit ±{limit:.4} rad/s")]
    Velocity {
        /// The joint.
        joint: usize,
        /// Its velocity.
        value: f64,
        /// The limit.
        limit: f64,
    },
    /// The bus reported a fault (it names the joint or device). Shared, so that the
    /// trip the layer keeps and the one it returns are one.
    #[error("bus: {0}")]
    Bus(#[source] Arc<BusError>),
}

/// What stopped a run before its end.
#[derive(Clone, Debug, thiserror::Error)]
#[non_exhaustive]
pub enum RunFault {
    /// The safety layer tripped (it then holds the arm at zero velocity).
    #[error(transparent)]
    Tripped(#[from] Trip),
    /// The controller could not compute a torque (the layer was then tripped).
    #[error("the controller: {0}")]
    Controller(#[from] GravityError),
}
