//! semdyn as the referee of your own dynamics code: a gravity and mass-matrix model of
//! the two-link planar arm written by hand (models/synthetic/planar2.urdf), checked
//! against semdyn on the arm's golden states; then the same code with link1's CoM
//! measured from the elbow (the CoM read in the child joint's frame, as KDL's segment
//! tip frame has it), which the referee names.
//!
//! `cargo run --example referee`

use semdyn::diagnose::Kind;
use semdyn::testing::{Closures, Referee};

/// The planar arm by hand, with link1's CoM at `lc1` from the shoulder:
/// g = −g₀[(m1 lc1 + m2 l1) cos q1 + m2 lc2 cos(q1 + q2), m2 lc2 cos(q1 + q2)], and M of
/// two rods turning about parallel axes.
fn planar2(lc1: f64) -> Closures {
    let (m1, m2, l1, lc2, i1, i2, g0) =
        (2.0, 1.5, 0.5, 0.2, 0.041_866_666_666_666_67, 0.02015, 9.81);
    Closures::new(format!("planar2 by hand, lc1 = {lc1} m"))
        .with_gravity(move |q| {
            let (c1, c12) = (q[0].cos(), (q[0] + q[1]).cos());
            vec![
                -g0 * ((m1 * lc1 + m2 * l1) * c1 + m2 * lc2 * c12),
                -g0 * m2 * lc2 * c12,
            ]
        })
        .with_mass_matrix(move |q| {
            let c2 = q[1].cos();
            let m22 = i2 + m2 * lc2 * lc2;
            let m12 = m22 + m2 * l1 * lc2 * c2;
            let m11 = i1 + m1 * lc1 * lc1 + m22 + m2 * l1 * l1 + 2.0 * m2 * l1 * lc2 * c2;
            vec![vec![m11, m12], vec![m12, m22]]
        })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let referee = Referee::case("synthetic_planar2")?;

    let right = referee.check(&mut planar2(0.25))?;
    println!("{right}\n");
    assert!(right.passed());

    // link1's CoM is 0.25 m out from the shoulder; from the elbow's frame it reads
    // 0.5 + 0.25 m.
    let wrong = referee.check(&mut planar2(0.75))?;
    println!("{wrong}");
    assert!(!wrong.passed());
    assert_eq!(wrong.kind(), Some(Kind::ComInChildJointFrame));
    Ok(())
}
