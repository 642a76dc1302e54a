//! Zero-phase filtering and differentiation against analytic signals: no delay, the
//! Butterworth's squared magnitude, clean ends, and q̇, q̈ of a noisy excitation close to
//! the exact ones.

use core::f64::consts::TAU;

use semdyn::identify::signal::{Lowpass, SignalError, cutoff_for_band, derivative};

const DT: f64 = 1e-3;

fn sine(f: f64, n: usize) -> Vec<f64> {
    (0..n).map(|k| (TAU * f * k as f64 * DT).sin()).collect()
}

/// The amplitude of `x`'s middle half against a unit sine of frequency `f` (its
/// projection), and the largest residual from that scaled sine there.
fn fit(x: &[f64], f: f64) -> (f64, f64) {
    let (a, b) = (x.len() / 4, 3 * x.len() / 4);
    let (mut dot, mut norm) = (0.0, 0.0);
    for (k, v) in x.iter().enumerate().take(b).skip(a) {
        let s = (TAU * f * k as f64 * DT).sin();
        dot += v * s;
        norm += s * s;
    }
    let gain = dot / norm;
    let residual = (a..b)
        .map(|k| (x[k] - gain * (TAU * f * k as f64 * DT).sin()).abs())
        .fold(0.0, f64::max);
    (gain, residual)
}

#[test]
fn the_two_passes_have_no_delay_and_the_squared_butterworth_gain() {
    let fc = 10.0;
    let filter = Lowpass::new(fc, DT).unwrap();
    for f in [0.5, 2.0, 10.0, 30.0] {
        let y = filter.zero_phase(&sine(f, 8000));
        let (gain, residual) = fit(&y, f);
        let expected = 1.0 / (1.0 + (f / fc).powi(4));
        // The bilinear transform warps the response slightly off the analog one.
        assert!(
            (gain - expected).abs() < 0.01,
            "{f} Hz: gain {gain}, want {expected}"
        );
        // A delay would leave a cosine residual of gain·ω·delay.
        assert!(
            residual < 1e-3 * gain.max(1e-3),
            "{f} Hz: residual {residual}"
        );
    }
}

#[test]
fn the_ends_do_not_ring() {
    // An offset ramp, which a filter started from rest would drag towards zero.
    let x: Vec<f64> = (0..3000).map(|k| 1.5 + 0.2 * k as f64 * DT).collect();
    let y = Lowpass::new(5.0, DT).unwrap().zero_phase(&x);
    for (a, b) in x.iter().zip(&y) {
        assert!((a - b).abs() < 1e-9, "{a} against {b}");
    }
}

#[test]
fn rates_and_accelerations_of_a_noisy_excitation_are_close_to_the_exact_ones() {
    // Two harmonics of 0.2 Hz, encoder-like quantisation (2.2e-5 rad) and noise.
    let q = |t: f64| 0.4 * (TAU * 0.2 * t).sin() + 0.1 * (TAU * 0.4 * t).cos();
    let qd =
        |t: f64| 0.4 * TAU * 0.2 * (TAU * 0.2 * t).cos() - 0.1 * TAU * 0.4 * (TAU * 0.4 * t).sin();
    let qdd = |t: f64| {
        -0.4 * (TAU * 0.2).powi(2) * (TAU * 0.2 * t).sin()
            - 0.1 * (TAU * 0.4).powi(2) * (TAU * 0.4 * t).cos()
    };
    let step = 2.2e-5;
    let mut seed = 12345u64;
    let measured: Vec<f64> = (0..10_000)
        .map(|k| {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let noise = ((seed % 5) as f64 - 2.0) * step;
            (q(k as f64 * DT) / step).round() * step + noise
        })
        .collect();
    let filter = Lowpass::new(cutoff_for_band(0.4, DT), DT).unwrap();
    let smooth = filter.zero_phase(&measured);
    let v = derivative(&smooth, DT);
    let a = derivative(&filter.zero_phase(&v), DT);
    // Away from the ends (a second's worth) the errors are a small part of the signals.
    let (mut ev, mut ea) = (0.0f64, 0.0f64);
    for k in 1000..9000 {
        let t = k as f64 * DT;
        ev = ev.max((v[k] - qd(t)).abs());
        ea = ea.max((a[k] - qdd(t)).abs());
    }
    // Peaks: q̇ ≈ 0.75 rad/s, q̈ ≈ 1.3 rad/s².
    assert!(ev < 2e-3, "q̇ error {ev}");
    assert!(ea < 2e-2, "q̈ error {ea}");
    // The raw difference of the same angles is far noisier.
    let raw = derivative(&measured, DT);
    let raw_error = (1000..9000)
        .map(|k| (raw[k] - qd(k as f64 * DT)).abs())
        .fold(0.0, f64::max);
    assert!(raw_error > 10.0 * ev, "{raw_error} against {ev}");
}

#[test]
fn bad_settings_are_refused_and_short_records_pass_through() {
    assert_eq!(Lowpass::new(1.0, 0.0), Err(SignalError::Period(0.0)));
    assert!(matches!(
        Lowpass::new(600.0, DT),
        Err(SignalError::Cutoff { .. })
    ));
    assert!(matches!(
        Lowpass::new(f64::NAN, DT),
        Err(SignalError::Cutoff { .. })
    ));
    let f = Lowpass::new(5.0, DT).unwrap();
    assert_eq!(f.zero_phase(&[]), Vec::<f64>::new());
    assert_eq!(f.zero_phase(&[2.5]), vec![2.5]);
    assert_eq!(derivative(&[1.0], DT), vec![0.0]);
    assert_eq!(derivative(&[1.0, 3.0], 0.5), vec![4.0, 4.0]);
    assert_eq!(cutoff_for_band(0.01, DT), 1.0);
    assert_eq!(cutoff_for_band(100.0, DT), 100.0);
}
