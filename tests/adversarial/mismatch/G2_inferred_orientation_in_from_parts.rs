// G2: Orientation::from_axis_angle inline in Pose::from_parts takes whatever tags the pose needs, so the
// reversed angle (R_tool_base's) is accepted as R_base_tool.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
semdyn::tags! { link Base; link Tool; }
fn main() {
    let p_base_tool = Position::<Tool, Base, Base>::assume_from_raw(Vector3::new(0.2, 0.0, 0.0));
    let x_base_tool: Pose<Tool, Base> =
        Pose::from_parts(&Orientation::assume_from_axis_angle(&Vector3::z_axis(), -0.5), &p_base_tool);
    let _ = x_base_tool;
}
