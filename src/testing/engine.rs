//! What the code under test computes, and the conventions it declares.
//!
//! A user's engine implements [`UserEngine`]: each method is one quantity, and a
//! method left at its default answers [`NotAnswered::NotComputed`] (the referee
//! compares what is computed and nothing else). [`Closures`] builds one from
//! closures. Values cross in the user's joint order and units, as
//! [`Conventions`] declares them.

use crate::dynamics::kinematics::JacobianAxes;

/// The unit of the joint positions, velocities and accelerations the code takes (and
/// of the accelerations its forward dynamics returns) for revolute joints; prismatic
/// joints are in metres either way. Torques, the mass matrix and Jacobian columns are
/// per radian in both.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum AngleUnit {
    /// rad, rad/s, rad/s².
    #[default]
    Radians,
    /// °, °/s, °/s².
    Degrees,
}

impl AngleUnit {
    /// The user's value of one radian.
    pub const fn per_radian(self) -> f64 {
        match self {
            AngleUnit::Radians => 1.0,
            AngleUnit::Degrees => 180.0 / core::f64::consts::PI,
        }
    }

    /// The name (`rad`, `deg`).
    pub const fn name(self) -> &'static str {
        match self {
            AngleUnit::Radians => "rad",
            AngleUnit::Degrees => "deg",
        }
    }
}

/// The order of a Jacobian's six rows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum JacobianRows {
    /// Linear velocity then angular (KDL's `Jacobian`, Pinocchio's `getFrameJacobian`).
    #[default]
    LinearFirst,
    /// Angular velocity then linear (Featherstone's spatial vectors, semdyn's engines).
    AngularFirst,
}

/// How the code's Jacobians read: `J·q̇` is the twist of the link frame relative to
/// the root at the link frame's origin, in the axes and row order declared.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct JacobianConvention {
    /// The axes of the twist.
    pub axes: JacobianAxes,
    /// The row order.
    pub rows: JacobianRows,
}

impl Default for JacobianConvention {
    /// World-aligned axes, linear rows first: KDL's `ChainJntToJacSolver` and
    /// Pinocchio's `LOCAL_WORLD_ALIGNED`.
    fn default() -> Self {
        JacobianConvention {
            axes: JacobianAxes::WorldAligned,
            rows: JacobianRows::LinearFirst,
        }
    }
}

/// The conventions the code under test declares at its boundary.
///
/// A joint value `x` of the model (radians, the model's zero) reaches the code as
/// `x · per_radian + zero` in the code's joint order.
///
/// ```
/// use semdyn::testing::{AngleUnit, Conventions};
/// let c = Conventions::default()
///     .joints(["j2", "j1"])
///     .angles(AngleUnit::Degrees)
///     .zero([90.0, 0.0]);
/// assert_eq!(c.joints.as_deref(), Some(&["j2".to_string(), "j1".to_string()][..]));
/// ```
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Conventions {
    /// The code's joint order, by the model's joint names; `None`: the model's order.
    pub joints: Option<Vec<String>>,
    /// The unit of its joint values.
    pub angles: AngleUnit,
    /// The code's angle of each joint (its order, its unit) at the model's zero;
    /// `None`: the model's zero.
    pub zero: Option<Vec<f64>>,
    /// How its Jacobians read.
    pub jacobian: JacobianConvention,
}

impl Conventions {
    /// The code's joint order, by name.
    pub fn joints<S: Into<String>>(mut self, names: impl IntoIterator<Item = S>) -> Self {
        self.joints = Some(names.into_iter().map(Into::into).collect());
        self
    }

    /// The unit of the code's joint values.
    pub fn angles(mut self, unit: AngleUnit) -> Self {
        self.angles = unit;
        self
    }

    /// The code's angles at the model's zero, in the code's order and unit.
    pub fn zero(mut self, zero: impl IntoIterator<Item = f64>) -> Self {
        self.zero = Some(zero.into_iter().collect());
        self
    }

    /// How the code's Jacobians read.
    pub fn jacobian(mut self, convention: JacobianConvention) -> Self {
        self.jacobian = convention;
        self
    }
}

/// Why the code under test gave no value.
#[derive(Debug)]
pub enum NotAnswered {
    /// It does not compute this quantity (the default of every [`UserEngine`] method).
    NotComputed,
    /// It failed; the referee reports the failure against the state.
    Failed(Box<dyn std::error::Error + Send + Sync>),
}

impl<E: Into<Box<dyn std::error::Error + Send + Sync>>> From<E> for NotAnswered {
    fn from(e: E) -> Self {
        NotAnswered::Failed(e.into())
    }
}

/// A value of the code under test, or why there is none.
pub type Answer<T> = Result<T, NotAnswered>;

/// The code under test: what it computes, in its joint order and units
/// ([`conventions`](Self::conventions)). Implement the quantities the code has; the
/// others answer [`NotAnswered::NotComputed`].
///
/// ```
/// use semdyn::testing::{Answer, UserEngine};
/// /// A pendulum of 1 kg at 0.5 m about a horizontal axis (the model's
/// /// `models/synthetic/single_link_probe.urdf` is another).
/// struct Pendulum;
/// impl UserEngine for Pendulum {
///     fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
///         Ok(vec![9.81 * 0.5 * q[0].cos()])
///     }
/// }
/// assert!(Pendulum.inverse_dynamics(&[0.0], &[0.0], &[0.0]).is_err());
/// ```
pub trait UserEngine {
    /// The engine's name in the report.
    fn name(&self) -> String {
        "your engine".to_string()
    }

    /// The conventions at its boundary.
    fn conventions(&self) -> Conventions {
        Conventions::default()
    }

    /// Inverse dynamics `τ(q, q̇, q̈)`.
    fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Answer<Vec<f64>> {
        let _ = (q, qd, qdd);
        Err(NotAnswered::NotComputed)
    }

    /// The gravity torques `g(q)`.
    fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
        let _ = q;
        Err(NotAnswered::NotComputed)
    }

    /// The mass matrix `M(q)`, by rows.
    fn mass_matrix(&mut self, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        let _ = q;
        Err(NotAnswered::NotComputed)
    }

    /// The Coriolis and centrifugal torques `C(q, q̇)·q̇`.
    fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> Answer<Vec<f64>> {
        let _ = (q, qd);
        Err(NotAnswered::NotComputed)
    }

    /// Forward dynamics: `q̈` for the torques `tau` at `(q, q̇)`.
    fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Answer<Vec<f64>> {
        let _ = (q, qd, tau);
        Err(NotAnswered::NotComputed)
    }

    /// The pose of link `link` relative to the model's root, as a homogeneous matrix
    /// by rows (rotation and translation in metres).
    fn pose(&mut self, link: &str, q: &[f64]) -> Answer<[[f64; 4]; 4]> {
        let _ = (link, q);
        Err(NotAnswered::NotComputed)
    }

    /// The Jacobian of link `link` (six rows of one entry per joint), as
    /// [`Conventions::jacobian`] declares.
    fn jacobian(&mut self, link: &str, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        let _ = (link, q);
        Err(NotAnswered::NotComputed)
    }
}

impl<T: UserEngine + ?Sized> UserEngine for &mut T {
    fn name(&self) -> String {
        (**self).name()
    }
    fn conventions(&self) -> Conventions {
        (**self).conventions()
    }
    fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Answer<Vec<f64>> {
        (**self).inverse_dynamics(q, qd, qdd)
    }
    fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
        (**self).gravity(q)
    }
    fn mass_matrix(&mut self, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        (**self).mass_matrix(q)
    }
    fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> Answer<Vec<f64>> {
        (**self).coriolis(q, qd)
    }
    fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Answer<Vec<f64>> {
        (**self).forward_dynamics(q, qd, tau)
    }
    fn pose(&mut self, link: &str, q: &[f64]) -> Answer<[[f64; 4]; 4]> {
        (**self).pose(link, q)
    }
    fn jacobian(&mut self, link: &str, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        (**self).jacobian(link, q)
    }
}

type Unary<T> = Box<dyn FnMut(&[f64]) -> T>;
type Binary<T> = Box<dyn FnMut(&[f64], &[f64]) -> T>;
type Ternary<T> = Box<dyn FnMut(&[f64], &[f64], &[f64]) -> T>;
type OfLink<T> = Box<dyn FnMut(&str, &[f64]) -> T>;

/// A [`UserEngine`] made of closures, one per quantity the code computes.
///
/// ```
/// use semdyn::testing::{Closures, UserEngine};
/// let mut engine = Closures::new("pendulum").with_gravity(|q| vec![9.81 * 0.5 * q[0].cos()]);
/// assert_eq!(engine.gravity(&[0.0]).unwrap(), [9.81 * 0.5]);
/// assert!(engine.mass_matrix(&[0.0]).is_err());
/// ```
pub struct Closures {
    name: String,
    conventions: Conventions,
    tau: Option<Ternary<Vec<f64>>>,
    g: Option<Unary<Vec<f64>>>,
    m: Option<Unary<Vec<Vec<f64>>>>,
    c: Option<Binary<Vec<f64>>>,
    fd: Option<Ternary<Vec<f64>>>,
    pose: Option<OfLink<[[f64; 4]; 4]>>,
    jacobian: Option<OfLink<Vec<Vec<f64>>>>,
}

impl core::fmt::Debug for Closures {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("Closures")
            .field("name", &self.name)
            .field("conventions", &self.conventions)
            .finish_non_exhaustive()
    }
}

impl Closures {
    /// An engine named `name` that computes nothing yet, in the model's conventions.
    pub fn new(name: impl Into<String>) -> Closures {
        Closures {
            name: name.into(),
            conventions: Conventions::default(),
            tau: None,
            g: None,
            m: None,
            c: None,
            fd: None,
            pose: None,
            jacobian: None,
        }
    }

    /// Its conventions.
    pub fn with_conventions(mut self, c: Conventions) -> Self {
        self.conventions = c;
        self
    }

    /// Inverse dynamics.
    pub fn with_inverse_dynamics(
        mut self,
        f: impl FnMut(&[f64], &[f64], &[f64]) -> Vec<f64> + 'static,
    ) -> Self {
        self.tau = Some(Box::new(f));
        self
    }

    /// Gravity torques.
    pub fn with_gravity(mut self, f: impl FnMut(&[f64]) -> Vec<f64> + 'static) -> Self {
        self.g = Some(Box::new(f));
        self
    }

    /// The mass matrix, by rows.
    pub fn with_mass_matrix(mut self, f: impl FnMut(&[f64]) -> Vec<Vec<f64>> + 'static) -> Self {
        self.m = Some(Box::new(f));
        self
    }

    /// `C(q, q̇)·q̇`.
    pub fn with_coriolis(mut self, f: impl FnMut(&[f64], &[f64]) -> Vec<f64> + 'static) -> Self {
        self.c = Some(Box::new(f));
        self
    }

    /// Forward dynamics.
    pub fn with_forward_dynamics(
        mut self,
        f: impl FnMut(&[f64], &[f64], &[f64]) -> Vec<f64> + 'static,
    ) -> Self {
        self.fd = Some(Box::new(f));
        self
    }

    /// Link poses.
    pub fn with_pose(mut self, f: impl FnMut(&str, &[f64]) -> [[f64; 4]; 4] + 'static) -> Self {
        self.pose = Some(Box::new(f));
        self
    }

    /// Link Jacobians.
    pub fn with_jacobian(mut self, f: impl FnMut(&str, &[f64]) -> Vec<Vec<f64>> + 'static) -> Self {
        self.jacobian = Some(Box::new(f));
        self
    }
}

impl UserEngine for Closures {
    fn name(&self) -> String {
        self.name.clone()
    }
    fn conventions(&self) -> Conventions {
        self.conventions.clone()
    }
    fn inverse_dynamics(&mut self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Answer<Vec<f64>> {
        self.tau
            .as_mut()
            .map(|f| f(q, qd, qdd))
            .ok_or(NotAnswered::NotComputed)
    }
    fn gravity(&mut self, q: &[f64]) -> Answer<Vec<f64>> {
        self.g
            .as_mut()
            .map(|f| f(q))
            .ok_or(NotAnswered::NotComputed)
    }
    fn mass_matrix(&mut self, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        self.m
            .as_mut()
            .map(|f| f(q))
            .ok_or(NotAnswered::NotComputed)
    }
    fn coriolis(&mut self, q: &[f64], qd: &[f64]) -> Answer<Vec<f64>> {
        self.c
            .as_mut()
            .map(|f| f(q, qd))
            .ok_or(NotAnswered::NotComputed)
    }
    fn forward_dynamics(&mut self, q: &[f64], qd: &[f64], tau: &[f64]) -> Answer<Vec<f64>> {
        self.fd
            .as_mut()
            .map(|f| f(q, qd, tau))
            .ok_or(NotAnswered::NotComputed)
    }
    fn pose(&mut self, link: &str, q: &[f64]) -> Answer<[[f64; 4]; 4]> {
        self.pose
            .as_mut()
            .map(|f| f(link, q))
            .ok_or(NotAnswered::NotComputed)
    }
    fn jacobian(&mut self, link: &str, q: &[f64]) -> Answer<Vec<Vec<f64>>> {
        self.jacobian
            .as_mut()
            .map(|f| f(link, q))
            .ok_or(NotAnswered::NotComputed)
    }
}
