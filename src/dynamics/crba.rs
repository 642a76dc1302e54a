//! The composite-rigid-body algorithm (Featherstone, *Rigid Body Dynamics
//! Algorithms*, Table 6.2) on the [`DynamicsView`], every line a semantic operation.
//!
//! | line | typed operation | rules |
//! |---|---|---|
//! | `Xup_i = (Xtree · Xj(q))⁻¹` | `Pose` compose and inverse | X2 |
//! | `I^c_λ += Xupᵀ·I^c_i·Xup` | `Inertia::transform_by`, `lump_into` with the frozen-subtree [`Rigid`] proof, `+` (`lump`, `model::dynamics_view`) | I2 |
//! | `F = I^c_i·S_i` | `Inertia::newton_euler_at_rest` of the composite for a unit `q̈_i` from rest (the parent held: `rebase_rigid`) | I1, T6 |
//! | `H_ii = S_iᵀ·F` | `Twist::dot` ([`backward_step`](super::rnea::backward_step) of the RNEA) | F4 |
//! | `F ← Xupᵀ·F`, `H_ji = S_jᵀ·F` | the child's wrench passed on by a body at rest (`passed_on`), `transform_by`, `dot` (`carry_up`) | F5, F3, F4 |
//!
//! Column `i` of `M(q)` is the joint force for `q̈ = e_i` from rest, gravity off. In
//! that motion every joint inside the subtree rooted at body `i` has zero rate and
//! zero acceleration, so the subtree moves as one rigid body with body `i`: its
//! inertia is the composite `I^c_i`, and each child is lumped into its parent exactly
//! like a fixed joint of the merge (`lump`, `model::dynamics_view`). That premise is the one physical
//! assertion of the algorithm, made once in `frozen_subtree_rigidity`. Outside the
//! subtree every body is at rest and unaccelerated, so the wrench a joint `j` above `i`
//! transmits is the one of joint `i` carried up the path: the RNEA's
//! [`backward_step`](super::rnea::backward_step) on bodies whose own Newton-Euler resultant is zero.
//!
//! The joint-kinematics helpers and the role relabels below are shared with
//! [`aba`](super::aba) (crate-internal).

use nalgebra::{DMatrix, Vector3};

use super::compiled::CompiledTree;
use super::engine::check_state;
use super::error::StateError;
use super::joints::is_revolute;
use super::joints::{ChildLink, JointTwist, LinkAcceleration, relabel, with_known_zeros};
use super::rnea::{axis_dot, backward_step_of};
use super::workspace::Workspace;
use crate::model::DynamicsView;
use crate::model::dynamics_view::lump_sparse;
use crate::model::roles::{LinkInertia, ParentLink, ThisLink};
use crate::semantics::coords::DENSE;
use crate::semantics::{AtRest, ForceCoords, NetWrench, PartialWrench, Pose, Rigid, World, Wrench};

#[allow(unsafe_code)]
fn frozen_subtree_rigidity() -> Rigid<ThisLink, ParentLink> {
    // SAFETY: the CRBA premise. The composite of a parent is used only for its own
    // column of M(q) (q̈ = e_parent from rest, gravity off): in that motion every joint
    // of the parent's subtree, this child's included, has zero rate and zero
    // acceleration, so at the given q the child (with its subtree) moves as one rigid
    // body with the parent.
    unsafe { Rigid::assume() }
}

/// The joint-space mass matrix `M(q)` by the composite-rigid-body algorithm.
///
/// `q` is in the order of the view's bodies `1..` ([`DynamicsView::dof`] entries).
/// The result is symmetric by construction (each off-diagonal entry is computed once).
///
/// # Errors
///
/// [`StateError::Length`] if `q` does not have [`DynamicsView::dof`] entries,
/// [`StateError::NonFinite`] if a value is NaN or infinite.
///
/// ```
/// use semdyn::dynamics::crba::mass_matrix;
/// use semdyn::model::DynamicsView;
/// let model = semdyn::formats::urdf::read(r#"<robot name="p">
///   <link name="base"/>
///   <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
///     <inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial></link>
///   <joint name="j" type="continuous"><parent link="base"/><child link="arm"/>
///     <axis xyz="0 1 0"/></joint></robot>"#)?;
/// // A point mass of 2 kg at 0.5 m: m·l² = 0.5 kg·m².
/// let m = mass_matrix(&DynamicsView::new(&model), &[0.3])?;
/// assert!((m[(0, 0)] - 0.5).abs() < 1e-15);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn mass_matrix(view: &DynamicsView, q: &[f64]) -> Result<DMatrix<f64>, StateError> {
    check_state(view.dof(), &[q])?;
    let tree = CompiledTree::new(view);
    let mut ws = Workspace::new(0, &tree);
    tree.poses(&mut ws.x_cp, &view.coupling().positions(q));
    mass_matrix_in(&tree, &mut ws);
    Ok(match &tree.coupling {
        None => ws.m,
        Some(c) => c.reduce_matrix(&ws.m),
    })
}

/// The CRBA on a compiled tree into `ws.m`, with the joint poses in `ws.x_cp`: the
/// composites from the leaves in (bodies are stored parents first), then each column
/// from its head up to the root. Each step is compiled for its joint rotation's known
/// zeros ([`with_known_zeros`]) and, when every joint is revolute, takes the revolute
/// arithmetic; the entries of joints on different branches are zero.
#[inline]
pub(crate) fn mass_matrix_in(tree: &CompiledTree, ws: &mut Workspace) {
    if tree.revolute {
        mass_matrix_of::<true>(tree, ws);
    } else {
        mass_matrix_of::<false>(tree, ws);
    }
}

#[inline(always)]
fn mass_matrix_of<const REVOLUTE: bool>(tree: &CompiledTree, ws: &mut Workspace) {
    let Workspace {
        x_cp, composite, m, ..
    } = ws;
    let n = tree.bodies();
    composite.copy_from_slice(&tree.inertia);
    for i in (1..n).rev() {
        let p = tree.parent[i];
        if p == 0 {
            continue; // the fixed root has no column
        }
        composite[p] = with_known_zeros!(tree.zeros[i - 1], |RA, A| grow_composite::<RA, A>(
            &composite[p],
            &composite[i],
            &x_cp[i]
        ));
    }
    // The entries no column writes (between branches) are zero. On the contiguous
    // storage: nalgebra's `fill` walks it by a strided iterator, a quarter of the
    // CRBA's time on a 19-joint tree.
    m.as_mut_slice().fill(0.0);
    for i in 1..n {
        let s = &tree.joints[i - 1].s;
        let revolute = tree.revolute_at::<REVOLUTE>(i - 1);
        let (h_ii, mut up) = with_known_zeros!(tree.zeros[i - 1], |RA, A| if revolute {
            column_head::<true, RA, A>(&composite[i], s, &x_cp[i])
        } else {
            column_head::<false, RA, A>(&composite[i], s, &x_cp[i])
        });
        m[(i - 1, i - 1)] = h_ii;
        let mut j = tree.parent[i];
        while j != 0 {
            let s = &tree.joints[j - 1].s;
            let above = tree.parent[j];
            let revolute = tree.revolute_at::<REVOLUTE>(j - 1);
            let h_ji = if above == 0 {
                // The topmost ancestor's reaction on the fixed root is not an entry.
                with_known_zeros!(tree.zeros[j - 1], |RA, A| if revolute {
                    ancestor_entry::<true, RA, A>(&up, s)
                } else {
                    ancestor_entry::<false, RA, A>(&up, s)
                })
            } else {
                let (h_ji, next) = with_known_zeros!(tree.zeros[j - 1], |RA, A| if revolute {
                    carry_up::<true, RA, A>(&up, s, &x_cp[j])
                } else {
                    carry_up::<false, RA, A>(&up, s, &x_cp[j])
                });
                up = next;
                h_ji
            };
            m[(i - 1, j - 1)] = h_ji;
            m[(j - 1, i - 1)] = h_ji;
            j = above;
        }
    }
}

#[allow(unsafe_code)]
fn parent_held() -> Rigid<ParentLink, World> {
    // SAFETY: the CRBA premise for column i: q̈ = e_i from rest, gravity off, so every
    // body outside body i's subtree (its parent among them) is at rest and unaccelerated
    // relative to the world at this instant.
    unsafe { Rigid::assume() }
}

#[allow(unsafe_code)]
fn composite_from_rest(a: LinkAcceleration<ThisLink>) -> AtRest<LinkAcceleration<ThisLink>> {
    // SAFETY: the CRBA premise for column i: q̈ = e_i from rest, so every twist is zero
    // at this instant, the composite's included.
    unsafe { AtRest::assume(a) }
}

/// The reaction a column's joint passes to its parent.
pub(crate) type Reaction = Wrench<ParentLink, ParentLink, ThisLink, ParentLink>;

/// A parent's composite grown by one child's (the child with its subtree): moved to
/// the parent by the child's pose and lumped with the frozen-subtree proof. `(RA, A)`
/// are the known zeros of the pose's rotation (as for every step below; [`DENSE`]:
/// none), whose products the fixed-size chain skips.
#[inline]
pub(crate) fn grow_composite<const RA: usize, const A: usize>(
    parent: &LinkInertia,
    child: &LinkInertia,
    child_in_parent: &Pose<ThisLink, ParentLink>,
) -> LinkInertia {
    let grown = lump_sparse::<RA, A, _, _>(
        &relabel(parent),
        child,
        child_in_parent,
        frozen_subtree_rigidity(),
    );
    relabel(&grown)
}

/// The diagonal entry of a column, `H_ii = S_iᵀ·I^c_i·S_i`, and the reaction joint `i`
/// passes up: the composite, from rest, accelerating at `q̈_i = 1`. `REVOLUTE`
/// (`S = (a, 0)`, as in [`forward_step_of`](super::rnea::forward_step_of)) takes the
/// resultant as `(I_o·a, −h × a)` and the revolute backward step, without the products
/// of the zero half; the results are the general arithmetic's (up to the sign of a
/// zero).
#[inline]
pub(crate) fn column_head<const REVOLUTE: bool, const RA: usize, const A: usize>(
    composite: &LinkInertia,
    s: &JointTwist,
    child_in_parent: &Pose<ThisLink, ParentLink>,
) -> (f64, Reaction) {
    if REVOLUTE {
        debug_assert!(is_revolute(s));
        // From rest, with the parent held, as below: I·S about the link origin.
        let (i, axis) = (composite.as_coords(), s.as_coords().angular);
        let (moment, force) = if RA == DENSE {
            (i.rotational * axis, -i.first_moment.cross(&axis))
        } else {
            // About ±e_A ([`axis_dot`]): I_o's column A, and h × a's two terms in a_A.
            debug_assert!((0..3).all(|k| k == A || axis[k] == 0.0));
            let (h, b, c) = (&i.first_moment, (A + 1) % 3, (A + 2) % 3);
            let mut h_cross_a = Vector3::zeros();
            h_cross_a[b] = h[c] * axis[A];
            h_cross_a[c] = -(h[b] * axis[A]);
            (i.rotational.column(A) * axis[A], -h_cross_a)
        };
        let f: NetWrench<ThisLink, ThisLink, ThisLink> =
            Wrench::assume_from_raw(ForceCoords { moment, force });
        return backward_step_of::<true, RA, A, _, _>(
            &f,
            &PartialWrench::zero(),
            s,
            child_in_parent,
        );
    }
    // From rest, with the parent held: the composite's acceleration relative to the
    // world is its joint's, S·1, and its resultant I·S.
    let a: LinkAcceleration<ThisLink> = s.acceleration(1.0).rebase_rigid(&parent_held());
    let f: NetWrench<ThisLink, ThisLink, ThisLink> =
        composite.newton_euler_at_rest(&composite_from_rest(a));
    backward_step_of::<false, RA, A, _, _>(&f, &PartialWrench::zero(), s, child_in_parent)
}

/// An entry above the diagonal, `H_ji`, at an ancestor `j` of the column's body, and
/// the reaction `j` passes on: body `j` is at rest and unaccelerated, so its resultant
/// is zero and the only other wrench on it is the reaction carried up from below.
#[inline]
pub(crate) fn carry_up<const REVOLUTE: bool, const RA: usize, const A: usize>(
    up: &Reaction,
    s: &JointTwist,
    child_in_parent: &Pose<ThisLink, ParentLink>,
) -> (f64, Reaction) {
    // What the child below exerts on body j, at j's origin in j's axes. Body j is at
    // rest and unaccelerated, so its resultant is zero: its parent exerts the opposite
    // through the joint (τ_j = Sᵀ·(−from_child)), and j passes from_child on to its
    // parent unchanged. What `backward_step` gives with a zero resultant, without its
    // subtraction from zero and double negation.
    let from_child: Wrench<ThisLink, ThisLink, ChildLink, ThisLink> = relabel(up);
    (
        ancestor_entry::<REVOLUTE, RA, A>(up, s),
        passed_on(&from_child).transform_by_sparse::<RA, A, _>(child_in_parent),
    )
}

/// [`carry_up`]'s entry alone, `H_ji = Sᵀ·(−from_child)`: what the topmost ancestor
/// (whose reaction on the fixed root nothing reads) needs. `REVOLUTE` (`S = (a, 0)`)
/// pairs only the moment, `−a·n`.
#[inline]
pub(crate) fn ancestor_entry<const REVOLUTE: bool, const RA: usize, const A: usize>(
    up: &Reaction,
    s: &JointTwist,
) -> f64 {
    let from_child: Wrench<ThisLink, ThisLink, ChildLink, ThisLink> = relabel(up);
    if REVOLUTE {
        debug_assert!(is_revolute(s));
        -axis_dot::<RA, A>(&s.as_coords().angular, &from_child.as_coords().moment)
    } else {
        -s.dot(&from_child)
    }
}

/// A wrench a body at rest with zero resultant receives from its child, read as the
/// wrench it exerts on its parent: the same coordinates, at the same point, in the
/// same axes (Newton's third law at both joints of a body that transmits it).
fn passed_on(
    from_child: &Wrench<ThisLink, ThisLink, ChildLink, ThisLink>,
) -> Wrench<ThisLink, ParentLink, ThisLink, ThisLink> {
    Wrench::assume_from_raw(*from_child.as_coords())
}
