// PASS: parallel-axis shift, change of basis and transform_by of an inertia.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { point Com; point Joint; body Link; basis LinkAxes; }
fn main() {
    let about_com = Inertia::<Link, Com, World>::assume_from_raw(InertiaCoords::from_com(2.0, &Vector3::zeros(), &Matrix3::identity()));
    let p = Position::<Joint, Com, World>::assume_from_raw(Vector3::new(1.0, 0.0, 0.0));
    let about_joint: Inertia<Link, Joint, World> = about_com.change_point(&p);
    assert!((about_joint.as_coords().rotational[(2, 2)] - 3.0).abs() < 1e-12);
    let r = Orientation::<World, LinkAxes>::assume_from_axis_angle(&Vector3::z_axis(), 0.3);
    let local: Inertia<Link, Joint, LinkAxes> = about_joint.express_in(&r);
    let _ = local;
}
