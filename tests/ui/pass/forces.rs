//! The correct forms of the wrench and inertia rules compile.
#![allow(dead_code)]
include!("../support/vocabulary.rs");

fn main() {
    // F1, F2, F3, F4, F5.
    let w = wrench::<Ee, Tool, Net, World>();
    let _: Wrench<Ee, Tool, Net, World> = w + w - w * 0.5;
    let _: Wrench<Ee, Tool, Net, World> = Wrench::from_parts(&w.moment(), &w.force());
    let _: Wrench<Wrist, Tool, Net, World> = w.change_point(&pos::<Wrist, Ee, World>());
    let _: Wrench<Ee, Tool, Net, ToolAxes> = w.express_in(&orient::<World, ToolAxes>());
    let _: Wrench<L2, Tool, Net, L2> = wrench::<L1, Tool, Net, L1>().transform_by(&pose::<L1, L2>());
    let by_link1 = wrench::<Ee, Tool, Link1, World>();
    let _: Wrench<Ee, Link1, Tool, World> = by_link1.reaction();
    let _: Wrench<Ee, Tool, Net, World> = by_link1.into_net() + w;
    let v = twist::<Ee, Tool, World, World>();
    let _: f64 = v.dot(&w);
    let _: f64 = v.power(&w);
    // I1, I2.
    let i = inertia::<Tool, Ee, World>();
    let a = accel::<Ee, Tool, World, World, Spatial>();
    let _: Wrench<Ee, Tool, Net, World> = i.newton_euler(&v, &a);
    let _: f64 = i.kinetic_energy(&v);
    let _: Inertia<Tool, Wrist, World> = i.change_point(&pos::<Wrist, Ee, World>());
    let _: Inertia<Tool, Ee, ToolAxes> = i.express_in(&orient::<World, ToolAxes>());
    let _: Inertia<Tool, L2, L2> = inertia::<Tool, L1, L1>().transform_by(&pose::<L1, L2>());
    let lumped: Inertia<Link1, Ee, World> = i.lump_into(&rigid::<Tool, Link1>());
    let _ = lumped + inertia::<Link1, Ee, World>();
}
