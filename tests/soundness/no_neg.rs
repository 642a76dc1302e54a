// No relation has a unary minus: the reverse relation changes the type (T1, F5).
use semdyn::semantics::{MotionCoords, Twist, World};
semdyn::tags! { point P; body B; }
fn main() {
    let v = Twist::<P, B, World, World>::assume_from_raw(MotionCoords::<f64>::zero());
    let _ = -v;
}
