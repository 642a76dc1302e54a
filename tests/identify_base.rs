//! Base parameters by QR with column pivoting: on the youBot's stacked regressor the
//! base columns reproduce every torque with the reduced parameters, the rank is what
//! the columns allow, and the combinations are written out.

use nalgebra::{DMatrix, DVector};
use semdyn::dynamics::regressor::{parameters, regressor};
use semdyn::identify::base::Base;
use semdyn::model::DynamicsView;

fn stacked(view: &DynamicsView, states: usize) -> DMatrix<f64> {
    let dof = view.dof();
    let mut seed = 0x1234_5678_9ABC_DEF1u64;
    let mut u = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
    };
    let mut w = DMatrix::zeros(dof * states, 10 * dof);
    for s in 0..states {
        let q: Vec<f64> = (0..dof).map(|_| 1.5 * u()).collect();
        let qd: Vec<f64> = (0..dof).map(|_| u()).collect();
        let qdd: Vec<f64> = (0..dof).map(|_| 2.0 * u()).collect();
        let y = regressor(view, &q, &qd, &qdd).unwrap();
        w.view_mut((dof * s, 0), (dof, 10 * dof)).copy_from(&y);
    }
    w
}

#[test]
fn the_base_columns_reproduce_every_torque_of_the_youbot() {
    let model = semdyn::youbot::reference::store_model().unwrap();
    let view = DynamicsView::new(&model);
    let w = stacked(&view, 80);
    let base = Base::of(&w, 1e-10);
    let r = base.rank();
    assert!(r > 10 && r < 50, "rank {r}");
    assert_eq!(base.independent.len() + base.dependent.len(), 50);
    // The base columns are independent and the dependent ones are combinations.
    let wb = base.columns(&w);
    let sv = wb.clone().singular_values();
    let (hi, lo) = sv
        .iter()
        .fold((0.0f64, f64::INFINITY), |(h, l), s| (h.max(*s), l.min(*s)));
    assert!(lo > 1e-8 * hi, "cond {}", hi / lo);
    // τ = W·π = W_b·π_b for the model's own π, and for any π.
    for pi in [
        parameters(&view),
        DVector::from_fn(50, |k, _| ((k * 7 + 3) % 11) as f64 - 5.0),
    ] {
        let full = &w * &pi;
        let reduced = &wb * base.reduce(&pi);
        let err = (&full - &reduced).amax();
        assert!(err < 1e-9 * full.amax().max(1.0), "{err}");
    }
    // Another set of states has the same rank: it is the model's, not the sample's.
    assert_eq!(Base::of(&stacked(&view, 120), 1e-10).rank(), r);
}

#[test]
fn combinations_are_written_in_words() {
    // Columns: a, b, c = 2a − b, d = 0.5 b.
    let a = [1.0, 0.0, 2.0, 1.0];
    let b = [0.0, 1.0, 1.0, -1.0];
    let w = DMatrix::from_fn(4, 4, |i, j| match j {
        0 => a[i],
        1 => b[i],
        2 => 2.0 * a[i] - b[i],
        _ => 0.5 * b[i],
    });
    let base = Base::of(&w, 1e-10);
    assert_eq!(base.rank(), 2);
    let names = ["m₃", "m₃·c₃ₓ", "m₄", "m₄·l₃"];
    let words = base.describe(&names);
    assert_eq!(words.len(), 2);
    // Whichever two columns the pivoting keeps, reduce() agrees with the words'
    // arithmetic: W·π = W_b·π_b.
    let pi = DVector::from_vec(vec![1.0, 2.0, 3.0, 4.0]);
    let err = (&w * &pi - base.columns(&w) * base.reduce(&pi)).amax();
    assert!(err < 1e-12, "{err}");
    for wd in &words {
        assert!(names.iter().any(|n| wd.starts_with(n)), "{wd}");
        assert!(wd.contains(" + ") || wd.contains(" − "), "{wd}");
    }
    // A zero matrix has nothing to identify.
    assert_eq!(Base::of(&DMatrix::zeros(3, 2), 1e-10).rank(), 0);
}
