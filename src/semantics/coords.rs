//! Raw coordinate storage of the relations, and the arithmetic on it.
//!
//! These are plain numbers with named fields (never a bare 6-vector, so no
//! angular-first/linear-first confusion). The typed relations in this module tree
//! and the checked twin in [`checked`](crate::checked) both call the kernels below,
//! so the two give bit-identical coordinates by construction; what they add is the
//! tags.
//!
//! Conventions (one set, stated once):
//! - A rotation `R` of relation `Orientation<Of, Wrt>` maps coordinates in `Of` to
//!   coordinates in `Wrt` (its columns are `Of`'s axes in `Wrt`).
//! - A pose `{rotation R, translation p}` of `Pose<Of, Wrt>` has `p` = the position of
//!   `Of`'s origin relative to `Wrt`'s origin, in `Wrt`'s axes: `x_wrt = R·x_of + p`.
//! - A shift `p` is the position of the *new* point relative to the *old* point.

use nalgebra::{Matrix3, RealField, Rotation3, Vector3};

/// The scalar type of every relation: `f64` by default, `f32` works too.
pub trait Real: RealField + Copy {}

impl<T: RealField + Copy> Real for T {}

/// Coordinates of a motion vector (twist, spatial or classical acceleration).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct MotionCoords<T: Real = f64> {
    /// The angular part ω (or angular acceleration).
    pub angular: Vector3<T>,
    /// The linear part: the velocity (or acceleration) of the reference point.
    pub linear: Vector3<T>,
}

/// Coordinates of a force vector (wrench, momentum).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct ForceCoords<T: Real = f64> {
    /// The moment about the reference point (angular momentum for a momentum).
    pub moment: Vector3<T>,
    /// The force (linear momentum for a momentum).
    pub force: Vector3<T>,
}

/// Coordinates of a pose: `x_wrt = rotation · x_of + translation`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct PoseCoords<T: Real = f64> {
    /// The orientation of the frame's axes relative to the reference axes.
    pub rotation: Rotation3<T>,
    /// The position of the frame's origin relative to the reference origin, in the
    /// reference axes.
    pub translation: Vector3<T>,
}

/// Coordinates of a spatial inertia about a point, in a basis.
///
/// Stored as Featherstone does: mass `m`, first moment `h = m·c` (c = centre of mass
/// relative to the point) and the rotational inertia *about the point* (not about the
/// centre of mass). Massless bodies are exact (no division by `m` anywhere).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct InertiaCoords<T: Real = f64> {
    /// The rotational inertia about the reference point.
    pub rotational: Matrix3<T>,
    /// The first moment of mass `m·c`.
    pub first_moment: Vector3<T>,
    /// The mass.
    pub mass: T,
}

/// `[v]×`, the matrix of `x ↦ v × x`.
#[inline]
pub(crate) fn skew<T: Real>(v: &Vector3<T>) -> Matrix3<T> {
    v.cross_matrix()
}

/// The `RA` and `A` of a `_sparse` kernel that knows no zero of its rotation: the full
/// products.
pub const DENSE: usize = 3;

/// Whether entry `(i, j)` of a rotation is a known zero for the pattern `(ra, a)`: row
/// `ra` and column `a` are zero except where they meet (`ra` = [`DENSE`]: none is).
///
/// A revolute joint about the coordinate axis `±e_a`, whose tree rotation has row
/// `ra` and column `a` exactly zero but where they meet, has such a rotation at every
/// `q`: `R_tree·Rot(±e_a, q)` keeps column `a` and mixes the other two, whose row `ra`
/// is zero. Nearly every URDF joint is one (a coordinate axis below quarter turns,
/// which the dynamics view stores exactly,
/// [`snap_quarter_turns`](crate::model::rotation::snap_quarter_turns)). The
/// fixed-size chains' CRBA skips the products of these zeros.
#[inline(always)]
pub const fn known_zero(ra: usize, a: usize, i: usize, j: usize) -> bool {
    ra < DENSE && ((i == ra) != (j == a))
}

/// Whether `(ra, a)` names a pattern: both [`DENSE`], or both a coordinate index. The
/// sparse kernels refuse any other pair at compile time.
#[cfg_attr(not(feature = "models"), allow(dead_code))] // used by the dynamics layer
const fn is_pattern(ra: usize, a: usize) -> bool {
    (ra == DENSE && a == DENSE) || (ra < DENSE && a < DENSE)
}

/// Whether every known zero of `(ra, a)` ([`known_zero`]) is an exact zero of `r`: the
/// premise of the `_sparse` kernels, checked once where a rotation's shape is decided.
pub fn has_known_zeros<T: Real>(r: &Rotation3<T>, ra: usize, a: usize) -> bool {
    let m = r.matrix();
    (0..3).all(|i| (0..3).all(|j| !known_zero(ra, a, i, j) || m[(i, j)] == T::zero()))
}

/// `Σ_k term(k)` over the `k` whose rotation entry `(i, k)` is not a known zero, left
/// to right. With the zeros exact this is the full sum's value (up to the sign of a
/// zero): adding an exact zero changes nothing, and the other terms keep their order.
#[cfg_attr(not(feature = "models"), allow(dead_code))] // used by the dynamics layer
#[inline(always)]
fn sum_known<T: Real, const RA: usize, const A: usize>(i: usize, term: impl Fn(usize) -> T) -> T {
    let mut sum: Option<T> = None;
    for k in 0..3 {
        if !known_zero(RA, A, i, k) {
            let t = term(k);
            sum = Some(match sum {
                Some(s) => s + t,
                None => t,
            });
        }
    }
    sum.unwrap_or_else(T::zero)
}

/// `R·x` without the products of `R`'s known zeros (`(RA, A)`, [`known_zero`]).
#[cfg_attr(not(feature = "models"), allow(dead_code))] // used by the dynamics layer
#[inline(always)]
fn rotate_known<T: Real, const RA: usize, const A: usize>(
    r: &Matrix3<T>,
    x: &Vector3<T>,
) -> Vector3<T> {
    Vector3::from_fn(|i, _| sum_known::<T, RA, A>(i, |k| r[(i, k)] * x[k]))
}

impl<T: Real> MotionCoords<T> {
    /// Both parts zero.
    #[inline]
    pub fn zero() -> Self {
        MotionCoords {
            angular: Vector3::zeros(),
            linear: Vector3::zeros(),
        }
    }

    /// Moves the reference point by `p` (new relative to old): `v' = v + ω × p`.
    #[inline]
    pub fn shift(&self, p: &Vector3<T>) -> Self {
        MotionCoords {
            angular: self.angular,
            linear: self.linear + self.angular.cross(p),
        }
    }

    /// Re-expresses in another basis.
    #[inline]
    pub fn rotate(&self, r: &Rotation3<T>) -> Self {
        MotionCoords {
            angular: r * self.angular,
            linear: r * self.linear,
        }
    }

    /// The Plücker motion transform by the pose `x` of frame `{a}` in `{b}`: from
    /// `{a}`'s origin in `[a]` to `{b}`'s origin in `[b]` (`ω' = Rω`, `v' = Rv + p × ω'`).
    #[inline]
    pub fn transform(&self, x: &PoseCoords<T>) -> Self {
        let angular = x.rotation * self.angular;
        MotionCoords {
            angular,
            linear: x.rotation * self.linear + x.translation.cross(&angular),
        }
    }

    /// The motion transform by the inverse of `x`, the pose of `{a}` in `{b}`: from
    /// `{b}`'s origin in `[b]` to `{a}`'s origin in `[a]` (`ω' = Rᵀω`,
    /// `v' = Rᵀ(v − p × ω)`). The same motion as [`transform`](Self::transform) by
    /// [`PoseCoords::inverse`], without forming the inverse's translation `−Rᵀp`
    /// (15 flops per use, on every forward step of the RNEA).
    #[inline]
    pub fn transform_inverse(&self, x: &PoseCoords<T>) -> Self {
        let r_t = x.rotation.inverse();
        MotionCoords {
            angular: r_t * self.angular,
            linear: r_t * (self.linear - x.translation.cross(&self.angular)),
        }
    }

    /// Across a revolute joint with motion subspace `S = (a, 0)` (the axis `a` through
    /// the child's origin): from the parent's twist `self` and spatial acceleration
    /// `a_p`, both already carried to the child's origin in its axes, the child's,
    /// `v = (ω + a·q̇, v)` and `a_c = (α + a·q̈ + ω × a·q̇, a_lin + v × a·q̇)`. These are
    /// `v + S·q̇` and `a_p + S·q̈ + v ×ₘ S·q̇` without the products of `S`'s zero half
    /// (the same sums in the same order, so the same numbers up to the sign of a
    /// zero).
    #[inline]
    pub fn across_revolute(&self, a_p: &Self, axis: &Vector3<T>, qd: T, qdd: T) -> (Self, Self) {
        let w_joint = axis * qd;
        (
            MotionCoords {
                angular: self.angular + w_joint,
                linear: self.linear,
            },
            MotionCoords {
                angular: a_p.angular + axis * qdd + self.angular.cross(&w_joint),
                linear: a_p.linear + self.linear.cross(&w_joint),
            },
        )
    }

    /// Both parts negated.
    #[inline]
    pub fn neg(&self) -> Self {
        MotionCoords {
            angular: -self.angular,
            linear: -self.linear,
        }
    }

    /// Part-wise sum.
    #[inline]
    pub fn add(&self, o: &Self) -> Self {
        MotionCoords {
            angular: self.angular + o.angular,
            linear: self.linear + o.linear,
        }
    }

    /// Part-wise difference.
    #[inline]
    pub fn sub(&self, o: &Self) -> Self {
        MotionCoords {
            angular: self.angular - o.angular,
            linear: self.linear - o.linear,
        }
    }

    /// Both parts scaled.
    #[inline]
    pub fn scale(&self, k: T) -> Self {
        MotionCoords {
            angular: self.angular * k,
            linear: self.linear * k,
        }
    }

    /// The motion cross product `self ×ₘ m` (Featherstone's `crm(self)·m`).
    #[inline]
    pub fn cross_motion(&self, m: &Self) -> Self {
        MotionCoords {
            angular: self.angular.cross(&m.angular),
            linear: self.angular.cross(&m.linear) + self.linear.cross(&m.angular),
        }
    }

    /// The force cross product `self ×* f` (Featherstone's `crf(self)·f = −crm(self)ᵀ·f`).
    #[inline]
    pub fn cross_force(&self, f: &ForceCoords<T>) -> ForceCoords<T> {
        ForceCoords {
            moment: self.angular.cross(&f.moment) + self.linear.cross(&f.force),
            force: self.angular.cross(&f.force),
        }
    }

    /// The duality pairing `ω·n + v·f`.
    #[inline]
    pub fn dot(&self, f: &ForceCoords<T>) -> T {
        self.angular.dot(&f.moment) + self.linear.dot(&f.force)
    }

    /// A classical acceleration (point acceleration) from this spatial acceleration and
    /// the twist `v` of the same motion: `a_point = a_spatial + ω × v`.
    #[inline]
    pub fn spatial_to_classical(&self, v: &Self) -> Self {
        MotionCoords {
            angular: self.angular,
            linear: self.linear + v.angular.cross(&v.linear),
        }
    }

    /// The inverse of [`spatial_to_classical`](Self::spatial_to_classical).
    #[inline]
    pub fn classical_to_spatial(&self, v: &Self) -> Self {
        MotionCoords {
            angular: self.angular,
            linear: self.linear - v.angular.cross(&v.linear),
        }
    }

    /// Moves the point of a *classical* acceleration by `p`, given the angular velocity
    /// `w`: `a' = a + α × p + ω × (ω × p)`.
    #[inline]
    pub fn shift_classical(&self, p: &Vector3<T>, w: &Vector3<T>) -> Self {
        MotionCoords {
            angular: self.angular,
            linear: self.linear + self.angular.cross(p) + w.cross(&w.cross(p)),
        }
    }
}

impl<T: Real> ForceCoords<T> {
    /// Both parts zero.
    #[inline]
    pub fn zero() -> Self {
        ForceCoords {
            moment: Vector3::zeros(),
            force: Vector3::zeros(),
        }
    }

    /// Moves the reference point by `p` (new relative to old): `n' = n − p × f`.
    #[inline]
    pub fn shift(&self, p: &Vector3<T>) -> Self {
        ForceCoords {
            moment: self.moment - p.cross(&self.force),
            force: self.force,
        }
    }

    /// Re-expresses in another basis.
    #[inline]
    pub fn rotate(&self, r: &Rotation3<T>) -> Self {
        ForceCoords {
            moment: r * self.moment,
            force: r * self.force,
        }
    }

    /// The dual (force) transform by the pose `x` of `{a}` in `{b}`: from `{a}`'s
    /// origin in `[a]` to `{b}`'s origin in `[b]` (`f' = Rf`, `n' = Rn + p × f'`).
    #[inline]
    pub fn transform(&self, x: &PoseCoords<T>) -> Self {
        let force = x.rotation * self.force;
        ForceCoords {
            moment: x.rotation * self.moment + x.translation.cross(&force),
            force,
        }
    }

    /// The dual transform by the inverse of `x`: what [`transform`](Self::transform)
    /// gives for `x.inverse()` (`f' = Rᵀf`, `n' = Rᵀ(n − p × f)`), without forming it.
    #[inline]
    pub fn transform_inverse(&self, x: &PoseCoords<T>) -> Self {
        let moment = self.moment - x.translation.cross(&self.force);
        ForceCoords {
            moment: x.rotation.transpose() * moment,
            force: x.rotation.transpose() * self.force,
        }
    }

    /// [`transform`](Self::transform) for a pose whose rotation has the known zeros
    /// of `(RA, A)` ([`known_zero`]): their products skipped (`R·f` in 7 flops instead
    /// of 15), the result the same up to the sign of a zero. `RA = A =` [`DENSE`] is
    /// `transform` itself. The premise is the caller's (checked in debug builds only):
    /// crate-internal, used where [`has_known_zeros`] was established once.
    #[cfg_attr(not(feature = "models"), allow(dead_code))] // used by the dynamics layer
    #[inline(always)]
    pub(crate) fn transform_sparse<const RA: usize, const A: usize>(
        &self,
        x: &PoseCoords<T>,
    ) -> Self {
        const { assert!(is_pattern(RA, A)) };
        if RA == DENSE {
            return self.transform(x);
        }
        debug_assert!(has_known_zeros(&x.rotation, RA, A));
        let r = x.rotation.matrix();
        let force = rotate_known::<T, RA, A>(r, &self.force);
        ForceCoords {
            moment: rotate_known::<T, RA, A>(r, &self.moment) + x.translation.cross(&force),
            force,
        }
    }

    /// Both parts negated.
    #[inline]
    pub fn neg(&self) -> Self {
        ForceCoords {
            moment: -self.moment,
            force: -self.force,
        }
    }

    /// Part-wise sum.
    #[inline]
    pub fn add(&self, o: &Self) -> Self {
        ForceCoords {
            moment: self.moment + o.moment,
            force: self.force + o.force,
        }
    }

    /// Part-wise difference.
    #[inline]
    pub fn sub(&self, o: &Self) -> Self {
        ForceCoords {
            moment: self.moment - o.moment,
            force: self.force - o.force,
        }
    }

    /// Both parts scaled.
    #[inline]
    pub fn scale(&self, k: T) -> Self {
        ForceCoords {
            moment: self.moment * k,
            force: self.force * k,
        }
    }
}

impl<T: Real> PoseCoords<T> {
    /// The identity pose.
    #[inline]
    pub fn identity() -> Self {
        PoseCoords {
            rotation: Rotation3::identity(),
            translation: Vector3::zeros(),
        }
    }

    /// `X_ab · X_bc = X_ac`.
    #[inline]
    pub fn compose(&self, o: &Self) -> Self {
        PoseCoords {
            rotation: self.rotation * o.rotation,
            translation: self.translation + self.rotation * o.translation,
        }
    }

    /// `X_ab · Rot(axis, q)`, the child of a revolute joint in its parent: the
    /// rotation `R_ab·Rot(axis, q)` (built directly from `sin q`, `cos q` when the
    /// axis is a coordinate axis, ±x, ±y or ±z, as nearly every URDF joint's is;
    /// Rodrigues' formula otherwise), the translation `X_ab`'s (no product with the
    /// rotation's zero translation).
    ///
    /// ```
    /// use nalgebra::{Rotation3, Unit, Vector3};
    /// use semdyn::semantics::PoseCoords;
    /// let x = PoseCoords {
    ///     rotation: Rotation3::from_euler_angles(0.3, -0.2, 1.1),
    ///     translation: Vector3::new(0.1, 0.2, 0.3),
    /// };
    /// for axis in [Vector3::x_axis(), -Vector3::y_axis(), Vector3::z_axis(),
    ///              -Vector3::z_axis(), Unit::new_normalize(Vector3::new(0.0, 1.0, 1.0))] {
    ///     let general = x.compose(&PoseCoords {
    ///         rotation: Rotation3::from_axis_angle(&axis, 0.7),
    ///         translation: Vector3::zeros(),
    ///     });
    ///     let fast = x.then_rotate_about(&axis, 0.7);
    ///     assert!((fast.rotation.matrix() - general.rotation.matrix()).norm() < 1e-15);
    ///     assert_eq!(fast.translation, general.translation);
    /// }
    /// ```
    #[inline]
    pub fn then_rotate_about(&self, axis: &nalgebra::Unit<Vector3<T>>, q: T) -> Self {
        let (s, c) = super::trig::sin_cos(q);
        self.then_rotate_about_sin_cos(axis, s, c)
    }

    /// [`then_rotate_about`](Self::then_rotate_about) with `sin q` and `cos q` given:
    /// a chain computes every joint's at once
    /// ([`sin_cos_each`](super::trig::sin_cos_each)). Always inlined: called once per
    /// joint per call, out of line it was 6 % of the engines' time.
    #[inline(always)]
    pub fn then_rotate_about_sin_cos(&self, axis: &nalgebra::Unit<Vector3<T>>, s: T, c: T) -> Self {
        let (zero, one) = (T::zero(), T::one());
        let (x, y, z) = (axis[0], axis[1], axis[2]);
        let r = self.rotation.matrix();
        // About a coordinate axis k (sign σ), R·Rot(±k, q) keeps column k and mixes the
        // other two, (a, b) ↦ (c·a + σs·b, c·b − σs·a): 12 products instead of 27.
        let mix = |a: usize, b: usize, s: T| {
            let (ca, cb) = (r.column(a), r.column(b));
            (ca * c + cb * s, cb * c - ca * s)
        };
        let rotation = if x == zero && y == zero && (z == one || z == -one) {
            let (c0, c1) = mix(0, 1, s * z);
            Matrix3::from_columns(&[c0, c1, r.column(2).into_owned()])
        } else if y == zero && z == zero && (x == one || x == -one) {
            let (c1, c2) = mix(1, 2, s * x);
            Matrix3::from_columns(&[r.column(0).into_owned(), c1, c2])
        } else if x == zero && z == zero && (y == one || y == -one) {
            let (c2, c0) = mix(2, 0, s * y);
            Matrix3::from_columns(&[c0, r.column(1).into_owned(), c2])
        } else {
            r * rodrigues(axis, s, c)
        };
        PoseCoords {
            rotation: Rotation3::from_matrix_unchecked(rotation),
            translation: self.translation,
        }
    }

    /// `X_ab⁻¹ = X_ba`.
    #[inline]
    pub fn inverse(&self) -> Self {
        let rotation = self.rotation.inverse();
        PoseCoords {
            rotation,
            translation: -(rotation * self.translation),
        }
    }

    /// Maps a point's coordinates from the frame to the reference frame: `R·x + p`.
    #[inline]
    pub fn transform_point(&self, x: &Vector3<T>) -> Vector3<T> {
        self.rotation * x + self.translation
    }
}

/// `Rot(axis, q)` from `sin q` and `cos q` (Rodrigues): `c·1 + s·[a]× + (1 − c)·a·aᵀ`.
fn rodrigues<T: Real>(axis: &nalgebra::Unit<Vector3<T>>, s: T, c: T) -> Matrix3<T> {
    let a = axis.as_ref();
    Matrix3::identity() * c + skew(a) * s + a * a.transpose() * (T::one() - c)
}

impl<T: Real> InertiaCoords<T> {
    /// The inertia of a body with `mass`, centre of mass `com` (relative to the
    /// reference point) and rotational inertia `about_com` about the centre of mass,
    /// all in one basis: `I_point = I_com − m·[c]×[c]×` (parallel axis).
    #[inline]
    pub fn from_com(mass: T, com: &Vector3<T>, about_com: &Matrix3<T>) -> Self {
        let c = skew(com);
        InertiaCoords {
            rotational: about_com - c * c * mass,
            first_moment: com * mass,
            mass,
        }
    }

    /// No mass.
    #[inline]
    pub fn zero() -> Self {
        InertiaCoords {
            rotational: Matrix3::zeros(),
            first_moment: Vector3::zeros(),
            mass: T::zero(),
        }
    }

    /// The centre of mass relative to the reference point, or `None` when massless.
    pub fn com(&self) -> Option<Vector3<T>> {
        (self.mass > T::zero()).then(|| self.first_moment / self.mass)
    }

    /// The rotational inertia about the centre of mass (the inverse of
    /// [`from_com`](Self::from_com)): `I_com = I_point + m·[c]×[c]×`. Zero when massless.
    pub fn about_com(&self) -> Matrix3<T> {
        match self.com() {
            Some(c) => {
                let s = skew(&c);
                self.rotational + s * s * self.mass
            }
            None => self.rotational,
        }
    }

    /// `I·v`: the momentum for a twist, the inertial force for an acceleration.
    /// `n = I_o·ω + h × v`, `f = m·v − h × ω`.
    #[inline]
    pub fn apply(&self, v: &MotionCoords<T>) -> ForceCoords<T> {
        ForceCoords {
            moment: self.rotational * v.angular + self.first_moment.cross(&v.linear),
            force: v.linear * self.mass - self.first_moment.cross(&v.angular),
        }
    }

    /// Parallel-axis shift of the reference point by `p` (new relative to old):
    /// `h' = h − m·p`, `I' = I + [h]×[p]× + [p]×[h]× − m·[p]×[p]×`.
    #[inline]
    pub fn shift(&self, p: &Vector3<T>) -> Self {
        // With [a]×[b]× = b·aᵀ − (a·b)·1 and u = h − (m/2)·p, the three skew products
        // are p·uᵀ + u·pᵀ − 2(p·u)·1: two outer products instead of three 3×3
        // matrix products (the CRBA's composites and the ABA's articulated inertias
        // shift once per joint).
        // The result is symmetric: only the six entries i ≤ j are computed, mirrored.
        let two = T::one() + T::one();
        let u = self.first_moment - p * (self.mass / two);
        let diagonal = two * p.dot(&u);
        let mut rotational = self.rotational;
        for i in 0..3 {
            for j in i..3 {
                let mut e = self.rotational[(i, j)] + p[i] * u[j] + u[i] * p[j];
                if i == j {
                    e -= diagonal;
                }
                rotational[(i, j)] = e;
                rotational[(j, i)] = e;
            }
        }
        InertiaCoords {
            rotational,
            first_moment: self.first_moment - p * self.mass,
            mass: self.mass,
        }
    }

    /// Re-expresses in another basis: `h' = R·h`, `I' = R·I·Rᵀ`.
    #[inline]
    pub fn rotate(&self, r: &Rotation3<T>) -> Self {
        // R·I·Rᵀ is symmetric: A = R·I in full, then only the six entries
        // A_i·R_j (i ≤ j) of A·Rᵀ, mirrored (45 multiplications instead of 54).
        let m = r.matrix();
        let a = m * self.rotational;
        let mut rotational = Matrix3::zeros();
        for i in 0..3 {
            for j in i..3 {
                let e = a[(i, 0)] * m[(j, 0)] + a[(i, 1)] * m[(j, 1)] + a[(i, 2)] * m[(j, 2)];
                rotational[(i, j)] = e;
                rotational[(j, i)] = e;
            }
        }
        InertiaCoords {
            rotational,
            first_moment: r * self.first_moment,
            mass: self.mass,
        }
    }

    /// [`rotate`](Self::rotate) by a rotation with the known zeros of `(RA, A)`
    /// ([`known_zero`]): their products skipped, the same sums in the same order
    /// otherwise, so the same result up to the sign of a zero. With one coordinate
    /// axis fixed, `R·I·Rᵀ` and `R·h` take 40 to 44 flops (by `RA`) instead of 90 (the
    /// CRBA's composites rotate once per joint). The premise is the caller's (checked
    /// in debug builds only): crate-internal, as
    /// [`ForceCoords::transform_sparse`].
    #[cfg_attr(not(feature = "models"), allow(dead_code))] // used by the dynamics layer
    #[inline(always)]
    pub(crate) fn rotate_sparse<const RA: usize, const A: usize>(&self, r: &Rotation3<T>) -> Self {
        const { assert!(is_pattern(RA, A)) };
        if RA == DENSE {
            return self.rotate(r);
        }
        debug_assert!(has_known_zeros(r, RA, A));
        let m = r.matrix();
        let i = &self.rotational;
        let a =
            Matrix3::from_fn(|row, col| sum_known::<T, RA, A>(row, |k| m[(row, k)] * i[(k, col)]));
        let mut rotational = Matrix3::zeros();
        for row in 0..3 {
            for col in row..3 {
                let e = sum_known::<T, RA, A>(col, |k| a[(row, k)] * m[(col, k)]);
                rotational[(row, col)] = e;
                rotational[(col, row)] = e;
            }
        }
        InertiaCoords {
            rotational,
            first_moment: rotate_known::<T, RA, A>(m, &self.first_moment),
            mass: self.mass,
        }
    }

    /// Rotates into `[b]` then shifts to `{b}`'s origin, for the pose of `{a}` in `{b}`.
    #[inline]
    pub fn transform(&self, x: &PoseCoords<T>) -> Self {
        // In [b], the new point ({b}'s origin) relative to the old ({a}'s) is −p.
        self.rotate(&x.rotation).shift(&-x.translation)
    }

    /// [`transform`](Self::transform) by a pose whose rotation has the known zeros of
    /// `(RA, A)` ([`rotate_sparse`](Self::rotate_sparse)).
    #[inline(always)]
    pub(crate) fn transform_sparse<const RA: usize, const A: usize>(
        &self,
        x: &PoseCoords<T>,
    ) -> Self {
        self.rotate_sparse::<RA, A>(&x.rotation)
            .shift(&-x.translation)
    }

    /// Sum (composite body).
    #[inline]
    pub fn add(&self, o: &Self) -> Self {
        InertiaCoords {
            rotational: self.rotational + o.rotational,
            first_moment: self.first_moment + o.first_moment,
            mass: self.mass + o.mass,
        }
    }

    /// Difference.
    #[inline]
    pub fn sub(&self, o: &Self) -> Self {
        InertiaCoords {
            rotational: self.rotational - o.rotational,
            first_moment: self.first_moment - o.first_moment,
            mass: self.mass - o.mass,
        }
    }

    /// Scaled.
    #[inline]
    pub fn scale(&self, k: T) -> Self {
        InertiaCoords {
            rotational: self.rotational * k,
            first_moment: self.first_moment * k,
            mass: self.mass * k,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector3;

    fn v(x: f64, y: f64, z: f64) -> Vector3<f64> {
        Vector3::new(x, y, z)
    }

    #[test]
    fn shift_of_a_pure_rotation_gives_the_tangential_velocity() {
        // Rotation about z at 2 rad/s: the point 1 m along x moves at 2 m/s along y.
        let m = MotionCoords {
            angular: v(0.0, 0.0, 2.0),
            linear: v(0.0, 0.0, 0.0),
        };
        assert_eq!(m.shift(&v(1.0, 0.0, 0.0)).linear, v(0.0, 2.0, 0.0));
    }

    #[test]
    fn wrench_shift_adds_the_lever_moment() {
        // 10 N along -z at the old point; the new point is 0.5 m along +x. Seen from the
        // new point the force acts at r = -0.5 x, so n' = r x f = (-0.5 x) x (-10 z) = -5 y.
        let f = ForceCoords {
            moment: v(0.0, 0.0, 0.0),
            force: v(0.0, 0.0, -10.0),
        };
        assert_eq!(f.shift(&v(0.5, 0.0, 0.0)).moment, v(0.0, -5.0, 0.0));
    }

    #[test]
    fn from_com_matches_the_parallel_axis_theorem() {
        // 2 kg point mass at (0, 0, 3): I_zz about the origin is 0, I_xx = I_yy = 18.
        let i = InertiaCoords::from_com(2.0, &v(0.0, 0.0, 3.0), &Matrix3::zeros());
        assert_eq!(i.rotational, Matrix3::from_diagonal(&v(18.0, 18.0, 0.0)));
        assert_eq!(i.first_moment, v(0.0, 0.0, 6.0));
        // Shifting to the centre of mass gives back the zero inertia about the com.
        let at_com = i.shift(&v(0.0, 0.0, 3.0));
        assert!(at_com.rotational.norm() < 1e-12);
        assert!(at_com.first_moment.norm() < 1e-12);
    }

    /// A rotation `R_tree·Rot(e_a, q)` with `R_tree·e_a = ±e_ra` exactly: random
    /// entries where no zero is known.
    fn rotation_with_known_zeros(ra: usize, a: usize, seed: f64) -> Rotation3<f64> {
        let m = Matrix3::from_fn(|i, j| {
            if known_zero(ra, a, i, j) {
                0.0
            } else {
                (seed * (1.0 + (3 * i + j) as f64)).sin()
            }
        });
        Rotation3::from_matrix_unchecked(m)
    }

    #[test]
    fn sparse_kernels_give_the_dense_results_when_the_zeros_are_exact() {
        // Not orthonormal: the kernels only read entries, and general values catch a
        // skipped term that is not zero or a sum in another order.
        let inertia = InertiaCoords {
            rotational: Matrix3::new(2.1, -0.3, 0.7, -0.3, 1.7, 0.2, 0.7, 0.2, 0.9),
            first_moment: v(0.4, -1.3, 0.6),
            mass: 2.5,
        };
        let force = ForceCoords {
            moment: v(1.5, -0.2, 3.1),
            force: v(-0.6, 2.2, 0.9),
        };
        let bits = |m: &[f64]| m.iter().map(|x| (x + 0.0).to_bits()).collect::<Vec<_>>();
        for seed in [0.3, 1.7, -2.9] {
            // Every pattern (the dense one is the dense kernel itself, nothing to compare).
            for (ra, a) in (0..3).flat_map(|ra| (0..3).map(move |a| (ra, a))) {
                let r = rotation_with_known_zeros(ra, a, seed);
                assert!(has_known_zeros(&r, ra, a));
                let x = PoseCoords {
                    rotation: r,
                    translation: v(0.3, -0.8, 0.5),
                };
                macro_rules! each {
                    ($($ra:literal, $a:literal);*) => {
                        match (ra, a) {
                            $(($ra, $a) => (
                                inertia.transform_sparse::<$ra, $a>(&x),
                                force.transform_sparse::<$ra, $a>(&x),
                            ),)*
                            _ => unreachable!(),
                        }
                    };
                }
                let (i_sparse, f_sparse) =
                    each!(0, 0; 0, 1; 0, 2; 1, 0; 1, 1; 1, 2; 2, 0; 2, 1; 2, 2);
                let (i_dense, f_dense) = (inertia.transform(&x), force.transform(&x));
                assert_eq!(
                    bits(i_sparse.rotational.as_slice()),
                    bits(i_dense.rotational.as_slice()),
                    "({ra}, {a})"
                );
                assert_eq!(
                    bits(i_sparse.first_moment.as_slice()),
                    bits(i_dense.first_moment.as_slice())
                );
                assert_eq!(
                    bits(f_sparse.moment.as_slice()),
                    bits(f_dense.moment.as_slice())
                );
                assert_eq!(
                    bits(f_sparse.force.as_slice()),
                    bits(f_dense.force.as_slice())
                );
            }
        }
        // A known zero that is not zero is refused by the check.
        let mut m = *rotation_with_known_zeros(2, 2, 0.3).matrix();
        m[(2, 0)] = 6.1e-17;
        assert!(!has_known_zeros(&Rotation3::from_matrix_unchecked(m), 2, 2));
    }

    #[test]
    fn inverse_transform_undoes_the_transform_and_matches_the_inverse_pose() {
        let x = PoseCoords {
            rotation: Rotation3::from_euler_angles(0.3, -1.1, 2.4),
            translation: v(0.2, -0.7, 1.5),
        };
        let m = MotionCoords {
            angular: v(1.0, -2.0, 0.5),
            linear: v(-0.3, 0.8, 2.0),
        };
        let via_inverse = m.transform(&x.inverse());
        let direct = m.transform_inverse(&x);
        assert!((direct.angular - via_inverse.angular).norm() < 1e-14);
        assert!((direct.linear - via_inverse.linear).norm() < 1e-14);
        // And it is the inverse map: forward then back gives the motion again.
        let back = m.transform(&x).transform_inverse(&x);
        assert!((back.angular - m.angular).norm() < 1e-14);
        assert!((back.linear - m.linear).norm() < 1e-14);
        // A spin about z through {b}'s origin, seen at {a}'s origin 1 m along x: the
        // point there moves at ω × r = +y.
        let spin = MotionCoords {
            angular: v(0.0, 0.0, 1.0),
            linear: v(0.0, 0.0, 0.0),
        };
        let x_t = PoseCoords {
            rotation: Rotation3::identity(),
            translation: v(1.0, 0.0, 0.0),
        };
        assert_eq!(spin.transform_inverse(&x_t).linear, v(0.0, 1.0, 0.0));
    }

    #[test]
    fn wrench_transform_inverse_is_the_transform_by_the_inverse_pose() {
        let x = PoseCoords {
            rotation: Rotation3::from_euler_angles(0.3, -0.8, 1.9),
            translation: v(0.4, -1.1, 0.25),
        };
        let f = ForceCoords {
            moment: v(0.7, -0.2, 1.3),
            force: v(-2.0, 0.5, 9.81),
        };
        let direct = f.transform_inverse(&x);
        let via_inverse = f.transform(&x.inverse());
        assert!((direct.moment - via_inverse.moment).norm() < 1e-14);
        assert!((direct.force - via_inverse.force).norm() < 1e-14);
        // 10 N along -z through {b}'s origin, {a}'s origin 0.5 m along +x of {b}, same
        // axes: about {a}'s origin the lever is r = -0.5 x, so n = r × f = -5 y.
        let shift = PoseCoords {
            rotation: Rotation3::identity(),
            translation: v(0.5, 0.0, 0.0),
        };
        let push = ForceCoords {
            moment: v(0.0, 0.0, 0.0),
            force: v(0.0, 0.0, -10.0),
        };
        assert_eq!(push.transform_inverse(&shift).moment, v(0.0, -5.0, 0.0));
    }
}
