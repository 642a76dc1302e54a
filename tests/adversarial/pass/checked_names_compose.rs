// PASS: the checked twin from runtime names: reversed order refused (P4), right order composed.
#![allow(unused_imports, unused_variables, dead_code)]
use nalgebra::{Matrix3, Rotation3, Vector3};
use semdyn::semantics::*;
use semdyn::checked::{DynPosition, Names};
fn main() {
    let mut names = Names::new();
    let (shoulder, elbow, wrist) = (names.point("shoulder").unwrap(), names.point("elbow").unwrap(), names.point("wrist").unwrap());
    let world = names.world_basis();
    let p_ew = DynPosition::assume_from_raw(PositionTags { of: wrist, wrt: elbow, basis: world }, Vector3::new(0.3, 0.0, 0.0));
    let p_se = DynPosition::assume_from_raw(PositionTags { of: elbow, wrt: shoulder, basis: world }, Vector3::new(0.0, 0.0, 0.4));
    assert_eq!(p_ew.compose(&p_se).unwrap_err().rule(), RuleId::P4);
    let p_sw = p_se.compose(&p_ew).unwrap();
    assert_eq!(*p_sw.as_coords(), Vector3::new(0.3, 0.0, 0.4));
}
