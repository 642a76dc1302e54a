// Tags and value helpers shared by the compile-fail cases (`tests/ui/*.rs`), the pass
// cases and the runtime twins (`tests/twin.rs`), included with `include!` so that each
// twin builds exactly the operands its compile-fail case builds. The helpers only make
// operands; the rules are exercised by the operations the cases call on them.

use nalgebra::Vector3;
use semdyn::semantics::*;

semdyn::tags! {
    /// The end-effector point.
    pub point Ee = "ee";
    pub point Wrist = "wrist";
    pub point Elbow = "elbow";
    pub body Base = "base";
    pub body Link1 = "link1";
    pub body Tool = "tool";
    pub body Cart = "cart";
    pub basis BaseAxes = "base_axes";
    pub basis ToolAxes = "tool_axes";
    pub link L1 = "l1";
    pub link L2 = "l2";
    pub link L3 = "l3";
    pub frame ToolFrame = "tool_frame": origin Ee, axes ToolAxes, body Tool;
    // The seed thesis's names (section 3.3.2): joint points, segment bodies, root bases.
    pub point Joint1 = "joint_1";
    pub point Joint2 = "joint_2";
    pub body Body1 = "body_1";
    pub body Body2 = "body_2";
    pub basis Root1 = "root_1";
    pub basis Root2 = "root_2";
}

/// A position with fixed nonzero coordinates.
pub fn pos<Of: Point, Wrt: Point, In: Basis>() -> Position<Of, Wrt, In> {
    Position::assume_from_raw(Vector3::new(0.1, 0.2, 0.3))
}

/// An orientation: 0.4 rad about z.
pub fn orient<Of: Basis, Wrt: Basis>() -> Orientation<Of, Wrt> {
    Orientation::assume_from_axis_angle(&Vector3::z_axis(), 0.4)
}

/// A pose: 0.4 rad about z, offset (0.5, 0, 0.1).
pub fn pose<Of: Frame, Wrt: Frame>() -> Pose<Of, Wrt> {
    Pose::assume_from_raw(PoseCoords {
        rotation: *orient::<World, World>().as_coords(),
        translation: Vector3::new(0.5, 0.0, 0.1),
    })
}

/// A twist: 1 rad/s about z, 0.1 m/s along x.
pub fn twist<At: Point, Of: Body, Wrt: Body, In: Basis>() -> Twist<At, Of, Wrt, In> {
    Twist::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 0.0, 1.0),
        linear: Vector3::new(0.1, 0.0, 0.0),
    })
}

/// A point velocity: 0.1 m/s along x.
pub fn point_velocity<At: Point, Of: Body, Wrt: Body, In: Basis>() -> PointVelocity<At, Of, Wrt, In> {
    PointVelocity::assume_from_raw(Vector3::new(0.1, 0.0, 0.0))
}

/// An angular velocity: 1 rad/s about z.
pub fn angular_velocity<Of: Body, Wrt: Body, In: Basis>() -> AngularVelocity<Of, Wrt, In> {
    AngularVelocity::assume_from_raw(Vector3::new(0.0, 0.0, 1.0))
}

/// An acceleration of kind `K`.
pub fn accel<At: Point, Of: Body, Wrt: Body, In: Basis, K: AccelKind>() -> Acceleration<At, Of, Wrt, In, K> {
    Acceleration::assume_from_raw(MotionCoords {
        angular: Vector3::new(0.0, 1.0, 0.0),
        linear: Vector3::new(0.0, 0.0, -9.81),
    })
}

/// A wrench: 9.81 N down, 0.5 N·m about y.
pub fn wrench<At: Point, On: Body, By: Source, In: Basis>() -> Wrench<At, On, By, In> {
    Wrench::assume_from_raw(ForceCoords {
        moment: Vector3::new(0.0, 0.5, 0.0),
        force: Vector3::new(0.0, 0.0, -9.81),
    })
}

/// A moment: 0.5 N·m about y.
pub fn moment<At: Point, On: Body, By: Source, In: Basis>() -> Moment<At, On, By, In> {
    Moment::assume_from_raw(Vector3::new(0.0, 0.5, 0.0))
}

/// A force: 9.81 N down.
pub fn force<On: Body, By: Source, In: Basis>() -> Force<On, By, In> {
    Force::assume_from_raw(Vector3::new(0.0, 0.0, -9.81))
}

/// A 2 kg body, centre of mass 0.1 m along x.
pub fn inertia<Of: Body, About: Point, In: Basis>() -> Inertia<Of, About, In> {
    Inertia::assume_from_raw(InertiaCoords::from_com(
        2.0,
        &Vector3::new(0.1, 0.0, 0.0),
        &nalgebra::Matrix3::from_diagonal(&Vector3::new(0.01, 0.02, 0.02)),
    ))
}

/// A rigid-attachment proof (asserted).
#[allow(unsafe_code)]
pub fn rigid<A: Body, B: Body>() -> Rigid<A, B> {
    // SAFETY: the test vocabulary asserts these attachments for the sake of the cases.
    unsafe { Rigid::assume() }
}
