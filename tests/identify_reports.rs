//! The identification numbers of docs/identification.md, measured on the emulated arm
//! (where the truth is known) and written to `reports/identify.md` with plots of
//! predicted against measured torque in `reports/identify-plots/`:
//!
//! - without current noise: every base parameter that carries at least 1 % of the
//!   torque within 1 % of the plant's truth, friction within 5 %;
//! - with the default noise: the held-out torque prediction within twice the
//!   current-noise floor, and as good as the truth's broadband;
//! - a plant with a 10 % heavier link 3 and the rotor inertias: both recovered, and
//!   tracking with the identified model beats tracking with the store model;
//! - a poor excitation: plain least squares gives non-physical bodies, the physical
//!   fit does not.

use std::fmt::Write as _;
use std::sync::atomic::AtomicBool;

use semdyn::control::friction::{Compensation, FrictionCompensation};
use semdyn::control::tracking::{Gains, Scheme, TrackerConfig};
use semdyn::identify::estimate::Method;
use semdyn::identify::identification::{Extras, Identification, Options};
use semdyn::identify::record::Record;
use semdyn::identify::stack::Parameter;
use semdyn::model::Model;
use semdyn::model::link::LinkInertial;
use semdyn::model::lint::{LintOptions, Severity, lint};
use semdyn::session::arm::{Arm, EmulatedArm, PlantOptions};
use semdyn::session::track::{Outcome, Plan, TrajectoryKind, excitation, run};
use semdyn::sim::plant::{Friction, rotor_inertia};
use semdyn::verify::{Verified, VerifyOptions, verify};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::{ArmJoint, JOINT_COUNT, RawAngles};

fn verified(model: Model) -> Verified<Model> {
    verify(model, &VerifyOptions::default().states(20), |_| ()).expect("the model verifies")
}

fn store() -> Model {
    semdyn::youbot::reference::store_model().unwrap()
}

fn candle() -> RawAngles {
    RawAngles::candle(&CandleOffsets::quick_reference())
}

/// The store model with link 3 `factor` times as dense.
fn heavier_link_3(factor: f64) -> Model {
    let mut m = store();
    let id = m.link_id("arm_link_3").unwrap();
    let mut c = m.link(id).inertial().effective();
    c.mass *= factor;
    c.first_moment *= factor;
    c.rotational *= factor;
    m.assume_inertial(id, LinkInertial::Authored(c));
    m
}

/// The plant's friction and rotor inertia: the truth's extras.
fn plant_extras() -> Extras {
    let f = ArmJoint::ALL.map(Friction::arm);
    Extras {
        coulomb: f.iter().map(|f| f.coulomb).collect(),
        viscous: f.iter().map(|f| f.viscous).collect(),
        armature: rotor_inertia().to_vec(),
    }
}

#[derive(Clone, Copy)]
enum Motion {
    /// The optimised Fourier excitation of all five joints.
    Fourier,
    /// The sine of every joint (the held-out trajectory).
    Sine,
    /// A slow sine far inside the limits: a poor excitation.
    Poor,
}

/// A run of all five joints under computed torque on the emulated arm.
fn record(
    motion: Motion,
    realism: PlantOptions,
    plant: Option<&Model>,
    controller: &Model,
    armature: [f64; JOINT_COUNT],
    friction: FrictionCompensation,
) -> Outcome {
    let mut tracker = TrackerConfig::new(Scheme::ComputedTorque, Gains::thesis());
    tracker.friction = friction;
    tracker.armature = armature;
    let mut arm = EmulatedArm::at(candle());
    arm.realism = realism;
    arm.plant = plant.map(|m| Box::new(m.clone()));
    let mut plan = Plan::new(verified(controller.clone()), tracker, Arm::Emulated(arm));
    plan.joints = ArmJoint::ALL.to_vec();
    plan.trajectory = match motion {
        Motion::Fourier => {
            let optimised = excitation(&ArmJoint::ALL, candle().as_array()).unwrap();
            TrajectoryKind::Fourier(optimised.trajectory)
        }
        Motion::Sine => TrajectoryKind::Sine {
            period: 10.0,
            margin: 0.5,
            velocity: 1.2,
        },
        Motion::Poor => TrajectoryKind::Sine {
            period: 10.0,
            margin: 0.5,
            velocity: 0.12,
        },
    };
    // Three periods of the excitation: what is left after filtering (the encoder's
    // ticks, the drive's current above the band) averages down.
    plan.duration = match motion {
        Motion::Fourier => 60.0,
        Motion::Sine | Motion::Poor => 20.0,
    };
    run(&plan, &AtomicBool::new(false), |_| ()).expect("the run starts")
}

/// The training and held-out (sine) records of one plant, with the store model as the
/// controller's and the published friction compensation.
fn pair(
    realism: PlantOptions,
    plant: Option<&Model>,
    training: Motion,
    armature: [f64; JOINT_COUNT],
) -> (Record, Record) {
    let prior = store();
    let train = record(
        training,
        realism,
        plant,
        &prior,
        armature,
        published_friction(),
    );
    let hold = record(
        Motion::Sine,
        realism,
        plant,
        &prior,
        armature,
        published_friction(),
    );
    (as_record(&train), as_record(&hold))
}

fn published_friction() -> FrictionCompensation {
    FrictionCompensation::youbot(Compensation::Coulomb, true)
}

fn as_record(o: &Outcome) -> Record {
    Record::from_csv(&o.csv()).expect("the record reads back")
}

/// No current noise; the encoder's ±1 tick keeps the bus's stale-data watchdog
/// seeing live inputs at rest.
fn quiet() -> PlantOptions {
    PlantOptions {
        current_noise_ma: 0,
        encoder_noise_ticks: 1,
        ..PlantOptions::realistic()
    }
}

fn reports() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("reports")
}

/// The largest relative error of the base parameters carrying ≥ 1 % of the torque
/// (rigid bodies and armature), and of friction, against the truth.
fn worst(id: &Identification) -> (f64, String, f64, String) {
    let truth = id.truth.as_ref().unwrap();
    let mut rigid = (0.0, String::new());
    for r in id.base_rows() {
        let t = r.truth.unwrap();
        let e = (r.identified - t).abs() / t.abs();
        let friction = r.description.starts_with("fc") || r.description.starts_with("fv");
        if r.effect >= 0.01 && !friction && e > rigid.0 {
            rigid = (e, r.description.clone());
        }
    }
    let mut friction = (0.0, String::new());
    for (k, p) in id.parameters.iter().enumerate() {
        if matches!(p, Parameter::Coulomb { .. } | Parameter::Viscous { .. }) {
            let e = (id.fit.pi[k] - truth[k]).abs() / truth[k].abs();
            if e > friction.0 {
                friction = (e, p.name());
            }
        }
    }
    (rigid.0, rigid.1, friction.0, friction.1)
}

fn model_checks(id: &Identification) -> (usize, bool) {
    let m = &id.updated.model;
    let errors = lint(m, &LintOptions::default()).count(Severity::Error);
    (
        errors,
        verify(m.clone(), &VerifyOptions::default().states(20), |_| ()).is_ok(),
    )
}

fn mrad(x: f64) -> String {
    format!("{:.2}", 1e3 * x)
}

fn demote(markdown: &str) -> String {
    markdown
        .lines()
        .map(|l| {
            if l.starts_with('#') {
                format!("##{l}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect()
}

#[test]
fn identification_recovers_the_emulated_arm() {
    let dir = reports();
    let plots = dir.join("identify-plots");
    std::fs::create_dir_all(&plots).unwrap();
    let prior = store();
    let none = [0.0; JOINT_COUNT];
    let datasheet = rotor_inertia();
    let truth_extras = plant_extras();
    let identify = |train: &Record, hold: &Record, truth: &Model, options: &Options| {
        Identification::run(
            &prior,
            train,
            Some(hold),
            Some((truth, &truth_extras)),
            options,
        )
        .unwrap()
    };
    let physical = Options {
        fit: semdyn::identify::estimate::FitOptions {
            method: Method::Physical,
            ..Default::default()
        },
        ..Options::default()
    };
    let mut s = String::from(
        "# Identification on the emulated arm\n\n\
         Every run: all five joints under computed torque (60 rad/s, the data sheet's armature, Coulomb and viscous compensation) on the emulated arm, recorded at 1 kHz (60 s of track phase for training, 20 s held out); the prior is the store model; the truth is the plant's model with its friction (Coulomb 0.8 × breakaway, viscous 0.1 N·m·s/rad) and the data sheet's rotor inertias. Training: the optimised Fourier excitation; held out: the sine of every joint. The fits are `semdyn identify`'s defaults (Coulomb and viscous friction, an armature per joint, the physical method). Generated by `cargo test --release --test identify_reports`.\n\n",
    );

    // 1. Without current noise.
    let (train, hold) = pair(quiet(), None, Motion::Fourier, datasheet);
    let clean = identify(&train, &hold, &prior, &physical);
    let (rigid, rigid_name, friction, friction_name) = worst(&clean);
    let _ = writeln!(
        s,
        "## 1. Without current noise\n\nThe current reading without noise (the encoder keeps ±1 tick). Largest error of a base parameter carrying at least 1 % of the torque: **{:.3} %** ({rigid_name}); of a friction parameter: **{:.2} %** ({friction_name}).\n",
        100.0 * rigid,
        100.0 * friction
    );
    s.push_str(&demote(&clean.markdown("The fit", None)));
    assert!(rigid < 0.01, "{rigid_name}: {rigid}");
    assert!(friction < 0.05, "{friction_name}: {friction}");
    assert!(clean.bodies.iter().all(|b| b.identified.is_physical()));
    assert!(clean.warnings.is_empty(), "{:?}", clean.warnings);

    // 2. The default noise.
    let (train, hold) = pair(PlantOptions::realistic(), None, Motion::Fourier, datasheet);
    let noisy = identify(&train, &hold, &prior, &physical);
    let h = noisy.holdout.as_ref().unwrap();
    let mut table = String::from(
        "| joint | identified, band | 2 × noise floor | identified, broadband | truth, broadband |\n|---|---|---|---|---|\n",
    );
    for j in 0..JOINT_COUNT {
        let truth = h.truth.as_ref().unwrap()[j];
        let _ = writeln!(
            table,
            "| J{} | {:.4} | {:.4} | {:.4} | {:.4} |",
            j + 1,
            h.identified[j].band,
            2.0 * noisy.floor[j],
            h.identified[j].broadband,
            truth.broadband
        );
        assert!(h.identified[j].band < 2.0 * noisy.floor[j], "J{}", j + 1);
        assert!(
            h.identified[j].broadband < 1.1 * truth.broadband,
            "J{}",
            j + 1
        );
    }
    let _ = writeln!(
        s,
        "## 2. With the default noise\n\nThe current reading's ±3 mA (a 2 mA standard deviation: the noise floor is 2 mA · kt · N per joint). On the held-out sine, the identified model's prediction against the filtered torque is below twice the floor on every joint, and against the torque as read it is as good as the truth's (what is left there is the noise and the drive's current above the band, which no rigid-body model predicts):\n\n{table}"
    );
    let mut names = Vec::new();
    for (name, svg) in noisy.plots() {
        std::fs::write(plots.join(format!("{name}.svg")), svg).unwrap();
        names.push(format!("identify-plots/{name}.svg"));
    }
    s.push_str(&demote(&noisy.markdown("The fit", Some(&names))));
    let (errors, ok) = model_checks(&noisy);
    assert_eq!(errors, 0);
    assert!(ok, "the identified model verifies");
    let text = semdyn::formats::urdf::write(&noisy.updated.model);
    let back = semdyn::formats::urdf::read(&text).unwrap();
    assert_eq!(
        lint(&back, &LintOptions::default()).count(Severity::Error),
        0
    );

    // 3. A heavier link 3 and the rotor inertia, recovered; tracking before and after.
    let heavy = heavier_link_3(1.1);
    let (train, hold) = pair(
        PlantOptions::realistic(),
        Some(&heavy),
        Motion::Fourier,
        none,
    );
    let recovered = identify(&train, &hold, &heavy, &physical);
    let rows = recovered.base_rows();
    let mut changed = String::from(
        "| base parameter | store model | identified | truth | error |\n|---|---|---|---|---|\n",
    );
    for r in &rows {
        let t = r.truth.unwrap();
        if (t - r.prior).abs() > 0.01 * t.abs() && r.effect >= 0.01 {
            let e = (r.identified - t) / t.abs();
            let _ = writeln!(
                changed,
                "| {} | {:.5} | {:.5} | {:.5} | {:+.3} % |",
                r.description,
                r.prior,
                r.identified,
                t,
                100.0 * e
            );
            assert!(e.abs() < 0.05, "{}: {e}", r.description);
        }
    }
    // Link 3's mass enters the largest mass combination.
    // The first base parameter led by link 3's mass (its combination with the masses
    // beyond it).
    let m3 = rows
        .iter()
        .find(|r| r.description.starts_with("m3"))
        .expect("a base parameter with m3");
    assert!((m3.identified - m3.prior).abs() > 0.5 * (m3.truth.unwrap() - m3.prior).abs());
    let armature: [f64; JOINT_COUNT] = core::array::from_fn(|j| recovered.updated.armature[j]);
    for j in 2..JOINT_COUNT {
        assert!(
            (armature[j] - datasheet[j]).abs() < 0.15 * datasheet[j],
            "J{}: {} against {}",
            j + 1,
            armature[j],
            datasheet[j]
        );
    }
    let identified_friction = {
        let Extras {
            coulomb, viscous, ..
        } = Extras::of_model(&recovered.updated.model);
        FrictionCompensation::new(
            Compensation::Coulomb,
            &coulomb,
            &coulomb,
            Some(&viscous),
            0.02,
        )
        .unwrap()
    };
    let before = record(
        Motion::Sine,
        PlantOptions::realistic(),
        Some(&heavy),
        &prior,
        none,
        published_friction(),
    );
    let after = record(
        Motion::Sine,
        PlantOptions::realistic(),
        Some(&heavy),
        &recovered.updated.model,
        armature,
        identified_friction,
    );
    let mut tracking = String::from(
        "| controller's model | J1 | J2 | J3 | J4 | J5 | faults |\n|---|---|---|---|---|---|---|\n",
    );
    for (name, o) in [
        ("the store model, no armature (before)", &before),
        (
            "the identified model, its armature and friction (after)",
            &after,
        ),
    ] {
        let _ = writeln!(
            tracking,
            "| {name} | {} | {} |",
            o.joints
                .iter()
                .map(|j| format!("{} / {}", mrad(j.max_abs_error), mrad(j.rms_error)))
                .collect::<Vec<_>>()
                .join(" | "),
            if o.faults.is_empty() {
                "none".to_string()
            } else {
                format!("{:?}", o.faults)
            }
        );
    }
    let worse = |o: &Outcome| o.joints.iter().map(|j| j.rms_error).sum::<f64>();
    assert!(after.faults.is_empty());
    assert!(
        worse(&after) < 0.5 * worse(&before),
        "{} against {}",
        worse(&after),
        worse(&before)
    );
    for j in 0..JOINT_COUNT {
        assert!(
            after.joints[j].rms_error < before.joints[j].rms_error,
            "J{}",
            j + 1
        );
    }
    let _ = writeln!(
        s,
        "## 3. A 10 % heavier link 3 and the rotor inertias\n\nThe plant: the store model with link 3 1.1 times as dense, and the data sheet's rotor inertias; the prior is the store model, so both are unknown to it. The base parameters that differ from the store model's by more than 1 % (and carry at least 1 % of the torque):\n\n{changed}\nThe armature identified per joint (kg·m²; J1's and J2's are one base parameter with link inertias, above): {}; the data sheet's: {}.\n\nTracking the held-out sine on the same plant, computed torque, max / RMS error in mrad:\n\n{tracking}",
        armature
            .iter()
            .map(|a| format!("{a:.4}"))
            .collect::<Vec<_>>()
            .join(", "),
        datasheet
            .iter()
            .map(|a| format!("{a:.4}"))
            .collect::<Vec<_>>()
            .join(", "),
    );

    s.push_str(&demote(&recovered.markdown("The fit", None)));

    // 4. A poor excitation.
    let (train, hold) = pair(PlantOptions::realistic(), None, Motion::Poor, datasheet);
    let poor = identify(&train, &hold, &prior, &physical);
    let nonphysical_ols = poor.bodies.iter().filter(|b| !b.ols.is_physical()).count();
    assert!(
        nonphysical_ols > 0,
        "plain least squares stays physical here"
    );
    assert!(poor.bodies.iter().all(|b| b.identified.is_physical()));
    assert!(
        !poor.warnings.is_empty(),
        "the poor excitation is warned about"
    );
    let ols = identify(
        &train,
        &hold,
        &prior,
        &Options {
            diagnose: false,
            ..Options::default()
        },
    );
    let mut compare = String::from(
        "| joint | OLS, held out (band) | physical, held out (band) |\n|---|---|---|\n",
    );
    let (ho, hp) = (
        ols.holdout.as_ref().unwrap(),
        poor.holdout.as_ref().unwrap(),
    );
    for j in 0..JOINT_COUNT {
        let _ = writeln!(
            compare,
            "| J{} | {:.4} | {:.4} |",
            j + 1,
            ho.identified[j].band,
            hp.identified[j].band
        );
    }
    let _ = writeln!(
        s,
        "## 4. A poor excitation\n\nTraining on the sine of every joint at a tenth of its speed (0.12 rad/s at most): {nonphysical_ols} of the five bodies of plain least squares are not physical, the physical fit's all are. Held-out torque prediction (RMS, N·m):\n\n{compare}"
    );
    s.push_str(&demote(&poor.markdown("The physical fit", None)));
    std::fs::write(dir.join("identify.md"), s).unwrap();
}
