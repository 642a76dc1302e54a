// X2: composes a pose in place (x *= y), keeping the left operand's frames for the composition.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let mut x = Pose::<Tool, World>::assume_from_raw(PoseCoords::identity());
    let y = Pose::<Base, Tool>::assume_from_raw(PoseCoords::identity());
    x *= y;
}
