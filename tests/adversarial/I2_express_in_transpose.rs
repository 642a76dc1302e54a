// I2: inertia express_in with the transpose.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; body Link; basis LinkAxes; }
fn main() {
    let i = Inertia::<Link, Com, LinkAxes>::assume_from_raw(InertiaCoords::from_com(1.0, &Vector3::new(0.1, 0.0, 0.0), &(Matrix3::identity() * 0.01)));
    let r_link_world = Orientation::<World, LinkAxes>::assume_from_axis_angle(&Vector3::z_axis(), 0.2);
    let _ = i.express_in(&r_link_world);
}
