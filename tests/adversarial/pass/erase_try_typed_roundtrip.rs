// PASS: erase() and try_typed() round trip; a wrong request is refused at runtime (G3).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee = "ee"; body Tool = "tool"; body Arm = "arm"; }
fn main() {
    let v = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords { angular: Vector3::z(), linear: Vector3::x() });
    let d = v.erase();
    let back: Twist<Ee, Tool, World, World> = d.try_typed().unwrap();
    assert_eq!(back, v);
    let wrong: Result<Twist<Ee, Arm, World, World>, _> = d.try_typed();
    assert_eq!(wrong.unwrap_err().rule(), RuleId::G3);
}
