//! The tracking numbers of docs/tracking.md, measured on the emulated arm and written
//! to `reports/`:
//!
//! - `track-thesis.md`: the seed thesis's experiment (joints 4 and 5, the 10 s sine
//!   with a 0.5 rad margin, table 4.1 gains, the alternate scheme) beside the thesis's
//!   numbers, with its moving average of 10 and with a low-pass of the encoder
//!   differences; then the gains tuned by `session::track::tune` beside the thesis's.
//!   Target: max error ≤ 7.8 mrad on J4 and ≤ 31.7 mrad on J5, a tenth of the
//!   thesis's.
//! - `track-robustness.md`: each row a run with one thing changed.
//! - `track-fourier.md`: all five joints on the optimised Fourier excitation.

use std::fmt::Write as _;
use std::sync::atomic::AtomicBool;

use semdyn::control::friction::{Compensation, FrictionCompensation};
use semdyn::control::gravcomp::ModelAngles;
use semdyn::control::tracking::{Gains, PdGains, Scheme, TrackerConfig};
use semdyn::control::velocity::Estimator;
use semdyn::model::Model;
use semdyn::session::arm::{Arm, EmulatedArm, PlantOptions};
use semdyn::session::track::{Outcome, Plan, TrajectoryKind, excitation, run, tune};
use semdyn::verify::{Verified, VerifyOptions, verify};
use semdyn::youbot::angles::CandleOffsets;
use semdyn::youbot::{ArmJoint, RawAngles};

/// The thesis's maximum errors (its §4.1), J4 and J5 \[rad\].
const THESIS: [f64; 2] = [0.0779, 0.3171];

fn verified(model: Model) -> Verified<Model> {
    verify(model, &VerifyOptions::default().states(20), |_| ()).expect("the model verifies")
}

fn store() -> Verified<Model> {
    verified(semdyn::youbot::reference::store_model().unwrap())
}

/// youbot_description's arm chain, in raw angles.
fn description() -> Verified<Model> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let model = semdyn::formats::read(&root.join("models/youbot/description.urdf"), None)
        .unwrap()
        .chain_to("arm_link_5")
        .unwrap();
    verified(model)
}

fn candle() -> RawAngles {
    RawAngles::candle(&CandleOffsets::quick_reference())
}

/// One run's settings, the defaults being the thesis's experiment on the realistic
/// emulated arm with the low-pass estimator.
#[derive(Clone)]
struct Case {
    scheme: Scheme,
    gains: Gains,
    estimator: Estimator,
    realism: PlantOptions,
    plant_scale: f64,
    raw_model: bool,
    armature: bool,
    friction: Compensation,
    viscous: bool,
    joints: Vec<ArmJoint>,
    trajectory: TrajectoryKind,
    duration: f64,
    approach: f64,
}

impl Case {
    fn thesis() -> Case {
        Case {
            scheme: Scheme::Alternate,
            gains: Gains::thesis(),
            estimator: Estimator::LowPass { hz: 50.0 },
            realism: PlantOptions::realistic(),
            plant_scale: 1.0,
            raw_model: false,
            armature: false,
            friction: Compensation::Off,
            viscous: false,
            joints: vec![ArmJoint::J4, ArmJoint::J5],
            trajectory: TrajectoryKind::Sine {
                period: 10.0,
                margin: 0.5,
                velocity: 1.2,
            },
            duration: 20.0,
            approach: 0.3,
        }
    }

    /// The modern reference: computed torque at 60 rad/s with the data sheet's
    /// armature and Coulomb plus viscous compensation.
    fn computed_torque() -> Case {
        let gains = Gains::thesis();
        assert_eq!(gains.joint[3].pd, PdGains::critical(60.0));
        Case {
            scheme: Scheme::ComputedTorque,
            gains,
            armature: true,
            friction: Compensation::Coulomb,
            viscous: true,
            ..Case::thesis()
        }
    }

    fn run(&self) -> Outcome {
        let controller = if self.raw_model {
            description()
        } else {
            store()
        };
        let mut tracker = TrackerConfig::new(self.scheme, self.gains.clone());
        tracker.friction = FrictionCompensation::youbot(self.friction, self.viscous);
        if self.raw_model {
            tracker.angles = ModelAngles::Raw;
        }
        if self.armature {
            tracker.armature = semdyn::sim::plant::rotor_inertia();
        }
        let mut arm = EmulatedArm::at(candle());
        arm.realism = self.realism;
        arm.plant_scale = self.plant_scale;
        let mut plan = Plan::new(controller, tracker, Arm::Emulated(arm));
        plan.estimator = self.estimator;
        plan.joints = self.joints.clone();
        plan.trajectory = self.trajectory.clone();
        plan.duration = self.duration;
        plan.approach_velocity = self.approach;
        run(&plan, &AtomicBool::new(false), |_| ()).expect("the run starts")
    }
}

fn mrad(x: f64) -> String {
    format!("{:.2}", 1e3 * x)
}

fn faults(o: &Outcome) -> String {
    if o.faults.is_empty() {
        "no".into()
    } else {
        o.faults
            .iter()
            .map(|f| format!("**yes**: {f}"))
            .collect::<Vec<_>>()
            .join("; ")
    }
}

fn reports() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("reports")
}

fn gains_table(g: &Gains) -> String {
    let mut s = String::from(
        "| joint | position P | position I | velocity P | velocity I |\n|---|---|---|---|---|\n",
    );
    for (k, j) in g.joint.iter().enumerate().skip(3) {
        let _ = writeln!(
            s,
            "| J{} | {:.3} | {:.3} | {:.3} | {:.3} |",
            k + 1,
            j.position.kp,
            j.position.ki,
            j.velocity.kp,
            j.velocity.ki
        );
    }
    s
}

#[test]
fn the_thesis_experiment_beats_its_numbers_tenfold_and_tuned_gains_do_better() {
    // The thesis's moving average of 10 in the velocity loop.
    let moving = Case {
        estimator: Estimator::MovingAverage { window: 10 },
        ..Case::thesis()
    }
    .run();
    // A first-order low-pass of the encoder differences at 50 Hz.
    let low = Case::thesis().run();
    assert!(low.faults.is_empty(), "{:?}", low.faults);
    assert!(
        low.passed(),
        "the thesis's experiment with the low-pass: {:?}",
        low.json()
    );
    let (e4, e5) = (low.joints[0].max_abs_error, low.joints[1].max_abs_error);
    assert!(e4 <= THESIS[0] / 10.0, "J4 max error {e4} rad");
    assert!(e5 <= THESIS[1] / 10.0, "J5 max error {e5} rad");

    // Tuning on one period, approaching faster, then the whole check with the result.
    let tuned = tune(Gains::thesis(), &[ArmJoint::J4, ArmJoint::J5], 4, |gains| {
        Ok(Case {
            gains: gains.clone(),
            duration: 10.0,
            approach: 1.0,
            ..Case::thesis()
        }
        .run())
    })
    .unwrap();
    assert!(tuned.score <= tuned.initial_score);
    let with_tuned = Case {
        gains: tuned.gains.clone(),
        ..Case::thesis()
    }
    .run();
    assert!(with_tuned.passed(), "{:?}", with_tuned.json());
    let score = |o: &Outcome| o.joints.iter().map(|j| j.max_abs_error).sum::<f64>();
    assert!(
        score(&with_tuned) <= score(&low),
        "tuned {} against the thesis's gains {}",
        score(&with_tuned),
        score(&low)
    );
    std::fs::write(
        reports().join("track-tuned-gains.toml"),
        tuned.gains.to_toml(),
    )
    .unwrap();

    // The report, with plots of the low-pass run.
    let dir = reports();
    let plots = dir.join("track-thesis-plots");
    std::fs::create_dir_all(&plots).unwrap();
    let mut files = Vec::new();
    for (name, svg) in low.plots() {
        std::fs::write(plots.join(format!("{name}.svg")), svg).unwrap();
        files.push(format!("track-thesis-plots/{name}.svg"));
    }
    let mut s = String::from(
        "# Tracking: the seed thesis's experiment on the emulated arm\n\n\
         Joints 4 and 5 track the thesis's sine (eq. 3.52: T_f = 10 s, amplitude from the joint limits less 0.5 rad and from a peak rate of 1.2 rad/s, started at its lowest point, where it is at rest) for 20 s, the other joints held at the candle, with the thesis's table 4.1 gains (sums per cycle) in the alternate scheme `τ = τ_PI + C(q, q̇)·q̇ + g(q)` (eq. 3.48) on the store model, the desired velocity fed forward into the velocity set-point (§3.5.3). The emulated arm is the `track` default (docs/tracking.md §\"The emulated arm\"): rotor inertia the controller's model does not have, a 0.5 ms current loop, encoder quantisation and ±2 ticks of noise, whole mA, the published friction, one cycle of bus delay; the plant integrated by the Featherstone-style engine, the controller on the typed engine.\n\n\
         Generated by `cargo test --release --test track_reports` (tests/track_reports.rs); one run is `semdyn track --estimator moving-average` or `semdyn track` (the low-pass is the default).\n\n\
         | run | J4 max (mrad) | J5 max (mrad) | J4 RMS (mrad) | J5 RMS (mrad) | tripped |\n|---|---|---|---|---|---|\n",
    );
    let _ = writeln!(
        s,
        "| the thesis, on the real arm (§4.1) | {} | {} | – | – | – |",
        mrad(THESIS[0]),
        mrad(THESIS[1])
    );
    let _ = writeln!(
        s,
        "| target: a tenth of the thesis's | {} | {} | – | – | – |",
        mrad(THESIS[0] / 10.0),
        mrad(THESIS[1] / 10.0)
    );
    for (name, o) in [
        ("thesis gains, moving average of 10", &moving),
        ("thesis gains, low-pass 50 Hz", &low),
        ("tuned gains, low-pass 50 Hz", &with_tuned),
    ] {
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {} | {} | {} |",
            mrad(o.joints[0].max_abs_error),
            mrad(o.joints[1].max_abs_error),
            mrad(o.joints[0].rms_error),
            mrad(o.joints[1].rms_error),
            faults(o)
        );
    }
    let _ = writeln!(
        s,
        "\nWith the thesis's moving average of 10 finite differences in the loop, its (N − 1)/2 = 4.5 cycles of delay on top of the bus's cycle and the current loop make J5's velocity loop (P = 1.5 N·m·s/rad on about 0.009 kg·m², nearly all of it rotor inertia) ring: it reached the safety layer's velocity limit {}. The thesis used the average to read its tuning plots; the low-pass (a delay of about 3 cycles at 50 Hz, and no ringing) is what `semdyn track` uses by default.\n",
        if moving.faults.is_empty() {
            "nowhere in this run".to_string()
        } else {
            format!(
                "after {:.2} s of the track phase",
                moving.track_cycles as f64 / 1000.0
            )
        }
    );
    let _ = writeln!(
        s,
        "## Tuned gains\n\nThe procedure of docs/tracking.md §\"Tuning\" (coordinate search on the four gains of each joint, ×1.5 or ÷1.5 kept when the sum of the joints' max errors over one period falls by 2 %), from the thesis's gains: {} runs, {} steps kept, the score (J4 + J5 max error) from {} to {} mrad. The tuned gains are in `reports/track-tuned-gains.toml` (`semdyn track --gains reports/track-tuned-gains.toml`).\n\nThe thesis's gains (table 4.1):\n\n{}\nTuned:\n\n{}",
        tuned.runs,
        tuned.steps.len(),
        mrad(tuned.initial_score),
        mrad(tuned.score),
        gains_table(&Gains::thesis()),
        gains_table(&tuned.gains)
    );
    let _ = writeln!(s, "## The thesis's gains, low-pass run in detail\n");
    s.push_str(&low.body(Some(&files), false));
    std::fs::write(dir.join("track-thesis.md"), s).unwrap();

    robustness(&tuned.gains);
}

/// The robustness table (called from the test above, which has the tuned gains).
fn robustness(tuned: &Gains) {
    let alternate = Case {
        gains: tuned.clone(),
        ..Case::thesis()
    };
    let ct = Case::computed_torque();
    type Change = fn(&mut Case);
    let rows: [(&str, Change); 7] = [
        ("baseline (the `track` defaults)", |_| {}),
        ("plant 10 % heavier", |c| c.plant_scale = 1.1),
        ("friction × 1.5", |c| c.realism.friction = 1.5),
        ("rotor inertia in the plant, not in the model", |c| {
            c.armature = false
        }),
        ("controller on youbot_description.urdf (raw angles)", |c| {
            c.raw_model = true
        }),
        ("one extra cycle of latency", |c| {
            c.realism.extra_latency = 1
        }),
        ("encoder noise doubled (±4 ticks)", |c| {
            c.realism.encoder_noise_ticks = 4
        }),
    ];
    let mut s = String::from(
        "# Tracking: robustness on the emulated arm\n\n\
         Each row a run of joints 4 and 5 on the thesis's sine (20 s) with one thing changed from the `track` defaults. Two controllers: the alternate scheme with the tuned gains (`reports/track-tuned-gains.toml`), and computed torque at 60 rad/s with the data sheet's armature and Coulomb plus viscous compensation. The alternate scheme uses no `M(q)`, so the rotor-inertia row changes nothing for it; the rotor inertia is in every row's plant. Generated by `cargo test --release --test track_reports`.\n\n\
         | change | alternate J4 max (mrad) | alternate J5 max (mrad) | tripped | computed torque J4 max (mrad) | computed torque J5 max (mrad) | tripped |\n|---|---|---|---|---|---|---|\n",
    );
    for (name, change) in rows {
        let (mut a, mut c) = (alternate.clone(), ct.clone());
        change(&mut a);
        change(&mut c);
        let (oa, oc) = (a.run(), c.run());
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {} | {} | {} | {} |",
            mrad(oa.joints[0].max_abs_error),
            mrad(oa.joints[1].max_abs_error),
            faults(&oa),
            mrad(oc.joints[0].max_abs_error),
            mrad(oc.joints[1].max_abs_error),
            faults(&oc)
        );
        if name.starts_with("baseline") {
            assert!(
                oa.passed() && oc.passed(),
                "{:?} {:?}",
                oa.json(),
                oc.json()
            );
        }
    }
    std::fs::write(reports().join("track-robustness.md"), s).unwrap();
}

#[test]
fn all_five_joints_track_the_optimised_fourier_excitation() {
    let joints = ArmJoint::ALL.to_vec();
    let optimised = excitation(&joints, candle().as_array()).unwrap();
    assert!(optimised.condition < optimised.initial_condition / 10.0);
    let trajectory = TrajectoryKind::Fourier(optimised.trajectory.clone());
    let ct = Case {
        joints: joints.clone(),
        trajectory: trajectory.clone(),
        ..Case::computed_torque()
    }
    .run();
    let alternate = Case {
        joints,
        trajectory,
        ..Case::thesis()
    }
    .run();
    assert!(ct.passed(), "{:?}", ct.json());
    let dir = reports();
    let plots = dir.join("track-fourier-plots");
    std::fs::create_dir_all(&plots).unwrap();
    let mut files = Vec::new();
    for (name, svg) in ct.plots() {
        std::fs::write(plots.join(format!("{name}.svg")), svg).unwrap();
        files.push(format!("track-fourier-plots/{name}.svg"));
    }
    let mut s = format!(
        "# Tracking: all five joints on the optimised Fourier excitation\n\n\
         The excitation for identification (docs/tracking.md §\"The Fourier excitation\"): four harmonics per joint, T_f = 10 s, starting at rest, each joint within its limits less 0.5 rad (at most 1 rad), 0.8 rad/s and 2 rad/s² about the candle; its coefficients by Nelder–Mead on cond(K) of the stacked regressor's {} base columns: **cond(K) = {:.1}** after {} iterations, from {:.1} at the start. Tracked for 20 s (two periods). Generated by `cargo test --release --test track_reports`; one run is `semdyn track --joints all --trajectory fourier --controller computed-torque --armature datasheet --friction-comp coulomb --friction-viscous`.\n\n\
         | joint | computed torque max (mrad) | RMS (mrad) | alternate (thesis-form gains) max (mrad) | RMS (mrad) |\n|---|---|---|---|---|\n",
        optimised.base_columns,
        optimised.condition,
        optimised.iterations,
        optimised.initial_condition
    );
    for (c, a) in ct.joints.iter().zip(&alternate.joints) {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} |",
            c.joint,
            mrad(c.max_abs_error),
            mrad(c.rms_error),
            mrad(a.max_abs_error),
            mrad(a.rms_error)
        );
    }
    let _ = writeln!(
        s,
        "\nFaults: computed torque {}; alternate {}.\n\n## Computed torque in detail\n",
        faults(&ct),
        faults(&alternate)
    );
    s.push_str(&ct.body(Some(&files), false));
    std::fs::write(dir.join("track-fourier.md"), s).unwrap();
}
