//! Comparing two canonical models: the round-trip and equivalence tests' judge.

use super::tree::Model;

/// One way two models differ.
#[derive(Clone, Debug, PartialEq)]
pub struct Difference {
    /// The link, joint or frame concerned (as named in the first model).
    pub subject: String,
    /// What differs, with both values.
    pub what: String,
}

/// Options for [`compare`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CompareOptions {
    /// Largest allowed absolute difference of any coordinate.
    pub tolerance: f64,
    /// Whether link and joint names must match.
    pub names: bool,
    /// Whether an absent inertial differs from an authored zero (formats without the
    /// notion of absent, like DH tables, cannot keep it).
    pub inertial_presence: bool,
    /// Whether limits must match (DH and Featherstone sources may have none).
    pub limits: bool,
}

impl Default for CompareOptions {
    fn default() -> Self {
        CompareOptions {
            tolerance: 1e-12,
            names: true,
            inertial_presence: true,
            limits: true,
        }
    }
}

fn close(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// Every difference between `a` and `b`: topology (the parent array), joint types,
/// origins, axes, limits, mimics, damping and friction, inertias (mass, first moment,
/// rotational inertia about the link origin), named frames and gravity. Empty when they are the same model.
pub fn compare(a: &Model, b: &Model, opt: CompareOptions) -> Vec<Difference> {
    let mut d = Vec::new();
    let mut push = |subject: &str, what: String| {
        d.push(Difference {
            subject: subject.to_string(),
            what,
        })
    };
    if a.links().len() != b.links().len() {
        push(
            &a.name,
            format!("{} links vs {}", a.links().len(), b.links().len()),
        );
        return d;
    }
    for (la, lb) in a.links().iter().zip(b.links()) {
        let s = format!("link `{}`", la.name);
        if opt.names && la.name != lb.name {
            push(&s, format!("named `{}` in the other model", lb.name));
        }
        if opt.inertial_presence && la.inertial.is_authored() != lb.inertial.is_authored() {
            push(
                &s,
                format!(
                    "inertial {} vs {}",
                    presence(la.inertial.is_authored()),
                    presence(lb.inertial.is_authored())
                ),
            );
        }
        let (ca, cb) = (&la.inertial.effective(), &lb.inertial.effective());
        if !close(&[ca.mass], &[cb.mass], opt.tolerance) {
            push(&s, format!("mass {} vs {}", ca.mass, cb.mass));
        }
        if !close(
            ca.first_moment.as_slice(),
            cb.first_moment.as_slice(),
            opt.tolerance,
        ) {
            push(
                &s,
                format!(
                    "first moment {:?} vs {:?}",
                    ca.first_moment.as_slice(),
                    cb.first_moment.as_slice()
                ),
            );
        }
        if !close(
            ca.rotational.as_slice(),
            cb.rotational.as_slice(),
            opt.tolerance,
        ) {
            push(
                &s,
                format!(
                    "rotational inertia {:?} vs {:?}",
                    ca.rotational.as_slice(),
                    cb.rotational.as_slice()
                ),
            );
        }
    }
    for (ja, jb) in a.joints().iter().zip(b.joints()) {
        let s = format!("joint `{}`", ja.name);
        if opt.names && ja.name != jb.name {
            push(&s, format!("named `{}` in the other model", jb.name));
        }
        if ja.kind != jb.kind {
            push(&s, format!("{} vs {}", ja.kind.name(), jb.kind.name()));
        }
        if ja.parent != jb.parent {
            push(&s, format!("parent link {} vs {}", ja.parent, jb.parent));
        }
        let (oa, ob) = (ja.origin.as_coords(), jb.origin.as_coords());
        if !close(
            oa.translation.as_slice(),
            ob.translation.as_slice(),
            opt.tolerance,
        ) {
            push(
                &s,
                format!(
                    "origin translation {:?} vs {:?}",
                    oa.translation.as_slice(),
                    ob.translation.as_slice()
                ),
            );
        }
        if !close(
            oa.rotation.matrix().as_slice(),
            ob.rotation.matrix().as_slice(),
            opt.tolerance,
        ) {
            push(
                &s,
                format!(
                    "origin rotation {:?} vs {:?}",
                    oa.rotation.matrix().as_slice(),
                    ob.rotation.matrix().as_slice()
                ),
            );
        }
        if ja.kind.is_movable() && !close(ja.axis.as_slice(), jb.axis.as_slice(), opt.tolerance) {
            push(
                &s,
                format!("axis {:?} vs {:?}", ja.axis.as_slice(), jb.axis.as_slice()),
            );
        }
        if opt.limits && ja.limits != jb.limits {
            let same = match (ja.limits, jb.limits) {
                (Some(x), Some(y)) => close(
                    &[x.lower, x.upper, x.effort, x.velocity],
                    &[y.lower, y.upper, y.effort, y.velocity],
                    opt.tolerance,
                ),
                _ => false,
            };
            if !same {
                push(&s, format!("limits {:?} vs {:?}", ja.limits, jb.limits));
            }
        }
        if ja.mimic != jb.mimic {
            push(&s, format!("mimic {:?} vs {:?}", ja.mimic, jb.mimic));
        }
        let dynamics_match = match (ja.dynamics, jb.dynamics) {
            (Some(x), Some(y)) => close(
                &[x.damping, x.friction],
                &[y.damping, y.friction],
                opt.tolerance,
            ),
            (x, y) => x == y,
        };
        if !dynamics_match {
            push(
                &s,
                format!("dynamics {:?} vs {:?}", ja.dynamics, jb.dynamics),
            );
        }
    }
    if a.frames().len() != b.frames().len() {
        push(
            &a.name,
            format!("{} named frames vs {}", a.frames().len(), b.frames().len()),
        );
    } else {
        for (fa, fb) in a.frames().iter().zip(b.frames()) {
            let s = format!("frame `{}`", fa.name);
            let (pa, pb) = (fa.pose.as_coords(), fb.pose.as_coords());
            if (opt.names && fa.name != fb.name)
                || fa.link != fb.link
                || !close(
                    pa.translation.as_slice(),
                    pb.translation.as_slice(),
                    opt.tolerance,
                )
                || !close(
                    pa.rotation.matrix().as_slice(),
                    pb.rotation.matrix().as_slice(),
                    opt.tolerance,
                )
            {
                push(&s, "placement differs".to_string());
            }
        }
    }
    if !close(a.gravity.as_slice(), b.gravity.as_slice(), opt.tolerance) {
        push(
            &a.name,
            format!(
                "gravity {:?} vs {:?}",
                a.gravity.as_slice(),
                b.gravity.as_slice()
            ),
        );
    }
    d
}

fn presence(authored: bool) -> &'static str {
    if authored { "authored" } else { "absent" }
}
