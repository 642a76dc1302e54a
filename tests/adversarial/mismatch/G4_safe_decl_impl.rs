// G4: declares a point, then gives it a body declaration of an inertial reference by hand, without
// `unsafe` (the declaration traits are unsafe: refused as E0200, the trust boundary made visible).
#![allow(unused_imports, unused_variables, dead_code)]
use semdyn::semantics::tags::decl::{BodyDecl, InertialReference};
use semdyn::semantics::*;
semdyn::tags! { point Cart = "cart"; }
impl BodyDecl for Cart {
    type Motion = InertialReference;
}
fn main() {}
