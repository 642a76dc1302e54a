// G3: copies a model's joint and edits its kind, to get the model's tagged child pose from another motion.
#![allow(unused_imports, unused_variables, dead_code, unused_mut)]
use nalgebra::Vector3;
use semdyn::model::{JointKind, JointSpec, ModelBuilder};
fn main() {
    let mut b = ModelBuilder::new("copied joint");
    b.link("base");
    b.link("arm");
    b.joint(JointSpec::new("shoulder", JointKind::Revolute, "base", "arm").axis(Vector3::y()));
    let model = b.build().unwrap();
    let mut fake = model.joint(0).clone();
    fake.kind = JointKind::Prismatic;
    let forged = model.joint(0).origin().compose(&fake.motion(0.5).unwrap());
}
