//! A URDF/store inertial conversion that forgets the inertial frame's rotation: the
//! tensor is authored in the inertial axes, the parallel-axis shift is in link axes.
use nalgebra::Vector3;
use semdyn::model::roles::{AuthoredAxes, Com, LinkInertia, ThisLink};
use semdyn::semantics::{Inertia, InertiaCoords, Position};

fn main() {
    let at_com: Inertia<ThisLink, Com, AuthoredAxes> =
        Inertia::assume_from_raw(InertiaCoords::zero());
    let origin_from_com: Position<ThisLink, Com, ThisLink> =
        Position::assume_from_raw(Vector3::new(0.0, 0.0, -0.1));
    // Missing: .express_in(&axes) with axes: Orientation<AuthoredAxes, ThisLink>.
    let _: LinkInertia = at_com.change_point(&origin_from_com);
}
