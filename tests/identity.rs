//! Runtime identity: a tag is its kind, its name and (for bodies) its `unsafe`-asserted
//! inertial flag. These are the doors an independent review found between the typed
//! and the checked world; each test shuts one.
#![allow(unsafe_code)] // the tests make (and refuse) the two physical assertions

use semdyn::checked::{DynRigid, Names, NamesError};
use semdyn::semantics::{
    Acceleration, Body, Inertia, InertiaCoords, MotionCoords, Rigid, RuleId, Twist, World,
};

semdyn::tags! {
    point P = "p";
    /// A moving cart.
    body Cart = "cart";
    body Pendulum = "pendulum";
    body Link = "link";
    /// A second marker type with the same runtime name as `Link`.
    body LinkAlias = "link";
    /// An inertial body other than the world, asserted with `unsafe`.
    unsafe inertial body Ground = "ground";
}

#[test]
fn a_twist_relative_to_a_moving_body_is_not_one_relative_to_the_world() {
    assert_ne!(<Cart as Body>::TAG, <World as Body>::TAG);
    assert!(!<Cart as Body>::TAG.is_inertial());
    // So a twist relative to the cart cannot be retyped as one relative to the world.
    let v = Twist::<P, Pendulum, Cart, World>::assume_from_raw(MotionCoords::zero());
    let err = v
        .erase()
        .try_typed::<P, Pendulum, World, World>()
        .unwrap_err();
    assert_eq!(err.rule(), RuleId::G3);
    // And the checked Newton–Euler refuses it (I1).
    let a = Acceleration::<P, Pendulum, Cart, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<Pendulum, P, World>::assume_from_raw(InertiaCoords::zero());
    let err = i.erase().newton_euler(&v.erase(), &a.erase()).unwrap_err();
    assert_eq!(
        (err.rule(), err.check().witness),
        (RuleId::I1, "I1Inertial")
    );
}

#[test]
fn a_runtime_name_never_becomes_inertial_by_accident() {
    let mut names = Names::new();
    assert_eq!(
        names.body("world"),
        Err(NamesError::InertialConflict {
            name: "world".to_owned(),
            existing_inertial: true
        })
    );
    assert!(names.world_body().is_inertial());
    assert_eq!(names.lookup_body("world"), Some(names.world_body()));
    // A moving body cannot later be asserted inertial either.
    let cart = names.body("cart").expect("a valid name");
    assert!(!cart.is_inertial());
    // SAFETY: the assertion is refused, so nothing is asserted.
    let refused = unsafe { names.assume_inertial_body("cart") };
    assert!(matches!(
        refused,
        Err(NamesError::InertialConflict {
            existing_inertial: false,
            ..
        })
    ));
}

#[test]
fn an_unsafe_inertial_body_is_inertial_in_both_worlds() {
    const { assert!(<Ground as Body>::INERTIAL) };
    assert!(<Ground as Body>::TAG.is_inertial());
    let mut names = Names::new();
    // SAFETY: the ground of this test does not move.
    let ground = unsafe { names.assume_inertial_body("ground") }.expect("a valid name");
    assert_eq!(ground, <Ground as Body>::TAG);
    // Typed Newton–Euler relative to Ground compiles; the checked one agrees.
    let v = Twist::<P, Pendulum, Ground, World>::assume_from_raw(MotionCoords::zero());
    let a = Acceleration::<P, Pendulum, Ground, World>::assume_from_raw(MotionCoords::zero());
    let i = Inertia::<Pendulum, P, World>::assume_from_raw(InertiaCoords::zero());
    let typed = i.newton_euler(&v, &a);
    let checked = i
        .erase()
        .newton_euler(&v.erase(), &a.erase())
        .expect("inertial");
    assert_eq!(typed.erase(), checked);
}

#[test]
fn two_marker_types_with_one_name_never_take_each_others_values() {
    // Link and LinkAlias share the runtime name "link": one ID, but two marker types,
    // and their typed tags never compare equal (G4).
    assert_eq!(<Link as Body>::ID, <LinkAlias as Body>::ID);
    assert_ne!(<Link as Body>::TAG, <LinkAlias as Body>::TAG);
    // The first marker type to cross the boundary with the runtime name "link" owns
    // it: LinkAlias is refused, naming both types ...
    let mut names = Names::new();
    let link = names.body("link").expect("a valid name");
    let runtime = DynRigid::same_body(link);
    assert!(runtime.try_typed::<Link, Link>().is_ok());
    let err = runtime.try_typed::<LinkAlias, LinkAlias>().unwrap_err();
    assert_eq!(err.rule(), RuleId::G4);
    // ... and a proof erased from LinkAlias does not type as Link's either.
    let alias = Rigid::<LinkAlias, LinkAlias>::same_body().erase();
    assert_eq!(
        alias.try_typed::<Link, Link>().unwrap_err().rule(),
        RuleId::G4
    );
    let message = err.to_string();
    assert!(
        message.contains("LinkAlias") && message.contains("Link`"),
        "{message}"
    );
}

#[test]
fn a_proof_of_one_body_to_itself_does_not_alias_two_bodies() {
    let same = DynRigid::same_body(<Pendulum as Body>::TAG);
    assert!(same.try_typed::<Pendulum, Pendulum>().is_ok());
    assert_eq!(
        same.try_typed::<Pendulum, Cart>().unwrap_err().rule(),
        RuleId::G3
    );
    // A chain that comes back to the same body is reflexive too.
    // SAFETY: asserted for the test: the pendulum is fixed to the cart.
    let there = unsafe { DynRigid::assume(<Pendulum as Body>::TAG, <Cart as Body>::TAG) };
    let back = there.flip().then(&there).expect("the proofs chain");
    assert!(back.try_typed::<Cart, Pendulum>().is_err());
    assert!(back.try_typed::<Cart, Cart>().is_ok());
}
