//! [`F4`], four `f64` side by side, one per state of a batch, and [`V3`], a 3-vector
//! of them: the structure-of-arrays layout the batch RNEA ([`batch`](super::batch))
//! computes in, each value of four states in one 256-bit register.
//!
//! Why a type of our own rather than nalgebra's vectors of a SIMD scalar: every
//! operation here is a fixed-length loop over four lanes, marked `inline(always)`,
//! which the compiler turns into one vector instruction per operation and keeps in
//! registers; nalgebra's generic `SimdRealField` path spilled them.

use core::ops::{Add, AddAssign, Mul, MulAssign, Neg, Sub, SubAssign};

use nalgebra::Vector3;

/// How many states a lane group carries.
pub(crate) const WIDTH: usize = 4;

/// One value of four states.
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub(crate) struct F4(pub(crate) [f64; WIDTH]);

impl F4 {
    /// Every lane `x`.
    #[inline(always)]
    pub(crate) const fn splat(x: f64) -> F4 {
        F4([x; WIDTH])
    }

    /// `self · b + c` in every lane: fused (one rounding) when `FUSED`, which the
    /// caller sets only where the processor has the instruction.
    #[inline(always)]
    pub(crate) fn mul_add<const FUSED: bool>(self, b: F4, c: F4) -> F4 {
        if FUSED {
            F4(lanes(|i| self.0[i].mul_add(b.0[i], c.0[i])))
        } else {
            self * b + c
        }
    }
}

/// An array of four built lane by lane (a loop the compiler unrolls into one vector
/// operation).
#[inline(always)]
fn lanes(f: impl Fn(usize) -> f64) -> [f64; WIDTH] {
    [f(0), f(1), f(2), f(3)]
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:tt, $assign:ident, $assign_method:ident) => {
        impl $trait for F4 {
            type Output = F4;
            #[inline(always)]
            fn $method(self, b: F4) -> F4 {
                F4(lanes(|i| self.0[i] $op b.0[i]))
            }
        }
        impl $assign for F4 {
            #[inline(always)]
            fn $assign_method(&mut self, b: F4) {
                *self = *self $op b;
            }
        }
    };
}
lane_op!(Add, add, +, AddAssign, add_assign);
lane_op!(Sub, sub, -, SubAssign, sub_assign);
lane_op!(Mul, mul, *, MulAssign, mul_assign);

impl Neg for F4 {
    type Output = F4;
    #[inline(always)]
    fn neg(self) -> F4 {
        F4(lanes(|i| -self.0[i]))
    }
}

/// A 3-vector of four states.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct V3 {
    pub(crate) x: F4,
    pub(crate) y: F4,
    pub(crate) z: F4,
}

impl V3 {
    /// The zero vector in every lane.
    pub(crate) const ZERO: V3 = V3 {
        x: F4::splat(0.0),
        y: F4::splat(0.0),
        z: F4::splat(0.0),
    };

    /// `v` in every lane.
    #[inline(always)]
    pub(crate) fn splat(v: &Vector3<f64>) -> V3 {
        V3 {
            x: F4::splat(v.x),
            y: F4::splat(v.y),
            z: F4::splat(v.z),
        }
    }

    /// `self · b`.
    #[inline(always)]
    pub(crate) fn dot<const FUSED: bool>(&self, b: &V3) -> F4 {
        self.z
            .mul_add::<FUSED>(b.z, self.y.mul_add::<FUSED>(b.y, self.x * b.x))
    }

    /// `self × b`.
    #[inline(always)]
    pub(crate) fn cross(&self, b: &V3) -> V3 {
        V3 {
            x: self.y * b.z - self.z * b.y,
            y: self.z * b.x - self.x * b.z,
            z: self.x * b.y - self.y * b.x,
        }
    }

    /// `self · k` in every lane.
    #[inline(always)]
    pub(crate) fn scale(&self, k: F4) -> V3 {
        V3 {
            x: self.x * k,
            y: self.y * k,
            z: self.z * k,
        }
    }

    /// `self · k + c`.
    #[inline(always)]
    pub(crate) fn scale_add<const FUSED: bool>(&self, k: F4, c: &V3) -> V3 {
        V3 {
            x: self.x.mul_add::<FUSED>(k, c.x),
            y: self.y.mul_add::<FUSED>(k, c.y),
            z: self.z.mul_add::<FUSED>(k, c.z),
        }
    }
}

impl Add for V3 {
    type Output = V3;
    #[inline(always)]
    fn add(self, b: V3) -> V3 {
        V3 {
            x: self.x + b.x,
            y: self.y + b.y,
            z: self.z + b.z,
        }
    }
}

impl Sub for V3 {
    type Output = V3;
    #[inline(always)]
    fn sub(self, b: V3) -> V3 {
        V3 {
            x: self.x - b.x,
            y: self.y - b.y,
            z: self.z - b.z,
        }
    }
}

impl AddAssign for V3 {
    #[inline(always)]
    fn add_assign(&mut self, b: V3) {
        *self = *self + b;
    }
}

impl SubAssign for V3 {
    #[inline(always)]
    fn sub_assign(&mut self, b: V3) {
        *self = *self - b;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_lane_operations_are_the_scalar_ones_in_every_lane() {
        let a = V3 {
            x: F4([1.0, -2.0, 0.5, 3.0]),
            y: F4([0.25, 4.0, -1.5, 2.0]),
            z: F4([-3.0, 0.125, 2.5, -0.75]),
        };
        let b = V3 {
            x: F4([2.0, 0.5, -1.0, 1.25]),
            y: F4([-0.5, 3.0, 2.0, -2.0]),
            z: F4([1.5, -1.0, 0.75, 4.0]),
        };
        let lane = |v: &V3, i: usize| Vector3::new(v.x.0[i], v.y.0[i], v.z.0[i]);
        let k = F4([0.5, -2.0, 3.0, 1.0]);
        for i in 0..WIDTH {
            let (ai, bi) = (lane(&a, i), lane(&b, i));
            assert_eq!(lane(&a.cross(&b), i), ai.cross(&bi));
            assert_eq!(
                a.dot::<false>(&b).0[i],
                ai.x * bi.x + ai.y * bi.y + ai.z * bi.z
            );
            assert!((a.dot::<true>(&b).0[i] - ai.dot(&bi)).abs() < 1e-15);
            assert_eq!(lane(&(a - b), i), ai - bi);
            assert_eq!(lane(&a.scale(k), i), ai * k.0[i]);
            assert_eq!(lane(&a.scale_add::<false>(k, &b), i), ai * k.0[i] + bi);
            assert_eq!((-k).0[i], -k.0[i]);
        }
    }
}
