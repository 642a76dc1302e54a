//! [`Gravity`]: the gravitational field, in a named basis.

use nalgebra::Vector3;

use super::Real;
use super::macros::relation;
use super::operand::OrientationOperand;
use super::refusal::refuse_vector_ops;
use super::relation::GravityTags;
use super::rules::T5Basis;
use super::tags::Basis;

relation! {
    /// The acceleration of free fall relative to the inertial world, with coordinates
    /// in `In` (uniform: the same at every point).
    ///
    /// The RNEA puts it in as the base's acceleration (the base accelerating at `−g`
    /// relative to a frame falling freely), through
    /// [`gravity_as_base_acceleration`](crate::dynamics::gravity_as_base_acceleration),
    /// which takes it in the base's own axes.
    ///
    /// ```
    /// use semdyn::semantics::{Gravity, Orientation, World};
    /// use nalgebra::Vector3;
    /// semdyn::tags! { basis Tilted; }
    /// let g = Gravity::<World>::assume_from_raw(Vector3::new(0.0, 0.0, -9.81));
    /// let r = Orientation::<World, Tilted>::assume_from_axis_angle(&Vector3::x_axis(), 0.5);
    /// let in_tilted: Gravity<Tilted> = g.express_in(&r);
    /// assert!((in_tilted.as_coords().norm() - 9.81).abs() < 1e-12);
    /// ```
    Gravity [In: Basis] Vector3,
    Gravity(GravityTags { basis: In::TAG })
}

refuse_vector_ops!(Gravity [In: Basis], A1GravityNegation, scale, sum, not_superposed);

impl<In: Basis, T: Real> Gravity<In, T> {
    /// Refused (A1): gravity is one field; it has no inverse.
    #[doc(hidden)]
    pub fn inverse(&self) -> Self
    where
        Self: super::refusal::A1GravityInverse<Self>,
    {
        *self
    }

    /// T5: the same field in the rotation's reference basis.
    #[inline]
    pub fn express_in<R>(&self, r: &R) -> Gravity<R::Wrt, T>
    where
        R: OrientationOperand<Scalar = T>,
        R::Of: T5Basis<In>,
    {
        Gravity::assume_from_raw(r.operand_coords() * self.coords)
    }
}
