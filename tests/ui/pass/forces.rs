//! The correct forms of the wrench and inertia rules compile.
#![allow(dead_code)]
include!("../support/vocabulary.rs");

fn main() {
    // F1, F2, F3, F4, F5.
    let w = wrench::<Ee, Tool, Net, World>();
    let _: Wrench<Ee, Tool, Net, World> = Wrench::from_parts(&w.moment(), &w.force());
    // Contributions superpose: a body's wrenches, partial sums (also summed, from zero).
    let by_base = wrench::<Ee, Tool, Base, World>();
    let _: Wrench<Ee, Tool, Base, World> = by_base + by_base;
    let mut partial: PartialWrench<Ee, Tool, World> = PartialWrench::zero();
    partial += by_base.into_partial();
    let _: PartialWrench<Ee, Tool, World> = partial + wrench::<Ee, Tool, Link1, World>().into_partial();
    let _: PartialWrench<Ee, Tool, World> = [partial, partial].into_iter().sum();
    let _: Wrench<Ee, Tool, Base, World> = Wrench::zero();
    let _: Wrench<Wrist, Tool, Net, World> = w.change_point(&pos::<Wrist, Ee, World>());
    let _: Wrench<Ee, Tool, Net, ToolAxes> = w.express_in(&orient::<World, ToolAxes>());
    let _: Wrench<L2, Tool, Net, L2> = wrench::<L1, Tool, Net, L1>().transform_by(&pose::<L1, L2>());
    let by_link1 = wrench::<Ee, Tool, Link1, World>();
    let _: Wrench<Ee, Link1, Tool, World> = by_link1.reaction();
    let _: Wrench<L1, Tool, Net, L1> = wrench::<L2, Tool, Net, L2>().transform_by_inverse(&pose::<L1, L2>());
    let v = twist::<Ee, Tool, World, World>();
    let _: f64 = v.dot(&w);
    let _: f64 = v.power(&w);
    // I1, I2.
    let i = inertia::<Tool, Ee, World>();
    let a = accel::<Ee, Tool, World, World, Spatial>();
    let _: Wrench<Ee, Tool, Net, World> = i.newton_euler(&v, &a);
    let still = Twist::<Ee, Tool, World, World>::assume_from_raw(MotionCoords::zero());
    let _: NetWrench<Ee, Tool, World> = i.newton_euler_at_rest(&AtRest::new(&a, &still).expect("still"));
    let _: f64 = i.kinetic_energy(&v);
    let _: Inertia<Tool, Wrist, World> = i.change_point(&pos::<Wrist, Ee, World>());
    let _: Inertia<Tool, Ee, ToolAxes> = i.express_in(&orient::<World, ToolAxes>());
    let _: Inertia<Tool, L2, L2> = inertia::<Tool, L1, L1>().transform_by(&pose::<L1, L2>());
    let lumped: Inertia<Link1, Ee, World> = i.lump_into(&rigid::<Tool, Link1>());
    let _ = lumped + inertia::<Link1, Ee, World>();
}
