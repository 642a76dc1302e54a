//! Recursive Newton-Euler on the [`DynamicsView`], every line a semantic operation
//! (the engine that runs it on a loaded model is [`TypedEngine`](super::TypedEngine)).
//!
//! | line | typed operation | rules |
//! |---|---|---|
//! | `X_cp = Xtree · Xj(q)` | `Pose` compose | X2 |
//! | `v_c = X_cp⁻¹·v_p + S·q̇` | `Twist::transform_by_inverse`, then `compose` with the joint twist | T5, T2 |
//! | `a_c = X_cp⁻¹·a_p + S·q̈ + v × S·q̇` | `Acceleration::transform_by_inverse`, `compose_moving` | T5, A1 |
//! | `f_c = I·a + v ×* I·v` | `Inertia::newton_euler` relative to [`World`] | I1 |
//! | `f_joint = f_c − Σ children's reactions` | wrenches on one body superposed | F1 |
//! | `τ = Sᵀ·f_joint` | `Twist::dot` of the joint twist with the joint wrench | F4 |
//! | `f_p ← X_cp*·reaction(f_joint)` | `Wrench::reaction`, `transform_by` | F5, F3 |
//!
//! The per-joint steps ([`forward_step`], [`forward_step_at_rest`], [`backward_step`])
//! take their arguments as operands of the parent/child pair their pose names, each
//! tied to the pose by a rule witness, so a step handed another link's values, or the
//! resultant and the partial sum swapped, is refused by a rule; the loop over a tree
//! known only at runtime relabels a body's stored values from the child role to the
//! parent role at one place (`relabel`). Gravity enters through the one named
//! constructor [`gravity_as_base_acceleration`], which takes the proof that the base
//! is fixed to the world.

use nalgebra::Vector3;

use super::compiled::CompiledTree;
use super::joints::{
    JointTwist, LinkAcceleration, LinkTwist, at_rest, is_revolute, relabel, root_fixed,
    root_gravity,
};
use super::workspace::Workspace;
use crate::model::DynamicsView;
use crate::model::dynamics_view::LinkRole;
use crate::model::roles::{ParentLink, ThisLink};
use crate::semantics::coords::DENSE;
use crate::semantics::operand::{
    AccelerationOperand, AtRestOperand, MotionSubspaceOperand, PoseOperand, RigidOperand,
    TwistOperand, WrenchOperand,
};
use crate::semantics::rules::{
    A1Chain, A1MotionBody, A1MotionRefBody, A3Kind, F1Basis, F1Body, F1Point, F1Source, F4Basis,
    F4Body, F4Point, T2Basis, T2Chain, T2Point, T5Basis, T5Point, T6Of, T6Wrt,
};
use crate::semantics::{
    Acceleration, AtRest, Gravity, MotionCoords, MotionSubspace, Net, NetWrench, Partial,
    PartialWrench, Pose, Spatial, Twist, World, Wrench,
};

mod markers {
    #![allow(unsafe_code)]
    crate::tags! {
        /// Whatever outside the model pushes on a link: the source of an
        /// [`ExternalWrench`](crate::dynamics::ExternalWrench).
        pub(crate) body Environment = "environment";
    }
}
pub(crate) use markers::Environment;

/// An external wrench moved to the body its link was merged into: on the body, at
/// the body origin, in the body axes.
pub(crate) type ExternalOnBody = Wrench<ThisLink, ThisLink, Environment, ThisLink>;

/// The base acceleration that puts gravity into the recursion: the fixed base
/// accelerates at `−g` relative to a frame falling freely with gravity, so every
/// body's inertial force then includes its weight (Featherstone's `a₀ = −a_g`, KDL's
/// `ag = −Twist(grav, 0)`). This is the only place the trick is made; it needs gravity
/// in the base's own axes and the proof that the base is fixed to the world.
///
/// ```
/// use semdyn::dynamics::gravity_as_base_acceleration;
/// use semdyn::semantics::{Gravity, Rigid, World};
/// use nalgebra::Vector3;
/// semdyn::tags! { link Base; }
/// // SAFETY: the base is bolted to the floor.
/// let fixed: Rigid<Base, World> = unsafe { Rigid::assume() };
/// let g = Gravity::<Base>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
/// let a0 = gravity_as_base_acceleration(&g, &fixed);
/// assert_eq!(a0.as_coords().linear, Vector3::new(0.0, 0.0, 9.81));
/// ```
pub fn gravity_as_base_acceleration<L: LinkRole, P>(
    g: &Gravity<L>,
    _fixed: &P,
) -> LinkAcceleration<L>
where
    P: RigidOperand,
    P::A: T6Of<L>,
    P::B: T6Wrt<World>,
{
    Acceleration::assume_from_raw(MotionCoords {
        angular: Vector3::zeros(),
        linear: -g.as_coords(),
    })
}

/// [`gravity_as_base_acceleration`] at rest: the fixed base has no twist, so its
/// acceleration starts the at-rest recursion ([`forward_step_at_rest`]) of `g(q)`.
pub fn gravity_as_base_acceleration_at_rest<L: LinkRole, P>(
    g: &Gravity<L>,
    fixed: &P,
) -> AtRest<LinkAcceleration<L>>
where
    P: RigidOperand,
    P::A: T6Of<L>,
    P::B: T6Wrt<World>,
{
    // A body rigidly attached to the world has no twist relative to it.
    AtRest::derived(gravity_as_base_acceleration(g, fixed))
}

/// One forward step: the child's twist and acceleration from its parent's, through
/// the joint. The pose `child_in_parent` names the pair `(P, C)`; the parent's twist
/// and acceleration are `P`'s relative to the world at `P`'s origin in its axes (T5,
/// T2, A1), and `s` is the joint's subspace, `C` relative to `P` at `C`'s origin in
/// its axes.
#[inline(always)]
pub fn forward_step<X, V, A, S>(
    child_in_parent: &X,
    v_p: &V,
    a_p: &A,
    s: &S,
    qd: f64,
    qdd: f64,
) -> (LinkTwist<X::Of>, LinkAcceleration<X::Of>)
where
    X: PoseOperand<Scalar = f64>,
    X::Of: LinkRole,
    X::Wrt: LinkRole,
    // The parent's twist and acceleration, carried across the joint by X⁻¹ (T5) ...
    V: TwistOperand<Scalar = f64>,
    X::Wrt: T5Point<V::At> + T5Basis<V::In> + T5Point<A::At> + T5Basis<A::In>,
    V::Wrt: A1MotionRefBody<World>,
    A: AccelerationOperand<Scalar = f64>,
    A::Of: A1MotionBody<V::Of>,
    A::Wrt: A1MotionRefBody<World>,
    A::K: A3Kind<Spatial>,
    // ... then composed with the joint's motion (T2, A1): S is C's relative to P.
    S: MotionSubspaceOperand<Scalar = f64>,
    S::Wrt: T2Chain<V::Of> + T2Chain<X::Wrt> + A1Chain<A::Of>,
    S::At: T2Point<X::Of>,
    S::In: T2Basis<X::Of>,
    S::Of: A1MotionBody<X::Of>,
{
    // The witnesses above state that the operands are these relations.
    let (x, v_p, a_p, s) = step_operands::<X::Wrt, X::Of>(
        child_in_parent.operand_coords(),
        v_p.operand_coords(),
        a_p.operand_coords(),
        s.operand_coords(),
    );
    forward_step_of::<false, X::Wrt, X::Of>(&x, &v_p, &a_p, &s, qd, qdd)
}

/// The operands of a step, read as the relations their witnesses proved them to be.
#[inline(always)]
fn step_operands<P: LinkRole, C: LinkRole>(
    x: &crate::semantics::PoseCoords,
    v: &MotionCoords,
    a: &MotionCoords,
    s: &MotionCoords,
) -> (
    Pose<C, P>,
    LinkTwist<P>,
    LinkAcceleration<P>,
    MotionSubspace<C, C, P, C>,
) {
    (
        Pose::assume_from_raw(*x),
        Twist::assume_from_raw(*v),
        Acceleration::assume_from_raw(*a),
        MotionSubspace::assume_from_raw(*s),
    )
}

/// [`forward_step`], its arithmetic chosen at compile time. `REVOLUTE` is for a joint
/// whose motion subspace has no linear part, `S = (a, 0)`: a revolute joint about an
/// axis through the child's origin (every joint of the shipped arms). The same
/// relations (T5, T2, A1) and the same sums in the same order, without the products
/// and sums of the zero half: `v_c = (ω_pc + a·q̇, v_pc)`,
/// `a_c = (α_pc + a·q̈ + ω_pc × a·q̇, a_pc + v_pc × a·q̇)`. Its results are the general
/// arithmetic's (they can differ only in the sign of a zero, which compares equal);
/// the caller checks the premise once, when the chain is built ([`is_revolute`]).
#[inline(always)]
pub(crate) fn forward_step_of<const REVOLUTE: bool, P: LinkRole, C: LinkRole>(
    child_in_parent: &Pose<C, P>,
    v_p: &LinkTwist<P>,
    a_p: &LinkAcceleration<P>,
    s: &MotionSubspace<C, C, P, C>,
    qd: f64,
    qdd: f64,
) -> (LinkTwist<C>, LinkAcceleration<C>) {
    let v_pc: Twist<C, P, World, C> = v_p.transform_by_inverse(child_in_parent);
    let a_pc: Acceleration<C, P, World, C> = a_p.transform_by_inverse(child_in_parent);
    if !REVOLUTE {
        let v_joint: Twist<C, C, P, C> = *s * qd;
        let a_joint = s.acceleration(qdd);
        let v_c = v_pc.compose(&v_joint);
        let a_c = a_pc.compose_moving(&v_pc, &a_joint, &v_joint);
        return (v_c, a_c);
    }
    debug_assert!(is_revolute(s));
    // v_pc.compose(S·q̇) and a_pc.compose_moving(v_pc, S·q̈, S·q̇) with S's linear part
    // zero: the same frames, points and bodies as the general arithmetic's results.
    let (v_c, a_c) =
        v_pc.as_coords()
            .across_revolute(a_pc.as_coords(), &s.as_coords().angular, qd, qdd);
    (
        Twist::assume_from_raw(v_c),
        Acceleration::assume_from_raw(a_c),
    )
}

/// One forward step at rest: the child's acceleration from its parent's, the parent at
/// rest ([`AtRest`]) and the joint `s` too (`q̇ = q̈ = 0`, else `None`): the child moves
/// with its parent at this instant, so its acceleration is its parent's carried across
/// the joint, and it is at rest as well. What [`forward_step`] computes with zero
/// rates, without its products of zeros; the result is an acceleration *of that
/// state*, which only the at-rest operations take (`g(q)`:
/// [`Inertia::newton_euler_at_rest`]). `s` names the joint whose rates are zero: the
/// child's motion relative to the parent, at the child's origin in its axes.
///
/// [`Inertia::newton_euler_at_rest`]: crate::semantics::Inertia::newton_euler_at_rest
#[inline(always)]
pub fn forward_step_at_rest<X, A, S>(
    child_in_parent: &X,
    a_p: &A,
    s: &S,
    qd: f64,
    qdd: f64,
) -> Option<AtRest<LinkAcceleration<X::Of>>>
where
    X: PoseOperand<Scalar = f64>,
    X::Of: LinkRole,
    X::Wrt: LinkRole,
    A: AtRestOperand<Scalar = f64>,
    X::Wrt: T5Point<A::At> + T5Basis<A::In> + A1Chain<A::Of>,
    A::Wrt: A1MotionRefBody<World>,
    A::K: A3Kind<Spatial>,
    S: MotionSubspaceOperand<Scalar = f64>,
    S::Wrt: T2Chain<X::Wrt>,
    S::At: T2Point<X::Of>,
    S::In: T2Basis<X::Of>,
    S::Of: A1MotionBody<X::Of>,
{
    // Only the subspace's tags matter here: they name the joint whose rates are zero.
    let _joint = s;
    if qd != 0.0 || qdd != 0.0 {
        return None;
    }
    let x: Pose<X::Of, X::Wrt> = Pose::assume_from_raw(*child_in_parent.operand_coords());
    let a_p: AtRest<LinkAcceleration<X::Wrt>> =
        AtRest::derived(Acceleration::assume_from_raw(*a_p.operand_coords()));
    Some(forward_step_at_rest_of(&x, &a_p))
}

/// [`forward_step_at_rest`] for a caller whose joint rates are zero by construction
/// (`g(q)`, a mass-matrix column): no rates to check.
#[inline(always)]
pub(crate) fn forward_step_at_rest_of<P: LinkRole, C: LinkRole>(
    child_in_parent: &Pose<C, P>,
    a_p: &AtRest<LinkAcceleration<P>>,
) -> AtRest<LinkAcceleration<C>> {
    let a_pc: Acceleration<C, P, World, C> =
        a_p.as_relation().transform_by_inverse(child_in_parent);
    // The joint at rest: the child has its parent's acceleration, and no twist.
    AtRest::derived(Acceleration::assume_from_raw(*a_pc.as_coords()))
}

/// One backward step at the child: its joint wrench (exerted by the parent through
/// the joint) from its Newton-Euler resultant `net` and the partial sum of every other
/// wrench on it (its children's reactions and the environment's pushes, `others`),
/// the joint torque, and the reaction it passes to its parent about the parent's
/// origin. The resultant and the partial sum are different types (F1): swapping them
/// is refused.
#[inline(always)]
pub fn backward_step<N, O, S, X>(
    net: &N,
    others: &O,
    s: &S,
    child_in_parent: &X,
) -> (f64, Wrench<X::Wrt, X::Wrt, X::Of, X::Wrt>)
where
    X: PoseOperand<Scalar = f64>,
    X::Of: LinkRole,
    X::Wrt: LinkRole,
    N: WrenchOperand<Scalar = f64>,
    N::At: F1Point<X::Of>,
    N::On: F1Body<X::Of>,
    N::By: F1Source<Net>,
    N::In: F1Basis<X::Of>,
    O: WrenchOperand<Scalar = f64>,
    O::At: F1Point<X::Of>,
    O::On: F1Body<X::Of>,
    O::By: F1Source<Partial>,
    O::In: F1Basis<X::Of>,
    S: MotionSubspaceOperand<Scalar = f64>,
    X::Of: F4Point<S::At> + F4Basis<S::In> + F4Body<S::Of>,
    S::Wrt: T2Chain<X::Wrt>,
{
    let net: NetWrench<X::Of, X::Of, X::Of> = Wrench::assume_from_raw(*net.operand_coords());
    let others: PartialWrench<X::Of, X::Of, X::Of> =
        Wrench::assume_from_raw(*others.operand_coords());
    let s: MotionSubspace<X::Of, X::Of, X::Wrt, X::Of> =
        MotionSubspace::assume_from_raw(*s.operand_coords());
    let x: Pose<X::Of, X::Wrt> = Pose::assume_from_raw(*child_in_parent.operand_coords());
    backward_step_of::<false, DENSE, DENSE, X::Wrt, X::Of>(&net, &others, &s, &x)
}

/// [`backward_step`], its pairing chosen at compile time: `REVOLUTE`
/// (`S = (a, 0)`, as in [`forward_step_of`]) takes the torque as `a·n`, without the
/// product of the zero half with the force ([`joint_torque`]). `(RA, A)` are the
/// known zeros of the pose's rotation ([`Wrench::transform_by_sparse`]; [`DENSE`]:
/// none).
#[inline(always)]
pub(crate) fn backward_step_of<
    const REVOLUTE: bool,
    const RA: usize,
    const A: usize,
    P: LinkRole,
    C: LinkRole,
>(
    net: &NetWrench<C, C, C>,
    others: &PartialWrench<C, C, C>,
    s: &MotionSubspace<C, C, P, C>,
    child_in_parent: &Pose<C, P>,
) -> (f64, Wrench<P, P, C, P>) {
    let joint = joint_wrench::<P, C>(net, others);
    let tau = joint_torque::<REVOLUTE, RA, A, P, C>(s, &joint);
    let on_parent: Wrench<P, P, C, P> = joint
        .reaction()
        .transform_by_sparse::<RA, A, _>(child_in_parent);
    (tau, on_parent)
}

/// F4, the joint torque `Sᵀ·f` of the joint wrench: `Twist::dot`, or `a·n` when
/// `REVOLUTE` (`S = (a, 0)`, the pairing without the zero half's term).
#[inline(always)]
fn joint_torque<const REVOLUTE: bool, const RA: usize, const A: usize, P: LinkRole, C: LinkRole>(
    s: &MotionSubspace<C, C, P, C>,
    joint: &Wrench<C, C, P, C>,
) -> f64 {
    if REVOLUTE {
        debug_assert!(is_revolute(s));
        axis_dot::<RA, A>(&s.as_coords().angular, &joint.as_coords().moment)
    } else {
        s.dot(joint)
    }
}

/// `a·n`, a revolute joint's pairing of its axis with a moment. A revolute joint whose
/// rotation has the known zeros `(RA, A)` turns about `±e_A`
/// ([`TypedJoint::rotation_zeros`](super::joints::TypedJoint::rotation_zeros) takes
/// `A` from the axis), so the pairing is `a_A·n_A`: the full dot product's value (its
/// other terms are exact zeros) up to the sign of a zero.
#[inline(always)]
pub(crate) fn axis_dot<const RA: usize, const A: usize>(a: &Vector3<f64>, n: &Vector3<f64>) -> f64 {
    if RA == DENSE {
        a.dot(n)
    } else {
        debug_assert!((0..3).all(|k| k == A || a[k] == 0.0));
        a[A] * n[A]
    }
}

/// [`backward_step_of`]'s torque alone: what the joint at the root (whose reaction on
/// the fixed base nothing reads) needs.
#[inline(always)]
pub(crate) fn root_joint_torque<const REVOLUTE: bool, P: LinkRole, C: LinkRole>(
    net: &NetWrench<C, C, C>,
    others: &PartialWrench<C, C, C>,
    s: &MotionSubspace<C, C, P, C>,
) -> f64 {
    joint_torque::<REVOLUTE, DENSE, DENSE, P, C>(s, &joint_wrench::<P, C>(net, others))
}

/// Newton-Euler of the child: joint wrench + Σ every other wrench on it = net, so the
/// joint wrench is the rest, `net − others`; it is the one wrench the parent exerts on
/// C (the one source `others` does not count): the only place the remainder of a
/// resultant is named.
#[inline(always)]
fn joint_wrench<P: LinkRole, C: LinkRole>(
    net: &NetWrench<C, C, C>,
    others: &PartialWrench<C, C, C>,
) -> Wrench<C, C, P, C> {
    Wrench::assume_from_raw(net.as_coords().sub(others.as_coords()))
}

/// The forward recursion's results, per body (index = body, the fixed root first):
/// twist and spatial acceleration relative to the world, the body's pose in its
/// parent, and its joint's motion subspace (the root's zero).
pub(crate) struct ForwardPass {
    pub(crate) v: Vec<LinkTwist<ThisLink>>,
    pub(crate) a: Vec<LinkAcceleration<ThisLink>>,
    pub(crate) x_cp: Vec<Pose<ThisLink, ParentLink>>,
    pub(crate) s: Vec<JointTwist>,
}

/// The forward recursion of [`forward_tree`] on `view`, its results kept
/// (allocating): what the regressor reads.
pub(crate) fn forward_pass(
    view: &DynamicsView,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    g: &Vector3<f64>,
) -> ForwardPass {
    // Its callers check the state first.
    debug_assert!([q, qd, qdd].iter().all(|v| v.len() == view.joint_count()));
    let tree = CompiledTree::new(view);
    let mut ws = Workspace::new(0, &tree);
    tree.poses(&mut ws.x_cp, q);
    let qdd_of = |k: usize| qdd[k];
    if tree.revolute {
        forward_tree::<true>(&tree, &ws.x_cp, &mut ws.v, &mut ws.a, qd, qdd_of, g);
    } else {
        forward_tree::<false>(&tree, &ws.x_cp, &mut ws.v, &mut ws.a, qd, qdd_of, g);
    }
    let mut s: Vec<JointTwist> = vec![MotionSubspace::assume_from_raw(MotionCoords::zero())];
    s.extend(tree.joints.iter().map(|j| j.s));
    ForwardPass {
        v: ws.v,
        a: ws.a,
        x_cp: ws.x_cp,
        s,
    }
}

/// The forward recursion on a compiled tree: from the fixed root (at rest,
/// accelerating at `−g`) out to every body, one [`forward_step`] per joint, the
/// parent's values read in the [`ParentLink`] role (`relabel`). `x_cp` holds the
/// joint poses; `qdd(k)` is joint `k`'s `q̈`.
#[inline(always)]
pub(crate) fn forward_tree<const REVOLUTE: bool>(
    tree: &CompiledTree,
    x_cp: &[Pose<ThisLink, ParentLink>],
    v: &mut [LinkTwist<ThisLink>],
    a: &mut [LinkAcceleration<ThisLink>],
    qd: &[f64],
    qdd: impl Fn(usize) -> f64,
    g: &Vector3<f64>,
) {
    let (v0, _) = at_rest::<ThisLink>();
    v[0] = v0;
    a[0] = gravity_as_base_acceleration(&root_gravity(g), &root_fixed());
    for i in 1..tree.bodies() {
        let p = tree.parent[i];
        let (x, v_p, a_p, s) = (
            &x_cp[i],
            &relabel(&v[p]),
            &relabel(&a[p]),
            &tree.joints[i - 1].s,
        );
        let (qd, qdd) = (qd[i - 1], qdd(i - 1));
        let (vi, ai) = if tree.revolute_at::<REVOLUTE>(i - 1) {
            forward_step_of::<true, _, _>(x, v_p, a_p, s, qd, qdd)
        } else {
            forward_step_of::<false, _, _>(x, v_p, a_p, s, qd, qdd)
        };
        v[i] = vi;
        a[i] = ai;
    }
}

/// The forward recursion at rest on a compiled tree (`g(q)`): the root's `−g` carried
/// out to every body, one [`forward_step_at_rest`] per joint.
#[inline]
pub(crate) fn forward_tree_at_rest(
    tree: &CompiledTree,
    x_cp: &[Pose<ThisLink, ParentLink>],
    rest: &mut [AtRest<LinkAcceleration<ThisLink>>],
) {
    rest[0] = gravity_as_base_acceleration_at_rest(&root_gravity(&tree.gravity), &root_fixed());
    for i in 1..tree.bodies() {
        rest[i] = forward_step_at_rest_of(&x_cp[i], &relabel(&rest[tree.parent[i]]));
    }
}

/// The backward recursion on a compiled tree, from the last body in: `net(i)` is body
/// `i`'s Newton-Euler resultant, `others[i]` starts as every other wrench on it but
/// its children's (the environment's, or zero) and gathers the children's reactions
/// as they come (F1). Each joint's torque goes to `tau`, one [`backward_step`] per
/// joint; a joint at the root passes no reaction (the fixed base reads none).
#[inline(always)]
pub(crate) fn backward_tree<const REVOLUTE: bool>(
    tree: &CompiledTree,
    x_cp: &[Pose<ThisLink, ParentLink>],
    others: &mut [PartialWrench<ThisLink, ThisLink, ThisLink>],
    tau: &mut [f64],
    net: impl Fn(usize) -> NetWrench<ThisLink, ThisLink, ThisLink>,
) {
    for i in (1..tree.bodies()).rev() {
        let p = tree.parent[i];
        let s = &tree.joints[i - 1].s;
        let net = net(i);
        let revolute = tree.revolute_at::<REVOLUTE>(i - 1);
        if p == 0 {
            tau[i - 1] = if revolute {
                root_joint_torque::<true, _, _>(&net, &others[i], s)
            } else {
                root_joint_torque::<false, _, _>(&net, &others[i], s)
            };
            continue;
        }
        let (t, on_parent) = if revolute {
            backward_step_of::<true, DENSE, DENSE, _, _>(&net, &others[i], s, &x_cp[i])
        } else {
            backward_step_of::<false, DENSE, DENSE, _, _>(&net, &others[i], s, &x_cp[i])
        };
        tau[i - 1] = t;
        // The parent sums its children's reactions as contributions (F1).
        others[p] += relabel(&on_parent).into_partial();
    }
}

/// The RNEA on a compiled tree into the workspace (`ws.out`), the joint poses at `q`
/// computed here: gravity `g` (zero for the velocity-product terms), `qdd(k)` joint
/// `k`'s `q̈`, and `external` adding the environment's wrenches to `ws.others` (each
/// on its body, at the body origin, in its axes) before the backward pass.
#[inline]
pub(crate) fn inverse_dynamics(
    tree: &CompiledTree,
    ws: &mut Workspace,
    q: &[f64],
    qd: &[f64],
    qdd: impl Fn(usize) -> f64 + Copy,
    g: &Vector3<f64>,
    external: impl FnOnce(&mut [PartialWrench<ThisLink, ThisLink, ThisLink>]),
) {
    tree.poses(&mut ws.x_cp, q);
    // One branch per call, on a flag fixed when the engine was built: each arm is the
    // whole recursion, compiled with its joint steps.
    if tree.revolute {
        bias::<true>(tree, ws, qd, qdd, g, external);
    } else {
        bias::<false>(tree, ws, qd, qdd, g, external);
    }
}

/// [`inverse_dynamics`] with the joint poses in `ws.x_cp` already.
#[inline(always)]
pub(crate) fn bias<const REVOLUTE: bool>(
    tree: &CompiledTree,
    ws: &mut Workspace,
    qd: &[f64],
    qdd: impl Fn(usize) -> f64,
    g: &Vector3<f64>,
    external: impl FnOnce(&mut [PartialWrench<ThisLink, ThisLink, ThisLink>]),
) {
    let Workspace {
        x_cp,
        v,
        a,
        others,
        out,
        ..
    } = ws;
    forward_tree::<REVOLUTE>(tree, x_cp, v, a, qd, qdd, g);
    others.fill(Wrench::zero());
    external(others);
    let (v, a) = (&*v, &*a);
    backward_tree::<REVOLUTE>(tree, x_cp, others, out, |i| {
        tree.inertia[i].newton_euler(&v[i], &a[i])
    });
}

/// `g(q)` on a compiled tree into `ws.out`: the RNEA at rest
/// ([`forward_tree_at_rest`], then each body's resultant `I·a`).
#[inline]
pub(crate) fn gravity(tree: &CompiledTree, ws: &mut Workspace, q: &[f64]) {
    tree.poses(&mut ws.x_cp, q);
    let Workspace {
        x_cp,
        rest,
        others,
        out,
        ..
    } = ws;
    forward_tree_at_rest(tree, x_cp, rest);
    others.fill(Wrench::zero());
    let rest = &*rest;
    let net = |i: usize| tree.inertia[i].newton_euler_at_rest(&rest[i]);
    if tree.revolute {
        backward_tree::<true>(tree, x_cp, others, out, net);
    } else {
        backward_tree::<false>(tree, x_cp, others, out, net);
    }
}

#[cfg(test)]
mod tests {
    use nalgebra::{Rotation3, Unit};

    use super::*;
    use crate::dynamics::check::Sampler;
    use crate::semantics::{ForceCoords, PoseCoords};

    fn vector(rng: &mut Sampler, scale: f64) -> Vector3<f64> {
        Vector3::new(
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
        )
    }

    fn motion(rng: &mut Sampler) -> MotionCoords {
        MotionCoords {
            angular: vector(rng, 3.0),
            linear: vector(rng, 3.0),
        }
    }

    #[test]
    fn the_revolute_steps_give_the_general_steps_results() {
        let mut rng = Sampler::new(11);
        for _ in 0..1000 {
            let axis = Unit::new_normalize(vector(&mut rng, 1.0));
            let s: JointTwist = MotionSubspace::assume_from_raw(MotionCoords {
                angular: axis.into_inner(),
                linear: Vector3::zeros(),
            });
            assert!(is_revolute(&s));
            let x: Pose<ThisLink, ParentLink> = Pose::assume_from_raw(PoseCoords {
                rotation: Rotation3::from_scaled_axis(vector(&mut rng, 3.0)),
                translation: vector(&mut rng, 0.5),
            });
            let v_p: LinkTwist<ParentLink> = Twist::assume_from_raw(motion(&mut rng));
            let a_p: LinkAcceleration<ParentLink> = Acceleration::assume_from_raw(motion(&mut rng));
            let (qd, qdd) = (rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
            let (v, a) = forward_step(&x, &v_p, &a_p, &s, qd, qdd);
            let (v_r, a_r) = forward_step_of::<true, _, _>(&x, &v_p, &a_p, &s, qd, qdd);
            // `==` on the coordinates: equal to the bit, up to the sign of a zero.
            assert_eq!(v.as_coords(), v_r.as_coords());
            assert_eq!(a.as_coords(), a_r.as_coords());

            let wrench = |rng: &mut Sampler| ForceCoords {
                moment: vector(rng, 5.0),
                force: vector(rng, 5.0),
            };
            let net: NetWrench<ThisLink, ThisLink, ThisLink> =
                Wrench::assume_from_raw(wrench(&mut rng));
            let children: PartialWrench<ThisLink, ThisLink, ThisLink> =
                Wrench::assume_from_raw(wrench(&mut rng));
            let (tau, up) = backward_step(&net, &children, &s, &x);
            let (tau_r, up_r) =
                backward_step_of::<true, DENSE, DENSE, _, _>(&net, &children, &s, &x);
            assert_eq!(tau, tau_r);
            assert_eq!(up.as_coords(), up_r.as_coords());
            assert_eq!(
                root_joint_torque::<false, _, _>(&net, &children, &s),
                root_joint_torque::<true, _, _>(&net, &children, &s)
            );
        }
    }

    #[test]
    fn a_prismatic_subspace_is_not_revolute() {
        let s: JointTwist = MotionSubspace::assume_from_raw(MotionCoords {
            angular: Vector3::zeros(),
            linear: Vector3::z(),
        });
        assert!(!is_revolute(&s));
    }
}
