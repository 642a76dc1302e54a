//! The typed engine: recursive Newton-Euler on the [`DynamicsView`], every line a
//! semantic operation (SEMANTICS.md §4.7).
//!
//! | line | typed operation | rules |
//! |---|---|---|
//! | `X_pc = (Xtree · Xj(q))⁻¹` | `Pose` compose and inverse | X2 |
//! | `v_c = X_pc·v_p + S·q̇` | `Twist::transform_by`, then `compose` with the joint twist | T5, T2 |
//! | `a_c = X_pc·a_p + S·q̈ + v × S·q̇` | `Acceleration::transform_by`, `compose_moving` | T5, A1 |
//! | `f_c = I·a + v ×* I·v` | `Inertia::newton_euler` relative to [`World`] | I1 |
//! | `f_joint = f_c − Σ children's reactions` | wrenches on one body superposed | F1 |
//! | `τ = Sᵀ·f_joint` | `Twist::dot` of the joint twist with the joint wrench | F4 |
//! | `f_p ← X_cp*·reaction(f_joint)` | `Wrench::reaction`, `transform_by` | F5, F3 |
//!
//! The per-joint steps ([`forward_step`], [`backward_step`]) are generic over the
//! (parent, child) role markers and fully type-checked; the loop over a tree known
//! only at runtime relabels a body's stored values from the child role to the parent
//! role at one place (`as_parent`). Gravity enters through the one named
//! constructor [`gravity_as_base_acceleration`].

use nalgebra::{DMatrix, DVector, Rotation3, Vector3};

use super::engine::{DynamicsEngine, StateError, check_state};
use crate::model::merge::LinkRole;
use crate::model::roles::{ParentLink, ThisLink};
use crate::model::{DynamicsView, JointKind, Model};
use crate::semantics::{
    Acceleration, Frame, Inertia, MotionCoords, Net, Pose, PoseCoords, Twist, World, Wrench,
};

crate::tags! {
    /// A child of [`ThisLink`] in the backward pass (the source of the reaction it
    /// exerts on its parent).
    link ChildLink = "child link";
    /// The child link's frame at `q = 0`, fixed to the parent: the joint's zero.
    frame JointZero on ParentLink;
}

/// The twist of link `L` relative to the world, at its origin, in its axes.
type LinkTwist<L> = Twist<L, L, World, L>;
/// The spatial acceleration of link `L` relative to the world, at its origin, in its axes.
type LinkAcceleration<L> = Acceleration<L, L, World, L>;

/// The base acceleration that puts gravity into the recursion: the fixed base
/// accelerates at `−g` relative to a frame falling freely with gravity, so every
/// body's inertial force then includes its weight (Featherstone's `a₀ = −a_g`, KDL's
/// `ag = −Twist(grav, 0)`). This is the only place the trick is made.
pub fn gravity_as_base_acceleration<L: LinkRole>(g: &Vector3<f64>) -> LinkAcceleration<L> {
    Acceleration::assume_from_raw(MotionCoords {
        angular: Vector3::zeros(),
        linear: -g,
    })
}

/// The joint's motion subspace: the twist of the child relative to the parent for a
/// unit joint rate, at the child origin in child axes (the axis is fixed there).
fn unit_joint_twist<P: LinkRole, C: LinkRole>(
    kind: JointKind,
    axis: &Vector3<f64>,
) -> Twist<C, C, P, C> {
    let (angular, linear) = if kind.is_rotational() {
        (*axis, Vector3::zeros())
    } else {
        (Vector3::zeros(), *axis)
    };
    Twist::assume_from_raw(MotionCoords { angular, linear })
}

/// The joint acceleration `S·q̈`: `S` is constant in the child frame, so the joint
/// adds no `Ṡ·q̇` term.
fn joint_acceleration<P: LinkRole, C: LinkRole>(
    s: &Twist<C, C, P, C>,
    qdd: f64,
) -> Acceleration<C, C, P, C> {
    Acceleration::assume_from_raw(s.as_coords().scale(qdd))
}

/// The pose of the child frame in the parent at joint value `q`:
/// `Xtree · Xj(q)`, a rotation about or a translation along the axis.
fn child_in_parent<P: LinkRole, C: LinkRole>(
    x_tree: &Pose<JointZero, P>,
    kind: JointKind,
    axis: &nalgebra::Unit<Vector3<f64>>,
    q: f64,
) -> Pose<C, P> {
    let motion: Pose<C, JointZero> = Pose::assume_from_raw(if kind.is_rotational() {
        PoseCoords {
            rotation: Rotation3::from_axis_angle(axis, q),
            translation: Vector3::zeros(),
        }
    } else {
        PoseCoords {
            rotation: Rotation3::identity(),
            translation: axis.into_inner() * q,
        }
    });
    relabel_pose(&x_tree.compose(&motion))
}

/// A stored pose read in other roles: the model's joint origin (the child frame at
/// `q = 0`) as the joint's zero, and the composed pose as the child's.
fn relabel_pose<A: Frame, B: Frame, C: Frame, D: Frame>(x: &Pose<A, B>) -> Pose<C, D> {
    Pose::assume_from_raw(*x.as_coords())
}

/// One forward step: the child's twist and acceleration from its parent's, through
/// the joint (typed for any parent/child pair).
pub fn forward_step<P: LinkRole, C: LinkRole>(
    parent_in_child: &Pose<P, C>,
    v_p: &LinkTwist<P>,
    a_p: &LinkAcceleration<P>,
    s: &Twist<C, C, P, C>,
    qd: f64,
    qdd: f64,
) -> (LinkTwist<C>, LinkAcceleration<C>) {
    let v_pc: Twist<C, P, World, C> = v_p.transform_by(parent_in_child);
    let a_pc: Acceleration<C, P, World, C> = a_p.transform_by(parent_in_child);
    let v_joint: Twist<C, C, P, C> = *s * qd;
    let a_joint = joint_acceleration(s, qdd);
    let v_c = v_pc.compose(&v_joint);
    let a_c = a_pc.compose_moving(&v_pc, &a_joint, &v_joint);
    (v_c, a_c)
}

/// One backward step at the child: its joint wrench (exerted by the parent through
/// the joint) from its Newton-Euler resultant and its children's reactions, the joint
/// torque, and the reaction it passes to its parent about the parent's origin.
pub fn backward_step<P: LinkRole, C: LinkRole>(
    net: &Wrench<C, C, Net, C>,
    children: &Wrench<C, C, Net, C>,
    s: &Twist<C, C, P, C>,
    child_in_parent: &Pose<C, P>,
) -> (f64, Wrench<P, P, C, P>) {
    // Newton-Euler of the child: joint wrench + Σ reactions of its children = net, so
    // the joint wrench is the rest; it is the one wrench the parent exerts on C.
    let joint: Wrench<C, C, P, C> = exerted_by::<P, C>(&(*net - *children));
    let tau = s.dot(&joint);
    let on_parent: Wrench<P, P, C, P> = joint.reaction().transform_by(child_in_parent);
    (tau, on_parent)
}

/// Names the source of the balance `net − Σ children`: the parent, the only other
/// body touching `C` (no external wrenches here).
fn exerted_by<P: LinkRole, C: LinkRole>(balance: &Wrench<C, C, Net, C>) -> Wrench<C, C, P, C> {
    Wrench::assume_from_raw(*balance.as_coords())
}

/// The one relabel of the loop: a body's values, stored in the child role while it
/// was computed, read in the parent role by its children (and a child's reaction
/// read by its parent as coming from "a child").
fn as_parent<T: Relabel>(x: &T) -> T::AsParent {
    x.relabel()
}

trait Relabel {
    type AsParent;
    fn relabel(&self) -> Self::AsParent;
}

impl Relabel for LinkTwist<ThisLink> {
    type AsParent = LinkTwist<ParentLink>;
    fn relabel(&self) -> LinkTwist<ParentLink> {
        Twist::assume_from_raw(*self.as_coords())
    }
}

impl Relabel for LinkAcceleration<ThisLink> {
    type AsParent = LinkAcceleration<ParentLink>;
    fn relabel(&self) -> LinkAcceleration<ParentLink> {
        Acceleration::assume_from_raw(*self.as_coords())
    }
}

impl Relabel for Wrench<ParentLink, ParentLink, ThisLink, ParentLink> {
    type AsParent = Wrench<ThisLink, ThisLink, ChildLink, ThisLink>;
    fn relabel(&self) -> Wrench<ThisLink, ThisLink, ChildLink, ThisLink> {
        Wrench::assume_from_raw(*self.as_coords())
    }
}

/// The typed engine for one model: fixed joints merged ([`DynamicsView`]), one body
/// per degree of freedom.
#[derive(Clone, Debug)]
pub struct TypedEngine {
    view: DynamicsView,
    /// Per body (index = body): `Xtree` as the pose of the joint's zero in the parent.
    x_tree: Vec<Pose<JointZero, ParentLink>>,
}

impl TypedEngine {
    /// The engine for `model`.
    ///
    /// ```
    /// use semdyn::dynamics::{DynamicsEngine, TypedEngine};
    /// let model = semdyn::formats::urdf::read(r#"<robot name="p">
    ///   <link name="base"/>
    ///   <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    ///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
    ///   <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
    ///     <axis xyz="0 1 0"/></joint></robot>"#)?;
    /// let engine = TypedEngine::new(&model);
    /// // The holding torque of 2 kg at 0.5 m: −m·g·c = −9.81 N·m.
    /// assert!((engine.gravity(&[0.0])?[0] + 9.81).abs() < 1e-12);
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn new(model: &Model) -> TypedEngine {
        let view = DynamicsView::new(model);
        let x_tree = view
            .bodies()
            .iter()
            .map(|b| relabel_pose(&b.x_tree))
            .collect();
        TypedEngine { view, x_tree }
    }

    /// The dynamics view the engine runs on.
    pub fn view(&self) -> &DynamicsView {
        &self.view
    }

    /// RNEA with a given gravity (zero for the velocity-product terms).
    fn rnea(&self, q: &[f64], qd: &[f64], qdd: &[f64], g: &Vector3<f64>) -> DVector<f64> {
        let bodies = self.view.bodies();
        let n = bodies.len();
        let mut v: Vec<LinkTwist<ThisLink>> = Vec::with_capacity(n);
        let mut a: Vec<LinkAcceleration<ThisLink>> = Vec::with_capacity(n);
        let mut x_cp: Vec<Pose<ThisLink, ParentLink>> = Vec::with_capacity(n);
        let mut s: Vec<Twist<ThisLink, ThisLink, ParentLink, ThisLink>> = Vec::with_capacity(n);
        // The fixed root: at rest, accelerating at −g (gravity).
        // (The root is fixed to the world: its twist relative to the world is zero; it
        // has no joint, so its motion subspace is empty.)
        v.push(Twist::assume_from_raw(MotionCoords::zero()));
        a.push(gravity_as_base_acceleration(g));
        x_cp.push(Pose::assume_from_raw(PoseCoords::identity()));
        s.push(Twist::assume_from_raw(MotionCoords::zero()));
        for (i, b) in bodies.iter().enumerate().skip(1) {
            let p = b.parent.unwrap_or(0);
            let k = i - 1;
            let xc: Pose<ThisLink, ParentLink> =
                child_in_parent(&self.x_tree[i], b.kind, &b.axis, q[k]);
            let si = unit_joint_twist::<ParentLink, ThisLink>(b.kind, &b.axis);
            let (vi, ai) = forward_step(
                &xc.inverse(),
                &as_parent(&v[p]),
                &as_parent(&a[p]),
                &si,
                qd[k],
                qdd[k],
            );
            v.push(vi);
            a.push(ai);
            x_cp.push(xc);
            s.push(si);
        }
        let net: Vec<Wrench<ThisLink, ThisLink, Net, ThisLink>> = bodies
            .iter()
            .zip(v.iter().zip(&a))
            .map(|(b, (vi, ai))| {
                let inertia: Inertia<ThisLink, ThisLink, ThisLink> = b.inertia;
                inertia.newton_euler(vi, ai)
            })
            .collect();
        let mut children: Vec<Wrench<ThisLink, ThisLink, Net, ThisLink>> = vec![Wrench::zero(); n];
        let mut tau = DVector::zeros(n - 1);
        for i in (1..n).rev() {
            let (t, on_parent) = backward_step(&net[i], &children[i], &s[i], &x_cp[i]);
            tau[i - 1] = t;
            let p = bodies[i].parent.unwrap_or(0);
            // The parent sums its children's reactions as contributions (F1).
            let r = as_parent(&on_parent).into_net();
            children[p] += r;
        }
        tau
    }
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
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q, qd, qdd])?;
        Ok(self.rnea(q, qd, qdd, &self.view.gravity))
    }

    fn gravity(&self, q: &[f64]) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q])?;
        let zero = vec![0.0; self.dof()];
        Ok(self.rnea(q, &zero, &zero, &self.view.gravity))
    }

    fn coriolis(&self, q: &[f64], qd: &[f64]) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q, qd])?;
        let zero = vec![0.0; self.dof()];
        Ok(self.rnea(q, qd, &zero, &Vector3::zeros()))
    }

    /// Column `j` is the RNEA torque of a unit `q̈_j` with gravity and velocities off
    /// (`n` passes; the composite-rigid-body algorithm is the fast path still to come).
    fn mass_matrix(&self, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
        check_state(self.dof(), &[q])?;
        let n = self.dof();
        let zero = vec![0.0; n];
        let mut m = DMatrix::zeros(n, n);
        let mut e = vec![0.0; n];
        for j in 0..n {
            e[j] = 1.0;
            m.set_column(j, &self.rnea(q, &zero, &e, &Vector3::zeros()));
            e[j] = 0.0;
        }
        // Symmetric by construction up to round-off; make it exactly so.
        Ok((&m + m.transpose()) * 0.5)
    }

    /// Solves `M·q̈ = τ − C·q̇ − g` by Cholesky; a mass matrix that is not positive
    /// definite (a massless moving subtree) gives `StateError::NonFinite` at index 0.
    fn forward_dynamics(
        &self,
        q: &[f64],
        qd: &[f64],
        tau: &[f64],
    ) -> Result<DVector<f64>, StateError> {
        check_state(self.dof(), &[q, qd, tau])?;
        let zero = vec![0.0; self.dof()];
        let bias = self.rnea(q, qd, &zero, &self.view.gravity);
        let rhs = DVector::from_column_slice(tau) - bias;
        let m = self.mass_matrix(q)?;
        m.cholesky()
            .map(|c| c.solve(&rhs))
            .ok_or(StateError::NonFinite {
                index: 0,
                value: f64::NAN,
            })
    }
}
