//! The mass matrix factored in place as `M = Lᵀ·L` with the sparsity of the tree
//! (Featherstone, *Rigid Body Dynamics Algorithms*, §6.5, the "LTL" factorisation),
//! and the solve `M·x = b` with that factor: forward dynamics as the CRBA's `M`, the
//! RNEA's bias and this solve.
//!
//! `L` is lower triangular and `L[i][j]` can be non-zero only where `j` is `i` or an
//! ancestor of `i` (`M[i][j]` is zero elsewhere and the factorisation creates no
//! fill-in), so a branch costs nothing for the joints off its path. For a serial chain
//! (every joint's parent the joint before it) `L` is dense and this is a Cholesky
//! factorisation taken from the tip. One implementation serves both the runtime tree
//! ([`TypedEngine`](super::TypedEngine)) and the fixed-size chain
//! ([`FixedChain`](super::FixedChain)), through [`Square`].

use nalgebra::DMatrix;

use super::error::StateError;

/// A square matrix of `f64` read and written by row and column: the storage a
/// factorisation works in.
pub(crate) trait Square {
    /// The entry at row `r`, column `c`.
    fn at(&self, r: usize, c: usize) -> f64;
    /// Sets the entry at row `r`, column `c`.
    fn set(&mut self, r: usize, c: usize, v: f64);
}

impl Square for DMatrix<f64> {
    // On the column-major storage: one index and one bounds check, not nalgebra's two.
    #[inline(always)]
    fn at(&self, r: usize, c: usize) -> f64 {
        self.as_slice()[r + c * self.nrows()]
    }
    #[inline(always)]
    fn set(&mut self, r: usize, c: usize, v: f64) {
        let rows = self.nrows();
        self.as_mut_slice()[r + c * rows] = v;
    }
}

impl<const N: usize> Square for [[f64; N]; N] {
    #[inline(always)]
    fn at(&self, r: usize, c: usize) -> f64 {
        self[r][c]
    }
    #[inline(always)]
    fn set(&mut self, r: usize, c: usize, v: f64) {
        self[r][c] = v;
    }
}

/// Solves `M·x = b` in place: `m` factored ([`factor`], left factored), `b` becomes `x`.
///
/// # Errors
///
/// [`StateError::NotPositiveDefinite`] naming the joint where the factor fails, or the
/// first joint whose `x` is not finite.
/// Solves `M·x = b` in place: `m` factored ([`factor`], left factored), `b` becomes `x`.
///
/// # Errors
///
/// [`StateError::NotPositiveDefinite`] naming the joint where the factor fails, or the
/// first joint whose `x` is not finite.
#[inline(always)]
pub(crate) fn factor_and_solve<'a, M: Square>(
    m: &mut M,
    b: &mut [f64],
    n: usize,
    ancestors: impl Fn(usize) -> &'a [usize] + Copy,
) -> Result<(), StateError> {
    factor(m, n, ancestors).map_err(|joint| StateError::NotPositiveDefinite { joint })?;
    solve(m, b, n, ancestors);
    match b.iter().position(|x| !x.is_finite()) {
        None => Ok(()),
        Some(joint) => Err(StateError::NotPositiveDefinite { joint }),
    }
}

/// Factors the symmetric `n × n` matrix `m` in place as `Lᵀ·L`, from the last joint
/// to the first; `ancestors(k)` are the joints on the path from joint `k`'s body to
/// the root, nearest first (each a smaller index; the ancestors of the `t`-th of them
/// are the rest of the slice). `L` overwrites the lower triangle on the ancestors'
/// columns; the diagonal holds `1 / L[k][k]`, the only way the solve reads it. The
/// upper triangle and the entries off the ancestors' columns are left as they were.
///
/// # Errors
///
/// The joint whose pivot is not positive (or not a number): `M` is not positive
/// definite there (a moving subtree without mass).
#[inline(always)]
pub(crate) fn factor<'a, M: Square>(
    m: &mut M,
    n: usize,
    ancestors: impl Fn(usize) -> &'a [usize],
) -> Result<(), usize> {
    for k in (0..n).rev() {
        let d = m.at(k, k);
        // A NaN pivot is refused too (it is not `> 0`).
        if d.partial_cmp(&0.0) != Some(core::cmp::Ordering::Greater) {
            return Err(k);
        }
        let inv = 1.0 / d.sqrt();
        m.set(k, k, inv);
        let path = ancestors(k);
        for &i in path {
            m.set(k, i, m.at(k, i) * inv);
        }
        // What joint k's row takes from the rows of its ancestors.
        for (t, &i) in path.iter().enumerate() {
            let l_ki = m.at(k, i);
            for &j in &path[t..] {
                m.set(i, j, m.at(i, j) - l_ki * m.at(k, j));
            }
        }
    }
    Ok(())
}

/// Solves `Lᵀ·L·x = b` in place (`b` becomes `x`) with the factor of [`factor`]:
/// `Lᵀ·y = b` from the last joint up, then `L·x = y` from the first joint down, each
/// touching only a joint's ancestors.
#[inline(always)]
pub(crate) fn solve<'a, M: Square>(
    l: &M,
    b: &mut [f64],
    n: usize,
    ancestors: impl Fn(usize) -> &'a [usize],
) {
    for i in (0..n).rev() {
        let y = b[i] * l.at(i, i);
        b[i] = y;
        for &j in ancestors(i) {
            b[j] -= l.at(i, j) * y;
        }
    }
    for i in 0..n {
        let mut x = b[i];
        for &j in ancestors(i) {
            x -= l.at(i, j) * b[j];
        }
        b[i] = x * l.at(i, i);
    }
}

/// The ancestors of a serial chain's joints from `descending = [n − 1, …, 1, 0]`:
/// joint `k`'s are `k − 1, …, 0`, the last `k` entries.
#[inline(always)]
pub(crate) fn chain_ancestors(descending: &[usize], k: usize) -> &[usize] {
    &descending[descending.len() - k..]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A tree `0 ← 1 ← 2`, `0 ← 3`: `M` with the tree's zeros, factored and solved.
    #[test]
    fn a_tree_solve_inverts_its_matrix() {
        // Joint 1 hangs from 0, 2 from 1, 3 from 0.
        let paths: [&[usize]; 4] = [&[], &[0], &[1, 0], &[0]];
        let parent = |k: usize| paths[k];
        // M = Lᵀ·L for an L with the tree's sparsity (positive diagonal).
        let l = DMatrix::from_row_slice(
            4,
            4,
            &[
                2.0, 0.0, 0.0, 0.0, //
                0.5, 1.5, 0.0, 0.0, //
                -0.3, 0.7, 1.2, 0.0, //
                0.4, 0.0, 0.0, 0.9,
            ],
        );
        let m = l.transpose() * &l;
        assert_eq!(m[(2, 3)], 0.0, "no coupling between the branches");
        let x = [0.3, -1.1, 2.0, 0.7];
        let mut b: Vec<f64> = (&m * nalgebra::DVector::from_row_slice(&x))
            .iter()
            .copied()
            .collect();
        let mut f = m.clone();
        factor(&mut f, 4, parent).unwrap();
        for k in 0..4 {
            assert!((f[(k, k)] - 1.0 / l[(k, k)]).abs() < 1e-15);
        }
        solve(&f, &mut b, 4, parent);
        for k in 0..4 {
            assert!((b[k] - x[k]).abs() < 1e-14, "{b:?} vs {x:?}");
        }
        // A chain is the dense case.
        let descending = [2, 1, 0];
        let chain = |k: usize| chain_ancestors(&descending, k);
        let mut arr = [[4.0, 1.0, 0.5], [1.0, 3.0, 0.2], [0.5, 0.2, 2.0]];
        let a = arr;
        factor(&mut arr, 3, chain).unwrap();
        let mut b = [1.0, 2.0, 3.0];
        solve(&arr, &mut b, 3, chain);
        for (r, row) in a.iter().enumerate() {
            let got: f64 = row.iter().zip(&b).map(|(m, x)| m * x).sum();
            assert!((got - [1.0, 2.0, 3.0][r]).abs() < 1e-14);
        }
    }

    #[test]
    fn a_singular_pivot_names_its_joint() {
        let mut m = [[1.0, 0.0], [0.0, 0.0]];
        assert_eq!(factor(&mut m, 2, |k| chain_ancestors(&[1, 0], k)), Err(1));
        let mut m = [[f64::NAN]];
        assert_eq!(factor(&mut m, 1, |_| &[]), Err(0));
    }
}
