// G3: a (moving) body marker named "world", re-typed as World after erase() (refused at runtime by the inertial flag).
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Ee; body Tool; body Cart = "world"; }
fn main() {
    let v = Twist::<Ee, Tool, Cart, World>::assume_from_raw(MotionCoords::zero());
    let v_w: Twist<Ee, Tool, World, World> = v.erase().try_typed().unwrap();
    let _ = v_w;
}
