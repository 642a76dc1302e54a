//! Static assertions: the operations that must not exist do not, and every typed
//! relation is laid out exactly like its raw storage (zero-cost tags).
#![allow(dead_code)]

use core::mem::{align_of, size_of};
use core::ops::{Add, AddAssign, Mul, Neg, Sub, SubAssign};

use nalgebra::{Rotation3, Vector3};
use semdyn::checked::{DynPose, DynTwist, SemanticError};
use semdyn::semantics::*;

/// Fails to compile if `$ty` implements any of the traits: with an impl, the call
/// `<$ty as Probe<_>>::probe` is ambiguous between the blanket and the bounded impl.
macro_rules! assert_not_impl_any {
    ($ty:ty: $($tr:path),+ $(,)?) => {$(
        const _: fn() = || {
            trait Probe<A> {
                fn probe() {}
            }
            impl<T> Probe<()> for T {}
            struct Implemented;
            impl<T: $tr> Probe<Implemented> for T {}
            let _ = <$ty as Probe<_>>::probe;
        };
    )+};
}

/// Fails to compile unless `$ty` implements every one of the traits.
macro_rules! assert_impl_all {
    ($ty:ty: $($tr:path),+ $(,)?) => {
        const _: fn() = || {
            fn check<T: $($tr +)+>() {}
            check::<$ty>();
        };
    };
}

semdyn::tags! { point P; body B; basis F; link L; }

// Poses and orientations are group elements: no superposition, no negation (X2, O2).
assert_not_impl_any!(Pose<L, World>: Add, Sub, Neg, AddAssign, Mul<f64>);
assert_not_impl_any!(Orientation<F, World>: Add, Sub, Neg, Mul<f64>);
// Positions chain with compose; `+` between them is the classic mistake (P2).
assert_not_impl_any!(Position<P, World, World>: Add, Sub, Neg);
// No Neg on any relation whose inverse changes the type (T1, V1, W1, F5).
assert_not_impl_any!(Twist<P, B, World, F>: Neg);
assert_not_impl_any!(PointVelocity<P, B, World, F>: Neg);
assert_not_impl_any!(AngularVelocity<B, World, F>: Neg);
assert_not_impl_any!(Acceleration<P, B, World, F>: Neg);
assert_not_impl_any!(Wrench<P, B, Net, F>: Neg);
assert_not_impl_any!(Inertia<B, P, F>: Neg);
// Superposition exists between identical types (T7, F1, I2); differences and scaling do
// not (a difference or a multiple of a relation is not that relation; `0 - x` and
// `-1.0 * x` would be negations).
assert_impl_all!(Twist<P, B, World, F>: Add, AddAssign, Copy, Send, Sync);
assert_not_impl_any!(Twist<P, B, World, F>: Sub, SubAssign, Mul<f64>);
assert_impl_all!(Wrench<P, B, Partial, F>: Add, AddAssign);
assert_not_impl_any!(Wrench<P, B, Partial, F>: Sub, Mul<f64>);
assert_impl_all!(Inertia<B, P, F>: Add);
assert_not_impl_any!(Inertia<B, P, F>: Sub, Mul<f64>);
// A resultant does not superpose (F1): it comes only from Newton–Euler.
assert_not_impl_any!(Wrench<P, B, Net, F>: Add, AddAssign);
// Errors are small, Copy values.
assert_impl_all!(SemanticError: Copy, Send, Sync, std::error::Error);

#[test]
fn typed_relations_have_the_layout_of_their_raw_storage() {
    macro_rules! same {
        ($($typed:ty => $raw:ty),* $(,)?) => {$(
            assert_eq!(size_of::<$typed>(), size_of::<$raw>(), stringify!($typed));
            assert_eq!(align_of::<$typed>(), align_of::<$raw>(), stringify!($typed));
        )*};
    }
    same! {
        Position<P, World, F> => Vector3<f64>,
        Orientation<F, World> => Rotation3<f64>,
        Pose<L, World> => [f64; 12],
        Twist<P, B, World, F> => [f64; 6],
        PointVelocity<P, B, World, F> => [f64; 3],
        AngularVelocity<B, World, F> => [f64; 3],
        Acceleration<P, B, World, F> => [f64; 6],
        Acceleration<P, B, World, F, Classical> => [f64; 6],
        Wrench<P, B, Net, F> => [f64; 6],
        Force<B, Net, F> => [f64; 3],
        Moment<P, B, Net, F> => [f64; 3],
        Inertia<B, P, F> => [f64; 13],
        Momentum<P, B, World, F> => [f64; 6],
        Twist<P, B, World, F, f32> => [f32; 6],
        Rigid<B, World> => (),
    }
    // The markers themselves are zero-sized.
    assert_eq!(size_of::<(P, B, F, L, World, Net, Spatial)>(), 0);
}

#[test]
fn checked_values_carry_small_tags() {
    // Runtime tags are 8-byte handles: a checked twist is its 48 bytes of coordinates
    // plus four tags; a checked pose its 96 bytes plus two frame handles.
    assert_eq!(size_of::<Tag>(), 8);
    assert_eq!(size_of::<FrameId>(), 8);
    assert_eq!(size_of::<DynTwist>(), 48 + 4 * 8);
    assert_eq!(size_of::<DynPose>(), 96 + 2 * 8);
    assert!(
        size_of::<SemanticError>() <= 128,
        "{}",
        size_of::<SemanticError>()
    );
}
