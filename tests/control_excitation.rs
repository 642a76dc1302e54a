//! The excitation's optimisation: the limits hold at every instant (sampled densely,
//! not only where the search looked), the series starts at rest, the search lowers
//! cond(K) and repeats itself exactly; bad requests are refused.

use semdyn::control::excitation::{ExcitationError, Limits, Settings, optimise};
use semdyn::control::trajectory::Trajectory;
use semdyn::model::DynamicsView;

fn view() -> DynamicsView {
    DynamicsView::new(&semdyn::youbot::reference::store_model().unwrap())
}

fn limits(n: usize) -> Limits {
    Limits {
        excursion: vec![0.7; n],
        velocity: vec![0.6; n],
        acceleration: vec![1.5; n],
    }
}

#[test]
fn the_optimum_keeps_every_limit_at_every_instant_and_starts_at_rest() {
    let view = view();
    let hold = [0.1, -0.2, 0.3, 0.0, 0.2];
    let joints = [1, 2, 3];
    let settings = Settings {
        iterations: 400,
        ..Settings::default()
    };
    let best = optimise(&view, &hold, &joints, &limits(3), &settings).unwrap();
    assert!(best.condition.is_finite());
    assert!(best.condition < best.initial_condition, "{best:?}");
    assert!(best.base_columns > 0 && best.base_columns <= 50);
    let f = &best.trajectory;
    assert!((f.period() - 10.0).abs() < 1e-12);
    let (mut q, mut qd, mut qdd) = ([0.0; 3], [0.0; 3], [0.0; 3]);
    f.sample(0.0, &mut q, &mut qd, &mut qdd);
    for k in 0..3 {
        assert!(
            qd[k].abs() < 1e-12 && qdd[k].abs() < 1e-12,
            "at rest at t = 0"
        );
    }
    for s in 0..=10_000 {
        f.sample(s as f64 * 1e-3, &mut q, &mut qd, &mut qdd);
        for (k, &j) in joints.iter().enumerate() {
            assert!((q[k] - hold[j]).abs() <= 0.7 + 1e-9);
            assert!(qd[k].abs() <= 0.6 + 1e-9);
            assert!(qdd[k].abs() <= 1.5 + 1e-9);
        }
    }
    // Deterministic: the same request, the same optimum.
    assert_eq!(
        optimise(&view, &hold, &joints, &limits(3), &settings).unwrap(),
        best
    );
}

#[test]
fn bad_requests_are_refused() {
    let view = view();
    let hold = [0.0; 5];
    let s = Settings::default();
    assert_eq!(
        optimise(&view, &hold, &[1, 1], &limits(2), &s),
        Err(ExcitationError::Joint(1))
    );
    assert_eq!(
        optimise(&view, &hold, &[7], &limits(1), &s),
        Err(ExcitationError::Joint(7))
    );
    assert_eq!(
        optimise(&view, &hold, &[1, 2], &limits(1), &s),
        Err(ExcitationError::Limits)
    );
    let mut zero = limits(1);
    zero.velocity[0] = 0.0;
    assert_eq!(
        optimise(&view, &hold, &[1], &zero, &s),
        Err(ExcitationError::Limits)
    );
    let few = Settings { harmonics: 2, ..s };
    assert!(matches!(
        optimise(&view, &hold, &[1], &limits(1), &few),
        Err(ExcitationError::Settings(_))
    ));
    assert_eq!(
        optimise(&view, &[0.0; 3], &[1], &limits(1), &s),
        Err(ExcitationError::Joint(3))
    );
}
