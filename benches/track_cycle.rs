//! The controllers' compute per 1 kHz cycle: gravity compensation's `g(q)` (the
//! bus's angles to the holding torques, `GravityCompensation::torques`), and the
//! tracking controller in each scheme (the trajectory's sample, the velocity estimate
//! from the angles, the tracker's torques: the model's dynamics on the runtime
//! engine's workspace, the cascade or the PD, friction compensation). The bus and the
//! safety layer are `benches/bus_cycle.rs`'s. Besides criterion's estimate, 100 000
//! cycles are timed one by one and their p50, p99 and max printed, against the target
//! of a p99 at most 5 µs for `g(q)` and for the alternate law (the other schemes are
//! printed for comparison). Run: `cargo bench --bench track_cycle`.

use std::hint::black_box;
use std::time::{Duration, Instant};

use criterion::{Criterion, criterion_group, criterion_main};
use semdyn::bus::{ArmState, JointState};
use semdyn::control::friction::{Compensation, FrictionCompensation};
use semdyn::control::gravcomp::GravityCompensation;
use semdyn::control::tracking::{Desired, Gains, Scheme, Tracker, TrackerConfig};
use semdyn::control::trajectory::{Sine, Trajectory};
use semdyn::control::velocity::{Estimator, VelocityEstimator};
use semdyn::verify::{VerifyOptions, verify};
use semdyn::youbot::RawAngles;
use semdyn::youbot::angles::CandleOffsets;

/// The youBot's store model, verified (what the controllers are built from).
fn verified_store() -> semdyn::verify::Verified<semdyn::model::Model> {
    verify(
        semdyn::youbot::reference::store_model().unwrap(),
        &VerifyOptions::default().states(10),
        |_| (),
    )
    .unwrap()
}

struct Loop {
    sine: Sine,
    tracker: Tracker,
    estimator: VelocityEstimator,
    desired: Desired,
    qd: [f64; 5],
    k: usize,
}

impl Loop {
    fn new(scheme: Scheme) -> Loop {
        let offsets = CandleOffsets::quick_reference();
        let model = verified_store();
        let candle = *RawAngles::candle(&offsets).as_array();
        let mut config = TrackerConfig::new(scheme, Gains::thesis());
        config.friction = FrictionCompensation::youbot(Compensation::Breakaway, true);
        config.armature = semdyn::sim::plant::rotor_inertia();
        Loop {
            sine: Sine::new(&candle, &[0.1, 0.2, -0.2, 0.3, 0.4], 10.0).unwrap(),
            tracker: Tracker::new(&model, config).unwrap(),
            estimator: VelocityEstimator::new(Estimator::LowPass { hz: 50.0 }, 5, 1e-3).unwrap(),
            desired: Desired::default(),
            qd: [0.0; 5],
            k: 0,
        }
    }

    /// One cycle, the measured angles a little off the desired ones.
    fn cycle(&mut self) -> f64 {
        let t = self.k as f64 * 1e-3;
        self.k += 1;
        let d = &mut self.desired;
        self.sine.sample(t, &mut d.q, &mut d.qd, &mut d.qdd);
        let q: [f64; 5] = core::array::from_fn(|j| d.q[j] - 1e-3 * (t + j as f64).sin());
        self.estimator.update(&q, &mut self.qd);
        let out = self.tracker.cycle(&self.desired, &q, &self.qd).unwrap();
        out.total[0]
    }
}

/// Gravity compensation's compute: the angles of a cycle's state (a slow sine about
/// the candle) to the holding torques.
struct Gravity {
    controller: GravityCompensation,
    state: ArmState,
    candle: [f64; 5],
    k: usize,
}

impl Gravity {
    fn new() -> Gravity {
        let offsets = CandleOffsets::quick_reference();
        let model = verified_store();
        Gravity {
            controller: GravityCompensation::new(&model, offsets).unwrap(),
            state: ArmState {
                joints: [JointState::default(); 5],
                working_counter: 16,
                round_trip: Duration::ZERO,
            },
            candle: *RawAngles::candle(&offsets).as_array(),
            k: 0,
        }
    }

    fn cycle(&mut self) -> f64 {
        let t = self.k as f64 * 1e-3;
        self.k += 1;
        for (j, joint) in self.state.joints.iter_mut().enumerate() {
            joint.position = self.candle[j] + 0.3 * (t + j as f64).sin();
        }
        self.controller.torques(&self.state).unwrap().as_array()[0]
    }
}

/// The target on a cycle's compute p99.
const TARGET: Duration = Duration::from_micros(5);

/// 100 000 cycles timed one by one: p50, p99, max, and the p99 against [`TARGET`]
/// when `targeted`.
fn percentiles(name: &str, targeted: bool, mut cycle: impl FnMut() -> f64) {
    let mut times: Vec<Duration> = Vec::with_capacity(100_000);
    for _ in 0..100_000 {
        let t0 = Instant::now();
        let _ = black_box(cycle());
        times.push(t0.elapsed());
    }
    times.sort_unstable();
    let at = |p: f64| times[((times.len() - 1) as f64 * p).round() as usize];
    let verdict = match (targeted, at(0.99) <= TARGET) {
        (false, _) => String::new(),
        (true, pass) => format!(
            " (target p99 <= {TARGET:?}: {})",
            if pass { "met" } else { "NOT met" }
        ),
    };
    println!(
        "track_cycle/{name}: 100000 cycles timed one by one: p50 {:?}, p99 {:?}, max {:?}{verdict}",
        at(0.5),
        at(0.99),
        times[times.len() - 1]
    );
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("track_cycle");
    let mut g = Gravity::new();
    percentiles("gravity", true, || g.cycle());
    let _ = group.bench_function("gravity", |b| b.iter(|| black_box(g.cycle())));
    for scheme in Scheme::ALL {
        let mut l = Loop::new(scheme);
        percentiles(scheme.name(), scheme == Scheme::Alternate, || l.cycle());
        let mut l = Loop::new(scheme);
        let _ = group.bench_function(scheme.name(), |b| b.iter(|| black_box(l.cycle())));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
