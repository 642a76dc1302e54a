//! The stacked regressor of a fit, `y = W·π`: per sample, the rigid-body regressor
//! ([`regressor`], ten columns per moving body)
//! and, per joint coordinate, the columns of the terms the store model lacks.
//!
//! | columns | parameter | joint `j`'s row |
//! |---|---|---|
//! | `10·(i−1) .. 10·i` | body `i`'s `m, m·c, I_o` | the regressor's |
//! | then, per joint `j` | Coulomb `τ_c,j` \[N·m\] | `sign(q̇_j)`, filtered as the torque ([`Samples::coulomb`]) |
//! | then, per joint `j` | viscous `b_j` \[N·m·s/rad\] | `q̇_j` |
//! | then, per joint `j` | armature `I_a,j` \[kg·m²\] | `q̈_j` |
//!
//! The friction terms as [`Terms::friction`] asks; the armature (the rotor's
//! inertia reflected through the gearbox, which adds `I_a,j·q̈_j` to joint `j`
//! whatever the pose) when [`Terms::armature`]. Rows of joints inside the reversal
//! band ([`Samples::moving`]) are left out.
//!
//! ```
//! use semdyn::identify::stack::{FrictionTerms, Terms};
//! let terms = Terms { friction: FrictionTerms::CoulombViscous, armature: true };
//! assert_eq!(terms.extra_per_joint(), 3);
//! ```

use nalgebra::{DMatrix, DVector};

use super::samples::Samples;
use crate::dynamics::StateError;
use crate::dynamics::regressor::{PARAMETERS_PER_BODY, regressor};
use crate::model::DynamicsView;

/// Which friction terms a fit has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrictionTerms {
    /// None.
    None,
    /// Coulomb `τ_c·sign(q̇)`.
    Coulomb,
    /// Coulomb and viscous `b·q̇`.
    CoulombViscous,
}

/// The terms a fit has beyond the rigid bodies (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Terms {
    /// The friction terms.
    pub friction: FrictionTerms,
    /// An armature per joint.
    pub armature: bool,
}

/// What one parameter of the stack is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Parameter {
    /// Parameter `k` (module table order of the regressor) of moving body `body`
    /// (1-based, as the view's bodies).
    Body {
        /// The body.
        body: usize,
        /// 0…9: `m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz`.
        k: usize,
    },
    /// Joint coordinate `joint`'s (0-based) Coulomb torque.
    Coulomb {
        /// The joint coordinate.
        joint: usize,
    },
    /// Its viscous coefficient.
    Viscous {
        /// The joint coordinate.
        joint: usize,
    },
    /// Its armature.
    Armature {
        /// The joint coordinate.
        joint: usize,
    },
}

impl Parameter {
    /// A short name: `m3`, `m3·c3x`, `I3xx`, `fc2` (Coulomb), `fv2` (viscous), `Ia2`
    /// (armature), bodies and joints counted from 1.
    #[must_use]
    pub fn name(&self) -> String {
        const BODY: [&str; PARAMETERS_PER_BODY] = [
            "m", "m·cx", "m·cy", "m·cz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz",
        ];
        match *self {
            Parameter::Body { body, k } => match k {
                0 => format!("m{body}"),
                1..=3 => format!("m{body}·c{body}{}", ["x", "y", "z"][k - 1]),
                _ => format!("I{body}{}", &BODY[k][1..]),
            },
            Parameter::Coulomb { joint } => format!("fc{}", joint + 1),
            Parameter::Viscous { joint } => format!("fv{}", joint + 1),
            Parameter::Armature { joint } => format!("Ia{}", joint + 1),
        }
    }

    /// Its unit.
    #[must_use]
    pub fn unit(&self) -> &'static str {
        match *self {
            Parameter::Body { k: 0, .. } => "kg",
            Parameter::Body { k: 1..=3, .. } => "kg·m",
            Parameter::Body { .. } | Parameter::Armature { .. } => "kg·m²",
            Parameter::Coulomb { .. } => "N·m",
            Parameter::Viscous { .. } => "N·m·s/rad",
        }
    }
}

impl Terms {
    /// Rigid bodies only.
    pub const RIGID: Terms = Terms {
        friction: FrictionTerms::None,
        armature: false,
    };

    /// The columns per joint beyond the rigid bodies.
    #[must_use]
    pub fn extra_per_joint(&self) -> usize {
        let friction = match self.friction {
            FrictionTerms::None => 0,
            FrictionTerms::Coulomb => 1,
            FrictionTerms::CoulombViscous => 2,
        };
        friction + usize::from(self.armature)
    }

    /// The parameters of a stack on `view`, in column order.
    #[must_use]
    pub fn parameters(&self, view: &DynamicsView) -> Vec<Parameter> {
        let bodies = view.joint_count();
        let dof = view.dof();
        let mut p: Vec<Parameter> = (1..=bodies)
            .flat_map(|body| (0..PARAMETERS_PER_BODY).map(move |k| Parameter::Body { body, k }))
            .collect();
        if self.friction != FrictionTerms::None {
            p.extend((0..dof).map(|joint| Parameter::Coulomb { joint }));
        }
        if self.friction == FrictionTerms::CoulombViscous {
            p.extend((0..dof).map(|joint| Parameter::Viscous { joint }));
        }
        if self.armature {
            p.extend((0..dof).map(|joint| Parameter::Armature { joint }));
        }
        p
    }

    /// The `dof × columns` block of one state: the regressor, then the extra terms'
    /// columns, with `coulomb` the Coulomb column's value per joint (`sign(q̇)`, or
    /// its filtered value: [`Samples::coulomb`]).
    ///
    /// # Errors
    /// [`StateError`] for a state the regressor refuses.
    pub fn block(
        &self,
        view: &DynamicsView,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
        coulomb: &[f64],
    ) -> Result<DMatrix<f64>, StateError> {
        let y = regressor(view, q, qd, qdd)?;
        let dof = view.dof();
        let rigid = y.ncols();
        let mut block = DMatrix::zeros(dof, rigid + dof * self.extra_per_joint());
        block.columns_mut(0, rigid).copy_from(&y);
        let mut col = rigid;
        if self.friction != FrictionTerms::None {
            for j in 0..dof {
                block[(j, col + j)] = coulomb.get(j).copied().unwrap_or(0.0);
            }
            col += dof;
        }
        if self.friction == FrictionTerms::CoulombViscous {
            for j in 0..dof {
                block[(j, col + j)] = qd[j];
            }
            col += dof;
        }
        if self.armature {
            for j in 0..dof {
                block[(j, col + j)] = qdd[j];
            }
        }
        Ok(block)
    }

    /// The block of sample `k` of `samples`, every joint's row.
    ///
    /// # Errors
    /// [`StateError`] for a sample the regressor refuses.
    pub fn sample_block(
        &self,
        view: &DynamicsView,
        samples: &Samples,
        k: usize,
    ) -> Result<DMatrix<f64>, StateError> {
        self.block(
            view,
            &samples.q[k],
            &samples.qd[k],
            &samples.qdd[k],
            &samples.coulomb[k],
        )
    }

    /// The stack of `samples` (see the [module docs](self)).
    ///
    /// # Errors
    /// [`StateError`] for a sample the regressor refuses.
    pub fn stack(&self, view: &DynamicsView, samples: &Samples) -> Result<Stack, StateError> {
        let dof = view.dof();
        let columns = self.parameters(view).len();
        let used: usize = samples
            .moving
            .iter()
            .map(|m| m.iter().take(dof).filter(|x| **x).count())
            .sum();
        let mut w = DMatrix::zeros(used, columns);
        let mut y = DVector::zeros(used);
        let mut joint = Vec::with_capacity(used);
        let mut sample = Vec::with_capacity(used);
        let mut row = 0;
        for k in 0..samples.len() {
            let block = self.sample_block(view, samples, k)?;
            for j in 0..dof {
                if samples.moving[k][j] {
                    w.row_mut(row).copy_from(&block.row(j));
                    y[row] = samples.tau[k][j];
                    joint.push(j);
                    sample.push(k);
                    row += 1;
                }
            }
        }
        Ok(Stack {
            w,
            y,
            joint,
            sample,
        })
    }
}

/// The stacked regressor and torques (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct Stack {
    /// `W`, a row per used joint row of every sample.
    pub w: DMatrix<f64>,
    /// The measured torques.
    pub y: DVector<f64>,
    /// Each row's joint coordinate.
    pub joint: Vec<usize>,
    /// Each row's sample.
    pub sample: Vec<usize>,
}
