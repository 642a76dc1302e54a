//! URDF: the joint frame is the child link frame, `rpy` is fixed-axis X-Y-Z
//! (`R = Rz(yaw)·Ry(pitch)·Rx(roll)`), and a link's `<inertial>` gives the mass, the
//! CoM as the origin of an inertial frame with its own `rpy`, and the rotational
//! inertia about the CoM in that frame's axes.
//!
//! The file is read twice, by two independent readers:
//!
//! 1. semdyn's own strict pass over the XML (roxmltree), which builds the model. It
//!    keeps what URDF loaders lose: an *absent* `<inertial>` versus an authored zero,
//!    element order, duplicate elements, and every number that does not parse. A
//!    value like `ixx="abc"` is an error naming the link and the attribute, never a
//!    silent zero (urdfdom-based loaders set it to zero: docs/oracles.md §"Pinocchio quirks", P7).
//! 2. `urdf-rs`, as the second reader: where its reading of a pose, an axis or an
//!    inertial differs from ours, the model carries a note the lint reports
//!    (docs/field-reports.md §"KDL and kdl_parser", B5; lint check L7).
//!
//! URDF has no gravity and no named frames: [`write()`] writes a gravity other than
//! (0, 0, −9.81) as the comment `<!-- semdyn:gravity x y z -->` (which [`read`] reads
//! back and other consumers ignore), and named frames as massless links on fixed
//! joints.
//!
//! ```
//! let model = semdyn::formats::urdf::read(r#"
//!   <robot name="pendulum">
//!     <link name="base"/>
//!     <link name="arm">
//!       <inertial>
//!         <origin xyz="0.5 0 0"/>
//!         <mass value="2"/>
//!         <inertia ixx="0" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
//!       </inertial>
//!     </link>
//!     <joint name="shoulder" type="continuous">
//!       <parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
//!     </joint>
//!   </robot>"#)?;
//! assert_eq!(model.dof(), 1);
//! // The CoM 0.5 m along x: first moment m·c = 1 kg·m.
//! assert_eq!(model.link(1).inertial().effective().first_moment.x, 1.0);
//! # Ok::<(), semdyn::formats::FormatError>(())
//! ```

use std::fmt::Write as _;

use nalgebra::{Matrix3, Rotation3, Vector3};
use roxmltree::{Document, Node};

use super::common::{FormatError, link_inertia, mass_com_tensor};
use crate::model::roles::JointOrigin;
use crate::model::{
    Aabb, JointDynamics, JointKind, JointSource, JointSpec, Limits, LinkInertial, LinkSource,
    Mimic, Model, ModelBuilder, SourceFormat, rotation,
};

/// Reads a URDF document.
pub fn read(text: &str) -> Result<Model, FormatError> {
    let doc = Document::parse(text).map_err(|e| FormatError::Xml(e.to_string()))?;
    let robot = doc.root_element();
    if robot.tag_name().name() != "robot" {
        return Err(FormatError::Structure {
            element: format!("<{}>", robot.tag_name().name()),
            message: "the root element of a URDF must be <robot>".to_string(),
        });
    }
    let name = robot.attribute("name").unwrap_or("robot");
    let mut b = ModelBuilder::new(name);
    b.format(SourceFormat::Urdf);
    let mut ours = Reading::default();
    for node in robot.children() {
        if let Some(text) = node.text().filter(|_| node.is_comment()) {
            read_gravity_comment(text, &mut b)?;
            continue;
        }
        if !node.is_element() {
            continue;
        }
        match node.tag_name().name() {
            "link" => read_link(node, &mut b, &mut ours)?,
            "joint" => read_joint(node, &mut b, &mut ours)?,
            _ => {}
        }
    }
    // Linear: each node looks at most MAX ancestors up.
    let deep = doc
        .descendants()
        .any(|n| n.ancestors().nth(MAX_SECOND_READER_DEPTH).is_some());
    second_reader(text, deep, &ours, &mut b);
    Ok(b.build()?)
}

/// URDF has no gravity; semdyn writes a non-standard one as a comment that other
/// consumers ignore, `<!-- semdyn:gravity x y z -->` (m/s², root frame), and reads it
/// back.
const GRAVITY_COMMENT: &str = " semdyn:gravity";

fn read_gravity_comment(text: &str, b: &mut ModelBuilder) -> Result<(), FormatError> {
    let Some(rest) = text.strip_prefix(GRAVITY_COMMENT) else {
        return Ok(());
    };
    let bad = || FormatError::Attribute {
        element: "<!-- semdyn:gravity -->".to_string(),
        attribute: "gravity".to_string(),
        value: rest.trim().to_string(),
        expected: "is not three numbers".to_string(),
    };
    let v: Vec<f64> = rest
        .split_whitespace()
        .map(str::parse)
        .collect::<Result<_, _>>()
        .map_err(|_| bad())?;
    match v.as_slice() {
        [x, y, z] => {
            b.gravity(Vector3::new(*x, *y, *z));
            Ok(())
        }
        _ => Err(bad()),
    }
}

/// Deepest nesting the second reader is run on.
const MAX_SECOND_READER_DEPTH: usize = 64;

/// What our pass read, for the comparison with urdf-rs.
#[derive(Default)]
struct Reading {
    joints: Vec<(String, [f64; 3], [f64; 3], [f64; 3])>,
    inertials: Vec<(String, f64, [f64; 3], [f64; 3], [f64; 6])>,
}

fn element_name(kind: &str, node: Node<'_, '_>) -> String {
    match node.attribute("name") {
        Some(n) => format!("{kind} `{n}`"),
        None => format!("{kind} (unnamed, line {})", line(node)),
    }
}

fn line(node: Node<'_, '_>) -> u32 {
    node.document().text_pos_at(node.range().start).row
}

fn required_name(kind: &str, node: Node<'_, '_>) -> Result<String, FormatError> {
    match node.attribute("name") {
        Some(n) if !n.trim().is_empty() => Ok(n.to_string()),
        Some(_) => Err(FormatError::Structure {
            element: format!("{kind} (line {})", line(node)),
            message: format!("<{kind}> has an empty `name`"),
        }),
        None => Err(FormatError::Structure {
            element: element_name(kind, node),
            message: format!("<{kind}> has no `name` attribute"),
        }),
    }
}

/// The single child element `tag`, an error when there are several.
fn only_child<'a, 'i>(
    node: Node<'a, 'i>,
    tag: &str,
    element: &str,
) -> Result<Option<Node<'a, 'i>>, FormatError> {
    let mut it = node
        .children()
        .filter(|c| c.is_element() && c.tag_name().name() == tag);
    let first = it.next();
    if let Some(second) = it.next() {
        return Err(FormatError::Structure {
            element: element.to_string(),
            message: format!(
                "more than one <{tag}> (line {} and line {}): ambiguous",
                first.map_or(0, line),
                line(second)
            ),
        });
    }
    Ok(first)
}

fn number(node: Node<'_, '_>, attribute: &str, element: &str) -> Result<Option<f64>, FormatError> {
    let Some(raw) = node.attribute(attribute) else {
        return Ok(None);
    };
    let bad = |expected: &str| FormatError::Attribute {
        element: element.to_string(),
        attribute: attribute.to_string(),
        value: raw.to_string(),
        expected: expected.to_string(),
    };
    match raw.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v)),
        Ok(_) => Err(bad("is not a finite number")),
        Err(_) => Err(bad("is not a number")),
    }
}

fn required_number(node: Node<'_, '_>, attribute: &str, element: &str) -> Result<f64, FormatError> {
    number(node, attribute, element)?.ok_or_else(|| FormatError::Structure {
        element: element.to_string(),
        message: format!(
            "<{}> has no `{attribute}` attribute",
            node.tag_name().name()
        ),
    })
}

fn triple(
    node: Node<'_, '_>,
    attribute: &str,
    element: &str,
) -> Result<Option<[f64; 3]>, FormatError> {
    let Some(raw) = node.attribute(attribute) else {
        return Ok(None);
    };
    let bad = |expected: &str| FormatError::Attribute {
        element: element.to_string(),
        attribute: attribute.to_string(),
        value: raw.to_string(),
        expected: expected.to_string(),
    };
    let parts: Vec<&str> = raw.split_whitespace().collect();
    if parts.len() != 3 {
        return Err(bad(&format!(
            "has {} values, expected three numbers",
            parts.len()
        )));
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = match p.parse::<f64>() {
            Ok(x) if x.is_finite() => x,
            Ok(_) => return Err(bad(&format!("is not three finite numbers (`{p}`)"))),
            Err(_) => return Err(bad(&format!("is not three numbers (`{p}`)"))),
        };
    }
    Ok(Some(v))
}

/// `<origin xyz rpy>`, identity when absent.
fn origin(parent: Node<'_, '_>, element: &str) -> Result<([f64; 3], [f64; 3], bool), FormatError> {
    match only_child(parent, "origin", element)? {
        None => Ok(([0.0; 3], [0.0; 3], false)),
        Some(o) => {
            let where_ = format!("{element} <origin>");
            Ok((
                triple(o, "xyz", &where_)?.unwrap_or([0.0; 3]),
                triple(o, "rpy", &where_)?.unwrap_or([0.0; 3]),
                true,
            ))
        }
    }
}

fn read_link(
    node: Node<'_, '_>,
    b: &mut ModelBuilder,
    ours: &mut Reading,
) -> Result<(), FormatError> {
    let name = required_name("link", node)?;
    let element = format!("link `{name}`");
    let mut source = LinkSource::default();
    let inertial = match only_child(node, "inertial", &element)? {
        None => LinkInertial::Absent,
        Some(i) => {
            let (xyz, rpy, _) = origin(i, &format!("{element} <inertial>"))?;
            let mass_el =
                only_child(i, "mass", &element)?.ok_or_else(|| FormatError::Structure {
                    element: element.clone(),
                    message: "<inertial> has no <mass>".to_string(),
                })?;
            let mass = required_number(mass_el, "value", &format!("{element} <mass>"))?;
            let inertia_el =
                only_child(i, "inertia", &element)?.ok_or_else(|| FormatError::Structure {
                    element: element.clone(),
                    message: "<inertial> has no <inertia>".to_string(),
                })?;
            let where_ = format!("{element} <inertia>");
            let mut t = [0.0; 6];
            for (slot, attr) in t.iter_mut().zip(["ixx", "ixy", "ixz", "iyy", "iyz", "izz"]) {
                *slot = required_number(inertia_el, attr, &where_)?;
            }
            ours.inertials.push((name.clone(), mass, xyz, rpy, t));
            let [xx, xy, xz, yy, yz, zz] = t;
            let tensor = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
            let axes = rotation::from_rpy(rpy);
            if rpy != [0.0; 3] {
                source.inertial_axes = Some(axes);
            }
            source.authored_tensor = Some(tensor);
            LinkInertial::authored(link_inertia(mass, &Vector3::from(xyz), &axes, &tensor))
        }
    };
    let mut aabb: Option<Aabb> = None;
    for shape in node
        .children()
        .filter(|c| c.is_element() && matches!(c.tag_name().name(), "visual" | "collision"))
    {
        source.has_geometry = true;
        let where_ = format!("{element} <{}>", shape.tag_name().name());
        check_element_order(shape, &where_, &name, b);
        let (xyz, rpy, _) = origin(shape, &where_)?;
        if let Some(g) = only_child(shape, "geometry", &where_)?
            && let Some(bx) = geometry_box(g, &where_)?
        {
            let placed = transform_box(&bx, &Vector3::from(xyz), &rotation::from_rpy(rpy));
            aabb = Some(aabb.map_or(placed, |a| a.union(&placed)));
        }
    }
    source.geometry = aabb;
    b.link_with(&name, inertial, source);
    Ok(())
}

/// urdf-rs ignores an `<origin>` written after `<geometry>` (openrr/urdf-rs#94).
fn check_element_order(shape: Node<'_, '_>, element: &str, link: &str, b: &mut ModelBuilder) {
    let tags: Vec<&str> = shape
        .children()
        .filter(Node::is_element)
        .map(|c| c.tag_name().name())
        .collect();
    let g = tags.iter().position(|t| *t == "geometry");
    let o = tags.iter().position(|t| *t == "origin");
    if let (Some(g), Some(o)) = (g, o)
        && o > g
    {
        b.note(
            "parse.element-order",
            link,
            format!(
                "{element}: <origin> comes after <geometry>; urdf-rs ignores such an origin (openrr/urdf-rs#94)"
            ),
        );
    }
}

/// The local bounding box of a primitive; `None` for meshes (not read).
fn geometry_box(g: Node<'_, '_>, element: &str) -> Result<Option<Aabb>, FormatError> {
    let Some(shape) = g.children().find(Node::is_element) else {
        return Ok(None);
    };
    let where_ = format!("{element} <{}>", shape.tag_name().name());
    let half = match shape.tag_name().name() {
        "box" => triple(shape, "size", &where_)?.map(|s| Vector3::from(s) / 2.0),
        "cylinder" | "capsule" => {
            let r = required_number(shape, "radius", &where_)?;
            let l = required_number(shape, "length", &where_)?;
            let cap = if shape.tag_name().name() == "capsule" {
                r
            } else {
                0.0
            };
            Some(Vector3::new(r, r, l / 2.0 + cap))
        }
        "sphere" => {
            let r = required_number(shape, "radius", &where_)?;
            Some(Vector3::new(r, r, r))
        }
        _ => None,
    };
    Ok(half.map(|h| Aabb {
        min: -h.abs(),
        max: h.abs(),
    }))
}

fn transform_box(b: &Aabb, t: &Vector3<f64>, r: &Rotation3<f64>) -> Aabb {
    let mut out: Option<Aabb> = None;
    for k in 0..8 {
        let corner = Vector3::new(
            if k & 1 == 0 { b.min.x } else { b.max.x },
            if k & 2 == 0 { b.min.y } else { b.max.y },
            if k & 4 == 0 { b.min.z } else { b.max.z },
        );
        let p = Aabb::point(r * corner + t);
        out = Some(out.map_or(p, |o| o.union(&p)));
    }
    out.unwrap_or(*b)
}

fn link_attribute(node: Node<'_, '_>, tag: &str, element: &str) -> Result<String, FormatError> {
    only_child(node, tag, element)?
        .and_then(|n| n.attribute("link"))
        .map(str::to_string)
        .ok_or_else(|| FormatError::Structure {
            element: element.to_string(),
            message: format!("no <{tag} link=\"...\"/>"),
        })
}

fn read_joint(
    node: Node<'_, '_>,
    b: &mut ModelBuilder,
    ours: &mut Reading,
) -> Result<(), FormatError> {
    let name = required_name("joint", node)?;
    let element = format!("joint `{name}`");
    let kind_name = node
        .attribute("type")
        .ok_or_else(|| FormatError::Structure {
            element: element.clone(),
            message: "<joint> has no `type` attribute".to_string(),
        })?;
    let kind = JointKind::parse(&name, kind_name)?;
    let parent = link_attribute(node, "parent", &element)?;
    let child = link_attribute(node, "child", &element)?;
    let (xyz, rpy, _) = origin(node, &element)?;
    let axis = match only_child(node, "axis", &element)? {
        Some(a) => triple(a, "xyz", &format!("{element} <axis>"))?.unwrap_or([1.0, 0.0, 0.0]),
        None => [1.0, 0.0, 0.0],
    };
    ours.joints.push((name.clone(), xyz, rpy, axis));
    let origin: JointOrigin = rotation::assume_pose(Vector3::from(xyz), rotation::from_rpy(rpy));
    let mut spec = JointSpec::new(&name, kind, &parent, &child)
        .origin(origin)
        .axis(Vector3::from(axis))
        .source(JointSource {
            authored_axis: Some(Vector3::from(axis)),
            origin_rpy: Some(rpy),
        });
    if let Some(l) = only_child(node, "limit", &element)? {
        let where_ = format!("{element} <limit>");
        spec = spec.limits(Limits {
            lower: number(l, "lower", &where_)?.unwrap_or(0.0),
            upper: number(l, "upper", &where_)?.unwrap_or(0.0),
            effort: required_number(l, "effort", &where_)?,
            velocity: required_number(l, "velocity", &where_)?,
        });
    }
    if let Some(m) = only_child(node, "mimic", &element)? {
        let where_ = format!("{element} <mimic>");
        let target = m.attribute("joint").ok_or_else(|| FormatError::Structure {
            element: where_.clone(),
            message: "<mimic> has no `joint` attribute".to_string(),
        })?;
        spec = spec.mimic(Mimic {
            joint: target.to_string(),
            multiplier: number(m, "multiplier", &where_)?.unwrap_or(1.0),
            offset: number(m, "offset", &where_)?.unwrap_or(0.0),
        });
    }
    if let Some(d) = only_child(node, "dynamics", &element)? {
        let where_ = format!("{element} <dynamics>");
        spec = spec.dynamics(JointDynamics {
            damping: number(d, "damping", &where_)?.unwrap_or(0.0),
            friction: number(d, "friction", &where_)?.unwrap_or(0.0),
        });
    }
    b.joint(spec);
    Ok(())
}

/// Reads the file again with urdf-rs and notes every pose, axis or inertial it
/// reads differently (or that it cannot read the file at all).
fn second_reader(text: &str, deep: bool, ours: &Reading, b: &mut ModelBuilder) {
    // urdf-rs's recursive descent overflows the stack on deeply nested XML; a URDF
    // needs about six levels.
    if deep {
        b.note(
            "parse.second-reader",
            "robot",
            format!(
                "the XML nests more than {MAX_SECOND_READER_DEPTH} elements deep; urdf-rs was not run (it recurses per level), only semdyn's reading was checked"
            ),
        );
        return;
    }
    let robot = match urdf_rs::read_from_string(text) {
        Ok(r) => r,
        Err(e) => {
            b.note(
                "parse.second-reader",
                "robot",
                format!("urdf-rs cannot read this file ({e}); only semdyn's reading was checked"),
            );
            return;
        }
    };
    let same = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| x == y);
    for (name, xyz, rpy, axis) in &ours.joints {
        if let Some(j) = robot.joints.iter().find(|j| &j.name == name) {
            let theirs = (j.origin.xyz.0, j.origin.rpy.0, j.axis.xyz.0);
            if !same(xyz, &theirs.0) || !same(rpy, &theirs.1) || !same(axis, &theirs.2) {
                b.note(
                    "parse.second-reader",
                    name,
                    format!(
                        "joint `{name}`: urdf-rs reads origin xyz {:?} rpy {:?} axis {:?}, semdyn reads {xyz:?} {rpy:?} {axis:?}",
                        theirs.0, theirs.1, theirs.2
                    ),
                );
            }
        }
    }
    for (name, mass, xyz, rpy, t) in &ours.inertials {
        if let Some(l) = robot.links.iter().find(|l| &l.name == name) {
            let i = &l.inertial;
            let theirs = [
                i.inertia.ixx,
                i.inertia.ixy,
                i.inertia.ixz,
                i.inertia.iyy,
                i.inertia.iyz,
                i.inertia.izz,
            ];
            if i.mass.value != *mass
                || !same(xyz, &i.origin.xyz.0)
                || !same(rpy, &i.origin.rpy.0)
                || !same(t, &theirs)
            {
                b.note(
                    "parse.second-reader",
                    name,
                    format!(
                        "link `{name}`: urdf-rs reads inertial mass {} origin {:?} rpy {:?} inertia {theirs:?}, semdyn reads {mass} {xyz:?} {rpy:?} {t:?}",
                        i.mass.value, i.origin.xyz.0, i.origin.rpy.0
                    ),
                );
            }
        }
    }
}

/// Writes `model` as URDF: inertials with the CoM as origin and rpy 0 (the tensor
/// about the CoM in link axes), joint origins as xyz + rpy. Named frames become
/// massless links on fixed joints (URDF has no other way to hold them).
///
/// The canonical model holds kinematics and dynamics only: `<visual>`,
/// `<collision>`, `<transmission>`, `<safety_controller>`, `<calibration>` and
/// `<gazebo>` elements of a source file are not carried over.
pub fn write(model: &Model) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "<?xml version=\"1.0\"?>");
    let _ = writeln!(s, "<robot name=\"{}\">", escape(&model.name));
    if model.gravity != Vector3::new(0.0, 0.0, -crate::model::STANDARD_GRAVITY) {
        let g = model.gravity;
        let _ = writeln!(
            s,
            "  <!--{GRAVITY_COMMENT} {} {} {} -->",
            num(g.x),
            num(g.y),
            num(g.z)
        );
    }
    for link in model.links() {
        write_link(&mut s, &link.name, &link.inertial);
    }
    for f in model.frames() {
        write_link(&mut s, &f.name, &LinkInertial::Absent);
    }
    for j in 0..model.joints().len() {
        s.push_str(&joint_element(model, j));
    }
    for f in model.frames() {
        let o = f.pose.as_coords();
        let _ = writeln!(
            s,
            "  <joint name=\"{}_joint\" type=\"fixed\">",
            escape(&f.name)
        );
        let _ = writeln!(
            s,
            "    <parent link=\"{}\"/>",
            escape(&model.link(f.link).name)
        );
        let _ = writeln!(s, "    <child link=\"{}\"/>", escape(&f.name));
        write_origin(&mut s, "    ", &o.translation, &o.rotation);
        let _ = writeln!(s, "  </joint>");
    }
    let _ = writeln!(s, "</robot>");
    s
}

/// Joint `j` of `model` as a URDF `<joint>` element (what `write` writes for it).
pub fn joint_element(model: &Model, j: crate::model::JointId) -> String {
    let mut s = String::new();
    let j = model.joint(j);
    let o = j.origin.as_coords();
    let _ = writeln!(
        s,
        "  <joint name=\"{}\" type=\"{}\">",
        escape(&j.name),
        j.kind.name()
    );
    let _ = writeln!(
        s,
        "    <parent link=\"{}\"/>",
        escape(&model.link(j.parent).name)
    );
    let _ = writeln!(
        s,
        "    <child link=\"{}\"/>",
        escape(&model.link(j.child).name)
    );
    write_origin(&mut s, "    ", &o.translation, &o.rotation);
    if j.kind.is_movable() {
        let a = j.axis;
        let _ = writeln!(
            s,
            "    <axis xyz=\"{} {} {}\"/>",
            num(a.x),
            num(a.y),
            num(a.z)
        );
    }
    if let Some(l) = j.limits {
        let _ = writeln!(
            s,
            "    <limit lower=\"{}\" upper=\"{}\" effort=\"{}\" velocity=\"{}\"/>",
            num(l.lower),
            num(l.upper),
            num(l.effort),
            num(l.velocity)
        );
    }
    if let Some(d) = j.dynamics {
        let _ = writeln!(
            s,
            "    <dynamics damping=\"{}\" friction=\"{}\"/>",
            num(d.damping),
            num(d.friction)
        );
    }
    if let Some(m) = &j.mimic {
        let _ = writeln!(
            s,
            "    <mimic joint=\"{}\" multiplier=\"{}\" offset=\"{}\"/>",
            escape(&m.joint),
            num(m.multiplier),
            num(m.offset)
        );
    }
    let _ = writeln!(s, "  </joint>");
    s
}

/// A link named `name` with `inertial` as a URDF `<link>` element.
pub fn link_element(name: &str, inertial: &LinkInertial) -> String {
    let mut s = String::new();
    write_link(&mut s, name, inertial);
    s
}

fn write_link(s: &mut String, name: &str, inertial: &LinkInertial) {
    let Some(i) = inertial.authored_role() else {
        let _ = writeln!(s, "  <link name=\"{}\"/>", escape(name));
        return;
    };
    let (m, c, t) = mass_com_tensor(i.as_coords());
    let _ = writeln!(s, "  <link name=\"{}\">", escape(name));
    let _ = writeln!(s, "    <inertial>");
    write_origin(s, "      ", &c, &Rotation3::identity());
    let _ = writeln!(s, "      <mass value=\"{}\"/>", num(m));
    let _ = writeln!(
        s,
        "      <inertia ixx=\"{}\" ixy=\"{}\" ixz=\"{}\" iyy=\"{}\" iyz=\"{}\" izz=\"{}\"/>",
        num(t[(0, 0)]),
        num(t[(0, 1)]),
        num(t[(0, 2)]),
        num(t[(1, 1)]),
        num(t[(1, 2)]),
        num(t[(2, 2)])
    );
    let _ = writeln!(s, "    </inertial>");
    let _ = writeln!(s, "  </link>");
}

fn write_origin(s: &mut String, indent: &str, t: &Vector3<f64>, r: &Rotation3<f64>) {
    let [roll, pitch, yaw] = rotation::to_rpy(r);
    let _ = writeln!(
        s,
        "{indent}<origin xyz=\"{} {} {}\" rpy=\"{} {} {}\"/>",
        num(t.x),
        num(t.y),
        num(t.z),
        num(roll),
        num(pitch),
        num(yaw)
    );
}

/// The shortest text that reads back as exactly `x` (exponent form for tiny and
/// huge values, so round-off like 3e-19 does not print as a long row of zeros).
fn num(x: f64) -> String {
    let x = x + 0.0;
    if x != 0.0 && (x.abs() < 1e-4 || x.abs() >= 1e15) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn robot(body: &str) -> String {
        format!("<robot name=\"r\"><link name=\"base\"/>{body}</robot>")
    }

    #[test]
    fn absent_and_authored_zero_inertials_stay_apart() {
        let m = read(&robot(
            r#"<link name="a"/><link name="b"><inertial><mass value="0"/>
               <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
               <joint name="ja" type="fixed"><parent link="base"/><child link="a"/></joint>
               <joint name="jb" type="fixed"><parent link="base"/><child link="b"/></joint>"#,
        ))
        .unwrap();
        assert_eq!(m.link(1).inertial, LinkInertial::Absent);
        assert!(m.link(2).inertial.is_authored());
        assert_eq!(m.link(2).inertial.mass(), 0.0);
    }

    #[test]
    fn a_non_numeric_inertia_names_the_link_and_attribute() {
        let e = read(&robot(
            r#"<link name="arm"><inertial><mass value="1"/>
               <inertia ixx="abc" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
               <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>"#,
        ))
        .unwrap_err()
        .to_string();
        assert_eq!(
            e,
            "link `arm` <inertia>: attribute `ixx` = \"abc\" is not a number"
        );
    }

    #[test]
    fn inertial_rpy_rotates_the_tensor_not_the_com() {
        // A2: the CoM is the inertial origin's xyz; rpy rotates only the tensor.
        let m = read(&robot(
            r#"<link name="a"><inertial><origin xyz="1 2 3" rpy="3.141592653589793 0 0"/>
               <mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
               </inertial></link>
               <joint name="j" type="fixed"><parent link="base"/><child link="a"/></joint>"#,
        ))
        .unwrap();
        let (_, com, about_com) = mass_com_tensor(&m.link(1).inertial.effective());
        assert!((com - Vector3::new(1.0, 2.0, 3.0)).norm() < 1e-12);
        assert!((about_com - Matrix3::from_diagonal(&Vector3::new(1.0, 2.0, 3.0))).norm() < 1e-12);
        assert!(m.link(1).source.inertial_axes.is_some());
    }

    #[test]
    fn floating_joints_are_refused_not_fixed() {
        let e = read(&robot(
            r#"<link name="a"/><joint name="free" type="floating">
               <parent link="base"/><child link="a"/></joint>"#,
        ))
        .unwrap_err()
        .to_string();
        assert!(
            e.starts_with("joint `free`: type `floating` is not supported"),
            "{e}"
        );
    }

    #[test]
    fn writing_and_reading_back_gives_the_same_model() {
        let text = robot(
            r#"<link name="a"><inertial><origin xyz="0.1 0.2 0.3" rpy="0.3 -0.5 1.1"/>
               <mass value="1.5"/><inertia ixx="0.01" ixy="0.001" ixz="-0.002" iyy="0.02" iyz="0.0005" izz="0.025"/>
               </inertial></link>
               <joint name="j" type="revolute"><origin xyz="0 0 0.1" rpy="0.1 1.5707963267948966 0.2"/>
               <parent link="base"/><child link="a"/><axis xyz="0 0 -1"/>
               <limit lower="-1" upper="2" effort="3" velocity="4"/><dynamics damping="0.1"/></joint>"#,
        );
        let a = read(&text).unwrap();
        let b = read(&write(&a)).unwrap();
        let d = crate::model::compare(&a, &b, Default::default());
        assert!(d.is_empty(), "{d:?}");
    }

    #[test]
    fn an_origin_after_the_geometry_is_noted() {
        let m = read(&robot(
            r#"<link name="a"><visual><geometry><box size="1 1 1"/></geometry>
               <origin xyz="1 0 0"/></visual></link>
               <joint name="j" type="fixed"><parent link="base"/><child link="a"/></joint>"#,
        ))
        .unwrap();
        assert_eq!(m.notes[0].check, "parse.element-order");
        let g = m.link(1).source.geometry.unwrap();
        assert_eq!((g.min.x, g.max.x), (0.5, 1.5));
    }
}
