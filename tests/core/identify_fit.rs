//! `identify`'s least-squares fit (issue 7, item 8): on hundreds of seeded synthetic decays that
//! run into the noise floor, the damping ratio is within 1 % and the truth lies inside three
//! reported standard deviations in at least 95 % of the cases (noise up to 1 % of the initial
//! amplitude for the 1 % bound, up to 3 % for the coverage); a multi-mode record is fitted at its
//! dominant mode with a warning, or refused.

use mrarm_core::analysis::identify::identify;
use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;

fn uniform(rng: &mut Pcg64) -> f64 {
    (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64
}

fn gauss(rng: &mut Pcg64) -> f64 {
    let (u1, u2) = (uniform(rng).max(1e-300), uniform(rng));
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

struct Decay {
    f: f64,
    zeta: f64,
    t: Vec<f64>,
    x: Vec<f64>,
}

/// A decay of unit amplitude with random phase and offset, sampled at 500 Hz until it is 8 time
/// constants down (far below the noise), with white Gaussian noise of rms `noise`.
fn decay(seed: u64, noise: f64) -> Decay {
    let mut rng = Pcg64::seed_from_u64(seed);
    let f = 1.5 + 6.5 * uniform(&mut rng);
    let zeta = 0.01 + 0.07 * uniform(&mut rng);
    let phase = std::f64::consts::TAU * uniform(&mut rng);
    let offset = 0.4 * (uniform(&mut rng) - 0.5);
    let wn = std::f64::consts::TAU * f;
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let dt = 1.0 / 500.0;
    let n = ((8.0 / (zeta * wn)).min(20.0) / dt) as usize;
    let t: Vec<f64> = (0..n).map(|i| i as f64 * dt).collect();
    let x = t
        .iter()
        .map(|&t| {
            offset + (-zeta * wn * t).exp() * (wd * t + phase).cos() + noise * gauss(&mut rng)
        })
        .collect();
    Decay { f, zeta, t, x }
}

#[test]
fn damping_within_one_percent_and_honest_uncertainty() {
    // noise rms 0.1 %, 0.3 %, 1 % and 3 % of the initial amplitude; at 3 % a single record's
    // statistical uncertainty is itself near 1 %, so only the coverage is required there
    let levels = [0.001, 0.003, 0.01, 0.03];
    let per_level = 120;
    for &noise in &levels {
        let mut inside = 0;
        let mut worst: f64 = 0.0;
        let mut worst_env: f64 = 0.0;
        for k in 0..per_level {
            let d = decay(1000 * (1 + k as u64) + (noise * 1e4) as u64, noise);
            let id = identify(&d.t, &d.x).unwrap_or_else(|e| panic!("seed {k}: {e}"));
            let err = id.zeta / d.zeta - 1.0;
            worst = worst.max(err.abs());
            worst_env = worst_env.max((id.zeta_envelope / d.zeta - 1.0).abs());
            assert!(
                err.abs() < 0.01 || noise > 0.01,
                "noise {noise}, case {k}: f {:.3} Hz zeta {:.4}: fitted {:.5} +- {:.5}",
                d.f,
                d.zeta,
                id.zeta,
                id.zeta_sd
            );
            assert!(
                (id.natural_frequency_hz - d.f).abs()
                    < (1e-3 * d.f).max(4.0 * id.natural_frequency_sd_hz),
                "{id:?}"
            );
            assert!(id.zeta_sd > 0.0 && id.residual_rms > 0.5 * noise);
            assert!(id.warning.is_none(), "{:?}", id.warning);
            if (id.zeta - d.zeta).abs() <= 3.0 * id.zeta_sd {
                inside += 1;
            }
        }
        let coverage = inside as f64 / per_level as f64;
        eprintln!(
            "noise {noise}: worst |zeta error| {:.3} % (peaks' envelope fit {:.2} %), 3-sd coverage {:.1} %",
            100.0 * worst,
            100.0 * worst_env,
            100.0 * coverage
        );
        assert!(coverage >= 0.95, "noise {noise}: coverage {coverage}");
    }
}

#[test]
fn the_reported_deviation_matches_the_scatter() {
    // the same decay with 200 noise draws: the rms error of zeta is close to the reported sd (a
    // sd many times too small, as the peak-envelope fit reports, fails this)
    let (f, zeta, noise): (f64, f64, f64) = (3.0, 0.03, 0.02);
    let wn = std::f64::consts::TAU * f;
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let dt = 1.0 / 500.0;
    let t: Vec<f64> = (0..5000).map(|i| i as f64 * dt).collect();
    let mut rng = Pcg64::seed_from_u64(7);
    let (mut sum_e2, mut sum_sd2) = (0.0f64, 0.0f64);
    let runs = 200;
    for _ in 0..runs {
        let x: Vec<f64> = t
            .iter()
            .map(|&t| (-zeta * wn * t).exp() * (wd * t).cos() + noise * gauss(&mut rng))
            .collect();
        let id = identify(&t, &x).unwrap();
        sum_e2 += (id.zeta - zeta).powi(2);
        sum_sd2 += id.zeta_sd.powi(2);
    }
    let ratio = (sum_e2 / sum_sd2).sqrt();
    eprintln!("rms error / rms reported sd = {ratio:.3}");
    assert!(ratio > 0.8 && ratio < 1.25, "ratio {ratio}");
}

fn two_modes(second: f64) -> (Vec<f64>, Vec<f64>) {
    let dt = 1.0 / 500.0;
    let t: Vec<f64> = (0..6000).map(|i| i as f64 * dt).collect();
    let mode = |a: f64, f: f64, z: f64, t: f64| {
        let wn = std::f64::consts::TAU * f;
        a * (-z * wn * t).exp() * (wn * (1.0 - z * z).sqrt() * t).cos()
    };
    let mut rng = Pcg64::seed_from_u64(3);
    let x = t
        .iter()
        .map(|&t| mode(1.0, 3.0, 0.02, t) + mode(second, 4.1, 0.02, t) + 0.003 * gauss(&mut rng))
        .collect();
    (t, x)
}

#[test]
fn a_second_mode_is_fitted_through_or_refused() {
    // a weak second mode: the dominant one is fitted, the record is flagged and the sd widened
    let (t, x) = two_modes(0.15);
    let id = identify(&t, &x).unwrap();
    assert!((id.natural_frequency_hz / 3.0 - 1.0).abs() < 0.01, "{id:?}");
    assert!((id.zeta / 0.02 - 1.0).abs() < 0.1, "{id:?}");
    assert!(id.warning.is_some(), "{id:?}");
    // two modes of equal size beat: no single mode describes the record
    let (t, x) = two_modes(1.0);
    match identify(&t, &x) {
        Err(e) => {
            let m = e.to_string();
            assert!(
                m.contains("not one damped mode") || m.contains("usable peaks"),
                "{m}"
            )
        }
        Ok(id) => assert!(id.warning.is_some(), "{id:?}"),
    }
}
