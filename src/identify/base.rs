//! The base parameters of a stacked regressor `W` (`τ = W·π`): the columns `W` can
//! tell apart, and what each other column's parameter adds to them (Gautier,
//! "Numerical calculation of the base inertial parameters of robots", J. Robotic
//! Systems 8(4), 1991).
//!
//! QR with column pivoting, `W·P = Q·R`, puts the most independent columns first; the
//! numerical rank `r` is the number of diagonal entries of `R` above `tol·|R₀₀|`.
//! With `R = [R₁ R₂; 0 ≈0]` the other columns are combinations of the first `r`,
//! `W₂ = W₁·β` with `β = R₁⁻¹·R₂`, so `W·π = W₁·(π₁ + β·π₂)`: the base parameters are
//! `π_b = π₁ + β·π₂`, each an independent parameter plus the dependent ones it
//! absorbs, which [`Base::describe`] writes out ("m₃·c₃ₓ + 0.12·m₄").
//!
//! ```
//! use nalgebra::DMatrix;
//! use semdyn::identify::base::Base;
//! // Column 2 is column 0 twice: one of them cannot be told apart.
//! let w = DMatrix::from_row_slice(3, 3, &[1.0, 0.0, 2.0, 0.0, 1.0, 0.0, 1.0, 1.0, 2.0]);
//! let base = Base::of(&w, 1e-10);
//! assert_eq!(base.rank(), 2);
//! let names = ["a", "b", "c"];
//! let text = base.describe(&names);
//! assert!(text.iter().any(|d| d == "c + 0.5·a") || text.iter().any(|d| d == "a + 2·c"), "{text:?}");
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use nalgebra::{DMatrix, DVector, RowDVector};

/// The base parameters of a regressor (see the [module docs](self)).
#[derive(Clone, Debug, PartialEq)]
pub struct Base {
    /// The independent columns, most independent first.
    pub independent: Vec<usize>,
    /// The other columns.
    pub dependent: Vec<usize>,
    /// `β`: row `i` of an independent column, column `k` of a dependent one.
    pub beta: DMatrix<f64>,
    /// `|R_ii|` in pivot order: how independent each column is.
    pub diagonal: Vec<f64>,
}

impl Base {
    /// The base of `w`, a column counting as dependent when its `|R_ii|` is at most
    /// `tol` times the first's. A zero matrix has rank 0.
    #[must_use]
    pub fn of(w: &DMatrix<f64>, tol: f64) -> Base {
        let p = w.ncols();
        let qr = w.clone().col_piv_qr();
        let mut order = RowDVector::from_fn(p, |_, k| k as f64);
        qr.p().permute_columns(&mut order);
        let order: Vec<usize> = order.iter().map(|k| *k as usize).collect();
        let r = qr.r();
        let diagonal: Vec<f64> = (0..r.nrows().min(p)).map(|i| r[(i, i)].abs()).collect();
        let top = diagonal.first().copied().unwrap_or(0.0);
        let rank = diagonal
            .iter()
            .take_while(|d| top > 0.0 && **d > tol * top)
            .count();
        let r1 = r.view((0, 0), (rank, rank)).into_owned();
        let r2 = r.view((0, rank), (rank, p - rank)).into_owned();
        let beta = if rank == 0 {
            DMatrix::zeros(0, p)
        } else {
            // R₁ is upper triangular and its diagonal well away from zero.
            r1.solve_upper_triangular(&r2)
                .unwrap_or_else(|| DMatrix::zeros(rank, p - rank))
        };
        Base {
            independent: order[..rank].to_vec(),
            dependent: order[rank..].to_vec(),
            beta,
            diagonal,
        }
    }

    /// The numerical rank: how many base parameters.
    #[must_use]
    pub fn rank(&self) -> usize {
        self.independent.len()
    }

    /// The base parameters of the full parameter vector `pi`: `π₁ + β·π₂`.
    #[must_use]
    pub fn reduce(&self, pi: &DVector<f64>) -> DVector<f64> {
        let p1 = DVector::from_iterator(self.rank(), self.independent.iter().map(|&k| pi[k]));
        let p2 =
            DVector::from_iterator(self.dependent.len(), self.dependent.iter().map(|&k| pi[k]));
        p1 + &self.beta * p2
    }

    /// The columns of `w` that stand for the base parameters, in their order.
    #[must_use]
    pub fn columns(&self, w: &DMatrix<f64>) -> DMatrix<f64> {
        w.select_columns(&self.independent)
    }

    /// Each base parameter in words, from the parameters' `names`: the independent
    /// one, then `± |β|·name` for every dependent one it absorbs (coefficients to
    /// three significant digits, those below 10⁻⁹ left out, a coefficient of 1 not
    /// written).
    #[must_use]
    pub fn describe(&self, names: &[&str]) -> Vec<String> {
        let name = |k: usize| names.get(k).copied().unwrap_or("?");
        (0..self.rank())
            .map(|i| {
                let mut s = name(self.independent[i]).to_string();
                for (k, &d) in self.dependent.iter().enumerate() {
                    let b = self.beta[(i, k)];
                    if b.abs() < 1e-9 {
                        continue;
                    }
                    let sign = if b < 0.0 { '−' } else { '+' };
                    let magnitude = b.abs();
                    if (magnitude - 1.0).abs() < 1e-9 {
                        s.push_str(&format!(" {sign} {}", name(d)));
                    } else {
                        s.push_str(&format!(" {sign} {}·{}", significant(magnitude), name(d)));
                    }
                }
                s
            })
            .collect()
    }
}

/// `x` to three significant digits, without trailing zeros.
fn significant(x: f64) -> String {
    let digits = (2 - x.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.digits$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}
