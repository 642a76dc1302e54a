//! The quantities the referee compares, their names and units.

/// A quantity the referee compares.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Quantity {
    /// Inverse dynamics `τ(q, q̇, q̈)`.
    InverseDynamics,
    /// The gravity torques `g(q)`.
    Gravity,
    /// The mass matrix `M(q)`.
    MassMatrix,
    /// `C(q, q̇)·q̇`.
    Coriolis,
    /// Forward dynamics `q̈(q, q̇, τ)`.
    ForwardDynamics,
    /// Link poses relative to the root.
    Pose,
    /// Link Jacobians.
    Jacobian,
}

impl Quantity {
    /// Every quantity, in report order.
    pub const ALL: [Quantity; 7] = [
        Quantity::InverseDynamics,
        Quantity::Gravity,
        Quantity::MassMatrix,
        Quantity::Coriolis,
        Quantity::ForwardDynamics,
        Quantity::Pose,
        Quantity::Jacobian,
    ];

    /// The short name (`tau`, `g`, `M`, `c`, `fd`, `pose`, `jacobian`), also the
    /// key of the external protocol.
    pub const fn name(self) -> &'static str {
        match self {
            Quantity::InverseDynamics => "tau",
            Quantity::Gravity => "g",
            Quantity::MassMatrix => "M",
            Quantity::Coriolis => "c",
            Quantity::ForwardDynamics => "fd",
            Quantity::Pose => "pose",
            Quantity::Jacobian => "jacobian",
        }
    }

    /// The quantity named `name`.
    pub fn from_name(name: &str) -> Option<Quantity> {
        Quantity::ALL.into_iter().find(|q| q.name() == name)
    }

    /// What it is, for messages.
    pub const fn describe(self) -> &'static str {
        match self {
            Quantity::InverseDynamics => "inverse-dynamics torques",
            Quantity::Gravity => "gravity torques",
            Quantity::MassMatrix => "mass matrix",
            Quantity::Coriolis => "Coriolis torques",
            Quantity::ForwardDynamics => "forward-dynamics accelerations",
            Quantity::Pose => "link poses",
            Quantity::Jacobian => "link Jacobians",
        }
    }

    /// Its unit for revolute joints.
    pub const fn unit(self) -> &'static str {
        match self {
            Quantity::InverseDynamics | Quantity::Gravity | Quantity::Coriolis => "N·m",
            Quantity::MassMatrix => "kg·m²",
            Quantity::ForwardDynamics => "rad/s²",
            Quantity::Pose => "m or rad",
            Quantity::Jacobian => "m/rad or 1",
        }
    }
}
