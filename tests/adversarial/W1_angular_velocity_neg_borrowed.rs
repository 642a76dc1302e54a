// W1: unary minus on a borrowed angular velocity (-&w)
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { body B; }
fn main() {
    let v = Twist::<World, B, World, World>::assume_from_raw(MotionCoords::zero());
    let w = v.angular();
    let _ = -&w;
}
