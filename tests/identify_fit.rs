//! The estimators on exact and perturbed synthetic data (torques made by the regressor
//! itself from known parameters), the physical-consistency tools, the update of a
//! model and the sample selection.

use nalgebra::{DVector, Matrix4};
use semdyn::identify::estimate::{FitError, FitOptions, Method, fit};
use semdyn::identify::identification::{Extras, parameter_vector};
use semdyn::identify::physical::{Consistency, from_pseudo_inertia, project, pseudo_inertia};
use semdyn::identify::record::Record;
use semdyn::identify::samples::{SampleOptions, Samples, band};
use semdyn::identify::stack::{FrictionTerms, Parameter, Terms};
use semdyn::identify::update::with_parameters;
use semdyn::model::{DynamicsView, Model};
use semdyn::youbot::JOINT_COUNT;

const ALL: Terms = Terms {
    friction: FrictionTerms::CoulombViscous,
    armature: true,
};

fn store() -> Model {
    semdyn::youbot::reference::store_model().unwrap()
}

/// The store model with the emulated arm's friction and armature.
fn truth(model: &Model, terms: &Terms) -> DVector<f64> {
    let extras = Extras {
        coulomb: vec![1.008, 0.7648, 0.3888, 0.24, 0.1416],
        viscous: vec![0.1; JOINT_COUNT],
        armature: vec![0.799, 0.799, 0.3285, 0.0235, 0.0089],
    };
    parameter_vector(model, terms, &extras)
}

/// Samples of a smooth multi-sine motion of every joint (store angles) whose torques
/// are the regressor's for `pi`, plus `noise(k, j)`.
fn synthetic(
    view: &DynamicsView,
    terms: &Terms,
    pi: &DVector<f64>,
    amplitude: f64,
    noise: impl Fn(usize, usize) -> f64,
) -> Samples {
    let n = 600;
    let mut s = Samples {
        q: vec![],
        qd: vec![],
        qdd: vec![],
        tau: vec![],
        tau_read: vec![],
        coulomb: vec![],
        moving: vec![],
        rows: (0..n).collect(),
        cutoff: 10.0,
        band: 0.5,
    };
    for k in 0..n {
        let t = k as f64 * 0.02;
        let mut q = [0.0; JOINT_COUNT];
        let mut qd = [0.0; JOINT_COUNT];
        let mut qdd = [0.0; JOINT_COUNT];
        for j in 0..JOINT_COUNT {
            for (h, w) in [(1.0, 0.7), (0.5, 1.9 + 0.3 * j as f64), (0.3, 3.1)] {
                let phase = 0.7 * j as f64 + h;
                let a = amplitude * h;
                q[j] += a * (w * t + phase).sin();
                qd[j] += a * w * (w * t + phase).cos();
                qdd[j] -= a * w * w * (w * t + phase).sin();
            }
        }
        let sign: [f64; JOINT_COUNT] = qd.map(|v| v.signum());
        let block = terms.block(view, &q, &qd, &qdd, &sign).unwrap();
        let tau = &block * pi;
        let tau: [f64; JOINT_COUNT] = core::array::from_fn(|j| tau[j] + noise(k, j));
        s.q.push(q);
        s.qd.push(qd);
        s.qdd.push(qdd);
        s.tau.push(tau);
        s.tau_read.push(tau);
        s.coulomb.push(sign);
        s.moving.push(qd.map(|v| v.abs() > 0.05));
    }
    s
}

fn options(method: Method) -> FitOptions {
    FitOptions {
        method,
        ..FitOptions::default()
    }
}

#[test]
fn every_method_recovers_the_base_parameters_of_exact_data() {
    let model = store();
    let view = DynamicsView::new(&model);
    let parameters = ALL.parameters(&view);
    let pi = truth(&model, &ALL);
    let samples = synthetic(&view, &ALL, &pi, 1.0, |_, _| 0.0);
    let stack = ALL.stack(&view, &samples).unwrap();
    // The prior: the store model 20 % heavier, no friction, no armature.
    let mut prior = parameter_vector(
        &model.with_inertia_scaled(1.2).unwrap(),
        &ALL,
        &Extras::of_model(&model),
    );
    prior.rows_mut(50, 15).fill(0.0);
    for method in [Method::Ols, Method::Wls, Method::Ridge, Method::Physical] {
        let f = fit(&stack, &parameters, &prior, &options(method)).unwrap();
        assert_eq!(f.base.rank(), 42, "{method:?}");
        let expected = f.base.reduce(&pi);
        let tol = match method {
            Method::Ols | Method::Wls => 1e-8,
            // The pull toward the prior (ridge 10⁻⁵, physical 10⁻⁸ on scaled columns).
            Method::Ridge => 2e-2,
            Method::Physical => 1e-4,
        };
        for i in 0..f.base.rank() {
            let scale = expected[i].abs().max(1e-3);
            assert!(
                (f.base_values[i] - expected[i]).abs() < tol * scale,
                "{method:?} base {i}: {} against {}",
                f.base_values[i],
                expected[i]
            );
        }
        // Friction columns are their own base parameters: recovered exactly.
        for (k, p) in parameters.iter().enumerate() {
            if matches!(p, Parameter::Coulomb { .. } | Parameter::Viscous { .. }) {
                assert!(
                    (f.pi[k] - pi[k]).abs() < 100.0 * tol * pi[k].abs(),
                    "{method:?} {}",
                    p.name()
                );
            }
        }
        assert!(
            f.sigma.iter().all(|s| *s < 1e-3),
            "{method:?} {:?}",
            f.sigma
        );
    }
}

#[test]
fn the_youbot_has_the_base_parameters_of_its_structure() {
    let model = store();
    let view = DynamicsView::new(&model);
    for (terms, rank) in [
        (Terms::RIGID, 29),
        (
            Terms {
                friction: FrictionTerms::Coulomb,
                armature: false,
            },
            34,
        ),
        (ALL, 42),
    ] {
        let pi = truth(&model, &terms);
        let samples = synthetic(&view, &terms, &pi, 1.0, |_, _| 0.0);
        let stack = terms.stack(&view, &samples).unwrap();
        let f = fit(&stack, &terms.parameters(&view), &pi, &options(Method::Ols)).unwrap();
        assert_eq!(f.base.rank(), rank, "{terms:?}");
        // J1's armature and link 1's Izz are one combination, with the armature as
        // its independent parameter.
        if terms.armature {
            let names: Vec<String> = terms
                .parameters(&view)
                .iter()
                .map(Parameter::name)
                .collect();
            let refs: Vec<&str> = names.iter().map(String::as_str).collect();
            let words = f.base.describe(&refs);
            assert!(
                words
                    .iter()
                    .any(|w| w.starts_with("Ia1") && w.contains("I1zz")),
                "{words:?}"
            );
        }
    }
}

#[test]
fn the_physical_fit_stays_physical_where_least_squares_does_not() {
    let model = store();
    let view = DynamicsView::new(&model);
    let parameters = ALL.parameters(&view);
    let pi = truth(&model, &ALL);
    // A small motion and a large, deterministic disturbance: the data say little.
    let mut seed = 0x1234_5678_9ABC_DEF1u64;
    let noise: Vec<f64> = (0..600 * JOINT_COUNT)
        .map(|_| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            ((seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5) * 0.6
        })
        .collect();
    let samples = synthetic(&view, &ALL, &pi, 0.15, |k, j| noise[k * JOINT_COUNT + j]);
    let stack = ALL.stack(&view, &samples).unwrap();
    let ols = fit(&stack, &parameters, &pi, &options(Method::Ols)).unwrap();
    let physical = fit(&stack, &parameters, &pi, &options(Method::Physical)).unwrap();
    let body =
        |pi: &DVector<f64>, b: usize| -> [f64; 10] { core::array::from_fn(|k| pi[10 * b + k]) };
    let ols_bad = (0..5)
        .filter(|&b| !Consistency::of(&body(&ols.pi, b)).is_physical())
        .count();
    assert!(ols_bad > 0, "OLS should go non-physical here");
    for b in 0..5 {
        assert!(
            Consistency::of(&body(&physical.pi, b)).is_physical(),
            "body {}",
            b + 1
        );
    }
    for (k, p) in parameters.iter().enumerate() {
        if !matches!(p, Parameter::Body { .. }) {
            assert!(physical.pi[k] >= 0.0, "{}", p.name());
        }
    }
    // OLS is the unconstrained optimum: the physical fit's residual is not below it.
    let cost = |x: &DVector<f64>| (&stack.w * x - &stack.y).norm_squared();
    assert!(cost(&physical.pi) >= cost(&ols.pi) * (1.0 - 1e-9));
}

#[test]
fn fits_refuse_what_they_cannot_do() {
    let model = store();
    let view = DynamicsView::new(&model);
    let parameters = ALL.parameters(&view);
    let pi = truth(&model, &ALL);
    let mut samples = synthetic(&view, &ALL, &pi, 1.0, |_, _| 0.0);
    let stack = ALL.stack(&view, &samples).unwrap();
    let short = DVector::zeros(3);
    assert_eq!(
        fit(&stack, &parameters, &short, &options(Method::Ols)),
        Err(FitError::Prior {
            expected: 65,
            found: 3
        })
    );
    let mut unphysical = pi.clone();
    unphysical[20] = -1.0; // body 3's mass
    assert_eq!(
        fit(&stack, &parameters, &unphysical, &options(Method::Physical)),
        Err(FitError::PriorNotPhysical { body: 3 })
    );
    for m in &mut samples.moving {
        *m = [false; JOINT_COUNT];
    }
    let empty = ALL.stack(&view, &samples).unwrap();
    assert_eq!(
        fit(&empty, &parameters, &pi, &options(Method::Ols)),
        Err(FitError::NoRows)
    );
}

#[test]
fn the_projection_is_the_nearest_consistent_pseudo_inertia() {
    let bad = [1.0, 0.1, 0.0, 0.0, 0.3, 0.01, 0.0, 0.1, 0.0, 0.1];
    assert!(!Consistency::of(&bad).is_physical());
    let j = pseudo_inertia(&bad);
    let p = project(&j, 1e-6);
    assert!(p.symmetric_eigenvalues().iter().all(|l| *l >= 1e-6 - 1e-15));
    assert!(Consistency::of(&from_pseudo_inertia(&p)).is_physical());
    // Idempotent, and nearer than another consistent matrix.
    assert!((project(&p, 1e-6) - p).norm() < 1e-12);
    let other = Matrix4::identity() * 0.2;
    assert!((p - j).norm() <= (other - j).norm());
    // The map and its inverse.
    let back = from_pseudo_inertia(&j);
    assert!(back.iter().zip(&bad).all(|(a, b)| (a - b).abs() < 1e-15));
}

#[test]
fn the_update_keeps_the_fixed_links_share() {
    // A moving link with a fixed child: the body is their merger.
    let model = semdyn::formats::urdf::read(
        r#"<robot name="r">
          <link name="base"/>
          <link name="arm"><inertial><origin xyz="0.2 0 0"/><mass value="2"/>
            <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
          <link name="tool"><inertial><origin xyz="0 0 0"/><mass value="0.5"/>
            <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
          <joint name="j" type="revolute"><parent link="base"/><child link="arm"/>
            <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="10" velocity="2"/></joint>
          <joint name="t" type="fixed"><parent link="arm"/><child link="tool"/>
            <origin xyz="0.4 0 0"/></joint></robot>"#,
    )
    .unwrap();
    let view = DynamicsView::new(&model);
    let terms = Terms {
        friction: FrictionTerms::CoulombViscous,
        armature: true,
    };
    let parameters = terms.parameters(&view);
    let mut pi = parameter_vector(&model, &terms, &Extras::of_model(&model));
    pi[0] += 0.3; // the body 0.3 kg heavier
    pi[1] += 0.1;
    pi[9] += 0.05;
    pi[10] = 0.4; // Coulomb
    pi[11] = 0.05; // viscous
    pi[12] = 0.02; // armature
    let updated = with_parameters(&model, &parameters, &pi).unwrap();
    let again = semdyn::dynamics::regressor::parameters(&DynamicsView::new(&updated.model));
    for k in 0..10 {
        assert!((again[k] - pi[k]).abs() < 1e-12, "{k}");
    }
    let tool = updated.model.link(updated.model.link_id("tool").unwrap());
    assert_eq!(tool.inertial().mass(), 0.5);
    let arm = updated.model.link(updated.model.link_id("arm").unwrap());
    assert!((arm.inertial().mass() - 2.3).abs() < 1e-12);
    let j = updated.model.movable_joints().next().unwrap();
    let d = j.dynamics.unwrap();
    assert_eq!((d.friction, d.damping), (0.4, 0.05));
    assert_eq!(updated.armature, vec![0.02]);
    // A parameter vector of another model is refused.
    assert!(with_parameters(&store(), &parameters, &pi).is_err());
}

#[test]
fn samples_leave_out_the_rows_near_a_reversal() {
    // A record of a 0.2 Hz sine on J1 (others still): the velocity reverses at the
    // sine's extremes.
    let mut text = String::from("t,phase");
    for name in ["q_d", "qd_d", "q", "qd", "tau", "tau_model", "current"] {
        for j in 1..=5 {
            text.push_str(&format!(",{name}{j}"));
        }
    }
    text.push('\n');
    let w = 2.0 * std::f64::consts::PI * 0.2;
    for k in 0..20_000 {
        let t = k as f64 * 1e-3;
        let q1 = 2.9 + 0.5 * (w * t).sin();
        let mut row = format!("{t:.3},track");
        for name in 0..7 {
            for j in 0..5 {
                let v = match (name, j) {
                    (0 | 2, 0) => q1,
                    (0 | 2, _) => 1.0,
                    (6, 0) => 0.1 * (w * t).cos(),
                    _ => 0.0,
                };
                row.push_str(&format!(",{v}"));
            }
        }
        text.push_str(&row);
        text.push('\n');
    }
    let record = Record::from_csv(&text).unwrap();
    let samples = Samples::of(&record, &SampleOptions::default()).unwrap();
    assert!((samples.band - 0.2).abs() < 0.15, "{}", samples.band);
    assert_eq!(samples.cutoff, (20.0 * samples.band).clamp(1.0, 100.0));
    let window = 1.5 / samples.cutoff;
    for (k, m) in samples.moving.iter().enumerate() {
        let t = record.t[samples.rows[k]];
        // Reversals of J1 at w·t = π/2 + nπ.
        let phase = (w * t - std::f64::consts::FRAC_PI_2).rem_euclid(std::f64::consts::PI);
        let distance = phase.min(std::f64::consts::PI - phase) / w;
        if distance < 0.8 * window {
            assert!(!m[0], "t = {t}: a row {distance} s from a reversal is used");
        }
        // The still joints never count as moving.
        assert!(!m[1] && !m[4]);
    }
    assert!(samples.moving.iter().filter(|m| m[0]).count() > samples.len() / 2);
    // A constant has no band.
    assert_eq!(band(&[1.0; 100], 1e-3), 0.0);
}
