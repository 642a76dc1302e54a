//! The checks that run on a built model (the ones that stop a model from being
//! built are [`ModelError`](crate::model::ModelError)s, mapped by
//! [`finding_for_error`](super::finding_for_error)).

use std::collections::HashMap;

use nalgebra::{Matrix3, Vector3};

use super::{Finding, LintOptions, Reference, Severity, check};
use crate::model::link::Aabb;
use crate::model::repair::{Defect, Moments, defect, moments, principal};
use crate::model::statics::body_poses;
use crate::model::{DynamicsView, JointKind, LinkInertial, Model};
use crate::semantics::InertiaCoords;

struct Out(Vec<Finding>);

impl Out {
    fn push(
        &mut self,
        check: super::LintCheck,
        severity: Severity,
        subject: &str,
        message: String,
    ) {
        self.0.push(Finding {
            check,
            severity,
            subject: subject.to_string(),
            message,
        });
    }
}

pub(super) fn run(model: &Model, options: &LintOptions) -> Vec<Finding> {
    let mut out = Out(Vec::new());
    notes(model, &mut out);
    names(model, &mut out);
    mimic(model, &mut out);
    joints(model, &mut out);
    inertials(model, &mut out);
    subtrees(model, &mut out);
    extents(model, &mut out);
    twins(model, &mut out);
    hazards(model, &mut out);
    if let Some(r) = &options.reference {
        reference(model, r, &mut out);
    }
    out.0
}

fn notes(model: &Model, out: &mut Out) {
    for n in &model.notes {
        // Parser notes concern the two readers and element order; an ignored KDL
        // joint offset is a parsing ambiguity resolved the way KDL itself does.
        let (check, severity) = match n.check {
            "kdl.offset" => (check::PARSE, Severity::Info),
            _ => (check::TWO_READERS, Severity::Warning),
        };
        out.push(check, severity, &n.subject, n.message.clone());
    }
}

fn names(model: &Model, out: &mut Out) {
    for j in model.joints() {
        if model.link_id(&j.name).is_some() {
            out.push(
                check::NAMES,
                Severity::Warning,
                &j.name,
                format!(
                    "joint `{}` has the name of a link; consumers that put links and joints in one frame namespace (Pinocchio) get two frames of one name",
                    j.name
                ),
            );
        }
    }
}

fn mimic(model: &Model, out: &mut Out) {
    for j in model.joints() {
        let Some(m) = &j.mimic else { continue };
        let Some(target) = model.joint_id(&m.joint).map(|t| model.joint(t)) else {
            continue; // the builder refuses a missing target
        };
        let problem = if target.name == j.name {
            Some("mimics itself".to_string())
        } else if target.mimic.is_some() {
            Some(format!(
                "mimics `{}`, itself a mimic joint (chained mimics)",
                target.name
            ))
        } else if !target.kind.is_movable() {
            Some(format!("mimics `{}`, a fixed joint", target.name))
        } else {
            None
        };
        match problem {
            Some(p) => out.push(check::MIMIC, Severity::Error, &j.name, format!("joint `{}` {p}", j.name)),
            None => out.push(
                check::MIMIC,
                Severity::Info,
                &j.name,
                format!(
                    "joint `{}` = {}·`{}` + {}: MuJoCo's URDF import, KDL and Pinocchio (mimic=false, the default) treat it as an independent joint; semdyn's engines couple it, as Pinocchio's mimic=true does (its torque goes to `{}`)",
                    j.name, m.multiplier, m.joint, m.offset, m.joint
                ),
            ),
        }
    }
}

fn joints(model: &Model, out: &mut Out) {
    for j in model.joints() {
        let name = &j.name;
        if j.kind.is_movable()
            && let Some(a) = j.source.authored_axis
        {
            let norm = a.norm();
            if (norm - 1.0).abs() > 1e-6 {
                out.push(
                    check::AXIS_NORM,
                    Severity::Warning,
                    name,
                    format!(
                        "joint `{name}`: axis ({} {} {}) has norm {norm:.6}; semdyn normalises it, consumers that do not scale joint quantities by {norm:.6}",
                        a.x, a.y, a.z
                    ),
                );
            }
            for (k, c) in a.iter().enumerate() {
                if *c != 0.0 && c.abs() < 1e-6 * norm {
                    out.push(
                        check::AXIS_SNAP,
                        Severity::Info,
                        name,
                        format!(
                            "joint `{name}`: axis component {} = {c:e} is almost zero; snap it to 0 if the axis is meant to be principal",
                            ["x", "y", "z"][k]
                        ),
                    );
                }
            }
        }
        limits(j, out);
        if let Some([r, p, y]) = j.source.origin_rpy
            && p.cos().abs() < 1e-3
            && p.cos().abs() > 0.0
        {
            out.push(
                check::RPY_SINGULAR,
                Severity::Info,
                name,
                format!(
                    "joint `{name}`: origin rpy ({r} {p} {y}) is within 1e-3 of pitch ±π/2; roll and yaw are not unique there, compare rotation matrices"
                ),
            );
        }
        let t = j.origin.as_coords().translation.norm();
        if t > 10.0 {
            out.push(
                check::SCALE,
                Severity::Warning,
                name,
                format!("joint `{name}`: origin {t:.3} m from the parent frame; millimetres?"),
            );
        }
    }
}

fn limits(j: &crate::model::Joint, out: &mut Out) {
    let name = &j.name;
    let Some(l) = j.limits else {
        if matches!(j.kind, JointKind::Revolute | JointKind::Prismatic) {
            out.push(
                check::LIMITS,
                Severity::Warning,
                name,
                format!(
                    "{} joint `{name}` has no limits (URDF requires <limit> for it)",
                    j.kind.name()
                ),
            );
        }
        return;
    };
    if !j.kind.is_movable() {
        return;
    }
    let has_range = j.kind != JointKind::Continuous;
    if has_range && l.lower > l.upper {
        out.push(
            check::LIMITS,
            Severity::Error,
            name,
            format!(
                "joint `{name}`: lower limit {} > upper limit {}",
                l.lower, l.upper
            ),
        );
    } else if has_range && l.lower == l.upper {
        out.push(
            check::LIMITS,
            Severity::Warning,
            name,
            format!(
                "joint `{name}`: lower = upper = {}: the joint cannot move",
                l.lower
            ),
        );
    }
    if l.effort <= 0.0 || l.velocity <= 0.0 {
        out.push(
            check::LIMITS,
            Severity::Warning,
            name,
            format!(
                "joint `{name}`: effort limit {} and velocity limit {} must be positive",
                l.effort, l.velocity
            ),
        );
    }
    if j.kind == JointKind::Prismatic
        && (l.lower.abs() > 10.0 || l.upper.abs() > 10.0 || l.velocity > 10.0)
    {
        out.push(
            check::SCALE,
            Severity::Warning,
            name,
            format!(
                "prismatic joint `{name}`: limits [{}, {}] m, velocity {} m/s; millimetres?",
                l.lower, l.upper, l.velocity
            ),
        );
    }
    if j.kind.is_rotational() {
        if l.velocity > 50.0 {
            out.push(
                check::SCALE,
                Severity::Warning,
                name,
                format!(
                    "joint `{name}`: velocity limit {} rad/s; degrees per second?",
                    l.velocity
                ),
            );
        }
        if has_range
            && (l.lower.abs() > 2.0 * std::f64::consts::PI + 0.01
                || l.upper.abs() > 2.0 * std::f64::consts::PI + 0.01)
        {
            out.push(
                check::SCALE,
                Severity::Warning,
                name,
                format!(
                    "joint `{name}`: limits [{}, {}] exceed a full turn; degrees?",
                    l.lower, l.upper
                ),
            );
        }
    }
}

fn inertials(model: &Model, out: &mut Out) {
    let mut tensors: HashMap<[u64; 6], Vec<String>> = HashMap::new();
    for (i, link) in model.links().iter().enumerate() {
        let name = &link.name;
        let moving = model
            .link(i)
            .parent_joint
            .is_some_and(|j| model.joint(j).kind.is_movable());
        let LinkInertial::Authored(inertia) = &link.inertial else {
            if moving && model.children(i).next().is_none() {
                out.push(
                    check::PRESENCE,
                    Severity::Info,
                    name,
                    format!("link `{name}` has no <inertial>; semdyn treats it as massless (see the consumer table)"),
                );
            }
            continue;
        };
        let c = inertia;
        let m = c.mass;
        let about_com = c.about_com();
        // The physical errors are the repair's predicate (crate::model::repair).
        let defect = defect(c);
        if let Some(Defect::NegativeMass { mass }) = defect {
            out.push(
                check::MASS,
                Severity::Error,
                name,
                format!("link `{name}`: mass {mass} kg is negative"),
            );
            continue;
        }
        if m == 0.0 {
            if moving {
                out.push(
                    check::MASS,
                    Severity::Warning,
                    name,
                    format!("link `{name}` is moved by a joint but has mass 0"),
                );
            }
            if let Some(Defect::MasslessWithTensor { principal: p }) = defect {
                out.push(
                    check::MASS,
                    Severity::Error,
                    name,
                    format!(
                        "link `{name}`: mass 0 with a non-zero rotational inertia (principal {:.4e}, {:.4e}, {:.4e}) is not a rigid body",
                        p[0], p[1], p[2]
                    ),
                );
            } else {
                out.push(
                    check::PRESENCE,
                    Severity::Info,
                    name,
                    format!("link `{name}` has an authored all-zero inertial"),
                );
            }
            continue;
        }
        if m < 1e-5 {
            out.push(
                check::TINY_MASS,
                Severity::Warning,
                name,
                format!("link `{name}`: mass {m:e} kg < 1e-5 kg (Gazebo drops such links; simulators go unstable)"),
            );
        }
        if m > 200.0 {
            out.push(
                check::SCALE,
                Severity::Warning,
                name,
                format!("link `{name}`: mass {m} kg; grams?"),
            );
        }
        if let Some(com) = c.com()
            && com.norm() > 2.0
        {
            out.push(
                check::SCALE,
                Severity::Warning,
                name,
                format!(
                    "link `{name}`: CoM {:.3} m from the link origin; millimetres?",
                    com.norm()
                ),
            );
        }
        let Moments { lambda, tol } = moments(c);
        if let Some(Defect::NegativeMoment { .. }) = defect {
            out.push(
                check::PRINCIPAL,
                Severity::Error,
                name,
                format!(
                    "link `{name}`: principal moments about the CoM ({:.6e}, {:.6e}, {:.6e}) kg·m² include a negative one: the tensor is not positive definite",
                    lambda[0], lambda[1], lambda[2]
                ),
            );
            continue;
        }
        if lambda[0] <= tol {
            out.push(
                check::PRINCIPAL,
                Severity::Warning,
                name,
                format!(
                    "link `{name}`: a principal moment is zero ({:.6e}, {:.6e}, {:.6e}) kg·m² with mass {m} kg (MuJoCo refuses, PyBullet zeroes the tensor)",
                    lambda[0], lambda[1], lambda[2]
                ),
            );
        }
        if let Some(Defect::Triangle { excess, .. }) = defect {
            out.push(
                check::TRIANGLE,
                Severity::Error,
                name,
                format!(
                    "link `{name}`: principal moments ({:.6e}, {:.6e}, {:.6e}) kg·m² violate the triangle inequality: {:.6e} + {:.6e} < {:.6e} (by {excess:.3e})",
                    lambda[0], lambda[1], lambda[2], lambda[0], lambda[1], lambda[2]
                ),
            );
        }
        if (about_com - Matrix3::identity()).norm() < 1e-12 {
            out.push(
                check::PLACEHOLDER,
                Severity::Warning,
                name,
                format!("link `{name}`: the inertia about the CoM is the identity (1 kg·m²), a placeholder (a 0.1 m cube would weigh ~600 kg)"),
            );
        }
        // Copy-paste shows in the numbers as written, not in the tensor recomputed
        // about the CoM (whose round-off depends on the CoM).
        let t = link.source.authored_tensor.unwrap_or(about_com);
        let key = [
            t[(0, 0)].to_bits(),
            t[(0, 1)].to_bits(),
            t[(0, 2)].to_bits(),
            t[(1, 1)].to_bits(),
            t[(1, 2)].to_bits(),
            t[(2, 2)].to_bits(),
        ];
        tensors.entry(key).or_default().push(name.clone());
        about_origin(name, m, c, tol, out);
    }
    let mut repeated: Vec<Vec<String>> = tensors.into_values().filter(|v| v.len() >= 3).collect();
    repeated.sort();
    for links in repeated {
        out.push(
            check::PLACEHOLDER,
            Severity::Warning,
            &links[0],
            format!(
                "links {} share one inertia tensor exactly: placeholders or copy-paste",
                links
                    .iter()
                    .map(|l| format!("`{l}`"))
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        );
    }
}

/// A4: when the authored tensor minus the parallel-axis term is still a physical
/// tensor, it may have been given about the link origin rather than the CoM.
fn about_origin(name: &str, m: f64, c: &InertiaCoords<f64>, tol: f64, out: &mut Out) {
    let Some(com) = c.com() else { return };
    let d2 = com.norm_squared();
    let shift = (Matrix3::identity() * d2 - com * com.transpose()) * m;
    if shift.trace() < 0.5 * c.about_com().trace() {
        return;
    }
    let reduced = principal(&(c.about_com() - shift));
    if reduced[0] > tol && reduced[0] + reduced[1] >= reduced[2] - tol {
        out.push(
            check::ABOUT_ORIGIN,
            Severity::Info,
            name,
            format!(
                "link `{name}`: the tensor stays physical after removing m·(|c|²·1 − c·cᵀ) for the CoM {:.4} m away (principal {:.3e}, {:.3e}, {:.3e}): is it given about the link origin instead of the CoM?",
                d2.sqrt(), reduced[0], reduced[1], reduced[2]
            ),
        );
    }
}

/// L19: at q = 0, every movable joint must move some mass (prismatic) or some
/// inertia about its axis (revolute); otherwise `M(q)` is singular.
fn subtrees(model: &Model, out: &mut Out) {
    let view = DynamicsView::new(model);
    let Ok(poses) = body_poses(&view, &vec![0.0; view.dof()]) else {
        return;
    };
    let n = view.bodies().len();
    // Every body's inertia about the root origin in root axes, summed over subtrees.
    let mut sub: Vec<InertiaCoords<f64>> = view
        .bodies()
        .iter()
        .zip(&poses)
        .map(|(b, x)| b.inertia.as_coords().transform(x))
        .collect();
    for i in (1..n).rev() {
        let p = view.bodies()[i].parent.unwrap_or(0);
        sub[p] = sub[p].add(&sub[i]);
    }
    for i in 1..n {
        let b = &view.bodies()[i];
        let axis = poses[i].rotation * b.axis.into_inner();
        let joint = b
            .joint
            .map_or(b.name.clone(), |j| model.joint(j).name.clone());
        let moved = if b.kind.is_rotational() {
            let about = sub[i].shift(&poses[i].translation);
            axis.dot(&(about.rotational * axis))
        } else {
            sub[i].mass
        };
        if moved <= 1e-12 {
            out.push(
                check::SUBTREE,
                Severity::Error,
                &joint,
                format!(
                    "joint `{joint}` moves {} (at q = 0): the mass matrix is singular",
                    if b.kind.is_rotational() {
                        "no inertia about its axis"
                    } else {
                        "no mass"
                    }
                ),
            );
        }
    }
}

/// L22–L24: the inertia against the link's size, the CoM against its extent.
fn extents(model: &Model, out: &mut Out) {
    for (i, link) in model.links().iter().enumerate() {
        let LinkInertial::Authored(inertia) = &link.inertial else {
            continue;
        };
        let c = inertia;
        if c.mass <= 0.0 {
            continue;
        }
        let name = &link.name;
        let com = c.com().unwrap_or_else(Vector3::zeros);
        let lambda = principal(&c.about_com());
        if let Some(g) = link.source.geometry {
            geometry(name, c.mass, &com, &lambda, &g, out);
        }
        // The kinematic extent: segments from the link origin to each child joint.
        let ends: Vec<Vector3<f64>> = model
            .children(i)
            .map(|k| model.joint(k - 1).origin.as_coords().translation)
            .collect();
        let length = ends.iter().map(|e| e.norm()).fold(0.0, f64::max);
        if length < 0.05 {
            continue;
        }
        let distance = ends
            .iter()
            .map(|e| distance_to_segment(&com, e))
            .fold(f64::INFINITY, f64::min);
        // Half the link length, and at least 4 cm: wrist links carry their CoM a few
        // centimetres behind the joint without being wrong. Info only: a link's body
        // can reach beyond the segment between its joints (Panda link 3); the
        // geometry box and the reference model are the stronger evidence.
        if distance > (0.5 * length).max(0.04) {
            out.push(
                check::COM_INSIDE,
                Severity::Info,
                name,
                format!(
                    "link `{name}`: CoM ({:.4}, {:.4}, {:.4}) m is {:.4} m from the line to its child joint{} ({:.4} m long): in the wrong frame?",
                    com.x, com.y, com.z, distance,
                    if ends.len() > 1 { "s" } else { "" }, length
                ),
            );
        }
    }
}

fn distance_to_segment(p: &Vector3<f64>, end: &Vector3<f64>) -> f64 {
    let l2 = end.norm_squared();
    let t = if l2 > 0.0 {
        (p.dot(end) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (p - end * t).norm()
}

fn geometry(
    name: &str,
    m: f64,
    com: &Vector3<f64>,
    lambda: &Vector3<f64>,
    g: &Aabb,
    out: &mut Out,
) {
    let size = g.size();
    let half_diagonal = size.norm() / 2.0;
    if half_diagonal <= 0.0 {
        return;
    }
    let gyration = (lambda[2].max(0.0) / m).sqrt();
    if gyration > half_diagonal {
        out.push(
            check::GYRATION,
            Severity::Warning,
            name,
            format!(
                "link `{name}`: radius of gyration {gyration:.4} m exceeds the geometry's half-diagonal {half_diagonal:.4} m"
            ),
        );
    }
    // A solid box of the geometry's size: trace of its inertia = m·(a² + b² + c²)/6.
    let box_trace = m * size.norm_squared() / 6.0;
    let trace = lambda.sum();
    if box_trace > 0.0 && (trace > 10.0 * box_trace || trace < 0.01 * box_trace) {
        out.push(
            check::MAGNITUDE,
            Severity::Warning,
            name,
            format!(
                "link `{name}`: inertia trace {trace:.3e} kg·m² vs {box_trace:.3e} for a solid box of its geometry ({:.3}×{:.3}×{:.3} m) at {m} kg",
                size.x, size.y, size.z
            ),
        );
    }
    let margin = 0.01_f64.max(0.1 * size.max());
    if !g.contains(com, margin) {
        out.push(
            check::COM_INSIDE,
            Severity::Warning,
            name,
            format!(
                "link `{name}`: CoM ({:.4}, {:.4}, {:.4}) m lies outside its geometry's box [{:.3}, {:.3}]×[{:.3}, {:.3}]×[{:.3}, {:.3}] (margin {margin:.3} m)",
                com.x, com.y, com.z, g.min.x, g.max.x, g.min.y, g.max.y, g.min.z, g.max.z
            ),
        );
    }
}

/// L27: links whose names differ only by left/right should have the same mass
/// and principal moments.
fn twins(model: &Model, out: &mut Out) {
    let swaps = [
        ("left", "right"),
        ("_l", "_r"),
        ("l_", "r_"),
        ("Left", "Right"),
    ];
    for link in model.links() {
        for (l, r) in swaps {
            if !link.name.contains(l) {
                continue;
            }
            let twin = link.name.replacen(l, r, 1);
            let Some(t) = model.link_id(&twin).map(|t| model.link(t)) else {
                continue;
            };
            let (a, b) = (link.inertial.effective_role(), t.inertial.effective_role());
            let (ma, mb) = (a.mass(), b.mass());
            let (pa, pb) = (
                principal(&a.as_coords().about_com()),
                principal(&b.as_coords().about_com()),
            );
            let rel = |x: f64, y: f64| (x - y).abs() / x.abs().max(y.abs()).max(f64::MIN_POSITIVE);
            if rel(ma, mb) > 0.05
                || (0..3).any(|k| rel(pa[k], pb[k]) > 0.05 && pa[k].max(pb[k]) > 1e-12)
            {
                out.push(
                    check::TWINS,
                    Severity::Warning,
                    &link.name,
                    format!(
                        "links `{}` and `{twin}` look like mirror twins but differ: mass {ma} vs {mb} kg, principal moments ({:.3e}, {:.3e}, {:.3e}) vs ({:.3e}, {:.3e}, {:.3e})",
                        link.name, pa[0], pa[1], pa[2], pb[0], pb[1], pb[2]
                    ),
                );
            }
            break;
        }
    }
}

fn hazards(model: &Model, out: &mut Out) {
    let root = model.root();
    if root.inertial.mass() > 0.0 {
        out.push(
            check::ROOT_INERTIA,
            Severity::Info,
            &root.name,
            format!(
                "root link `{}` has an inertia ({} kg): KDL drops it (kdl_parser warns), so KDL's total mass is short by that much; fixed-base joint torques are unaffected",
                root.name,
                root.inertial.mass()
            ),
        );
    }
    for link in model.links() {
        if let (Some(r), Some(t)) = (link.source.inertial_axes, link.source.authored_tensor) {
            let p = principal(&t);
            if p[2] - p[0] > 1e-9 * p[2].abs() && r.angle() > 1e-12 {
                out.push(
                    check::INERTIAL_RPY,
                    Severity::Info,
                    &link.name,
                    format!(
                        "link `{}`: the inertial frame is rotated ({:.4} rad) and the tensor is anisotropic ({:.3e} … {:.3e}): loaders that drop or misapply the rotation get different dynamics",
                        link.name,
                        r.angle(),
                        p[0],
                        p[2]
                    ),
                );
            }
        }
        if !link.inertial.is_authored() && link.source.has_geometry {
            out.push(
                check::ABSENT_WITH_GEOMETRY,
                Severity::Info,
                &link.name,
                format!(
                    "link `{}` has geometry but no <inertial>: MuJoCo infers a mass from the geometry, PyBullet uses 1 kg, KDL/Pinocchio/urdf-rs/semdyn use 0",
                    link.name
                ),
            );
        }
    }
    let view = DynamicsView::new(model);
    for j in model.joints() {
        if j.kind.is_movable() {
            continue;
        }
        let angle = j.origin.as_coords().rotation.angle();
        // What is fused across this joint: the child and everything fixed below it;
        // what it is fused into: the parent's merged body.
        let fused = fixed_subtree_mass(model, j.child);
        let body = view.placement(j.parent).body;
        let into: f64 = view.bodies()[body]
            .links
            .iter()
            .filter(|&&l| !is_fixed_descendant(model, l, j.child))
            .map(|&l| model.link(l).inertial.mass())
            .sum();
        if angle > 1e-9 && fused > 0.0 && into > 0.0 {
            out.push(
                check::FIXED_ROTATION,
                Severity::Info,
                &j.name,
                format!(
                    "fixed joint `{}` rotates by {angle:.4} rad between massive parts: `{}`'s body ({into} kg) and `{}` with what is fixed to it ({fused} kg): fusing must rotate the child inertia before the parallel-axis shift (MuJoCo fusestatic got it wrong)",
                    j.name,
                    model.link(j.parent).name,
                    model.link(j.child).name
                ),
            );
        }
    }
    let g = model.gravity;
    let down = Vector3::new(0.0, 0.0, -1.0);
    if g.norm() == 0.0 {
        out.push(
            check::GRAVITY,
            Severity::Info,
            &model.name,
            "gravity is zero: every gravity torque will be zero".to_string(),
        );
    } else if (g.normalize() - down).norm() > 1e-9 {
        out.push(
            check::GRAVITY,
            Severity::Info,
            &model.name,
            format!(
                "gravity ({} {} {}) m/s² is not along −z of the root",
                g.x, g.y, g.z
            ),
        );
    }
}

/// The mass of `link` and of every link fixed below it.
fn fixed_subtree_mass(model: &Model, link: usize) -> f64 {
    let mut total = 0.0;
    let mut stack = vec![link];
    while let Some(l) = stack.pop() {
        total += model.link(l).inertial.mass();
        stack.extend(
            model
                .children(l)
                .filter(|&c| !model.joint(c - 1).kind.is_movable()),
        );
    }
    total
}

/// Whether `link` is `top` or fixed below it.
fn is_fixed_descendant(model: &Model, link: usize, top: usize) -> bool {
    let mut l = link;
    loop {
        if l == top {
            return true;
        }
        match model.link(l).parent_joint {
            Some(j) if !model.joint(j).kind.is_movable() => l = model.joint(j).parent,
            _ => return false,
        }
    }
}

/// L41: CoMs compared with a reference model of the same robot in a common pose.
fn reference(model: &Model, r: &Reference, out: &mut Out) {
    // Mass and (when massive) CoM of `link` in the root frame at `q`.
    type Reading = Result<(f64, Option<Vector3<f64>>), String>;
    let com_in_root = |m: &Model, q: &[f64], link: &str| -> Reading {
        let id = m
            .link_id(link)
            .ok_or_else(|| format!("`{}` has no link `{link}`", m.name))?;
        let x = crate::model::statics::link_pose(&DynamicsView::new(m), q, id)
            .map_err(|e| format!("`{}` at the common pose: {e}", m.name))?;
        let inertia = m.link(id).inertial.effective_role();
        let c = inertia.as_coords();
        Ok((c.mass, c.com().map(|com| x.transform_point(&com))))
    };
    for (ours, theirs) in &r.links {
        let (a, b) = match (
            com_in_root(model, &r.q_model, ours),
            com_in_root(&r.model, &r.q_reference, theirs),
        ) {
            (Ok(a), Ok(b)) => (a, b),
            (Err(e), _) | (_, Err(e)) => {
                out.push(
                    check::REFERENCE,
                    Severity::Warning,
                    ours,
                    format!("cannot compare `{ours}` with {}: {e}", r.description),
                );
                continue;
            }
        };
        let ((m1, c1), (m2, c2)) = (a, b);
        let mass_rel = (m1 - m2).abs() / m1.abs().max(m2.abs()).max(f64::MIN_POSITIVE);
        let (Some(c1), Some(c2)) = (c1, c2) else {
            if mass_rel > 0.1 {
                out.push(
                    check::REFERENCE,
                    Severity::Warning,
                    ours,
                    format!(
                        "link `{ours}`: mass {m1} kg, {} gives {m2} kg for `{theirs}`",
                        r.description
                    ),
                );
            }
            continue;
        };
        let d = (c1 - c2).norm();
        if d > r.tolerance || mass_rel > 0.1 {
            out.push(
                check::REFERENCE,
                Severity::Warning,
                ours,
                format!(
                    "link `{ours}`: CoM ({:.4}, {:.4}, {:.4}) m and mass {m1} kg in the common pose, {} gives ({:.4}, {:.4}, {:.4}) m and {m2} kg for `{theirs}`: {:.1} mm apart (Δx {:.1}, Δy {:.1}, Δz {:.1} mm in the root frame)",
                    c1.x, c1.y, c1.z, r.description, c2.x, c2.y, c2.z, d * 1000.0,
                    (c1.x - c2.x) * 1000.0, (c1.y - c2.y) * 1000.0, (c1.z - c2.z) * 1000.0
                ),
            );
        }
    }
}
