// G4: declares a point, then gives it a body declaration of an inertial reference by hand (no
// `unsafe`), so that a moving cart would pass as an inertial body.
#![allow(unused_imports, unused_variables, dead_code)]
use semdyn::semantics::tags::decl::{BodyDecl, InertialReference};
use semdyn::semantics::*;
semdyn::tags! { point Cart = "cart"; }
impl BodyDecl for Cart {
    type Motion = InertialReference;
}
fn main() {}
