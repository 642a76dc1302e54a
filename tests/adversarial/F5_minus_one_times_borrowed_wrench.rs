// F5: takes the opposite of a borrowed wrench by scaling, `-1.0 * &w`, instead of its reaction.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::Vector3;
use semdyn::semantics::*;
semdyn::tags! { point C; body Link; body Earth; }
fn main() {
    let w = Wrench::<C, Link, Earth, World>::assume_from_raw(ForceCoords::zero());
    let opposite = -1.0 * &w;
}
