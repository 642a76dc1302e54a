//! [`TypedEngine`]: the runtime engine, a model compiled once for the typed recursions
//! ([`rnea`](super::rnea), [`crba`](super::crba), `M`'s `LᵀL` factor of the
//! tree's sparsity, the Jacobians of [`kinematics`](super::kinematics)), run on a
//! [`Workspace`] that it writes and that no call allocates; and the same numbers
//! behind the [`DynamicsEngine`] interface, which allocates its results.

use nalgebra::{DMatrix, DVector, Vector3};

use super::batch::{BatchJoint, States, check_batch};
use super::compiled::CompiledTree;
use super::engine::{DynamicsEngine, ExternalWrench, check_state, check_wrenches};
use super::error::KinematicsError;
use super::error::{BatchError, StateError, WrenchError};
use super::joint_space::{
    AsModeled, JointAcceleration, JointConvention, JointPosition, JointSlice, JointTorque,
    JointVelocity,
};
use super::kinematics::{JacobianAxes, Target, link_target, named_target};
use super::rnea::{Environment, ExternalOnBody};
use super::workspace::Workspace;
use crate::model::roles::{SourceLink, ThisLink};
use crate::model::{BodyIndex, DynamicsView, Model};
use crate::semantics::{ForceCoords, Pose, Wrench};

/// The runtime engine for one model (chains and trees): its fixed joints merged
/// ([`DynamicsView`], one body per degree of freedom), compiled once for the
/// recursions. Its calls `*_in` write into a [`Workspace`] made for it
/// ([`workspace`](Self::workspace)) and return a view of their result; they allocate
/// nothing. The [`DynamicsEngine`] methods give the same numbers as owned vectors.
///
/// Every call checks its inputs ([`StateError::Length`], [`StateError::NonFinite`])
/// and its workspace ([`StateError::ForeignWorkspace`]) before computing anything.
///
/// ```
/// use semdyn::dynamics::{JointSlice, TypedEngine};
/// use semdyn::dynamics::kinematics::JacobianAxes;
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store_gripper.urdf");
/// let model = semdyn::formats::read(std::path::Path::new(path), None)?;
/// let engine = TypedEngine::new(&model);
/// let mut ws = engine.workspace(); // once, before the control loop
/// let q = JointSlice::positions(&[0.1, 0.6, -0.9, 0.5, 1.0]);
/// let qd = JointSlice::velocities(&[0.3; 5]);
/// let rest = JointSlice::accelerations(&[0.0; 5]);
/// let tau = engine.inverse_dynamics_in(&mut ws, q, qd, rest)?.to_vec();
/// // Forward dynamics takes those torques back to q̈ = 0.
/// let qdd = engine.forward_dynamics_in(&mut ws, q, qd, JointSlice::torques(&tau))?;
/// assert!(qdd.iter().all(|a| a.abs() < 1e-9));
/// // M(q) is symmetric; the gripper's Jacobian is 6 × 5.
/// let m = engine.mass_matrix_in(&mut ws, q)?;
/// assert_eq!(m[(1, 3)], m[(3, 1)]);
/// let j = engine.frame_jacobian_in(&mut ws, q, "gripper_palm_link", JacobianAxes::Local)?;
/// assert_eq!(j.shape(), (6, 5));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Clone, Debug)]
pub struct TypedEngine {
    view: DynamicsView,
    /// The view compiled for the loops.
    tree: CompiledTree,
    /// The joints in their joint frames for the batch RNEA (`None` with mimic joints:
    /// the batch then runs the single-state RNEA per state).
    batch: Option<Vec<BatchJoint>>,
    /// Link names by link id, to place external wrenches and find Jacobian targets.
    links: Vec<String>,
    /// The model's named frames: name, body, pose in the body.
    frames: Vec<(String, BodyIndex, Pose<Target, ThisLink>)>,
    /// What the view was made from ([`DynamicsView::is_view_of`]): marks workspaces.
    fingerprint: u64,
}

impl TypedEngine {
    /// The engine for `model`.
    ///
    /// ```
    /// use semdyn::dynamics::{DynamicsEngine, JointSlice, TypedEngine};
    /// let model = semdyn::formats::urdf::read(r#"<robot name="p">
    ///   <link name="base"/>
    ///   <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    ///     <axis xyz="0 1 0"/></joint></robot>"#)?;
    /// let engine = TypedEngine::new(&model);
    /// // The holding torque of 2 kg at 0.5 m: −m·g·c = −9.81 N·m.
    /// assert!((engine.gravity(JointSlice::positions(&[0.0]))?[0] + 9.81).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(model: &Model) -> TypedEngine {
        let view = DynamicsView::new(model);
        let frames = model
            .frames()
            .iter()
            .map(|f| {
                let (body, pose) = named_target(&view, f);
                (f.name.clone(), body, pose)
            })
            .collect();
        TypedEngine {
            tree: CompiledTree::new(&view),
            batch: super::batch::compile(&view),
            fingerprint: view.fingerprint(),
            view,
            links: model.links().iter().map(|l| l.name.clone()).collect(),
            frames,
        }
    }

    /// The dynamics view the engine runs on.
    pub fn view(&self) -> &DynamicsView {
        &self.view
    }

    /// A workspace for this engine's calls: every buffer they write, allocated here
    /// once.
    pub fn workspace(&self) -> Workspace {
        Workspace::new(self.fingerprint, &self.tree)
    }

    /// The workspace and the state vectors checked, in that order.
    #[inline]
    fn check(&self, ws: &Workspace, vectors: &[&[f64]]) -> Result<(), StateError> {
        ws.check(self.fingerprint, self.tree.dof())?;
        check_state(self.tree.dof(), vectors)
    }

    /// Inverse dynamics `τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q)` (no external wrenches), into
    /// `ws`: the RNEA.
    pub fn inverse_dynamics_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
        qd: JointSlice<'_, C, JointVelocity>,
        qdd: JointSlice<'_, C, JointAcceleration>,
    ) -> Result<JointSlice<'w, C, JointTorque>, StateError> {
        let (q, qd, qdd) = (q.as_slice(), qd.as_slice(), qdd.as_slice());
        self.check(ws, &[q, qd, qdd])?;
        let tree = &self.tree;
        on_joints(tree, ws, q, Some(qd), Some(qdd), |ws, q, qd, qdd| {
            super::rnea::inverse_dynamics(tree, ws, q, qd, |k| qdd[k], &tree.gravity, |_| {});
        });
        Ok(JointSlice::assume(torques(tree, ws)))
    }

    /// Inverse dynamics with wrenches the environment exerts on links
    /// ([`ExternalWrench`]), into `ws`: `τ = M·q̈ + C·q̇ + g − Σ Jᵢᵀ·wᵢ`. Each wrench is
    /// moved to the body its link was merged into (T5/F3 through the placement) as the
    /// backward pass starts; nothing is allocated (a refused wrench aside, whose error
    /// names it).
    pub fn inverse_dynamics_with_wrenches_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
        qd: JointSlice<'_, C, JointVelocity>,
        qdd: JointSlice<'_, C, JointAcceleration>,
        external: &[ExternalWrench],
    ) -> Result<JointSlice<'w, C, JointTorque>, WrenchError> {
        let (q, qd, qdd) = (q.as_slice(), qd.as_slice(), qdd.as_slice());
        self.check(ws, &[q, qd, qdd])?;
        check_wrenches(external)?;
        // Every link named before anything is computed.
        if let Some(w) = external.iter().find(|w| self.link(&w.link).is_none()) {
            return Err(WrenchError::UnknownLink(w.link.clone()));
        }
        let tree = &self.tree;
        on_joints(tree, ws, q, Some(qd), Some(qdd), |ws, q, qd, qdd| {
            super::rnea::inverse_dynamics(
                tree,
                ws,
                q,
                qd,
                |k| qdd[k],
                &tree.gravity,
                |others| {
                    for w in external {
                        let Some(link) = self.link(&w.link) else {
                            continue; // refused above
                        };
                        let placement = self.view.placement(link);
                        // The user's numbers, named: on the body the link is part of, at the
                        // link origin, in the link axes.
                        let at_link: Wrench<SourceLink, ThisLink, Environment, SourceLink> =
                            Wrench::assume_from_raw(ForceCoords {
                                moment: w.moment,
                                force: w.force,
                            });
                        let on_body: ExternalOnBody = at_link.transform_by(&placement.pose);
                        others[placement.body] += on_body.into_partial();
                    }
                },
            );
        });
        Ok(JointSlice::assume(torques(tree, ws)))
    }

    /// The link id of `name`.
    fn link(&self, name: &str) -> Option<usize> {
        self.links.iter().position(|n| n == name)
    }

    /// The gravity torques `g(q)`, into `ws`: the RNEA at rest (no twist, so no
    /// velocity products).
    pub fn gravity_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
    ) -> Result<JointSlice<'w, C, JointTorque>, StateError> {
        let q = q.as_slice();
        self.check(ws, &[q])?;
        let tree = &self.tree;
        on_joints(tree, ws, q, None, None, |ws, q, _, _| {
            super::rnea::gravity(tree, ws, q);
        });
        Ok(JointSlice::assume(torques(tree, ws)))
    }

    /// The Coriolis and centrifugal torques `C(q, q̇)·q̇`, into `ws`: the RNEA with
    /// `q̈ = 0` and gravity off.
    pub fn coriolis_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
        qd: JointSlice<'_, C, JointVelocity>,
    ) -> Result<JointSlice<'w, C, JointTorque>, StateError> {
        let (q, qd) = (q.as_slice(), qd.as_slice());
        self.check(ws, &[q, qd])?;
        let tree = &self.tree;
        on_joints(tree, ws, q, Some(qd), None, |ws, q, qd, _| {
            super::rnea::inverse_dynamics(tree, ws, q, qd, |_| 0.0, &Vector3::zeros(), |_| {});
        });
        Ok(JointSlice::assume(torques(tree, ws)))
    }

    /// The joint-space mass matrix `M(q)` (symmetric, full), into `ws`: the
    /// composite-rigid-body algorithm ([`crba`](super::crba)).
    pub fn mass_matrix_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
    ) -> Result<&'w DMatrix<f64>, StateError> {
        let q = q.as_slice();
        self.check(ws, &[q])?;
        let tree = &self.tree;
        on_joints(tree, ws, q, None, None, |ws, q, _, _| {
            tree.poses(&mut ws.x_cp, q);
            super::crba::mass_matrix_in(tree, ws);
        });
        Ok(match &tree.coupling {
            None => &ws.m,
            Some(c) => {
                c.reduce_matrix_into(&ws.m, &mut ws.coupled.m);
                &ws.coupled.m
            }
        })
    }

    /// Forward dynamics `q̈ = M(q)⁻¹·(τ − C(q, q̇)·q̇ − g(q))`, into `ws`: `M` by the
    /// CRBA, the bias by the RNEA at `q̈ = 0` (the joint poses computed once for both),
    /// and the solve with `M`'s factor of the tree's sparsity (`LᵀL`, Featherstone's RBDA §6.5).
    /// The workspace's mass matrix is left factored.
    ///
    /// # Errors
    ///
    /// [`StateError::NotPositiveDefinite`] naming the joint where the factor fails (a
    /// moving subtree without mass), or the first joint whose `q̈` is not finite.
    pub fn forward_dynamics_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
        qd: JointSlice<'_, C, JointVelocity>,
        tau: JointSlice<'_, C, JointTorque>,
    ) -> Result<JointSlice<'w, C, JointAcceleration>, StateError> {
        let (q, qd, tau) = (q.as_slice(), qd.as_slice(), tau.as_slice());
        self.check(ws, &[q, qd, tau])?;
        let tree = &self.tree;
        if let Some(c) = &tree.coupling {
            return coupled_forward_dynamics(tree, c, ws, q, qd, tau).map(JointSlice::assume);
        }
        tree.poses(&mut ws.x_cp, q);
        if tree.revolute {
            super::rnea::bias::<true>(tree, ws, qd, |_| 0.0, &tree.gravity, |_| {});
        } else {
            super::rnea::bias::<false>(tree, ws, qd, |_| 0.0, &tree.gravity, |_| {});
        }
        for (b, t) in ws.out.iter_mut().zip(tau) {
            *b = t - *b;
        }
        super::crba::mass_matrix_in(tree, ws);
        let n = tree.dof();
        super::ltl::factor_and_solve(&mut ws.m, &mut ws.out, n, |k| tree.ancestors(k))?;
        Ok(JointSlice::assume(&ws.out))
    }

    /// Inverse dynamics of many states at once, `τ_k = τ(q_k, q̇_k, q̈_k)`, into `tau`:
    /// the states stacked one after another in each slice (`dof` values each, so `q`
    /// holds `q.len() / dof` states), computed four at a time in SIMD lanes (AVX2 and
    /// FMA where the processor has them, chosen at run time). Each state's torques are
    /// [`inverse_dynamics_in`](Self::inverse_dynamics_in)'s to rounding (the lanes
    /// compute in each joint's frame, with fused multiply-adds). Every state is
    /// checked before anything is computed; `ws` keeps the lanes' scratch, so the
    /// call allocates nothing. A model with mimic joints takes the single-state RNEA
    /// per state.
    ///
    /// ```
    /// use semdyn::dynamics::{JointSlice, TypedEngine};
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/models/panda7.urdf");
    /// let engine = TypedEngine::new(&semdyn::formats::read(std::path::Path::new(path), None)?);
    /// let mut ws = engine.workspace();
    /// // Ten states of seven joints, stacked.
    /// let q: Vec<f64> = (0..70).map(|k| 0.01 * k as f64).collect();
    /// let (qd, qdd) = (vec![0.3; 70], vec![-0.2; 70]);
    /// let mut tau = vec![0.0; 70];
    /// engine.inverse_dynamics_batch_in(
    ///     &mut ws,
    ///     JointSlice::positions(&q),
    ///     JointSlice::velocities(&qd),
    ///     JointSlice::accelerations(&qdd),
    ///     &mut tau,
    /// )?;
    /// let one = engine.inverse_dynamics_in(
    ///     &mut ws,
    ///     JointSlice::positions(&q[14..21]),
    ///     JointSlice::velocities(&qd[14..21]),
    ///     JointSlice::accelerations(&qdd[14..21]),
    /// )?;
    /// for (a, b) in tau[14..21].iter().zip(one.iter()) {
    ///     assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0));
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    ///
    /// [`BatchError::Lengths`] if a slice is not whole states or they hold different
    /// numbers of them; [`BatchError::State`] naming the first state with a value that
    /// is not finite; [`BatchError::Workspace`] for a workspace of another model.
    pub fn inverse_dynamics_batch_in<'t, C: JointConvention>(
        &self,
        ws: &mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
        qd: JointSlice<'_, C, JointVelocity>,
        qdd: JointSlice<'_, C, JointAcceleration>,
        tau: &'t mut [f64],
    ) -> Result<JointSlice<'t, C, JointTorque>, BatchError> {
        let (q, qd, qdd) = (q.as_slice(), qd.as_slice(), qdd.as_slice());
        let dof = self.tree.dof();
        ws.check(self.fingerprint, dof)
            .map_err(BatchError::Workspace)?;
        let states = check_batch(dof, q, qd, qdd, tau)?;
        match &self.batch {
            Some(joints) => super::batch::inverse_dynamics(
                joints,
                &self.tree.gravity,
                &mut ws.batch,
                States { q, qd, qdd },
                tau,
            ),
            None => {
                for k in 0..states {
                    let at = k * dof..(k + 1) * dof;
                    let t = self
                        .inverse_dynamics_in(
                            ws,
                            JointSlice::<C, _>::assume(&q[at.clone()]),
                            JointSlice::<C, _>::assume(&qd[at.clone()]),
                            JointSlice::<C, _>::assume(&qdd[at.clone()]),
                        )
                        .map_err(|error| BatchError::State { state: k, error })?;
                    tau[at].copy_from_slice(&t);
                }
            }
        }
        Ok(JointSlice::assume(tau))
    }

    /// The Jacobian of the frame `name` (Pinocchio `getFrameJacobian`), into `ws`: a
    /// named frame of the model or any link, merged ones included, as
    /// [`frame_jacobian`](super::kinematics::frame_jacobian) gives it (`6 × dof`,
    /// angular rows first, `J·q̇` the twist of the frame relative to the world at its
    /// origin, in its own or the world axes). A name that is both a link and a named
    /// frame means the link.
    pub fn frame_jacobian_in<'w, C: JointConvention>(
        &self,
        ws: &'w mut Workspace,
        q: JointSlice<'_, C, JointPosition>,
        name: &str,
        axes: JacobianAxes,
    ) -> Result<&'w DMatrix<f64>, KinematicsError> {
        let q = q.as_slice();
        self.check(ws, &[q])?;
        let (body, in_body) = match self.link(name) {
            Some(link) => link_target(&self.view, link),
            None => self
                .frames
                .iter()
                .find(|(n, ..)| n == name)
                .map(|(_, body, pose)| (*body, *pose))
                .ok_or_else(|| KinematicsError::UnknownFrame(name.to_owned()))?,
        };
        let tree = &self.tree;
        on_joints(tree, ws, q, None, None, |ws, q, _, _| {
            super::kinematics::jacobian_in(tree, ws, q, body, &in_body, axes);
        });
        Ok(match &tree.coupling {
            None => &ws.jacobian,
            Some(c) => {
                c.reduce_columns_into(&ws.jacobian, &mut ws.coupled.jacobian);
                &ws.coupled.jacobian
            }
        })
    }
}

/// Runs `f` on the movable joints' values at the coordinates `q` (and `qd`, `qdd`
/// when given): the coordinates themselves when no joint is a mimic, else the
/// joints' values through the coupling, in the workspace's buffers.
#[inline(always)]
fn on_joints(
    tree: &CompiledTree,
    ws: &mut Workspace,
    q: &[f64],
    qd: Option<&[f64]>,
    qdd: Option<&[f64]>,
    f: impl FnOnce(&mut Workspace, &[f64], &[f64], &[f64]),
) {
    let Some(c) = &tree.coupling else {
        return f(ws, q, qd.unwrap_or(&[]), qdd.unwrap_or(&[]));
    };
    // Moved out and back (an empty Vec does not allocate), so that `f` can write the
    // rest of the workspace while it reads them.
    let mut joints = std::mem::take(&mut ws.coupled);
    c.positions_into(q, &mut joints.q);
    if let Some(qd) = qd {
        c.rates_into(qd, &mut joints.qd);
    }
    if let Some(qdd) = qdd {
        c.rates_into(qdd, &mut joints.qdd);
    }
    f(ws, &joints.q, &joints.qd, &joints.qdd);
    ws.coupled = joints;
}

/// The torques of the last call on the coordinates: `ws.out` itself when no joint is
/// a mimic, else `Gᵀ·ws.out`.
#[inline(always)]
fn torques<'w>(tree: &CompiledTree, ws: &'w mut Workspace) -> &'w [f64] {
    match &tree.coupling {
        None => &ws.out,
        Some(c) => {
            c.reduce_into(&ws.out, &mut ws.coupled.out);
            &ws.coupled.out
        }
    }
}

/// Forward dynamics with mimic joints: `Gᵀ·M·G · q̈ = τ − Gᵀ·(C·q̇ + g)` (the
/// constrained equations of motion, Featherstone's RBDA §3.2), `M` by the CRBA and the
/// bias by the RNEA over every movable joint, the reduced `Gᵀ·M·G` factored densely
/// (its coupling fills in the tree's sparsity) without allocating.
pub(crate) fn coupled_forward_dynamics<'w>(
    tree: &CompiledTree,
    c: &crate::model::Coupling,
    ws: &'w mut Workspace,
    q: &[f64],
    qd: &[f64],
    tau: &[f64],
) -> Result<&'w [f64], StateError> {
    on_joints(tree, ws, q, Some(qd), None, |ws, q, qd, _| {
        super::rnea::inverse_dynamics(tree, ws, q, qd, |_| 0.0, &tree.gravity, |_| {});
        super::crba::mass_matrix_in(tree, ws);
    });
    let coupled = &mut ws.coupled;
    c.reduce_into(&ws.out, &mut coupled.out);
    for (b, t) in coupled.out.iter_mut().zip(tau) {
        *b = t - *b;
    }
    c.reduce_matrix_into(&ws.m, &mut coupled.m);
    let n = c.dof();
    let dense = |k: usize| super::ltl::chain_ancestors(&tree.descending, k);
    super::ltl::factor_and_solve(&mut coupled.m, &mut coupled.out, n, dense)?;
    Ok(&coupled.out)
}

impl DynamicsEngine for TypedEngine {
    fn name(&self) -> &'static str {
        "typed"
    }

    fn dof(&self) -> usize {
        self.view.dof()
    }

    fn inverse_dynamics(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
        qdd: JointSlice<'_, AsModeled, JointAcceleration>,
    ) -> Result<DVector<f64>, StateError> {
        let mut ws = self.workspace();
        self.inverse_dynamics_in(&mut ws, q, qd, qdd)
            .map(|t| DVector::from_column_slice(&t))
    }

    fn inverse_dynamics_with_wrenches(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
        qdd: JointSlice<'_, AsModeled, JointAcceleration>,
        external: &[ExternalWrench],
    ) -> Result<DVector<f64>, WrenchError> {
        let mut ws = self.workspace();
        self.inverse_dynamics_with_wrenches_in(&mut ws, q, qd, qdd, external)
            .map(|t| DVector::from_column_slice(&t))
    }

    fn gravity(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
    ) -> Result<DVector<f64>, StateError> {
        let mut ws = self.workspace();
        self.gravity_in(&mut ws, q)
            .map(|t| DVector::from_column_slice(&t))
    }

    fn coriolis(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
    ) -> Result<DVector<f64>, StateError> {
        let mut ws = self.workspace();
        self.coriolis_in(&mut ws, q, qd)
            .map(|t| DVector::from_column_slice(&t))
    }

    /// The composite-rigid-body algorithm ([`crba`](super::crba)).
    fn mass_matrix(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
    ) -> Result<DMatrix<f64>, StateError> {
        let mut ws = self.workspace();
        self.mass_matrix_in(&mut ws, q).cloned()
    }

    /// [`forward_dynamics_in`](Self::forward_dynamics_in): CRBA, RNEA bias and the
    /// factor of `M`; a moving subtree without mass gives
    /// `StateError::NotPositiveDefinite` naming a joint.
    fn forward_dynamics(
        &self,
        q: JointSlice<'_, AsModeled, JointPosition>,
        qd: JointSlice<'_, AsModeled, JointVelocity>,
        tau: JointSlice<'_, AsModeled, JointTorque>,
    ) -> Result<DVector<f64>, StateError> {
        let mut ws = self.workspace();
        self.forward_dynamics_in(&mut ws, q, qd, tau)
            .map(|a| DVector::from_column_slice(&a))
    }
}
