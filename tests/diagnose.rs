//! `diagnose` on mutants made here, in both directions.

use semdyn::diagnose::{Kind, Options, Reference, Verdict, diagnose, predict, sample_states};
use semdyn::model::{LinkInertial, Model};
use semdyn::semantics::InertiaCoords;

fn model(path: &str) -> Model {
    semdyn::formats::read(
        std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(path)
            .as_ref(),
        None,
    )
    .unwrap()
}

#[test]
fn grams_on_planar2() {
    let model = model("models/synthetic/planar2.urdf");
    let mut wrong = model.clone();
    let l = model.link_id("link2").unwrap();
    let i = model.link(l).inertial().effective();
    let (m, c, t) = (i.mass, i.com().unwrap(), i.about_com());
    wrong.assume_inertial(
        l,
        LinkInertial::Authored(InertiaCoords::from_com(m * 1000.0, &c, &t)),
    );
    let states = sample_states(&model, 8, 1, false);
    let table = predict::table(&wrong, &states, false).unwrap();
    let d = diagnose(&model, &Reference::Table(table), &Options::default()).unwrap();
    eprintln!(
        "{:#?}",
        d.causes
            .iter()
            .map(|c| (c.kind, &c.subject, &c.parameters, c.residual_after.max))
            .collect::<Vec<_>>()
    );
    assert_eq!(d.verdict, Verdict::Explained);
    assert_eq!(d.causes[0].kind, Kind::MassInGrams);
}
