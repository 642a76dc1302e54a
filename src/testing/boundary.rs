//! The boundary between the model and the code under test: how the model's joint
//! values reach the code in the order and units it declares ([`Declared`]), and the
//! mistakes made there ([`BoundaryMistake`]): another joint order, another angle
//! unit, another zero, a mass matrix right in one triangle, another Jacobian
//! convention.

use super::engine::{AngleUnit, Conventions, JacobianConvention, JacobianRows};
use crate::model::Model;

/// Why the declared conventions do not fit the model.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum ConventionError {
    /// A declared joint is not a joint of the model with a coordinate.
    #[error(
        "the declared joint order names `{joint}`, which is not a movable joint of the model (its joints: {known})"
    )]
    UnknownJoint {
        /// The name.
        joint: String,
        /// The model's movable joints, comma-separated.
        known: String,
    },
    /// A declared joint follows another (a URDF mimic joint): it has no coordinate.
    #[error(
        "the declared joint order names `{joint}`, a mimic of `{leader}`: it has no coordinate of its own, leave it out"
    )]
    MimicJoint {
        /// The name.
        joint: String,
        /// The joint it follows.
        leader: String,
    },
    /// A joint of the model is not in the declared order.
    #[error("the declared joint order leaves out the model's joint `{joint}`")]
    MissingJoint {
        /// The joint.
        joint: String,
    },
    /// A joint is declared twice.
    #[error("the declared joint order names `{joint}` twice")]
    RepeatedJoint {
        /// The joint.
        joint: String,
    },
    /// The declared zero has another length.
    #[error("the declared zero has {found} angles for {expected} joints")]
    ZeroLength {
        /// The model's coordinates.
        expected: usize,
        /// Given.
        found: usize,
    },
    /// A declared zero is not finite.
    #[error("the declared zero of joint `{joint}` is not finite")]
    ZeroNotFinite {
        /// The joint.
        joint: String,
    },
}

/// The declared boundary, resolved against a model.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Declared {
    /// The model coordinate at each of the code's positions.
    pub order: Vec<usize>,
    /// Per model coordinate: the code's units per model unit.
    pub scale: Vec<f64>,
    /// Per model coordinate: the code's value at the model's zero.
    pub zero: Vec<f64>,
    /// The Jacobian convention.
    pub jacobian: JacobianConvention,
    /// The model's coordinate names.
    pub names: Vec<String>,
    /// Which coordinates are rotations.
    pub revolute: Vec<bool>,
    /// As declared.
    pub conventions: Conventions,
}

impl Declared {
    pub fn new(model: &Model, c: &Conventions) -> Result<Declared, ConventionError> {
        let names: Vec<String> = model.movable_joints().map(|j| j.name.clone()).collect();
        let revolute: Vec<bool> = model
            .movable_joints()
            .map(|j| j.kind().is_rotational())
            .collect();
        let n = names.len();
        let order = match &c.joints {
            None => (0..n).collect(),
            Some(declared) => {
                let mut order = Vec::with_capacity(n);
                for d in declared {
                    let i = names.iter().position(|x| x == d).ok_or_else(|| {
                        match model
                            .joints()
                            .iter()
                            .find(|j| &j.name == d)
                            .and_then(|j| j.mimic.as_ref())
                        {
                            Some(m) => ConventionError::MimicJoint {
                                joint: d.clone(),
                                leader: m.joint.clone(),
                            },
                            None => ConventionError::UnknownJoint {
                                joint: d.clone(),
                                known: names.join(", "),
                            },
                        }
                    })?;
                    if order.contains(&i) {
                        return Err(ConventionError::RepeatedJoint { joint: d.clone() });
                    }
                    order.push(i);
                }
                if let Some(missing) = (0..n).find(|i| !order.contains(i)) {
                    return Err(ConventionError::MissingJoint {
                        joint: names[missing].clone(),
                    });
                }
                order
            }
        };
        let scale: Vec<f64> = revolute
            .iter()
            .map(|&r| if r { c.angles.per_radian() } else { 1.0 })
            .collect();
        let mut zero = vec![0.0; n];
        if let Some(z) = &c.zero {
            if z.len() != n {
                return Err(ConventionError::ZeroLength {
                    expected: n,
                    found: z.len(),
                });
            }
            for (k, &v) in z.iter().enumerate() {
                if !v.is_finite() {
                    return Err(ConventionError::ZeroNotFinite {
                        joint: names[order[k]].clone(),
                    });
                }
                zero[order[k]] = v;
            }
        }
        Ok(Declared {
            order,
            scale,
            zero,
            jacobian: c.jacobian,
            names,
            revolute,
            conventions: c.clone(),
        })
    }

    /// Positions as the code takes them.
    pub fn positions(&self, x: &[f64]) -> Vec<f64> {
        self.order
            .iter()
            .map(|&i| x[i] * self.scale[i] + self.zero[i])
            .collect()
    }

    /// Velocities or accelerations as the code takes them.
    pub fn rates(&self, x: &[f64]) -> Vec<f64> {
        self.order.iter().map(|&i| x[i] * self.scale[i]).collect()
    }

    /// Torques as the code takes them.
    pub fn torques(&self, x: &[f64]) -> Vec<f64> {
        self.order.iter().map(|&i| x[i]).collect()
    }

    /// A torque-like vector of the code in the model's order; `None` when its length
    /// is not the model's.
    pub fn vector(&self, u: &[f64]) -> Option<Vec<f64>> {
        (u.len() == self.order.len()).then(|| {
            let mut x = vec![0.0; u.len()];
            for (k, &i) in self.order.iter().enumerate() {
                x[i] = u[k];
            }
            x
        })
    }

    /// The code's accelerations in the model's order and units.
    pub fn accelerations(&self, u: &[f64]) -> Option<Vec<f64>> {
        let mut x = self.vector(u)?;
        for (i, v) in x.iter_mut().enumerate() {
            *v /= self.scale[i];
        }
        Some(x)
    }

    /// The code's mass matrix in the model's order, row-major.
    pub fn matrix(&self, rows: &[Vec<f64>]) -> Option<Vec<f64>> {
        let n = self.order.len();
        if rows.len() != n || rows.iter().any(|r| r.len() != n) {
            return None;
        }
        let mut m = vec![0.0; n * n];
        for (a, &i) in self.order.iter().enumerate() {
            for (b, &j) in self.order.iter().enumerate() {
                m[i * n + j] = rows[a][b];
            }
        }
        Some(m)
    }

    /// The code's Jacobian in the model's column order, angular rows first,
    /// row-major.
    pub fn jacobian(&self, rows: &[Vec<f64>]) -> Option<Vec<f64>> {
        let n = self.order.len();
        if rows.len() != 6 || rows.iter().any(|r| r.len() != n) {
            return None;
        }
        let mut j = vec![0.0; 6 * n];
        for (r, row) in rows.iter().enumerate() {
            let to = match self.jacobian.rows {
                JacobianRows::AngularFirst => r,
                JacobianRows::LinearFirst => (r + 3) % 6,
            };
            for (k, &i) in self.order.iter().enumerate() {
                j[to * n + i] = row[k];
            }
        }
        Some(j)
    }

    /// The code's pose as `[R | p]` by rows.
    pub fn pose(&self, x: &[[f64; 4]; 4]) -> Vec<f64> {
        x[..3].iter().flat_map(|r| r.iter().copied()).collect()
    }
}

/// A triangle of a matrix.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Triangle {
    /// On and above the diagonal.
    Upper,
    /// On and below the diagonal.
    Lower,
}

/// How a zero shift reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[non_exhaustive]
pub enum ZeroReading {
    /// The code does not take off the zero it declared.
    DeclaredZeroNotApplied,
    /// The code takes off its declared zero twice, or adds it where it should take it
    /// off.
    DeclaredZeroReversed,
    /// The code takes youBot raw (driver) angles, zero at the mechanical stops, where
    /// the model's candle angles are sent
    /// (the candle offsets of docs/youbot.md §"Candle offsets").
    RawForCandle,
    /// The code takes candle angles where the model's raw angles are sent.
    CandleForRaw,
    /// Another shift.
    Shifted,
}

impl ZeroReading {
    /// One line for messages.
    pub const fn describe(self) -> &'static str {
        match self {
            ZeroReading::DeclaredZeroNotApplied => "it does not take off the zero it declared",
            ZeroReading::DeclaredZeroReversed => "it applies its declared zero the wrong way",
            ZeroReading::RawForCandle => {
                "it reads youBot raw (driver) angles, zero at the mechanical stops, where the model's candle angles are sent"
            }
            ZeroReading::CandleForRaw => {
                "it reads youBot candle angles where the model's raw (driver) angles are sent"
            }
            ZeroReading::Shifted => "its angles have another zero",
        }
    }
}

/// A mistake at the boundary between the model and the code under test.
#[derive(Clone, Debug, PartialEq)]
#[non_exhaustive]
pub enum BoundaryMistake {
    /// The code reads its joints in another order than it declared.
    JointOrder {
        /// As declared.
        declared: Vec<String>,
        /// As the code's numbers read.
        used: Vec<String>,
    },
    /// The code reads its joint values in another unit than it declared.
    AngleUnit {
        /// As declared.
        declared: AngleUnit,
        /// As the code's numbers read.
        used: AngleUnit,
    },
    /// The code's angles have another zero: its angle is the one it was sent plus
    /// `offsets` (model order, rad or m; `None` where the states do not tell).
    AngleZero {
        /// Per model joint.
        offsets: Vec<Option<f64>>,
        /// What the shift is.
        reading: ZeroReading,
    },
    /// The code's mass matrix is right in one triangle only (Pinocchio's `crba` fills
    /// the upper triangle and leaves the rest of `data.M` as it was).
    MassMatrixTriangle {
        /// The triangle that is right.
        filled: Triangle,
    },
    /// The code's Jacobians follow another convention than it declared.
    JacobianConvention {
        /// As declared.
        declared: JacobianConvention,
        /// As the code's numbers read.
        used: JacobianConvention,
    },
}

impl BoundaryMistake {
    /// A short identifier (`joint_order`, `angle_unit`, `angle_zero`,
    /// `mass_matrix_triangle`, `jacobian_convention`).
    pub const fn id(&self) -> &'static str {
        match self {
            BoundaryMistake::JointOrder { .. } => "joint_order",
            BoundaryMistake::AngleUnit { .. } => "angle_unit",
            BoundaryMistake::AngleZero { .. } => "angle_zero",
            BoundaryMistake::MassMatrixTriangle { .. } => "mass_matrix_triangle",
            BoundaryMistake::JacobianConvention { .. } => "jacobian_convention",
        }
    }
}

fn jacobian_name(c: &JacobianConvention) -> String {
    format!(
        "{} axes, {} rows first",
        match c.axes {
            crate::dynamics::kinematics::JacobianAxes::Local => "the link's own",
            crate::dynamics::kinematics::JacobianAxes::WorldAligned => "world-aligned",
        },
        match c.rows {
            JacobianRows::LinearFirst => "linear",
            JacobianRows::AngularFirst => "angular",
        }
    )
}

impl core::fmt::Display for BoundaryMistake {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            BoundaryMistake::JointOrder { declared, used } => write!(
                f,
                "it reads its joints in the order [{}], not the declared [{}]",
                used.join(", "),
                declared.join(", ")
            ),
            BoundaryMistake::AngleUnit { declared, used } => write!(
                f,
                "it reads its joint values in {}, not the declared {}",
                used.name(),
                declared.name()
            ),
            BoundaryMistake::AngleZero { offsets, reading } => {
                let o: Vec<String> = offsets
                    .iter()
                    .map(|o| o.map_or("any".to_string(), |x| format!("{x:.6}")))
                    .collect();
                write!(
                    f,
                    "{}: its angle is the one sent plus [{}]",
                    reading.describe(),
                    o.join(", ")
                )
            }
            BoundaryMistake::MassMatrixTriangle { filled } => write!(
                f,
                "its mass matrix is right in the {} triangle only: it is not symmetrised",
                match filled {
                    Triangle::Upper => "upper",
                    Triangle::Lower => "lower",
                }
            ),
            BoundaryMistake::JacobianConvention { declared, used } => write!(
                f,
                "its Jacobians are in {}, not the declared {}",
                jacobian_name(used),
                jacobian_name(declared)
            ),
        }
    }
}
