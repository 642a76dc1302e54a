//! Fixed-size fast paths: the typed RNEA, `g(q)`, `M(q)` (CRBA) and forward dynamics
//! for a serial chain whose number of joints is known at compile time,
//! [`FixedChain<N>`].
//!
//! Why: [`TypedEngine`](super::TypedEngine) walks a tree known only at runtime: its
//! per-body values live in a [`Workspace`](super::Workspace) of `Vec`s and every step
//! looks up its body's parent. A chain of `N` joints known at compile time needs
//! neither: `FixedChain<N>` stores its joints and inertias in arrays of `N` typed
//! values, works on `[f64; N]`, keeps its per-joint values on the stack, and the
//! compiler unrolls the recursion.
//!
//! It is the runtime engine's algorithm specialised, not a second one: every joint is
//! one [`forward_step`](super::rnea::forward_step) and one
//! [`backward_step`](super::rnea::backward_step) (the revolute arithmetic when every
//! joint's subspace has no linear part, `S = (a, 0)`, as the runtime engine takes it),
//! gravity enters through [`gravity_as_base_acceleration`], `g(q)` is the RNEA at rest
//! ([`forward_step_at_rest`](super::rnea::forward_step_at_rest)), `M(q)` is the
//! runtime CRBA's steps ([`crba`](super::crba)'s `grow_composite`, `column_head`,
//! `carry_up`, each compiled for its joint rotation's known zeros,
//! [`coords::known_zero`](crate::semantics::coords::known_zero)) in one sweep from the
//! tip in, and forward dynamics is `M(q)`, the RNEA's bias and `M`'s `LᵀL` factor of the
//! tree's sparsity (the runtime engine's), dense for a chain. Values change role between the two ends
//! of a joint at one audited place, the crate's `relabel` (as in the runtime loops),
//! so the results are those of `TypedEngine` (the tests compare them on random
//! states, to the bit). The construction checks what the const generic cannot: that
//! the view is a serial chain (body `i` hangs from body `i − 1`) with exactly `N`
//! degrees of freedom ([`ChainError`]).
//!
//! For a robot whose links are all known, [`youbot::chain`](crate::youbot::chain) goes
//! one step further: a marker per link, so every step of the recursion is checked by
//! the compiler.
//!
//! ```
//! use semdyn::dynamics::fixed::FixedChain;
//! use semdyn::dynamics::ChainError;
//! use semdyn::dynamics::{DynamicsEngine, JointSlice, TypedEngine};
//!
//! let model = semdyn::formats::read(concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store.urdf").as_ref(), None)?;
//! let chain = FixedChain::<5>::new(&model)?;
//! let (q, qd, qdd) = ([0.1, 0.6, -0.9, 0.5, 1.0], [0.3; 5], [-0.2; 5]);
//! let tau: [f64; 5] = chain.inverse_dynamics(&q, &qd, &qdd)?;
//! // The same numbers as the runtime engine.
//! let runtime = TypedEngine::new(&model).inverse_dynamics(
//!     JointSlice::positions(&q),
//!     JointSlice::velocities(&qd),
//!     JointSlice::accelerations(&qdd),
//! )?;
//! assert_eq!(tau.as_slice(), runtime.as_slice());
//! // The length is part of the type: a 7-joint chain is refused when it is built.
//! assert_eq!(
//!     FixedChain::<7>::new(&model).unwrap_err(),
//!     ChainError::Dof { expected: 7, found: 5 }
//! );
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use nalgebra::Vector3;

use super::batch::{BatchJoint, BodyLanes};
use super::compiled::LoopJoint;
use super::crba::{Reaction, ancestor_entry, carry_up, column_head, grow_composite};
use super::engine::check_state;
use super::error::{BatchError, ChainError, StateError};
use super::joints::{
    LinkAcceleration, LinkTwist, at_rest, is_revolute, link_inertia, relabel, root_fixed,
    root_gravity, with_known_zeros,
};
use super::rnea::{
    backward_step_of, forward_step_at_rest_of, forward_step_of, gravity_as_base_acceleration,
    gravity_as_base_acceleration_at_rest, root_joint_torque,
};
use crate::model::roles::{LinkInertia, ParentLink, ThisLink};
use crate::model::{DynamicsView, Model};
use crate::semantics::coords::DENSE;
use crate::semantics::{AtRest, ForceCoords, NetWrench, PartialWrench, Pose, Wrench};

/// Checks that `view` is a serial chain with `n` degrees of freedom; `model`, when
/// given, names the offending joint.
pub(crate) fn check_serial(
    view: &DynamicsView,
    model: Option<&Model>,
    n: usize,
) -> Result<(), ChainError> {
    let bodies = view.bodies();
    for (i, b) in bodies.iter().enumerate().skip(1) {
        let p = b.parent.unwrap_or(0);
        if p != i - 1 {
            let joint = model
                .zip(b.joint)
                .and_then(|(m, j)| m.joints().get(j).map(|j| j.name.clone()));
            return Err(ChainError::NotSerial {
                body: i,
                joint,
                link: b.name.clone(),
                parent: bodies[p].name.clone(),
                previous: bodies[i - 1].name.clone(),
            });
        }
    }
    if let Some(k) = view
        .coupling()
        .coordinates()
        .iter()
        .enumerate()
        .position(|(k, c)| c.index != k)
    {
        return Err(ChainError::Mimic {
            body: k + 1,
            link: bodies[k + 1].name.clone(),
        });
    }
    if view.dof() != n {
        return Err(ChainError::Dof {
            expected: n,
            found: view.dof(),
        });
    }
    Ok(())
}

/// A joint of the chain: the runtime engine's, in the same roles.
type ChainJoint = LoopJoint;

/// The typed RNEA of a serial chain of `N` movable joints (fixed joints merged),
/// without heap allocation: see the [module docs](self).
///
/// `q`, `q̇`, `q̈` and `τ` are in the order of the chain (the
/// [`DynamicsView`]'s bodies `1..=N`), in the units of
/// [`DynamicsEngine`](super::DynamicsEngine); gravity is the model's.
#[derive(Clone, Debug)]
pub struct FixedChain<const N: usize> {
    /// Joint `i` (between bodies `i` and `i + 1` of the view).
    joints: [ChainJoint; N],
    /// The inertia of body `i + 1` about its origin, in its axes.
    inertia: [LinkInertia; N],
    /// Gravity in the root body's axes.
    gravity: Vector3<f64>,
    /// Every joint's motion subspace has no linear part (`S = (a, 0)`, revolute
    /// joints about axes through the child origins): the RNEA takes the revolute steps.
    revolute: bool,
    /// The known zeros of each joint's rotation at every `q`, `(RA, A)` of the sparse
    /// kernels ([`TypedJoint::rotation_zeros`]): the CRBA skips their products.
    zeros: [(usize, usize); N],
    /// The joints in their joint frames, for the batch RNEA ([`batch`](super::batch)).
    batch: [BatchJoint; N],
}

impl<const N: usize> FixedChain<N> {
    /// The number of degrees of freedom, `N`.
    pub const DOF: usize = N;

    /// The chain of `model`, fixed joints merged ([`DynamicsView::new`]); errors name
    /// the offending joint.
    pub fn new(model: &Model) -> Result<FixedChain<N>, ChainError> {
        let view = DynamicsView::new(model);
        check_serial(&view, Some(model), N)?;
        Ok(FixedChain::build(&view))
    }

    /// The chain of a dynamics view: a serial chain of `N` bodies after the root.
    pub fn from_view(view: &DynamicsView) -> Result<FixedChain<N>, ChainError> {
        check_serial(view, None, N)?;
        Ok(FixedChain::build(view))
    }

    fn build(view: &DynamicsView) -> FixedChain<N> {
        let bodies = &view.bodies()[1..];
        let joints: [ChainJoint; N] = core::array::from_fn(|i| ChainJoint::of_body(&bodies[i]));
        FixedChain {
            revolute: joints.iter().all(|j| is_revolute(&j.s)),
            zeros: core::array::from_fn(|i| joints[i].rotation_zeros()),
            joints,
            inertia: core::array::from_fn(|i| link_inertia::<ThisLink>(&bodies[i])),
            gravity: view.gravity,
            batch: {
                // A serial chain has no mimic joint (`check_serial`), so it compiles.
                let compiled = super::batch::compile(view).unwrap_or_default();
                core::array::from_fn(|i| compiled[i])
            },
        }
    }

    /// Gravity in the root body's axes, as the chain uses it.
    pub fn gravity_vector(&self) -> &Vector3<f64> {
        &self.gravity
    }

    /// Inverse dynamics `τ = M(q)·q̈ + C(q, q̇)·q̇ + g(q)` (no external wrenches).
    /// A NaN or infinite input is [`StateError::NonFinite`] (the first one found,
    /// `q` before `q̇` before `q̈`).
    #[inline]
    pub fn inverse_dynamics(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        qdd: &[f64; N],
    ) -> Result<[f64; N], StateError> {
        check_state(N, &[q, qd, qdd])?;
        Ok(self.rnea(q, qd, qdd, &self.gravity))
    }

    /// The gravity torques `g(q)`: the RNEA at rest. With every twist zero the
    /// forward pass only carries the base's `−g` out ([`forward_step_at_rest`](super::rnea::forward_step_at_rest)) and
    /// each body's resultant is `I·a` ([`Inertia::newton_euler_at_rest`]); the
    /// backward pass is the RNEA's. The same torques as the full recursion with zero
    /// rates, at about half its products.
    ///
    /// [`Inertia::newton_euler_at_rest`]: crate::semantics::Inertia::newton_euler_at_rest
    pub fn gravity(&self, q: &[f64; N]) -> Result<[f64; N], StateError> {
        check_state(N, &[q])?;
        let x_cp = self.poses(q);
        let mut a_p: AtRest<LinkAcceleration<ThisLink>> =
            gravity_as_base_acceleration_at_rest(&root_gravity(&self.gravity), &root_fixed());
        let mut a: [AtRest<LinkAcceleration<ThisLink>>; N] = [a_p; N];
        for i in 0..N {
            a_p = forward_step_at_rest_of(&x_cp[i], &relabel(&a_p));
            a[i] = a_p;
        }
        Ok(self.backward(&x_cp, |i| self.inertia[i].newton_euler_at_rest(&a[i])))
    }

    /// The backward pass from the tip: `net(i)` is body `i`'s Newton-Euler resultant;
    /// each joint's torque and the reaction it passes to its parent, one
    /// [`backward_step`] per joint.
    #[inline]
    fn backward(
        &self,
        x_cp: &[Pose<ThisLink, ParentLink>; N],
        net: impl Fn(usize) -> NetWrench<ThisLink, ThisLink, ThisLink>,
    ) -> [f64; N] {
        let mut children: PartialWrench<ThisLink, ThisLink, ThisLink> = Wrench::zero();
        let mut tau = [0.0; N];
        for i in (0..N).rev() {
            let (t, on_parent) = backward_step_of::<false, DENSE, DENSE, _, _>(
                &net(i),
                &children,
                &self.joints[i].s,
                &x_cp[i],
            );
            tau[i] = t;
            // The parent's only child (F1 with one term).
            children = relabel(&on_parent).into_partial();
        }
        tau
    }

    /// The Coriolis and centrifugal torques `C(q, q̇)·q̇`: RNEA with `q̈ = 0` and
    /// gravity off.
    pub fn coriolis(&self, q: &[f64; N], qd: &[f64; N]) -> Result<[f64; N], StateError> {
        check_state(N, &[q, qd])?;
        Ok(self.rnea(q, qd, &[0.0; N], &Vector3::zeros()))
    }

    /// The joint-space mass matrix `M(q)`, row `i` and column `j` at `[i][j]`: the
    /// composite-rigid-body algorithm of [`crba`](super::crba), its steps shared
    /// (the composite grown by one body, each column's head, the entries above it
    /// carried up the chain), in one sweep from the tip in: at each joint the columns
    /// below cross it, its own column starts, and the composite grows, so the
    /// independent chains overlap.
    pub fn mass_matrix(&self, q: &[f64; N]) -> Result<[[f64; N]; N], StateError> {
        check_state(N, &[q])?;
        Ok(self.crba(q))
    }

    /// Forward dynamics `q̈ = M(q)⁻¹·(τ − C(q, q̇)·q̇ − g(q))`: `M` by the CRBA, the
    /// bias by the RNEA at `q̈ = 0` (the joint poses computed once for both), and a
    /// solve with its `LᵀL` factor (the runtime engine's). `M` is positive definite when every moving subtree has mass;
    /// otherwise `q̈` is not finite and the error names the first such joint, as the
    /// runtime engine's ABA does.
    pub fn forward_dynamics(
        &self,
        q: &[f64; N],
        qd: &[f64; N],
        tau: &[f64; N],
    ) -> Result<[f64; N], StateError> {
        check_state(N, &[q, qd, tau])?;
        let x_cp = self.poses(q);
        // The bias's forward pass runs from the root out and the CRBA's sweep from the
        // tip in: chains of dependent steps that share nothing but the poses, so each
        // forward step is issued beside one sweep step for the processor to overlap.
        // (Composites grown beside the forward pass took FD 795 → 730 / 525 → 476 ns,
        // panda7 / youbot5; with the sweep it stays there, 717 / 478, while `M` alone
        // gained 16 %.)
        let Some(tip) = self.inertia.last() else {
            return Ok([0.0; N]); // no joint: nothing to accelerate
        };
        let mut sweep = CrbaSweep::new(tip);
        let revolute = self.revolute;
        let [bias] = self.rnea_lanes_beside::<1>([&x_cp], [qd], [&[0.0; N]], &self.gravity, |i| {
            if revolute {
                sweep.step::<true>(self, &x_cp[N - 1 - i], N - 1 - i);
            } else {
                sweep.step::<false>(self, &x_cp[N - 1 - i], N - 1 - i);
            }
        });
        let mut qdd: [f64; N] = core::array::from_fn(|i| tau[i] - bias[i]);
        // The factor of the tree's sparsity (`ltl`, the runtime engine's), which for a chain
        // is dense: the one the runtime engine takes.
        let descending: [usize; N] = core::array::from_fn(|i| N - 1 - i);
        let chain = |k: usize| super::ltl::chain_ancestors(&descending, k);
        super::ltl::factor_and_solve(&mut sweep.m, &mut qdd, N, chain)?;
        Ok(qdd)
    }

    /// Every joint's child pose in its parent at `q`.
    #[inline]
    fn poses(&self, q: &[f64; N]) -> [Pose<ThisLink, ParentLink>; N] {
        // Filled in place: built by `core::array::from_fn` the array was copied once
        // more through `memcpy` (7 % of `M`'s samples; M 285 → 266 / 205 → 173 ns,
        // panda7 / youbot5). It starts as the chain at its zero, every entry
        // overwritten.
        let mut x_cp = core::array::from_fn(|i| self.joints[i].child_at_zero());
        for (i, x) in x_cp.iter_mut().enumerate() {
            *x = self.joints[i].child_in_parent(q[i]);
        }
        x_cp
    }

    /// The CRBA on the chain, one [`CrbaSweep`] step per joint from the tip in. (All
    /// composites first, then each column from its head up, measured 447 / 288 ns on
    /// panda7 / youbot5; the sweep, which overlaps the composites' chain with the
    /// columns', 377 / 252.)
    fn crba(&self, q: &[f64; N]) -> [[f64; N]; N] {
        let Some(tip) = self.inertia.last() else {
            return [[0.0; N]; N]; // no joint: M is 0 × 0
        };
        let x_cp = self.poses(q);
        let mut sweep = CrbaSweep::new(tip);
        if self.revolute {
            for k in (0..N).rev() {
                sweep.step::<true>(self, &x_cp[k], k);
            }
        } else {
            for k in (0..N).rev() {
                sweep.step::<false>(self, &x_cp[k], k);
            }
        }
        sweep.m
    }

    /// The recursion: out from the fixed root (at rest, accelerating at `−g`), one
    /// [`forward_step`](super::rnea::forward_step) per joint; back in, one
    /// Newton-Euler and one [`backward_step`] per joint. The two `relabel`s are where a body's values,
    /// computed as [`ThisLink`], are read by the next joint as its [`ParentLink`]
    /// (forward) or as the reaction of its child (backward).
    #[inline]
    fn rnea(&self, q: &[f64; N], qd: &[f64; N], qdd: &[f64; N], g: &Vector3<f64>) -> [f64; N] {
        self.rnea_at(&self.poses(q), qd, qdd, g)
    }

    /// Inverse dynamics for a batch of states, `tau[k] = τ(q[k], q̇[k], q̈[k])`: the
    /// states go through the recursion four at a time, each value of the four in one
    /// SIMD register (structure of arrays, the crate-internal `batch`; AVX2 and FMA where
    /// the processor has them, chosen at run time). Each state's torques are those of
    /// [`inverse_dynamics`](Self::inverse_dynamics) to rounding (the lanes compute in
    /// each joint's frame, with fused multiply-adds). Every state is checked before
    /// anything is computed, and nothing is allocated.
    ///
    /// ```
    /// use semdyn::dynamics::fixed::FixedChain;
    /// let store = concat!(env!("CARGO_MANIFEST_DIR"), "/models/youbot/store.urdf");
    /// let chain = FixedChain::<5>::new(&semdyn::formats::read(store.as_ref(), None)?)?;
    /// let q: Vec<[f64; 5]> = (0..10).map(|k| [0.1 * k as f64; 5]).collect();
    /// let (qd, qdd) = (vec![[0.2; 5]; 10], vec![[-0.3; 5]; 10]);
    /// let mut tau = vec![[0.0; 5]; 10];
    /// chain.inverse_dynamics_batch(&q, &qd, &qdd, &mut tau)?;
    /// let one = chain.inverse_dynamics(&q[7], &qd[7], &qdd[7])?;
    /// for (a, b) in tau[7].iter().zip(one) {
    ///     assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0));
    /// }
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    ///
    /// # Errors
    /// [`BatchError::Lengths`] if the four slices differ in length;
    /// [`BatchError::State`] naming the first state with a NaN or infinite value.
    pub fn inverse_dynamics_batch(
        &self,
        q: &[[f64; N]],
        qd: &[[f64; N]],
        qdd: &[[f64; N]],
        tau: &mut [[f64; N]],
    ) -> Result<(), BatchError> {
        if qd.len() != q.len() || qdd.len() != q.len() || tau.len() != q.len() {
            return Err(BatchError::Lengths {
                q: q.len(),
                qd: qd.len(),
                qdd: qdd.len(),
                tau: tau.len(),
            });
        }
        let (q, qd, qdd) = (q.as_flattened(), qd.as_flattened(), qdd.as_flattened());
        let tau = tau.as_flattened_mut();
        let _states = super::batch::check_batch(N, q, qd, qdd, tau)?;
        let mut scratch = [BodyLanes::ZERO; N];
        let states = super::batch::States { q, qd, qdd };
        super::batch::inverse_dynamics(&self.batch, &self.gravity, &mut scratch, states, tau);
        Ok(())
    }

    /// The RNEA for `L` states side by side, each with its joint poses given: the
    /// forward and backward steps joint by joint, every state's step in turn. One
    /// state is `L = 1` ([`rnea_at`](Self::rnea_at)).
    #[inline(always)]
    fn rnea_lanes<const L: usize>(
        &self,
        x_cp: [&[Pose<ThisLink, ParentLink>; N]; L],
        qd: [&[f64; N]; L],
        qdd: [&[f64; N]; L],
        g: &Vector3<f64>,
    ) -> [[f64; N]; L] {
        self.rnea_lanes_beside(x_cp, qd, qdd, g, |_| {})
    }

    /// [`rnea_lanes`](Self::rnea_lanes) with other work issued beside the forward
    /// pass: `beside(i)` runs after every state's forward step at joint `i`. The
    /// recursion's results do not depend on it.
    #[inline(always)]
    fn rnea_lanes_beside<const L: usize>(
        &self,
        x_cp: [&[Pose<ThisLink, ParentLink>; N]; L],
        qd: [&[f64; N]; L],
        qdd: [&[f64; N]; L],
        g: &Vector3<f64>,
        beside: impl FnMut(usize),
    ) -> [[f64; N]; L] {
        // One branch per call, on a flag fixed when the chain was built: each arm is
        // the whole recursion, compiled with its joint steps.
        if self.revolute {
            self.rnea_lanes_of::<L, true>(x_cp, qd, qdd, g, beside)
        } else {
            self.rnea_lanes_of::<L, false>(x_cp, qd, qdd, g, beside)
        }
    }

    /// [`rnea_lanes_beside`](Self::rnea_lanes_beside) with the joint steps chosen at
    /// compile time: `REVOLUTE` takes the steps for `S = (a, 0)`
    /// ([`forward_step_of`]), whose results are the general steps'.
    #[inline(always)]
    fn rnea_lanes_of<const L: usize, const REVOLUTE: bool>(
        &self,
        x_cp: [&[Pose<ThisLink, ParentLink>; N]; L],
        qd: [&[f64; N]; L],
        qdd: [&[f64; N]; L],
        g: &Vector3<f64>,
        mut beside: impl FnMut(usize),
    ) -> [[f64; N]; L] {
        let (v0, _) = at_rest::<ThisLink>();
        let a0: LinkAcceleration<ThisLink> =
            gravity_as_base_acceleration(&root_gravity(g), &root_fixed());
        let (mut v_p, mut a_p) = ([v0; L], [a0; L]);
        let mut v: [[LinkTwist<ThisLink>; N]; L] = [[v0; N]; L];
        let mut a: [[LinkAcceleration<ThisLink>; N]; L] = [[a0; N]; L];
        for i in 0..N {
            for l in 0..L {
                (v_p[l], a_p[l]) = forward_step_of::<REVOLUTE, _, _>(
                    &x_cp[l][i],
                    &relabel(&v_p[l]),
                    &relabel(&a_p[l]),
                    &self.joints[i].s,
                    qd[l][i],
                    qdd[l][i],
                );
                v[l][i] = v_p[l];
                a[l][i] = a_p[l];
            }
            beside(i);
        }
        let mut children: [PartialWrench<ThisLink, ThisLink, ThisLink>; L] = [Wrench::zero(); L];
        let mut tau = [[0.0; N]; L];
        for i in (1..N).rev() {
            for l in 0..L {
                let net = self.inertia[i].newton_euler(&v[l][i], &a[l][i]);
                let (t, on_parent) = backward_step_of::<REVOLUTE, DENSE, DENSE, _, _>(
                    &net,
                    &children[l],
                    &self.joints[i].s,
                    &x_cp[l][i],
                );
                tau[l][i] = t;
                // The parent's only child (F1 with one term).
                children[l] = relabel(&on_parent).into_partial();
            }
        }
        // Joint 0's reaction on the fixed root is not read: only its torque. (Peeling
        // it measured 2–3 % off the batch and FD, nothing on the single RNEA, and made
        // `g`'s backward pass slower, which keeps the plain loop.) A chain of no joints
        // has no joint 0.
        if N > 0 {
            for l in 0..L {
                let net = self.inertia[0].newton_euler(&v[l][0], &a[l][0]);
                tau[l][0] =
                    root_joint_torque::<REVOLUTE, _, _>(&net, &children[l], &self.joints[0].s);
            }
        }
        tau
    }

    /// [`rnea`](Self::rnea) with the joint poses given.
    #[inline]
    fn rnea_at(
        &self,
        x_cp: &[Pose<ThisLink, ParentLink>; N],
        qd: &[f64; N],
        qdd: &[f64; N],
        g: &Vector3<f64>,
    ) -> [f64; N] {
        let [tau] = self.rnea_lanes::<1>([x_cp], [qd], [qdd], g);
        tau
    }
}

/// The CRBA on a chain as one sweep from the tip in: at joint `k` the columns below
/// cross it, column `k` starts, and the composite grows by one body. The three need
/// only what the step at `k + 1` left, not each other, so the composite's chain of
/// dependent steps and the columns' overlap (and forward dynamics can issue each step
/// beside a step of the bias's forward pass).
struct CrbaSweep<const N: usize> {
    /// The composite of the body at the current joint and everything below it.
    composite: LinkInertia,
    /// Column `i`'s reaction, carried up to the joint before the current one.
    up: [Reaction; N],
    /// `M(q)`, filled as the sweep goes.
    m: [[f64; N]; N],
}

impl<const N: usize> CrbaSweep<N> {
    /// Before the tip: the tip's composite is its own inertia. Every reaction and
    /// entry starts as NaN, "not computed": the sweep writes each before it is read
    /// (an entry missed would show, not pass as zero), and a fill that is not all
    /// zero bytes is stored inline rather than by a call to `memset` (6 % of panda7's
    /// samples: `M` 271 → 255 ns, youbot5 unchanged).
    #[inline(always)]
    fn new(tip: &LinkInertia) -> CrbaSweep<N> {
        CrbaSweep {
            composite: *tip,
            up: [Wrench::assume_from_raw(ForceCoords {
                moment: Vector3::repeat(f64::NAN),
                force: Vector3::repeat(f64::NAN),
            }); N],
            m: [[f64::NAN; N]; N],
        }
    }

    /// The step at joint `k`; the steps run `k = N − 1` down to 0.
    /// `REVOLUTE` takes the steps for `S = (a, 0)` ([`FixedChain`]'s flag), whose
    /// results are the general steps'.
    #[inline(always)]
    fn step<const REVOLUTE: bool>(
        &mut self,
        chain: &FixedChain<N>,
        x: &Pose<ThisLink, ParentLink>,
        k: usize,
    ) {
        // One jump per joint to the step compiled for its rotation's known zeros: the
        // inertia rotation in 40 flops instead of 90, each wrench rotation in 14
        // instead of 30.
        with_known_zeros!(chain.zeros[k], |RA, A| self
            .step_of::<REVOLUTE, RA, A>(chain, x, k))
    }

    /// [`step`](Self::step) for a joint whose rotation has the known zeros `(RA, A)`.
    #[inline]
    fn step_of<const REVOLUTE: bool, const RA: usize, const A: usize>(
        &mut self,
        chain: &FixedChain<N>,
        x: &Pose<ThisLink, ParentLink>,
        k: usize,
    ) {
        let s = &chain.joints[k].s;
        for i in k + 1..N {
            let h_ki = if k == 0 {
                // Joint 0's reaction on the fixed root is not an entry: only its torque.
                ancestor_entry::<REVOLUTE, RA, A>(&self.up[i], s)
            } else {
                let (h_ki, next) = carry_up::<REVOLUTE, RA, A>(&self.up[i], s, x);
                self.up[i] = next;
                h_ki
            };
            self.m[i][k] = h_ki;
            self.m[k][i] = h_ki;
        }
        (self.m[k][k], self.up[k]) = column_head::<REVOLUTE, RA, A>(&self.composite, s, x);
        if k > 0 {
            self.composite = grow_composite::<RA, A>(&chain.inertia[k - 1], &self.composite, x);
        }
    }
}
