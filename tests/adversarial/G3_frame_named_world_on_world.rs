// G3: `frame Camera = "world" on World` has World's runtime frame tag: a camera pose crosses the
// boundary as the world frame's.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { frame Camera = "world" on World; link Base; }
fn main() {
    let x_base_camera = Pose::<Camera, Base>::assume_from_raw(PoseCoords {
        rotation: Rotation3::identity(), translation: Vector3::new(0.0, 0.0, 1.2) });
    let x_base_world: Pose<World, Base> = x_base_camera.erase().try_typed().unwrap();
    let _ = x_base_world;
}
