// F2: reversed wrench change_point helper with the intended result annotated.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; point Joint; body Link; }
fn main() {
    let w = Wrench::<Com, Link, World, World>::assume_from_raw(ForceCoords { moment: Vector3::zeros(), force: Vector3::new(0.0, 0.0, -9.81) });
    let p_joint_com = Position::<Com, Joint, World>::assume_from_raw(Vector3::new(0.5, 0.0, 0.0));
    let w_joint: Wrench<Joint, Link, World, World> = w.change_point(&p_joint_com);
    let _ = w_joint;
}
