//! The tracking schemes against their formulas, computed here from the engine and the
//! cascade independently of `Tracker`; the gains file; the refusals.

use semdyn::control::cascade::CascadePi;
use semdyn::control::friction::{Compensation, FrictionCompensation};
use semdyn::control::tracking::{
    Desired, Gains, GainsFileError, PdGains, Scheme, Tracker, TrackerConfig, TrackingError,
};
use semdyn::dynamics::{DynamicsEngine, JointSlice, TypedEngine};
use semdyn::model::Model;
use semdyn::verify::{Verified, VerifyOptions, verify};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::gravity::{raw_gravity, raw_inverse_dynamics};
use semdyn::youbot::{ArmJoint, JointAccelerations, JointVelocities, Raw, RawAngles, Store};

fn model() -> Verified<Model> {
    verify(
        semdyn::youbot::reference::store_model().unwrap(),
        &VerifyOptions::default().states(10),
        |_| (),
    )
    .unwrap()
}

/// A state off the candle, moving, with a desired state off it.
fn state() -> ([f64; 5], [f64; 5], Desired) {
    let c = *RawAngles::candle(&CandleOffsets::quick_reference()).as_array();
    let q = [c[0] + 0.2, c[1] - 0.3, c[2] + 0.4, c[3] - 0.2, c[4] + 0.5];
    let qd = [0.1, -0.2, 0.3, 0.4, -0.5];
    let desired = Desired {
        q: [
            q[0] + 0.01,
            q[1] - 0.02,
            q[2] + 0.005,
            q[3] + 0.03,
            q[4] - 0.01,
        ],
        qd: [0.12, -0.15, 0.25, 0.5, -0.4],
        qdd: [0.3, 0.2, -0.1, 0.4, -0.6],
    };
    (q, qd, desired)
}

fn close(a: &[f64; 5], b: &[f64; 5], what: &str) {
    for j in 0..5 {
        assert!(
            (a[j] - b[j]).abs() <= 1e-12 * (1.0 + b[j].abs()),
            "{what} J{}: {} against {}",
            j + 1,
            a[j],
            b[j]
        );
    }
}

/// The reference pieces: the model's ID in raw, and the cascade's output.
struct Reference {
    engine: TypedEngine,
    offsets: CandleOffsets,
}

impl Reference {
    fn new(model: &Model) -> Reference {
        Reference {
            engine: TypedEngine::new(model),
            offsets: CandleOffsets::quick_reference(),
        }
    }

    fn id(&self, q: &[f64; 5], qd: &[f64; 5], qdd: &[f64; 5]) -> [f64; 5] {
        let mut ws = self.engine.workspace();
        raw_inverse_dynamics::<Store>(
            &self.engine,
            &mut ws,
            &self.offsets,
            &RawAngles::try_new(*q).unwrap(),
            &JointVelocities::<Raw>::try_new(*qd).unwrap(),
            &JointAccelerations::<Raw>::try_new(*qdd).unwrap(),
        )
        .unwrap()
        .into_array()
    }

    fn g(&self, q: &[f64; 5]) -> [f64; 5] {
        let mut ws = self.engine.workspace();
        raw_gravity::<Store>(
            &self.engine,
            &mut ws,
            &self.offsets,
            &RawAngles::try_new(*q).unwrap(),
        )
        .unwrap()
        .into_array()
    }

    /// `M(q)·a` in raw directions, from the store-angle mass matrix and the signs.
    fn m_times(&self, q: &[f64; 5], a: &[f64; 5]) -> [f64; 5] {
        let qs = RawAngles::try_new(*q).unwrap().to_store(&self.offsets);
        let m = self
            .engine
            .mass_matrix(JointSlice::positions(qs.as_array()))
            .unwrap();
        let a_store = *JointAccelerations::<Raw>::try_new(*a)
            .unwrap()
            .to_store()
            .as_array();
        let mut t = [0.0; 5];
        for (i, ti) in t.iter_mut().enumerate() {
            *ti = (0..5).map(|k| m[(i, k)] * a_store[k]).sum();
        }
        *semdyn::youbot::JointTorques::<Store>::try_new(t)
            .unwrap()
            .to_raw()
            .as_array()
    }
}

fn cascade_output(q: &[f64; 5], qd: &[f64; 5], d: &Desired) -> ([f64; 5], [f64; 5]) {
    let gains = Gains::thesis();
    let mut c = CascadePi::new(&gains.cascade(), gains.integration.into(), 1e-3).unwrap();
    let (mut v, mut t) = ([0.0; 5], [0.0; 5]);
    c.step_with_feedforward(&d.q, &d.qd, q, qd, &mut v, &mut t);
    (v, t)
}

#[test]
fn each_scheme_is_its_formula() {
    let model = model();
    let r = Reference::new(&model);
    let (q, qd, d) = state();
    let (v, pi) = cascade_output(&q, &qd, &d);
    let bias = r.id(&q, &qd, &[0.0; 5]);
    let g = r.g(&q);
    for scheme in Scheme::ALL {
        let mut t = Tracker::new(&model, TrackerConfig::new(scheme, Gains::thesis())).unwrap();
        let out = t.cycle(&d, &q, &qd).unwrap();
        match scheme {
            Scheme::Cascade => {
                close(&out.model, &g, "cascade model");
                close(&out.controller, &pi, "cascade controller");
                close(&out.velocity_setpoint, &v, "cascade set-point");
            }
            Scheme::Alternate => {
                close(&out.model, &bias, "alternate model");
                close(&out.controller, &pi, "alternate controller");
            }
            Scheme::Basic => {
                close(&out.model, &bias, "basic model");
                close(&out.total, &r.id(&q, &qd, &pi), "basic total");
                close(&out.controller, &r.m_times(&q, &pi), "basic M·a");
            }
            Scheme::ComputedTorque => {
                let pd = PdGains::critical(60.0);
                let a: [f64; 5] = core::array::from_fn(|j| {
                    d.qdd[j] + pd.kd * (d.qd[j] - qd[j]) + pd.kp * (d.q[j] - q[j])
                });
                close(&out.model, &r.id(&q, &qd, &d.qdd), "computed-torque model");
                close(&out.total, &r.id(&q, &qd, &a), "computed-torque total");
                assert_eq!(out.velocity_setpoint, [0.0; 5]);
            }
        }
        let sum: [f64; 5] =
            core::array::from_fn(|j| out.model[j] + out.controller[j] + out.friction[j]);
        close(&out.total, &sum, "the parts add up");
        assert_eq!(t.scheme(), scheme);
        assert_eq!(Scheme::from_name(scheme.name()), Some(scheme));
    }
}

#[test]
fn the_armature_adds_its_inertia_times_the_commanded_acceleration() {
    let model = model();
    let (q, qd, d) = state();
    let armature = [0.8, 0.8, 0.33, 0.023, 0.009];
    let plain = Tracker::new(
        &model,
        TrackerConfig::new(Scheme::ComputedTorque, Gains::thesis()),
    )
    .unwrap()
    .cycle(&d, &q, &qd)
    .unwrap();
    let mut config = TrackerConfig::new(Scheme::ComputedTorque, Gains::thesis());
    config.armature = armature;
    let with = Tracker::new(&model, config)
        .unwrap()
        .cycle(&d, &q, &qd)
        .unwrap();
    let pd = PdGains::critical(60.0);
    for j in 0..5 {
        let a = d.qdd[j] + pd.kd * (d.qd[j] - qd[j]) + pd.kp * (d.q[j] - q[j]);
        let expected = plain.total[j] + armature[j] * a;
        assert!((with.total[j] - expected).abs() < 1e-12 * (1.0 + expected.abs()));
        // The model part (no feedback) carries the armature times q̈_d.
        let m = plain.model[j] + armature[j] * d.qdd[j];
        assert!((with.model[j] - m).abs() < 1e-12 * (1.0 + m.abs()));
    }
}

#[test]
fn friction_compensation_adds_on_the_desired_velocitys_sign() {
    let model = model();
    let (q, qd, d) = state();
    let mut config = TrackerConfig::new(Scheme::Alternate, Gains::thesis());
    config.friction = FrictionCompensation::youbot(Compensation::Coulomb, false);
    let out = Tracker::new(&model, config)
        .unwrap()
        .cycle(&d, &q, &qd)
        .unwrap();
    for j in 0..5 {
        let c = 0.8 * semdyn::youbot::friction::BREAKAWAY[j];
        assert!((out.friction[j] - c * d.qd[j].signum()).abs() < 1e-15);
    }
}

#[test]
fn the_sums_carry_over_cycles_and_reset_clears_them() {
    let model = model();
    let (q, qd, d) = state();
    let mut t = Tracker::new(&model, TrackerConfig::new(Scheme::Cascade, Gains::thesis())).unwrap();
    let first = t.cycle(&d, &q, &qd).unwrap();
    let second = t.cycle(&d, &q, &qd).unwrap();
    assert_ne!(first.controller, second.controller, "the integral grew");
    t.reset();
    assert_eq!(t.cycle(&d, &q, &qd).unwrap(), first);
}

#[test]
fn bad_values_are_typed_errors_naming_the_joint() {
    let model = model();
    let (q, qd, mut d) = state();
    let mut t = Tracker::new(&model, TrackerConfig::new(Scheme::Basic, Gains::thesis())).unwrap();
    d.qd[3] = f64::NAN;
    assert_eq!(
        t.cycle(&d, &q, &qd),
        Err(TrackingError::Desired {
            joint: ArmJoint::J4,
            what: "velocity"
        })
    );
    let (_, _, d) = state();
    let mut bad = q;
    bad[1] = f64::INFINITY;
    let e = t.cycle(&d, &bad, &qd).unwrap_err();
    assert!(e.to_string().contains("J2"), "{e}");

    let mut config = TrackerConfig::new(Scheme::ComputedTorque, Gains::thesis());
    config.armature[4] = -1.0;
    assert!(matches!(
        Tracker::new(&model, config),
        Err(TrackingError::Gains(_))
    ));
    let mut config = TrackerConfig::new(Scheme::ComputedTorque, Gains::thesis());
    let _ = config.gains.joint.pop();
    assert!(matches!(
        Tracker::new(&model, config),
        Err(TrackingError::Gains(_))
    ));
    let mut config = TrackerConfig::new(Scheme::ComputedTorque, Gains::thesis());
    config.gains.joint[2].velocity.kp = f64::NAN;
    assert!(Tracker::new(&model, config).is_err());
}

#[test]
fn a_gains_file_round_trips_and_refuses_what_is_not_the_schema() {
    let g = Gains::thesis();
    assert_eq!(Gains::from_toml(&g.to_toml()).unwrap(), g);
    let mut four = g.clone();
    let _ = four.joint.pop();
    assert!(matches!(
        Gains::from_toml(&four.to_toml()),
        Err(GainsFileError::Joints { found: 4 })
    ));
    let typo = g.to_toml().replacen("velocity_limit", "velocity_limt", 1);
    assert!(matches!(
        Gains::from_toml(&typo),
        Err(GainsFileError::Toml(_))
    ));
    // The thesis's table 4.1 for J4 and J5.
    assert_eq!(
        (g.joint[3].position.kp, g.joint[3].position.ki),
        (0.820, 0.063)
    );
    assert_eq!(
        (g.joint[4].velocity.kp, g.joint[4].velocity.ki),
        (1.500, 0.120)
    );
}
