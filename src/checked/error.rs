//! [`SemanticError`]: what the runtime twin returns when a rule is violated.

use core::fmt;

use crate::semantics::rules::{Check, RuleId, runtime_checks};
use crate::semantics::{AccelKindId, BodyId, Relation, SourceId, Tag, TagKind};

/// The operation that found the violation.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Op {
    /// `compose` (and `*`).
    Compose,
    /// `compose_moving` (acceleration composition, A1).
    ComposeMoving,
    /// `change_point`.
    ChangePoint,
    /// `change_point_with` (classical accelerations).
    ChangePointWith,
    /// `change_ref_point`.
    ChangeRefPoint,
    /// `change_orientation_frame`.
    ChangeOrientationFrame,
    /// `change_ref_orientation_frame`.
    ChangeRefOrientationFrame,
    /// `express_in`.
    ExpressIn,
    /// `transform_by`.
    TransformBy,
    /// `from_parts`.
    FromParts,
    /// `try_add` / `try_sub` (superposition).
    Superpose,
    /// `cross_motion`.
    CrossMotion,
    /// `cross_force`.
    CrossForce,
    /// `dot`.
    Dot,
    /// `power`.
    Power,
    /// `reaction`.
    Reaction,
    /// `into_partial`.
    IntoPartial,
    /// `rebase_rigid`.
    RebaseRigid,
    /// `rebody_rigid`.
    RebodyRigid,
    /// `lump_into`.
    LumpInto,
    /// `then` (chaining rigid proofs).
    ChainRigid,
    /// `momentum`.
    Momentum,
    /// `kinetic_energy`.
    KineticEnergy,
    /// `newton_euler`.
    NewtonEuler,
    /// `to_classical`.
    ToClassical,
    /// `to_spatial`.
    ToSpatial,
    /// `try_typed` (the typed/checked boundary).
    TryTyped,
}

impl Op {
    /// The verb used in messages ("cannot compose A with B").
    pub const fn verb(self) -> &'static str {
        match self {
            Op::Compose | Op::ComposeMoving => "compose",
            Op::ChangePoint | Op::ChangePointWith => "change the point of",
            Op::ChangeRefPoint => "change the reference point of",
            Op::ChangeOrientationFrame => "change the frame of",
            Op::ChangeRefOrientationFrame => "change the reference frame of",
            Op::ExpressIn => "express",
            Op::TransformBy => "transform",
            Op::FromParts => "assemble",
            Op::Superpose => "superpose",
            Op::CrossMotion => "take the motion cross product of",
            Op::CrossForce => "take the force cross product of",
            Op::Dot => "pair",
            Op::Power => "take the power of",
            Op::Reaction => "take the reaction of",
            Op::IntoPartial => "collect into a partial sum",
            Op::RebaseRigid => "rebase",
            Op::RebodyRigid => "relabel the body of",
            Op::LumpInto => "lump",
            Op::ChainRigid => "chain",
            Op::Momentum => "take the momentum of",
            Op::KineticEnergy => "take the kinetic energy of",
            Op::NewtonEuler => "apply Newton–Euler to",
            Op::ToClassical => "convert to classical",
            Op::ToSpatial => "convert to spatial",
            Op::TryTyped => "type",
        }
    }
}

/// A violated semantic rule, found by the runtime twin.
///
/// `Copy` and small enough to return by value; [`Display`](fmt::Display) renders the
/// tag names, e.g. `T2: cannot compose Twist(ee|tool, link1, [world]) with
/// Twist(wrist|link1, base, [world]): velocity reference points differ (ee != wrist)`.
/// Every variant carries the violated [`RuleId`] in `rule`, also available as
/// [`SemanticError::rule`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum SemanticError {
    /// Two tags that the rule requires to be equal differ.
    Mismatch {
        /// The violated rule.
        rule: RuleId,
        /// The failed check.
        check: &'static Check,
        /// The operation.
        op: Op,
        /// The relation the operation was called on.
        lhs: Relation,
        /// The other operand.
        rhs: Relation,
        /// The tag of `lhs` (what was required).
        expected: Tag,
        /// The tag of `rhs` (what was found).
        found: Tag,
    },
    /// The rule needs a relation relative to an inertial body (I1, F4).
    NotInertial {
        /// The violated rule.
        rule: RuleId,
        /// The failed check.
        check: &'static Check,
        /// The operation.
        op: Op,
        /// The relation the operation was called on.
        lhs: Relation,
        /// The other operand.
        rhs: Relation,
        /// The reference body that is not inertial.
        body: BodyId,
    },
    /// A resultant wrench (by `net`) where a contribution is needed: summed, or
    /// collected into a partial sum (F1).
    Resultant {
        /// The violated rule.
        rule: RuleId,
        /// The failed check.
        check: &'static Check,
        /// The operation.
        op: Op,
        /// The relation the operation was called on.
        lhs: Relation,
        /// The other operand (the same relation for `into_partial`).
        rhs: Relation,
    },
    /// A resultant wrench has no reaction (F5).
    NoReaction {
        /// The violated rule.
        rule: RuleId,
        /// The failed check.
        check: &'static Check,
        /// The wrench.
        wrench: Relation,
    },
    /// An acceleration of the wrong kind (A3).
    WrongKind {
        /// The violated rule.
        rule: RuleId,
        /// The failed check.
        check: &'static Check,
        /// The operation.
        op: Op,
        /// The acceleration of the wrong kind.
        acceleration: Relation,
        /// The kind the operation needs.
        expected: AccelKindId,
        /// The kind found.
        found: AccelKindId,
    },
    /// A relation operand does not describe the motion the operation needs (A1, A3):
    /// e.g. the twist passed to `to_classical` is not that of the acceleration.
    WrongOperand {
        /// The violated rule.
        rule: RuleId,
        /// The failed check.
        check: &'static Check,
        /// The operation.
        op: Op,
        /// The relation the operand must have.
        expected: Relation,
        /// The operand passed.
        found: Relation,
    },
    /// A marker type crossing into the typed world under a runtime name that another
    /// marker type owns (G4): two marker types share the name, or a marker other than
    /// `World` is named `"world"`.
    NameTaken {
        /// The violated rule (G4).
        rule: RuleId,
        /// The kind of tag.
        kind: TagKind,
        /// The shared runtime name.
        name: &'static str,
        /// The marker type that owns the name.
        owner: &'static str,
        /// The marker type requested.
        requested: &'static str,
    },
    /// A checked value crossing into the typed world has other tags than requested (G3).
    Boundary {
        /// The violated rule (G3).
        rule: RuleId,
        /// The requested type's tags.
        expected: Relation,
        /// The value's tags.
        found: Relation,
    },
}

impl SemanticError {
    /// The violated rule.
    pub const fn rule(&self) -> RuleId {
        match self {
            SemanticError::Mismatch { rule, .. }
            | SemanticError::NotInertial { rule, .. }
            | SemanticError::Resultant { rule, .. }
            | SemanticError::NoReaction { rule, .. }
            | SemanticError::WrongKind { rule, .. }
            | SemanticError::WrongOperand { rule, .. }
            | SemanticError::NameTaken { rule, .. }
            | SemanticError::Boundary { rule, .. } => *rule,
        }
    }

    /// The failed check.
    pub const fn check(&self) -> &'static Check {
        match self {
            SemanticError::Mismatch { check, .. }
            | SemanticError::NotInertial { check, .. }
            | SemanticError::Resultant { check, .. }
            | SemanticError::NoReaction { check, .. }
            | SemanticError::WrongKind { check, .. }
            | SemanticError::WrongOperand { check, .. } => check,
            SemanticError::NameTaken { .. } => &runtime_checks::G4Name,
            SemanticError::Boundary { .. } => &runtime_checks::G3Tags,
        }
    }
}

impl fmt::Display for SemanticError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SemanticError::Mismatch {
                rule,
                check,
                op,
                lhs,
                rhs,
                expected,
                found,
            } => write!(
                f,
                "{rule}: cannot {} {lhs} with {rhs}: {} ({expected} != {found})",
                op.verb(),
                check.reason
            ),
            SemanticError::NotInertial {
                rule,
                check,
                op,
                lhs,
                rhs,
                body,
            } => write!(
                f,
                "{rule}: cannot {} {lhs} with {rhs}: {} ({body} is not inertial)",
                op.verb(),
                check.reason
            ),
            SemanticError::Resultant {
                rule,
                check,
                op,
                lhs,
                rhs,
            } => write!(
                f,
                "{rule}: cannot {} {lhs} with {rhs}: {}",
                op.verb(),
                check.reason
            ),
            SemanticError::NoReaction {
                rule,
                check,
                wrench,
            } => write!(
                f,
                "{rule}: cannot take the reaction of {wrench}: {}",
                check.reason
            ),
            SemanticError::WrongKind {
                rule,
                check,
                op,
                acceleration,
                expected,
                found,
            } => write!(
                f,
                "{rule}: cannot {} {acceleration}: {} (needs {expected}, found {found})",
                op.verb(),
                check.reason
            ),
            SemanticError::WrongOperand {
                rule,
                check,
                op,
                expected,
                found,
            } => write!(
                f,
                "{rule}: cannot {} with {found}: {} (needs {expected})",
                op.verb(),
                check.reason
            ),
            SemanticError::NameTaken {
                rule,
                kind,
                name,
                owner,
                requested,
            } => write!(
                f,
                "{rule}: cannot type with marker `{requested}`: the {} name {name:?} belongs to marker `{owner}`; {}",
                kind.name(),
                runtime_checks::G4Name.fix
            ),
            SemanticError::Boundary {
                rule,
                expected,
                found,
            } => write!(
                f,
                "{rule}: cannot type {found} as {expected}: {}",
                runtime_checks::G3Tags.reason
            ),
        }
    }
}

impl core::error::Error for SemanticError {}

/// What every checked relation can say about itself.
pub(crate) trait Describe {
    fn relation(&self) -> Relation;
}

/// Requires `expected == found` for `check`.
#[inline(always)]
pub(crate) fn ensure<K, A, B>(
    check: &'static Check,
    op: Op,
    expected: K,
    found: K,
    lhs: &A,
    rhs: &B,
) -> Result<(), SemanticError>
where
    K: PartialEq + Into<Tag>,
    A: Describe + ?Sized,
    B: Describe + ?Sized,
{
    if expected == found {
        Ok(())
    } else {
        Err(mismatch(
            check,
            op,
            expected.into(),
            found.into(),
            lhs.relation(),
            rhs.relation(),
        ))
    }
}

/// Requires a composition in matrix order to chain: the right operand is relative to
/// the left operand's "of" (`lhs.0 == rhs.1`, for operands given as `(of, wrt)`). When
/// it fails but the reversed order would have chained, reports P4 (the order) instead.
#[inline(always)]
pub(crate) fn ensure_chain<K, A, B>(
    check: &'static Check,
    op: Op,
    (lhs_of, lhs_wrt): (K, K),
    (rhs_of, rhs_wrt): (K, K),
    lhs: &A,
    rhs: &B,
) -> Result<(), SemanticError>
where
    K: PartialEq + Into<Tag>,
    A: Describe + ?Sized,
    B: Describe + ?Sized,
{
    let reversed = lhs_wrt == rhs_of;
    let check = if reversed && lhs_of != rhs_wrt {
        &runtime_checks::P4Order
    } else {
        check
    };
    ensure(check, op, lhs_of, rhs_wrt, lhs, rhs)
}

/// Requires `body` to be inertial.
#[inline(always)]
pub(crate) fn ensure_inertial<A, B>(
    check: &'static Check,
    op: Op,
    body: BodyId,
    lhs: &A,
    rhs: &B,
) -> Result<(), SemanticError>
where
    A: Describe + ?Sized,
    B: Describe + ?Sized,
{
    if body.is_inertial() {
        Ok(())
    } else {
        Err(SemanticError::NotInertial {
            rule: check.rule,
            check,
            op,
            lhs: lhs.relation(),
            rhs: rhs.relation(),
            body,
        })
    }
}

/// Requires a wrench source that contributes to a sum: a body or a partial sum, not
/// the resultant (F1).
#[inline(always)]
pub(crate) fn ensure_contribution<A, B>(
    check: &'static Check,
    op: Op,
    source: SourceId,
    lhs: &A,
    rhs: &B,
) -> Result<(), SemanticError>
where
    A: Describe + ?Sized,
    B: Describe + ?Sized,
{
    if source != SourceId::NET {
        Ok(())
    } else {
        Err(SemanticError::Resultant {
            rule: check.rule,
            check,
            op,
            lhs: lhs.relation(),
            rhs: rhs.relation(),
        })
    }
}

/// Requires an acceleration of kind `expected`.
#[inline(always)]
pub(crate) fn ensure_kind<A: Describe + ?Sized>(
    check: &'static Check,
    op: Op,
    expected: AccelKindId,
    found: AccelKindId,
    acceleration: &A,
) -> Result<(), SemanticError> {
    if expected == found {
        Ok(())
    } else {
        Err(SemanticError::WrongKind {
            rule: check.rule,
            check,
            op,
            acceleration: acceleration.relation(),
            expected,
            found,
        })
    }
}

/// Requires an operand with exactly the relation `expected`.
#[inline(always)]
pub(crate) fn ensure_operand(
    check: &'static Check,
    op: Op,
    expected: Relation,
    found: Relation,
) -> Result<(), SemanticError> {
    if expected == found {
        Ok(())
    } else {
        Err(SemanticError::WrongOperand {
            rule: check.rule,
            check,
            op,
            expected,
            found,
        })
    }
}

#[cold]
#[inline(never)]
fn mismatch(
    check: &'static Check,
    op: Op,
    expected: Tag,
    found: Tag,
    lhs: Relation,
    rhs: Relation,
) -> SemanticError {
    SemanticError::Mismatch {
        rule: check.rule,
        check,
        op,
        lhs,
        rhs,
        expected,
        found,
    }
}
