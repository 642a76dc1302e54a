//! Least squares for the few parameters a hypothesis fits (an offset, a scale, the
//! three angles of a turn): Levenberg–Marquardt with a forward-difference Jacobian
//! (Nocedal & Wright, *Numerical Optimization*, 2nd ed., §10.3), started from several
//! points because a joint offset and a turn are periodic.
//!
//! The problems are tiny (one to three unknowns against a few thousand residuals), so
//! a general optimiser crate buys nothing here; the tests check the known optima.

use nalgebra::{DMatrix, DVector};

/// The best parameters found and their residual vector.
#[derive(Clone, Debug, PartialEq)]
pub struct Solution {
    /// The parameters.
    pub x: Vec<f64>,
    /// The residuals at `x`.
    pub residual: Vec<f64>,
}

fn cost(r: &[f64]) -> f64 {
    r.iter().map(|x| x * x).sum()
}

/// Minimises `‖f(x)‖²` from each of `starts`; `f` returns `None` where it cannot be
/// evaluated (treated as infinitely bad). `steps` are the difference steps per
/// parameter. Returns the best solution found, `None` if `f` failed everywhere.
///
/// ```
/// use semdyn::diagnose::fit::least_squares;
/// // r(x) = (x − 2, 3·(x − 2)): the optimum is x = 2.
/// let s = least_squares(&mut |x| Some(vec![x[0] - 2.0, 3.0 * (x[0] - 2.0)]), &[vec![0.0]], &[1e-6]).unwrap();
/// assert!((s.x[0] - 2.0).abs() < 1e-9);
/// ```
pub fn least_squares(
    f: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>,
    starts: &[Vec<f64>],
    steps: &[f64],
) -> Option<Solution> {
    let mut best: Option<Solution> = None;
    for x0 in starts {
        if let Some(s) = from(f, x0, steps)
            && best
                .as_ref()
                .is_none_or(|b| cost(&s.residual) < cost(&b.residual))
        {
            best = Some(s);
        }
    }
    best
}

fn from(
    f: &mut dyn FnMut(&[f64]) -> Option<Vec<f64>>,
    x0: &[f64],
    steps: &[f64],
) -> Option<Solution> {
    let k = x0.len();
    let mut x = x0.to_vec();
    let mut r = f(&x)?;
    let mut c = cost(&r);
    let mut lambda = 1e-3;
    for _ in 0..60 {
        if c == 0.0 {
            break;
        }
        // Forward differences.
        let m = r.len();
        let mut j = DMatrix::zeros(m, k);
        for p in 0..k {
            let mut xp = x.clone();
            xp[p] += steps[p];
            let rp = f(&xp)?;
            for i in 0..m {
                j[(i, p)] = (rp[i] - r[i]) / steps[p];
            }
        }
        let jt = j.transpose();
        let jtj = &jt * &j;
        let g = &jt * DVector::from_column_slice(&r);
        let mut improved = false;
        for _ in 0..12 {
            let mut a = jtj.clone();
            for d in 0..k {
                a[(d, d)] += lambda * jtj[(d, d)].max(1e-30);
            }
            let Some(delta) = a.lu().solve(&(-&g)) else {
                lambda *= 10.0;
                continue;
            };
            let xn: Vec<f64> = x.iter().zip(delta.iter()).map(|(a, b)| a + b).collect();
            if let Some(rn) = f(&xn) {
                let cn = cost(&rn);
                if cn < c {
                    let small = delta
                        .iter()
                        .zip(&x)
                        .all(|(d, v)| d.abs() <= 1e-13 * (1.0 + v.abs()));
                    let gain = (c - cn) / c;
                    x = xn;
                    r = rn;
                    c = cn;
                    lambda = (lambda / 3.0).max(1e-12);
                    improved = true;
                    if small || gain < 1e-15 {
                        return Some(Solution { x, residual: r });
                    }
                    break;
                }
            }
            lambda *= 8.0;
        }
        if !improved {
            break;
        }
    }
    Some(Solution { x, residual: r })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_a_periodic_optimum_from_the_right_start() {
        // r(x) = sin(x − 1) over three "states": minima at 1 + kπ.
        let mut f = |x: &[f64]| {
            Some(vec![
                (x[0] - 1.0).sin(),
                2.0 * (x[0] - 1.0).sin(),
                (x[0] - 1.0).sin() * 0.5,
            ])
        };
        let s = least_squares(&mut f, &[vec![0.5], vec![3.0]], &[1e-7]).unwrap();
        let k = ((s.x[0] - 1.0) / std::f64::consts::PI).round();
        assert!(
            (s.x[0] - 1.0 - k * std::f64::consts::PI).abs() < 1e-9,
            "{:?}",
            s.x
        );
        assert!(cost(&s.residual) < 1e-18);
    }

    #[test]
    fn three_unknowns_of_a_rosenbrock_like_problem() {
        // Residuals of the Rosenbrock function in 3 unknowns: the optimum is (1, 1, 1).
        let mut f = |x: &[f64]| {
            Some(vec![
                10.0 * (x[1] - x[0] * x[0]),
                1.0 - x[0],
                10.0 * (x[2] - x[1] * x[1]),
                1.0 - x[1],
            ])
        };
        let s = least_squares(&mut f, &[vec![-1.2, 1.0, 0.5]], &[1e-7; 3]).unwrap();
        for v in &s.x {
            assert!((v - 1.0).abs() < 1e-6, "{:?}", s.x);
        }
    }

    #[test]
    fn a_function_that_fails_everywhere_gives_none() {
        assert_eq!(least_squares(&mut |_| None, &[vec![0.0]], &[1e-6]), None);
    }
}
