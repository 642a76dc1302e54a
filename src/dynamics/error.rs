//! What the dynamics refuse, each error naming the joint, link, frame or body: a
//! joint state ([`StateError`], shared with the model's statics), an external wrench,
//! a kinematics target, a fixed-size chain, a batch, the tag check of a model.

use core::fmt;

use crate::model::BodyIndex;
pub use crate::model::statics::StateError;

/// Why inverse dynamics with external wrenches was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum WrenchError {
    /// The joint state is not valid for the model.
    #[error(transparent)]
    State(#[from] StateError),
    /// No link of the model has this name.
    #[error("external wrench on `{0}`: no link of that name in the model")]
    UnknownLink(String),
    /// A force or moment component is NaN or infinite.
    #[error("external wrench on `{link}`: {what} is {value:?}, not finite")]
    NonFinite {
        /// The link named by the wrench.
        link: String,
        /// Which component.
        what: WrenchComponent,
        /// The component's vector.
        value: [f64; 3],
    },
}

/// One component of an external wrench: which vector and which axis (0 = x).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum WrenchComponent {
    /// `force[axis]`.
    Force(usize),
    /// `moment[axis]`.
    Moment(usize),
}

impl fmt::Display for WrenchComponent {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WrenchComponent::Force(k) => write!(f, "force[{k}]"),
            WrenchComponent::Moment(k) => write!(f, "moment[{k}]"),
        }
    }
}

/// Why a kinematic query was refused.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum KinematicsError {
    /// The joint state is not valid for the model.
    #[error(transparent)]
    State(#[from] StateError),
    /// No link has this name.
    #[error("no link named `{0}` in the model")]
    UnknownLink(String),
    /// No named frame has this name.
    #[error("no frame named `{0}` in the model")]
    UnknownFrame(String),
    /// The body index is not one of the view's bodies.
    #[error("no body {body} in the dynamics view: it has {bodies} bodies, the root 0 included")]
    UnknownBody {
        /// The index given.
        body: BodyIndex,
        /// How many bodies the view has.
        bodies: usize,
    },
    /// The view was not made from this model as it is now (another model, or this one
    /// before a change): its poses would carry this model's tags on other numbers.
    #[error(
        "G3: the dynamics view is not a view of model `{0}` as it is now: make it with DynamicsView::new(&model)"
    )]
    NotTheModelsView(String),
}

/// Why a [`DynamicsView`](crate::model::DynamicsView) is not a `FixedChain<N>` (or a typed chain of a known
/// robot).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ChainError {
    /// A body does not hang from the body before it: the view is a tree (or its
    /// bodies are not in chain order), which an `N`-joint chain cannot hold.
    #[error(
        "not a serial chain: {} (link `{link}`, body {body}) hangs from link `{parent}`, not from the previous body's link `{previous}`",
        match joint { Some(j) => format!("joint `{j}`"), None => "the joint".to_owned() }
    )]
    NotSerial {
        /// The offending body's index in the view.
        body: BodyIndex,
        /// Its movable joint's name (`None` when built from a view alone, which keeps
        /// no joint names).
        joint: Option<String>,
        /// Its link (the body frame's link).
        link: String,
        /// The link of the body it hangs from.
        parent: String,
        /// The link of body `body − 1`, where a chain would have it hang.
        previous: String,
    },
    /// A body's joint is a mimic joint: a chain of `N` coordinates moves each body by
    /// its own.
    #[error(
        "link `{link}` (body {body}) moves with a mimic joint; FixedChain takes no mimic joint (use TypedEngine)"
    )]
    Mimic {
        /// The body whose joint is a mimic.
        body: BodyIndex,
        /// Its link.
        link: String,
    },
    /// The chain has another number of degrees of freedom than the type says.
    #[error("the chain has {found} degrees of freedom, FixedChain<{expected}> needs {expected}")]
    Dof {
        /// `N`, the degrees of freedom of the type.
        expected: usize,
        /// The degrees of freedom of the model (movable joints, fixed ones merged).
        found: usize,
    },
}

/// Why a batch call ([`FixedChain::inverse_dynamics_batch`](super::FixedChain::inverse_dynamics_batch),
/// [`TypedEngine::inverse_dynamics_batch_in`](super::TypedEngine::inverse_dynamics_batch_in)) computed nothing.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum BatchError {
    /// The slices differ in length.
    #[error("the batch's slices differ in length: q {q}, q̇ {qd}, q̈ {qdd}, τ {tau}")]
    Lengths {
        /// States in `q`.
        q: usize,
        /// States in `q̇`.
        qd: usize,
        /// States in `q̈`.
        qdd: usize,
        /// Room in `τ`.
        tau: usize,
    },
    /// The workspace was made for another model.
    #[error("the workspace: {0}")]
    Workspace(#[source] StateError),
    /// A state is not finite.
    #[error("state {state}: {error}")]
    State {
        /// Its index in the batch.
        state: usize,
        /// What is wrong with it.
        error: StateError,
    },
}

/// Why a model's frames do not chain from the root ([`tag_check`](super::check::tag_check)).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum TagCheckError {
    /// A joint cannot be placed at `q = 0`.
    #[error(transparent)]
    Motion(#[from] crate::model::JointValueError),
    /// A joint's origin or motion does not compose with its parent's frame.
    #[error("joint `{joint}`: {cause}")]
    Chain {
        /// The joint.
        joint: String,
        /// The refused composition, naming its rule.
        #[source]
        cause: Box<crate::checked::SemanticError>,
    },
}
