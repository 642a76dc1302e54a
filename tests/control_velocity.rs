//! The velocity estimators: exact on a ramp, the moving average dividing the noise of
//! one finite difference by its window, the low-pass and the alpha–beta observer
//! quieter than a raw difference, and typed errors.

use semdyn::control::GainsError;
use semdyn::control::velocity::{Estimator, VelocityEstimator};

const DT: f64 = 1e-3;

fn kinds() -> [Estimator; 3] {
    [
        Estimator::MovingAverage { window: 10 },
        Estimator::LowPass { hz: 50.0 },
        Estimator::AlphaBeta {
            alpha: 0.1,
            beta: 0.005,
        },
    ]
}

#[test]
fn a_ramp_is_estimated_exactly() {
    for kind in kinds() {
        let mut e = VelocityEstimator::new(kind, 2, DT).unwrap();
        let mut v = [0.0; 2];
        for k in 0..5000 {
            let t = k as f64 * DT;
            e.update(&[0.3 + 0.5 * t, -1.2 * t], &mut v);
        }
        assert!(
            (v[0] - 0.5).abs() < 1e-6 && (v[1] + 1.2).abs() < 1e-6,
            "{kind:?}: {v:?}"
        );
    }
}

/// RMS velocity error on a constant 0.4 rad/s seen through an encoder of resolution
/// `step` rad with a seeded random phase.
fn rms_error(kind: Option<Estimator>, step: f64) -> f64 {
    let mut e = kind.map(|k| VelocityEstimator::new(k, 1, DT).unwrap());
    let mut state = 12345u64;
    let mut noise = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let (mut sum, mut count, mut last) = (0.0, 0, 0.0);
    let mut v = [0.0];
    for k in 0..20_000 {
        let q = 0.4 * k as f64 * DT + step * noise();
        let estimate = match &mut e {
            Some(e) => {
                e.update(&[q], &mut v);
                v[0]
            }
            None => (q - last) / DT,
        };
        last = q;
        if k > 2000 {
            sum += (estimate - 0.4).powi(2);
            count += 1;
        }
    }
    (sum / count as f64).sqrt()
}

#[test]
fn the_estimators_are_quieter_than_a_raw_difference() {
    let step = 1e-4;
    let raw = rms_error(None, step);
    let ma = rms_error(Some(Estimator::MovingAverage { window: 10 }), step);
    // (q_k − q_{k−10}) / (10 Δt): the same two-sample noise over ten times the span.
    assert!(
        (raw / ma - 10.0).abs() < 1.5,
        "raw {raw}, moving average {ma}"
    );
    for kind in kinds().into_iter().skip(1) {
        let e = rms_error(Some(kind), step);
        assert!(e < raw / 3.0, "{kind:?}: {e} against {raw}");
    }
}

#[test]
fn bad_estimators_are_typed_errors() {
    let bad = |k| VelocityEstimator::new(k, 1, DT);
    assert!(matches!(
        bad(Estimator::MovingAverage { window: 0 }),
        Err(GainsError::Limit {
            which: "window",
            ..
        })
    ));
    assert!(matches!(
        bad(Estimator::LowPass { hz: -1.0 }),
        Err(GainsError::Limit {
            which: "cut-off",
            ..
        })
    ));
    assert!(matches!(
        bad(Estimator::AlphaBeta {
            alpha: 0.9,
            beta: 2.5
        }),
        Err(GainsError::Limit { .. })
    ));
    assert!(matches!(
        VelocityEstimator::new(Estimator::LowPass { hz: 10.0 }, 1, 0.0),
        Err(GainsError::Limit {
            which: "period",
            ..
        })
    ));
}
