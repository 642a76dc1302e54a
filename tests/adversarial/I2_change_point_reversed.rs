// I2: parallel-axis shift with the reversed helper.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; point Joint; body Link; }
fn main() {
    let i = Inertia::<Link, Com, World>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let p_joint_com = Position::<Com, Joint, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let i_joint: Inertia<Link, Joint, World> = i.change_point(&p_joint_com);
    let _ = i_joint;
}
