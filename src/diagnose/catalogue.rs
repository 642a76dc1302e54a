//! The catalogue of convention mistakes: each kind a typed transformation of the
//! canonical model, with where users meet it.
//!
//! A [`Hypothesis`] is one kind applied to one subject (a link, a joint, a pair of
//! links, or the whole model) with its parameters: exact ones (a scale of 1000, an
//! axis) are computed from the model; fitted ones (a joint offset, a gravity scale, the
//! turn of an inertia tensor) are found by least squares against the reference
//! ([`super::fit`]). Every kind is tried in both directions where the two differ: the
//! reference made the mistake reading this model, or this model carries it and the
//! reference read the intended values (grams read as kilograms, or kilograms that the
//! other side wrote as grams).

use std::fmt;

use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use crate::model::rotation::{from_rpy, to_rpy};
use crate::model::{JointId, JointKind, LinkId, LinkInertial, Model};
use crate::semantics::{InertiaCoords, PoseCoords};

/// A kind of convention mistake. The identifiers ([`Kind::id`]) are the JSON's; each
/// variant's documentation says what it does to the model and where users meet it
/// (`docs/field-reports.md`, by its section letters).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Kind {
    /// The `<inertial><origin rpy>` ignored: the tensor of the inertial axes taken as
    /// the link-axes tensor (A1: MuJoCo, DART, Gazebo-classic and Genesis reports).
    /// Without the authored rpy at hand the turn is fitted.
    InertialRpyDropped,
    /// The basis change run the wrong way, `Rᵀ·I·R` for `R·I·Rᵀ` (A3).
    InertiaRotatedWrongWay,
    /// The inertial rpy applied to the inertial xyz too: the CoM at `R·c` (A2:
    /// kdl_parser before ros/robot_model#66, kdl_parser_py).
    ComRotatedWithInertia,
    /// The CoM read in the frame of the link's child joint (KDL's segment tip frame)
    /// instead of the link frame: at `p + R·c` for the child joint's origin `(R, p)`;
    /// with or without the tensor turned alike (B3; the thesis's KDL finding).
    ComInChildJointFrame,
    /// A tensor about the link origin taken as about the CoM, or back: off by
    /// `m(‖c‖²·1 − c·cᵀ)` (A4, B3).
    InertiaAboutOrigin,
    /// The joint axis sign lost or flipped: the joint turns the other way (G1).
    JointAxisSignFlipped,
    /// A constant offset between this side's joint angle and the other's (a driver's
    /// raw angle against the model's; fitted).
    JointOffset,
    /// An angle (an rpy component of a joint origin) written in degrees and read as
    /// radians, or back (E5).
    DegreesAsRadians,
    /// A link mass in grams read as kilograms, or back (E5).
    MassInGrams,
    /// A CoM in millimetres read as metres, or back (E5; orocos_kinematics_dynamics#434).
    ComInMillimetres,
    /// A joint origin's xyz in millimetres read as metres, or back (E5).
    OriginXyzInMillimetres,
    /// The masses of two links exchanged (E6-style copy errors).
    MassesSwapped,
    /// The principal moments entered on the wrong diagonal entries (A1's symptom; the
    /// youBot description's tensors).
    InertiaDiagonalPermuted,
    /// One CoM component with the wrong sign (the rpg youBot values' link 1).
    ComSignFlipped,
    /// An rpy triple composed in the other order, `Rx·Ry·Rz` for URDF's `Rz·Ry·Rx`
    /// (F1), of a joint origin or of an inertial.
    RpyOrderSwapped,
    /// A link on a fixed joint merged into its parent without turning its inertia by
    /// the joint's rotation (C1: mujoco#2982, reBot-Isaacsim#6).
    FixedMergeUnrotated,
    /// The root link's inertia dropped (B1, B2: kdl_parser). Never changes a
    /// fixed-base joint torque: listed as without effect.
    RootInertiaDropped,
    /// A link with no `<inertial>` given 1 kg and a unit tensor (D1: PyBullet), or
    /// such a placeholder taken as massless.
    AbsentInertialDefaulted,
    /// Gravity with the opposite sign (B6, H1).
    GravitySignFlipped,
    /// Another gravity magnitude (9.81, 9.80665, 10, or a scaled model; fitted).
    GravityMagnitude,
    /// A CoM whose numbers are another model's numbers in that model's link frame,
    /// copied without the frame change (E4: youbot/youbot-ros-pkg#24, the youBot
    /// description's CoMs). Told only against a reference model
    /// ([`super::pairing`]).
    ComInWrongFrame,
    /// The links beyond a link taken as the chain's tip left out (KDL's
    /// `Tree::getChain` to an inner link, a controller built for the arm without its
    /// gripper): their masses are missing.
    LinksBeyondTipDropped,
    /// One CoM coordinate differs from the reference model's while the other two agree
    /// (a typing slip: the youBot description's link-1 z). Told only against a
    /// reference model ([`super::pairing`]).
    ComMistyped,
}

impl Kind {
    /// Every kind, in catalogue order.
    pub const ALL: [Kind; 23] = [
        Kind::InertialRpyDropped,
        Kind::InertiaRotatedWrongWay,
        Kind::ComRotatedWithInertia,
        Kind::ComInChildJointFrame,
        Kind::InertiaAboutOrigin,
        Kind::JointAxisSignFlipped,
        Kind::JointOffset,
        Kind::DegreesAsRadians,
        Kind::MassInGrams,
        Kind::ComInMillimetres,
        Kind::OriginXyzInMillimetres,
        Kind::MassesSwapped,
        Kind::InertiaDiagonalPermuted,
        Kind::ComSignFlipped,
        Kind::RpyOrderSwapped,
        Kind::FixedMergeUnrotated,
        Kind::RootInertiaDropped,
        Kind::AbsentInertialDefaulted,
        Kind::GravitySignFlipped,
        Kind::GravityMagnitude,
        Kind::ComInWrongFrame,
        Kind::LinksBeyondTipDropped,
        Kind::ComMistyped,
    ];

    /// The identifier in the JSON and the reports.
    ///
    /// ```
    /// use semdyn::diagnose::Kind;
    /// assert_eq!(Kind::ComInChildJointFrame.id(), "com_in_child_joint_frame");
    /// assert_eq!(Kind::from_id("mass_in_grams"), Some(Kind::MassInGrams));
    /// ```
    pub const fn id(self) -> &'static str {
        match self {
            Kind::InertialRpyDropped => "inertial_rpy_dropped",
            Kind::InertiaRotatedWrongWay => "inertia_rotated_wrong_way",
            Kind::ComRotatedWithInertia => "com_rotated_with_inertia",
            Kind::ComInChildJointFrame => "com_in_child_joint_frame",
            Kind::InertiaAboutOrigin => "inertia_about_origin",
            Kind::JointAxisSignFlipped => "joint_axis_sign_flipped",
            Kind::JointOffset => "joint_offset",
            Kind::DegreesAsRadians => "degrees_as_radians",
            Kind::MassInGrams => "mass_in_grams",
            Kind::ComInMillimetres => "com_in_millimetres",
            Kind::OriginXyzInMillimetres => "origin_xyz_in_millimetres",
            Kind::MassesSwapped => "masses_swapped",
            Kind::InertiaDiagonalPermuted => "inertia_diagonal_permuted",
            Kind::ComSignFlipped => "com_sign_flipped",
            Kind::RpyOrderSwapped => "rpy_order_swapped",
            Kind::FixedMergeUnrotated => "fixed_merge_unrotated",
            Kind::RootInertiaDropped => "root_inertia_dropped",
            Kind::AbsentInertialDefaulted => "absent_inertial_defaulted",
            Kind::GravitySignFlipped => "gravity_sign_flipped",
            Kind::GravityMagnitude => "gravity_magnitude",
            Kind::ComInWrongFrame => "com_in_wrong_frame",
            Kind::LinksBeyondTipDropped => "links_beyond_tip_dropped",
            Kind::ComMistyped => "com_mistyped",
        }
    }

    /// The kind with identifier `id`.
    pub fn from_id(id: &str) -> Option<Kind> {
        Kind::ALL.into_iter().find(|k| k.id() == id)
    }

    /// One line on what the kind does, for reports.
    pub const fn describe(self) -> &'static str {
        match self {
            Kind::InertialRpyDropped => "the inertial rpy was ignored (tensor taken in link axes)",
            Kind::InertiaRotatedWrongWay => {
                "the inertia was turned the wrong way (Rᵀ·I·R for R·I·Rᵀ)"
            }
            Kind::ComRotatedWithInertia => "the inertial rpy was applied to the CoM too",
            Kind::ComInChildJointFrame => {
                "the CoM was read in the child joint's frame (KDL tip frame)"
            }
            Kind::InertiaAboutOrigin => {
                "the tensor about the link origin was taken as about the CoM, or back"
            }
            Kind::JointAxisSignFlipped => "the joint axis has the other sign",
            Kind::JointOffset => "the joint angles differ by a constant offset",
            Kind::DegreesAsRadians => "an angle in degrees was read as radians, or back",
            Kind::MassInGrams => "a mass in grams was read as kilograms, or back",
            Kind::ComInMillimetres => "a CoM in millimetres was read as metres, or back",
            Kind::OriginXyzInMillimetres => {
                "a joint origin in millimetres was read as metres, or back"
            }
            Kind::MassesSwapped => "two links' masses were exchanged",
            Kind::InertiaDiagonalPermuted => "the tensor's diagonal entries were permuted",
            Kind::ComSignFlipped => "one CoM component has the wrong sign",
            Kind::RpyOrderSwapped => "an rpy triple was composed in the other order (Rx·Ry·Rz)",
            Kind::FixedMergeUnrotated => "a fixed child was merged without turning its inertia",
            Kind::RootInertiaDropped => "the root link's inertia was dropped",
            Kind::AbsentInertialDefaulted => {
                "a link without inertial was given 1 kg and a unit tensor, or back"
            }
            Kind::GravitySignFlipped => "gravity has the opposite sign",
            Kind::GravityMagnitude => "gravity has another magnitude",
            Kind::ComInWrongFrame => {
                "the CoM's numbers are the reference's, in the reference's link frame"
            }
            Kind::LinksBeyondTipDropped => {
                "the links beyond this one were left out (a chain ending here)"
            }
            Kind::ComMistyped => {
                "one CoM coordinate differs from the reference's, the others agree"
            }
        }
    }
}

impl fmt::Display for Kind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.id())
    }
}

/// One change to a model (raw coordinates in the model's convention).
#[derive(Clone, Debug, PartialEq)]
pub enum Edit {
    /// Link `link`'s inertial replaced.
    SetInertial {
        /// The link.
        link: LinkId,
        /// The new inertial.
        inertial: LinkInertial,
    },
    /// Joint `joint`'s origin replaced.
    Origin {
        /// The joint.
        joint: JointId,
        /// The new origin.
        origin: PoseCoords,
    },
    /// Joint `joint`'s axis replaced.
    Axis {
        /// The joint.
        joint: JointId,
        /// The new unit axis.
        axis: Unit<Vector3<f64>>,
    },
    /// Coordinate `coordinate` of every state shifted by `offset` (this model's angle
    /// is the table's plus `offset`).
    Offset {
        /// The coordinate (index into `q`).
        coordinate: usize,
        /// The shift (rad or m).
        offset: f64,
    },
    /// Gravity replaced.
    Gravity(Vector3<f64>),
}

impl Edit {
    /// Whether the edit changes only inertial parameters (the torques stay linear in
    /// them through the regressor).
    pub fn is_inertial(&self) -> bool {
        matches!(self, Edit::SetInertial { .. })
    }
}

/// Applies `edits` to `model` and `shift` (the per-coordinate offsets of the states).
pub fn apply(model: &mut Model, shift: &mut [f64], edits: &[Edit]) {
    for e in edits {
        match e {
            Edit::SetInertial { link, inertial } => model.assume_inertial(*link, inertial.clone()),
            Edit::Origin { joint, origin } => model.joint_mut(*joint).assume_origin(*origin),
            Edit::Axis { joint, axis } => *model.joint_mut(*joint).axis = *axis,
            Edit::Offset { coordinate, offset } => {
                if let Some(s) = shift.get_mut(*coordinate) {
                    *s += offset;
                }
            }
            Edit::Gravity(g) => model.gravity = *g,
        }
    }
}

/// The value of a [`Parameter`].
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A number (a scale, an offset in rad or m, a direction ±1).
    Number(f64),
    /// A name (an axis, a joint, a permutation such as `"yxz"`).
    Text(String),
}

/// A named parameter of a hypothesis.
#[derive(Clone, Debug, PartialEq)]
pub struct Parameter {
    /// The name (`scale`, `offset`, `axis`, `roll`, …).
    pub name: &'static str,
    /// The value.
    pub value: Value,
}

impl Parameter {
    /// The number, when it is one.
    pub fn number(&self) -> Option<f64> {
        match self.value {
            Value::Number(x) => Some(x),
            Value::Text(_) => None,
        }
    }
}

/// What is fitted for a fitted hypothesis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fitted {
    /// A constant offset of one coordinate.
    Offset {
        /// The coordinate.
        coordinate: usize,
        /// The joint (for the report).
        joint: JointId,
    },
    /// A scale of the gravity vector.
    GravityScale,
    /// A turn (roll, pitch, yaw) of one link's tensor about its CoM.
    TensorTurn {
        /// The link.
        link: LinkId,
    },
}

/// How a hypothesis changes the model.
#[derive(Clone, Debug, PartialEq)]
pub enum Form {
    /// Fixed edits.
    Exact(Vec<Edit>),
    /// Parameters to fit.
    Fitted(Fitted),
}

/// One kind on one subject.
#[derive(Clone, Debug, PartialEq)]
pub struct Hypothesis {
    /// The kind.
    pub kind: Kind,
    /// The links or joints concerned (empty for the whole model).
    pub subject: Vec<String>,
    /// Its parameters (the fitted ones are filled in by the fit).
    pub parameters: Vec<Parameter>,
    /// How it changes the model.
    pub form: Form,
}

impl Hypothesis {
    fn exact(
        kind: Kind,
        subject: Vec<String>,
        parameters: Vec<Parameter>,
        edits: Vec<Edit>,
    ) -> Self {
        Hypothesis {
            kind,
            subject,
            parameters,
            form: Form::Exact(edits),
        }
    }

    /// Whether the hypothesis changes inertial parameters only.
    pub fn is_inertial(&self) -> bool {
        match &self.form {
            Form::Exact(e) => e.iter().all(Edit::is_inertial),
            Form::Fitted(f) => matches!(f, Fitted::TensorTurn { .. }),
        }
    }

    /// How many numbers the hypothesis fits.
    pub fn fitted_parameters(&self) -> usize {
        match &self.form {
            Form::Exact(_) => 0,
            Form::Fitted(Fitted::TensorTurn { .. }) => 3,
            Form::Fitted(_) => 1,
        }
    }
}

pub(crate) fn p(name: &'static str, value: f64) -> Parameter {
    Parameter {
        name,
        value: Value::Number(value),
    }
}

pub(crate) fn text(name: &'static str, value: &str) -> Parameter {
    Parameter {
        name,
        value: Value::Text(value.to_string()),
    }
}

/// A link's inertial as (mass, CoM, tensor about the CoM) in link axes.
fn parts(i: &InertiaCoords) -> (f64, Vector3<f64>, Matrix3<f64>) {
    (
        i.mass,
        i.com().unwrap_or_else(Vector3::zeros),
        i.about_com(),
    )
}

fn inertial(m: f64, c: &Vector3<f64>, t: &Matrix3<f64>) -> LinkInertial {
    LinkInertial::Authored(InertiaCoords::from_com(m, c, t))
}

fn set(link: LinkId, m: f64, c: &Vector3<f64>, t: &Matrix3<f64>) -> Vec<Edit> {
    vec![Edit::SetInertial {
        link,
        inertial: inertial(m, c, t),
    }]
}

/// The tensor `t` turned by `r`: `r·t·rᵀ`.
pub fn turned(t: &Matrix3<f64>, r: &Rotation3<f64>) -> Matrix3<f64> {
    r.matrix() * t * r.matrix().transpose()
}

/// `Rx(roll)·Ry(pitch)·Rz(yaw)`: the other order of URDF's rpy.
fn from_rpy_swapped(rpy: [f64; 3]) -> Rotation3<f64> {
    use crate::model::rotation::{rot_x, rot_y, rot_z};
    rot_x(rpy[0]) * rot_y(rpy[1]) * rot_z(rpy[2])
}

/// The angles `(r, p, y)` with `Rx(r)·Ry(p)·Rz(y) = rot`.
fn to_rpy_swapped(rot: &Rotation3<f64>) -> [f64; 3] {
    // Rᵀ = Rz(−y)·Ry(−p)·Rx(−r): URDF's order with the angles negated.
    let [a, b, c] = to_rpy(&rot.inverse());
    [-a, -b, -c]
}

const SCALES: [f64; 2] = [1000.0, 1e-3];
const AXES: [&str; 3] = ["x", "y", "z"];
/// The non-identity permutations of the diagonal: entry `k` takes entry `perm[k]`.
const PERMUTATIONS: [[usize; 3]; 5] = [[1, 0, 2], [0, 2, 1], [2, 1, 0], [1, 2, 0], [2, 0, 1]];

fn is_identity(r: &Rotation3<f64>) -> bool {
    r.angle() < 1e-12
}

/// Every hypothesis the catalogue has for `model`: the kinds that apply to its links,
/// joints and pairs (a kind that cannot change anything, such as a CoM sign flip of a
/// zero component, is left out).
///
/// ```
/// use semdyn::diagnose::{Kind, catalogue::hypotheses};
/// let model = semdyn::formats::read(
///     concat!(env!("CARGO_MANIFEST_DIR"), "/models/synthetic/planar2.urdf").as_ref(), None)?;
/// let h = hypotheses(&model);
/// assert!(h.iter().any(|h| h.kind == Kind::MassInGrams && h.subject == ["link1"]));
/// assert!(h.iter().any(|h| h.kind == Kind::GravitySignFlipped));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn hypotheses(model: &Model) -> Vec<Hypothesis> {
    let mut out = Vec::new();
    let links = model.links();
    for (l, link) in links.iter().enumerate() {
        let name = vec![link.name.clone()];
        let LinkInertial::Authored(i) = link.inertial() else {
            if l != 0 {
                // PyBullet's placeholder for an absent inertial.
                out.push(Hypothesis::exact(
                    Kind::AbsentInertialDefaulted,
                    name,
                    vec![p("mass", 1.0)],
                    set(l, 1.0, &Vector3::zeros(), &Matrix3::identity()),
                ));
            }
            continue;
        };
        if l == 0 {
            if i.mass > 0.0 {
                out.push(Hypothesis::exact(
                    Kind::RootInertiaDropped,
                    name,
                    vec![],
                    vec![Edit::SetInertial {
                        link: 0,
                        inertial: LinkInertial::Absent,
                    }],
                ));
            }
            continue;
        }
        let (m, c, t) = parts(i);
        if m <= 0.0 {
            continue;
        }
        link_hypotheses(model, l, &name, m, &c, &t, &mut out);
    }
    // Pairs of links.
    for a in 1..links.len() {
        for b in a + 1..links.len() {
            let (LinkInertial::Authored(ia), LinkInertial::Authored(ib)) =
                (links[a].inertial(), links[b].inertial())
            else {
                continue;
            };
            let ((ma, ca, ta), (mb, cb, tb)) = (parts(ia), parts(ib));
            if ma <= 0.0 || mb <= 0.0 || (ma - mb).abs() <= 1e-12 * ma.max(mb) {
                continue;
            }
            let mut edits = set(a, mb, &ca, &ta);
            edits.extend(set(b, ma, &cb, &tb));
            out.push(Hypothesis::exact(
                Kind::MassesSwapped,
                vec![links[a].name.clone(), links[b].name.clone()],
                vec![],
                edits,
            ));
        }
    }
    for j in 0..model.joints().len() {
        joint_hypotheses(model, j, &mut out);
    }
    // A chain ending at an inner link: everything beyond it left out.
    for (l, link) in links.iter().enumerate().skip(1) {
        let mut beyond = Vec::new();
        let mut stack: Vec<LinkId> = model.children(l).collect();
        while let Some(c) = stack.pop() {
            if model.link(c).inertial().mass() != 0.0 {
                beyond.push(Edit::SetInertial {
                    link: c,
                    inertial: LinkInertial::Absent,
                });
            }
            stack.extend(model.children(c));
        }
        if !beyond.is_empty() {
            out.push(Hypothesis::exact(
                Kind::LinksBeyondTipDropped,
                vec![link.name.clone()],
                vec![p("links", beyond.len() as f64)],
                beyond,
            ));
        }
    }
    out.push(Hypothesis::exact(
        Kind::GravitySignFlipped,
        vec![],
        vec![],
        vec![Edit::Gravity(-model.gravity)],
    ));
    out.push(Hypothesis {
        kind: Kind::GravityMagnitude,
        subject: vec![],
        parameters: vec![],
        form: Form::Fitted(Fitted::GravityScale),
    });
    out
}

fn link_hypotheses(
    model: &Model,
    l: LinkId,
    name: &[String],
    m: f64,
    c: &Vector3<f64>,
    t: &Matrix3<f64>,
    out: &mut Vec<Hypothesis>,
) {
    let name = name.to_vec();
    let link = model.link(l);
    for s in SCALES {
        out.push(Hypothesis::exact(
            Kind::MassInGrams,
            name.clone(),
            vec![p("scale", s)],
            set(l, m * s, c, t),
        ));
        // The whole inertial in grams: the tensor in g·m² with the mass.
        out.push(Hypothesis::exact(
            Kind::MassInGrams,
            name.clone(),
            vec![p("scale", s), text("tensor", "scaled too")],
            set(l, m * s, c, &(t * s)),
        ));
        if c.norm() > 0.0 {
            out.push(Hypothesis::exact(
                Kind::ComInMillimetres,
                name.clone(),
                vec![p("scale", s)],
                set(l, m, &(c * s), t),
            ));
        }
    }
    for k in 0..3 {
        if c[k] != 0.0 {
            let mut f = *c;
            f[k] = -f[k];
            out.push(Hypothesis::exact(
                Kind::ComSignFlipped,
                name.clone(),
                vec![text("axis", AXES[k])],
                set(l, m, &f, t),
            ));
        }
    }
    // The diagonal as authored: in the inertial axes when they are not the link's.
    let axes = link.source.inertial_axes.filter(|r| !is_identity(r));
    for (frame, r) in [("link", None), ("inertial", axes)] {
        if frame == "inertial" && r.is_none() {
            continue;
        }
        let authored = r.map_or(*t, |r| turned(t, &r.inverse()));
        let diag = authored.diagonal();
        for perm in PERMUTATIONS {
            let mut u = authored;
            for k in 0..3 {
                u[(k, k)] = diag[perm[k]];
            }
            if u != authored {
                let back = r.map_or(u, |r| turned(&u, &r));
                out.push(Hypothesis::exact(
                    Kind::InertiaDiagonalPermuted,
                    name.clone(),
                    vec![
                        text(
                            "diagonal",
                            &perm.iter().map(|&k| AXES[k]).collect::<String>(),
                        ),
                        text("axes", frame),
                    ],
                    set(l, m, c, &back),
                ));
            }
        }
    }
    if c.norm() > 0.0 {
        let shift = (Matrix3::identity() * c.norm_squared() - c * c.transpose()) * m;
        for sign in [1.0, -1.0] {
            out.push(Hypothesis::exact(
                Kind::InertiaAboutOrigin,
                name.clone(),
                vec![p("direction", sign)],
                set(l, m, c, &(t + shift * sign)),
            ));
        }
    }
    // The inertial axes as authored, when they are not the link's.
    if let Some(r) = link.source.inertial_axes.filter(|r| !is_identity(r)) {
        let rt = r.inverse();
        let authored = turned(t, &rt);
        out.push(Hypothesis::exact(
            Kind::InertialRpyDropped,
            name.clone(),
            vec![],
            set(l, m, c, &authored),
        ));
        out.push(Hypothesis::exact(
            Kind::InertiaRotatedWrongWay,
            name.clone(),
            vec![],
            set(l, m, c, &turned(&authored, &rt)),
        ));
        if c.norm() > 0.0 {
            for (sign, rot) in [(1.0, r), (-1.0, rt)] {
                out.push(Hypothesis::exact(
                    Kind::ComRotatedWithInertia,
                    name.clone(),
                    vec![p("direction", sign)],
                    set(l, m, &(rot * c), t),
                ));
            }
        }
        let rpy = to_rpy(&r);
        for (sign, other) in [
            (1.0, from_rpy_swapped(rpy)),
            (-1.0, from_rpy(to_rpy_swapped(&r))),
        ] {
            out.push(Hypothesis::exact(
                Kind::RpyOrderSwapped,
                name.clone(),
                vec![p("direction", sign)],
                set(l, m, c, &turned(&authored, &other)),
            ));
        }
        // An inertial rpy component written in degrees.
        for k in 0..3 {
            if rpy[k] == 0.0 {
                continue;
            }
            let mut a = rpy;
            a[k] = a[k].to_degrees();
            out.push(Hypothesis::exact(
                Kind::DegreesAsRadians,
                name.clone(),
                vec![
                    p("direction", 1.0),
                    text("component", ["roll", "pitch", "yaw"][k]),
                    p("value", a[k]),
                    text("of", "inertial rpy"),
                ],
                set(l, m, c, &turned(&authored, &from_rpy(a))),
            ));
        }
    }
    // Without the authored axes the turn is fitted (an isotropic tensor has none).
    let spread = t.symmetric_eigenvalues();
    if spread.max() - spread.min() > 1e-12 * spread.max().abs().max(f64::MIN_POSITIVE) {
        out.push(Hypothesis {
            kind: Kind::InertialRpyDropped,
            subject: name.clone(),
            parameters: vec![],
            form: Form::Fitted(Fitted::TensorTurn { link: l }),
        });
    }
    // The CoM read in a child joint's frame.
    for child in model.children(l) {
        let Some(j) = model.link(child).parent_joint else {
            continue;
        };
        let o = model.joint(j).origin_coords();
        let (r, q) = (o.rotation, o.translation);
        if is_identity(&r) && q.norm() == 0.0 {
            continue;
        }
        let forward = q + r * c;
        let back = r.inverse() * (c - q);
        for (sign, com, rot) in [(1.0, forward, r), (-1.0, back, r.inverse())] {
            let mut edits = set(l, m, &com, t);
            let mut params = vec![
                p("direction", sign),
                text("child_joint", &model.joint(j).name),
            ];
            out.push(Hypothesis::exact(
                Kind::ComInChildJointFrame,
                name.clone(),
                params.clone(),
                edits.clone(),
            ));
            if !is_identity(&rot) {
                edits = set(l, m, &com, &turned(t, &rot));
                params.push(p("tensor_turned", 1.0));
                out.push(Hypothesis::exact(
                    Kind::ComInChildJointFrame,
                    name.clone(),
                    params,
                    edits,
                ));
            }
        }
    }
    // A link on a fixed joint: merged without its rotation.
    if let Some(j) = link.parent_joint {
        let joint = model.joint(j);
        let r = joint.origin_coords().rotation;
        if joint.kind() == JointKind::Fixed && !is_identity(&r) {
            for (sign, rot) in [(1.0, r.inverse()), (-1.0, r)] {
                out.push(Hypothesis::exact(
                    Kind::FixedMergeUnrotated,
                    name.clone(),
                    vec![p("direction", sign)],
                    set(l, m, c, &turned(t, &rot)),
                ));
                out.push(Hypothesis::exact(
                    Kind::FixedMergeUnrotated,
                    name.clone(),
                    vec![p("direction", sign), p("com_unrotated", 1.0)],
                    set(l, m, &(rot * c), &turned(t, &rot)),
                ));
            }
        }
    }
    // A unit placeholder read back as absent.
    if m == 1.0 && c.norm() == 0.0 && *t == Matrix3::identity() {
        out.push(Hypothesis::exact(
            Kind::AbsentInertialDefaulted,
            name,
            vec![p("mass", 0.0)],
            vec![Edit::SetInertial {
                link: l,
                inertial: LinkInertial::Absent,
            }],
        ));
    }
}

fn joint_hypotheses(model: &Model, j: JointId, out: &mut Vec<Hypothesis>) {
    let joint = model.joint(j);
    let name = vec![joint.name.clone()];
    let o = *joint.origin_coords();
    let movable = joint.kind().is_movable();
    if movable {
        out.push(Hypothesis::exact(
            Kind::JointAxisSignFlipped,
            name.clone(),
            vec![],
            vec![Edit::Axis {
                joint: j,
                axis: -joint.axis(),
            }],
        ));
        if let Some(coordinate) = model.movable_joints().position(|x| x.name == joint.name) {
            out.push(Hypothesis {
                kind: Kind::JointOffset,
                subject: name.clone(),
                parameters: vec![],
                form: Form::Fitted(Fitted::Offset {
                    coordinate,
                    joint: j,
                }),
            });
        }
    }
    if o.translation.norm() > 0.0 {
        for s in SCALES {
            out.push(Hypothesis::exact(
                Kind::OriginXyzInMillimetres,
                name.clone(),
                vec![p("scale", s)],
                vec![Edit::Origin {
                    joint: j,
                    origin: PoseCoords {
                        rotation: o.rotation,
                        translation: o.translation * s,
                    },
                }],
            ));
        }
    }
    if !is_identity(&o.rotation) {
        let rpy = joint
            .source
            .origin_rpy
            .unwrap_or_else(|| to_rpy(&o.rotation));
        let with = |rotation: Rotation3<f64>| {
            vec![Edit::Origin {
                joint: j,
                origin: PoseCoords {
                    rotation,
                    translation: o.translation,
                },
            }]
        };
        let swapped = [
            (1.0, from_rpy_swapped(rpy)),
            (-1.0, from_rpy(to_rpy_swapped(&o.rotation))),
        ];
        for (sign, r) in swapped {
            if (r.inverse() * o.rotation).angle() > 1e-12 {
                out.push(Hypothesis::exact(
                    Kind::RpyOrderSwapped,
                    name.clone(),
                    vec![p("direction", sign)],
                    with(r),
                ));
            }
        }
        for k in 0..3 {
            if rpy[k] == 0.0 {
                continue;
            }
            for (sign, s) in [
                (1.0, 180.0 / std::f64::consts::PI),
                (-1.0, std::f64::consts::PI / 180.0),
            ] {
                let mut a = rpy;
                a[k] *= s;
                out.push(Hypothesis::exact(
                    Kind::DegreesAsRadians,
                    name.clone(),
                    vec![
                        p("direction", sign),
                        text("component", ["roll", "pitch", "yaw"][k]),
                        p("value", a[k]),
                    ],
                    with(from_rpy(a)),
                ));
            }
        }
    }
}

/// The edits of a fitted hypothesis at parameters `x` on `model`.
pub fn fitted_edits(model: &Model, fitted: Fitted, x: &[f64]) -> Vec<Edit> {
    match fitted {
        Fitted::Offset { coordinate, .. } => vec![Edit::Offset {
            coordinate,
            offset: x[0],
        }],
        Fitted::GravityScale => vec![Edit::Gravity(model.gravity * x[0])],
        Fitted::TensorTurn { link } => {
            let LinkInertial::Authored(i) = model.link(link).inertial() else {
                return Vec::new();
            };
            let (m, c, t) = parts(i);
            set(link, m, &c, &turned(&t, &from_rpy([x[0], x[1], x[2]])))
        }
    }
}

/// The names of a fitted hypothesis's parameters.
pub fn fitted_names(fitted: Fitted) -> &'static [&'static str] {
    match fitted {
        Fitted::Offset { .. } => &["offset"],
        Fitted::GravityScale => &["scale"],
        Fitted::TensorTurn { .. } => &["roll", "pitch", "yaw"],
    }
}
