//! The youBot arm's published friction numbers (docs/youbot.md §"Friction"): the
//! breakaway torques of jeyaprakash's friction observer, its Coulomb torques at 0.8
//! of them applied on the sign of the desired velocity, the speed below which a joint
//! counts as stuck, and the viscous placeholder of the same author's Simbody
//! simulation. No source measured them; the emulated arm's plant and the friction
//! compensation both take these as their defaults, so that the two agree unless a
//! run varies one.

use super::joints::JOINT_COUNT;

/// Breakaway (static) torque per joint, J1…J5 (N·m).
pub const BREAKAWAY: [f64; JOINT_COUNT] = [1.260, 0.956, 0.486, 0.300, 0.177];

/// The Coulomb torque as a fraction of the breakaway torque.
pub const COULOMB_RATIO: f64 = 0.8;

/// Below this |q̇| (rad/s) a joint counts as stuck (the observer's code; the thesis
/// writes 0.01).
pub const STICK_VELOCITY: f64 = 0.02;

/// The viscous coefficient placeholder (N·m·s/rad), every joint.
pub const VISCOUS: f64 = 0.1;
