//! Property tests (proptest) for semdyn's typed relations and their checked twin.
//!
//! Three groups of properties:
//!
//! 1. **Typed and checked agree.** Random sequences of well-typed operation pipelines
//!    run on typed values and, separately, on their `erase()`d checked twins; after
//!    every step the erased typed result must equal the checked one exactly (tags and
//!    coordinates, bit for bit), and scalar results must be identical.
//! 2. **Algebraic laws** of the spatial algebra (inverses, change-point round trips,
//!    invariance of the power pairing, Plücker transforms versus change of point plus
//!    change of basis, the force transform being the inverse transpose of the motion
//!    transform, Newton–Euler energy balance, `*` versus `compose`, rigid relabelling),
//!    within a relative tolerance of about 1e-9.
//! 3. **The G3 boundary.** `try_typed` succeeds exactly when the tags match.

use core::f64::consts::{PI, TAU};

use nalgebra::{Matrix6, Rotation3, Unit, Vector3, Vector6};
use proptest::collection::vec;
use proptest::prelude::*;
use proptest::test_runner::TestCaseError;

use semdyn::checked::{
    DynAcceleration, DynInertia, DynMomentum, DynOrientation, DynPose, DynPosition, DynRigid,
    DynTwist, DynWrench, Names, SemanticError,
};
use semdyn::semantics::{
    Acceleration, Basis, Body, Classical, ForceCoords, Inertia, InertiaCoords, MotionCoords,
    MotionTags, Net, NetWrench, Orientation, Point, Pose, PoseCoords, Position, Rigid, RuleId,
    Term, Twist, World, Wrench,
};

semdyn::tags! {
    /// A point on the arm, the origin of frame `Fa`.
    point Pa = "pa";
    /// Another point.
    point Pb = "pb";
    /// A third point, used as a reference point.
    point Pc = "pc";
    /// The arm's axes.
    basis Ba = "ba";
    /// Some other axes.
    basis Bb = "bb";
    /// The body whose motion the state describes.
    body Arm = "arm";
    /// A tool rigidly attached to the arm (its inertia gets lumped into the arm's).
    body Tool = "tool";
    /// The floor, rigidly attached to the world (not declared inertial).
    body Ground = "ground";
    /// A body with its own frame: origin `hand`, axes `hand`.
    link Hand = "hand";
    /// A frame assembled from other tags, fixed to the arm.
    frame Fa = "fa": origin Pa, axes Ba, body Arm;
    /// A frame with its own origin and axes, fixed to the hand.
    frame Fc = "fc" on Hand;
}

/// Relative tolerance of the algebraic laws.
const TOL: f64 = 1e-9;

/// 256 cases per property (a few seconds on two cores), unless `PROPTEST_CASES` asks
/// for another number.
fn config() -> ProptestConfig {
    if std::env::var_os("PROPTEST_CASES").is_some() {
        ProptestConfig::default()
    } else {
        ProptestConfig::with_cases(256)
    }
}

// ---------------------------------------------------------------------------------
// Strategies
// ---------------------------------------------------------------------------------

fn vec3(r: f64) -> impl Strategy<Value = Vector3<f64>> {
    (-r..r, -r..r, -r..r).prop_map(|(x, y, z)| Vector3::new(x, y, z))
}

/// A random unit axis (uniform on the sphere) and an angle in `[-π, π]`.
fn rotation() -> impl Strategy<Value = Rotation3<f64>> {
    (-1.0..=1.0f64, 0.0..TAU, -PI..=PI).prop_map(|(z, phi, angle)| {
        let s = (1.0 - z * z).max(0.0).sqrt();
        let axis = Unit::new_normalize(Vector3::new(s * phi.cos(), s * phi.sin(), z));
        Rotation3::from_axis_angle(&axis, angle)
    })
}

fn pose_coords() -> impl Strategy<Value = PoseCoords> {
    (rotation(), vec3(2.0)).prop_map(|(rotation, translation)| PoseCoords {
        rotation,
        translation,
    })
}

fn motion_coords() -> impl Strategy<Value = MotionCoords> {
    (vec3(5.0), vec3(5.0)).prop_map(|(angular, linear)| MotionCoords { angular, linear })
}

fn force_coords() -> impl Strategy<Value = ForceCoords> {
    (vec3(5.0), vec3(5.0)).prop_map(|(moment, force)| ForceCoords { moment, force })
}

/// A physically valid inertia: mass > 0, a centre of mass, and a rotational inertia
/// about it `R·diag(Ixx, Iyy, Izz)·Rᵀ` whose principal moments come from positive
/// second moments (`Ixx = m(σy² + σz²)`, ...), so they satisfy the triangle inequality.
fn inertia_coords() -> impl Strategy<Value = InertiaCoords> {
    (
        0.1..10.0f64,
        vec3(1.0),
        rotation(),
        (0.01..1.0f64, 0.01..1.0f64, 0.01..1.0f64),
    )
        .prop_map(|(mass, com, r, (sx, sy, sz))| {
            let principal = Vector3::new(sy + sz, sx + sz, sx + sy) * mass;
            let m = r.matrix();
            let about_com = m * nalgebra::Matrix3::from_diagonal(&principal) * m.transpose();
            InertiaCoords::from_com(mass, &com, &about_com)
        })
}

fn position<Of: Point, Wrt: Point, In: Basis>() -> impl Strategy<Value = Position<Of, Wrt, In>> {
    vec3(2.0).prop_map(Position::assume_from_raw)
}

fn orientation<Of: Basis, Wrt: Basis>() -> impl Strategy<Value = Orientation<Of, Wrt>> {
    rotation().prop_map(Orientation::assume_from_raw)
}

fn pose<Of: semdyn::semantics::Frame, Wrt: semdyn::semantics::Frame>()
-> impl Strategy<Value = Pose<Of, Wrt>> {
    pose_coords().prop_map(Pose::assume_from_raw)
}

fn twist<At: Point, Of: Body, Wrt: Body, In: Basis>()
-> impl Strategy<Value = Twist<At, Of, Wrt, In>> {
    motion_coords().prop_map(Twist::assume_from_raw)
}

fn accel<At: Point, Of: Body, Wrt: Body, In: Basis>()
-> impl Strategy<Value = Acceleration<At, Of, Wrt, In>> {
    motion_coords().prop_map(Acceleration::assume_from_raw)
}

fn wrench<At: Point, On: Body, By: semdyn::semantics::Source, In: Basis>()
-> impl Strategy<Value = Wrench<At, On, By, In>> {
    force_coords().prop_map(Wrench::assume_from_raw)
}

fn inertia<Of: Body, About: Point, In: Basis>() -> impl Strategy<Value = Inertia<Of, About, In>> {
    inertia_coords().prop_map(Inertia::assume_from_raw)
}

// ---------------------------------------------------------------------------------
// Rigid-attachment proofs
// ---------------------------------------------------------------------------------

#[allow(unsafe_code)]
fn tool_on_arm() -> Rigid<Tool, Arm> {
    // SAFETY: in this model the tool is bolted to the arm (no relative motion).
    unsafe { Rigid::assume() }
}

#[allow(unsafe_code)]
fn world_on_ground() -> Rigid<World, Ground> {
    // SAFETY: in this model the floor is fixed in the world (no relative motion).
    unsafe { Rigid::assume() }
}

// ---------------------------------------------------------------------------------
// Property 1: typed and checked give identical results
// ---------------------------------------------------------------------------------

/// The evolving typed state; every pipeline maps a `State` to a `State`.
#[derive(Clone, Copy, Debug)]
struct State {
    /// Twist of the arm relative to the world, at `Pa`, in `Ba`.
    v: Twist<Pa, Arm, World, Ba>,
    /// Its spatial acceleration.
    a: Acceleration<Pa, Arm, World, Ba>,
    /// The net wrench on the arm, about `Pa`, in `Ba`.
    w: NetWrench<Pa, Arm, Ba>,
    /// The arm's inertia about `Pa`, in `Ba`.
    i: Inertia<Arm, Pa, Ba>,
    /// The pose of the arm frame in the world.
    x: Pose<Fa, World>,
    /// The position of `Pa` relative to the world origin, in world axes.
    p: Position<Pa, World, World>,
    /// The orientation of the arm axes in the world axes.
    r: Orientation<Ba, World>,
}

/// The checked twin of [`State`].
#[derive(Clone, Copy, Debug, PartialEq)]
struct DynState {
    v: DynTwist,
    a: DynAcceleration,
    w: DynWrench,
    i: DynInertia,
    x: DynPose,
    p: DynPosition,
    r: DynOrientation,
}

impl State {
    fn erase(&self) -> DynState {
        DynState {
            v: self.v.erase(),
            a: self.a.erase(),
            w: self.w.erase(),
            i: self.i.erase(),
            x: self.x.erase(),
            p: self.p.erase(),
            r: self.r.erase(),
        }
    }
}

/// Constant inputs of the pipelines.
#[derive(Clone, Copy, Debug)]
struct Env {
    /// `Pb` relative to `Pa`, in `Ba`.
    q: Position<Pb, Pa, Ba>,
    /// The world origin relative to `Pc`, in world axes.
    s: Position<World, Pc, World>,
    /// `Ba` relative to `Bb`.
    r_ab: Orientation<Ba, Bb>,
    /// The arm frame in the hand frame.
    x_ah: Pose<Fa, Hand>,
    /// Frame `Fc` in the hand frame.
    x_hc: Pose<Fc, Hand>,
    /// The hand relative to the arm.
    v_ah: Twist<Pa, Hand, Arm, Ba>,
    a_ah: Acceleration<Pa, Hand, Arm, Ba>,
    /// The arm relative to the hand (an independent input, not derived from `a_ah`).
    a_ha: Acceleration<Pa, Arm, Hand, Ba>,
    /// What the hand exerts on the arm.
    w_ha: Wrench<Pa, Arm, Hand, Ba>,
    /// The tool's inertia about `Pb`, in `Bb`.
    i_tool: Inertia<Tool, Pb, Bb>,
}

/// The checked twin of [`Env`].
#[derive(Clone, Copy, Debug)]
struct DynEnv {
    q: DynPosition,
    s: DynPosition,
    r_ab: DynOrientation,
    x_ah: DynPose,
    x_hc: DynPose,
    v_ah: DynTwist,
    a_ah: DynAcceleration,
    a_ha: DynAcceleration,
    w_ha: DynWrench,
    i_tool: DynInertia,
    tool_on_arm: DynRigid,
    world_on_ground: DynRigid,
}

impl Env {
    fn erase(&self) -> DynEnv {
        DynEnv {
            q: self.q.erase(),
            s: self.s.erase(),
            r_ab: self.r_ab.erase(),
            x_ah: self.x_ah.erase(),
            x_hc: self.x_hc.erase(),
            v_ah: self.v_ah.erase(),
            a_ah: self.a_ah.erase(),
            a_ha: self.a_ha.erase(),
            w_ha: self.w_ha.erase(),
            i_tool: self.i_tool.erase(),
            tool_on_arm: tool_on_arm().erase(),
            world_on_ground: world_on_ground().erase(),
        }
    }
}

prop_compose! {
    fn state()(
        v in twist(), a in accel(), w in wrench(), i in inertia(),
        x in pose(), p in position(), r in orientation(),
    ) -> State {
        State { v, a, w, i, x, p, r }
    }
}

prop_compose! {
    fn env()(
        q in position(), s in position(), r_ab in orientation(),
        x_ah in pose(), x_hc in pose(),
        v_ah in twist(), a_ah in accel(), a_ha in accel(),
        w_ha in wrench(), i_tool in inertia(),
    ) -> Env {
        Env { q, s, r_ab, x_ah, x_hc, v_ah, a_ah, a_ha, w_ha, i_tool }
    }
}

/// An intermediate result of a pipeline, recorded so that typed and checked
/// intermediates (not only the final state) are compared.
#[derive(Clone, Copy, Debug)]
enum Obs {
    Twist(DynTwist),
    Accel(DynAcceleration),
    AccelTerm(Term<DynAcceleration>),
    WrenchTerm(Term<DynWrench>),
    Wrench(DynWrench),
    Inertia(DynInertia),
    Momentum(DynMomentum),
    Pose(DynPose),
    Position(DynPosition),
    Orientation(DynOrientation),
    Scalar(f64),
}

impl PartialEq for Obs {
    fn eq(&self, other: &Obs) -> bool {
        match (self, other) {
            (Obs::Twist(a), Obs::Twist(b)) => a == b,
            (Obs::Accel(a), Obs::Accel(b)) => a == b,
            (Obs::AccelTerm(a), Obs::AccelTerm(b)) => a == b,
            (Obs::WrenchTerm(a), Obs::WrenchTerm(b)) => a == b,
            (Obs::Wrench(a), Obs::Wrench(b)) => a == b,
            (Obs::Inertia(a), Obs::Inertia(b)) => a == b,
            (Obs::Momentum(a), Obs::Momentum(b)) => a == b,
            (Obs::Pose(a), Obs::Pose(b)) => a == b,
            (Obs::Position(a), Obs::Position(b)) => a == b,
            (Obs::Orientation(a), Obs::Orientation(b)) => a == b,
            // Scalars bit for bit.
            (Obs::Scalar(a), Obs::Scalar(b)) => a.to_bits() == b.to_bits(),
            _ => false,
        }
    }
}

macro_rules! obs_from {
    ($($ty:ty => $variant:ident;)*) => {$(
        impl From<$ty> for Obs {
            fn from(x: $ty) -> Obs {
                Obs::$variant(x)
            }
        }
    )*};
}

obs_from! {
    DynTwist => Twist;
    DynAcceleration => Accel;
    Term<DynAcceleration> => AccelTerm;
    Term<DynWrench> => WrenchTerm;
    DynWrench => Wrench;
    DynInertia => Inertia;
    DynMomentum => Momentum;
    DynPose => Pose;
    DynPosition => Position;
    DynOrientation => Orientation;
    f64 => Scalar;
}

/// Unwraps a checked result of a well-typed operation.
#[track_caller]
fn ok<T>(r: Result<T, SemanticError>) -> T {
    r.unwrap_or_else(|e| panic!("the checked twin rejected a well-typed operation: {e}"))
}

/// How many pipelines there are.
const PIPELINES: usize = 8;

/// The pipelines keep their values bounded by halving the means they take, outside the
/// types (scaling is no operation on a relation: k·x is not x).
fn half(v: Twist<Pa, Arm, World, Ba>) -> Twist<Pa, Arm, World, Ba> {
    Twist::assume_from_raw(v.as_coords().scale(0.5))
}

fn half_a(a: Acceleration<Pa, Arm, World, Ba>) -> Acceleration<Pa, Arm, World, Ba> {
    Acceleration::assume_from_raw(a.as_coords().scale(0.5))
}

fn half_w(w: NetWrench<Pa, Arm, Ba>) -> NetWrench<Pa, Arm, Ba> {
    NetWrench::assume_from_raw(w.as_coords().scale(0.5))
}

fn half_i(i: Inertia<Arm, Pa, Ba>) -> Inertia<Arm, Pa, Ba> {
    Inertia::assume_from_raw(i.as_coords().scale(0.5))
}

fn dyn_half(v: DynTwist) -> DynTwist {
    DynTwist::assume_from_raw(v.tags(), v.as_coords().scale(0.5))
}

fn dyn_half_a(a: DynAcceleration) -> DynAcceleration {
    DynAcceleration::assume_from_raw(a.tags(), a.as_coords().scale(0.5))
}

fn dyn_half_w(w: DynWrench) -> DynWrench {
    DynWrench::assume_from_raw(w.tags(), w.as_coords().scale(0.5))
}

fn dyn_half_i(i: DynInertia) -> DynInertia {
    DynInertia::assume_from_raw(i.tags(), i.as_coords().scale(0.5))
}

/// Runs pipeline `n` on typed values, recording intermediates (erased) in `log`.
fn step_typed(n: usize, s: &State, e: &Env, log: &mut Vec<Obs>) -> State {
    match n {
        // Twist out to another point and basis and back, and through a Plücker
        // transform and back; the mean of the two round trips.
        0 => {
            let v_pb_bb = s.v.change_point(&e.q).express_in(&e.r_ab);
            log.push(v_pb_bb.erase().into());
            let v1 = v_pb_bb
                .express_in(&e.r_ab.inverse())
                .change_point(&e.q.inverse());
            let v_hand = s.v.transform_by(&e.x_ah);
            log.push(v_hand.erase().into());
            let v2 = v_hand.transform_by(&e.x_ah.inverse());
            State {
                v: half(v1 + v2),
                ..*s
            }
        }
        // Twist composition and inverse, superposition.
        1 => {
            let v_wh = s.v.compose(&e.v_ah);
            log.push(v_wh.erase().into());
            let v_hw = v_wh.inverse();
            log.push(v_hw.erase().into());
            let back = v_hw.inverse().compose(&e.v_ah.inverse());
            State {
                v: half(back + s.v),
                ..*s
            }
        }
        // Accelerations: classical and back, coupling term, composition of moving
        // frames, change of point and basis, Plücker transform.
        2 => {
            let classical: Acceleration<Pa, Arm, World, Ba, Classical> = s.a.to_classical(&s.v);
            log.push(classical.erase().into());
            let a0 = classical.to_spatial(&s.v);
            let coupling = s.v.cross_motion(&e.v_ah);
            log.push(coupling.erase().into());
            log.push((coupling + coupling).erase().into());
            let a_wh = a0.compose_moving(&s.v, &e.a_ah, &e.v_ah);
            log.push(a_wh.erase().into());
            let v_wh = s.v.compose(&e.v_ah);
            let a_wa = a_wh.compose_moving(&v_wh, &e.a_ha, &e.v_ah.inverse());
            log.push(a_wa.erase().into());
            let a_out = a_wa.change_point(&e.q).express_in(&e.r_ab);
            log.push(a_out.erase().into());
            let a_back = a_out
                .express_in(&e.r_ab.inverse())
                .change_point(&e.q.inverse());
            let a_x = a_back.transform_by(&e.x_ah).transform_by(&e.x_ah.inverse());
            State {
                a: half_a(a_x),
                ..*s
            }
        }
        // Dynamics: momentum, gyroscopic term, Newton–Euler, energy, power, pairing.
        3 => {
            let h = s.i.momentum(&s.v);
            log.push(h.erase().into());
            let g = s.v.cross_force(&h);
            log.push(g.erase().into());
            let f = s.i.newton_euler(&s.v, &s.a);
            log.push(f.erase().into());
            log.push(s.i.kinetic_energy(&s.v).into());
            log.push(s.v.power(&f).into());
            log.push(s.v.dot(&s.w).into());
            State { w: half_w(f), ..*s }
        }
        // Wrenches: out and back by point and basis, by Plücker transform, and the
        // reaction of a wrench exerted by a body.
        4 => {
            let w_pb_bb = s.w.change_point(&e.q).express_in(&e.r_ab);
            log.push(w_pb_bb.erase().into());
            let w1 = w_pb_bb
                .express_in(&e.r_ab.inverse())
                .change_point(&e.q.inverse());
            let w_hand = s.w.transform_by(&e.x_ah);
            log.push(w_hand.erase().into());
            let w2 = w_hand.transform_by(&e.x_ah.inverse());
            let on_hand = e.w_ha.reaction();
            log.push(on_hand.erase().into());
            let by_hand = on_hand.reaction();
            log.push(
                (by_hand.into_partial() + by_hand.into_partial())
                    .erase()
                    .into(),
            );
            log.push(w2.erase().into());
            State { w: w1, ..*s }
        }
        // Inertias: a rigidly attached tool brought to the arm's point and basis and
        // lumped in; the arm's inertia through a Plücker transform and back.
        5 => {
            let tool = e
                .i_tool
                .express_in(&e.r_ab.inverse())
                .change_point(&e.q.inverse());
            log.push(tool.erase().into());
            let lumped = tool.lump_into(&tool_on_arm());
            log.push(lumped.erase().into());
            let i_hand = s.i.transform_by(&e.x_ah);
            log.push(i_hand.erase().into());
            let i_back = i_hand.transform_by(&e.x_ah.inverse());
            State {
                i: half_i(i_back + lumped),
                ..*s
            }
        }
        // Poses, orientations, positions.
        6 => {
            let x_wh = s.x.compose(&e.x_ah.inverse());
            log.push(x_wh.erase().into());
            let x_wc = x_wh * e.x_hc;
            log.push(x_wc.erase().into());
            let x = x_wc.compose(&e.x_hc.inverse()).compose(&e.x_ah);
            let r_wb = s.r.compose(&e.r_ab.inverse());
            log.push(r_wb.erase().into());
            let r = r_wb * e.r_ab;
            let q_w = e.q.express_in(&s.x.orientation());
            log.push(q_w.erase().into());
            let p_b = s.p.compose(&q_w);
            log.push(p_b.erase().into());
            let p_a = p_b.change_point(&q_w.inverse());
            let p_c = p_a.change_ref_point(&e.s);
            log.push(p_c.erase().into());
            let p_w = p_c.change_ref_point(&e.s.inverse());
            let p_local = p_w.transform_by(&s.x.inverse());
            log.push(p_local.erase().into());
            let p = p_local.transform_by(&s.x);
            log.push(s.x.position().erase().into());
            State { x, r, p, ..*s }
        }
        // Rigid relabelling of the reference body, and back.
        7 => {
            let rigid = world_on_ground();
            let v_g = s.v.rebase_rigid(&rigid);
            log.push(v_g.erase().into());
            let a_g = s.a.rebase_rigid(&rigid);
            log.push(a_g.erase().into());
            log.push(v_g.dot(&s.w).into());
            State {
                v: v_g.rebase_rigid(&rigid.flip()),
                a: a_g.rebase_rigid(&rigid.flip()),
                ..*s
            }
        }
        _ => unreachable!("pipeline index out of range"),
    }
}

/// The checked mirror of [`step_typed`]: the same operations, in the same order.
fn step_checked(n: usize, s: &DynState, e: &DynEnv, log: &mut Vec<Obs>) -> DynState {
    match n {
        0 => {
            let v_pb_bb = ok(ok(s.v.change_point(&e.q)).express_in(&e.r_ab));
            log.push(v_pb_bb.into());
            let v1 = ok(ok(v_pb_bb.express_in(&e.r_ab.inverse())).change_point(&e.q.inverse()));
            let v_hand = ok(s.v.transform_by(&e.x_ah));
            log.push(v_hand.into());
            let v2 = ok(v_hand.transform_by(&e.x_ah.inverse()));
            DynState {
                v: dyn_half(ok(v1.try_add(&v2))),
                ..*s
            }
        }
        1 => {
            let v_wh = ok(s.v.compose(&e.v_ah));
            log.push(v_wh.into());
            let v_hw = v_wh.inverse();
            log.push(v_hw.into());
            let back = ok(v_hw.inverse().compose(&e.v_ah.inverse()));
            DynState {
                v: dyn_half(ok(back.try_add(&s.v))),
                ..*s
            }
        }
        2 => {
            let classical = ok(s.a.to_classical(&s.v));
            log.push(classical.into());
            let a0 = ok(classical.to_spatial(&s.v));
            let coupling = ok(s.v.cross_motion(&e.v_ah));
            log.push(coupling.into());
            log.push(ok(coupling.try_add(&coupling)).into());
            let a_wh = ok(a0.compose_moving(&s.v, &e.a_ah, &e.v_ah));
            log.push(a_wh.into());
            let v_wh = ok(s.v.compose(&e.v_ah));
            let a_wa = ok(a_wh.compose_moving(&v_wh, &e.a_ha, &e.v_ah.inverse()));
            log.push(a_wa.into());
            let a_out = ok(ok(a_wa.change_point(&e.q)).express_in(&e.r_ab));
            log.push(a_out.into());
            let a_back = ok(ok(a_out.express_in(&e.r_ab.inverse())).change_point(&e.q.inverse()));
            let a_x = ok(ok(a_back.transform_by(&e.x_ah)).transform_by(&e.x_ah.inverse()));
            DynState {
                a: dyn_half_a(a_x),
                ..*s
            }
        }
        3 => {
            let h = ok(s.i.momentum(&s.v));
            log.push(h.into());
            let g = ok(s.v.cross_force(&h));
            log.push(g.into());
            let f = ok(s.i.newton_euler(&s.v, &s.a));
            log.push(f.into());
            log.push(ok(s.i.kinetic_energy(&s.v)).into());
            log.push(ok(s.v.power(&f)).into());
            log.push(ok(s.v.dot(&s.w)).into());
            DynState {
                w: dyn_half_w(f),
                ..*s
            }
        }
        4 => {
            let w_pb_bb = ok(ok(s.w.change_point(&e.q)).express_in(&e.r_ab));
            log.push(w_pb_bb.into());
            let w1 = ok(ok(w_pb_bb.express_in(&e.r_ab.inverse())).change_point(&e.q.inverse()));
            let w_hand = ok(s.w.transform_by(&e.x_ah));
            log.push(w_hand.into());
            let w2 = ok(w_hand.transform_by(&e.x_ah.inverse()));
            let on_hand = ok(e.w_ha.reaction());
            log.push(on_hand.into());
            let by_hand = ok(on_hand.reaction());
            let part = ok(by_hand.into_partial());
            log.push(ok(part.try_add(&part)).into());
            log.push(w2.into());
            DynState { w: w1, ..*s }
        }
        5 => {
            let tool = ok(ok(e.i_tool.express_in(&e.r_ab.inverse())).change_point(&e.q.inverse()));
            log.push(tool.into());
            let lumped = ok(tool.lump_into(&e.tool_on_arm));
            log.push(lumped.into());
            let i_hand = ok(s.i.transform_by(&e.x_ah));
            log.push(i_hand.into());
            let i_back = ok(i_hand.transform_by(&e.x_ah.inverse()));
            DynState {
                i: dyn_half_i(ok(i_back.try_add(&lumped))),
                ..*s
            }
        }
        6 => {
            let x_wh = ok(s.x.compose(&e.x_ah.inverse()));
            log.push(x_wh.into());
            let x_wc = ok(x_wh.compose(&e.x_hc));
            log.push(x_wc.into());
            let x = ok(ok(x_wc.compose(&e.x_hc.inverse())).compose(&e.x_ah));
            let r_wb = ok(s.r.compose(&e.r_ab.inverse()));
            log.push(r_wb.into());
            let r = ok(r_wb.compose(&e.r_ab));
            let q_w = ok(e.q.express_in(&s.x.orientation()));
            log.push(q_w.into());
            let p_b = ok(s.p.compose(&q_w));
            log.push(p_b.into());
            let p_a = ok(p_b.change_point(&q_w.inverse()));
            let p_c = ok(p_a.change_ref_point(&e.s));
            log.push(p_c.into());
            let p_w = ok(p_c.change_ref_point(&e.s.inverse()));
            let p_local = ok(p_w.transform_by(&s.x.inverse()));
            log.push(p_local.into());
            let p = ok(p_local.transform_by(&s.x));
            log.push(s.x.position().into());
            DynState { x, r, p, ..*s }
        }
        7 => {
            let rigid = e.world_on_ground;
            let v_g = ok(s.v.rebase_rigid(&rigid));
            log.push(v_g.into());
            let a_g = ok(s.a.rebase_rigid(&rigid));
            log.push(a_g.into());
            log.push(ok(v_g.dot(&s.w)).into());
            DynState {
                v: ok(v_g.rebase_rigid(&rigid.flip())),
                a: ok(a_g.rebase_rigid(&rigid.flip())),
                ..*s
            }
        }
        _ => unreachable!("pipeline index out of range"),
    }
}

/// Runs `steps` on the typed state and on its erased twin, comparing after each step.
fn run_both(state: State, env: &Env, steps: &[usize]) -> Result<(), TestCaseError> {
    let denv = env.erase();
    let (mut typed, mut checked) = (state, state.erase());
    for (k, &n) in steps.iter().enumerate() {
        let (mut typed_log, mut checked_log) = (Vec::new(), Vec::new());
        typed = step_typed(n, &typed, env, &mut typed_log);
        checked = step_checked(n, &checked, &denv, &mut checked_log);
        prop_assert_eq!(
            &typed_log,
            &checked_log,
            "intermediates differ at step {} (pipeline {})",
            k,
            n
        );
        prop_assert_eq!(
            typed.erase(),
            checked,
            "states differ after step {} (pipeline {})",
            k,
            n
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(config())]

    // Both layers call the same arithmetic kernels and derive the same result tags
    // from the same rules, so for any well-typed sequence of operations the erased
    // typed result must equal the checked result exactly, after every step; and the
    // checked twin must accept every operation the compiler accepted.
    #[test]
    fn typed_and_checked_agree_on_random_operation_sequences(
        state in state(),
        env in env(),
        steps in vec(0..PIPELINES, 1..8),
    ) {
        run_both(state, &env, &steps)?;
    }

    // The same, with every pipeline run once in order, so that every operation kind is
    // exercised in every case rather than only when the random sequence hits it.
    #[test]
    fn typed_and_checked_agree_on_every_pipeline(state in state(), env in env()) {
        let all: Vec<usize> = (0..PIPELINES).collect();
        run_both(state, &env, &all)?;
    }
}

// ---------------------------------------------------------------------------------
// Property 2: algebraic laws
// ---------------------------------------------------------------------------------

/// Requires `got ≈ want` component-wise within `TOL · max(scale, 1)`.
fn close(what: &str, got: &[f64], want: &[f64], scale: f64) -> Result<(), TestCaseError> {
    prop_assert_eq!(got.len(), want.len());
    let err = got
        .iter()
        .zip(want)
        .map(|(g, w)| (g - w).abs())
        .fold(0.0, f64::max);
    let bound = TOL * scale.max(1.0);
    prop_assert!(
        err <= bound,
        "{}: got {:?}, want {:?}: error {:e} > {:e}",
        what,
        got,
        want,
        err,
        bound
    );
    Ok(())
}

fn m6(m: &MotionCoords) -> Vec<f64> {
    m.angular.iter().chain(m.linear.iter()).copied().collect()
}

fn f6(f: &ForceCoords) -> Vec<f64> {
    f.moment.iter().chain(f.force.iter()).copied().collect()
}

fn i13(i: &InertiaCoords) -> Vec<f64> {
    i.rotational
        .iter()
        .chain(i.first_moment.iter())
        .copied()
        .chain([i.mass])
        .collect()
}

fn pose12(x: &PoseCoords) -> Vec<f64> {
    x.rotation
        .matrix()
        .iter()
        .chain(x.translation.iter())
        .copied()
        .collect()
}

fn norm_m(m: &MotionCoords) -> f64 {
    m.angular.norm() + m.linear.norm()
}

fn norm_f(f: &ForceCoords) -> f64 {
    f.moment.norm() + f.force.norm()
}

fn norm_i(i: &InertiaCoords) -> f64 {
    i.rotational.norm() + i.first_moment.norm() + i.mass
}

/// The 6×6 matrix (angular first, `[ω; v]`) of the motion transform by `x`, built by
/// transforming unit vectors.
fn motion_matrix(x: &PoseCoords) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for j in 0..6 {
        let e = Vector6::<f64>::ith(j, 1.0);
        let u = MotionCoords {
            angular: e.fixed_rows::<3>(0).into_owned(),
            linear: e.fixed_rows::<3>(3).into_owned(),
        };
        m.set_column(j, &Vector6::from_iterator(m6(&u.transform(x))));
    }
    m
}

/// The 6×6 matrix (moment first, `[n; f]`) of the force transform by `x`.
fn force_matrix(x: &PoseCoords) -> Matrix6<f64> {
    let mut m = Matrix6::zeros();
    for j in 0..6 {
        let e = Vector6::<f64>::ith(j, 1.0);
        let u = ForceCoords {
            moment: e.fixed_rows::<3>(0).into_owned(),
            force: e.fixed_rows::<3>(3).into_owned(),
        };
        m.set_column(j, &Vector6::from_iterator(f6(&u.transform(x))));
    }
    m
}

proptest! {
    #![proptest_config(config())]

    // X_AB · X_BA = X_AA and X_BA · X_AB = X_BB: a pose composed with its inverse is
    // the identity (up to rounding), in either order.
    #[test]
    fn pose_compose_inverse_is_identity(x in pose::<Fa, Hand>()) {
        let id = PoseCoords::identity();
        let scale = 1.0 + x.as_coords().translation.norm();
        let right: Pose<Hand, Hand> = x.compose(&x.inverse());
        close("X·X⁻¹", &pose12(right.as_coords()), &pose12(&id), scale)?;
        let left: Pose<Fa, Fa> = x.inverse().compose(&x);
        close("X⁻¹·X", &pose12(left.as_coords()), &pose12(&id), scale)?;
    }

    // R_AB · R_BA = R_AA: an orientation composed with its inverse is the identity.
    #[test]
    fn orientation_compose_inverse_is_identity(r in orientation::<Ba, Bb>()) {
        let id = Orientation::<Bb, Bb>::identity();
        let right: Orientation<Bb, Bb> = r.compose(&r.inverse());
        close("R·R⁻¹", right.as_coords().matrix().as_slice(), id.as_coords().matrix().as_slice(), 1.0)?;
        let left: Orientation<Ba, Ba> = r.inverse().compose(&r);
        close("R⁻¹·R", left.as_coords().matrix().as_slice(), id.as_coords().matrix().as_slice(), 1.0)?;
    }

    // p_AB + p_BA = p_AA = 0 and V_AB + V_BA = V_AA = 0. Both are x + (−x), which is
    // exactly zero in floating point.
    #[test]
    fn position_and_twist_compose_inverse_is_zero(
        p in position::<Pb, Pa, Ba>(),
        v in twist::<Pa, Hand, Arm, Ba>(),
    ) {
        let p0: Position<Pa, Pa, Ba> = p.compose(&p.inverse());
        prop_assert_eq!(p0, Position::zero());
        let v0: Twist<Pa, Arm, Arm, Ba> = v.compose(&v.inverse());
        prop_assert_eq!(v0, Twist::zero());
    }

    // Moving the reference point to q and back to the original point (by −q) changes
    // nothing: the shifts for twists, spatial accelerations, wrenches and inertias are
    // invertible with inverse the shift by the reversed position.
    #[test]
    fn change_point_round_trip_is_identity(
        q in position::<Pb, Pa, Ba>(),
        v in twist::<Pa, Arm, World, Ba>(),
        a in accel::<Pa, Arm, World, Ba>(),
        w in wrench::<Pa, Arm, Net, Ba>(),
        i in inertia::<Arm, Pa, Ba>(),
    ) {
        let d = 1.0 + q.norm();
        let v2 = v.change_point(&q).change_point(&q.inverse());
        close("twist", &m6(v2.as_coords()), &m6(v.as_coords()), norm_m(v.as_coords()) * d)?;
        let a2 = a.change_point(&q).change_point(&q.inverse());
        close("acceleration", &m6(a2.as_coords()), &m6(a.as_coords()), norm_m(a.as_coords()) * d)?;
        let w2 = w.change_point(&q).change_point(&q.inverse());
        close("wrench", &f6(w2.as_coords()), &f6(w.as_coords()), norm_f(w.as_coords()) * d)?;
        let i2 = i.change_point(&q).change_point(&q.inverse());
        close("inertia", &i13(i2.as_coords()), &i13(i.as_coords()), norm_i(i.as_coords()) * d * d)?;
    }

    // The pairing ω·n + v·f is a scalar (power): it does not depend on the basis the
    // twist and wrench are expressed in, because rotations are orthogonal.
    #[test]
    fn dot_is_invariant_under_express_in(
        v in twist::<Pa, Arm, World, Ba>(),
        w in wrench::<Pa, Arm, Net, Ba>(),
        r in orientation::<Ba, Bb>(),
    ) {
        let before = v.dot(&w);
        let after = v.express_in(&r).dot(&w.express_in(&r));
        let scale = norm_m(v.as_coords()) * norm_f(w.as_coords());
        close("v·w", &[after], &[before], scale)?;
        // Power is the same pairing, for a twist relative to an inertial body.
        prop_assert_eq!(v.power(&w).to_bits(), before.to_bits());
    }

    // Forces transform as the dual of motions (X* = X⁻ᵀ), so the pairing is invariant
    // under a Plücker transform: (X v)·(X* f) = v·f.
    #[test]
    fn dot_is_invariant_under_transform_by(
        v in twist::<Pa, Arm, World, Ba>(),
        w in wrench::<Pa, Arm, Net, Ba>(),
        x in pose::<Fa, Hand>(),
    ) {
        let before = v.dot(&w);
        let vt: Twist<Hand, Arm, World, Hand> = v.transform_by(&x);
        let wt: Wrench<Hand, Arm, Net, Hand> = w.transform_by(&x);
        let after = vt.dot(&wt);
        let d = 1.0 + x.as_coords().translation.norm();
        let scale = norm_m(v.as_coords()) * norm_f(w.as_coords()) * d * d;
        close("(Xv)·(X*w)", &[after], &[before], scale)?;
    }

    // A Plücker transform by the pose of {a} in {b} is a change of point to {b}'s
    // origin (in [a]) followed by a change of basis to [b]: both describe the same
    // vector at the same point in the same basis.
    #[test]
    fn transform_by_equals_change_point_then_express_in(
        v in twist::<Pa, Arm, World, Ba>(),
        a in accel::<Pa, Arm, World, Ba>(),
        w in wrench::<Pa, Arm, Net, Ba>(),
        i in inertia::<Arm, Pa, Ba>(),
        x in pose::<Fa, Hand>(),
    ) {
        // The destination origin relative to the source origin, in the source axes.
        let p: Position<Hand, Pa, Ba> = x.inverse().position();
        let r: Orientation<Ba, Hand> = x.orientation();
        let d = 1.0 + p.norm();

        let lhs: Twist<Hand, Arm, World, Hand> = v.transform_by(&x);
        let rhs: Twist<Hand, Arm, World, Hand> = v.change_point(&p).express_in(&r);
        close("twist", &m6(lhs.as_coords()), &m6(rhs.as_coords()), norm_m(v.as_coords()) * d)?;

        let lhs: Acceleration<Hand, Arm, World, Hand> = a.transform_by(&x);
        let rhs: Acceleration<Hand, Arm, World, Hand> = a.change_point(&p).express_in(&r);
        close("acceleration", &m6(lhs.as_coords()), &m6(rhs.as_coords()), norm_m(a.as_coords()) * d)?;

        let lhs: Wrench<Hand, Arm, Net, Hand> = w.transform_by(&x);
        let rhs: Wrench<Hand, Arm, Net, Hand> = w.change_point(&p).express_in(&r);
        close("wrench", &f6(lhs.as_coords()), &f6(rhs.as_coords()), norm_f(w.as_coords()) * d)?;

        let lhs: Inertia<Arm, Hand, Hand> = i.transform_by(&x);
        let rhs: Inertia<Arm, Hand, Hand> = i.change_point(&p).express_in(&r);
        close("inertia", &i13(lhs.as_coords()), &i13(rhs.as_coords()), norm_i(i.as_coords()) * d * d)?;
    }

    // The duality as matrices: the force transform is the inverse transpose of the
    // motion transform, X*ᵀ·X = I. Also the motion transform of a composition is the
    // product of the transforms (matrix order, like `compose`).
    #[test]
    fn force_transform_is_inverse_transpose_of_motion_transform(
        x in pose_coords(),
        y in pose_coords(),
    ) {
        let xm = motion_matrix(&x);
        let xf = force_matrix(&x);
        let d = 1.0 + x.translation.norm();
        let prod = xf.transpose() * xm;
        close("X*ᵀ·X", prod.as_slice(), Matrix6::<f64>::identity().as_slice(), d * d)?;
        let composed = motion_matrix(&x.compose(&y));
        let product = xm * motion_matrix(&y);
        let d2 = d * (1.0 + y.translation.norm());
        close("X(x·y)", composed.as_slice(), product.as_slice(), d2 * d2)?;
    }

    // Newton–Euler, f = I·a + v ×* (I·v): the gyroscopic term does no work
    // (v·(v ×* h) = 0), so the power of the net wrench is vᵀ·I·a, the rate of change of
    // the kinetic energy ½ vᵀ·I·v for a constant spatial inertia.
    #[test]
    fn newton_euler_power_equals_kinetic_energy_rate(
        i in inertia::<Arm, Pa, Ba>(),
        v in twist::<Pa, Arm, World, Ba>(),
        a in accel::<Pa, Arm, World, Ba>(),
    ) {
        let f = i.newton_euler(&v, &a);
        let power = v.dot(&f);
        let rate = v.as_coords().dot(&i.as_coords().apply(a.as_coords()));
        let (nv, ni) = (norm_m(v.as_coords()), norm_i(i.as_coords()));
        let scale = nv * ni * (norm_m(a.as_coords()) + nv * nv);
        close("v·f", &[power], &[rate], scale)?;
        // The term alone (its coordinates: a term is no wrench).
        let gyro = v.as_coords().dot(v.cross_force(&i.momentum(&v)).as_coords());
        close("v·(v ×* Iv)", &[gyro], &[0.0], nv * nv * nv * ni)?;
        prop_assert_eq!(v.power(&f).to_bits(), power.to_bits());
    }

    // `*` on poses and orientations is composition in matrix order, nothing else.
    #[test]
    fn mul_agrees_with_compose(
        x_ah in pose::<Fa, Hand>(),
        x_hc in pose::<Fc, Hand>(),
        r_ab in orientation::<Ba, Bb>(),
        r_bw in orientation::<Bb, World>(),
    ) {
        let x_ca = x_hc.inverse();
        let by_mul: Pose<Fa, Fc> = x_ca * x_ah;
        prop_assert_eq!(by_mul, x_ca.compose(&x_ah));
        let by_mul: Orientation<Ba, World> = r_bw * r_ab;
        prop_assert_eq!(by_mul, r_bw.compose(&r_ab));
    }

    // Relabelling with a rigid-attachment proof changes tags only: rigidly attached
    // bodies have the same motion, and a lumped body keeps its mass distribution.
    #[test]
    fn rigid_relabelling_keeps_coordinates(
        v in twist::<Pa, Arm, World, Ba>(),
        a in accel::<Pa, Arm, World, Ba>(),
        i in inertia::<Tool, Pa, Ba>(),
    ) {
        let rigid = world_on_ground();
        let vg: Twist<Pa, Arm, Ground, Ba> = v.rebase_rigid(&rigid);
        prop_assert_eq!(vg.as_coords(), v.as_coords());
        let ag: Acceleration<Pa, Arm, Ground, Ba> = a.rebase_rigid(&rigid);
        prop_assert_eq!(ag.as_coords(), a.as_coords());
        let lumped: Inertia<Arm, Pa, Ba> = i.lump_into(&tool_on_arm());
        prop_assert_eq!(lumped.as_coords(), i.as_coords());
        // The checked twin relabels the same way.
        prop_assert_eq!(ok(v.erase().rebase_rigid(&rigid.erase())), vg.erase());
        prop_assert_eq!(ok(i.erase().lump_into(&tool_on_arm().erase())), lumped.erase());
    }
}

// ---------------------------------------------------------------------------------
// Property 3: the G3 boundary
// ---------------------------------------------------------------------------------

proptest! {
    #![proptest_config(config())]

    // erase() attaches exactly the type's tags, so try_typed back to the same type
    // succeeds and returns the same value; try_typed to a type that differs in any one
    // tag must fail with G3.
    #[test]
    fn try_typed_round_trips_and_rejects_one_changed_tag(
        v in twist::<Pa, Arm, World, Ba>(),
        which in 0..4usize,
    ) {
        let d = v.erase();
        prop_assert_eq!(d.try_typed::<Pa, Arm, World, Ba>(), Ok(v));
        let changed = match which {
            0 => d.try_typed::<Pb, Arm, World, Ba>().map(|t| t.erase()),
            1 => d.try_typed::<Pa, Hand, World, Ba>().map(|t| t.erase()),
            2 => d.try_typed::<Pa, Arm, Ground, Ba>().map(|t| t.erase()),
            _ => d.try_typed::<Pa, Arm, World, Bb>().map(|t| t.erase()),
        };
        match changed {
            Ok(t) => prop_assert!(false, "try_typed accepted {:?} with a changed tag", t),
            Err(e) => prop_assert_eq!(e.rule(), RuleId::G3),
        }
    }

    // A runtime tag is its kind plus its name, so a checked twist whose tags were
    // interned from names at runtime enters the typed world exactly when every name
    // matches the requested markers' names (and fails with G3 otherwise).
    #[test]
    fn try_typed_succeeds_exactly_when_tags_match(
        coords in motion_coords(),
        at in 0..3usize,
        of in 0..3usize,
        wrt in 0..3usize,
        basis in 0..3usize,
    ) {
        let mut names = Names::new();
        let points = ["pa", "pb", "world"];
        let bodies = ["arm", "hand", "world"];
        let bases = ["ba", "bb", "world"];
        // The world is the inertial body: named through world_body(), never body().
        let mut body = |i: usize| match bodies[i] {
            "world" => names.world_body(),
            name => names.body(name).expect("valid name"),
        };
        let (of_tag, wrt_tag) = (body(of), body(wrt));
        let tags = MotionTags {
            at: names.point(points[at]).expect("valid name"),
            of: of_tag,
            wrt: wrt_tag,
            basis: names.basis(bases[basis]).expect("valid name"),
        };
        let d = DynTwist::assume_from_raw(tags, coords);
        // The requested type: Twist<Pa, Arm, World, Ba>.
        let matches = (at, of, wrt, basis) == (0, 0, 2, 0);
        match d.try_typed::<Pa, Arm, World, Ba>() {
            Ok(t) => {
                prop_assert!(matches, "accepted {:?}", d);
                prop_assert_eq!(t.erase(), d);
                prop_assert_eq!(t.as_coords(), &coords);
            }
            Err(e) => {
                prop_assert!(!matches, "rejected {:?}: {}", d, e);
                prop_assert_eq!(e.rule(), RuleId::G3);
            }
        }
    }
}
