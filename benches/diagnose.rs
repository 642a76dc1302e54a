//! `diagnose` on a 7-DoF arm (panda7) with 64 states (32 at rest, 32 moving): every
//! single-mistake hypothesis against a table with one mistake, and the pair search
//! against a table with two. Targets: under 1 s and under 10 s.

use criterion::{Criterion, criterion_group, criterion_main};
use semdyn::diagnose::{Options, Reference, Verdict, diagnose, predict, sample_states};
use semdyn::model::{LinkInertial, Model};
use semdyn::semantics::InertiaCoords;

fn panda() -> Model {
    semdyn::formats::read(
        concat!(env!("CARGO_MANIFEST_DIR"), "/models/panda7.urdf").as_ref(),
        None,
    )
    .expect("panda7 reads")
}

/// `model` with link `name`'s mass and CoM scaled.
fn scaled(model: &Model, name: &str, mass: f64, com: f64) -> Model {
    let l = model.link_id(name).expect("link");
    let i = model.link(l).inertial().effective();
    let mut out = model.clone();
    let c = i.com().expect("massive") * com;
    out.assume_inertial(
        l,
        LinkInertial::Authored(InertiaCoords::from_com(i.mass * mass, &c, &i.about_com())),
    );
    out
}

fn bench(c: &mut Criterion) {
    let model = panda();
    let states = sample_states(&model, 64, 1, false);
    let one =
        predict::table(&scaled(&model, "panda_link4", 1000.0, 1.0), &states, false).expect("table");
    let two = predict::table(
        &scaled(
            &scaled(&model, "panda_link4", 1000.0, 1.0),
            "panda_link6",
            1.0,
            1000.0,
        ),
        &states,
        false,
    )
    .expect("table");
    let singles = Options {
        pairs: false,
        ..Options::default()
    };
    let (one, two) = (Reference::Table(one), Reference::Table(two));
    assert_eq!(
        diagnose(&model, &one, &singles).expect("diagnosis").verdict,
        Verdict::Explained
    );
    assert_eq!(
        diagnose(&model, &two, &Options::default())
            .expect("diagnosis")
            .verdict,
        Verdict::Explained
    );
    let mut g = c.benchmark_group("diagnose_panda7_64_states");
    let _ = g.sample_size(10);
    let _ = g.bench_function("single_mistakes", |b| {
        b.iter(|| diagnose(&model, &one, &singles))
    });
    let _ = g.bench_function("two_mistakes", |b| {
        b.iter(|| diagnose(&model, &two, &Options::default()))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
