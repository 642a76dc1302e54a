// A downstream crate cannot make a wrong composition compile by implementing a witness.
use semdyn::semantics::rules::T2Point;
semdyn::tags! { point Wrist; point Ee; }
impl T2Point<Wrist> for Ee {}
fn main() {}
