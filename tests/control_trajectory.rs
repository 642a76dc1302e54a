//! The desired trajectories: closed-form velocities and accelerations against central
//! differences of the positions, the Fourier series' period and bounds, the sine kept
//! within the youBot's limits (the seed thesis's experiment: joints 4 and 5, a 10 s
//! period, 0.5 rad margin), and typed errors.

use semdyn::control::trajectory::{Fourier, Sine, Step, Trajectory, TrajectoryError};

fn at(t: &dyn Trajectory, time: f64) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = t.joints();
    let (mut q, mut qd, mut qdd) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    t.sample(time, &mut q, &mut qd, &mut qdd);
    (q, qd, qdd)
}

/// `q̇` and `q̈` against central differences of `q` and `q̇`.
fn derivatives_agree(t: &dyn Trajectory, times: &[f64]) {
    let h = 1e-5;
    for &time in times {
        let (_, qd, qdd) = at(t, time);
        let (qa, qda, _) = at(t, time - h);
        let (qb, qdb, _) = at(t, time + h);
        for j in 0..t.joints() {
            let v = (qb[j] - qa[j]) / (2.0 * h);
            let a = (qdb[j] - qda[j]) / (2.0 * h);
            assert!(
                (v - qd[j]).abs() < 1e-7 * (1.0 + v.abs()),
                "t {time} joint {j}: {v} vs {}",
                qd[j]
            );
            assert!(
                (a - qdd[j]).abs() < 1e-6 * (1.0 + a.abs()),
                "t {time} joint {j}: {a} vs {}",
                qdd[j]
            );
        }
    }
}

fn fourier() -> Fourier {
    // Three joints, three harmonics, 0.1 Hz: coefficients of no pattern.
    Fourier::new(
        std::f64::consts::TAU * 0.1,
        &[0.2, -0.4, 1.1],
        &[
            vec![0.3, -0.1, 0.05],
            vec![-0.2, 0.15, 0.0],
            vec![0.1, 0.1, -0.07],
        ],
        &[
            vec![0.0, 0.2, -0.05],
            vec![0.12, -0.03, 0.09],
            vec![-0.25, 0.0, 0.04],
        ],
    )
    .unwrap()
}

#[test]
fn velocities_and_accelerations_are_the_derivatives() {
    let times: Vec<f64> = (0..40).map(|k| 0.37 * k as f64 - 3.0).collect();
    derivatives_agree(&fourier(), &times);
    let s = Sine::new(&[0.1, -0.5], &[0.4, 1.2], 7.0).unwrap();
    derivatives_agree(&s, &times);
}

#[test]
fn the_fourier_series_is_periodic_and_within_its_bounds() {
    let f = fourier();
    assert!((f.period() - 10.0).abs() < 1e-12);
    let (q0, _, _) = at(&f, 1.3);
    let (q1, _, _) = at(&f, 1.3 + f.period());
    for j in 0..3 {
        assert!((q0[j] - q1[j]).abs() < 1e-12);
    }
    let mut peak = [[0.0f64; 3]; 3];
    for k in 0..20_000 {
        let (q, qd, qdd) = at(&f, k as f64 * f.period() / 20_000.0);
        for j in 0..3 {
            let base = [0.2, -0.4, 1.1][j];
            peak[j][0] = peak[j][0].max((q[j] - base).abs());
            peak[j][1] = peak[j][1].max(qd[j].abs());
            peak[j][2] = peak[j][2].max(qdd[j].abs());
        }
    }
    for (j, p) in peak.iter().enumerate() {
        let (bp, bv, ba) = f.bounds(j);
        assert!(
            p[0] <= bp + 1e-12 && p[1] <= bv + 1e-12 && p[2] <= ba + 1e-12,
            "joint {j}"
        );
        // Not loose by more than the harmonics' phases allow.
        assert!(p[1] > 0.5 * bv, "joint {j}: {} vs {bv}", p[1]);
    }
    // One harmonic: the bound is reached.
    let one = Fourier::new(1.0, &[0.0], &[vec![0.3]], &[vec![0.4]]).unwrap();
    let (bp, bv, ba) = one.bounds(0);
    assert!((bp - 0.5).abs() < 1e-15 && (bv - 0.5).abs() < 1e-15 && (ba - 0.5).abs() < 1e-15);
}

#[test]
fn the_thesis_sine_stays_within_the_youbot_limits() {
    let model = semdyn::formats::read(
        concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store.urdf").as_ref(),
        None,
    )
    .unwrap();
    // Joints 4 and 5, centred mid-range, 10 s period, 0.5 rad margin.
    let limits: Vec<(f64, f64, f64)> = model
        .movable_joints()
        .skip(3)
        .take(2)
        .map(|j| {
            let l = j.limits.as_ref().unwrap();
            (l.lower, l.upper, l.velocity)
        })
        .collect();
    let centre: Vec<f64> = limits.iter().map(|l| 0.5 * (l.0 + l.1)).collect();
    let s = Sine::within(&limits, &centre, 10.0, 0.5).unwrap();
    assert_eq!(s.period(), 10.0);
    for (j, l) in limits.iter().enumerate() {
        let half = 0.5 * (l.1 - l.0) - 0.5;
        let speed = l.2 * 10.0 / std::f64::consts::TAU;
        assert!(
            (s.amplitude(j) - half.min(speed)).abs() < 1e-12,
            "joint {j}"
        );
    }
    for k in 0..1000 {
        let (q, qd, _) = at(&s, k as f64 * 0.01);
        for (j, l) in limits.iter().enumerate() {
            assert!(q[j] >= l.0 + 0.5 - 1e-12 && q[j] <= l.1 - 0.5 + 1e-12);
            assert!(qd[j].abs() <= l.2 + 1e-12);
        }
    }
}

#[test]
fn a_step_holds_then_switches() {
    let s = Step::new(&[0.0, 1.0], &[0.5, -1.0], 2.0).unwrap();
    assert_eq!(at(&s, 1.999), (vec![0.0, 1.0], vec![0.0; 2], vec![0.0; 2]));
    assert_eq!(at(&s, 2.0).0, vec![0.5, -1.0]);
}

#[test]
fn bad_trajectories_are_typed_errors() {
    assert!(matches!(
        Sine::within(&[(-1.0, 1.0, 1.0)], &[0.9], 10.0, 0.5),
        Err(TrajectoryError::NoRoom { joint: 0, .. })
    ));
    assert!(matches!(
        Sine::new(&[0.0], &[1.0], 0.0),
        Err(TrajectoryError::NotPositive { what: "period", .. })
    ));
    assert!(matches!(
        Sine::new(&[0.0, 0.0], &[1.0], 1.0),
        Err(TrajectoryError::Length { .. })
    ));
    assert!(matches!(
        Sine::within(&[(-1.0, 1.0, 1.0)], &[0.0], 10.0, f64::NAN),
        Err(TrajectoryError::NotPositive { what: "margin", .. })
    ));
    assert!(matches!(
        Fourier::new(1.0, &[0.0], &[vec![0.1, 0.2]], &[vec![0.1]]),
        Err(TrajectoryError::Length { .. })
    ));
    assert!(matches!(
        Fourier::new(1.0, &[0.0], &[vec![f64::NAN]], &[vec![0.1]]),
        Err(TrajectoryError::NotFinite { .. })
    ));
    assert!(matches!(
        Step::new(&[0.0], &[f64::INFINITY], 1.0),
        Err(TrajectoryError::NotFinite { .. })
    ));
    assert!(matches!(
        Step::new(&[0.0], &[1.0], f64::NAN),
        Err(TrajectoryError::Time(_))
    ));
}
