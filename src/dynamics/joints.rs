//! What the typed algorithms share: the role markers of one joint, the joint's pose
//! and motion subspace at `q`, and the one place stored values change role.
//!
//! Every algorithm walks the tree with values stored per body in the
//! [`ThisLink`] role; a child reads its parent's values in the [`ParentLink`] role,
//! and a parent reads its children's reactions as from [`ChildLink`]. The relabel is
//! [`relabel`], implemented for exactly the values that cross a joint.

use nalgebra::{Rotation3, Unit, Vector3};

use super::engine::check_state;
use super::error::StateError;
use crate::model::dynamics_view::LinkRole;
use crate::model::dynamics_view::MergedBody;
use crate::model::roles::{ParentLink, ThisLink};
use crate::model::{DynamicsView, JointKind};
use crate::semantics::coords::{DENSE, has_known_zeros};
use crate::semantics::trig::sin_cos_f64;
use crate::semantics::{
    Acceleration, AtRest, Frame, Gravity, Inertia, MotionCoords, MotionSubspace, Pose, PoseCoords,
    Rigid, Twist, World, Wrench,
};

/// The markers declared here (`tags!` writes `unsafe impl`s of the declarations).
mod markers {
    #![allow(unsafe_code)]
    use crate::model::roles::ParentLink;

    crate::tags! {
        /// A child of [`ThisLink`] in a backward pass (the source of the reaction it
        /// exerts on its parent).
        pub(crate) link ChildLink = "child link";
        /// The child link's frame at `q = 0`, fixed to the parent: the joint's zero.
        pub(crate) frame JointZero on ParentLink;
    }
}
pub(crate) use markers::{ChildLink, JointZero};

/// `$body` compiled for the known zeros `$zeros` (a joint's `(RA, A)`,
/// [`TypedJoint::rotation_zeros`]), with `$ra` and `$a` the constants: one arm per
/// pattern, chosen by one jump.
macro_rules! with_known_zeros {
    ($zeros:expr, |$ra:ident, $a:ident| $body:expr) => {
        match $zeros {
            (0, 0) => with_known_zeros!(@ 0, 0, $ra, $a, $body),
            (0, 1) => with_known_zeros!(@ 0, 1, $ra, $a, $body),
            (0, 2) => with_known_zeros!(@ 0, 2, $ra, $a, $body),
            (1, 0) => with_known_zeros!(@ 1, 0, $ra, $a, $body),
            (1, 1) => with_known_zeros!(@ 1, 1, $ra, $a, $body),
            (1, 2) => with_known_zeros!(@ 1, 2, $ra, $a, $body),
            (2, 0) => with_known_zeros!(@ 2, 0, $ra, $a, $body),
            (2, 1) => with_known_zeros!(@ 2, 1, $ra, $a, $body),
            (2, 2) => with_known_zeros!(@ 2, 2, $ra, $a, $body),
            _ => with_known_zeros!(@ $crate::semantics::coords::DENSE, $crate::semantics::coords::DENSE, $ra, $a, $body),
        }
    };
    (@ $r:expr, $c:expr, $ra:ident, $a:ident, $body:expr) => {{
        const $ra: usize = $r;
        const $a: usize = $c;
        $body
    }};
}

pub(crate) use with_known_zeros;

/// The twist of link `L` relative to the world, at its origin, in its axes.
pub(crate) type LinkTwist<L> = Twist<L, L, World, L>;
/// The spatial acceleration of link `L` relative to the world, at its origin, in its axes.
pub(crate) type LinkAcceleration<L> = Acceleration<L, L, World, L>;
/// A joint's motion subspace: the twist of [`ThisLink`] relative to [`ParentLink`]
/// for a unit rate, at this link's origin in its axes.
pub(crate) type JointTwist = MotionSubspace<ThisLink, ThisLink, ParentLink, ThisLink>;

/// The joint's motion subspace `S`: the twist of the child relative to the parent
/// for a unit joint rate, at the child origin in child axes (the axis is fixed there).
pub(crate) fn unit_joint_twist<P: LinkRole, C: LinkRole>(
    kind: JointKind,
    axis: &Vector3<f64>,
) -> MotionSubspace<C, C, P, C> {
    let (angular, linear) = if kind.is_rotational() {
        (*axis, Vector3::zeros())
    } else {
        (Vector3::zeros(), *axis)
    };
    MotionSubspace::assume_from_raw(MotionCoords { angular, linear })
}

/// The model's fixed base: the root link, attached to the world.
#[allow(unsafe_code)]
pub(crate) fn root_fixed() -> Rigid<ThisLink, World> {
    // SAFETY: every model semdyn reads has a fixed base: its root link is rigidly
    // attached to the world (floating joints are refused when a model is built), and
    // the runtime loops hold the root's values in the ThisLink role of body 0 only.
    unsafe { Rigid::assume() }
}

/// The view's gravity, in the root link's axes (where the model states it).
pub(crate) fn root_gravity(g: &Vector3<f64>) -> Gravity<ThisLink> {
    Gravity::assume_from_raw(*g)
}

/// The pose of the child frame in the parent at joint value `q`: `Xtree · Xj(q)`, a
/// rotation about or a translation along the axis. `Z` is the joint's zero: the
/// frame fixed to the parent where the child frame is at `q = 0` ([`JointZero`] in
/// the runtime loops, one marker per joint in a typed chain).
pub(crate) fn child_in_parent<Z: Frame, P: LinkRole, C: LinkRole>(
    x_tree: &Pose<Z, P>,
    kind: JointKind,
    axis: &Unit<Vector3<f64>>,
    q: f64,
) -> Pose<C, P> {
    let (sin, cos) = if kind.is_rotational() {
        sin_cos_f64(q)
    } else {
        (0.0, 1.0) // not read
    };
    child_in_parent_sin_cos(x_tree, kind, axis, q, sin, cos)
}

/// [`child_in_parent`] with `sin q` and `cos q` given (a chain computes every joint's
/// at once, [`sin_cos_each`](crate::semantics::trig::sin_cos_each)); a prismatic
/// joint reads only `q`. Always inlined: out of line, its pose came back through
/// memory and was copied again (store-forwarding stalls, a tenth of `g(q)`).
#[inline(always)]
pub(crate) fn child_in_parent_sin_cos<Z: Frame, P: LinkRole, C: LinkRole>(
    x_tree: &Pose<Z, P>,
    kind: JointKind,
    axis: &Unit<Vector3<f64>>,
    q: f64,
    sin: f64,
    cos: f64,
) -> Pose<C, P> {
    if kind.is_rotational() {
        // X_tree · Rot(axis, q), C's pose in P: `x_tree.compose(&Xj)` with Xj the pose
        // of C in Z, by the kernel that skips Rodrigues' formula for a coordinate axis.
        return Pose::assume_from_raw(x_tree.as_coords().then_rotate_about_sin_cos(axis, sin, cos));
    }
    let motion: Pose<C, Z> = Pose::assume_from_raw(PoseCoords {
        rotation: Rotation3::identity(),
        translation: axis.into_inner() * q,
    });
    x_tree.compose(&motion)
}

/// One movable joint typed between its two links: its zero `Z` (the child frame at
/// `q = 0`, fixed to the parent `P`), its type and axis, and its motion subspace
/// `S` (child `C` relative to `P`). What the fixed-size chains store per joint.
#[derive(Clone, Copy, Debug)]
pub(crate) struct TypedJoint<Z: Frame, P: LinkRole, C: LinkRole> {
    zero: Pose<Z, P>,
    kind: JointKind,
    axis: Unit<Vector3<f64>>,
    /// The motion subspace `S`, constant in the child frame.
    pub(crate) s: MotionSubspace<C, C, P, C>,
}

impl<Z: Frame, P: LinkRole, C: LinkRole> TypedJoint<Z, P, C> {
    /// The joint of body `b` of a dynamics view, its stored roles (the origin of
    /// [`ThisLink`] in [`ParentLink`]) read as the zero of this joint between `P` and
    /// `C`: the one relabel, made once when a chain is built.
    pub(crate) fn of_body(b: &MergedBody) -> TypedJoint<Z, P, C> {
        TypedJoint {
            zero: relabel_pose(&b.x_tree),
            kind: b.kind,
            axis: b.axis,
            s: unit_joint_twist::<P, C>(b.kind, &b.axis),
        }
    }

    /// The known zeros every [`child_in_parent`](Self::child_in_parent) rotation has,
    /// as the `(RA, A)` of the sparse kernels
    /// ([`known_zero`](crate::semantics::coords::known_zero)), or `(DENSE, DENSE)`.
    /// About the coordinate axis `±e_a` the rotation is `R_tree·Rot(±e_a, q)`, built
    /// with column `a` kept and the other two mixed: when `R_tree` has the zeros of
    /// some `(ra, a)` exactly, so has the rotation at every `q`. A prismatic joint's
    /// rotation is `R_tree` itself.
    pub(crate) fn rotation_zeros(&self) -> (usize, usize) {
        let r = &self.zero.as_coords().rotation;
        let a = self.axis.as_ref();
        // A revolute joint's rotation keeps the pattern only about the axis
        // `then_rotate_about` takes as a coordinate axis: exactly ±e_a. A prismatic
        // joint's is `R_tree`'s, whatever the axis.
        let candidate = |k: usize| {
            !self.kind.is_rotational()
                || (a[k].abs() == 1.0 && (0..3).all(|j| j == k || a[j] == 0.0))
        };
        (0..3)
            .filter(|&k| candidate(k))
            .flat_map(|a| (0..3).map(move |ra| (ra, a)))
            .find(|&(ra, a)| has_known_zeros(r, ra, a))
            .unwrap_or((DENSE, DENSE))
    }

    /// The child's pose in the parent at `q = 0`: the joint's zero, which is where the
    /// child frame is at `q = 0` (what [`child_in_parent`](Self::child_in_parent)
    /// gives at 0, without its arithmetic).
    #[inline]
    pub(crate) fn child_at_zero(&self) -> Pose<C, P> {
        relabel_pose(&self.zero)
    }

    /// The child's pose in the parent at joint value `q` ([`child_in_parent`]).
    #[inline]
    pub(crate) fn child_in_parent(&self, q: f64) -> Pose<C, P> {
        child_in_parent(&self.zero, self.kind, &self.axis, q)
    }

    /// [`child_in_parent`](Self::child_in_parent) with `sin q` and `cos q` given
    /// ([`child_in_parent_sin_cos`]).
    #[inline(always)]
    pub(crate) fn child_in_parent_sin_cos(&self, q: f64, sin: f64, cos: f64) -> Pose<C, P> {
        child_in_parent_sin_cos(&self.zero, self.kind, &self.axis, q, sin, cos)
    }
}

/// Body `b`'s inertia (stored about [`ThisLink`]'s origin in its axes) as the inertia
/// of link `L` about its own origin in its own axes: the relabel a chain with a marker
/// per link makes once, when it is built.
pub(crate) fn link_inertia<L: LinkRole>(b: &MergedBody) -> Inertia<L, L, L> {
    Inertia::assume_from_raw(*b.inertia.as_coords())
}

/// A stored pose read in other roles: the model's joint origin (the child frame at
/// `q = 0`) as the joint's zero, and the composed pose as the child's.
fn relabel_pose<A: Frame, B: Frame, C: Frame, D: Frame>(x: &Pose<A, B>) -> Pose<C, D> {
    Pose::assume_from_raw(*x.as_coords())
}

/// Every body's joint at `q`, root included (identity pose, empty subspace): the pose
/// of the body in its parent and the motion subspace, a mimic joint's at its value
/// through the coupling. A `q` of another length than the view's degrees of freedom,
/// or not finite, is refused.
pub(crate) fn joints(
    view: &DynamicsView,
    q: &[f64],
) -> Result<(Vec<Pose<ThisLink, ParentLink>>, Vec<JointTwist>), StateError> {
    let bodies = view.bodies();
    check_state(view.dof(), &[q])?;
    let q = &view.coupling().positions(q);
    let mut x_cp = Vec::with_capacity(bodies.len());
    let mut s = Vec::with_capacity(bodies.len());
    x_cp.push(Pose::assume_from_raw(PoseCoords::identity()));
    s.push(MotionSubspace::assume_from_raw(MotionCoords::zero()));
    for (b, qk) in bodies.iter().skip(1).zip(q) {
        let zero: Pose<JointZero, ParentLink> = relabel_pose(&b.x_tree);
        x_cp.push(child_in_parent(&zero, b.kind, &b.axis, *qk));
        s.push(unit_joint_twist::<ParentLink, ThisLink>(b.kind, &b.axis));
    }
    Ok((x_cp, s))
}

/// A link at rest relative to the world and not accelerating: the fixed root with
/// gravity off, and every body outside the moving subtree of a mass-matrix column.
pub(crate) fn at_rest<L: LinkRole>() -> (LinkTwist<L>, LinkAcceleration<L>) {
    (
        Twist::assume_from_raw(MotionCoords::zero()),
        Acceleration::assume_from_raw(MotionCoords::zero()),
    )
}

/// The one relabel of the loops: a body's values, stored in one role while it was
/// computed, read in the other role by the body it is passed to.
pub(crate) fn relabel<T: Relabel>(x: &T) -> T::Relabelled {
    x.relabel()
}

/// A stored value that changes role between the two ends of a joint (see [`relabel`]).
pub(crate) trait Relabel {
    /// The same value in the other role.
    type Relabelled;
    /// The same coordinates, in the other role.
    fn relabel(&self) -> Self::Relabelled;
}

/// A link's twist, read by its children as their parent's.
impl Relabel for LinkTwist<ThisLink> {
    type Relabelled = LinkTwist<ParentLink>;
    fn relabel(&self) -> LinkTwist<ParentLink> {
        Twist::assume_from_raw(*self.as_coords())
    }
}

/// A link's acceleration, read by its children as their parent's.
impl Relabel for LinkAcceleration<ThisLink> {
    type Relabelled = LinkAcceleration<ParentLink>;
    fn relabel(&self) -> LinkAcceleration<ParentLink> {
        Acceleration::assume_from_raw(*self.as_coords())
    }
}

/// A link's acceleration at rest, read by its children as their parent's.
impl Relabel for AtRest<LinkAcceleration<ThisLink>> {
    type Relabelled = AtRest<LinkAcceleration<ParentLink>>;
    fn relabel(&self) -> AtRest<LinkAcceleration<ParentLink>> {
        AtRest::derived(Acceleration::assume_from_raw(*self.as_coords()))
    }
}

/// A child's reaction on its parent, read by the parent as coming from "a child".
impl Relabel for Wrench<ParentLink, ParentLink, ThisLink, ParentLink> {
    type Relabelled = Wrench<ThisLink, ThisLink, ChildLink, ThisLink>;
    fn relabel(&self) -> Wrench<ThisLink, ThisLink, ChildLink, ThisLink> {
        Wrench::assume_from_raw(*self.as_coords())
    }
}

/// A composite stored at a body, read as the parent's by the child lumped into it.
impl Relabel for Inertia<ThisLink, ThisLink, ThisLink> {
    type Relabelled = Inertia<ParentLink, ParentLink, ParentLink>;
    fn relabel(&self) -> Inertia<ParentLink, ParentLink, ParentLink> {
        Inertia::assume_from_raw(*self.as_coords())
    }
}

/// The grown composite of the parent, stored back at the parent body.
impl Relabel for Inertia<ParentLink, ParentLink, ParentLink> {
    type Relabelled = Inertia<ThisLink, ThisLink, ThisLink>;
    fn relabel(&self) -> Inertia<ThisLink, ThisLink, ThisLink> {
        Inertia::assume_from_raw(*self.as_coords())
    }
}

/// Whether a joint's motion subspace has no linear part (`S = (a, 0)`), the premise of
/// the revolute steps (`REVOLUTE` in the RNEA's `forward_step_of` and `backward_step_of`).
pub(crate) fn is_revolute<P: LinkRole, C: LinkRole>(
    s: &crate::semantics::MotionSubspace<C, C, P, C>,
) -> bool {
    s.as_coords().linear == nalgebra::Vector3::zeros()
}
