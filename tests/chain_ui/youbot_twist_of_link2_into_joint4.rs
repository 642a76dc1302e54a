//! The youBot arm's recursion (`semdyn::youbot::chain`) written with a marker per
//! link: joint 4's forward step takes link 3's twist and acceleration. Handing it
//! link 2's twist (a wrong index in an unrolled chain) is refused by the rules the
//! step applies (T5: the twist is not at link 3's origin, in its axes; T2: it is not
//! link 3's).
use semdyn::dynamics::rnea::forward_step;
use semdyn::semantics::{Acceleration, MotionCoords, MotionSubspace, Pose, PoseCoords, Twist, World};
use semdyn::youbot::chain::{ArmLink2, ArmLink3, ArmLink4};

fn main() {
    let x_34 = Pose::<ArmLink4, ArmLink3>::assume_from_raw(PoseCoords::identity());
    let s4 = MotionSubspace::<ArmLink4, ArmLink4, ArmLink3, ArmLink4>::assume_from_raw(MotionCoords::zero());
    let v2 = Twist::<ArmLink2, ArmLink2, World, ArmLink2>::assume_from_raw(MotionCoords::zero());
    let v3 = Twist::<ArmLink3, ArmLink3, World, ArmLink3>::assume_from_raw(MotionCoords::zero());
    let a3 =
        Acceleration::<ArmLink3, ArmLink3, World, ArmLink3>::assume_from_raw(MotionCoords::zero());
    let _ok = forward_step(&x_34, &v3, &a3, &s4, 0.0, 0.0);
    let _ = forward_step(&x_34, &v2, &a3, &s4, 0.0, 0.0);
}
