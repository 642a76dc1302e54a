//! The canonical kinematic tree and the builder every format adapter goes through.

use std::collections::{BTreeMap, HashMap};

use nalgebra::{Unit, Vector3};

use super::error::ModelError;
use super::joint::{Joint, JointDynamics, JointId, JointKind, JointSource, Limits, LinkId, Mimic};
use super::link::{Link, LinkInertial, LinkSource, LinkTags};
use super::roles::{FramePlacement, JointOrigin};
use crate::checked::{DynInertia, DynPose, SemanticError};
use crate::semantics::{FrameId, PoseCoords, PoseTags, Relation, RuleId};

/// Standard gravity (m/s²), as URDF consumers assume it along −z of the root.
pub const STANDARD_GRAVITY: f64 = 9.81;

/// A named frame attached to a link (a tool point, a sensor, a KDL tip).
#[derive(Clone, Debug, PartialEq)]
pub struct NamedFrame {
    /// The frame's name.
    pub name: String,
    /// The link it is fixed to.
    pub link: LinkId,
    /// Its pose in the link frame ([`pose`](Self::pose) names both).
    pub(crate) pose: FramePlacement,
    /// The tags of the pose: this frame, its link's frame.
    pub(crate) tags: PoseTags,
}

impl NamedFrame {
    /// The frame's pose in its link's frame, as a checked pose tagged with both (X2,
    /// G3: it types only as this frame's).
    pub fn pose(&self) -> DynPose {
        DynPose::assume_from_raw(self.tags, *self.pose.as_coords())
    }

    /// The raw coordinates of [`pose`](Self::pose) (escape hatch).
    pub fn pose_coords(&self) -> &PoseCoords {
        self.pose.as_coords()
    }

    /// The frame's runtime tag.
    pub fn tag(&self) -> FrameId {
        self.tags.of
    }
}

/// Where a model came from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SourceFormat {
    /// A URDF file.
    Urdf,
    /// A KDL chain description.
    Kdl,
    /// A Featherstone model (parent array, `Xtree`).
    Featherstone,
    /// A youBot-store parameter table.
    YoubotStore,
    /// A DH table (standard or modified).
    Dh,
    /// Built in code.
    Code,
}

impl SourceFormat {
    /// The name used on the command line.
    pub const fn name(self) -> &'static str {
        match self {
            SourceFormat::Urdf => "urdf",
            SourceFormat::Kdl => "kdl",
            SourceFormat::Featherstone => "featherstone",
            SourceFormat::YoubotStore => "youbot-store",
            SourceFormat::Dh => "dh",
            SourceFormat::Code => "code",
        }
    }
}

/// Something a format adapter noticed that the canonical model cannot hold (element
/// order, a second parser's different reading, an ignored attribute); the lint turns
/// each into a finding.
#[derive(Clone, Debug, PartialEq)]
pub struct SourceNote {
    /// The lint check it belongs to (for example `"parse.element-order"`).
    pub check: &'static str,
    /// The link, joint or element concerned.
    pub subject: String,
    /// What was noticed.
    pub message: String,
}

/// The canonical robot model: a topologically ordered tree of links and joints.
///
/// The one internal convention: every link frame is its parent joint's
/// frame; the joint axis is a unit vector in that frame; inertia is stored as spatial
/// inertia about the link origin in link axes; links are topologically ordered
/// (`links[0]` is the root, a parent always comes before its children) and joint `j`
/// is the parent joint of link `j + 1`, so trees work, not only chains.
///
/// ```
/// use semdyn::model::{JointKind, ModelBuilder, JointSpec};
/// use semdyn::model::roles::JointOrigin;
/// use semdyn::semantics::PoseCoords;
/// use nalgebra::Vector3;
/// let mut b = ModelBuilder::new("pendulum");
/// b.link("base");
/// b.link("arm");
/// b.joint(JointSpec::new("shoulder", JointKind::Continuous, "base", "arm")
///     .axis(Vector3::y()));
/// let model = b.build()?;
/// assert_eq!(model.dof(), 1);
/// assert_eq!(model.link(1).name, "arm");
/// # Ok::<(), semdyn::model::ModelError>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The model's name.
    pub name: String,
    links: Vec<Link>,
    joints: Vec<Joint>,
    frames: Vec<NamedFrame>,
    children: Vec<Vec<LinkId>>,
    link_index: BTreeMap<String, LinkId>,
    joint_index: BTreeMap<String, JointId>,
    /// Gravity in the root link's axes (m/s²); (0, 0, −9.81) unless the source says.
    pub gravity: Vector3<f64>,
    /// The format the model was read from.
    pub format: SourceFormat,
    /// What the adapter noticed that the model cannot hold.
    pub notes: Vec<SourceNote>,
}

impl Model {
    /// All links, root first, parents before children.
    pub fn links(&self) -> &[Link] {
        &self.links
    }

    /// All joints; joint `j` is the parent joint of link `j + 1`.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }

    /// All named frames.
    pub fn frames(&self) -> &[NamedFrame] {
        &self.frames
    }

    /// Link `i`.
    ///
    /// # Panics
    ///
    /// If `i` is not a link of this model, as slice indexing does.
    pub fn link(&self, i: LinkId) -> &Link {
        &self.links[i]
    }

    /// Joint `j`.
    ///
    /// # Panics
    ///
    /// If `j` is not a joint of this model, as slice indexing does.
    pub fn joint(&self, j: JointId) -> &Joint {
        &self.joints[j]
    }

    /// The root link.
    pub fn root(&self) -> &Link {
        &self.links[0]
    }

    /// The link named `name`.
    pub fn link_id(&self, name: &str) -> Option<LinkId> {
        self.link_index.get(name).copied()
    }

    /// The joint named `name`.
    pub fn joint_id(&self, name: &str) -> Option<JointId> {
        self.joint_index.get(name).copied()
    }

    /// This model with every mimic joint free: each movable joint its own coordinate,
    /// what an engine without mimic joints takes ([`Coupled`](crate::dynamics::Coupled)
    /// couples it back).
    pub fn without_mimics(&self) -> Model {
        let mut free = self.clone();
        for j in &mut free.joints {
            j.mimic = None;
        }
        free
    }

    /// This model with the movable joints named in `joints` held at zero: fixed, their
    /// child links rigidly attached at the joint's zero frame, and mimic joints of
    /// theirs fixed with them (at their offset, as a fixed joint is at zero: a mimic
    /// follower of a held joint is refused). Names that are not joints are ignored.
    ///
    /// ```
    /// # let model = semdyn::formats::read(concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/description.urdf").as_ref(), None)?;
    /// assert_eq!(model.dof(), 7);
    /// let arm = model.with_joints_fixed(&["gripper_finger_joint_l", "gripper_finger_joint_r"])?;
    /// assert_eq!(arm.dof(), 5);
    /// assert_eq!(arm.total_mass(), model.total_mass());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`ModelError::MimicOfFixed`] when a mimic joint follows a held joint.
    pub fn with_joints_fixed(&self, joints: &[&str]) -> Result<Model, ModelError> {
        let mut held = self.clone();
        for name in joints {
            let Some(j) = self.joint_id(name) else {
                continue;
            };
            if let Some(follower) = self
                .joints
                .iter()
                .find(|f| f.mimic.as_ref().is_some_and(|m| m.joint == *name))
            {
                return Err(ModelError::MimicOfFixed {
                    joint: follower.name.clone(),
                    leader: name.to_string(),
                });
            }
            held.joints[j].kind = JointKind::Fixed;
        }
        Ok(held)
    }

    /// The parent link of link `i` (`None` for the root).
    pub fn parent(&self, i: LinkId) -> Option<LinkId> {
        self.links[i].parent_joint.map(|j| self.joints[j].parent)
    }

    /// The children of link `i`.
    pub fn children(&self, i: LinkId) -> impl Iterator<Item = LinkId> + '_ {
        self.children[i].iter().copied()
    }

    /// Degrees of freedom: the movable joints that have a coordinate of their own
    /// (a mimic joint follows its leader's, [`Coupling`](super::Coupling)).
    pub fn dof(&self) -> usize {
        self.movable_joints().count()
    }

    /// The joints of `q`, in tree order: the movable joints with a coordinate of their
    /// own (a mimic joint is not one, [`Coupling`](super::Coupling)).
    pub fn movable_joints(&self) -> impl Iterator<Item = &Joint> + '_ {
        (0..self.joints.len())
            .filter(|&j| self.is_coordinate(j))
            .map(|j| &self.joints[j])
    }

    /// The leader a movable joint follows and the composed multiplier and offset, or
    /// `None` when the joint is its own coordinate (no mimic, or one that does not
    /// resolve to a movable joint that is not itself a follower: a cycle, a fixed or
    /// missing leader).
    pub(crate) fn mimic_leader(&self, joint: JointId) -> Option<(JointId, f64, f64)> {
        let (mut multiplier, mut offset) = (1.0, 0.0);
        let mut at = joint;
        // A chain longer than the number of joints is a cycle.
        for _ in 0..=self.joints.len() {
            let Some(m) = &self.joint(at).mimic else {
                return (at != joint).then_some((at, multiplier, offset));
            };
            let leader = self.joint_id(&m.joint)?;
            if leader == joint || self.joint(leader).kind == JointKind::Fixed {
                return None;
            }
            // q_at = m·q_leader + o, and q_joint = multiplier·q_at + offset.
            offset += multiplier * m.offset;
            multiplier *= m.multiplier;
            at = leader;
        }
        None
    }

    /// Whether movable joint `joint` has a coordinate of its own (it is not a resolved
    /// mimic joint).
    pub(crate) fn is_coordinate(&self, joint: JointId) -> bool {
        self.joint(joint).kind.is_movable() && self.mimic_leader(joint).is_none()
    }

    /// Every movable joint in tree order, mimic joints included: the joints of the
    /// [`DynamicsView`](super::DynamicsView)'s bodies.
    pub fn moving_joints(&self) -> impl Iterator<Item = &Joint> + '_ {
        self.joints.iter().filter(|j| j.kind.is_movable())
    }

    /// Whether every link has at most one child (a serial chain).
    pub fn is_chain(&self) -> bool {
        (0..self.links.len()).all(|i| self.children(i).count() <= 1)
    }

    /// Total mass of every link (absent inertials count as zero).
    pub fn total_mass(&self) -> f64 {
        self.links.iter().map(|l| l.inertial.mass()).sum()
    }

    /// The same model with every named frame turned into a massless link on a fixed
    /// joint named `<frame>_joint`: how formats without named frames (URDF) hold
    /// them.
    pub fn with_frames_as_links(&self) -> Result<Model, ModelError> {
        let mut b = self.rebuild(|_| true);
        for f in &self.frames {
            b.link(&f.name);
            b.joint(
                JointSpec::new(
                    &format!("{}_joint", f.name),
                    JointKind::Fixed,
                    &self.links[f.link].name,
                    &f.name,
                )
                .origin(crate::model::roles::relabel(&f.pose)),
            );
        }
        b.build()
    }

    /// The same model without its named frames (which carry no mass).
    pub(crate) fn without_frames(&self) -> Model {
        Model {
            frames: Vec::new(),
            ..self.clone()
        }
    }

    /// A builder holding this model's links for which `keep` holds, the joints
    /// between them, the name, format, gravity and notes (not the named frames).
    fn rebuild(&self, keep: impl Fn(LinkId) -> bool) -> ModelBuilder {
        let mut b = ModelBuilder::new(&self.name);
        b.format(self.format);
        b.gravity(self.gravity);
        for (_, l) in self.links.iter().enumerate().filter(|(i, _)| keep(*i)) {
            b.link_with(&l.name, l.inertial.clone(), l.source.clone());
        }
        for j in self
            .joints
            .iter()
            .filter(|j| keep(j.parent) && keep(j.child))
        {
            b.joints.push(JointSpec {
                name: j.name.clone(),
                kind: j.kind,
                parent: self.links[j.parent].name.clone(),
                child: self.links[j.child].name.clone(),
                origin: j.origin,
                axis: j.axis.into_inner(),
                limits: j.limits,
                mimic: j.mimic.clone(),
                dynamics: j.dynamics,
                source: j.source.clone(),
            });
        }
        b.notes = self.notes.clone();
        b
    }

    /// Sets link `i`'s inertia from a checked inertia that names it: `inertia` must be
    /// the inertia of link `i`'s body about its origin in its axes (G3; another link's
    /// inertia is refused).
    ///
    /// # Panics
    ///
    /// If `i` is not a link of this model (an index from another model's
    /// [`link_id`](Self::link_id)), as [`link`](Self::link) and slice indexing do.
    pub fn set_inertia(&mut self, i: LinkId, inertia: &DynInertia) -> Result<(), SemanticError> {
        let link = &mut self.links[i];
        let expected = link.tags.inertia();
        if inertia.tags() != expected {
            return Err(SemanticError::Boundary {
                rule: RuleId::G3,
                expected: Relation::Inertia(expected),
                found: inertia.relation(),
            });
        }
        link.inertial = LinkInertial::Authored(*inertia.as_coords());
        Ok(())
    }

    /// Removed (G3): see [`set_inertia`](Self::set_inertia) and
    /// [`assume_inertial`](Self::assume_inertial).
    #[doc(hidden)]
    pub fn inertial_mut<I>(&mut self, i: I) -> &mut LinkInertial
    where
        I: crate::semantics::refusal::G2Removed<crate::semantics::refusal::removed::InertialMut>,
    {
        crate::semantics::refusal::G2Removed::refused(&i)
    }

    /// Replaces link `i`'s inertial data by `inertial` (raw coordinates about the link
    /// origin in link axes, or [`LinkInertial::Absent`]): asserts that the numbers are this
    /// link's (escape hatch, as `assume_from_raw`).
    pub fn assume_inertial(&mut self, i: LinkId, inertial: LinkInertial) {
        self.links[i].inertial = inertial;
    }

    /// The same model with every link `factor` times as dense: mass, first moment
    /// and rotational inertia scaled together, so the centres of mass and the shapes
    /// stay (a plant whose masses are 10 % off is `with_inertia_scaled(1.1)`).
    /// Links without an inertial stay without.
    ///
    /// ```
    /// # let model = semdyn::formats::read(concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store.urdf").as_ref(), None)?;
    /// let heavier = model.with_inertia_scaled(1.1)?;
    /// let mass = |m: &semdyn::model::Model| -> f64 {
    ///     m.links().iter().map(|l| l.inertial().mass()).sum()
    /// };
    /// assert!((mass(&heavier) - 1.1 * mass(&model)).abs() < 1e-12);
    /// assert!(model.with_inertia_scaled(-1.0).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`ModelError::BadInertiaScale`] unless `factor` is finite and positive.
    pub fn with_inertia_scaled(&self, factor: f64) -> Result<Model, ModelError> {
        if !(factor.is_finite() && factor > 0.0) {
            return Err(ModelError::BadInertiaScale { factor });
        }
        let mut m = self.clone();
        for link in &mut m.links {
            if let LinkInertial::Authored(i) = &link.inertial {
                let mut c = *i;
                c.mass *= factor;
                c.first_moment *= factor;
                c.rotational *= factor;
                link.inertial = LinkInertial::Authored(c);
            }
        }
        Ok(m)
    }

    /// Mutable access to a joint's origin, axis, limits and dynamics; the topology
    /// stays fixed.
    pub fn joint_mut(&mut self, j: JointId) -> JointMut<'_> {
        let joint = &mut self.joints[j];
        JointMut {
            origin: &mut joint.origin,
            origin_tags: joint.origin_tags,
            axis: &mut joint.axis,
            limits: &mut joint.limits,
            dynamics: &mut joint.dynamics,
        }
    }
}

/// The editable geometry of a joint ([`Model::joint_mut`]).
#[derive(Debug)]
pub struct JointMut<'a> {
    origin: &'a mut JointOrigin,
    origin_tags: PoseTags,
    /// The unit axis in the child frame.
    pub axis: &'a mut Unit<Vector3<f64>>,
    /// The limits.
    pub limits: &'a mut Option<Limits>,
    /// Damping and friction.
    pub dynamics: &'a mut Option<JointDynamics>,
}

impl JointMut<'_> {
    /// Sets the origin from a checked pose with this joint's tags: its zero frame
    /// relative to the parent link's frame ([`Joint::origin`]; G3: another joint's
    /// origin, or the child link's pose at some `q`, is refused). From the child's
    /// measured pose `x_pc` at `q`: `x_pc.compose(&joint.motion(q)?.inverse())`.
    pub fn set_origin(&mut self, origin: &DynPose) -> Result<(), SemanticError> {
        if origin.tags() != self.origin_tags {
            return Err(SemanticError::Boundary {
                rule: RuleId::G3,
                expected: Relation::Pose(self.origin_tags),
                found: origin.relation(),
            });
        }
        *self.origin = JointOrigin::assume_from_raw(*origin.as_coords());
        Ok(())
    }

    /// Sets the origin from raw coordinates (the child frame in the parent frame at
    /// `q = 0`): asserts that the numbers are this joint's (escape hatch, as
    /// `assume_from_raw`).
    pub fn assume_origin(&mut self, origin: PoseCoords) {
        *self.origin = JointOrigin::assume_from_raw(origin);
    }

    /// The current origin, checked ([`Joint::origin`]).
    pub fn origin(&self) -> DynPose {
        DynPose::assume_from_raw(self.origin_tags, *self.origin.as_coords())
    }
}

/// A joint as an adapter describes it, with links named, before the tree is checked.
#[derive(Clone, Debug)]
pub struct JointSpec {
    name: String,
    kind: JointKind,
    parent: String,
    child: String,
    origin: JointOrigin,
    axis: Vector3<f64>,
    limits: Option<Limits>,
    mimic: Option<Mimic>,
    dynamics: Option<JointDynamics>,
    source: JointSource,
}

impl JointSpec {
    /// A joint of `kind` from `parent` to `child`, identity origin, axis x.
    pub fn new(name: &str, kind: JointKind, parent: &str, child: &str) -> JointSpec {
        JointSpec {
            name: name.to_string(),
            kind,
            parent: parent.to_string(),
            child: child.to_string(),
            origin: JointOrigin::identity_relabelled(),
            axis: Vector3::x(),
            limits: None,
            mimic: None,
            dynamics: None,
            source: JointSource::default(),
        }
    }

    /// The child frame relative to the parent frame at `q = 0`.
    pub fn origin(mut self, origin: JointOrigin) -> Self {
        self.origin = origin;
        self
    }

    /// The axis in the child frame (normalised by the builder; a zero axis on a
    /// movable joint is an error).
    pub fn axis(mut self, axis: Vector3<f64>) -> Self {
        self.axis = axis;
        self
    }

    /// Limits.
    pub fn limits(mut self, limits: Limits) -> Self {
        self.limits = Some(limits);
        self
    }

    /// Mimic relation.
    pub fn mimic(mut self, mimic: Mimic) -> Self {
        self.mimic = Some(mimic);
        self
    }

    /// Damping and friction.
    pub fn dynamics(mut self, dynamics: JointDynamics) -> Self {
        self.dynamics = Some(dynamics);
        self
    }

    /// What the source said, for the lint.
    pub fn source(mut self, source: JointSource) -> Self {
        self.source = source;
        self
    }
}

impl JointOrigin {
    /// The identity origin (the child frame coincides with the parent frame at zero):
    /// a model's default, which the file asserts by giving no origin.
    pub(crate) fn identity_relabelled() -> JointOrigin {
        JointOrigin::assume_from_raw(crate::semantics::PoseCoords::identity())
    }
}

#[derive(Clone, Debug)]
struct LinkSpec {
    name: String,
    inertial: LinkInertial,
    source: LinkSource,
}

#[derive(Clone, Debug)]
struct FrameSpec {
    name: String,
    link: String,
    pose: FramePlacement,
}

/// Collects links, joints and frames in any order and checks the tree once: unique
/// names, existing parents, one root, no cycles, no link with two parents, supported
/// joint types, finite numbers, non-zero axes. Every adapter builds through it, so
/// every format gets the same checks and the same messages.
#[derive(Clone, Debug)]
pub struct ModelBuilder {
    name: String,
    links: Vec<LinkSpec>,
    joints: Vec<JointSpec>,
    frames: Vec<FrameSpec>,
    gravity: Vector3<f64>,
    format: SourceFormat,
    notes: Vec<SourceNote>,
}

impl ModelBuilder {
    /// An empty model named `name`.
    pub fn new(name: &str) -> ModelBuilder {
        ModelBuilder {
            name: name.to_string(),
            links: Vec::new(),
            joints: Vec::new(),
            frames: Vec::new(),
            gravity: Vector3::new(0.0, 0.0, -STANDARD_GRAVITY),
            format: SourceFormat::Code,
            notes: Vec::new(),
        }
    }

    /// Records the source format.
    pub fn format(&mut self, format: SourceFormat) {
        self.format = format;
    }

    /// Sets gravity, in the root link's axes.
    pub fn gravity(&mut self, g: Vector3<f64>) {
        self.gravity = g;
    }

    /// Adds a massless link without inertial.
    pub fn link(&mut self, name: &str) {
        self.link_with(name, LinkInertial::Absent, LinkSource::default())
    }

    /// Adds a link with its inertial and source record.
    pub fn link_with(&mut self, name: &str, inertial: LinkInertial, source: LinkSource) {
        self.links.push(LinkSpec {
            name: name.to_string(),
            inertial,
            source,
        });
    }

    /// Adds a joint.
    pub fn joint(&mut self, joint: JointSpec) {
        self.joints.push(joint);
    }

    /// Attaches a named frame to link `link`.
    pub fn frame(&mut self, name: &str, link: &str, pose: FramePlacement) {
        self.frames.push(FrameSpec {
            name: name.to_string(),
            link: link.to_string(),
            pose,
        });
    }

    /// Records an adapter note for the lint.
    pub fn note(&mut self, check: &'static str, subject: &str, message: String) {
        self.notes.push(SourceNote {
            check,
            subject: subject.to_string(),
            message,
        });
    }

    /// Checks the tree and orders it topologically (children in the order their
    /// joints were given).
    pub fn build(self) -> Result<Model, ModelError> {
        if self.links.is_empty() {
            return Err(ModelError::Empty);
        }
        check_names(&self)?;
        let mut index: HashMap<&str, usize> = HashMap::new();
        for (i, l) in self.links.iter().enumerate() {
            if index.insert(l.name.as_str(), i).is_some() {
                return Err(ModelError::DuplicateLink(l.name.clone()));
            }
            check_inertial_finite(&l.name, &l.inertial)?;
        }
        let mut joint_names: HashMap<&str, usize> = HashMap::new();
        let mut parent_of: BTreeMap<usize, Vec<usize>> = BTreeMap::new();
        for (k, j) in self.joints.iter().enumerate() {
            if joint_names.insert(j.name.as_str(), k).is_some() {
                return Err(ModelError::DuplicateJoint(j.name.clone()));
            }
            let lookup = |role: &'static str, link: &str| {
                index
                    .get(link)
                    .copied()
                    .ok_or_else(|| ModelError::MissingLink {
                        joint: j.name.clone(),
                        role,
                        link: link.to_string(),
                    })
            };
            let p = lookup("parent", &j.parent)?;
            let c = lookup("child", &j.child)?;
            if p == c {
                return Err(ModelError::SelfLoop {
                    joint: j.name.clone(),
                    link: j.child.clone(),
                });
            }
            parent_of.entry(c).or_default().push(k);
            check_joint_finite(j)?;
        }
        for (&c, js) in &parent_of {
            if js.len() > 1 {
                return Err(ModelError::TwoParents {
                    link: self.links[c].name.clone(),
                    joints: js.iter().map(|&k| self.joints[k].name.clone()).collect(),
                });
            }
        }
        for j in &self.joints {
            if let Some(m) = &j.mimic
                && !joint_names.contains_key(m.joint.as_str())
            {
                return Err(ModelError::MissingMimicTarget {
                    joint: j.name.clone(),
                    target: m.joint.clone(),
                });
            }
        }
        let roots: Vec<usize> = (0..self.links.len())
            .filter(|i| !parent_of.contains_key(i))
            .collect();
        let root = match roots.as_slice() {
            [] => {
                return Err(ModelError::NoRoot {
                    joints: self
                        .joints
                        .iter()
                        .take(10)
                        .map(|j| j.name.clone())
                        .collect(),
                });
            }
            [r] => *r,
            many => {
                return Err(ModelError::MultipleRoots(
                    many.iter().map(|&i| self.links[i].name.clone()).collect(),
                ));
            }
        };
        // Breadth-first from the root; children keep the order of their joints.
        let mut children: Vec<Vec<usize>> = vec![Vec::new(); self.links.len()];
        let mut joint_parent = vec![0usize; self.joints.len()];
        for (k, j) in self.joints.iter().enumerate() {
            let p = index[j.parent.as_str()];
            joint_parent[k] = p;
            children[p].push(k);
        }
        let mut order = vec![root];
        let mut new_index = vec![usize::MAX; self.links.len()];
        new_index[root] = 0;
        let mut joint_order = Vec::new();
        let mut head = 0;
        while head < order.len() {
            let l = order[head];
            head += 1;
            for &k in &children[l] {
                let c = index[self.joints[k].child.as_str()];
                new_index[c] = order.len();
                order.push(c);
                joint_order.push(k);
            }
        }
        if order.len() != self.links.len() {
            let mut links: Vec<String> = (0..self.links.len())
                .filter(|&i| new_index[i] == usize::MAX)
                .map(|i| self.links[i].name.clone())
                .collect();
            links.sort();
            return Err(ModelError::Cycle {
                root: self.links[root].name.clone(),
                links,
            });
        }
        let mut joints = Vec::with_capacity(joint_order.len());
        for (j_new, &k) in joint_order.iter().enumerate() {
            let spec = &self.joints[k];
            let axis = if spec.kind.is_movable() {
                Unit::try_new(spec.axis, 1e-12).ok_or_else(|| ModelError::ZeroAxis {
                    joint: spec.name.clone(),
                    x: spec.axis.x,
                    y: spec.axis.y,
                    z: spec.axis.z,
                })?
            } else {
                Unit::try_new(spec.axis, 1e-12).unwrap_or_else(Vector3::x_axis)
            };
            let mut source = spec.source.clone();
            if source.authored_axis.is_none() {
                source.authored_axis = Some(spec.axis);
            }
            joints.push(Joint {
                name: spec.name.clone(),
                kind: spec.kind,
                parent: new_index[joint_parent[k]],
                child: j_new + 1,
                origin: spec.origin,
                // Set below, once the links have their tags.
                origin_tags: PoseTags {
                    of: <crate::semantics::World as crate::semantics::Frame>::TAG,
                    wrt: <crate::semantics::World as crate::semantics::Frame>::TAG,
                },
                motion_tags: PoseTags {
                    of: <crate::semantics::World as crate::semantics::Frame>::TAG,
                    wrt: <crate::semantics::World as crate::semantics::Frame>::TAG,
                },
                axis,
                limits: spec.limits,
                mimic: spec.mimic.clone(),
                dynamics: spec.dynamics,
                source,
            });
        }
        let links: Vec<Link> = order
            .iter()
            .enumerate()
            .map(|(i, &old)| Link {
                name: self.links[old].name.clone(),
                inertial: self.links[old].inertial.clone(),
                parent_joint: (i > 0).then(|| i - 1),
                source: self.links[old].source.clone(),
                tags: LinkTags::of(&self.links[old].name, i == 0),
            })
            .collect();
        if let Some(world) = links
            .iter()
            .skip(1)
            .find(|l| l.name == crate::semantics::tags::decl::RESERVED)
        {
            return Err(ModelError::ReservedName {
                kind: "link",
                name: world.name.clone(),
            });
        }
        for j in &mut joints {
            let zero = crate::checked::model_tags::model_joint_zero_tag(
                &j.name,
                links[j.parent].tags.body,
            );
            j.origin_tags = PoseTags {
                of: zero,
                wrt: links[j.parent].tags.frame,
            };
            j.motion_tags = PoseTags {
                of: links[j.child].tags.frame,
                wrt: zero,
            };
        }
        let zero_frames: HashMap<String, &str> = self
            .joints
            .iter()
            .map(|j| {
                (
                    crate::checked::model_tags::joint_zero_name(&j.name),
                    j.name.as_str(),
                )
            })
            .collect();
        let taken = |kind: &'static str, name: &str| match zero_frames.get(name) {
            Some(joint) => Err(ModelError::JointZeroName {
                kind,
                name: name.to_owned(),
                joint: (*joint).to_owned(),
            }),
            None => Ok(()),
        };
        for l in &self.links {
            taken("link", &l.name)?;
        }
        for f in &self.frames {
            taken("frame", &f.name)?;
        }
        let mut frames = Vec::with_capacity(self.frames.len());
        let mut frame_names: HashMap<&str, ()> = HashMap::new();
        for f in &self.frames {
            if f.name == crate::semantics::tags::decl::RESERVED {
                return Err(ModelError::ReservedName {
                    kind: "frame",
                    name: f.name.clone(),
                });
            }
            if index.contains_key(f.name.as_str()) || frame_names.insert(&f.name, ()).is_some() {
                return Err(ModelError::DuplicateFrame(f.name.clone()));
            }
            let link = index
                .get(f.link.as_str())
                .ok_or_else(|| ModelError::MissingFrameLink {
                    frame: f.name.clone(),
                    link: f.link.clone(),
                })?;
            let pc = f.pose.as_coords();
            let element = format!("frame `{}`", f.name);
            for (i, v) in pc.translation.iter().enumerate() {
                ModelError::check_finite(&element, ["x", "y", "z"][i], *v)?;
            }
            for v in pc.rotation.matrix().iter() {
                ModelError::check_finite(&element, "rotation", *v)?;
            }
            let on = &links[new_index[*link]].tags;
            frames.push(NamedFrame {
                name: f.name.clone(),
                link: new_index[*link],
                pose: f.pose,
                tags: PoseTags {
                    of: crate::checked::model_tags::model_frame_tag(&f.name, on.body),
                    wrt: on.frame,
                },
            });
        }
        for (i, v) in self.gravity.iter().enumerate() {
            ModelError::check_finite("model", ["gravity x", "gravity y", "gravity z"][i], *v)?;
        }
        let mut children = vec![Vec::new(); links.len()];
        for j in &joints {
            children[j.parent].push(j.child);
        }
        let link_index = links
            .iter()
            .enumerate()
            .map(|(i, l)| (l.name.clone(), i))
            .collect();
        let joint_index = joints
            .iter()
            .enumerate()
            .map(|(i, j)| (j.name.clone(), i))
            .collect();
        Ok(Model {
            name: self.name,
            links,
            joints,
            frames,
            children,
            link_index,
            joint_index,
            gravity: self.gravity,
            format: self.format,
            notes: self.notes,
        })
    }
}

/// No element may have an empty name: every message names its element.
fn check_names(b: &ModelBuilder) -> Result<(), ModelError> {
    let empty = |s: &str| s.trim().is_empty();
    if let Some(k) = b.links.iter().position(|l| empty(&l.name)) {
        let near = k
            .checked_sub(1)
            .map(|p| format!("link `{}`", b.links[p].name));
        return Err(ModelError::EmptyName { kind: "link", near });
    }
    if let Some(j) = b.joints.iter().find(|j| empty(&j.name)) {
        let near = Some(format!("the joint from `{}` to `{}`", j.parent, j.child));
        return Err(ModelError::EmptyName {
            kind: "joint",
            near,
        });
    }
    if let Some(f) = b.frames.iter().find(|f| empty(&f.name)) {
        let near = Some(format!("link `{}`", f.link));
        return Err(ModelError::EmptyName {
            kind: "frame",
            near,
        });
    }
    Ok(())
}

fn check_inertial_finite(link: &str, inertial: &LinkInertial) -> Result<(), ModelError> {
    if let LinkInertial::Authored(i) = inertial {
        let c = i;
        let element = format!("link `{link}`");
        ModelError::check_finite(&element, "mass", c.mass)?;
        for (k, v) in c.first_moment.iter().enumerate() {
            ModelError::check_finite(&element, ["com x", "com y", "com z"][k], *v)?;
        }
        for v in c.rotational.iter() {
            ModelError::check_finite(&element, "inertia", *v)?;
        }
    }
    Ok(())
}

fn check_joint_finite(j: &JointSpec) -> Result<(), ModelError> {
    let element = format!("joint `{}`", j.name);
    let o = j.origin.as_coords();
    for (k, v) in o.translation.iter().enumerate() {
        ModelError::check_finite(&element, ["origin x", "origin y", "origin z"][k], *v)?;
    }
    for v in o.rotation.matrix().iter() {
        ModelError::check_finite(&element, "origin rotation", *v)?;
    }
    for (k, v) in j.axis.iter().enumerate() {
        ModelError::check_finite(&element, ["axis x", "axis y", "axis z"][k], *v)?;
    }
    if let Some(l) = &j.limits {
        for (field, v) in [
            ("limit lower", l.lower),
            ("limit upper", l.upper),
            ("limit effort", l.effort),
            ("limit velocity", l.velocity),
        ] {
            ModelError::check_finite(&element, field, v)?;
        }
    }
    if let Some(d) = &j.dynamics {
        ModelError::check_finite(&element, "dynamics damping", d.damping)?;
        ModelError::check_finite(&element, "dynamics friction", d.friction)?;
    }
    if let Some(m) = &j.mimic {
        ModelError::check_finite(&element, "mimic multiplier", m.multiplier)?;
        ModelError::check_finite(&element, "mimic offset", m.offset)?;
    }
    Ok(())
}
