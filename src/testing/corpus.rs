//! The golden corpus, embedded: semdyn's shipped cases (a model each) with the
//! states and what Pinocchio, Orocos KDL and MuJoCo computed for them
//! (`conformance/golden/`, written by `conformance/regenerate`; the layout is in
//! `conformance/README.md`). A test that refers to a case needs no Python, no
//! network and no file of the repository.
//!
//! ```
//! let ur5 = semdyn::testing::corpus::case("ur5").unwrap();
//! let golden = ur5.golden()?;
//! assert_eq!(golden.joints.len(), 6);
//! assert!(golden.oracles["pinocchio"].version.is_some());
//! assert_eq!(ur5.model()?.dof(), 6);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::formats::{Format, FormatError};
use crate::model::Model;
use crate::report::conformance::{ConformanceError, Golden};

/// One shipped case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Case {
    /// The case's name (the golden file's `case`).
    pub name: &'static str,
    /// The model's path in the repository.
    pub model_path: &'static str,
    /// The model file's text (URDF).
    pub model_text: &'static str,
    /// The golden file's text (JSON).
    pub golden_text: &'static str,
}

impl Case {
    /// The model.
    ///
    /// # Errors
    /// [`FormatError`] if the embedded model does not read (a test checks every one
    /// does).
    pub fn model(&self) -> Result<Model, FormatError> {
        crate::formats::read_str(self.model_text, Format::Urdf)
    }

    /// The golden data.
    ///
    /// # Errors
    /// [`ConformanceError::Golden`] if the embedded file does not parse (a test
    /// checks every one does).
    pub fn golden(&self) -> Result<Golden, ConformanceError> {
        serde_json::from_str(self.golden_text).map_err(|e| ConformanceError::Golden {
            path: self.name.into(),
            message: e.to_string(),
        })
    }
}

macro_rules! case {
    ($name:literal, $model:literal, $golden:literal) => {
        Case {
            name: $name,
            model_path: $model,
            model_text: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $model)),
            golden_text: include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $golden)),
        }
    };
}

/// Every shipped case, in name order (`tests/testing.rs` checks that it is every
/// file of `conformance/golden/`).
pub const CASES: &[Case] = &[
    case!(
        "kinova6",
        "models/kinova6.urdf",
        "conformance/golden/kinova6.json"
    ),
    case!(
        "panda7",
        "models/panda7.urdf",
        "conformance/golden/panda7.json"
    ),
    case!(
        "panda_hand",
        "models/panda_hand.urdf",
        "conformance/golden/panda_hand.json"
    ),
    case!(
        "synthetic_continuous",
        "models/synthetic/continuous.urdf",
        "conformance/golden/synthetic_continuous.json"
    ),
    case!(
        "synthetic_equivalent_arm3",
        "models/synthetic/equivalent/arm3.urdf",
        "conformance/golden/synthetic_equivalent_arm3.json"
    ),
    case!(
        "synthetic_fixed_rotated",
        "models/synthetic/fixed_rotated.urdf",
        "conformance/golden/synthetic_fixed_rotated.json"
    ),
    case!(
        "synthetic_fixed_rotated_premerged",
        "models/synthetic/fixed_rotated_premerged.urdf",
        "conformance/golden/synthetic_fixed_rotated_premerged.json"
    ),
    case!(
        "synthetic_inertial_rpy",
        "models/synthetic/inertial_rpy.urdf",
        "conformance/golden/synthetic_inertial_rpy.json"
    ),
    case!(
        "synthetic_inertial_rpy_prerotated",
        "models/synthetic/inertial_rpy_prerotated.urdf",
        "conformance/golden/synthetic_inertial_rpy_prerotated.json"
    ),
    case!(
        "synthetic_massless_moving",
        "models/synthetic/massless_moving.urdf",
        "conformance/golden/synthetic_massless_moving.json"
    ),
    case!(
        "synthetic_massless_tip",
        "models/synthetic/massless_tip.urdf",
        "conformance/golden/synthetic_massless_tip.json"
    ),
    case!(
        "synthetic_mimic_gripper",
        "models/synthetic/mimic_gripper.urdf",
        "conformance/golden/synthetic_mimic_gripper.json"
    ),
    case!(
        "synthetic_negative_tilted_axes",
        "models/synthetic/negative_tilted_axes.urdf",
        "conformance/golden/synthetic_negative_tilted_axes.json"
    ),
    case!(
        "synthetic_planar2",
        "models/synthetic/planar2.urdf",
        "conformance/golden/synthetic_planar2.json"
    ),
    case!(
        "synthetic_prismatic",
        "models/synthetic/prismatic.urdf",
        "conformance/golden/synthetic_prismatic.json"
    ),
    case!(
        "synthetic_root_inertia",
        "models/synthetic/root_inertia.urdf",
        "conformance/golden/synthetic_root_inertia.json"
    ),
    case!(
        "synthetic_single_link_probe",
        "models/synthetic/single_link_probe.urdf",
        "conformance/golden/synthetic_single_link_probe.json"
    ),
    case!(
        "synthetic_tree",
        "models/synthetic/tree.urdf",
        "conformance/golden/synthetic_tree.json"
    ),
    case!(
        "synthetic_youbot5",
        "models/synthetic/youbot5.urdf",
        "conformance/golden/synthetic_youbot5.json"
    ),
    case!("ur5", "models/ur5.urdf", "conformance/golden/ur5.json"),
    case!(
        "youbot_description",
        "models/youbot/description.urdf",
        "conformance/golden/youbot_description.json"
    ),
    case!(
        "youbot_store",
        "models/youbot/store.urdf",
        "conformance/golden/youbot_store.json"
    ),
    case!(
        "youbot_store_gripper",
        "models/youbot/store_gripper.urdf",
        "conformance/golden/youbot_store_gripper.json"
    ),
];

/// The case named `name`.
pub fn case(name: &str) -> Option<&'static Case> {
    CASES.iter().find(|c| c.name == name)
}
