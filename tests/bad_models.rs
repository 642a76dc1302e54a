//! The bad-model corpus: every file under `tests/data/bad/` is malformed or
//! adversarial in exactly one way, says so in a comment at its top, and has a row in
//! [`cases`] (one per read mode) saying what must happen: a [`FormatError`] whose message names the
//! culprit, a [`ModelError`] (through `FormatError::Model`) naming the element, or a
//! model that loads and whose lint reports the culprit with a given check and
//! severity. Messages are checked for names and numbers, never only `is_err`.
//!
//! Every file is read under `catch_unwind` and, when it loads, linted under
//! `catch_unwind`. Huge, deep and long inputs are generated at run time (never
//! committed) and the ones that could exhaust the stack or the memory run in a child
//! process of this test binary, so an abort shows up as a failed test, not a dead
//! harness.

use std::collections::BTreeSet;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use semdyn::formats::{self, Format, FormatError};
use semdyn::model::lint::{LintOptions, Report, Severity, finding_for_error, lint};
use semdyn::model::statics::gravity_torques;
use semdyn::model::{DynamicsView, Model, ModelError};

// ---------------------------------------------------------------------------------
// The table
// ---------------------------------------------------------------------------------

/// How a row reads its file.
#[derive(Clone, Copy, Debug)]
enum Read {
    /// `formats::read(path, None)`: the format told from the contents.
    Detect,
    /// `formats::read(path, Some(format))`.
    As(Format),
}

/// The kinds of [`FormatError`] that are not a [`ModelError`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Io,
    Xml,
    Toml,
    Structure,
    Attribute,
    UnknownFormat,
}

fn kind_of(e: &FormatError) -> Option<Kind> {
    match e {
        FormatError::Io { .. } => Some(Kind::Io),
        FormatError::Xml(_) => Some(Kind::Xml),
        FormatError::Toml { .. } => Some(Kind::Toml),
        FormatError::Structure { .. } => Some(Kind::Structure),
        FormatError::Attribute { .. } => Some(Kind::Attribute),
        FormatError::UnknownFormat(_) => Some(Kind::UnknownFormat),
        _ => None,
    }
}

/// What must happen when a file is read.
#[derive(Clone, Copy)]
enum Expect {
    /// A non-model [`FormatError`] of this kind whose message contains every string.
    Format(Kind, &'static [&'static str]),
    /// `FormatError::Model(e)` with `is(e)`; `finding_for_error(e)` is check `check`
    /// and the message contains every string.
    Model {
        is: fn(&ModelError) -> bool,
        check: &'static str,
        contains: &'static [&'static str],
    },
    /// Any error whose message contains every string (for rows whose right error
    /// kind the library has yet to choose).
    AnyError(&'static [&'static str]),
    /// Loads; the lint has a finding of `check` and `severity` about `subject` whose
    /// message contains every string, and the worst finding is `worst`.
    Lint {
        check: &'static str,
        severity: Severity,
        subject: &'static str,
        contains: &'static [&'static str],
        worst: Severity,
    },
    /// Loads, `model` holds, and the worst lint finding is `worst`.
    Loads {
        model: fn(&Model) -> Result<(), String>,
        worst: Option<Severity>,
    },
}

#[derive(Clone, Copy)]
struct Case {
    file: &'static str,
    read: Read,
    expect: Expect,
}

const fn row(file: &'static str, expect: Expect) -> Case {
    Case {
        file,
        read: Read::Detect,
        expect,
    }
}

const fn row_as(file: &'static str, format: Format, expect: Expect) -> Case {
    Case {
        file,
        read: Read::As(format),
        expect,
    }
}

const fn xml(contains: &'static [&'static str]) -> Expect {
    Expect::Format(Kind::Xml, contains)
}
const fn structure(contains: &'static [&'static str]) -> Expect {
    Expect::Format(Kind::Structure, contains)
}
const fn attribute(contains: &'static [&'static str]) -> Expect {
    Expect::Format(Kind::Attribute, contains)
}
const fn toml(contains: &'static [&'static str]) -> Expect {
    Expect::Format(Kind::Toml, contains)
}
const fn unknown_format(file: &'static [&'static str]) -> Expect {
    Expect::Format(Kind::UnknownFormat, file)
}
const fn model(
    is: fn(&ModelError) -> bool,
    check: &'static str,
    contains: &'static [&'static str],
) -> Expect {
    Expect::Model {
        is,
        check,
        contains,
    }
}
const fn finding(
    check: &'static str,
    severity: Severity,
    subject: &'static str,
    contains: &'static [&'static str],
    worst: Severity,
) -> Expect {
    Expect::Lint {
        check,
        severity,
        subject,
        contains,
        worst,
    }
}
const fn loads(model: fn(&Model) -> Result<(), String>, worst: Option<Severity>) -> Expect {
    Expect::Loads { model, worst }
}

use Severity::{Error, Warning};

fn non_finite(e: &ModelError, element: &str, field: &str) -> bool {
    matches!(e, ModelError::NonFinite { element: el, field: f, .. } if el == element && f == field)
}

/// The base link and the (only) link `arm` on one movable joint: what the well-formed
/// files of the corpus load as. PyBullet's 1 kg for the absent base inertial is the
/// one finding left (L35, info).
fn base_and_arm(m: &Model) -> Result<(), String> {
    let names: Vec<&str> = m.links().iter().map(|l| l.name.as_str()).collect();
    if names != ["base", "arm"] || m.dof() != 1 || !m.notes.is_empty() {
        return Err(format!(
            "links {names:?}, dof {}, notes {:?}",
            m.dof(),
            m.notes
        ));
    }
    Ok(())
}

fn nbsp_origin(m: &Model) -> Result<(), String> {
    base_and_arm(m)?;
    let t = m.joint(0).origin_coords().translation;
    if t != nalgebra::Vector3::new(0.0, 0.0, 0.1) {
        return Err(format!("origin {t:?}, expected (0, 0, 0.1)"));
    }
    Ok(())
}

/// Every file of the corpus, once or more (different read modes), with its outcome.
fn cases() -> Vec<Case> {
    vec![
        // ---- broken XML and not-a-model files ----
        row(
            "xml_unclosed_tag.urdf",
            xml(&[
                "not well-formed XML",
                "expected 'link' tag, not 'robot'",
                "8:1",
            ]),
        ),
        row(
            "xml_garbage_bytes.urdf",
            Expect::Format(Kind::Io, &["xml_garbage_bytes.urdf", "valid UTF-8"]),
        ),
        row(
            "xml_garbage_text.urdf",
            xml(&["not well-formed XML", "3:24"]),
        ),
        row(
            "xml_text_after_root.urdf",
            xml(&["not well-formed XML", "unknown token at 5:1"]),
        ),
        row(
            "empty.urdf",
            unknown_format(&["empty.urdf", "name it with --format"]),
        ),
        row_as(
            "empty.urdf",
            Format::Urdf,
            xml(&["not well-formed XML", "does not have a root node"]),
        ),
        row(
            "whitespace_only.urdf",
            unknown_format(&["whitespace_only.urdf", "--format"]),
        ),
        row_as(
            "whitespace_only.urdf",
            Format::Urdf,
            xml(&["does not have a root node"]),
        ),
        row(
            "comment_only.urdf",
            xml(&["not well-formed XML", "does not have a root node"]),
        ),
        row(
            "not_robot_root.urdf",
            structure(&["<sdf>", "the root element of a URDF must be <robot>"]),
        ),
        // Decided: a BOM and whitespace before the root are harmless; before an XML
        // declaration they break XML 1.0 (the declaration must come first).
        row("bom_whitespace.urdf", loads(base_and_arm, None)),
        row("bom_xml_decl.urdf", loads(base_and_arm, None)),
        row(
            "bom_whitespace_xml_decl.urdf",
            xml(&["unexpected XML declaration at 2:1"]),
        ),
        row(
            "duplicate_attribute.urdf",
            xml(&["attribute 'value' at 6:23 is already defined"]),
        ),
        row("billion_laughs.urdf", xml(&["not well-formed XML", "DTD"])),
        row("external_entity.urdf", xml(&["not well-formed XML", "DTD"])),
        row(
            "entity_recursion.urdf",
            xml(&["not well-formed XML", "DTD"]),
        ),
        // ---- topology ----
        row(
            "missing_parent_link.urdf",
            model(
                |e| matches!(e, ModelError::MissingLink { joint, role: "parent", link } if joint == "shoulder" && link == "torso"),
                "L1",
                &["joint `shoulder`: parent link `torso` does not exist"],
            ),
        ),
        row(
            "missing_child_link.urdf",
            model(
                |e| matches!(e, ModelError::MissingLink { joint, role: "child", link } if joint == "elbow" && link == "forearm"),
                "L1",
                &["joint `elbow`: child link `forearm` does not exist"],
            ),
        ),
        row(
            "nested_link.urdf",
            model(
                |e| matches!(e, ModelError::MissingLink { joint, role: "child", link } if joint == "wrist" && link == "hand"),
                "L1",
                &["joint `wrist`: child link `hand` does not exist"],
            ),
        ),
        row(
            "cycle.urdf",
            model(
                |e| matches!(e, ModelError::Cycle { root, links } if root == "base" && links == &["a", "b", "c"]),
                "L3",
                &["root `base`", "kinematic loop", "a, b, c"],
            ),
        ),
        row(
            "self_loop.urdf",
            model(
                |e| matches!(e, ModelError::SelfLoop { joint, link } if joint == "spin" && link == "arm"),
                "L3",
                &["joint `spin` connects link `arm` to itself"],
            ),
        ),
        row(
            "two_roots.urdf",
            model(
                |e| matches!(e, ModelError::MultipleRoots(r) if r == &["base", "island"]),
                "L2",
                &["more than one root link: base, island"],
            ),
        ),
        row(
            "no_root.urdf",
            model(
                |e| matches!(e, ModelError::NoRoot { joints } if joints == &["j_ab", "j_ba"]),
                "L2",
                &["no root link", "a", "b", "j_ab", "j_ba"],
            ),
        ),
        row(
            "two_parents.urdf",
            model(
                |e| matches!(e, ModelError::TwoParents { link, joints } if link == "hand" && joints == &["left_mount", "right_mount"]),
                "L3",
                &["link `hand` has more than one parent joint: left_mount, right_mount"],
            ),
        ),
        row(
            "duplicate_link.urdf",
            model(
                |e| matches!(e, ModelError::DuplicateLink(n) if n == "arm"),
                "L4",
                &["link `arm` is defined twice"],
            ),
        ),
        row(
            "duplicate_joint.urdf",
            model(
                |e| matches!(e, ModelError::DuplicateJoint(n) if n == "shoulder"),
                "L4",
                &["joint `shoulder` is defined twice"],
            ),
        ),
        row(
            "link_joint_same_name.urdf",
            finding(
                "L4",
                Warning,
                "arm",
                &["joint `arm` has the name of a link", "Pinocchio"],
                Warning,
            ),
        ),
        row(
            "empty_robot.urdf",
            model(
                |e| matches!(e, ModelError::Empty),
                "L2",
                &["the model has no links"],
            ),
        ),
        row(
            "link_without_name.urdf",
            structure(&["link (unnamed, line 4)", "<link> has no `name` attribute"]),
        ),
        row(
            "empty_link_name.urdf",
            Expect::AnyError(&["line 4", "name"]),
        ),
        // ---- numbers ----
        row(
            "nan_mass.urdf",
            attribute(&[
                "link `arm` <mass>",
                "`value` = \"nan\"",
                "not a finite number",
            ]),
        ),
        row(
            "inf_origin.urdf",
            attribute(&[
                "joint `shoulder` <origin>",
                "`xyz` = \"inf 0 0\"",
                "not three finite numbers",
            ]),
        ),
        row(
            "overflow_inertia.urdf",
            attribute(&[
                "link `arm` <inertia>",
                "`ixx` = \"1e400\"",
                "not a finite number",
            ]),
        ),
        row(
            "nan_axis.urdf",
            attribute(&[
                "joint `shoulder` <axis>",
                "`xyz` = \"nan 0 1\"",
                "not three finite numbers",
            ]),
        ),
        row(
            "nan_inertial_rpy.urdf",
            attribute(&[
                "link `arm` <inertial> <origin>",
                "`rpy` = \"nan 0 0\"",
                "not three finite numbers",
            ]),
        ),
        row(
            "nan_damping.urdf",
            attribute(&[
                "joint `shoulder` <dynamics>",
                "`damping` = \"nan\"",
                "not a finite number",
            ]),
        ),
        row(
            "nan_geometry.urdf",
            attribute(&[
                "link `arm` <visual> <box>",
                "`size`",
                "nan",
                "not three finite numbers",
            ]),
        ),
        row(
            "non_numeric_ixx.urdf",
            attribute(&[
                "link `arm` <inertia>",
                "attribute `ixx` = \"abc\"",
                "is not a number",
            ]),
        ),
        row(
            "number_with_unit.urdf",
            attribute(&[
                "link `arm` <mass>",
                "attribute `value` = \"1kg\"",
                "is not a number",
            ]),
        ),
        row(
            "unexpanded_xacro.urdf",
            attribute(&[
                "link `arm` <mass>",
                "attribute `value` = \"${arm_mass}\"",
                "is not a number",
            ]),
        ),
        row(
            "empty_attribute.urdf",
            attribute(&[
                "link `arm` <mass>",
                "attribute `value` = \"\"",
                "is not a number",
            ]),
        ),
        row(
            "xyz_two_values.urdf",
            attribute(&[
                "joint `shoulder` <origin>",
                "attribute `xyz` = \"1 2\"",
                "has 2 values, expected three numbers",
            ]),
        ),
        row(
            "xyz_four_values.urdf",
            attribute(&[
                "joint `shoulder` <origin>",
                "attribute `xyz` = \"1 2 3 4\"",
                "has 4 values",
            ]),
        ),
        row(
            "xyz_commas.urdf",
            attribute(&[
                "link `arm` <inertial> <origin>",
                "attribute `xyz` = \"0.1,0,0\"",
                "has 1 values",
            ]),
        ),
        row(
            "rpy_non_numeric.urdf",
            attribute(&[
                "joint `shoulder` <origin>",
                "attribute `rpy` = \"0 pi/2 0\"",
                "(`pi/2`)",
            ]),
        ),
        // U+00A0 is Unicode whitespace: both readers split on it and agree (no L7 note).
        row("nbsp_separator.urdf", loads(nbsp_origin, None)),
        // ---- inertial structure ----
        row(
            "two_inertials.urdf",
            structure(&[
                "link `arm`",
                "more than one <inertial> (line 5 and line 9): ambiguous",
            ]),
        ),
        row(
            "inertial_without_mass.urdf",
            structure(&["link `arm`", "<inertial> has no <mass>"]),
        ),
        row(
            "inertia_missing_izz.urdf",
            structure(&["link `arm` <inertia>", "<inertia> has no `izz` attribute"]),
        ),
        row(
            "mass_without_value.urdf",
            structure(&["link `arm` <mass>", "<mass> has no `value` attribute"]),
        ),
        // ---- inertial validity (lint) ----
        row(
            "negative_mass.urdf",
            finding(
                "L15",
                Error,
                "arm",
                &["link `arm`: mass -2.5 kg is negative"],
                Error,
            ),
        ),
        row(
            "unicode_names.urdf",
            finding(
                "L15",
                Error,
                "épaule_肩",
                &["link `épaule_肩`: mass -1 kg is negative"],
                Error,
            ),
        ),
        row(
            "non_pd_inertia.urdf",
            finding(
                "L17",
                Error,
                "arm",
                &[
                    "link `arm`",
                    "(-2.000000e-2, 1.000000e-2, 1.000000e-2)",
                    "not positive definite",
                ],
                Error,
            ),
        ),
        row(
            "triangle_violation.urdf",
            finding(
                "L18",
                Error,
                "arm",
                &[
                    "link `arm`",
                    "(5.000000e-7, 8.000000e-7, 1.486000e-6)",
                    "triangle inequality",
                    "5.000000e-7 + 8.000000e-7 < 1.486000e-6",
                    "by 1.860e-7",
                ],
                Error,
            ),
        ),
        row(
            "zero_mass_nonzero_tensor.urdf",
            finding(
                "L15",
                Error,
                "arm",
                &[
                    "link `arm`: mass 0 with a non-zero rotational inertia",
                    "1.0000e-2",
                ],
                Error,
            ),
        ),
        row(
            "massless_moving_leaf.urdf",
            finding(
                "L19",
                Error,
                "knuckle",
                &[
                    "joint `knuckle` moves no inertia about its axis",
                    "singular",
                ],
                Error,
            ),
        ),
        row(
            "massless_prismatic_leaf.urdf",
            finding(
                "L19",
                Error,
                "slide",
                &["joint `slide` moves no mass", "singular"],
                Error,
            ),
        ),
        row(
            "tiny_mass.urdf",
            finding(
                "L20",
                Warning,
                "arm",
                &["link `arm`: mass 1e-7 kg < 1e-5 kg"],
                Warning,
            ),
        ),
        row(
            "identity_tensor.urdf",
            finding(
                "L21",
                Warning,
                "arm",
                &["link `arm`", "identity", "placeholder"],
                Warning,
            ),
        ),
        row(
            "origin_after_geometry.urdf",
            finding(
                "L7",
                Warning,
                "arm",
                &[
                    "link `arm` <visual>",
                    "<origin> comes after <geometry>",
                    "urdf-rs#94",
                ],
                Warning,
            ),
        ),
        // ---- joints ----
        row(
            "zero_axis_revolute.urdf",
            model(
                |e| matches!(e, ModelError::ZeroAxis { joint, .. } if joint == "shoulder"),
                "L8",
                &["joint `shoulder`: the axis (0, 0, 0) has no direction"],
            ),
        ),
        row(
            "joint_floating.urdf",
            model(
                |e| matches!(e, ModelError::UnsupportedJoint { joint, kind } if joint == "shoulder" && kind == "floating"),
                "L5",
                &[
                    "joint `shoulder`: type `floating` is not supported",
                    "does not turn `floating` into fixed",
                ],
            ),
        ),
        row(
            "joint_planar.urdf",
            model(
                |e| matches!(e, ModelError::UnsupportedJoint { joint, kind } if joint == "shoulder" && kind == "planar"),
                "L5",
                &[
                    "joint `shoulder`: type `planar` is not supported",
                    "does not turn `planar` into fixed",
                ],
            ),
        ),
        row(
            "joint_spherical.urdf",
            model(
                |e| matches!(e, ModelError::UnsupportedJoint { joint, kind } if joint == "shoulder" && kind == "spherical"),
                "L5",
                &[
                    "joint `shoulder`: type `spherical` is not supported",
                    "does not turn `spherical` into fixed",
                ],
            ),
        ),
        row(
            "joint_ball.urdf",
            model(
                |e| matches!(e, ModelError::UnsupportedJoint { joint, kind } if joint == "shoulder" && kind == "ball"),
                "L5",
                &["joint `shoulder`: type `ball` is not supported"],
            ),
        ),
        row(
            "joint_type_capitalised.urdf",
            model(
                |e| matches!(e, ModelError::UnsupportedJoint { joint, kind } if joint == "shoulder" && kind == "Revolute"),
                "L5",
                &["joint `shoulder`: type `Revolute` is not supported"],
            ),
        ),
        row(
            "joint_without_type.urdf",
            structure(&["joint `shoulder`", "<joint> has no `type` attribute"]),
        ),
        row(
            "joint_without_parent.urdf",
            structure(&["joint `shoulder`", "no <parent link=\"...\"/>"]),
        ),
        row(
            "two_origins.urdf",
            structure(&[
                "joint `shoulder`",
                "more than one <origin> (line 12 and line 13): ambiguous",
            ]),
        ),
        row(
            "mimic_missing_target.urdf",
            model(
                |e| matches!(e, ModelError::MissingMimicTarget { joint, target } if joint == "finger_b_joint" && target == "finger_c"),
                "L6",
                &["joint `finger_b_joint` mimics joint `finger_c`, which does not exist"],
            ),
        ),
        row(
            "mimic_self.urdf",
            finding(
                "L6",
                Error,
                "shoulder",
                &["joint `shoulder` mimics itself"],
                Error,
            ),
        ),
        row(
            "mimic_fixed.urdf",
            finding(
                "L6",
                Error,
                "finger",
                &["joint `finger` mimics `mount`, a fixed joint"],
                Error,
            ),
        ),
        row(
            "mimic_chain.urdf",
            finding(
                "L6",
                Error,
                "c",
                &["joint `c` mimics `b`, itself a mimic joint (chained mimics)"],
                Error,
            ),
        ),
        row(
            "limits_inverted.urdf",
            finding(
                "L11",
                Error,
                "shoulder",
                &["joint `shoulder`: lower limit 1.5 > upper limit -1.5"],
                Error,
            ),
        ),
        row(
            "revolute_no_limit.urdf",
            finding(
                "L11",
                Warning,
                "shoulder",
                &["revolute joint `shoulder` has no limits"],
                Warning,
            ),
        ),
        row(
            "limit_without_effort.urdf",
            structure(&[
                "joint `shoulder` <limit>",
                "<limit> has no `effort` attribute",
            ]),
        ),
        row(
            "limit_without_range.urdf",
            finding(
                "L11",
                Warning,
                "shoulder",
                &["joint `shoulder`: lower = upper = 0: the joint cannot move"],
                Warning,
            ),
        ),
        row(
            "limit_negative_effort.urdf",
            finding(
                "L11",
                Warning,
                "shoulder",
                &["joint `shoulder`: effort limit -10 and velocity limit 1 must be positive"],
                Warning,
            ),
        ),
        row(
            "limit_degrees.urdf",
            finding(
                "L28",
                Warning,
                "shoulder",
                &["joint `shoulder`: limits [-170, 170] exceed a full turn; degrees?"],
                Warning,
            ),
        ),
        row(
            "non_unit_axis.urdf",
            finding(
                "L8",
                Warning,
                "shoulder",
                &["joint `shoulder`: axis (0 2 0) has norm 2.000000"],
                Warning,
            ),
        ),
        // ---- KDL chains ----
        row(
            "kdl_unknown_joint_type.kdl.toml",
            structure(&["segment `link1`", "unknown KDL joint type `RotW`"]),
        ),
        row(
            "kdl_scale_2.kdl.toml",
            attribute(&[
                "segment `link1`",
                "attribute `joint.scale` = \"2\"",
                "must be 1 or -1",
            ]),
        ),
        row(
            "kdl_scale_nan.kdl.toml",
            attribute(&[
                "segment `link1`",
                "attribute `joint.scale` = \"NaN\"",
                "must be 1 or -1",
            ]),
        ),
        row(
            "kdl_rotation_not_orthonormal.kdl.toml",
            structure(&[
                "segment `link1` f_tip",
                "`rotation` is not a rotation matrix",
                "= 3.000e0",
                "det = 2.000000",
            ]),
        ),
        row(
            "kdl_rotation_reflection.kdl.toml",
            structure(&[
                "segment `link1` f_tip",
                "`rotation` is not a rotation matrix",
                "= 0.000e0",
                "det = -1.000000",
            ]),
        ),
        row(
            "kdl_rpy_and_rotation.kdl.toml",
            structure(&[
                "segment `link1` f_tip",
                "give either `rpy` or `rotation`, not both",
            ]),
        ),
        row(
            "kdl_nan_mass.kdl.toml",
            model(
                |e| non_finite(e, "segment `link1`", "inertia.mass"),
                "L0",
                &["segment `link1`: `inertia.mass` is NaN"],
            ),
        ),
        row(
            "kdl_inf_tip.kdl.toml",
            Expect::AnyError(&["link1", "f_tip", "inf"]),
        ),
        row(
            "kdl_unknown_key.kdl.toml",
            toml(&["kdl:", "line 10", "unknown field `colour`"]),
        ),
        row(
            "kdl_type_mismatch.kdl.toml",
            toml(&[
                "kdl:",
                "line 9",
                "invalid type: string \"heavy\", expected f64",
            ]),
        ),
        row(
            "kdl_missing_format.kdl.toml",
            unknown_format(&["kdl_missing_format.kdl.toml", "--format"]),
        ),
        row_as(
            "kdl_missing_format.kdl.toml",
            Format::Kdl,
            toml(&["kdl:", "missing field `format`"]),
        ),
        row(
            "kdl_wrong_format_value.kdl.toml",
            unknown_format(&["kdl_wrong_format_value.kdl.toml"]),
        ),
        row_as(
            "kdl_wrong_format_value.kdl.toml",
            Format::Kdl,
            attribute(&["file: attribute `format` = \"KDL\" is not \"kdl\""]),
        ),
        // Detection needs the TOML to parse, so a broken file is "unknown format";
        // read as KDL it gives the parser's line and column.
        row(
            "kdl_broken_toml.kdl.toml",
            toml(&["line 7", "unclosed inline table", "not valid TOML"]),
        ),
        row_as(
            "kdl_broken_toml.kdl.toml",
            Format::Kdl,
            toml(&["kdl:", "line 7", "unclosed inline table"]),
        ),
        row(
            "kdl_rotaxis_without_axis.kdl.toml",
            structure(&["segment `link1`", "joint type `RotAxis` needs `axis`"]),
        ),
        row(
            "kdl_rotaxis_zero_axis.kdl.toml",
            model(
                |e| matches!(e, ModelError::ZeroAxis { joint, .. } if joint == "j1"),
                "L8",
                &["joint `j1`: the axis (0, 0, 0) has no direction"],
            ),
        ),
        row(
            "kdl_rotx_with_axis.kdl.toml",
            structure(&["segment `link1`", "joint type `RotX` has its own axis"]),
        ),
        row(
            "kdl_duplicate_segment.kdl.toml",
            model(
                |e| matches!(e, ModelError::DuplicateLink(n) if n == "link1"),
                "L4",
                &["link `link1` is defined twice"],
            ),
        ),
        row(
            "kdl_segment_named_base.kdl.toml",
            model(
                |e| matches!(e, ModelError::DuplicateLink(n) if n == "base"),
                "L4",
                &["link `base` is defined twice"],
            ),
        ),
        row(
            "kdl_negative_mass.kdl.toml",
            finding(
                "L15",
                Error,
                "link1",
                &["link `link1`: mass -1 kg is negative"],
                Error,
            ),
        ),
    ]
}

// ---------------------------------------------------------------------------------
// Checking a row
// ---------------------------------------------------------------------------------

fn bad_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/bad")
}

/// Reads a row's file under `catch_unwind`; a panic is a failure of its own.
fn read_case(case: &Case) -> Result<Result<Model, FormatError>, String> {
    let path = bad_dir().join(case.file);
    let format = match case.read {
        Read::Detect => None,
        Read::As(f) => Some(f),
    };
    catch_unwind(|| formats::read(&path, format))
        .map_err(|_| format!("{}: reading panicked", case.file))
}

fn lint_model(file: &str, m: &Model) -> Result<Report, String> {
    catch_unwind(AssertUnwindSafe(|| lint(m, &LintOptions::default())))
        .map_err(|_| format!("{file}: the lint panicked"))
}

fn contains_all(what: &str, text: &str, needles: &[&str]) -> Result<(), String> {
    let missing: Vec<&&str> = needles.iter().filter(|n| !text.contains(**n)).collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!("{what} {text:?} lacks {missing:?}"))
    }
}

fn describe(r: &Result<Model, FormatError>) -> String {
    match r {
        Ok(m) => format!(
            "loaded `{}` ({} links); lint:\n{}",
            m.name,
            m.links().len(),
            lint(m, &LintOptions::default())
                .findings
                .iter()
                .map(|f| format!("  {f}"))
                .collect::<Vec<_>>()
                .join("\n")
        ),
        Err(e) => format!("error {e:?}: {e}"),
    }
}

/// Checks `expect` against what reading `case` gives; `Err` says what differs.
fn check(case: &Case, expect: &Expect) -> Result<(), String> {
    let file = case.file;
    let got = read_case(case)?;
    let report = match &got {
        Ok(m) => Some(lint_model(file, m)?),
        Err(_) => None,
    };
    let fail = |why: String| -> Result<(), String> {
        Err(format!(
            "{file} ({:?}): {why}\n  got {}",
            case.read,
            describe(&got)
        ))
    };
    match (expect, &got) {
        (Expect::Format(kind, needles), Err(e)) => {
            if kind_of(e) != Some(*kind) {
                return fail(format!("expected a {kind:?} error"));
            }
            contains_all("message", &e.to_string(), needles).or_else(fail)
        }
        (
            Expect::Model {
                is,
                check,
                contains,
            },
            Err(FormatError::Model(e)),
        ) => {
            if !is(e) {
                return fail("not the expected ModelError".to_string());
            }
            let message = e.to_string();
            contains_all("message", &message, contains).or_else(fail)?;
            let f = catch_unwind(|| finding_for_error(e))
                .map_err(|_| format!("{file}: finding_for_error panicked"))?;
            if f.check.id != *check || f.severity != Error || f.message != message {
                return fail(format!(
                    "finding_for_error gave {f}, expected an error of {check}"
                ));
            }
            Ok(())
        }
        (Expect::AnyError(needles), Err(e)) => {
            contains_all("message", &e.to_string(), needles).or_else(fail)
        }
        (
            Expect::Lint {
                check,
                severity,
                subject,
                contains,
                worst,
            },
            Ok(_),
        ) => {
            let report = report.as_ref().expect("linted above");
            let found = report.findings.iter().find(|f| {
                f.check.id == *check
                    && f.severity == *severity
                    && f.subject == *subject
                    && contains.iter().all(|n| f.message.contains(n))
            });
            if found.is_none() {
                return fail(format!(
                    "no {} {check} finding about `{subject}` containing {contains:?}",
                    severity.name()
                ));
            }
            if report.worst() != Some(*worst) {
                return fail(format!(
                    "worst finding {:?}, expected {worst:?}",
                    report.worst()
                ));
            }
            Ok(())
        }
        (Expect::Loads { model, worst }, Ok(m)) => {
            model(m).or_else(fail)?;
            let report = report.as_ref().expect("linted above");
            if report.worst() != *worst {
                return fail(format!(
                    "worst finding {:?}, expected {worst:?}",
                    report.worst()
                ));
            }
            Ok(())
        }
        (Expect::Lint { .. } | Expect::Loads { .. }, Err(_)) => {
            fail("expected the model to load".to_string())
        }
        _ => fail("a different outcome".to_string()),
    }
}

// ---------------------------------------------------------------------------------
// The table tests
// ---------------------------------------------------------------------------------

/// The files without a comment at the top, because a comment would change what
/// they are; their rows say what they are.
const NO_COMMENT: &[&str] = &["empty.urdf", "whitespace_only.urdf"];

#[test]
fn every_file_has_a_row_and_every_row_a_file() {
    let on_disk: BTreeSet<String> = std::fs::read_dir(bad_dir())
        .expect("tests/data/bad exists")
        .map(|e| {
            e.expect("a directory entry")
                .file_name()
                .to_string_lossy()
                .into_owned()
        })
        .collect();
    let in_table: BTreeSet<String> = cases().iter().map(|c| c.file.to_string()).collect();
    let no_row: Vec<&String> = on_disk.difference(&in_table).collect();
    let no_file: Vec<&String> = in_table.difference(&on_disk).collect();
    assert!(
        no_row.is_empty(),
        "files with no row in cases(): {no_row:?}"
    );
    assert!(
        no_file.is_empty(),
        "rows whose file is missing: {no_file:?}"
    );
    assert!(
        on_disk.len() >= 40,
        "only {} files in the corpus",
        on_disk.len()
    );
    // One row per (file, read mode).
    let mut seen = BTreeSet::new();
    for c in cases() {
        assert!(
            seen.insert(format!("{} {:?}", c.file, c.read)),
            "two rows for {} {:?}",
            c.file,
            c.read
        );
    }
}

#[test]
fn every_file_says_what_it_is_and_what_must_happen() {
    for c in cases() {
        if NO_COMMENT.contains(&c.file) {
            continue;
        }
        let bytes = std::fs::read(bad_dir().join(c.file)).expect("readable");
        let text = String::from_utf8_lossy(&bytes);
        let t = text.trim_start_matches('\u{feff}').trim_start();
        let t = t
            .strip_prefix("<?xml")
            .map_or(t, |r| r.split_once("?>").map_or(r, |(_, r)| r.trim_start()));
        let comment = if c.file.ends_with(".toml") {
            t.lines().next().filter(|l| l.starts_with('#'))
        } else {
            t.strip_prefix("<!--")
                .and_then(|r| r.split_once("-->"))
                .map(|(c, _)| c)
        };
        let comment = comment.unwrap_or_else(|| panic!("{}: no comment at the top", c.file));
        assert!(
            comment.contains("Must") || comment.contains("Decided"),
            "{}: the comment does not say what must happen: {comment}",
            c.file
        );
    }
}

#[test]
fn every_file_gives_its_outcome_without_panicking() {
    let mut failures = Vec::new();
    for case in cases() {
        if let Err(e) = check(&case, &case.expect) {
            failures.push(e);
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} rows failed:\n{}",
        failures.len(),
        cases().len(),
        failures.join("\n\n")
    );
}

#[test]
fn read_and_read_str_agree_on_every_text_file() {
    // `read` and `read_str` agree on every file that is text (compared through
    // `Debug`, so that a NaN that loads compares equal to itself).
    for case in cases() {
        let path = bad_dir().join(case.file);
        let Ok(text) = std::fs::read_to_string(&path) else {
            continue;
        };
        let format = match case.read {
            Read::As(f) => Some(f),
            Read::Detect => Format::detect(&text),
        };
        let Some(format) = format else { continue };
        let a = catch_unwind(|| formats::read_str(&text, format))
            .unwrap_or_else(|_| panic!("{}: read_str panicked", case.file));
        let b = formats::read(&path, Some(format));
        match (a, b) {
            (Ok(a), Ok(b)) => assert_eq!(format!("{a:?}"), format!("{b:?}"), "{}", case.file),
            (Err(a), Err(b)) => assert_eq!(a.to_string(), b.to_string(), "{}", case.file),
            (a, b) => panic!(
                "{}: read_str {:?} vs read {:?}",
                case.file,
                a.is_ok(),
                b.is_ok()
            ),
        }
    }
}

#[test]
fn entity_tricks_fail_fast() {
    for file in [
        "billion_laughs.urdf",
        "external_entity.urdf",
        "entity_recursion.urdf",
    ] {
        let start = Instant::now();
        let r = formats::read(&bad_dir().join(file), None);
        assert!(
            matches!(r, Err(FormatError::Xml(_))),
            "{file}: {}",
            describe(&r)
        );
        assert!(
            start.elapsed() < Duration::from_secs(2),
            "{file} took {:?}",
            start.elapsed()
        );
    }
}

// ---------------------------------------------------------------------------------
// Known library bugs: each asserts the outcome its row asks for
// ---------------------------------------------------------------------------------

// ---------------------------------------------------------------------------------
// Generated inputs: long chains, huge files, deep nesting
// ---------------------------------------------------------------------------------

/// A serial chain of `n` movable links below `seg0`, every tensor distinct (so the
/// lint has nothing to say), with CoMs on the segment to the next joint.
fn chain_urdf(n: usize) -> String {
    let mut s = String::with_capacity(400 * n);
    s.push_str("<robot name=\"chain\">\n<link name=\"seg0\"/>\n");
    for i in 1..=n {
        let ixx = 0.01 + i as f64 * 1e-7;
        s.push_str(&format!(
            "<link name=\"seg{i}\"><inertial><origin xyz=\"0 0 0.05\"/><mass value=\"1\"/>\
             <inertia ixx=\"{ixx}\" ixy=\"0\" ixz=\"0\" iyy=\"{ixx}\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n\
             <joint name=\"j{i}\" type=\"continuous\"><parent link=\"seg{}\"/><child link=\"seg{i}\"/>\
             <origin xyz=\"0 0 0.1\"/><axis xyz=\"0 1 0\"/></joint>\n",
            i - 1
        ));
    }
    s.push_str("</robot>\n");
    s
}

#[test]
fn a_chain_2000_deep_loads_lints_and_computes_gravity_without_stack_overflow() {
    // Runs on a test thread (2 MiB of stack): nothing may recurse per link.
    let text = chain_urdf(2000);
    let m = semdyn::formats::urdf::read(&text).expect("a 2000-link chain is a valid model");
    assert_eq!((m.links().len(), m.dof()), (2001, 2000));
    assert_eq!(m.link(2000).name, "seg2000");
    assert!(m.is_chain());
    let report = lint_model("chain_2000", &m).expect("no panic");
    assert_eq!(report.worst(), None, "{:?}", report.findings);
    // Joint 1 holds 2000 kg whose CoM lies straight up the chain at q = 0: no
    // gravity torque about y; tilting the first joint by π/2 makes it the total
    // first moment Σ m·h.
    let view = DynamicsView::new(&m);
    let tau = gravity_torques(&view, &vec![0.0; 2000]).expect("gravity torques");
    assert!(
        tau.iter().all(|t| t.abs() < 1e-6),
        "upright chain: {}",
        tau.amax()
    );
    let mut q = vec![0.0; 2000];
    q[0] = std::f64::consts::FRAC_PI_2;
    let tau = gravity_torques(&view, &q).expect("gravity torques");
    // Link k (1-based) has its CoM at 0.1·(k−1) + 0.05 m from joint 1.
    let first_moment: f64 = (1..=2000).map(|k| 0.1 * (k - 1) as f64 + 0.05).sum();
    assert!(
        (tau[0].abs() - 9.81 * first_moment).abs() < 1e-6 * 9.81 * first_moment,
        "τ₀ = {}, expected ±{}",
        tau[0],
        9.81 * first_moment
    );
}

const CHILD_ENV: &str = "SEMDYN_BAD_MODELS_CHILD";

/// Whether this process is the child that runs test `name`'s workload.
fn is_child(name: &str) -> bool {
    std::env::var(CHILD_ENV).is_ok_and(|v| v == name)
}

/// Peak resident memory of this process (kB), where /proc tells it.
fn peak_rss_kb() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// The end of a child's workload: its peak memory, for the parent to read.
fn child_done() {
    println!("CHILD_DONE peak_rss_kb={}", peak_rss_kb().unwrap_or(0));
}

struct ChildRun {
    success: bool,
    done: bool,
    peak_rss_kb: Option<u64>,
    elapsed: Duration,
    output: String,
}

/// Runs test `name` of this binary in a child process with [`CHILD_ENV`] set, so a
/// stack overflow or an out-of-memory abort kills the child, not the harness.
fn run_in_child(name: &str) -> ChildRun {
    let exe = std::env::current_exe().expect("the test binary");
    let start = Instant::now();
    let out = Command::new(exe)
        .args([
            name,
            "--exact",
            "--include-ignored",
            "--nocapture",
            "--test-threads=1",
        ])
        .env(CHILD_ENV, name)
        .output()
        .expect("spawn the child");
    let output = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let peak_rss_kb = output
        .split("CHILD_DONE peak_rss_kb=")
        .nth(1)
        .and_then(|r| r.split_whitespace().next())
        .and_then(|n| n.parse().ok())
        .filter(|&kb| kb > 0);
    ChildRun {
        success: out.status.success(),
        done: output.contains("CHILD_DONE"),
        peak_rss_kb,
        elapsed: start.elapsed(),
        output,
    }
}

/// Runs `name` in a child and asserts it ended cleanly within `max_rss_kb`.
fn assert_child_ok(name: &str, max_rss_kb: u64) {
    let run = run_in_child(name);
    let tail: String = run
        .output
        .chars()
        .rev()
        .take(3000)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    assert!(
        run.success && run.done,
        "{name}: the child did not finish cleanly after {:?}:\n{tail}",
        run.elapsed
    );
    if let Some(kb) = run.peak_rss_kb {
        eprintln!("{name}: peak RSS {} MB in {:?}", kb / 1024, run.elapsed);
        assert!(
            kb <= max_rss_kb,
            "{name}: peak RSS {kb} kB > {max_rss_kb} kB"
        );
    }
}

#[test]
fn a_chain_of_20000_links_loads_and_lints_in_bounded_memory() {
    const NAME: &str = "a_chain_of_20000_links_loads_and_lints_in_bounded_memory";
    if !is_child(NAME) {
        // ~5 MB of URDF; observed ~320 MB peak in a debug build.
        assert_child_ok(NAME, 1024 * 1024);
        return;
    }
    let text = chain_urdf(20_000);
    let m = catch_unwind(|| semdyn::formats::urdf::read(&text))
        .expect("no panic")
        .expect("a 20000-link chain is a valid model");
    assert_eq!((m.links().len(), m.dof()), (20_001, 20_000));
    let report = lint_model("chain_20000", &m).expect("no panic");
    assert_eq!(report.worst(), None, "{:?}", report.findings.first());
    child_done();
}

#[test]
fn fifty_megabytes_of_comments_and_whitespace_load_in_bounded_memory() {
    const NAME: &str = "fifty_megabytes_of_comments_and_whitespace_load_in_bounded_memory";
    if !is_child(NAME) {
        // Observed ~1.1 GB peak for 51 MB (urdf-rs, the second reader, holds ~0.9 GB
        // of it): bounded at 40× the input.
        assert_child_ok(NAME, 2 * 1024 * 1024);
        return;
    }
    let padding = "  <!-- padding: nothing but a comment and whitespace -->\n   \t\n";
    let n = 50_000_000 / padding.len() + 1;
    let mut text = String::with_capacity(n * padding.len() + 1000);
    text.push_str("<robot name=\"padded\">\n  <link name=\"base\"/>\n");
    for _ in 0..n / 2 {
        text.push_str(padding);
    }
    text.push_str("  <link name=\"arm\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n");
    for _ in n / 2..n {
        text.push_str(padding);
    }
    text.push_str("  <joint name=\"shoulder\" type=\"continuous\"><parent link=\"base\"/><child link=\"arm\"/><axis xyz=\"0 0 1\"/></joint>\n</robot>\n");
    assert!(text.len() >= 50_000_000);
    let m = catch_unwind(|| semdyn::formats::urdf::read(&text))
        .expect("no panic")
        .expect("comments and whitespace are valid XML");
    base_and_arm(&m).expect("the two links and the joint survive the padding");
    let report = lint_model("padded", &m).expect("no panic");
    assert_eq!(report.worst(), None, "{:?}", report.findings);
    child_done();
}

/// `depth` nested unknown elements inside `<robot>` after a valid one-link model.
fn nested_urdf(depth: usize) -> String {
    format!(
        "<robot name=\"deep\"><link name=\"base\"/>{}{}</robot>",
        "<nest>".repeat(depth),
        "</nest>".repeat(depth)
    )
}

fn deep_nesting_child(depth: usize) {
    let text = nested_urdf(depth);
    // Loading or a clean error are both fine; what is not fine is a panic or an abort.
    let r = catch_unwind(|| semdyn::formats::urdf::read(&text)).expect("no panic");
    if let Ok(m) = &r {
        assert_eq!(m.links().len(), 1);
        let _ = lint_model("deep", m).expect("no panic");
    }
    println!(
        "depth {depth}: {}",
        r.map_or_else(|e| e.to_string(), |_| "loaded".to_string())
    );
    child_done();
}

#[test]
fn xml_nested_256_deep_loads_or_errors_cleanly() {
    const NAME: &str = "xml_nested_256_deep_loads_or_errors_cleanly";
    if !is_child(NAME) {
        assert_child_ok(NAME, 1024 * 1024);
        return;
    }
    deep_nesting_child(256);
}

#[test]
fn xml_nested_10000_deep_loads_or_errors_cleanly() {
    const NAME: &str = "xml_nested_10000_deep_loads_or_errors_cleanly";
    if !is_child(NAME) {
        assert_child_ok(NAME, 1024 * 1024);
        return;
    }
    deep_nesting_child(10_000);
}
