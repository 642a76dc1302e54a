//! The worked example of the seed thesis (section 3.3.2, eqs. 3.14 to 3.31): KDL's
//! forward velocity and acceleration recursion, written with the typed API.
//!
//! At step i the predecessor twist `Twist(joint_{i-1}|Body_{i-1}, Body_w, [root_{i-1}])`
//! (3.16) has its point changed to `joint_i` (3.17, 3.18) and its coordinates changed
//! from `[root_{i-1}]` to `[root_i]` (3.19, 3.20), and is then composed with the joint
//! twist `Twist(joint_i|Body_i, Body_{i-1}, [root_i])` (3.15) into
//! `Twist(joint_i|Body_i, Body_w, [root_i])` (3.21, 3.22). The acceleration follows the
//! same path, with the bias term `v_i × S·q̇` superposed (3.23 to 3.31).
//!
//! Leaving out the change of point, or the change of coordinates, does not compile
//! (`tests/ui/T2_seed_missing_change_point.rs`, `..._change_coordinates.rs`).
#![allow(dead_code)]
include!("ui/support/vocabulary.rs");

use nalgebra::{Matrix3, Matrix6, Rotation3, Vector6};

/// One velocity step of the recursion, generic over the step's markers: every line is
/// type-checked for any link pair (the RNEA's per-joint step has this shape).
fn velocity_step<Jp: Point, Ji: Point, Bp: Body, Bi: Body, Bw: Body, Rp: Basis, Ri: Basis>(
    v_prev: &Twist<Jp, Bp, Bw, Rp>,  // (3.16)
    p_joint: &Position<Ji, Jp, Rp>,  // joint_i relative to joint_{i-1}, in [root_{i-1}]
    r_prev: &Orientation<Rp, Ri>,    // [root_{i-1}] relative to [root_i]
    v_joint: &Twist<Ji, Bi, Bp, Ri>, // (3.15): S_i·q̇_i
) -> (Twist<Ji, Bp, Bw, Ri>, Twist<Ji, Bi, Bw, Ri>) {
    let v_cp: Twist<Ji, Bp, Bw, Rp> = v_prev.change_point(p_joint); // (3.17), (3.18)
    let v_cc: Twist<Ji, Bp, Bw, Ri> = v_cp.express_in(r_prev); // (3.19), (3.20)
    // (3.21), (3.22), in matrix order: V(w→i-1) then V(i-1→i).
    let v_i: Twist<Ji, Bi, Bw, Ri> = v_cc.compose(v_joint);
    (v_cc, v_i)
}

/// One acceleration step (3.23 to 3.31).
fn acceleration_step<Jp: Point, Ji: Point, Bp: Body, Bi: Body, Bw: Body, Rp: Basis, Ri: Basis>(
    a_prev: &Acceleration<Jp, Bp, Bw, Rp>, // (3.26)
    p_joint: &Position<Ji, Jp, Rp>,
    r_prev: &Orientation<Rp, Ri>,
    v_cc: &Twist<Ji, Bp, Bw, Ri>,
    a_joint: &Acceleration<Ji, Bi, Bp, Ri>, // (3.25): S_i·q̈_i
    v_joint: &Twist<Ji, Bi, Bp, Ri>,
) -> Acceleration<Ji, Bi, Bw, Ri> {
    let a_cp = a_prev.change_point(p_joint); // (3.27), (3.28)
    let a_cc: Acceleration<Ji, Bp, Bw, Ri> = a_cp.express_in(r_prev); // (3.29), (3.30)
    let a_i = a_cc.compose_moving(v_cc, a_joint, v_joint); // (3.31)

    // (3.23), (3.24): a_i = a_cc (compose) a_J (superpose) bias, bias = v_i × S·q̇.
    // v_i × vJ = v_cc × vJ because vJ × vJ = 0; cross_motion types it as a term of
    // A(Body_i wrt Body_w) at joint_i in [root_i] (T8, A1): a contribution, not the
    // acceleration itself ...
    let bias: Term<Acceleration<Ji, Bi, Bw, Ri>> = v_cc.cross_motion(v_joint);
    // ... so taken off a_i (outside the types: a term never adds to a relation), what
    // remains is the plain sum of a_cc and a_J: the composition is a sum only once the
    // bias is accounted for. (Equal up to rounding: (a + b + c) - c is not bit-equal to
    // a + b.)
    let without_bias = a_i.as_coords().sub(bias.as_coords());
    let plain_sum = a_cc.as_coords().add(a_joint.as_coords());
    let scale = 1.0 + plain_sum.angular.norm() + plain_sum.linear.norm();
    assert!((without_bias.angular - plain_sum.angular).norm() < 1e-15 * scale);
    assert!((without_bias.linear - plain_sum.linear).norm() < 1e-15 * scale);
    a_i
}

fn revolute_z(rate: f64) -> MotionCoords {
    MotionCoords {
        angular: Vector3::new(0.0, 0.0, rate),
        linear: Vector3::zeros(),
    }
}

/// The 2R planar arm: joint_1 at the world origin, joint_2 at `l1` along body 1's x
/// axis, both axes along z; [root_i] are body i's axes (rotated by q1, q1 + q2).
#[test]
fn planar_two_link_arm_matches_the_closed_form() {
    let (l1, q2) = (0.7, 0.4);
    let (qd1, qd2, qdd1, qdd2) = (1.3, -0.6, 0.8, 2.1);

    // Step 1: from the world (at rest) to body 1, joint_1 at the world origin.
    let v_world = Twist::<World, World, World, World>::zero();
    let a_world = Acceleration::<World, World, World, World>::zero();
    let p_w_j1 = Position::<Joint1, World, World>::assume_from_raw(Vector3::zeros());
    let r_w_root1 = Orientation::<World, Root1>::assume_from_axis_angle(&Vector3::z_axis(), -0.25);
    let vj1 = Twist::<Joint1, Body1, World, Root1>::assume_from_raw(revolute_z(qd1));
    let aj1 = Acceleration::<Joint1, Body1, World, Root1>::assume_from_raw(revolute_z(qdd1));
    let (v_cc1, v1) = velocity_step(&v_world, &p_w_j1, &r_w_root1, &vj1);
    let a1 = acceleration_step(&a_world, &p_w_j1, &r_w_root1, &v_cc1, &aj1, &vj1);
    assert_eq!(v1.as_coords(), &revolute_z(qd1));
    assert_eq!(a1.as_coords(), &revolute_z(qdd1));

    // Step 2: from body 1 to body 2.
    let p_j1_j2 = Position::<Joint2, Joint1, Root1>::assume_from_raw(Vector3::new(l1, 0.0, 0.0));
    let r_root1_root2 =
        Orientation::<Root1, Root2>::assume_from_axis_angle(&Vector3::z_axis(), -q2);
    let vj2 = Twist::<Joint2, Body2, Body1, Root2>::assume_from_raw(revolute_z(qd2));
    let aj2 = Acceleration::<Joint2, Body2, Body1, Root2>::assume_from_raw(revolute_z(qdd2));
    let (v_cc2, v2) = velocity_step(&v1, &p_j1_j2, &r_root1_root2, &vj2);
    let a2: Acceleration<Joint2, Body2, World, Root2> =
        acceleration_step(&a1, &p_j1_j2, &r_root1_root2, &v_cc2, &aj2, &vj2);

    // Closed form, in [root_2]: ω2 = q̇1 + q̇2; joint_2 moves at q̇1·l1 along body 1's y.
    let to_root2 = |x: f64, y: f64| {
        Vector3::new(
            x * q2.cos() + y * q2.sin(),
            -x * q2.sin() + y * q2.cos(),
            0.0,
        )
    };
    let v2 = v2.as_coords();
    assert!((v2.angular - Vector3::new(0.0, 0.0, qd1 + qd2)).norm() < 1e-15);
    assert!((v2.linear - to_root2(0.0, qd1 * l1)).norm() < 1e-15);
    // Spatial acceleration at joint_2: α = q̈1 + q̈2; linear part = classical acceleration
    // of the point minus ω2 × v = (q̈1·l1 ŷ − q̇1²·l1 x̂) + (q̇1 + q̇2)·q̇1·l1 x̂, in [root_1].
    let a2 = a2.as_coords();
    assert!((a2.angular - Vector3::new(0.0, 0.0, qdd1 + qdd2)).norm() < 1e-15);
    assert!((a2.linear - to_root2(qd1 * qd2 * l1, qdd1 * l1)).norm() < 1e-14);
}

/// The Plücker motion transform as a 6×6 matrix (angular first), written independently
/// of the crate's kernels: X = [E, 0; −E·[p]×, E], for a frame at p (in the old axes)
/// whose axes E maps old coordinates to new ones.
fn plucker(e: &Matrix3<f64>, p: &Vector3<f64>) -> Matrix6<f64> {
    let mut x = Matrix6::zeros();
    x.fixed_view_mut::<3, 3>(0, 0).copy_from(e);
    x.fixed_view_mut::<3, 3>(3, 3).copy_from(e);
    x.fixed_view_mut::<3, 3>(3, 0)
        .copy_from(&(-e * p.cross_matrix()));
    x
}

fn six(m: &MotionCoords) -> Vector6<f64> {
    Vector6::new(
        m.angular.x,
        m.angular.y,
        m.angular.z,
        m.linear.x,
        m.linear.y,
        m.linear.z,
    )
}

/// A spatial three-step chain with skewed axes against Featherstone's recursion in 6×6
/// matrices: v_i = X_i·v_{i-1} + vJ_i, a_i = X_i·a_{i-1} + aJ_i + v_i ×ₘ vJ_i.
#[test]
fn spatial_chain_matches_featherstone_in_plucker_matrices() {
    let axes = [
        Vector3::new(0.2, 0.9, 0.4),
        Vector3::new(-0.5, 0.1, 0.8),
        Vector3::new(0.3, -0.7, 0.6),
    ];
    let offsets = [
        Vector3::new(0.1, -0.2, 0.3),
        Vector3::new(0.4, 0.05, -0.1),
        Vector3::new(-0.2, 0.3, 0.25),
    ];
    let joint = |k: usize, rate: f64, slide: f64| MotionCoords {
        angular: axes[k].normalize() * rate,
        linear: axes[(k + 1) % 3].normalize() * slide,
    };
    let rot = |k: usize| {
        Orientation::<World, World>::assume_from_axis_angle(
            &nalgebra::Unit::new_normalize(axes[(k + 2) % 3]),
            0.3 + 0.2 * k as f64,
        )
    };
    let rotation = |k: usize| -> Rotation3<f64> { *rot(k).as_coords() };

    // Typed: world → body_1 → body_2 → tool (three steps, each its own markers).
    let v0 = Twist::<Elbow, Base, World, BaseAxes>::assume_from_raw(joint(0, 0.9, 0.1));
    let a0 = Acceleration::<Elbow, Base, World, BaseAxes>::assume_from_raw(joint(1, -0.4, 0.3));
    let p1 = Position::<Joint1, Elbow, BaseAxes>::assume_from_raw(offsets[0]);
    let r1 = Orientation::<BaseAxes, Root1>::assume_from_raw(rotation(0));
    let vj1 = Twist::<Joint1, Body1, Base, Root1>::assume_from_raw(joint(1, 1.1, 0.0));
    let aj1 = Acceleration::<Joint1, Body1, Base, Root1>::assume_from_raw(joint(2, 0.5, 0.0));
    let (vc1, v1) = velocity_step(&v0, &p1, &r1, &vj1);
    let a1 = acceleration_step(&a0, &p1, &r1, &vc1, &aj1, &vj1);
    let p2 = Position::<Joint2, Joint1, Root1>::assume_from_raw(offsets[1]);
    let r2 = Orientation::<Root1, Root2>::assume_from_raw(rotation(1));
    let vj2 = Twist::<Joint2, Body2, Body1, Root2>::assume_from_raw(joint(2, -0.7, 0.2));
    let aj2 = Acceleration::<Joint2, Body2, Body1, Root2>::assume_from_raw(joint(0, 1.7, -0.3));
    let (vc2, v2) = velocity_step(&v1, &p2, &r2, &vj2);
    let a2 = acceleration_step(&a1, &p2, &r2, &vc2, &aj2, &vj2);
    let p3 = Position::<Ee, Joint2, Root2>::assume_from_raw(offsets[2]);
    let r3 = Orientation::<Root2, ToolAxes>::assume_from_raw(rotation(2));
    let vj3 = Twist::<Ee, Tool, Body2, ToolAxes>::assume_from_raw(joint(0, 0.4, 0.0));
    let aj3 = Acceleration::<Ee, Tool, Body2, ToolAxes>::assume_from_raw(joint(1, -1.2, 0.0));
    let (vc3, v3) = velocity_step(&v2, &p3, &r3, &vj3);
    let a3: Acceleration<Ee, Tool, World, ToolAxes> =
        acceleration_step(&a2, &p3, &r3, &vc3, &aj3, &vj3);

    // Featherstone in 6×6 matrices.
    let crm = |v: &Vector6<f64>| {
        let (w, l) = (
            Vector3::new(v[0], v[1], v[2]),
            Vector3::new(v[3], v[4], v[5]),
        );
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&w.cross_matrix());
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&w.cross_matrix());
        m.fixed_view_mut::<3, 3>(3, 0).copy_from(&l.cross_matrix());
        m
    };
    let (mut v, mut a) = (six(v0.as_coords()), six(a0.as_coords()));
    let vjs = [
        six(vj1.as_coords()),
        six(vj2.as_coords()),
        six(vj3.as_coords()),
    ];
    let ajs = [
        six(aj1.as_coords()),
        six(aj2.as_coords()),
        six(aj3.as_coords()),
    ];
    for k in 0..3 {
        let x = plucker(rotation(k).matrix(), &offsets[k]);
        v = x * v + vjs[k];
        a = x * a + ajs[k] + crm(&v) * vjs[k];
    }
    assert!((six(v3.as_coords()) - v).norm() < 1e-13, "{v3:?} vs {v}");
    assert!((six(a3.as_coords()) - a).norm() < 1e-13, "{a3:?} vs {a}");
}

/// The same recursion in the checked twin, on runtime names: identical numbers and tags.
#[test]
fn checked_twin_of_the_recursion_agrees() {
    let (l1, q2, qd1, qd2) = (0.7, 0.4, 1.3, -0.6);
    let v1 = Twist::<Joint1, Body1, World, Root1>::assume_from_raw(revolute_z(qd1));
    let p = Position::<Joint2, Joint1, Root1>::assume_from_raw(Vector3::new(l1, 0.0, 0.0));
    let r = Orientation::<Root1, Root2>::assume_from_axis_angle(&Vector3::z_axis(), -q2);
    let vj = Twist::<Joint2, Body2, Body1, Root2>::assume_from_raw(revolute_z(qd2));
    let (_, typed) = velocity_step(&v1, &p, &r, &vj);
    let checked = v1
        .erase()
        .change_point(&p.erase())
        .and_then(|v| v.express_in(&r.erase()))
        .and_then(|v| v.compose(&vj.erase()))
        .expect("the recursion is well-formed");
    assert_eq!(typed.erase(), checked);
    assert_eq!(
        checked.relation().to_string(),
        "Twist(joint_2|body_2, world, [root_2])"
    );
}
