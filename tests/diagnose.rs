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

/// A mutant made here, independently of the catalogue's code: the kind, the subject,
/// and the edited model.
struct Mutant {
    kind: Kind,
    subject: Vec<String>,
    model: Model,
}

fn parts(model: &Model, l: usize) -> Option<(f64, nalgebra::Vector3<f64>, nalgebra::Matrix3<f64>)> {
    let LinkInertial::Authored(i) = model.link(l).inertial() else {
        return None;
    };
    (i.mass > 0.0).then(|| (i.mass, i.com().unwrap(), i.about_com()))
}

fn with_link(
    model: &Model,
    l: usize,
    m: f64,
    c: nalgebra::Vector3<f64>,
    t: nalgebra::Matrix3<f64>,
) -> Model {
    let mut out = model.clone();
    out.assume_inertial(
        l,
        LinkInertial::Authored(InertiaCoords::from_com(m, &c, &t)),
    );
    out
}

fn mutants(model: &Model) -> Vec<Mutant> {
    use nalgebra::{Rotation3, Unit};
    let mut out = Vec::new();
    let links: Vec<usize> = (1..model.links().len())
        .filter(|&l| parts(model, l).is_some())
        .collect();
    for &l in &links {
        let (m, c, t) = parts(model, l).unwrap();
        let name = vec![model.link(l).name.clone()];
        let mut push = |kind, model| {
            out.push(Mutant {
                kind,
                subject: name.clone(),
                model,
            })
        };
        push(Kind::MassInGrams, with_link(model, l, m * 1000.0, c, t));
        push(Kind::MassInGrams, with_link(model, l, m / 1000.0, c, t));
        if c.norm() > 0.0 {
            push(
                Kind::ComInMillimetres,
                with_link(model, l, m, c * 1000.0, t),
            );
            let k = c.iamax();
            let mut f = c;
            f[k] = -f[k];
            push(Kind::ComSignFlipped, with_link(model, l, m, f, t));
            let shift = (nalgebra::Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
            push(
                Kind::InertiaAboutOrigin,
                with_link(model, l, m, c, t + shift),
            );
        }
        let mut u = t;
        u[(0, 0)] = t[(1, 1)];
        u[(1, 1)] = t[(0, 0)];
        if u != t {
            push(Kind::InertiaDiagonalPermuted, with_link(model, l, m, c, u));
        }
    }
    for (a, &la) in links.iter().enumerate() {
        if let Some(&lb) = links.get(a + 1) {
            let ((ma, ca, ta), (mb, cb, tb)) =
                (parts(model, la).unwrap(), parts(model, lb).unwrap());
            if (ma - mb).abs() > 1e-9 {
                let x = with_link(&with_link(model, la, mb, ca, ta), lb, ma, cb, tb);
                out.push(Mutant {
                    kind: Kind::MassesSwapped,
                    subject: vec![model.link(la).name.clone(), model.link(lb).name.clone()],
                    model: x,
                });
            }
        }
    }
    for (j, joint) in model.joints().iter().enumerate() {
        if !joint.kind().is_movable() {
            continue;
        }
        let name = vec![joint.name.clone()];
        let mut x = model.clone();
        *x.joint_mut(j).axis = -joint.axis();
        out.push(Mutant {
            kind: Kind::JointAxisSignFlipped,
            subject: name.clone(),
            model: x,
        });
        if joint.kind() != semdyn::model::JointKind::Prismatic {
            let mut x = model.clone();
            let mut o = *joint.origin_coords();
            o.rotation *=
                Rotation3::from_axis_angle(&Unit::new_normalize(joint.axis().into_inner()), 0.4646);
            x.joint_mut(j).assume_origin(o);
            out.push(Mutant {
                kind: Kind::JointOffset,
                subject: name.clone(),
                model: x,
            });
        }
        let o = *joint.origin_coords();
        if o.translation.norm() > 0.0 {
            let mut x = model.clone();
            let mut o2 = o;
            o2.translation *= 1000.0;
            x.joint_mut(j).assume_origin(o2);
            out.push(Mutant {
                kind: Kind::OriginXyzInMillimetres,
                subject: name.clone(),
                model: x,
            });
        }
    }
    let mut x = model.clone();
    x.gravity = -x.gravity;
    out.push(Mutant {
        kind: Kind::GravitySignFlipped,
        subject: vec![],
        model: x,
    });
    let mut x = model.clone();
    x.gravity *= 9.80665 / 9.81;
    out.push(Mutant {
        kind: Kind::GravityMagnitude,
        subject: vec![],
        model: x,
    });
    out
}

/// Diagnoses every mutant of `path` both ways; returns (cases, right, wrong list).
fn score(path: &str) -> (usize, usize, Vec<String>) {
    let original = model(path);
    let states = sample_states(&original, 16, 7, false);
    let reference = predict::table(&original, &states, false).unwrap();
    let mut cases = 0;
    let mut right = 0;
    let mut wrong = Vec::new();
    for m in mutants(&original) {
        let theirs = predict::table(&m.model, &states, false).unwrap();
        for (who, model, table) in [
            ("original", &original, &theirs),
            ("mutant", &m.model, &reference),
        ] {
            let d = diagnose(model, &Reference::Table(table.clone()), &Options::default()).unwrap();
            if d.verdict == Verdict::Agree {
                continue; // no effect above tolerance
            }
            cases += 1;
            let ok = d.verdict == Verdict::Explained
                && d.causes.first().is_some_and(|c| {
                    (c.kind == m.kind && same(&c.subject, &m.subject))
                        || c.indistinguishable_from
                            .iter()
                            .any(|a| a.kind == m.kind && same(&a.subject, &m.subject))
                });
            if ok {
                right += 1;
            } else {
                wrong.push(format!(
                    "{path} {who}: {} {:?} → {} {:?}",
                    m.kind,
                    m.subject,
                    d.verdict.name(),
                    d.causes.first().map(|c| (
                        c.kind,
                        c.subject.clone(),
                        c.residual_after.max,
                        d.residual_before.max
                    ))
                ));
            }
        }
    }
    (cases, right, wrong)
}

fn same(a: &[String], b: &[String]) -> bool {
    let mut a = a.to_vec();
    let mut b = b.to_vec();
    a.sort();
    b.sort();
    a == b
}

#[test]
fn single_mistakes_on_shipped_models_are_named() {
    let mut total = (0, 0);
    let mut all = Vec::new();
    for path in [
        "models/synthetic/planar2.urdf",
        "models/youbot/store.urdf",
        "models/panda7.urdf",
        "models/ur5.urdf",
    ] {
        let (c, r, w) = score(path);
        eprintln!("{path}: {r}/{c}");
        total.0 += c;
        total.1 += r;
        all.extend(w);
    }
    for w in &all {
        eprintln!("{w}");
    }
    assert!(
        total.1 as f64 >= 0.95 * total.0 as f64,
        "{}/{}",
        total.1,
        total.0
    );
}

/// Out-of-catalogue mistakes: a mass 30 % off, a CoM 1 cm off, a tensor doubled, a
/// joint origin 1 cm off, an axis tilted by 5°.
fn outside(model: &Model) -> Vec<(String, Model)> {
    use nalgebra::{Rotation3, Unit, Vector3};
    let mut out = Vec::new();
    for l in 1..model.links().len() {
        let Some((m, c, t)) = parts(model, l) else {
            continue;
        };
        let n = &model.link(l).name;
        out.push((format!("{n} mass ×1.3"), with_link(model, l, m * 1.3, c, t)));
        out.push((
            format!("{n} com +1 cm x"),
            with_link(model, l, m, c + Vector3::new(0.01, 0.0, 0.0), t),
        ));
        out.push((format!("{n} tensor ×2"), with_link(model, l, m, c, t * 2.0)));
    }
    for (j, joint) in model.joints().iter().enumerate() {
        if !joint.kind().is_movable() {
            continue;
        }
        let mut x = model.clone();
        let mut o = *joint.origin_coords();
        o.translation += Vector3::new(0.0, 0.01, 0.0);
        x.joint_mut(j).assume_origin(o);
        out.push((format!("{} origin +1 cm y", joint.name), x));
        let mut x = model.clone();
        let a = joint.axis().into_inner();
        let perp = if a.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let tilt =
            Rotation3::from_axis_angle(&Unit::new_normalize(a.cross(&perp)), 5f64.to_radians());
        *x.joint_mut(j).axis = Unit::new_normalize(tilt * a);
        out.push((format!("{} axis tilted 5°", joint.name), x));
    }
    out
}

#[test]
fn pairs_and_outside_mistakes() {
    let mut pairs = (0, 0);
    let mut outs = (0, 0);
    for path in [
        "models/synthetic/planar2.urdf",
        "models/youbot/store.urdf",
        "models/panda7.urdf",
    ] {
        let original = model(path);
        let states = sample_states(&original, 16, 7, false);
        let single = mutants(&original);
        for (k, a) in single.iter().enumerate().step_by(7) {
            let second = mutants(&a.model);
            let Some(b) = second
                .iter()
                .skip(k * 3 % second.len().max(1))
                .find(|b| b.subject != a.subject && b.kind != a.kind)
            else {
                continue;
            };
            let table = predict::table(&b.model, &states, false).unwrap();
            // Each mistake must change something on its own.
            let alone = predict::table(&a.model, &states, false).unwrap();
            if diagnose(&original, &Reference::Table(alone), &Options::default())
                .unwrap()
                .verdict
                == Verdict::Agree
            {
                continue;
            }
            let d = diagnose(&original, &Reference::Table(table), &Options::default()).unwrap();
            if d.verdict == Verdict::Agree {
                continue;
            }
            pairs.0 += 1;
            let named = |m: &Mutant| {
                d.causes
                    .iter()
                    .take(2)
                    .any(|c| c.kind == m.kind && same(&c.subject, &m.subject))
            };
            if d.verdict == Verdict::Explained && named(a) && named(b) {
                pairs.1 += 1;
            } else {
                eprintln!(
                    "pair {path}: {} {:?} + {} {:?} → {} {:?}",
                    a.kind,
                    a.subject,
                    b.kind,
                    b.subject,
                    d.verdict.name(),
                    d.causes
                        .iter()
                        .take(3)
                        .map(|c| (c.kind, c.subject.clone(), c.residual_after.max))
                        .collect::<Vec<_>>()
                );
            }
        }
        for (what, m) in outside(&original) {
            let table = predict::table(&m, &states, false).unwrap();
            let d = diagnose(&original, &Reference::Table(table), &Options::default()).unwrap();
            if d.verdict == Verdict::Agree {
                continue;
            }
            outs.0 += 1;
            if d.verdict == Verdict::Unexplained {
                outs.1 += 1;
            } else {
                eprintln!(
                    "outside {path}: {what} → {:?}",
                    d.causes
                        .iter()
                        .take(2)
                        .map(|c| (c.kind, c.subject.clone(), c.residual_after.max))
                        .collect::<Vec<_>>()
                );
            }
        }
    }
    eprintln!(
        "pairs {}/{}, outside {}/{}",
        pairs.1, pairs.0, outs.1, outs.0
    );
    assert!(pairs.1 as f64 >= 0.8 * pairs.0 as f64);
    assert!(outs.1 as f64 >= 0.9 * outs.0 as f64);
}

#[test]
fn a_whole_inertial_in_grams_and_an_inertial_rpy_in_degrees_are_named() {
    use nalgebra::Matrix3;
    let original = model("models/synthetic/inertial_rpy.urdf");
    let states = sample_states(&original, 16, 5, false);
    // link_b: mass and tensor both in grams.
    let l = original.link_id("link_b").unwrap();
    let (m, c, t) = parts(&original, l).unwrap();
    let grams = with_link(&original, l, m * 1000.0, c, t * 1000.0);
    // link_c: its inertial rpy's first non-zero angle written in degrees.
    let k = original.link_id("link_c").unwrap();
    let (mk, ck, tk) = parts(&original, k).unwrap();
    let r = original.link(k).source.inertial_axes.unwrap();
    let mut rpy = semdyn::model::rotation::to_rpy(&r);
    let i = rpy.iter().position(|a| *a != 0.0).unwrap();
    rpy[i] = rpy[i].to_degrees();
    let r2 = semdyn::model::rotation::from_rpy(rpy);
    let authored: Matrix3<f64> = r.matrix().transpose() * tk * r.matrix();
    let degrees = with_link(
        &original,
        k,
        mk,
        ck,
        r2.matrix() * authored * r2.matrix().transpose(),
    );
    for (kind, subject, wrong) in [
        (Kind::MassInGrams, "link_b", grams),
        (Kind::DegreesAsRadians, "link_c", degrees),
    ] {
        let table = predict::table(&wrong, &states, false).unwrap();
        let d = diagnose(&original, &Reference::Table(table), &Options::default()).unwrap();
        assert_eq!(d.verdict, Verdict::Explained, "{kind}");
        assert_eq!(
            (d.causes[0].kind, d.causes[0].subject.clone()),
            (kind, vec![subject.to_string()])
        );
    }
}
