// G2: a generic zero() built on Sum is a wildcard: it yields a 'zero twist' of any body relative to any
// body (here: the tool asserted at rest relative to the world) without assume_from_raw.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use core::iter::Sum;
semdyn::tags! { point Ee; body Tool; }
fn zero<T: Sum>() -> T { std::iter::empty().sum() }
fn main() {
    let v_world_tool: Twist<Ee, Tool, World, World> = zero();
    let i = Inertia::<Tool, Ee, World>::assume_from_raw(InertiaCoords::zero());
    let a = Acceleration::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let _ = i.newton_euler(&v_world_tool, &a);
}
