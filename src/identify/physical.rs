//! Physical consistency of one body's ten inertial parameters, and the smooth
//! parameterisation that keeps a fit inside it.
//!
//! - **Consistency** (Wensing, Kim & Slotine, "Linear matrix inequalities for
//!   physically consistent inertial parameter identification", IEEE RA-L 2018): the
//!   parameters are those of some mass distribution exactly when the **pseudo-inertia**
//!   `J = [[Σ, h], [hᵀ, m]]` is positive definite, with `h = m·c` and the second
//!   moment `Σ = ½·tr(I_o)·1 − I_o` about the body origin. This implies `m > 0`, the
//!   rotational inertia about the centre of mass positive definite, and the
//!   triangle inequality of its principal moments (`I₁ + I₂ ≥ I₃`).
//! - **Projection**: the nearest pseudo-inertia (Frobenius norm) with every
//!   eigenvalue at least `ε` is `J` with its eigenvalues clipped at `ε`
//!   ([`project`]); `J ↦ π` is linear and invertible ([`from_pseudo_inertia`]), so a
//!   fit can keep its bodies in the consistent set by projecting pseudo-inertias
//!   ([`estimate`](super::estimate)'s physical fit).
//!
//! ```
//! use semdyn::identify::physical::{Consistency, from_pseudo_inertia, project, pseudo_inertia};
//! // 2 kg centred 0.5 m along x, of some extent: physical, and J takes it there and back.
//! let boxy = [2.0, 1.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.52, 0.0, 0.52];
//! assert!(Consistency::of(&boxy).is_physical());
//! let back = from_pseudo_inertia(&pseudo_inertia(&boxy));
//! assert!(back.iter().zip(&boxy).all(|(a, b)| (a - b).abs() < 1e-15));
//! // A body whose Ixx exceeds Iyy + Izz about its centre breaks the triangle inequality.
//! let bad = [1.0, 0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.1, 0.0, 0.1];
//! assert!(Consistency::of(&bad).triangle < 0.0);
//! assert!(!Consistency::of(&bad).is_physical());
//! // Its projection is physical, and the box is its own projection.
//! let fixed = from_pseudo_inertia(&project(&pseudo_inertia(&bad), 1e-9));
//! assert!(Consistency::of(&fixed).is_physical());
//! let same = from_pseudo_inertia(&project(&pseudo_inertia(&boxy), 1e-9));
//! assert!(same.iter().zip(&boxy).all(|(a, b)| (a - b).abs() < 1e-12));
//! ```

use nalgebra::{Matrix3, Matrix4, Vector3};

use crate::dynamics::regressor::PARAMETERS_PER_BODY;
use crate::semantics::InertiaCoords;

/// One body's parameters in the regressor's order (`m, m·c, Ixx, Ixy, Ixz, Iyy, Iyz,
/// Izz` about the body origin).
pub type BodyParameters = [f64; PARAMETERS_PER_BODY];

/// The rotational inertia `I_o` of `p`.
fn rotational(p: &BodyParameters) -> Matrix3<f64> {
    Matrix3::new(p[4], p[5], p[6], p[5], p[7], p[8], p[6], p[8], p[9])
}

/// The pseudo-inertia `J` of `p` (see the [module docs](self)).
#[must_use]
pub fn pseudo_inertia(p: &BodyParameters) -> Matrix4<f64> {
    let i = rotational(p);
    let sigma = Matrix3::identity() * (0.5 * i.trace()) - i;
    let mut j = Matrix4::zeros();
    j.fixed_view_mut::<3, 3>(0, 0).copy_from(&sigma);
    for k in 0..3 {
        j[(k, 3)] = p[1 + k];
        j[(3, k)] = p[1 + k];
    }
    j[(3, 3)] = p[0];
    j
}

/// What makes a body physical or not (see the [module docs](self)).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Consistency {
    /// The mass \[kg\].
    pub mass: f64,
    /// The pseudo-inertia's smallest eigenvalue \[kg·m²\]: positive exactly when the
    /// body is physical.
    pub pseudo: f64,
    /// The smallest principal moment about the centre of mass \[kg·m²\] (0 for a
    /// massless body).
    pub principal: f64,
    /// `min(I₁ + I₂ − I₃)` over the principal moments about the centre of mass
    /// \[kg·m²\]: negative breaks the triangle inequality.
    pub triangle: f64,
}

impl Consistency {
    /// The consistency of `p`.
    #[must_use]
    pub fn of(p: &BodyParameters) -> Consistency {
        let pseudo = pseudo_inertia(p)
            .symmetric_eigenvalues()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min);
        let mass = p[0];
        let (principal, triangle) = if mass > 0.0 {
            let coords = InertiaCoords {
                mass,
                first_moment: Vector3::new(p[1], p[2], p[3]),
                rotational: rotational(p),
            };
            let e = coords.about_com().symmetric_eigenvalues();
            let (a, b, d) = (e[0], e[1], e[2]);
            let triangle = (a + b - d).min(a + d - b).min(b + d - a);
            (a.min(b).min(d), triangle)
        } else {
            (0.0, 0.0)
        };
        Consistency {
            mass,
            pseudo,
            principal,
            triangle,
        }
    }

    /// Whether the body is physical: positive mass and a positive-definite
    /// pseudo-inertia.
    #[must_use]
    pub fn is_physical(&self) -> bool {
        self.mass > 0.0 && self.pseudo > 0.0
    }
}

/// The body of pseudo-inertia `j` (the inverse of [`pseudo_inertia`]: `m = J₃₃`,
/// `h = J₀..₃,₃`, `I_o = tr(Σ)·1 − Σ`).
#[must_use]
pub fn from_pseudo_inertia(j: &Matrix4<f64>) -> BodyParameters {
    let sigma = j.fixed_view::<3, 3>(0, 0).into_owned();
    let i = Matrix3::identity() * sigma.trace() - sigma;
    [
        j[(3, 3)],
        0.5 * (j[(0, 3)] + j[(3, 0)]),
        0.5 * (j[(1, 3)] + j[(3, 1)]),
        0.5 * (j[(2, 3)] + j[(3, 2)]),
        i[(0, 0)],
        0.5 * (i[(0, 1)] + i[(1, 0)]),
        0.5 * (i[(0, 2)] + i[(2, 0)]),
        i[(1, 1)],
        0.5 * (i[(1, 2)] + i[(2, 1)]),
        i[(2, 2)],
    ]
}

/// The nearest symmetric matrix to `j` (Frobenius norm) with every eigenvalue at
/// least `floor`: `j`'s symmetric part with its eigenvalues clipped.
#[must_use]
pub fn project(j: &Matrix4<f64>, floor: f64) -> Matrix4<f64> {
    let sym = (j + j.transpose()) * 0.5;
    let eig = sym.symmetric_eigen();
    let clipped = eig.eigenvalues.map(|l| l.max(floor));
    eig.eigenvectors * Matrix4::from_diagonal(&clipped) * eig.eigenvectors.transpose()
}
