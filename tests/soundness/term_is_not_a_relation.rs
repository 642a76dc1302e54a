// The coupling term of an acceleration is not the acceleration: it cannot be passed
// where the whole spatial acceleration is needed (A1, I1).
use semdyn::semantics::{Inertia, InertiaCoords, MotionCoords, Twist, World};
semdyn::tags! { point P; body D; body C; }
fn main() {
    let v_wd = Twist::<P, D, World, World>::assume_from_raw(MotionCoords::<f64>::zero());
    let v_dc = Twist::<P, C, D, World>::assume_from_raw(MotionCoords::zero());
    let v_wc = v_wd.compose(&v_dc);
    let i = Inertia::<C, P, World>::assume_from_raw(InertiaCoords::zero());
    let _ = i.newton_euler(&v_wc, &v_wd.cross_motion(&v_dc));
}
