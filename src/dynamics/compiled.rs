//! A dynamics view compiled for the recursions of the runtime engine: per body its
//! parent, its joint typed between the two roles of the loops, its inertia, the known
//! zeros of its joint rotation; and whether every joint takes the revolute steps.
//! What [`TypedEngine`](super::TypedEngine) keeps from its model, read by the loops
//! of [`rnea`](super::rnea), [`crba`](super::crba) and
//! [`kinematics`](super::kinematics) on a [`Workspace`](super::Workspace).

use nalgebra::Vector3;

use super::joints::{JointZero, TypedJoint, is_revolute, link_inertia};
use super::lane::WIDTH;
use crate::model::roles::{LinkInertia, ParentLink, ThisLink};
use crate::model::{BodyIndex, Coupling, DynamicsView};
use crate::semantics::Pose;
use crate::semantics::trig::sin_cos_each;

/// A joint in the runtime loops' roles: its zero fixed to [`ParentLink`], its child
/// [`ThisLink`] (the joint a [`FixedChain`](super::FixedChain) stores, too).
pub(crate) type LoopJoint = TypedJoint<JointZero, ParentLink, ThisLink>;

/// The compiled view: see the [module docs](self). Bodies are indexed as in the view
/// (0 the fixed root); joint `k` is body `k + 1`'s.
#[derive(Clone, Debug)]
pub(crate) struct CompiledTree {
    /// The parent body of each body (the root's is 0, never read).
    pub(crate) parent: Vec<BodyIndex>,
    /// Joint `k`, body `k + 1`'s.
    pub(crate) joints: Vec<LoopJoint>,
    /// Each body's inertia about its origin in its axes (the root's included).
    pub(crate) inertia: Vec<LinkInertia>,
    /// The known zeros `(RA, A)` of joint `k`'s rotation at every `q`
    /// ([`TypedJoint::rotation_zeros`]).
    pub(crate) zeros: Vec<(usize, usize)>,
    /// Every joint's motion subspace has no linear part: the revolute steps.
    pub(crate) revolute: bool,
    /// Joint `k`'s motion subspace has no linear part: where not every joint's has
    /// (a tree with a prismatic finger), the loops take the revolute steps joint by
    /// joint ([`CompiledTree::revolute_at`]).
    pub(crate) revolute_joint: Vec<bool>,
    /// Gravity in the root body's axes.
    pub(crate) gravity: Vector3<f64>,
    /// Joint `k`'s ancestors, nearest first: `ancestry[path[k].0..path[k].1]`
    /// ([`CompiledTree::ancestors`]).
    ancestry: Vec<usize>,
    /// Where each joint's ancestors are in `ancestry`.
    path: Vec<(usize, usize)>,
    /// `[dof − 1, …, 1, 0]`: a dense matrix's ancestors ([`ltl::chain_ancestors`]).
    ///
    /// [`ltl::chain_ancestors`]: super::ltl::chain_ancestors
    pub(crate) descending: Vec<usize>,
    /// How the joints follow the coordinates, when some joint is a mimic (`None`:
    /// every joint is its own coordinate, and the loops read `q` as it is).
    pub(crate) coupling: Option<Coupling>,
}

impl CompiledTree {
    /// The view compiled.
    pub(crate) fn new(view: &DynamicsView) -> CompiledTree {
        let bodies = view.bodies();
        let joints: Vec<LoopJoint> = bodies[1..].iter().map(LoopJoint::of_body).collect();
        let (mut ancestry, mut path) = (Vec::new(), Vec::new());
        for b in &bodies[1..] {
            let start = ancestry.len();
            let mut up = b.parent.unwrap_or(0);
            while up != 0 {
                ancestry.push(up - 1);
                up = bodies[up].parent.unwrap_or(0);
            }
            path.push((start, ancestry.len()));
        }
        CompiledTree {
            ancestry,
            path,
            descending: (0..view.dof()).rev().collect(),
            parent: bodies.iter().map(|b| b.parent.unwrap_or(0)).collect(),
            revolute: joints.iter().all(|j| is_revolute(&j.s)),
            revolute_joint: joints.iter().map(|j| is_revolute(&j.s)).collect(),
            zeros: joints.iter().map(LoopJoint::rotation_zeros).collect(),
            joints,
            inertia: bodies.iter().map(link_inertia::<ThisLink>).collect(),
            gravity: view.gravity,
            coupling: (!view.coupling().is_identity()).then(|| view.coupling().clone()),
        }
    }

    /// Whether joint `k` takes the revolute steps, in a loop compiled for
    /// `REVOLUTE` (every joint revolute) or not (each joint looked up).
    #[inline(always)]
    pub(crate) fn revolute_at<const REVOLUTE: bool>(&self, k: usize) -> bool {
        REVOLUTE || self.revolute_joint[k]
    }

    /// Bodies, the root included.
    #[inline]
    pub(crate) fn bodies(&self) -> usize {
        self.parent.len()
    }

    /// Movable joints (mimic joints included): the length of the loops' joint
    /// vectors.
    #[inline]
    pub(crate) fn joint_count(&self) -> usize {
        self.joints.len()
    }

    /// Degrees of freedom: the coordinates of `q`.
    #[inline]
    pub(crate) fn dof(&self) -> usize {
        match &self.coupling {
            None => self.joints.len(),
            Some(c) => c.dof(),
        }
    }

    /// The joints on the path from joint `k`'s body to the root, nearest first: the
    /// tree's order on joints, which the factor of `M` follows.
    #[inline(always)]
    pub(crate) fn ancestors(&self, k: usize) -> &[usize] {
        let (start, end) = self.path[k];
        &self.ancestry[start..end]
    }

    /// Every body's pose in its parent at `q`, into `x_cp` (body 0, the root, keeps
    /// the identity the workspace was made with).
    #[inline]
    pub(crate) fn poses(&self, x_cp: &mut [Pose<ThisLink, ParentLink>], q: &[f64]) {
        // The sines and cosines four joints at a time, side by side in vector
        // registers (one at a time, each pose's were a tenth of `g(q)`).
        let mut k = 0;
        for (x, j) in x_cp[1..].chunks_mut(WIDTH).zip(self.joints.chunks(WIDTH)) {
            let group: [f64; WIDTH] =
                core::array::from_fn(|l| q.get(k + l).copied().unwrap_or(0.0));
            let (sin, cos) = sin_cos_each(&group);
            for (l, (x, j)) in x.iter_mut().zip(j).enumerate() {
                *x = j.child_in_parent_sin_cos(group[l], sin[l], cos[l]);
            }
            k += WIDTH;
        }
    }
}
