//! The youBot-store model as the lint's reference (check L41): any model of the
//! youBot arm is compared, link by link, with `models/youbot/store.toml` in the candle
//! pose, so a CoM copied into the wrong frame or a mistyped coordinate shows up with
//! its size in millimetres.

use crate::formats::{FormatError, youbot_store};
use crate::model::lint::Reference;
use crate::model::statics::link_pose;
use crate::model::{DynamicsView, Model};

use super::CandleOffsets;

/// The shipped store table (docs/youbot.md §"Store kinematic chain", docs/youbot.md §"Store dynamic model"), compiled in.
pub const STORE_TABLE: &str = include_str!("../../models/youbot/store.toml");

/// The arm links compared with the reference.
const ARM_LINKS: [&str; 5] = [
    "arm_link_1",
    "arm_link_2",
    "arm_link_3",
    "arm_link_4",
    "arm_link_5",
];
const ARM_JOINTS: [&str; 5] = [
    "arm_joint_1",
    "arm_joint_2",
    "arm_joint_3",
    "arm_joint_4",
    "arm_joint_5",
];

/// The store model, read from [`STORE_TABLE`].
pub fn store_model() -> Result<Model, FormatError> {
    youbot_store::read(STORE_TABLE)
}

/// Whether `model` is a youBot arm: links `arm_link_0`…`arm_link_5` and movable
/// joints `arm_joint_1`…`arm_joint_5`.
pub fn is_youbot_arm(model: &Model) -> bool {
    model.link_id("arm_link_0").is_some()
        && ARM_LINKS.iter().all(|l| model.link_id(l).is_some())
        && ARM_JOINTS.iter().all(|j| {
            model
                .joint_id(j)
                .is_some_and(|k| model.joint(k).kind.is_movable())
        })
}

/// The reference for a youBot arm model, or `None` when `model` is not one.
///
/// The common pose is the candle. The store model is at `q = 0`; for `model` two
/// readings are tried, store angles (`q = 0`) and raw angles at the URDF-implied
/// candle offsets (youbot_description, docs/youbot.md §"Candle offsets"), and the one that puts
/// `arm_link_5` highest above the base is used.
pub fn store_reference(model: &Model) -> Option<Result<Reference, FormatError>> {
    if !is_youbot_arm(model) {
        return None;
    }
    let reference = match store_model() {
        Ok(m) => m,
        Err(e) => return Some(Err(e)),
    };
    let dof = model.dof();
    let zero = vec![0.0; dof];
    let mut raw_candle = zero.clone();
    let urdf_candle = CandleOffsets::urdf_implied();
    let offsets = urdf_candle.as_array();
    for (k, joint) in model.movable_joints().enumerate() {
        if let Some(i) = ARM_JOINTS.iter().position(|j| *j == joint.name) {
            raw_candle[k] = offsets[i];
        }
    }
    let height = |q: &[f64]| {
        let link = model.link_id("arm_link_5")?;
        Some(
            link_pose(&DynamicsView::new(model), q, link)
                .ok()?
                .translation
                .z,
        )
    };
    let q_model = if height(&raw_candle).unwrap_or(f64::MIN) > height(&zero).unwrap_or(f64::MIN) {
        raw_candle
    } else {
        zero
    };
    Some(Ok(Reference {
        q_reference: vec![0.0; reference.dof()],
        model: reference,
        q_model,
        links: ARM_LINKS
            .iter()
            .map(|l| (l.to_string(), l.to_string()))
            .collect(),
        tolerance: 0.005,
        description: "the youBot-store model (models/youbot/store.toml)".to_string(),
    }))
}
