//! The two physical facts the compiler cannot check, asserted with `unsafe`:
//! a body is an inertial reference ([`Inertial`](super::Inertial), declared `unsafe
//! inertial body`), and two bodies are rigidly attached ([`Rigid`]). This module allows `unsafe` code for
//! them and for the declaration of [`World`]; nothing in it touches memory. `unsafe`
//! marks these as the places where a frame-of-reference bug would be asserted away,
//! so they are easy to find and review.
#![allow(unsafe_code)]

use core::fmt;
use core::marker::PhantomData;

use super::rules::T6Chain;
use super::tags::{Body, BodyId, Marker, decl};

/// The world: an inertial body, and the frame (origin, axes) fixed to it.
///
/// `World` is at once a [`Point`](super::Point) (the world origin), a
/// [`Basis`](super::Basis) (the world axes), a [`Body`] and a [`Frame`](super::Frame), so `Twist<Tcp, Link7, World, World>` reads "the twist
/// of Link7 relative to the world, at the TCP, in world coordinates". Its runtime name
/// `"world"` is reserved for it (G4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct World;

impl Marker for World {
    const NAME: &'static str = decl::RESERVED;
}
// SAFETY: the world's declaration: the reserved name is its own.
unsafe impl decl::Declared for World {
    type Kind = decl::WorldDeclaration;
}
impl decl::PointDecl for World {}
impl decl::BasisDecl for World {}
impl decl::BodyDecl for World {
    // The world is the inertial reference by definition.
    type Motion = decl::InertialReference;
}
impl super::tags::Inertial for World {}
impl decl::FrameDecl for World {
    type Origin = World;
    type Axes = World;
    type Body = World;
}

/// A proof that body `A` is rigidly attached to body `B` (no relative motion).
///
/// Relabelling the reference body of a twist or acceleration (`rebase_rigid`, T6) or
/// lumping an inertia into another body (I2) is only valid between rigidly attached
/// bodies. A `Rigid` comes from a fixed joint, from [`Rigid::same_body`], or from the
/// `unsafe` assertion [`Rigid::assume`].
///
/// ```
/// use semdyn::semantics::Rigid;
/// semdyn::tags! { body Flange; body Tool; body Camera; }
/// // SAFETY: the tool is bolted to the flange in this set-up.
/// let tool_on_flange: Rigid<Tool, Flange> = unsafe { Rigid::assume() };
/// // SAFETY: so is the camera.
/// let camera_on_flange: Rigid<Camera, Flange> = unsafe { Rigid::assume() };
/// let tool_on_camera: Rigid<Tool, Camera> = tool_on_flange.then(camera_on_flange.flip());
/// # let _ = tool_on_camera;
/// ```
pub struct Rigid<A: Body, B: Body> {
    _bodies: PhantomData<fn() -> (A, B)>,
}

impl<A: Body, B: Body> Rigid<A, B> {
    /// Asserts that `A` is rigidly attached to `B`.
    ///
    /// # Safety
    ///
    /// The caller asserts that there is no relative motion between `A` and `B`.
    /// Not a memory-safety contract, but a wrong assertion makes every relabelled
    /// twist, acceleration and lumped inertia silently wrong.
    pub const unsafe fn assume() -> Self {
        Rigid {
            _bodies: PhantomData,
        }
    }

    /// The same proof read the other way: `B` is rigidly attached to `A`.
    pub const fn flip(self) -> Rigid<B, A> {
        Rigid {
            _bodies: PhantomData,
        }
    }

    /// Chains the proofs: `A` fixed to `B` and `B` fixed to `C` give `A` fixed to `C` (T6).
    pub fn then<B2: Body, C: Body>(self, _next: Rigid<B2, C>) -> Rigid<A, C>
    where
        B2: T6Chain<B>,
    {
        Rigid {
            _bodies: PhantomData,
        }
    }

    /// The runtime tags of the two bodies.
    pub const fn bodies(self) -> (BodyId, BodyId) {
        (A::TAG, B::TAG)
    }
}

impl<A: Body, B: Body> Rigid<A, B> {
    /// Every body is rigidly attached to itself (T6: only `Rigid<A, A>`; two bodies
    /// are proven rigid by the model or asserted with [`assume`](Self::assume)).
    pub const fn same_body() -> Self
    where
        B: T6SameBody<A>,
    {
        Rigid {
            _bodies: PhantomData,
        }
    }
}

/// `B: T6SameBody<A>`: `B` is `A` (T6). One implementation, so that the tags of
/// `Rigid::same_body()` are inferred from either body.
#[diagnostic::on_unimplemented(
    message = "T6: Rigid::same_body is the proof that a body is fixed to itself: `{Self}` is not `{A}`",
    label = "another body than `{A}`",
    note = "two bodies are rigid only by a fixed joint of the model (its proof) or by the unsafe assertion Rigid::assume()"
)]
pub trait T6SameBody<A>: same_body::Sealed {}

impl<A: Body> T6SameBody<A> for A {}

mod same_body {
    pub trait Sealed {}
    impl<A: super::Body> Sealed for A {}
}

/// `Default` (G2): a rigidity proof is never a default.
impl<A: Body, B: Body> Default for Rigid<A, B>
where
    Self: super::refusal::G2Default,
{
    fn default() -> Self {
        <Self as super::refusal::G2Default>::refused()
    }
}

impl<A: Body, B: Body> Clone for Rigid<A, B> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<A: Body, B: Body> Copy for Rigid<A, B> {}

impl<A: Body, B: Body> fmt::Debug for Rigid<A, B> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Rigid({}, {})", A::NAME, B::NAME)
    }
}
