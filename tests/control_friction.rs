//! Friction compensation: algorithm 1's sign, algorithm 2's breakaway torque while
//! stuck and Coulomb torque once moving, the Coulomb-only and viscous options, the
//! youBot defaults equal to the emulated plant's, and typed errors.

use semdyn::control::GainsError;
use semdyn::control::friction::{Compensation, FrictionCompensation, direction};
use semdyn::sim::plant::Friction;
use semdyn::youbot::ArmJoint;

#[test]
fn the_sign_of_the_desired_velocity() {
    assert_eq!(direction(0.3), 1.0);
    assert_eq!(direction(-1e-9), -1.0);
    assert_eq!(direction(0.0), 0.0);
}

#[test]
fn breakaway_while_stuck_then_coulomb() {
    let f = FrictionCompensation::new(
        Compensation::Breakaway,
        &[1.0, 2.0],
        &[0.8, 1.6],
        None,
        0.02,
    )
    .unwrap();
    let mut tau = [0.0; 2];
    // Both stuck, asked to move either way.
    f.torque(&[0.5, -0.5], &[0.0, 0.01], &mut tau).unwrap();
    assert_eq!(tau, [1.0, -2.0]);
    // Moving: Coulomb, on the desired velocity's sign even when moving the other way.
    f.torque(&[0.5, -0.5], &[0.3, 0.3], &mut tau).unwrap();
    assert_eq!(tau, [0.8, -1.6]);
    // Asked to stay: nothing.
    f.torque(&[0.0, 0.0], &[0.3, 0.0], &mut tau).unwrap();
    assert_eq!(tau, [0.0, 0.0]);
    let c = FrictionCompensation::new(
        Compensation::Coulomb,
        &[1.0, 2.0],
        &[0.8, 1.6],
        Some(&[0.1, 0.2]),
        0.02,
    )
    .unwrap();
    c.torque(&[0.5, -1.0], &[0.0, 0.0], &mut tau).unwrap();
    assert!((tau[0] - 0.85).abs() < 1e-15 && (tau[1] + 1.8).abs() < 1e-15);
    let off =
        FrictionCompensation::new(Compensation::Off, &[1.0], &[0.8], Some(&[0.1]), 0.02).unwrap();
    let mut one = [7.0];
    off.torque(&[0.5], &[0.0], &mut one).unwrap();
    assert_eq!(one, [0.0]);
}

#[test]
fn the_youbot_defaults_are_the_emulated_plants() {
    let f = FrictionCompensation::youbot(Compensation::Breakaway, true);
    let (mut stuck, mut moving) = ([0.0; 5], [0.0; 5]);
    f.torque(&[1.0; 5], &[0.0; 5], &mut stuck).unwrap();
    f.torque(&[1.0; 5], &[1.0; 5], &mut moving).unwrap();
    for joint in ArmJoint::ALL {
        let p = Friction::arm(joint);
        let j = joint.index();
        assert_eq!(stuck[j], p.static_torque + p.viscous);
        assert_eq!(moving[j], p.coulomb + p.viscous);
    }
}

#[test]
fn bad_compensation_is_a_typed_error() {
    assert!(matches!(
        FrictionCompensation::new(Compensation::Breakaway, &[1.0], &[0.8, 0.8], None, 0.02),
        Err(GainsError::Length {
            expected: 1,
            found: 2
        })
    ));
    assert!(matches!(
        FrictionCompensation::new(Compensation::Breakaway, &[-1.0], &[0.8], None, 0.02),
        Err(GainsError::Gain {
            which: "breakaway",
            ..
        })
    ));
    assert!(matches!(
        FrictionCompensation::new(Compensation::Breakaway, &[1.0], &[0.8], None, f64::NAN),
        Err(GainsError::Limit { .. })
    ));
    let f = FrictionCompensation::youbot(Compensation::Coulomb, false);
    assert!(matches!(
        f.torque(&[0.0; 4], &[0.0; 5], &mut [0.0; 5]),
        Err(GainsError::Length {
            expected: 5,
            found: 4
        })
    ));
}
