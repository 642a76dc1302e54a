//! The cascade PI: its sums per cycle and per second, its limits and anti-windup, and
//! a closed loop on a joint of known inertia reaching its set-point with no
//! steady-state error against a constant load.

use semdyn::control::GainsError;
use semdyn::control::cascade::{CascadePi, Integration, JointGains, PiGains};

fn one(kp: f64, ki: f64, vkp: f64, vki: f64, vlim: f64, tlim: f64) -> JointGains {
    JointGains {
        position: PiGains { kp, ki },
        velocity: PiGains { kp: vkp, ki: vki },
        velocity_limit: vlim,
        torque_limit: tlim,
    }
}

#[test]
fn the_sums_are_per_cycle_or_per_second() {
    let g = [one(2.0, 0.5, 1.0, 0.0, 100.0, 100.0)];
    let mut per_cycle = CascadePi::new(&g, Integration::PerCycle, 1e-3).unwrap();
    let mut per_second = CascadePi::new(&g, Integration::PerSecond, 1e-3).unwrap();
    let (mut v, mut t) = ([0.0], [0.0]);
    for k in 1..=10 {
        per_cycle.step(&[0.2], &[0.0], &[0.0], &mut v, &mut t);
        assert!((v[0] - (2.0 * 0.2 + 0.5 * 0.2 * k as f64)).abs() < 1e-12);
        assert!((t[0] - v[0]).abs() < 1e-12);
        per_second.step(&[0.2], &[0.0], &[0.0], &mut v, &mut t);
        assert!((v[0] - (2.0 * 0.2 + 0.5 * 0.2 * 1e-3 * k as f64)).abs() < 1e-12);
    }
    per_cycle.reset();
    per_cycle.step(&[0.2], &[0.0], &[0.0], &mut v, &mut t);
    assert!((v[0] - 0.5).abs() < 1e-12);
}

#[test]
fn the_limits_hold_and_the_sums_do_not_wind_up() {
    let g = [one(1.0, 0.1, 10.0, 1.0, 0.5, 2.0)];
    let mut c = CascadePi::new(&g, Integration::PerCycle, 1e-3).unwrap();
    let (mut v, mut t) = ([0.0], [0.0]);
    // A large error for a long time: both outputs at their limits.
    for _ in 0..10_000 {
        c.step(&[10.0], &[0.0], &[0.0], &mut v, &mut t);
        assert!(v[0] <= 0.5 && t[0] <= 2.0);
    }
    assert_eq!((v[0], t[0]), (0.5, 2.0));
    // The error reverses: the position PI leaves its limit at once (a wound-up sum
    // of 10 000 × 10 would hold it there for ages).
    c.step(&[-10.0], &[0.0], &[0.0], &mut v, &mut t);
    assert!(v[0] < 0.0, "{}", v[0]);
}

#[test]
fn a_closed_loop_reaches_its_set_point_against_a_constant_load() {
    // A joint of inertia 0.05 kg·m² against a constant load of 0.3 N·m, 1 kHz,
    // the thesis's joint 5 gains per cycle.
    let g = CascadePi::thesis_joints_4_5(&[1.0, 1.0], &[5.0, 5.0]);
    let mut c = CascadePi::new(&g[1..], Integration::PerCycle, 1e-3).unwrap();
    let (inertia, load, dt) = (0.05, 0.3, 1e-3);
    let (mut q, mut qd) = (0.0f64, 0.0f64);
    let (mut v, mut t) = ([0.0], [0.0]);
    let mut peak_setpoint = 0.0f64;
    for _ in 0..20_000 {
        c.step(&[0.5], &[q], &[qd], &mut v, &mut t);
        let qdd = (t[0] - load) / inertia;
        qd += qdd * dt;
        q += qd * dt;
        peak_setpoint = peak_setpoint.max(v[0].abs());
    }
    assert!((q - 0.5).abs() < 1e-4, "q = {q}");
    assert!(qd.abs() < 1e-3);
    // The integral holds the load.
    assert!((t[0] - load).abs() < 1e-3, "tau = {}", t[0]);
    // The velocity set-point stayed within its limit all along.
    assert!(peak_setpoint <= 1.0, "{peak_setpoint}");
}

#[test]
fn bad_gains_are_typed_errors() {
    let bad = |g: JointGains, dt: f64| CascadePi::new(&[g], Integration::PerCycle, dt);
    assert!(matches!(
        bad(one(-1.0, 0.0, 1.0, 0.0, 1.0, 1.0), 1e-3),
        Err(GainsError::Gain {
            which: "position kp",
            ..
        })
    ));
    assert!(matches!(
        bad(one(1.0, f64::NAN, 1.0, 0.0, 1.0, 1.0), 1e-3),
        Err(GainsError::Gain {
            which: "position ki",
            ..
        })
    ));
    assert!(matches!(
        bad(one(1.0, 0.0, 1.0, 0.0, 0.0, 1.0), 1e-3),
        Err(GainsError::Limit {
            which: "velocity limit",
            ..
        })
    ));
    assert!(matches!(
        bad(one(1.0, 0.0, 1.0, 0.0, 1.0, 1.0), 0.0),
        Err(GainsError::Limit {
            which: "period",
            ..
        })
    ));
}
