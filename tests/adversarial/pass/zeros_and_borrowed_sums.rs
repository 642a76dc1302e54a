// PASS: the zeros of a body relative to itself, and superposition with a borrowed left operand.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::Vector3;
use semdyn::semantics::*;
semdyn::tags! { point P; body B; body Arm; }
fn main() {
    let w = AngularVelocity::<B, B, World>::zero();
    let v = PointVelocity::<P, B, B, World>::zero();
    let h = Momentum::<P, B, B, World>::zero();
    assert_eq!(*w.as_coords(), Vector3::zeros());
    assert_eq!(*v.as_coords(), Vector3::zeros());
    assert_eq!(h.as_coords().force, Vector3::zeros());
    let a = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 0.0, 1.0), linear: Vector3::zeros() });
    let b = Twist::<P, Arm, World, World>::assume_from_raw(MotionCoords {
        angular: Vector3::zeros(), linear: Vector3::new(1.0, 0.0, 0.0) });
    let sum = &a + b;
    assert_eq!(sum.as_coords().angular.z, 1.0);
    assert_eq!(sum.as_coords().linear.x, 1.0);
    let same: Rigid<Arm, Arm> = Rigid::same_body();
    let _ = same;
}
