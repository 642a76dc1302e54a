//! Typed forward kinematics and geometric Jacobians on the [`DynamicsView`].
//!
//! # Frames
//!
//! - The root body is fixed, and its frame is taken as [`World`]: every pose here is
//!   relative to the root frame, every "world" axis is a root-frame axis. Gravity
//!   ([`DynamicsView::gravity`]) is given in the same axes.
//! - Every pose is given as a checked pose ([`DynPose`]) tagged with the frame it is
//!   the pose of, relative to the world frame: body `i` (index into
//!   [`DynamicsView::bodies`], `0` the root) and every link carry their link's frame,
//!   a named frame its own ([`body_poses`], [`link_pose`], [`frame_pose`]); a link
//!   merged by a fixed joint is placed in its body ([`DynamicsView::placement`]), a
//!   named frame likewise ([`DynamicsView::frame_placement`]). Two links' poses are two
//!   relations, and type only as theirs (`try_typed::<Hand, World>()`, G3). The runtime
//!   loops carry the same poses in the [`ThisLink`] role.
//!
//! # Jacobians
//!
//! Both Jacobians are `6 × dof` matrices, column `j` for `q[j]` (body `j + 1`),
//! **angular rows first** (rows 0–2: ω, rows 3–5: the velocity of the body point at
//! the body origin), the Featherstone / [`MotionCoords`] layout. Pinocchio and KDL
//! put the linear part first: swap the two row blocks to compare. Columns of joints
//! not on the path from the root to the body are zero.
//!
//! | here | twist | Pinocchio | KDL |
//! |---|---|---|---|
//! | [`body_jacobian`] | `Twist(body origin \| body, World, [body])` | `LOCAL` | `ChainJntToJacSolver` followed by `changeBase(R_tipᵀ)` |
//! | [`world_jacobian`] | `Twist(body origin \| body, World, [World])` | `LOCAL_WORLD_ALIGNED` | `ChainJntToJacSolver` (reference point at the tip, base axes) |
//!
//! [`frame_jacobian`] gives the same two for any link (merged ones included) or named
//! frame, at its origin. Pinocchio's `WORLD` (reference point at the world origin) is
//! not provided.
//!
//! Each column is typed: the joint's motion subspace `S_k`, the twist of body `k`
//! relative to its parent per unit rate at body `k`'s origin in its axes
//! (`MotionSubspace<ThisLink, ThisLink, ParentLink, ThisLink>`), moved to the target body's
//! origin and axes by the pose of body `k` in the target ([`MotionSubspace::transform_by`](crate::semantics::MotionSubspace::transform_by),
//! rule T5, giving a [`BodyColumn`]); the world Jacobian then re-expresses it in the
//! world axes ([`MotionSubspace::express_in`](crate::semantics::MotionSubspace::express_in), T5, giving a [`WorldColumn`]). `J·q̇` is the sum of the joint twists along
//! the chain (T2), the twist of the target body relative to the world.

use nalgebra::DMatrix;

use super::compiled::CompiledTree;
use super::engine::check_state;
use super::error::{KinematicsError, StateError};
use super::joints::{Relabel, joints, relabel};
use super::workspace::Workspace;
use crate::checked::DynPose;
use crate::model::roles::{AttachedFrame, ParentLink, ThisLink};
use crate::model::{BodyIndex, DynamicsView, Model, NamedFrame};
use crate::semantics::{
    Frame, FrameId, MotionCoords, MotionSubspace, Pose, PoseCoords, PoseTags, World,
};

mod markers {
    #![allow(unsafe_code)]
    crate::tags! {
        /// The body a Jacobian is taken for: its origin is the reference point, its axes
        /// the basis of [`body_jacobian`](super::body_jacobian).
        pub link Target = "Jacobian target body";
    }
}
pub use markers::Target;

/// The pose of link `L` relative to the world (the fixed root frame).
pub type WorldPose<L> = Pose<L, World>;

/// One typed Jacobian column in the target body's axes: the motion subspace of a body
/// on the path relative to its parent (its twist per unit rate of its joint), at the
/// target origin.
pub type BodyColumn = MotionSubspace<Target, ThisLink, ParentLink, Target>;

/// One typed Jacobian column in the world axes, at the target origin.
pub type WorldColumn = MotionSubspace<Target, ThisLink, ParentLink, World>;

/// A checked pose of `of` relative to the world frame, with coordinates `x`.
fn world_pose(of: FrameId, x: &PoseCoords) -> DynPose {
    DynPose::assume_from_raw(
        PoseTags {
            of,
            wrt: <World as Frame>::TAG,
        },
        *x,
    )
}

/// A body's world pose, read by its children as their parent's.
impl Relabel for WorldPose<ThisLink> {
    type Relabelled = WorldPose<ParentLink>;
    fn relabel(&self) -> WorldPose<ParentLink> {
        Pose::assume_from_raw(*self.as_coords())
    }
}

/// A frame fixed to a body (a merged link, a named frame) as the Jacobian's
/// [`Target`]: its pose in the body.
fn as_target<F: crate::semantics::Frame>(x: &Pose<F, ThisLink>) -> Pose<Target, ThisLink> {
    Pose::assume_from_raw(*x.as_coords())
}

/// In which axes a frame Jacobian gives the twist (the reference point is the
/// frame's origin either way).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum JacobianAxes {
    /// The frame's own axes (Pinocchio `LOCAL`).
    Local,
    /// The world axes (Pinocchio `LOCAL_WORLD_ALIGNED`; KDL's `ChainJntToJacSolver`
    /// for a chain whose tip is the frame).
    WorldAligned,
}

/// The pose of every body frame relative to the world at `q` (index = body, the root
/// first, its pose the identity since its frame is taken as [`World`]): each body's
/// pose is its parent's composed with the joint's, `X_W,i = X_W,p · X_p,i(q)` (X2, matrix
/// order). Each is a checked pose of the body's frame relative to the world frame.
///
/// ```
/// use semdyn::dynamics::kinematics::body_poses;
/// use semdyn::model::DynamicsView;
/// use semdyn::semantics::{Pose, World};
/// semdyn::tags! { link Arm = "arm"; }
/// let model = semdyn::formats::urdf::read(r#"<robot name="p">
///   <link name="base"/><link name="arm"/>
///   <joint name="j" type="prismatic"><parent link="base"/><child link="arm"/>
///     <origin xyz="0 0 1"/><axis xyz="1 0 0"/></joint></robot>"#)?;
/// let view = DynamicsView::new(&model);
/// let poses = body_poses(&view, &[0.25])?;
/// let arm: Pose<Arm, World> = poses[1].try_typed()?;
/// assert_eq!(arm.as_coords().translation, nalgebra::Vector3::new(0.25, 0.0, 1.0));
/// // The base's pose is another relation.
/// assert!(poses[0].try_typed::<Arm, World>().is_err());
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn body_poses(view: &DynamicsView, q: &[f64]) -> Result<Vec<DynPose>, StateError> {
    Ok(body_poses_role(view, q)?
        .iter()
        .zip(view.bodies())
        .map(|(x, b)| world_pose(b.tags.frame, x.as_coords()))
        .collect())
}

/// [`body_poses`] in the role the runtime loops use.
pub(crate) fn body_poses_role(
    view: &DynamicsView,
    q: &[f64],
) -> Result<Vec<WorldPose<ThisLink>>, StateError> {
    let (x_pc, _) = joints(view, q)?;
    let mut poses: Vec<WorldPose<ThisLink>> = Vec::with_capacity(x_pc.len());
    // The root frame is the world frame.
    poses.push(Pose::assume_from_raw(PoseCoords::identity()));
    for (i, b) in view.bodies().iter().enumerate().skip(1) {
        let parent: WorldPose<ParentLink> = relabel(&poses[b.parent.unwrap_or(0)]);
        poses.push(parent.compose(&x_pc[i]));
    }
    Ok(poses)
}

/// The pose of the source link named `link` relative to the world at `q`: its body's
/// world pose composed with its placement in the body (a link merged by a fixed
/// joint sits at a fixed pose in its body), as a checked pose of the link's frame.
pub fn link_pose(
    model: &Model,
    view: &DynamicsView,
    q: &[f64],
    link: &str,
) -> Result<DynPose, KinematicsError> {
    let id = model
        .link_id(link)
        .ok_or_else(|| KinematicsError::UnknownLink(link.to_owned()))?;
    if !view.is_view_of(model) {
        return Err(KinematicsError::NotTheModelsView(model.name.clone()));
    }
    let poses = body_poses_role(view, q)?;
    let placement = view.placement(id);
    let x = poses[placement.body].compose(&placement.pose);
    Ok(world_pose(model.link(id).tags.frame, x.as_coords()))
}

/// The pose of the named frame `frame` (a tool point, a sensor, a KDL tip) relative
/// to the world at `q`, as a checked pose of that frame.
pub fn frame_pose(
    model: &Model,
    view: &DynamicsView,
    q: &[f64],
    frame: &str,
) -> Result<DynPose, KinematicsError> {
    let named = model
        .frames()
        .iter()
        .find(|f| f.name == frame)
        .ok_or_else(|| KinematicsError::UnknownFrame(frame.to_owned()))?;
    if !view.is_view_of(model) {
        return Err(KinematicsError::NotTheModelsView(model.name.clone()));
    }
    let poses = body_poses_role(view, q)?;
    let (body, in_body): (_, Pose<AttachedFrame, ThisLink>) = view.frame_placement_role(named);
    Ok(world_pose(
        named.tag(),
        poses[body].compose(&in_body).as_coords(),
    ))
}

fn write_column(jac: &mut DMatrix<f64>, j: usize, c: &MotionCoords<f64>) {
    for r in 0..3 {
        jac[(r, j)] = c.angular[r];
        jac[(r + 3, j)] = c.linear[r];
    }
}

/// The Jacobian of a target frame fixed to `body`, in its own or the world axes
/// ([`jacobian_in`] on a workspace made for the call).
fn target_jacobian(
    view: &DynamicsView,
    q: &[f64],
    body: BodyIndex,
    target_in_body: &Pose<Target, ThisLink>,
    axes: JacobianAxes,
) -> Result<DMatrix<f64>, KinematicsError> {
    let bodies = view.bodies().len();
    if body >= bodies {
        return Err(KinematicsError::UnknownBody { body, bodies });
    }
    check_state(view.dof(), &[q])?;
    let tree = CompiledTree::new(view);
    let mut ws = Workspace::new(0, &tree);
    let coupling = view.coupling();
    jacobian_in(
        &tree,
        &mut ws,
        &coupling.positions(q),
        body,
        target_in_body,
        axes,
    );
    // A mimic joint's column goes to its leader's coordinate: J·G.
    Ok(match &tree.coupling {
        None => ws.jacobian,
        Some(c) => c.reduce_columns(&ws.jacobian),
    })
}

/// The identity placement: the target is the body frame itself.
fn body_itself() -> Pose<Target, ThisLink> {
    Pose::assume_from_raw(PoseCoords::identity())
}

/// The body Jacobian of `body` (Pinocchio `LOCAL`): `6 × dof`, angular rows first,
/// `J·q̇` = the twist of the body relative to the world at the body origin in body
/// axes, `Twist(body | body, World, [body])`. Column `j` is joint `j`'s motion
/// subspace moved to the body frame (T5), zero for joints not on the path.
///
/// # Errors
///
/// [`KinematicsError::State`] for a `q` of the wrong length or not finite,
/// [`KinematicsError::UnknownBody`] if `body` is not a body of `view`
/// (`body ≥ view.bodies().len()`).
///
/// ```
/// use semdyn::dynamics::kinematics::body_jacobian;
/// use semdyn::model::DynamicsView;
/// let model = semdyn::formats::urdf::read(r#"<robot name="p">
///   <link name="base"/><link name="arm"/>
///   <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
///     <axis xyz="0 0 1"/></joint></robot>"#)?;
/// let j = body_jacobian(&DynamicsView::new(&model), &[0.3], 1)?;
/// assert_eq!(j.column(0).as_slice(), &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn body_jacobian(
    view: &DynamicsView,
    q: &[f64],
    body: BodyIndex,
) -> Result<DMatrix<f64>, KinematicsError> {
    target_jacobian(view, q, body, &body_itself(), JacobianAxes::Local)
}

/// The world-aligned Jacobian of `body` (Pinocchio `LOCAL_WORLD_ALIGNED`; KDL's
/// `ChainJntToJacSolver` for a chain whose tip is this body's frame): `6 × dof`,
/// angular rows first, `J·q̇` = the twist of the body relative to the world at the
/// body origin in world axes, `Twist(body | body, World, [World])`.
///
/// # Errors
///
/// As [`body_jacobian`].
pub fn world_jacobian(
    view: &DynamicsView,
    q: &[f64],
    body: BodyIndex,
) -> Result<DMatrix<f64>, KinematicsError> {
    target_jacobian(view, q, body, &body_itself(), JacobianAxes::WorldAligned)
}

/// The Jacobian of the frame `name` (Pinocchio `getFrameJacobian`): a named frame of
/// the model (a tool point, a sensor) or any link, a link merged into its parent by
/// a fixed joint included. `6 × dof`, angular rows first; `J·q̇` is the twist of the
/// frame relative to the world **at the frame's origin**, in the frame's axes
/// ([`JacobianAxes::Local`], `Twist(frame | frame, World, [frame])`) or the world's
/// ([`JacobianAxes::WorldAligned`], `Twist(frame | frame, World, [World])`). A name
/// that is both a link and a named frame means the link.
///
/// ```
/// use semdyn::dynamics::kinematics::{JacobianAxes, frame_jacobian};
/// use semdyn::model::DynamicsView;
/// // A tool 1 m out on an arm turning about z: at q = 0 the tool origin moves along
/// // +y at 1 m/s per rad/s.
/// let model = semdyn::formats::urdf::read(r#"<robot name="p">
///   <link name="base"/><link name="arm"/><link name="tool"/>
///   <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
///     <axis xyz="0 0 1"/></joint>
///   <joint name="t" type="fixed"><parent link="arm"/><child link="tool"/>
///     <origin xyz="1 0 0"/></joint></robot>"#)?;
/// let view = DynamicsView::new(&model);
/// let j = frame_jacobian(&model, &view, &[0.0], "tool", JacobianAxes::WorldAligned)?;
/// assert_eq!(j.column(0).as_slice(), &[0.0, 0.0, 1.0, 0.0, 1.0, 0.0]);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn frame_jacobian(
    model: &Model,
    view: &DynamicsView,
    q: &[f64],
    name: &str,
    axes: JacobianAxes,
) -> Result<DMatrix<f64>, KinematicsError> {
    if !view.is_view_of(model) {
        return Err(KinematicsError::NotTheModelsView(model.name.clone()));
    }
    let (body, in_body) = match model.link_id(name) {
        Some(id) => {
            let placement = view.placement(id);
            (placement.body, as_target(&placement.pose))
        }
        None => {
            let named = model
                .frames()
                .iter()
                .find(|f| f.name == name)
                .ok_or_else(|| KinematicsError::UnknownFrame(name.to_owned()))?;
            let (body, in_body) = view.frame_placement_role(named);
            (body, as_target(&in_body))
        }
    };
    target_jacobian(view, q, body, &in_body, axes)
}

/// A named frame's placement for the Jacobians: its body and its pose in the body, as
/// the [`Target`] (what an engine compiles once per frame).
pub(crate) fn named_target(
    view: &DynamicsView,
    frame: &NamedFrame,
) -> (BodyIndex, Pose<Target, ThisLink>) {
    let (body, in_body) = view.frame_placement_role(frame);
    (body, as_target(&in_body))
}

/// A source link's placement for the Jacobians: its body and its pose in the body, as
/// the [`Target`].
pub(crate) fn link_target(view: &DynamicsView, link: usize) -> (BodyIndex, Pose<Target, ThisLink>) {
    let placement = view.placement(link);
    (placement.body, as_target(&placement.pose))
}

/// The Jacobian of a target frame fixed to `body` at `target_in_body` on a compiled
/// tree, into `ws.jacobian` (the joint poses at `q` and the world poses computed in
/// `ws`): the arithmetic of [`frame_jacobian`], without its allocations.
pub(crate) fn jacobian_in(
    tree: &CompiledTree,
    ws: &mut Workspace,
    q: &[f64],
    body: BodyIndex,
    target_in_body: &Pose<Target, ThisLink>,
    axes: JacobianAxes,
) {
    tree.poses(&mut ws.x_cp, q);
    let Workspace {
        x_cp,
        world,
        jacobian,
        ..
    } = ws;
    // The root frame is the world frame (`world[0]` stays the identity).
    for i in 1..tree.bodies() {
        let parent: WorldPose<ParentLink> = relabel(&world[tree.parent[i]]);
        world[i] = parent.compose(&x_cp[i]);
    }
    let target = world[body].compose(target_in_body);
    let world_in_target: Pose<World, Target> = target.inverse();
    let r = target.orientation();
    jacobian.as_mut_slice().fill(0.0);
    let mut k = body;
    while k != 0 {
        let k_in_target: Pose<ThisLink, Target> = world_in_target.compose(&world[k]);
        let c: BodyColumn = tree.joints[k - 1].s.transform_by(&k_in_target);
        match axes {
            JacobianAxes::Local => write_column(jacobian, k - 1, c.as_coords()),
            JacobianAxes::WorldAligned => {
                let in_world: WorldColumn = c.express_in(&r);
                write_column(jacobian, k - 1, in_world.as_coords());
            }
        }
        k = tree.parent[k];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::rnea::forward_pass;
    use nalgebra::{DVector, Vector3};

    #[test]
    fn jacobian_times_rates_is_the_forward_pass_twist() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 4.0 - 2.0
        };
        let mut checked = 0;
        for name in [
            "panda7.urdf",
            "synthetic/tree.urdf",
            "synthetic/prismatic.urdf",
            "synthetic/negative_tilted_axes.urdf",
            "youbot/store_gripper.urdf",
        ] {
            let model = crate::formats::read(&dir.join(name), None).unwrap();
            let view = DynamicsView::new(&model);
            let dof = view.dof();
            for _ in 0..5 {
                let q: Vec<f64> = (0..dof).map(|_| next()).collect();
                let qd: Vec<f64> = (0..dof).map(|_| next()).collect();
                let zero = vec![0.0; dof];
                let pass = forward_pass(&view, &q, &qd, &zero, &Vector3::zeros());
                let poses = body_poses(&view, &q).unwrap();
                for (b, v) in pass.v.iter().enumerate() {
                    let jv = body_jacobian(&view, &q, b).unwrap() * DVector::from_row_slice(&qd);
                    let c = v.as_coords();
                    let err = (jv.fixed_rows::<3>(0) - c.angular).norm()
                        + (jv.fixed_rows::<3>(3) - c.linear).norm();
                    assert!(err < 1e-12, "{name} body {b}: {err}");
                    let wv = world_jacobian(&view, &q, b).unwrap() * DVector::from_row_slice(&qd);
                    let r = poses[b].as_coords().rotation;
                    let err = (wv.fixed_rows::<3>(0) - r * c.angular).norm()
                        + (wv.fixed_rows::<3>(3) - r * c.linear).norm();
                    assert!(err < 1e-12, "{name} body {b} (world): {err}");
                    checked += 1;
                }
            }
        }
        assert!(checked > 50);
    }
}
