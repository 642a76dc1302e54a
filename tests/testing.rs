//! semdyn as the referee: a correct independent engine passes on the shipped cases;
//! the same engine with a convention mistake made on purpose is caught, and the
//! assertion's message names the mistake; bad engines and bad declarations get typed
//! errors or problems, never a panic of the referee.

#[path = "support/independent.rs"]
mod independent;

use independent::{Independent, Mistake, SERIAL};
use semdyn::diagnose::Kind;
use semdyn::testing::corpus::{CASES, case};
use semdyn::testing::{
    AngleUnit, Answer, BoundaryMistake, Closures, ConventionError, Conventions, Finding,
    NotAnswered, Problem, Quantity, Referee, RefereeError, Report, Triangle, UserEngine,
    ZeroReading, assert_conforms,
};

fn engine(case_name: &str, mistake: Mistake) -> Independent {
    let c = case(case_name).unwrap();
    Independent::new("independent", c.model_text, mistake)
}

fn check(case_name: &str, mistake: Mistake) -> Report {
    let r = Referee::case(case_name).unwrap();
    r.check(&mut engine(case_name, mistake)).unwrap()
}

/// The message `assert_conforms` fails with.
fn failure(case_name: &str, mistake: Mistake) -> String {
    let r = Referee::case(case_name).unwrap();
    let mut e = engine(case_name, mistake);
    let caught = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        assert_conforms(&r, &mut e);
    }));
    *caught
        .expect_err("the assertion fails")
        .downcast::<String>()
        .unwrap()
}

#[test]
fn the_corpus_is_every_golden_file_and_each_reads() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/conformance/golden");
    let mut files: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    files.sort();
    let names: Vec<&str> = CASES.iter().map(|c| c.name).collect();
    assert_eq!(names, files);
    for c in CASES {
        let model = c.model().unwrap();
        let golden = c.golden().unwrap();
        assert_eq!(golden.case, c.name);
        assert_eq!(golden.model, c.model_path);
        assert_eq!(golden.joints.len(), model.dof(), "{}", c.name);
        // Embedded is what the repository holds.
        let on_disk =
            std::fs::read_to_string(format!("{}/{}", env!("CARGO_MANIFEST_DIR"), c.model_path))
                .unwrap();
        assert_eq!(on_disk, c.model_text);
        assert!(Referee::case(c.name).is_ok());
    }
}

#[test]
fn a_correct_independent_engine_conforms_on_every_serial_case() {
    for name in SERIAL {
        let r = check(name, Mistake::None);
        assert!(r.passed(), "{r}");
        assert_eq!(r.finding, Finding::Agrees);
        assert!(r.not_computed.is_empty(), "{name}: {:?}", r.not_computed);
        assert_eq!(r.checks.len(), 7);
        for c in &r.checks {
            assert!(c.max_abs < 1e-9, "{name} {:?}: {}", c.quantity, c.max_abs);
            assert_eq!(c.states, 20);
        }
        // Its numbers agree with Pinocchio's for the same states, as semdyn's do.
        let tau = r
            .checks
            .iter()
            .find(|c| c.quantity == Quantity::InverseDynamics)
            .unwrap();
        let pin = tau
            .oracles
            .iter()
            .find(|o| o.oracle == "pinocchio")
            .unwrap();
        assert!(
            pin.max_abs < 1e-9 && pin.semdyn_max_abs < 1e-9,
            "{name}: {pin:?}"
        );
        assert!(pin.version.is_some());
        assert_conforms(
            &Referee::case(name).unwrap(),
            &mut engine(name, Mistake::None),
        );
    }
}

#[test]
fn seeded_states_on_a_users_model() {
    let model = case("ur5").unwrap().model().unwrap();
    let r = Referee::new(model)
        .states(10)
        .seed(7)
        .check(&mut engine("ur5", Mistake::None))
        .unwrap();
    assert!(r.passed(), "{r}");
    assert_eq!(r.states, 10);
    assert!(r.checks.iter().all(|c| c.oracles.is_empty()));
}

#[test]
fn the_kdl_tip_frame_com_is_caught_and_named() {
    let r = check("youbot_store", Mistake::TipFrameCom("arm_link_2"));
    assert!(!r.passed());
    assert_eq!(r.kind(), Some(Kind::ComInChildJointFrame), "{r}");
    let d = r.diagnosis().unwrap();
    assert_eq!(d.causes[0].subject, ["arm_link_2"]);
    assert!(d.causes[0].residual_before.max > 0.01);
    assert!(d.causes[0].residual_after.max < 1e-6, "{r}");
    let m = failure("youbot_store", Mistake::TipFrameCom("arm_link_2"));
    assert!(
        m.contains("com_in_child_joint_frame") && m.contains("`arm_link_2`"),
        "{m}"
    );
    assert!(m.contains("child joint's frame"), "{m}");
}

#[test]
fn an_inertia_about_the_wrong_point_is_caught_and_named() {
    let r = check("youbot_store", Mistake::InertiaAboutOrigin("arm_link_3"));
    assert_eq!(r.kind(), Some(Kind::InertiaAboutOrigin), "{r}");
    assert_eq!(r.diagnosis().unwrap().causes[0].subject, ["arm_link_3"]);
    let m = failure("youbot_store", Mistake::InertiaAboutOrigin("arm_link_3"));
    assert!(m.contains("inertia_about_origin"), "{m}");
}

#[test]
fn a_flipped_axis_is_caught_and_named() {
    let r = check("ur5", Mistake::FlippedAxis("elbow_joint"));
    assert_eq!(r.kind(), Some(Kind::JointAxisSignFlipped), "{r}");
    assert_eq!(r.diagnosis().unwrap().causes[0].subject, ["elbow_joint"]);
    let m = failure("ur5", Mistake::FlippedAxis("elbow_joint"));
    assert!(
        m.contains("joint_axis_sign_flipped") && m.contains("`elbow_joint`"),
        "{m}"
    );
}

#[test]
fn a_mass_in_grams_is_caught_and_named() {
    let r = check("panda7", Mistake::Grams("panda_link4"));
    assert_eq!(r.kind(), Some(Kind::MassInGrams), "{r}");
    assert_eq!(r.diagnosis().unwrap().causes[0].subject, ["panda_link4"]);
    let m = failure("panda7", Mistake::Grams("panda_link4"));
    assert!(
        m.contains("mass_in_grams") && m.contains("`panda_link4`"),
        "{m}"
    );
}

#[test]
fn a_wrong_joint_order_is_a_boundary_mistake() {
    let r = check("ur5", Mistake::ReversedOrder);
    let Finding::Boundary(b) = &r.finding else {
        panic!("{r}")
    };
    assert!(b.explains);
    let BoundaryMistake::JointOrder { declared, used } = &b.mistake else {
        panic!("{r}")
    };
    let mut reversed = declared.clone();
    reversed.reverse();
    assert_eq!(used, &reversed);
    // Every quantity it computes differed, and each is explained.
    assert!(
        b.residuals
            .iter()
            .all(|x| x.before > 1e-3 && x.after < 1e-9),
        "{r}"
    );
    let m = failure("ur5", Mistake::ReversedOrder);
    assert!(
        m.contains("joint_order") && m.contains("wrist_3_joint, wrist_2_joint"),
        "{m}"
    );
}

#[test]
fn any_joint_order_is_named_the_way_the_code_reads_it() {
    // Declared in the model's order; it reads position k as its joint [1, 2, 0, 3, 4, 5][k].
    let r = check("ur5", Mistake::Order(vec![1, 2, 0, 3, 4, 5]));
    let Some(BoundaryMistake::JointOrder { declared, used }) = r.boundary().map(|b| &b.mistake)
    else {
        panic!("{r}")
    };
    let at = |k: usize| declared[k].clone();
    assert_eq!(used, &[at(1), at(2), at(0), at(3), at(4), at(5)], "{r}");
}

#[test]
fn degrees_for_radians_is_a_boundary_mistake() {
    let r = check("synthetic_planar2", Mistake::Degrees);
    let Finding::Boundary(b) = &r.finding else {
        panic!("{r}")
    };
    assert_eq!(
        b.mistake,
        BoundaryMistake::AngleUnit {
            declared: AngleUnit::Radians,
            used: AngleUnit::Degrees
        }
    );
}

#[test]
fn raw_angles_for_candle_angles_is_a_boundary_mistake() {
    let c = *semdyn::youbot::angles::CandleOffsets::default().as_array();
    let r = check("youbot_store", Mistake::RawAngles(c));
    let Finding::Boundary(b) = &r.finding else {
        panic!("{r}")
    };
    let BoundaryMistake::AngleZero { offsets, reading } = &b.mistake else {
        panic!("{r}")
    };
    assert_eq!(*reading, ZeroReading::RawForCandle, "{r}");
    // Joints 2 to 4 carry the arm against gravity: their offsets are told.
    for j in 1..4 {
        let o = offsets[j].unwrap();
        assert!((o + c[j]).abs() < 1e-6, "joint {j}: {o}");
    }
}

#[test]
fn a_jacobian_in_the_links_own_axes_is_a_boundary_mistake() {
    let r = check("ur5", Mistake::LocalJacobian);
    let Finding::Boundary(b) = &r.finding else {
        panic!("{r}")
    };
    let BoundaryMistake::JacobianConvention { used, .. } = &b.mistake else {
        panic!("{r}")
    };
    assert_eq!(used.axes, semdyn::dynamics::kinematics::JacobianAxes::Local);
    assert_eq!(b.residuals.len(), 1);
    assert_eq!(b.residuals[0].quantity, Quantity::Jacobian);
}

#[test]
fn a_mass_matrix_filled_in_one_triangle_is_a_boundary_mistake() {
    let r = check("panda7", Mistake::UpperTriangleOnly);
    let Finding::Boundary(b) = &r.finding else {
        panic!("{r}")
    };
    assert_eq!(
        b.mistake,
        BoundaryMistake::MassMatrixTriangle {
            filled: Triangle::Upper
        }
    );
}

/// Only some quantities of an engine.
struct Only<E>(E, Vec<Quantity>);

impl<E: UserEngine> UserEngine for Only<E> {
    fn name(&self) -> String {
        self.0.name()
    }
    fn conventions(&self) -> Conventions {
        self.0.conventions()
    }
    fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Answer<Vec<f64>> {
        if !self.1.contains(&Quantity::InverseDynamics) {
            return Err(NotAnswered::NotComputed);
        }
        self.0.inverse_dynamics(q, qd, qdd)
    }
    fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
        if !self.1.contains(&Quantity::Gravity) {
            return Err(NotAnswered::NotComputed);
        }
        self.0.gravity(q)
    }
    fn pose(&mut self, link: &str, q: &[f64]) -> Answer<[[f64; 4]; 4]> {
        if !self.1.contains(&Quantity::Pose) {
            return Err(NotAnswered::NotComputed);
        }
        self.0.pose(link, q)
    }
    fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Answer<Vec<f64>> {
        if !self.1.contains(&Quantity::ForwardDynamics) {
            return Err(NotAnswered::NotComputed);
        }
        self.0.forward_dynamics(q, qd, tau)
    }
}

#[test]
fn a_flipped_axis_seen_in_poses_alone_is_a_kinematic_cause() {
    let r = Referee::case("ur5").unwrap();
    let mut e = Only(
        engine("ur5", Mistake::FlippedAxis("wrist_1_joint")),
        vec![Quantity::Pose],
    );
    let report = r.check(&mut e).unwrap();
    let Finding::Kinematic(k) = &report.finding else {
        panic!("{report}")
    };
    assert_eq!(k.kind, Kind::JointAxisSignFlipped);
    assert_eq!(k.subject, ["wrist_1_joint"]);
    assert!(k.residuals[0].after < 1e-9);
}

#[test]
fn forward_dynamics_alone_is_diagnosed() {
    let r = Referee::case("youbot_store").unwrap();
    let mut e = Only(
        engine("youbot_store", Mistake::Grams("arm_link_4")),
        vec![Quantity::ForwardDynamics],
    );
    let report = r.check(&mut e).unwrap();
    assert_eq!(report.kind(), Some(Kind::MassInGrams), "{report}");
    assert_eq!(
        report.diagnosis().unwrap().causes[0].subject,
        ["arm_link_4"]
    );
}

#[test]
fn the_report_as_json_carries_the_diagnosis() {
    let r = check("ur5", Mistake::FlippedAxis("shoulder_lift_joint"));
    let j = r.json();
    assert_eq!(j["passed"], false);
    assert_eq!(j["finding"]["kind"], "model");
    assert_eq!(
        j["finding"]["diagnosis"]["causes"][0]["kind"],
        "joint_axis_sign_flipped"
    );
    assert_eq!(j["checks"].as_array().unwrap().len(), 7);
}

#[test]
fn bad_declarations_are_typed_errors() {
    let r = Referee::case("synthetic_planar2").unwrap();
    let mut unknown = Closures::new("x")
        .with_conventions(Conventions::default().joints(["shoulder", "wrist"]))
        .with_gravity(|_| vec![0.0, 0.0]);
    match r.check(&mut unknown) {
        Err(RefereeError::Conventions {
            error: ConventionError::UnknownJoint { joint, .. },
            ..
        }) => assert_eq!(joint, "wrist"),
        other => panic!("{other:?}"),
    }
    let mut missing = Closures::new("x")
        .with_conventions(Conventions::default().joints(["elbow"]))
        .with_gravity(|_| vec![0.0]);
    assert!(matches!(
        r.check(&mut missing),
        Err(RefereeError::Conventions {
            error: ConventionError::MissingJoint { .. },
            ..
        })
    ));
    let mut twice = Closures::new("x")
        .with_conventions(Conventions::default().joints(["elbow", "elbow"]))
        .with_gravity(|_| vec![0.0]);
    assert!(matches!(
        r.check(&mut twice),
        Err(RefereeError::Conventions {
            error: ConventionError::RepeatedJoint { .. },
            ..
        })
    ));
    let mut zero = Closures::new("x")
        .with_conventions(Conventions::default().zero([1.0]))
        .with_gravity(|_| vec![0.0]);
    assert!(matches!(
        r.check(&mut zero),
        Err(RefereeError::Conventions {
            error: ConventionError::ZeroLength {
                expected: 2,
                found: 1
            },
            ..
        })
    ));
    let mut nothing = Closures::new("nothing");
    assert!(matches!(
        r.check(&mut nothing),
        Err(RefereeError::NothingComputed { .. })
    ));
    for t in [f64::NAN, -1.0, f64::INFINITY] {
        let r = Referee::case("synthetic_planar2").unwrap().tolerance(t);
        assert!(matches!(
            r.check(&mut engine("synthetic_planar2", Mistake::None)),
            Err(RefereeError::Tolerance(_))
        ));
    }
    let none = Referee::case("synthetic_planar2").unwrap().states(0);
    assert!(matches!(
        none.check(&mut engine("synthetic_planar2", Mistake::None)),
        Err(RefereeError::NoStates)
    ));
    let mut mimic = Closures::new("x")
        .with_conventions(Conventions::default().joints(["shoulder", "elbow", "wrist"]))
        .with_gravity(|_| vec![0.0]);
    match Referee::case("synthetic_mimic_gripper")
        .unwrap()
        .check(&mut mimic)
    {
        Err(RefereeError::Conventions {
            error: ConventionError::MimicJoint { joint, leader },
            ..
        }) => assert_eq!((joint.as_str(), leader.as_str()), ("wrist", "elbow")),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Referee::case("no_such_case"),
        Err(RefereeError::UnknownCase { .. })
    ));
    assert!(matches!(
        Referee::case("ur5")
            .unwrap()
            .links(["no_link"])
            .check(&mut engine("ur5", Mistake::None)),
        Err(RefereeError::UnknownLink(_))
    ));
}

#[test]
fn bad_answers_are_problems_not_panics() {
    let r = Referee::case("synthetic_planar2").unwrap();
    let mut short = Closures::new("short").with_gravity(|_| vec![1.0]);
    let report = r.check(&mut short).unwrap();
    assert!(!report.passed());
    assert_eq!(report.finding, Finding::Problems);
    assert!(matches!(
        &report.problems[0],
        Problem::Shape { quantity: Quantity::Gravity, state: 0, expected, .. } if expected == "2"
    ));
    let mut nan = Closures::new("nan").with_gravity(|_| vec![f64::NAN, 0.0]);
    let report = r.check(&mut nan).unwrap();
    assert!(matches!(report.problems[0], Problem::NotFinite { .. }));
    assert_eq!(report.problems.len(), 20);
    struct Failing;
    impl UserEngine for Failing {
        fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
            if q[0] > 0.0 {
                Err("the solver diverged")?
            }
            Ok(vec![0.0, 0.0])
        }
    }
    let report = r.check(&mut Failing).unwrap();
    assert!(
        report.problems.iter().any(
            |p| matches!(p, Problem::Failed { message, .. } if message == "the solver diverged")
        )
    );
    let text = report.to_string();
    assert!(text.contains("the solver diverged"), "{text}");
    // A quantity answered once and then no more is not a pass on one state.
    struct Sometimes(usize);
    impl UserEngine for Sometimes {
        fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
            self.0 += 1;
            if self.0 > 1 {
                return Err(NotAnswered::NotComputed);
            }
            let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
            Ok(vec![-9.81 * (1.25 * c1 + 0.3 * c12), -9.81 * 0.3 * c12])
        }
    }
    let report = r.check(&mut Sometimes(0)).unwrap();
    assert!(!report.passed(), "{report}");
    assert!(
        matches!(report.problems[0], Problem::Missing { state: 1, .. }),
        "{report}"
    );
    // Every answer malformed: no state compared, not "agrees".
    let mut empty = Closures::new("empty").with_gravity(|_| vec![]);
    let report = r.check(&mut empty).unwrap();
    assert!(!report.checks[0].agrees && report.checks[0].states == 0);
    assert!(
        report.to_string().contains("no valid answer in any state"),
        "{report}"
    );
    let mut matrix = Closures::new("ragged").with_mass_matrix(|_| vec![vec![1.0, 0.0], vec![0.0]]);
    let report = r.check(&mut matrix).unwrap();
    assert!(matches!(&report.problems[0], Problem::Shape { expected, .. } if expected == "2×2"));
}

#[test]
fn a_hand_written_gravity_model_in_degrees_with_a_zero() {
    // planar2 by hand: τ = −g[(m1 lc1 + m2 l1) cos q1 + m2 lc2 cos(q1 + q2), m2 lc2 cos(q1 + q2)],
    // taking degrees with the first joint's zero at 90°.
    let mut mine = Closures::new("by hand")
        .with_conventions(
            Conventions::default()
                .joints(["elbow", "shoulder"])
                .angles(AngleUnit::Degrees)
                .zero([0.0, 90.0]),
        )
        .with_gravity(|u| {
            let (q2, q1) = (u[0].to_radians(), (u[1] - 90.0).to_radians());
            let (c1, c12) = (q1.cos(), (q1 + q2).cos());
            vec![-9.81 * 0.3 * c12, -9.81 * (1.25 * c1 + 0.3 * c12)]
        });
    let r = Referee::case("synthetic_planar2").unwrap();
    let report = r.check(&mut mine).unwrap();
    assert!(report.passed(), "{report}");
    semdyn::assert_conforms!(r, mine);
    // The same code forgetting its zero.
    let mut forgot = Closures::new("forgot its zero")
        .with_conventions(Conventions::default().zero([90f64.to_radians(), 0.0]))
        .with_gravity(|u| {
            let (c1, c12) = (u[0].cos(), (u[0] + u[1]).cos());
            vec![-9.81 * (1.25 * c1 + 0.3 * c12), -9.81 * 0.3 * c12]
        });
    let report = r.check(&mut forgot).unwrap();
    assert!(!report.passed());
    let Finding::Boundary(b) = &report.finding else {
        panic!("{report}")
    };
    let BoundaryMistake::AngleZero { offsets, reading } = &b.mistake else {
        panic!("{report}")
    };
    assert_eq!(*reading, ZeroReading::DeclaredZeroNotApplied, "{report}");
    assert!(
        (offsets[0].unwrap() - 90f64.to_radians()).abs() < 1e-6,
        "{report}"
    );
    // A zero of one joint that is not a declared one is the catalogue's joint offset.
    let mut shifted = Closures::new("shifted").with_gravity(|u| {
        let (c1, c12) = ((u[0] + 0.3).cos(), (u[0] + 0.3 + u[1]).cos());
        vec![-9.81 * (1.25 * c1 + 0.3 * c12), -9.81 * 0.3 * c12]
    });
    let report = r.check(&mut shifted).unwrap();
    assert_eq!(report.kind(), Some(Kind::JointOffset), "{report}");
    let offset = report.diagnosis().unwrap().causes[0].parameters[0]
        .number()
        .unwrap();
    assert!((offset.abs() - 0.3).abs() < 1e-6, "{report}");
}
